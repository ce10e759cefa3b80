/* Scenes: ownership, commit rules, closest hit and shadow feelers. */
#include <stddef.h>
#include "test_util.h"
#include "rt/scene.h"
#include "scene/object.h"
#include "scene/scene.h"
#include "shapes/plane.h"

static rt_object *sphere_at(double x, double y, double z, double radius)
{
    rt_object *o = NULL;
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(x, y, z));
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(radius, radius, radius));
    rt_mat4 m = rt_mat4_mul(&t, &s);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
    return o;
}

static rt_scene *scene_of_two_spheres(void)
{
    rt_scene *s = NULL;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, sphere_at(0, 0, 0, 1)), RT_OK);
    assert_int_equal(rt_scene_add_object(s, sphere_at(0, 0, -5, 1)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void scene_closest_hit_picks_the_nearest_object(void **state)
{
    rt_scene *s = scene_of_two_spheres();
    rt_hitinfo h;
    int found = -1;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 10), rt_vec3_make(0, 0, -1));
    (void)state;
    assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_OK);
    assert_int_equal(found, 1);
    assert_ulps(h.t, 9.0, 0);
    assert_vec_near(h.normal, 0, 0, 1, 0);
    /* from between the spheres looking back: the far one */
    r = rt_ray_make(rt_vec3_make(0, 0, -2.5), rt_vec3_make(0, 0, -1));
    assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_OK);
    assert_int_equal(found, 1);
    assert_ulps(h.t, 1.5, 0);
    r = rt_ray_make(rt_vec3_make(0, 3, 10), rt_vec3_make(0, 0, -1));
    assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_OK);
    assert_int_equal(found, 0);
    rt_scene_destroy(s);
}

static void scene_shadow_feeler_blocked_by_object_between(void **state)
{
    rt_scene *s = scene_of_two_spheres();
    int occ = -1;
    /* from z = 3 to a light at z = -10: both spheres in between */
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 3), rt_vec3_make(0, 0, -13));
    (void)state;
    assert_int_equal(rt_scene_occluded(s, &r, &occ), RT_OK);
    assert_int_equal(occ, 1);
    rt_scene_destroy(s);
}

static void scene_shadow_feeler_not_blocked_when_path_is_clear(void **state)
{
    rt_scene *s = scene_of_two_spheres();
    int occ = -1;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 2, 3), rt_vec3_make(0, 0, -13));
    (void)state;
    assert_int_equal(rt_scene_occluded(s, &r, &occ), RT_OK);
    assert_int_equal(occ, 0);
    rt_scene_destroy(s);
}

static void scene_blocker_beyond_the_light_does_not_shadow(void **state)
{
    rt_scene *s = scene_of_two_spheres();
    int occ = -1;
    /* light at z = 2 (t = 1), the spheres are behind it */
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 3), rt_vec3_make(0, 0, -1));
    (void)state;
    assert_int_equal(rt_scene_occluded(s, &r, &occ), RT_OK);
    assert_int_equal(occ, 0);
    rt_scene_destroy(s);
}

static void scene_must_be_committed_before_tracing(void **state)
{
    rt_scene *s = NULL;
    rt_hitinfo h;
    int found, occ;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 10), rt_vec3_make(0, 0, -1));
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_ERR_SCENE_NOT_COMMITTED);
    assert_int_equal(rt_scene_occluded(s, &r, &occ), RT_ERR_SCENE_NOT_COMMITTED);
    rt_scene_destroy(s);
}

static void scene_committed_scene_and_objects_are_frozen(void **state)
{
    rt_scene *s = NULL;
    rt_object *o = sphere_at(0, 0, 0, 1), *extra = sphere_at(1, 1, 1, 1);
    rt_light l = {{0, 5, 0}, {1, 1, 1}};
    rt_mat4 m = rt_mat4_identity();
    rt_material mat;
    (void)state;
    rt_material_init(&mat);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, o), RT_ERR_ALREADY_OWNED);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, extra), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_scene_add_light(s, &l), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(1, 1, 1)), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_object_set_transform(o, &m), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_object_set_material(o, &mat), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_scene_object_count(s), 1);
    rt_object_destroy(o);        /* owned by the scene: a no-op */
    rt_object_destroy(extra);
    rt_scene_destroy(s);
}

