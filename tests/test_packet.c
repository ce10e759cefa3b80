/* Packets of rays from one start point (rt__scene_closest_packet) must find
 * exactly the hits that one-by-one traversal finds. */
#include <stdlib.h>
#include <string.h>
#include "random_scene.h"
#include "scene/scene.h"
#include "scene/trace.h"
#include "shapes/sphere.h"
#include "shapes/plane.h"
#include "render/camera.h"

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

/* rt__scene_closest_packet (grid_w > 0: a camera grid of grid_w columns)
 * against one ray at a time, field by field; adds the hits to *hits. */
static void check_packet(const rt_scene *s, const rt_ray *rays, int n, int grid_w, long *hits)
{
    rt__closest got[RT_PACKET_MAX], want;
    int found[RT_PACKET_MAX], i;
    rt__trace tr;
    rt__trace_init(&tr);
    rt__scene_closest_packet(s, rays, n, grid_w, got, found, &tr);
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
        check_packet(s, rays, n, 0, &hits);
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
    check_packet(s, rays, RT_PACKET_MAX, 0, &hits);
    /* different start points */
    for (i = 0; i < RT_PACKET_MAX; i++)
        rays[i] = rt_ray_make(rt_vec3_make(i * 0.1, 0.3, 40), rt_vec3_make(0.01, 0.02, -1));
    check_packet(s, rays, RT_PACKET_MAX, 0, &hits);
    /* one ray, and a packet whose every ray misses everything */
    check_packet(s, rays, 1, 0, &hits);
    for (i = 0; i < RT_PACKET_MAX; i++)
        rays[i] = rt_ray_make(rt_vec3_make(0, 0, 100), rt_vec3_make(0.01 * i + 0.1, 0.1, 1));
    check_packet(s, rays, RT_PACKET_MAX, 0, &hits);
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

/* The packet leaf's sphere roots must be rt__sphere_roots' own doubles
 * wherever they do not defer to it (state 2), and must not defer the common
 * cases (else the vector loop does nothing).  Rays near tangency (impact
 * parameter 1 ± 10^-k), with zero direction components, starting inside,
 * under similarities of every scale. */
static void sphere_packet_roots_are_the_one_ray_roots(void **state)
{
    enum { N = 64 };
    double o[3][N], d[3][N], st[N], r0[N], r1[N];
    const double *const op[3] = { o[0], o[1], o[2] };
    const double *const dp[3] = { d[0], d[1], d[2] };
    long misses = 0, roots = 0, clear_misses = 0, clear_hits = 0, round;
    int kind[N];       /* 1: a clear miss, 2: a clear hit, 0: other */
    (void)state;
    for (round = 0; round < 4000; round++) {
        double scale = pow(10.0, uniform(-6, 6));
        double t[3], k = 1.0 / scale;
        int i, a;
        for (a = 0; a < 3; a++)
            t[a] = uniform(-10, 10);
        for (i = 0; i < N; i++) {
            /* a direction, and a start at impact parameter b from the
             * centre along a normal to it, backed off along the ray */
            double dir[3], nrm[3], dd = 0, dn = 0, b, back = i % 5 == 4 ? 0 : 5;
            int kk = 1 + (int)(round + i) % 15;
            for (a = 0; a < 3; a++) {
                dir[a] = uniform(-1, 1) * uniform(1e-3, 1e3);
                nrm[a] = uniform(-1, 1);
            }
            if (i % 7 == 0)
                dir[i % 3] = 0;               /* the axis path: deferred */
            for (a = 0; a < 3; a++) dd += dir[a] * dir[a];
            for (a = 0; a < 3; a++) dn += dir[a] * nrm[a];
            for (a = 0; a < 3; a++) nrm[a] -= dir[a] * dn / dd;
            dn = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            b = i % 3 == 0 ? uniform(0, 3) : 1 + (i % 2 ? 1 : -1) * pow(10.0, -kk);
            /* clear: far from tangency and from the surface (|disc| >= 0.5 a,
             * ||S|² − 1| >= 0.5 when backed off 5 radii) */
            kind[i] = i % 7 == 0 || back == 0 ? 0 : b > 1.3 ? 1 : b < 0.7 ? 2 : 0;
            for (a = 0; a < 3; a++) {
                o[a][i] = t[a] + scale * (nrm[a] / dn * b - back * dir[a] / sqrt(dd));
                d[a][i] = dir[a];
            }
        }
        rt__sphere_packet_roots(N, op, dp, t, k, st, r0, r1);
        for (i = 0; i < N; i++) {
            rt_ray g = rt_ray_make(rt_vec3_make((o[0][i] - t[0]) * k, (o[1][i] - t[1]) * k,
                                                (o[2][i] - t[2]) * k),
                                   rt_vec3_scale(rt_vec3_make(d[0][i], d[1][i], d[2][i]), k));
            double t0 = 0, t1 = 0;
            int hit = rt__sphere_roots(&g, &t0, &t1);
            assert_true(st[i] == 0 || st[i] == 1 || st[i] == 2);
            if (st[i] == 0 && hit)
                fail_msg("round %ld ray %d: a miss, but the sphere is hit at %.17g", round, i, t0);
            if (st[i] == 1 && (!hit || r0[i] != t0 || r1[i] != t1))
                fail_msg("round %ld ray %d: roots %.17g %.17g, one ray %d %.17g %.17g", round, i,
                         r0[i], r1[i], hit, t0, t1);
            misses += st[i] == 0;
            roots += st[i] == 1;
            if (kind[i] == 1) {
                assert_true(st[i] == 0);
                clear_misses++;
            } else if (kind[i] == 2) {
                assert_true(st[i] == 1);
                clear_hits++;
            }
        }
    }
    assert_true(clear_misses > 10000 && clear_hits > 5000);
    assert_true(misses >= clear_misses && roots >= clear_hits);
}

/* Generic rays for the plane-time tests: components of every scale from
 * 1e-8 to 1e8, and about one in twelve replaced by one of the `nodd` odd
 * values (zeros, subnormals, huge, or non-finite ones). */
/* rt__sphere_packet_roots_one (rays from one start point, the generic
 * start formed once) gives rt__sphere_packet_roots' doubles, bit for bit,
 * lane by lane: starts far from, near and inside spheres of every scale,
 * directions toward them and anywhere (zero components too). */
static void sphere_packet_roots_from_one_start_are_the_many_start_roots(void **state)
{
    enum { N = 61 };   /* not a multiple of a vector width: the loops' tails too */
    double o[3][N], d[3][N], st[N], r0[N], r1[N], st1[N], q0[N], q1[N];
    const double *const op[3] = { o[0], o[1], o[2] };
    const double *const dp[3] = { d[0], d[1], d[2] };
    long states[3] = { 0, 0, 0 }, round;
    (void)state;
    for (round = 0; round < 4000; round++) {
        double scale = pow(10.0, uniform(-6, 6)), t[3], start[3], gs[3], cc, k = 1.0 / scale;
        double away = round % 4 == 0 ? uniform(0.5, 1.5) : uniform(0, 30);
        int i, a;
        for (a = 0; a < 3; a++) {
            t[a] = uniform(-10, 10);
            start[a] = t[a] + scale * away * uniform(-1, 1);
        }
        for (i = 0; i < N; i++) {
            for (a = 0; a < 3; a++) {
                o[a][i] = start[a];
                d[a][i] = i % 2 ? t[a] - start[a] + scale * uniform(-1.5, 1.5)
                                : uniform(-1, 1) * uniform(1e-3, 1e3);
            }
            if (i % 9 == 0)
                d[i % 3][i] = 0;
        }
        rt__sphere_packet_roots(N, op, dp, t, k, st, r0, r1);
        cc = rt__sphere_generic_start(start, t, k, gs);
        rt__sphere_packet_roots_one(N, gs, cc, dp, k, st1, q0, q1);
        assert_memory_equal(st, st1, sizeof st);
        for (i = 0; i < N; i++) {
            if (st[i] != 1)
                continue;   /* a miss's or another path's roots are not used */
            if (memcmp(&r0[i], &q0[i], sizeof r0[i]) != 0 ||
                memcmp(&r1[i], &q1[i], sizeof r1[i]) != 0)
                fail_msg("round %ld ray %d: roots %.17g %.17g, one start %.17g %.17g", round, i,
                         r0[i], r1[i], q0[i], q1[i]);
        }
        for (i = 0; i < N; i++)
            states[(int)st[i]]++;
    }
    assert_true(states[0] > 10000 && states[1] > 10000 && states[2] > 1000);
}

static void plane_test_rays(double s[3][RT_PACKET_MAX], double c[3][RT_PACKET_MAX], int n,
                            long round, const double *odd, size_t nodd)
{
    int i, a;
    for (i = 0; i < n; i++)
        for (a = 0; a < 3; a++) {
            s[a][i] = uniform(-1, 1) * pow(10.0, uniform(-8, 8));
            c[a][i] = uniform(-1, 1) * pow(10.0, uniform(-8, 8));
            if ((round + i + a) % 11 == 0)
                s[a][i] = odd[(size_t)(round + i) % nodd];
            if ((round + 3 * i + a) % 13 == 0)
                c[a][i] = odd[(size_t)(round + 2 * i) % nodd];
        }
}

/* The vector plane times t[0..n) against rt__plane_time, bit for bit (NaN
 * for no hit); counts the hits and the misses. */
static void check_plane_times(double s[3][RT_PACKET_MAX], double c[3][RT_PACKET_MAX], int n,
                              const double *t, long *hits, long *misses)
{
    int i;
    for (i = 0; i < n; i++) {
        rt_ray g = rt_ray_make(rt_vec3_make(s[0][i], s[1][i], s[2][i]),
                               rt_vec3_make(c[0][i], c[1][i], c[2][i]));
        double want;
        if (rt__plane_time(&g, &want)) {
            assert_true(t[i] == want);
            (*hits)++;
        } else {
            assert_true(isnan(t[i]));
            (*misses)++;
        }
    }
}

/* The packet's plane times are rt__plane_time's, bit for bit, including
 * parallel rays, rays starting on the plane, and non-finite input. */
static void plane_times_match_one_ray_at_a_time(void **state)
{
    static const double odd[] = { 0.0, -0.0, 1e-310, 1e300, -1e300, INFINITY, -INFINITY, NAN };
    double s[3][RT_PACKET_MAX], c[3][RT_PACKET_MAX], t[RT_PACKET_MAX];
    const double *const sp[3] = { s[0], s[1], s[2] };
    const double *const cp[3] = { c[0], c[1], c[2] };
    long hits = 0, misses = 0, round;
    (void)state;
    for (round = 0; round < 2000; round++) {
        plane_test_rays(s, c, RT_PACKET_MAX, round, odd, 8);
        rt__plane_times(RT_PACKET_MAX, sp, cp, t);
        check_plane_times(s, c, RT_PACKET_MAX, t, &hits, &misses);
    }
    assert_true(hits > 20000);
}

/* The finite-input plane times (z components only) are rt__plane_time's,
 * bit for bit, for finite rays of every scale, parallel rays and rays
 * starting on the plane (61 rays: a length that is not a multiple of the
 * vector width). */
static void finite_plane_times_match_one_ray_at_a_time(void **state)
{
    enum { N = 61 };
    static const double odd[] = { 0.0, -0.0, 1e-310, -1e-310, 1e300, -1e300, DBL_MAX };
    double s[3][RT_PACKET_MAX], c[3][RT_PACKET_MAX], t[RT_PACKET_MAX];
    long hits = 0, misses = 0, round;
    (void)state;
    for (round = 0; round < 2000; round++) {
        plane_test_rays(s, c, N, round, odd, 7);
        rt__plane_times_finite(N, s[2], c[2], t);
        check_plane_times(s, c, N, t, &hits, &misses);
    }
    assert_true(hits > 20000 && misses > 20000);
}

/* Floors whose generic rays overflow in x or y (CTMs that shrink by about
 * 1e-306, a similarity and a general one): one ray at a time finds no hit
 * there when a generic component is not finite, and a packet must agree
 * rather than take the z components' finite time; below them an ordinary
 * floor is hit. */
static rt_scene *overflowing_floors_scene(void)
{
    rt_scene *s = NULL;
    int i;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < 3; i++) {
        rt_object *p = NULL;
        rt_mat4 m = i == 0   ? rt_mat4_scale(rt_vec3_make(1e-306, 1e-306, 1e-306))
                    : i == 1 ? rt_mat4_scale(rt_vec3_make(1e-306, 2e-306, 1e-306))
                             : rt_mat4_translate(rt_vec3_make(0, 0, -5));
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    }
    for (i = 0; i < 40; i++) {      /* a BVH, so that packets are traced */
        rt_object *o = NULL;
        rt_mat4 m = rt_mat4_translate(rt_vec3_make(uniform(-20, 20), uniform(-20, 20),
                                                   uniform(1, 20)));
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void packets_over_a_floor_with_overflowing_generic_rays_match_one_by_one(void **state)
{
    rt_scene *s = overflowing_floors_scene();
    long hits = 0;
    int k;
    (void)state;
    for (k = 0; k < 200; k++) {
        rt_ray rays[RT_PACKET_MAX];
        rt_vec3 start = rt_vec3_make(uniform(-300, 300), uniform(-300, 300), uniform(2, 30));
        rt_vec3 dir = rt_vec3_make(uniform(-1, 1), uniform(-1, 1), -1);
        make_packet(rays, RT_PACKET_MAX, start, dir, 0.05);
        check_packet(s, rays, RT_PACKET_MAX, 0, &hits);
    }
    assert_true(hits > 5000);
    rt_scene_destroy(s);
}

/* Spheres placed by similarities (the leaves' vector filter), a rotated and
 * a translated floor (the loose planes' vector times, general and
 * similarity CTM): camera-like packets and feelers, against one ray at a
 * time. */
static rt_scene *similar_spheres_scene(void)
{
    rt_scene *s = NULL;
    rt_material glass;
    int i;
    rt_material_init(&glass);
    glass.transparency = rt_color_make(0.9, 0.8, 0.7);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < 2000; i++) {
        rt_object *o = NULL;
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(uniform(-20, 20), uniform(-20, 20),
                                                   uniform(-20, 20)));
        double r = uniform(0.05, 1.5);
        rt_mat4 sc = rt_mat4_scale(rt_vec3_make(r, r, r)), m = rt_mat4_mul(&t, &sc);
        assert_int_equal(rt_object_create_sphere(&o), RT_OK);
        assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
        if (i % 5 == 0)
            assert_int_equal(rt_object_set_material(o, &glass), RT_OK);
        assert_int_equal(rt_scene_add_object(s, o), RT_OK);
    }
    for (i = 0; i < 2; i++) {
        rt_object *p = NULL;
        rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -25));
        rt_mat4 tilt = rt_mat4_rotate(rt_vec3_make(1, 0.3, 0), 1.2), m = rt_mat4_mul(&tilt, &down);
        assert_int_equal(rt_object_create_plane(&p), RT_OK);
        assert_int_equal(rt_object_set_transform(p, i == 0 ? &down : &m), RT_OK);
        assert_int_equal(rt_scene_add_object(s, p), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    return s;
}

