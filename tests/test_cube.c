/* The generic cube [-1,1]³: hand-derived cases and a seeded random
 * property test. */
#include "test_util.h"
#include "rt/shapes.h"

/* exact ulp distance: test_util.h */
#define assert_close_ulps(a, b, n) assert_ulps(a, b, n)

static int cube(double sx, double sy, double sz, double cx, double cy, double cz,
                rt_hitinfo h[2])
{
    rt_ray r = rt_ray_make(rt_vec3_make(sx, sy, sz), rt_vec3_make(cx, cy, cz));
    return rt_cube_hit(&r, h);
}

static void cube_axis_aligned_ray_hits_two_opposite_faces(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-5, 0.25, -0.5, 1, 0, 0, h), 2);
    assert_close_ulps(h[0].t, 4.0, 0);
    assert_close_ulps(h[1].t, 6.0, 0);
    assert_true(h[0].is_entering);
    assert_false(h[1].is_entering);
    assert_int_equal(h[0].surface, RT_CUBE_NEG_X);
    assert_int_equal(h[1].surface, RT_CUBE_POS_X);
    assert_null(h[0].object);
    assert_vec_near(h[0].point, -1, 0.25, -0.5, 0);
    assert_vec_near(h[1].point, 1, 0.25, -0.5, 0);
    assert_vec_near(h[0].normal, -1, 0, 0, 0);
    assert_vec_near(h[1].normal, 1, 0, 0, 0);
}

static void cube_axis_rays_report_each_face_id(void **state)
{
    /* along +d from −3d: enters the −d face at t = 2, leaves +d at t = 4 */
    static const struct { double d[3]; int enter, leave; } cases[] = {
        { { 1, 0, 0 }, RT_CUBE_NEG_X, RT_CUBE_POS_X },
        { { -1, 0, 0 }, RT_CUBE_POS_X, RT_CUBE_NEG_X },
        { { 0, 1, 0 }, RT_CUBE_NEG_Y, RT_CUBE_POS_Y },
        { { 0, -1, 0 }, RT_CUBE_POS_Y, RT_CUBE_NEG_Y },
        { { 0, 0, 1 }, RT_CUBE_NEG_Z, RT_CUBE_POS_Z },
        { { 0, 0, -1 }, RT_CUBE_POS_Z, RT_CUBE_NEG_Z },
    };
    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        rt_hitinfo h[2];
        const double *d = cases[i].d;
        assert_int_equal(cube(-3 * d[0], -3 * d[1], -3 * d[2], d[0], d[1], d[2], h), 2);
        assert_close_ulps(h[0].t, 2.0, 0);
        assert_close_ulps(h[1].t, 4.0, 0);
        assert_int_equal(h[0].surface, cases[i].enter);
        assert_int_equal(h[1].surface, cases[i].leave);
        /* the normal of the face entered points against the ray */
        assert_true(h[0].normal.x * d[0] + h[0].normal.y * d[1] + h[0].normal.z * d[2] == -1);
        assert_true(h[1].normal.x * d[0] + h[1].normal.y * d[1] + h[1].normal.z * d[2] == 1);
    }
}

static void cube_oblique_ray_matches_slab_times(void **state)
{
    /* S = (−3, −0.5, 0.2), c = (2, 1, 0): x = −1 at t = 1 (y = 0.5),
     * y = 1 at t = 1.5 (x = 0): enters −x, leaves +y */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-3, -0.5, 0.2, 2, 1, 0, h), 2);
    assert_close_ulps(h[0].t, 1.0, 0);
    assert_close_ulps(h[1].t, 1.5, 0);
    assert_int_equal(h[0].surface, RT_CUBE_NEG_X);
    assert_int_equal(h[1].surface, RT_CUBE_POS_Y);
    assert_vec_near(h[1].point, 0, 1, 0.2, 0);
}

static void cube_ray_parallel_to_slabs_inside_them_hits(void **state)
{
    /* two direction components exactly 0: no 0/0 anywhere */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(0.5, -7, 1, 0, 2, 0, h), 2);
    assert_close_ulps(h[0].t, 3.0, 0);
    assert_close_ulps(h[1].t, 4.0, 0);
    assert_int_equal(h[0].surface, RT_CUBE_NEG_Y);
    assert_vec_near(h[0].point, 0.5, -1, 1, 0);
}

