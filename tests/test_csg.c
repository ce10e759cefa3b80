/* Boolean objects: union, intersection, difference on hit lists. */
#include <stdlib.h>
#include "test_util.h"
#include "rt/csg.h"
#include "rt/render.h"

static rt_object *sphere(double x, double y, double z, double r)
{
    rt_object *o = NULL;
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(x, y, z));
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(r, r, r));
    rt_mat4 m = rt_mat4_mul(&t, &s);
    assert_int_equal(rt_object_create_sphere(&o), RT_OK);
    assert_int_equal(rt_object_set_transform(o, &m), RT_OK);
    return o;
}

static rt_object *csg(rt_csg_op op, rt_object *a, rt_object *b)
{
    rt_object *o = NULL;
    assert_int_equal(rt_object_create_csg(op, a, b, &o), RT_OK);
    return o;
}

/* the hits of `o` along the x axis from x = -5 */
static void hits_along_x(const rt_object *o, double y, rt_intersection *list)
{
    rt_ray r = rt_ray_make(rt_vec3_make(-5, y, 0), rt_vec3_make(1, 0, 0));
    assert_int_equal(rt_object_hit(o, &r, list), RT_OK);
}

static void csg_union_of_overlapping_spheres_hits_outer_surfaces(void **state)
{
    rt_object *u = csg(RT_CSG_UNION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_intersection l;
    (void)state;
    rt_intersection_init(&l);
    hits_along_x(u, 0, &l);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 3.5, 1);
    assert_ulps(l.hits[1].t, 6.5, 1);
    assert_true(l.hits[0].is_entering && !l.hits[1].is_entering);
    assert_vec_near(l.hits[0].normal, -1, 0, 0, 1e-15);
    assert_vec_near(l.hits[1].normal, 1, 0, 0, 1e-15);
    assert_vec_near(l.hits[1].point, 1.5, 0, 0, 1e-15);
    rt_intersection_release(&l);
    rt_object_destroy(u);
}

static void csg_intersection_of_spheres_is_the_lens(void **state)
{
    rt_object *a = sphere(-0.5, 0, 0, 1), *b = sphere(0.5, 0, 0, 1);
    rt_object *i = csg(RT_CSG_INTERSECTION, a, b);
    rt_intersection l;
    (void)state;
    rt_intersection_init(&l);
    hits_along_x(i, 0, &l);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 4.5, 1);     /* b's surface at x = -0.5 */
    assert_ulps(l.hits[1].t, 5.5, 1);     /* a's surface at x = +0.5 */
    assert_ptr_equal(l.hits[0].object, b);
    assert_ptr_equal(l.hits[1].object, a);
    assert_vec_near(l.hits[0].normal, -1, 0, 0, 1e-15);
    assert_vec_near(l.hits[1].normal, 1, 0, 0, 1e-15);
    rt_intersection_release(&l);
    rt_object_destroy(i);
}

static void csg_difference_flips_normals_of_the_carved_surface(void **state)
{
    rt_object *a = sphere(-0.5, 0, 0, 1), *b = sphere(0.5, 0, 0, 1);
    rt_object *d = csg(RT_CSG_DIFFERENCE, a, b);
    rt_intersection l;
    (void)state;
    rt_intersection_init(&l);
    hits_along_x(d, 0, &l);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 3.5, 1);
    assert_ulps(l.hits[1].t, 4.5, 1);     /* leaves through b's surface */
    assert_ptr_equal(l.hits[1].object, b);
    assert_false(l.hits[1].is_entering);
    /* b's outward normal there is -x; as the result's surface it is +x */
    assert_vec_near(l.hits[1].normal, 1, 0, 0, 1e-15);
    rt_intersection_release(&l);
    rt_object_destroy(d);
}

