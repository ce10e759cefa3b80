#include <stdint.h>
#include <stdlib.h>
#include "core/alloc.h"

void *rt__malloc(size_t size) { return malloc(size ? size : 1); }

void *rt__calloc(size_t count, size_t size)
{
    return calloc(count ? count : 1, size ? size : 1);
}

void *rt__realloc_array(void *p, size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size)
        return NULL;
    size = count * size;
    return realloc(p, size != 0 ? size : 1);
}

void rt__free(void *p) { free(p); }
