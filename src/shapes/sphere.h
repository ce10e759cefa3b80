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

/* Below this, |S|² − 1 has cancelled at least one bit (S within a factor
 * √(3/2) of the surface: secondary rays, a close camera); it is then
 * recomputed accurately (norm2_minus_one_accurate in sphere.c). */
#define RT_SPHERE_NEAR_SURFACE 0.5

/* The roots of n rays given as arrays (start o[axis][i], direction
 * d[axis][i]) with a sphere placed by a similarity (generic ray
 * ((o − t)·k, d·k), formed as rt__object_generic_ray forms it), by the
 * operations of rt__sphere_roots' common path, lane by lane (a loop the
 * compiler vectorizes where its caller is built for vectors,
 * src/core/vector.h):
 * state[i] = 0 for a miss, 1 for roots t0[i] <= t1[i] (the very doubles
 * rt__sphere_roots gives), 2 where rt__sphere_roots takes another path (a
 * zero direction component, the l-form band, S near the surface, overflow):
 * those rays need rt__sphere_roots itself.  Every lane takes the square
 * root and the divisions, as selects must (a miss's lane raises "invalid";
 * rt makes no promise about floating-point flags).  The outputs are
 * restrict: with three of them gcc 12 exceeds its alias checks. */
/* One lane of rt__sphere_packet_roots: the generic start s and direction
 * c of a ray, cc = |s|² − 1 as the loop forms it; the state and roots as
 * there.  Inline, so that each loop below vectorizes it (returned by
 * value: through pointers the loops' restrict outputs would be lost). */
typedef struct rt__sphere_lane {
    double state, t0, t1;
} rt__sphere_lane;

static inline rt__sphere_lane rt__sphere_lane_roots(double sx, double sy, double sz, double cc,
                                                    double cx, double cy, double cz)
{
    rt__sphere_lane r;
    /* sphere_roots_fast, operation by operation */
    double a = cx * cx + cy * cy + cz * cz;
    double wx = sy * cz - sz * cy, wy = sz * cx - sx * cz, wz = sx * cy - sy * cx;
    double disc = a - (wx * wx + wy * wy + wz * wz);
    double b = -(sx * cx + sy * cy + sz * cz);
    double st = 1, ms, fb, q, u, v, lo, hi, lo2;
    st = a >= RT_DIR_NORM2_MIN ? st : 2;
    st = a <= RT_DIR_NORM2_MAX ? st : 2;
    st = cx != 0 ? st : 2;
    st = cy != 0 ? st : 2;
    st = cz != 0 ? st : 2;
    st = fabs(disc) < RT_SPHERE_CROSS_BAND * a ? 2 : st;
    st = disc == -HUGE_VAL ? 2 : st;
    ms = disc >= 0 ? st : 0;                   /* the miss exit */
    st = st == 1 ? ms : st;
    ms = cc <= DBL_MAX ? st : 2;
    ms = fabs(cc) < RT_SPHERE_NEAR_SURFACE ? 2 : ms;
    st = st == 1 ? ms : st;
    fb = fabs(b);
    q = fb + sqrt(disc);
    ms = q == 0 ? 2 : st;
    st = st == 1 ? ms : st;
    u = cc / q;
    v = q / a;
    lo = b < 0 ? -v : u;                       /* by the sign of b */
    hi = b < 0 ? -u : v;
    lo2 = lo > hi ? hi : lo;                   /* only by rounding at tangency */
    hi = lo > hi ? lo : hi;
    r.state = st;
    r.t0 = lo2;
    r.t1 = hi;
    return r;
}

static inline void rt__sphere_packet_roots(int n, const double *const o[3],
                                           const double *const d[3], const double t[3],
                                           double k, double *restrict state,
                                           double *restrict t0, double *restrict t1)
{
    const double *ox = o[0], *oy = o[1], *oz = o[2], *dx = d[0], *dy = d[1], *dz = d[2];
    const double tx = t[0], ty = t[1], tz = t[2];
    int i;
    for (i = 0; i < n; i++) {
        double sx = (ox[i] - tx) * k, sy = (oy[i] - ty) * k, sz = (oz[i] - tz) * k;
        double cc = (sx * sx + sy * sy + sz * sz) - 1.0;
        rt__sphere_lane l = rt__sphere_lane_roots(sx, sy, sz, cc, dx[i] * k, dy[i] * k,
                                                  dz[i] * k);
        state[i] = l.state;
        t0[i] = l.t0;
        t1[i] = l.t1;
    }
}

/* rt__sphere_packet_roots for rays that all start at one point o: the
 * generic start s = (o − t)·k and |s|² − 1 are then the same for every
 * lane, formed once by the caller as the loop above forms them
 * (rt__sphere_generic_start). */
static inline void rt__sphere_packet_roots_one(int n, const double s[3], double cc,
                                               const double *const d[3], double k,
                                               double *restrict state, double *restrict t0,
                                               double *restrict t1)
{
    const double *dx = d[0], *dy = d[1], *dz = d[2];
    const double sx = s[0], sy = s[1], sz = s[2];
    int i;
    for (i = 0; i < n; i++) {
        rt__sphere_lane l = rt__sphere_lane_roots(sx, sy, sz, cc, dx[i] * k, dy[i] * k,
                                                  dz[i] * k);
        state[i] = l.state;
        t0[i] = l.t0;
        t1[i] = l.t1;
    }
}

/* s = (o − t)·k and returns |s|² − 1, as rt__sphere_packet_roots forms them. */
static inline double rt__sphere_generic_start(const double o[3], const double t[3], double k,
                                              double s[3])
{
    s[0] = (o[0] - t[0]) * k;
    s[1] = (o[1] - t[1]) * k;
    s[2] = (o[2] - t[2]) * k;
    return (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) - 1.0;
}
#endif
