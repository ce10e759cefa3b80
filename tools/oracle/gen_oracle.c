/*
 * tools/oracle/gen_oracle.c — the high-precision reference ("oracle") for the
 * hit routines of rt's generic shapes (include/rt/shapes.h).
 *
 * Not part of the library: needs GMP and MPFR (Debian libgmp-dev,
 * libmpfr-dev).  Build and run through tools/oracle/run.sh, or by hand:
 *
 *   gcc -std=c99 -O2 -Wall -Wextra -Wpedantic tools/oracle/gen_oracle.c \
 *       -o gen_oracle -lmpfr -lgmp -lm
 *   ./gen_oracle OUTDIR          # writes OUTDIR/<shape>.txt
 *
 * What it does.  For every shape it generates, from a seeded splitmix64
 * generator (seed = FNV-1a hash of "shape/family", so each family is
 * reproducible on its own), a few hundred rays per case family.  The rays are
 * double-precision inputs S, c (c deliberately not unit length) and are
 * written as C99 hex floats (%a), so the test reads back exactly the numbers
 * the oracle used.  For each ray it computes every boundary event at t > 0:
 *
 *  - the implicit polynomials along the ray (sphere: |S+ct|^2 - 1; tapered
 *    cylinder side: x^2 + y^2 - (1 + (s-1) z)^2; torus:
 *    (|P|^2 + 1 - r^2)^2 - 4 (x^2 + y^2); the planes of the disks, faces and
 *    the plane z = 0) are built with EXACT rational coefficients (GMP mpq: a
 *    double is a dyadic rational);
 *  - real roots: Yun's square-free decomposition in Q[t] gives every
 *    distinct root its exact multiplicity; each square-free factor's roots are
 *    isolated by the roots of its derivative (recursively: between two
 *    critical points a polynomial is monotone) and refined by bracketed
 *    Newton in MPFR at PREC = 1024 bits.  Rational events (disks, cube faces,
 *    planes) are kept exact;
 *  - pieces are clipped exactly (the side to 0 <= z <= 1, the disks by their
 *    radius, the faces by the other two coordinates); coincident events (a
 *    ray through the rim or an edge) are merged by exact equality tests and
 *    report every surface that meets there;
 *  - each event is classified by the in/out status of the solid just before
 *    and just after it, derived exactly from the multiplicity and the sign of
 *    the first non-vanishing derivative of every constraint (g < 0 inside):
 *    status changes -> crossing (with is_entering), else touch.  For
 *    square/disk a hit exactly on the rim is "boundary" (optional); for an
 *    open tube, a hit on the rim of the open end is "boundary" too.
 *
 * Rays that start exactly on a boundary or run inside a boundary plane are
 * rejected and re-drawn (their hits are not well defined).
 *
 * Output: see the header written by write_header() (one ray per line).
 * For each event:  kind  entering  mask  t_hi  ulpfrac  drel  m  t_dec
 *   kind     C = crossing (must be reported), T = touch (tangent, even
 *            multiplicity or convex touch: may be reported, as an
 *            entering/exiting pair, or not), B = boundary of a square/disk/
 *            open rim (may be reported or not)
 *   entering 1/0 for C (enters the solid / the half-space z <= 0), -1 else
 *   mask     bit i set = surface id i is a correct answer here
 *   t_hi     the exact root rounded to nearest double (%a)
 *   ulpfrac  (t_exact - t_hi) / ulp(t_hi), ulp(x) = 2^(e-53) for
 *            x = m 2^e, 0.5 <= m < 1
 *   drel     conditioning: estimated relative error of t from evaluating the
 *            implicit function in double (min over j of
 *            (j! u g(t) / |f^(j)(t)|)^(1/j) / t, g = the expanded implicit
 *            polynomial with all terms made non-negative, u = 2^-53).  An
 *            upper estimate (pessimistic for far origins); the test uses it
 *            only to size the tolerance that matches hits to roots
 *   m        multiplicity of the root of the defining polynomial (written as
 *            1 for exact rational events: disks, faces, planes, rims)
 *   t_dec    the exact root to 25 significant digits
 *
 * The generator is checked independently by check_oracle.c (exact rational
 * arithmetic and Sturm sequences): run.sh runs both.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include <stdarg.h>
#include <math.h>
#include <gmp.h>
#include <mpfr.h>

#define PREC 1024
#define MAXD 8
#define MAXEV 16

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "gen_oracle: FATAL: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    exit(1);
}

/* ------------------------------------------------------------------------
 * splitmix64 (Steele, Lea, Flood 2014), the reference constants.
 * ------------------------------------------------------------------------ */
static uint64_t rng_state;
static uint64_t next64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static double urand(void) { return (double)(next64() >> 11) * 0x1p-53; }
static double urange(double a, double b) { return a + (b - a) * urand(); }
static int irand(int n) { return (int)(urand() * n); }
static double rsign(void) { return (next64() & 1) ? 1.0 : -1.0; }
static uint64_t fnv1a(const char *s)
{
    uint64_t h = 0xcbf29ce484222325ull;
    while (*s) { h ^= (unsigned char)*s++; h *= 0x100000001b3ull; }
    return h;
}
/* a fixed-point number k / 2^20, |k| <= 2^20 * a: exact sums with small P */
static double fix20(double a) { return floor(urange(-a, a) * 1048576.0) / 1048576.0; }

static void rnd_unit(double v[3])
{
    double n;
    do {
        v[0] = urange(-1, 1); v[1] = urange(-1, 1); v[2] = urange(-1, 1);
        n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    } while (n > 1 || n < 1e-4);
    n = sqrt(n);
    v[0] /= n; v[1] /= n; v[2] /= n;
}
/* uniformly random rotation from a random unit quaternion */
static void rnd_rot(double R[3][3])
{
    double q[4], n, w, x, y, z;
    do {
        q[0] = urange(-1, 1); q[1] = urange(-1, 1); q[2] = urange(-1, 1); q[3] = urange(-1, 1);
        n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    } while (n > 1 || n < 1e-4);
    n = sqrt(n);
    w = q[0] / n; x = q[1] / n; y = q[2] / n; z = q[3] / n;
    R[0][0] = 1 - 2 * (y * y + z * z); R[0][1] = 2 * (x * y - w * z); R[0][2] = 2 * (x * z + w * y);
    R[1][0] = 2 * (x * y + w * z); R[1][1] = 1 - 2 * (x * x + z * z); R[1][2] = 2 * (y * z - w * x);
    R[2][0] = 2 * (x * z - w * y); R[2][1] = 2 * (y * z + w * x); R[2][2] = 1 - 2 * (x * x + y * y);
}
/* rotation by a random angle about coordinate axis `ax` (that coordinate of
 * a rotated vector stays exactly the same in floating point) */
