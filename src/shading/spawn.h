/* Where secondary rays (shadow feelers, reflected and refracted rays) start.
 * The one home of the self-intersection tolerance. */
#ifndef RT_SHADING_SPAWN_H
#define RT_SHADING_SPAWN_H
#include "rt/hit.h"
#include "rt/math.h"
#include "core/alloc.h"

/*
 * The start point for a ray leaving the world hit `hit` of `ray` (hit->object
 * set, unit normal) in direction `dir`: the hit point pushed off the surface
 * along the normal, to the side `dir` goes, by a bound on the hit point's
 * error (see spawn.c), so the new ray cannot find its own surface again.
 */
RT_INTERNAL rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir);
/* The offset distance itself (it depends on the hit, not on dir: a surface
 * that spawns several rays computes it once). */
RT_INTERNAL double rt__spawn_offset(const rt_ray *ray, const rt_hitinfo *hit);
/* rt__spawn_origin given d = rt__spawn_offset(ray, hit): the same point. */
static inline rt_vec3 rt__spawn_origin_at(const rt_hitinfo *hit, double d, rt_vec3 dir)
{
    if (rt_vec3_dot(dir, hit->normal) < 0)
        d = -d;
    return rt_vec3_add_scaled(hit->point, hit->normal, d);
}
#endif
