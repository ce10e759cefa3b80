/* The generic tapered cylinder's hit routine: hand-derived cases and a
 * seeded random property test. */
#include "test_util.h"
#include "rt/shapes.h"

/* ---- helpers ---------------------------------------------------------- */

/* |a − b| within n ulps, exactly (test_util.h); 4 ulps is the project's bar */
#define assert_close_ulps(a, b, n) assert_ulps(a, b, n)

static rt_ray ray(double sx, double sy, double sz, double cx, double cy, double cz)
{
    return rt_ray_make(rt_vec3_make(sx, sy, sz), rt_vec3_make(cx, cy, cz));
}

static int cyl(double s, unsigned flags, rt_ray r, rt_hitinfo h[2])
{
    return rt_tapered_cylinder_hit(s, flags, &r, h);
}

/* ---- plain cylinder (s = 1) -------------------------------------------- */

static void cylinder_axis_aligned_ray_hits_side_twice(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-5, 0, 0.5, 1, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 4.0, 0);
    assert_close_ulps(h[1].t, 6.0, 0);
    assert_true(h[0].is_entering);
    assert_false(h[1].is_entering);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_int_equal(h[1].surface, RT_CYL_SIDE);
    assert_null(h[0].object);
    assert_null(h[1].object);
    assert_vec_near(h[0].point, -1, 0, 0.5, 0);
    assert_vec_near(h[0].normal, -1, 0, 0, 0);
    assert_vec_near(h[1].normal, 1, 0, 0, 0);
}

static void cylinder_oblique_side_hit_matches_closed_form(void **state)
{
    /* y = 0.6 along x: x = ±0.8 at t = 5 ∓ 0.8 (|c| = 2: t halves) */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-10, 0.6, 0.25, 2, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 4.6, 2);
    assert_close_ulps(h[1].t, 5.4, 2);
    assert_vec_near(h[0].normal, -0.8, 0.6, 0, 1e-15);
}

static void cylinder_ray_parallel_to_axis_inside_hits_base_and_cap(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0.5, -0.25, -2, 0, 0, 1), h), 2);
    assert_close_ulps(h[0].t, 2.0, 0);
    assert_close_ulps(h[1].t, 3.0, 0);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_CAP);
    assert_true(h[0].is_entering);
    assert_false(h[1].is_entering);
    assert_vec_near(h[0].point, 0.5, -0.25, 0, 0);
    assert_vec_near(h[1].point, 0.5, -0.25, 1, 0);
    assert_vec_near(h[0].normal, 0, 0, -1, 0);
    assert_vec_near(h[1].normal, 0, 0, 1, 0);
}

static void cylinder_ray_parallel_to_axis_downward_enters_cap(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0, 0, 3, 0, 0, -4), h), 2);
    assert_close_ulps(h[0].t, 0.5, 0);
    assert_close_ulps(h[1].t, 0.75, 0);
    assert_int_equal(h[0].surface, RT_CYL_CAP);
    assert_int_equal(h[1].surface, RT_CYL_BASE);
    assert_true(h[0].is_entering);
}

static void cylinder_ray_parallel_to_axis_outside_misses(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(1.5, 0, -2, 0, 0, 1), h), 0);
    assert_int_equal(cyl(1, 0, ray(0, 1 + 0x1p-52, -2, 0, 0, 1), h), 0);
}

static void cylinder_ray_parallel_to_axis_just_inside_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0, 1 - 0x1p-53, -2, 0, 0, 1), h), 2);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_CAP);
}

static void cylinder_ray_along_side_line_hits_rims_of_base_and_cap(void **state)
{
    /* the line x = 1 lies on the side: the closed solid includes it */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(1, 0, -2, 0, 0, 1), h), 2);
    assert_close_ulps(h[0].t, 2.0, 0);
    assert_close_ulps(h[1].t, 3.0, 0);
}

static void cylinder_ray_nearly_parallel_to_axis_hits_base_and_cap(void **state)
{
    /* angle 1e-10 to the axis: the side roots are ~1e10 away */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0.5, 0, -1, 1e-10, 0, 1), h), 2);
    assert_close_ulps(h[0].t, 1.0, 0);
    assert_close_ulps(h[1].t, 2.0, 0);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_CAP);
    assert_near(h[1].point.x, 0.5 + 2e-10, 1e-16);
}