static void packets_over_similar_spheres_and_floors_match_one_by_one(void **state)
{
    rt_scene *s = similar_spheres_scene();
    long hits = 0;
    int i, k;
    (void)state;
    for (k = 0; k < 2000; k++) {
        rt_ray rays[RT_PACKET_MAX];
        const rt_object *skip[RT_PACKET_MAX];
        rt_color got[RT_PACKET_MAX];
        int blocked[RT_PACKET_MAX], n = RT_PACKET_MAX - k % 8;
        rt__trace tr;
        rt_vec3 start = rt_vec3_make(uniform(-60, 60), uniform(-60, 60), uniform(-60, 60));
        rt_vec3 dir = rt_vec3_sub(rt_vec3_make(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)),
                                  start);
        make_packet(rays, n, start, rt_vec3_scale(dir, 1.0 / 60), k % 2 ? 1e-3 : 0.02);
        check_packet(s, rays, n, 0, &hits);
        /* feelers from near one point toward a light */
        for (i = 0; i < n; i++) {
            rt_vec3 o = rt_vec3_make(start.x * 0.2 + uniform(-0.05, 0.05),
                                     start.y * 0.2 + uniform(-0.05, 0.05),
                                     start.z * 0.2 + uniform(-0.05, 0.05));
            rays[i] = rt_ray_make(o, rt_vec3_sub(start, o));
            skip[i] = i % 3 == 0 ? s->bvh_objects[(size_t)(k + i) % (s->object_count - 2)] : NULL;
            got[i] = rt_color_make(1, 1, 1);
        }
        rt__trace_init(&tr);
        rt__scene_shadow_packet(s, rays, skip, n, &tr, got, blocked);
        for (i = 0; i < n; i++) {
            rt_color want = rt_color_make(1, 1, 1);
            int b = rt__scene_shadow_skip(s, &rays[i], skip[i], &tr, &want);
            assert_int_equal(blocked[i], b);
            if (!b)
                assert_true(got[i].r == want.r && got[i].g == want.g && got[i].b == want.b);
        }
        rt__trace_release(&tr);
    }
    assert_true(hits > 20000);
    rt_scene_destroy(s);
}