static void rnd_rot_axis(double R[3][3], int ax)
{
    double a = urange(0, 6.283185307179586), co = cos(a), si = sin(a);
    int i = (ax + 1) % 3, j = (ax + 2) % 3, p, q;
    for (p = 0; p < 3; p++)
        for (q = 0; q < 3; q++)
            R[p][q] = (p == q) ? 1.0 : 0.0;
    R[i][i] = co; R[i][j] = -si; R[j][i] = si; R[j][j] = co;
}
static void apply(double R[3][3], double v[3])
{
    double w[3];
    int i;
    for (i = 0; i < 3; i++)
        w[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
    v[0] = w[0]; v[1] = w[1]; v[2] = w[2];
}

/* ------------------------------------------------------------------------
 * Polynomials in t with exact rational coefficients.
 * ------------------------------------------------------------------------ */
typedef struct { int deg; mpq_t c[MAXD + 1]; } qp;   /* deg -1: the zero poly */

static void qp_init(qp *p) { int i; p->deg = -1; for (i = 0; i <= MAXD; i++) mpq_init(p->c[i]); }
static void qp_clear(qp *p) { int i; for (i = 0; i <= MAXD; i++) mpq_clear(p->c[i]); }
static void qp_zero(qp *p) { int i; for (i = 0; i <= MAXD; i++) mpq_set_ui(p->c[i], 0, 1); p->deg = -1; }
static void qp_fix(qp *p) { while (p->deg >= 0 && mpq_sgn(p->c[p->deg]) == 0) p->deg--; }
static void qp_set(qp *d, const qp *s)
{
    int i;
    if (d == s) return;
    qp_zero(d);
    for (i = 0; i <= s->deg; i++) mpq_set(d->c[i], s->c[i]);
    d->deg = s->deg;
}
static void qp_lin(qp *p, double a0, double a1)
{
    qp_zero(p);
    mpq_set_d(p->c[0], a0); mpq_set_d(p->c[1], a1);
    p->deg = 1; qp_fix(p);
}
static void qp_add_scaled(qp *r, const qp *a, const qp *b, long sb)  /* r = a + sb*b */
{
    qp t; int i, n = a->deg > b->deg ? a->deg : b->deg;
    mpq_t m; mpq_init(m);
    qp_init(&t);
    for (i = 0; i <= n; i++) {
        if (i <= a->deg) mpq_set(t.c[i], a->c[i]);
        if (i <= b->deg) {
            mpq_set_si(m, sb, 1); mpq_mul(m, m, b->c[i]); mpq_add(t.c[i], t.c[i], m);
        }
    }
    t.deg = n; qp_fix(&t);
    qp_set(r, &t);
    qp_clear(&t); mpq_clear(m);
}
static void qp_mul(qp *r, const qp *a, const qp *b)
{
    qp t; int i, j;
    mpq_t m; mpq_init(m);
    qp_init(&t);
    if (a->deg >= 0 && b->deg >= 0) {
        if (a->deg + b->deg > MAXD) die("degree overflow");
        for (i = 0; i <= a->deg; i++)
            for (j = 0; j <= b->deg; j++) {
                mpq_mul(m, a->c[i], b->c[j]); mpq_add(t.c[i + j], t.c[i + j], m);
            }
        t.deg = a->deg + b->deg; qp_fix(&t);
    }
    qp_set(r, &t);
    qp_clear(&t); mpq_clear(m);
}
static void qp_add_const(qp *p, const mpq_t k)
{
    mpq_add(p->c[0], p->c[0], k);
    if (p->deg < 0) p->deg = 0;
    qp_fix(p);
}
static void qp_deriv(qp *r, const qp *a)
{
    qp t; int i;
    mpq_t m; mpq_init(m);
    qp_init(&t);
    for (i = 1; i <= a->deg; i++) {
        mpq_set_si(m, i, 1); mpq_mul(t.c[i - 1], a->c[i], m);
    }
    t.deg = a->deg - 1; if (t.deg < -1) t.deg = -1;
    qp_fix(&t);
    qp_set(r, &t);
    qp_clear(&t); mpq_clear(m);
}
static void qp_divrem(qp *q, qp *r, const qp *a, const qp *b)
{
    qp qq, rr; int i, sh;
    mpq_t co, m; mpq_init(co); mpq_init(m);
    if (b->deg < 0) die("division by the zero polynomial");
    qp_init(&qq); qp_init(&rr);
    qp_set(&rr, a);
    while (rr.deg >= b->deg) {
        sh = rr.deg - b->deg;
        mpq_div(co, rr.c[rr.deg], b->c[b->deg]);
        mpq_set(qq.c[sh], co);
        if (qq.deg < sh) qq.deg = sh;
        for (i = 0; i <= b->deg; i++) {
            mpq_mul(m, co, b->c[i]); mpq_sub(rr.c[i + sh], rr.c[i + sh], m);
        }
        mpq_set_ui(rr.c[rr.deg], 0, 1);
        rr.deg--; qp_fix(&rr);
    }
    if (q) qp_set(q, &qq);
    if (r) qp_set(r, &rr);
    qp_clear(&qq); qp_clear(&rr); mpq_clear(co); mpq_clear(m);
}
static void qp_monic(qp *p)
{
    int i;
    mpq_t l; mpq_init(l);
    if (p->deg >= 0) {
        mpq_set(l, p->c[p->deg]);
        for (i = 0; i <= p->deg; i++) mpq_div(p->c[i], p->c[i], l);
    }
    mpq_clear(l);
}
static void qp_gcd(qp *g, const qp *a, const qp *b)
{
    qp x, y, r;
    qp_init(&x); qp_init(&y); qp_init(&r);
    qp_set(&x, a); qp_set(&y, b);
    while (y.deg >= 0) {
        qp_divrem(NULL, &r, &x, &y);
        qp_set(&x, &y); qp_set(&y, &r);
    }
    qp_monic(&x);
    qp_set(g, &x);
    qp_clear(&x); qp_clear(&y); qp_clear(&r);
}
static int qp_sgn_q(const qp *p, const mpq_t x)
{
    int i, s;
    mpq_t y; mpq_init(y);
    for (i = p->deg; i >= 0; i--) { mpq_mul(y, y, x); mpq_add(y, y, p->c[i]); }
    s = mpq_sgn(y);
    mpq_clear(y);
    return s;
}
/* y = p(x) and (optionally) maj = sum |c_i| |x|^i, in MPFR */
static void qp_eval_fr(mpfr_t y, mpfr_t maj, const qp *p, const mpfr_t x)
{
    int i;
    mpfr_t c, ax, yy, mm;
    mpfr_inits2(PREC, c, ax, yy, mm, (mpfr_ptr)0);
    mpfr_set_ui(yy, 0, MPFR_RNDN); mpfr_set_ui(mm, 0, MPFR_RNDN);
    mpfr_abs(ax, x, MPFR_RNDN);
    for (i = p->deg; i >= 0; i--) {
        mpfr_set_q(c, p->c[i], MPFR_RNDN);
        mpfr_mul(yy, yy, x, MPFR_RNDN); mpfr_add(yy, yy, c, MPFR_RNDN);
        mpfr_abs(c, c, MPFR_RNDN);
        mpfr_mul(mm, mm, ax, MPFR_RNDN); mpfr_add(mm, mm, c, MPFR_RNDN);
    }
    mpfr_set(y, yy, MPFR_RNDN);
    if (maj) mpfr_set(maj, mm, MPFR_RNDN);
    mpfr_clears(c, ax, yy, mm, (mpfr_ptr)0);
}
/* sign of p(x), dying if it cannot be decided at this precision */
static int qp_sgn_fr(const qp *p, const mpfr_t x, const char *what)
{
    int s;
    mpfr_t y, m;
    mpfr_inits2(PREC, y, m, (mpfr_ptr)0);
    qp_eval_fr(y, m, p, x);
    mpfr_mul_2si(m, m, -(PREC - 120), MPFR_RNDN);
    mpfr_abs(y, y, MPFR_RNDN);
    if (mpfr_cmp(y, m) <= 0 && !mpfr_zero_p(m))
        die("undecidable sign (%s)", what);
    qp_eval_fr(y, NULL, p, x);
    s = mpfr_sgn(y);
    mpfr_clears(y, m, (mpfr_ptr)0);
    return s;
}

/* ------------------------------------------------------------------------
 * Real roots.
 * ------------------------------------------------------------------------ */
static int roots_distinct(const qp *f, mpfr_t *out);

static void refine(const qp *p, const qp *dp, const mpfr_t a, const mpfr_t b, int sa, mpfr_t out)
{
    mpfr_t lo, hi, x, fx, dfx, xn, w, tol;
    int it, ok = 0;
    mpfr_inits2(PREC, lo, hi, x, fx, dfx, xn, w, tol, (mpfr_ptr)0);
    mpfr_set(lo, a, MPFR_RNDN); mpfr_set(hi, b, MPFR_RNDN);
    mpfr_add(x, lo, hi, MPFR_RNDN); mpfr_div_2ui(x, x, 1, MPFR_RNDN);
    for (it = 0; it < 6 * PREC; it++) {
        qp_eval_fr(fx, NULL, p, x);
        if (mpfr_zero_p(fx)) { ok = 1; break; }
        if (mpfr_sgn(fx) == sa) mpfr_set(lo, x, MPFR_RNDN); else mpfr_set(hi, x, MPFR_RNDN);
        qp_eval_fr(dfx, NULL, dp, x);
        if (!mpfr_zero_p(dfx)) {
            mpfr_div(xn, fx, dfx, MPFR_RNDN);
            mpfr_sub(xn, x, xn, MPFR_RNDN);
        } else {
            mpfr_set(xn, lo, MPFR_RNDN);
        }
        /* keep the step inside the bracket (lo, hi), in either order */
        if (!((mpfr_cmp(xn, lo) > 0 && mpfr_cmp(xn, hi) < 0) ||
              (mpfr_cmp(xn, lo) < 0 && mpfr_cmp(xn, hi) > 0))) {
            mpfr_add(xn, lo, hi, MPFR_RNDN); mpfr_div_2ui(xn, xn, 1, MPFR_RNDN);
        }
        mpfr_sub(w, xn, x, MPFR_RNDN); mpfr_abs(w, w, MPFR_RNDN);
        mpfr_abs(tol, xn, MPFR_RNDN); mpfr_mul_2si(tol, tol, -(PREC - 24), MPFR_RNDN);
        mpfr_set(x, xn, MPFR_RNDN);
        if (mpfr_cmp(w, tol) <= 0) { ok = 1; break; }
        mpfr_sub(w, hi, lo, MPFR_RNDN); mpfr_abs(w, w, MPFR_RNDN);
        if (mpfr_cmp(w, tol) <= 0) { ok = 1; break; }
    }
    if (!ok) die("root refinement did not converge");
    mpfr_set(out, x, MPFR_RNDN);
    mpfr_clears(lo, hi, x, fx, dfx, xn, w, tol, (mpfr_ptr)0);
}

static void sort_fr(mpfr_t *v, int *m, int n)
{
    int i, j;
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && mpfr_cmp(v[j - 1], v[j]) > 0; j--) {
            mpfr_swap(v[j - 1], v[j]);
            if (m) { int t = m[j - 1]; m[j - 1] = m[j]; m[j] = t; }
        }
}

