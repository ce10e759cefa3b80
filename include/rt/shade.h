/*
 * rt/shade.h — the colour a ray sees.
 */
#ifndef RT_SHADE_H
#define RT_SHADE_H

#include <stdint.h>
#include "rt/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Counters of the work done (rt_render_options.stats, rt_shade_counted). */
typedef struct rt_render_stats {
    uint64_t primary_rays;
    uint64_t shadow_rays;
    uint64_t reflected_rays;
    uint64_t refracted_rays;
    uint64_t shape_tests[RT_SHAPE_BOOLEAN + 1]; /* generic hit routine calls,
                                                   by rt_shape_kind       */
} rt_render_stats;

/*
 * The colour seen along `ray` in the committed `scene`: the background
 * colour when nothing is hit, otherwise at the closest hit, with m the unit
 * normal turned toward the viewer, v = −dir normalised, s the unit vector to
 * each light and h = normalise(s + v) (Blinn's halfway vector):
 *   emissive + ambient_light · ka
 *   + Σ over lights with m·s > 0 whose shadow feeler is not blocked:
 *       I · (kd · (m·s) + ks · max(0, m·h)^f)
 * per R, G, B channel.  The shadow feeler runs from the hit point (offset
 * off the surface, see docs/numerics.md) to the light; every surface it
 * crosses with 0 < t < 1 multiplies the light by that surface's
 * material.transparency — an opaque surface (transparency 0) blocks it, a
 * glass sphere crossed twice keeps transparency² (POV-Ray's filtered
 * shadows).  Shadow feelers are not refracted (no caustics).  Objects with
 * rt_object_set_casts_shadow(obj, 0) are ignored by feelers.
 * Then, while the ray tree is shallower than the scene's max_depth and the
 * branch weight is at least its min_weight (rt_scene_set_trace_limits): the
 * mirror ray d − 2(d·m)m weighted by reflectivity, and the refracted ray
 * (Snell's law, with the index of the medium the ray is in tracked, total
 * internal reflection sending all the energy to the mirror ray) weighted by
 * transparency, optionally split by Schlick's Fresnel term (see
 * rt/material.h).  A scene whose materials reflect and transmit nothing
 * traces no secondary rays at all.  Errors: RT_ERR_INVALID_ARGUMENT,
 * RT_ERR_SCENE_NOT_COMMITTED.  A ray with NaN/Inf or zero direction sees the
 * background.  Thread-safe.
 */
RT_API rt_status rt_shade(const rt_scene *scene, const rt_ray *ray, rt_color *out);

/* rt_shade that also adds the rays it traced (the primary ray counted as
 * one) and the shape tests it made into *stats (caller-owned; not reset). */
RT_API rt_status rt_shade_counted(const rt_scene *scene, const rt_ray *ray, rt_color *out,
                                  rt_render_stats *stats);

#ifdef __cplusplus
}
#endif
#endif /* RT_SHADE_H */
