/* The scene items: camera, lights, background, global settings, objects
 * with their modifiers, and the values #declare and macro arguments take. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "sdl/sdl_internal.h"

typedef rt__sdl_token token;

static token take(rt__sdl_ctx *c) { return *rt__sdl_next(c); }
static const token *peek(rt__sdl_ctx *c) { return rt__sdl_peek(c); }

static void opt_comma(rt__sdl_ctx *c)
{
    if (peek(c)->kind == ',')
        take(c);
}

static RT_SDL_NORETURN void not_here(rt__sdl_ctx *c, const token *t, const char *what)
{
    if (t->kind == TK_IDENT && t->kw == KW_UNSUPPORTED)
        rt__sdl_unsupported(c, t);
    rt__sdl_expected(c, t, what);
}

/* ---- defaults (POV-Ray 3.7) ---------------------------------------------------- */
static void finish_default(rt__sdl_finish *f)
{
    memset(f, 0, sizeof *f);
    f->ambient = rt_color_make(0.1, 0.1, 0.1);
    f->diffuse = 0.6;
    f->roughness = 0.05;
    f->phong_size = 40;
}

void rt__sdl_texture_default(rt__sdl_texture *t)
{
    memset(t, 0, sizeof *t);
    finish_default(&t->finish);  /* pigment black */
}

static rt__sdl_sym *ident_of(rt__sdl_ctx *c, const token *t, int kind)
{
    rt__sdl_sym *s;
    if (t->kind != TK_IDENT || t->kw != KW_NONE)
        return NULL;
    s = rt__sdl_lookup(c, t->text, t->len);
    return s != NULL && s->value.kind == kind ? s : NULL;
}

/* ---- transforms ------------------------------------------------------------------ */
static rt_mat4 rot_axis(int axis, double deg)
{
    double a = deg * (RT_SDL_PI / 180.0), s = sin(a), co = cos(a);
    rt_mat4 m = rt_mat4_identity();
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    /* x: y' = y cos - z sin, z' = y sin + z cos (POV-Ray's rotate), and cyclically */
    m.m[i][i] = co; m.m[i][j] = -s;
    m.m[j][i] = s;  m.m[j][j] = co;
    return m;
}

static int transform_kw(int kw)
{
    return kw == KW_TRANSLATE || kw == KW_ROTATE || kw == KW_SCALE || kw == KW_MATRIX;
}

/* After translate/rotate/scale/matrix (consumed as t): the matrix. */
static rt_mat4 parse_transform(rt__sdl_ctx *c, const token *t)
{
    rt_mat4 m = rt_mat4_identity();
    switch (t->kw) {
    case KW_TRANSLATE:
        return rt_mat4_translate(rt__sdl_vector(c));
    case KW_ROTATE: {
        rt_vec3 r = rt__sdl_vector(c);
        rt_mat4 x = rot_axis(0, r.x), y = rot_axis(1, r.y), z = rot_axis(2, r.z), yx;
        yx = rt_mat4_mul(&y, &x);
        return rt_mat4_mul(&z, &yx);
    }
    case KW_SCALE: {
        rt_vec3 s = rt__sdl_vector(c);
        if (s.x == 0 || s.y == 0 || s.z == 0)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, t, "scale by 0 (<%g, %g, %g>)", s.x, s.y, s.z);
        return rt_mat4_scale(s);
    }
    default: {
        double v[12];
        int i, r, k;
        token open = take(c);
        if (open.kind != '<')
            rt__sdl_expected(c, &open, "'<' and 12 numbers after 'matrix'");
        for (i = 0; i < 12; i++) {
            if (i > 0) {
                token cm = take(c);
                if (cm.kind != ',')
                    rt__sdl_expected(c, &cm, "',' (matrix takes 12 numbers)");
            }
            v[i] = rt__sdl_component(c);
        }
        rt__sdl_expect(c, '>', "'>' after the 12 matrix numbers");
        /* POV-Ray: row vectors, v' = v M with rows (v0 v1 v2) (v3 v4 v5)
         * (v6 v7 v8) and translation (v9 v10 v11): transpose into columns. */
        for (r = 0; r < 3; r++) {
            for (k = 0; k < 3; k++)
                m.m[r][k] = v[k * 3 + r];
            m.m[r][3] = v[9 + r];
        }
        return m;
    }
    }
}

