/* Internal interface shared by the SDL (POV-Ray scene language) files.
 *
 * One parse = one rt__sdl_ctx.  Errors are raised with rt__sdl_fail(), which
 * formats the message and longjmps back to the loader (sdl.c); everything
 * the parse allocated lives in arenas or in lists the context owns, so the
 * loader frees it all in one place on every path.
 */
#ifndef RT_SDL_INTERNAL_H
#define RT_SDL_INTERNAL_H

#include <setjmp.h>
#include <stddef.h>
#include "rt/rt.h"
#include "rt/sdl.h"

#if defined(__GNUC__) && __GNUC__ >= 4
#  define RT_SDL_INTERNAL __attribute__((visibility("hidden")))
#else
#  define RT_SDL_INTERNAL
#endif

#if defined(__GNUC__)
#  define RT_SDL_NORETURN __attribute__((noreturn))
#  define RT_SDL_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define RT_SDL_NORETURN
#  define RT_SDL_PRINTF(a, b)
#endif

typedef struct rt__sdl_ctx rt__sdl_ctx;

#define RT_SDL_PI 3.14159265358979323846

/* ---- arena.c: bump allocator; failure raises RT_SDL_ERR_MEMORY ---------- */
typedef struct rt__sdl_block rt__sdl_block;
typedef struct rt__sdl_arena {
    rt__sdl_block *head;
} rt__sdl_arena;
typedef struct rt__sdl_mark { rt__sdl_block *block; size_t used; } rt__sdl_mark;

RT_SDL_INTERNAL void *rt__sdl_alloc(rt__sdl_ctx *c, rt__sdl_arena *a, size_t size);
RT_SDL_INTERNAL char *rt__sdl_strdup(rt__sdl_ctx *c, rt__sdl_arena *a, const char *s, size_t n);
RT_SDL_INTERNAL rt__sdl_mark rt__sdl_arena_mark(const rt__sdl_arena *a);
RT_SDL_INTERNAL void rt__sdl_arena_release(rt__sdl_arena *a, rt__sdl_mark m);
RT_SDL_INTERNAL void rt__sdl_arena_free(rt__sdl_arena *a);

/* ---- lexer.c: raw tokens ------------------------------------------------ */
enum {
    TK_EOF = 0,
    TK_NUMBER = 256, TK_IDENT, TK_STRING, TK_DIRECTIVE,
    TK_LE, TK_GE, TK_NE
    /* single characters are their own code: { } ( ) < > , ; = + - * / . ? : ! & | [ ] */
};

typedef struct rt__sdl_token {
    int kind;
    int kw;              /* keyword id (KW_*) for TK_IDENT / TK_DIRECTIVE, 0 if none */
    double num;
    const char *text;    /* points into the file's text (not NUL-terminated) */
    int len;
    int file, line, col;
} rt__sdl_token;

typedef struct rt__sdl_pos {
    int file;
    size_t off;
    int line, col;
} rt__sdl_pos;

typedef struct rt__sdl_file {
    char *path;          /* as given / as found                        */
    char *dir;           /* directory part, "" for the current one     */
    char *text;          /* NUL-terminated contents                    */
    size_t len;
} rt__sdl_file;

/* Reads one raw token at *pos, advancing it. */
RT_SDL_INTERNAL void rt__sdl_lex(rt__sdl_ctx *c, rt__sdl_pos *pos, rt__sdl_token *out);
/* "'name'" style description of a token for messages, into buf. */
RT_SDL_INTERNAL const char *rt__sdl_describe(const rt__sdl_token *t, char *buf, size_t size);

