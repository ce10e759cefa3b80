/* Thread safety and determinism: a committed scene is read-only and may be
 * traced by many threads at once; rt_render gives the same image, bit for
 * bit, for any thread count and tile size (tile order). */
#include <pthread.h>
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"

enum { W = 64, H = 48 };

/* A scene with every shape, reflection, refraction, filtered shadows and a
 * boolean chain deep enough to need heap scratch in each thread. */
static rt_scene *make_scene(int variant)
{
    rt_scene *s = NULL;
    rt_object *o, *chain;
    rt_material m, glass, mirror;
    rt_light l = {{-5, 8, 10}, {0.8, 0.8, 0.8}};
    int i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    rt_material_init(&m);
    m.specular = rt_color_make(0.4, 0.4, 0.4);
    m.shininess = 30;
    glass = m;
    glass.transparency = rt_color_make(0.7, 0.7, 0.7);
    glass.ior = 1.5;
    glass.fresnel = 1;
    mirror = m;
    mirror.reflectivity = rt_color_make(0.5, 0.5, 0.5);

    assert_int_equal(rt_object_create_sphere(&chain), RT_OK);
    assert_int_equal(rt_object_set_material(chain, &glass), RT_OK);
    for (i = 1; i < 20; i++) {
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(0.25 * i, 0, -1.0 * i));
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &t), RT_OK);
        assert_int_equal(rt_object_set_material(o, i % 2 ? &glass : &mirror), RT_OK);
        assert_int_equal(rt_object_create_csg(RT_CSG_UNION, chain, o, &chain), RT_OK);
    }
    {
        rt_mat4 k = rt_mat4_scale(rt_vec3_make(0.4, 0.4, 0.4));
        assert_int_equal(rt_object_set_transform(chain, &k), RT_OK);
    }
    assert_int_equal(rt_scene_add_object(s, chain), RT_OK);

    for (i = 0; i < 6; i++) {
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(-3 + 1.2 * i, variant ? 1.0 : -1.0, -2));
        rt_mat4 r = rt_mat4_rotate(rt_vec3_make(1, 1, 0), 0.3 * i);
        rt_mat4 k = rt_mat4_scale(rt_vec3_make(0.5, 0.5, 0.5));
        rt_mat4 a = rt_mat4_mul(&t, &r), b = rt_mat4_mul(&a, &k);
        switch (i) {
        case 0: assert_int_equal(rt_object_create_cube(&o), RT_OK); break;
        case 1: assert_int_equal(rt_object_create_torus(0.3, &o), RT_OK); break;
        case 2: assert_int_equal(rt_object_create_tapered_cylinder(0.4, 0, &o), RT_OK); break;
        case 3: assert_int_equal(rt_object_create_disk(&o), RT_OK); break;
        case 4: assert_int_equal(rt_object_create_square(&o), RT_OK); break;
        default: assert_int_equal(rt_object_create_sphere(&o), RT_OK); break;
        }
        assert_int_equal(rt_object_set_transform(o, &b), RT_OK);
        assert_int_equal(rt_object_set_material(o, i % 2 ? &mirror : &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    {
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, -2, 0));
        rt_mat4 r = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -1.5707963267948966);
        rt_mat4 p = rt_mat4_mul(&t, &r);
        assert_int_equal(rt_object_create_plane(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &p), RT_OK);
        assert_int_equal(rt_object_set_material(o, &mirror), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    l.position = rt_vec3_make(6, 4, 3);
    l.color = rt_color_make(0.3, 0.2, 0.5);
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(0.2, 0.2, 0.2)), RT_OK);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.1, 0.1, variant ? 0.4 : 0.2)), RT_OK);
    assert_int_equal(rt_scene_set_trace_limits(s, variant ? 8 : 5, 1.0 / 255), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static rt_camera camera(int variant)
{
    rt_camera cam;
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(variant ? 2 : 0, 1, 6),
                                       rt_vec3_make(0, 0, -3), rt_vec3_make(0, 1, 0), 60,
                                       (double)W / H), RT_OK);
    return cam;
}

