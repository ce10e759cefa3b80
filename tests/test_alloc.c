/* The host allocator hook (rt/alloc.h) and allocation failure: every
 * allocation made while building, committing, tracing and rendering a scene
 * is made to fail in turn; each run must report RT_ERR_OUT_OF_MEMORY from
 * the call that needed the memory, leave the caller's data as it was (the
 * failed call is retried and the run finishes with the same image as a run
 * without failure) and leak nothing. */
#include <stdlib.h>
#include <stdint.h>
#include "test_util.h"
#include "fail_alloc.h"
#include "rt/rt.h"
#include "core/alloc.h"

static fail_alloc fa;

enum { W = 8, H = 6, CHAIN = 24, LIGHTS = 10 };

typedef struct run {
    rt_status first;          /* the first error met, RT_OK if none        */
    int line;                 /* where                                     */
    float img[W * H * 3];
    rt_color shade;
    rt_hitinfo closest;
    int found, occluded;
    size_t hits;
    double t[2 * CHAIN + 8];
} run;

/* Called with each status: on an error, checks that it is the allocator's
 * (refused exactly once), notes it and disarms the allocator so that the
 * caller's retry succeeds. */
static int failed_here(run *r, rt_status st, int line)
{
    if (st == RT_OK)
        return 0;
    if (st != RT_ERR_OUT_OF_MEMORY)
        fail_msg("line %d: status %d (%s), expected RT_ERR_OUT_OF_MEMORY", line, (int)st,
                 rt_status_string(st));
    assert_int_equal(fa.refused, 1);
    assert_int_equal(r->first, RT_OK);
    r->first = st;
    r->line = line;
    fail_alloc_disarm(&fa);
    return 1;
}

/* Runs `expr`; if it fails, checks `unchanged` (the state it must have left)
 * and runs it again, which must then succeed. */
#define CALL(expr, unchanged) do { \
        rt_status st_ = (expr); \
        if (failed_here(r, st_, __LINE__)) { unchanged; st_ = (expr); } \
        if (st_ != RT_OK) \
            fail_msg("line %d: %s gives %s", __LINE__, #expr, rt_status_string(st_)); \
    } while (0)

static rt_object *const NOT_SET = (rt_object *)&fa;

static rt_object *new_object(run *r, int kind)
{
    rt_object *o = NOT_SET;
    switch (kind) {
    case 0: CALL(rt_object_create_sphere(&o), assert_ptr_equal(o, NOT_SET)); break;
    case 1: CALL(rt_object_create_cube(&o), assert_ptr_equal(o, NOT_SET)); break;
    case 2: CALL(rt_object_create_plane(&o), assert_ptr_equal(o, NOT_SET)); break;
    case 3: CALL(rt_object_create_square(&o), assert_ptr_equal(o, NOT_SET)); break;
    case 4: CALL(rt_object_create_disk(&o), assert_ptr_equal(o, NOT_SET)); break;
    case 5: CALL(rt_object_create_tapered_cylinder(0.5, 0, &o), assert_ptr_equal(o, NOT_SET)); break;
    default: CALL(rt_object_create_torus(0.3, &o), assert_ptr_equal(o, NOT_SET)); break;
    }
    return o;
}

static void place(run *r, rt_object *o, double x, double y, double z, double s)
{
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(x, y, z));
    rt_mat4 k = rt_mat4_scale(rt_vec3_make(s, s, s));
    rt_mat4 m = rt_mat4_mul(&t, &k), before, after;
    /* a failed set_transform leaves the old CTM */
    assert_int_equal(rt_object_get_transform(o, &before), RT_OK);
    CALL(rt_object_set_transform(o, &m),
         (assert_int_equal(rt_object_get_transform(o, &after), RT_OK),
          assert_memory_equal(&before, &after, sizeof before)));
}

static rt_object *csg(run *r, rt_csg_op op, rt_object *a, rt_object *b)
{
    rt_object *o = NOT_SET;
    /* on failure a and b stay the caller's: the retry could not take them
     * otherwise (RT_ERR_ALREADY_OWNED) */
    CALL(rt_object_create_csg(op, a, b, &o), assert_ptr_equal(o, NOT_SET));
    return o;
}

static void add(run *r, rt_scene *s, rt_object *o)
{
    size_t n = rt_scene_object_count(s);
    CALL(rt_scene_add_object(s, o), assert_int_equal(rt_scene_object_count(s), n));
}