/* Pigment, finish, texture and interior statements skip transforms: they do
 * not change a solid colour. */
static int skip_transform(rt__sdl_ctx *c, const token *t)
{
    if (t->kind == TK_IDENT && transform_kw(t->kw)) {
        (void)parse_transform(c, t);
        return 1;
    }
    return 0;
}

/* ---- pigment / finish / texture / interior --------------------------------------- */
static void parse_pigment(rt__sdl_ctx *c, double pig[5])
{
    token t;
    rt__sdl_expect(c, '{', "'{' after 'pigment'");
    rt__sdl_enter(c, &c->tok);
    t = *peek(c);
    if (ident_of(c, &t, SV_PIGMENT)) {
        take(c);
        memcpy(pig, ident_of(c, &t, SV_PIGMENT)->value.pigment, 5 * sizeof *pig);
    } else if (rt__sdl_starts_expr(c, &t)) {
        rt__sdl_color(c, pig);
    } else if (t.kind == TK_IDENT && t.kw == KW_NONE && rt__sdl_lookup(c, t.text, t.len) == NULL) {
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "undeclared identifier '%.*s'", t.len, t.text);
    }
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        if (!skip_transform(c, &t))
            not_here(c, &t, "a colour or '}' in the pigment (only plain colours are supported)");
    }
    rt__sdl_leave(c);
}

static void color3(rt__sdl_ctx *c, rt_color *out)
{
    double v[5];
    rt__sdl_color(c, v);
    *out = rt_color_make(v[0], v[1], v[2]);
}

static double nonneg(rt__sdl_ctx *c, const token *t)
{
    double v = rt__sdl_float(c);
    if (v < 0)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, t, "'%.*s' must not be negative (%g)", t->len, t->text, v);
    return v;
}

static void parse_finish(rt__sdl_ctx *c, rt__sdl_finish *f)
{
    token t;
    rt__sdl_expect(c, '{', "'{' after 'finish'");
    rt__sdl_enter(c, &c->tok);
    t = *peek(c);
    if (ident_of(c, &t, SV_FINISH)) {
        take(c);
        *f = ident_of(c, &t, SV_FINISH)->value.finish;
    }
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        switch (t.kind == TK_IDENT ? t.kw : -1) {
        case KW_AMBIENT: color3(c, &f->ambient); break;
        case KW_EMISSION: color3(c, &f->emission); break;
        case KW_DIFFUSE: f->diffuse = nonneg(c, &t); break;
        case KW_SPECULAR: f->specular = nonneg(c, &t); break;
        case KW_PHONG: f->phong = nonneg(c, &t); break;
        case KW_PHONG_SIZE: f->phong_size = nonneg(c, &t); break;
        case KW_ROUGHNESS:
            f->roughness = rt__sdl_float(c);
            if (!(f->roughness > 0))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "roughness must be > 0 (%g)", f->roughness);
            break;
        case KW_REFLECTION:
            if (peek(c)->kind == '{')
                rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "the block form 'reflection { ... }' "
                             "is not supported, use 'reflection F' (see docs/scene-format.md)");
            color3(c, &f->reflection);
            break;
        default:
            if (!skip_transform(c, &t))
                not_here(c, &t, "a finish item (ambient diffuse specular roughness phong "
                         "phong_size reflection emission) or '}'");
        }
    }
    if (f->specular > 0 && f->phong > 0)
        rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "a finish with both 'specular' and 'phong' "
                     "is not supported (rt has one highlight term; see docs/scene-format.md)");
    rt__sdl_leave(c);
}

