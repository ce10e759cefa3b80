/* Expressions: floats, vectors (2..5 components) and colours, with POV-Ray's
 * operators, promotion of floats to vectors, component access and the
 * common functions. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "sdl/sdl_internal.h"

typedef rt__sdl_num num;

static num expr_at(rt__sdl_ctx *c, int in_vec);
static num additive(rt__sdl_ctx *c, int in_vec);

static num make_float(double v)
{
    num n;
    memset(&n, 0, sizeof n);
    n.v[0] = v;
    n.dim = 1;
    return n;
}

static num make_vec(double x, double y, double z)
{
    num n = make_float(x);
    n.v[1] = y;
    n.v[2] = z;
    n.dim = 3;
    return n;
}

static const char *kind_name(const num *n)
{
    if (n->is_color) return "a colour";
    if (n->dim == 1) return "a float";
    return "a vector";
}

static void need_float(rt__sdl_ctx *c, const num *n, const rt__sdl_token *at, const char *what)
{
    if (n->dim != 1)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "%s needs a float, found %s", what, kind_name(n));
}

/* Brings a and b to the same shape: floats broadcast, short vectors padded. */
static int promote(num *a, num *b)
{
    int dim, i;
    if (a->dim == 1 && b->dim == 1)
        return 1;
    dim = a->dim > b->dim ? a->dim : b->dim;
    if (a->is_color || b->is_color) {
        dim = 5;
        a->is_color = b->is_color = 1;
    }
    if (a->dim == 1) for (i = 1; i < 5; i++) a->v[i] = a->v[0];
    else for (i = a->dim; i < 5; i++) a->v[i] = 0;
    if (b->dim == 1) for (i = 1; i < 5; i++) b->v[i] = b->v[0];
    else for (i = b->dim; i < 5; i++) b->v[i] = 0;
    a->dim = b->dim = dim;
    return dim;
}

static num arith(rt__sdl_ctx *c, num a, num b, int op, const rt__sdl_token *at)
{
    int dim = promote(&a, &b), i;
    num r = a;
    for (i = 0; i < dim; i++) {
        switch (op) {
        case '+': r.v[i] = a.v[i] + b.v[i]; break;
        case '-': r.v[i] = a.v[i] - b.v[i]; break;
        case '*': r.v[i] = a.v[i] * b.v[i]; break;
        default:
            if (b.v[i] == 0)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "division by zero");
            r.v[i] = a.v[i] / b.v[i];
            break;
        }
    }
    return r;
}

static const rt__sdl_token *peek(rt__sdl_ctx *c) { return rt__sdl_peek(c); }

static rt__sdl_token take(rt__sdl_ctx *c) { return *rt__sdl_next(c); }

static int color_kw(int kw)
{
    return kw == KW_COLOR || kw == KW_RGB || kw == KW_RGBF || kw == KW_RGBT ||
           kw == KW_RGBFT || kw == KW_RED || kw == KW_GREEN || kw == KW_BLUE ||
           kw == KW_FILTER || kw == KW_TRANSMIT;
}

static void to_color(const num *n, double out[5])
{
    int i;
    if (n->dim == 1) {
        out[0] = out[1] = out[2] = n->v[0];
        out[3] = out[4] = 0;
        return;
    }
    for (i = 0; i < 5; i++)
        out[i] = i < n->dim ? n->v[i] : 0;
}

/* color / rgb... items, starting at a colour keyword (peeked). */
static num color_items(rt__sdl_ctx *c, int in_vec)
{
    num r = make_float(0);
    int first = 1;
    r.dim = 5;
    r.is_color = 1;
    while (peek(c)->kind == TK_IDENT && color_kw(peek(c)->kw)) {
        rt__sdl_token k = take(c);
        num e;
        if (k.kw == KW_COLOR) {
            if (!first)
                rt__sdl_expected(c, &k, "a colour component");
            first = 0;
            if (peek(c)->kind == TK_IDENT && color_kw(peek(c)->kw))
                continue;
            e = additive(c, in_vec);
            to_color(&e, r.v);
            continue;
        }
        first = 0;
        e = additive(c, in_vec);
        switch (k.kw) {
        case KW_RGB:
            if (e.dim == 1) { r.v[0] = r.v[1] = r.v[2] = e.v[0]; }
            else { r.v[0] = e.v[0]; r.v[1] = e.v[1]; r.v[2] = e.dim > 2 ? e.v[2] : 0; }
            break;
        case KW_RGBF:
        case KW_RGBT:
            if (e.dim == 1) { r.v[0] = r.v[1] = r.v[2] = e.v[0]; r.v[k.kw == KW_RGBF ? 3 : 4] = e.v[0]; }
            else {
                if (e.dim < 4)
                    rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &k, "'%.*s' needs 4 components, found %d",
                                 k.len, k.text, e.dim);
                r.v[0] = e.v[0]; r.v[1] = e.v[1]; r.v[2] = e.v[2];
                r.v[k.kw == KW_RGBF ? 3 : 4] = e.v[3];
            }
            break;
        case KW_RGBFT:
            if (e.dim == 1) { int i; for (i = 0; i < 5; i++) r.v[i] = e.v[0]; }
            else {
                int i;
                if (e.dim < 5)
                    rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &k, "'rgbft' needs 5 components, found %d",
                                 e.dim);
                for (i = 0; i < 5; i++) r.v[i] = e.v[i];
            }
            break;
        default:
            need_float(c, &e, &k, "this colour component");
            r.v[k.kw == KW_RED ? 0 : k.kw == KW_GREEN ? 1 : k.kw == KW_BLUE ? 2 :
                k.kw == KW_FILTER ? 3 : 4] = e.v[0];
            break;
        }
    }
    return r;
}

