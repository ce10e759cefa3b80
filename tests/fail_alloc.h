/* A counting allocator for the tests (rt/alloc.h): counts allocation
 * requests and live blocks, and refuses the fail_at-th request.  Safe to use
 * from several threads (atomic counters). */
#ifndef RT_TEST_FAIL_ALLOC_H
#define RT_TEST_FAIL_ALLOC_H
#include <stdlib.h>
#include "rt/alloc.h"

typedef struct fail_alloc {
    long requests;   /* allocations and resizes asked for so far            */
    long fail_at;    /* refuse request number fail_at (1-based); 0: never   */
    long refused;    /* requests refused                                    */
    long live;       /* blocks currently allocated                           */
    long peak;       /* most blocks live at once                             */
} fail_alloc;

static inline void *fail_alloc_fn(void *user, void *ptr, size_t old_size, size_t new_size)
{
    fail_alloc *fa = (fail_alloc *)user;
    long n;
    void *p;
    (void)old_size;
    if (new_size == 0) {
        if (ptr != NULL) {
            __atomic_sub_fetch(&fa->live, 1, __ATOMIC_SEQ_CST);
            free(ptr);
        }
        return NULL;
    }
    n = __atomic_add_fetch(&fa->requests, 1, __ATOMIC_SEQ_CST);
    if (n == __atomic_load_n(&fa->fail_at, __ATOMIC_SEQ_CST)) {
        __atomic_add_fetch(&fa->refused, 1, __ATOMIC_SEQ_CST);
        return NULL;
    }
    p = realloc(ptr, new_size);
    if (p != NULL && ptr == NULL) {
        long live = __atomic_add_fetch(&fa->live, 1, __ATOMIC_SEQ_CST);
        long peak = __atomic_load_n(&fa->peak, __ATOMIC_SEQ_CST);
        while (live > peak &&
               !__atomic_compare_exchange_n(&fa->peak, &peak, live, 0,
                                            __ATOMIC_SEQ_CST, __ATOMIC_SEQ_CST))
            ;
    }
    return p;
}

/* Zeroes the counters (not `live`) and arms the fail_at-th request. */
static inline void fail_alloc_arm(fail_alloc *fa, long fail_at)
{
    __atomic_store_n(&fa->requests, 0, __ATOMIC_SEQ_CST);
    __atomic_store_n(&fa->refused, 0, __ATOMIC_SEQ_CST);
    __atomic_store_n(&fa->fail_at, fail_at, __ATOMIC_SEQ_CST);
}

static inline void fail_alloc_disarm(fail_alloc *fa)
{
    __atomic_store_n(&fa->fail_at, 0, __ATOMIC_SEQ_CST);
}
/* For cmocka group fixtures of a suite whose tests all run under one
 * fail_alloc: install it before the group; after it, restore the default
 * allocator and insist that nothing is left live.  0 on success. */
static inline int fail_alloc_install(fail_alloc *fa)
{
    return rt_set_allocator(fail_alloc_fn, fa) == RT_OK ? 0 : -1;
}

static inline int fail_alloc_uninstall(const fail_alloc *fa)
{
    return rt_set_allocator(NULL, NULL) == RT_OK && fa->live == 0 ? 0 : -1;
}
#endif