/* ---- keywords.c --------------------------------------------------------- */
enum {
    KW_NONE = 0,
    KW_UNSUPPORTED,      /* a POV-Ray reserved word outside the subset */
    /* directives */
    KW_D_VERSION, KW_D_DECLARE, KW_D_LOCAL, KW_D_UNDEF, KW_D_IF, KW_D_IFDEF,
    KW_D_IFNDEF, KW_D_ELSE, KW_D_ELSEIF, KW_D_END, KW_D_MACRO, KW_D_INCLUDE,
    KW_D_DEBUG, KW_D_WARNING, KW_D_ERROR, KW_D_WHILE, KW_D_FOR, KW_D_SWITCH,
    KW_D_CASE, KW_D_RANGE, KW_D_BREAK, KW_D_DEFAULT,
    /* scene items */
    KW_CAMERA, KW_LIGHT_SOURCE, KW_BACKGROUND, KW_GLOBAL_SETTINGS,
    KW_SPHERE, KW_BOX, KW_CYLINDER, KW_CONE, KW_TORUS, KW_PLANE, KW_DISC,
    KW_UNION, KW_INTERSECTION, KW_DIFFERENCE, KW_MERGE, KW_OBJECT,
    /* modifiers */
    KW_TRANSLATE, KW_ROTATE, KW_SCALE, KW_MATRIX, KW_PIGMENT, KW_FINISH,
    KW_INTERIOR, KW_TEXTURE, KW_NO_SHADOW, KW_INVERSE, KW_OPEN, KW_STURM,
    KW_HOLLOW,
    /* camera */
    KW_PERSPECTIVE, KW_LOCATION, KW_LOOK_AT, KW_UP, KW_RIGHT, KW_SKY,
    KW_ANGLE, KW_DIRECTION,
    /* finish / interior */
    KW_AMBIENT, KW_DIFFUSE, KW_SPECULAR, KW_ROUGHNESS, KW_PHONG,
    KW_PHONG_SIZE, KW_REFLECTION, KW_EMISSION, KW_IOR,
    /* global settings */
    KW_ASSUMED_GAMMA, KW_AMBIENT_LIGHT, KW_MAX_TRACE_LEVEL,
    /* colours */
    KW_COLOR, KW_RGB, KW_RGBF, KW_RGBT, KW_RGBFT, KW_RED, KW_GREEN, KW_BLUE,
    KW_FILTER, KW_TRANSMIT, KW_GRAY,
    /* expression words */
    KW_X, KW_Y, KW_Z, KW_T, KW_PI, KW_TRUE, KW_FALSE, KW_IMAGE_WIDTH,
    KW_IMAGE_HEIGHT, KW_VERSION, KW_CLOCK,
    KW_SIN, KW_COS, KW_TAN, KW_ASIN, KW_ACOS, KW_ATAN, KW_ATAN2, KW_SQRT,
    KW_POW, KW_ABS, KW_EXP, KW_LOG, KW_LN, KW_FLOOR, KW_CEIL, KW_INT,
    KW_MOD, KW_MIN, KW_MAX, KW_RADIANS, KW_DEGREES, KW_VLENGTH, KW_VDOT,
    KW_VCROSS, KW_VNORMALIZE, KW_DEFINED, KW_SELECT, KW_DIV,
    KW_COUNT
};

/* The keyword id of a word, KW_NONE for an ordinary identifier, through
 * an index each context builds once. */
#define RT_SDL_KW_SLOTS 2048
RT_SDL_INTERNAL void rt__sdl_keyword_index(unsigned short slots[RT_SDL_KW_SLOTS]);
RT_SDL_INTERNAL int rt__sdl_keyword(const unsigned short slots[RT_SDL_KW_SLOTS],
                                    const char *text, int len);
RT_SDL_INTERNAL int rt__sdl_directive(const char *text, int len);

/* ---- values -------------------------------------------------------------- */
typedef struct rt__sdl_num {
    double v[5];
    int dim;             /* 1 float, 2..5 vector                          */
    int is_color;        /* a colour (5 components r g b filter transmit) */
} rt__sdl_num;

typedef struct rt__sdl_finish {
    rt_color ambient, emission;
    double diffuse, specular, roughness, phong, phong_size;
    rt_color reflection;
} rt__sdl_finish;

typedef struct rt__sdl_texture {
    double pigment[5];   /* r g b filter transmit */
    rt__sdl_finish finish;
} rt__sdl_texture;

enum { SN_SPHERE, SN_BOX, SN_CYLINDER, SN_CONE, SN_TORUS, SN_PLANE, SN_DISC,
       SN_UNION, SN_INTERSECTION, SN_DIFFERENCE, SN_MERGE };

/* A parsed object: a primitive (placed by ctm, which includes the mapping of
 * POV-Ray's shape onto rt's generic one) or a CSG node (ctm = its own
 * modifiers; children keep theirs, relative to it).  Immutable once parsed:
 * `object { NAME ... }` copies the root and shares the children. */