static void parse_texture(rt__sdl_ctx *c, rt__sdl_texture *tx)
{
    token t;
    rt__sdl_expect(c, '{', "'{' after 'texture'");
    rt__sdl_enter(c, &c->tok);
    t = *peek(c);
    if (ident_of(c, &t, SV_TEXTURE)) {
        take(c);
        *tx = ident_of(c, &t, SV_TEXTURE)->value.texture;
    }
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        if (t.kind == TK_IDENT && t.kw == KW_PIGMENT)
            parse_pigment(c, tx->pigment);
        else if (t.kind == TK_IDENT && t.kw == KW_FINISH)
            parse_finish(c, &tx->finish);
        else if (!skip_transform(c, &t))
            not_here(c, &t, "'pigment', 'finish' or '}' in the texture");
    }
    rt__sdl_leave(c);
}

static void parse_interior(rt__sdl_ctx *c, double *ior)
{
    token t;
    rt__sdl_expect(c, '{', "'{' after 'interior'");
    rt__sdl_enter(c, &c->tok);
    t = *peek(c);
    if (ident_of(c, &t, SV_INTERIOR)) {
        take(c);
        *ior = ident_of(c, &t, SV_INTERIOR)->value.ior;
    }
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        if (t.kind == TK_IDENT && t.kw == KW_IOR) {
            *ior = rt__sdl_float(c);
            if (!(*ior > 0))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "ior must be > 0 (%g)", *ior);
        } else if (!skip_transform(c, &t)) {
            not_here(c, &t, "'ior' or '}' in the interior");
        }
    }
    rt__sdl_leave(c);
}

/* ---- objects ---------------------------------------------------------------------- */
static int object_kw(int kw)
{
    return kw >= KW_SPHERE && kw <= KW_OBJECT;
}

/* An orthonormal, right-handed frame (a, b, d) around the unit vector d. */
static void frame_around(rt_vec3 d, rt_vec3 *a, rt_vec3 *b)
{
    rt_vec3 h = fabs(d.x) < 0.6 ? rt_vec3_make(1, 0, 0) :
                fabs(d.y) < 0.6 ? rt_vec3_make(0, 1, 0) : rt_vec3_make(0, 0, 1);
    *a = rt_vec3_normalize(rt_vec3_cross(h, d));
    *b = rt_vec3_cross(d, *a);
}

/* The matrix with columns x, y, z and translation p. */
static rt_mat4 columns(rt_vec3 x, rt_vec3 y, rt_vec3 z, rt_vec3 p)
{
    rt_mat4 m = rt_mat4_identity();
    m.m[0][0] = x.x; m.m[1][0] = x.y; m.m[2][0] = x.z;
    m.m[0][1] = y.x; m.m[1][1] = y.y; m.m[2][1] = y.z;
    m.m[0][2] = z.x; m.m[1][2] = z.y; m.m[2][2] = z.z;
    m.m[0][3] = p.x; m.m[1][3] = p.y; m.m[2][3] = p.z;
    return m;
}

static double positive(rt__sdl_ctx *c, const token *at, const char *what)
{
    token t = *peek(c);
    double v = rt__sdl_float(c);
    if (!(v > 0))
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "%s of the %.*s must be > 0 (%g)", what,
                     at->len, at->text, v);
    return v;
}

/* cylinder / cone from p0 (radius r0) to p1 (radius r1). */
static void axis_shape(rt__sdl_ctx *c, rt__sdl_node *n, const token *at, rt_vec3 p0, double r0,
                       rt_vec3 p1, double r1)
{
    rt_vec3 d, a, b;
    double len;
    if (r1 > r0) {
        rt_vec3 tp = p0; double tr = r0;
        p0 = p1; r0 = r1; p1 = tp; r1 = tr;
    }
    d = rt_vec3_sub(p1, p0);
    len = rt_vec3_length(d);
    if (!(len > 0))
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "the %.*s's end points coincide", at->len, at->text);
    if (!(r0 > 0))
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "the %.*s needs a radius > 0", at->len, at->text);
    d = rt_vec3_scale(d, 1.0 / len);
    frame_around(d, &a, &b);
    n->shape = RT_SHAPE_TAPERED_CYLINDER;
    n->param = r1 / r0;
    n->ctm = columns(rt_vec3_scale(a, r0), rt_vec3_scale(b, r0), rt_vec3_scale(d, len), p0);
}

