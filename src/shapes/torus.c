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
 *     give the only u-interval [lo, hi] where a root can lie; a segment
 *     that stays inside the hole (ρ < 1 − r at both ends; ρ² is convex in
 *     u) has none.
 *  3. Isolate (Yuksel, HPG 2022): the roots of F'' (closed form, ±sqrt(−p/6))
 *     split [lo, hi] into pieces where F' is monotonic; F' has at most one
 *     root per piece (safeguarded Newton).  The critical points of F split
 *     [lo, hi] into pieces where F is monotonic: one root per sign change.
 *     F is convex or concave on each piece of F'', so the search for F's
 *     extremum there stops early at any point where F is surely on the far
 *     side of zero from the piece's ends: it already separates two roots.
 *  4. Signs are taken from F only when |F| exceeds its rounding-error bound;
 *     otherwise from the tube function G = (ρ − 1)² + z² − r² (ρ² = x² + y²),
 *     which has the same sign as F (F = G·H with H = (ρ + 1)² + z² − r² > 0)
 *     but is accurate to ~r·ulp instead of ~ulp: it decides near-tangent rays
 *     on thin tori, where F's value drowns in its own rounding.
 *  5. Refine each bracketed root by safeguarded Halley on F (first guess: the
 *     local quadratic or pure-quartic model at a bracket end; the brackets
 *     iterated in lock-step so that their chains overlap), or, when a bracket
 *     end is in F's noise, take the root of G's own quadratic model; then
 *     polish it by Newton along the *original* ray S + c t on the torus
 *     function evaluated in double-double (error-free transforms, to ~ε²
 *     absolute: its zero is accurate to ~ulp of t for every r, where the
 *     quartic in u gives only ~ulp / r), with a step to the root of the
 *     local quadratic model where a near-double root makes Newton unsafe.
 *
 * Only sign changes are reported, so the hits alternate entering/exiting by
 * construction, starting from whether S is inside the tube.
 */
#include <float.h>
#include "rt/shapes.h"
#include "core/vector.h"
#include "math/dd.h"

/* Copies of the routine chosen by the CPU at run time (where the toolchain
 * can build them: RT_VECTOR_CLONES_ON, core/vector.h): the polish's
 * double-double products take their error term from a hardware fma instead
 * of Dekker's split (~1/3 fewer operations per evaluation; the same exact
 * error term, so the same values bit for bit), and the copies use the wider
 * register file and three-operand instructions of their target.  Contraction
 * stays off in every copy (CMakeLists.txt), so every other operation rounds
 * as in the portable copy.  TORUS_FN: every function of the routine is
 * inlined into each copy, so that the copy's target and the constant `hw`
 * (1: hardware fma) reach all of it. */
#if defined(RT_VECTOR_CLONES_ON)
#  define TORUS_COPIES 1
#  define TORUS_FN static inline __attribute__((always_inline))
#else
#  define TORUS_COPIES 0
#  define TORUS_FN static
#endif

/* ---- tolerances: the only ones in this file --------------------------------
 * In the shifted unit-speed parameter u every candidate point lies in the
 * bounding sphere (|p| <= 2) with |u| <= 2, so positions and u carry absolute
 * rounding errors of a few ulps of 1.
 *
 * TORUS_SLACK widens the culling intervals so that rounding never cuts off a
 * root lying on an interval end.  Beyond the exact ends F > 0, so widening
 * can add no root and the ends keep the sign "outside". */
#define TORUS_SLACK (16.0 * DBL_EPSILON)
/* Halley's iteration on F' converges cubically: once a step is below this,
 * the next iterate is accurate to ~C·step³ and is returned without another
 * evaluation.  A critical point needs far less than full precision (an
 * error δ changes G there by only ~δ²); looser values (1e-2) lose
 * near-tangent roots on the oracle data. */
#define TORUS_STEP_STOP 1e-9
/* The same rule for the Halley iteration on a root of F, which is followed
 * by the third-order polish along the original ray: after a step below this
 * the iterate is within ~C·step³ (≲ 1e-9 C) of the root, and the polish
 * cubes that.  Measured on the oracle data: 1e-3 takes 10 % fewer Halley
 * steps than 1e-4 with the same results and 1.00-1.03 double-double
 * evaluations per root; 1e-2 needs more of those (up to 1.06). */
#define TORUS_ROOT_STOP 1e-3
/* Steps below this (a few ulps of |u| <= 2) end the iteration on G (used
 * near tangency, where convergence may be only linear); also how far inside
 * its bracket a root found at a bracket end is placed. */
#define TORUS_STEP_TOL (4.0 * DBL_EPSILON)
/* Rounding-error bound of F(u) evaluated by Horner from rounded
 * coefficients, per unit of the sum of the magnitudes of its terms: eight
 * roundings in Horner, a few in forming p, q, s, times a margin of two. */
#define TORUS_EVAL_ERR (16.0 * DBL_EPSILON)
/* Backstop on the iterations.  Every other step at worst bisects: 2 × 54
 * bisections shrink a bracket of length <= 4 below TORUS_STEP_TOL. */
#define TORUS_MAX_ITER 110
/* The polish along the original ray (step 5) stops once the error its
 * third-order step leaves (estimated from Chebyshev's error constant) is
 * below this, relative to t: far below an ulp (F is evaluated to ~ε²
 * absolute, far below what moves t by an ulp), so the step rounds to the
 * double nearest the root.  (Stopping on the size of the step's own
 * second-order term instead took a second double-double evaluation on
 * 2-8 % of the roots of the oracle data, for the same results.) */
#define TORUS_POLISH_TOL (0.125 * DBL_EPSILON)
/* Newton's step h = −F/F' is trusted while its second-order term is small,
 * |F'' h| <= TORUS_NEWTON_QUAD |F'| (the quadratic model then moves the
 * step by at most ~1/4 of itself); beyond it (near-double roots, a start
 * between the two roots of a grazing pair) the polish steps to the root of
 * the local quadratic model instead.  The same test, with |F| raised by
 * its error bound, lets a noisy end of [lo, hi] start the polish itself
 * (g_refine). */
#define TORUS_NEWTON_QUAD 0.5
/* At most this many polish steps: one on the common path (the start from
 * the quartic in u is already within ~ulp / r); a near-double root takes a
 * model step and one or two more; a start from G's model next to a
 * 4th-order contact (tangent to the top circle) up to ~6 on the oracle
 * data. */
#define TORUS_POLISH_ITER 8

/* The depressed quartic in u and what is needed to evaluate G on the same
 * line P0 + d u. */
