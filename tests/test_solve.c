/* Tests of the internal polynomial root finders (src/solve). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <float.h>
#include <cmocka.h>
#include "solve/solve.h"

/* Roots built from known factors: relative tolerance a few ulps for simple
 * roots; clustered roots are only defined to ~sqrt(ulp) by the rounded
 * coefficients and get that tolerance (stated per test). */
#define SIMPLE_TOL (8 * DBL_EPSILON)

static void assert_close(double got, double want, double rel)
{
    double err = fabs(got - want), scale = fabs(want) > 0 ? fabs(want) : 1.0;
    if (!(err <= rel * scale))
        fail_msg("got %.17g want %.17g (rel err %.3g > %.3g)", got, want, err / scale, rel);
}

/* (x - a)(x - b)(x - c)(x - d) expanded; exact for small integer roots */
static void quartic_from_roots(double a, double b, double c, double d, double k[5])
{
    k[4] = 1;
    k[3] = -(a + b + c + d);
    k[2] = a * b + a * c + a * d + b * c + b * d + c * d;
    k[1] = -(a * b * c + a * b * d + a * c * d + b * c * d);
    k[0] = a * b * c * d;
}

static void quadratic_two_simple_roots(void **state)
{
    double x[2];
    (void)state;
    assert_int_equal(rt__solve_quadratic(1, -3, 2, x), 2);
    assert_close(x[0], 1, SIMPLE_TOL);
    assert_close(x[1], 2, SIMPLE_TOL);
}

static void quadratic_without_cancellation_for_tiny_root(void **state)
{
    /* x² − 1e8 x + 1: roots 1e-8 (to 1e-24) and 1e8; the textbook formula
     * loses the small one completely */
    double x[2];
    (void)state;
    assert_int_equal(rt__solve_quadratic(1, -1e8, 1, x), 2);
    assert_close(x[0], 1e-8, SIMPLE_TOL);
    assert_close(x[1], 1e8, SIMPLE_TOL);
}

static void quadratic_huge_and_tiny_coefficients(void **state)
{
    double x[2];
    (void)state;
    /* 1e300 (x − 1)(x − 3): b² overflows unless the coefficients are scaled */
    assert_int_equal(rt__solve_quadratic(1e300, -4e300, 3e300, x), 2);
    assert_close(x[0], 1, SIMPLE_TOL);
    assert_close(x[1], 3, SIMPLE_TOL);
    assert_int_equal(rt__solve_quadratic(1e-300, -4e-300, 3e-300, x), 2);
    assert_close(x[0], 1, SIMPLE_TOL);
    assert_close(x[1], 3, SIMPLE_TOL);
}

static void quadratic_double_root_and_no_root(void **state)
{
    double x[2];
    (void)state;
    assert_int_equal(rt__solve_quadratic(1, -2, 1, x), 1);
    assert_close(x[0], 1, SIMPLE_TOL);
    assert_int_equal(rt__solve_quadratic(1, 0, 1, x), 0);
    assert_int_equal(rt__solve_quadratic(0, 2, -1, x), 1);   /* linear */
    assert_close(x[0], 0.5, SIMPLE_TOL);
    assert_int_equal(rt__solve_quadratic(0, 0, 1, x), 0);
    assert_int_equal(rt__solve_quadratic(NAN, 1, 1, x), 0);
}

static void cubic_three_simple_roots(void **state)
{
    /* (x + 2)(x − 1)(x − 5) = x³ − 4x² − 7x + 10 */
    double k[4] = {10, -7, -4, 1}, x[3];
    (void)state;
    assert_int_equal(rt__solve_cubic(k, -INFINITY, INFINITY, x), 3);
    assert_close(x[0], -2, SIMPLE_TOL);
    assert_close(x[1], 1, SIMPLE_TOL);
    assert_close(x[2], 5, SIMPLE_TOL);
}

static void cubic_roots_limited_to_interval(void **state)
{
    double k[4] = {10, -7, -4, 1}, x[3];
    (void)state;
    assert_int_equal(rt__solve_cubic(k, 0, 4, x), 1);
    assert_close(x[0], 1, SIMPLE_TOL);
}

static void cubic_one_real_root(void **state)
{
    /* x³ + x + 1: one real root −0.682327803828019327369... */
    double k[4] = {1, 1, 0, 1}, x[3];
    (void)state;
    assert_int_equal(rt__solve_cubic(k, -INFINITY, INFINITY, x), 1);
    assert_close(x[0], -0.68232780382801932737, SIMPLE_TOL);
}

static void cubic_triple_root_found_once(void **state)
{
    /* (x − 2)³: a triple root is known only to ~cbrt(ulp) from the
     * coefficients; one root within 1e-5 */
    double k[4] = {-8, 12, -6, 1}, x[3];
    int n;
    (void)state;
    n = rt__solve_cubic(k, -10, 10, x);
    assert_true(n >= 1);
    for (int i = 0; i < n; i++)
        assert_close(x[i], 2, 1e-5);
}