/* Function arguments: '(' expr {',' expr} ')'; returns the count. */
static int args(rt__sdl_ctx *c, const rt__sdl_token *fn, num *out, int min, int max)
{
    int n = 0;
    rt__sdl_expect(c, '(', "'(' after the function name");
    for (;;) {
        if (n == max)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "'%.*s' takes at most %d argument%s",
                         fn->len, fn->text, max, max == 1 ? "" : "s");
        out[n++] = expr_at(c, 0);
        if (peek(c)->kind != ',')
            break;
        take(c);
    }
    rt__sdl_expect(c, ')', "')' after the function arguments");
    if (n < min)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "'%.*s' takes %d argument%s, got %d",
                     fn->len, fn->text, min, min == 1 ? "" : "s", n);
    return n;
}

static rt_vec3 as_vec(rt__sdl_ctx *c, num n, const rt__sdl_token *at)
{
    if (n.dim == 1)
        return rt_vec3_make(n.v[0], n.v[0], n.v[0]);
    if (n.dim == 2 || n.is_color)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "expected a 3-component vector, found %s",
                     n.dim == 2 ? "a 2-component vector" : "a colour");
    return rt_vec3_make(n.v[0], n.v[1], n.v[2]);
}

static num function(rt__sdl_ctx *c, const rt__sdl_token *fn)
{
    num a[16];
    int n, i;
    double x, y;
    switch (fn->kw) {
    case KW_MIN:
    case KW_MAX:
        n = args(c, fn, a, 1, 16);
        x = 0;
        for (i = 0; i < n; i++) {
            need_float(c, &a[i], fn, "min/max");
            if (i == 0 || (fn->kw == KW_MIN ? a[i].v[0] < x : a[i].v[0] > x))
                x = a[i].v[0];
        }
        return make_float(x);
    case KW_ATAN2: case KW_POW: case KW_MOD: case KW_DIV:
        args(c, fn, a, 2, 2);
        need_float(c, &a[0], fn, "this function");
        need_float(c, &a[1], fn, "this function");
        x = a[0].v[0];
        y = a[1].v[0];
        if ((fn->kw == KW_MOD || fn->kw == KW_DIV) && y == 0)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "division by zero in '%.*s'", fn->len, fn->text);
        switch (fn->kw) {
        case KW_ATAN2: return make_float(atan2(x, y));
        case KW_POW: x = pow(x, y); break;
        case KW_MOD: return make_float(fmod(x, y));
        default: x = x / y; return make_float(x < 0 ? ceil(x) : floor(x));
        }
        if (!isfinite(x))
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "pow(%g, %g) is not a finite number",
                         a[0].v[0], y);
        return make_float(x);
    case KW_SELECT:
        n = args(c, fn, a, 3, 4);
        need_float(c, &a[0], fn, "select");
        if (n == 3)
            return a[0].v[0] < 0 ? a[1] : a[2];
        return a[0].v[0] < 0 ? a[1] : a[0].v[0] == 0 ? a[2] : a[3];
    case KW_VDOT: case KW_VCROSS: {
        rt_vec3 p, q;
        args(c, fn, a, 2, 2);
        p = as_vec(c, a[0], fn);
        q = as_vec(c, a[1], fn);
        if (fn->kw == KW_VDOT)
            return make_float(rt_vec3_dot(p, q));
        p = rt_vec3_cross(p, q);
        return make_vec(p.x, p.y, p.z);
    }
    case KW_VLENGTH: case KW_VNORMALIZE: {
        rt_vec3 p;
        args(c, fn, a, 1, 1);
        p = as_vec(c, a[0], fn);
        x = rt_vec3_length(p);
        if (fn->kw == KW_VLENGTH)
            return make_float(x);
        if (x == 0)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "vnormalize of the zero vector");
        return make_vec(p.x / x, p.y / x, p.z / x);
    }
    default:
        break;
    }
    args(c, fn, a, 1, 1);
    need_float(c, &a[0], fn, "this function");
    x = a[0].v[0];
    switch (fn->kw) {
    case KW_SIN: x = sin(x); break;
    case KW_COS: x = cos(x); break;
    case KW_TAN: x = tan(x); break;
    case KW_ASIN: case KW_ACOS:
        if (x < -1 || x > 1)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "'%.*s' of %g is outside [-1, 1]",
                         fn->len, fn->text, x);
        x = fn->kw == KW_ASIN ? asin(x) : acos(x);
        break;
    case KW_ATAN: x = atan(x); break;
    case KW_SQRT:
        if (x < 0)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "sqrt of a negative number (%g)", x);
        x = sqrt(x);
        break;
    case KW_ABS: x = fabs(x); break;
    case KW_EXP: x = exp(x); break;
    case KW_LOG: case KW_LN:
        if (!(x > 0))
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "'%.*s' of %g (needs a positive number)",
                         fn->len, fn->text, x);
        x = fn->kw == KW_LOG ? log10(x) : log(x);
        break;
    case KW_FLOOR: x = floor(x); break;
    case KW_CEIL: x = ceil(x); break;
    case KW_INT: x = x < 0 ? ceil(x) : floor(x); break;
    case KW_RADIANS: x = x * (RT_SDL_PI / 180.0); break;
    case KW_DEGREES: x = x * (180.0 / RT_SDL_PI); break;
    default: break;
    }
    if (!isfinite(x))
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, fn, "'%.*s' gives a non-finite number",
                     fn->len, fn->text);
    return make_float(x);
}