typedef struct torus_line {
    double p, q, s;          /* F(u) = u⁴ + p u² + q u + s                */
    double pm, qm, sm;       /* magnitudes of p, q, s for the error bound */
    double ebmax;            /* the error bound at max |u| on [lo, hi]    */
    double hp;               /* 1 / (2p) when p < 0 (see first_guess)     */
    double s2;               /* sqrt(−p/2) when p < 0 (see first_guess)   */
    rt_vec3 P0, d;
    double r;
    double t0;               /* u-time of P0 from the start (τ = t0 + u)   */
} torus_line;

/* G = (ρ − 1)² + z² − r²: the tube's implicit function. */
TORUS_FN double tube_g(double x, double y, double z, double r)
{
    double rho = sqrt(x * x + y * y);
    return (rho - 1.0) * (rho - 1.0) + (z - r) * (z + r);
}

/* F(u), F'(u), F''(u). */
TORUS_FN double quartic(const torus_line *L, double u, double *d1, double *d2)
{
    double u2 = u * u;
    *d1 = (4.0 * u2 + 2.0 * L->p) * u + L->q;
    *d2 = 12.0 * u2 + 2.0 * L->p;
    return (u2 + L->p) * u2 + (L->q * u + L->s);
}

/* The rounding-error bound of F(u); it grows with |u|. */
TORUS_FN double quartic_err(const torus_line *L, double u)
{
    double u2 = u * u;
    return TORUS_EVAL_ERR * ((u2 + L->pm) * u2 + (L->qm * fabs(u) + L->sm));
}

/* +1 / −1 when the computed F(u) = f is surely positive / negative (beyond
 * its error bound), 0 inside its noise.  The bound at the far end of
 * [lo, hi], ebmax, decides most calls without evaluating the bound at u. */
TORUS_FN int f_sign(const torus_line *L, double f, double u)
{
    double eb;
    if (f > L->ebmax)
        return 1;
    if (f < -L->ebmax)
        return -1;
    eb = quartic_err(L, u);
    return f > eb ? 1 : f < -eb ? -1 : 0;
}

/* The fallback when the Halley/Newton iterate `xn` left the bracket [a, b]
 * (values fa, fb there): the secant through the ends (it rescues a root
 * sitting next to an end, where bisection would crawl); bisection when that
 * fails too or was already used on the previous step. */
TORUS_FN double fallback_iterate(double xn, double a, double b, double fa,
                               double fb, int *fell)
{
    if (xn >= a && xn <= b) {    /* closed: a converged x may sit on an end */
        *fell = 0;
        return xn;
    }
    if (!*fell) {
        *fell = 1;
        xn = a + (b - a) * (fa / (fa - fb));
        if (xn > a && xn < b)
            return xn;
    }
    *fell = 0;
    return 0.5 * (a + b);
}

/* First guess in [a, b] for the root of F' on a piece whose ends are
 * inflection points (flagged in crit_a / crit_b, e = ±sqrt(−p/6)): one
 * Newton step for F' = 4x³ + 2px + q from a point where F' = q exactly —
 * from 0 (F'' = 2p) on the middle piece, from ±s2 = ±sqrt(−p/2) (the outer
 * roots of F' for q = 0; F'' = −4p there) on an outer piece:
 * x = −q/(2p), x = ±s2 + q/(4p).  One square root (s2, beside the one for
 * e) and hp = 1/(2p) (beside both): the quadratic model of F' at e, used
 * before, waited for two square roots in series.  Other pieces start at
 * the midpoint; a guess not inside falls back to regula falsi, then to the
 * midpoint. */
TORUS_FN double first_guess(const torus_line *L, double a, double b, double fa,
                          double fb, int crit_a, int crit_b)
{
    double x = 0.5 * (a + b);
    if (crit_a && crit_b)
        x = -L->q * L->hp;
    else if (crit_a)
        x = L->s2 + 0.5 * L->q * L->hp;
    else if (crit_b)
        x = -L->s2 + 0.5 * L->q * L->hp;
    if (!(x > a && x < b))
        x = a + (b - a) * (fa / (fa - fb));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    return x;
}

/* sqrt of the discriminant of the quadratic model f + f' h + f'' h² / 2 of
 * a function with values fe[] = f, f', f'' (−1 when it has no real root):
 * computed once per point, shared by the brackets on both sides of it. */
TORUS_FN double model_sqrt(const double fe[3])
{
    double disc = fe[1] * fe[1] - 2.0 * fe[0] * fe[2];
    return disc >= 0.0 ? sqrt(disc) : -1.0;
}

/* The root, on the side dir (+1: x > e, −1: x < e), of the local models of
 * a function with values fe[] = f, f', f'' at e (sd = model_sqrt(fe)): the
 * nearest root of the quadratic model, or of the pure quartic model f + h⁴
 * (4th-order contact, e.g. a ray tangent to the top circle, where the
 * quadratic one fails) when that is nearer or the quadratic one is not in
 * (a, b).  Possibly outside (a, b): the caller checks. */
TORUS_FN double model_root(double e, double dir, const double fe[3], double sd,
                         double a, double b)
{
    double x = e - dir;
    if (sd >= 0.0) {
        /* the two roots (−f' ± sd) / f'': the smaller, (sign(f') sd − f') / f''
         * (= 2f / w, w = −(f' + sign(f') sd)), when it is on the side dir,
         * else the larger, w / f''.  Both by the reciprocal of f'', which
         * runs beside the square root instead of after it; the smaller
         * one's cancellation costs only ~ε sd / |f''| absolute, far below
         * the model's own error (the iterations and the polish start from
         * it). */
        double i2 = 1.0 / fe[2], ssd = copysign(sd, fe[1]);
        double h = (ssd - fe[1]) * i2;
        if (!(h * dir > 0.0)) {
            double h1 = -(fe[1] + ssd) * i2;
            if (h1 * dir > 0.0)
                h = h1;
        }
        x = e + h;
    }
    if (fe[0] < 0.0) {
        /* h4 = (−f)^¼ < |x − e| compared as −f < (x − e)⁴: the two square
         * roots only when the quartic model is taken */
        double dx2 = (x - e) * (x - e);
        if (!(x > a && x < b) || -fe[0] < dx2 * dx2)
            x = e + dir * sqrt(sqrt(-fe[0]));
    }
    return x;
}

/* First guess for the root of F in [a, b] (F of sign sa at a, −sa at b):
 * the model root (above) at the end with the smaller |F| (both ends are
 * usually critical points or near them; the quadratic model is excellent on
 * thin tori, where F ≈ 4 G is nearly quadratic across the tube); regula
 * falsi, then the midpoint, when it is not inside.  from_a: that end is a;
 * sd: model_sqrt() there. */