typedef struct rt__sdl_node rt__sdl_node;
struct rt__sdl_node {
    int kind;
    rt_shape_kind shape;   /* primitives */
    double param;          /* taper s / torus minor radius */
    unsigned flags;        /* RT_CYL_OPEN_* */
    rt_mat4 ctm;
    int has_texture;
    rt__sdl_texture texture;
    int has_ior;
    double ior;
    int no_shadow, inverse;
    rt__sdl_node **children;
    size_t child_count;
    int file, line, col;   /* where the object's keyword is */
};

typedef struct rt__sdl_macro {
    char *name;
    char **params;
    int param_count;
    rt__sdl_pos body;      /* just after the parameter list */
    int file, line, col;
} rt__sdl_macro;

enum { SV_NUM = 1, SV_PIGMENT, SV_FINISH, SV_TEXTURE, SV_INTERIOR, SV_OBJECT,
       SV_STRING, SV_MACRO };

typedef struct rt__sdl_value {
    int kind;
    rt__sdl_num num;
    double pigment[5];
    rt__sdl_finish finish;
    rt__sdl_texture texture;
    double ior;
    rt__sdl_node *node;
    char *str;
    rt__sdl_macro *macro;
} rt__sdl_value;

/* ---- symbols.c ------------------------------------------------------------ */
typedef struct rt__sdl_sym rt__sdl_sym;
struct rt__sdl_sym {
    char *name;
    rt__sdl_value value;
    rt__sdl_sym *next;
};
#define RT_SDL_BUCKETS 64
typedef struct rt__sdl_table {
    rt__sdl_sym *bucket[RT_SDL_BUCKETS];
    rt__sdl_arena arena;   /* the symbols and their values */
} rt__sdl_table;

/* Looks `name` up from the innermost table outwards; NULL if undeclared. */
RT_SDL_INTERNAL rt__sdl_sym *rt__sdl_lookup(rt__sdl_ctx *c, const char *name, int len);
/* Binds name to a deep copy of *v: #local (local = 1) in the innermost
 * table, #declare in the innermost table that has it, else the global one. */
RT_SDL_INTERNAL void rt__sdl_bind(rt__sdl_ctx *c, const char *name, int len,
                                  const rt__sdl_value *v, int local);
RT_SDL_INTERNAL void rt__sdl_bind_in(rt__sdl_ctx *c, rt__sdl_table *t, const char *name,
                                     int len, const rt__sdl_value *v);
RT_SDL_INTERNAL int rt__sdl_undef(rt__sdl_ctx *c, const char *name, int len);
RT_SDL_INTERNAL rt__sdl_node *rt__sdl_copy_tree(rt__sdl_ctx *c, rt__sdl_arena *a,
                                                const rt__sdl_node *n);
RT_SDL_INTERNAL void rt__sdl_table_free(rt__sdl_table *t);

/* ---- stream.c: directives, macros, includes ---------------------------------- */
enum { FR_FILE, FR_MACRO };
typedef struct rt__sdl_frame {
    int kind;
    rt__sdl_pos pos;
    rt__sdl_table *table;  /* locals (#local, macro parameters) */
    int cond_base;         /* conditional stack height when entered */
    const rt__sdl_macro *macro;
    int line, col, file;   /* where it was entered from (for messages) */
} rt__sdl_frame;

typedef struct rt__sdl_cond {
    int frame;             /* frame index that opened it */
    int file, line, col;
} rt__sdl_cond;

/* The next token after directives and macro calls are processed. */
RT_SDL_INTERNAL const rt__sdl_token *rt__sdl_next(rt__sdl_ctx *c);
RT_SDL_INTERNAL const rt__sdl_token *rt__sdl_peek(rt__sdl_ctx *c);
/* The next raw token of the current frame (no lookahead may be pending). */
RT_SDL_INTERNAL rt__sdl_token rt__sdl_raw_token(rt__sdl_ctx *c);
/* Opens the top-level file / string as the first frame. */
RT_SDL_INTERNAL void rt__sdl_open_file(rt__sdl_ctx *c, const char *path, const rt__sdl_token *from);
RT_SDL_INTERNAL void rt__sdl_open_string(rt__sdl_ctx *c, const char *text, const char *name);

