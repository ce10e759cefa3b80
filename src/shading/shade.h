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
#endif