/* A camera's 8×8 grids of rays through block centres: every direction
 * component's least and greatest over the grid are at its corners (the
 * claim rt__scene_closest_packet's grid_w rests on), for cameras looking
 * every way, rolled, at many resolutions and block sizes; and the grid
 * packets find the one-by-one hits. */
static void camera_grids_have_their_extremes_at_the_corners(void **state)
{
    rt_scene *s = random_scene(300);
    long hits = 0, grids = 0, round;
    (void)state;
    for (round = 0; round < 300; round++) {
        rt_camera cam;
        rt__camera_frame f;
        int width = 16 + (int)uniform(0, 2000), height = 16 + (int)uniform(0, 1200);
        int B = 1 + (int)(round % 4), P = 8, qx, qy;
        rt_vec3 eye = rt_vec3_make(uniform(-60, 60), uniform(-60, 60), uniform(-60, 60));
        rt_vec3 look = rt_vec3_make(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5));
        assert_int_equal(rt_camera_look_at(&cam, eye, look, rt_vec3_make(0, 1, 0),
                                           uniform(10, 120), (double)width / height), RT_OK);
        rt_camera_roll(&cam, uniform(-180, 180));
        rt__camera_prepare(&cam, width, height, &f);
        for (qy = 0; qy * B < height; qy += P * 7)
            for (qx = 0; qx * B < width; qx += P * 5) {
                rt_ray rays[RT_PACKET_MAX];
                int n = 0, w = 0, bx, by, a, i;
                for (by = qy; by < qy + P && by * B < height; by++)
                    for (bx = qx, w = 0; bx < qx + P && bx * B < width; bx++, w++)
                        rays[n++] = rt__camera_frame_ray(&f, bx * B + 0.5 * B, by * B + 0.5 * B);
                for (a = 0; a < 3; a++) {
                    const int corner[4] = { 0, w - 1, n - w, n - 1 };
                    double lo = INFINITY, hi = -INFINITY, clo = INFINITY, chi = -INFINITY;
                    for (i = 0; i < n; i++) {
                        double v = a == 0 ? rays[i].dir.x : a == 1 ? rays[i].dir.y : rays[i].dir.z;
                        lo = v < lo ? v : lo;
                        hi = v > hi ? v : hi;
                    }
                    for (i = 0; i < 4; i++) {
                        const rt_vec3 d = rays[corner[i]].dir;
                        double v = a == 0 ? d.x : a == 1 ? d.y : d.z;
                        clo = v < clo ? v : clo;
                        chi = v > chi ? v : chi;
                    }
                    assert_true(lo == clo && hi == chi);
                }
                grids++;
                check_packet(s, rays, n, w, &hits);
            }
    }
    assert_true(grids > 3000 && hits > 1000);
    rt_scene_destroy(s);
}

