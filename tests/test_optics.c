/* Reflection, refraction, Fresnel, recursion limits and filtered shadows. */
#include "test_util.h"
#include "rt/rt.h"
#include "shading/optics.h"

static void optics_reflection_mirrors_about_the_normal(void **state)
{
    rt_vec3 d = rt_vec3_normalize(rt_vec3_make(1, -1, 0));
    rt_vec3 r = rt__reflect(d, rt_vec3_make(0, 1, 0));
    (void)state;
    assert_vec_near(r, d.x, -d.y, 0, 0);
}

static void optics_refraction_obeys_snell(void **state)
{
    const double eta = 1 / 1.5;
    double a;
    (void)state;
    for (a = 0.0; a < 1.5; a += 0.1) {
        rt_vec3 d = rt_vec3_make(sin(a), -cos(a), 0), t;
        assert_int_equal(rt__refract(d, rt_vec3_make(0, 1, 0), eta, &t), 1);
        assert_near(t.x, eta * sin(a), 1e-15);        /* n1 sin θi = n2 sin θt */
        assert_true(t.y < 0);
        assert_near(rt_vec3_length(t), 1, 1e-15);
    }
}

static void optics_total_internal_reflection_at_and_past_critical_angle(void **state)
{
    /* glass to air: critical angle asin(1/1.5) */
    const double eta = 1.5, crit = asin(1 / 1.5);
    rt_vec3 m = rt_vec3_make(0, 1, 0), t = rt_vec3_make(9, 9, 9);
    rt_vec3 d;
    (void)state;
    d = rt_vec3_make(sin(crit - 1e-9), -cos(crit - 1e-9), 0);
    assert_int_equal(rt__refract(d, m, eta, &t), 1);     /* just below: refracts, grazing */
    assert_true(fabs(t.y) < 1e-4);
    d = rt_vec3_make(sin(crit + 1e-9), -cos(crit + 1e-9), 0);
    t = rt_vec3_make(9, 9, 9);
    assert_int_equal(rt__refract(d, m, eta, &t), 0);     /* past it: TIR, t untouched */
    assert_true(t.x == 9);
    d = rt_vec3_make(sin(1.2), -cos(1.2), 0);
    assert_int_equal(rt__refract(d, m, eta, &t), 0);
}

static void optics_schlick_limits(void **state)
{
    (void)state;
    assert_near(rt__schlick(1, 1.5, 1, 1), 0.04, 1e-15);
    assert_near(rt__schlick(1, 1.5, 0, 0.5), 1, 1e-15);
    /* from the dense side the transmitted angle is used */
    assert_near(rt__schlick(1.5, 1, 0.9, 1), 0.04, 1e-15);
}

/* Follows a ray into and out of a glass object with the optics and hit
 * routines: returns the exit direction. */
static rt_vec3 through_glass(rt_object *glass, rt_ray r, rt_vec3 *exit_normal)
{
    rt_intersection l;
    rt_vec3 d = rt_vec3_normalize(r.dir), t;
    rt_hitinfo in, out;
    rt_intersection_init(&l);
    assert_int_equal(rt_object_hit(glass, &r, &l), RT_OK);
    assert_int_equal(l.count, 2);
    in = l.hits[0];
    assert_int_equal(rt__refract(d, in.normal, 1 / 1.5, &t), 1);
    r = rt_ray_make(rt_vec3_add_scaled(in.point, t, 1e-9), t);
    assert_int_equal(rt_object_hit(glass, &r, &l), RT_OK);
    assert_int_equal(l.count, 1);
    out = l.hits[0];
    assert_false(out.is_entering);
    *exit_normal = out.normal;
    assert_int_equal(rt__refract(t, rt_vec3_neg(out.normal), 1.5, &d), 1);
    rt_intersection_release(&l);
    return d;
}

