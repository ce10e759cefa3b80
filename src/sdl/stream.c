/* The token stream the parser reads: raw tokens with the directives
 * (#declare, #if, #macro, #include, ...) carried out and macro calls
 * expanded, over a stack of frames (files and macro bodies). */
#include "rt/alloc.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sdl/sdl_internal.h"

static void fetch(rt__sdl_ctx *c, rt__sdl_token *out);

/* ---- frames ---------------------------------------------------------------- */
static rt__sdl_frame *top(rt__sdl_ctx *c) { return &c->frames[c->frame_count - 1]; }

static void push_frame(rt__sdl_ctx *c, int kind, rt__sdl_pos pos, int with_table,
                       const rt__sdl_macro *mac, const rt__sdl_token *from)
{
    rt__sdl_frame *f;
    rt__sdl_table *t = NULL;
    if (c->frame_count > 0 && c->frame_count > c->opts.max_include_depth)
        rt__sdl_fail(c, RT_SDL_ERR_LIMIT, from,
                     "#include files and macro calls nested deeper than %d "
                     "(runaway recursion?)", c->opts.max_include_depth);
    if (c->frame_count == c->frame_cap) {
        int cap = c->frame_cap > 0 && c->frame_cap < (1 << 20) ? c->frame_cap * 2 : 16;
        rt__sdl_frame *p = rt_realloc(c->frames, (size_t)(unsigned)cap * sizeof *p);
        if (p == NULL)
            rt__sdl_oom(c);
        c->frames = p;
        c->frame_cap = cap;
    }
    if (with_table) {
        t = rt_calloc(1, sizeof *t);
        if (t == NULL)
            rt__sdl_oom(c);
    }
    f = &c->frames[c->frame_count++];
    memset(f, 0, sizeof *f);
    f->kind = kind;
    f->pos = pos;
    f->table = t;
    f->cond_base = c->cond_count;
    f->macro = mac;
    if (from != NULL) {
        f->file = from->file;
        f->line = from->line;
        f->col = from->col;
    }
}

static void pop_frame(rt__sdl_ctx *c)
{
    rt__sdl_frame *f = top(c);
    if (f->table != NULL) {
        rt__sdl_table_free(f->table);
        rt_free(f->table);
    }
    c->frame_count--;
}

/* ---- files ------------------------------------------------------------------ */
static char *read_file(const char *path, size_t *len_out, int *err)
{
    FILE *fp = fopen(path, "rb");
    char *buf = NULL;
    size_t len = 0, cap = 0;
    *err = 0;
    if (fp == NULL)
        return NULL;
    for (;;) {
        size_t n;
        if (cap - len < 4096) {
            size_t ncap = cap ? cap * 2 : 16384;
            char *p = rt_realloc(buf, ncap + 1);
            if (p == NULL) {
                rt_free(buf);
                fclose(fp);
                *err = 2;
                return NULL;
            }
            buf = p;
            cap = ncap;
        }
        n = fread(buf + len, 1, cap - len, fp);
        len += n;
        if (n == 0)
            break;
    }
    if (ferror(fp)) {
        rt_free(buf);
        fclose(fp);
        *err = 1;
        return NULL;
    }
    fclose(fp);
    buf[len] = '\0';
    *len_out = len;
    return buf;
}

static int is_absolute(const char *p) { return p[0] == '/'; }

/* dir/name in the temporary arena (freed with it, also on errors). */
static char *join(rt__sdl_ctx *c, const char *dir, const char *name)
{
    size_t a = strlen(dir), b = strlen(name);
    char *p = rt__sdl_alloc(c, &c->temp, a + b + 2);
    memcpy(p, dir, a);
    if (a > 0 && dir[a - 1] != '/')
        p[a++] = '/';
    memcpy(p + a, name, b + 1);
    return p;
}

/* Opens `path` as a new file of the context: its index, or -1 when it does
 * not exist (other failures raise an error). */
