/* Real roots of polynomials of degree <= 4: see solve/solve.h. */
#include <float.h>
#include <math.h>
#include "solve/solve.h"

/* ---- tolerances: the only ones in this file -------------------------------
 * Horner's rule for a degree-n polynomial rounds 2n times; the computed value
 * is then within gamma_2n * sum |a_i| |x|^i of the exact one (Higham, Accuracy
 * and Stability of Numerical Algorithms, 5.1).  DBL_EPSILON is two units of
 * roundoff, so this factor has a safety margin of two. */
#define POLY_EVAL_ERR_PER_DEGREE (2.0 * DBL_EPSILON)
/* Newton stops once a step changes x by no more than this, relative: at that
 * point (quadratic convergence) the next iterate would agree to the last ulp. */
#define POLY_STEP_REL_TOL (2.0 * DBL_EPSILON)
/* Newton/bisection halves the bracket at worst; the iteration also stops when
 * the bracket has shrunk to adjacent doubles.  This cap is only a backstop
 * (bisecting a bracket around 0 down to the subnormals takes ~1100 steps). */
#define POLY_MAX_ITER 1200

double rt__poly_eval(const double *coef, int degree, double x, double *deriv,
                     double *err_bound)
{
    double f = coef[degree], df = 0.0, mag = fabs(coef[degree]);
    double ax = fabs(x);
    for (int i = degree - 1; i >= 0; i--) {
        df = df * x + f;
        f = f * x + coef[i];
        mag = mag * ax + fabs(coef[i]);
    }
    if (deriv)
        *deriv = df;
    if (err_bound)
        *err_bound = POLY_EVAL_ERR_PER_DEGREE * degree * mag;
    return f;
}

/* 2^-e with 2^e ~ the largest magnitude, so the scaled values are O(1);
 * multiplying by a power of two is exact (barring underflow of the tiny). */
static double pow2_scale(const double *v, int n)
{
    double m = 0.0;
    int e;
    for (int i = 0; i < n; i++)
        if (fabs(v[i]) > m)
            m = fabs(v[i]);
    if (m == 0.0 || !isfinite(m))
        return 1.0;
    (void)frexp(m, &e);
    return ldexp(1.0, -e);
}

int rt__solve_quadratic(double a, double b, double c, double roots[2])
{
    double v[3], k, p, dp, q, dq, disc, h, x0, x1;
    v[0] = a; v[1] = b; v[2] = c;
    if (!isfinite(a) || !isfinite(b) || !isfinite(c))
        return 0;
    k = pow2_scale(v, 3);
    a *= k; b *= k; c *= k;
    if (a == 0.0) {
        if (b == 0.0)
            return 0;
        roots[0] = -c / b;
        return 1;
    }
    /* b² − 4ac with the rounding errors of both products recovered by FMA
     * (Kahan): exact to a few ulps even when b² ≈ 4ac (near-double roots). */
    p = b * b;
    dp = fma(b, b, -p);
    q = (4.0 * a) * c;
    dq = fma(4.0 * a, c, -q);
    disc = (p - q) + (dp - dq);
    if (disc < 0.0)
        return 0;
    if (disc == 0.0) {
        roots[0] = -b / (2.0 * a);
        return 1;
    }
    /* no cancellation: h has the sign of b and |h| >= |b|/2 */
    h = -0.5 * (b + copysign(sqrt(disc), b));
    x0 = h / a;
    x1 = c / h;
    if (x0 > x1) { double t = x0; x0 = x1; x1 = t; }
    roots[0] = x0;
    roots[1] = x1;
    return x0 == x1 ? 1 : 2;
}

double rt__poly_refine_root(const double *coef, int degree, double a, double b,
                            int sign_a, double fa, double fb)
{
    double x, f, df, eb, xn;
    /* first guess: regula falsi (the midpoint if the values are unhelpful) */
    x = a + (b - a) * (fa / (fa - fb));
    if (!(x > a && x < b))
        x = 0.5 * (a + b);
    for (int it = 0; it < POLY_MAX_ITER; it++) {
        f = rt__poly_eval(coef, degree, x, &df, &eb);
        if (f == 0.0)
            return x;
        if ((f > 0) == (sign_a > 0))
            a = x;
        else
            b = x;
        xn = x - f / df;
        if (!(xn > a && xn < b)) {          /* Newton left the bracket: bisect */
            xn = 0.5 * (a + b);
            if (xn == a || xn == b)          /* adjacent doubles: done        */
                return fabs(f) <= eb ? x : xn;
        } else if (fabs(f) <= eb || fabs(xn - x) <= POLY_STEP_REL_TOL * fabs(xn)) {
            return xn;                       /* converged / in rounding noise  */
        }
        x = xn;
    }
    return x;
}