static void scene_bad_lights_and_colours_are_refused(void **state)
{
    rt_scene *s = NULL;
    rt_light l = {{0, NAN, 0}, {1, 1, 1}};
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &l), RT_ERR_NOT_FINITE);
    l.position.y = 1;
    l.color.b = -1;
    assert_int_equal(rt_scene_add_light(s, &l), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_light_count(s), 0);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(INFINITY, 0, 0)), RT_ERR_NOT_FINITE);
    assert_int_equal(rt_scene_add_light(NULL, &l), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_create(NULL), RT_ERR_INVALID_ARGUMENT);
    rt_scene_destroy(s);
}

static void scene_commit_shares_equal_materials(void **state)
{
    rt_scene *s = NULL;
    rt_object *a = sphere_at(0, 0, 0, 1), *b = sphere_at(3, 0, 0, 1), *c = sphere_at(6, 0, 0, 1);
    rt_material m, other, got;
    (void)state;
    rt_material_init(&m);
    m.diffuse = rt_color_make(0.3, 0.2, 0.1);
    other = m;
    other.shininess = 7;
    assert_int_equal(rt_object_set_material(a, &m), RT_OK);
    assert_int_equal(rt_object_set_material(b, &m), RT_OK);
    assert_int_equal(rt_object_set_material(c, &other), RT_OK);
    assert_true(a->mat != b->mat);           /* separate copies until commit */
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, a), RT_OK);
    assert_int_equal(rt_scene_add_object(s, b), RT_OK);
    assert_int_equal(rt_scene_add_object(s, c), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_ptr_equal(a->mat, b->mat);         /* one block for equal materials */
    assert_true(a->mat != c->mat);
    assert_int_equal(a->mat->refs, 2);
    assert_int_equal(rt_object_get_material(b, &got), RT_OK);
    assert_true(got.diffuse.g == 0.2 && got.shininess == 1);
    /* an object is sized to its shape: no matrices for a similarity CTM */
    assert_false(a->general);
    assert_true(sizeof(rt_object) <= 64);
    rt_scene_destroy(s);
}

/* The merge compares coefficients as doubles: -0 == +0, any nonzero
 * fresnel is the same switch, and a one-ulp change in any of the 20
 * coefficients is another material (the words the hash reads).  Each
 * material twice, so every one merges with its copy; 42 of them grow the
 * set past its first size. */
static void scene_commit_merges_by_coefficient(void **state)
{
    enum { KINDS = 42 };
    static const size_t coefficient[20] = {
        offsetof(rt_material, ambient.r), offsetof(rt_material, ambient.g),
        offsetof(rt_material, ambient.b), offsetof(rt_material, diffuse.r),
        offsetof(rt_material, diffuse.g), offsetof(rt_material, diffuse.b),
        offsetof(rt_material, specular.r), offsetof(rt_material, specular.g),
        offsetof(rt_material, specular.b), offsetof(rt_material, emissive.r),
        offsetof(rt_material, emissive.g), offsetof(rt_material, emissive.b),
        offsetof(rt_material, shininess), offsetof(rt_material, reflectivity.r),
        offsetof(rt_material, reflectivity.g), offsetof(rt_material, reflectivity.b),
        offsetof(rt_material, transparency.r), offsetof(rt_material, transparency.g),
        offsetof(rt_material, transparency.b), offsetof(rt_material, ior)};
    rt_scene *s = NULL;
    rt_object *o[2 * KINDS];
    rt_material m[KINDS];
    double *c;
    int i, j;
    (void)state;
    for (i = 0; i < KINDS; i++) {
        rt_material_init(&m[i]);
        m[i].specular = rt_color_make(0.25, 0.25, 0.25);
    }
    /* 0..19: one coefficient one ulp up, in memory order */
    for (i = 0; i < 20; i++) {
        c = (double *)(void *)((unsigned char *)&m[i] + coefficient[i]);
        *c = nextafter(*c, 2.0);
    }
    m[20].fresnel = 1;
    m[21].specular.g = 0.5;
    for (i = 22; i < KINDS - 1; i++)     /* (the last: the base itself) */
        m[i].diffuse.b = 0.01 * i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < 2 * KINDS; i++) {
        rt_material mi = m[i % KINDS];
        if (i >= KINDS) {
            /* the copy: -0 for every +0, another nonzero fresnel */
            for (j = 0; j < 20; j++) {
                c = (double *)(void *)((unsigned char *)&mi + coefficient[j]);
                if (*c == 0)
                    *c = -0.0;
            }
            if (mi.fresnel)
                mi.fresnel = 7;
        }
        o[i] = sphere_at(3.0 * i, 0, 0, 1);
        assert_int_equal(rt_object_set_material(o[i], &mi), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o[i]), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    for (i = 0; i < KINDS; i++) {
        assert_ptr_equal(o[i]->mat, o[i + KINDS]->mat);
        assert_int_equal(o[i]->mat->refs, 2);
        for (j = 0; j < i; j++)
            assert_true(o[i]->mat != o[j]->mat);
    }
    rt_scene_destroy(s);
}

