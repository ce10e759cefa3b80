/* Packets of rays from one start point (rt__scene_closest_packet) must find
 * exactly the hits that one-by-one traversal finds. */
#include <stdlib.h>
#include "random_scene.h"
#include "scene/scene.h"
#include "scene/trace.h"

static rt_scene *random_scene(int n)
{
    rt_scene *s = NULL;
    int i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < n; i++)
        assert_int_equal(rt_scene_add_object(s, random_object(i)), RT_OK);
    {
        /* an unbounded plane: tested outside the BVH, per ray */
        rt_object *p = NULL;
        rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -30));
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, &down), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

/* n rays from `start` whose directions spread by `spread` around `dir`. */
static void make_packet(rt_ray *rays, int n, rt_vec3 start, rt_vec3 dir, double spread)
{
    int i;
    for (i = 0; i < n; i++)
        rays[i] = rt_ray_make(start, rt_vec3_make(dir.x + uniform(-spread, spread),
                                                  dir.y + uniform(-spread, spread),
                                                  dir.z + uniform(-spread, spread)));
}

static void check_packet(const rt_scene *s, const rt_ray *rays, int n, long *hits)
{
    rt__closest got[RT_PACKET_MAX], want;
    int found[RT_PACKET_MAX], i;
    rt__trace tr;
    rt__trace_init(&tr);
    rt__scene_closest_packet(s, rays, n, got, found, &tr);
    for (i = 0; i < n; i++) {
        int f = rt__scene_closest_deferred(s, &rays[i], &want, &tr);
        assert_int_equal(found[i], f);
        if (!f)
            continue;
        (*hits)++;
        if (got[i].hit.t != want.hit.t || got[i].object != want.object)
            fail_msg("ray %d: t %.17g (object %p), one by one %.17g (%p)", i, got[i].hit.t,
                     (const void *)got[i].object, want.hit.t, (const void *)want.object);
        assert_int_equal(got[i].is_boolean, want.is_boolean);
        assert_int_equal(got[i].hit.surface, want.hit.surface);
        assert_int_equal(got[i].hit.is_entering, want.hit.is_entering);
        assert_true(got[i].hit.normal.x == want.hit.normal.x &&
                    got[i].hit.normal.y == want.hit.normal.y &&
                    got[i].hit.normal.z == want.hit.normal.z);
    }
    assert_int_equal(tr.status, RT_OK);
    rt__trace_release(&tr);
}

static void packets_find_the_hits_of_one_by_one_traversal(void **state)
{
    rt_scene *s = random_scene(400);
    long hits = 0;
    int k;
    (void)state;
    for (k = 0; k < 3000; k++) {
        rt_ray rays[RT_PACKET_MAX];
        int n = 1 + k % RT_PACKET_MAX;
        rt_vec3 start = rt_vec3_make(uniform(-40, 40), uniform(-40, 40), uniform(-40, 40));
        rt_vec3 dir = rt_vec3_sub(rt_vec3_make(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)),
                                  start);
        /* coherent packets (camera rays), wide ones, and some whose
         * directions change sign on an axis (traced one by one) */
        double spread = k % 3 == 0 ? 1e-3 : k % 3 == 1 ? 0.05 : 1.0;
        make_packet(rays, n, start, rt_vec3_scale(dir, 1.0 / 40), spread);
        check_packet(s, rays, n, &hits);
    }
    assert_true(hits > 5000);
    rt_scene_destroy(s);
}

