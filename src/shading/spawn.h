/* Where secondary rays (shadow feelers, reflected and refracted rays) start.
 * The one home of the self-intersection tolerance. */
#ifndef RT_SHADING_SPAWN_H
#define RT_SHADING_SPAWN_H
#include "rt/hit.h"
#include "core/alloc.h"

/*
 * The start point for a ray leaving the world hit `hit` of `ray` (hit->object
 * set, unit normal) in direction `dir`: the hit point pushed off the surface
 * along the normal, to the side `dir` goes, by a bound on the hit point's
 * error (see spawn.c), so the new ray cannot find its own surface again.
 */
RT_INTERNAL rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir);
/* The offset distance itself, for tests and the report. */
RT_INTERNAL double rt__spawn_offset(const rt_ray *ray, const rt_hitinfo *hit);
#endif
