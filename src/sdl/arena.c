/* Bump allocator for the parser: freed all at once, or back to a mark. */
#include "rt/alloc.h"
#include <stdlib.h>
#include <string.h>
#include "sdl/sdl_internal.h"

struct rt__sdl_block {
    rt__sdl_block *prev;
    size_t size, used;
    /* data follows, max-aligned */
};

#define RT_SDL_ALIGN 16u
#define RT_SDL_HEADER ((sizeof(rt__sdl_block) + RT_SDL_ALIGN - 1) & ~(size_t)(RT_SDL_ALIGN - 1))
#define RT_SDL_BLOCK_MIN (64u * 1024u)

void *rt__sdl_alloc(rt__sdl_ctx *c, rt__sdl_arena *a, size_t size)
{
    rt__sdl_block *b = a->head;
    size = (size + RT_SDL_ALIGN - 1) & ~(size_t)(RT_SDL_ALIGN - 1);
    if (size == 0)
        size = RT_SDL_ALIGN;
    if (b == NULL || b->size - b->used < size) {
        size_t want = size > RT_SDL_BLOCK_MIN ? size : RT_SDL_BLOCK_MIN;
        if (want > (size_t)-1 / 2)
            rt__sdl_oom(c);
        b = rt_malloc(RT_SDL_HEADER + want);
        if (b == NULL)
            rt__sdl_oom(c);
        b->prev = a->head;
        b->size = want;
        b->used = 0;
        a->head = b;
    }
    {
        void *p = (char *)b + RT_SDL_HEADER + b->used;
        b->used += size;
        memset(p, 0, size);
        return p;
    }
}

char *rt__sdl_strdup(rt__sdl_ctx *c, rt__sdl_arena *a, const char *s, size_t n)
{
    char *p = rt__sdl_alloc(c, a, n + 1);
    memcpy(p, s, n);
    p[n] = '\0';
    return p;
}

rt__sdl_mark rt__sdl_arena_mark(const rt__sdl_arena *a)
{
    rt__sdl_mark m;
    m.block = a->head;
    m.used = a->head ? a->head->used : 0;
    return m;
}

void rt__sdl_arena_release(rt__sdl_arena *a, rt__sdl_mark m)
{
    while (a->head != NULL && a->head != m.block) {
        rt__sdl_block *p = a->head->prev;
        rt_free(a->head);
        a->head = p;
    }
    if (a->head != NULL)
        a->head->used = m.used;
}

void rt__sdl_arena_free(rt__sdl_arena *a)
{
    while (a->head != NULL) {
        rt__sdl_block *p = a->head->prev;
        rt_free(a->head);
        a->head = p;
    }
}
