/* Tests of rt_torus_hit: analytic hit times on the hard configurations at
 * every tube radius, bad input, and seeded random-ray property tests against
 * a dense long-double sampling of the implicit function. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <float.h>
#include <cmocka.h>
#include "rt/shapes.h"
#include "math/dd.h"

static const double RADII[] = {0.5, 0.1, 0.01, 0.001, 0.0001};
#define NRADII 5
/* Direction scales and origin distances every analytic case is run with. */
static const double SCALES[] = {1e-8, 1e-3, 1, 7.5, 1e3, 1e8};
#define NSCALES 6
/* Hit times of well-conditioned crossings: relative error bound (the bar is
 * 1e-13; the method gives a few ulps). */
#define T_TOL 1e-14

static void check_t(double got, long double want, double tol)
{
    long double rel = fabsl((long double)got - want) / fabsl(want);
    if (!(rel <= tol))
        fail_msg("t = %.17g, want %.20Lg (rel err %.3Lg > %.3g)", got, want, rel, tol);
}

/* The tube function in long double: < 0 inside. */
static long double tube_g(long double x, long double y, long double z, double r)
{
    long double rho = sqrtl(x * x + y * y);
    return (rho - 1) * (rho - 1) + z * z - (long double)r * r;
}

/* Common checks: sorted, alternating, first flag from the origin's side,
 * generic fields filled in. */
static void check_hits(double r, const rt_ray *ray, const rt_hitinfo *h, int n)
{
    int inside = tube_g(ray->start.x, ray->start.y, ray->start.z, r) < 0;
    assert_true(n >= 0 && n <= RT_TORUS_MAX_HITS);
    for (int i = 0; i < n; i++) {
        rt_vec3 p = rt_ray_at(ray, h[i].t);
        assert_true(h[i].t > 0);
        if (i > 0)
            assert_true(h[i].t >= h[i - 1].t);
        assert_int_equal(h[i].is_entering, (i % 2 == 0) ? !inside : inside);
        assert_int_equal(h[i].surface, 0);
        assert_null(h[i].object);
        assert_true(fabs(h[i].point.x - p.x) <= 0 && fabs(h[i].point.z - p.z) <= 0);
        /* outward normal points away from the tube's core circle */
        {
            double rho = sqrt(p.x * p.x + p.y * p.y);
            double ox = p.x - p.x / rho, oy = p.y - p.y / rho, oz = p.z;
            assert_true(ox * h[i].normal.x + oy * h[i].normal.y + oz * h[i].normal.z > 0);
        }
    }
    assert_int_equal(n % 2, inside);
}

static void torus_equatorial_ray_hits_four_times(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++) {
            double r = RADII[i], k = SCALES[j], sx = -3.0 - SCALES[j];
            rt_ray ray = rt_ray_make(rt_vec3_make(sx, 0, 0), rt_vec3_make(k, 0, 0));
            long double xs[4] = {-(1.0L + r), -(1.0L - r), 1.0L - r, 1.0L + r};
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_int_equal(n, 4);
            check_hits(r, &ray, h, n);
            for (int m = 0; m < 4; m++)
                check_t(h[m].t, (xs[m] - sx) / k, T_TOL);
        }
}

static void torus_equatorial_ray_from_far_away_hits_four_times(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int e = 2; e <= 8; e++) {
            double r = RADII[i], sx = -pow(10.0, e), k = 1e-3 * pow(10.0, e);
            rt_ray ray = rt_ray_make(rt_vec3_make(0, sx, 0), rt_vec3_make(0, k, 0));
            long double ys[4] = {-(1.0L + r), -(1.0L - r), 1.0L - r, 1.0L + r};
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_int_equal(n, 4);
            check_hits(r, &ray, h, n);
            for (int m = 0; m < 4; m++)
                check_t(h[m].t, (ys[m] - sx) / k, T_TOL);
        }
}

static void torus_ray_along_axis_misses(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++) {
            double r = RADII[i];
            rt_hitinfo h[4];
            rt_ray up = rt_ray_make(rt_vec3_make(0, 0, -5), rt_vec3_make(0, 0, SCALES[j]));
            /* parallel to the axis, just inside the hole */
            rt_ray near = rt_ray_make(rt_vec3_make((1 - r) * (1 - 1e-9), 0, 5),
                                      rt_vec3_make(0, 0, -SCALES[j]));
            rt_ray far = rt_ray_make(rt_vec3_make(0, 0, 1e8), rt_vec3_make(0, 0, -SCALES[j]));
            assert_int_equal(rt_torus_hit(r, &up, h), 0);
            assert_int_equal(rt_torus_hit(r, &near, h), 0);
            assert_int_equal(rt_torus_hit(r, &far, h), 0);
        }
}