/* The whole life of a scene; the results land in *r. */
static void scenario(run *r)
{
    rt_scene *s = NULL;
    rt_object *chain, *o;
    rt_material glass, m;
    rt_camera cam;
    rt_render_options opts;
    rt_intersection list;
    rt_ray axis = rt_ray_make(rt_vec3_make(-10, 0, 0), rt_vec3_make(1, 0, 0));
    rt_hitinfo h;
    int i;

    memset(r, 0, sizeof *r);
    rt_intersection_init(&list);
    CALL(rt_scene_create(&s), assert_null(s));

    /* a union of CHAIN disjoint ellipsoids along +x: the axis ray meets
     * 2 * CHAIN surfaces, more than the trace scratch's 32 on the stack */
    rt_material_init(&glass);
    glass.transparency = rt_color_make(0.5, 0.5, 0.5);
    glass.reflectivity = rt_color_make(0.2, 0.2, 0.2);
    glass.ior = 1.3;
    glass.fresnel = 1;
    chain = new_object(r, 0);
    place(r, chain, 0, 0, 0, 1);
    CALL(rt_object_set_material(chain, &glass), (void)0);
    for (i = 1; i < CHAIN; i++) {
        o = new_object(r, 0);
        place(r, o, 3.0 * i, 0, 0, 1);
        CALL(rt_object_set_material(o, &glass), (void)0);
        chain = csg(r, RT_CSG_UNION, chain, o);
    }
    {
        rt_mat4 k = rt_mat4_scale(rt_vec3_make(1, 3, 3));
        CALL(rt_object_set_transform(chain, &k), (void)0);
    }
    add(r, s, chain);

    /* every other shape, and a difference and an intersection: more than 8
     * objects, so the object array grows */
    rt_material_init(&m);
    m.specular = rt_color_make(0.5, 0.5, 0.5);
    m.shininess = 20;
    for (i = 1; i <= 6; i++) {
        o = new_object(r, i);
        place(r, o, 4.0 * i, 6, 0, 1);
        CALL(rt_object_set_material(o, &m), (void)0);
        add(r, s, o);
    }
    o = csg(r, RT_CSG_DIFFERENCE, new_object(r, 1), new_object(r, 0));
    place(r, o, 0, -6, 0, 1.5);
    add(r, s, o);
    o = csg(r, RT_CSG_INTERSECTION, new_object(r, 6), new_object(r, 5));
    place(r, o, 8, -6, 0, 2);
    add(r, s, o);
    o = csg(r, RT_CSG_UNION, new_object(r, 2), new_object(r, 1));
    place(r, o, 0, 0, -10, 1);
    add(r, s, o);

    for (i = 0; i < LIGHTS; i++) {
        rt_light l;
        size_t n = rt_scene_light_count(s);
        l.position = rt_vec3_make(-20 + 5 * i, 10 - i, 15);
        l.color = rt_color_make(0.1, 0.1, 0.1);
        CALL(rt_scene_add_light(s, &l), assert_int_equal(rt_scene_light_count(s), n));
    }
    assert_int_equal(rt_scene_set_ambient(s, rt_color_make(0.2, 0.2, 0.2)), RT_OK);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.1, 0.2, 0.3)), RT_OK);
    /* shallow ray trees keep the walk quick under the sanitizers */
    assert_int_equal(rt_scene_set_trace_limits(s, 3, 1.0 / 255), RT_OK);
    CALL(rt_scene_commit(s), (void)0);

    /* tracing */
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(-10, 0, 0), rt_vec3_make(0, 0, 0),
                                       rt_vec3_make(0, 0, 1), 10, (double)W / H), RT_OK);
    rt_render_options_init(&opts, W, H);
    CALL(rt_render(s, &cam, &opts, r->img), (void)0);
    r->shade = rt_color_make(-1, -1, -1);
    CALL(rt_shade(s, &axis, &r->shade), assert_true(r->shade.r == -1));
    memset(&h, 0, sizeof h);
    CALL(rt_scene_closest_hit(s, &axis, &h, &r->found), assert_int_equal(r->found, 0));
    r->closest = h;
    CALL(rt_scene_occluded(s, &axis, &r->occluded), (void)0);

    /* the list of all 2 * CHAIN hits: rt_intersection grows 8 → 64 */
    CALL(rt_object_hit(chain, &axis, &list), assert_int_equal(list.count, 0));
    r->hits = list.count;
    assert_true(list.count <= sizeof r->t / sizeof r->t[0]);
    for (i = 0; i < (int)list.count; i++)
        r->t[i] = list.hits[i].t;
    rt_intersection_release(&list);
    rt_scene_destroy(s);
}