static void quartic_four_simple_roots(void **state)
{
    double k[5], x[4];
    (void)state;
    quartic_from_roots(-3, -1, 2, 7, k);
    assert_int_equal(rt__solve_quartic(k, -INFINITY, INFINITY, x), 4);
    assert_close(x[0], -3, SIMPLE_TOL);
    assert_close(x[1], -1, SIMPLE_TOL);
    assert_close(x[2], 2, SIMPLE_TOL);
    assert_close(x[3], 7, SIMPLE_TOL);
}

static void quartic_clustered_simple_roots_separated(void **state)
{
    /* roots 1, 1 + 2^-20, 3, 4: a close pair, exact coefficients */
    double e = ldexp(1.0, -20), k[5], x[4];
    (void)state;
    quartic_from_roots(1, 1 + e, 3, 4, k);
    assert_int_equal(rt__solve_quartic(k, 0, 10, x), 4);
    /* pair: condition ~ ulp / separation */
    assert_close(x[0], 1, 1e-9);
    assert_close(x[1], 1 + e, 1e-9);
    assert_close(x[2], 3, SIMPLE_TOL * 16);
    assert_close(x[3], 4, SIMPLE_TOL * 16);
}

static void quartic_double_roots_reported_once(void **state)
{
    /* (x − 1)²(x − 2)²: two touching roots, each reported once */
    double k[5], x[4];
    (void)state;
    quartic_from_roots(1, 1, 2, 2, k);
    assert_int_equal(rt__solve_quartic(k, -10, 10, x), 2);
    assert_close(x[0], 1, 1e-7);
    assert_close(x[1], 2, 1e-7);
}

static void quartic_no_real_roots(void **state)
{
    /* (x² + 1)(x² + 4) */
    double k[5] = {4, 0, 5, 0, 1}, x[4];
    (void)state;
    assert_int_equal(rt__solve_quartic(k, -INFINITY, INFINITY, x), 0);
}

static void quartic_huge_tiny_coefficients_and_degenerate_input(void **state)
{
    double k[5], x[4];
    (void)state;
    quartic_from_roots(-2, -1, 1, 2, k);
    for (int i = 0; i < 5; i++)
        k[i] *= 1e290;
    assert_int_equal(rt__solve_quartic(k, -INFINITY, INFINITY, x), 4);
    assert_close(x[0], -2, SIMPLE_TOL);
    assert_close(x[3], 2, SIMPLE_TOL);
    for (int i = 0; i < 5; i++)
        k[i] = k[i] * 1e-295 * 1e-295;
    assert_int_equal(rt__solve_quartic(k, -INFINITY, INFINITY, x), 4);
    assert_close(x[1], -1, SIMPLE_TOL);
    assert_close(x[2], 1, SIMPLE_TOL);
    /* leading zero: a cubic in disguise */
    {
        double c[5] = {10, -7, -4, 1, 0};
        assert_int_equal(rt__solve_quartic(c, -INFINITY, INFINITY, x), 3);
        assert_close(x[0], -2, SIMPLE_TOL);
    }
    {
        double z[5] = {0, 0, 0, 0, 0}, nanc[5] = {1, NAN, 0, 0, 1};
        assert_int_equal(rt__solve_quartic(z, -1, 1, x), 0);
        assert_int_equal(rt__solve_quartic(nanc, -1, 1, x), 0);
    }
}

static void quartic_widely_spread_roots(void **state)
{
    /* roots 1e-6, 1, 1e3, 1e6: exact products of powers of ten up to 1e9;
     * each root to a few ulps of itself */
    double k[5], x[4];
    (void)state;
    quartic_from_roots(1e-6, 1, 1e3, 1e6, k);
    assert_int_equal(rt__solve_quartic(k, 0, INFINITY, x), 4);
    assert_close(x[0], 1e-6, 1e-12);
    assert_close(x[1], 1, 1e-13);
    assert_close(x[2], 1e3, 1e-13);
    assert_close(x[3], 1e6, 1e-13);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(quadratic_two_simple_roots),
        cmocka_unit_test(quadratic_without_cancellation_for_tiny_root),
        cmocka_unit_test(quadratic_huge_and_tiny_coefficients),
        cmocka_unit_test(quadratic_double_root_and_no_root),
        cmocka_unit_test(cubic_three_simple_roots),
        cmocka_unit_test(cubic_roots_limited_to_interval),
        cmocka_unit_test(cubic_one_real_root),
        cmocka_unit_test(cubic_triple_root_found_once),
        cmocka_unit_test(quartic_four_simple_roots),
        cmocka_unit_test(quartic_clustered_simple_roots_separated),
        cmocka_unit_test(quartic_double_roots_reported_once),
        cmocka_unit_test(quartic_no_real_roots),
        cmocka_unit_test(quartic_huge_tiny_coefficients_and_degenerate_input),
        cmocka_unit_test(quartic_widely_spread_roots),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