static void csg_ray_starting_inside_an_operand(void **state)
{
    rt_object *u = csg(RT_CSG_UNION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_intersection l;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 0), rt_vec3_make(2, 0, 0));
    (void)state;
    rt_intersection_init(&l);
    assert_int_equal(rt_object_hit(u, &r, &l), RT_OK);
    assert_int_equal(l.count, 1);
    assert_ulps(l.hits[0].t, 0.75, 1);
    assert_false(l.hits[0].is_entering);
    rt_intersection_release(&l);
    rt_object_destroy(u);
}

static void csg_difference_whose_hole_encloses_the_ray_origin(void **state)
{
    /* a shell: radius 2 minus radius 1, ray from the centre */
    rt_object *d = csg(RT_CSG_DIFFERENCE, sphere(0, 0, 0, 2), sphere(0, 0, 0, 1));
    rt_intersection l;
    rt_ray r = rt_ray_make(rt_vec3_make(0, 0, 0), rt_vec3_make(1, 0, 0));
    (void)state;
    rt_intersection_init(&l);
    assert_int_equal(rt_object_hit(d, &r, &l), RT_OK);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 1.0, 1);
    assert_true(l.hits[0].is_entering);
    assert_vec_near(l.hits[0].normal, -1, 0, 0, 1e-15);  /* the inner wall faces the centre */
    assert_ulps(l.hits[1].t, 2.0, 1);
    assert_false(l.hits[1].is_entering);
    rt_intersection_release(&l);
    rt_object_destroy(d);
}

static void csg_nested_and_transformed_booleans(void **state)
{
    /* ((a ∪ b) − c) moved by +10 in y: a, b as before, c a sphere of
     * radius 0.25 at the origin of the union */
    rt_object *u = csg(RT_CSG_UNION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_object *d = csg(RT_CSG_DIFFERENCE, u, sphere(0, 0, 0, 0.25));
    rt_mat4 m = rt_mat4_translate(rt_vec3_make(0, 10, 0));
    rt_intersection l;
    (void)state;
    assert_int_equal(rt_object_set_transform(d, &m), RT_OK);
    rt_intersection_init(&l);
    hits_along_x(d, 10, &l);
    assert_int_equal(l.count, 4);
    assert_ulps(l.hits[0].t, 3.5, 1);
    assert_ulps(l.hits[1].t, 4.75, 1);
    assert_ulps(l.hits[2].t, 5.25, 1);
    assert_ulps(l.hits[3].t, 6.5, 1);
    assert_vec_near(l.hits[1].point, -0.25, 10, 0, 1e-15);
    assert_vec_near(l.hits[1].normal, 1, 0, 0, 1e-15);
    assert_vec_near(l.hits[2].normal, -1, 0, 0, 1e-15);
    assert_true(l.hits[2].is_entering);
    hits_along_x(d, 0, &l);
    assert_int_equal(l.count, 0);
    rt_intersection_release(&l);
    rt_object_destroy(d);
}

static rt_object *cube_with(const rt_mat4 *m)
{
    rt_object *o = NULL;
    assert_int_equal(rt_object_create_cube(&o), RT_OK);
    assert_int_equal(rt_object_set_transform(o, m), RT_OK);
    return o;
}

static void csg_cube_minus_coincident_cube_is_empty(void **state)
{
    /* the same cube, once as is and once turned a quarter about z (same
     * solid, different transform and hit faces): no ray may hit the result */
    rt_mat4 id = rt_mat4_identity(), q = rt_mat4_rotate(rt_vec3_make(0, 0, 1), 1.5707963267948966);
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(0.3, 0.3, 0.3)), qs = rt_mat4_mul(&q, &s);
    rt_object *d1 = csg(RT_CSG_DIFFERENCE, cube_with(&id), cube_with(&q));
    rt_object *d2 = csg(RT_CSG_DIFFERENCE, cube_with(&s), cube_with(&qs));
    rt_intersection l;
    uint64_t seed = 7;
    int i, k;
    (void)state;
    rt_intersection_init(&l);
    for (i = 0; i < 20000; i++) {
        double v[6];
        rt_ray r;
        for (k = 0; k < 6; k++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            v[k] = ((double)(seed >> 11) / 9007199254740992.0) * 4 - 2;
        }
        r = rt_ray_make(rt_vec3_make(v[0] * 3, v[1] * 3, v[2] * 3), rt_vec3_make(v[3], v[4], v[5]));
        assert_int_equal(rt_object_hit(d1, &r, &l), RT_OK);
        assert_int_equal(l.count, 0);
        r.start = rt_vec3_scale(r.start, 0.3);
        assert_int_equal(rt_object_hit(d2, &r, &l), RT_OK);
        assert_int_equal(l.count, 0);
    }
    rt_intersection_release(&l);
    rt_object_destroy(d1);
    rt_object_destroy(d2);
}