static void torus_ray_through_centre_line_hits_twice(void **state)
{
    /* y = 1, z = 0, along x: (sqrt(x² + 1) − 1)² = r² → x = ±sqrt(2r + r²) */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++) {
            double r = RADII[i], k = SCALES[j];
            rt_ray ray = rt_ray_make(rt_vec3_make(-4, 1, 0), rt_vec3_make(k, 0, 0));
            long double x = sqrtl(2.0L * r + (long double)r * r);
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_int_equal(n, 2);
            check_hits(r, &ray, h, n);
            check_t(h[0].t, (-x + 4) / k, T_TOL);
            check_t(h[1].t, (x + 4) / k, T_TOL);
        }
}

static void torus_ray_through_centre_crosses_hole_only(void **state)
{
    /* through the origin at 45° to the plane: passes the hole, the tube is
     * at |z| <= r << ρ near ρ = 1 → no hit; in the plane → four hits */
    (void)state;
    for (int i = 0; i < NRADII; i++) {
        double r = RADII[i];
        rt_hitinfo h[4];
        rt_ray tilt = rt_ray_make(rt_vec3_make(-5, 0, -5), rt_vec3_make(1e-3, 0, 1e-3));
        rt_ray flat = rt_ray_make(rt_vec3_make(-3e4, -3e4, 0), rt_vec3_make(7, 7, 0));
        if (r < 0.5)
            assert_int_equal(rt_torus_hit(r, &tilt, h), 0);
        assert_int_equal(rt_torus_hit(r, &flat, h), 4);
        check_hits(r, &flat, h, 4);
        check_t(h[0].t, (3e4L - (1.0L + r) / sqrtl(2)) / 7, T_TOL);
        check_t(h[3].t, (3e4L + (1.0L + r) / sqrtl(2)) / 7, T_TOL);
    }
}

static void torus_vertical_grazing_ray_inside_hits_twice(void **state)
{
    /* x = 1 + b, y = 0, along z: b² + z² = r² → z = ±sqrt(r² − b²) */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int e = 1; e <= 15; e++) {
            double r = RADII[i];
            double sx = 1 + r * (1 - pow(10.0, -e));
            long double b = (long double)sx - 1;        /* exact */
            long double z = sqrtl(((long double)r - b) * ((long double)r + b));
            rt_ray ray = rt_ray_make(rt_vec3_make(sx, 0, -3), rt_vec3_make(0, 0, 0.5));
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            /* a crossing at distance δ = r 10^-e from tangency: t has
             * condition ~ ulp / sqrt(δ / r) in the input, but the input is
             * exact here, and so is the reference: the bar holds at every k */
            double tol = T_TOL;
            if (!(z > 0)) {     /* rounding put the ray outside the tube */
                assert_int_equal(n, 0);
                continue;
            }
            assert_int_equal(n, 2);
            check_hits(r, &ray, h, n);
            check_t(h[0].t, (-z + 3) / 0.5L, tol);
            check_t(h[1].t, (z + 3) / 0.5L, tol);
        }
}

static void torus_vertical_grazing_ray_outside_misses(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int e = 1; e <= 12; e++) {
            double r = RADII[i];
            rt_hitinfo h[4];
            rt_ray out = rt_ray_make(rt_vec3_make(1 + r * (1 + pow(10.0, -e)), 0, -3),
                                     rt_vec3_make(0, 0, 0.5));
            rt_ray in = rt_ray_make(rt_vec3_make(1 - r * (1 + pow(10.0, -e)), 0, 3),
                                    rt_vec3_make(0, 0, -2e5));
            assert_int_equal(rt_torus_hit(r, &out, h), 0);
            assert_int_equal(rt_torus_hit(r, &in, h), 0);
        }
}