static run reference, attempt;

static void oom_walk_over_scene_build_commit_trace_and_render(void **state)
{
    long total, n;
    (void)state;
    fail_alloc_arm(&fa, 0);
    scenario(&reference);
    total = fa.requests;
    assert_int_equal(reference.first, RT_OK);
    assert_int_equal(fa.live, 0);
    assert_int_equal(reference.hits, 2 * CHAIN);
    assert_true(reference.found);
    assert_true(total > 2 * CHAIN);
    for (n = 1; n <= total; n++) {
        fail_alloc_arm(&fa, n);
        scenario(&attempt);
        if (attempt.first != RT_ERR_OUT_OF_MEMORY)
            fail_msg("failing allocation %ld of %ld: no RT_ERR_OUT_OF_MEMORY", n, total);
        if (fa.live != 0)
            fail_msg("failing allocation %ld (line %d): %ld blocks leaked", n, attempt.line, fa.live);
        /* the failed call changed nothing: the run ends as if it had not failed */
        assert_memory_equal(attempt.img, reference.img, sizeof reference.img);
        assert_memory_equal(&attempt.shade, &reference.shade, sizeof reference.shade);
        assert_true(attempt.found == reference.found && attempt.occluded == reference.occluded);
        assert_true(attempt.closest.t == reference.closest.t);
        assert_int_equal(attempt.hits, reference.hits);
        assert_memory_equal(attempt.t, reference.t, sizeof reference.t);
    }
    fail_alloc_arm(&fa, 0);
    print_message("%ld allocations walked\n", total);
}

/* With several threads, which thread allocates what depends on timing, so
 * the walk above renders with one.  Here every allocation a threaded render
 * can make is refused in turn (each thread's scratch for the deep chain):
 * the render must report it, stop and leak nothing, and a render without
 * failure must give the one-thread image. */
static void oom_in_threaded_render(void **state)
{
    static float img[W * H * 3], one[W * H * 3];
    rt_scene *s = NULL;
    long scene_blocks;
    rt_object *chain, *o;
    rt_camera cam;
    rt_render_options opts;
    long n, refusals = 0;
    int i, threads;
    (void)state;
    fail_alloc_arm(&fa, 0);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_object_create_sphere(&chain), RT_OK);
    for (i = 1; i < CHAIN; i++) {
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(3.0 * i, 0, 0));
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &t), RT_OK);
        assert_int_equal(rt_object_create_csg(RT_CSG_UNION, chain, o, &chain), RT_OK);
    }
    {
        rt_mat4 k = rt_mat4_scale(rt_vec3_make(1, 30, 30));
        assert_int_equal(rt_object_set_transform(chain, &k), RT_OK);
    }
    assert_int_equal(rt_scene_add_object(s, chain), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(-10, 0, 0), rt_vec3_make(0, 0, 0),
                                       rt_vec3_make(0, 0, 1), 10, (double)W / H), RT_OK);
    scene_blocks = fa.live;
    rt_render_options_init(&opts, W, H);
    assert_int_equal(rt_render(s, &cam, &opts, one), RT_OK);
    assert_true(fa.requests > 0);      /* the chain needs heap scratch */
    for (threads = 2; threads <= 8; threads *= 2) {
        rt_render_options_init(&opts, W, H);
        opts.threads = threads;
        opts.tile_size = 2;
        for (n = 1; n <= threads + 1; n++) {
            rt_status st;
            fail_alloc_arm(&fa, n);
            st = rt_render(s, &cam, &opts, img);
            refusals += fa.refused;
            if (fa.refused)
                assert_int_equal(st, RT_ERR_OUT_OF_MEMORY);
            else
                assert_int_equal(st, RT_OK);
            assert_int_equal(fa.live, scene_blocks);
        }
        fail_alloc_arm(&fa, 0);
        assert_int_equal(rt_render(s, &cam, &opts, img), RT_OK);
        assert_memory_equal(img, one, sizeof img);
    }
    assert_true(refusals >= 3);
    rt_scene_destroy(s);
    assert_int_equal(fa.live, 0);
}

