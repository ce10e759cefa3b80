/* Where secondary rays (shadow feelers, reflected and refracted rays) start.
 * The one home of the self-intersection tolerance. */
#ifndef RT_SHADING_SPAWN_H
#define RT_SHADING_SPAWN_H
#include "rt/hit.h"
#include "rt/math.h"
#include "core/alloc.h"
#include <float.h>
#include "scene/object.h"

/*
 * The start point for a ray leaving the world hit `hit` of `ray` (hit->object
 * set, unit normal) in direction `dir`: the hit point pushed off the surface
 * along the normal, to the side `dir` goes, by a bound on the hit point's
 * error (below), so the new ray cannot find its own surface again.
 */
RT_INTERNAL rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir);
/*
 * The error of a world hit point p = S + c t, per component, is bounded by
 *   ε · (|S| + (2 + u)|c t|)          evaluation of S + c t, and the root's
 *                                     own error of u ulps (per shape below)
 * and the spawned ray then goes back through M⁻¹ into generic space, which
 * can magnify world-space rounding by the condition number κ = ‖A‖‖A⁻¹‖ of
 * the CTM (times the CSG parents').  The offset must clear both, with room:
 *   d = RT_SPAWN_ULPS_BASE · ε · κ · (|p| + (2 + u)|t c|)   (∞-norms)
 * RT_SPAWN_ULPS_BASE = 4 was chosen by measurement (docs/numerics.md):
 * tests/test_spawn.c (10⁶ spawned rays, every shape, random CTMs with
 * scales 1e-6 … 1e7 and anisotropy up to 1e4) gives 1059 self-intersections
 * at 1/16 and none from 1/4 up, so 4 leaves a margin of 16.
 */
#define RT_SPAWN_ULPS_BASE 4.0

/* Worst error, in ulps of t, of each shape's roots on hits that are not
 * ill-conditioned (grazing): measured by tests/test_oracle.c. */
static inline double rt__root_ulps(rt_shape_kind k)
{
    switch (k) {
    case RT_SHAPE_SPHERE:           return 4;
    case RT_SHAPE_TAPERED_CYLINDER: return 4;
    case RT_SHAPE_CUBE:
    case RT_SHAPE_PLANE:
    case RT_SHAPE_SQUARE:
    case RT_SHAPE_DISK:             return 1;
    case RT_SHAPE_TORUS:            return 64;
    default:                        return 64;
    }
}

static inline double rt__max_abs(rt_vec3 v)
{
    double x = fabs(v.x), y = fabs(v.y), z = fabs(v.z), m = x > y ? x : y;
    return m > z ? m : z;
}

/* The offset distance itself (it depends on the hit, not on dir: a surface
 * that spawns several rays computes it once; inline: it is per surface). */
static inline double rt__spawn_offset(const rt_ray *ray, const rt_hitinfo *hit)
{
    const rt_object *o = hit->object;
    double u = rt__root_ulps(o->kind), tc = fabs(hit->t) * rt__max_abs(ray->dir);
    return RT_SPAWN_ULPS_BASE * DBL_EPSILON * o->world_cond *
           (rt__max_abs(hit->point) + (2 + u) * tc);
}
/* rt__spawn_origin given d = rt__spawn_offset(ray, hit): the same point. */
static inline rt_vec3 rt__spawn_origin_at(const rt_hitinfo *hit, double d, rt_vec3 dir)
{
    if (rt_vec3_dot(dir, hit->normal) < 0)
        d = -d;
    return rt_vec3_add_scaled(hit->point, hit->normal, d);
}
#endif