static void cylinder_ray_nearly_parallel_to_axis_outside_misses(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(1 + 1e-9, 0, -1, 1e-12, 0, 1), h), 0);
}

static void cylinder_ray_nearly_parallel_to_axis_leaves_through_side(void **state)
{
    /* angle 1e-6: enters the base at t = 1 (x = 0.9999995) and leaves the
     * side x = 1 half a unit later, at z = 1/2, before reaching the cap */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0.9999985, 0, -1, 1e-6, 0, 1), h), 2);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_SIDE);
    assert_near(h[1].t, 1.5, 1e-9);
    assert_false(h[1].is_entering);
}

static void cylinder_ray_through_the_rim_enters_once(void **state)
{
    /* x = −2 + t, z = −1 + t crosses the rim (−1, 0, 0) at t = 1 into the
     * solid and leaves through the cap centre at t = 2 */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-2, 0, -1, 1, 0, 1), h), 2);
    assert_close_ulps(h[0].t, 1.0, 1);
    assert_close_ulps(h[1].t, 2.0, 1);
    assert_true(h[0].surface == RT_CYL_SIDE || h[0].surface == RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_CAP);
    assert_true(h[0].is_entering);
}

static void cylinder_ray_touching_the_rim_only_gives_no_crossing(void **state)
{
    /* through the rim point (−1, 0, 0) from outside to outside */
    rt_hitinfo h[2];
    int n;
    (void)state;
    n = cyl(1, 0, ray(-2, 0, 1, 1, 0, -1), h);
    assert_true(n == 0 || (n == 2 && h[1].t - h[0].t <= 1e-15));
}

static void cylinder_grazing_ray_hits_by_a_hair(void **state)
{
    /* impact parameter 1 − 2^-40: half chord √(1 − b²) */
    rt_hitinfo h[2];
    double b = 1 - 0x1p-40, half = sqrt((1 - b) * (1 + b));
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-5, b, 0.5, 1, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 5 - half, 1);
    assert_close_ulps(h[1].t, 5 + half, 1);
}

static void cylinder_grazing_ray_misses_by_a_hair(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-5, 1 + 0x1p-40, 0.5, 1, 0, 0), h), 0);
    assert_int_equal(cyl(1, 0, ray(-5, 1 + 0x1p-52, 0.5, 1, 0, 0), h), 0);
}

static void cylinder_ray_from_inside_exits_once(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(0, 0, 0.5, 0, 3, 0), h), 1);
    assert_close_ulps(h[0].t, 1.0 / 3.0, 1);
    assert_false(h[0].is_entering);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_vec_near(h[0].normal, 0, 1, 0, 1e-15);
}

static void cylinder_behind_the_start_gives_no_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(5, 0, 0.5, 1, 0, 0), h), 0);
}

static void cylinder_tiny_direction_scales_hit_times(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-5, 0.6, 0.5, 1e-8, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 4.2e8, 2);
    assert_close_ulps(h[1].t, 5.8e8, 2);
}

static void cylinder_huge_direction_scales_hit_times(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-5, 0.6, 0.5, 1e8, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 4.2e-8, 2);
    assert_close_ulps(h[1].t, 5.8e-8, 2);
    assert_int_equal(cyl(1, 0, ray(0.25, 0.5, -3, 0, 0, 1e8), h), 2);
    assert_close_ulps(h[0].t, 3e-8, 1);
    assert_close_ulps(h[1].t, 4e-8, 1);
}

static void cylinder_far_origin_gives_exact_times(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(-1e8, 0, 0.5, 1, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 1e8 - 1, 1);
    assert_close_ulps(h[1].t, 1e8 + 1, 1);
    assert_int_equal(cyl(1, 0, ray(0.5, 0, 1e8, 0, 0, -1e-8), h), 2);
    assert_close_ulps(h[0].t, (1e8 - 1) * 1e8, 2);
    assert_int_equal(h[0].surface, RT_CYL_CAP);
    assert_close_ulps(h[1].t, 1e16, 2);
}