static void add_child(rt__sdl_ctx *c, rt__sdl_node *n, rt__sdl_node *child, size_t *cap)
{
    if (n->child_count == *cap) {
        size_t ncap = *cap ? *cap * 2 : 4;
        rt__sdl_node **p = rt__sdl_alloc(c, &c->temp, ncap * sizeof *p);
        if (n->child_count)
            memcpy(p, n->children, n->child_count * sizeof *p);
        n->children = p;
        *cap = ncap;
    }
    n->children[n->child_count++] = child;
}

static rt__sdl_node *parse_object(rt__sdl_ctx *c, const token *kw);

static rt__sdl_node *object_ref(rt__sdl_ctx *c, const token *kw)
{
    token t = take(c);
    rt__sdl_sym *s;
    rt__sdl_node *n;
    if (t.kind == TK_IDENT && object_kw(t.kw) && t.kw != KW_OBJECT)
        return parse_object(c, &t);
    if (t.kind != TK_IDENT || t.kw != KW_NONE)
        not_here(c, &t, "an object identifier or an object after 'object {'");
    s = rt__sdl_lookup(c, t.text, t.len);
    if (s == NULL)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "undeclared identifier '%.*s'", t.len, t.text);
    if (s->value.kind != SV_OBJECT)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "'%.*s' is not an object", t.len, t.text);
    n = rt__sdl_alloc(c, &c->temp, sizeof *n);
    *n = *s->value.node;        /* the children are shared, never changed */
    n->file = kw->file;
    n->line = kw->line;
    n->col = kw->col;
    return n;
}

