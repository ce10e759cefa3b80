/* The generic unit sphere x² + y² + z² = 1. */
#include <float.h>
#include "rt/shapes.h"
#include "shapes/sphere.h"
#include "shapes/direction_scale.h"

/* The rare cases (degenerate or out-of-range direction, overflow, the exact
 * centre-tangent point) go to one out-of-line routine, and directions with a
 * zero component to another: kept out of the common path, they cost it no
 * register spills.  The common path itself is inlined into both callers
 * (gcc stops doing so by itself once it has two). */
#if defined(__GNUC__)
#  define RT_SPHERE_COLD __attribute__((noinline, cold))
#  define RT_SPHERE_NOINLINE __attribute__((noinline))
#  define RT_SPHERE_INLINE __attribute__((always_inline)) inline
#else
#  define RT_SPHERE_COLD
#  define RT_SPHERE_NOINLINE
#  define RT_SPHERE_INLINE inline
#endif

/* S·S − 1 to a few ulps of the result even when S lies near the sphere and
 * the difference cancels.  Each component is split (Veltkamp) into a 26-bit
 * hi, whose square is exact and summed with TwoSum, and a low part whose
 * contribution (hi + x)·lo = x² − hi² is ~2^-26 of x², so its roundings are
 * ~2^-79 of the result's scale.  No fma: on baseline x86-64 that is a libm
 * call, which would make the common path spill.  Valid for |S|² < 2 (the
 * only use: |S|² − 1 within RT_SPHERE_NEAR_SURFACE of 0). */
static double norm2_minus_one_accurate(rt_vec3 S)
{
    const double x[3] = {S.x, S.y, S.z};
    double low = 0, e = 0, s = -1.0;
    int i;
    for (i = 0; i < 3; i++) {
        double t = (0x1p27 + 1.0) * x[i];       /* Veltkamp split: x = hi + lo */
        double hi = t - (t - x[i]);
        double lo = x[i] - hi;
        double p = hi * hi;                      /* exact: 26-bit hi */
        double u = s + p, z = u - s;             /* TwoSum(s, p) */
        e += (s - (u - z)) + (p - z);
        s = u;
        low += (hi + x[i]) * lo;                 /* x² − hi², to 2^-50 of it */
    }
    return s + (e + low);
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
 * sphere_roots_fast below is the common case, with a division-free
 * discriminant away from tangency.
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
 * The common case: 1 when the roots are in *t0 <= *t1, 0 for a miss, −2 for
 * a direction with a zero component (sphere_roots_axis), −1 when
 * sphere_roots_general must decide (a not a normal double, |S|² − 1 or
 * |S × c|² overflowing, q = 0).
 *
 * The discriminant a(1 − |l|²) = a − |S × c|² (|S × c| = |l| |c|) needs no
 * division, so it is ready ~25 cycles before the l-form's (division for k,
 * then l, then l·l), and the textbook's b² − ac would cancel.  Near tangency
 * it carries the roundings of both |c|² and of the products in S × c (at
 * the scale |S| |c|), amplified by a/disc: within RT_SPHERE_CROSS_BAND of
 * tangency the l-form takes over.  No component of c is 0 here, so no
 * component of l is exact and 1 − l·l needs no factoring.  b and |S|² − 1
 * are formed after the miss exit: fewer live registers before it (measured
 * ~0.7 ns per call).  The roots are taken by the sign of b, without a swap.
 */
static RT_SPHERE_INLINE int sphere_roots_fast(const rt_ray *ray, double *t0_out, double *t1_out)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double a, b, cc, disc, fb, q, u, v, lo, hi;
    rt_vec3 w;
    int neg;

    a = rt_vec3_dot(c, c);
    if (!(a >= RT_DIR_NORM2_MIN && a <= RT_DIR_NORM2_MAX))
        return -1;
    if (c.x == 0 || c.y == 0 || c.z == 0)
        return -2;                     /* l can be exact: sphere_roots_axis */
    w = rt_vec3_cross(S, c);
    disc = a - rt_vec3_dot(w, w);
    if (fabs(disc) < RT_SPHERE_CROSS_BAND * a) {
        double k = -rt_vec3_dot(S, c) / a;   /* time of closest approach */
        rt_vec3 l = rt_vec3_add_scaled(S, c, k);
        disc = (1.0 - rt_vec3_dot(l, l)) * a;
    }
    if (!(disc >= 0))                  /* a miss (or NaN), or |S × c|² overflowed */
        return disc == -HUGE_VAL ? -1 : 0;
    b = -rt_vec3_dot(S, c);
    cc = rt_vec3_dot(S, S) - 1.0;
    if (!(cc <= DBL_MAX))
        return -1;                     /* |S|² overflows */
    if (fabs(cc) < RT_SPHERE_NEAR_SURFACE)
        cc = norm2_minus_one_accurate(S);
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