/* ---- cone (s = 0) and frustum (s = 1/2) ------------------------------------- */

static void cone_horizontal_ray_hits_side_at_local_radius(void **state)
{
    /* radius at z = 1/2 is 1/2; normal (x, y, −(s−1)(1+(s−1)z)) */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(0, 0, ray(-5, 0, 0.5, 1, 0, 0), h), 2);
    assert_close_ulps(h[0].t, 4.5, 0);
    assert_close_ulps(h[1].t, 5.5, 0);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_vec_near(h[0].normal, -0.5, 0, 0.5, 1e-15);
    assert_vec_near(h[1].normal, 0.5, 0, 0.5, 1e-15);
}

static void cone_ray_down_the_axis_enters_at_the_apex_not_a_cap(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(0, 0, ray(0, 0, 2, 0, 0, -1), h), 2);
    assert_close_ulps(h[0].t, 1.0, 0);
    assert_close_ulps(h[1].t, 2.0, 0);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_int_equal(h[1].surface, RT_CYL_BASE);
    assert_true(h[0].is_entering);
    /* a usable (non-zero) normal even at the apex */
    assert_true(h[0].normal.z > 0);
}

static void cone_ray_up_the_axis_exits_at_the_apex(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(0, RT_CYL_OPEN_CAP, ray(0, 0, -1, 0, 0, 2), h), 2);
    assert_close_ulps(h[0].t, 0.5, 0);
    assert_close_ulps(h[1].t, 1.0, 0);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_SIDE);
}

static void cone_slanted_ray_through_the_apex_hits_twice(void **state)
{
    /* from (−1, 0, 3) through the apex (0,0,1) to the base at (0.5, 0, 0):
     * steeper than the generators, so inside the cone below the apex */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(0, 0, ray(-1, 0, 3, 0.5, 0, -1), h), 2);
    assert_close_ulps(h[0].t, 2.0, 1);
    assert_close_ulps(h[1].t, 3.0, 1);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_int_equal(h[1].surface, RT_CYL_BASE);
}

static void cone_mirror_nappe_beyond_the_apex_is_not_hit(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    /* s = 0: apex at z = 1; at z = 1.5 the mirror nappe has radius 1/2 */
    assert_int_equal(cyl(0, 0, ray(-5, 0, 1.5, 1, 0, 0), h), 0);
    /* s = 1/2: apex at z = 2; at z = 3 the mirror nappe has radius 1/2 */
    assert_int_equal(cyl(0.5, 0, ray(-5, 0, 3, 1, 0, 0), h), 0);
    /* a slanted ray crossing only the mirror nappe, open ends too */
    assert_int_equal(cyl(0.5, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP,
                         ray(-5, 0.1, 2.5, 1, 0, 0.1), h), 0);
}

static void cone_never_reports_a_cap_hit(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    /* a ray that ends at z = 1 plane crossing exactly at the apex */
    for (int i = 0; i < 2; i++) {
        int n = cyl(0, 0, ray(0, 0, 3, 0, 0, -1), h);
        for (int j = 0; j < n; j++)
            assert_int_not_equal(h[j].surface, RT_CYL_CAP);
    }
    /* a vertical ray off the axis never reaches z = 1 inside the cone */
    assert_int_equal(cyl(0, 0, ray(0.25, 0, 3, 0, 0, -1), h), 2);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_close_ulps(h[0].t, 2.25, 0);
}

static void frustum_ray_parallel_to_axis_hits_cap_inside_its_radius(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    /* s = 1/2: the cap has radius 1/2 */
    assert_int_equal(cyl(0.5, 0, ray(0.4, 0, -1, 0, 0, 1), h), 2);
    assert_int_equal(h[0].surface, RT_CYL_BASE);
    assert_int_equal(h[1].surface, RT_CYL_CAP);
    assert_close_ulps(h[1].t, 2.0, 0);
    /* at radius 0.75 the side (radius 1 − z/2) is crossed at z = 1/2 */
    assert_int_equal(cyl(0.5, 0, ray(0.75, 0, -1, 0, 0, 1), h), 2);
    assert_int_equal(h[1].surface, RT_CYL_SIDE);
    assert_close_ulps(h[1].t, 1.5, 1);
    assert_vec_near(h[1].normal, 0.75, 0, 0.5 * 0.75, 1e-15);
}