static int open_path(rt__sdl_ctx *c, const char *path, const rt__sdl_token *from)
{
    size_t len = 0;
    int err;
    char *text = read_file(path, &len, &err);
    if (text == NULL) {
        if (err == 2)
            rt__sdl_oom(c);
        if (err == 1)
            rt__sdl_fail(c, RT_SDL_ERR_IO, from, "cannot read '%s'", path);
        return -1;
    }
    if (memchr(text, '\0', len) != NULL) {
        rt_free(text);
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, from, "'%s' contains a NUL byte (not a text file?)", path);
    }
    return rt__sdl_add_file(c, path, text, len);   /* frees text on failure */
}

static void push_file(rt__sdl_ctx *c, int file, const rt__sdl_token *from)
{
    rt__sdl_pos pos;
    pos.file = file;
    pos.off = 0;
    pos.line = 1;
    pos.col = 1;
    push_frame(c, FR_FILE, pos, c->frame_count > 0, NULL, from);
}

void rt__sdl_open_file(rt__sdl_ctx *c, const char *path, const rt__sdl_token *from)
{
    int f = open_path(c, path, from);
    if (f < 0)
        rt__sdl_fail(c, RT_SDL_ERR_IO, from, "cannot open '%s'", path);
    push_file(c, f, from);
}

void rt__sdl_open_string(rt__sdl_ctx *c, const char *text, const char *name)
{
    size_t len = strlen(text);
    char *copy = rt_malloc(len + 1);
    int f;
    if (copy == NULL)
        rt__sdl_oom(c);
    memcpy(copy, text, len + 1);
    f = rt__sdl_add_file(c, name, copy, len);
    push_file(c, f, NULL);
}

/* #include "name": beside the including file, then each include directory,
 * then the current directory (as POV-Ray does). */
static void include(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    rt__sdl_mark mk = rt__sdl_arena_mark(&c->temp);
    char *name = rt__sdl_string(c, &c->temp);
    const char *dir = c->files[at->file]->dir;
    size_t i;
    int f = -1;
    if (name[0] == '\0')
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, at, "empty #include file name");
    if (is_absolute(name)) {
        f = open_path(c, name, at);
    } else {
        f = open_path(c, join(c, dir, name), at);
        for (i = 0; f < 0 && i < c->opts.include_dir_count; i++)
            f = open_path(c, join(c, c->include_dirs[i], name), at);
        if (f < 0 && dir[0] != '\0')
            f = open_path(c, name, at);
    }
    if (f < 0)
        rt__sdl_fail(c, RT_SDL_ERR_IO, at, "cannot find include file '%s' (searched beside "
                     "the including file, %lu include director%s and the current directory; "
                     "add one with -L DIR)", name, (unsigned long)c->opts.include_dir_count,
                     c->opts.include_dir_count == 1 ? "y" : "ies");
    rt__sdl_arena_release(&c->temp, mk);
    push_file(c, f, at);
}

/* ---- raw helpers -------------------------------------------------------------- */
static rt__sdl_token raw(rt__sdl_ctx *c)
{
    rt__sdl_token t;
    rt__sdl_lex(c, &top(c)->pos, &t);
    return t;
}

rt__sdl_token rt__sdl_raw_token(rt__sdl_ctx *c)
{
    if (c->has_la) {
        c->has_la = 0;
        return c->la;
    }
    return raw(c);
}

static rt__sdl_token raw_ident(rt__sdl_ctx *c, const char *what)
{
    rt__sdl_token t = raw(c);
    if (t.kind != TK_IDENT)
        rt__sdl_expected(c, &t, what);
    if (t.kw != KW_NONE)
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "'%.*s' is a reserved word and cannot be %s",
                     t.len, t.text, what);
    return t;
}

static void raw_expect(rt__sdl_ctx *c, int kind, const char *what)
{
    rt__sdl_token t = raw(c);
    if (t.kind != kind)
        rt__sdl_expected(c, &t, what);
}