static int is_function(int kw)
{
    return (kw >= KW_SIN && kw <= KW_VNORMALIZE) || kw == KW_SELECT || kw == KW_DIV;
}

static num primary(rt__sdl_ctx *c, int in_vec)
{
    const rt__sdl_token *p = peek(c);
    rt__sdl_token t;
    num r;
    char buf[64];
    if (p->kind == TK_IDENT && color_kw(p->kw))
        return color_items(c, in_vec);
    t = take(c);
    switch (t.kind) {
    case TK_NUMBER:
        return make_float(t.num);
    case '(':
        rt__sdl_enter(c, &t);
        r = expr_at(c, 0);
        rt__sdl_expect(c, ')', "')'");
        rt__sdl_leave(c);
        return r;
    case '<': {
        int n = 0;
        rt__sdl_enter(c, &t);
        r = make_float(0);
        for (;;) {
            num e = expr_at(c, 1);
            if (e.dim != 1)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t,
                             "a vector component must be a float, found %s", kind_name(&e));
            if (n == 5)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "a vector has at most 5 components");
            r.v[n++] = e.v[0];
            t = take(c);
            if (t.kind == '>')
                break;
            if (t.kind != ',')
                rt__sdl_expected(c, &t, "',' or '>' in the vector");
        }
        if (n < 2)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "a vector needs at least 2 components");
        r.dim = n;
        rt__sdl_leave(c);
        return r;
    }
    case TK_IDENT:
        break;
    default:
        rt__sdl_expected(c, &t, "a numeric expression");
    }
    switch (t.kw) {
    case KW_NONE: {
        rt__sdl_sym *s = rt__sdl_lookup(c, t.text, t.len);
        static const char *names[] = {"", "", "a pigment", "a finish", "a texture",
                                      "an interior", "an object", "a string", "a macro"};
        if (s == NULL)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "undeclared identifier '%.*s'", t.len, t.text);
        if (s->value.kind != SV_NUM)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "'%.*s' is %s, expected a numeric expression",
                         t.len, t.text, names[s->value.kind]);
        return s->value.num;
    }
    case KW_X: return make_vec(1, 0, 0);
    case KW_Y: return make_vec(0, 1, 0);
    case KW_Z: return make_vec(0, 0, 1);
    case KW_T: r = make_vec(0, 0, 0); r.dim = 4; r.v[3] = 1; return r;
    case KW_PI: return make_float(RT_SDL_PI);
    case KW_TRUE: return make_float(1);
    case KW_FALSE: return make_float(0);
    case KW_IMAGE_WIDTH: return make_float(c->opts.image_width);
    case KW_IMAGE_HEIGHT: return make_float(c->opts.image_height);
    case KW_VERSION: return make_float(c->version);
    case KW_CLOCK: return make_float(0);
    case KW_DEFINED: {
        rt__sdl_token id;
        rt__sdl_expect(c, '(', "'(' after 'defined'");
        id = rt__sdl_raw_token(c);
        if (id.kind != TK_IDENT)
            rt__sdl_expected(c, &id, "an identifier");
        rt__sdl_expect(c, ')', "')'");
        return make_float(id.kw == KW_NONE && rt__sdl_lookup(c, id.text, id.len) != NULL);
    }
    case KW_UNSUPPORTED:
        rt__sdl_unsupported(c, &t);
    default:
        if (is_function(t.kw))
            return function(c, &t);
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "expected a numeric expression, found %s",
                     rt__sdl_describe(&t, buf, sizeof buf));
    }
}

