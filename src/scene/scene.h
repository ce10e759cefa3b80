/* Internal view of rt_scene, shared by the scene, shading and rendering code. */
#ifndef RT_SCENE_SCENE_H
#define RT_SCENE_SCENE_H
#include "rt/scene.h"
#include "scene/object.h"
#include "scene/bvh.h"
#include "scene/light_buffer.h"

/* Below this many bounded objects a plain loop would be used instead of the
 * BVH.  Measured (docs/performance.md, 1920×1080 primary rays, median of 5):
 * the BVH wins from one object up — 19.3 vs 13.2 Mrays/s at N = 1, 17.4 vs
 * 11.3 at N = 2, 13.9 vs 5.6 at N = 8 — because its box test is cheaper than
 * any shape's and most rays miss most boxes.  So it is always built. */
#define RT_BVH_MIN_OBJECTS 1

struct rt_scene {
    rt_object **objects;   /* owned; reordered at commit (see bvh_objects)  */
    size_t object_count, object_capacity;
    rt_light *lights;
    size_t light_count, light_capacity;
    rt_color ambient;
    rt_color background;
    int max_depth;         /* see rt_scene_set_trace_limits                 */
    int build_threads;     /* see rt_scene_set_build_threads                */
    double min_weight;
    /* built at commit */
    rt__bvh bvh;                /* over bvh_objects, when used                */
    const rt_object **bvh_objects; /* = objects: the bounded ones first, in
                                      BVH leaf order                      */
    const rt_object **loose;    /* = objects + (BVH count): tested one by one,
                                   unbounded objects (or all of them when
                                   no BVH is built), in the order added   */
    size_t loose_count;
    rt__light_buffers light_buffers; /* per light, for few-object scenes    */
    int has_transparency;  /* some material lets shadow feelers through     */
    int committed;
};

/* A closest hit before its world geometry is made: t, is_entering and
 * surface are final; `object` is the object hit (for a boolean object the
 * leaf is hit.object and hit.normal is already in world space, otherwise
 * hit.normal is the generic one); hit.point is not set. */
typedef struct rt__closest {
    rt_hitinfo hit;
    const rt_object *object;
    int is_boolean;
} rt__closest;

/* rt__scene_closest in two steps, so a shader that needs no geometry (an
 * emissive, opaque hit in a scene without lights) never pays for it. */
RT_INTERNAL int rt__scene_closest_deferred(const rt_scene *s, const rt_ray *ray,
                                           rt__closest *out, rt__trace *tr);
/* The same with the top-level object `skip` left out (NULL: none): the
 * object a secondary ray leaves when it cannot meet it again
 * (rt__object_self_hit). */
RT_INTERNAL int rt__scene_closest_skip(const rt_scene *s, const rt_ray *ray,
                                       const rt_object *skip, rt__closest *out,
                                       rt__trace *tr);
/* Tests one object against `ray`, keeping *c if it is the closer hit. */
RT_INTERNAL void rt__closest_test(const rt_object *o, const rt_ray *ray, rt__trace *tr,
                                  rt__closest *c);

/* What a feeler's crossings of o at the roots t0, t1 of its line do: 1
 * when blocked, else *keep filtered by each crossing in (0, 1). */
RT_INTERNAL int rt__shadow_roots(const rt_scene *s, const rt_object *o, double t0, double t1,
                                 rt_color *keep);
/* Crossings of one object by a feeler over (0,1): returns 1 when blocked,
 * else filters *keep by what each crossing lets through. */
RT_INTERNAL int rt__shadow_test(const rt_scene *s, const rt_object *o, const rt_ray *ray,
                                rt__trace *tr, rt_color *keep);

/* Most rays in one rt__scene_closest_packet call. */
#define RT_PACKET_MAX 64