/* distinct real roots of a square-free polynomial, increasing */
static int roots_sqfree(const qp *p, mpfr_t *out)
{
    int n = 0, nc, i, j, sa, sb;
    if (p->deg <= 0) return 0;
    if (p->deg == 1) {
        mpq_t x; mpq_init(x);
        mpq_div(x, p->c[0], p->c[1]); mpq_neg(x, x);
        mpfr_set_q(out[0], x, MPFR_RNDN);
        mpq_clear(x);
        return 1;
    }
    if (p->deg == 2) {
        mpq_t D, m; mpfr_t sq, b, q, a2, a0;
        mpq_init(D); mpq_init(m);
        mpq_mul(D, p->c[1], p->c[1]);
        mpq_mul(m, p->c[2], p->c[0]);
        mpz_mul_ui(mpq_numref(m), mpq_numref(m), 4); mpq_canonicalize(m);
        mpq_sub(D, D, m);
        if (mpq_sgn(D) < 0) { mpq_clear(D); mpq_clear(m); return 0; }
        if (mpq_sgn(D) == 0) die("square-free quadratic with a double root");
        mpfr_inits2(PREC, sq, b, q, a2, a0, (mpfr_ptr)0);
        mpfr_set_q(sq, D, MPFR_RNDN); mpfr_sqrt(sq, sq, MPFR_RNDN);
        mpfr_set_q(b, p->c[1], MPFR_RNDN);
        mpfr_set_q(a2, p->c[2], MPFR_RNDN);
        mpfr_set_q(a0, p->c[0], MPFR_RNDN);
        if (mpfr_sgn(b) >= 0) mpfr_add(q, b, sq, MPFR_RNDN); else mpfr_sub(q, b, sq, MPFR_RNDN);
        mpfr_div_2si(q, q, 1, MPFR_RNDN); mpfr_neg(q, q, MPFR_RNDN);
        mpfr_div(out[0], q, a2, MPFR_RNDN);
        mpfr_div(out[1], a0, q, MPFR_RNDN);
        sort_fr(out, NULL, 2);
        mpfr_clears(sq, b, q, a2, a0, (mpfr_ptr)0);
        mpq_clear(D); mpq_clear(m);
        return 2;
    }
    {
        qp d; mpfr_t pts[MAXD + 2], B, y; mpq_t r;
        qp_init(&d); mpq_init(r);
        for (i = 0; i < MAXD + 2; i++) mpfr_init2(pts[i], PREC);
        mpfr_inits2(PREC, B, y, (mpfr_ptr)0);
        qp_deriv(&d, p);
        nc = roots_distinct(&d, pts + 1);
        /* Cauchy bound 1 + max |c_i / c_n| */
        mpfr_set_ui(B, 0, MPFR_RNDN);
        for (i = 0; i < p->deg; i++) {
            mpq_div(r, p->c[i], p->c[p->deg]); mpq_abs(r, r);
            mpfr_set_q(y, r, MPFR_RNDU);
            if (mpfr_cmp(y, B) > 0) mpfr_set(B, y, MPFR_RNDN);
        }
        mpfr_add_ui(B, B, 2, MPFR_RNDU);
        mpfr_neg(pts[0], B, MPFR_RNDN);
        mpfr_set(pts[nc + 1], B, MPFR_RNDN);
        for (j = 0; j <= nc; j++) {
            sa = qp_sgn_fr(p, pts[j], "critical point");
            sb = qp_sgn_fr(p, pts[j + 1], "critical point");
            if (sa * sb < 0) refine(p, &d, pts[j], pts[j + 1], sa, out[n++]);
        }
        for (i = 0; i < MAXD + 2; i++) mpfr_clear(pts[i]);
        mpfr_clears(B, y, (mpfr_ptr)0);
        qp_clear(&d); mpq_clear(r);
    }
    return n;
}

static int roots_distinct(const qp *f, mpfr_t *out)
{
    qp d, g, h;
    int n;
    if (f->deg <= 0) return 0;
    qp_init(&d); qp_init(&g); qp_init(&h);
    qp_deriv(&d, f); qp_gcd(&g, f, &d); qp_divrem(&h, NULL, f, &g);
    n = roots_sqfree(&h, out);
    qp_clear(&d); qp_clear(&g); qp_clear(&h);
    return n;
}

/* all distinct real roots with their exact multiplicities (Yun), increasing */
static int roots_mult(const qp *f, mpfr_t *out, int *mult)
{
    qp a, b, c, d, fp, t;
    int n = 0, i = 1, k, nr;
    mpfr_t tmp[MAXD];
    if (f->deg <= 0) return 0;
    for (k = 0; k < MAXD; k++) mpfr_init2(tmp[k], PREC);
    qp_init(&a); qp_init(&b); qp_init(&c); qp_init(&d); qp_init(&fp); qp_init(&t);
    qp_deriv(&fp, f);
    qp_gcd(&a, f, &fp);
    qp_divrem(&b, NULL, f, &a);
    qp_divrem(&c, NULL, &fp, &a);
    qp_deriv(&t, &b); qp_add_scaled(&d, &c, &t, -1);
    while (b.deg > 0) {
        qp_gcd(&a, &b, &d);
        nr = roots_sqfree(&a, tmp);
        for (k = 0; k < nr; k++) { mpfr_set(out[n], tmp[k], MPFR_RNDN); mult[n] = i; n++; }
        qp_divrem(&b, NULL, &b, &a);
        qp_divrem(&c, NULL, &d, &a);
        qp_deriv(&t, &b); qp_add_scaled(&d, &c, &t, -1);
        i++;
        if (i > MAXD + 1) die("Yun did not terminate");
    }
    sort_fr(out, mult, n);
    for (k = 0; k < MAXD; k++) mpfr_clear(tmp[k]);
    qp_clear(&a); qp_clear(&b); qp_clear(&c); qp_clear(&d); qp_clear(&fp); qp_clear(&t);
    return n;
}

/* ------------------------------------------------------------------------
 * Shapes: pieces (implicit functions f along the ray, g < 0 inside for the
 * solids), their majorants, and the events.
 * ------------------------------------------------------------------------ */
enum { SH_SPHERE, SH_CUBE, SH_CYLINDER, SH_FRUSTUM, SH_CONE, SH_PLANE, SH_SQUARE,
       SH_DISK, SH_TORUS, SH_COUNT };
static const char *shape_name[SH_COUNT] = {
    "sphere", "cube", "cylinder", "frustum", "cone", "plane", "square", "disk", "torus"
};

typedef struct {
    double S[3], c[3];
    double param;       /* s (tapered cylinder) or r (torus); 0 otherwise */
    unsigned flags;     /* RT_CYL_OPEN_BASE = 1, RT_CYL_OPEN_CAP = 2 */
    int k;              /* family sub-parameter (grazing k, decade, ...) */
    int degenerate;     /* no computation: 0 hits expected */
} ray_t;

typedef struct {
    mpfr_t t; int has_q; mpq_t q;
    unsigned mask;      /* surfaces meeting here */
    int piece;          /* piece whose root this is when !has_q */
    int mult;
    int kind;           /* 'C', 'T', 'B' */
    int entering;
    double drel;
} event_t;

static event_t EV[MAXEV];
static int nev;