static rt__sdl_node *parse_object(rt__sdl_ctx *c, const token *kwp)
{
    token kw = *kwp, t;
    rt__sdl_node *n;
    size_t cap = 0;
    int texture_given = 0;
    rt__sdl_enter(c, &kw);
    rt__sdl_expect(c, '{', "'{'");
    if (kw.kw == KW_OBJECT) {
        n = object_ref(c, &kw);
        /* the inner object's own block is closed; modifiers follow */
    } else {
        n = rt__sdl_alloc(c, &c->temp, sizeof *n);
        n->ctm = rt_mat4_identity();
        n->file = kw.file;
        n->line = kw.line;
        n->col = kw.col;
        switch (kw.kw) {
        case KW_SPHERE: {
            rt_vec3 p = rt__sdl_vector(c);
            double r;
            opt_comma(c);
            r = positive(c, &kw, "the radius");
            n->kind = SN_SPHERE;
            n->shape = RT_SHAPE_SPHERE;
            n->ctm = columns(rt_vec3_make(r, 0, 0), rt_vec3_make(0, r, 0), rt_vec3_make(0, 0, r), p);
            break;
        }
        case KW_BOX: {
            rt_vec3 a = rt__sdl_vector(c), b, h;
            opt_comma(c);
            b = rt__sdl_vector(c);
            h = rt_vec3_scale(rt_vec3_sub(b, a), 0.5);
            h = rt_vec3_make(fabs(h.x), fabs(h.y), fabs(h.z));
            if (!(h.x > 0 && h.y > 0 && h.z > 0))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &kw, "the box has no volume (corners "
                             "<%g, %g, %g> and <%g, %g, %g>)", a.x, a.y, a.z, b.x, b.y, b.z);
            n->kind = SN_BOX;
            n->shape = RT_SHAPE_CUBE;
            n->ctm = columns(rt_vec3_make(h.x, 0, 0), rt_vec3_make(0, h.y, 0), rt_vec3_make(0, 0, h.z),
                             rt_vec3_scale(rt_vec3_add(a, b), 0.5));
            break;
        }
        case KW_CYLINDER: {
            rt_vec3 p0 = rt__sdl_vector(c), p1;
            double r;
            opt_comma(c);
            p1 = rt__sdl_vector(c);
            opt_comma(c);
            r = positive(c, &kw, "the radius");
            n->kind = SN_CYLINDER;
            axis_shape(c, n, &kw, p0, r, p1, r);
            break;
        }
        case KW_CONE: {
            rt_vec3 p0 = rt__sdl_vector(c), p1;
            double r0, r1;
            token rt0, rt1;
            opt_comma(c);
            rt0 = *peek(c);
            r0 = rt__sdl_float(c);
            opt_comma(c);
            p1 = rt__sdl_vector(c);
            opt_comma(c);
            rt1 = *peek(c);
            r1 = rt__sdl_float(c);
            if (r0 < 0)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &rt0, "a cone radius must not be negative (%g)", r0);
            if (r1 < 0)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &rt1, "a cone radius must not be negative (%g)", r1);
            n->kind = SN_CONE;
            axis_shape(c, n, &kw, p0, r0, p1, r1);
            break;
        }
        case KW_TORUS: {
            double R = positive(c, &kw, "the major radius"), r;
            token rt1;
            rt_mat4 m;
            opt_comma(c);
            rt1 = *peek(c);
            r = positive(c, &kw, "the minor radius");
            if (!(r < R))
                rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &rt1, "a torus whose minor radius (%g) is "
                             "not smaller than its major radius (%g) is not supported", r, R);
            n->kind = SN_TORUS;
            n->shape = RT_SHAPE_TORUS;
            n->param = r / R;
            /* rt's torus has axis z; POV-Ray's lies in the x-z plane around y:
             * x -> x, z -> y, y -> -z (a rotation), scaled by R. */
            m = columns(rt_vec3_make(R, 0, 0), rt_vec3_make(0, 0, -R), rt_vec3_make(0, R, 0),
                        rt_vec3_make(0, 0, 0));
            n->ctm = m;
            break;
        }
        case KW_PLANE: {
            token nt = *peek(c);
            rt_vec3 nv = rt__sdl_vector(c), a, b;
            double d, len = rt_vec3_length(nv);
            opt_comma(c);
            d = rt__sdl_float(c);
            if (!(len > 0))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &nt, "the plane's normal is the zero vector");
            nv = rt_vec3_scale(nv, 1.0 / len);
            frame_around(nv, &a, &b);
            n->kind = SN_PLANE;
            n->shape = RT_SHAPE_PLANE;
            n->ctm = columns(a, b, nv, rt_vec3_scale(nv, d));
            break;
        }
        case KW_DISC: {
            rt_vec3 p = rt__sdl_vector(c), nv, a, b;
            token nt;
            double r, len;
            opt_comma(c);
            nt = *peek(c);
            nv = rt__sdl_vector(c);
            len = rt_vec3_length(nv);
            if (!(len > 0))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &nt, "the disc's normal is the zero vector");
            opt_comma(c);
            r = positive(c, &kw, "the radius");
            if (peek(c)->kind == ',') {
                token h = take(c);
                double hole = rt__sdl_float(c);
                if (hole != 0)
                    rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &h, "a disc with a hole is not supported");
            }
            nv = rt_vec3_scale(nv, 1.0 / len);
            frame_around(nv, &a, &b);
            n->kind = SN_DISC;
            n->shape = RT_SHAPE_DISK;
            n->ctm = columns(rt_vec3_scale(a, r), rt_vec3_scale(b, r), nv, p);
            break;
        }
        default:
            n->kind = kw.kw == KW_UNION ? SN_UNION : kw.kw == KW_INTERSECTION ? SN_INTERSECTION :
                      kw.kw == KW_DIFFERENCE ? SN_DIFFERENCE : SN_MERGE;
            n->shape = RT_SHAPE_BOOLEAN;
            break;
        }
    }
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        if (t.kind != TK_IDENT)
            rt__sdl_expected(c, &t, "an object modifier or '}'");
        if (transform_kw(t.kw)) {
            rt_mat4 m = parse_transform(c, &t);
            n->ctm = rt_mat4_mul(&m, &n->ctm);
            continue;
        }
        switch (t.kw) {
        case KW_PIGMENT:
            if (!n->has_texture) rt__sdl_texture_default(&n->texture);
            n->has_texture = 1;
            parse_pigment(c, n->texture.pigment);
            continue;
        case KW_FINISH:
            if (!n->has_texture) rt__sdl_texture_default(&n->texture);
            n->has_texture = 1;
            parse_finish(c, &n->texture.finish);
            continue;
        case KW_TEXTURE: {
            rt__sdl_texture tx;
            rt__sdl_texture_default(&tx);
            parse_texture(c, &tx);
            if (texture_given)
                rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "layered textures (a second "
                             "'texture' on one object) are not supported");
            texture_given = 1;
            n->texture = tx;
            n->has_texture = 1;
            continue;
        }
        case KW_INTERIOR:
            if (!n->has_ior) n->ior = 1;
            parse_interior(c, &n->ior);
            n->has_ior = 1;
            continue;
        case KW_NO_SHADOW: n->no_shadow = 1; continue;
        case KW_INVERSE: n->inverse = !n->inverse; continue;
        case KW_HOLLOW:
            if (rt__sdl_starts_expr(c, peek(c))) (void)rt__sdl_float(c);
            continue;                         /* rt has no media: no effect */
        case KW_STURM:
            if (n->kind != SN_TORUS)
                rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "'sturm' is supported only on a torus");
            continue;                         /* rt's quartic solver is always robust */
        case KW_OPEN:
            if (n->kind != SN_CYLINDER && n->kind != SN_CONE)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "'open' applies only to cylinder and cone");
            n->flags = RT_CYL_OPEN_BASE | RT_CYL_OPEN_CAP;
            continue;
        default:
            break;
        }
        if (object_kw(t.kw) && n->shape == RT_SHAPE_BOOLEAN && kw.kw != KW_OBJECT) {
            add_child(c, n, parse_object(c, &t), &cap);
            continue;
        }
        if (t.kw == KW_NONE && n->shape == RT_SHAPE_BOOLEAN && ident_of(c, &t, SV_OBJECT))
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "write 'object { %.*s }' to use a declared object",
                         t.len, t.text);
        if (t.kw == KW_LIGHT_SOURCE)
            rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "a light_source inside an object is not supported");
        not_here(c, &t, n->shape == RT_SHAPE_BOOLEAN && kw.kw != KW_OBJECT ?
                 "an object, an object modifier or '}'" : "an object modifier or '}'");
    }
    if (n->shape == RT_SHAPE_BOOLEAN && n->child_count == 0 && kw.kw != KW_OBJECT)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &kw, "'%.*s' has no objects", kw.len, kw.text);
    rt__sdl_leave(c);
    return n;
}

