/* The generic torus (x² + y² + z² + 1 − r²)² = 4 (x² + y²): axis z, major
 * radius 1, tube radius r.  The method and its measured accuracy and cost are
 * in docs/numerics-torus.md; in short:
 *
 *  1. Normalise the direction, d = c / |c| (a hit at unit-speed time τ is at
 *     t = τ / |c|), and move the origin to P0, the point of the line closest
 *     to the torus centre (POV-Ray's trick: a far camera no longer matters).
 *     With u = τ − τ0 the quartic is *depressed*, because P0 ⟂ d:
 *         F(u) = u⁴ + p u² + q u + s,   |u| <= 1 + r inside the bounding sphere.
 *  2. Cull: the bounding sphere |p| <= 1 + r, the slab |z| <= r and t > 0
 *     give the only u-interval [lo, hi] where a root can lie.
 *  3. Isolate (Yuksel, HPG 2022): the roots of F'' (closed form, ±sqrt(−p/6))
 *     split [lo, hi] into pieces where F' is monotonic; F' has at most one
 *     root per piece (safeguarded Newton).  The critical points of F split
 *     [lo, hi] into pieces where F is monotonic: one root per sign change.
 *  4. Signs are taken from F only when |F| exceeds its rounding-error bound;
 *     otherwise from the tube function G = (ρ − 1)² + z² − r² (ρ² = x² + y²),
 *     which has the same sign as F (F = G·H with H = (ρ + 1)² + z² − r² > 0)
 *     but is accurate to ~r·ulp instead of ~ulp: it decides near-tangent rays
 *     on thin tori, where F's value drowns in its own rounding.
 *  5. Refine each bracketed root by safeguarded Newton on F, then polish it by
 *     one Newton step on G along the *original* ray S + c t (G's zero is
 *     accurate in position to ~ulp for every r; F's only to ~ulp / r).
 *
 * Only sign changes are reported, so the hits alternate entering/exiting by
 * construction, starting from whether S is inside the tube.
 */
#include <float.h>
#include "rt/shapes.h"

/* ---- tolerances: the only ones in this file --------------------------------
 * In the shifted unit-speed parameter u every candidate point lies in the
 * bounding sphere (|p| <= 2) with |u| <= 2, so positions and u carry absolute
 * rounding errors of a few ulps of 1.
 *
 * TORUS_SLACK widens the culling intervals so that rounding never cuts off a
 * root lying on an interval end.  Beyond the exact ends F > 0, so widening
 * can add no root and the ends keep the sign "outside". */
#define TORUS_SLACK (16.0 * DBL_EPSILON)
/* Newton (on F' and on F) stops once a step moves u by no more than this:
 * a few ulps of |u| <= 2; with quadratic convergence the next step would
 * change nothing, beyond that the iterates only jitter in rounding noise. */
#define TORUS_STEP_TOL (4.0 * DBL_EPSILON)
/* Rounding-error bound of F(u) evaluated by Horner from rounded
 * coefficients, per unit of the sum of the magnitudes of its terms: eight
 * roundings in Horner, a few in forming p, q, s, times a margin of two. */
#define TORUS_EVAL_ERR (16.0 * DBL_EPSILON)
/* Backstop on the Newton/bisection iterations.  Bisection alone would shrink
 * a bracket of length <= 4 below TORUS_STEP_TOL in 54 steps. */
#define TORUS_MAX_ITER 64

/* The depressed quartic in u and what is needed to evaluate G on the same
 * line P0 + d u. */
typedef struct torus_line {
    double p, q, s;          /* F(u) = u⁴ + p u² + q u + s                */
    double pm, qm, sm;       /* magnitudes of p, q, s for the error bound */
    rt_vec3 P0, d;
    double r;
} torus_line;

/* G = (ρ − 1)² + z² − r²: the tube's implicit function. */
static double tube_g(double x, double y, double z, double r)
{
    double rho = sqrt(x * x + y * y);
    return (rho - 1.0) * (rho - 1.0) + (z - r) * (z + r);
}