#define MAXP 6
static qp PF[MAXP], PG[MAXP];   /* piece polynomials (g < 0 inside) and majorants */
static int npiece;

static void lin_abs(qp *p, double a0, double a1) { qp_lin(p, fabs(a0), fabs(a1)); }

static void ev_add_q(const mpq_t q, int piece, unsigned mask)
{
    if (nev >= MAXEV) die("too many events");
    EV[nev].has_q = 1; mpq_set(EV[nev].q, q);
    mpfr_set_q(EV[nev].t, q, MPFR_RNDN);
    EV[nev].piece = piece; EV[nev].mask = mask; EV[nev].mult = 0;
    nev++;
}
static void ev_add_fr(const mpfr_t t, int piece, int mult, unsigned mask)
{
    if (nev >= MAXEV) die("too many events");
    EV[nev].has_q = 0; mpfr_set(EV[nev].t, t, MPFR_RNDN);
    EV[nev].piece = piece; EV[nev].mask = mask; EV[nev].mult = mult;
    nev++;
}
static void ev_swap(int i, int j)
{
    event_t tmp;
    if (i == j) return;
    memcpy(&tmp, &EV[i], sizeof tmp);      /* GMP/MPFR handles are movable */
    memcpy(&EV[i], &EV[j], sizeof tmp);
    memcpy(&EV[j], &tmp, sizeof tmp);
}
static void ev_sort(void)
{
    int i, j;
    for (i = 1; i < nev; i++)
        for (j = i; j > 0 && mpfr_cmp(EV[j - 1].t, EV[j].t) > 0; j--) ev_swap(j - 1, j);
}

/* are events i and j (adjacent) the same time?  Exact where possible. */
static int ev_same(int i, int j)
{
    event_t *a = &EV[i], *b = &EV[j];
    int same;
    mpfr_t d, s;
    if (a->has_q && b->has_q) same = mpq_equal(a->q, b->q);
    else if (a->has_q || b->has_q) {
        event_t *r = a->has_q ? a : b, *x = a->has_q ? b : a;
        same = qp_sgn_q(&PF[x->piece], r->q) == 0;
    } else same = 0;   /* distinct roots of one polynomial (only one irrational piece) */
    mpfr_inits2(PREC, d, s, (mpfr_ptr)0);
    mpfr_sub(d, a->t, b->t, MPFR_RNDN); mpfr_abs(d, d, MPFR_RNDN);
    mpfr_abs(s, a->t, MPFR_RNDN); mpfr_mul_2si(s, s, -(PREC / 2), MPFR_RNDN);
    /* a rational time that is a root of the side polynomial equals the side
     * root at hand only if it is that root (the roots are far apart) */
    if (same && !(a->has_q && b->has_q) && mpfr_cmp(d, s) > 0) same = 0;
    if (same && mpfr_cmp(d, s) > 0) die("exactly equal events that are numerically apart");
    if (!same && mpfr_cmp(d, s) <= 0) die("events too close to separate");
    mpfr_clears(d, s, (mpfr_ptr)0);
    return same;
}
static void ev_merge(void)
{
    int i = 0, j;
    ev_sort();
    while (i + 1 < nev) {
        if (ev_same(i, i + 1)) {
            if (!EV[i].has_q) ev_swap(i, i + 1);     /* keep the exact one */
            EV[i].mask |= EV[i + 1].mask;
            for (j = i + 1; j + 1 < nev; j++) ev_swap(j, j + 1);
            nev--;
        } else i++;
    }
}

/* signs of piece g just before / just after event e */
static void sign_pair(int pi, const event_t *e, int *before, int *after)
{
    const qp *g = &PF[pi];
    if (e->has_q) {
        int v = qp_sgn_q(g, e->q), m = 0;
        if (v) { *before = *after = v; return; }
        {
            qp d; qp_init(&d); qp_set(&d, g);
            while (v == 0) {
                qp_deriv(&d, &d); m++;
                if (d.deg < 0) die("constraint vanishes identically along the ray");
                v = qp_sgn_q(&d, e->q);
            }
            qp_clear(&d);
        }
        *after = v; *before = (m & 1) ? -v : v;
    } else if (e->piece == pi) {
        qp d; int k, v;
        qp_init(&d); qp_set(&d, g);
        for (k = 0; k < e->mult; k++) qp_deriv(&d, &d);
        v = qp_sgn_fr(&d, e->t, "derivative at a root");
        qp_clear(&d);
        *after = v; *before = (e->mult & 1) ? -v : v;
    } else {
        int v = qp_sgn_fr(g, e->t, "constraint at an event");
        *before = *after = v;
    }
}

static double piece_drel(int pi, const mpfr_t t)
{
    qp d; mpfr_t y, gm, w;
    double best = INFINITY, fact = 1;
    int j;
    qp_init(&d);
    mpfr_inits2(PREC, y, gm, w, (mpfr_ptr)0);
    qp_eval_fr(gm, NULL, &PG[pi], t);
    qp_set(&d, &PF[pi]);
    for (j = 1; j <= PF[pi].deg; j++) {
        double v;
        qp_deriv(&d, &d);
        fact *= j;
        qp_eval_fr(y, NULL, &d, t);
        mpfr_abs(y, y, MPFR_RNDN);
        if (mpfr_zero_p(y)) continue;
        mpfr_div(w, gm, y, MPFR_RNDN);
        mpfr_mul_d(w, w, fact * 0x1p-53, MPFR_RNDN);
        mpfr_rootn_ui(w, w, (unsigned long)j, MPFR_RNDN);
        v = mpfr_get_d(w, MPFR_RNDN);
        if (v < best) best = v;
    }
    mpfr_abs(w, t, MPFR_RNDN);
    best /= mpfr_get_d(w, MPFR_RNDN);
    mpfr_clears(y, gm, w, (mpfr_ptr)0);
    qp_clear(&d);
    return best;
}

/* classify the merged events by the solid status before/after */
static void classify_solid(void)
{
    int i, p, b, a, inb, ina;
    for (i = 0; i < nev; i++) {
        inb = ina = 1;
        for (p = 0; p < npiece; p++) {
            sign_pair(p, &EV[i], &b, &a);
            if (b >= 0) inb = 0;
            if (a >= 0) ina = 0;
        }
        if (inb != ina) { EV[i].kind = 'C'; EV[i].entering = ina; }
        else { EV[i].kind = 'T'; EV[i].entering = -1; }
    }
}

static void set_drel(void)
{
    int i, p;
    for (i = 0; i < nev; i++) {
        double d = 0;
        for (p = 0; p < npiece; p++)
            if (EV[i].mask & (1u << p)) {
                double v = piece_drel(p, EV[i].t);
                if (v > d) d = v;
            }
        EV[i].drel = d;
    }
}

static void P_lin(qp *p, const ray_t *r, int i) { qp_lin(p, r->S[i], r->c[i]); }

/* x^2+y^2+z^2 (exact) and its majorant */
static void sum_sq(qp *f, qp *g, const ray_t *r, int n)
{
    qp p; int i;
    qp_init(&p);
    qp_zero(f); qp_zero(g);
    for (i = 0; i < n; i++) {
        P_lin(&p, r, i); qp_mul(&p, &p, &p); qp_add_scaled(f, f, &p, 1);
        lin_abs(&p, r->S[i], r->c[i]); qp_mul(&p, &p, &p); qp_add_scaled(g, g, &p, 1);
    }
    qp_clear(&p);
}

