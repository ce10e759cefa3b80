/* The sphere's numerics shared by sphere.c and the packet code: the roots
 * without the hit records, the tolerances, the packet filter. */
#ifndef RT_SHAPES_SPHERE_H
#define RT_SHAPES_SPHERE_H
#include <math.h>
#include "rt/ray.h"
#include "core/alloc.h"
#include "shapes/direction_scale.h"
/* The two roots t0 <= t1 of |S + c t|² = 1, or 0 when the ray misses (or is
 * degenerate).  The numerics of rt_sphere_hit. */
RT_INTERNAL int rt__sphere_roots(const rt_ray *ray, double *t0, double *t1);

/* Within this band around tangency, 1 − l·l would be dominated by the rounding
 * of l·l (up to ~1.5 ulp of 1, amplified by 1/|1 − l·l|), so it is factored as
 * (1 − |l|)(1 + |l|), exact when l is (an axis-aligned grazing ray).  Outside
 * it the amplification is at most 4×, i.e. ≤ 3 ulps of 1 − l·l, and since
 * |S|² − 1 ≥ 1/2 away from the surface (|b| ≥ √a·0.86 when the origin is
 * outside) at most ~1.5 ulps reach the roots; inside the sphere 1 − l·l ≥ 1/2
 * always.  0.5 and 0.125 gave the same max ulps on every oracle family.
 * Used where l can be exact: directions with a zero component. */
#define RT_SPHERE_TANGENT_BAND 0.25

/* A bound on the rounding error of the textbook discriminant b² − a(|S|² − 1),
 * in units of DBL_EPSILON · a(|S|² + 1): the dot products a, S·c and S·S are
 * each within 3u of their (absolute) value, u = DBL_EPSILON/2, and |b|² <= a|S|²
 * (Cauchy–Schwarz), so the computed value is within ~16u · a(|S|² + 1) of the
 * exact a(1 − |l|²); 16 ε leaves a factor 2 for the second-order terms.  With
 * a >= DBL_MIN the bound is also above any underflow.  Below −bound the ray
 * surely misses, decided before any division or square root. */
#define RT_SPHERE_SURE_MISS_EPS 16

/* Within this band around tangency (|disc| < band · a) the common path uses
 * the l-form 1 − l·l instead of a − |S × c|², which there carries the
 * roundings of |c|² and of the products in S × c (at the scale |S| |c|)
 * amplified by up to 1/band in disc (~1/√band in the roots).  Measured on the
 * oracle: 1/16 and 1/64 give the l-form's max ulps on every family, 1/256
 * does not (scale 4.1, far 4.2 ulps, as with no band at all). */
#define RT_SPHERE_CROSS_BAND 0.0625

/* For n rays given as arrays (start o[axis][i], direction d[axis][i]) and a
 * sphere placed by a similarity (generic ray ((o − t)·k, d·k), formed as
 * rt__object_generic_ray forms it): test[i] = 0 for every ray that
 * rt__sphere_roots surely reports as a miss, found by the very operations of
 * its common path, so the verdict is the same bit for bit; test[i] = 1
 * for the others.  A loop the compiler vectorizes (src/core/vector.h): the
 * packet leaf's filter (whose caller is built for vectors, see
 * src/core/vector.h). */
static inline void rt__sphere_sure_misses(int n, const double *const o[3],
                                          const double *const d[3], const double t[3],
                                          double k, double *test)
{
    const double *ox = o[0], *oy = o[1], *oz = o[2], *dx = d[0], *dy = d[1], *dz = d[2];
    const double tx = t[0], ty = t[1], tz = t[2];
    int i;
    for (i = 0; i < n; i++) {
        /* sphere_roots_fast: S, c, a, S × c and a − |S × c|², operation by
         * operation (rt_vec3_dot, rt_vec3_cross); it returns 0 exactly when
         * a is in range, no component of c is 0, the l-form band is not
         * entered and disc is negative but not −∞.  Each condition is a
         * select of doubles, not a branch (gcc 12 vectorizes these only
         * when the selected values are doubles too). */
        double sx = (ox[i] - tx) * k, sy = (oy[i] - ty) * k, sz = (oz[i] - tz) * k;
        double cx = dx[i] * k, cy = dy[i] * k, cz = dz[i] * k;
        double a = cx * cx + cy * cy + cz * cz;
        double wx = sy * cz - sz * cy, wy = sz * cx - sx * cz, wz = sx * cy - sy * cx;
        double disc = a - (wx * wx + wy * wy + wz * wz);
        double keep = 0;
        keep = a >= RT_DIR_NORM2_MIN ? keep : 1;
        keep = a <= RT_DIR_NORM2_MAX ? keep : 1;
        keep = cx != 0 ? keep : 1;
        keep = cy != 0 ? keep : 1;
        keep = cz != 0 ? keep : 1;
        keep = disc < 0 ? keep : 1;
        keep = fabs(disc) >= RT_SPHERE_CROSS_BAND * a ? keep : 1;
        keep = disc != -HUGE_VAL ? keep : 1;
        test[i] = keep;
    }
}
#endif
