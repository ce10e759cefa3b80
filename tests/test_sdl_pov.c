/* rt vs POV-Ray 3.7 on the reference scenes in ../shared/scenes: object
 * silhouettes (the flat _ids variants) and shaded images.  Skipped with a
 * message when povray or the scenes are absent.  RT_SDL_COMPARE_SIZE=WxH
 * (default 160x90) changes the resolution, e.g. 640x360 for the report. */
#include <stdio.h>
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "rt/sdl.h"
#include "rt/image.h"

#define SCENES RT_TEST_DATA_DIR "/../../../shared/scenes"

static int W = 160, H = 90;

static int have(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f) fclose(f);
    return f != NULL;
}

static int setup(void **state)
{
    const char *s = getenv("RT_SDL_COMPARE_SIZE");
    (void)state;
    if (s != NULL && sscanf(s, "%dx%d", &W, &H) != 2) {
        W = 160;
        H = 90;
    }
    return 0;
}

/* rt's 8-bit linear image (File_Gamma=1.0) of the scene, malloc'd. */
static unsigned char *render_rt(const char *scene)
{
    rt_sdl_options o;
    rt_sdl_scene s;
    rt_sdl_error e;
    rt_render_options ro;
    float *rgb = malloc((size_t)W * H * 3 * sizeof *rgb);
    unsigned char *b = malloc((size_t)W * H * 3);
    const char *dirs[] = {SCENES};
    assert_non_null(rgb);
    assert_non_null(b);
    rt_sdl_options_init(&o);
    o.image_width = W;
    o.image_height = H;
    o.include_dirs = dirs;
    o.include_dir_count = 1;
    if (rt_sdl_load_file(scene, &o, &s, &e) != RT_OK)
        fail_msg("%s", e.message);
    assert_int_equal(rt_scene_commit(s.scene), RT_OK);
    rt_render_options_init(&ro, W, H);
    assert_int_equal(rt_render(s.scene, &s.camera, &ro, rgb), RT_OK);
    assert_int_equal(rt_image_to_bytes(rgb, W, H, RT_TRANSFER_LINEAR, b), RT_OK);
    rt_sdl_scene_release(&s);
    free(rgb);
    return b;
}

/* POV-Ray's image: +W +H -A +FP File_Gamma=1.0 -D, read back as bytes. */
static unsigned char *render_pov(const char *name, const char *scene)
{
    char out[512], cmd[2048];
    float *rgb = NULL;
    int w = 0, h = 0;
    size_t i;
    unsigned char *b;
    snprintf(out, sizeof out, "%s/pov_%s_%dx%d.ppm", RT_TEST_TMP_DIR, name, W, H);
    snprintf(cmd, sizeof cmd, "povray +W%d +H%d -A +FP File_Gamma=1.0 -D +L%s +O%s %s "
             ">/dev/null 2>&1", W, H, SCENES, out, scene);
    if (system(cmd) != 0)
        fail_msg("povray failed: %s", cmd);
    assert_int_equal(rt_image_read(out, &rgb, &w, &h), RT_OK);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    b = malloc((size_t)W * H * 3);
    assert_non_null(b);
    for (i = 0; i < (size_t)W * H * 3; i++)
        b[i] = (unsigned char)(rgb[i] * 255.0f + 0.5f);
    free(rgb);
    return b;
}

static int skip_without_povray(const char *scene)
{
    if (!have(scene)) {
        print_message("skipped: reference scene %s not found\n", scene);
        return 1;
    }
    if (system("command -v povray >/dev/null 2>&1") != 0) {
        print_message("skipped: povray is not installed (apt-get install povray); "
                      "the rt/POV-Ray comparison needs it\n");
        return 1;
    }
    return 0;
}

static void compare(const char *name, int ids)
{
    char scene[512];
    unsigned char *a, *b;
    size_t n = (size_t)W * H, k, same = 0;
    double mad[3] = {0, 0, 0}, mse = 0, psnr;
    snprintf(scene, sizeof scene, "%s/%s.pov", SCENES, name);
    if (skip_without_povray(scene)) {
        skip();
        return;
    }
    a = render_rt(scene);
    b = render_pov(name, scene);
    for (k = 0; k < n; k++) {
        int c;
        if (!memcmp(a + 3 * k, b + 3 * k, 3))
            same++;
        for (c = 0; c < 3; c++) {
            double d = (double)a[3 * k + c] - b[3 * k + c];
            mad[c] += fabs(d);
            mse += d * d;
        }
    }
    mse /= 3.0 * n;
    psnr = mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : 999;
    print_message("%-12s %dx%d: identical pixels %.3f%%, MAD r/g/b %.4f %.4f %.4f, PSNR %.2f dB\n",
                  name, W, H, 100.0 * same / n, mad[0] / n, mad[1] / n, mad[2] / n, psnr);
    free(a);
    free(b);
    if (ids) {
        assert_true(same * 1000 >= n * 995);   /* >= 99.5% identical object ids */
    } else {
        assert_true(psnr >= 40);
        assert_true(mad[0] / n <= 1 && mad[1] / n <= 1 && mad[2] / n <= 1);
    }
}

static void seed_ids_silhouettes(void **s) { (void)s; compare("seed_ids", 1); }
static void csg_ids_silhouettes(void **s) { (void)s; compare("csg_ids", 1); }
static void seed_shaded(void **s) { (void)s; compare("seed", 0); }
static void csg_shaded(void **s) { (void)s; compare("csg", 0); }
static void spheres_100_shaded(void **s) { (void)s; compare("spheres_100", 0); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(seed_ids_silhouettes),
        cmocka_unit_test(csg_ids_silhouettes),
        cmocka_unit_test(seed_shaded),
        cmocka_unit_test(csg_shaded),
        cmocka_unit_test(spheres_100_shaded),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