/* returns -1: reject the ray; else the number of events */
static int build_events(int sh, const ray_t *r)
{
    mpfr_t rt[MAXD];
    int mult[MAXD], nr, i;
    mpq_t q, x, y, k;
    int reject = 0;

    nev = 0; npiece = 0;
    if (r->degenerate) return 0;
    for (i = 0; i < MAXD; i++) mpfr_init2(rt[i], PREC);
    mpq_inits(q, x, y, k, (mpq_ptr)0);

    if (sh == SH_SPHERE || sh == SH_TORUS) {
        npiece = 1;
        sum_sq(&PF[0], &PG[0], r, 3);
        mpq_set_si(k, -1, 1);
        if (sh == SH_SPHERE) {
            qp_add_const(&PF[0], k);
            mpq_neg(k, k); qp_add_const(&PG[0], k);
        } else {
            qp w, wg;
            qp_init(&w); qp_init(&wg);
            /* (|P|^2 + 1 - r^2)^2 - 4 (x^2 + y^2) */
            mpq_set_d(k, r->param); mpq_mul(k, k, k);
            mpq_neg(k, k);
            mpq_set_ui(x, 1, 1); mpq_add(k, k, x);        /* 1 - r^2 */
            qp_add_const(&PF[0], k);
            mpq_set_d(k, r->param); mpq_mul(k, k, k); mpq_add(k, k, x);   /* 1 + r^2 */
            qp_add_const(&PG[0], k);
            qp_mul(&PF[0], &PF[0], &PF[0]);
            qp_mul(&PG[0], &PG[0], &PG[0]);
            sum_sq(&w, &wg, r, 2);
            qp_add_scaled(&PF[0], &PF[0], &w, -4);
            qp_add_scaled(&PG[0], &PG[0], &wg, 4);
            qp_clear(&w); qp_clear(&wg);
        }
        if (PF[0].deg < 0 || mpq_sgn(PF[0].c[0]) == 0) { reject = 1; goto done; }
        nr = roots_mult(&PF[0], rt, mult);
        for (i = 0; i < nr; i++)
            if (mpfr_sgn(rt[i]) > 0) ev_add_fr(rt[i], 0, mult[i], 1u);
        ev_merge();
        classify_solid();
    } else if (sh == SH_CYLINDER || sh == SH_FRUSTUM || sh == SH_CONE) {
        double s = r->param;
        qp rho, w;
        mpq_t sm1;
        mpq_init(sm1);
        qp_init(&rho); qp_init(&w);
        npiece = 3;
        /* side: x^2 + y^2 - (1 + (s-1) z)^2 */
        sum_sq(&PF[0], &PG[0], r, 2);
        mpq_set_d(sm1, s); mpq_set_si(x, 1, 1); mpq_sub(sm1, sm1, x);
        P_lin(&rho, r, 2);
        mpq_mul(rho.c[0], rho.c[0], sm1); mpq_mul(rho.c[1], rho.c[1], sm1);
        qp_fix(&rho); qp_add_const(&rho, x);
        qp_mul(&w, &rho, &rho);
        qp_add_scaled(&PF[0], &PF[0], &w, -1);
        lin_abs(&rho, r->S[2], r->c[2]);
        mpq_abs(y, sm1);
        mpq_mul(rho.c[0], rho.c[0], y); mpq_mul(rho.c[1], rho.c[1], y);
        qp_fix(&rho); qp_add_const(&rho, x);
        qp_mul(&w, &rho, &rho);
        qp_add_scaled(&PG[0], &PG[0], &w, 1);
        /* base: -z < 0 inside; cap: z - 1 < 0 inside */
        qp_lin(&PF[1], -r->S[2], -r->c[2]); lin_abs(&PG[1], r->S[2], r->c[2]);
        qp_lin(&PF[2], r->S[2], r->c[2]); mpq_set_si(y, -1, 1); qp_add_const(&PF[2], y);
        lin_abs(&PG[2], r->S[2], r->c[2]); qp_add_const(&PG[2], x);
        if (PF[0].deg < 0 || mpq_sgn(PF[0].c[0]) == 0 || r->S[2] == 0 || r->S[2] == 1 ||
            (r->c[2] == 0 && (r->S[2] == 0 || r->S[2] == 1))) {
            reject = 1;
        } else {
            nr = roots_mult(&PF[0], rt, mult);
            for (i = 0; i < nr; i++) {
                mpfr_t z, tiny;
                int inslab;
                if (mpfr_sgn(rt[i]) <= 0) continue;
                mpfr_inits2(PREC, z, tiny, (mpfr_ptr)0);
                mpfr_mul_d(z, rt[i], r->c[2], MPFR_RNDN); mpfr_add_d(z, z, r->S[2], MPFR_RNDN);
                mpfr_set_d(tiny, fabs(r->S[2]) + 1, MPFR_RNDN);
                mpfr_mul_2si(tiny, tiny, -(PREC / 2), MPFR_RNDN);
                {
                    mpfr_t zz; mpfr_init2(zz, PREC);
                    mpfr_abs(zz, z, MPFR_RNDN);
                    if (mpfr_cmp(zz, tiny) <= 0) {
                        mpq_set_d(q, -r->S[2]); mpq_set_d(y, r->c[2]); mpq_div(q, q, y);
                        if (qp_sgn_q(&PF[0], q) != 0) die("side root numerically at z=0");
                        ev_add_q(q, 0, 1u << 0);
                        mpfr_clear(zz); mpfr_clears(z, tiny, (mpfr_ptr)0);
                        continue;
                    }
                    mpfr_sub_ui(zz, z, 1, MPFR_RNDN); mpfr_abs(zz, zz, MPFR_RNDN);
                    if (mpfr_cmp(zz, tiny) <= 0) {
                        mpq_set_d(q, 1); mpq_set_d(y, r->S[2]); mpq_sub(q, q, y);
                        mpq_set_d(y, r->c[2]); mpq_div(q, q, y);
                        if (qp_sgn_q(&PF[0], q) != 0) die("side root numerically at z=1");
                        ev_add_q(q, 0, 1u << 0);
                        mpfr_clear(zz); mpfr_clears(z, tiny, (mpfr_ptr)0);
                        continue;
                    }
                    mpfr_clear(zz);
                }
                inslab = mpfr_sgn(z) > 0 && mpfr_cmp_ui(z, 1) < 0;
                if (inslab) ev_add_fr(rt[i], 0, mult[i], 1u << 0);
                mpfr_clears(z, tiny, (mpfr_ptr)0);
            }
            if (r->c[2] != 0) {
                int disk;
                for (disk = 1; disk <= 2; disk++) {
                    double zp = disk == 1 ? 0.0 : 1.0;
                    if (disk == 2 && s == 0) continue;          /* the cone has no cap */
                    mpq_set_d(q, zp); mpq_set_d(y, r->S[2]); mpq_sub(q, q, y);
                    mpq_set_d(y, r->c[2]); mpq_div(q, q, y);
                    if (mpq_sgn(q) <= 0) continue;
                    /* x^2 + y^2 <= radius^2 */
                    {
                        mpq_t px, py, rad;
                        mpq_inits(px, py, rad, (mpq_ptr)0);
                        mpq_set_d(px, r->c[0]); mpq_mul(px, px, q); mpq_set_d(y, r->S[0]); mpq_add(px, px, y);
                        mpq_set_d(py, r->c[1]); mpq_mul(py, py, q); mpq_set_d(y, r->S[1]); mpq_add(py, py, y);
                        mpq_mul(px, px, px); mpq_mul(py, py, py); mpq_add(px, px, py);
                        mpq_set_d(rad, disk == 1 ? 1.0 : s); mpq_mul(rad, rad, rad);
                        if (mpq_cmp(px, rad) <= 0) ev_add_q(q, disk, 1u << disk);
                        mpq_clears(px, py, rad, (mpq_ptr)0);
                    }
                }
            }
            ev_merge();
            classify_solid();
            /* open ends */
            for (i = 0; i < nev; i++) {
                int d;
                for (d = 1; d <= 2; d++) {
                    unsigned open = d == 1 ? (r->flags & 1u) : (r->flags & 2u);
                    if (open && (EV[i].mask & (1u << d))) {
                        EV[i].mask &= ~(1u << d);
                        if (EV[i].mask) { EV[i].kind = 'B'; EV[i].entering = -1; }
                    }
                }
            }
            {
                int j = 0;
                for (i = 0; i < nev; i++)
                    if (EV[i].mask) { ev_swap(i, j); j++; }
                nev = j;
            }
        }
        mpq_clear(sm1);
        qp_clear(&rho); qp_clear(&w);
    } else if (sh == SH_CUBE) {
        int ax, sg;
        npiece = 6;
        for (ax = 0; ax < 3; ax++) {
            if (fabs(r->S[ax]) == 1) reject = 1;
            for (sg = 0; sg < 2; sg++) {
                int p = 2 * ax + sg;
                /* +face: x - 1 < 0 inside; -face: -x - 1 < 0 inside */
                if (sg == 0) qp_lin(&PF[p], r->S[ax], r->c[ax]);
                else qp_lin(&PF[p], -r->S[ax], -r->c[ax]);
                mpq_set_si(y, -1, 1); qp_add_const(&PF[p], y);
                lin_abs(&PG[p], r->S[ax], r->c[ax]); mpq_set_si(y, 1, 1); qp_add_const(&PG[p], y);
            }
        }
        if (!reject) {
            for (ax = 0; ax < 3; ax++) {
                if (r->c[ax] == 0) continue;
                for (sg = 0; sg < 2; sg++) {
                    int o, ok = 1;
                    mpq_set_si(q, sg == 0 ? 1 : -1, 1); mpq_set_d(y, r->S[ax]); mpq_sub(q, q, y);
                    mpq_set_d(y, r->c[ax]); mpq_div(q, q, y);
                    if (mpq_sgn(q) <= 0) continue;
                    for (o = 0; o < 3; o++) {
                        if (o == ax) continue;
                        mpq_set_d(x, r->c[o]); mpq_mul(x, x, q); mpq_set_d(y, r->S[o]); mpq_add(x, x, y);
                        mpq_abs(x, x);
                        if (mpq_cmp_ui(x, 1, 1) > 0) ok = 0;
                    }
                    if (ok) ev_add_q(q, 2 * ax + sg, 1u << (2 * ax + sg));
                }
            }
            ev_merge();
            classify_solid();
        }
    } else {  /* plane, square, disk */
        npiece = 1;
        P_lin(&PF[0], r, 2); lin_abs(&PG[0], r->S[2], r->c[2]);
        if (r->S[2] == 0) reject = 1;
        else if (r->c[2] != 0) {
            mpq_set_d(q, -r->S[2]); mpq_set_d(y, r->c[2]); mpq_div(q, q, y);
            if (mpq_sgn(q) > 0) {
                int cmp = -1;
                mpq_t px, py;
                mpq_inits(px, py, (mpq_ptr)0);
                mpq_set_d(px, r->c[0]); mpq_mul(px, px, q); mpq_set_d(y, r->S[0]); mpq_add(px, px, y);
                mpq_set_d(py, r->c[1]); mpq_mul(py, py, q); mpq_set_d(y, r->S[1]); mpq_add(py, py, y);
                if (sh == SH_SQUARE) {
                    mpq_abs(px, px); mpq_abs(py, py);
                    if (mpq_cmp(px, py) < 0) mpq_swap(px, py);
                    cmp = mpq_cmp_ui(px, 1, 1);
                } else if (sh == SH_DISK) {
                    mpq_mul(px, px, px); mpq_mul(py, py, py); mpq_add(px, px, py);
                    cmp = mpq_cmp_ui(px, 1, 1);
                }
                if (cmp <= 0) {
                    ev_add_q(q, 0, 1u);
                    EV[0].kind = cmp < 0 ? 'C' : 'B';
                    EV[0].entering = cmp < 0 ? (r->c[2] < 0) : -1;
                }
                mpq_clears(px, py, (mpq_ptr)0);
            }
        }
    }
    if (!reject) set_drel();
done:
    for (i = 0; i < MAXD; i++) mpfr_clear(rt[i]);
    mpq_clears(q, x, y, k, (mpq_ptr)0);
    return reject ? -1 : nev;
}

