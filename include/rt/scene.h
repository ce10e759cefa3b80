/*
 * rt/scene.h — a scene: objects, point lights, ambient light, background.
 *
 * Life cycle (like Embree's): create → add objects and lights, set colours →
 * rt_scene_commit() → trace (closest hit, shadow queries, rt_shade,
 * rt_render) → rt_scene_destroy().  Commit freezes the scene and its objects:
 * afterwards every setter returns RT_ERR_SCENE_COMMITTED, and the scene is
 * read-only, so any number of threads may trace it at the same time without
 * locking.  Tracing before commit returns RT_ERR_SCENE_NOT_COMMITTED.
 *
 * Ownership: the scene owns the objects added to it and frees them in
 * rt_scene_destroy().  Lights and colours are copied.
 */
#ifndef RT_SCENE_H
#define RT_SCENE_H

#include "rt/object.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_scene rt_scene;

/* A point light: no attenuation, one colour for diffuse and specular. */
typedef struct rt_light {
    rt_vec3 position;
    rt_color color;
} rt_light;

/* A new empty scene (no ambient light, black background) owned by the
 * caller, in *out.  RT_ERR_INVALID_ARGUMENT, RT_ERR_OUT_OF_MEMORY (*out
 * unchanged). */
RT_API rt_status rt_scene_create(rt_scene **out);
/* Destroys the scene and every object it owns.  NULL is a no-op.  No thread
 * may still be tracing it. */
RT_API void rt_scene_destroy(rt_scene *scene);

/* Hands `obj` over to the scene.  On RT_OK the scene owns it; on failure the
 * caller still does.  Errors: RT_ERR_INVALID_ARGUMENT, RT_ERR_ALREADY_OWNED,
 * RT_ERR_SCENE_COMMITTED, RT_ERR_OUT_OF_MEMORY. */
RT_API rt_status rt_scene_add_object(rt_scene *scene, rt_object *obj);
/* Copies a light into the scene.  Its position must be finite and its colour
 * finite and >= 0 (RT_ERR_NOT_FINITE / RT_ERR_INVALID_ARGUMENT). */
RT_API rt_status rt_scene_add_light(rt_scene *scene, const rt_light *light);
/* Global ambient light (multiplies each material's ambient coefficient). */
RT_API rt_status rt_scene_set_ambient(rt_scene *scene, rt_color ambient);
/* Colour of rays that hit nothing. */
RT_API rt_status rt_scene_set_background(rt_scene *scene, rt_color background);

/* Limits of the recursion of reflected and refracted rays: a ray tree is at
 * most max_depth deep (1 = primary rays only, no secondary rays; default 5,
 * POV-Ray's max_trace_level), and a branch whose weight (the product of the
 * reflectivities/transparencies along it, largest channel) falls below
 * min_weight is not traced (default 1/255: it could not change an 8-bit
 * pixel).  Errors: RT_ERR_INVALID_ARGUMENT (depth < 1 or > RT_MAX_TRACE_DEPTH,
 * weight outside [0, 1]), RT_ERR_NOT_FINITE, RT_ERR_SCENE_COMMITTED. */
#define RT_MAX_TRACE_DEPTH 64
RT_API rt_status rt_scene_set_trace_limits(rt_scene *scene, int max_depth, double min_weight);

/* Threads rt_scene_commit may use to build the BVH: 1 (default) the
 * caller's thread only; 0 one per online core; n at most n (POSIX threads,
 * joined before commit returns; without thread support in the build, 1).
 * The BVH, and so every query's answer, is the same for any value.
 * Errors: RT_ERR_INVALID_ARGUMENT (threads < 0 or > RT_MAX_THREADS),
 * RT_ERR_SCENE_COMMITTED. */
RT_API rt_status rt_scene_set_build_threads(rt_scene *scene, int threads);

/* Freezes the scene for tracing (see above).  Committing twice is RT_OK. */
RT_API rt_status rt_scene_commit(rt_scene *scene);

RT_API size_t rt_scene_object_count(const rt_scene *scene);
RT_API size_t rt_scene_light_count(const rt_scene *scene);

/*
 * The closest hit at t > 0 of `ray` with any object.  On RT_OK *found is 1
 * and *hit holds the world hit (point, unit outward normal, object) or
 * *found is 0 and *hit is untouched.  Errors: RT_ERR_INVALID_ARGUMENT,
 * RT_ERR_SCENE_NOT_COMMITTED.
 */
RT_API rt_status rt_scene_closest_hit(const rt_scene *scene, const rt_ray *ray,
                                      rt_hitinfo *hit, int *found);
/*
 * Shadow query: *occluded = 1 when some object is hit at a time t with
 * 0 < t < 1, i.e. between ray.start and ray.start + ray.dir (a shadow feeler
 * from a surface point to a light uses dir = light − point).  Stops at the
 * first such hit.  Errors as rt_scene_closest_hit.
 */
RT_API rt_status rt_scene_occluded(const rt_scene *scene, const rt_ray *ray,
                                   int *occluded);

#ifdef __cplusplus
}
#endif
#endif /* RT_SCENE_H */
