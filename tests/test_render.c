/* rt_render: blocks, regions, argument checks. */
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "rt/render.h"

static rt_scene *one_sphere(void)
{
    rt_scene *s = NULL;
    rt_object *o = NULL;
    rt_light l = {{3, 4, 5}, {1, 1, 1}};
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.2, 0.3, 0.4)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static rt_camera cam_for(int w, int h)
{
    rt_camera cam;
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(0, 0, 4), rt_vec3_make(0, 0, 0),
                                       rt_vec3_make(0, 1, 0), 40, (double)w / h), RT_OK);
    return cam;
}

static void render_fills_whole_blocks_with_one_colour(void **state)
{
    enum { W = 37, H = 23, B = 4 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float *img = calloc(W * H * 3, sizeof *img);
    int x, y, c, distinct = 0;
    (void)state;
    rt_render_options_init(&o, W, H);
    o.block_size = B;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            for (c = 0; c < 3; c++) {
                /* every pixel equals its block's top-left pixel */
                int bx = x / B * B, by = y / B * B;
                assert_true(img[(y * W + x) * 3 + c] == img[(by * W + bx) * 3 + c]);
            }
    for (y = B; y < H; y += B)
        if (img[(y * W + W / 2) * 3] != img[((y - B) * W + W / 2) * 3])
            distinct++;
    assert_true(distinct > 0);     /* not a flat image */
    free(img);
    rt_scene_destroy(s);
}

static void render_block_one_samples_every_pixel_centre(void **state)
{
    enum { W = 16, H = 12 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float img[W * H * 3];
    int x, y;
    (void)state;
    rt_render_options_init(&o, W, H);
    assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            rt_ray r = rt_camera_pixel_ray(&cam, W, H, y, x);
            rt_color c;
            assert_int_equal(rt_shade(s, &r, &c), RT_OK);
            assert_true(img[(y * W + x) * 3 + 1] == (float)c.g);
        }
    rt_scene_destroy(s);
}

/* A scene big enough for the packets (camera-ray packets, their vector leaf
 * loops and packet shading; feeler packets without light buffers, or light
 * buffers with few objects): n similarity spheres (every fourth of glass,
 * every fifth a mirror) over a tilted floor, `lights` lights. */
static rt_scene *packet_scene(int n, int lights)
{
    rt_scene *s = NULL;
    rt_material glass, mirror, matte;
    uint64_t r = 12345;
    int i;
    rt_material_init(&glass);
    glass.transparency = rt_color_make(0.8, 0.9, 0.7);
    glass.ior = 1.5;
    rt_material_init(&mirror);
    mirror.reflectivity = rt_color_make(0.5, 0.5, 0.5);
    rt_material_init(&matte);
    matte.specular = rt_color_make(0.5, 0.5, 0.5);
    matte.shininess = 30;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < n; i++) {
        rt_object *o = NULL;
        double u[4], k;
        rt_mat4 t, sc, m;
        int a;
        for (a = 0; a < 4; a++) {
            r = r * 6364136223846793005ULL + 1442695040888963407ULL;
            u[a] = (double)(r >> 11) / 9007199254740992.0;
        }
        k = 0.05 + 0.4 * u[3];
        t = rt_mat4_translate(rt_vec3_make(8 * u[0] - 4, 6 * u[1] - 3, -6 * u[2]));
        sc = rt_mat4_scale(rt_vec3_make(k, k, k));
        m = rt_mat4_mul(&t, &sc);
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
        assert_int_equal(rt_object_set_material(o, i % 4 == 0 ? &glass : i % 5 == 0 ? &mirror
                                                                            : &matte), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    {
        rt_object *p = NULL;
        rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -7));
        rt_mat4 tilt = rt_mat4_rotate(rt_vec3_make(1, 0, 0), 0.3), m = rt_mat4_mul(&tilt, &down);
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    }
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.1, 0.2, 0.3)), RT_OK);
    for (i = 0; i < lights; i++) {
        rt_light l = {{-5 + 10.0 * i, 6, 8}, {0.7, 0.8, 0.9}};
        assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

/* The render traces camera rays in packets and shades them together; every
 * pixel must be what rt_shade gives its ray alone, bit for bit (as float). */
static void render_of_packet_scenes_equals_rt_shade_per_pixel(void **state)
{
    enum { W = 97, H = 61 };
    static const int sizes[][2] = { { 400, 2 }, { 40, 2 }, { 400, 0 } };
    float *img = malloc(W * H * 3 * sizeof *img);
    int k, block;
    (void)state;
    assert_non_null(img);
    for (k = 0; k < 3; k++) {
        rt_scene *s = packet_scene(sizes[k][0], sizes[k][1]);
        rt_camera cam;
        assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(0.3, 0.2, 9), rt_vec3_make(0, 0, -3),
                                           rt_vec3_make(0, 1, 0), 50, (double)W / H), RT_OK);
        for (block = 1; block <= 3; block += 2) {
            rt_render_options o;
            long lit = 0;
            int x, y;
            rt_render_options_init(&o, W, H);
            o.block_size = block;
            assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
            for (y = 0; y < H; y += block)
                for (x = 0; x < W; x += block) {
                    /* the block's ray goes through its centre */
                    double cx = x + 0.5 * block, cy = y + 0.5 * block;
                    rt_ray r = rt_camera_ray(&cam, W, H, cx, cy);
                    rt_color c;
                    const float *p = &img[(y * W + x) * 3];
                    assert_int_equal(rt_shade(s, &r, &c), RT_OK);
                    if (p[0] != (float)c.r || p[1] != (float)c.g || p[2] != (float)c.b)
                        fail_msg("scene %d block %d pixel (%d, %d): (%.9g %.9g %.9g), rt_shade "
                                 "(%.9g %.9g %.9g)", k, block, x, y, p[0], p[1], p[2], c.r, c.g,
                                 c.b);
                    lit += c.r != 0.1 || c.g != 0.2 || c.b != 0.3;   /* not the background */
                }
            assert_true(lit > W * H / (4 * block * block));   /* objects in view */
        }
        rt_scene_destroy(s);
    }
    free(img);
}

