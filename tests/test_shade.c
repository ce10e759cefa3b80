/* rt_shade: ambient, Lambert, Blinn–Phong and shadows, against hand values. */
#include <string.h>
#include "test_util.h"
#include "rt/shade.h"
#include "shading/shade.h"
#include "shading/spawn.h"

static rt_material test_material(void)
{
    rt_material m;
    rt_material_init(&m);
    m.emissive = rt_color_make(0.01, 0.02, 0.03);
    m.ambient = rt_color_make(0.1, 0.2, 0.3);
    m.diffuse = rt_color_make(0.5, 0.6, 0.7);
    m.specular = rt_color_make(0.4, 0.4, 0.4);
    m.shininess = 10;
    return m;
}

/* unit sphere at the origin, light at (0, 3, 5), ambient (1, 0.5, 0.25) */
static rt_scene *lit_sphere(int with_blocker)
{
    rt_scene *s = NULL;
    rt_object *o = NULL;
    rt_material m = test_material();
    rt_light l = {{0, 3, 5}, {0.9, 0.8, 0.7}};
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_object_set_material(o, &m), RT_OK);
    assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    if (with_blocker) {
        /* a small sphere on the segment from (0,0,1) to the light */
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 1.5, 3));
        rt_mat4 sc = rt_mat4_scale(rt_vec3_make(0.2, 0.2, 0.2));
        rt_mat4 tm = rt_mat4_mul(&t, &sc);
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &tm), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(1, 0.5, 0.25)), RT_OK);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.3, 0.2, 0.1)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void shade_matches_hand_computation(void **state)
{
    /* Hit (0,0,1), m = v = (0,0,1), s = (0,3,4)/5, m·s = 0.8,
     * h = s + v ∝ (0, 0.6, 1.8), (m·h)² = 3.24/3.6 = 0.9, (m·h)^10 = 0.9^5.
     * r = 0.01 + 0.1·1    + 0.9·(0.5·0.8 + 0.4·0.59049)
     * g = 0.02 + 0.2·0.5  + 0.8·(0.6·0.8 + 0.4·0.59049)
     * b = 0.03 + 0.3·0.25 + 0.7·(0.7·0.8 + 0.4·0.59049) */
    rt_scene *s = lit_sphere(0);
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_color c;
    (void)state;
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_near(c.r, 0.01 + 0.1 + 0.9 * (0.4 + 0.4 * 0.59049), 1e-14);
    assert_near(c.g, 0.02 + 0.1 + 0.8 * (0.48 + 0.4 * 0.59049), 1e-14);
    assert_near(c.b, 0.03 + 0.075 + 0.7 * (0.56 + 0.4 * 0.59049), 1e-14);
    rt_scene_destroy(s);
}

static void shade_point_in_shadow_gets_emissive_and_ambient_only(void **state)
{
    rt_scene *s = lit_sphere(1);
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_color c;
    (void)state;
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_near(c.r, 0.11, 1e-15);
    assert_near(c.g, 0.12, 1e-15);
    assert_near(c.b, 0.105, 1e-15);
    rt_scene_destroy(s);
}

static void shade_light_behind_surface_gives_no_diffuse_or_specular(void **state)
{
    /* the bottom of the sphere, (0,-1,0), faces away from the light */
    rt_scene *s = lit_sphere(0);
    rt_ray r = rt_ray_make(rt_vec3_make(0, -5, 0), rt_vec3_make(0, 1, 0));
    rt_color c;
    (void)state;
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_near(c.r, 0.11, 1e-15);
    assert_near(c.b, 0.105, 1e-15);
    rt_scene_destroy(s);
}

static void shade_miss_gives_background(void **state)
{
    rt_scene *s = lit_sphere(0);
    rt_ray r = rt_ray_make(rt_vec3_make(0, 5, 5), rt_vec3_make(0, 0, -1));
    rt_color c;
    (void)state;
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_true(c.r == 0.3 && c.g == 0.2 && c.b == 0.1);
    r.dir = rt_vec3_make(NAN, 0, 0);
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    assert_true(c.r == 0.3);
    rt_scene_destroy(s);
}