/* ---- camera, lights, background, global settings ------------------------------------ */
static void parse_camera(rt__sdl_ctx *c, const token *kw)
{
    rt_vec3 loc = rt_vec3_make(0, 0, 0), look = rt_vec3_make(0, 0, 1);
    rt_vec3 dir = rt_vec3_make(0, 0, 1), right = rt_vec3_make(1.33, 0, 0);
    rt_vec3 up = rt_vec3_make(0, 1, 0), sky = rt_vec3_make(0, 1, 0);
    double angle = 0;
    int has_look = 0;
    rt_status st;
    token t;
    rt__sdl_expect(c, '{', "'{' after 'camera'");
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        switch (t.kind == TK_IDENT ? t.kw : -1) {
        case KW_PERSPECTIVE: break;
        case KW_LOCATION: loc = rt__sdl_vector(c); break;
        case KW_LOOK_AT: look = rt__sdl_vector(c); has_look = 1; break;
        case KW_DIRECTION: dir = rt__sdl_vector(c); break;
        case KW_RIGHT: right = rt__sdl_vector(c); break;
        case KW_UP: up = rt__sdl_vector(c); break;
        case KW_SKY: sky = rt__sdl_vector(c); break;
        case KW_ANGLE:
            angle = rt__sdl_float(c);
            if (!(angle > 0 && angle < 180))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "the camera angle must be in (0, 180), "
                             "found %g", angle);
            break;
        case KW_TRANSLATE: case KW_ROTATE: case KW_SCALE: case KW_MATRIX:
            rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "camera transformations are not supported "
                         "(use location and look_at)");
        default:
            not_here(c, &t, "a camera item (location look_at up right sky angle direction) or '}'");
        }
    }
    st = rt_sdl_pov_camera(loc, has_look, look, dir, right, up, sky, angle, &c->camera);
    if (st != RT_OK)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, kw, "this camera has no valid view (zero or parallel "
                     "vectors, look_at at the location, or non-perpendicular direction/right/up)");
    c->has_camera = 1;
}

