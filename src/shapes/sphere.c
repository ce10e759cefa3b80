/* The generic unit sphere x² + y² + z² = 1. */
#include <float.h>
#include "rt/shapes.h"
#include "shapes/sphere.h"
#include "shapes/direction_scale.h"

/* The rare cases (degenerate or out-of-range direction, origin near the
 * surface, overflow, the exact centre-tangent point) go to one out-of-line
 * routine: kept out of the common path, they cost it no register spills. */
#if defined(__GNUC__)
#  define RT_SPHERE_COLD __attribute__((noinline, cold))
#else
#  define RT_SPHERE_COLD
#endif

/* Below this, |S|² − 1 has cancelled at least one bit (S within a factor
 * √(3/2) of the surface: secondary rays, a close camera); it is then
 * recomputed exactly (norm2_minus_one_accurate). */
#define RT_SPHERE_NEAR_SURFACE 0.5

/* Within this band around tangency, 1 − l·l would be dominated by the rounding
 * of l·l (up to ~1.5 ulp of 1, amplified by 1/|1 − l·l|), so it is factored as
 * (1 − |l|)(1 + |l|), exact when l is (an axis-aligned grazing ray).  Outside
 * it the amplification is at most 4×, i.e. ≤ 3 ulps of 1 − l·l, and since
 * |S|² − 1 ≥ 1/2 on the common path (|b| ≥ √a·0.86 when the origin is
 * outside) at most ~1.5 ulps reach the roots; inside the sphere 1 − l·l ≥ 1/2
 * always.  0.5 and 0.125 gave the same max ulps on every oracle family. */
#define RT_SPHERE_TANGENT_BAND 0.25

/* A bound on the rounding error of the textbook discriminant b² − a(|S|² − 1),
 * in units of DBL_EPSILON · a(|S|² + 1): the dot products a, S·c and S·S are
 * each within 3u of their (absolute) value, u = DBL_EPSILON/2, and |b|² <= a|S|²
 * (Cauchy–Schwarz), so the computed value is within ~16u · a(|S|² + 1) of the
 * exact a(1 − |l|²); 16 ε leaves a factor 2 for the second-order terms.  With
 * a >= DBL_MIN the bound is also above any underflow.  Below −bound the ray
 * surely misses, decided before any division or square root. */
#define RT_SPHERE_SURE_MISS_EPS 16

/* S·S − 1 to a few ulps of the result even when S lies near the sphere and
 * the difference cancels: the products are split exactly with fma and the
 * sum is compensated (Ogita–Rump–Oishi Dot2).  Used only in that case. */
static double norm2_minus_one_accurate(rt_vec3 S)
{
    double p[3] = {S.x * S.x, S.y * S.y, S.z * S.z};
    double e = fma(S.x, S.x, -p[0]) + fma(S.y, S.y, -p[1]) + fma(S.z, S.z, -p[2]);
    double s = -1.0;
    int i;
    for (i = 0; i < 3; i++) {       /* TwoSum(s, p[i]) */
        double t = s + p[i], z = t - s;
        e += (s - (t - z)) + (p[i] - z);
        s = t;
    }
    return s + e;
}

/* 1 − |l|² for the perpendicular offset l (ll = l·l): near tangency the
 * subtraction would keep only the rounding of l·l, so there it is factored as
 * (1 − |l|)(1 + |l|), exact when l is. */
static double one_minus_norm2(double ll)
{
    double d = 1.0 - ll;
    if (fabs(d) < RT_SPHERE_TANGENT_BAND) {
        double len_l = sqrt(ll);
        d = (1.0 - len_l) * (1.0 + len_l);
    }
    return d;
}

/*
 * The textbook solves a t² + 2b t + c = 0 with the discriminant b² − ac, which
 * cancels catastrophically for far origins (b² ≈ ac) and for grazing rays.
 * Here (Haines et al., Ray Tracing Gems ch. 7) the discriminant comes from the
 * ray's perpendicular offset l from the centre: disc = a (1 − |l|²), with
 * 1 − |l|² factored near tangency (one_minus_norm2); the two roots are then
 * c/q and q/a (no cancellation).  This handles every ray whose a is a
 * normal double (sphere_roots_general scales the others to it);
 * sphere_roots_fast below is the same arithmetic for the common case.
 */
static int sphere_roots_normal_a(const rt_ray *ray, double *t0_out, double *t1_out)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double a = rt_vec3_dot(c, c);
    double b, k, disc, q, t0, t1, cc;
    rt_vec3 l;

    if (!(a > 0) || !isfinite(a))
        return 0;
    b = -rt_vec3_dot(S, c);            /* the textbook's −b            */
    k = b / a;                         /* time of closest approach     */
    l = rt_vec3_add_scaled(S, c, k);   /* perpendicular offset         */
    disc = one_minus_norm2(rt_vec3_dot(l, l)) * a;
    if (!(disc >= 0) || !isfinite(disc))
        return 0;
    cc = rt_vec3_dot(S, S) - 1.0;
    if (!isfinite(cc))
        return 0;                      /* |S|² overflows: beyond double range */
    /* near the surface the subtraction has cancelled bits away: redo it exactly */
    if (fabs(cc) < RT_SPHERE_NEAR_SURFACE)
        cc = norm2_minus_one_accurate(S);
    q = b + (b >= 0 ? sqrt(disc) : -sqrt(disc));
    if (q == 0) {                      /* S at the centre-tangent point: b = disc = 0 */
        t0 = t1 = 0;
    } else {
        t0 = cc / q;
        t1 = q / a;
    }
    if (t0 > t1) { double tmp = t0; t0 = t1; t1 = tmp; }
    *t0_out = t0;
    *t1_out = t1;
    return 1;
}