/* The hits of camera grid packets (rt__scene_closest_packet with grid_w:
 * one start point, the leaves' slab tests and the similarity spheres'
 * roots formed from it once) and of one ray at a time, field by field:
 * cameras inside and outside a cloud of spheres, grids of 8×8 and smaller
 * at the image's edges. */
static void camera_grids_over_similar_spheres_match_one_by_one(void **state)
{
    rt_scene *s = similar_spheres_scene();
    long hits = 0, sphere_hits = 0, round;
    (void)state;
    for (round = 0; round < 60; round++) {
        rt_camera cam;
        rt__camera_frame f;
        int width = 60 + (int)uniform(0, 100), height = 40 + (int)uniform(0, 80), P = 8, qx, qy;
        double far = round % 2 ? 15 : 80;
        rt_vec3 eye = rt_vec3_make(uniform(-far, far), uniform(-far, far), uniform(-far, far));
        rt_vec3 look = rt_vec3_make(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5));
        assert_int_equal(rt_camera_look_at(&cam, eye, look, rt_vec3_make(0, 1, 0),
                                           uniform(10, 90), (double)width / height), RT_OK);
        rt__camera_prepare(&cam, width, height, &f);
        for (qy = 0; qy < height; qy += P)
            for (qx = 0; qx < width; qx += P) {
                rt_ray rays[RT_PACKET_MAX];
                rt__closest got[RT_PACKET_MAX];
                int found[RT_PACKET_MAX], n = 0, w = 0, bx, by, i;
                rt__trace tr;
                for (by = qy; by < qy + P && by < height; by++)
                    for (bx = qx, w = 0; bx < qx + P && bx < width; bx++, w++)
                        rays[n++] = rt__camera_frame_ray(&f, bx + 0.5, by + 0.5);
                rt__trace_init(&tr);
                rt__scene_closest_packet(s, rays, n, w, got, found, &tr);
                for (i = 0; i < n; i++) {
                    rt__closest want;
                    int f1 = rt__scene_closest_deferred(s, &rays[i], &want, &tr);
                    assert_int_equal(found[i], f1);
                    if (!f1)
                        continue;
                    if (got[i].hit.t != want.hit.t || got[i].object != want.object)
                        fail_msg("round %ld ray %d: t %.17g, one by one %.17g", round, i,
                                 got[i].hit.t, want.hit.t);
                    assert_int_equal(got[i].hit.is_entering, want.hit.is_entering);
                    assert_true(got[i].hit.normal.x == want.hit.normal.x &&
                                got[i].hit.normal.y == want.hit.normal.y &&
                                got[i].hit.normal.z == want.hit.normal.z);
                    hits++;
                    sphere_hits += got[i].object->kind == RT_SHAPE_SPHERE;
                }
                rt__trace_release(&tr);
            }
    }
    assert_true(hits > 100000 && sphere_hits > 50000);
    rt_scene_destroy(s);
}

