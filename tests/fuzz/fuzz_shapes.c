/*
 * libFuzzer target: the generic hit routines (rt/shapes.h), object
 * transforms and world hits (rt/object.h) of every shape and of boolean
 * objects (rt/csg.h), and scene queries, fed the input as doubles.
 *
 * The input is read as a stream of numbers.  Each number starts with a tag
 * byte: odd tags take the next 8 bytes as a raw IEEE double (any bit
 * pattern: NaN, infinities, subnormals, huge values), even tags take the
 * next 2 bytes as a small fixed-point value (int16 / 256), so that the
 * fuzzer also finds rays that actually hit the shapes.  Missing bytes read
 * as 0.
 *
 * Invariants checked (abort() on violation, which libFuzzer reports):
 *   - hit counts within the routine's maximum;
 *   - hit times finite, > 0 and non-decreasing; `object` NULL (generic) or
 *     the object hit (world);
 *   - a ray with a NaN, infinite or zero start/direction gives no hits and
 *     raises no divide-by-zero floating-point exception (nor overflow,
 *     unless its finite components are huge);
 *   - with moderate inputs (every number 0 or 1e-6 <= |x| <= 1e6: no
 *     overflow or underflow is then forced) hit points and normals are
 *     finite, world normals unit length;
 *   - a refused transform leaves the object's transform as it was;
 *   - boolean hit lists alternate entering / leaving;
 *   - scene queries return RT_OK with finite colours for moderate inputs.
 * Build and run: scripts/fuzz.sh (see docs/reliability.md).
 */
#include <fenv.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rt/rt.h"

typedef struct reader {
    const uint8_t *p;
    size_t n;
    int wild;        /* a value outside the moderate range was read */
} reader;

static uint8_t next_byte(reader *r)
{
    uint8_t b = 0;
    if (r->n > 0) {
        b = *r->p++;
        r->n--;
    }
    return b;
}

static double next_double(reader *r)
{
    uint8_t tag = next_byte(r);
    double v;
    if (tag & 1) {
        uint8_t b[8];
        size_t i;
        for (i = 0; i < 8; i++)
            b[i] = next_byte(r);
        memcpy(&v, b, sizeof v);
    } else {
        int16_t s;
        uint8_t b[2];
        b[0] = next_byte(r);
        b[1] = next_byte(r);
        memcpy(&s, b, sizeof s);
        v = s / 256.0;
    }
    if (!(v == 0 || (fabs(v) >= 1e-6 && fabs(v) <= 1e6)))
        r->wild = 1;
    return v;
}

static rt_vec3 next_vec(reader *r)
{
    rt_vec3 v;
    v.x = next_double(r);
    v.y = next_double(r);
    v.z = next_double(r);
    return v;
}

/* What is being checked, for the report of a failed check. */
static const char *where = "";

static void check_failed(int line, const char *what)
{
    fprintf(stderr, "fuzz_shapes: check failed at line %d: %s (%s)\n", line, what, where);
    abort();
}
#define CHECK(c) do { if (!(c)) check_failed(__LINE__, #c); } while (0)

static int finite_vec(rt_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }

static int degenerate(const rt_ray *ray)
{
    return !finite_vec(ray->start) || !finite_vec(ray->dir) ||
           (ray->dir.x == 0 && ray->dir.y == 0 && ray->dir.z == 0);
}

/* Largest finite component magnitude of the ray (0 if none). */
static double largest_finite(const rt_ray *ray)
{
    const double v[6] = {ray->start.x, ray->start.y, ray->start.z,
                         ray->dir.x, ray->dir.y, ray->dir.z};
    double m = 0;
    int i;
    for (i = 0; i < 6; i++)
        if (isfinite(v[i]) && fabs(v[i]) > m)
            m = fabs(v[i]);
    return m;
}

static void check_generic(const rt_ray *ray, const rt_hitinfo *h, int n, int max, int moderate)
{
    int i;
    CHECK(n >= 0 && n <= max);
    if (degenerate(ray))
        CHECK(n == 0);
    for (i = 0; i < n; i++) {
        CHECK(isfinite(h[i].t) && h[i].t > 0);
        CHECK(i == 0 || h[i].t >= h[i - 1].t);
        CHECK(h[i].object == NULL);
        CHECK(h[i].is_entering == 0 || h[i].is_entering == 1);
        if (moderate)
            CHECK(finite_vec(h[i].point) && finite_vec(h[i].normal));
    }
}