/* ------------------------------------------------------------------------
 * Output
 * ------------------------------------------------------------------------ */
static void write_header(FILE *f, int sh)
{
    fprintf(f, "# rt hit-routine oracle v1: shape=%s, generated by tools/oracle/gen_oracle.c "
               "(GMP/MPFR, %d bits); regenerate with tools/oracle/run.sh\n", shape_name[sh], PREC);
    fprintf(f, "# one ray per line: family k param flags Sx Sy Sz cx cy cz n, then n events of "
               "8 fields: kind entering mask t_hi ulpfrac drel mult t_dec\n");
    fprintf(f, "#  param = s (tapered cylinder) or r (torus), else 0; flags = RT_CYL_OPEN_* bits; "
               "doubles in %%a (exact); kind C=crossing (must be reported), T=touch, B=boundary "
               "(optional); mask = bit set of acceptable surface ids; "
               "t_exact = t_hi + ulpfrac*2^(e-53) with t_hi = m*2^e, 0.5<=m<1; "
               "drel = conditioning (relative error scale of t for a one-ulp input perturbation)\n");
}

static void write_ray(FILE *f, const char *fam, const ray_t *r)
{
    int i;
    fprintf(f, "%s %d %a %u %a %a %a %a %a %a %d", fam, r->k, r->param, r->flags,
            r->S[0], r->S[1], r->S[2], r->c[0], r->c[1], r->c[2], nev);
    for (i = 0; i < nev; i++) {
        mpfr_t d, u;
        double hi;
        long e;
        mpfr_inits2(PREC, d, u, (mpfr_ptr)0);
        hi = mpfr_get_d(EV[i].t, MPFR_RNDN);
        if (!(hi > 0) || !isfinite(hi)) die("event time not a positive finite double");
        mpfr_sub_d(d, EV[i].t, hi, MPFR_RNDN);
        mpfr_set_d(u, hi, MPFR_RNDN);
        mpfr_get_d_2exp(&e, u, MPFR_RNDN);
        mpfr_mul_2si(d, d, -(e - 53), MPFR_RNDN);
        fprintf(f, " %c %d %u %a %.6f %.3e %d ", EV[i].kind, EV[i].entering, EV[i].mask, hi,
                mpfr_get_d(d, MPFR_RNDN), EV[i].drel, EV[i].has_q ? 1 : EV[i].mult);
        mpfr_fprintf(f, "%.24Re", EV[i].t);
        mpfr_clears(d, u, (mpfr_ptr)0);
    }
    fputc('\n', f);
}

/* ------------------------------------------------------------------------
 * Ray families
 * ------------------------------------------------------------------------ */
static double shape_param_s(int sh) { return sh == SH_CYLINDER ? 1.0 : sh == SH_FRUSTUM ? 0.5 : 0.0; }
static int is_tapered(int sh) { return sh == SH_CYLINDER || sh == SH_FRUSTUM || sh == SH_CONE; }
static int is_planar(int sh) { return sh == SH_PLANE || sh == SH_SQUARE || sh == SH_DISK; }
static const double torus_r[5] = { 0.5, 0.1, 0.01, 0.001, 0.0001 };

static void init_param(int sh, ray_t *r, int i)
{
    memset(r, 0, sizeof *r);
    if (is_tapered(sh)) {
        int f = irand(10);
        r->param = shape_param_s(sh);
        r->flags = f < 7 ? 0u : (unsigned)(f - 6);   /* 70% closed, 10% each open variant */
        if (sh == SH_CONE) r->flags &= 1u;
    } else if (sh == SH_TORUS) {
        r->param = torus_r[i % 5];
    }
}

/* a random point in (a bit more than) the shape's bounding box */
static void target(int sh, const ray_t *r, double T[3])
{
    double e = 1.15;
    if (sh == SH_TORUS && irand(5) == 0) {
        double R = 1 + r->param;
        T[0] = urange(-R, R) * e; T[1] = urange(-R, R) * e; T[2] = urange(-r->param, r->param) * e;
    } else if (sh == SH_TORUS) {   /* mostly near the tube, which can be thin */
        double a = urange(0, 6.283185307179586), u = urange(-1.3, 1.3), v = urange(-1.3, 1.3);
        T[0] = (1 + r->param * u) * cos(a); T[1] = (1 + r->param * u) * sin(a); T[2] = r->param * v;
    } else if (sh == SH_SPHERE) {
        do { T[0] = urange(-1.1, 1.1); T[1] = urange(-1.1, 1.1); T[2] = urange(-1.1, 1.1); }
        while (T[0] * T[0] + T[1] * T[1] + T[2] * T[2] > 1.21);
    } else if (is_tapered(sh)) {
        T[0] = urange(-e, e); T[1] = urange(-e, e); T[2] = urange(-0.1, 1.1);
    } else if (is_planar(sh)) {
        T[0] = urange(-1.4, 1.4); T[1] = urange(-1.4, 1.4); T[2] = 0;
    } else {
        T[0] = urange(-e, e); T[1] = urange(-e, e); T[2] = urange(-e, e);
    }
}
static void aim(ray_t *r, const double T[3], double len)
{
    double d[3], n;
    int i;
    for (i = 0; i < 3; i++) d[i] = T[i] - r->S[i];
    n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (i = 0; i < 3; i++) r->c[i] = d[i] / n * len;
}
/* a ray through the exact point P: S = P - 2^j c with c in fixed point */
static void through(ray_t *r, const double P[3], int up_only)
{
    int i, j = 1 + irand(3);
    do {
        for (i = 0; i < 3; i++) r->c[i] = fix20(1.0);
    } while (r->c[0] == 0 && r->c[1] == 0 && r->c[2] == 0);
    if (up_only && r->c[2] < 0) r->c[2] = -r->c[2];
    for (i = 0; i < 3; i++) r->S[i] = P[i] - ldexp(r->c[i], j);
}

