/*
 * bench_torus.c — accuracy and cost of rt_torus_hit on the families of the
 * numerics issue, against a 256-bit MPFR reference; standalone (not yet in
 * CMake).  Build and run from the source root, with the library configured
 * in build-torus (for rt/version.h):
 *
 *   gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Iinclude -Ibuild-torus/include \
 *       -Isrc bench/bench_torus.c src/shapes/torus.c src/solve/poly.c \
 *       -lmpfr -lgmp -lm -o /tmp/bench_torus && /tmp/bench_torus [rays-per-case]
 *
 * Side by side with a previous version of torus.c (e.g. the one before a
 * change, saved as /tmp/torus_prev.c), compiled under another name:
 *
 *   gcc -std=c99 -O2 -c -Iinclude -Ibuild-torus/include -Isrc \
 *       -Drt_torus_hit=rt_torus_hit_prev /tmp/torus_prev.c -o /tmp/prev.o
 *   ... then add -DBENCH_PREV -Itests /tmp/prev.o to the command above.
 *
 * With BENCH_PREV, `bench_torus --oracle [rounds]` instead times the two
 * routines on the oracle data (tests/data/oracle/torus.txt, no MPFR
 * reference), interleaved, as bench/accuracy times them; for A/B
 * decisions build both with the library's flags (-O3 -DNDEBUG) and compare
 * the min over rounds (see oracle_ab below).
 *
 * For each family it prints the reference crossing roots found, missed and
 * false roots, the max relative error of t (and that error divided by the
 * input's own condition, in ulps), and the median ns per call (each ray timed
 * over 64 calls).  Rows "alt:" are the methods tried and rejected:
 *   alt:depressed — Yuksel's generic bracketing (rt__solve_quartic) on the same
 *                   shifted, normalised, depressed quartic; signs from F only,
 *                   no polish on the tube function.
 *   alt:raw       — rt__solve_quartic on the textbook quartic in t built
 *                   straight from S and c (no shift, no normalisation).
 * A reported hit matches a reference root when their relative difference is
 * below max(MATCH_TOL, 64 × its condition × ulp) (a root of a grazing ray
 * is only defined to that accuracy by the double input); everything else is
 * a miss or a false root.  "cond-ulps" is the max error divided by that
 * condition × ulp: how many ulps of the input's own uncertainty.  "ill"
 * counts (apart) the misses/false roots on grazing rays with k >= 13 and on
 * reference roots closer to a neighbour than their own uncertainty (numerical
 * touches).
 */
#define _POSIX_C_SOURCE 199309L
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <mpfr.h>
#include "rt/shapes.h"
#include "solve/solve.h"

#define REF_PREC 256
#define MATCH_TOL 1e-7
#define TIMING_REPS 64
#define PI 3.14159265358979323846

/* ---- deterministic RNG (splitmix64) ------------------------------------- */
static unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    unsigned long long z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}
static double urange(double a, double b) { return a + (b - a) * urand(); }
static rt_vec3 rand_unit(void)
{
    for (;;) {
        rt_vec3 v = rt_vec3_make(urange(-1, 1), urange(-1, 1), urange(-1, 1));
        double l = rt_vec3_length(v);
        if (l > 0.1 && l <= 1.0)
            return rt_vec3_scale(v, 1.0 / l);
    }
}
/* a random point on (or in) the torus of tube radius r */
static rt_vec3 torus_point(double r, double inner)
{
    double phi = urange(0, 2 * PI), psi = urange(0, 2 * PI);
    double b = r * (inner > 0 ? urange(0, inner) : 1.0);
    double rho = 1 + b * cos(psi);
    return rt_vec3_make(rho * cos(phi), rho * sin(phi), b * sin(psi));
}

/* ---- MPFR reference: sign-change roots of the exact quartic in t ---------- */
typedef struct { mpfr_t c[5]; } mpoly;
static mpfr_t tmp_a, tmp_b;

