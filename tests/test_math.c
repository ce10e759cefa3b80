/* Matrices: products, inverse, builders. */
#include "test_util.h"
#include "rt/math.h"

static double max_dev_from_identity(const rt_mat4 *a)
{
    double d = 0;
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            double e = fabs(a->m[i][j] - (i == j ? 1.0 : 0.0));
            if (e > d) d = e;
        }
    return d;
}

static void mat4_inverse_times_matrix_is_identity(void **state)
{
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(3, -2, 7));
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(1, 2, 3), 0.7);
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(2, 0.5, 9));
    rt_mat4 tr = rt_mat4_mul(&t, &r), m = rt_mat4_mul(&tr, &s), inv, p, q;
    (void)state;
    assert_int_equal(rt_mat4_inverse(&m, &inv), RT_OK);
    p = rt_mat4_mul(&m, &inv);
    q = rt_mat4_mul(&inv, &m);
    assert_true(max_dev_from_identity(&p) < 1e-14);
    assert_true(max_dev_from_identity(&q) < 1e-14);
}

static void mat4_inverse_of_tiny_well_conditioned_matrix_is_accepted(void **state)
{
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(1e-6, 1e-6, 1e-6)), inv;
    (void)state;
    assert_int_equal(rt_mat4_inverse(&s, &inv), RT_OK);
    assert_near(inv.m[0][0], 1e6, 1e-9);
}

static void mat4_singular_matrix_is_refused_and_output_untouched(void **state)
{
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(1, 0, 1)), out = rt_mat4_identity(), r;
    (void)state;
    assert_int_equal(rt_mat4_inverse(&s, &out), RT_ERR_SINGULAR_MATRIX);
    assert_true(max_dev_from_identity(&out) == 0);
    /* rank 2 but with no zero entry: rows 0 and 1 proportional */
    r = rt_mat4_identity();
    r.m[0][0] = 1; r.m[0][1] = 2; r.m[0][2] = 3;
    r.m[1][0] = 2; r.m[1][1] = 4; r.m[1][2] = 6;
    assert_int_equal(rt_mat4_inverse(&r, &out), RT_ERR_SINGULAR_MATRIX);
}

static void mat4_ill_conditioned_but_regular_matrix_is_inverted(void **state)
{
    /* condition 1e10: still invertible, residual about κ ε */
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(1e-5, 1, 1e5));
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(1, 2, 3), 0.4), rs = rt_mat4_mul(&r, &s), inv, p;
    (void)state;
    assert_int_equal(rt_mat4_inverse(&rs, &inv), RT_OK);
    p = rt_mat4_mul(&rs, &inv);
    assert_true(max_dev_from_identity(&p) < 1e10 * 64 * DBL_EPSILON);
    /* condition 1e15 is past RT_MAX_CONDITION: refused */
    s = rt_mat4_scale(rt_vec3_make(1e-8, 1, 1e7));
    assert_int_equal(rt_mat4_inverse(&s, &inv), RT_ERR_SINGULAR_MATRIX);
}

static void mat4_non_finite_or_projective_matrix_is_refused(void **state)
{
    rt_mat4 m = rt_mat4_identity(), out;
    (void)state;
    m.m[1][2] = NAN;
    assert_int_equal(rt_mat4_inverse(&m, &out), RT_ERR_NOT_FINITE);
    m = rt_mat4_identity();
    m.m[0][3] = INFINITY;
    assert_int_equal(rt_mat4_inverse(&m, &out), RT_ERR_NOT_FINITE);
    m = rt_mat4_identity();
    m.m[3][2] = 1;
    assert_int_equal(rt_mat4_inverse(&m, &out), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_mat4_inverse(NULL, &out), RT_ERR_INVALID_ARGUMENT);
}

static void mat4_rotate_quarter_turn_is_exact(void **state)
{
    /* right-handed: +90° about z takes x to y */
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(0, 0, 2), 1.5707963267948966);
    rt_vec3 p = rt_mat4_transform_point(&r, rt_vec3_make(1, 0, 0));
    (void)state;
    assert_true(p.x == 0 && p.y == 1 && p.z == 0);
    r = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -1.5707963267948966);
    p = rt_mat4_transform_dir(&r, rt_vec3_make(0, 0, 1));
    assert_true(p.x == 0 && p.y == 1 && p.z == 0);
}

static void mat4_rotate_with_zero_axis_gives_nan(void **state)
{
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(0, 0, 0), 1), out;
    (void)state;
    assert_true(isnan(r.m[0][0]));
    assert_int_equal(rt_mat4_inverse(&r, &out), RT_ERR_NOT_FINITE);
}

static void mat4_transpose_and_transposed_transform_agree(void **state)
{
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(1, 1, 0), 0.3), t = rt_mat4_transpose(&r);
    rt_vec3 d = rt_vec3_make(0.2, -0.5, 3), a, b;
    (void)state;
    a = rt_mat4_transform_dir(&t, d);
    b = rt_mat4_transform_transposed(&r, d);
    assert_true(a.x == b.x && a.y == b.y && a.z == b.z);
    assert_true(t.m[0][1] == r.m[1][0]);
}

static void mat4_product_applies_right_factor_first(void **state)
{
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(1, 0, 0));
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(2, 2, 2));
    rt_mat4 ts = rt_mat4_mul(&t, &s);
    rt_vec3 p = rt_mat4_transform_point(&ts, rt_vec3_make(1, 1, 1));
    (void)state;
    assert_true(p.x == 3 && p.y == 2 && p.z == 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(mat4_inverse_times_matrix_is_identity),
        cmocka_unit_test(mat4_inverse_of_tiny_well_conditioned_matrix_is_accepted),
        cmocka_unit_test(mat4_singular_matrix_is_refused_and_output_untouched),
        cmocka_unit_test(mat4_ill_conditioned_but_regular_matrix_is_inverted),
        cmocka_unit_test(mat4_non_finite_or_projective_matrix_is_refused),
        cmocka_unit_test(mat4_rotate_quarter_turn_is_exact),
        cmocka_unit_test(mat4_rotate_with_zero_axis_gives_nan),
        cmocka_unit_test(mat4_transpose_and_transposed_transform_agree),
        cmocka_unit_test(mat4_product_applies_right_factor_first),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