static void parse_light(rt__sdl_ctx *c, const token *kw)
{
    rt_light l;
    double col[5];
    rt_status st;
    token t;
    rt__sdl_expect(c, '{', "'{' after 'light_source'");
    l.position = rt__sdl_vector(c);
    opt_comma(c);
    rt__sdl_color(c, col);
    l.color = rt_color_make(col[0], col[1], col[2]);
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        if (t.kind == TK_IDENT && transform_kw(t.kw)) {
            rt_mat4 m = parse_transform(c, &t);
            l.position = rt_mat4_transform_point(&m, l.position);
            continue;
        }
        not_here(c, &t, "'}' or a transformation (only point lights are supported)");
    }
    if (l.color.r < 0 || l.color.g < 0 || l.color.b < 0)
        rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, kw, "negative light colours are not supported");
    st = rt_scene_add_light(c->scene, &l);
    if (st == RT_ERR_OUT_OF_MEMORY)
        rt__sdl_oom(c);
    if (st != RT_OK)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, kw, "invalid light: %s", rt_status_string(st));
    c->light_count++;
}

static void parse_global(rt__sdl_ctx *c)
{
    token t;
    rt__sdl_expect(c, '{', "'{' after 'global_settings'");
    for (;;) {
        t = take(c);
        if (t.kind == '}')
            break;
        switch (t.kind == TK_IDENT ? t.kw : -1) {
        case KW_ASSUMED_GAMMA: {
            double g = rt__sdl_float(c);
            if (fabs(g - 1.0) > 1e-9)
                rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "assumed_gamma %g is not supported "
                             "(only 1.0: colours are linear)", g);
            c->assumed_gamma = g;
            break;
        }
        case KW_AMBIENT_LIGHT: {
            double v[5];
            rt__sdl_color(c, v);
            if (v[0] < 0 || v[1] < 0 || v[2] < 0)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "ambient_light must not be negative");
            c->ambient_light = rt_color_make(v[0], v[1], v[2]);
            break;
        }
        case KW_MAX_TRACE_LEVEL: {
            double v = rt__sdl_float(c);
            if (!(v >= 1 && v <= RT_MAX_TRACE_DEPTH))
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "max_trace_level must be in 1..%d, found %g",
                             RT_MAX_TRACE_DEPTH, v);
            c->max_trace_level = (int)v;
            break;
        }
        default:
            not_here(c, &t, "a global setting (assumed_gamma ambient_light max_trace_level) or '}'");
        }
    }
}