static void mp_eval(mpfr_t out, mpfr_t *c, int n, mpfr_t x)
{
    mpfr_set(out, c[n], MPFR_RNDN);
    for (int i = n - 1; i >= 0; i--) {
        mpfr_mul(out, out, x, MPFR_RNDN);
        mpfr_add(out, out, c[i], MPFR_RNDN);
    }
}
/* roots of degree-n poly c in [lo, hi] (sign changes only), bisection */
static int mp_roots(mpfr_t *c, int n, mpfr_t lo, mpfr_t hi, mpfr_t *roots)
{
    mpfr_t d[4], crit[4], pts[6], a, b, m, fa, fm;
    int k, np = 0, nr = 0;
    for (int i = 0; i < 4; i++) { mpfr_init2(d[i], REF_PREC); mpfr_init2(crit[i], REF_PREC); }
    for (int i = 0; i < 6; i++) mpfr_init2(pts[i], REF_PREC);
    mpfr_inits2(REF_PREC, a, b, m, fa, fm, (mpfr_ptr)0);
    if (n == 1) {
        mpfr_div(m, c[0], c[1], MPFR_RNDN);
        mpfr_neg(m, m, MPFR_RNDN);
        if (mpfr_cmp(m, lo) >= 0 && mpfr_cmp(m, hi) <= 0) { mpfr_set(roots[0], m, MPFR_RNDN); nr = 1; }
        goto done;
    }
    for (int i = 0; i < n; i++) mpfr_mul_ui(d[i], c[i + 1], (unsigned long)(i + 1), MPFR_RNDN);
    k = mp_roots(d, n - 1, lo, hi, crit);
    mpfr_set(pts[np++], lo, MPFR_RNDN);
    for (int i = 0; i < k; i++) mpfr_set(pts[np++], crit[i], MPFR_RNDN);
    mpfr_set(pts[np++], hi, MPFR_RNDN);
    for (int i = 0; i + 1 < np; i++) {
        int sa, sb;
        mp_eval(fa, c, n, pts[i]); sa = mpfr_sgn(fa);
        mp_eval(fm, c, n, pts[i + 1]); sb = mpfr_sgn(fm);
        if (sa == 0 || sb == 0 || sa == sb) continue;
        mpfr_set(a, pts[i], MPFR_RNDN); mpfr_set(b, pts[i + 1], MPFR_RNDN);
        for (int it = 0; it < 200; it++) {
            mpfr_add(m, a, b, MPFR_RNDN); mpfr_div_2ui(m, m, 1, MPFR_RNDN);
            if (mpfr_equal_p(m, a) || mpfr_equal_p(m, b)) break;
            mp_eval(fm, c, n, m);
            if (mpfr_sgn(fm) == 0) break;
            if (mpfr_sgn(fm) == sa) mpfr_set(a, m, MPFR_RNDN); else mpfr_set(b, m, MPFR_RNDN);
        }
        mpfr_set(roots[nr++], m, MPFR_RNDN);
    }
done:
    for (int i = 0; i < 4; i++) { mpfr_clear(d[i]); mpfr_clear(crit[i]); }
    for (int i = 0; i < 6; i++) mpfr_clear(pts[i]);
    mpfr_clears(a, b, m, fa, fm, (mpfr_ptr)0);
    return nr;
}

