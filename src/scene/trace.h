/* Per-query (or per-thread) tracing state: scratch space for boolean
 * objects' hit lists, reused across rays so tracing allocates nothing once
 * warm, and the first error met (only out-of-memory can happen). */
#ifndef RT_SCENE_TRACE_H
#define RT_SCENE_TRACE_H
#include "rt/hit.h"
#include "rt/shade.h"
#include "core/alloc.h"

#define RT_TRACE_LOCAL_HITS 32

typedef struct rt__trace {
    rt_hitinfo *hits;      /* scratch: `local` until it outgrows it         */
    size_t capacity;
    rt_status status;      /* RT_OK, or the first error                     */
    rt_render_stats stats; /* rays and shape tests traced with this state   */
    rt_hitinfo local[RT_TRACE_LOCAL_HITS];
} rt__trace;

RT_INTERNAL void rt__trace_init(rt__trace *tr);
/* into += s, field by field */
RT_INTERNAL void rt__stats_add(rt_render_stats *into, const rt_render_stats *s);
RT_INTERNAL void rt__trace_release(rt__trace *tr);
/* Makes room for `need` scratch hits; on failure records the error in
 * tr->status and returns 0.  Pointers into the scratch may move: index it. */
RT_INTERNAL int rt__trace_reserve(rt__trace *tr, size_t need);
#endif