static double quartic(const torus_line *L, double u, double *df, double *eb)
{
    double u2 = u * u, au = fabs(u);
    *df = (4.0 * u2 + 2.0 * L->p) * u + L->q;
    *eb = TORUS_EVAL_ERR * ((u2 + L->pm) * u2 + L->qm * au + L->sm);
    return (u2 + L->p) * u2 + (L->q * u + L->s);
}

/* Sign of the torus function at P0 + d u (+1 outside, −1 inside, 0 on). */
static int sign_at(const torus_line *L, double u, double *f)
{
    double df, eb;
    double g;
    *f = quartic(L, u, &df, &eb);
    if (*f > eb)
        return 1;
    if (*f < -eb)
        return -1;
    g = tube_g(L->P0.x + L->d.x * u, L->P0.y + L->d.y * u,
               L->P0.z + L->d.z * u, L->r);
    return g > 0 ? 1 : g < 0 ? -1 : 0;
}

/* The root of F'(u) = 4u³ + 2pu + q in [a, b], F'(a) of sign sa; fa, fb the
 * values of F' there.  An end that is a root of F'' (crit_a, crit_b) gives the
 * first guess from F''s local quadratic model, as in root_refine below. */
static double crit_refine(const torus_line *L, double a, double b, int sa,
                          double fa, double fb, int crit_a, int crit_b)
{
    double x = 0.5 * (a + b);
    if (crit_a && (!crit_b || fabs(fa) <= fabs(fb))) {
        double w = -2.0 * fa / (24.0 * a);
        if (w > 0.0)
            x = a + sqrt(w);
    } else if (crit_b) {
        double w = -2.0 * fb / (24.0 * b);
        if (w > 0.0)
            x = b - sqrt(w);
    }
    if (!(x > a && x < b))
        x = a + (b - a) * (fa / (fa - fb));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    for (int it = 0; it < TORUS_MAX_ITER; it++) {
        double x2 = x * x;
        double f = (4.0 * x2 + 2.0 * L->p) * x + L->q;
        double df = 12.0 * x2 + 2.0 * L->p;
        double xn;
        if (f == 0.0)
            return x;
        if ((f > 0) == (sa > 0)) a = x; else b = x;
        xn = x - f / df;
        if (!(xn > a && xn < b))
            xn = 0.5 * (a + b);
        if (fabs(xn - x) <= TORUS_STEP_TOL)
            return xn;
        x = xn;
    }
    return x;
}

/* The root of F in [a, b] where the torus function has sign sa at a and −sa
 * at b; fa, fb the computed F there.  `crit_a`/`crit_b` say whether the end
 * is a critical point of F (F' = 0): from such an end the first guess is the
 * root of F's local quadratic model F(e) + F''(e) (x − e)² / 2, which is very
 * good on thin tori (F ≈ 4 G near the tube and G is nearly quadratic there)
 * and fine elsewhere; otherwise regula falsi; the midpoint as a last resort. */
static double root_refine(const torus_line *L, double a, double b, int sa,
                          double fa, double fb, int crit_a, int crit_b)
{
    double x = a + (b - a) * (fa / (fa - fb));
    if (crit_a && (!crit_b || fabs(fa) <= fabs(fb))) {
        double w = -2.0 * fa / (12.0 * a * a + 2.0 * L->p);
        if (w > 0.0)
            x = a + sqrt(w);
    } else if (crit_b) {
        double w = -2.0 * fb / (12.0 * b * b + 2.0 * L->p);
        if (w > 0.0)
            x = b - sqrt(w);
    }
    if (!(x > a && x < b))
        x = a + (b - a) * (fa / (fa - fb));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    for (int it = 0; it < TORUS_MAX_ITER; it++) {
        double df, eb, xn;
        double f = quartic(L, x, &df, &eb);
        if (fabs(f) <= eb)      /* in F's rounding noise: G polishes later */
            return x;
        if ((f > 0) == (sa > 0)) a = x; else b = x;
        xn = x - f / df;
        if (!(xn > a && xn < b))
            xn = 0.5 * (a + b);
        if (fabs(xn - x) <= TORUS_STEP_TOL)
            return xn;
        x = xn;
    }
    return x;
}