/* the exact crossing roots t > 0; returns count, roots as long double */
static int ref_roots(const rt_ray *ray, double r, long double out[4])
{
    mpoly P;
    mpfr_t Sx, Sy, Sz, cx, cy, cz, aa, bb, kk, al, be, ga, lo, hi, roots[4];
    int n;
    for (int i = 0; i < 5; i++) mpfr_init2(P.c[i], REF_PREC);
    for (int i = 0; i < 4; i++) mpfr_init2(roots[i], REF_PREC);
    mpfr_inits2(REF_PREC, Sx, Sy, Sz, cx, cy, cz, aa, bb, kk, al, be, ga, lo, hi, (mpfr_ptr)0);
    mpfr_set_d(Sx, ray->start.x, MPFR_RNDN); mpfr_set_d(Sy, ray->start.y, MPFR_RNDN);
    mpfr_set_d(Sz, ray->start.z, MPFR_RNDN); mpfr_set_d(cx, ray->dir.x, MPFR_RNDN);
    mpfr_set_d(cy, ray->dir.y, MPFR_RNDN); mpfr_set_d(cz, ray->dir.z, MPFR_RNDN);
    /* al t² + be t + ga = x² + y²;  aa t² + bb t + kk = |p|² + 1 − r² */
    mpfr_mul(al, cx, cx, MPFR_RNDN); mpfr_fma(al, cy, cy, al, MPFR_RNDN);
    mpfr_fma(aa, cz, cz, al, MPFR_RNDN);
    mpfr_mul(be, Sx, cx, MPFR_RNDN); mpfr_fma(be, Sy, cy, be, MPFR_RNDN);
    mpfr_fma(bb, Sz, cz, be, MPFR_RNDN);
    mpfr_mul_2ui(be, be, 1, MPFR_RNDN); mpfr_mul_2ui(bb, bb, 1, MPFR_RNDN);
    mpfr_mul(ga, Sx, Sx, MPFR_RNDN); mpfr_fma(ga, Sy, Sy, ga, MPFR_RNDN);
    mpfr_fma(kk, Sz, Sz, ga, MPFR_RNDN);
    mpfr_set_d(tmp_a, r, MPFR_RNDN); mpfr_mul(tmp_a, tmp_a, tmp_a, MPFR_RNDN);
    mpfr_add_ui(kk, kk, 1, MPFR_RNDN); mpfr_sub(kk, kk, tmp_a, MPFR_RNDN);
    /* F = (aa t² + bb t + kk)² − 4 (al t² + be t + ga) */
    mpfr_mul(P.c[4], aa, aa, MPFR_RNDN);
    mpfr_mul(P.c[3], aa, bb, MPFR_RNDN); mpfr_mul_2ui(P.c[3], P.c[3], 1, MPFR_RNDN);
    mpfr_mul(P.c[2], aa, kk, MPFR_RNDN); mpfr_mul_2ui(P.c[2], P.c[2], 1, MPFR_RNDN);
    mpfr_fma(P.c[2], bb, bb, P.c[2], MPFR_RNDN);
    mpfr_mul_2ui(tmp_b, al, 2, MPFR_RNDN); mpfr_sub(P.c[2], P.c[2], tmp_b, MPFR_RNDN);
    mpfr_mul(P.c[1], bb, kk, MPFR_RNDN); mpfr_mul_2ui(P.c[1], P.c[1], 1, MPFR_RNDN);
    mpfr_mul_2ui(tmp_b, be, 2, MPFR_RNDN); mpfr_sub(P.c[1], P.c[1], tmp_b, MPFR_RNDN);
    mpfr_mul(P.c[0], kk, kk, MPFR_RNDN);
    mpfr_mul_2ui(tmp_b, ga, 2, MPFR_RNDN); mpfr_sub(P.c[0], P.c[0], tmp_b, MPFR_RNDN);
    mpfr_set_ui(lo, 0, MPFR_RNDN);
    mpfr_set_d(hi, (rt_vec3_length(ray->start) + 2.5) / rt_vec3_length(ray->dir) * 1.01, MPFR_RNDN);
    n = mp_roots(P.c, 4, lo, hi, roots);
    for (int i = 0; i < n; i++) out[i] = mpfr_get_ld(roots[i], MPFR_RNDN);
    for (int i = 0; i < 5; i++) mpfr_clear(P.c[i]);
    for (int i = 0; i < 4; i++) mpfr_clear(roots[i]);
    mpfr_clears(Sx, Sy, Sz, cx, cy, cz, aa, bb, kk, al, be, ga, lo, hi, (mpfr_ptr)0);
    return n;
}

#ifdef BENCH_PREV
int rt_torus_hit_prev(double r, const rt_ray *ray, rt_hitinfo hits[4]);
#endif