/* rt__scene_closest_deferred for n <= RT_PACKET_MAX rays at once, found[i]
 * its return value for ray i.  Rays whose directions agree in sign on every
 * axis (camera rays through neighbouring pixels) share the BVH's inner node
 * tests, bounded over their start points and directions
 * (src/scene/packet.c); any others are traced one by one.  The hits are
 * those of one-by-one traversal (an exact tie in t between two objects may
 * go to the other one).  grid_w > 0 says the rays are a camera's: one start
 * point, grid_w to a row, in rows, each direction component a monotone
 * function of the row and of the column (rt__camera_frame_ray through
 * increasing pixel centres is: every step of it is a rounding of a
 * monotone operation), so that the four corner rays hold every
 * component's least and greatest; 0: any rays. */
RT_INTERNAL void rt__scene_closest_packet(const rt_scene *s, const rt_ray *rays, int n,
                                          int grid_w, rt__closest *out, int *found,
                                          rt__trace *tr);

/* rt__scene_shadow_skip for n <= RT_PACKET_MAX feelers at once (skip[i]
 * for feeler i; skip may be NULL): blocked[i] its return value, light[i]
 * filtered as it would filter.  Feelers whose directions agree in sign on
 * every axis share the BVH's inner node tests, bounded over the box of
 * their start points (src/scene/packet.c); the results are those of one
 * feeler at a time, bit for bit. */
RT_INTERNAL void rt__scene_shadow_packet(const rt_scene *s, const rt_ray *rays,
                                         const rt_object *const *skip, int n,
                                         rt__trace *tr, rt_color *light, int *blocked);

/* The world hit point and unit normal of a deferred hit, into *hit. */
RT_INTERNAL void rt__closest_finish(const rt_ray *ray, rt__closest *c, rt_hitinfo *hit);

/* Closest hit at t > 0 as a world hit; returns 1 if found.  No argument
 * checks: the public wrappers and the renderer have done them.  An
 * allocation failure (deep boolean objects) is recorded in tr->status. */
RT_INTERNAL int rt__scene_closest(const rt_scene *s, const rt_ray *ray, rt_hitinfo *hit,
                                  rt__trace *tr);
/* Shadow feeler over 0 < t < 1: returns 1 when an opaque surface blocks it;
 * otherwise multiplies *light by the transparency of every surface crossed
 * (opaque shadows for opaque objects, filtered ones through glass) and
 * returns 0. */
RT_INTERNAL int rt__scene_shadow(const rt_scene *s, const rt_ray *ray, rt__trace *tr,
                                 rt_color *light);
/* rt__scene_shadow_skip for a feeler toward light number `light` (its dir
 * ends at that light's position): through the light's buffer when the
 * scene has one, else the BVH.  Same result either way. */
RT_INTERNAL int rt__scene_shadow_light(const rt_scene *s, const rt_ray *ray, size_t light,
                                       const rt_object *skip, rt__trace *tr, rt_color *color);
/* rt__scene_shadow_light for n <= RT_PACKET_MAX feelers toward light
 * number `light` at once (skip[i] for feeler i), dir[0..2][i] the
 * components of rays[i].dir: blocked[i] its return value and, when not
 * blocked, keep[i] the filter it applies (what it does to a white light):
 * rt_color_mul(c, keep[i]) is its filtered c, bit for bit.  The light-buffer cells and the
 * slab-test reciprocals of all of them are formed in vector loops
 * (rt__feeler_cells); each feeler then walks its cell. */
RT_INTERNAL void rt__scene_shadow_light_packet(const rt_scene *s, const rt_ray *rays,
                                               const double *const dir[3],
                                               const rt_object *const *skip, int n, size_t light,
                                               rt__trace *tr, rt_color *keep, int *blocked);
/* For n <= RT_PACKET_MAX feeler directions dir[0..2][i] (pointing at the
 * light): cell[i] = rt__light_buffer_cell(−dir), and inv[a][i] the
 * reciprocals rt__bvh_ray_init would form, bit for bit, in vector loops. */
RT_INTERNAL void rt__feeler_cells(int n, const double *const dir[3], uint32_t *cell,
                                  double inv[3][RT_PACKET_MAX]);
/* The same with the top-level object `skip` left out (NULL: none). */
RT_INTERNAL int rt__scene_shadow_skip(const rt_scene *s, const rt_ray *ray,
                                      const rt_object *skip, rt__trace *tr,
                                      rt_color *light);
#endif