/* The same floors seen by a camera's 8×8 grids (rt__scene_closest_packet
 * with grid_w: the packet's extent from its corner rays decides whether
 * the floors' z components alone may be used). */
static void camera_grids_over_a_floor_with_overflowing_generic_rays_match_one_by_one(void **state)
{
    rt_scene *s = overflowing_floors_scene();
    long hits = 0, round;
    (void)state;
    for (round = 0; round < 40; round++) {
        rt_camera cam;
        rt__camera_frame f;
        int width = 64, height = 48, P = 8, qx, qy;
        rt_vec3 eye = rt_vec3_make(uniform(-300, 300), uniform(-300, 300), uniform(2, 30));
        rt_vec3 look = rt_vec3_make(eye.x + uniform(-1, 1), eye.y + uniform(-1, 1), eye.z - 1);
        assert_int_equal(rt_camera_look_at(&cam, eye, look, rt_vec3_make(0, 1, 0), 60,
                                           (double)width / height), RT_OK);
        rt__camera_prepare(&cam, width, height, &f);
        for (qy = 0; qy < height; qy += P)
            for (qx = 0; qx < width; qx += P) {
                rt_ray rays[RT_PACKET_MAX];
                int n = 0, bx, by;
                for (by = qy; by < qy + P; by++)
                    for (bx = qx; bx < qx + P; bx++)
                        rays[n++] = rt__camera_frame_ray(&f, bx + 0.5, by + 0.5);
                check_packet(s, rays, n, P, &hits);
            }
    }
    assert_true(hits > 40 * 64 * 48 / 2);
    rt_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(packets_find_the_hits_of_one_by_one_traversal),
        cmocka_unit_test(packets_with_axis_aligned_or_diverging_rays_fall_back_exactly),
        cmocka_unit_test(shadow_packets_match_one_feeler_at_a_time_bit_for_bit),
        cmocka_unit_test(sphere_packet_roots_are_the_one_ray_roots),
        cmocka_unit_test(sphere_packet_roots_from_one_start_are_the_many_start_roots),
        cmocka_unit_test(plane_times_match_one_ray_at_a_time),
        cmocka_unit_test(finite_plane_times_match_one_ray_at_a_time),
        cmocka_unit_test(packets_over_a_floor_with_overflowing_generic_rays_match_one_by_one),
        cmocka_unit_test(packets_over_similar_spheres_and_floors_match_one_by_one),
        cmocka_unit_test(camera_grids_have_their_extremes_at_the_corners),
        cmocka_unit_test(camera_grids_over_similar_spheres_match_one_by_one),
        cmocka_unit_test(camera_grids_over_a_floor_with_overflowing_generic_rays_match_one_by_one),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