/* ---- the alternatives tried ---------------------------------------------- */
static int alt_depressed(double r, const rt_ray *ray, double t[4])
{
    rt_vec3 S = ray->start, c = ray->dir, d, P0;
    double L, t0, D2, h, lo, hi, A, B, C, q0, coef[5], u[4];
    int n, k = 0;
    if (!(r > 0 && r < 1) || !rt_vec3_is_finite(S) || !rt_vec3_is_finite(c)) return 0;
    L = rt_vec3_length(c);
    if (!(L > 0)) return 0;
    d = rt_vec3_scale(c, 1 / L);
    t0 = -rt_vec3_dot(S, d);
    P0 = rt_vec3_add_scaled(S, d, t0);
    D2 = rt_vec3_dot(P0, P0);
    if (D2 > (1 + r) * (1 + r)) return 0;
    h = sqrt((1 + r) * (1 + r) - D2);
    lo = fmax(-h, -t0); hi = h;
    if (!(lo < hi)) return 0;
    A = d.x * d.x + d.y * d.y; B = P0.x * d.x + P0.y * d.y; C = P0.x * P0.x + P0.y * P0.y;
    q0 = D2 + 1 - r * r;
    coef[4] = 1; coef[3] = 0; coef[2] = 2 * q0 - 4 * A; coef[1] = -8 * B; coef[0] = q0 * q0 - 4 * C;
    n = rt__solve_quartic(coef, lo, hi, u);
    for (int i = 0; i < n; i++) { double tt = (t0 + u[i]) / L; if (tt > 0) t[k++] = tt; }
    return k;
}
static int alt_raw(double r, const rt_ray *ray, double t[4])
{
    rt_vec3 S = ray->start, c = ray->dir;
    double al = c.x * c.x + c.y * c.y, aa = al + c.z * c.z;
    double be = 2 * (S.x * c.x + S.y * c.y), bb = be + 2 * S.z * c.z;
    double ga = S.x * S.x + S.y * S.y, kk = ga + S.z * S.z + 1 - r * r;
    double coef[5], tmax;
    if (!(r > 0 && r < 1) || !rt_vec3_is_finite(S) || !rt_vec3_is_finite(c) || !(aa > 0)) return 0;
    coef[4] = aa * aa; coef[3] = 2 * aa * bb; coef[2] = bb * bb + 2 * aa * kk - 4 * al;
    coef[1] = 2 * bb * kk - 4 * be; coef[0] = kk * kk - 4 * ga;
    tmax = (rt_vec3_length(S) + 2.5) / sqrt(aa);
    return rt__solve_quartic(coef, DBL_MIN, tmax, t);
}

/* ---- families -------------------------------------------------------------- */
typedef struct { rt_ray ray; double r; int grazing_k; } ray_case;

static const double RADII[5] = {0.5, 0.1, 0.01, 0.001, 0.0001};
static double pick_r(void) { return RADII[(int)(urand() * 5) % 5]; }
static double rand_scale(double lo_exp, double hi_exp) { return pow(10.0, urange(lo_exp, hi_exp)); }

static rt_ray aimed(rt_vec3 S, rt_vec3 target, double scale)
{
    rt_vec3 c = rt_vec3_sub(target, S);
    c = rt_vec3_scale(c, scale / rt_vec3_length(c));
    return rt_ray_make(S, c);
}

enum { FAM_EASY, FAM_FAR, FAM_SCALE, FAM_AXIS, FAM_EQUATOR, FAM_CENTRE,
       FAM_GRAZE_IN, FAM_GRAZE_OUT, FAM_INSIDE, FAM_TOP, FAM_COUNT };
static const char *FAM_NAME[FAM_COUNT] = {
    "easy random", "far origin 1e2..1e8", "|c| 1e-8..1e8", "along the axis",
    "equatorial plane", "through the centre", "grazing, just inside",
    "grazing, just outside", "starting in the tube", "tangent to top circle"};

