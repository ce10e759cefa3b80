#ifndef RT_SHADING_SHADE_H
#define RT_SHADING_SHADE_H
#include "scene/scene.h"
#include "shading/optics.h"
/* rt_shade without argument checks, for the renderer: a primary ray. */
RT_INTERNAL rt_color rt__shade(const rt_scene *s, const rt_ray *ray, rt__trace *tr);
/* rt__shade for n <= RT_PACKET_MAX primary rays at once (their closest hits
 * found together by rt__scene_closest_packet; grid_w as there): out[i] for
 * rays[i]. */
RT_INTERNAL void rt__shade_packet(const rt_scene *s, const rt_ray *rays, int n, int grid_w,
                                  rt_color *out, rt__trace *tr);
/* The colour along a ray of the ray tree described by `path`. */
RT_INTERNAL rt_color rt__trace_ray(const rt_scene *s, const rt_ray *ray,
                                   const rt__path *path, rt__trace *tr);

/* Vectors of a packet as arrays, x[i], y[i], z[i]. */
typedef struct rt__vec3s {
    double x[RT_PACKET_MAX], y[RT_PACKET_MAX], z[RT_PACKET_MAX];
} rt__vec3s;
/* The lit surfaces of a packet: point, unit shading normal (turned toward
 * the viewer), v = −normalize(ray direction) and rt__spawn_offset. */
typedef struct rt__surfaces {
    rt__vec3s p, n, v;
    double d[RT_PACKET_MAX];
} rt__surfaces;
/* What a light gives surfaces u[0..n): lambert = n·normalize(L − p); where
 * lambert > 0 (else unspecified), the feeler's start (rt__spawn_origin_at
 * of the offset d toward L − p), its direction L − start, and phong =
 * n·normalize(normalize(L − p) + v): the one-ray shader's numbers bit for
 * bit, for the packet's surfaces in vector loops. */
typedef struct rt__feelers {
    double lambert[RT_PACKET_MAX], phong[RT_PACKET_MAX];
    rt__vec3s start, dir;
} rt__feelers;
RT_INTERNAL void rt__light_feelers(const rt__surfaces *u, int n, rt_vec3 light, rt__feelers *f);
#endif
