/* Materials: the McReynolds–Blythe table and validation. */
#include "test_util.h"
#include "rt/material.h"

static void material_table_has_the_published_copper(void **state)
{
    rt_material m;
    (void)state;
    assert_int_equal(rt_material_lookup("copper", &m), RT_OK);
    assert_true(m.ambient.r == 0.19125 && m.ambient.g == 0.0735 && m.ambient.b == 0.0225);
    assert_true(m.diffuse.r == 0.7038 && m.diffuse.g == 0.27048 && m.diffuse.b == 0.0828);
    assert_true(m.specular.r == 0.256777 && m.specular.g == 0.137622 && m.specular.b == 0.086014);
    assert_true(m.shininess == 12.8);
    assert_int_equal(rt_material_lookup("polished silver", &m), RT_OK);
    assert_true(m.specular.g == 0.773911 && m.shininess == 89.6);
    assert_int_equal(rt_material_lookup("brass", &m), RT_OK);
    assert_true(m.shininess == 27.8974);
}

static void material_table_lists_every_required_entry(void **state)
{
    static const char *required[] = {"copper", "brass", "bronze", "chrome", "gold",
                                     "silver", "polished silver", "pewter", "black plastic"};
    size_t i, n = rt_material_count();
    rt_material m;
    (void)state;
    assert_true(n >= 19);
    for (i = 0; i < sizeof required / sizeof required[0]; i++)
        assert_int_equal(rt_material_lookup(required[i], &m), RT_OK);
    for (i = 0; i < n; i++) {
        assert_non_null(rt_material_name(i));
        assert_int_equal(rt_material_lookup(rt_material_name(i), &m), RT_OK);
        assert_int_equal(rt_material_validate(&m), RT_OK);
    }
    assert_null(rt_material_name(n));
}

static void material_unknown_name_is_not_found_and_output_untouched(void **state)
{
    rt_material m, before;
    (void)state;
    rt_material_init(&m);
    before = m;
    assert_int_equal(rt_material_lookup("Copper", &m), RT_ERR_NOT_FOUND);
    assert_int_equal(rt_material_lookup("unobtainium", &m), RT_ERR_NOT_FOUND);
    assert_int_equal(rt_material_lookup(NULL, &m), RT_ERR_INVALID_ARGUMENT);
    assert_true(memcmp(&m, &before, sizeof m) == 0);
}

static void material_validation_rejects_bad_coefficients(void **state)
{
    rt_material m;
    (void)state;
    rt_material_init(&m);
    assert_int_equal(rt_material_validate(&m), RT_OK);
    m.shininess = -1;
    assert_int_equal(rt_material_validate(&m), RT_ERR_INVALID_ARGUMENT);
    m.shininess = INFINITY;
    assert_int_equal(rt_material_validate(&m), RT_ERR_NOT_FINITE);
    rt_material_init(&m);
    m.emissive.b = NAN;
    assert_int_equal(rt_material_validate(&m), RT_ERR_NOT_FINITE);
    assert_int_equal(rt_material_validate(NULL), RT_ERR_INVALID_ARGUMENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(material_table_has_the_published_copper),
        cmocka_unit_test(material_table_lists_every_required_entry),
        cmocka_unit_test(material_unknown_name_is_not_found_and_output_untouched),
        cmocka_unit_test(material_validation_rejects_bad_coefficients),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