static ray_case make_case(int fam, double r)
{
    ray_case k;
    rt_vec3 S, c;
    k.r = r;
    k.grazing_k = 0;
    switch (fam) {
    case FAM_EASY:
        S = rt_vec3_scale(rand_unit(), urange(2.5, 6));
        k.ray = aimed(S, rt_vec3_make(urange(-1.2, 1.2), urange(-1.2, 1.2), urange(-r, r)),
                      rand_scale(-1, 1));
        break;
    case FAM_FAR:
        S = rt_vec3_scale(rand_unit(), pow(10.0, 2 + (int)(urand() * 7)));
        k.ray = aimed(S, torus_point(r, 1.0), rand_scale(-1, 1) * rt_vec3_length(S));
        break;
    case FAM_SCALE:
        S = rt_vec3_scale(rand_unit(), urange(2.5, 6));
        k.ray = aimed(S, torus_point(r, 1.0), pow(10.0, -8 + (int)(urand() * 17)));
        break;
    case FAM_AXIS: {           /* parallel to the axis through the hole */
        double a = urange(0, 2 * PI), rho = (1 - r) * urange(0, 0.999);
        if (urand() < 0.3) rho = 0;
        S = rt_vec3_make(rho * cos(a), rho * sin(a), urange(-10, 10));
        c = rt_vec3_make(0, 0, (urand() < 0.5 ? -1 : 1) * rand_scale(-8, 8));
        k.ray = rt_ray_make(S, c);
        break;
    }
    case FAM_EQUATOR: {        /* in z = 0, passing through the hole: 4 hits */
        double a = urange(0, 2 * PI), b = (1 - r) * urange(-0.999, 0.999);
        rt_vec3 dir = rt_vec3_make(cos(a), sin(a), 0), nrm = rt_vec3_make(-sin(a), cos(a), 0);
        S = rt_vec3_add(rt_vec3_scale(nrm, b), rt_vec3_scale(dir, -urange(2.5, 1e3)));
        k.ray = rt_ray_make(S, rt_vec3_scale(dir, rand_scale(-8, 8)));
        break;
    }
    case FAM_CENTRE: {
        rt_vec3 v = rand_unit();
        k.ray = rt_ray_make(rt_vec3_scale(v, -urange(2.5, 100)), rt_vec3_scale(v, rand_scale(-3, 3)));
        break;
    }
    case FAM_GRAZE_IN:
    case FAM_GRAZE_OUT: {      /* passing the core circle at r (1 ∓ 10^-k) */
        double phi = urange(0, 2 * PI), psi = urange(0, 2 * PI), beta = urange(-1.2, 1.2);
        int kk = 1 + (int)(urand() * 16);
        double b = r * (1 + (fam == FAM_GRAZE_IN ? -1 : 1) * pow(10.0, -kk));
        rt_vec3 er = rt_vec3_make(cos(phi), sin(phi), 0), ef = rt_vec3_make(-sin(phi), cos(phi), 0);
        rt_vec3 n = rt_vec3_add(rt_vec3_scale(er, cos(psi)), rt_vec3_make(0, 0, sin(psi)));
        rt_vec3 w = rt_vec3_cross(n, ef);
        rt_vec3 dir = rt_vec3_add(rt_vec3_scale(ef, cos(beta)), rt_vec3_scale(w, sin(beta)));
        rt_vec3 Q = rt_vec3_add(er, rt_vec3_scale(n, b));
        k.grazing_k = kk;
        S = rt_vec3_add_scaled(Q, dir, -urange(2.5, 10));
        k.ray = rt_ray_make(S, rt_vec3_scale(dir, rand_scale(-2, 2)));
        break;
    }
    case FAM_INSIDE:
        k.ray = rt_ray_make(torus_point(r, 0.95), rt_vec3_scale(rand_unit(), rand_scale(-8, 8)));
        break;
    case FAM_TOP: {            /* tangent to the top circle, exactly or dipping by 10^-k */
        double phi = urange(0, 2 * PI), dz = urand() < 0.5 ? 0 : r * pow(10.0, -(double)(1 + (int)(urand() * 12)));
        rt_vec3 ef = rt_vec3_make(-sin(phi), cos(phi), 0);
        rt_vec3 Q = rt_vec3_make(cos(phi), sin(phi), r - dz);
        S = rt_vec3_add_scaled(Q, ef, -urange(2.5, 10));
        k.ray = rt_ray_make(S, rt_vec3_scale(ef, rand_scale(-4, 4)));
        break;
    }
    }
    return k;
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e9 + ts.tv_nsec;
}
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

typedef struct { long roots, miss, falses, miss_illcond, false_illcond, rays; double maxrel, maxcond; } tally;

/* Condition of a root t: relative change of t per relative change (one ulp)
 * of the input, |∇G| (|S| + |c| t) / (|∇G·c| t) · DBL_EPSILON / 2. */
static double root_condition(const ray_case *k, long double t)
{
    long double x = k->ray.start.x + k->ray.dir.x * t, y = k->ray.start.y + k->ray.dir.y * t;
    long double z = k->ray.start.z + k->ray.dir.z * t, rho = sqrtl(x * x + y * y);
    long double kk = 1 - 1 / rho, gx = kk * x, gy = kk * y, gz = z;
    long double dg = gx * k->ray.dir.x + gy * k->ray.dir.y + gz * k->ray.dir.z;
    long double ng = sqrtl(gx * gx + gy * gy + gz * gz);
    long double sc = rt_vec3_length(k->ray.start) + rt_vec3_length(k->ray.dir) * t;
    return (double)(ng * sc / (fabsl(dg) * t)) * DBL_EPSILON / 2;
}

