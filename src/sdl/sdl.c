/* The public API: options, loading, error reporting and the POV-Ray camera. */
#include "rt/alloc.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sdl/sdl_internal.h"

void rt_sdl_options_init(rt_sdl_options *o)
{
    if (o == NULL)
        return;
    memset(o, 0, sizeof *o);
    o->image_width = 800;
    o->image_height = 600;
    o->max_include_depth = 64;
    o->max_block_depth = 200;
}

/* ---- errors ----------------------------------------------------------------- */
const char *rt__sdl_file_name(const rt__sdl_ctx *c, int file)
{
    if (file < 0 || file >= c->file_count)
        return "<input>";
    return c->files[file]->path;
}

static void set_error(rt_sdl_error *e, rt_sdl_error_kind kind, const char *file, int line,
                      int col, const char *text)
{
    static const rt_status map[] = {
        RT_OK, RT_ERR_SCENE_FILE, RT_ERR_UNSUPPORTED, RT_ERR_SCENE_FILE,
        RT_ERR_SCENE_FILE, RT_ERR_IO, RT_ERR_OUT_OF_MEMORY
    };
    if (e == NULL)
        return;
    memset(e, 0, sizeof *e);
    e->kind = kind;
    e->status = map[kind];
    e->line = line;
    e->column = col;
    {
        /* "file:line:col: error: text", cut to the buffer (by design) */
        size_t n = 0, i;
        int w = 0;
        if (file != NULL) {
            snprintf(e->file, sizeof e->file, "%s", file);
            w = line > 0 ? snprintf(e->message, sizeof e->message, "%s:%d:%d: ", file, line, col)
                         : snprintf(e->message, sizeof e->message, "%s: ", file);
        }
        n = w < 0 ? 0 : (size_t)w < sizeof e->message ? (size_t)w : sizeof e->message - 1;
        for (i = 0; "error: "[i] != '\0' && n + 1 < sizeof e->message; i++)
            e->message[n++] = "error: "[i];
        for (i = 0; text[i] != '\0' && n + 1 < sizeof e->message; i++)
            e->message[n++] = text[i];
        e->message[n] = '\0';
    }
}

void rt__sdl_fail(rt__sdl_ctx *c, rt_sdl_error_kind kind, const rt__sdl_token *at,
                  const char *fmt, ...)
{
    char text[RT_SDL_MESSAGE_SIZE];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    if (at == NULL && c->file_count > 0)
        at = &c->tok;
    if (at != NULL && c->file_count > 0)
        set_error(c->err, kind, rt__sdl_file_name(c, at->file), at->line, at->col, text);
    else
        set_error(c->err, kind, NULL, 0, 0, text);
    longjmp(c->jump, 1);
}

void rt__sdl_oom(rt__sdl_ctx *c)
{
    rt__sdl_fail(c, RT_SDL_ERR_MEMORY, NULL, "out of memory");
}

void rt__sdl_expected(rt__sdl_ctx *c, const rt__sdl_token *t, const char *what)
{
    char buf[64];
    rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, t, "expected %s, found %s", what,
                 rt__sdl_describe(t, buf, sizeof buf));
}

void rt__sdl_unsupported(rt__sdl_ctx *c, const rt__sdl_token *t)
{
    rt__sdl_fail(c, RT_SDL_ERR_UNSUPPORTED, t, "'%.*s' is not supported (see docs/scene-format.md)",
                 t->len, t->text);
}

void rt__sdl_expect(rt__sdl_ctx *c, int kind, const char *what)
{
    rt__sdl_token t = *rt__sdl_next(c);
    if (t.kind != kind) {
        if (t.kind == TK_IDENT && t.kw == KW_UNSUPPORTED)
            rt__sdl_unsupported(c, &t);
        rt__sdl_expected(c, &t, what);
    }
}

void rt__sdl_enter(rt__sdl_ctx *c, const rt__sdl_token *at)
{
    if (++c->depth > c->opts.max_block_depth)
        rt__sdl_fail(c, RT_SDL_ERR_LIMIT, at, "nesting deeper than %d levels (objects, blocks, "
                     "parentheses or vectors)", c->opts.max_block_depth);
}

