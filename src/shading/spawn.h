/* Where secondary rays (shadow feelers; later reflected and refracted rays)
 * start.  The one home of the self-intersection tolerance. */
#ifndef RT_SHADING_SPAWN_H
#define RT_SHADING_SPAWN_H
#include "rt/hit.h"
#include "core/alloc.h"

/*
 * The start point for a ray leaving the world hit `hit` of `ray` in
 * direction `dir`: the hit point pushed off the surface along the normal, to
 * the side `dir` goes, by RT_SPAWN_OFFSET_REL times the size of the numbers
 * that made the point (|p| and the distance travelled |t c|), so the offset
 * scales with the scene and a shadow feeler never re-hits its own surface
 * through rounding.
 */
RT_INTERNAL rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir);
#endif