/* ---- expr.c ------------------------------------------------------------------ */
/* A numeric expression (float, vector or colour). */
RT_SDL_INTERNAL rt__sdl_num rt__sdl_expr(rt__sdl_ctx *c);
RT_SDL_INTERNAL double rt__sdl_float(rt__sdl_ctx *c);
RT_SDL_INTERNAL rt_vec3 rt__sdl_vector(rt__sdl_ctx *c);
/* A float inside '<' ... '>' (where '>' ends it rather than compares). */
RT_SDL_INTERNAL double rt__sdl_component(rt__sdl_ctx *c);
/* A colour: the five components r g b filter transmit. */
RT_SDL_INTERNAL void rt__sdl_color(rt__sdl_ctx *c, double out[5]);
/* Starts of things rt__sdl_expr accepts. */
RT_SDL_INTERNAL int rt__sdl_starts_expr(rt__sdl_ctx *c, const rt__sdl_token *t);
/* A string expression ("..." only). */
RT_SDL_INTERNAL char *rt__sdl_string(rt__sdl_ctx *c, rt__sdl_arena *a);

/* ---- parser.c ------------------------------------------------------------------ */
RT_SDL_INTERNAL void rt__sdl_parse_scene(rt__sdl_ctx *c);
/* Any value (after '=' of #declare, a macro argument). */
RT_SDL_INTERNAL void rt__sdl_parse_value(rt__sdl_ctx *c, rt__sdl_value *out);
RT_SDL_INTERNAL void rt__sdl_texture_default(rt__sdl_texture *t);

/* ---- builder.c ------------------------------------------------------------------ */
/* Turns a parsed top-level object into rt objects added to c->scene. */
RT_SDL_INTERNAL void rt__sdl_build(rt__sdl_ctx *c, const rt__sdl_node *n);
RT_SDL_INTERNAL void rt__sdl_material(const rt__sdl_texture *t, double ior, rt_material *m);

/* ---- sdl.c: the context, errors ------------------------------------------------ */
struct rt__sdl_ctx {
    jmp_buf jump;
    rt_sdl_error *err;
    rt_sdl_options opts;
    char **include_dirs;   /* copies */

    rt__sdl_file **files;
    int file_count, file_cap;

    rt__sdl_frame *frames;
    int frame_count, frame_cap;
    rt__sdl_cond *conds;
    int cond_count, cond_cap;

    rt__sdl_table global;
    rt__sdl_arena perm;    /* macros, file names */
    rt__sdl_arena temp;    /* the object being parsed */

    rt__sdl_token tok;     /* last token returned by next */
    rt__sdl_token la;      /* lookahead */
    int has_la;
    int depth;             /* block / expression nesting */
    int no_expand;         /* next identifier is not expanded as a macro */
    unsigned short kw_slots[RT_SDL_KW_SLOTS];

    rt_scene *scene;
    rt_object **pending;   /* objects being built, destroyed on error */
    size_t pending_count, pending_cap;

    /* results */
    int has_camera;
    rt_camera camera;
    double version, assumed_gamma;
    int max_trace_level;
    rt_color ambient_light;
    size_t object_count, light_count;
};

RT_SDL_INTERNAL RT_SDL_NORETURN RT_SDL_PRINTF(4, 5)
void rt__sdl_fail(rt__sdl_ctx *c, rt_sdl_error_kind kind, const rt__sdl_token *at,
                  const char *fmt, ...);
RT_SDL_INTERNAL RT_SDL_NORETURN void rt__sdl_oom(rt__sdl_ctx *c);
/* Helpers for the parsers: expect a punctuation/keyword, or fail with
 * "expected X, found Y". */
RT_SDL_INTERNAL void rt__sdl_expect(rt__sdl_ctx *c, int kind, const char *what);
RT_SDL_INTERNAL RT_SDL_NORETURN void rt__sdl_expected(rt__sdl_ctx *c, const rt__sdl_token *t,
                                                      const char *what);
RT_SDL_INTERNAL RT_SDL_NORETURN void rt__sdl_unsupported(rt__sdl_ctx *c, const rt__sdl_token *t);
RT_SDL_INTERNAL void rt__sdl_enter(rt__sdl_ctx *c, const rt__sdl_token *at);
RT_SDL_INTERNAL void rt__sdl_leave(rt__sdl_ctx *c);
RT_SDL_INTERNAL const char *rt__sdl_file_name(const rt__sdl_ctx *c, int file);
/* Adds a file to the context (takes ownership of text). */
RT_SDL_INTERNAL int rt__sdl_add_file(rt__sdl_ctx *c, const char *path, char *text, size_t len);

#endif