/* ---- the hook itself -------------------------------------------------- */

static long wrapped_calls;
static rt_alloc_fn wrapped_next;
static void *wrapped_user;
static void *wrapping_fn(void *user, void *ptr, size_t old_size, size_t new_size)
{
    assert_ptr_equal(user, &wrapped_calls);
    wrapped_calls++;
    return wrapped_next(wrapped_user, ptr, old_size, new_size);
}

static void set_allocator_rules(void **state)
{
    rt_alloc_fn fn = NULL;
    void *user = NULL;
    rt_scene *s = NULL;
    (void)state;
    rt_get_allocator(&fn, &user);
    assert_ptr_equal(fn, fail_alloc_fn);
    assert_ptr_equal(user, &fa);
    rt_get_allocator(NULL, NULL);
    /* NULL fn with a user pointer is refused */
    assert_int_equal(rt_set_allocator(NULL, &fa), RT_ERR_INVALID_ARGUMENT);
    /* no switching while a block is live; the same setting again is fine */
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_set_allocator(NULL, NULL), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_set_allocator(fail_alloc_fn, &fa), RT_OK);
    rt_get_allocator(&fn, &user);
    assert_ptr_equal(fn, fail_alloc_fn);
    rt_scene_destroy(s);
    /* back to the default, which is a real function a host can wrap */
    assert_int_equal(rt_set_allocator(NULL, NULL), RT_OK);
    rt_get_allocator(&wrapped_next, &wrapped_user);
    assert_non_null(wrapped_next);
    assert_null(wrapped_user);
    assert_int_equal(rt_set_allocator(wrapping_fn, &wrapped_calls), RT_OK);
    s = NULL;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    rt_scene_destroy(s);
    assert_int_equal(wrapped_calls, 2);   /* one allocation, one free */
    assert_int_equal(rt_set_allocator(NULL, NULL), RT_OK);
    assert_int_equal(rt_set_allocator(fail_alloc_fn, &fa), RT_OK);
}

static size_t last_old, last_new;
static void *size_checking_fn(void *user, void *ptr, size_t old_size, size_t new_size)
{
    (void)user;
    if (ptr != NULL)
        assert_int_equal(old_size, last_new);   /* the size it was given */
    else
        assert_int_equal(old_size, 0);
    last_old = old_size;
    last_new = new_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    return realloc(ptr, new_size);
}

static void internal_blocks_are_aligned_sized_and_checked(void **state)
{
    unsigned char *p;
    double *d;
    size_t i;
    (void)state;
    assert_int_equal(rt_set_allocator(size_checking_fn, NULL), RT_OK);
    p = rt__malloc(3);
    assert_non_null(p);
    assert_true(((uintptr_t)p % sizeof(long double)) == 0);
    memset(p, 7, 3);
    p = rt__realloc_array(p, 1000, 3);
    assert_non_null(p);
    assert_true(p[0] == 7 && p[2] == 7);
    /* overflowing requests fail and keep the block */
    assert_null(rt__realloc_array(p, SIZE_MAX / 2, 3));
    assert_null(rt__realloc_array(p, 1, SIZE_MAX - 4));
    assert_null(rt__malloc(SIZE_MAX - 4));
    assert_null(rt__calloc(SIZE_MAX / 2, 3));
    assert_true(p[1] == 7);
    rt__free(p);
    assert_int_equal(last_new, 0);
    rt__free(NULL);
    d = rt__calloc(50, sizeof *d);
    assert_non_null(d);
    for (i = 0; i < 50; i++)
        assert_true(d[i] == 0);
    rt__free(d);
    p = rt__malloc(0);             /* a zero-size request is a real block */
    assert_non_null(p);
    rt__free(p);
    assert_int_equal(rt_set_allocator(fail_alloc_fn, &fa), RT_OK);
}

static int install(void **state) { (void)state; return fail_alloc_install(&fa); }
static int uninstall(void **state) { (void)state; return fail_alloc_uninstall(&fa); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(set_allocator_rules),
        cmocka_unit_test(internal_blocks_are_aligned_sized_and_checked),
        cmocka_unit_test(oom_walk_over_scene_build_commit_trace_and_render),
        cmocka_unit_test(oom_in_threaded_render),
    };
    return cmocka_run_group_tests(tests, install, uninstall);
}