void rt__sdl_leave(rt__sdl_ctx *c)
{
    c->depth--;
}

int rt__sdl_add_file(rt__sdl_ctx *c, const char *path, char *text, size_t len)
{
    rt__sdl_file *f;
    const char *slash;
    if (c->file_count == c->file_cap) {
        int cap = c->file_cap > 0 && c->file_cap < (1 << 20) ? c->file_cap * 2 : 8;
        rt__sdl_file **p = rt_realloc(c->files, (size_t)(unsigned)cap * sizeof *p);
        if (p == NULL) {
            rt_free(text);
            rt__sdl_oom(c);
        }
        c->files = p;
        c->file_cap = cap;
    }
    f = rt_calloc(1, sizeof *f);
    if (f == NULL) {
        rt_free(text);
        rt__sdl_oom(c);
    }
    f->text = text;
    f->len = len;
    c->files[c->file_count++] = f;     /* owned by the context from here on */
    f->path = rt__sdl_strdup(c, &c->perm, path, strlen(path));
    slash = strrchr(path, '/');
    f->dir = rt__sdl_strdup(c, &c->perm, path, slash ? (size_t)(slash - path + 1) : 0);
    return c->file_count - 1;
}

/* ---- loading ------------------------------------------------------------------- */
static int valid_name(const char *s)
{
    size_t i;
    if (s == NULL || !((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z') || s[0] == '_'))
        return 0;
    for (i = 1; s[i]; i++)
        if (!((s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= 'a' && s[i] <= 'z') ||
              (s[i] >= '0' && s[i] <= '9') || s[i] == '_'))
            return 0;
    return 1;
}

static void cleanup(rt__sdl_ctx *c, int failed)
{
    size_t i;
    int k;
    for (i = 0; i < c->pending_count; i++)
        rt_object_destroy(c->pending[i]);
    rt_free(c->pending);
    for (k = 0; k < c->frame_count; k++)
        if (c->frames[k].table != NULL) {
            rt__sdl_table_free(c->frames[k].table);
            rt_free(c->frames[k].table);
        }
    rt_free(c->frames);
    rt_free(c->conds);
    for (k = 0; k < c->file_count; k++) {
        rt_free(c->files[k]->text);
        rt_free(c->files[k]);
    }
    rt_free(c->files);
    rt__sdl_table_free(&c->global);
    rt__sdl_arena_free(&c->perm);
    rt__sdl_arena_free(&c->temp);
    if (failed)
        rt_scene_destroy(c->scene);
    rt_free(c);
}

static void run(rt__sdl_ctx *c, const char *path, const char *text, const char *name)
{
    size_t i;
    rt_status st;
    rt__sdl_keyword_index(c->kw_slots);
    if (c->opts.include_dir_count > 0) {
        c->include_dirs = rt__sdl_alloc(c, &c->perm, c->opts.include_dir_count * sizeof(char *));
        for (i = 0; i < c->opts.include_dir_count; i++) {
            const char *d = c->opts.include_dirs[i];
            if (d == NULL)
                rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, NULL, "include directory %lu is NULL",
                             (unsigned long)i);
            c->include_dirs[i] = rt__sdl_strdup(c, &c->perm, d, strlen(d));
        }
    }
    st = rt_scene_create(&c->scene);
    if (st != RT_OK)
        rt__sdl_oom(c);
    /* the file frame first, so that -D names land in the global table */
    if (path != NULL)
        rt__sdl_open_file(c, path, NULL);
    else
        rt__sdl_open_string(c, text, name);
    for (i = 0; i < c->opts.define_count; i++) {
        const char *nm = c->opts.define_names ? c->opts.define_names[i] : NULL;
        rt__sdl_value v;
        if (!valid_name(nm) || rt__sdl_keyword(c->kw_slots, nm, (int)strlen(nm)) != KW_NONE)
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, NULL, "cannot declare '%s': not an identifier",
                         nm ? nm : "(null)");
        if (c->opts.define_values == NULL || !isfinite(c->opts.define_values[i]))
            rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, NULL, "the value declared for '%s' is not a "
                         "finite number", nm);
        memset(&v, 0, sizeof v);
        v.kind = SV_NUM;
        v.num.dim = 1;
        v.num.v[0] = c->opts.define_values[i];
        rt__sdl_bind_in(c, &c->global, nm, (int)strlen(nm), &v);
    }
    rt__sdl_parse_scene(c);
    if (rt_scene_set_ambient(c->scene, c->ambient_light) != RT_OK)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, NULL, "invalid ambient_light");
    if (rt_scene_set_trace_limits(c->scene, c->max_trace_level, 1.0 / 255.0) != RT_OK)
        rt__sdl_fail(c, RT_SDL_ERR_SEMANTIC, NULL, "invalid max_trace_level");
    if (!c->has_camera) {
        rt_sdl_pov_camera(rt_vec3_make(0, 0, 0), 0, rt_vec3_make(0, 0, 1), rt_vec3_make(0, 0, 1),
                          rt_vec3_make(1.33, 0, 0), rt_vec3_make(0, 1, 0), rt_vec3_make(0, 1, 0),
                          0, &c->camera);
    }
}

