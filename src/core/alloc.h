/* Internal allocation: every heap allocation of the core goes through these
 * so that a host allocator (and the tests' failing allocator) has one place
 * to hook in. */
#ifndef RT_CORE_ALLOC_H
#define RT_CORE_ALLOC_H
#include <stddef.h>

#if defined(__GNUC__) && __GNUC__ >= 4
#  define RT_INTERNAL __attribute__((visibility("hidden")))
#else
#  define RT_INTERNAL
#endif

RT_INTERNAL void *rt__malloc(size_t size);
RT_INTERNAL void *rt__calloc(size_t count, size_t size);
/* Like realloc, but refuses count * size overflow (returns NULL, `p` kept). */
RT_INTERNAL void *rt__realloc_array(void *p, size_t count, size_t size);
RT_INTERNAL void rt__free(void *p);
/* Blocks whose size the caller always knows (objects: millions of them) go
 * without the size header: freed with rt__free_sized and that same size. */
RT_INTERNAL void *rt__malloc_sized(size_t size);
RT_INTERNAL void rt__free_sized(void *p, size_t size);
#endif