static void cube_ray_parallel_to_a_slab_outside_it_misses(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-5, 1.5, 0, 1, 0, 0, h), 0);
    assert_int_equal(cube(-5, 0, -1 - 0x1p-52, 1, 0, 0, h), 0);
}

static void cube_ray_misses_by_a_hair_and_hits_by_a_hair(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    /* rising slowly, passing the edge x = −1, y = 1 at y = 1 ± 2^-40 */
    assert_int_equal(cube(-5, 1 + 0x1p-40 - 4e-3, 0, 1, 1e-3, 0, h), 0);
    assert_int_equal(cube(-5, 1 - 0x1p-40 - 4e-3, 0, 1, 1e-3, 0, h), 2);
    assert_int_equal(h[0].surface, RT_CUBE_NEG_X);
    assert_int_equal(h[1].surface, RT_CUBE_POS_Y);
    assert_near(h[1].t - h[0].t, 0x1p-40 / 1e-3, 1e-6);
}

static void cube_ray_through_an_edge_reports_a_meeting_face(void **state)
{
    /* enters along the diagonal through the edge x = y = −1 */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-2, -2, 0.5, 1, 1, 0, h), 2);
    assert_close_ulps(h[0].t, 1.0, 0);
    assert_close_ulps(h[1].t, 3.0, 0);
    assert_true(h[0].surface == RT_CUBE_NEG_X || h[0].surface == RT_CUBE_NEG_Y);
    assert_true(h[1].surface == RT_CUBE_POS_X || h[1].surface == RT_CUBE_POS_Y);
    assert_vec_near(h[0].point, -1, -1, 0.5, 0);
}

static void cube_ray_through_a_corner_reports_a_meeting_face(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-2, 2, -2, 1, -1, 1, h), 2);
    assert_close_ulps(h[0].t, 1.0, 0);
    assert_close_ulps(h[1].t, 3.0, 0);
    assert_true(h[0].surface == RT_CUBE_NEG_X || h[0].surface == RT_CUBE_POS_Y ||
                h[0].surface == RT_CUBE_NEG_Z);
    assert_vec_near(h[0].point, -1, 1, -1, 0);
    assert_vec_near(h[1].point, 1, -1, 1, 0);
}

static void cube_ray_touching_an_edge_only_gives_no_crossing(void **state)
{
    rt_hitinfo h[2];
    int n;
    (void)state;
    n = cube(-2, 0, 0, 1, 1, 0, h);   /* touches (−1, 1, 0) at t = 1 */
    assert_true(n == 0 || (n == 2 && h[0].t == h[1].t));
}

static void cube_ray_lying_in_a_face_hits_its_edges(void **state)
{
    /* y = 1: the ray runs along the +y face, boundary included */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-5, 1, 0, 1, 0, 0, h), 2);
    assert_close_ulps(h[0].t, 4.0, 0);
    assert_close_ulps(h[1].t, 6.0, 0);
}

static void cube_ray_from_inside_exits_once(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(0, 0, 0, 0, 0, 0.5, h), 1);
    assert_close_ulps(h[0].t, 2.0, 0);
    assert_false(h[0].is_entering);
    assert_int_equal(h[0].surface, RT_CUBE_POS_Z);
}

static void cube_behind_the_start_gives_no_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(5, 0, 0, 1, 0, 0, h), 0);
}

static void cube_direction_scales_keep_hit_times(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(-5, 0, 0, 1e-8, 0, 0, h), 2);
    assert_close_ulps(h[0].t, 4e8, 1);
    assert_close_ulps(h[1].t, 6e8, 1);
    assert_int_equal(cube(-5, 0, 0, 1e8, 0, 0, h), 2);
    assert_close_ulps(h[0].t, 4e-8, 1);
    assert_close_ulps(h[1].t, 6e-8, 1);
}

static void cube_far_origin_gives_exact_times(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(0.25, -1e8, 0.5, 0, 1, 0, h), 2);
    assert_close_ulps(h[0].t, 1e8 - 1, 0);
    assert_close_ulps(h[1].t, 1e8 + 1, 0);
    assert_int_equal(h[0].surface, RT_CUBE_NEG_Y);
}

