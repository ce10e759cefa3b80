/* The generic unit sphere's hit routine. */
#include "test_util.h"
#include "rt/shapes.h"

static rt_ray ray(double sx, double sy, double sz, double cx, double cy, double cz)
{
    return rt_ray_make(rt_vec3_make(sx, sy, sz), rt_vec3_make(cx, cy, cz));
}

static void sphere_ray_through_centre_hits_twice(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 5, 0, 0, -1);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 4.0, 0);
    assert_ulps(h[1].t, 6.0, 0);
    assert_true(h[0].is_entering);
    assert_false(h[1].is_entering);
    assert_int_equal(h[0].surface, 0);
    assert_null(h[0].object);
    assert_vec_near(h[0].point, 0, 0, 1, 0);
    assert_vec_near(h[0].normal, 0, 0, 1, 0);
    assert_vec_near(h[1].normal, 0, 0, -1, 0);
}

static void sphere_non_unit_direction_keeps_time_meaning(void **state)
{
    /* |c| = 1e-8: the hits are 1e8 times later, same points */
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 5, 0, 0, -1e-8);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 4e8, 2);
    assert_ulps(h[1].t, 6e8, 2);
    assert_vec_near(h[0].point, 0, 0, 1, 1e-15);
    r = ray(0, 0, 5, 0, 0, -1e8);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 4e-8, 2);
    assert_ulps(h[1].t, 6e-8, 2);
}

static void sphere_off_centre_ray_matches_closed_form(void **state)
{
    /* ray at height y = 0.6 along -z from z = 3: hits at z = ±0.8 */
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0.6, 3, 0, 0, -2);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 1.1, 2);
    assert_ulps(h[1].t, 1.9, 2);
    assert_vec_near(h[0].normal, 0, 0.6, 0.8, 1e-15);
}

static void sphere_miss_gives_no_hits(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 1.0000001, 5, 0, 0, -1);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

static void sphere_near_miss_and_near_hit_by_a_hair(void **state)
{
    /* impact parameter 1 ± 2^-40: exactly representable, unambiguous */
    rt_hitinfo h[2];
    double b = 1 - 0x1p-40;
    rt_ray r = ray(-1e3, b, 0, 1, 0, 0);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    /* half chord sqrt(1 - b²) = sqrt(2^-39 - 2^-80); t = 1000 ∓ that */
    assert_ulps(h[0].t, 1e3 - sqrt(0x1p-39 - 0x1p-80), 2);
    assert_ulps(h[1].t, 1e3 + sqrt(0x1p-39 - 0x1p-80), 2);
    r = ray(-1e3, 1 + 0x1p-40, 0, 1, 0, 0);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

static void sphere_exact_tangent_touches_at_one_time(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(-5, 1, 0, 1, 0, 0);
    int n;
    (void)state;
    n = rt_sphere_hit(&r, h);
    /* a touch may be reported (as an entering/exiting pair at one time) or not */
    assert_true(n == 0 || n == 2);
    if (n == 2) {
        assert_ulps(h[0].t, 5.0, 0);
        assert_ulps(h[1].t, 5.0, 0);
    }
}

static void sphere_ray_from_inside_exits_once(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 0.5, 0, 0, 1);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 1);
    assert_ulps(h[0].t, 0.5, 0);
    assert_false(h[0].is_entering);
}

static void sphere_behind_the_ray_is_not_hit(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 5, 0, 0, 1);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

static void sphere_far_origin_is_accurate(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 1e8, 0, 0, -1);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 1e8 - 1, 1);
    assert_ulps(h[1].t, 1e8 + 1, 1);
    r = ray(0.6, 0, 1e8, 0, 0, -1);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 1e8 - 0.8, 1);
}