static void torus_vertical_grazing_ray_at_inner_wall_hits_twice(void **state)
{
    /* x = 1 − r + r 10^-e: just inside the tube at its hole side (the hole
     * cull must keep these); z = ±sqrt(r² − b²), b = x − 1 */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int e = 1; e <= 15; e++) {
            double r = RADII[i];
            double sx = 1 - r * (1 - pow(10.0, -e));
            long double b = (long double)sx - 1;        /* exact */
            long double z = sqrtl(((long double)r - b) * ((long double)r + b));
            double tol = T_TOL;         /* exact input: see the test above */
            for (int k = 0; k < NSCALES; k++) {
                double sc = SCALES[k];
                rt_ray ray = rt_ray_make(rt_vec3_make(sx, 0, -3), rt_vec3_make(0, 0, sc));
                rt_hitinfo h[4];
                int n = rt_torus_hit(r, &ray, h);
                if (!(z > 0)) { /* rounding put the ray outside the tube */
                    assert_int_equal(n, 0);
                    continue;
                }
                assert_int_equal(n, 2);
                check_hits(r, &ray, h, n);
                check_t(h[0].t, (-z + 3) / (long double)sc, tol);
                check_t(h[1].t, (z + 3) / (long double)sc, tol);
            }
        }
}

static void torus_steep_rays_through_hole_miss(void **state)
{
    /* tilted rays crossing the slab |z| <= r inside the hole (ρ < 1 − r all
     * the way), from both sides and at every direction scale: no hits */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < 16; j++) {
            double r = RADII[i], phi = 0.4 * j;
            double rho0 = (1 - r) * (j % 4 == 0 ? 0.0 : 1.0 - pow(10.0, -(j % 4 + 1)));
            rt_vec3 P = rt_vec3_make(rho0 * cos(phi), rho0 * sin(phi), 0);
            /* lateral drift over the slab well below the gap to the wall */
            rt_vec3 dir = rt_vec3_make(-1e-3 * (1 - r) * cos(phi), -1e-3 * (1 - r) * sin(phi), 1);
            for (int k = 0; k < NSCALES; k++) {
                rt_hitinfo h[4];
                rt_vec3 c = rt_vec3_scale(dir, (j & 1 ? -1 : 1) * SCALES[k]);
                rt_ray ray = rt_ray_make(rt_vec3_add_scaled(P, c, -3 / SCALES[k]), c);
                assert_int_equal(rt_torus_hit(r, &ray, h), 0);
            }
        }
}

static void torus_ray_starting_in_tube_exits_once(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++) {
            double r = RADII[i], k = SCALES[j];
            rt_ray ray = rt_ray_make(rt_vec3_make(0, -1, 0.25 * r), rt_vec3_make(0, 0, k));
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_int_equal(n, 1);
            check_hits(r, &ray, h, n);
            assert_int_equal(h[0].is_entering, 0);
            check_t(h[0].t, 0.75L * r / k, T_TOL);
        }
}

static void torus_ray_tangent_to_top_circle_touches_or_misses(void **state)
{
    /* z = r, along y through x = 1: G = (sqrt(1 + y²) − 1)² >= 0 — only a
     * touch, which may be reported as a pair or not at all */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++) {
            double r = RADII[i];
            rt_ray ray = rt_ray_make(rt_vec3_make(1, -3, r), rt_vec3_make(0, SCALES[j], 0));
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_true(n == 0 || n == 2);
            check_hits(r, &ray, h, n);
        }
}

static void torus_ray_dipping_below_top_circle_hits_twice(void **state)
{
    /* z = r − δ: (sqrt(1 + y²) − 1)² = 2rδ − δ² → y = ±sqrt((1 + w)² − 1).
     * 4th-order contact: y ∝ δ^(1/4), so a 1-ulp change of z0 moves the
     * roots by ulp(r) / (4δ) relative to y: the tolerance allows 4 such
     * units on top of the well-conditioned 1e-12. */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int e = 1; e <= 12; e++) {
            double r = RADII[i], z0 = r * (1 - pow(10.0, -e));
            long double dz = (long double)r - z0;
            long double w = sqrtl(dz * (2.0L * r - dz));
            long double y = sqrtl(w * (2 + w));
            rt_ray ray = rt_ray_make(rt_vec3_make(1, -3, z0), rt_vec3_make(0, 2, 0));
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_int_equal(n, 2);
            check_hits(r, &ray, h, n);
            {
                double cond = (double)(DBL_EPSILON * r / dz / 4 * y / ((3 - y) / 2));
                check_t(h[0].t, (3 - y) / 2, 1e-12 + 4 * cond);
                check_t(h[1].t, (3 + y) / 2, 1e-12 + 4 * cond);
            }
        }
}