/* The complete routine for any direction: one far from unit length (see
 * direction_scale.h; it also covers a = |c|² not a normal double) is
 * scaled by a power of two first.  Roots beyond the double range are no
 * hits. */
static RT_SPHERE_COLD int sphere_roots_general(const rt_ray *ray, double *t0_out, double *t1_out)
{
    double t0, t1;
    rt_ray scaled;
    int e;
    if (!rt__direction_rescale(ray, &scaled, &e))
        return sphere_roots_normal_a(ray, t0_out, t1_out);
    if (!sphere_roots_normal_a(&scaled, &t0, &t1))
        return 0;
    t0 = ldexp(t0, e);
    t1 = ldexp(t1, e);
    if (!isfinite(t0) || !isfinite(t1))
        return 0;
    *t0_out = t0;
    *t1_out = t1;
    return 1;
}

/*
 * The common case of the same computation: 1 when the roots are in *t0 <=
 * *t1, 0 for a miss, −1 when sphere_roots_general must decide (a not a
 * normal double, |S|² − 1 near 0 or overflowing, disc overflowing, q = 0).
 * Written for the latency chain and the branch predictor: one division before
 * the square root (k), the |S|² − 1 check after the miss exit, the roots by
 * the sign of b (ordered without a data-dependent swap).
 */
static int sphere_roots_fast(const rt_ray *ray, double *t0_out, double *t1_out)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double a = rt_vec3_dot(c, c);
    double b = -rt_vec3_dot(S, c);
    double cc = rt_vec3_dot(S, S) - 1.0;
    double k, disc, fb, q, u, v, lo, hi;
    rt_vec3 l;
    int neg;

    if (!(a >= RT_DIR_NORM2_MIN && a <= RT_DIR_NORM2_MAX))
        return -1;                     /* far from unit length: rescaled */
    /* the sure misses exit as early as the textbook's (overflow gives NaN or
     * an infinite bound: no exit) */
    if (b * b - a * cc < -(RT_SPHERE_SURE_MISS_EPS * DBL_EPSILON) * (a * (cc + 2.0)))
        return 0;
    k = b / a;
    l = rt_vec3_add_scaled(S, c, k);
    disc = one_minus_norm2(rt_vec3_dot(l, l)) * a;
    if (!(disc >= 0))
        return 0;                      /* a miss (or NaN input) */
    if (!(fabs(cc) >= RT_SPHERE_NEAR_SURFACE && cc <= DBL_MAX && disc <= DBL_MAX))
        return -1;
    /* |b| and its sign before the square root: nothing bitwise on b after it */
    fb = fabs(b);
    neg = b < 0;
    q = fb + sqrt(disc);               /* |b| + √disc: no cancellation */
    if (q == 0)
        return -1;
    u = cc / q;                        /* the root nearer 0 (up to sign) */
    v = q / a;
    if (neg) {                         /* roots (b ∓ √disc)/a = −v, −u */
        lo = -v;
        hi = -u;
    } else {
        lo = u;
        hi = v;
    }
    if (lo > hi) {                     /* only by rounding at tangency */
        double tmp = lo; lo = hi; hi = tmp;
    }
    *t0_out = lo;
    *t1_out = hi;
    return 1;
}

int rt__sphere_roots(const rt_ray *ray, double *t0_out, double *t1_out)
{
    int st = sphere_roots_fast(ray, t0_out, t1_out);
    if (st < 0)
        return sphere_roots_general(ray, t0_out, t1_out);
    return st;
}

static int sphere_hits(const rt_ray *ray, double t0, double t1,
                       rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    int n = 0;
    if (t0 > 0) {
        hits[n].t = t0;
        hits[n].is_entering = 1;
        n++;
    }
    if (t1 > 0) {
        hits[n].t = t1;
        hits[n].is_entering = 0;
        n++;
    }
    for (int i = 0; i < n; i++) {
        hits[i].surface = 0;
        hits[i].object = NULL;
        hits[i].point = rt_ray_at(ray, hits[i].t);
        hits[i].normal = hits[i].point;
    }
    return n;
}

static RT_SPHERE_COLD int sphere_hit_general(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    if (!sphere_roots_general(ray, &t0, &t1))
        return 0;
    return sphere_hits(ray, t0, t1, hits);
}

int rt_sphere_hit(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    int st = sphere_roots_fast(ray, &t0, &t1);
    if (st < 0)
        return sphere_hit_general(ray, hits);   /* a tail call: nothing live */
    if (st == 0)
        return 0;
    return sphere_hits(ray, t0, t1, hits);
}