/* ---- open variants ----------------------------------------------------- */

static void open_tube_ray_parallel_to_axis_inside_has_no_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP,
                         ray(0.5, 0, -2, 0, 0, 1), h), 0);
}

static void open_base_ray_parallel_to_axis_leaves_through_cap(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, RT_CYL_OPEN_BASE, ray(0.5, 0, -2, 0, 0, 1), h), 1);
    assert_int_equal(h[0].surface, RT_CYL_CAP);
    assert_close_ulps(h[0].t, 3.0, 0);
    assert_false(h[0].is_entering);
}

static void open_cap_ray_entering_side_leaves_through_open_end(void **state)
{
    /* x = −1.5 + t, z = t: side at t = 1/2, then out of the open top */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, RT_CYL_OPEN_CAP, ray(-1.5, 0, 0, 1, 0, 1), h), 1);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_close_ulps(h[0].t, 0.5, 0);
    assert_true(h[0].is_entering);
}

static void open_tube_ray_inside_leaving_through_side_exits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP,
                         ray(0, 0, 0.5, 1, 0, 0), h), 1);
    assert_false(h[0].is_entering);
    assert_close_ulps(h[0].t, 1.0, 0);
}

static void open_cap_ray_coming_down_through_open_end_exits_side(void **state)
{
    /* z = 2 − t, x = 0.8 t: through the open top at t = 1, out of the side
     * x = 1 at t = 1.25 */
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, RT_CYL_OPEN_CAP, ray(0, 0, 2, 0.8, 0, -1), h), 1);
    assert_int_equal(h[0].surface, RT_CYL_SIDE);
    assert_close_ulps(h[0].t, 1.25, 1);
    assert_false(h[0].is_entering);
    assert_true(rt_vec3_dot(h[0].normal, rt_vec3_make(0.8, 0, -1)) > 0);
}

static void open_tube_ray_crossing_both_walls_enters_then_exits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(0.5, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP,
                         ray(-5, 0, 0.5, 1, 0, 0), h), 2);
    assert_true(h[0].is_entering);
    assert_false(h[1].is_entering);
    assert_close_ulps(h[0].t, 4.25, 0);
    assert_close_ulps(h[1].t, 5.75, 0);
}

/* ---- bad input ------------------------------------------------------- */

static void cylinder_bad_input_gives_no_hits(void **state)
{
    rt_hitinfo h[2];
    (void)state;
    assert_int_equal(cyl(1, 0, ray(NAN, 0, 0.5, 1, 0, 0), h), 0);
    assert_int_equal(cyl(1, 0, ray(-5, 0, 0.5, INFINITY, 0, 0), h), 0);
    assert_int_equal(cyl(1, 0, ray(-5, 0, 0.5, 0, 0, 0), h), 0);
    assert_int_equal(cyl(1, 0, ray(-5, 0, 0.5, 1, NAN, 0), h), 0);
    assert_int_equal(cyl(1.5, 0, ray(-5, 0, 0.5, 1, 0, 0), h), 0);
    assert_int_equal(cyl(-0.1, 0, ray(-5, 0, 0.5, 1, 0, 0), h), 0);
    assert_int_equal(cyl(NAN, 0, ray(-5, 0, 0.5, 1, 0, 0), h), 0);
}

/* ---- random property test -------------------------------------------- */

static uint64_t cyl_rng(uint64_t *s)
{
    *s ^= *s << 13; *s ^= *s >> 7; *s ^= *s << 17;
    return *s;
}
static double cyl_uniform(uint64_t *s) /* in [-1, 1) */
{
    return (double)(cyl_rng(s) >> 11) * 0x1p-52 - 1.0;
}