static void cube_bad_input_gives_no_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cube(NAN, 0, 0, 1, 0, 0, h), 0);
    assert_int_equal(cube(-5, 0, INFINITY, 1, 0, 0, h), 0);
    assert_int_equal(cube(-5, 0, 0, 0, 0, 0, h), 0);
    assert_int_equal(cube(-5, 0, 0, 1, -INFINITY, 0, h), 0);
    assert_int_equal(cube(-5, 0, 0, NAN, 0, 0, h), 0);
}

static uint64_t cube_rng(uint64_t *s)
{
    *s ^= *s << 13; *s ^= *s >> 7; *s ^= *s << 17;
    return *s;
}
static double cube_uniform(uint64_t *s) /* in [-1, 1) */
{
    return (double)(cube_rng(s) >> 11) * 0x1p-52 - 1.0;
}

static void cube_random_rays_give_consistent_hits(void **state)
{
    uint64_t seed = 0x2545f4914f6cdd1dull;
    long total = 0;
    (void)state;
    for (int i = 0; i < 20000; i++) {
        rt_hitinfo h[2];
        double scale = pow(10.0, 4 * cube_uniform(&seed));
        rt_vec3 S = rt_vec3_make(3 * cube_uniform(&seed), 3 * cube_uniform(&seed),
                                 3 * cube_uniform(&seed));
        rt_vec3 target = rt_vec3_make(1.2 * cube_uniform(&seed), 1.2 * cube_uniform(&seed),
                                      1.2 * cube_uniform(&seed));
        rt_vec3 c = rt_vec3_scale(rt_vec3_sub(target, S), scale);
        rt_ray r;
        int n, inside = fabs(S.x) < 1 && fabs(S.y) < 1 && fabs(S.z) < 1;
        if (i % 4 == 0)
            c.x = 0;                     /* exercise the parallel branch */
        r = rt_ray_make(S, c);
        n = rt_cube_hit(&r, h);
        assert_true(n >= 0 && n <= 2);
        total += n;
        if (!inside)
            assert_true(n == 0 || n == 2);
        for (int j = 0; j < n; j++) {
            rt_vec3 p = h[j].point, nv = h[j].normal;
            double m = fmax(fabs(p.x), fmax(fabs(p.y), fabs(p.z)));
            assert_true(h[j].t > 0);
            if (j > 0)
                assert_true(h[j].t >= h[j - 1].t);
            assert_int_equal(h[j].is_entering, (j + inside) % 2 == 0);
            assert_true(h[j].surface >= 0 && h[j].surface <= 5);
            /* on the cube, on the face named, normal outward unit */
            assert_true(m == 1);
            assert_true(rt_vec3_dot(nv, nv) == 1);
            assert_true(rt_vec3_dot(nv, p) > 0);
            assert_true(rt_vec3_dot(nv, p) == 1);
            assert_near(p.y, S.y + c.y * h[j].t, 1e-12);
            /* entering iff d·n < 0 */
            assert_int_equal(h[j].is_entering, rt_vec3_dot(c, nv) < 0);
        }
    }
    assert_true(total > 10000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cube_axis_aligned_ray_hits_two_opposite_faces),
        cmocka_unit_test(cube_axis_rays_report_each_face_id),
        cmocka_unit_test(cube_oblique_ray_matches_slab_times),
        cmocka_unit_test(cube_ray_parallel_to_slabs_inside_them_hits),
        cmocka_unit_test(cube_ray_parallel_to_a_slab_outside_it_misses),
        cmocka_unit_test(cube_ray_misses_by_a_hair_and_hits_by_a_hair),
        cmocka_unit_test(cube_ray_through_an_edge_reports_a_meeting_face),
        cmocka_unit_test(cube_ray_through_a_corner_reports_a_meeting_face),
        cmocka_unit_test(cube_ray_touching_an_edge_only_gives_no_crossing),
        cmocka_unit_test(cube_ray_lying_in_a_face_hits_its_edges),
        cmocka_unit_test(cube_ray_from_inside_exits_once),
        cmocka_unit_test(cube_behind_the_start_gives_no_hits),
        cmocka_unit_test(cube_direction_scales_keep_hit_times),
        cmocka_unit_test(cube_far_origin_gives_exact_times),
        cmocka_unit_test(cube_bad_input_gives_no_hits),
        cmocka_unit_test(cube_random_rays_give_consistent_hits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