/* Every generic hit routine on the ray. */
static void fuzz_generic(const rt_ray *ray, double s, unsigned flags, double r, int moderate)
{
    rt_hitinfo h[RT_MAX_SHAPE_HITS];
    int deg = degenerate(ray);
    if (deg)
        feclearexcept(FE_ALL_EXCEPT);
    where = "rt_sphere_hit";
    check_generic(ray, h, rt_sphere_hit(ray, h), RT_SPHERE_MAX_HITS, moderate);
    where = "rt_tapered_cylinder_hit(s, flags)";
    check_generic(ray, h, rt_tapered_cylinder_hit(s, flags, ray, h), RT_TAPERED_CYLINDER_MAX_HITS, moderate);
    where = "rt_tapered_cylinder_hit(1, 0)";
    check_generic(ray, h, rt_tapered_cylinder_hit(1, 0, ray, h), RT_TAPERED_CYLINDER_MAX_HITS, moderate);
    where = "rt_tapered_cylinder_hit(0, 0)";
    check_generic(ray, h, rt_tapered_cylinder_hit(0, 0, ray, h), RT_TAPERED_CYLINDER_MAX_HITS, moderate);
    where = "rt_cube_hit";
    check_generic(ray, h, rt_cube_hit(ray, h), RT_CUBE_MAX_HITS, moderate);
    where = "rt_plane_hit";
    check_generic(ray, h, rt_plane_hit(ray, h), RT_PLANE_MAX_HITS, moderate);
    where = "rt_square_hit";
    check_generic(ray, h, rt_square_hit(ray, h), RT_PLANE_MAX_HITS, moderate);
    where = "rt_disk_hit";
    check_generic(ray, h, rt_disk_hit(ray, h), RT_PLANE_MAX_HITS, moderate);
    where = "rt_torus_hit(r)";
    check_generic(ray, h, rt_torus_hit(r, ray, h), RT_TORUS_MAX_HITS, moderate);
    where = "rt_torus_hit(0.25)";
    check_generic(ray, h, rt_torus_hit(0.25, ray, h), RT_TORUS_MAX_HITS, moderate);
    where = "floating-point flags of a degenerate ray";
    /* a degenerate ray raises no divide-by-zero, and no overflow unless
     * its finite components are themselves huge: the sphere's common path
     * squares the components of S × c (its division-free discriminant
     * a − |S × c|²) before it can see a NaN elsewhere in the ray, and with
     * components of 1e77 those squares reach 1e308 */
    if (deg)
        CHECK(!fetestexcept(largest_finite(ray) <= 1e75 ? FE_DIVBYZERO | FE_OVERFLOW
                                                         : FE_DIVBYZERO));
}

/* An affine matrix from 12 numbers (last row 0 0 0 1), or now and then all
 * 16 from the input so that bad last rows are tried too. */
static rt_mat4 next_matrix(reader *r)
{
    rt_mat4 m = rt_mat4_identity();
    int full = next_byte(r) == 0xff, i, j;
    for (i = 0; i < (full ? 4 : 3); i++)
        for (j = 0; j < 4; j++)
            m.m[i][j] = next_double(r);
    return m;
}

static int same_matrix(const rt_mat4 *a, const rt_mat4 *b)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            if (!(a->m[i][j] == b->m[i][j]))
                return 0;
    return 1;
}

static void set_transform_checked(rt_object *o, reader *r)
{
    rt_mat4 m = next_matrix(r), before, after, inv;
    CHECK(rt_object_get_transform(o, &before) == RT_OK);
    if (rt_object_set_transform(o, &m) != RT_OK) {
        CHECK(rt_object_get_transform(o, &after) == RT_OK);
        CHECK(memcmp(&before, &after, sizeof before) == 0);
    } else {
        CHECK(rt_object_get_inverse_transform(o, &inv) == RT_OK);
        CHECK(rt_mat4_inverse(&m, &after) == RT_OK);
        /* equal entry by entry (a translation + uniform scale is stored as
         * 5 numbers, so a zero may come back with the other sign) */
        CHECK(same_matrix(&inv, &after));
    }
}

