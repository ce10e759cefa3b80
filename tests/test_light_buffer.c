/* Light buffers: a feeler toward a light tested against its cell's objects
 * must get exactly what the BVH walk gives (blocked, and the light it lets
 * through, bit for bit). */
#include "random_scene.h"
#include "scene/scene.h"
#include "scene/trace.h"

/* n random objects (every third of glass), and lights in open space, inside
 * the cloud of objects and at an object's centre. */
static rt_scene *scene_with_lights(int n, rt_vec3 *lights, int nl)
{
    rt_scene *s = NULL;
    int i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    add_random_glass_objects(s, n, 1);
    for (i = 0; i < nl; i++) {
        rt_light l;
        l.position = lights[i];
        l.color = rt_color_make(1, 1, 1);
        assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void feelers_through_light_buffers_match_the_bvh_bit_for_bit(void **state)
{
    rt_vec3 lights[4];
    rt_scene *s;
    long blocked = 0, filtered = 0;
    int l, k;
    (void)state;
    lights[0] = rt_vec3_make(40, 35, 30);
    lights[1] = rt_vec3_make(0.5, -0.25, 1);
    lights[2] = rt_vec3_make(-9, 9, -9);
    lights[3] = rt_vec3_make(0, 0, 0);
    s = scene_with_lights(RT_LIGHT_BUFFER_MAX_OBJECTS - 1, lights, 4);
    assert_non_null(s->light_buffers.per_light);
    for (k = 0; k < 20000; k++) {
        rt_vec3 p = rt_vec3_make(uniform(-10, 10), uniform(-10, 10), uniform(-10, 10));
        const rt_object *skip = k % 4 == 1 ? s->bvh_objects[(size_t)k % 10] : NULL;
        rt_ray feeler;
        rt_color got = rt_color_make(1, 0.5, 0.25), want = got;
        int b1, b2;
        rt__trace tr;
        l = k % 4;
        if (k % 7 == 0)      /* next to the light */
            p = rt_vec3_add(lights[l], rt_vec3_make(uniform(-1e-3, 1e-3), uniform(-1e-3, 1e-3),
                                                    uniform(-1e-3, 1e-3)));
        feeler = rt_ray_make(p, rt_vec3_sub(lights[l], p));
        rt__trace_init(&tr);
        b1 = rt__scene_shadow_light(s, &feeler, (size_t)l, skip, &tr, &got);
        b2 = rt__scene_shadow_skip(s, &feeler, skip, &tr, &want);
        assert_int_equal(b1, b2);
        if (!b1 && (got.r != want.r || got.g != want.g || got.b != want.b))
            fail_msg("light %d from (%.17g %.17g %.17g): (%.17g %.17g %.17g) vs the BVH's "
                     "(%.17g %.17g %.17g)", l, p.x, p.y, p.z, got.r, got.g, got.b, want.r, want.g,
                     want.b);
        blocked += b1;
        filtered += !b1 && want.r != 1;
        rt__trace_release(&tr);
    }
    /* the run saw blocked, filtered and clear feelers (890 and 405 when
     * written) */
    assert_true(blocked > 400);
    assert_true(filtered > 200);
    rt_scene_destroy(s);
}

static void no_light_buffers_above_the_object_limit_or_without_lights(void **state)
{
    rt_vec3 light = rt_vec3_make(1, 2, 3);
    rt_scene *s = scene_with_lights(RT_LIGHT_BUFFER_MAX_OBJECTS + 1, &light, 1);
    (void)state;
    assert_null(s->light_buffers.per_light);
    rt_scene_destroy(s);
    s = scene_with_lights(10, &light, 0);
    assert_null(s->light_buffers.per_light);
    rt_scene_destroy(s);
}

static void cell_of_a_direction(void **state)
{
    const int R = RT_LIGHT_BUFFER_RES;
    (void)state;
    /* the centre of face +x; a direction of face −z (u = x/2, v = y/2);
     * a tie goes to the first axis, u = 1 to the last cell */
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(1, 0, 0)), (uint32_t)((R / 2) * R + R / 2));
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(-1, -1, -2)),
                     (uint32_t)((5 * R + R / 4) * R + R / 4));
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(1, 1, -1)), (uint32_t)((R - 1) * R));
    /* every cell index is in range, for tiny and huge directions too */
    assert_true(rt__light_buffer_cell(rt_vec3_make(1e-300, -3e-300, 2e-300)) < RT_LIGHT_BUFFER_CELLS);
    assert_true(rt__light_buffer_cell(rt_vec3_make(1e300, -3e300, 2e300)) < RT_LIGHT_BUFFER_CELLS);
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(0, 0, 0)), RT_LIGHT_BUFFER_NO_CELL);
    /* subnormal: the cell's scale would overflow (found by fuzz_shapes) */
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(4e-320, 0, 1e-321)), RT_LIGHT_BUFFER_NO_CELL);
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(NAN, 1, 0)), RT_LIGHT_BUFFER_NO_CELL);
    assert_int_equal(rt__light_buffer_cell(rt_vec3_make(INFINITY, 1, 0)), RT_LIGHT_BUFFER_NO_CELL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(feelers_through_light_buffers_match_the_bvh_bit_for_bit),
        cmocka_unit_test(no_light_buffers_above_the_object_limit_or_without_lights),
        cmocka_unit_test(cell_of_a_direction),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