TORUS_FN double root_guess(double a, double b, const double fa[3],
                         const double fb[3], int from_a, double sd)
{
    double x = from_a ? model_root(a, 1.0, fa, sd, a, b)
                      : model_root(b, -1.0, fb, sd, a, b);
    if (!(x > a && x < b))
        x = a + (b - a) * (fa[0] / (fa[0] - fb[0]));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    return x;
}

/* One safeguarded Halley step from x, where the function is f with
 * derivatives f1, f2, inside the bracket [*a, *b] (narrowed here; the
 * function has sign sa at *a).  *done: the step counts as converged — a
 * small step that was Halley's own (not a fallback), taken where Halley's
 * correction term is tame (|f f''| <= f'²; where the function is flat, e.g.
 * at 4th-order contact, a tiny Halley step says nothing about the distance
 * to the root).  The one home of that rule, for critical points and roots. */
TORUS_FN double halley_step(double x, double f, double f1, double f2, int sa,
                          double *a, double *b, double *fa, double *fb,
                          int *fell, int *done, double stop)
{
    double xh, xn;
    int to_a = (f > 0) == (sa > 0);     /* selects, not branches: unpredictable */
    *a = to_a ? x : *a;
    *fa = to_a ? f : *fa;
    *b = to_a ? *b : x;
    *fb = to_a ? *fb : f;
    xh = x - 2.0 * f * f1 / (2.0 * f1 * f1 - f * f2);
    xn = fallback_iterate(xh, *a, *b, *fa, *fb, fell);
    *done = (xn == xh) & (fabs(xn - x) <= stop) & (fabs(f * f2) <= f1 * f1);
    return xn;
}

/* A root of F'(u) = 4u³ + 2pu + q in [a, b], F' of sign sa at a; fa, fb the
 * values of F' there; crit_a/b: the end is a root of F''.  Halley.  When the
 * search stops early at a point where F is surely beyond zero, F, F', F'' there
 * go to fx[] and *sgn gets the torus function's sign (else *sgn = 0: the
 * caller evaluates). */
TORUS_FN double crit_refine(const torus_line *L, double a, double b, int sa,
                          double fa, double fb, int crit_a, int crit_b,
                          int convex, double fx[3], int *sgn)
{
    double x = first_guess(L, a, b, fa, fb, crit_a, crit_b);
    int fell = 0, done;
    *sgn = 0;
    for (int it = 0; it < TORUS_MAX_ITER; it++) {
        double x2 = x * x;
        double f = (4.0 * x2 + 2.0 * L->p) * x + L->q;
        double f1 = 12.0 * x2 + 2.0 * L->p;
        double f2 = 24.0 * x;
        double xn, d1, d2, fv = quartic(L, x, &d1, &d2);
        int sg;
        if (f == 0.0)
            return x;
        /* F surely on the far side of zero from the piece's ends: x already
         * separates the piece's two roots (F is convex or concave on it) */
        sg = f_sign(L, fv, x);
        if (convex ? sg < 0 : sg > 0) {
            fx[0] = fv;
            fx[1] = d1;
            fx[2] = d2;
            *sgn = convex ? -1 : 1;
            return x;
        }
        xn = halley_step(x, f, f1, f2, sa, &a, &b, &fa, &fb, &fell, &done,
                         TORUS_STEP_STOP);
        if (done)
            return xn;
        x = xn;
    }
    return x;
}

/* Sign of the torus function at P0 + d u (+1 outside, −1 inside, 0 on);
 * f[] = F(u), F'(u), F''(u); *noisy = 1 when F was inside its error bound
 * and G decided. */
TORUS_FN int sign_at(const torus_line *L, double u, double f[3], int *noisy)
{
    double g;
    int sg;
    f[0] = quartic(L, u, &f[1], &f[2]);
    sg = f_sign(L, f[0], u);
    *noisy = sg == 0;
    if (sg != 0)
        return sg;
    g = tube_g(L->P0.x + L->d.x * u, L->P0.y + L->d.y * u,
               L->P0.z + L->d.z * u, L->r);
    return g > 0 ? 1 : g < 0 ? -1 : 0;
}

/* G and its first two derivatives along P0 + d u at u = x. */
TORUS_FN double tube_g_d(const torus_line *L, double x, double *g1, double *g2)
{
    double px = L->P0.x + L->d.x * x, py = L->P0.y + L->d.y * x;
    double pz = L->P0.z + L->d.z * x;
    double rho = sqrt(px * px + py * py), irho = 1.0 / rho;
    double rp = (px * L->d.x + py * L->d.y) * irho;        /* ρ'(u) */
    double A = L->d.x * L->d.x + L->d.y * L->d.y;
    *g1 = 2.0 * ((rho - 1.0) * rp + pz * L->d.z);
    *g2 = 2.0 * (rp * rp + (rho - 1.0) * (A - rp * rp) * irho + L->d.z * L->d.z);
    return (rho - 1.0) * (rho - 1.0) + (pz - L->r) * (pz + L->r);
}

/* A start for the polish in [a, b], G of sign sa at a, for brackets with
 * an end where F is lost in its rounding noise (near-tangent rays, roots
 * next to a culling end): `start` itself when Newton from it is safe (an
 * end of [lo, hi], `outer`; fe[]: F, F', F'' there), else the root of G's
 * local quadratic model at the end `start`, next to which the root is
 * expected (that end is usually a critical point of F, where G' ~ 0 and a
 * plain Newton step would be thrown far).  Only when that model has no
 * root inside, safeguarded Newton on the accurate tube function from
 * `start`. */
