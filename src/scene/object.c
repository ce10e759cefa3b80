/* rt_object: a generic shape placed by a CTM, with a material. */
#include <string.h>
#include "scene/object.h"
#include "scene/intersection.h"
#include "shading/material.h"

/* The material every object starts with (rt_material_init's); its count
 * is never used: it is static and never freed. */
rt__material_ref rt__default_material = {
    {{0.1, 0.1, 0.1}, {0.7, 0.7, 0.7}, {0, 0, 0}, {0, 0, 0}, 1, {0, 0, 0}, {0, 0, 0}, 1, 0},
    2 /* no specular */, 0};

void rt__material_release(rt__material_ref *m)
{
    if (m != &rt__default_material && --m->refs == 0)
        rt__free(m);
}

void rt__object_init(rt_object *o, rt_shape_kind kind)
{
    memset(o, 0, sizeof *o);
    o->kind = (unsigned char)kind;
    o->casts_shadow = 1;
    o->x.sim.s = o->x.sim.inv_s = 1;
    o->mat = &rt__default_material;
    o->world_cond = 1;
}

static rt_status object_new(rt_shape_kind kind, double param, unsigned flags,
                            rt_object **out)
{
    rt_object *o;
    if (out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    o = rt__malloc_sized(sizeof *o);
    if (o == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    rt__object_init(o, kind);
    o->u.param = param;
    o->flags = (unsigned char)flags;
    *out = o;
    return RT_OK;
}

rt_status rt_object_create_sphere(rt_object **out) { return object_new(RT_SHAPE_SPHERE, 0, 0, out); }
rt_status rt_object_create_cube(rt_object **out) { return object_new(RT_SHAPE_CUBE, 0, 0, out); }
rt_status rt_object_create_plane(rt_object **out) { return object_new(RT_SHAPE_PLANE, 0, 0, out); }
rt_status rt_object_create_square(rt_object **out) { return object_new(RT_SHAPE_SQUARE, 0, 0, out); }
rt_status rt_object_create_disk(rt_object **out) { return object_new(RT_SHAPE_DISK, 0, 0, out); }

rt_status rt_object_create_tapered_cylinder(double s, unsigned flags, rt_object **out)
{
    if (!(s >= 0 && s <= 1) || (flags & ~(RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP)) != 0)
        return RT_ERR_INVALID_ARGUMENT;
    return object_new(RT_SHAPE_TAPERED_CYLINDER, s, flags, out);
}

rt_status rt_object_create_torus(double r, rt_object **out)
{
    if (!(r > 0 && r < 1))
        return RT_ERR_INVALID_ARGUMENT;
    return object_new(RT_SHAPE_TORUS, r, 0, out);
}

/* Frees an object and, for a boolean object, its operands. */
void rt__object_free(rt_object *o)
{
    if (o == NULL)
        return;
    if (o->kind == RT_SHAPE_BOOLEAN) {
        rt__object_free(o->u.csg->a);
        rt__object_free(o->u.csg->b);
        rt__free(o->u.csg);
    }
    rt__material_release(o->mat);
    rt__free(rt__object_affine(o));
    rt__free_sized(o, sizeof *o);
}

void rt_object_destroy(rt_object *obj)
{
    if (obj == NULL || obj->owned)
        return;
    rt__object_free(obj);
}

rt_shape_kind rt_object_shape(const rt_object *obj)
{
    return obj ? (rt_shape_kind)obj->kind : RT_SHAPE_SPHERE;
}

/* ‖A‖∞ ‖A⁻¹‖∞ (max row sums) of the 3×3 parts: how much the round trip
 * world → generic → world can magnify rounding errors. */
static double condition_of(const rt_mat4 *m, const rt_mat4 *inv)
{
    double na = 0, ni = 0;
    int i;
    for (i = 0; i < 3; i++) {
        double ra = fabs(m->m[i][0]) + fabs(m->m[i][1]) + fabs(m->m[i][2]);
        double ri = fabs(inv->m[i][0]) + fabs(inv->m[i][1]) + fabs(inv->m[i][2]);
        if (ra > na) na = ra;
        if (ri > ni) ni = ri;
    }
    return na * ni;
}

/* translation + uniform scale, exactly */
static int is_similarity(const rt_mat4 *m)
{
    return m->m[0][1] == 0 && m->m[0][2] == 0 && m->m[1][0] == 0 && m->m[1][2] == 0 &&
           m->m[2][0] == 0 && m->m[2][1] == 0 && m->m[0][0] == m->m[1][1] &&
           m->m[1][1] == m->m[2][2];
}

double rt__object_condition(const rt_object *o)
{
    return o->general ? condition_of(&o->x.affine->ctm, &o->x.affine->inv) : 1.0;
}

rt_status rt_object_set_transform(rt_object *obj, const rt_mat4 *ctm)
{
    rt_mat4 inv;
    rt_status st;
    if (obj == NULL || ctm == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (obj->frozen)
        return RT_ERR_SCENE_COMMITTED;
    st = rt_mat4_inverse(ctm, &inv);
    if (st != RT_OK)
        return st;
    if (is_similarity(ctm)) {
        rt__free(rt__object_affine(obj));
        obj->general = 0;
        obj->x.sim.t[0] = ctm->m[0][3];
        obj->x.sim.t[1] = ctm->m[1][3];
        obj->x.sim.t[2] = ctm->m[2][3];
        obj->x.sim.s = ctm->m[0][0];
        obj->x.sim.inv_s = inv.m[0][0];
    } else {
        if (!obj->general) {
            /* (the similarity stays as it was if this fails) */
            rt__affine *a = rt__malloc(sizeof *a);
            if (a == NULL)
                return RT_ERR_OUT_OF_MEMORY;
            obj->x.affine = a;
            obj->general = 1;
        }
        obj->x.affine->ctm = *ctm;
        obj->x.affine->inv = inv;
    }
    return RT_OK;
}

/* translate(t) · scale(s) as a matrix */
static rt_mat4 similarity_matrix(const double t[3], double s)
{
    rt_mat4 m = rt_mat4_identity();
    int i;
    for (i = 0; i < 3; i++) {
        m.m[i][i] = s;
        m.m[i][3] = t[i];
    }
    return m;
}

static rt_mat4 ctm_of(const rt_object *o)
{
    return o->general ? o->x.affine->ctm : similarity_matrix(o->x.sim.t, o->x.sim.s);
}

rt_status rt_object_get_transform(const rt_object *obj, rt_mat4 *out)
{
    if (obj == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    *out = ctm_of(obj);
    return RT_OK;
}

rt_status rt_object_get_inverse_transform(const rt_object *obj, rt_mat4 *out)
{
    if (obj == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (obj->general) {
        *out = obj->x.affine->inv;
    } else {
        double t[3], k = obj->x.sim.inv_s;
        t[0] = -obj->x.sim.t[0] * k;
        t[1] = -obj->x.sim.t[1] * k;
        t[2] = -obj->x.sim.t[2] * k;
        *out = similarity_matrix(t, k);
    }
    return RT_OK;
}

/* A boolean object's material is its leaves' material: every leaf (and the
 * boolean objects themselves) take a reference to one block. */
static void set_material_tree(rt_object *o, rt__material_ref *m)
{
    rt__material_release(o->mat);
    o->mat = m;
    m->refs++;
    if (o->kind == RT_SHAPE_BOOLEAN) {
        set_material_tree(o->u.csg->a, m);
        set_material_tree(o->u.csg->b, m);
    }
}

rt_status rt_object_set_material(rt_object *obj, const rt_material *material)
{
    rt_status st;
    if (obj == NULL || material == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (obj->frozen)
        return RT_ERR_SCENE_COMMITTED;
    rt__material_ref *m;
    st = rt_material_validate(material);
    if (st != RT_OK)
        return st;
    m = rt__malloc(sizeof *m);
    if (m == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    m->m = *material;
    m->spec_floor = rt__specular_floor(material);
    m->refs = 0;
    set_material_tree(obj, m);
    return RT_OK;
}

rt_status rt_object_get_material(const rt_object *obj, rt_material *out)
{
    if (obj == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    *out = obj->mat->m;
    return RT_OK;
}

rt_status rt_object_set_casts_shadow(rt_object *obj, int casts_shadow)
{
    if (obj == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (obj->frozen)
        return RT_ERR_SCENE_COMMITTED;
    obj->casts_shadow = casts_shadow != 0;
    return RT_OK;
}

/* The shape's box in its own coordinates; for a boolean object the operands'
 * boxes in its space (intersection: their overlap; difference: the first). */
static rt_box parent_bounds(const rt_object *o, int solid);

/* `solid`: bound the solid, not just the surface — they differ for the
 * plane, whose solid is the half-space z <= 0 (what a boolean object uses). */
static rt_box local_bounds(const rt_object *o, int solid)
{
    rt_box b;
    double e;
    b.lo = rt_vec3_make(-1, -1, -1);
    b.hi = rt_vec3_make(1, 1, 1);
    switch (o->kind) {
    case RT_SHAPE_TAPERED_CYLINDER:
        b.lo.z = 0;
        break;
    case RT_SHAPE_PLANE:
        b.lo = rt_vec3_make(-INFINITY, -INFINITY, solid ? -INFINITY : 0);
        b.hi = rt_vec3_make(INFINITY, INFINITY, 0);
        break;
    case RT_SHAPE_SQUARE:
    case RT_SHAPE_DISK:
        b.lo.z = b.hi.z = 0;
        break;
    case RT_SHAPE_TORUS:
        e = 1 + o->u.param;
        b.lo = rt_vec3_make(-e, -e, -o->u.param);
        b.hi = rt_vec3_make(e, e, o->u.param);
        break;
    case RT_SHAPE_BOOLEAN: {
        rt_box ba = parent_bounds(o->u.csg->a, 1), bb = parent_bounds(o->u.csg->b, 1);
        b = ba;
        if (o->u.csg->op == RT_CSG_UNION) {
            b.lo = rt_vec3_make(fmin(ba.lo.x, bb.lo.x), fmin(ba.lo.y, bb.lo.y), fmin(ba.lo.z, bb.lo.z));
            b.hi = rt_vec3_make(fmax(ba.hi.x, bb.hi.x), fmax(ba.hi.y, bb.hi.y), fmax(ba.hi.z, bb.hi.z));
        } else if (o->u.csg->op == RT_CSG_INTERSECTION) {
            b.lo = rt_vec3_make(fmax(ba.lo.x, bb.lo.x), fmax(ba.lo.y, bb.lo.y), fmax(ba.lo.z, bb.lo.z));
            b.hi = rt_vec3_make(fmin(ba.hi.x, bb.hi.x), fmin(ba.hi.y, bb.hi.y), fmin(ba.hi.z, bb.hi.z));
        }
        break;
    }
    default:
        break;
    }
    return b;
}

/* Arvo's method: the box's centre goes through M, its half-extents through
 * |M|.  Infinite extents (planes) stay infinite on every axis they reach. */
static rt_box parent_bounds(const rt_object *o, int solid)
{
    rt_box g = local_bounds(o, solid), w;
    rt_mat4 ctm;
    double c[3], e[3], lo[3], hi[3];
    int i, j;
    lo[0] = g.lo.x; lo[1] = g.lo.y; lo[2] = g.lo.z;
    hi[0] = g.hi.x; hi[1] = g.hi.y; hi[2] = g.hi.z;
    for (i = 0; i < 3; i++) {
        if (isinf(lo[i]) || isinf(hi[i])) { c[i] = 0; e[i] = INFINITY; }
        else { c[i] = 0.5 * (lo[i] + hi[i]); e[i] = 0.5 * (hi[i] - lo[i]); }
    }
    if (!o->general) {
        /* the matrix loop below does exactly this for a diagonal matrix
         * (s is never 0: a singular CTM is refused), without making it */
        double sc = o->x.sim.s;
        for (i = 0; i < 3; i++) {
            double ci = o->x.sim.t[i] + sc * c[i], ei = fabs(sc) * e[i];
            if (isinf(ei)) { lo[i] = -INFINITY; hi[i] = INFINITY; }
            else { lo[i] = ci - ei; hi[i] = ci + ei; }
        }
        w.lo = rt_vec3_make(lo[0], lo[1], lo[2]);
        w.hi = rt_vec3_make(hi[0], hi[1], hi[2]);
        return w;
    }
    ctm = o->x.affine->ctm;
    for (i = 0; i < 3; i++) {
        double ci = ctm.m[i][3], ei = 0;
        for (j = 0; j < 3; j++) {
            double a = ctm.m[i][j];
            if (a == 0)
                continue;          /* 0 · ∞ contributes nothing */
            ci += a * c[j];
            ei += fabs(a) * e[j];
        }
        if (isinf(ei)) { lo[i] = -INFINITY; hi[i] = INFINITY; }
        else { lo[i] = ci - ei; hi[i] = ci + ei; }
    }
    w.lo = rt_vec3_make(lo[0], lo[1], lo[2]);
    w.hi = rt_vec3_make(hi[0], hi[1], hi[2]);
    return w;
}

rt_box rt__object_parent_bounds(const rt_object *o)
{
    return parent_bounds(o, 0);
}

rt_box rt__object_solid_bounds(const rt_object *o)
{
    return parent_bounds(o, 1);
}

rt_status rt_object_bounds(const rt_object *obj, rt_box *out)
{
    if (obj == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    *out = rt__object_parent_bounds(obj);
    return RT_OK;
}

int rt__shape_hit(const rt_object *o, const rt_ray *g, rt_hitinfo hits[RT_MAX_SHAPE_HITS])
{
    switch (o->kind) {
    case RT_SHAPE_SPHERE:
        return rt_sphere_hit(g, hits);
    case RT_SHAPE_TAPERED_CYLINDER:
        return rt_tapered_cylinder_hit(o->u.param, o->flags, g, hits);
    case RT_SHAPE_CUBE:
        return rt_cube_hit(g, hits);
    case RT_SHAPE_PLANE:
        return rt_plane_hit(g, hits);
    case RT_SHAPE_SQUARE:
        return rt_square_hit(g, hits);
    case RT_SHAPE_DISK:
        return rt_disk_hit(g, hits);
    case RT_SHAPE_TORUS:
        return rt_torus_hit(o->u.param, g, hits);
    default:
        return 0;
    }
}

void rt__hit_to_world(const rt_object *o, const rt_ray *world, rt_hitinfo *hit)
{
    hit->point = rt_ray_at(world, hit->t);
    hit->normal = rt_vec3_normalize(rt__object_normal_out(o, hit->normal));
    hit->object = o;
}

/* rt_object_hit for a boolean object: the merged list, finished in world space. */
static rt_status boolean_hit(const rt_object *obj, const rt_ray *ray, rt_intersection *list)
{
    rt__trace tr;
    size_t f = 0, n = 0, i;
    int inside;
    rt_status st = RT_OK;
    rt__trace_init(&tr);
    if (!rt__object_collect(obj, ray, &tr, 0, 1, SIZE_MAX, &f, &n, &inside))
        st = tr.status;
    if (st == RT_OK)
        st = rt__intersection_reserve(list, n);
    if (st == RT_OK) {
        for (i = 0; i < n; i++) {
            rt_hitinfo *h = &list->hits[i];
            const rt_hitinfo *from = &tr.hits[f + i];
            h->t = from->t;
            h->is_entering = from->is_entering;
            h->surface = from->surface;
            h->object = from->object;
            h->point = rt_ray_at(ray, h->t);
            h->normal = rt_vec3_normalize(from->normal);
        }
        list->count = n;
    }
    rt__trace_release(&tr);
    return st;
}

rt_status rt_object_hit(const rt_object *obj, const rt_ray *ray, rt_intersection *list)
{
    rt_hitinfo hits[RT_MAX_SHAPE_HITS];
    rt_ray g;
    int n, i;
    rt_status st;
    if (obj == NULL || ray == NULL || list == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    list->count = 0;
    if (obj->kind == RT_SHAPE_BOOLEAN)
        return boolean_hit(obj, ray, list);
    g = rt__object_generic_ray(obj, ray);
    n = rt__shape_hit(obj, &g, hits);
    st = rt__intersection_reserve(list, (size_t)n);
    if (st != RT_OK)
        return st;
    for (i = 0; i < n; i++) {
        rt__hit_to_world(obj, ray, &hits[i]);
        list->hits[i] = hits[i];
    }
    list->count = (size_t)n;
    return RT_OK;
}
