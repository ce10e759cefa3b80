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

/* A direction of every kind rt__light_buffer_cell tells apart: random ones,
 * ties between the largest components, cell borders (face coordinates
 * k/8 − 1 exactly, scaled by powers of two), axis directions with ±0, and
 * subnormal, huge, infinite, NaN and zero ones. */
static rt_vec3 special_direction(int k)
{
    static const double border[] = {-1, -0.875, -0.5, -0.125, 0, 0.125, 0.5, 0.9375, 1};
    double a = border[k % 9], b = border[(k / 9) % 9], sc = ldexp(1, k % 41 - 20);
    double sg = k % 2 ? -1 : 1;
    switch (k % 11) {
    case 0: return rt_vec3_make(sg * sc, a * sc, b * sc);
    case 1: return rt_vec3_make(a * sc, sg * sc, b * sc);
    case 2: return rt_vec3_make(a * sc, b * sc, sg * sc);
    case 3: return rt_vec3_make(sc, sg * sc, a * sc);               /* x, y tie */
    case 4: return rt_vec3_make(sg * sc, a * sc, -sc);              /* x, z tie */
    case 5: return rt_vec3_make(sg * sc, sc, sc);                   /* three-way */
    case 6: return rt_vec3_make(sg * 0.0, -0.0, sc);
    case 7: return rt_vec3_make(4e-320 * sg, 1e-321, a * 1e-310);
    case 8: return rt_vec3_make(1e300 * sg, -3e300, a * 2e300);
    case 9: {
        const double odd[] = {INFINITY, -INFINITY, NAN, 0.0, -0.0};
        return rt_vec3_make(odd[k % 5], a, odd[(k / 5) % 5]);
    }
    default:
        return rt_vec3_make(uniform(-1, 1) * sc, uniform(-1, 1) * sc, uniform(-1, 1) * sc);
    }
}

static void feeler_cells_are_the_scalar_cells_and_slab_setup_bit_for_bit(void **state)
{
    int round, k = 0;
    (void)state;
    for (round = 0; round < 400; round++) {
        double d[3][RT_PACKET_MAX], inv[3][RT_PACKET_MAX];
        const double *const dir[3] = {d[0], d[1], d[2]};
        uint32_t cell[RT_PACKET_MAX];
        int n = 1 + round % RT_PACKET_MAX, i, a;
        for (i = 0; i < n; i++, k++) {
            rt_vec3 v = special_direction(k);
            d[0][i] = v.x; d[1][i] = v.y; d[2][i] = v.z;
        }
        rt__feeler_cells(n, dir, cell, inv);
        for (i = 0; i < n; i++) {
            rt_vec3 v = rt_vec3_make(d[0][i], d[1][i], d[2][i]);
            rt__bvh_ray br;
            uint32_t want = rt__light_buffer_cell(rt_vec3_neg(v));
            if (cell[i] != want)
                fail_msg("direction (%a %a %a): cell %u, the scalar routine's %u", v.x, v.y, v.z,
                         (unsigned)cell[i], (unsigned)want);
            rt__bvh_ray_init(&br, rt_vec3_make(0, 0, 0), v);
            for (a = 0; a < 3; a++)
                if (memcmp(&inv[a][i], &br.inv[a], sizeof br.inv[a]) != 0)
                    fail_msg("direction (%a %a %a): 1/d[%d] %a against %a", v.x, v.y, v.z, a,
                             inv[a][i], br.inv[a]);
        }
    }
}

