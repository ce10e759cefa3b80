/* The generic plane z = 0, square |x|,|y| <= 1 and disk x² + y² <= 1. */
#include "test_util.h"
#include "rt/shapes.h"

/* exact ulp distance: test_util.h */
#define assert_close_ulps(a, b, n) assert_ulps(a, b, n)

typedef int (*part_fn)(const rt_ray *, rt_hitinfo *);

static int hit(part_fn f, double sx, double sy, double sz,
               double cx, double cy, double cz, rt_hitinfo h[1])
{
    rt_ray r = rt_ray_make(rt_vec3_make(sx, sy, sz), rt_vec3_make(cx, cy, cz));
    return f(&r, h);
}

static void plane_ray_from_above_enters(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0.5, -2, 5, 0, 0, -1, h), 1);
    assert_close_ulps(h[0].t, 5.0, 0);
    assert_true(h[0].is_entering);
    assert_int_equal(h[0].surface, 0);
    assert_null(h[0].object);
    assert_vec_near(h[0].point, 0.5, -2, 0, 0);
    assert_vec_near(h[0].normal, 0, 0, 1, 0);
}

static void plane_ray_from_below_exits(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0, 0, -2, 0, 0, 4, h), 1);
    assert_close_ulps(h[0].t, 0.5, 0);
    assert_false(h[0].is_entering);
    assert_vec_near(h[0].normal, 0, 0, 1, 0);
}

static void plane_oblique_ray_hits_at_closed_form_point(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 1, 2, 3, 1, 1, -1, h), 1);
    assert_close_ulps(h[0].t, 3.0, 0);
    assert_vec_near(h[0].point, 4, 5, 0, 0);
    assert_true(h[0].point.z == 0);
}

static void plane_parallel_ray_misses(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0, 0, 1, 1, 1, 0, h), 0);
}

static void plane_ray_lying_in_plane_misses(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0, 0, 0, 1, 0, 0, h), 0);
    assert_int_equal(hit(rt_disk_hit, -3, 0, 0, 1, 0, 0, h), 0);
    assert_int_equal(hit(rt_square_hit, -3, 0, 0, 1, 0, 0, h), 0);
}

static void plane_ray_pointing_away_misses(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0, 0, 1, 0, 0, 1, h), 0);
    assert_int_equal(hit(rt_plane_hit, 0, 0, -1, 0, 0, -1, h), 0);
}

static void plane_ray_starting_on_plane_misses(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0.3, 0.3, 0, 0, 0, 1, h), 0);
    assert_int_equal(hit(rt_plane_hit, 0.3, 0.3, -0.0, 0, 0, -1, h), 0);
}

static void plane_direction_scales_and_far_origin_keep_exact_times(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, 0, 0, 3, 0, 0, -1e-8, h), 1);
    assert_close_ulps(h[0].t, 3e8, 0);
    assert_int_equal(hit(rt_plane_hit, 0, 0, 3, 0, 0, -1e8, h), 1);
    assert_close_ulps(h[0].t, 3e-8, 0);
    assert_int_equal(hit(rt_disk_hit, 1e8, 0, 1e8, -1, 0, -1, h), 1);
    assert_close_ulps(h[0].t, 1e8, 0);
    assert_vec_near(h[0].point, 0, 0, 0, 0);
}

static void square_includes_edges_and_corners(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_square_hit, 1, 0, 1, 0, 0, -1, h), 1);
    assert_int_equal(hit(rt_square_hit, -1, -1, 1, 0, 0, -1, h), 1);
    assert_int_equal(hit(rt_square_hit, 0.9, 1, 1, 0, 0, -1, h), 1);
    assert_int_equal(hit(rt_square_hit, 0.9, 0.9, -1, 0, 0, 2, h), 1);
    assert_false(h[0].is_entering);
}

static void square_misses_by_a_hair_outside_edge(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_square_hit, 1 + 0x1p-52, 0, 1, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_square_hit, 0, -1 - 0x1p-52, 1, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_square_hit, 1.5, 1.5, 1, 0, 0, -1, h), 0);
    /* inside the unit disk's corner gap: on the square */
    assert_int_equal(hit(rt_square_hit, 0.9, 0.9, 1, 0, 0, -1, h), 1);
}