TORUS_FN double g_refine(const torus_line *L, double a, double b, int sa,
                       double start, const double fe[3], int outer)
{
    double x, ga = 0.0, gb = 0.0, ge[3];
    /* `start` an end of [lo, hi] itself (not a critical point, not the
     * ray's start; `outer`) with F' there (fe[] = F, F', F'') large
     * against F's noise: the root is within ~2 (|F| + eb) / |F'| of it,
     * where Newton converges (TORUS_NEWTON_QUAD's test), so the polish
     * starts at `start` itself (equatorial rays: the bounding sphere's
     * ends are on the outer equator) */
    if (outer &&
        (fabs(fe[0]) + L->ebmax) * fabs(fe[2]) <= TORUS_NEWTON_QUAD * fe[1] * fe[1])
        return start;
    ge[0] = tube_g_d(L, start, &ge[1], &ge[2]);
    /* G's own sign at `start` contradicts the one the bracket was built on:
     * the root is within G's rounding of `start`, where Newton (overshooting
     * out of the bracket) and bisection would crawl.  A point a step
     * tolerance inside: the final polish along the original ray, which may
     * only move inside the bracket, then places it on either side. */
    if (!((ge[0] > 0) == ((start == a) == (sa > 0)))) {
        x = start == a ? a + TORUS_STEP_TOL : b - TORUS_STEP_TOL;
        return x > a && x < b ? x : 0.5 * (a + b);
    }
    /* the model root is returned as it is: the polish on F in double-double
     * (quadratic convergence, with its own model step for near-double
     * roots) finishes it at less cost than Newton on G in double here,
     * which took ~5 steps (sqrt + division each) on grazing rays */
    x = model_root(start, start == a ? 1.0 : -1.0, ge, model_sqrt(ge), a, b);
    if (x > a && x < b)
        return x;
    x = start;
    for (int it = 0; it < TORUS_MAX_ITER; it++) {
        double px = L->P0.x + L->d.x * x, py = L->P0.y + L->d.y * x;
        double pz = L->P0.z + L->d.z * x;
        double rho = sqrt(px * px + py * py);
        double g = (rho - 1.0) * (rho - 1.0) + (pz - L->r) * (pz + L->r);
        /* G' ρ / 2: G's step g / G' with one division */
        double dgr = (rho - 1.0) * (px * L->d.x + py * L->d.y) + rho * pz * L->d.z;
        double xn;
        int fell = 1;           /* no trusted values at the ends: no secant */
        if (g == 0.0)
            return x;
        if (x > a && x < b) {
            if ((g > 0) == (sa > 0)) { a = x; ga = g; } else { b = x; gb = g; }
        }
        xn = fallback_iterate(x - 0.5 * g * rho / dgr, a, b, ga, gb, &fell);
        if (fabs(xn - x) <= TORUS_STEP_TOL)
            return xn;
        x = xn;
    }
    return x;
}

/* The Halley iteration for the root of F in one bracket [a, b] whose ends
 * are outside F's rounding noise (F of sign sa at a; fa, fb: F there),
 * from u; active until it has converged or met F's noise (then the polish
 * starts from the last iterate).  A struct of scalars, so that the
 * iterations of the brackets run in lock-step (roots_refine) with their
 * state in registers. */
typedef struct torus_root {
    double u, a, b, fa, fb;
    int sa, fell, active;
} torus_root;

/* Start in [pts[ia], pts[ib]] from the model root at the end with the
 * smaller |F| (sd: model_sqrt() there, which two brackets on either side of
 * a critical point share; val[]: F, F', F'' at the points). */
TORUS_FN void root_start(torus_root *R, const double pts[], const double (*val)[3],
                         int ia, int ib, int sa, int from_a, double sd)
{
    R->a = pts[ia];
    R->b = pts[ib];
    R->u = root_guess(R->a, R->b, val[ia], val[ib], from_a, sd);
    R->fa = val[ia][0];
    R->fb = val[ib][0];
    R->sa = sa;
    R->fell = 0;
    R->active = 1;
}

TORUS_FN void root_step(const torus_line *L, torus_root *R)
{
    double f1, f2, f = quartic(L, R->u, &f1, &f2);
    int done;
    if (f_sign(L, f, R->u) == 0) {  /* in F's noise: the polish finishes it */
        R->active = 0;
        return;
    }
    {
        /* the polish's first (third-order) step from u leaves about
         * |h| (F''² h² / (2F'²) + |F'''| h² / (6|F'|)) with h = −F/F' (its
         * stop test, polish_t); when that is already below its tolerance,
         * Halley's step here buys nothing: stop (no division: the test
         * multiplied through by |F'|⁵) */
        double af = fabs(f), a1 = fabs(f1), a1s = a1 * a1;
        double lhs = af * af * af * (0.5 * f2 * f2 + fabs(24.0 * R->u * f1) * (1.0 / 6.0));
        if (lhs <= TORUS_POLISH_TOL * fabs(L->t0 + R->u) * (a1s * a1s * a1)) {
            R->active = 0;
            return;
        }
    }
    R->u = halley_step(R->u, f, f1, f2, R->sa, &R->a, &R->b, &R->fa, &R->fb,
                       &R->fell, &done, TORUS_ROOT_STOP);
    if (done)
        R->active = 0;
}

/* The brackets' iterations in lock-step (up to RT_TORUS_MAX_HITS = 4 of
 * them, the inactive ones skipped): they are independent, so the core
 * overlaps them instead of waiting for one root's last division before
 * starting the next; each root follows exactly the iteration it would
 * follow alone.  Four named states, not an array, so that they stay in
 * registers. */
TORUS_FN void roots_refine(const torus_line *L, torus_root *R0, torus_root *R1,
                           torus_root *R2, torus_root *R3)
{
    for (int it = 0; it < TORUS_MAX_ITER &&
                     (R0->active || R1->active || R2->active || R3->active); it++) {
        if (R0->active)
            root_step(L, R0);
        if (R1->active)
            root_step(L, R1);
        if (R2->active)
            root_step(L, R2);
        if (R3->active)
            root_step(L, R3);
    }
}

/* The torus function along the original ray, in double-double:
 *     F(t) = v² + 4 (z² − r²),   v = |X|² − (1 + r²),   X = S + c t,
 * which is (|X|² + 1 − r²)² − 4 (x² + y²) rearranged so that every term is
 * O(r²) near the tube (v ≈ 2 (ρ − 1) there); F = G·H, H ≈ 4, so F has G's
 * sign and roots.  X, |X|² and the products are formed with error-free
 * transforms (math/dd.h), so the result's absolute error is ~ε² (about
 * 1e-31 near the tube, plus ε²|S| for far origins): the tiny difference
 * r² − (distance to the core circle)² that decides a grazing root survives,
 * where a double (or x87) evaluation loses it to cancellation.  Also
 * returns, in double, x, y, z at t (the leading parts), X·c, and v as
 * vh + vl (vh early on the chain, ~ε absolute; vh + vl to ~ε²). */
/* The two products of math/dd.h, from the hardware fma when hw (a constant
 * in each copy of the routine). */
#if TORUS_COPIES
#  define TORUS_TWO_PROD(hw, a, b, e) \
    ((hw) ? rt__dd_two_prod_fma(a, b, e) : rt__dd_two_prod(a, b, e))
