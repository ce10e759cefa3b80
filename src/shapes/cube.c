/* The generic cube [-1,1]³. */
#include "rt/shapes.h"

/*
 * The slab method: along each axis the ray is inside −1 <= x <= 1 for times
 * between (−1 − Sx)/cx and (1 − Sx)/cx; the cube is the intersection of the
 * three slabs, so the ray enters at the latest slab entry and leaves at the
 * earliest slab exit.  Each time costs two roundings (well under 1 ulp), for
 * any |c| and any far origin.  A direction component that is exactly 0 is
 * handled by a branch (the ray is inside that slab for all time or never),
 * so no 0/0 or ±1/0 is ever formed.  On ties (rays through an edge or a
 * corner) the first axis in x, y, z order keeps the hit.  A ray that only
 * touches an edge or a corner (zero-length interval) gives no hits.
 * No tolerance is used anywhere.
 */
int rt_cube_hit(const rt_ray *ray, rt_hitinfo hits[RT_CUBE_MAX_HITS])
{
    const double Sv[3] = { ray->start.x, ray->start.y, ray->start.z };
    const double cv[3] = { ray->dir.x, ray->dir.y, ray->dir.z };
    double lo = -INFINITY, hi = INFINITY;
    int lo_axis = -1, hi_axis = -1, lo_pos = 0, hi_pos = 0, n = 0;

    if (!rt_vec3_is_finite(ray->start) || !rt_vec3_is_finite(ray->dir))
        return 0;
    if (cv[0] == 0 && cv[1] == 0 && cv[2] == 0)
        return 0;

    for (int i = 0; i < 3; i++) {
        double tn, tf;                 /* times at x_i = −1 and x_i = +1 */
        if (cv[i] == 0) {
            if (!(Sv[i] >= -1 && Sv[i] <= 1))
                return 0;
            continue;
        }
        tn = (-1.0 - Sv[i]) / cv[i];
        tf = (1.0 - Sv[i]) / cv[i];
        if (cv[i] > 0) {               /* enters at −1, leaves at +1 */
            if (tn > lo) { lo = tn; lo_axis = i; lo_pos = 0; }
            if (tf < hi) { hi = tf; hi_axis = i; hi_pos = 1; }
        } else {                       /* enters at +1, leaves at −1 */
            if (tf > lo) { lo = tf; lo_axis = i; lo_pos = 1; }
            if (tn < hi) { hi = tn; hi_axis = i; hi_pos = 0; }
        }
    }
    if (!(lo < hi))
        return 0;

    {
        const double ts[2] = { lo, hi };
        const int axis[2] = { lo_axis, hi_axis }, pos[2] = { lo_pos, hi_pos };
        for (int j = 0; j < 2; j++) {
            rt_hitinfo *hit = &hits[n];
            double p[3], nv[3] = { 0, 0, 0 };
            if (!(ts[j] > 0) || !isfinite(ts[j]))
                continue;
            /* the point, on the cube: the face coordinate exactly ±1, the
             * others clamped to [−1, 1] against rounding at edges */
            for (int i = 0; i < 3; i++) {
                p[i] = Sv[i] + cv[i] * ts[j];
                if (cv[i] == 0)
                    p[i] = Sv[i];
                p[i] = p[i] > 1 ? 1 : p[i] < -1 ? -1 : p[i];
            }
            p[axis[j]] = pos[j] ? 1.0 : -1.0;
            nv[axis[j]] = pos[j] ? 1.0 : -1.0;
            hit->t = ts[j];
            hit->is_entering = j == 0;
            hit->surface = 2 * axis[j] + (pos[j] ? 0 : 1);
            hit->object = NULL;
            hit->point = rt_vec3_make(p[0], p[1], p[2]);
            hit->normal = rt_vec3_make(nv[0], nv[1], nv[2]);
            n++;
        }
    }
    return n;
}
