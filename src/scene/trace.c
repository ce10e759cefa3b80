#include <string.h>
#include "scene/trace.h"

void rt__trace_init(rt__trace *tr)
{
    tr->hits = tr->local;
    tr->capacity = RT_TRACE_LOCAL_HITS;
    tr->status = RT_OK;
    memset(&tr->stats, 0, sizeof tr->stats);
}

void rt__trace_release(rt__trace *tr)
{
    if (tr->hits != tr->local)
        rt__free(tr->hits);
    rt__trace_init(tr);
}

int rt__trace_reserve(rt__trace *tr, size_t need)
{
    size_t cap = tr->capacity;
    rt_hitinfo *p;
    if (need <= cap)
        return 1;
    while (cap < need) {
        if (cap > ((size_t)-1) / 2 / sizeof *p)
            goto fail;
        cap *= 2;
    }
    if (tr->hits == tr->local) {
        p = rt__realloc_array(NULL, cap, sizeof *p);
        if (p != NULL)
            memcpy(p, tr->local, sizeof tr->local);
    } else {
        p = rt__realloc_array(tr->hits, cap, sizeof *p);
    }
    if (p == NULL)
        goto fail;
    tr->hits = p;
    tr->capacity = cap;
    return 1;
fail:
    if (tr->status == RT_OK)
        tr->status = RT_ERR_OUT_OF_MEMORY;
    return 0;
}

void rt__stats_add(rt_render_stats *into, const rt_render_stats *s)
{
    size_t i;
    into->primary_rays += s->primary_rays;
    into->shadow_rays += s->shadow_rays;
    into->reflected_rays += s->reflected_rays;
    into->refracted_rays += s->refracted_rays;
    for (i = 0; i < sizeof s->shape_tests / sizeof s->shape_tests[0]; i++)
        into->shape_tests[i] += s->shape_tests[i];
}