static rt_status load(const char *path, const char *text, const char *name,
                      const rt_sdl_options *opts, rt_sdl_scene *out, rt_sdl_error *err)
{
    rt__sdl_ctx *c;
    rt_status st;
    if (out != NULL)
        memset(out, 0, sizeof *out);
    set_error(err, RT_SDL_ERR_NONE, NULL, 0, 0, "");
    if (err != NULL)
        err->message[0] = '\0';
    if (out == NULL || (path == NULL && text == NULL)) {
        set_error(err, RT_SDL_ERR_SEMANTIC, NULL, 0, 0, "invalid argument (NULL)");
        if (err) err->status = RT_ERR_INVALID_ARGUMENT;
        return RT_ERR_INVALID_ARGUMENT;
    }
    c = rt_calloc(1, sizeof *c);
    if (c == NULL) {
        set_error(err, RT_SDL_ERR_MEMORY, NULL, 0, 0, "out of memory");
        return RT_ERR_OUT_OF_MEMORY;
    }
    if (opts != NULL)
        c->opts = *opts;
    else
        rt_sdl_options_init(&c->opts);
    if (c->opts.image_width < 1 || c->opts.image_height < 1 || c->opts.max_include_depth < 1 ||
        c->opts.max_block_depth < 1 ||
        (c->opts.include_dir_count > 0 && c->opts.include_dirs == NULL)) {
        rt_free(c);
        set_error(err, RT_SDL_ERR_SEMANTIC, NULL, 0, 0, "invalid options");
        return RT_ERR_INVALID_ARGUMENT;
    }
    c->err = err;
    c->version = 3.7;
    c->assumed_gamma = 1.0;
    c->max_trace_level = 5;
    c->ambient_light = rt_color_make(1, 1, 1);
    if (setjmp(c->jump) != 0) {
        st = err->status;
        cleanup(c, 1);
        return st;
    }
    run(c, path, text, name != NULL ? name : "<string>");
    out->scene = c->scene;
    out->camera = c->camera;
    out->has_camera = c->has_camera;
    out->image_width = c->opts.image_width;
    out->image_height = c->opts.image_height;
    out->max_trace_level = c->max_trace_level;
    out->assumed_gamma = c->assumed_gamma;
    out->version = c->version;
    out->object_count = c->object_count;
    out->light_count = c->light_count;
    cleanup(c, 0);
    return RT_OK;
}

rt_status rt_sdl_load_file(const char *path, const rt_sdl_options *opts, rt_sdl_scene *out,
                           rt_sdl_error *err)
{
    if (path == NULL) {
        if (out != NULL)
            memset(out, 0, sizeof *out);
        set_error(err, RT_SDL_ERR_SEMANTIC, NULL, 0, 0, "invalid argument (NULL path)");
        return RT_ERR_INVALID_ARGUMENT;
    }
    rt_sdl_error scratch;    /* keeps the kind, and so the status, without one */
    return load(path, NULL, NULL, opts, out, err != NULL ? err : &scratch);
}

