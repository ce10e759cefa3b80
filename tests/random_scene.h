/* Random objects of every shape (and a few booleans) under random CTMs, for
 * the suites that compare two ways of finding the same hits. */
#ifndef RT_TESTS_RANDOM_SCENE_H
#define RT_TESTS_RANDOM_SCENE_H
#include "test_util.h"
#include "rt/rt.h"

static uint64_t rng = 99;
static double uniform(double lo, double hi)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * ((double)(rng >> 11) / 9007199254740992.0);
}

/* a random object among all shapes (and a few booleans), randomly placed */
static rt_object *random_object(int k)
{
    rt_object *o = NULL, *a = NULL, *b = NULL;
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)));
    rt_mat4 r = rt_mat4_rotate(rt_vec3_make(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), uniform(0, 3));
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(uniform(0.1, 1), uniform(0.1, 1), uniform(0.1, 1)));
    rt_mat4 tr = rt_mat4_mul(&t, &r), m = rt_mat4_mul(&tr, &s);
    switch (k % 8) {
    case 0: assert_int_equal(rt_object_create_sphere(&o), RT_OK); break;
    case 1: assert_int_equal(rt_object_create_cube(&o), RT_OK); break;
    case 2: assert_int_equal(rt_object_create_tapered_cylinder(uniform(0, 1), 0, &o), RT_OK); break;
    case 3: assert_int_equal(rt_object_create_torus(uniform(0.05, 0.5), &o), RT_OK); break;
    case 4: assert_int_equal(rt_object_create_square(&o), RT_OK); break;
    case 5: assert_int_equal(rt_object_create_disk(&o), RT_OK); break;
    case 6: assert_int_equal(rt_object_create_tapered_cylinder(1, RT_CYL_OPEN_CAP, &o), RT_OK); break;
    default: {
        rt_mat4 off = rt_mat4_translate(rt_vec3_make(0.5, 0, 0));
        assert_int_equal(rt_object_create_sphere(&a), RT_OK);
        assert_int_equal(rt_object_create_cube(&b), RT_OK);
        assert_int_equal(rt_object_set_transform(b, &off), RT_OK);
        assert_int_equal(rt_object_create_csg((rt_csg_op)(k % 3), a, b, &o), RT_OK);
    }
    }
    assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
    return o;
}

/* Adds n random objects to s, every third of coloured glass (so feelers
 * filter light through them), and with `floor` an unbounded plane below
 * them (tested outside the BVH). */
static inline void add_random_glass_objects(rt_scene *s, int n, int floor)
{
    rt_material glass;
    int i;
    rt_material_init(&glass);
    glass.transparency = rt_color_make(0.9, 0.7, 0.5);
    for (i = 0; i < n; i++) {
        rt_object *o = random_object(i);
        if (i % 3 == 0)
            assert_int_equal(rt_object_set_material(o, &glass), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    if (floor) {
        rt_object *p = NULL;
        rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -30));
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, &down), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    }
}

#endif