/* many spheres on a jittered grid, built with `threads` */
static rt_scene *sphere_field(int threads)
{
    rt_scene *s = NULL;
    unsigned long long seed = 12345;
    int i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_set_build_threads(s, threads), RT_OK);
    for (i = 0; i < 40000; i++) {
        double j[3];
        int k;
        for (k = 0; k < 3; k++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            j[k] = (double)(seed >> 11) / 9007199254740992.0;
        }
        assert_int_equal(rt_scene_add_object(s, sphere_at(i % 40 + j[0], (i / 40) % 40 + j[1],
                                                          i / 1600 + j[2], 0.3)), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void scene_build_threads_give_the_same_answers(void **state)
{
    rt_scene *one = sphere_field(1), *all = sphere_field(0), *two = sphere_field(2);
    int i, hits = 0;
    (void)state;
    for (i = 0; i < 2000; i++) {
        rt_ray r = rt_ray_make(rt_vec3_make(-5, 20, -5),
                               rt_vec3_make(1 + (i % 7) * 0.5, 0.013 * (i % 31) - 0.2,
                                            1 + (i / 7) * 0.01));
        rt_hitinfo a, b, c;
        int fa, fb, fc;
        assert_int_equal(rt_scene_closest_hit(one, &r, &a, &fa), RT_OK);
        assert_int_equal(rt_scene_closest_hit(all, &r, &b, &fb), RT_OK);
        assert_int_equal(rt_scene_closest_hit(two, &r, &c, &fc), RT_OK);
        assert_int_equal(fa, fb);
        assert_int_equal(fa, fc);
        if (fa) {
            assert_true(a.t == b.t && a.t == c.t);
            assert_true(a.normal.x == b.normal.x && a.normal.y == b.normal.y &&
                        a.normal.z == b.normal.z);
            assert_true(a.normal.x == c.normal.x && a.normal.y == c.normal.y &&
                        a.normal.z == c.normal.z);
            hits++;
        }
    }
    assert_true(hits > 1000);
    rt_scene_destroy(one);
    rt_scene_destroy(all);
    rt_scene_destroy(two);
}

static void scene_build_threads_are_checked(void **state)
{
    rt_scene *s = scene_of_two_spheres();
    rt_scene *t = NULL;
    (void)state;
    assert_int_equal(rt_scene_set_build_threads(s, 2), RT_ERR_SCENE_COMMITTED);
    assert_int_equal(rt_scene_set_build_threads(NULL, 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_create(&t), RT_OK);
    assert_int_equal(rt_scene_set_build_threads(t, -1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_set_build_threads(t, RT_MAX_THREADS + 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_set_build_threads(t, RT_MAX_THREADS), RT_OK);
    rt_scene_destroy(t);
    rt_scene_destroy(s);
}

static uint64_t plane_rng = 7;
static double plane_uniform(double lo, double hi)
{
    plane_rng = plane_rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * ((double)(plane_rng >> 11) / 9007199254740992.0);
}

/* A loose plane's feeler and closest-hit tests decide from the generic z
 * components first (plane_may_hit in scene.c): the verdicts and times must
 * be those of the whole generic ray and rt__plane_time, over rotated and
 * similarity planes, CTMs that shrink by 1e-300 (the generic x and y then
 * overflow, which rt__plane_time refuses), rays parallel to the plane,
 * starting on it, and non-finite ones. */
static void loose_plane_tests_match_the_whole_generic_ray(void **state)
{
    int k, hits = 0, feelers_blocked = 0, refused = 0;
    (void)state;
    for (k = 0; k < 4000; k++) {
        rt_scene *s = NULL;
        rt_object *p = NULL;
        rt_mat4 m;
        rt__trace tr;
        int j;
        double scale = k % 7 == 3 ? 1e-300 : plane_uniform(0.01, 10);
        if (k % 2 == 0) {
            rt_mat4 r = rt_mat4_rotate(rt_vec3_make(plane_uniform(-1, 1), plane_uniform(-1, 1),
                                                    plane_uniform(-1, 1)), plane_uniform(0, 3));
            rt_mat4 t = rt_mat4_translate(rt_vec3_make(plane_uniform(-5, 5), plane_uniform(-5, 5),
                                                       plane_uniform(-5, 5)));
            rt_mat4 sc = rt_mat4_scale(rt_vec3_make(scale, scale * 2, scale));
            rt_mat4 tr_ = rt_mat4_mul(&t, &r);
            m = rt_mat4_mul(&tr_, &sc);
        } else {
            rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 0, k % 4 == 1 ? 0 : plane_uniform(-5, 5)));
            rt_mat4 sc = rt_mat4_scale(rt_vec3_make(scale, scale, scale));
            m = rt_mat4_mul(&t, &sc);
        }
        assert_int_equal(rt_scene_create(&s), RT_OK);
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
        assert_int_equal(rt_scene_commit(s), RT_OK);
        rt__trace_init(&tr);
        for (j = 0; j < 8; j++) {
            rt_vec3 q = rt_vec3_make(plane_uniform(-9, 9), plane_uniform(-9, 9), plane_uniform(-9, 9));
            rt_vec3 d = rt_vec3_make(plane_uniform(-9, 9), plane_uniform(-9, 9), plane_uniform(-9, 9));
            rt_ray ray, g;
            rt__closest c;
            rt_color keep = rt_color_make(1, 1, 1);
            double t, tmax = j % 3 == 0 ? INFINITY : plane_uniform(0, 20);
            int want, got;
            if (j == 1)
                d.z = 0;                                  /* parallel in a similarity */
            if (j == 2 && k % 2 == 1)
                q.z = m.m[2][3];                          /* on the plane */
            if (j == 3 && k % 5 == 0)
                d.x = k % 10 == 0 ? INFINITY : NAN;
            if (j == 4)                                   /* huge: x, y overflow */
                q = rt_vec3_make(1e300, -1e300, q.z);
            if (j >= 5) {       /* ending on the plane: t within rounding of 1 */
                rt_vec3 e = rt_mat4_transform_point(&m, rt_vec3_make(plane_uniform(-2, 2),
                                                                     plane_uniform(-2, 2), 0));
                d = rt_vec3_sub(e, q);
                d = rt_vec3_scale(d, 1 + floor(plane_uniform(-4, 5)) * DBL_EPSILON);
                tmax = 1;
            }
            ray = rt_ray_make(q, d);
            g = rt__object_generic_ray(p, &ray);
            want = rt__plane_time(&g, &t);
            refused += !want && isfinite(-g.start.z / g.dir.z) && -g.start.z / g.dir.z > 0;
            /* the feeler: blocked when 0 < t < 1 (an opaque scene) */
            got = rt__shadow_test(s, p, &ray, &tr, &keep);
            assert_int_equal(got, want && t < 1);
            feelers_blocked += got;
            /* the closest hit below tmax */
            c.hit.t = tmax;
            c.object = NULL;
            c.is_boolean = 0;
            rt__closest_test(p, &ray, &tr, &c);
            if (want && t < tmax) {
                assert_ptr_equal(c.object, p);
                assert_true(memcmp(&c.hit.t, &t, sizeof t) == 0);
                hits++;
            } else {
                assert_null(c.object);
            }
        }
        rt__trace_release(&tr);
        rt_scene_destroy(s);
    }
    /* hits, blocked feelers and z-only times that rt__plane_time refuses
     * (non-finite or overflowing x, y) all occurred (11 406, 5784 and 327
     * when written) */
    assert_true(hits > 5000);
    assert_true(feelers_blocked > 2500);
    assert_true(refused > 150);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(scene_closest_hit_picks_the_nearest_object),
        cmocka_unit_test(scene_shadow_feeler_blocked_by_object_between),
        cmocka_unit_test(scene_shadow_feeler_not_blocked_when_path_is_clear),
        cmocka_unit_test(scene_blocker_beyond_the_light_does_not_shadow),
        cmocka_unit_test(scene_must_be_committed_before_tracing),
        cmocka_unit_test(scene_committed_scene_and_objects_are_frozen),
        cmocka_unit_test(scene_bad_lights_and_colours_are_refused),
        cmocka_unit_test(scene_commit_shares_equal_materials),
        cmocka_unit_test(scene_commit_merges_by_coefficient),
        cmocka_unit_test(scene_build_threads_give_the_same_answers),
        cmocka_unit_test(scene_build_threads_are_checked),
        cmocka_unit_test(loose_plane_tests_match_the_whole_generic_ray),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