static void shade_refuses_uncommitted_scene_and_null(void **state)
{
    rt_scene *s = NULL;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_color c = {7, 7, 7};
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_shade(s, &r, &c), RT_ERR_SCENE_NOT_COMMITTED);
    assert_true(c.r == 7);
    assert_int_equal(rt_shade(s, NULL, &c), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_shade(NULL, &r, &c), RT_ERR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

static void shade_no_shadow_acne_on_a_lit_sphere(void **state)
{
    /* every point the light sees directly must get its diffuse term: a
     * feeler that re-hits its own surface would darken it (acne) */
    rt_scene *s = lit_sphere(0);
    int i, j, lit = 0;
    (void)state;
    for (i = 0; i < 60; i++)
        for (j = 0; j < 60; j++) {
            rt_ray r = rt_ray_make(rt_vec3_make(0, 3, 5),
                                   rt_vec3_make((i - 30) / 100.0, (j - 30) / 100.0 - 0.6, -0.8));
            rt_hitinfo h;
            int found;
            rt_color c;
            assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_OK);
            if (!found)
                continue;
            assert_int_equal(rt_shade(s, &r, &c), RT_OK);
            /* the eye is at the light: every visible point is lit, so it
             * gets at least its diffuse term 0.9 · 0.5 · (m·s) */
            {
                rt_vec3 sdir = rt_vec3_normalize(rt_vec3_sub(rt_vec3_make(0, 3, 5), h.point));
                double lambert = rt_vec3_dot(h.normal, sdir);
                assert_true(lambert > 0);
                assert_true(c.r >= 0.11 + 0.45 * lambert - 1e-12);
            }
            lit++;
        }
    assert_true(lit > 300);
    rt_scene_destroy(s);
}

/* A feeler leaving a convex object toward its outer side cannot meet it
 * again: the one test of a lit point on a lone sphere is the primary ray's. */
static void feelers_leave_out_the_convex_object_they_start_on(void **state)
{
    rt_scene *s = lit_sphere(0);
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, -1));
    rt_render_stats st;
    rt_color c;
    (void)state;
    memset(&st, 0, sizeof st);
    assert_int_equal(rt_shade_counted(s, &r, &c, &st), RT_OK);
    assert_int_equal(st.shadow_rays, 1);
    assert_int_equal(st.shape_tests[RT_SHAPE_SPHERE], 1);
    rt_scene_destroy(s);
}

/* Seen from inside an open tube, a light outside is behind the tube's own
 * wall: the feeler leaves the inner side and must still be tested against
 * the tube (only rays leaving the outer side may skip it). */
static void inside_of_an_open_tube_is_shadowed_by_its_own_wall(void **state)
{
    rt_scene *s = NULL;
    rt_object *o = NULL;
    rt_material m = test_material();
    rt_light l = {{0, -5, 7}, {1, 1, 1}};
    rt_mat4 tm = rt_mat4_scale(rt_vec3_make(1, 1, 10));   /* z from 0 to 10 */
    /* enters the open end at z = 10, meets the wall y = 1 at z = 7 (t = 5) */
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0.5, 12), rt_vec3_make(0, 0.1, -1));
    rt_color c;
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_tapered_cylinder(1, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP, &o),
                     RT_OK);
    assert_int_equal(rt_object_set_transform(o, &tm), RT_OK);
    assert_int_equal(rt_object_set_material(o, &m), RT_OK);
    assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(1, 0.5, 0.25)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
    /* emissive + ambient only (lambert would be 1 with the inward normal) */
    assert_near(c.r, 0.11, 1e-15);
    assert_near(c.g, 0.12, 1e-15);
    assert_near(c.b, 0.105, 1e-15);
    rt_scene_destroy(s);
}

static double lcg(unsigned long *x)
{
    *x = *x * 6364136223846793005UL + 1442695040888963407UL;
    return (double)(*x >> 11) / 9007199254740992.0 * 2 - 1;        /* [-1, 1) */
}

