/* Allocation failure while loading a scene file (rt/sdl.h): every
 * allocation that goes through the rt allocator during a load, commit and
 * render is refused in turn; each run must return RT_ERR_OUT_OF_MEMORY,
 * leave *out zeroed and leak nothing, and a clean run afterwards must give
 * the same image. */
#include <stdlib.h>
#include "test_util.h"
#include "fail_alloc.h"
#include "rt/rt.h"
#include "rt/sdl.h"

static fail_alloc fa;

static const char scene_text[] =
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 ambient_light rgb 0.2 }\n"
    "#declare T = texture { pigment { rgb <1, 0.5, 0.2> } finish { specular 0.5 roughness 0.05 } }\n"
    "#macro Ball(P) sphere { P, 0.4 texture { T } } #end\n"
    "camera { location <0, 1, -8> look_at <0, 0, 0> angle 40 }\n"
    "light_source { <-4, 6, -5>, rgb 1 }\n"
    "light_source { <4, 6, -5>, rgb 0.5 }\n"
    "plane { y, -1 pigment { rgb 0.7 } finish { reflection 0.2 } }\n"
    "Ball(<-2, 0, 0>) Ball(<-1, 0, 0>) Ball(<0, 0, 0>) Ball(<1, 0, 0>) Ball(<2, 0, 0>)\n"
    "Ball(<-2, 1, 0>) Ball(<-1, 1, 0>) Ball(<0, 1, 0>) Ball(<1, 1, 0>) Ball(<2, 1, 0>)\n"
    "box { <-0.5, -1, 1>, <0.5, 0, 2> pigment { rgb <0.2, 0.8, 0.3> } }\n"
    "torus { 1, 0.2 translate <0, 2, 2> pigment { rgb 1 } }\n"
    "cone { <2, -1, 2>, 0.5, <2, 1, 2>, 0 pigment { rgb 1 } }\n"
    "difference { sphere { <-2, 0, 2>, 1 } cylinder { <-2, -2, 2>, <-2, 2, 2>, 0.5 }\n"
    "  pigment { rgbf <1, 1, 1, 0.7> } interior { ior 1.4 } }\n"
    "intersection { box { -1, 1 } sphere { 0, 1.3 } merge { sphere { x, 0.5 } sphere { -x, 0.5 } inverse }\n"
    "  translate <0, 0, 4> pigment { rgb <0.3, 0.3, 1> } }\n";

enum { W = 16, H = 12 };

/* Loads, commits and renders; returns the first error. */
static rt_status load_and_render(float *img)
{
    rt_sdl_scene out, zero;
    rt_sdl_error err;
    rt_render_options o;
    rt_status st;
    memset(&out, 0x5a, sizeof out);
    memset(&zero, 0, sizeof zero);
    st = rt_sdl_load_string(scene_text, "alloc.pov", NULL, &out, &err);
    if (st != RT_OK) {
        assert_memory_equal(&out, &zero, sizeof out);
        assert_int_equal(err.status, st);
        assert_true(err.message[0] != '\0');
        return st;
    }
    st = rt_scene_commit(out.scene);
    if (st == RT_OK) {
        rt_render_options_init(&o, W, H);
        st = rt_render(out.scene, &out.camera, &o, img);
    }
    rt_sdl_scene_release(&out);
    return st;
}

static void oom_walk_over_loading_a_scene_file(void **state)
{
    static float ref[W * H * 3], img[W * H * 3];
    long total, n;
    (void)state;
    fail_alloc_arm(&fa, 0);
    assert_int_equal(load_and_render(ref), RT_OK);
    total = fa.requests;
    assert_int_equal(fa.live, 0);
    assert_true(total > 20);
    for (n = 1; n <= total; n++) {
        rt_status st;
        fail_alloc_arm(&fa, n);
        st = load_and_render(img);
        if (st != RT_ERR_OUT_OF_MEMORY)
            fail_msg("refusing allocation %ld of %ld: status %s", n, total, rt_status_string(st));
        if (fa.live != 0)
            fail_msg("refusing allocation %ld of %ld: %ld blocks leaked", n, total, fa.live);
    }
    fail_alloc_arm(&fa, 0);
    assert_int_equal(load_and_render(img), RT_OK);
    assert_memory_equal(img, ref, sizeof img);
    print_message("%ld allocations walked\n", total);
}

static int install(void **state) { (void)state; return fail_alloc_install(&fa); }
static int uninstall(void **state) { (void)state; return fail_alloc_uninstall(&fa); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(oom_walk_over_loading_a_scene_file),
    };
    return cmocka_run_group_tests(tests, install, uninstall);
}