static int member_index(rt__sdl_ctx *c, const rt__sdl_token *m, const num *n)
{
    static const struct { const char *name; int index; } names[] = {
        {"x", 0}, {"y", 1}, {"z", 2}, {"t", 3}, {"u", 0}, {"v", 1},
        {"red", 0}, {"green", 1}, {"blue", 2}, {"filter", 3}, {"transmit", 4},
        {"gray", 5}, {"grey", 5}
    };
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if ((int)strlen(names[i].name) == m->len && memcmp(names[i].name, m->text, (size_t)m->len) == 0) {
            int k = names[i].index;
            if (k < 5 && k >= n->dim)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, m, "'.%.*s' of %s with %d component%s",
                             m->len, m->text, kind_name(n), n->dim, n->dim == 1 ? "" : "s");
            return k;
        }
    rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, m, "unknown component '.%.*s' (use .x .y .z .t, "
                 ".red .green .blue .filter .transmit or .gray)", m->len, m->text);
}

static num postfix(rt__sdl_ctx *c, int in_vec)
{
    num r = primary(c, in_vec);
    while (peek(c)->kind == '.') {
        rt__sdl_token dot = take(c), m = take(c);
        int k;
        if (m.kind != TK_IDENT)
            rt__sdl_expected(c, &m, "a component name after '.'");
        if (r.dim == 1)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &dot, "'.%.*s' of a float", m.len, m.text);
        k = member_index(c, &m, &r);
        r = make_float(k == 5 ? 0.3 * r.v[0] + 0.59 * r.v[1] + 0.11 * r.v[2] : r.v[k]);
    }
    return r;
}

static num unary(rt__sdl_ctx *c, int in_vec)
{
    const rt__sdl_token *p = peek(c);
    if (p->kind == '-' || p->kind == '+' || p->kind == '!') {
        rt__sdl_token t = take(c);
        num r;
        int i;
        rt__sdl_enter(c, &t);
        r = unary(c, in_vec);
        rt__sdl_leave(c);
        if (t.kind == '-')
            for (i = 0; i < r.dim; i++) r.v[i] = -r.v[i];
        else if (t.kind == '!') {
            need_float(c, &r, &t, "'!'");
            r.v[0] = r.v[0] == 0;
        }
        return r;
    }
    return postfix(c, in_vec);
}

static num multiplicative(rt__sdl_ctx *c, int in_vec)
{
    num a = unary(c, in_vec);
    while (peek(c)->kind == '*' || peek(c)->kind == '/') {
        rt__sdl_token op = take(c);
        num b = unary(c, in_vec);
        a = arith(c, a, b, op.kind, &op);
    }
    return a;
}

static num additive(rt__sdl_ctx *c, int in_vec)
{
    num a = multiplicative(c, in_vec);
    while (peek(c)->kind == '+' || peek(c)->kind == '-') {
        rt__sdl_token op = take(c);
        num b = multiplicative(c, in_vec);
        a = arith(c, a, b, op.kind, &op);
    }
    return a;
}

static num relational(rt__sdl_ctx *c, int in_vec)
{
    num a = additive(c, in_vec);
    for (;;) {
        int k = peek(c)->kind;
        rt__sdl_token op;
        num b;
        double x, y, r;
        if (!(k == '=' || k == TK_NE || k == TK_LE || k == TK_GE ||
              (!in_vec && (k == '<' || k == '>'))))
            return a;
        op = take(c);
        b = additive(c, in_vec);
        need_float(c, &a, &op, "a comparison");
        need_float(c, &b, &op, "a comparison");
        x = a.v[0];
        y = b.v[0];
        switch (k) {
        case '=': r = x == y; break;
        case TK_NE: r = x != y; break;
        case TK_LE: r = x <= y; break;
        case TK_GE: r = x >= y; break;
        case '<': r = x < y; break;
        default: r = x > y; break;
        }
        a = make_float(r);
    }
}