/* rt__light_feelers gives the one-ray shader's numbers bit for bit (the
 * direction to the light, n·s, the spawned start on the light's side, the
 * feeler's direction, n·h): surfaces of every orientation, lights close by,
 * far off and in a surface's tangent plane (n·(L − p) = 0: lambert 0, the
 * offset's sign at its tie), points far from the origin, zero offsets. */
static void light_feelers_are_the_one_ray_numbers(void **state)
{
    static rt__surfaces u;
    static rt__feelers f;
    unsigned long seed = 7;
    int round, i;
    (void)state;
    for (round = 0; round < 40; round++) {
        int n = 1 + round % RT_PACKET_MAX;
        rt_vec3 L = rt_vec3_make(20 * lcg(&seed), 20 * lcg(&seed), 20 * lcg(&seed));
        if (round % 4 == 1)
            L = rt_vec3_scale(L, 1e6);
        for (i = 0; i < n; i++) {
            rt_vec3 p = rt_vec3_make(3 * lcg(&seed), 3 * lcg(&seed), 3 * lcg(&seed));
            rt_vec3 nn = rt_vec3_normalize(rt_vec3_make(lcg(&seed), lcg(&seed), lcg(&seed)));
            rt_vec3 v = rt_vec3_normalize(rt_vec3_make(lcg(&seed), lcg(&seed), lcg(&seed)));
            if (round % 5 == 2)
                p = rt_vec3_scale(p, 1e5);
            if (i % 7 == 3) {
                /* the light in the tangent plane: an axis normal, L's
                 * coordinate on it */
                nn = rt_vec3_make(0, i % 2 ? 1 : -1, 0);
                p.y = L.y;
            }
            u.p.x[i] = p.x; u.p.y[i] = p.y; u.p.z[i] = p.z;
            u.n.x[i] = nn.x; u.n.y[i] = nn.y; u.n.z[i] = nn.z;
            u.v.x[i] = v.x; u.v.y[i] = v.y; u.v.z[i] = v.z;
            u.d[i] = i % 5 == 0 ? 0.0 : 1e-12 * (1 + lcg(&seed));
        }
        rt__light_feelers(&u, n, L, &f);
        for (i = 0; i < n; i++) {
            rt_hitinfo h;
            rt_vec3 t, sdir, start;
            double lambert;
            memset(&h, 0, sizeof h);
            h.point = rt_vec3_make(u.p.x[i], u.p.y[i], u.p.z[i]);
            h.normal = rt_vec3_make(u.n.x[i], u.n.y[i], u.n.z[i]);
            t = rt_vec3_sub(L, h.point);
            sdir = rt_vec3_normalize(t);
            lambert = rt_vec3_dot(h.normal, sdir);
            assert_memory_equal(&f.lambert[i], &lambert, sizeof lambert);
            if (!(lambert > 0))
                continue;
            start = rt__spawn_origin_at(&h, u.d[i], t);
            assert_true(f.start.x[i] == start.x && f.start.y[i] == start.y &&
                        f.start.z[i] == start.z);
            assert_true(f.dir.x[i] == L.x - start.x && f.dir.y[i] == L.y - start.y &&
                        f.dir.z[i] == L.z - start.z);
            {
                rt_vec3 v = rt_vec3_make(u.v.x[i], u.v.y[i], u.v.z[i]);
                double phong = rt_vec3_dot(h.normal, rt_vec3_normalize(rt_vec3_add(sdir, v)));
                assert_memory_equal(&f.phong[i], &phong, sizeof phong);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shade_matches_hand_computation),
        cmocka_unit_test(light_feelers_are_the_one_ray_numbers),
        cmocka_unit_test(shade_point_in_shadow_gets_emissive_and_ambient_only),
        cmocka_unit_test(shade_light_behind_surface_gives_no_diffuse_or_specular),
        cmocka_unit_test(shade_miss_gives_background),
        cmocka_unit_test(shade_refuses_uncommitted_scene_and_null),
        cmocka_unit_test(shade_no_shadow_acne_on_a_lit_sphere),
        cmocka_unit_test(feelers_leave_out_the_convex_object_they_start_on),
        cmocka_unit_test(inside_of_an_open_tube_is_shadowed_by_its_own_wall),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