static int is_opener(int kw)
{
    return kw == KW_D_IF || kw == KW_D_IFDEF || kw == KW_D_IFNDEF || kw == KW_D_MACRO ||
           kw == KW_D_WHILE || kw == KW_D_FOR || kw == KW_D_SWITCH;
}

/* Skips raw tokens to the #end (or, with else_ok, the #else / #elseif) that
 * closes the current block; returns that directive's keyword. */
static int skip_block(rt__sdl_ctx *c, int else_ok, const rt__sdl_token *opened)
{
    int depth = 0;
    for (;;) {
        rt__sdl_token t = raw(c);
        if (t.kind == TK_EOF)
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, opened, "'#%.*s' has no matching #end",
                         opened->len, opened->text);
        if (t.kind != TK_DIRECTIVE)
            continue;
        if (is_opener(t.kw)) {
            depth++;
        } else if (t.kw == KW_D_END) {
            if (depth == 0)
                return KW_D_END;
            depth--;
        } else if (depth == 0 && else_ok && (t.kw == KW_D_ELSE || t.kw == KW_D_ELSEIF)) {
            return t.kw;
        }
    }
}

static void push_cond(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    if (c->cond_count == c->cond_cap) {
        int cap = c->cond_cap > 0 && c->cond_cap < (1 << 20) ? c->cond_cap * 2 : 16;
        rt__sdl_cond *p = rt_realloc(c->conds, (size_t)(unsigned)cap * sizeof *p);
        if (p == NULL)
            rt__sdl_oom(c);
        c->conds = p;
        c->cond_cap = cap;
    }
    if (c->cond_count >= c->opts.max_block_depth)
        rt__sdl_fail(c, RT_SDL_ERR_LIMIT, at, "#if blocks nested deeper than %d",
                     c->opts.max_block_depth);
    c->conds[c->cond_count].frame = c->frame_count - 1;
    c->conds[c->cond_count].file = at->file;
    c->conds[c->cond_count].line = at->line;
    c->conds[c->cond_count].col = at->col;
    c->cond_count++;
}

static int open_cond_here(rt__sdl_ctx *c) { return c->cond_count > top(c)->cond_base; }

/* '(' expression ')' with nothing read beyond the ')'. */
static int condition(rt__sdl_ctx *c)
{
    double v;
    rt__sdl_expect(c, '(', "'(' before the condition");
    v = rt__sdl_float(c);
    rt__sdl_expect(c, ')', "')' after the condition");
    return v != 0;
}

static int defined_condition(rt__sdl_ctx *c)
{
    rt__sdl_token t;
    raw_expect(c, '(', "'(' after #ifdef/#ifndef");
    t = raw(c);
    if (t.kind != TK_IDENT)
        rt__sdl_expected(c, &t, "an identifier");
    raw_expect(c, ')', "')'");
    return t.kw == KW_NONE && rt__sdl_lookup(c, t.text, t.len) != NULL;
}

/* After a true branch ran into #else / #elseif: skip to the #end. */
static void finish_cond(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    skip_block(c, 0, at);
    c->cond_count--;
}

/* The condition was false: find the branch to run, or the #end. */
static void skip_false(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    for (;;) {
        int k = skip_block(c, 1, at);
        if (k == KW_D_END) {
            c->cond_count--;
            return;
        }
        if (k == KW_D_ELSE)
            return;
        if (condition(c))
            return;
    }
}