static rt_object *cube_minus_flush_cylinder(void)
{
    /* a cylinder of radius 0.5 from z = -1 to z = 1: flush with two faces */
    rt_mat4 id = rt_mat4_identity();
    rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 0, -1));
    rt_mat4 s = rt_mat4_scale(rt_vec3_make(0.5, 0.5, 2)), ts = rt_mat4_mul(&t, &s);
    rt_object *cyl = NULL;
    assert_int_equal(rt_object_create_tapered_cylinder(1, 0, &cyl), RT_OK);
    assert_int_equal(rt_object_set_transform(cyl, &ts), RT_OK);
    return csg(RT_CSG_DIFFERENCE, cube_with(&id), cyl);
}

static void csg_cylinder_cut_flush_with_faces_leaves_a_clean_hole(void **state)
{
    rt_object *d = cube_minus_flush_cylinder();
    rt_intersection l;
    int i;
    (void)state;
    rt_intersection_init(&l);
    for (i = 0; i < 400; i++) {
        /* rays parallel to the hole, inside it: no hit at all */
        double a = i * 0.0157, rad = 0.49 * (i % 20) / 20.0;
        rt_ray r = rt_ray_make(rt_vec3_make(rad * cos(a), rad * sin(a), 5), rt_vec3_make(0, 0, -1));
        assert_int_equal(rt_object_hit(d, &r, &l), RT_OK);
        assert_int_equal(l.count, 0);
    }
    {
        rt_ray r = rt_ray_make(rt_vec3_make(0.75, 0, 5), rt_vec3_make(0, 0, -1));
        assert_int_equal(rt_object_hit(d, &r, &l), RT_OK);
        assert_int_equal(l.count, 2);
        assert_ulps(l.hits[0].t, 4, 1);
        assert_ulps(l.hits[1].t, 6, 1);
        /* across the hole: enter the cube, leave into the hole (carved wall,
         * normal toward the axis flipped outward of the result), and back */
        r = rt_ray_make(rt_vec3_make(-5, 0, 0.3), rt_vec3_make(1, 0, 0));
        assert_int_equal(rt_object_hit(d, &r, &l), RT_OK);
        assert_int_equal(l.count, 4);
        assert_ulps(l.hits[1].t, 4.5, 1);
        assert_vec_near(l.hits[1].normal, 1, 0, 0, 1e-15);
        assert_int_equal(l.hits[1].surface, RT_CYL_SIDE);
    }
    rt_intersection_release(&l);
    rt_object_destroy(d);
}

static void csg_coincident_cubes_render_without_speckles(void **state)
{
    enum { W = 64, H = 48 };
    rt_mat4 id = rt_mat4_identity(), q = rt_mat4_rotate(rt_vec3_make(0, 1, 0), 3.141592653589793);
    rt_scene *s = NULL;
    rt_camera cam;
    rt_render_options o;
    float *img = malloc(sizeof(float) * W * H * 3);
    int i, speckled = 0;
    rt_light l = {{4, 5, 6}, {1, 1, 1}};
    (void)state;
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, csg(RT_CSG_DIFFERENCE, cube_with(&id), cube_with(&q))), RT_OK);
    assert_int_equal(rt_scene_add_light(s, &l), RT_OK);
    assert_int_equal(rt_scene_set_background(s, rt_color_make(0.25, 0.5, 0.75)), RT_OK);
    assert_int_equal(rt_scene_commit(s), RT_OK);
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(3, 2.5, 4), rt_vec3_make(0, 0, 0),
                                       rt_vec3_make(0, 1, 0), 45, (double)W / H), RT_OK);
    rt_render_options_init(&o, W, H);
    assert_int_equal(rt_render(s, &cam, &o, img), RT_OK);
    for (i = 0; i < W * H; i++)
        if (img[3 * i] != 0.25f || img[3 * i + 1] != 0.5f || img[3 * i + 2] != 0.75f)
            speckled++;
    assert_int_equal(speckled, 0);
    free(img);
    rt_scene_destroy(s);
}

