#include "shading/spawn.h"

/* The hit point carries a rounding error of a few ulps of |p| + |t c| from
 * S + c t, plus the error of the root t itself (a few ulps for the shapes'
 * robust solvers, more for ill-conditioned grazing hits).  2^-32 ≈ 2.3e-10
 * is ~10^6 ulps: far above that error, far below any feature of a scene. */
#define RT_SPAWN_OFFSET_REL 0x1p-32

static double max_abs(rt_vec3 v)
{
    double m = fabs(v.x);
    if (fabs(v.y) > m) m = fabs(v.y);
    if (fabs(v.z) > m) m = fabs(v.z);
    return m;
}

rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir)
{
    double scale = max_abs(hit->point) + fabs(hit->t) * max_abs(ray->dir);
    double d = RT_SPAWN_OFFSET_REL * scale;
    if (rt_vec3_dot(dir, hit->normal) < 0)
        d = -d;
    return rt_vec3_add_scaled(hit->point, hit->normal, d);
}