#  define TORUS_TWO_SQR(hw, a, e) ((hw) ? rt__dd_two_sqr_fma(a, e) : rt__dd_two_sqr(a, e))
#else
#  define TORUS_TWO_PROD(hw, a, b, e) ((void)(hw), rt__dd_two_prod(a, b, e))
#  define TORUS_TWO_SQR(hw, a, e) ((void)(hw), rt__dd_two_sqr(a, e))
#endif

typedef struct torus_dd {
    double r2h, r2l;             /* r² = r2h + r2l exactly               */
    double oh, ol;               /* 1 + r² to ~ε²                         */
} torus_dd;

/* two-sum by the larger magnitude: s + e = a + b exactly (Fast2Sum with
 * its operands ordered by selects), e ready 2 operations after s instead
 * of 4 (Knuth's two-sum); the same s and e */
TORUS_FN double two_sum_ordered(double a, double b, double *e)
{
    double s = a + b;
    int o = fabs(a) >= fabs(b);
    double big = o ? a : b, small = o ? b : a;
    *e = small - (s - big);
    return s;
}

TORUS_FN double torus_f_dd(double t, rt_vec3 S, rt_vec3 c, const torus_dd *K,
                           rt_vec3 *X, double *xc, double *v, double *vlo,
                           int hw)
{
    double px, pxe, py, pye, pz, pze, sx, sxe, sy, sye, sz, sze;
    double lx, ly, lz, ax, axe, ay, aye, az, aze, m, e1, m2, e2, vh, e3, vl;
    double v2, v2e, w, e4, f;
    px = TORUS_TWO_PROD(hw, c.x, t, &pxe);
    py = TORUS_TWO_PROD(hw, c.y, t, &pye);
    pz = TORUS_TWO_PROD(hw, c.z, t, &pze);
    sx = two_sum_ordered(S.x, px, &sxe);
    sy = two_sum_ordered(S.y, py, &sye);
    sz = two_sum_ordered(S.z, pz, &sze);
    lx = sxe + pxe;
    ly = sye + pye;
    lz = sze + pze;
    ax = TORUS_TWO_SQR(hw, sx, &axe);
    ay = TORUS_TWO_SQR(hw, sy, &aye);
    az = TORUS_TWO_SQR(hw, sz, &aze);
    axe += 2.0 * sx * lx;
    aye += 2.0 * sy * ly;
    aze += 2.0 * sz * lz;
    /* v = (x² + y²) + (z² − (1 + r²)), summed as a tree: the error terms
     * form the longest dependency chain here, not the leading parts */
    m = rt__dd_two_sum(ax, ay, &e1);
    m2 = rt__dd_two_sum(az, -K->oh, &e2);
    vh = rt__dd_two_sum(m, m2, &e3);
    vl = ((e1 + e2) + (e3 - K->ol)) + ((axe + aye) + aze);
    /* v² = vh² + vl (2 vh + vl) without renormalising v first (v may be ~0,
     * top circle: vl is then not small against vh, and vl² counts) */
    v2 = TORUS_TWO_SQR(hw, vh, &v2e);
    v2e += vl * (2.0 * vh + vl);
    /* z² − r² */
    w = rt__dd_two_sum(az, -K->r2h, &e4);
    e4 += aze - K->r2l;
    /* v² + 4w: exact (Sterbenz) when the two are within a factor two of
     * each other, as near every root; otherwise |F| is of their size and its
     * rounding only a relative error of the step, harmless: no two-sum */
    f = v2 + 4.0 * w;
    *X = rt_vec3_make(sx, sy, sz);
    *xc = (sx * c.x + sy * c.y) + sz * c.z;
    *v = vh;
    *vlo = vl;
    return f + (v2e + 4.0 * e4);
}

/* Newton on F along the *original* ray S + c t from t (F in double-double,
 * its derivatives F' = 4 v X·c + 8 z c_z, F'' = 8 (X·c)² + 4 v |c|² +
 * 8 c_z² in double), each step kept only if it stays inside the bracket
 * [ta, tb] (the torus function has sign sa at ta): ~1 ulp for every r (the
 * expanded quartic in u only gives ~ulp / r) and full relative accuracy of
 * small t.  Where Newton's own second-order term is not small (a
 * near-double root: the start may sit between the two roots of a grazing
 * pair, where F' ~ 0 throws Newton out of the bracket), the step goes to
 * the root of the local quadratic model on the side the sign of F points
 * to; Newton steps follow.  The iteration stops when the error left by
 * the last (third-order) step is below TORUS_POLISH_TOL |t|.
 * *nrm: the outward normal ∇F/4 = (v x, v y, (v + 2) z) (= ρ ∇G on the
 * surface) at the t returned. */