static void torus_horizontal_ray_at_the_top_plane_has_no_hit_one_ulp_below_has_all(
    void **state)
{
    /* A horizontal ray at |z| >= r stops at the slab test (G >= 0 on it, no
     * sign change), exactly, without slack; one ulp inside (|z| = r − ulp)
     * it still crosses: along y at x = 1 twice (ρ = 1 + w), along x through
     * the centre four times, at ρ = 1 ± w, w = sqrt(r² − z²). */
    (void)state;
    for (int i = 0; i < NRADII; i++)
        for (int j = 0; j < NSCALES; j++)
            for (int sg = -1; sg <= 1; sg += 2) {
                double r = RADII[i], sc = SCALES[j];
                double zin = sg * nextafter(r, 0), zout[2] = { sg * r, sg * nextafter(r, 1) };
                long double w = sqrtl(((long double)r - fabs(zin)) * ((long double)r + fabs(zin)));
                rt_hitinfo h[4];
                rt_ray ray;
                int n;
                for (int k = 0; k < 2; k++) {
                    ray = rt_ray_make(rt_vec3_make(1, -3, zout[k]), rt_vec3_make(0, sc, 0));
                    assert_int_equal(rt_torus_hit(r, &ray, h), 0);
                    ray = rt_ray_make(rt_vec3_make(-3, 0, zout[k]), rt_vec3_make(sc, 0, 0));
                    assert_int_equal(rt_torus_hit(r, &ray, h), 0);
                }
                ray = rt_ray_make(rt_vec3_make(1, -3, zin), rt_vec3_make(0, sc, 0));
                n = rt_torus_hit(r, &ray, h);
                assert_int_equal(n, 2);
                check_hits(r, &ray, h, n);
                {
                    long double y = sqrtl(w * (2 + w));
                    check_t(h[0].t, (3 - y) / sc, T_TOL);
                    check_t(h[1].t, (3 + y) / sc, T_TOL);
                }
                ray = rt_ray_make(rt_vec3_make(-3, 0, zin), rt_vec3_make(sc, 0, 0));
                n = rt_torus_hit(r, &ray, h);
                assert_int_equal(n, 4);
                check_hits(r, &ray, h, n);
                check_t(h[0].t, (2 - w) / sc, T_TOL);
                check_t(h[1].t, (2 + w) / sc, T_TOL);
                check_t(h[2].t, (4 - w) / sc, T_TOL);
                check_t(h[3].t, (4 + w) / sc, T_TOL);
            }
}

static void torus_ray_dipping_below_top_circle_regressions(void **state)
{
    /* rays (from the bench's top-circle family) on which the previous
     * version returned both hits at the tangent point: the Halley iteration
     * "converged" on a tiny step where F is flat (4th-order contact).
     * Exact roots from the 256-bit MPFR reference, to ~1e-17. */
    rt_ray ray = rt_ray_make(rt_vec3_make(0x1.a0271673a13f6p+2, -0x1.9e21bd7c61e21p+1,
                                          0x1.a36e2eaabac23p-14),
                             rt_vec3_make(-0x1.eec41bab89433p+5, 0x1.525d17991b495p+5, 0));
    rt_hitinfo h[4];
    int n;
    (void)state;
    n = rt_torus_hit(0x1.a36e2eb1c432dp-14, &ray, h);
    assert_int_equal(n, 2);
    check_hits(0x1.a36e2eb1c432dp-14, &ray, h, n);
    check_t(h[0].t, 0.096009920992398825L, 1e-10);
    check_t(h[1].t, 0.09601244548391183L, 1e-10);
}

/* The worst rays of the oracle's grazing families before the double-double
 * polish (tests/data/oracle/torus.txt), with their exact roots (rational
 * arithmetic on the exact inputs, 50 digits): a k = 15 axis-aligned ray
 * grazing the outside of a tube of radius 1e-3 (the roots 3e-10 apart; it
 * was 3.8e-8 off: the bounding-sphere half-chord, cut below its rounding,
 * had dropped them), and a k = 12 ray in the equatorial plane grazing the
 * outer equator of a 1e-4 tube (2.2e-11 off). */
