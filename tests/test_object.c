/* Transformed objects: cached inverse, world hit points and normals. */
#include "test_util.h"
#include "rt/object.h"

static rt_object *sphere_with(const rt_mat4 *m)
{
    rt_object *o = NULL;
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_object_set_transform(o, m), RT_OK);
    return o;
}

static void object_translated_sphere_hit_in_world(void **state)
{
    rt_mat4 m = rt_mat4_translate(rt_vec3_make(2, 3, -4));
    rt_object *o = sphere_with(&m);
    rt_intersection list;
    rt_ray r = rt_ray_make(rt_vec3_make(2, 3, 10), rt_vec3_make(0, 0, -2));
    (void)state;
    rt_intersection_init(&list);
    assert_int_equal(rt_object_hit(o, &r, &list), RT_OK);
    assert_int_equal(list.count, 2);
    assert_ulps(list.hits[0].t, 6.5, 0);   /* z = -3 */
    assert_ulps(list.hits[1].t, 7.5, 0);   /* z = -5 */
    assert_vec_near(list.hits[0].point, 2, 3, -3, 0);
    assert_vec_near(list.hits[0].normal, 0, 0, 1, 0);
    assert_ptr_equal(list.hits[0].object, o);
    rt_intersection_release(&list);
    rt_object_destroy(o);
}

static void object_uniformly_scaled_sphere_has_scaled_radius(void **state)
{
    rt_mat4 m = rt_mat4_scale(rt_vec3_make(3, 3, 3));
    rt_object *o = sphere_with(&m);
    rt_intersection list;
    rt_ray r = rt_ray_make(rt_vec3_make(-10, 0, 0), rt_vec3_make(1, 0, 0));
    (void)state;
    rt_intersection_init(&list);
    assert_int_equal(rt_object_hit(o, &r, &list), RT_OK);
    assert_int_equal(list.count, 2);
    assert_ulps(list.hits[0].t, 7.0, 1);
    assert_ulps(list.hits[1].t, 13.0, 1);
    assert_vec_near(list.hits[1].normal, 1, 0, 0, 1e-15);
    rt_intersection_release(&list);
    rt_object_destroy(o);
}

static void object_ellipsoid_normal_matches_analytic_normal(void **state)
{
    /* x²/a² + y²/b² + z²/c² = 1: normal ∝ (x/a², y/b², z/c²) */
    const double a = 4, b = 1, c = 0.5;
    rt_mat4 m = rt_mat4_scale(rt_vec3_make(a, b, c));
    rt_object *o = sphere_with(&m);
    rt_intersection list;
    rt_ray r = rt_ray_make(rt_vec3_make(2, 0.3, 5), rt_vec3_make(0.1, 0.05, -1));
    size_t i;
    (void)state;
    rt_intersection_init(&list);
    assert_int_equal(rt_object_hit(o, &r, &list), RT_OK);
    assert_int_equal(list.count, 2);
    for (i = 0; i < list.count; i++) {
        rt_vec3 p = list.hits[i].point;
        rt_vec3 n = rt_vec3_normalize(rt_vec3_make(p.x / (a * a), p.y / (b * b), p.z / (c * c)));
        assert_near(p.x * p.x / (a * a) + p.y * p.y / (b * b) + p.z * p.z / (c * c), 1, 1e-14);
        assert_vec_near(list.hits[i].normal, n.x, n.y, n.z, 1e-14);
        assert_near(rt_vec3_length(list.hits[i].normal), 1, 1e-15);
    }
    assert_true(list.hits[0].is_entering && !list.hits[1].is_entering);
    rt_intersection_release(&list);
    rt_object_destroy(o);
}

static void object_rotated_scaled_sphere_normal_is_outward(void **state)
{
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(1, 2, 0.5));
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(0, 0, 1), 0.5);
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(1, 1, 1));
    rt_mat4 rs = rt_mat4_mul(&r, &s), m = rt_mat4_mul(&t, &rs);
    rt_object *o = sphere_with(&m);
    rt_intersection list;
    rt_ray ray = rt_ray_make(rt_vec3_make(-5, 1.2, 1.1), rt_vec3_make(3, 0, 0));
    size_t i;
    (void)state;
    rt_intersection_init(&list);
    assert_int_equal(rt_object_hit(o, &ray, &list), RT_OK);
    assert_int_equal(list.count, 2);
    for (i = 0; i < list.count; i++) {
        /* outward: the normal points away from the centre (1,1,1) */
        rt_vec3 out = rt_vec3_sub(list.hits[i].point, rt_vec3_make(1, 1, 1));
        assert_true(rt_vec3_dot(out, list.hits[i].normal) > 0);
    }
    assert_true(rt_vec3_dot(list.hits[0].normal, ray.dir) < 0);
    assert_true(rt_vec3_dot(list.hits[1].normal, ray.dir) > 0);
    rt_intersection_release(&list);
    rt_object_destroy(o);
}