static void define_macro(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    rt__sdl_token name = raw_ident(c, "a macro name");
    rt__sdl_macro *m = rt__sdl_alloc(c, &c->perm, sizeof *m);
    rt__sdl_value v;
    char *params[64];
    int n = 0;
    rt__sdl_token t;
    m->name = rt__sdl_strdup(c, &c->perm, name.text, (size_t)name.len);
    m->file = at->file;
    m->line = at->line;
    m->col = at->col;
    raw_expect(c, '(', "'(' after the macro name");
    t = raw(c);
    if (t.kind != ')') {
        for (;;) {
            if (t.kind != TK_IDENT || t.kw != KW_NONE)
                rt__sdl_expected(c, &t, "a parameter name");
            if (n == 64)
                rt__sdl_fail(c, RT_SDL_ERR_LIMIT, &t, "more than 64 macro parameters");
            params[n++] = rt__sdl_strdup(c, &c->perm, t.text, (size_t)t.len);
            t = raw(c);
            if (t.kind == ')')
                break;
            if (t.kind != ',')
                rt__sdl_expected(c, &t, "',' or ')' in the parameter list");
            t = raw(c);
        }
    }
    m->param_count = n;
    m->params = rt__sdl_alloc(c, &c->perm, (size_t)(n ? n : 1) * sizeof *m->params);
    memcpy(m->params, params, (size_t)n * sizeof *params);
    m->body = top(c)->pos;
    skip_block(c, 0, at);
    memset(&v, 0, sizeof v);
    v.kind = SV_MACRO;
    v.macro = m;
    rt__sdl_bind(c, name.text, name.len, &v, 0);
}

static void invoke_macro(rt__sdl_ctx *c, const rt__sdl_macro *m, const rt__sdl_token *at)
{
    rt__sdl_value *args;
    rt__sdl_token t;
    int i;
    rt__sdl_enter(c, at);
    args = rt__sdl_alloc(c, &c->temp, (size_t)(m->param_count ? m->param_count : 1) * sizeof *args);
    t = *rt__sdl_next(c);
    if (t.kind != '(')
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "expected '(' after macro name '%s', found %s",
                     m->name, rt__sdl_describe(&t, (char[64]){0}, 64));
    if (m->param_count == 0) {
        rt__sdl_expect(c, ')', "')' (the macro takes no arguments)");
    } else {
        for (i = 0; i < m->param_count; i++) {
            if (i > 0) {
                t = *rt__sdl_next(c);
                if (t.kind == ')')
                    rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "macro '%s' takes %d arguments, "
                                 "got %d", m->name, m->param_count, i);
                if (t.kind != ',')
                    rt__sdl_expected(c, &t, "',' between macro arguments");
            }
            rt__sdl_parse_value(c, &args[i]);
        }
        t = *rt__sdl_next(c);
        if (t.kind == ',')
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &t, "macro '%s' takes %d argument%s, got more",
                         m->name, m->param_count, m->param_count == 1 ? "" : "s");
        if (t.kind != ')')
            rt__sdl_expected(c, &t, "')' after the macro arguments");
    }
    rt__sdl_leave(c);
    push_frame(c, FR_MACRO, m->body, 1, m, at);
    for (i = 0; i < m->param_count; i++)
        rt__sdl_bind_in(c, top(c)->table, m->params[i], (int)strlen(m->params[i]), &args[i]);
}

static void declare(rt__sdl_ctx *c, int local)
{
    rt__sdl_token name = raw_ident(c, "an identifier to declare");
    rt__sdl_value v;
    rt__sdl_mark mk = rt__sdl_arena_mark(&c->temp);
    raw_expect(c, '=', "'=' after the identifier");
    rt__sdl_parse_value(c, &v);
    if (v.kind == SV_MACRO)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &name, "a macro cannot be assigned");
    rt__sdl_bind(c, name.text, name.len, &v, local);
    if (rt__sdl_peek(c)->kind == ';')
        rt__sdl_next(c);
    (void)mk;
}