static void optics_ray_through_glass_sphere_and_slab(void **state)
{
    rt_object *ball = NULL, *slab = NULL;
    rt_vec3 n, e, d0 = rt_vec3_normalize(rt_vec3_make(0.3, 0.1, -1));
    rt_mat4 m = rt_mat4_scale(rt_vec3_make(5, 5, 0.2));
    (void)state;
    assert_int_equal(rt_object_create_sphere(&ball), RT_OK);
    /* through the centre: undeviated */
    e = through_glass(ball, rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -2)), &n);
    assert_vec_near(e, 0, 0, -1, 1e-15);
    /* off centre: deviated, but it leaves at the angle it came in */
    e = through_glass(ball, rt_ray_make(rt_vec3_make(0.5, 0, 5), rt_vec3_make(0, 0, -1)), &n);
    assert_true(e.x < -0.1);
    assert_near(rt_vec3_dot(e, n), sqrt(1 - 0.25), 1e-14);
    /* a slab with parallel faces: the original direction exactly */
    assert_int_equal(rt_object_create_cube(&slab), RT_OK);
    assert_int_equal(rt_object_set_transform(slab, &m), RT_OK);
    e = through_glass(slab, rt_ray_make(rt_vec3_make(-1, 0, 3), d0), &n);
    assert_vec_near(e, d0.x, d0.y, d0.z, 1e-15);
    rt_object_destroy(ball);
    rt_object_destroy(slab);
}

/* Two parallel emissive mirrors z = ±1 facing each other; the camera ray
 * between them along −z sees e · Σ_{k<depth} kr^k. */
static double mirror_corridor(int depth, double kr, double min_weight)
{
    rt_scene *s = NULL;
    rt_material m;
    rt_object *p;
    rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -1));
    rt_mat4 flip = rt_mat4_rotate(rt_vec3_make(1, 0, 0), 3.141592653589793);
    rt_mat4 t_up = rt_mat4_translate(rt_vec3_make(0, 0, 1)), up = rt_mat4_mul(&t_up, &flip);
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 0), rt_vec3_make(0, 0, -1));
    rt_color c;
    rt_material_init(&m);
    m.ambient = m.diffuse = rt_color_make(0, 0, 0);
    m.emissive = rt_color_make(1, 1, 1);
    m.reflectivity = rt_color_make(kr, kr, kr);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_plane(&p), RT_OK);
    assert_int_equal(rt_object_set_transform(p, &down), RT_OK);
    assert_int_equal(rt_object_set_material(p, &m), RT_OK);
    assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    assert_int_equal(rt_object_create_plane(&p), RT_OK);
    assert_int_equal(rt_object_set_transform(p, &up), RT_OK);
    assert_int_equal(rt_object_set_material(p, &m), RT_OK);
    assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    assert_int_equal(rt_scene_set_trace_limits(s, depth, min_weight), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    rt_scene_destroy(s);
    return c.g;
}

static void optics_recursion_depth_is_respected(void **state)
{
    (void)state;
    assert_near(mirror_corridor(1, 0.5, 0), 1, 1e-15);
    assert_near(mirror_corridor(2, 0.5, 0), 1.5, 1e-15);
    assert_near(mirror_corridor(3, 0.5, 0), 1.75, 1e-15);
    assert_near(mirror_corridor(10, 0.5, 0), 2 - 0x1p-9, 1e-14);
}

static void optics_contribution_threshold_stops_faint_branches(void **state)
{
    /* weights 0.5^k: with min_weight 0.1 the branches of weight 0.5, 0.25
     * and 0.125 are traced, 0.0625 is not */
    (void)state;
    assert_near(mirror_corridor(20, 0.5, 0.1), 1.875, 1e-15);
}

