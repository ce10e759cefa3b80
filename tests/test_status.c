/* rt_status_string and the version. */
#include "test_util.h"
#include "rt/common.h"

static void status_every_code_has_a_distinct_message(void **state)
{
    int i, j;
    (void)state;
    for (i = RT_OK; i <= RT_ERR_SCENE_FILE; i++) {
        const char *a = rt_status_string((rt_status)i);
        assert_non_null(a);
        assert_true(strcmp(a, "unknown status") != 0);
        for (j = RT_OK; j < i; j++)
            assert_true(strcmp(a, rt_status_string((rt_status)j)) != 0);
    }
    assert_string_equal(rt_status_string((rt_status)999), "unknown status");
}

static void status_version_matches_the_header(void **state)
{
    (void)state;
    assert_int_equal(rt_version_major(), RT_VERSION_MAJOR);
    assert_int_equal(rt_version_minor(), RT_VERSION_MINOR);
    assert_int_equal(rt_version_patch(), RT_VERSION_PATCH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(status_every_code_has_a_distinct_message),
        cmocka_unit_test(status_version_matches_the_header),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