static void object_singular_transform_is_refused_and_object_unchanged(void **state)
{
    rt_mat4 good = rt_mat4_translate(rt_vec3_make(1, 2, 3));
    rt_mat4 bad = rt_mat4_scale(rt_vec3_make(1, 1, 0)), got, inv;
    rt_object *o = sphere_with(&good);
    (void)state;
    assert_int_equal(rt_object_set_transform(o, &bad), RT_ERR_SINGULAR_MATRIX);
    bad = rt_mat4_identity();
    bad.m[2][2] = NAN;
    assert_int_equal(rt_object_set_transform(o, &bad), RT_ERR_NOT_FINITE);
    assert_int_equal(rt_object_get_transform(o, &got), RT_OK);
    assert_true(memcmp(&got, &good, sizeof got) == 0);
    assert_int_equal(rt_object_get_inverse_transform(o, &inv), RT_OK);
    assert_true(inv.m[0][3] == -1 && inv.m[1][3] == -2 && inv.m[2][3] == -3);
    assert_int_equal(rt_object_set_transform(NULL, &good), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_set_transform(o, NULL), RT_ERR_INVALID_ARGUMENT);
    rt_object_destroy(o);
}

static void object_bad_parameters_are_refused(void **state)
{
    rt_object *o = (rt_object *)&o;   /* sentinel: must stay untouched */
    rt_object *keep = o;
    rt_material m;
    (void)state;
    assert_int_equal(rt_object_create_torus(0, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_torus(1, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_torus(NAN, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_tapered_cylinder(1.5, 0, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_tapered_cylinder(-0.1, 0, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_tapered_cylinder(0.5, 8u, &o), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_sphere(NULL), RT_ERR_INVALID_ARGUMENT);
    assert_ptr_equal(o, keep);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    rt_material_init(&m);
    m.diffuse.g = NAN;
    assert_int_equal(rt_object_set_material(o, &m), RT_ERR_NOT_FINITE);
    m.diffuse.g = -1;
    assert_int_equal(rt_object_set_material(o, &m), RT_ERR_INVALID_ARGUMENT);
    rt_object_destroy(o);
}

static void object_bounds_follow_the_transform(void **state)
{
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(2, 1, 1));
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 5, 0));
    rt_mat4 m = rt_mat4_mul(&t, &s);
    rt_object *o = sphere_with(&m);
    rt_box b;
    (void)state;
    assert_int_equal(rt_object_bounds(o, &b), RT_OK);
    assert_vec_near(b.lo, -2, 4, -1, 0);
    assert_vec_near(b.hi, 2, 6, 1, 0);
    rt_object_destroy(o);
    assert_int_equal(rt_object_create_plane(&o), RT_OK);
    assert_int_equal(rt_object_bounds(o, &b), RT_OK);
    assert_true(isinf(b.lo.x) && isinf(b.hi.y) && b.lo.z == 0 && b.hi.z == 0);
    rt_object_destroy(o);
}

static void object_hit_with_degenerate_ray_gives_no_hits(void **state)
{
    rt_mat4 m = rt_mat4_identity();
    rt_object *o = sphere_with(&m);
    rt_intersection list;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, 0));
    (void)state;
    rt_intersection_init(&list);
    assert_int_equal(rt_object_hit(o, &r, &list), RT_OK);
    assert_int_equal(list.count, 0);
    r.dir.z = NAN;
    assert_int_equal(rt_object_hit(o, &r, &list), RT_OK);
    assert_int_equal(list.count, 0);
    assert_int_equal(rt_object_hit(o, NULL, &list), RT_ERR_INVALID_ARGUMENT);
    rt_intersection_release(&list);
    rt_object_destroy(o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(object_translated_sphere_hit_in_world),
        cmocka_unit_test(object_uniformly_scaled_sphere_has_scaled_radius),
        cmocka_unit_test(object_ellipsoid_normal_matches_analytic_normal),
        cmocka_unit_test(object_rotated_scaled_sphere_normal_is_outward),
        cmocka_unit_test(object_singular_transform_is_refused_and_object_unchanged),
        cmocka_unit_test(object_bad_parameters_are_refused),
        cmocka_unit_test(object_bounds_follow_the_transform),
        cmocka_unit_test(object_hit_with_degenerate_ray_gives_no_hits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