static void score(tally *T, const ray_case *k, const long double *ref, int nref,
                  const double *got, int ngot)
{
    int used[4] = {0, 0, 0, 0};
    int illcond0 = k->grazing_k >= 13;
    T->rays++;
    T->roots += nref;
    for (int i = 0; i < nref; i++) {
        /* a root closer to its neighbour than its own uncertainty is a
         * numerical touch: excluded like the k >= 13 grazing rays */
        int illcond = illcond0;
        for (int j = 0; j < nref; j++)
            if (j != i && fabsl(ref[j] - ref[i]) / fabsl(ref[i]) <= 64 * root_condition(k, ref[i]))
                illcond = 1;
        int best = -1;
        double bestrel = 1e300;
        for (int j = 0; j < ngot; j++) {
            double rel = (double)(fabsl((long double)got[j] - ref[i]) / fabsl(ref[i]));
            if (!used[j] && rel < bestrel) { bestrel = rel; best = j; }
        }
        double cond = root_condition(k, ref[i]);
        if (best >= 0 && bestrel <= fmax(MATCH_TOL, 64 * cond)) {
            used[best] = 1;
            if (!illcond && bestrel > T->maxrel) T->maxrel = bestrel;
            if (!illcond && bestrel / fmax(cond, DBL_EPSILON / 2) > T->maxcond)
                T->maxcond = bestrel / fmax(cond, DBL_EPSILON / 2);
        } else if (illcond) {
            T->miss_illcond++;
        } else {
            T->miss++;
        }
    }
    for (int j = 0; j < ngot; j++)
        if (!used[j]) { if (illcond0) T->false_illcond++; else T->falses++; }
}

#ifdef BENCH_PREV
/* ---- --oracle: rt_torus_hit against rt_torus_hit_prev on the oracle data --
 * The torus families of tests/data/oracle/torus.txt timed as bench/accuracy
 * times them (per family: the median of 9 passes over its rays, each pass
 * repeated to last >= 1 ms; summary: the ray-weighted mean over all families
 * but graze_rot_k13), the two routines alternating (which one goes first
 * swaps every round), `rounds` rounds; per family and in total, the min and
 * median over the rounds, and the median of the per-round ratio of the
 * totals.  Thread CPU time, so that time the process spends
 * descheduled on a shared machine does not count.  Also the missed / false
 * counts of both (oracle_match.h), to catch a broken build. */
#include "oracle_match.h"

typedef int (*torus_fn)(double, const rt_ray *, rt_hitinfo *);

static double cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static volatile double oracle_sink;

static double oracle_pass(torus_fn f, const oracle_case *cs, long n, long reps)
{
    rt_hitinfo h[RT_TORUS_MAX_HITS];
    double acc = 0, t0 = cpu_ns();
    for (long r = 0; r < reps; r++)
        for (long i = 0; i < n; i++)
            acc += f(cs[i].param, &cs[i].ray, h) ? h[0].t : 0;
    oracle_sink = acc;
    return cpu_ns() - t0;
}

#define ORACLE_MAX_FAM 32
#define ORACLE_MAX_ROUNDS 64

