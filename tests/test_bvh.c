/* The BVH: built at commit, it must give exactly the brute-force answers. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "scene/bvh.h"
#include "fail_alloc.h"
#include "random_scene.h"

static void bvh_closest_hit_and_shadows_match_brute_force(void **state)
{
    enum { N = 300, RAYS = 4000 };
    rt_scene *s = NULL;
    rt_object *objs[N + 1];
    rt_intersection l;
    int i, j, hits = 0, blocked = 0;
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    for (i = 0; i < N; i++) {
        objs[i] = random_object(i);
        assert_int_equal(rt_scene_add_object(s, objs[i]), RT_OK);
    }
    /* an unbounded plane far below: tested outside the BVH */
    {
        rt_mat4 down = rt_mat4_translate(rt_vec3_make(0, 0, -30));
        assert_int_equal(rt_object_create_plane(&objs[N]), RT_OK);
        assert_int_equal(rt_object_set_transform(objs[N], &down), RT_OK);
        assert_int_equal(rt_scene_add_object(s, objs[N]), RT_OK);
    }
    assert_int_equal(rt_scene_commit(s), RT_OK);
    rt_intersection_init(&l);
    for (j = 0; j < RAYS; j++) {
        rt_ray r = rt_ray_make(rt_vec3_make(uniform(-15, 15), uniform(-15, 15), uniform(-15, 15)),
                               rt_vec3_make(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
        double best = INFINITY;
        const rt_object *best_o = NULL;
        rt_hitinfo h;
        int found, occ, brute_occ = 0;
        for (i = 0; i <= N; i++) {
            assert_int_equal(rt_object_hit(objs[i], &r, &l), RT_OK);
            if (l.count > 0 && l.hits[0].t < best) {
                best = l.hits[0].t;
                best_o = objs[i];
            }
            if (l.count > 0 && l.hits[0].t < 1)
                brute_occ = 1;
        }
        assert_int_equal(rt_scene_closest_hit(s, &r, &h, &found), RT_OK);
        assert_int_equal(found, best_o != NULL);
        if (found) {
            assert_true(h.t == best);
            hits++;
        }
        assert_int_equal(rt_scene_occluded(s, &r, &occ), RT_OK);
        assert_int_equal(occ, brute_occ);
        blocked += occ;
    }
    assert_true(hits > RAYS / 4);
    assert_true(blocked > 0);
    rt_intersection_release(&l);
    rt_scene_destroy(s);
}

/* Every item once, inside its leaf's box (items with a NaN side aside);
 * children inside their parents; at most RT_BVH_MAX_LEAF items a leaf. */
static void check_tree(const rt__bvh *bvh, const rt_box *boxes, size_t n)
{
    int *seen = calloc(n, sizeof *seen);
    size_t i;
    assert_int_equal(bvh->item_count, n);
    for (i = 0; i < bvh->node_count; i++) {
        const rt__bvh_node *nd = &bvh->nodes[i];
        if (nd->count > 0) {
            uint32_t k;
            assert_true(nd->count <= RT_BVH_MAX_LEAF);
            for (k = nd->index; k < nd->index + nd->count; k++) {
                const rt_box *b = &boxes[bvh->items[k]];
                double lo[3] = {b->lo.x, b->lo.y, b->lo.z}, hi[3] = {b->hi.x, b->hi.y, b->hi.z};
                int a;
                seen[bvh->items[k]]++;
                for (a = 0; a < 3; a++)
                    if (!isnan(lo[a]) && !isnan(hi[a]))
                        assert_true(nd->lo[a] <= lo[a] && nd->hi[a] >= hi[a]);
            }
        } else {
            const rt__bvh_node *l = &bvh->nodes[i + 1], *r = &bvh->nodes[nd->index];
            int a;
            assert_true(nd->index > i + 1 && nd->index < bvh->node_count);
            for (a = 0; a < 3; a++)
                assert_true(nd->lo[a] <= l->lo[a] && nd->lo[a] <= r->lo[a] &&
                            nd->hi[a] >= l->hi[a] && nd->hi[a] >= r->hi[a]);
        }
    }
    for (i = 0; i < n; i++)
        assert_int_equal(seen[i], 1);
    assert_true(bvh->node_count < 2 * n);
    free(seen);
}

static void bvh_tree_is_well_formed(void **state)
{
    enum { N = 5000 };
    rt_box *boxes = malloc(sizeof *boxes * N);
    rt__bvh bvh;
    size_t i;
    (void)state;
    for (i = 0; i < N; i++) {
        double x = uniform(-100, 100), y = uniform(-1, 1), z = uniform(-100, 100), e = uniform(0, 2);
        /* a tenth of them all at one place: the count split must handle it */
        if (i % 10 == 0) x = y = z = 5;
        boxes[i].lo = rt_vec3_make(x - e, y - e, z - e);
        boxes[i].hi = rt_vec3_make(x + e, y + e, z + e);
    }
    assert_int_equal(rt__bvh_build(&bvh, boxes, NULL, N), RT_OK);
    check_tree(&bvh, boxes, N);
    rt__bvh_release(&bvh);
    free(boxes);
}

/* The tree is the same for any number of threads, with and without costs:
 * enough boxes for the chunked top and several subtree tasks, a tenth of
 * them at one point and a few NaN and huge ones. */
static void bvh_is_the_same_for_any_thread_count(void **state)
{
    enum { N = 150000 };
    rt_box *boxes = malloc(sizeof *boxes * N);
    float *costs = malloc(sizeof *costs * N);
    const int threads[] = {2, 3, 8, 0};
    const float *cost_sets[2];
    size_t i, t, c;
    (void)state;
    for (i = 0; i < N; i++) {
        double x = uniform(-100, 100), y = uniform(-10, 10), z = uniform(-100, 100), e = uniform(0, 1);
        if (i % 10 == 0) x = y = z = 5;
        boxes[i].lo = rt_vec3_make(x - e, y - e, z - e);
        boxes[i].hi = rt_vec3_make(x + e, y + e, z + e);
        if (i % 1000 == 1) boxes[i].lo.x = NAN;
        if (i % 1000 == 2) boxes[i].hi = rt_vec3_make(1e300, 1e300, 1e300);
        costs[i] = (float)uniform(0.5, 4);
    }
    cost_sets[0] = NULL;
    cost_sets[1] = costs;
    for (c = 0; c < 2; c++) {
        rt__bvh one;
        assert_int_equal(rt__bvh_build_threads(&one, boxes, cost_sets[c], N, 1), RT_OK);
        assert_true(one.node_count > 1);
        check_tree(&one, boxes, N);
        for (t = 0; t < sizeof threads / sizeof *threads; t++) {
            rt__bvh many;
            assert_int_equal(rt__bvh_build_threads(&many, boxes, cost_sets[c], N, threads[t]), RT_OK);
            assert_int_equal(many.node_count, one.node_count);
            assert_int_equal(many.item_count, one.item_count);
            assert_memory_equal(many.nodes, one.nodes, one.node_count * sizeof *one.nodes);
            assert_memory_equal(many.items, one.items, one.item_count * sizeof *one.items);
            rt__bvh_release(&many);
        }
        rt__bvh_release(&one);
    }
    free(boxes);
    free(costs);
}

/* Out of memory at every allocation of a threaded build (a chunked top and
 * two subtree tasks): RT_ERR_OUT_OF_MEMORY, nothing leaked, and the tree of
 * the run that succeeds is the one of a single thread. */
static void bvh_threaded_build_survives_every_allocation_failure(void **state)
{
    enum { N = 40000 };
    rt_box *boxes = malloc(sizeof *boxes * N);
    fail_alloc fa;
    rt__bvh ref, bvh;
    long total, k;
    size_t i;
    (void)state;
    for (i = 0; i < N; i++) {
        double x = uniform(-100, 100), y = uniform(-100, 100), z = uniform(-100, 100);
        boxes[i].lo = rt_vec3_make(x - 1, y - 1, z - 1);
        boxes[i].hi = rt_vec3_make(x + 1, y + 1, z + 1);
    }
    memset(&fa, 0, sizeof fa);
    assert_int_equal(rt_set_allocator(fail_alloc_fn, &fa), RT_OK);
    fail_alloc_arm(&fa, 0);
    assert_int_equal(rt__bvh_build_threads(&ref, boxes, NULL, N, 1), RT_OK);
    fail_alloc_arm(&fa, 0);
    assert_int_equal(rt__bvh_build_threads(&bvh, boxes, NULL, N, 2), RT_OK);
    total = fa.requests;
    assert_true(total > 4);
    rt__bvh_release(&bvh);
    for (k = 1; k <= total; k++) {
        fail_alloc_arm(&fa, k);
        assert_int_equal(rt__bvh_build_threads(&bvh, boxes, NULL, N, 2), RT_ERR_OUT_OF_MEMORY);
        assert_true(bvh.nodes == NULL && bvh.items == NULL && bvh.node_count == 0);
        assert_int_equal(fa.live, 2);   /* ref's nodes and items only */
    }
    fail_alloc_arm(&fa, 0);
    assert_int_equal(rt__bvh_build_threads(&bvh, boxes, NULL, N, 2), RT_OK);
    assert_int_equal(bvh.node_count, ref.node_count);
    assert_memory_equal(bvh.nodes, ref.nodes, ref.node_count * sizeof *ref.nodes);
    rt__bvh_release(&bvh);
    rt__bvh_release(&ref);
    assert_int_equal(fa.live, 0);
    assert_int_equal(rt_set_allocator(NULL, NULL), RT_OK);
    free(boxes);
}

/* The prims' float boxes are the tightest outward roundings of the double
 * boxes: lo the largest float at or below the side, hi the smallest at or
 * above (infinite sides stay infinite), for sides of every magnitude and
 * sign, zeros, values between the floats' subnormals and beyond FLT_MAX. */
static void bvh_prims_are_rounded_outward_tightly(void **state)
{
    const double special[] = {0.0, -0.0, 1e-50, -1e-50, 1e-40, -1e-40, 1.0, -1.0, 0.1, -0.1,
                              (double)FLT_MAX, -(double)FLT_MAX, 1e39, -1e39, 1e300, -1e300,
                              INFINITY, -INFINITY};
    const size_t ns = sizeof special / sizeof *special;
    size_t i;
    (void)state;
    for (i = 0; i < ns + 200000; i++) {
        double v = i < ns ? special[i] : ldexp(uniform(-1, 1), (int)uniform(-160, 140));
        rt_box b;
        rt__bvh_prim p;
        float lo, hi;
        b.lo = rt_vec3_make(v, v, v);
        b.hi = b.lo;
        rt__bvh_prim_set(&p, &b, 7, 1.0f);
        lo = p.lo[i % 3];
        hi = p.hi[i % 3];
        assert_true(p.lo[0] == lo && p.lo[1] == lo && p.lo[2] == lo);
        assert_true((double)lo <= v && (double)hi >= v);
        if (isinf(v)) {
            assert_true(lo == v && hi == v);
        } else {
            assert_true((double)nextafterf(lo, INFINITY) > v);
            assert_true((double)nextafterf(hi, -INFINITY) < v);
        }
        assert_int_equal(p.id, 7);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bvh_closest_hit_and_shadows_match_brute_force),
        cmocka_unit_test(bvh_tree_is_well_formed),
        cmocka_unit_test(bvh_is_the_same_for_any_thread_count),
        cmocka_unit_test(bvh_threaded_build_survives_every_allocation_failure),
        cmocka_unit_test(bvh_prims_are_rounded_outward_tightly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