static void sphere_rare_cases_take_the_complete_routine(void **state)
{
    /* an origin on the surface, |S|·|c| ~ 1e300: cases the common path
     * hands on must still give the exact answers */
    rt_hitinfo h[2];
    rt_ray r = ray(1, 0, 0, -1, 0, 0);   /* leaving the surface inward */
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 1);
    assert_ulps(h[0].t, 2.0, 0);
    assert_false(h[0].is_entering);
    r = ray(0, 0, -1e150, 0, 0, 1e150);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 1.0 - 1e-150, 1);
    assert_ulps(h[1].t, 1.0 + 1e-150, 1);
}

/* |c|² below DBL_MIN or above DBL_MAX (an object scaled by ~1e160 or
 * ~1e-160 gives such generic directions): the same hits, t scaled exactly */
static void sphere_tiny_and_huge_directions_still_hit(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, -5, 0, 0, 0x1p-540);     /* |c|² = 2^-1080: subnormal */
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1p542, 0);              /* 4 · 2^540 */
    assert_ulps(h[1].t, 0x1p542 * 1.5, 0);        /* 6 · 2^540 */
    assert_true(h[0].is_entering && !h[1].is_entering);
    r = ray(0.6, 0, -5, 0, 0, 1e-160);            /* off the axis: 1e-160 has no exact square */
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 4.2e160, 2);
    assert_ulps(h[1].t, 5.8e160, 2);
    r = ray(0, 0, -5, 0, 0, 0x1p600);              /* |c|² overflows */
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 4 * 0x1p-600, 0);
    assert_ulps(h[1].t, 6 * 0x1p-600, 0);
    r = ray(0, 2, -5, 0, 0, 0x1p-540);            /* and misses still miss */
    assert_int_equal(rt_sphere_hit(&r, h), 0);
    r = ray(0, 0, -5, 0, 0, 0x1p-1070);           /* a hit beyond the double range */
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

static void sphere_sure_miss_test_keeps_hairline_hits(void **state)
{
    /* the early exit on the textbook discriminant must not take hits a hair
     * inside the silhouette, from near and from far */
    rt_hitinfo h[2];
    const double off = 1.0 - 0x1p-40;
    rt_ray r = ray(-3, off, 0, 1, 0, 0);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_true(h[0].t < 3 && h[1].t > 3);
    r = ray(-1e6, off, 0, 1, 0, 0);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    r = ray(-3, 1.0 + 0x1p-40, 0, 1, 0, 0);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

/* The common path takes a − |S × c|² away from tangency and the l-form
 * within RT_SPHERE_CROSS_BAND (1/16) of it; a direction with a zero
 * component takes the factored l-form.  Random-looking rays (no component
 * of c zero unless stated) against their exact roots, computed from the
 * exact double inputs with rational arithmetic and a 120-digit square root,
 * rounded to the nearest double. */
static void sphere_common_path_matches_exact_roots(void **state)
{
    rt_hitinfo h[2];
    rt_ray r;
    (void)state;
    /* 1 − |l|² = 0.51: the division-free discriminant */
    r = ray(0x1.7da89b47fc1d4p+1, -0x1.1e9b11fe86feap-2, 0x1.7197791f4183cp-1,
            -0x1.26c1b93e3bb90p+0, 0x1.8e04b4c87497dp-3, -0x1.24916c51cee83p-1);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.c2235597beb24p+0, 2);
    assert_ulps(h[1].t, 0x1.6db34182e5933p+1, 2);
    assert_true(h[0].is_entering && !h[1].is_entering);
    assert_vec_near(h[0].point, h[0].normal.x, h[0].normal.y, h[0].normal.z, 0);
    assert_near(rt_vec3_length(h[0].point), 1.0, 1e-15);
    /* 1 − |l|² = 0.0298: inside the band, the l-form */
    r = ray(0x1.2f1bf723de000p+0, -0x1.1c7ba4ee2d324p+1, -0x1.e7a8ac097e0dbp+0,
            -0x1.ab915ed852eb9p-1, 0x1.964861b78ce80p-1, 0x1.34740a0f1705cp-1);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.166507c2cb331p+1, 2);
    assert_ulps(h[1].t, 0x1.385fe48bf9b95p+1, 2);
    /* the same band from |S| ~ 1e6 (the cross products would round at
     * the scale |S| |c| there) */
    r = ray(-0x1.1e3da8051f73ep+19, -0x1.1916c9a0a8833p+19, 0x1.16574d24a32b9p+19,
            0x1.a433f7e1593d4p-2, 0x1.9ca41ae1ff8a3p-2, -0x1.989b321be49f2p-2);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.5cc5b2e9bd3aep+20, 2);
    assert_ulps(h[1].t, 0x1.5cc5bacd1e32fp+20, 2);
    /* c.z = 0, 1 − |l|² = 0.0199: the factored l-form with its division */
    r = ray(0x1.2a7a3a0c46d9bp+1, -0x1.56b05f0970baap+0, 0x1.99a49f4f94a39p-6,
            -0x1.5ef0b1ebb5172p-1, 0x1.b87e88c0e9ec7p-1, 0);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.127e75785624ap+1, 2);
    assert_ulps(h[1].t, 0x1.3352fee4c1213p+1, 2);
}