static int oracle_ab(const char *path, int rounds)
{
    static double fam_ns[2][ORACLE_MAX_FAM][ORACLE_MAX_ROUNDS], tot[2][ORACLE_MAX_ROUNDS];
    const torus_fn fns[2] = { rt_torus_hit, rt_torus_hit_prev };
    const char *names[2] = { "rt_torus_hit", "prev" };
    long count, fs[ORACLE_MAX_FAM], fc[ORACLE_MAX_FAM], bad[2][2] = { { 0, 0 }, { 0, 0 } };
    int nf = 0;
    char err[256];
    oracle_case *cs = oracle_load(path, &count, err, sizeof err);
    if (!cs) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    if (rounds < 1) rounds = 1;
    if (rounds > ORACLE_MAX_ROUNDS) rounds = ORACLE_MAX_ROUNDS;
    for (long i = 0; i < count; i++) {
        if (i == 0 || strcmp(cs[i].fam, cs[i - 1].fam)) {
            if (nf == ORACLE_MAX_FAM) break;
            fs[nf] = i;
            fc[nf++] = 0;
        }
        fc[nf - 1]++;
    }
    for (int m = 0; m < 2; m++)
        for (long i = 0; i < count; i++) {
            rt_hitinfo h[RT_TORUS_MAX_HITS];
            oracle_match om;
            oracle_evaluate(&cs[i], h, fns[m](cs[i].param, &cs[i].ray, h), &om);
            if (strcmp(cs[i].fam, "graze_rot_k13")) {
                bad[m][0] += om.missed;
                bad[m][1] += om.falses;
            }
        }
    for (int R = 0; R < rounds; R++)
        for (int k = 0; k < 2; k++) {
            int m = (R & 1) ? 1 - k : k;
            double sum = 0, w = 0;
            for (int f = 0; f < nf; f++) {
                long reps = 1;
                double v[9];
                while (oracle_pass(fns[m], cs + fs[f], fc[f], reps) < 1e6 && reps < (1L << 20))
                    reps *= 2;
                for (int p = 0; p < 9; p++)
                    v[p] = oracle_pass(fns[m], cs + fs[f], fc[f], reps) / ((double)reps * (double)fc[f]);
                qsort(v, 9, sizeof v[0], cmp_double);
                fam_ns[m][f][R] = v[4];
                if (strcmp(cs[fs[f]].fam, "graze_rot_k13")) {
                    sum += v[4] * (double)fc[f];
                    w += (double)fc[f];
                }
            }
            tot[m][R] = sum / w;
        }
    {
        /* the per-round ratio of the two totals: the two routines ran
         * back to back in each round, so load that shifts between rounds
         * cancels in it */
        double rat[ORACLE_MAX_ROUNDS];
        for (int R = 0; R < rounds; R++)
            rat[R] = tot[0][R] / tot[1][R];
        qsort(rat, (size_t)rounds, sizeof(double), cmp_double);
        printf("rt_torus_hit / prev, per round: median %.4f (quartiles %.4f, %.4f)\n",
               rat[rounds / 2], rat[rounds / 4], rat[3 * rounds / 4]);
    }
    printf("%-14s %5s   %-26s   %-26s\n", "family", "rays", "rt_torus_hit min (median)", "prev min (median)");
    for (int f = 0; f < nf; f++) {
        printf("%-14s %5ld", cs[fs[f]].fam, fc[f]);
        for (int m = 0; m < 2; m++) {
            qsort(fam_ns[m][f], (size_t)rounds, sizeof(double), cmp_double);
            printf("   %8.1f (%8.1f) ns      ", fam_ns[m][f][0], fam_ns[m][f][rounds / 2]);
        }
        printf("\n");
    }
    for (int m = 0; m < 2; m++) {
        qsort(tot[m], (size_t)rounds, sizeof(double), cmp_double);
        printf("%-12s all but graze_rot_k13: min %.1f, median %.1f ns/call over %d rounds;"
               " missed %ld, false %ld\n", names[m], tot[m][0], tot[m][rounds / 2], rounds,
               bad[m][0], bad[m][1]);
    }
    free(cs);
    return 0;
}
#endif