static void render_regions_compose_to_the_whole_image(void **state)
{
    enum { W = 41, H = 29 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float *whole = calloc(W * H * 3, sizeof *whole), *parts = calloc(W * H * 3, sizeof *parts);
    int b, x;
    (void)state;
    for (b = 1; b <= 5; b += 2) {
        rt_render_options_init(&o, W, H);
        o.block_size = b;
        assert_int_equal(rt_render(s, &cam, &o, whole), RT_OK);
        /* four uneven tiles whose edges cut through blocks */
        for (x = 0; x < 4; x++) {
            static const int xs[] = {0, 7, 20, 33, 41}, ys[] = {0, 11, 29};
            int yb;
            for (yb = 0; yb < 2; yb++) {
                o.x0 = xs[x]; o.x1 = xs[x + 1];
                o.y0 = ys[yb]; o.y1 = ys[yb + 1];
                assert_int_equal(rt_render(s, &cam, &o, parts), RT_OK);
            }
        }
        assert_true(memcmp(whole, parts, sizeof(float) * W * H * 3) == 0);
    }
    free(whole);
    free(parts);
    rt_scene_destroy(s);
}

/* region_only: each part in a buffer of its own size, rows of x1 − x0
 * pixels, is the same pixels as the whole render; nothing is written past
 * the part's own buffer. */
static void render_region_only_fills_a_buffer_of_the_region(void **state)
{
    enum { W = 41, H = 29 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float *whole = calloc(W * H * 3, sizeof *whole);
    int b, x, yb;
    (void)state;
    for (b = 1; b <= 5; b += 2) {
        static const int xs[] = {0, 7, 20, 33, 41}, ys[] = {0, 11, 29};
        rt_render_options_init(&o, W, H);
        o.block_size = b;
        o.threads = 2;
        assert_int_equal(rt_render(s, &cam, &o, whole), RT_OK);
        for (x = 0; x < 4; x++)
            for (yb = 0; yb < 2; yb++) {
                int w = xs[x + 1] - xs[x], h = ys[yb + 1] - ys[yb], r, guard = 9;
                float *part = malloc(sizeof(float) * ((size_t)w * h * 3 + guard));
                int k;
                for (k = 0; k < guard; k++)
                    part[w * h * 3 + k] = -7.0f;
                o.x0 = xs[x]; o.x1 = xs[x + 1];
                o.y0 = ys[yb]; o.y1 = ys[yb + 1];
                o.region_only = 1;
                assert_int_equal(rt_render(s, &cam, &o, part), RT_OK);
                for (r = 0; r < h; r++)
                    assert_true(memcmp(part + (size_t)r * w * 3,
                                       whole + ((size_t)(ys[yb] + r) * W + xs[x]) * 3,
                                       sizeof(float) * w * 3) == 0);
                for (k = 0; k < guard; k++)
                    assert_true(part[w * h * 3 + k] == -7.0f);
                free(part);
            }
    }
    free(whole);
    rt_scene_destroy(s);
}

static void render_region_leaves_other_pixels_untouched(void **state)
{
    enum { W = 10, H = 10 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float img[W * H * 3];
    int i;
    (void)state;
    for (i = 0; i < W * H * 3; i++)
        img[i] = -1;
    rt_render_options_init(&o, W, H);
    o.x0 = 2; o.x1 = 5; o.y0 = 3; o.y1 = 4;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
    for (i = 0; i < W * H; i++) {
        int x = i % W, y = i / W, inside = x >= 2 && x < 5 && y == 3;
        assert_true((img[3 * i] == -1) == !inside);
    }
    rt_scene_destroy(s);
}

static void render_bad_arguments_are_refused_and_buffer_untouched(void **state)
{
    enum { W = 8, H = 8 };
    rt_scene *s = one_sphere(), *raw = NULL;
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float img[W * H * 3];
    int i;
    (void)state;
    for (i = 0; i < W * H * 3; i++)
        img[i] = -1;
    rt_render_options_init(&o, W, H);
    o.block_size = 0;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    o.block_size = 9;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    rt_render_options_init(&o, W, H);
    o.x1 = 9;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    rt_render_options_init(&o, W, H);
    o.y0 = o.y1 = 3;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    rt_render_options_init(&o, 0, H);
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    rt_render_options_init(&o, 1 << 15, 1 << 14);
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_IMAGE_TOO_LARGE);
    rt_render_options_init(&o, W, H);
    assert_int_equal(rt_render(s, &cam, &o, NULL), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_scene_create(&raw), RT_OK);
    assert_int_equal(rt_render(raw, &cam, &o, img), RT_ERR_SCENE_NOT_COMMITTED);
    for (i = 0; i < W * H * 3; i++)
        assert_true(img[i] == -1);
    rt_scene_destroy(raw);
    rt_scene_destroy(s);
}

static int count_calls(const rt_progress_args *a)
{
    int *calls = a->user;
    (*calls)++;
    assert_true(a->fraction >= 0 && a->fraction <= 1);
    return 0;
}

static int stop_at_once(const rt_progress_args *a)
{
    (void)a;
    return 1;
}

static void render_threads_give_the_same_image(void **state)
{
    enum { W = 53, H = 31 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float *one = calloc(W * H * 3, sizeof *one), *many = calloc(W * H * 3, sizeof *many);
    int t;
    (void)state;
    rt_render_options_init(&o, W, H);
    o.block_size = 3;
    assert_int_equal(rt_render(s, &cam, &o, one), RT_OK);
    for (t = 0; t <= 4; t++) {
        memset(many, 0, sizeof(float) * W * H * 3);
        o.threads = t;
        o.tile_size = 5 + t;
        assert_int_equal(rt_render(s, &cam, &o, many), RT_OK);
        assert_true(memcmp(one, many, sizeof(float) * W * H * 3) == 0);
    }
    free(one);
    free(many);
    rt_scene_destroy(s);
}

static void render_reports_progress_and_counts_rays(void **state)
{
    enum { W = 40, H = 30 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    rt_render_stats stats;
    float img[W * H * 3];
    int calls = 0;
    (void)state;
    memset(&stats, 0, sizeof stats);
    rt_render_options_init(&o, W, H);
    o.progress = count_calls;
    o.progress_user = &calls;
    o.stats = &stats;
    o.block_size = 2;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
    assert_true(calls >= 1);              /* at least the final 100 % call */
    assert_int_equal(stats.primary_rays, (W / 2) * (H / 2));
    /* the BVH's box rejects most rays before the sphere is tested */
    assert_true(stats.shape_tests[RT_SHAPE_SPHERE] > 0);
    assert_true(stats.shape_tests[RT_SHAPE_SPHERE] <= stats.primary_rays + stats.shadow_rays);
    assert_true(stats.shadow_rays > 0 && stats.shadow_rays < stats.primary_rays);
    assert_int_equal(stats.reflected_rays + stats.refracted_rays, 0);
    rt_scene_destroy(s);
}

static void render_cancelled_by_progress_keeps_finished_tiles(void **state)
{
    enum { W = 64, H = 64 };
    rt_scene *s = one_sphere();
    rt_camera cam = cam_for(W, H);
    rt_render_options o;
    float *img = malloc(sizeof(float) * W * H * 3);
    int i, written = 0;
    (void)state;
    for (i = 0; i < W * H * 3; i++)
        img[i] = -1;
    rt_render_options_init(&o, W, H);
    o.tile_size = 16;
    o.progress = stop_at_once;
    /* one thread: the first finished tile is reported, the callback stops
     * the render, and exactly that tile is in the buffer */
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_CANCELLED);
    for (i = 0; i < W * H; i++)
        written += img[3 * i] != -1;
    assert_int_equal(written, 16 * 16);
    for (i = 0; i < 16 * 16; i++)
        assert_true(img[3 * ((i / 16) * W + i % 16)] != -1);   /* the top-left tile */
    o.threads = -1;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    o.threads = 1;
    o.tile_size = 0;
    assert_int_equal(rt_render(s, &cam, &o, img), RT_ERR_INVALID_ARGUMENT);
    free(img);
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(render_fills_whole_blocks_with_one_colour),
        cmocka_unit_test(render_block_one_samples_every_pixel_centre),
        cmocka_unit_test(render_of_packet_scenes_equals_rt_shade_per_pixel),
        cmocka_unit_test(render_regions_compose_to_the_whole_image),
        cmocka_unit_test(render_region_leaves_other_pixels_untouched),
        cmocka_unit_test(render_region_only_fills_a_buffer_of_the_region),
        cmocka_unit_test(render_bad_arguments_are_refused_and_buffer_untouched),
        cmocka_unit_test(render_threads_give_the_same_image),
        cmocka_unit_test(render_reports_progress_and_counts_rays),
        cmocka_unit_test(render_cancelled_by_progress_keeps_finished_tiles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