/* the axis-aligned grazing ray for shape sh: k in 1..15, hit = 1 for impact
 * 1 - 10^-k, 0 for 1 + 10^-k.  Sets *rotax to the axis of the symmetry used
 * by the rotated variant (-1: full rotation; 3: rotate about the hit point). */
static void graze_base(int sh, ray_t *r, int k, int hit, int *rotax)
{
    double e = pow(10.0, -k), b = hit ? 1 - e : 1 + e;
    double lam = pow(10.0, urange(-1, 1)), d = urange(2, 5);
    int a, o, th;
    r->k = k;
    if (sh == SH_SPHERE || sh == SH_CUBE) {
        a = irand(3); o = (a + 1 + irand(2)) % 3; th = 3 - a - o;
        r->S[a] = rsign() * d; r->c[a] = (r->S[a] > 0 ? -1 : 1) * lam;
        r->S[o] = rsign() * b;
        if (sh == SH_CUBE) r->S[th] = irand(3) == 0 ? rsign() * b : urange(-0.9, 0.9);
        *rotax = sh == SH_SPHERE ? -1 : o;
    } else if (is_tapered(sh)) {
        double s = r->param, z0 = s == 1 ? urange(0.05, 0.95) : 0.5, rho = 1 - (1 - s) * z0;
        a = irand(2); o = 1 - a;
        r->S[a] = rsign() * d; r->c[a] = (r->S[a] > 0 ? -1 : 1) * lam;
        r->S[o] = rsign() * b * rho;
        r->S[2] = z0;
        *rotax = 2;
    } else if (is_planar(sh)) {
        if (sh == SH_PLANE) {
            /* grazing incidence: slope 10^-k towards (hit) or away from the plane */
            double h = urange(0.5, 2) * e;
            r->S[0] = -d; r->S[1] = urange(-1, 1); r->S[2] = rsign() * h;
            r->c[0] = lam; r->c[1] = 0; r->c[2] = (r->S[2] > 0 ? -1 : 1) * (hit ? 1 : -1) * lam * e;
        } else {
            /* perpendicular through (b, y0) / (b, b): edge or corner of the square,
             * radius b on the disk */
            double y0 = sh == SH_SQUARE ? (irand(3) == 0 ? b : urange(-0.9, 0.9)) : 0;
            a = irand(2);
            r->S[a] = rsign() * b; r->S[1 - a] = rsign() * y0;
            r->S[2] = rsign() * d;
            r->c[2] = (r->S[2] > 0 ? -1 : 1) * lam;
        }
        *rotax = sh == SH_PLANE ? 2 : 3;
    } else {  /* torus */
        double rr = r->param;
        int v = irand(4), sw = irand(2);
        double sx = rsign(), sy = rsign();
        if (v == 0) {          /* equatorial, outer tangent circle */
            r->S[0] = -d; r->S[1] = (1 + rr) * b; r->c[0] = lam;
        } else if (v == 1) {   /* equatorial, inner (hole) circle */
            r->S[0] = -d; r->S[1] = (1 - rr) * (hit ? 1 - e : 1 + e); r->c[0] = lam;
        } else if (v == 2) {   /* vertical, outside of the tube */
            r->S[0] = 1 + rr * b; r->S[2] = -d * rr - 0.01; r->c[2] = lam;
        } else {               /* vertical, inside of the tube (hole side) */
            r->S[0] = 1 - rr * b; r->S[2] = -d * rr - 0.01; r->c[2] = lam;
        }
        r->S[0] *= sx; r->c[0] *= sx; r->S[1] *= sy;
        if (sw) {
            double t = r->S[0]; r->S[0] = r->S[1]; r->S[1] = t;
            t = r->c[0]; r->c[0] = r->c[1]; r->c[1] = t;
        }
        *rotax = 2;
    }
}

static void rotate_ray(int sh, ray_t *r, int rotax)
{
    double R[3][3];
    if (rotax == 3) {
        /* planar shapes: keep the nominal crossing point, random direction */
        double P[3], t = -r->S[2] / r->c[2], c[3], lam = sqrt(r->c[0] * r->c[0] +
                         r->c[1] * r->c[1] + r->c[2] * r->c[2]);
        int i;
        P[0] = r->S[0] + r->c[0] * t; P[1] = r->S[1] + r->c[1] * t; P[2] = 0;
        do rnd_unit(c); while (fabs(c[2]) < 0.05);
        if (c[2] > 0) { c[0] = -c[0]; c[1] = -c[1]; c[2] = -c[2]; }
        if (irand(2)) { c[2] = -c[2]; }
        t = urange(2, 5);
        for (i = 0; i < 3; i++) { r->c[i] = c[i] * lam; r->S[i] = P[i] - r->c[i] * t; }
        (void)sh;
        return;
    }
    if (rotax < 0) rnd_rot(R); else rnd_rot_axis(R, rotax);
    apply(R, r->S); apply(R, r->c);
}

typedef struct { const char *name; int count; } family_t;

/* build candidate number i of family fam; returns 0 if this family does not
 * apply to the shape */