TORUS_FN double polish_t(double t, double ta, double tb, int sa, rt_vec3 S,
                         rt_vec3 c, const torus_dd *K, rt_vec3 *nrm, int hw)
{
    double c2 = (c.x * c.x + c.y * c.y) + c.z * c.z, te = t, ve = 0.0, xce = 0.0;
    rt_vec3 Xe = S;
    for (int it = 0; it < TORUS_POLISH_ITER; it++) {
        rt_vec3 X;
        double xc, vh, vl, f = torus_f_dd(t, S, c, K, &X, &xc, &vh, &vl, hw);
        double v = vh + vl;
        /* F' from vh, which comes ~17 cycles before vh + vl on the chain;
         * its error, 4 |vl X·c| (~ε |c|), is kept below 1/16 of F' (else
         * F' from vh + vl) and counted in the stop test */
        double f1 = 4.0 * vh * xc + 8.0 * X.z * c.z, d1 = fabs(4.0 * vl * xc);
        double f2 = 8.0 * xc * xc + 4.0 * v * c2 + 8.0 * c.z * c.z;
        double i1 = 1.0 / f1, h = -f * i1, tn;
        int model;
        if (!(16.0 * d1 <= fabs(f1))) {
            f1 = 4.0 * v * xc + 8.0 * X.z * c.z;
            d1 = 0.0;
            i1 = 1.0 / f1;
            h = -f * i1;
        }
        model = fabs(f2 * h) > TORUS_NEWTON_QUAD * fabs(f1);
        te = t;
        Xe = X;
        ve = v;
        xce = xc;
        if (f == 0.0)
            break;
        if (model) {
            /* the root of f + f1 h + f2 h²/2 on the side of the root */
            double dir = (f > 0.0) == (sa > 0) ? 1.0 : -1.0;
            double disc = f1 * f1 - 2.0 * f * f2;
            if (disc >= 0.0) {
                double w = -(f1 + copysign(sqrt(disc), f1));
                double h1 = w / f2, h2 = 2.0 * f / w;
                int ok1 = h1 * dir > 0.0, ok2 = h2 * dir > 0.0;
                if (ok1 && (!ok2 || fabs(h1) < fabs(h2)))
                    h = h1;
                else if (ok2)
                    h = h2;
            }
            if (!(h * dir > 0.0))
                break;
        }
        if (!model) {
            /* Newton's second-order error, p = −F'' h² / (2F'): small here
             * (|F'' h| <= |F'| / 2), and added to the step (Chebyshev's
             * method: third order), so that the last step rounds to the
             * nearest double instead of landing a few hundredths of an ulp
             * off, on the wrong side of a half-way point */
            double p = (-0.5 * f2 * i1) * (h * h);
            /* the error left after this third-order step, from Chebyshev's
             * error constant: 2 p² / h = |p F'' h / F'| (from F'') and
             * |F''' h³ / (6 F')| with F''' = 24 (X·c) |c|² */
            double rest = fabs(h * i1) * ((fabs(p * f2) + fabs(4.0 * xc * c2) * h * h) + 2.0 * d1);
            tn = t + (h + p);
            if (!(tn >= ta && tn <= tb))
                break;
            if (rest <= TORUS_POLISH_TOL * fabs(tn)) {
                t = tn;
                break;
            }
        } else {
            tn = t + h;
            if (!(tn >= ta && tn <= tb))
                break;
        }
        t = tn;
    }
    {
        /* ∇F/4 at the t returned, from the last evaluation (at te) moved
         * by dt = t − te: X + c dt, v + dt (2 X·c + |c|² dt) (v = |X|² −
         * (1 + r²) to ~ε², so no cancellation).  On the surface v =
         * 2 (ρ − 1), so this is ρ ∇G = 2 ((ρ − 1) x, (ρ − 1) y, ρ z),
         * without ρ (∇F/8 would cost a product on the chain's end for an
         * exact factor of two: the normal is not normalised anyway). */
        double dt = t - te, vn = ve + dt * (2.0 * xce + c2 * dt);
        rt_vec3 Xn = rt_vec3_add_scaled(Xe, c, dt);
        *nrm = rt_vec3_make(vn * Xn.x, vn * Xn.y, (vn + 2.0) * Xn.z);
    }
    return t;
}

/* The start of the refinement in the bracket [pts[ia], pts[ib]]: for a
 * bracket with an end in F's noise the polish's start from G (R->active =
 * 0); otherwise R set up for Halley from the model root at the end with the
 * smaller |F|.  Returns model_sqrt() at that end (or -2 when none): a
 * critical point between two brackets serves both (e_prev, sd_prev: the
 * previous bracket's right end, and what it returned).  i_lo, i_hi: the
 * indices of lo (-1 when lo is the ray's start) and hi in pts[]. */
TORUS_FN double bracket_start(const torus_line *L, torus_root *R, const double pts[],
                              const double (*val)[3], const int sgn[], const int noisy[],
                              int ia, int ib, int e_prev, double sd_prev, int i_lo,
                              int i_hi)
{
    int from_a, e;
    double sd;
    if (noisy[ia] || noisy[ib]) {
        int en = noisy[ia] ? ia : ib;
        R->u = g_refine(L, pts[ia], pts[ib], sgn[ia], pts[en], val[en],
                        !(noisy[ia] && noisy[ib]) && (en == i_hi || en == i_lo));
        R->active = 0;
        return -2.0;
    }
    from_a = fabs(val[ia][0]) <= fabs(val[ib][0]);
    e = from_a ? ia : ib;
    sd = e == e_prev && sd_prev != -2.0 ? sd_prev : model_sqrt(val[e]);
    root_start(R, pts, val, ia, ib, sgn[ia], from_a, sd);
    return e == ib ? sd : -2.0;
}

/* Appends the hit at t (unless t overflowed: |c| tiny) to hits[n]. */
TORUS_FN int put_hit(rt_hitinfo hits[], int n, const rt_ray *ray, double t, rt_vec3 nrm,
                     int entering)
{
    if (t > 0.0 && t <= DBL_MAX) {
        rt_hitinfo *hp = &hits[n++];
        hp->t = t;
        hp->is_entering = entering;
        hp->surface = 0;
        hp->object = NULL;
        hp->point = rt_ray_at(ray, t);
        hp->normal = nrm;
    }
    return n;
}