static num logic_and(rt__sdl_ctx *c, int in_vec)
{
    num a = relational(c, in_vec);
    while (peek(c)->kind == '&') {
        rt__sdl_token op = take(c);
        num b = relational(c, in_vec);
        need_float(c, &a, &op, "'&'");
        need_float(c, &b, &op, "'&'");
        a = make_float(a.v[0] != 0 && b.v[0] != 0);
    }
    return a;
}

static num logic_or(rt__sdl_ctx *c, int in_vec)
{
    num a = logic_and(c, in_vec);
    while (peek(c)->kind == '|') {
        rt__sdl_token op = take(c);
        num b = logic_and(c, in_vec);
        need_float(c, &a, &op, "'|'");
        need_float(c, &b, &op, "'|'");
        a = make_float(a.v[0] != 0 || b.v[0] != 0);
    }
    return a;
}

static num expr_at(rt__sdl_ctx *c, int in_vec)
{
    num a = logic_or(c, in_vec);
    if (peek(c)->kind == '?') {
        rt__sdl_token q = take(c);
        num b, d;
        need_float(c, &a, &q, "'?:'");
        rt__sdl_enter(c, &q);
        b = expr_at(c, in_vec);
        rt__sdl_expect(c, ':', "':' in 'a ? b : c'");
        d = expr_at(c, in_vec);
        rt__sdl_leave(c);
        return a.v[0] != 0 ? b : d;
    }
    return a;
}

rt__sdl_num rt__sdl_expr(rt__sdl_ctx *c)
{
    return expr_at(c, 0);
}

double rt__sdl_float(rt__sdl_ctx *c)
{
    rt__sdl_token at = *peek(c);
    num n = expr_at(c, 0);
    if (n.dim != 1)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &at, "expected a float, found %s", kind_name(&n));
    return n.v[0];
}

double rt__sdl_component(rt__sdl_ctx *c)
{
    rt__sdl_token at = *peek(c);
    num n = expr_at(c, 1);
    if (n.dim != 1)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &at, "expected a float, found %s", kind_name(&n));
    return n.v[0];
}

rt_vec3 rt__sdl_vector(rt__sdl_ctx *c)
{
    rt__sdl_token at = *peek(c);
    num n = expr_at(c, 0);
    return as_vec(c, n, &at);
}

void rt__sdl_color(rt__sdl_ctx *c, double out[5])
{
    num n = expr_at(c, 0);
    to_color(&n, out);
}

int rt__sdl_starts_expr(rt__sdl_ctx *c, const rt__sdl_token *t)
{
    switch (t->kind) {
    case TK_NUMBER: case '(': case '<': case '-': case '+': case '!':
        return 1;
    case TK_IDENT:
        if (t->kw == KW_NONE) {
            rt__sdl_sym *s = rt__sdl_lookup(c, t->text, t->len);
            return s != NULL && s->value.kind == SV_NUM;
        }
        return color_kw(t->kw) || is_function(t->kw) ||
               (t->kw >= KW_X && t->kw <= KW_CLOCK) || t->kw == KW_DEFINED;
    default:
        return 0;
    }
}

char *rt__sdl_string(rt__sdl_ctx *c, rt__sdl_arena *a)
{
    rt__sdl_token t = take(c);
    char *out;
    int i, n = 0;
    if (t.kind == TK_IDENT && t.kw == KW_NONE) {
        rt__sdl_sym *s = rt__sdl_lookup(c, t.text, t.len);
        if (s != NULL && s->value.kind == SV_STRING)
            return rt__sdl_strdup(c, a, s->value.str, strlen(s->value.str));
    }
    if (t.kind == TK_IDENT && t.kw == KW_UNSUPPORTED)
        rt__sdl_unsupported(c, &t);
    if (t.kind != TK_STRING)
        rt__sdl_expected(c, &t, "a string");
    out = rt__sdl_alloc(c, a, (size_t)t.len);
    for (i = 1; i < t.len - 1; i++) {
        char ch = t.text[i];
        if (ch == '\\' && i + 1 < t.len - 1) {
            ch = t.text[++i];
            switch (ch) {
            case 'n': ch = '\n'; break;
            case 't': ch = '\t'; break;
            case 'r': ch = '\r'; break;
            default: break;
            }
        }
        out[n++] = ch;
    }
    out[n] = '\0';
    return out;
}
