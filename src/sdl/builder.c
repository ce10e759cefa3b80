/* From parsed objects to rt objects: CTMs, CSG trees, texture inheritance
 * and the mapping of POV-Ray finishes onto rt_material. */
#include "rt/alloc.h"
#include <stdlib.h>
#include <string.h>
#include "sdl/sdl_internal.h"

typedef struct inherit {
    const rt__sdl_texture *tex;
    int has_ior;
    double ior;
    int no_shadow;
} inherit;

/* POV-Ray 3.7's lighting for a plain pigment C with filter f, transmit t:
 * ambient and diffuse are scaled by the opacity 1 - f - t (measured), the
 * highlight is not; what passes through is f*C + t. */
void rt__sdl_material(const rt__sdl_texture *t, double ior, rt_material *m)
{
    const rt__sdl_finish *f = &t->finish;
    rt_color C = rt_color_make(t->pigment[0], t->pigment[1], t->pigment[2]);
    double fil = t->pigment[3], tr = t->pigment[4];
    double op = 1.0 - fil - tr;
    rt_color Cop;
    if (op < 0) op = 0;
    Cop = rt_color_scale(C, op);
    rt_material_init(m);
    m->ambient = rt_color_mul(f->ambient, Cop);
    m->diffuse = rt_color_scale(Cop, f->diffuse);
    m->emissive = rt_color_mul(f->emission, Cop);
    if (f->specular > 0) {
        m->specular = rt_color_make(f->specular, f->specular, f->specular);
        m->shininess = 1.0 / f->roughness;
    } else if (f->phong > 0) {
        /* Phong (R.V)^p approximated by Blinn (N.H)^(4p) */
        m->specular = rt_color_make(f->phong, f->phong, f->phong);
        m->shininess = 4.0 * f->phong_size;
    } else {
        m->specular = rt_color_make(0, 0, 0);
        m->shininess = 1.0 / f->roughness;
    }
    m->reflectivity = f->reflection;
    m->transparency = rt_color_make(fil * C.r + tr, fil * C.g + tr, fil * C.b + tr);
    m->ior = ior;
    m->fresnel = 0;
}

static void pending_push(rt__sdl_ctx *c, rt_object *o)
{
    if (c->pending_count == c->pending_cap) {
        size_t cap = c->pending_cap ? c->pending_cap * 2 : 16;
        rt_object **p = rt_realloc(c->pending, cap * sizeof *p);
        if (p == NULL) {
            rt_object_destroy(o);
            rt__sdl_oom(c);
        }
        c->pending = p;
        c->pending_cap = cap;
    }
    c->pending[c->pending_count++] = o;
}

static void pending_remove(rt__sdl_ctx *c, rt_object *o)
{
    size_t i = c->pending_count;
    while (i > 0) {
        i--;
        if (c->pending[i] == o) {
            c->pending[i] = c->pending[--c->pending_count];
            return;
        }
    }
}

static RT_SDL_NORETURN void node_fail(rt__sdl_ctx *c, const rt__sdl_node *n, rt_sdl_error_kind k,
                                      const char *msg, rt_status st)
{
    rt__sdl_token at;
    memset(&at, 0, sizeof at);
    at.file = n->file;
    at.line = n->line;
    at.col = n->col;
    if (st == RT_ERR_OUT_OF_MEMORY)
        rt__sdl_oom(c);
    rt__sdl_fail(c, k, &at, "%s%s%s", msg, st != RT_OK ? ": " : "",
                 st != RT_OK ? rt_status_string(st) : "");
}

static inherit inherit_from(const rt__sdl_node *n, inherit in)
{
    if (n->has_texture)
        in.tex = &n->texture;
    if (n->has_ior) {
        in.has_ior = 1;
        in.ior = n->ior;
    }
    if (n->no_shadow)
        in.no_shadow = 1;
    return in;
}

static void place(rt__sdl_ctx *c, const rt__sdl_node *n, rt_object *o, const rt_mat4 *m)
{
    rt_status st = rt_object_set_transform(o, m);
    if (st != RT_OK)
        node_fail(c, n, RT_SDL_ERR_SEMANTIC, "this object's transformation cannot be used", st);
}

static rt_object *leaf(rt__sdl_ctx *c, const rt__sdl_node *n, rt_mat4 m, inherit in, int flip)
{
    rt_object *o = NULL;
    rt_status st;
    rt_material mat;
    rt__sdl_texture def;
    switch (n->shape) {
    case RT_SHAPE_SPHERE: st = rt_object_create_sphere(&o); break;
    case RT_SHAPE_CUBE: st = rt_object_create_cube(&o); break;
    case RT_SHAPE_PLANE: st = rt_object_create_plane(&o); break;
    case RT_SHAPE_DISK: st = rt_object_create_disk(&o); break;
    case RT_SHAPE_TORUS: st = rt_object_create_torus(n->param, &o); break;
    default: st = rt_object_create_tapered_cylinder(n->param, n->flags, &o); break;
    }
    if (st != RT_OK)
        node_fail(c, n, RT_SDL_ERR_SEMANTIC, "cannot create this object", st);
    pending_push(c, o);
    if (flip) {
        rt_mat4 f = rt_mat4_scale(rt_vec3_make(1, 1, -1));
        m = rt_mat4_mul(&m, &f);
    }
    place(c, n, o, &m);
    rt__sdl_texture_default(&def);
    rt__sdl_material(in.tex ? in.tex : &def, in.has_ior ? in.ior : 1.0, &mat);
    st = rt_object_set_material(o, &mat);
    if (st != RT_OK)
        node_fail(c, n, RT_SDL_ERR_SEMANTIC, "invalid material (negative or non-finite "
                  "coefficients)", st);
    if (in.no_shadow)
        rt_object_set_casts_shadow(o, 0);
    return o;
}