TORUS_FN int torus_hit(double r, const rt_ray *ray, rt_hitinfo hits[RT_TORUS_MAX_HITS],
                       int hw)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    torus_line L;
    rt_vec3 d, P0;
    double len2, il2, tc, sq, inv, t0, e, D2, R, h, lo, hi, u_start;
    rt_vec3 cs;
    int ex;
    double A, B, C, q0;
    double pts[6], val[6][3];
    int sgn[6], noisy[6], np, n = 0, lo_is_start = 0;

    if (!(r > 0.0 && r < 1.0))
        return 0;
    {
        /* x − x is 0 for finite x and NaN for NaN or ±Inf: one test for all
         * six components */
        double fin = ((S.x - S.x) + (S.y - S.y)) + ((S.z - S.z) + (c.x - c.x)) +
                     ((c.y - c.y) + (c.z - c.z));
        if (!(fin == 0.0))
            return 0;
    }

    /* 1. direction and closest approach.  |c|² is rescaled by a power of
     * two first when it would overflow or lose precision to underflow (cs:
     * the direction used, c itself or c 2^-ex).  P0 is formed with 1/|cs|²
     * (one division, and the square root for d runs beside it instead of
     * before it: P0 and the culls wait for one long operation, not two);
     * one correction step for P0 ⟂ cs. */
    len2 = rt_vec3_dot(c, c);
    if (len2 >= DBL_MIN && len2 <= DBL_MAX) {
        cs = c;
        ex = 0;
    } else {
        double m = fmax(fabs(c.x), fmax(fabs(c.y), fabs(c.z)));
        if (!(m > 0.0))
            return 0;
        (void)frexp(m, &ex);
        cs = rt_vec3_make(ldexp(c.x, -ex), ldexp(c.y, -ex), ldexp(c.z, -ex));
        len2 = rt_vec3_dot(cs, cs);       /* in [1/4, 3] */
    }
    il2 = 1.0 / len2;
    tc = -rt_vec3_dot(S, cs) * il2;      /* in units of cs-time */
    P0 = rt_vec3_add_scaled(S, cs, tc);
    {
        /* D2 = |P0 − e cs|² = |P0|² − e (P0·cs) (e |cs|² = P0·cs), without
         * waiting for the corrected P0: D2 starts the chain to p */
        double pc = rt_vec3_dot(P0, cs);
        e = pc * il2;
        D2 = rt_vec3_dot(P0, P0) - e * pc;
    }
    P0 = rt_vec3_add_scaled(P0, cs, -e);
    tc -= e;
    sq = sqrt(len2);                      /* |cs| */
    inv = sq * il2;                       /* 1 / |cs| */
    d = rt_vec3_scale(cs, inv);
    t0 = tc * sq;                         /* u-units: unit speed */

    /* 2. culling: bounding sphere, t > 0, slab */
    R = 1.0 + r;
    if (D2 > (R + TORUS_SLACK) * (R + TORUS_SLACK))
        return 0;
    /* the half-chord sqrt(R² − D2), widened by the rounding of R² and D2
     * *before* the square root: near tangency to the bounding sphere (a ray
     * grazing the outer equator, an axis-aligned ray grazing the tube's
     * outside) R² − D2 is of the order of those roundings, and the square
     * root magnifies them (by 1/(2h), unbounded), so a slack added only
     * after it would cut the roots off */
    h = R * R * (1.0 + TORUS_SLACK) - D2;
    h = (h > 0.0 ? sqrt(h) : 0.0) + TORUS_SLACK;
    lo = -h;
    hi = h;
    u_start = -t0;                        /* u at t = 0 */
    if (u_start >= lo) {
        lo = u_start;
        lo_is_start = 1;
    }
    if (d.z != 0.0) {
        /* 1 / d.z as |cs| / cs.z: the division need not wait for the
         * square root (the slack covers the extra rounding) */
        double idz = sq / cs.z;
        double za = (-(r + TORUS_SLACK) - P0.z) * idz;
        double zb = ((r + TORUS_SLACK) - P0.z) * idz;
        if (za > zb) { double tmp = za; za = zb; zb = tmp; }
        if (za > lo) { lo = za; lo_is_start = 0; }
        if (zb < hi) hi = zb;
    } else if (fabs(P0.z) >= r) {
        /* a horizontal line (cs.z = 0: P0.z = S.z exactly, no slack needed)
         * at or beyond the tube's top or bottom plane: there G = (ρ − 1)² +
         * (z² − r²) >= 0 everywhere, zero only where it touches the top
         * circle, so it has no sign change, i.e. no hit (rays tangent to the
         * top circle stop here instead of after the whole search) */
        return 0;
    }
    if (!(lo < hi))
        return 0;

    /* the depressed quartic: |P0 + d u|² = u² + D2, ρ² = A u² + 2B u + C */
    A = d.x * d.x + d.y * d.y;
    B = P0.x * d.x + P0.y * d.y;
    C = P0.x * P0.x + P0.y * P0.y;
    {
        /* the hole: ρ² = A u² + 2B u + C is convex in u, so when it is surely
         * (beyond its rounding, bounded like F's) below (1 − r)² at both
         * ends, the whole segment is in the hole, where no point of the
         * torus (|ρ − 1| <= r) lies.  Rays through the hole stop here. */
        double r1 = (1.0 - r) * (1.0 - r);
        double ra = (A * lo + 2.0 * B) * lo + C, rb = (A * hi + 2.0 * B) * hi + C;
        double ma = (A * lo * lo + C) + fabs(2.0 * B * lo) + r1;
        double mb = (A * hi * hi + C) + fabs(2.0 * B * hi) + r1;
        if (ra + TORUS_EVAL_ERR * ma < r1 && rb + TORUS_EVAL_ERR * mb < r1)
            return 0;
    }
    q0 = D2 + (1.0 - r) * (1.0 + r);
    L.p = 2.0 * q0 - 4.0 * A;
    L.q = -8.0 * B;
    L.s = q0 * q0 - 4.0 * C;
    /* magnitudes of the terms that were rounded in forming p, q and s (the
     * error bound must cover the coefficients' own rounding, which for q and
     * s can be far larger than |q|, |s| after cancellation) */
    L.pm = 2.0 * q0 + 4.0 * A;
    L.qm = 8.0 * (fabs(P0.x * d.x) + fabs(P0.y * d.y));
    L.sm = q0 * q0 + 4.0 * C;
    L.P0 = P0;
    L.d = d;
    L.r = r;
    L.t0 = t0;
    L.ebmax = quartic_err(&L, -lo > hi ? lo : hi);

    /* 3a. critical points of F: roots of F' between the roots of F'' */
    np = 0;
    pts[np++] = lo;
    {
        double cp[4], cv[4];
        int nc = 0;
        cp[nc++] = lo;
        L.hp = 0.0;
        L.s2 = 0.0;
        if (L.p < 0.0) {
            double mm = sqrt(L.p * (-1.0 / 6.0));
            L.hp = 0.5 / L.p;
            L.s2 = sqrt(L.p * -0.5);
            if (-mm > lo && -mm < hi) cp[nc++] = -mm;
            if (mm > lo && mm < hi) cp[nc++] = mm;
        }
        cp[nc++] = hi;
        for (int i = 0; i < nc; i++)
            cv[i] = (4.0 * cp[i] * cp[i] + 2.0 * L.p) * cp[i] + L.q;
        for (int i = 0; i + 1 < nc; i++) {
            if (cv[i] == 0.0 && i > 0) {
                sgn[np] = 0;
                pts[np++] = cp[i];
            } else if ((cv[i] < 0.0 && cv[i + 1] > 0.0) ||
                       (cv[i] > 0.0 && cv[i + 1] < 0.0)) {
                pts[np] = crit_refine(&L, cp[i], cp[i + 1],
                                      cv[i] > 0.0 ? 1 : -1, cv[i], cv[i + 1],
                                      i > 0, i + 1 < nc - 1,
                                      /* convex piece: F'' > 0 at its
                                       * midpoint (off the roots of F'') */
                                      3.0 * (cp[i] + cp[i + 1]) *
                                      (cp[i] + cp[i + 1]) + 2.0 * L.p > 0.0,
                                      val[np], &sgn[np]);
                noisy[np] = 0;
                np++;
            }
        }
    }
    pts[np++] = hi;

    /* 3b. signs at the points.  The ends of [lo, hi] are outside the torus,
     * except lo when it is the ray's start: then ask G at S itself. */
    for (int i = 1; i < np - 1; i++)
        if (sgn[i] == 0)        /* not already known from the search */
            sgn[i] = sign_at(&L, pts[i], val[i], &noisy[i]);
    {
        val[0][0] = quartic(&L, pts[0], &val[0][1], &val[0][2]);
        noisy[0] = f_sign(&L, val[0][0], pts[0]) == 0;
        val[np - 1][0] = quartic(&L, pts[np - 1], &val[np - 1][1],
                                 &val[np - 1][2]);
        noisy[np - 1] = f_sign(&L, val[np - 1][0], pts[np - 1]) == 0;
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

    /* 4. one root per sign change between consecutive non-zero points:
     * gather the brackets, refine them (F's by Halley in lock-step, G's
     * from its model), polish all, then report them in order (no store to
     * hits[], which may alias *ray for all the compiler knows, before the
     * last polish) */
    {
        int ja[RT_TORUS_MAX_HITS], jb[RT_TORUS_MAX_HITS];
        int last = 0, nj_ = 0;
        torus_dd K;
        for (int i = 1; i < np && nj_ < RT_TORUS_MAX_HITS; i++) {
            if (sgn[i] == 0 || sgn[i] == sgn[last]) {
                if (sgn[i] != 0)
                    last = i;
                continue;
            }
            ja[nj_] = last;
            jb[nj_++] = i;
            last = i;
        }
        if (nj_ > 0) {
            /* the index of lo when it is an end of [lo, hi] (not the ray's
             * start: there G(S) decided the sign), else none */
            int i_lo = lo_is_start ? -1 : 0;
            torus_root R0 = { 0 }, R1 = { 0 }, R2 = { 0 }, R3 = { 0 };
            double ta = 0.0, tb = 0.0, tc_ = 0.0, td = 0.0, e;
            rt_vec3 na, nb, nc, nd;
            K.r2h = rt__dd_two_sqr(r, &K.r2l);
            K.oh = rt__dd_fast_two_sum(1.0, K.r2h, &e);
            K.ol = e + K.r2l;
            double sd = bracket_start(&L, &R0, pts, (const double (*)[3])val, sgn,
                                      noisy, ja[0], jb[0], -1, 0.0, i_lo, np - 1);
            if (nj_ > 1)
                sd = bracket_start(&L, &R1, pts, (const double (*)[3])val, sgn, noisy,
                                   ja[1], jb[1], jb[0], sd, i_lo, np - 1);
            if (nj_ > 2)
                sd = bracket_start(&L, &R2, pts, (const double (*)[3])val, sgn, noisy,
                                   ja[2], jb[2], jb[1], sd, i_lo, np - 1);
            if (nj_ > 3)
                (void)bracket_start(&L, &R3, pts, (const double (*)[3])val, sgn, noisy,
                                    ja[3], jb[3], jb[2], sd, i_lo, np - 1);
            roots_refine(&L, &R0, &R1, &R2, &R3);
            /* 5. polish on F in double-double along the ray S + cs t (cs: c,
             * or c 2^-ex when c was rescaled, so that the error-free
             * products of c and t stay exact: Dekker's split overflows above
             * 2^996, which t or |c| reach otherwise), t back by 2^-ex */
            ta = polish_t((t0 + R0.u) * inv, (t0 + pts[ja[0]]) * inv,
                          (t0 + pts[jb[0]]) * inv, sgn[ja[0]], S, cs, &K, &na, hw);
            if (nj_ > 1)
                tb = polish_t((t0 + R1.u) * inv, (t0 + pts[ja[1]]) * inv,
                              (t0 + pts[jb[1]]) * inv, sgn[ja[1]], S, cs, &K, &nb, hw);
            if (nj_ > 2)
                tc_ = polish_t((t0 + R2.u) * inv, (t0 + pts[ja[2]]) * inv,
                               (t0 + pts[jb[2]]) * inv, sgn[ja[2]], S, cs, &K, &nc, hw);
            if (nj_ > 3)
                td = polish_t((t0 + R3.u) * inv, (t0 + pts[ja[3]]) * inv,
                              (t0 + pts[jb[3]]) * inv, sgn[ja[3]], S, cs, &K, &nd, hw);
            if (ex != 0) {
                ta = ldexp(ta, -ex);
                tb = ldexp(tb, -ex);
                tc_ = ldexp(tc_, -ex);
                td = ldexp(td, -ex);
            }
            n = put_hit(hits, n, ray, ta, na, sgn[jb[0]] < 0);
            if (nj_ > 1)
                n = put_hit(hits, n, ray, tb, nb, sgn[jb[1]] < 0);
            if (nj_ > 2)
                n = put_hit(hits, n, ray, tc_, nc, sgn[jb[2]] < 0);
            if (nj_ > 3)
                n = put_hit(hits, n, ray, td, nd, sgn[jb[3]] < 0);
        }
    }
    return n;
}

