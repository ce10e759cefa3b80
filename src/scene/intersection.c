/* rt_intersection: the growable list of hits. */
#include "rt/hit.h"
#include "core/alloc.h"
#include "scene/intersection.h"

void rt_intersection_init(rt_intersection *list)
{
    if (list == NULL)
        return;
    list->hits = NULL;
    list->count = 0;
    list->capacity = 0;
}

void rt_intersection_release(rt_intersection *list)
{
    if (list == NULL)
        return;
    rt__free(list->hits);
    rt_intersection_init(list);
}

rt_status rt__intersection_reserve(rt_intersection *list, size_t capacity)
{
    size_t cap;
    rt_hitinfo *p;
    if (capacity <= list->capacity)
        return RT_OK;
    cap = list->capacity ? list->capacity : 8;
    while (cap < capacity) {
        if (cap > ((size_t)-1) / 2)
            return RT_ERR_OUT_OF_MEMORY;
        cap *= 2;
    }
    p = rt__realloc_array(list->hits, cap, sizeof *p);
    if (p == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    list->hits = p;
    list->capacity = cap;
    return RT_OK;
}