static void csg_bad_operands_are_refused_and_left_with_the_caller(void **state)
{
    rt_object *a = sphere(0, 0, 0, 1), *b = sphere(1, 0, 0, 1), *sq = NULL, *out = NULL, *u, *c;
    rt_scene *s = NULL;
    (void)state;
    assert_int_equal(rt_object_create_square(&sq), RT_OK);
    assert_int_equal(rt_object_create_csg(RT_CSG_UNION, a, a, &out), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_csg(RT_CSG_UNION, a, sq, &out), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_csg((rt_csg_op)7, a, b, &out), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_object_create_csg(RT_CSG_UNION, a, b, NULL), RT_ERR_INVALID_ARGUMENT);
    assert_null(out);
    u = csg(RT_CSG_UNION, a, b);
    /* a now belongs to u */
    c = sphere(2, 0, 0, 1);
    assert_int_equal(rt_object_create_csg(RT_CSG_UNION, a, c, &out), RT_ERR_ALREADY_OWNED);
    assert_null(out);
    rt_object_destroy(c);
    assert_int_equal(rt_scene_create(&s), RT_OK);
    assert_int_equal(rt_scene_add_object(s, a), RT_ERR_ALREADY_OWNED);
    assert_int_equal(rt_scene_add_object(s, u), RT_OK);
    rt_object_destroy(sq);
    rt_scene_destroy(s);       /* frees u, a and b */
}

