/* Internal allocation through the host's rt_alloc_fn (rt/alloc.h).
 *
 * The Lua-style hook needs the old size on resize and free, so every block
 * carries a header in front of it holding the size rt asked for; the header
 * is as large as the strictest alignment of the basic types, so the user
 * part keeps malloc's alignment.  A count of live blocks lets
 * rt_set_allocator refuse to switch heaps under live memory. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "rt/alloc.h"
#include "core/alloc.h"

/* C99 has no max_align_t: a union of the basic types has its alignment (and
 * a size that is a multiple of it). */
typedef union rt__align {
    size_t size;
    long double ld;
    double d;
    long long ll;
    void *p;
    void (*fp)(void);
} rt__align;
#define RT_HEADER sizeof(rt__align)

static void *default_alloc(void *user, void *ptr, size_t old_size, size_t new_size)
{
    (void)user;
    (void)old_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    return realloc(ptr, new_size);
}

static rt_alloc_fn alloc_fn = default_alloc;
static void *alloc_user = NULL;
static long live_blocks = 0;

#if defined(__GNUC__) || defined(__clang__)
#  define LIVE_ADD(n) ((void)__atomic_add_fetch(&live_blocks, (n), __ATOMIC_RELAXED))
#  define LIVE_GET() __atomic_load_n(&live_blocks, __ATOMIC_SEQ_CST)
#else
#  define LIVE_ADD(n) ((void)(live_blocks += (n)))
#  define LIVE_GET() live_blocks
#endif

rt_status rt_set_allocator(rt_alloc_fn fn, void *user)
{
    if (fn == NULL) {
        if (user != NULL)
            return RT_ERR_INVALID_ARGUMENT;
        fn = default_alloc;
    }
    if (fn == alloc_fn && user == alloc_user)
        return RT_OK;
    if (LIVE_GET() != 0)
        return RT_ERR_INVALID_ARGUMENT;
    alloc_fn = fn;
    alloc_user = user;
    return RT_OK;
}

void rt_get_allocator(rt_alloc_fn *fn, void **user)
{
    if (fn != NULL)
        *fn = alloc_fn;
    if (user != NULL)
        *user = alloc_user;
}

static size_t *header_of(void *p) { return (size_t *)((unsigned char *)p - RT_HEADER); }

/* Resizes the user block p (NULL: a new block) to `size` user bytes. */
static void *resize(void *p, size_t size)
{
    size_t old = 0, *h;
    void *base = NULL;
    if (size == 0)
        size = 1;
    if (size > SIZE_MAX - RT_HEADER)
        return NULL;
    if (p != NULL) {
        base = header_of(p);
        old = *(size_t *)base + RT_HEADER;
    }
    h = (size_t *)alloc_fn(alloc_user, base, old, size + RT_HEADER);
    if (h == NULL)
        return NULL;
    *h = size;
    if (p == NULL)
        LIVE_ADD(1);
    return (unsigned char *)h + RT_HEADER;
}

void *rt__malloc(size_t size) { return resize(NULL, size); }

void *rt__calloc(size_t count, size_t size)
{
    void *p;
    if (size != 0 && count > SIZE_MAX / size)
        return NULL;
    p = resize(NULL, count * size);
    if (p != NULL)
        memset(p, 0, count * size);
    return p;
}

void *rt__realloc_array(void *p, size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size)
        return NULL;
    return resize(p, count * size);
}

void rt__free(void *p)
{
    size_t *h;
    if (p == NULL)
        return;
    h = header_of(p);
    (void)alloc_fn(alloc_user, h, *h + RT_HEADER, 0);
    LIVE_ADD(-1);
}

void *rt__malloc_sized(size_t size)
{
    void *p = alloc_fn(alloc_user, NULL, 0, size ? size : 1);
    if (p != NULL)
        LIVE_ADD(1);
    return p;
}

void rt__free_sized(void *p, size_t size)
{
    if (p == NULL)
        return;
    (void)alloc_fn(alloc_user, p, size ? size : 1, 0);
    LIVE_ADD(-1);
}

void *rt_malloc(size_t size) { return rt__malloc(size); }
void *rt_calloc(size_t count, size_t size) { return rt__calloc(count, size); }
void *rt_realloc(void *p, size_t size) { return rt__realloc_array(p, size, 1); }
void rt_free(void *p) { rt__free(p); }