static void optics_trace_limits_are_validated(void **state)
{
    rt_scene *s = NULL;
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_set_trace_limits(s, 0, 0.1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_set_trace_limits(s, RT_MAX_TRACE_DEPTH + 1, 0.1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_set_trace_limits(s, 3, 1.5), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_set_trace_limits(s, 3, NAN), RT_ERR_NOT_FINITE);
    assert_int_equal(rt_scene_set_trace_limits(NULL, 3, 0.1), RT_ERR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

static void optics_glass_sphere_filters_shadows(void **state)
{
    /* a floor point lit through a glass sphere keeps transparency² of the
     * light (two crossings); an opaque sphere blocks it */
    rt_scene *s;
    rt_object *floor, *ball;
    rt_material glass, white;
    rt_light l = {{0, 10, 0}, {1, 1, 1}};
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 5, 0));
    rt_ray r = rt_ray_make(rt_vec3_make(0, 1, 0), rt_vec3_make(0, -1, 0));
    rt_color c;
    int pass;
    (void)state;
    for (pass = 0; pass < 2; pass++) {
        rt_material_init(&white);
        white.ambient = rt_color_make(0, 0, 0);
        white.diffuse = rt_color_make(1, 1, 1);
        rt_material_init(&glass);
        glass.transparency = rt_color_make(0.9, 0.5, pass ? 0 : 0.25);
        glass.ior = 1.5;
        assert_int_equal(rt_scene_create(&s), RT_OK);
        assert_int_equal(rt_object_create_plane(&floor), RT_OK);
        {
            rt_mat4 rot = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -1.5707963267948966);
            assert_int_equal(rt_object_set_transform(floor, &rot), RT_OK);
        }
        assert_int_equal(rt_object_set_material(floor, &white), RT_OK);
        assert_int_equal(rt_scene_add_object(s, floor), RT_OK);
        assert_int_equal(rt_object_create_sphere(&ball), RT_OK);
        assert_int_equal(rt_object_set_transform(ball, &t), RT_OK);
        assert_int_equal(rt_object_set_material(ball, &glass), RT_OK);
        assert_int_equal(rt_scene_add_object(s, ball), RT_OK);
        assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
        assert_int_equal(rt_scene_commit(s), RT_OK);
        assert_int_equal(rt_shade(s, &r, &c), RT_OK);
        assert_near(c.r, 0.81, 1e-12);
        assert_near(c.g, 0.25, 1e-12);
        assert_near(c.b, pass ? 0 : 0.0625, 1e-12);
        rt_scene_destroy(s);
    }
}

static void optics_glass_sphere_shows_what_is_behind_it(void **state)
{
    /* an emissive wall behind a clear glass sphere: the centre ray goes
     * straight through both surfaces and sees the wall */
    rt_scene *s;
    rt_object *wall, *ball;
    rt_material glass, glow;
    rt_mat4 back = rt_mat4_translate(rt_vec3_make(0, 0, -5));
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_color c;
    (void)state;
    rt_material_init(&glow);
    glow.ambient = glow.diffuse = rt_color_make(0, 0, 0);
    glow.emissive = rt_color_make(0.2, 0.4, 0.6);
    rt_material_init(&glass);
    glass.ambient = glass.diffuse = rt_color_make(0, 0, 0);
    glass.transparency = rt_color_make(1, 1, 1);
    glass.ior = 1.5;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_plane(&wall), RT_OK);
    assert_int_equal(rt_object_set_transform(wall, &back), RT_OK);
    assert_int_equal(rt_object_set_material(wall, &glow), RT_OK);
    assert_int_equal(rt_scene_add_object(s, wall), RT_OK);
    assert_int_equal(rt_object_create_sphere(&ball), RT_OK);
    assert_int_equal(rt_object_set_material(ball, &glass), RT_OK);
    assert_int_equal(rt_scene_add_object(s, ball), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_near(c.r, 0.2, 1e-15);
    assert_near(c.b, 0.6, 1e-15);
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(optics_reflection_mirrors_about_the_normal),
        cmocka_unit_test(optics_refraction_obeys_snell),
        cmocka_unit_test(optics_total_internal_reflection_at_and_past_critical_angle),
        cmocka_unit_test(optics_schlick_limits),
        cmocka_unit_test(optics_ray_through_glass_sphere_and_slab),
        cmocka_unit_test(optics_recursion_depth_is_respected),
        cmocka_unit_test(optics_contribution_threshold_stops_faint_branches),
        cmocka_unit_test(optics_trace_limits_are_validated),
        cmocka_unit_test(optics_glass_sphere_filters_shadows),
        cmocka_unit_test(optics_glass_sphere_shows_what_is_behind_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