int rt_torus_hit(double r, const rt_ray *ray, rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
    const rt_vec3 S = ray->start, c = ray->dir;
    torus_line L;
    rt_vec3 d, P0;
    double m, len, inv, cl, t0, e, D2, D, R, h, lo, hi, u_start;
    double A, B, C, rhoc, q0, G0;
    double pts[6], val[6];
    int sgn[6], np, n = 0, lo_is_start = 0;

    if (!(r > 0.0 && r < 1.0))
        return 0;
    if (!rt_vec3_is_finite(S) || !rt_vec3_is_finite(c))
        return 0;

    /* 1. unit direction (scaled first so that |c|² cannot overflow) */
    m = fmax(fabs(c.x), fmax(fabs(c.y), fabs(c.z)));
    if (!(m > 0.0))
        return 0;
    d = rt_vec3_make(c.x / m, c.y / m, c.z / m);
    len = rt_vec3_length(d);              /* in [1, sqrt 3] */
    cl = m * len;                         /* |c| */
    inv = 1.0 / len;
    d = rt_vec3_scale(d, inv);
    /* closest approach to the centre, one correction step for P0 ⟂ d */
    t0 = -rt_vec3_dot(S, d);
    P0 = rt_vec3_add_scaled(S, d, t0);
    e = rt_vec3_dot(P0, d);
    P0 = rt_vec3_add_scaled(P0, d, -e);
    t0 -= e;

    /* 2. culling: bounding sphere, t > 0, slab */
    D2 = rt_vec3_dot(P0, P0);
    D = sqrt(D2);
    R = 1.0 + r;
    if (D > R + TORUS_SLACK)
        return 0;
    h = sqrt(fmax(0.0, (R - D) * (R + D))) + TORUS_SLACK;
    lo = -h;
    hi = h;
    u_start = -t0;                        /* u at t = 0 */
    if (u_start >= lo) {
        lo = u_start;
        lo_is_start = 1;
    }
    if (d.z != 0.0) {
        double za = (-(r + TORUS_SLACK) - P0.z) / d.z;
        double zb = ((r + TORUS_SLACK) - P0.z) / d.z;
        if (za > zb) { double tmp = za; za = zb; zb = tmp; }
        if (za > lo) { lo = za; lo_is_start = 0; }
        if (zb < hi) hi = zb;
    } else if (fabs(P0.z) > r + TORUS_SLACK) {
        return 0;
    }
    if (!(lo < hi))
        return 0;

    /* the depressed quartic: |P0 + d u|² = u² + D2, ρ² = A u² + 2B u + C */
    A = d.x * d.x + d.y * d.y;
    B = P0.x * d.x + P0.y * d.y;
    C = P0.x * P0.x + P0.y * P0.y;
    rhoc = sqrt(C);
    q0 = D2 + (1.0 - r) * (1.0 + r);
    /* s = F(0) = q0² − 4C, formed as G(P0)·H(P0) to avoid the cancellation */
    G0 = (rhoc - 1.0) * (rhoc - 1.0) + (P0.z - r) * (P0.z + r);
    L.p = 2.0 * q0 - 4.0 * A;
    L.q = -8.0 * B;
    L.s = G0 * (q0 + 2.0 * rhoc);
    L.pm = 2.0 * q0 + 4.0 * A;
    L.qm = fabs(L.q);
    L.sm = fabs(L.s) + 4.0 * (q0 * q0 + 4.0 * C) * DBL_EPSILON;
    L.P0 = P0;
    L.d = d;
    L.r = r;

    /* 3a. critical points of F: roots of F' between the roots of F'' */
    np = 0;
    pts[np++] = lo;
    {
        double cp[4], cv[4];
        int nc = 0;
        cp[nc++] = lo;
        if (L.p < 0.0) {
            double mm = sqrt(-L.p / 6.0);
            if (-mm > lo && -mm < hi) cp[nc++] = -mm;
            if (mm > lo && mm < hi) cp[nc++] = mm;
        }
        cp[nc++] = hi;
        for (int i = 0; i < nc; i++)
            cv[i] = (4.0 * cp[i] * cp[i] + 2.0 * L.p) * cp[i] + L.q;
        for (int i = 0; i + 1 < nc; i++) {
            if (cv[i] == 0.0 && i > 0)
                pts[np++] = cp[i];
            else if ((cv[i] < 0.0 && cv[i + 1] > 0.0) ||
                     (cv[i] > 0.0 && cv[i + 1] < 0.0))
                pts[np++] = crit_refine(&L, cp[i], cp[i + 1],
                                        cv[i] > 0.0 ? 1 : -1, cv[i], cv[i + 1],
                                        i > 0, i + 1 < nc - 1);
        }
    }
    pts[np++] = hi;

    /* 3b. signs at the points.  The ends of [lo, hi] are outside the torus,
     * except lo when it is the ray's start: then ask G at S itself. */
    for (int i = 1; i < np - 1; i++)
        sgn[i] = sign_at(&L, pts[i], &val[i]);
    {
        double df, eb;
        val[0] = quartic(&L, pts[0], &df, &eb);
        val[np - 1] = quartic(&L, pts[np - 1], &df, &eb);
    }
    sgn[np - 1] = 1;
    if (lo_is_start) {
        double gs = tube_g(S.x, S.y, S.z, r);
        if (gs == 0.0) {                  /* on the surface: look ahead */
            double rho = sqrt(S.x * S.x + S.y * S.y);
            gs = rho > 0 ? (1.0 - 1.0 / rho) * (S.x * c.x + S.y * c.y) + S.z * c.z
                         : 0.0;
        }
        sgn[0] = gs < 0 ? -1 : 1;
    } else {
        sgn[0] = 1;
    }

    /* 4. one root per sign change between consecutive non-zero points */
    {
        int last = 0;
        for (int i = 1; i < np && n < RT_TORUS_MAX_HITS; i++) {
            double u, t, ta, tb;
            if (sgn[i] == 0 || sgn[i] == sgn[last]) {
                if (sgn[i] != 0)
                    last = i;
                continue;
            }
            u = root_refine(&L, pts[last], pts[i], sgn[last], val[last], val[i],
                            last > 0, i < np - 1);
            /* 5. polish on G along the original ray */
            t = (t0 + u) / cl;
            ta = (t0 + pts[last]) / cl;
            tb = (t0 + pts[i]) / cl;
            {
                double x = S.x + c.x * t, y = S.y + c.y * t, z = S.z + c.z * t;
                double rho = sqrt(x * x + y * y);
                if (rho > 0.0) {
                    double k = 1.0 - 1.0 / rho;
                    double g = (rho - 1.0) * (rho - 1.0) + (z - r) * (z + r);
                    double dg = 2.0 * (k * (x * c.x + y * c.y) + z * c.z);
                    double tn = t - g / dg;
                    if (tn >= ta && tn <= tb)
                        t = tn;
                }
            }
            if (t > 0.0) {
                rt_hitinfo *hp = &hits[n++];
                rt_vec3 pt = rt_ray_at(ray, t);
                double rho = sqrt(pt.x * pt.x + pt.y * pt.y);
                double k = 1.0 - 1.0 / rho;
                hp->t = t;
                hp->is_entering = sgn[i] < 0;
                hp->surface = 0;
                hp->object = NULL;
                hp->point = pt;
                hp->normal = rt_vec3_make(k * pt.x, k * pt.y, pt.z);
            }
            last = i;
        }
    }
    return n;
}