static void csg_bounds_follow_the_operator(void **state)
{
    rt_object *i = csg(RT_CSG_INTERSECTION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_object *d = csg(RT_CSG_DIFFERENCE, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_object *u = csg(RT_CSG_UNION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    rt_box b;
    (void)state;
    assert_int_equal(rt_object_bounds(i, &b), RT_OK);
    assert_vec_near(b.lo, -0.5, -1, -1, 0);
    assert_vec_near(b.hi, 0.5, 1, 1, 0);
    assert_int_equal(rt_object_bounds(d, &b), RT_OK);
    assert_vec_near(b.lo, -1.5, -1, -1, 0);
    assert_vec_near(b.hi, 0.5, 1, 1, 0);
    assert_int_equal(rt_object_bounds(u, &b), RT_OK);
    assert_vec_near(b.hi, 1.5, 1, 1, 0);
    rt_object_destroy(i);
    rt_object_destroy(d);
    rt_object_destroy(u);
}

static void csg_deep_nesting_grows_the_hit_list(void **state)
{
    /* a union of 40 disjoint spheres in a row: 80 hits, more than any fixed
     * buffer of the hit path holds */
    rt_object *o = sphere(0, 0, 0, 0.25);
    rt_intersection l;
    int i;
    (void)state;
    for (i = 1; i < 40; i++)
        o = csg(RT_CSG_UNION, o, sphere(i, 0, 0, 0.25));
    rt_intersection_init(&l);
    hits_along_x(o, 0, &l);
    assert_int_equal(l.count, 80);
    for (i = 0; i < 40; i++) {
        assert_near(l.hits[2 * i].t, 5 + i - 0.25, 1e-13);
        assert_near(l.hits[2 * i + 1].t, 5 + i + 0.25, 1e-13);
    }
    rt_intersection_release(&l);
    rt_object_destroy(o);
}

/* A half-space z < 1 (a plane moved up by 1): an operand that a ray can be
 * in without ever crossing it. */
static rt_object *half_space_below_1(void)
{
    rt_object *o = NULL;
    rt_mat4 up = rt_mat4_translate(rt_vec3_make(0, 0, 1));
    assert_int_equal(rt_object_create_plane(&o), RT_OK);
    assert_int_equal(rt_object_set_transform(o, &up), RT_OK);
    return o;
}

/* An intersection or difference skips its second operand when the ray is
 * never in the first (no hit, not starting inside): only then. */
static void csg_second_operand_skipped_only_when_it_cannot_matter(void **state)
{
    rt_intersection l;
    rt_object *o;
    int op;
    (void)state;
    rt_intersection_init(&l);
    for (op = 0; op < 3; op++) {
        /* the first operand missed: a union still has the second's hits */
        o = csg((rt_csg_op)op, sphere(0, 10, 0, 1), sphere(0, 0, 0, 1));
        hits_along_x(o, 0, &l);
        if (op == RT_CSG_UNION) {
            assert_int_equal(l.count, 2);
            assert_ulps(l.hits[0].t, 4.0, 1);
            assert_ulps(l.hits[1].t, 6.0, 1);
        } else {
            assert_int_equal(l.count, 0);
        }
        rt_object_destroy(o);
    }
    /* a first operand the ray is in all along, with no crossing: the
     * second decides */
    o = csg(RT_CSG_INTERSECTION, half_space_below_1(), sphere(0, 0, 0, 1));
    hits_along_x(o, 0, &l);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 4.0, 1);
    assert_true(l.hits[0].is_entering);
    assert_ulps(l.hits[1].t, 6.0, 1);
    rt_object_destroy(o);
    o = csg(RT_CSG_DIFFERENCE, half_space_below_1(), sphere(0, 0, 0, 1));
    hits_along_x(o, 0, &l);
    assert_int_equal(l.count, 2);
    assert_ulps(l.hits[0].t, 4.0, 1);
    assert_false(l.hits[0].is_entering);
    assert_ulps(l.hits[1].t, 6.0, 1);
    assert_true(l.hits[1].is_entering);
    rt_object_destroy(o);
    /* the same one level down: (half-space ∩ big sphere) − small sphere,
     * the ray starting inside the intersection and meeting only the small
     * sphere */
    o = csg(RT_CSG_DIFFERENCE,
            csg(RT_CSG_INTERSECTION, half_space_below_1(), sphere(0, 0, 0, 100)),
            sphere(0, 0, 0, 1));
    hits_along_x(o, 0, &l);
    assert_int_equal(l.count, 3);
    assert_ulps(l.hits[0].t, 4.0, 1);
    assert_false(l.hits[0].is_entering);
    assert_ulps(l.hits[1].t, 6.0, 1);
    assert_ulps(l.hits[2].t, 105.0, 1);
    rt_object_destroy(o);
    rt_intersection_release(&l);
}

/* The decisive operand of a boolean whose other operand gives no list:
 * built anew for each use (k: a sphere, met tangentially by the ray at
 * y = 1; a lens; a box with a bite out of it). */
static rt_object *decider(int k)
{
    rt_object *c = NULL;
    if (k == 0)
        return sphere(0, 0, 0, 1);
    if (k == 1)
        return csg(RT_CSG_INTERSECTION, sphere(-0.5, 0, 0, 1), sphere(0.5, 0, 0, 1));
    assert_int_equal(rt_object_create_cube(&c), RT_OK);
    return csg(RT_CSG_DIFFERENCE, c, sphere(1, 1, 0, 0.8));
}

/* When one operand gives no hits and its state leaves the result to the
 * other (a ∪ or − with the ray never in b, a ∩ with the ray always in the
 * other, either side of a union or an intersection), the result is the
 * other's list as it is alone; when its state decides everything (∩ with
 * the ray never in it, a − b with the ray always in b) there are no hits.
 * Rays along x at heights up to and past the tangent y = 1, in the plane
 * z = 0.3 (inside half_space_below_1 all along, never crossing it). */
static void csg_one_sided_results_are_the_operand_alone(void **state)
{
    rt_intersection l, ref;
    int k, c, yi;
    (void)state;
    rt_intersection_init(&l);
    rt_intersection_init(&ref);
    for (k = 0; k < 3; k++)
        for (c = 0; c < 8; c++) {
            rt_object *alone = decider(k), *o = NULL;
            int empty = 0;
            switch (c) {
            case 0: o = csg(RT_CSG_UNION, decider(k), sphere(0, 50, 0, 1)); break;
            case 1: o = csg(RT_CSG_DIFFERENCE, decider(k), sphere(0, 50, 0, 1)); break;
            case 2: o = csg(RT_CSG_UNION, sphere(0, 50, 0, 1), decider(k)); break;
            case 3: o = csg(RT_CSG_INTERSECTION, decider(k), half_space_below_1()); break;
            case 4: o = csg(RT_CSG_INTERSECTION, half_space_below_1(), decider(k)); break;
            case 5: /* the box met, the sphere missed: b collected, no list */
                o = csg(RT_CSG_DIFFERENCE, decider(k), sphere(0, 1.95, 0, 0.6)); break;
            case 6: o = csg(RT_CSG_INTERSECTION, decider(k), sphere(0, 1.95, 0, 0.6));
                empty = 1; break;
            default: o = csg(RT_CSG_DIFFERENCE, decider(k), half_space_below_1());
                empty = 1; break;
            }
            for (yi = 0; yi <= 24; yi++) {
                double y = yi == 24 ? 1.0 : -1.2 + 0.1 * yi;
                rt_ray r = rt_ray_make(rt_vec3_make(-5, y, 0.3), rt_vec3_make(1, 0, 0));
                size_t i;
                if (yi == 24)   /* tangent to the sphere (and a lens face) */
                    r.start.z = 0;
                assert_int_equal(rt_object_hit(o, &r, &l), RT_OK);
                assert_int_equal(rt_object_hit(alone, &r, &ref), RT_OK);
                if (empty || (k == 0 && yi == 24)) {
                    /* (tangent: the sphere's alone gives its double root
                     * twice, a boolean one tie group that changes nothing) */
                    assert_int_equal(l.count, 0);
                    continue;
                }
                assert_int_equal(l.count, ref.count);
                for (i = 0; i < l.count; i++) {
                    assert_true(l.hits[i].t == ref.hits[i].t);
                    assert_int_equal(l.hits[i].is_entering, ref.hits[i].is_entering);
                    assert_int_equal(l.hits[i].surface, ref.hits[i].surface);
                    assert_vec_near(l.hits[i].normal, ref.hits[i].normal.x, ref.hits[i].normal.y,
                                    ref.hits[i].normal.z, 1e-15);
                }
            }
            rt_object_destroy(o);
            rt_object_destroy(alone);
        }
    rt_intersection_release(&l);
    rt_intersection_release(&ref);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(csg_union_of_overlapping_spheres_hits_outer_surfaces),
        cmocka_unit_test(csg_intersection_of_spheres_is_the_lens),
        cmocka_unit_test(csg_difference_flips_normals_of_the_carved_surface),
        cmocka_unit_test(csg_ray_starting_inside_an_operand),
        cmocka_unit_test(csg_difference_whose_hole_encloses_the_ray_origin),
        cmocka_unit_test(csg_nested_and_transformed_booleans),
        cmocka_unit_test(csg_cube_minus_coincident_cube_is_empty),
        cmocka_unit_test(csg_cylinder_cut_flush_with_faces_leaves_a_clean_hole),
        cmocka_unit_test(csg_coincident_cubes_render_without_speckles),
        cmocka_unit_test(csg_bad_operands_are_refused_and_left_with_the_caller),
        cmocka_unit_test(csg_bounds_follow_the_operator),
        cmocka_unit_test(csg_deep_nesting_grows_the_hit_list),
        cmocka_unit_test(csg_second_operand_skipped_only_when_it_cannot_matter),
        cmocka_unit_test(csg_one_sided_results_are_the_operand_alone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
