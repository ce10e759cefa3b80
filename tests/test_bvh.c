/* The BVH: built at commit, it must give exactly the brute-force answers. */
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "scene/bvh.h"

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

static void bvh_tree_is_well_formed(void **state)
{
    enum { N = 5000 };
    rt_box *boxes = malloc(sizeof *boxes * N);
    int *seen = calloc(N, sizeof *seen);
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
    assert_int_equal(rt__bvh_build(&bvh, boxes, N), RT_OK);
    assert_int_equal(bvh.item_count, N);
    for (i = 0; i < bvh.node_count; i++) {
        const rt__bvh_node *n = &bvh.nodes[i];
        if (n->count > 0) {
            uint32_t k;
            assert_true(n->count <= 8);
            for (k = n->index; k < n->index + n->count; k++) {
                const rt_box *b = &boxes[bvh.items[k]];
                seen[bvh.items[k]]++;
                /* every item's box inside its leaf's box */
                assert_true(n->lo[0] <= b->lo.x && n->hi[0] >= b->hi.x);
                assert_true(n->lo[1] <= b->lo.y && n->hi[2] >= b->hi.z);
            }
        } else {
            const rt__bvh_node *l = &bvh.nodes[i + 1], *r = &bvh.nodes[n->index];
            int a;
            assert_true(n->index > i + 1 && n->index < bvh.node_count);
            for (a = 0; a < 3; a++)
                assert_true(n->lo[a] <= l->lo[a] && n->lo[a] <= r->lo[a] &&
                            n->hi[a] >= l->hi[a] && n->hi[a] >= r->hi[a]);
        }
    }
    for (i = 0; i < N; i++)
        assert_int_equal(seen[i], 1);
    assert_true(bvh.node_count < 2 * N);
    rt__bvh_release(&bvh);
    free(boxes);
    free(seen);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bvh_closest_hit_and_shadows_match_brute_force),
        cmocka_unit_test(bvh_tree_is_well_formed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
