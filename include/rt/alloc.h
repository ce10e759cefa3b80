/*
 * rt/alloc.h — plugging in the host program's allocator.
 *
 * Every heap allocation rt makes (objects, scenes, hit lists, the scratch of
 * deep boolean objects, render threads' state, the scene-file loader's
 * memory) goes through one process-wide allocation function.  By default it
 * is malloc/realloc/free.  A host that wants its own heap (an arena, a
 * memory budget, a counting allocator for tests) installs a function with
 * the contract of Lua's lua_Alloc:
 *
 *   void *fn(void *user, void *ptr, size_t old_size, size_t new_size);
 *
 *   - new_size == 0: free `ptr` (which may be NULL) and return NULL;
 *   - ptr == NULL (then old_size is 0): allocate new_size bytes;
 *   - otherwise: resize the block `ptr` of old_size bytes to new_size bytes,
 *     keeping its contents like realloc(); on failure return NULL and leave
 *     the old block as it was.
 *   - any allocation or resize may fail by returning NULL: rt then returns
 *     RT_ERR_OUT_OF_MEMORY from the call that needed the memory, with the
 *     caller's data unchanged (see docs/errors.md and docs/reliability.md).
 *   - returned blocks must be aligned for any object type (as malloc's are).
 *   - `old_size` is always the exact size of the block as last allocated or
 *     resized through fn (rt keeps a small header in front of each block to
 *     remember it, so sizes include that header).
 *   - the function may be called from several threads at once (rt_render
 *     with threads > 1, or a host tracing from its own threads): make it
 *     thread-safe if the host uses rt from more than one thread.
 *   - it must not call back into rt.
 *
 * Rules (like SQLite's sqlite3_config(SQLITE_CONFIG_MALLOC)):
 *   - the setting is process-wide;
 *   - call rt_set_allocator before creating any rt object, or after every
 *     rt object (objects, scenes, rt_intersection lists that hold hits,
 *     loaded scene files) has been destroyed, and never while another
 *     thread is inside an rt call.  Memory is always returned to the
 *     function that allocated it, so switching with live blocks would hand
 *     them to the wrong heap: rt refuses the switch while any block it
 *     allocated is live (RT_ERR_INVALID_ARGUMENT) — this check is a safety
 *     net, not a lock: it cannot see a call starting on another thread.
 *   - rt_image_read's buffer is not affected: it is always malloc'd (free it
 *     with free()), so that tools can use it without knowing the allocator.
 */
#ifndef RT_ALLOC_H
#define RT_ALLOC_H

#include <stddef.h>
#include "rt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The allocation function: see the contract above. */
typedef void *(*rt_alloc_fn)(void *user, void *ptr, size_t old_size, size_t new_size);

/*
 * Installs `fn` (called with `user` as its first argument) as rt's
 * allocator.  fn == NULL restores the default (malloc/realloc/free); `user`
 * must then be NULL.  Errors, setting unchanged: RT_ERR_INVALID_ARGUMENT
 * (fn == NULL with user != NULL, or memory allocated by the current
 * allocator is still live).  Setting the same fn and user again is RT_OK.
 */
RT_API rt_status rt_set_allocator(rt_alloc_fn fn, void *user);

/*
 * The allocator in use: *fn is never NULL (the default is an rt function
 * with the same contract, so a host allocator may wrap it: get it first,
 * then install a function that forwards to it).  Either pointer may be NULL
 * when that part is not wanted.
 */
RT_API void rt_get_allocator(rt_alloc_fn *fn, void **user);

/* Blocks from rt's allocator, for libraries built on rt (rtrace_sdl and
 * rtrace_image allocate through these, so the host's function sees all of
 * rt's memory) and for hosts that want the same.  malloc/calloc/realloc/
 * free semantics: NULL on failure (realloc then leaves the block), calloc
 * refuses count × size overflow, rt_free(NULL) does nothing.  A block must
 * be freed with rt_free, never free(). */
RT_API void *rt_malloc(size_t size);
RT_API void *rt_calloc(size_t count, size_t size);
RT_API void *rt_realloc(void *p, size_t size);
RT_API void rt_free(void *p);

#ifdef __cplusplus
}
#endif
#endif /* RT_ALLOC_H */