static float *render(const rt_scene *s, const rt_camera *cam, int threads, int tile, int block)
{
    rt_render_options o;
    float *img = malloc(sizeof(float) * W * H * 3);
    assert_non_null(img);
    rt_render_options_init(&o, W, H);
    o.threads = threads;
    o.tile_size = tile;
    o.block_size = block;
    assert_int_equal(rt_render(s, cam, &o, img), RT_OK);
    return img;
}

static void same_image_for_any_thread_count_and_tile_order(void **state)
{
    static const int threads[] = {1, 2, 8, 0};
    static const int tiles[] = {32, 1, 7, 16, 100};
    static const int blocks[] = {1, 3};
    rt_scene *s = make_scene(0);
    rt_camera cam = camera(0);
    size_t t, k, b;
    (void)state;
    for (b = 0; b < 2; b++) {
        float *ref = render(s, &cam, 1, 32, blocks[b]);
        int varied = 0, p;
        for (p = 1; p < W * H; p++)
            varied += ref[3 * p] != ref[3 * p - 3];
        assert_true(varied > W * H / (4 * blocks[b]));   /* not a flat image */
        for (t = 0; t < 4; t++)
            for (k = 0; k < 5; k++) {
                float *img = render(s, &cam, threads[t], tiles[k], blocks[b]);
                if (memcmp(img, ref, sizeof(float) * W * H * 3) != 0)
                    fail_msg("threads %d tile %d block %d: image differs", threads[t], tiles[k], blocks[b]);
                free(img);
            }
        free(ref);
    }
    rt_scene_destroy(s);
}

/* Regions rendered by separate threads, each with its own rt_render call,
 * compose to the one-call image. */
typedef struct region_job {
    const rt_scene *scene;
    const rt_camera *cam;
    float *img;
    int y0, y1;
    rt_status st;
} region_job;

static void *render_region(void *arg)
{
    region_job *j = arg;
    rt_render_options o;
    rt_render_options_init(&o, W, H);
    o.y0 = j->y0;
    o.y1 = j->y1;
    o.threads = 2;
    j->st = rt_render(j->scene, j->cam, &o, j->img);
    return NULL;
}

static void host_threads_render_regions_of_one_image(void **state)
{
    enum { N = 4 };
    rt_scene *s = make_scene(1);
    rt_camera cam = camera(1);
    float *ref = render(s, &cam, 1, 32, 1);
    float *img = calloc((size_t)W * H * 3, sizeof *img);
    pthread_t id[N];
    region_job jobs[N];
    int i;
    (void)state;
    for (i = 0; i < N; i++) {
        jobs[i].scene = s;
        jobs[i].cam = &cam;
        jobs[i].img = img;
        jobs[i].y0 = H * i / N;
        jobs[i].y1 = H * (i + 1) / N;
        assert_int_equal(pthread_create(&id[i], NULL, render_region, &jobs[i]), 0);
    }
    for (i = 0; i < N; i++) {
        assert_int_equal(pthread_join(id[i], NULL), 0);
        assert_int_equal(jobs[i].st, RT_OK);
    }
    assert_memory_equal(img, ref, sizeof(float) * W * H * 3);
    free(img);
    free(ref);
    rt_scene_destroy(s);
}

/* Two scenes rendered at the same time from two threads. */
typedef struct scene_job {
    int variant;
    float *img;
} scene_job;

static void *render_scene(void *arg)
{
    scene_job *j = arg;
    rt_scene *s = make_scene(j->variant);
    rt_camera cam = camera(j->variant);
    j->img = render(s, &cam, 2, 8, 1);
    rt_scene_destroy(s);
    return NULL;
}