/* Directions along an axis: l is S with that component 0, exactly; with one
 * non-zero component left |l| is it (no square root), with two the factored
 * form.  Expected: the exact roots' nearest doubles (5 ∓ √(1/2) from a
 * 60-digit square root). */
static void sphere_axis_directions_take_the_exact_offset(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0.5, 0.5, 5, 0, 0, -1);        /* |l|² = 1/2 */
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.12bec33301886p+2, 1);
    assert_ulps(h[1].t, 0x1.6d413cccfe77ap+2, 1);
    r = ray(0, 0.5, 0.5, -2, 0, 0);               /* from inside, along x */
    assert_int_equal(rt_sphere_hit(&r, h), 1);
    assert_ulps(h[0].t, sqrt(0.125), 0);          /* 4t² = 1/2 */
    assert_false(h[0].is_entering);
    r = ray(5, 0.5, 0.5, -2, 0, 0);               /* t scaled by 1/2 */
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.12bec33301886p+1, 1);
    assert_ulps(h[1].t, 0x1.6d413cccfe77ap+1, 1);
    r = ray(0x1.8p-1, -4, 0, 0, 0x1p-3, 0);       /* one non-zero: |l| = 3/4 */
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    /* t = (4 ∓ √(7/16)) · 8: 32 ∓ 2√7 */
    assert_ulps(h[0].t, 32 - 2 * sqrt(7.0), 2);
    assert_ulps(h[1].t, 32 + 2 * sqrt(7.0), 2);
}

/* Two rays of the oracle (tests/data/oracle/sphere.txt: far k=7, scale
 * k=-7) within the band, where a − |S × c|² alone gives 4.2 and 4.1 ulps;
 * the l-form gives 1.2 and 2.1.  Expected: the exact roots' nearest
 * doubles. */
static void sphere_band_keeps_the_l_form_accuracy(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(-0x1.a055a23ae765bp+21, -0x1.a5c929e41f304p+24, -0x1.030a61fcb6a3ap+22,
                   0x1.d9a17b3e2744bp-3, 0x1.dfd50e2865cf5p+0, 0x1.26b098bc16faep-2);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.c20fe8660ad29p+23, 3);
    assert_ulps(h[1].t, 0x1.c20fe87020867p+23, 3);
    r = ray(0x1.3a468c3832117p+0, 0x1.bdbd58d27179ap-3, 0x1.0b47d3b86fe0fp+1,
            -0x1.fdcd74cb7ea7dp-24, -0x1.8c8f109e1c508p-26, -0x1.6b6deb2eedd42p-24);
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.b90ccaca9d266p+23, 3);
    assert_ulps(h[1].t, 0x1.dc727f9277c54p+23, 3);
}