static void disk_includes_rim(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_disk_hit, 1, 0, 1, 0, 0, -1, h), 1);
    assert_int_equal(hit(rt_disk_hit, 0, -1, -1, 0, 0, 1, h), 1);
    assert_int_equal(hit(rt_disk_hit, 0.5, 0.5, 2, 0.1, 0.1, -1, h), 1);
    assert_close_ulps(h[0].t, 2.0, 0);
    assert_vec_near(h[0].point, 0.7, 0.7, 0, 1e-15);
}

static void disk_misses_by_a_hair_outside_rim(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_disk_hit, 1 + 0x1p-52, 0, 1, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_disk_hit, 0.9, 0.9, 1, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_disk_hit, 1 - 0x1p-53, 0, 1, 0, 0, -1, h), 1);
}

static void plane_bad_input_gives_no_hits(void **state)
{
    rt_hitinfo h[1];
    (void)state;
    assert_int_equal(hit(rt_plane_hit, NAN, 0, 1, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_plane_hit, 0, 0, INFINITY, 0, 0, -1, h), 0);
    assert_int_equal(hit(rt_plane_hit, 0, 0, 1, 0, 0, 0, h), 0);
    assert_int_equal(hit(rt_square_hit, 0, 0, 1, 0, NAN, -1, h), 0);
    assert_int_equal(hit(rt_disk_hit, 0, 0, 1, INFINITY, 0, -1, h), 0);
}

static uint64_t plane_rng(uint64_t *s)
{
    *s ^= *s << 13; *s ^= *s >> 7; *s ^= *s << 17;
    return *s;
}
static double plane_uniform(uint64_t *s) /* in [-1, 1) */
{
    return (double)(plane_rng(s) >> 11) * 0x1p-52 - 1.0;
}

static void plane_random_rays_give_consistent_hits(void **state)
{
    const part_fn fns[3] = { rt_plane_hit, rt_square_hit, rt_disk_hit };
    uint64_t seed = 0x853c49e6748fea9bull;
    int counts[3] = { 0, 0, 0 };
    (void)state;
    for (int i = 0; i < 30000; i++) {
        rt_hitinfo h[1];
        int f = i % 3, n;
        rt_vec3 S = rt_vec3_make(3 * plane_uniform(&seed), 3 * plane_uniform(&seed),
                                 3 * plane_uniform(&seed));
        rt_vec3 c = rt_vec3_scale(rt_vec3_make(plane_uniform(&seed), plane_uniform(&seed),
                                               plane_uniform(&seed)),
                                  pow(10.0, 4 * plane_uniform(&seed)));
        rt_ray r = rt_ray_make(S, c);
        double t = -S.z / c.z;
        rt_vec3 p = rt_vec3_make(S.x + c.x * t, S.y + c.y * t, 0);
        int expect = t > 0 && isfinite(t);
        if (f == 1) expect = expect && fabs(p.x) <= 1 && fabs(p.y) <= 1;
        if (f == 2) expect = expect && p.x * p.x + p.y * p.y <= 1;
        n = fns[f](&r, h);
        assert_int_equal(n, expect);
        counts[f] += n;
        if (n) {
            assert_true(h[0].t > 0);
            assert_true(h[0].point.z == 0);
            assert_int_equal(h[0].is_entering, S.z > 0);
            assert_int_equal(h[0].is_entering, c.z < 0);
            assert_vec_near(h[0].normal, 0, 0, 1, 0);
            assert_int_equal(h[0].surface, 0);
            assert_null(h[0].object);
        }
    }
    assert_true(counts[0] > counts[1] && counts[1] > counts[2] && counts[2] > 100);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plane_ray_from_above_enters),
        cmocka_unit_test(plane_ray_from_below_exits),
        cmocka_unit_test(plane_oblique_ray_hits_at_closed_form_point),
        cmocka_unit_test(plane_parallel_ray_misses),
        cmocka_unit_test(plane_ray_lying_in_plane_misses),
        cmocka_unit_test(plane_ray_pointing_away_misses),
        cmocka_unit_test(plane_ray_starting_on_plane_misses),
        cmocka_unit_test(plane_direction_scales_and_far_origin_keep_exact_times),
        cmocka_unit_test(square_includes_edges_and_corners),
        cmocka_unit_test(square_misses_by_a_hair_outside_edge),
        cmocka_unit_test(disk_includes_rim),
        cmocka_unit_test(disk_misses_by_a_hair_outside_rim),
        cmocka_unit_test(plane_bad_input_gives_no_hits),
        cmocka_unit_test(plane_random_rays_give_consistent_hits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