static void feeler_packets_through_light_buffers_match_one_at_a_time(void **state)
{
    rt_vec3 lights[3];
    rt_scene *s = NULL;
    rt_object *p = NULL;
    rt_mat4 tilt = rt_mat4_rotate(rt_vec3_make(1, 0.3, 0), 0.4), down, m;
    long blocked = 0, filtered = 0, nocell = 0;
    int l, round;
    (void)state;
    lights[0] = rt_vec3_make(40, 35, 30);
    lights[1] = rt_vec3_make(0.5, -0.25, 1);
    lights[2] = rt_vec3_make(-8, 8, -8);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    add_random_glass_objects(s, 40, 1);        /* with booleans, glass, a floor */
    down = rt_mat4_translate(rt_vec3_make(0, 0, -25));
    m = rt_mat4_mul(&down, &tilt);             /* a second floor, general CTM */
    assert_int_equal(rt_object_create_plane(&p), RT_OK);
    assert_int_equal(rt_object_set_transform(p, &m), RT_OK);
    assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    for (l = 0; l < 3; l++) {
        rt_light L;
        L.position = lights[l];
        L.color = rt_color_make(1, 1, 1);
        assert_int_equal(rt_scene_add_light(s, &L), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_non_null(s->light_buffers.per_light);
    for (round = 0; round < 600; round++) {
        rt_ray f[RT_PACKET_MAX];
        const rt_object *skip[RT_PACKET_MAX];
        rt_color got[RT_PACKET_MAX], want[RT_PACKET_MAX];
        double d[3][RT_PACKET_MAX];
        const double *const dir[3] = {d[0], d[1], d[2]};
        int b[RT_PACKET_MAX], n = 1 + round % RT_PACKET_MAX, i;
        rt__trace tr;
        l = round % 3;
        for (i = 0; i < n; i++) {
            rt_vec3 q = rt_vec3_make(uniform(-12, 12), uniform(-12, 12), uniform(-12, 12));
            if (i % 5 == 1)    /* on a cell border seen from the light */
                q = rt_vec3_sub(lights[l], special_direction(round * 64 + i));
            if (i % 17 == 3)   /* at the light: no cell */
                q = lights[l];
            f[i] = rt_ray_make(q, rt_vec3_sub(lights[l], q));
            d[0][i] = f[i].dir.x; d[1][i] = f[i].dir.y; d[2][i] = f[i].dir.z;
            skip[i] = i % 4 == 1 ? s->objects[(size_t)(round + i) % s->object_count] : NULL;
            want[i] = rt_color_make(1, 0.5, 0.25);
        }
        rt__trace_init(&tr);
        rt__scene_shadow_light_packet(s, f, dir, skip, n, (size_t)l, &tr, got, b);
        for (i = 0; i < n; i++) {
            int b1 = rt__scene_shadow_light(s, &f[i], (size_t)l, skip[i], &tr, &want[i]);
            assert_int_equal(b[i], b1);
            /* the packet gives the filter; the light through it: */
            if (!b1)
                got[i] = rt_color_mul(rt_color_make(1, 0.5, 0.25), got[i]);
            if (!b1 && memcmp(&got[i], &want[i], sizeof got[i]) != 0)
                fail_msg("feeler %d of round %d: (%.17g %.17g %.17g) against one at a time "
                         "(%.17g %.17g %.17g)", i, round, got[i].r, got[i].g, got[i].b,
                         want[i].r, want[i].g, want[i].b);
            blocked += b1;
            filtered += !b1 && want[i].r != 1;
            nocell += rt__light_buffer_cell(rt_vec3_neg(f[i].dir)) == RT_LIGHT_BUFFER_NO_CELL;
        }
        rt__trace_release(&tr);
    }
    /* the run saw blocked, filtered and clear feelers, and feelers with no
     * cell (995, 182 and 1966 of 19 500 when written) */
    assert_true(blocked > 500);
    assert_true(filtered > 90);
    assert_true(nocell > 1000);
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(feelers_through_light_buffers_match_the_bvh_bit_for_bit),
        cmocka_unit_test(no_light_buffers_above_the_object_limit_or_without_lights),
        cmocka_unit_test(cell_of_a_direction),
        cmocka_unit_test(feeler_cells_are_the_scalar_cells_and_slab_setup_bit_for_bit),
        cmocka_unit_test(feeler_packets_through_light_buffers_match_one_at_a_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