static int roots_rec(const double *c, int n, double lo, double hi,
                     double *roots)
{
    double d[RT__POLY_MAX_DEGREE], crit[RT__POLY_MAX_DEGREE];
    double pts[RT__POLY_MAX_DEGREE + 2], val[RT__POLY_MAX_DEGREE + 2];
    int sgn[RT__POLY_MAX_DEGREE + 2];
    int k, np = 0, nr = 0, last = -1, zero = -1;

    if (n == 1) {
        double x = -c[0] / c[1];
        if (x >= lo && x <= hi) {
            roots[0] = x;
            return 1;
        }
        return 0;
    }
    if (n == 2) {
        double q[2];
        k = rt__solve_quadratic(c[2], c[1], c[0], q);
        for (int i = 0; i < k; i++)
            if (q[i] >= lo && q[i] <= hi)
                roots[nr++] = q[i];
        return nr;
    }
    for (int i = 0; i < n; i++)
        d[i] = (i + 1) * c[i + 1];
    k = roots_rec(d, n - 1, lo, hi, crit);
    pts[np++] = lo;
    for (int i = 0; i < k; i++)
        if (crit[i] > pts[np - 1] && crit[i] < hi)
            pts[np++] = crit[i];
    if (hi > lo)
        pts[np++] = hi;
    for (int i = 0; i < np; i++) {
        double eb;
        val[i] = rt__poly_eval(c, n, pts[i], NULL, &eb);
        sgn[i] = val[i] > eb ? 1 : val[i] < -eb ? -1 : 0;
    }
    /* Walk the points: a sign change between two consecutive non-zero points
     * brackets one root; a point whose value is zero within rounding is a
     * root itself (a touching root, or the crossing when it lies between
     * opposite signs). */
    for (int i = 0; i < np && nr < n; i++) {
        if (sgn[i] == 0) {
            if (zero < 0)
                zero = i;
            continue;
        }
        if (zero >= 0)
            roots[nr++] = pts[zero];
        else if (last >= 0 && sgn[i] != sgn[last])
            roots[nr++] = rt__poly_refine_root(c, n, pts[last], pts[i],
                                               sgn[last], val[last], val[i]);
        zero = -1;
        last = i;
    }
    if (zero >= 0 && nr < n)
        roots[nr++] = pts[zero];
    return nr;
}

int rt__poly_roots(const double *coef, int degree, double lo, double hi,
                   double *roots)
{
    double c[RT__POLY_MAX_DEGREE + 1], k;
    int n = degree;

    if (n < 0 || n > RT__POLY_MAX_DEGREE || isnan(lo) || isnan(hi))
        return 0;
    for (int i = 0; i <= n; i++) {
        if (!isfinite(coef[i]))
            return 0;
        c[i] = coef[i];
    }
    while (n > 0 && c[n] == 0.0)
        n--;
    if (n == 0)
        return 0;
    k = pow2_scale(c, n + 1);
    for (int i = 0; i <= n; i++)
        c[i] *= k;
    if (!isfinite(lo) || !isfinite(hi)) {
        /* Fujiwara: every root has |x| <= 2 max_i |c_i / c_n|^(1/(n-i)),
         * with c_0 halved. */
        double bound = 0.0;
        for (int i = 0; i < n; i++) {
            double ratio = fabs(c[i] / c[n]) * (i == 0 ? 0.5 : 1.0);
            double b = pow(ratio, 1.0 / (n - i));
            if (b > bound)
                bound = b;
        }
        bound *= 2.0;
        if (!isfinite(bound))
            bound = DBL_MAX;
        if (lo < -bound)
            lo = -bound;
        if (hi > bound)
            hi = bound;
    }
    if (!(lo <= hi))
        return 0;
    return roots_rec(c, n, lo, hi, roots);
}

int rt__solve_cubic(const double coef[4], double lo, double hi, double roots[3])
{
    return rt__poly_roots(coef, 3, lo, hi, roots);
}

int rt__solve_quartic(const double coef[5], double lo, double hi,
                      double roots[4])
{
    return rt__poly_roots(coef, 4, lo, hi, roots);
}
