/* Every shape under non-uniform scale + rotation + translation: world hit
 * points lie on the transformed surface and world normals are the
 * transformed surface's outward normals, checked against a gradient of the
 * implicit function taken numerically in world space (independent of the
 * M⁻ᵀ formula rt uses). */
#include "test_util.h"
#include "rt/rt.h"

static uint64_t rng = 77;
static double between(double lo, double hi)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * ((double)(rng >> 11) / 9007199254740992.0);
}

/* Implicit functions of the generic shapes' surfaces (negative inside),
 * for the surface a hit is on. */
static double implicit(int shape, int surface, rt_vec3 p)
{
    switch (shape) {
    case 0: return p.x * p.x + p.y * p.y + p.z * p.z - 1;
    case 1: {   /* cube: the face of the hit */
        double v[6] = {p.x - 1, -p.x - 1, p.y - 1, -p.y - 1, p.z - 1, -p.z - 1};
        return v[surface];
    }
    case 2: case 3: {   /* tapered cylinder s = 1 / 0.5 */
        double s = shape == 2 ? 1 : 0.5, r = 1 + (s - 1) * p.z;
        if (surface == RT_CYL_SIDE) return sqrt(p.x * p.x + p.y * p.y) - r;
        return surface == RT_CYL_BASE ? -p.z : p.z - 1;
    }
    default: {  /* torus r = 0.3, as the tube distance */
        double rho = sqrt(p.x * p.x + p.y * p.y) - 1;
        return sqrt(rho * rho + p.z * p.z) - 0.3;
    }
    }
}

static rt_status make(int shape, rt_object **o)
{
    switch (shape) {
    case 0: return rt_object_create_sphere(o);
    case 1: return rt_object_create_cube(o);
    case 2: return rt_object_create_tapered_cylinder(1, 0, o);
    case 3: return rt_object_create_tapered_cylinder(0.5, 0, o);
    default: return rt_object_create_torus(0.3, o);
    }
}

static void transformed_shapes_hit_points_and_normals(void **state)
{
    int shape, i, checked = 0;
    rt_intersection l;
    (void)state;
    rt_intersection_init(&l);
    for (shape = 0; shape < 5; shape++) {
        for (i = 0; i < 400; i++) {
            rt_object *o = NULL;
            rt_mat4 S = rt_mat4_scale(rt_vec3_make(between(0.2, 3), between(0.2, 3), between(0.2, 3)));
            rt_mat4 R = rt_mat4_rotate(rt_vec3_make(between(-1, 1), between(-1, 1), between(-1, 1)),
                                       between(0, 6));
            rt_mat4 T = rt_mat4_translate(rt_vec3_make(between(-5, 5), between(-5, 5), between(-5, 5)));
            rt_mat4 RS = rt_mat4_mul(&R, &S), M = rt_mat4_mul(&T, &RS), inv;
            rt_vec3 aim = rt_mat4_transform_point(&M, rt_vec3_make(between(-0.8, 0.8), between(-0.8, 0.8),
                                                                   shape == 2 || shape == 3 ? between(0.1, 0.9)
                                                                                            : between(-0.2, 0.2)));
            rt_ray r;
            size_t k;
            assert_int_equal(make(shape, &o), RT_OK);
            assert_int_equal(rt_object_set_transform(o, &M), RT_OK);
            assert_int_equal(rt_mat4_inverse(&M, &inv), RT_OK);
            r.start = rt_vec3_add(aim, rt_vec3_make(between(-20, 20), between(-20, 20), between(-20, 20)));
            r.dir = rt_vec3_scale(rt_vec3_sub(aim, r.start), between(0.1, 10));
            assert_int_equal(rt_object_hit(o, &r, &l), RT_OK);
            for (k = 0; k < l.count; k++) {
                const rt_hitinfo *h = &l.hits[k];
                rt_vec3 g = rt_mat4_transform_point(&inv, h->point), grad;
                double e = 1e-6, scale = rt_vec3_length(rt_vec3_sub(h->point, r.start)) + 10;
                /* on the surface */
                assert_near(implicit(shape, h->surface, g), 0, 1e-12 * scale);
                /* the world gradient of F(M⁻¹ x) by central differences */
                {
                    rt_vec3 ex = {e, 0, 0}, ey = {0, e, 0}, ez = {0, 0, e};
#define F(d) implicit(shape, h->surface, rt_mat4_transform_point(&inv, rt_vec3_add(h->point, d)))
                    grad = rt_vec3_make(F(ex) - F(rt_vec3_neg(ex)), F(ey) - F(rt_vec3_neg(ey)),
                                        F(ez) - F(rt_vec3_neg(ez)));
#undef F
                }
                grad = rt_vec3_normalize(grad);
                assert_near(rt_vec3_length(h->normal), 1, 1e-14);
                assert_true(rt_vec3_dot(grad, h->normal) > 1 - 1e-6);   /* outward, same direction */
                assert_true(h->is_entering == (rt_vec3_dot(h->normal, r.dir) < 0));
                checked++;
            }
            rt_object_destroy(o);
        }
    }
    rt_intersection_release(&l);
    assert_true(checked > 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(transformed_shapes_hit_points_and_normals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