/* The copies (see TORUS_COPIES at the top) and the choice among them: two
 * tests of a bit that libgcc's start-up code set (before it has run, or
 * without the features, the portable copy).  rt__torus_hit_copy: one copy
 * by number (0 portable, 1 fma + AVX2, 2 fma + AVX-512), for the test that
 * they agree bit for bit; -1 when this build or CPU has no such copy. */
static int torus_hit_portable(double r, const rt_ray *ray,
                              rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
    return torus_hit(r, ray, hits, 0);
}

#if TORUS_COPIES
__attribute__((target("avx2,fma")))
static int torus_hit_fma(double r, const rt_ray *ray, rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
    return torus_hit(r, ray, hits, 1);
}

__attribute__((target("avx512f,fma")))
static int torus_hit_avx512(double r, const rt_ray *ray,
                            rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
    return torus_hit(r, ray, hits, 1);
}
#endif

int rt__torus_hit_copy(int copy, double r, const rt_ray *ray,
                       rt_hitinfo hits[RT_TORUS_MAX_HITS]);
int rt__torus_hit_copy(int copy, double r, const rt_ray *ray,
                       rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
    if (copy == 0)
        return torus_hit_portable(r, ray, hits);
#if TORUS_COPIES
    __builtin_cpu_init();
    if (copy == 1 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        return torus_hit_fma(r, ray, hits);
    if (copy == 2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma"))
        return torus_hit_avx512(r, ray, hits);
#endif
    return -1;
}

int rt_torus_hit(double r, const rt_ray *ray, rt_hitinfo hits[RT_TORUS_MAX_HITS])
{
#if TORUS_COPIES
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma"))
        return torus_hit_avx512(r, ray, hits);
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        return torus_hit_fma(r, ray, hits);
#endif
    return torus_hit_portable(r, ray, hits);
}