/* An origin 2^-30 outside the surface on the common path: |S|² − 1 =
 * 2^-29 + 2^-60 only when recomputed (the rounded |S|² drops the 2^-60),
 * and the near root is proportional to it. */
static void sphere_near_surface_origin_on_common_path(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(1 + 0x1p-30, 0, 0, -1, 0.5, 0.25);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 2);
    assert_ulps(h[0].t, 0x1.00000000a0000p-30, 1);
    assert_ulps(h[1].t, 0x1.8618618830c31p+0, 1);
    assert_true(h[0].is_entering && !h[1].is_entering);
    /* on the surface, leaving inward: the exit only */
    r = ray(1, 0, 0, -1, 0.5, 0.25);
    assert_int_equal(rt_sphere_hit(&r, h), 1);
    assert_ulps(h[0].t, 0x1.8618618618618p+0, 1);   /* 32/21 */
    assert_false(h[0].is_entering);
}

static void sphere_degenerate_rays_give_no_hits(void **state)
{
    rt_hitinfo h[2];
    rt_ray r = ray(0, 0, 5, 0, 0, 0);
    (void)state;
    assert_int_equal(rt_sphere_hit(&r, h), 0);
    r = ray(NAN, 0, 5, 0, 0, -1);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
    r = ray(0, 0, 5, 0, NAN, -1);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
    r = ray(INFINITY, 0, 5, 0, 0, -1);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
    r = ray(0, 0, 5, 0, 0, -INFINITY);
    assert_int_equal(rt_sphere_hit(&r, h), 0);
}

static void sphere_random_hits_lie_on_the_surface(void **state)
{
    /* seeded property test: every hit point is on the unit sphere */
    uint64_t s = 12345;
    int i, hits = 0;
    (void)state;
    for (i = 0; i < 20000; i++) {
        double v[6];
        int k, n;
        rt_hitinfo h[2];
        rt_ray r;
        for (k = 0; k < 6; k++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            v[k] = ((double)(s >> 11) / 9007199254740992.0) * 6 - 3;
        }
        r = ray(v[0], v[1], v[2], v[3], v[4], v[5]);
        n = rt_sphere_hit(&r, h);
        for (k = 0; k < n; k++) {
            double len = rt_vec3_length(h[k].point);
            assert_near(len, 1.0, 1e-14 * (1 + rt_vec3_length(r.start)));
            if (k > 0)
                assert_true(h[k].t >= h[k - 1].t);
            assert_true(h[k].t > 0);
        }
        hits += n;
    }
    assert_true(hits > 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sphere_ray_through_centre_hits_twice),
        cmocka_unit_test(sphere_non_unit_direction_keeps_time_meaning),
        cmocka_unit_test(sphere_off_centre_ray_matches_closed_form),
        cmocka_unit_test(sphere_miss_gives_no_hits),
        cmocka_unit_test(sphere_near_miss_and_near_hit_by_a_hair),
        cmocka_unit_test(sphere_exact_tangent_touches_at_one_time),
        cmocka_unit_test(sphere_ray_from_inside_exits_once),
        cmocka_unit_test(sphere_behind_the_ray_is_not_hit),
        cmocka_unit_test(sphere_far_origin_is_accurate),
        cmocka_unit_test(sphere_degenerate_rays_give_no_hits),
        cmocka_unit_test(sphere_rare_cases_take_the_complete_routine),
        cmocka_unit_test(sphere_sure_miss_test_keeps_hairline_hits),
        cmocka_unit_test(sphere_tiny_and_huge_directions_still_hit),
        cmocka_unit_test(sphere_random_hits_lie_on_the_surface),
        cmocka_unit_test(sphere_common_path_matches_exact_roots),
        cmocka_unit_test(sphere_band_keeps_the_l_form_accuracy),
        cmocka_unit_test(sphere_axis_directions_take_the_exact_offset),
        cmocka_unit_test(sphere_near_surface_origin_on_common_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