static void packets_with_axis_aligned_or_diverging_rays_fall_back_exactly(void **state)
{
    rt_scene *s = random_scene(100);
    rt_ray rays[RT_PACKET_MAX];
    long hits = 0;
    int i;
    (void)state;
    /* zero direction components: no finite reciprocal */
    for (i = 0; i < RT_PACKET_MAX; i++)
        rays[i] = rt_ray_make(rt_vec3_make(0, 0, 40),
                              rt_vec3_make(i * 0.01, 0, -1));
    check_packet(s, rays, RT_PACKET_MAX, &hits);
    /* different start points */
    for (i = 0; i < RT_PACKET_MAX; i++)
        rays[i] = rt_ray_make(rt_vec3_make(i * 0.1, 0.3, 40), rt_vec3_make(0.01, 0.02, -1));
    check_packet(s, rays, RT_PACKET_MAX, &hits);
    /* one ray, and a packet whose every ray misses everything */
    check_packet(s, rays, 1, &hits);
    for (i = 0; i < RT_PACKET_MAX; i++)
        rays[i] = rt_ray_make(rt_vec3_make(0, 0, 100), rt_vec3_make(0.01 * i + 0.1, 0.1, 1));
    check_packet(s, rays, RT_PACKET_MAX, &hits);
    rt_scene_destroy(s);
}

/* A scene where every third object lets coloured light through, so the
 * feelers' filtered light is a product over the surfaces crossed. */
static rt_scene *random_glass_scene(int n)
{
    rt_scene *s = NULL;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    add_random_glass_objects(s, n, 0);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void shadow_packets_match_one_feeler_at_a_time_bit_for_bit(void **state)
{
    rt_scene *s = random_glass_scene(400);
    long blocked_count = 0, filtered = 0;
    int k;
    (void)state;
    for (k = 0; k < 3000; k++) {
        rt_ray rays[RT_PACKET_MAX];
        const rt_object *skip[RT_PACKET_MAX];
        rt_color got[RT_PACKET_MAX];
        int blocked[RT_PACKET_MAX], i, n = 1 + k % RT_PACKET_MAX;
        rt__trace tr;
        /* start points within `spread` of a base point, all toward one
         * light; some feelers leave out an object, as shading does */
        double spread = k % 3 == 0 ? 1e-3 : k % 3 == 1 ? 0.3 : 10.0;
        rt_vec3 base = rt_vec3_make(uniform(-12, 12), uniform(-12, 12), uniform(-12, 12));
        rt_vec3 light = rt_vec3_make(uniform(-30, 30), uniform(-30, 30), uniform(-30, 30));
        for (i = 0; i < n; i++) {
            rt_vec3 o = rt_vec3_make(base.x + uniform(-spread, spread),
                                     base.y + uniform(-spread, spread),
                                     base.z + uniform(-spread, spread));
            rays[i] = rt_ray_make(o, rt_vec3_sub(light, o));
            skip[i] = i % 4 == 1 ? s->bvh_objects[(size_t)k % s->object_count] : NULL;
            got[i] = rt_color_make(1, 0.5, 0.25);
        }
        rt__trace_init(&tr);
        rt__scene_shadow_packet(s, rays, k % 5 == 0 ? NULL : skip, n, &tr, got, blocked);
        for (i = 0; i < n; i++) {
            rt_color want = rt_color_make(1, 0.5, 0.25);
            const rt_object *sk = k % 5 == 0 ? NULL : skip[i];
            int b = rt__scene_shadow_skip(s, &rays[i], sk, &tr, &want);
            assert_int_equal(blocked[i], b);
            blocked_count += b;
            if (!b) {
                if (got[i].r != want.r || got[i].g != want.g || got[i].b != want.b)
                    fail_msg("feeler %d: light (%.17g %.17g %.17g), one at a time (%.17g %.17g %.17g)",
                             i, got[i].r, got[i].g, got[i].b, want.r, want.g, want.b);
                filtered += want.r != 1;
            }
        }
        assert_int_equal(tr.status, RT_OK);
        rt__trace_release(&tr);
    }
    /* the suite saw blocked, filtered and clear feelers */
    assert_true(blocked_count > 1000);
    assert_true(filtered > 300);
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(packets_find_the_hits_of_one_by_one_traversal),
        cmocka_unit_test(packets_with_axis_aligned_or_diverging_rays_fall_back_exactly),
        cmocka_unit_test(shadow_packets_match_one_feeler_at_a_time_bit_for_bit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
