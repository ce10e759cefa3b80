#include <float.h>
#include "shading/spawn.h"
#include "scene/object.h"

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
static double root_ulps(rt_shape_kind k)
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

static double max_abs(rt_vec3 v)
{
    double x = fabs(v.x), y = fabs(v.y), z = fabs(v.z), m = x > y ? x : y;
    return m > z ? m : z;
}

double rt__spawn_offset(const rt_ray *ray, const rt_hitinfo *hit)
{
    const rt_object *o = hit->object;
    double u = root_ulps(o->kind), tc = fabs(hit->t) * max_abs(ray->dir);
    return RT_SPAWN_ULPS_BASE * DBL_EPSILON * o->world_cond *
           (max_abs(hit->point) + (2 + u) * tc);
}

rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir)
{
    return rt__spawn_origin_at(hit, rt__spawn_offset(ray, hit), dir);
}