static void torus_oracle_grazing_regressions(void **state)
{
    rt_hitinfo h[4];
    rt_ray axis = rt_ray_make(rt_vec3_make(-0x1.004189374bc6ap+0, -0x0p+0, -0x1.9097b08b30982p-7),
                              rt_vec3_make(-0x0p+0, 0x0p+0, 0x1.8f635c9868b8p+1));
    rt_ray plane = rt_ray_make(rt_vec3_make(0x1.e0a286fd02231p+1, -0x1.7503fb8ee4cd4p+0, 0x0p+0),
                               rt_vec3_make(-0x1.aa6e59d001679p+1, 0x1.3121b793b015p+1, 0x0p+0));
    (void)state;
    assert_int_equal(rt_torus_hit(0x1.0624dd2f1a9fcp-10, &axis, h), 2);
    check_hits(0x1.0624dd2f1a9fcp-10, &axis, h, 2);
    check_t(h[0].t, 0.0039180296456410098232887031121562880153677721304L, 2 * DBL_EPSILON);
    check_t(h[1].t, 0.0039180299464991722614765054676633778729553398935L, 2 * DBL_EPSILON);
    assert_int_equal(rt_torus_hit(0x1.a36e2eb1c432dp-14, &plane, h), 2);
    check_hits(0x1.a36e2eb1c432dp-14, &plane, h, 2);
    check_t(h[0].t, 0.95242086276355493214645269366186635360223109986172L, 2 * DBL_EPSILON);
    check_t(h[1].t, 0.95242155328168465299708451050669443101655993281357L, 2 * DBL_EPSILON);
}

/* The error-free transforms of math/dd.h (the polish's double-double
 * arithmetic): exact on known values, and the product's error equal to
 * fma's (correctly rounded a·b − p) on seeded random operands of every
 * magnitude used by the torus. */
static void torus_dd_transforms_are_exact(void **state)
{
    double e, p, s;
    unsigned long long x = 0x243F6A8885A308D3ull;
    (void)state;
    /* (1 + 2^-30)² = 1 + 2^-29 + 2^-60 */
    p = rt__dd_two_prod(1 + 0x1p-30, 1 + 0x1p-30, &e);
    assert_true(p == 1 + 0x1p-29 && e == 0x1p-60);
    p = rt__dd_two_sqr(1 + 0x1p-30, &e);
    assert_true(p == 1 + 0x1p-29 && e == 0x1p-60);
    /* (2^27 + 1)(2^27 − 1) = 2^54 − 1 */
    p = rt__dd_two_prod(0x1p27 + 1, 0x1p27 - 1, &e);
    assert_true(p == 0x1p54 && e == -1.0);
    s = rt__dd_two_sum(1.0, 0x1p-60, &e);
    assert_true(s == 1.0 && e == 0x1p-60);
    s = rt__dd_two_sum(0x1p-60, -1.0, &e);
    assert_true(s == -1.0 && e == 0x1p-60);
    s = rt__dd_fast_two_sum(1.0, -0x1p-54, &e);
    assert_true(s == 1.0 && e == -0x1p-54);
    for (int i = 0; i < 100000; i++) {
        double a, b, m;
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        a = ldexp((double)(x >> 11) / 9007199254740992.0 - 0.5, (int)(x % 61) - 30);
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        b = ldexp((double)(x >> 11) / 9007199254740992.0 - 0.5, (int)(x % 61) - 30);
        p = rt__dd_two_prod(a, b, &e);
        assert_true(p == a * b && e == fma(a, b, -p));
        p = rt__dd_two_sqr(a, &e);
        assert_true(p == a * a && e == fma(a, a, -p));
        /* s + e = a + b exactly: the same pair in either order, and e is
         * what fma-free exact arithmetic gives when |a| >= |b| */
        s = rt__dd_two_sum(a, b, &e);
        m = rt__dd_two_sum(b, a, &p);
        assert_true(s == a + b && m == s && p == e);
        if (fabs(a) >= fabs(b)) {
            m = rt__dd_fast_two_sum(a, b, &p);
            assert_true(m == s && p == e);
        }
    }
}