static void check_world(const rt_object *o, const rt_ray *ray, rt_intersection *list,
                        int moderate)
{
    size_t i;
    CHECK(rt_object_hit(o, ray, list) == RT_OK);
    if (degenerate(ray))
        CHECK(list->count == 0);
    for (i = 0; i < list->count; i++) {
        const rt_hitinfo *h = &list->hits[i];
        CHECK(isfinite(h->t) && h->t > 0);
        CHECK(i == 0 || h->t >= list->hits[i - 1].t);
        CHECK(h->object != NULL);
        if (rt_object_shape(o) == RT_SHAPE_BOOLEAN) {
            CHECK(i == 0 || h->is_entering != list->hits[i - 1].is_entering);
        } else {
            CHECK(h->object == o);
        }
        if (moderate) {
            CHECK(finite_vec(h->point));
            if (finite_vec(h->normal)) {
                double len = rt_vec3_length(h->normal);
                CHECK(fabs(len - 1) < 1e-9);
            }
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader rd = {data, size, 0};
    rt_ray ray;
    double s, r;
    unsigned flags;
    rt_object *obj[7] = {0}, *a = NULL, *b = NULL, *c = NULL, *ab = NULL, *abc = NULL;
    rt_intersection list;
    rt_scene *scene = NULL;
    int i, moderate;
    rt_box box;

    ray.start = next_vec(&rd);
    ray.dir = next_vec(&rd);
    s = next_double(&rd);
    r = next_double(&rd);
    flags = next_byte(&rd) & 3u;
    moderate = !rd.wild;
    fuzz_generic(&ray, s, flags, r, moderate);

    /* objects of every shape, under transforms from the input */
    rt_intersection_init(&list);
    CHECK(rt_object_create_sphere(&obj[0]) == RT_OK);
    CHECK(rt_object_create_cube(&obj[1]) == RT_OK);
    CHECK(rt_object_create_plane(&obj[2]) == RT_OK);
    CHECK(rt_object_create_square(&obj[3]) == RT_OK);
    CHECK(rt_object_create_disk(&obj[4]) == RT_OK);
    if (rt_object_create_tapered_cylinder(s, flags, &obj[5]) != RT_OK) {
        CHECK(!(s >= 0 && s <= 1));
        CHECK(rt_object_create_tapered_cylinder(0.5, flags, &obj[5]) == RT_OK);
    }
    if (rt_object_create_torus(r, &obj[6]) != RT_OK) {
        CHECK(!(r > 0 && r < 1));
        CHECK(rt_object_create_torus(0.5, &obj[6]) == RT_OK);
    }
    for (i = 0; i < 7; i++) {
        static const char *const names[7] = {"sphere object", "cube object", "plane object",
                                             "square object", "disk object",
                                             "tapered cylinder object", "torus object"};
        where = names[i];
        set_transform_checked(obj[i], &rd);
        CHECK(rt_object_bounds(obj[i], &box) == RT_OK);
        moderate = moderate && !rd.wild;
        check_world(obj[i], &ray, &list, moderate);
    }

    /* (a op1 b) op2 c from three solids */
    where = "boolean object";
    CHECK(rt_object_create_sphere(&a) == RT_OK);
    CHECK(rt_object_create_cube(&b) == RT_OK);
    CHECK(rt_object_create_torus(0.4, &c) == RT_OK);
    set_transform_checked(a, &rd);
    set_transform_checked(b, &rd);
    set_transform_checked(c, &rd);
    CHECK(rt_object_create_csg((rt_csg_op)(next_byte(&rd) % 3), a, b, &ab) == RT_OK);
    CHECK(rt_object_create_csg((rt_csg_op)(next_byte(&rd) % 3), ab, c, &abc) == RT_OK);
    set_transform_checked(abc, &rd);
    moderate = moderate && !rd.wild;
    check_world(abc, &ray, &list, moderate);
    rt_intersection_release(&list);

    /* all of it in a scene, traced */
    where = "scene";
    CHECK(rt_scene_create(&scene) == RT_OK);
    for (i = 0; i < 7; i++)
        CHECK(rt_scene_add_object(scene, obj[i]) == RT_OK);
    CHECK(rt_scene_add_object(scene, abc) == RT_OK);
    {
        rt_light l;
        rt_color col;
        rt_hitinfo h;
        int found, occluded;
        l.position = next_vec(&rd);
        l.color = rt_color_make(1, 1, 1);
        moderate = moderate && !rd.wild;
        if (rt_scene_add_light(scene, &l) != RT_OK)
            CHECK(!finite_vec(l.position));
        CHECK(rt_scene_commit(scene) == RT_OK);
        CHECK(rt_scene_closest_hit(scene, &ray, &h, &found) == RT_OK);
        if (found)
            CHECK(isfinite(h.t) && h.t > 0 && h.object != NULL);
        if (degenerate(&ray))
            CHECK(!found);
        CHECK(rt_scene_occluded(scene, &ray, &occluded) == RT_OK);
        CHECK(rt_shade(scene, &ray, &col) == RT_OK);
        if (moderate)
            CHECK(isfinite(col.r) && isfinite(col.g) && isfinite(col.b));
    }
    rt_scene_destroy(scene);
    return 0;
}