static rt_object *combine(rt__sdl_ctx *c, const rt__sdl_node *n, rt_csg_op op, rt_object *a,
                          rt_object *b)
{
    rt_object *o = NULL;
    rt_status st = rt_object_create_csg(op, a, b, &o);
    if (st != RT_OK)
        node_fail(c, n, RT_SDL_ERR_UNSUPPORTED, "cannot combine these objects (an open cylinder "
                  "or cone, or a disc, has no inside and cannot be a CSG operand)", st);
    pending_remove(c, a);
    pending_remove(c, b);
    pending_push(c, o);
    return o;
}

/* n as one rt object, with CTM p * n->ctm.  `inverted` is the inversion
 * the caller did not already account for. */
static rt_object *solid(rt__sdl_ctx *c, const rt__sdl_node *n, rt_mat4 p, inherit in, int inverted)
{
    rt_mat4 m = rt_mat4_mul(&p, &n->ctm);
    rt_object *acc = NULL, *neg = NULL;
    size_t i;
    int any_pos = 0;
    in = inherit_from(n, in);
    rt__sdl_enter(c, NULL);
    if (n->shape != RT_SHAPE_BOOLEAN) {
        if (inverted && n->shape != RT_SHAPE_PLANE)
            node_fail(c, n, RT_SDL_ERR_UNSUPPORTED, "'inverse' is supported only on planes and on "
                      "the operands of intersection and difference", RT_OK);
        acc = leaf(c, n, m, in, inverted);
        rt__sdl_leave(c);
        return acc;
    }
    if (inverted)
        node_fail(c, n, RT_SDL_ERR_UNSUPPORTED, "'inverse' of a CSG object is supported only as an "
                  "operand of intersection or difference", RT_OK);
    for (i = 0; i < n->child_count; i++) {
        const rt__sdl_node *ch = n->children[i];
        int negative = ch->inverse;
        rt_object *o;
        if (n->kind == SN_DIFFERENCE && i > 0)
            negative = !negative;
        if (n->kind == SN_UNION || n->kind == SN_MERGE) {
            o = solid(c, ch, rt_mat4_identity(), in, ch->inverse);
            acc = acc ? combine(c, n, RT_CSG_UNION, acc, o) : o;
            continue;
        }
        /* intersection / difference: a op (inverse b) = a - b */
        o = solid(c, ch, rt_mat4_identity(), in, 0);
        if (negative) {
            neg = neg ? combine(c, n, RT_CSG_UNION, neg, o) : o;
        } else {
            acc = acc ? combine(c, n, RT_CSG_INTERSECTION, acc, o) : o;
            any_pos = 1;
        }
    }
    if (n->kind == SN_INTERSECTION || n->kind == SN_DIFFERENCE) {
        if (!any_pos)
            node_fail(c, n, RT_SDL_ERR_UNSUPPORTED, "an intersection whose operands are all "
                      "inverted is not supported", RT_OK);
        if (neg != NULL)
            acc = combine(c, n, RT_CSG_DIFFERENCE, acc, neg);
    }
    if (n->child_count == 1 || (acc != NULL && rt_object_shape(acc) != RT_SHAPE_BOOLEAN)) {
        /* one operand: no boolean object; move the operand itself */
        rt_mat4 own, mm;
        rt_object_get_transform(acc, &own);
        mm = rt_mat4_mul(&m, &own);
        place(c, n, acc, &mm);
    } else {
        place(c, n, acc, &m);
        if (in.no_shadow)
            rt_object_set_casts_shadow(acc, 0);
    }
    rt__sdl_leave(c);
    return acc;
}

static void add(rt__sdl_ctx *c, const rt__sdl_node *n, rt_object *o)
{
    rt_status st = rt_scene_add_object(c->scene, o);
    if (st != RT_OK)
        node_fail(c, n, RT_SDL_ERR_SEMANTIC, "cannot add this object to the scene", st);
    pending_remove(c, o);
    c->object_count++;
}

/* A union at the top (or inside a top-level union) keeps its children as
 * separate objects, as POV-Ray's union keeps interior surfaces. */
static void emit(rt__sdl_ctx *c, const rt__sdl_node *n, rt_mat4 p, inherit in)
{
    if (n->kind == SN_UNION && !n->inverse) {
        rt_mat4 m = rt_mat4_mul(&p, &n->ctm);
        size_t i;
        in = inherit_from(n, in);
        rt__sdl_enter(c, NULL);
        for (i = 0; i < n->child_count; i++)
            emit(c, n->children[i], m, in);
        rt__sdl_leave(c);
        return;
    }
    add(c, n, solid(c, n, p, in, n->inverse));
}

void rt__sdl_build(rt__sdl_ctx *c, const rt__sdl_node *n)
{
    inherit in;
    memset(&in, 0, sizeof in);
    emit(c, n, rt_mat4_identity(), in);
}