/* A direction with a zero component: that component of l is S's, exactly,
 * so l can be exact (an axis-aligned grazing ray), and only the factored
 * 1 − |l|² keeps it so (one_minus_norm2).  Along an axis (two zero
 * components) l is S with that axis' component 0, exactly: no division;
 * and when l has one non-zero component, |l| is it: no square root.
 * The sure misses exit first, on the textbook discriminant.  1, 0 or −1 as
 * sphere_roots_fast. */
static int sphere_roots_axis(const rt_ray *ray, double *t0_out, double *t1_out)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double a = rt_vec3_dot(c, c);
    double b = -rt_vec3_dot(S, c);
    double cc = rt_vec3_dot(S, S) - 1.0;
    double disc, fb, q, u, v, lo, hi;
    rt_vec3 l;
    int neg;

    if (!(a >= RT_DIR_NORM2_MIN && a <= RT_DIR_NORM2_MAX))
        return -1;
    /* the sure misses exit before the square roots (overflow gives NaN or
     * an infinite bound: no exit) */
    if (b * b - a * cc < -(RT_SPHERE_SURE_MISS_EPS * DBL_EPSILON) * (a * (cc + 2.0)))
        return 0;
    if (c.x == 0 && c.y == 0)
        l = rt_vec3_make(S.x, S.y, 0.0);
    else if (c.x == 0 && c.z == 0)
        l = rt_vec3_make(S.x, 0.0, S.z);
    else if (c.y == 0 && c.z == 0)
        l = rt_vec3_make(0.0, S.y, S.z);
    else
        l = rt_vec3_add_scaled(S, c, b / a);   /* b/a: time of closest approach */
    if ((l.x == 0) + (l.y == 0) + (l.z == 0) >= 2) {
        /* |l| is its one non-zero component, exactly: no square root */
        double m = fabs(l.x + l.y + l.z);
        disc = (1.0 - m) * (1.0 + m) * a;
    } else {
        disc = one_minus_norm2(rt_vec3_dot(l, l)) * a;
    }
    if (!(disc >= 0))
        return 0;                      /* a miss (or NaN input) */
    if (!(cc <= DBL_MAX))
        return -1;                     /* |S|² overflows */
    if (fabs(cc) < RT_SPHERE_NEAR_SURFACE)
        cc = norm2_minus_one_accurate(S);
    fb = fabs(b);                      /* as in sphere_roots_fast */
    neg = b < 0;
    q = fb + sqrt(disc);
    if (q == 0)
        return -1;
    u = cc / q;
    v = q / a;
    if (neg) {
        lo = -v;
        hi = -u;
    } else {
        lo = u;
        hi = v;
    }
    if (lo > hi) {
        double tmp = lo; lo = hi; hi = tmp;
    }
    *t0_out = lo;
    *t1_out = hi;
    return 1;
}

int rt__sphere_roots(const rt_ray *ray, double *t0_out, double *t1_out)
{
    int st = sphere_roots_fast(ray, t0_out, t1_out);
    if (st == -2)
        st = sphere_roots_axis(ray, t0_out, t1_out);
    if (st < 0)
        return sphere_roots_general(ray, t0_out, t1_out);
    return st;
}

/* One hit record: the point in registers, stored as point and normal (gcc
 * pairs the stores; the old loop stored t, reloaded it and copied point.z
 * through memory: ~0.3 ns per call more). */
static void sphere_put_hit(rt_hitinfo *h, rt_vec3 S, rt_vec3 c, double t, int entering)
{
    double x = S.x + c.x * t, y = S.y + c.y * t, z = S.z + c.z * t;
    h->t = t;
    h->is_entering = entering;
    h->surface = 0;
    h->object = NULL;
    h->point.x = x;
    h->point.y = y;
    h->point.z = z;
    h->normal.x = x;
    h->normal.y = y;
    h->normal.z = z;
}

static int sphere_hits(const rt_ray *ray, double t0, double t1,
                       rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    const rt_vec3 S = ray->start, c = ray->dir;
    if (t0 > 0) {                      /* then t1 >= t0 > 0 too */
        sphere_put_hit(&hits[0], S, c, t0, 1);
        sphere_put_hit(&hits[1], S, c, t1, 0);
        return 2;
    }
    if (t1 > 0) {
        sphere_put_hit(&hits[0], S, c, t1, 0);
        return 1;
    }
    return 0;
}

static RT_SPHERE_COLD int sphere_hit_general(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    if (!sphere_roots_general(ray, &t0, &t1))
        return 0;
    return sphere_hits(ray, t0, t1, hits);
}

/* Out of line: the common path then has only its own registers to keep. */
static RT_SPHERE_NOINLINE int sphere_hit_axis(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    int st = sphere_roots_axis(ray, &t0, &t1);
    if (st < 0)
        return sphere_hit_general(ray, hits);
    if (st == 0)
        return 0;
    return sphere_hits(ray, t0, t1, hits);
}

int rt_sphere_hit(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    int st = sphere_roots_fast(ray, &t0, &t1);
    if (st == -2)
        return sphere_hit_axis(ray, hits);         /* tail calls: nothing live */
    if (st < 0)
        return sphere_hit_general(ray, hits);
    if (st == 0)
        return 0;
    return sphere_hits(ray, t0, t1, hits);
}