/* ---- values ------------------------------------------------------------------------ */
void rt__sdl_parse_value(rt__sdl_ctx *c, rt__sdl_value *out)
{
    token t = *peek(c);
    memset(out, 0, sizeof *out);
    if (t.kind == TK_IDENT) {
        switch (t.kw) {
        case KW_PIGMENT:
            take(c);
            out->kind = SV_PIGMENT;
            parse_pigment(c, out->pigment);
            return;
        case KW_FINISH:
            take(c);
            out->kind = SV_FINISH;
            finish_default(&out->finish);
            parse_finish(c, &out->finish);
            return;
        case KW_TEXTURE:
            take(c);
            out->kind = SV_TEXTURE;
            rt__sdl_texture_default(&out->texture);
            parse_texture(c, &out->texture);
            return;
        case KW_INTERIOR:
            take(c);
            out->kind = SV_INTERIOR;
            out->ior = 1;
            parse_interior(c, &out->ior);
            return;
        case KW_CAMERA: case KW_LIGHT_SOURCE: case KW_BACKGROUND: case KW_GLOBAL_SETTINGS:
            rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &t, "declaring a %.*s is not supported",
                         t.len, t.text);
        case KW_NONE: {
            rt__sdl_sym *s = rt__sdl_lookup(c, t.text, t.len);
            if (s != NULL && s->value.kind != SV_NUM) {
                take(c);
                *out = s->value;       /* bind copies it */
                return;
            }
            break;
        }
        default:
            if (object_kw(t.kw)) {
                take(c);
                out->kind = SV_OBJECT;
                out->node = parse_object(c, &t);
                return;
            }
        }
    }
    if (t.kind == TK_STRING) {
        out->kind = SV_STRING;
        out->str = rt__sdl_string(c, &c->temp);
        return;
    }
    out->kind = SV_NUM;
    out->num = rt__sdl_expr(c);
}

/* ---- the scene ---------------------------------------------------------------------- */
void rt__sdl_parse_scene(rt__sdl_ctx *c)
{
    char buf[64];
    for (;;) {
        rt__sdl_mark mk = rt__sdl_arena_mark(&c->temp);
        token t = take(c);
        if (t.kind == TK_EOF)
            return;
        if (t.kind != TK_IDENT)
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "expected a scene item (camera, light_source, "
                         "an object, background, global_settings or a directive), found %s",
                         rt__sdl_describe(&t, buf, sizeof buf));
        switch (t.kw) {
        case KW_CAMERA: parse_camera(c, &t); break;
        case KW_LIGHT_SOURCE: parse_light(c, &t); break;
        case KW_GLOBAL_SETTINGS: parse_global(c); break;
        case KW_BACKGROUND: {
            double v[5];
            rt_status st;
            rt__sdl_expect(c, '{', "'{' after 'background'");
            rt__sdl_color(c, v);
            rt__sdl_expect(c, '}', "'}' after the background colour");
            st = rt_scene_set_background(c->scene, rt_color_make(v[0], v[1], v[2]));
            if (st != RT_OK)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "invalid background colour");
            break;
        }
        case KW_NONE:
            if (rt__sdl_lookup(c, t.text, t.len) == NULL)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "undeclared identifier '%.*s'", t.len, t.text);
            if (ident_of(c, &t, SV_OBJECT))
                rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "write 'object { %.*s }' to place a declared "
                             "object", t.len, t.text);
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "expected a scene item, found identifier '%.*s'",
                         t.len, t.text);
        case KW_UNSUPPORTED:
            rt__sdl_unsupported(c, &t);
        default:
            if (object_kw(t.kw)) {
                rt__sdl_node *n = parse_object(c, &t);
                rt__sdl_build(c, n);
                break;
            }
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "expected a scene item (camera, light_source, "
                         "an object, background, global_settings), found %s",
                         rt__sdl_describe(&t, buf, sizeof buf));
        }
        rt__sdl_arena_release(&c->temp, mk);
    }
}