rt_status rt_sdl_load_string(const char *text, const char *name, const rt_sdl_options *opts,
                             rt_sdl_scene *out, rt_sdl_error *err)
{
    if (text == NULL) {
        if (out != NULL)
            memset(out, 0, sizeof *out);
        set_error(err, RT_SDL_ERR_SEMANTIC, NULL, 0, 0, "invalid argument (NULL text)");
        return RT_ERR_INVALID_ARGUMENT;
    }
    rt_sdl_error scratch;
    return load(NULL, text, name, opts, out, err != NULL ? err : &scratch);
}

void rt_sdl_scene_release(rt_sdl_scene *s)
{
    if (s == NULL)
        return;
    rt_scene_destroy(s->scene);
    memset(s, 0, sizeof *s);
}

/* ---- camera ------------------------------------------------------------------------ */
static int finite3(rt_vec3 v) { return rt_vec3_is_finite(v); }

rt_status rt_sdl_pov_camera(rt_vec3 loc, int has_look_at, rt_vec3 look, rt_vec3 dir,
                            rt_vec3 right, rt_vec3 up, rt_vec3 sky, double angle,
                            rt_camera *out)
{
    double dl, rl, ul;
    rt_vec3 D = dir, R = right, U = up;
    rt_camera cam;
    if (out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!finite3(loc) || !finite3(look) || !finite3(dir) || !finite3(right) || !finite3(up) ||
        !finite3(sky) || !isfinite(angle))
        return RT_ERR_NOT_FINITE;
    dl = rt_vec3_length(dir);
    rl = rt_vec3_length(right);
    ul = rt_vec3_length(up);
    if (!(dl > 0 && rl > 0 && ul > 0) || angle < 0 || angle >= 180)
        return RT_ERR_INVALID_ARGUMENT;
    if (angle > 0) {
        dl = 0.5 * rl / tan(angle * (RT_SDL_PI / 360.0));
        D = rt_vec3_scale(rt_vec3_normalize(dir), dl);
    }
    if (has_look_at) {
        double handed = rt_vec3_dot(rt_vec3_cross(up, D), right);
        rt_vec3 v = rt_vec3_sub(look, loc), r;
        if (!(rt_vec3_length(v) > 0))
            return RT_ERR_INVALID_ARGUMENT;
        D = rt_vec3_scale(rt_vec3_normalize(v), dl);
        r = rt_vec3_cross(sky, D);
        if (!(rt_vec3_length(r) > 1e-12 * dl * rt_vec3_length(sky)))
            return RT_ERR_INVALID_ARGUMENT;
        R = rt_vec3_scale(rt_vec3_normalize(r), handed >= 0 ? rl : -rl);
        U = rt_vec3_scale(rt_vec3_normalize(handed >= 0 ? rt_vec3_cross(D, R) : rt_vec3_cross(R, D)), ul);
    }
    cam.eye = loc;
    cam.u = rt_vec3_normalize(R);
    cam.v = rt_vec3_normalize(U);
    cam.n = rt_vec3_neg(rt_vec3_normalize(D));
    if (fabs(rt_vec3_dot(cam.u, cam.v)) > 1e-9 || fabs(rt_vec3_dot(cam.u, cam.n)) > 1e-9 ||
        fabs(rt_vec3_dot(cam.v, cam.n)) > 1e-9)
        return RT_ERR_INVALID_ARGUMENT;
    cam.aspect = rt_vec3_length(R) / rt_vec3_length(U);
    cam.view_angle = 2.0 * atan(0.5 * rt_vec3_length(U) / rt_vec3_length(D)) * (180.0 / RT_SDL_PI);
    if (!rt_vec3_is_finite(cam.u) || !rt_vec3_is_finite(cam.v) || !rt_vec3_is_finite(cam.n) ||
        !isfinite(cam.aspect) || !isfinite(cam.view_angle))
        return RT_ERR_NOT_FINITE;
    *out = cam;
    return RT_OK;
}