static void cylinder_random_rays_give_consistent_hits(void **state)
{
    const double tapers[3] = { 1.0, 0.5, 0.0 };
    uint64_t seed = 0x9e3779b97f4a7c15ull;
    long total = 0;
    (void)state;
    for (int si = 0; si < 3; si++) {
        const double s = tapers[si], k = s - 1;
        for (unsigned flags = 0; flags < 4; flags++) {
            for (int i = 0; i < 3000; i++) {
                rt_hitinfo h[2];
                double scale = pow(10.0, 4 * cyl_uniform(&seed));
                rt_vec3 S = rt_vec3_make(3 * cyl_uniform(&seed), 3 * cyl_uniform(&seed),
                                         0.5 + 3 * cyl_uniform(&seed));
                rt_vec3 target = rt_vec3_make(cyl_uniform(&seed), cyl_uniform(&seed),
                                              0.5 + 0.5 * cyl_uniform(&seed));
                rt_vec3 c = rt_vec3_scale(rt_vec3_sub(target, S), scale);
                rt_ray r = rt_ray_make(S, c);
                int n = rt_tapered_cylinder_hit(s, flags, &r, h);
                double R0 = 1 + k * S.z;
                int inside = S.z > 0 && S.z < 1 && S.x * S.x + S.y * S.y < R0 * R0;
                assert_true(n >= 0 && n <= 2);
                total += n;
                for (int j = 0; j < n; j++) {
                    rt_vec3 p = h[j].point, nv = h[j].normal;
                    double R = 1 + k * p.z, dn = rt_vec3_dot(c, nv);
                    assert_true(h[j].t > 0);
                    assert_null(h[j].object);
                    if (j > 0)
                        assert_true(h[j].t >= h[j - 1].t);
                    /* the point lies on its surface */
                    switch (h[j].surface) {
                    case RT_CYL_SIDE:
                        assert_true(p.z >= -1e-12 && p.z <= 1 + 1e-12);
                        assert_near(sqrt(p.x * p.x + p.y * p.y), fabs(R), 1e-12);
                        /* outward: away from the axis */
                        assert_true(nv.x * p.x + nv.y * p.y >= 0);
                        break;
                    case RT_CYL_BASE:
                        assert_false(flags & RT_CYL_OPEN_BASE);
                        assert_true(p.z == 0);
                        assert_true(p.x * p.x + p.y * p.y <= 1 + 1e-12);
                        assert_true(nv.z < 0);
                        break;
                    case RT_CYL_CAP:
                        assert_false(flags & RT_CYL_OPEN_CAP);
                        assert_true(s > 0);
                        assert_true(p.z == 1);
                        assert_true(sqrt(p.x * p.x + p.y * p.y) <= s + 1e-12);
                        assert_true(nv.z > 0);
                        break;
                    default:
                        fail_msg("bad surface id %d", h[j].surface);
                    }
                    /* the point is on the ray at t */
                    assert_near(p.x, S.x + c.x * h[j].t, 1e-12);
                    /* entering iff d·n < 0 (for clear, non-grazing crossings) */
                    if (fabs(dn) > 1e-6 * rt_vec3_length(c) * rt_vec3_length(nv))
                        assert_int_equal(h[j].is_entering, dn < 0);
                }
                if (flags == 0) {
                    /* closed solid: alternate, starting by an exit iff inside */
                    for (int j = 0; j < n; j++)
                        assert_int_equal(h[j].is_entering, (j + inside) % 2 == 0);
                    if (!inside)
                        assert_true(n == 0 || n == 2);
                }
            }
        }
    }
    assert_true(total > 10000);  /* most rays aim at the solid */
}

/* Directions of length 2^-540 … 2^600 (objects scaled by extreme factors)
 * give the hits of the unit-length ray, with t scaled exactly: they used to
 * miss, or lose half the digits, when the squares under/overflowed. */
