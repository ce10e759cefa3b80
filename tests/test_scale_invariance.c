/* The seed scene at scene scales 1e-4, 1 and 1e6 gives the same image: no
 * tolerance in rt depends on the units of the scene. */
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "rt/image.h"

enum { W = 160, H = 90 };

static rt_object *placed(rt_object *o, const char *material, rt_mat4 m, double k)
{
    rt_material mat;
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(k, k, k)), sm = rt_mat4_mul(&s, &m);
    if (material) {
        assert_int_equal(rt_material_lookup(material, &mat), RT_OK);
    } else {
        rt_material_init(&mat);
        mat.ambient = rt_color_make(0.06, 0.06, 0.06);
        mat.diffuse = rt_color_make(0.42, 0.42, 0.42);
    }
    assert_int_equal(rt_object_set_material(o, &mat), RT_OK);
    assert_int_equal(rt_object_set_transform(o, &sm), RT_OK);
    return o;
}

/* the seed scene (examples/seed_scene.c) with every length times k, plus a
 * torus and a box for the shapes with more delicate roots */
static void render_seed(double k, unsigned char *bytes)
{
    rt_scene *s = NULL;
    rt_object *o;
    rt_camera cam;
    rt_render_options opt;
    float *rgb = malloc(sizeof(float) * W * H * 3);
    rt_light warm = {{-10 * k, 15 * k, 10 * k}, {1.00, 0.85, 0.70}};
    rt_light cool = {{12 * k, 10 * k, 6 * k}, {0.40, 0.55, 1.00}};
    rt_mat4 floor = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -1.5707963267948966);
    rt_mat4 t1 = rt_mat4_translate(rt_vec3_make(-3, 1, 0)), t2 = rt_mat4_translate(rt_vec3_make(0, 1, -1));
    rt_mat4 t3 = rt_mat4_translate(rt_vec3_make(3, 1, 0));
    rt_mat4 tt = rt_mat4_translate(rt_vec3_make(-1.5, 0.4, 2)), tr = rt_mat4_rotate(rt_vec3_make(1, 0, 0), 1.2);
    rt_mat4 tor = rt_mat4_mul(&tt, &tr);
    rt_mat4 bt = rt_mat4_translate(rt_vec3_make(1.8, 0.5, 2.2)), bs = rt_mat4_scale(rt_vec3_make(0.5, 0.5, 0.5));
    rt_mat4 box = rt_mat4_mul(&bt, &bs);
    assert_non_null(rgb);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_plane(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, NULL, floor, k)), RT_OK);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, "copper", t1, k)), RT_OK);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, "brass", t2, k)), RT_OK);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, "polished silver", t3, k)), RT_OK);
    assert_int_equal(rt_object_create_torus(0.3, &o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, "ruby", tor, k)), RT_OK);
    assert_int_equal(rt_object_create_cube(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, placed(o, "pewter", box, k)), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &warm), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &cool), RT_OK);
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(1, 1, 1)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(0, 4 * k, 12 * k), rt_vec3_make(0, k, 0),
                                       rt_vec3_make(0, 1, 0), 35, (double)W / H), RT_OK);
    rt_render_options_init(&opt, W, H);
    assert_int_equal(rt_render(s, &cam, &opt, rgb), RT_OK);
    assert_int_equal(rt_image_to_bytes(rgb, W, H, RT_TRANSFER_LINEAR, bytes), RT_OK);
    free(rgb);
    rt_scene_destroy(s);
}

static void seed_scene_is_the_same_at_every_scale(void **state)
{
    static unsigned char ref[W * H * 3], img[W * H * 3];
    static const double scales[] = {1e-4, 1e6};
    size_t i, s;
    (void)state;
    render_seed(1, ref);
    for (s = 0; s < 2; s++) {
        int worst = 0, differing = 0;
        render_seed(scales[s], img);
        for (i = 0; i < sizeof img; i++) {
            int d = abs((int)img[i] - (int)ref[i]);
            if (d > worst) worst = d;
            differing += d > 0;
        }
        print_message("scale %g: max difference %d/255, %d of %d bytes differ\n",
                      scales[s], worst, differing, (int)sizeof img);
        assert_true(worst <= 1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(seed_scene_is_the_same_at_every_scale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