int main(int argc, char **argv)
{
    int per;
#ifdef BENCH_PREV
    if (argc > 1 && !strcmp(argv[1], "--oracle"))
        return oracle_ab("tests/data/oracle/torus.txt", argc > 2 ? atoi(argv[2]) : 9);
#endif
    per = argc > 1 ? atoi(argv[1]) : 400;
    double *times = malloc(sizeof(double) * (size_t)per * 5 * FAM_COUNT);
    double *all_times = malloc(sizeof(double) * (size_t)per * 5 * FAM_COUNT);
    long nall = 0;
#ifdef BENCH_PREV
    double *ptimes = malloc(sizeof(double) * (size_t)per * 5 * FAM_COUNT);
    double *pall_times = malloc(sizeof(double) * (size_t)per * 5 * FAM_COUNT);
#endif
    mpfr_inits2(REF_PREC, tmp_a, tmp_b, (mpfr_ptr)0);
    printf("%-22s %5s %5s | %-44s | %-11s %-11s | %s\n", "family", "rays", "roots",
           "rt_torus_hit: miss false maxrel (cond-ulps)", "depressed", "raw", "median ns");
    for (int fam = 0; fam < FAM_COUNT; fam++) {
        tally T, T2, T3, Tp;
        int nt = 0;
        memset(&Tp, 0, sizeof Tp);
        memset(&T, 0, sizeof T); memset(&T2, 0, sizeof T2); memset(&T3, 0, sizeof T3);
        for (int ri = 0; ri < 5; ri++) {
            for (int i = 0; i < per; i++) {
                ray_case k = make_case(fam, fam == FAM_EASY || fam == FAM_FAR || fam == FAM_SCALE
                                                ? pick_r() : RADII[ri]);
                long double ref[4];
                rt_hitinfo hits[4];
                double got[4], t2[4], t3[4], t_start;
                int nref = ref_roots(&k.ray, k.r, ref);
                int n = rt_torus_hit(k.r, &k.ray, hits), n2, n3;
                for (int j = 0; j < n; j++) got[j] = hits[j].t;
                score(&T, &k, ref, nref, got, n);
                n2 = alt_depressed(k.r, &k.ray, t2);
                score(&T2, &k, ref, nref, t2, n2);
                n3 = alt_raw(k.r, &k.ray, t3);
                score(&T3, &k, ref, nref, t3, n3);
                t_start = now_ns();
                for (int rep = 0; rep < TIMING_REPS; rep++) {
                    rt_ray rr = k.ray;
                    __asm__ volatile("" : : "g"(&rr) : "memory");
                    n = rt_torus_hit(k.r, &rr, hits);
                    __asm__ volatile("" : : "g"(hits) : "memory");
                }
                times[nt++] = (now_ns() - t_start) / TIMING_REPS;
                all_times[nall++] = times[nt - 1];
#ifdef BENCH_PREV
                {
                    int np = rt_torus_hit_prev(k.r, &k.ray, hits);
                    for (int j = 0; j < np; j++) got[j] = hits[j].t;
                    score(&Tp, &k, ref, nref, got, np);
                }
                t_start = now_ns();
                for (int rep = 0; rep < TIMING_REPS; rep++) {
                    rt_ray rr = k.ray;
                    __asm__ volatile("" : : "g"(&rr) : "memory");
                    n = rt_torus_hit_prev(k.r, &rr, hits);
                    __asm__ volatile("" : : "g"(hits) : "memory");
                }
                ptimes[nt - 1] = (now_ns() - t_start) / TIMING_REPS;
                pall_times[nall - 1] = ptimes[nt - 1];
#endif
            }
        }
        qsort(times, (size_t)nt, sizeof(double), cmp_double);
        printf("%-22s %5ld %5ld | %4ld %4ld %8.1e (%5.1f) [ill: %ld/%ld] | %4ld/%-5ld %4ld/%-5ld | %6.1f\n",
               FAM_NAME[fam], T.rays, T.roots, T.miss, T.falses, T.maxrel, T.maxcond,
               T.miss_illcond, T.false_illcond, T2.miss, T2.falses, T3.miss, T3.falses,
               times[nt / 2]);
#ifdef BENCH_PREV
        qsort(ptimes, (size_t)nt, sizeof(double), cmp_double);
        printf("  %-20s prev version:  %4ld %4ld %8.1e (%5.1f) [ill: %ld/%ld] %36s %6.1f\n", "",
               Tp.miss, Tp.falses, Tp.maxrel, Tp.maxcond, Tp.miss_illcond, Tp.false_illcond, "",
               ptimes[nt / 2]);
#endif
        fflush(stdout);
    }
    qsort(all_times, (size_t)nall, sizeof(double), cmp_double);
    printf("all families: median %.1f ns/call, 90th percentile %.1f ns/call\n",
           all_times[nall / 2], all_times[nall * 9 / 10]);
#ifdef BENCH_PREV
    qsort(pall_times, (size_t)nall, sizeof(double), cmp_double);
    printf("prev version: median %.1f ns/call, 90th percentile %.1f ns/call\n",
           pall_times[nall / 2], pall_times[nall * 9 / 10]);
    free(ptimes);
    free(pall_times);
#endif
    mpfr_clears(tmp_a, tmp_b, (mpfr_ptr)0);
    mpfr_free_cache();
    free(times);
    free(all_times);
    return 0;
}
