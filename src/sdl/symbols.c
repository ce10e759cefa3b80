/* Identifiers: a stack of tables (global, then one per include file and per
 * macro call), searched innermost first — POV-Ray's dynamic scoping. */
#include <string.h>
#include "sdl/sdl_internal.h"

static unsigned hash_name(const char *s, int len)
{
    unsigned h = 2166136261u;
    int i;
    for (i = 0; i < len; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h % RT_SDL_BUCKETS;
}

static rt__sdl_sym *find_in(rt__sdl_table *t, const char *name, int len)
{
    rt__sdl_sym *s;
    for (s = t->bucket[hash_name(name, len)]; s != NULL; s = s->next)
        if ((int)strlen(s->name) == len && memcmp(s->name, name, (size_t)len) == 0)
            return s;
    return NULL;
}

rt__sdl_sym *rt__sdl_lookup(rt__sdl_ctx *c, const char *name, int len)
{
    int i;
    for (i = c->frame_count - 1; i >= 0; i--) {
        if (c->frames[i].table != NULL) {
            rt__sdl_sym *s = find_in(c->frames[i].table, name, len);
            if (s != NULL)
                return s;
        }
    }
    return find_in(&c->global, name, len);
}

rt__sdl_node *rt__sdl_copy_tree(rt__sdl_ctx *c, rt__sdl_arena *a, const rt__sdl_node *n)
{
    rt__sdl_node *m = rt__sdl_alloc(c, a, sizeof *m);
    size_t i;
    rt__sdl_enter(c, NULL);
    *m = *n;
    if (n->child_count > 0) {
        m->children = rt__sdl_alloc(c, a, n->child_count * sizeof *m->children);
        for (i = 0; i < n->child_count; i++)
            m->children[i] = rt__sdl_copy_tree(c, a, n->children[i]);
    }
    rt__sdl_leave(c);
    return m;
}

static void copy_value(rt__sdl_ctx *c, rt__sdl_arena *a, rt__sdl_value *dst, const rt__sdl_value *src)
{
    *dst = *src;
    if (src->kind == SV_OBJECT && src->node != NULL)
        dst->node = rt__sdl_copy_tree(c, a, src->node);
    if (src->kind == SV_STRING && src->str != NULL)
        dst->str = rt__sdl_strdup(c, a, src->str, strlen(src->str));
    /* macros live in the permanent arena and are shared */
}

void rt__sdl_bind_in(rt__sdl_ctx *c, rt__sdl_table *t, const char *name, int len,
                     const rt__sdl_value *v)
{
    rt__sdl_sym *s = find_in(t, name, len);
    if (s == NULL) {
        unsigned h = hash_name(name, len);
        s = rt__sdl_alloc(c, &t->arena, sizeof *s);
        s->name = rt__sdl_strdup(c, &t->arena, name, (size_t)len);
        s->next = t->bucket[h];
        copy_value(c, &t->arena, &s->value, v);
        t->bucket[h] = s;   /* linked only once fully built */
    } else {
        rt__sdl_value tmp;
        copy_value(c, &t->arena, &tmp, v);
        s->value = tmp;     /* the old value's storage stays in the arena */
    }
}

void rt__sdl_bind(rt__sdl_ctx *c, const char *name, int len, const rt__sdl_value *v, int local)
{
    int i;
    if (local) {
        for (i = c->frame_count - 1; i >= 0; i--)
            if (c->frames[i].table != NULL) {
                rt__sdl_bind_in(c, c->frames[i].table, name, len, v);
                return;
            }
        rt__sdl_bind_in(c, &c->global, name, len, v);
        return;
    }
    for (i = c->frame_count - 1; i >= 0; i--)
        if (c->frames[i].table != NULL && find_in(c->frames[i].table, name, len) != NULL) {
            rt__sdl_bind_in(c, c->frames[i].table, name, len, v);
            return;
        }
    rt__sdl_bind_in(c, &c->global, name, len, v);
}

static int undef_in(rt__sdl_table *t, const char *name, int len)
{
    rt__sdl_sym **pp = &t->bucket[hash_name(name, len)];
    while (*pp != NULL) {
        if ((int)strlen((*pp)->name) == len && memcmp((*pp)->name, name, (size_t)len) == 0) {
            *pp = (*pp)->next;
            return 1;
        }
        pp = &(*pp)->next;
    }
    return 0;
}

int rt__sdl_undef(rt__sdl_ctx *c, const char *name, int len)
{
    int i;
    for (i = c->frame_count - 1; i >= 0; i--)
        if (c->frames[i].table != NULL && undef_in(c->frames[i].table, name, len))
            return 1;
    return undef_in(&c->global, name, len);
}

void rt__sdl_table_free(rt__sdl_table *t)
{
    rt__sdl_arena_free(&t->arena);
    memset(t->bucket, 0, sizeof t->bucket);
}