static void two_scenes_render_concurrently(void **state)
{
    scene_job jobs[2] = {{0, NULL}, {1, NULL}};
    pthread_t id[2];
    float *ref[2];
    int i;
    (void)state;
    for (i = 0; i < 2; i++) {
        rt_scene *s = make_scene(i);
        rt_camera cam = camera(i);
        ref[i] = render(s, &cam, 1, 32, 1);
        rt_scene_destroy(s);
    }
    assert_true(memcmp(ref[0], ref[1], sizeof(float) * W * H * 3) != 0);
    for (i = 0; i < 2; i++)
        assert_int_equal(pthread_create(&id[i], NULL, render_scene, &jobs[i]), 0);
    for (i = 0; i < 2; i++) {
        assert_int_equal(pthread_join(id[i], NULL), 0);
        assert_non_null(jobs[i].img);
        assert_memory_equal(jobs[i].img, ref[i], sizeof(float) * W * H * 3);
        free(jobs[i].img);
        free(ref[i]);
    }
}

/* rt_shade, rt_scene_closest_hit, rt_scene_occluded and rt_object_hit from
 * several threads on one committed scene give the one-thread answers. */
enum { RAYS = 24 * 18, SHADERS = 6 };

typedef struct answer {
    rt_color c;
    double t;
    int found, occluded;
    size_t hits;
} answer;

typedef struct shade_job {
    const rt_scene *scene;
    const rt_camera *cam;
    answer *out;
    int ok;
} shade_job;

static void answer_all(const rt_scene *s, const rt_camera *cam, answer *out, int *ok)
{
    rt_intersection list;
    int k;
    rt_intersection_init(&list);
    *ok = 1;
    for (k = 0; k < RAYS; k++) {
        rt_ray r = rt_camera_pixel_ray(cam, 24, 18, k / 24, k % 24);
        rt_hitinfo h;
        rt_ray feeler;
        memset(&out[k], 0, sizeof out[k]);
        if (rt_shade(s, &r, &out[k].c) != RT_OK ||
            rt_scene_closest_hit(s, &r, &h, &out[k].found) != RT_OK) {
            *ok = 0;
            continue;
        }
        if (out[k].found) {
            out[k].t = h.t;
            feeler.start = rt_vec3_add_scaled(h.point, h.normal, 1e-6);
            feeler.dir = rt_vec3_sub(rt_vec3_make(-5, 8, 10), feeler.start);
            if (rt_scene_occluded(s, &feeler, &out[k].occluded) != RT_OK ||
                rt_object_hit(h.object, &r, &list) != RT_OK)
                *ok = 0;
            out[k].hits = list.count;
        }
    }
    rt_intersection_release(&list);
}

static void *shade_all(void *arg)
{
    shade_job *j = arg;
    answer_all(j->scene, j->cam, j->out, &j->ok);
    return NULL;
}

static void concurrent_queries_match_single_threaded(void **state)
{
    rt_scene *s = make_scene(0);
    rt_camera cam = camera(0);
    static answer ref[RAYS], got[SHADERS][RAYS];
    shade_job jobs[SHADERS];
    pthread_t id[SHADERS];
    int i, ok;
    (void)state;
    answer_all(s, &cam, ref, &ok);
    assert_true(ok);
    for (i = 0; i < SHADERS; i++) {
        jobs[i].scene = s;
        jobs[i].cam = &cam;
        jobs[i].out = got[i];
        jobs[i].ok = 0;
        assert_int_equal(pthread_create(&id[i], NULL, shade_all, &jobs[i]), 0);
    }
    for (i = 0; i < SHADERS; i++) {
        assert_int_equal(pthread_join(id[i], NULL), 0);
        assert_true(jobs[i].ok);
        assert_memory_equal(got[i], ref, sizeof ref);
    }
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_image_for_any_thread_count_and_tile_order),
        cmocka_unit_test(host_threads_render_regions_of_one_image),
        cmocka_unit_test(two_scenes_render_concurrently),
        cmocka_unit_test(concurrent_queries_match_single_threaded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