static void torus_bad_input_gives_no_hits(void **state)
{
    rt_hitinfo h[4];
    rt_ray ok = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(1, 0, 0));
    rt_ray zero = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(0, 0, 0));
    rt_ray nan_s = rt_ray_make(rt_vec3_make(NAN, 0, 0), rt_vec3_make(1, 0, 0));
    rt_ray inf_c = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(INFINITY, 0, 0));
    rt_ray sub_c = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(4.9e-324, 0, 0));
    rt_ray tiny_c = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(1e-300, 0, 0));
    rt_ray big_c = rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(1e300, 1e300, 0));
    (void)state;
    assert_int_equal(rt_torus_hit(0.0, &ok, h), 0);
    assert_int_equal(rt_torus_hit(1.0, &ok, h), 0);
    assert_int_equal(rt_torus_hit(-0.5, &ok, h), 0);
    assert_int_equal(rt_torus_hit(NAN, &ok, h), 0);
    assert_int_equal(rt_torus_hit(0.5, &zero, h), 0);
    assert_int_equal(rt_torus_hit(0.5, &nan_s, h), 0);
    assert_int_equal(rt_torus_hit(0.5, &inf_c, h), 0);
    /* tiny and huge (finite) directions still work: t just scales */
    assert_int_equal(rt_torus_hit(0.5, &sub_c, h), 0); /* every t overflows */
    assert_int_equal(rt_torus_hit(0.5, &tiny_c, h), 4);
    check_t(h[0].t, 3.5L / 1e-300L, T_TOL);
    (void)rt_torus_hit(0.5, &big_c, h);         /* no crash, no assertion */
}

static void torus_non_finite_component_gives_no_hits(void **state)
{
    /* NaN, +Inf or -Inf in any one (or every) component of the start or
     * the direction of rays that hit (axis-aligned, with zero components
     * that meet the infinity in 0 * Inf, and oblique) */
    static const double bad[3] = { NAN, INFINITY, -INFINITY };
    const rt_ray base[3] = {
        rt_ray_make(rt_vec3_make(-5, 0, 0), rt_vec3_make(1, 0, 0)),
        rt_ray_make(rt_vec3_make(-3, 0.1, 0.02), rt_vec3_make(1, 0.01, 0.005)),
        rt_ray_make(rt_vec3_make(1, -3, 0.05), rt_vec3_make(0, 1e-200, 0)),
    };
    rt_hitinfo h[4];
    (void)state;
    for (int b = 0; b < 3; b++) {
        assert_true(rt_torus_hit(0.1, &base[b], h) >= 2);
        for (int k = 0; k < 3; k++) {
            for (int i = 0; i < 6; i++) {
                rt_ray ray = base[b];
                double *v = i < 3 ? &ray.start.x + i : &ray.dir.x + (i - 3);
                *v = bad[k];
                assert_int_equal(rt_torus_hit(0.1, &ray, h), 0);
            }
            {
                rt_ray ray = base[b];
                ray.start = rt_vec3_make(bad[k], bad[k], bad[k]);
                assert_int_equal(rt_torus_hit(0.1, &ray, h), 0);
                ray = base[b];
                ray.dir = rt_vec3_make(bad[k], bad[k], bad[k]);
                assert_int_equal(rt_torus_hit(0.1, &ray, h), 0);
            }
        }
    }
}

/* ---- seeded random rays ---------------------------------------------------- */
static unsigned long long rng = 12345;
static double urand(void)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

/* Sign changes of G along the ray, sampled densely in long double over the
 * bounding sphere's chord. */
static int sampled_crossings(double r, const rt_ray *ray)
{
    long double sx = ray->start.x, sy = ray->start.y, sz = ray->start.z;
    long double cx = ray->dir.x, cy = ray->dir.y, cz = ray->dir.z;
    long double a = cx * cx + cy * cy + cz * cz, b = sx * cx + sy * cy + sz * cz;
    long double cc = sx * sx + sy * sy + sz * sz - (1.0L + r) * (1.0L + r);
    long double disc = b * b - a * cc, t0, t1, prev;
    int n = 0;
    const int N = 40000;
    if (disc <= 0)
        return 0;
    t0 = (-b - sqrtl(disc)) / a;
    t1 = (-b + sqrtl(disc)) / a;
    if (t0 < 0)
        t0 = 0;
    prev = tube_g(sx + cx * t0, sy + cy * t0, sz + cz * t0, r);
    for (int i = 1; i <= N; i++) {
        long double t = t0 + (t1 - t0) * i / N;
        long double g = tube_g(sx + cx * t, sy + cy * t, sz + cz * t, r);
        if ((g < 0) != (prev < 0))
            n++;
        prev = g;
    }
    return n;
}

