/* Secondary rays start off the surface by the hit point's error bound:
 * 10⁶ rays spawned in random directions from random hits on every shape,
 * under random CTMs (scales 1e-6 … 1e7, anisotropy up to 1e4), must never
 * find their own surface again right where they start. */
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "shading/spawn.h"

static uint64_t rng = 2024;
static double uniform(void)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng >> 11) / 9007199254740992.0;
}
static double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }

static rt_vec3 random_unit(void)
{
    double z = between(-1, 1), a = between(0, 6.283185307179586), r = sqrt(1 - z * z);
    return rt_vec3_make(r * cos(a), r * sin(a), z);
}

enum { SHAPES = 12 };
static rt_status make_shape(int k, rt_object **o)
{
    switch (k) {
    case 0: return rt_object_create_sphere(o);
    case 1: return rt_object_create_cube(o);
    case 2: return rt_object_create_tapered_cylinder(1, 0, o);
    case 3: return rt_object_create_tapered_cylinder(0.5, 0, o);
    case 4: return rt_object_create_tapered_cylinder(0, 0, o);
    case 5: return rt_object_create_tapered_cylinder(1, RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP, o);
    case 6: return rt_object_create_plane(o);
    case 7: return rt_object_create_square(o);
    case 8: return rt_object_create_disk(o);
    case 9: return rt_object_create_torus(0.5, o);
    case 10: return rt_object_create_torus(0.1, o);
    default: return rt_object_create_torus(0.01, o);
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void spawn_never_self_intersects(void **state)
{
    const int per_shape = 1000000 / SHAPES + 1;
    rt_intersection l;
    long self = 0, spawned = 0, worst_k = -1;
    double max_offset_ulps = 0, *rel = malloc(sizeof(double) * 1000100), *ulp = malloc(sizeof(double) * 1000100);
    int k, i;
    (void)state;
    assert_non_null(rel);
    assert_non_null(ulp);
    rt_intersection_init(&l);
    for (k = 0; k < SHAPES; k++) {
        long shape_self = 0;
        for (i = 0; i < per_shape; i++) {
            rt_object *o = NULL;
            double s = pow(10, between(-6, 7)), size;
            rt_vec3 sc = rt_vec3_make(s * pow(1e4, uniform()), s * pow(1e4, uniform()), s * pow(1e4, uniform()));
            rt_mat4 S, R, T, RS, M;
            rt_vec3 target, gen;
            rt_ray r;
            rt_hitinfo h;
            double sx = sc.x, sy = sc.y, sz = sc.z, mn = fmin(sx, fmin(sy, sz));
            /* keep the anisotropy at 1e4 at most */
            if (fmax(sx, fmax(sy, sz)) > 1e4 * mn) {
                sx = fmin(sx, 1e4 * mn); sy = fmin(sy, 1e4 * mn); sz = fmin(sz, 1e4 * mn);
            }
            size = fmax(sx, fmax(sy, sz));
            S = rt_mat4_scale(rt_vec3_make(sx, sy, sz));
            R = rt_mat4_rotate(random_unit(), between(0, 6.3));
            T = rt_mat4_translate(rt_vec3_scale(random_unit(), between(0, 10) * size));
            RS = rt_mat4_mul(&R, &S);
            M = rt_mat4_mul(&T, &RS);
            assert_int_equal(make_shape(k, &o), RT_OK);
            assert_int_equal(rt_object_set_transform(o, &M), RT_OK);
            /* aim at a random point of the generic shape's box */
            gen = rt_vec3_make(between(-1, 1), between(-1, 1), k >= 2 && k <= 5 ? between(0, 1) : between(-1, 1));
            if (k >= 6 && k <= 8) gen.z = 0;
            if (k >= 9) gen.z *= 0.3;
            target = rt_mat4_transform_point(&M, gen);
            r.start = rt_vec3_add_scaled(target, random_unit(), 5 * size);
            r.dir = rt_vec3_scale(rt_vec3_sub(target, r.start), between(0.01, 100) / size);
            assert_int_equal(rt_object_hit(o, &r, &l), RT_OK);
            if (l.count == 0) {
                rt_object_destroy(o);
                i--;           /* a miss: draw another ray */
                continue;
            }
            h = l.hits[0];
            {
                double off = rt__spawn_offset(&r, &h);
                double p = fmax(fabs(h.point.x), fmax(fabs(h.point.y), fabs(h.point.z)));
                double ulps = off / (p * DBL_EPSILON);
                if (ulps > max_offset_ulps) max_offset_ulps = ulps;
                rel[spawned] = off / size;
                ulp[spawned] = ulps;
            }
            {
                rt_vec3 d = rt_vec3_scale(random_unit(), between(1e-3, 1e3) * size);
                rt_ray next = rt_ray_make(rt__spawn_origin(&r, &h, d), d);
                assert_int_equal(rt_object_hit(o, &next, &l), RT_OK);
                /* a hit within 1e-9 of the object's size is the surface
                 * met again at its start: a legitimate one that close needs
                 * a direction within ~1e-9 rad of the tangent plane */
                if (l.count > 0 && l.hits[0].t * rt_vec3_length(d) < 1e-9 * size)
                    shape_self++;
                spawned++;
            }
            rt_object_destroy(o);
        }
        if (shape_self > 0 && worst_k < 0)
            worst_k = k;
        self += shape_self;
        if (shape_self)
            print_message("shape %d: %ld self-intersections\n", k, shape_self);
    }
    qsort(rel, (size_t)spawned, sizeof *rel, cmp_double);
    qsort(ulp, (size_t)spawned, sizeof *ulp, cmp_double);
    print_message("%ld rays spawned, %ld self-intersections; offset in ulps of |p|: median %.3g, "
                  "99%% %.3g, max %.3g; relative to the object's size: median %.3g, max %.3g\n",
                  spawned, self, ulp[spawned / 2], ulp[spawned / 100 * 99], max_offset_ulps,
                  rel[spawned / 2], rel[spawned - 1]);
    free(rel);
    free(ulp);
    assert_true(spawned >= 1000000);
    assert_int_equal(self, 0);
    rt_intersection_release(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(spawn_never_self_intersects),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