static void cylinder_tiny_and_huge_directions_scale_exactly(void **state)
{
    static const double scale[] = {0x1p-540, 1e-160, 0x1p-401, 0x1p401, 1e160, 0x1p600};
    static const double taper[] = {1.0, 0.5, 0.0};
    int i, j, k;
    (void)state;
    for (j = 0; j < 3; j++) {
        rt_hitinfo ref[RT_TAPERED_CYLINDER_MAX_HITS], h[RT_TAPERED_CYLINDER_MAX_HITS];
        rt_ray unit = rt_ray_make(rt_vec3_make(-5, 0.3, 0.1), rt_vec3_make(1, 0.01, 0.01));
        int n = rt_tapered_cylinder_hit(taper[j], 0, &unit, ref);
        assert_int_equal(n, 2);
        for (i = 0; i < 6; i++) {
            /* a power of two scales exactly; 1e±160 only to within rounding */
            int exact = frexp(scale[i], &k) == 0.5;
            rt_ray r = rt_ray_make(unit.start, rt_vec3_scale(unit.dir, scale[i]));
            assert_int_equal(rt_tapered_cylinder_hit(taper[j], 0, &r, h), n);
            for (k = 0; k < n; k++) {
                assert_ulps(h[k].t * scale[i], ref[k].t, exact ? 0 : 4);
                assert_int_equal(h[k].surface, ref[k].surface);
                assert_int_equal(h[k].is_entering, ref[k].is_entering);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cylinder_axis_aligned_ray_hits_side_twice),
        cmocka_unit_test(cylinder_oblique_side_hit_matches_closed_form),
        cmocka_unit_test(cylinder_ray_parallel_to_axis_inside_hits_base_and_cap),
        cmocka_unit_test(cylinder_ray_parallel_to_axis_downward_enters_cap),
        cmocka_unit_test(cylinder_ray_parallel_to_axis_outside_misses),
        cmocka_unit_test(cylinder_ray_parallel_to_axis_just_inside_hits),
        cmocka_unit_test(cylinder_ray_along_side_line_hits_rims_of_base_and_cap),
        cmocka_unit_test(cylinder_ray_nearly_parallel_to_axis_hits_base_and_cap),
        cmocka_unit_test(cylinder_ray_nearly_parallel_to_axis_outside_misses),
        cmocka_unit_test(cylinder_ray_nearly_parallel_to_axis_leaves_through_side),
        cmocka_unit_test(cylinder_ray_through_the_rim_enters_once),
        cmocka_unit_test(cylinder_ray_touching_the_rim_only_gives_no_crossing),
        cmocka_unit_test(cylinder_grazing_ray_hits_by_a_hair),
        cmocka_unit_test(cylinder_grazing_ray_misses_by_a_hair),
        cmocka_unit_test(cylinder_ray_from_inside_exits_once),
        cmocka_unit_test(cylinder_behind_the_start_gives_no_hits),
        cmocka_unit_test(cylinder_tiny_direction_scales_hit_times),
        cmocka_unit_test(cylinder_huge_direction_scales_hit_times),
        cmocka_unit_test(cylinder_far_origin_gives_exact_times),
        cmocka_unit_test(cone_horizontal_ray_hits_side_at_local_radius),
        cmocka_unit_test(cone_ray_down_the_axis_enters_at_the_apex_not_a_cap),
        cmocka_unit_test(cone_ray_up_the_axis_exits_at_the_apex),
        cmocka_unit_test(cone_slanted_ray_through_the_apex_hits_twice),
        cmocka_unit_test(cone_mirror_nappe_beyond_the_apex_is_not_hit),
        cmocka_unit_test(cone_never_reports_a_cap_hit),
        cmocka_unit_test(frustum_ray_parallel_to_axis_hits_cap_inside_its_radius),
        cmocka_unit_test(open_tube_ray_parallel_to_axis_inside_has_no_hits),
        cmocka_unit_test(open_base_ray_parallel_to_axis_leaves_through_cap),
        cmocka_unit_test(open_cap_ray_entering_side_leaves_through_open_end),
        cmocka_unit_test(open_tube_ray_inside_leaving_through_side_exits),
        cmocka_unit_test(open_cap_ray_coming_down_through_open_end_exits_side),
        cmocka_unit_test(open_tube_ray_crossing_both_walls_enters_then_exits),
        cmocka_unit_test(cylinder_bad_input_gives_no_hits),
        cmocka_unit_test(cylinder_random_rays_give_consistent_hits),
        cmocka_unit_test(cylinder_tiny_and_huge_directions_scale_exactly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