static void torus_random_rays_satisfy_the_equation_and_match_sampling(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++) {
        double r = RADII[i];
        for (int k = 0; k < 400; k++) {
            /* origin at distance 2.5 .. 1e4, aimed at a random point of the
             * solid torus, |c| = 1e-6 .. 1e6 */
            double th = 2 * 3.14159265358979 * urand(), ps = 2 * 3.14159265358979 * urand();
            double rr = r * urand(), rho = 1 + rr * cos(ps);
            rt_vec3 T = rt_vec3_make(rho * cos(th), rho * sin(th), rr * sin(ps));
            rt_vec3 S = rt_vec3_make(urand() - 0.5, urand() - 0.5, urand() - 0.5);
            double dist = 2.5 * pow(4000.0, urand()), sc = pow(10.0, 12 * urand() - 6);
            rt_vec3 c;
            rt_ray ray;
            rt_hitinfo h[4];
            int n;
            S = rt_vec3_scale(rt_vec3_normalize(S), dist);
            c = rt_vec3_scale(rt_vec3_normalize(rt_vec3_sub(T, S)), sc);
            ray = rt_ray_make(S, c);
            n = rt_torus_hit(r, &ray, h);
            check_hits(r, &ray, h, n);
            for (int m = 0; m < n; m++) {
                /* on the surface: |G| / |∇G| (distance to the tube, to first
                 * order) within rounding of the point's coordinates */
                long double x = (long double)S.x + (long double)c.x * h[m].t;
                long double y = (long double)S.y + (long double)c.y * h[m].t;
                long double z = (long double)S.z + (long double)c.z * h[m].t;
                long double g = tube_g(x, y, z, r);
                long double dist_to_surface = fabsl(g) / (2 * r);
                assert_true(dist_to_surface <= 16 * DBL_EPSILON * (dist + 2));
            }
            if (dist < 100)   /* sampling resolves these chords */
                assert_int_equal(n, sampled_crossings(r, &ray));
        }
    }
}

static void torus_random_rays_starting_inside_alternate(void **state)
{
    (void)state;
    for (int i = 0; i < NRADII; i++) {
        double r = RADII[i];
        for (int k = 0; k < 400; k++) {
            double th = 2 * 3.14159265358979 * urand(), ps = 2 * 3.14159265358979 * urand();
            double rr = 0.95 * r * urand(), rho = 1 + rr * cos(ps);
            rt_vec3 S = rt_vec3_make(rho * cos(th), rho * sin(th), rr * sin(ps));
            rt_vec3 c = rt_vec3_make(urand() - 0.5, urand() - 0.5, urand() - 0.5);
            rt_ray ray = rt_ray_make(S, rt_vec3_scale(c, pow(10.0, 8 * urand() - 4)));
            rt_hitinfo h[4];
            int n = rt_torus_hit(r, &ray, h);
            assert_true(n == 1 || n == 3);
            check_hits(r, &ray, h, n);
            assert_int_equal(n, sampled_crossings(r, &ray));
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(torus_equatorial_ray_hits_four_times),
        cmocka_unit_test(torus_equatorial_ray_from_far_away_hits_four_times),
        cmocka_unit_test(torus_ray_along_axis_misses),
        cmocka_unit_test(torus_ray_through_centre_line_hits_twice),
        cmocka_unit_test(torus_ray_through_centre_crosses_hole_only),
        cmocka_unit_test(torus_vertical_grazing_ray_inside_hits_twice),
        cmocka_unit_test(torus_vertical_grazing_ray_outside_misses),
        cmocka_unit_test(torus_vertical_grazing_ray_at_inner_wall_hits_twice),
        cmocka_unit_test(torus_steep_rays_through_hole_miss),
        cmocka_unit_test(torus_ray_starting_in_tube_exits_once),
        cmocka_unit_test(torus_ray_tangent_to_top_circle_touches_or_misses),
        cmocka_unit_test(torus_ray_dipping_below_top_circle_hits_twice),
        cmocka_unit_test(torus_horizontal_ray_at_the_top_plane_has_no_hit_one_ulp_below_has_all),
        cmocka_unit_test(torus_ray_dipping_below_top_circle_regressions),
        cmocka_unit_test(torus_oracle_grazing_regressions),
        cmocka_unit_test(torus_dd_transforms_are_exact),
        cmocka_unit_test(torus_bad_input_gives_no_hits),
        cmocka_unit_test(torus_non_finite_component_gives_no_hits),
        cmocka_unit_test(torus_random_rays_satisfy_the_equation_and_match_sampling),
        cmocka_unit_test(torus_random_rays_starting_inside_alternate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