static void make_ray(int sh, const char *fam, int i, ray_t *r)
{
    double T[3];
    int j;
    init_param(sh, r, i);
    if (!strcmp(fam, "easy")) {
        double box = is_planar(sh) ? 3 : 4;
        for (j = 0; j < 3; j++) r->S[j] = urange(-box, box);
        if (irand(5) == 0) target(sh, r, r->S);    /* start near/inside the shape */
        target(sh, r, T);
        aim(r, T, pow(2.0, urange(-1, 1)));
    } else if (!strcmp(fam, "far")) {
        int m = 2 + i % 7;
        double u[3], R = pow(10.0, m + urand());
        rnd_unit(u);
        for (j = 0; j < 3; j++) r->S[j] = u[j] * R;
        r->k = m;
        target(sh, r, T);
        aim(r, T, pow(2.0, urange(-1, 1)));
    } else if (!strcmp(fam, "scale")) {
        int m = -8 + i % 17;
        double u[3], R = urange(2, 5);
        rnd_unit(u);
        for (j = 0; j < 3; j++) r->S[j] = u[j] * R;
        r->k = m;
        target(sh, r, T);
        aim(r, T, pow(10.0, m) * urange(1, 1.5));
    } else if (!strcmp(fam, "graze_axis") || !strcmp(fam, "graze_rot") ||
               !strcmp(fam, "graze_rot_k13")) {
        int rotax, k;
        if (!strcmp(fam, "graze_axis")) k = 1 + (i / 2) % 15;
        else if (!strcmp(fam, "graze_rot")) k = 1 + (i / 2) % 12;
        else k = 13 + (i / 2) % 3;
        graze_base(sh, r, k, i % 2 == 0, &rotax);
        if (strcmp(fam, "graze_axis")) rotate_ray(sh, r, rotax);
    } else if (!strcmp(fam, "degenerate")) {
        static const double bad[4] = { 0.0, NAN, INFINITY, -INFINITY };
        int v = i % 8;
        r->degenerate = 1;
        for (j = 0; j < 3; j++) { r->S[j] = urange(-3, 3); r->c[j] = urange(-1, 1); }
        if (v == 0) { r->c[0] = r->c[1] = r->c[2] = 0; }
        else if (v <= 3) r->c[irand(3)] = bad[v];
        else if (v <= 6) r->S[irand(3)] = bad[v - 3];
        else if (sh == SH_TORUS) {
            static const double badr[5] = { 0.0, 1.0, -0.1, 1.5, NAN };
            r->param = badr[(i / 8) % 5];
        } else if (is_tapered(sh)) {
            static const double bads[3] = { -0.5, 1.5, NAN };
            r->param = bads[(i / 8) % 3];
        } else {
            r->c[0] = NAN; r->c[1] = NAN; r->c[2] = NAN;
        }
    } else if (!strcmp(fam, "axis_par")) {
        /* nearly parallel to the axis (angle 10^-k), from below or above */
        int k = 1 + i % 15;
        double th = pow(10.0, -k), ph = urange(0, 6.283185307179586), rad, an;
        double lam = pow(10.0, urange(-1, 1));
        rad = sqrt(urand()) * 0.95 * (r->param > 0 ? r->param : 1.0);
        an = urange(0, 6.283185307179586);
        r->k = k;
        r->S[0] = rad * cos(an); r->S[1] = rad * sin(an);
        r->c[0] = lam * sin(th) * cos(ph); r->c[1] = lam * sin(th) * sin(ph); r->c[2] = lam * cos(th);
        if (irand(2)) { r->S[2] = -urange(0.5, 3); }
        else { r->S[2] = 1 + urange(0.5, 3); for (j = 0; j < 3; j++) r->c[j] = -r->c[j]; }
    } else if (!strcmp(fam, "rim")) {
        /* exactly through a point of the base rim or the cap rim */
        double P[3] = { 0, 0, 0 };
        int w = irand(4), top = r->param > 0 && irand(2);
        double rad = top ? r->param : 1.0;
        P[w & 1] = (w & 2) ? -rad : rad;
        P[2] = top ? 1 : 0;
        through(r, P, 0);
    } else if (!strcmp(fam, "apex")) {
        double P[3] = { 0, 0, 1 };    /* the cone's apex / the cap's centre */
        through(r, P, 0);
    } else if (!strcmp(fam, "edge")) {
        double P[3];
        if (sh == SH_CUBE) {
            int ax = irand(3);
            for (j = 0; j < 3; j++) P[j] = rsign();
            if (irand(4)) P[ax] = fix20(1.0);          /* an edge, else a corner */
        } else if (sh == SH_SQUARE) {
            int ax = irand(2);
            P[0] = rsign(); P[1] = rsign(); P[2] = 0;
            if (irand(4)) P[ax] = fix20(1.0);
        } else {
            int w = irand(4);
            P[0] = P[1] = P[2] = 0;
            P[w & 1] = (w & 2) ? -1 : 1;
        }
        through(r, P, 0);
    } else if (!strcmp(fam, "hole_axis")) {
        double lam = pow(10.0, urange(-1, 1)), tilt = irand(3) == 0 ? 0 : pow(10.0, -urange(0, 12));
        double ph = urange(0, 6.283185307179586);
        r->S[0] = irand(3) == 0 ? 0 : urange(-0.3, 0.3);
        r->S[1] = irand(3) == 0 ? 0 : urange(-0.3, 0.3);
        r->S[2] = -urange(1, 5);
        r->c[0] = lam * tilt * cos(ph); r->c[1] = lam * tilt * sin(ph); r->c[2] = lam;
        if (irand(2)) { r->S[2] = -r->S[2]; r->c[2] = -r->c[2]; }
    } else if (!strcmp(fam, "equator")) {
        r->S[0] = urange(-3, 3); r->S[1] = urange(-3, 3); r->S[2] = 0;
        T[0] = urange(-1.2, 1.2); T[1] = urange(-1.2, 1.2); T[2] = 0;
        if (irand(4) == 0) { double a = urange(0, 6.283185307179586); T[0] = cos(a); T[1] = sin(a); }
        aim(r, T, pow(2.0, urange(-2, 2)));
        r->c[2] = 0;
    } else if (!strcmp(fam, "centre")) {
        /* exactly through the centre: S = -2^j c is exact for any c; mostly
         * nearly horizontal so that the tube is hit */
        double ph = urange(0, 6.283185307179586), lam = pow(10.0, urange(-1, 1));
        double w = irand(4) == 0 ? urange(-1, 1) : r->param * urange(-1.5, 1.5);
        int jj = 1 + irand(3);
        r->c[0] = lam * cos(ph); r->c[1] = lam * sin(ph); r->c[2] = lam * w;
        for (j = 0; j < 3; j++) r->S[j] = -ldexp(r->c[j], jj);
    } else if (!strcmp(fam, "inside")) {
        double a = urange(0, 6.283185307179586), u, v, rad;
        do { u = urange(-0.8, 0.8); v = urange(-0.8, 0.8); } while (u * u + v * v > 0.64);
        rad = 1 + r->param * u;
        r->S[0] = rad * cos(a); r->S[1] = rad * sin(a); r->S[2] = r->param * v;
        rnd_unit(r->c);
        for (j = 0; j < 3; j++) r->c[j] *= pow(10.0, urange(-1, 1));
    } else if (!strcmp(fam, "top")) {
        /* tangent to the top circle: ray at height z = r through (0, 1, r)
         * along x (a 4-fold root), perturbed in z or y by 10^-k */
        int k = i % 16, v = (i / 16) % 3;
        double lam = pow(10.0, urange(-1, 1)), e = k ? pow(10.0, -k) : 0, sg = rsign();
        r->k = k;
        r->S[0] = -urange(2, 5); r->c[0] = lam;
        r->S[1] = 1; r->S[2] = r->param;
        if (v == 1) r->S[2] = r->param * (1 + sg * e);
        if (v == 2) r->S[1] = 1 + sg * e;
        if (irand(2)) { r->S[2] = -r->S[2]; }          /* the bottom circle */
        if (irand(2)) { double t = r->S[0]; r->S[0] = r->S[1]; r->S[1] = t;
                        t = r->c[0]; r->c[0] = r->c[1]; r->c[1] = t; }
        if (irand(2)) { r->S[0] = -r->S[0]; r->c[0] = -r->c[0]; }
        if (irand(2)) { r->S[1] = -r->S[1]; r->c[1] = -r->c[1]; }
    } else {
        die("unknown family %s", fam);
    }
}

static const family_t fam_common[] = {
    { "easy", 400 }, { "far", 350 }, { "scale", 340 }, { "graze_axis", 360 },
    { "graze_rot", 288 }, { "graze_rot_k13", 72 }, { "degenerate", 40 }, { NULL, 0 }
};
static const family_t fam_tapered[] = {
    { "axis_par", 300 }, { "rim", 240 }, { "apex", 120 }, { NULL, 0 }
};
static const family_t fam_cube[] = { { "edge", 240 }, { NULL, 0 } };
static const family_t fam_sqdisk[] = { { "edge", 200 }, { NULL, 0 } };
static const family_t fam_torus[] = {
    { "hole_axis", 200 }, { "equator", 300 }, { "centre", 200 }, { "inside", 200 },
    { "top", 240 }, { NULL, 0 }
};

static long total_rays, total_events, total_rejects;

static void gen_family(FILE *f, int sh, const family_t *fm)
{
    char seedname[128];
    int i, tries;
    ray_t r;
    sprintf(seedname, "%s/%s", shape_name[sh], fm->name);
    rng_state = fnv1a(seedname);
    for (i = 0; i < fm->count; i++) {
        for (tries = 0; ; tries++) {
            if (tries > 200) die("%s: cannot make a valid ray %d", seedname, i);
            make_ray(sh, fm->name, i, &r);
            if (build_events(sh, &r) >= 0) break;
            total_rejects++;
        }
        write_ray(f, fm->name, &r);
        total_rays++; total_events += nev;
    }
}

int main(int argc, char **argv)
{
    int sh, i;
    const char *dir = argc > 1 ? argv[1] : ".";
    for (i = 0; i < MAXEV; i++) { mpfr_init2(EV[i].t, PREC); mpq_init(EV[i].q); }
    for (i = 0; i < MAXP; i++) { qp_init(&PF[i]); qp_init(&PG[i]); }
    for (sh = 0; sh < SH_COUNT; sh++) {
        char path[1024];
        const family_t *fm, *extra = NULL;
        FILE *f;
        sprintf(path, "%.900s/%s.txt", dir, shape_name[sh]);
        f = fopen(path, "w");
        if (!f) die("cannot write %s", path);
        write_header(f, sh);
        for (fm = fam_common; fm->name; fm++) gen_family(f, sh, fm);
        if (is_tapered(sh)) extra = fam_tapered;
        else if (sh == SH_CUBE) extra = fam_cube;
        else if (sh == SH_SQUARE || sh == SH_DISK) extra = fam_sqdisk;
        else if (sh == SH_TORUS) extra = fam_torus;
        if (extra) for (fm = extra; fm->name; fm++) gen_family(f, sh, fm);
        if (fclose(f)) die("write error on %s", path);
        fprintf(stderr, "gen_oracle: %s done (%ld rays so far, %ld events, %ld rejected candidates)\n",
                shape_name[sh], total_rays, total_events, total_rejects);
    }
    for (i = 0; i < MAXEV; i++) { mpfr_clear(EV[i].t); mpq_clear(EV[i].q); }
    for (i = 0; i < MAXP; i++) { qp_clear(&PF[i]); qp_clear(&PG[i]); }
    mpfr_free_cache();
    return 0;
}