static void directive(rt__sdl_ctx *c, const rt__sdl_token *d)
{
    rt__sdl_token at = *d;
    switch (at.kw) {
    case KW_D_VERSION:
        c->version = rt__sdl_float(c);
        if (rt__sdl_peek(c)->kind == ';')
            rt__sdl_next(c);
        return;
    case KW_D_DECLARE:
        declare(c, 0);
        return;
    case KW_D_LOCAL:
        declare(c, 1);
        return;
    case KW_D_UNDEF: {
        rt__sdl_token n = raw_ident(c, "an identifier");
        rt__sdl_undef(c, n.text, n.len);
        return;
    }
    case KW_D_IF:
        push_cond(c, &at);
        if (!condition(c))
            skip_false(c, &at);
        return;
    case KW_D_IFDEF:
    case KW_D_IFNDEF: {
        int def;
        push_cond(c, &at);
        def = defined_condition(c);
        if (def != (at.kw == KW_D_IFDEF))
            skip_false(c, &at);
        return;
    }
    case KW_D_ELSE:
    case KW_D_ELSEIF:
        if (!open_cond_here(c))
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &at, "'#%.*s' without a matching #if",
                         at.len, at.text);
        finish_cond(c, &at);
        return;
    case KW_D_END:
        if (open_cond_here(c)) {
            c->cond_count--;
            return;
        }
        if (top(c)->kind == FR_MACRO) {
            pop_frame(c);
            return;
        }
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &at, "'#end' without a matching #if or #macro");
    case KW_D_MACRO:
        define_macro(c, &at);
        return;
    case KW_D_INCLUDE:
        include(c, &at);
        return;
    case KW_D_DEBUG:
    case KW_D_WARNING: {
        rt__sdl_mark mk = rt__sdl_arena_mark(&c->temp);
        (void)rt__sdl_string(c, &c->temp);   /* the library prints nothing */
        rt__sdl_arena_release(&c->temp, mk);
        return;
    }
    case KW_D_ERROR: {
        char *msg = rt__sdl_string(c, &c->temp);
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, &at, "#error: %s", msg);
    }
    case KW_NONE:
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &at, "unknown directive '#%.*s'", at.len, at.text);
    default:
        rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, &at,
                     "'#%.*s' is not supported (see docs/scene-format.md)", at.len, at.text);
    }
}

/* ---- the stream ---------------------------------------------------------------- */
static void fetch(rt__sdl_ctx *c, rt__sdl_token *out)
{
    for (;;) {
        rt__sdl_frame *f = top(c);
        rt__sdl_token t;
        rt__sdl_lex(c, &f->pos, &t);
        if (t.kind == TK_EOF) {
            if (open_cond_here(c)) {
                rt__sdl_cond *k = &c->conds[c->cond_count - 1];
                rt__sdl_token at = t;
                at.file = k->file;
                at.line = k->line;
                at.col = k->col;
                rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &at, "this #if has no matching #end "
                             "(the file ends first)");
            }
            if (f->kind == FR_MACRO)
                rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &t, "file ends inside macro '%s'",
                             f->macro->name);
            if (c->frame_count == 1) {
                *out = t;
                return;
            }
            pop_frame(c);
            continue;
        }
        if (t.kind == TK_DIRECTIVE) {
            directive(c, &t);
            if (c->has_la) {
                *out = c->la;
                c->has_la = 0;
                return;
            }
            continue;
        }
        if (t.kind == TK_IDENT && t.kw == KW_NONE) {
            rt__sdl_sym *s = rt__sdl_lookup(c, t.text, t.len);
            if (s != NULL && s->value.kind == SV_MACRO) {
                invoke_macro(c, s->value.macro, &t);
                continue;
            }
        }
        *out = t;
        return;
    }
}

const rt__sdl_token *rt__sdl_next(rt__sdl_ctx *c)
{
    if (c->has_la) {
        c->tok = c->la;
        c->has_la = 0;
    } else {
        rt__sdl_token t;
        fetch(c, &t);
        c->tok = t;
    }
    return &c->tok;
}

const rt__sdl_token *rt__sdl_peek(rt__sdl_ctx *c)
{
    if (!c->has_la) {
        rt__sdl_token t;
        fetch(c, &t);
        c->la = t;
        c->has_la = 1;
    }
    return &c->la;
}
