/* A bounding volume hierarchy over the bounded objects of a scene: built
 * with the surface-area heuristic at commit, flattened depth-first into an
 * array of 32-byte nodes (the left child follows its parent). */
#ifndef RT_SCENE_BVH_H
#define RT_SCENE_BVH_H
#include <float.h>
#include <stdint.h>
#include "rt/shapes.h"
#include "core/alloc.h"

typedef struct rt__bvh_node {
    float lo[3], hi[3];    /* rounded outward from the double boxes          */
    uint32_t index;        /* inner: right child; leaf: first item           */
    uint16_t count;        /* 0 for inner nodes, else items in the leaf      */
    uint16_t axis;         /* split axis: children in front-to-back order    */
} rt__bvh_node;

typedef struct rt__bvh {
    rt__bvh_node *nodes;
    size_t node_count;
    uint32_t *items;       /* the caller's box indices, in leaf order        */
    size_t item_count;
} rt__bvh;

/* Deepest tree the builder makes (traversal stacks are this big). */
#define RT_BVH_MAX_DEPTH 64

/* Most items in a leaf. */
#define RT_BVH_MAX_LEAF 8

/* An item to build over: its box rounded outward to floats (what the nodes
 * store), the caller's id for it and the cost of testing it relative to a
 * sphere test (positive). */
typedef struct rt__bvh_prim {
    float lo[3], hi[3];
    uint32_t id;
    float cost;
} rt__bvh_prim;

/* *p for `box` (rounded outward; infinite sides stay infinite). */
RT_INTERNAL void rt__bvh_prim_set(rt__bvh_prim *p, const rt_box *box, uint32_t id, float cost);

/* Builds over prims[0..n) (n <= UINT32_MAX / 2), on at most `threads`
 * threads (0: one per online core; without threads: one).  The prims are
 * left in leaf order: the leaves' item indices index that order (no items
 * array is made: bvh->items is NULL).  The tree does not depend on the
 * number of threads.  On failure (out of memory) *bvh is empty and the
 * prims' contents are unspecified (some may be lost: the top of the tree
 * moves them between the array and a scratch buffer).  side (may be NULL)
 * is called once, on the calling thread, while the worker threads build
 * the subtrees (work of the caller's that needs none of the builder's
 * data; not called when the build fails before). */
RT_INTERNAL rt_status rt__bvh_build_prims(rt__bvh *bvh, rt__bvh_prim *prims, size_t n,
                                          int threads, void (*side)(void *arg),
                                          void *side_arg);
/* The same over boxes[0..n): costs[i] is the cost of item i (NULL: all
 * 1), and bvh->items holds the box indices in leaf order. */
RT_INTERNAL rt_status rt__bvh_build(rt__bvh *bvh, const rt_box *boxes, const float *costs,
                                    size_t n);
/* The same on at most `threads` threads (0: one per online core). */
RT_INTERNAL rt_status rt__bvh_build_threads(rt__bvh *bvh, const rt_box *boxes, const float *costs,
                                            size_t n, int threads);
/* rt__realloc_array(NULL, count, size) for the builder's big arrays: where
 * the system has transparent huge pages, the block is advised onto them
 * (a first touch of a 4 KiB page costs ~12 us on the benchmark machine, a
 * 2 MiB page about as much: 64 MiB touched in 0.23 s against 0.004 s). */
RT_INTERNAL void *rt__bvh_alloc_large(size_t count, size_t size);
/* fn(arg, j) for every j < jobs, on at most `threads` threads (0: one per
 * online core; the caller's thread among them), in no particular order;
 * returns when all are done.  A thread the system refuses only costs
 * speed.  For the commit's pass over the objects, which the builder's
 * worker pool does not exist for yet. */
RT_INTERNAL void rt__bvh_parallel(int threads, void (*fn)(void *arg, size_t job), void *arg,
                                  size_t jobs);
RT_INTERNAL void rt__bvh_release(rt__bvh *bvh);
/* A leaf-less node holding `box` rounded outward (infinite sides stay
 * infinite), for a single slab test with rt__bvh_enter. */
RT_INTERNAL void rt__bvh_node_from_box(rt__bvh_node *n, const rt_box *box);

/* A ray prepared for slab tests: start, reciprocal direction, and for each
 * axis which of lo/hi is met first (an index into the node's lo/hi floats
 * seen as one array of 6). */
typedef struct rt__bvh_ray {
    double o[3], inv[3];
    int near[3], far[3];
} rt__bvh_ray;

static inline void rt__bvh_ray_init(rt__bvh_ray *r, rt_vec3 start, rt_vec3 dir)
{
    double d[3];
    int a;
    r->o[0] = start.x; r->o[1] = start.y; r->o[2] = start.z;
    d[0] = dir.x; d[1] = dir.y; d[2] = dir.z;
    for (a = 0; a < 3; a++) {
        /* below DBL_MIN the reciprocal would overflow (or divide by zero)
         * and raise a floating-point flag: such a ray is parallel to the
         * slab for every practical t, which is what ±∞ says */
        r->inv[a] = fabs(d[a]) >= DBL_MIN ? 1.0 / d[a] : (signbit(d[a]) ? -INFINITY : INFINITY);
        r->near[a] = r->inv[a] < 0 ? 3 + a : a;
        r->far[a] = r->inv[a] < 0 ? a : 3 + a;
    }
}

/* The slab test of `node` over [0, tmax]: returns the entry time, or +inf
 * on a miss.  The far time is widened by RT_BVH_SLAB_SLACK so that rounding
 * in the slab arithmetic never drops a hit that lies on the box (Ize,
 * "Robust BVH Ray Traversal", JCGT 2013; pbrt's 1 + 2γ₃). */
#define RT_BVH_SLAB_SLACK (1.0 + 6.0 * 1.1102230246251565e-16)
static inline double rt__bvh_enter(const rt__bvh_node *n, const rt__bvh_ray *r, double tmax)
{
    const float *f = n->lo;    /* lo[0..2] then hi[0..2] */
    double t0 = 0, t1 = tmax;
    int a;
    for (a = 0; a < 3; a++) {
        double tn = (f[r->near[a]] - r->o[a]) * r->inv[a];
        double tf = (f[r->far[a]] - r->o[a]) * r->inv[a] * RT_BVH_SLAB_SLACK;
        /* NaN (0 · ∞ for a ray in a slab plane) constrains nothing */
        if (tn > t0) t0 = tn;
        if (tf < t1) t1 = tf;
    }
    return t0 <= t1 ? t0 : INFINITY;
}
/* Front-to-back traversal for closest hits: at an inner node both children
 * are tested and the nearer entered first; the farther waits with its entry
 * time and is dropped if a closer hit has been found by the time it would
 * be popped. */
typedef struct rt__bvh_wait {
    uint32_t node;
    double t;
} rt__bvh_wait;

/* After inner node children l and r were tested (entry times tl and tr,
 * +inf when not met): *next = the nearer met child, the farther pushed when
 * both are met; 0 when neither is. */
static inline int rt__bvh_descend(uint32_t l, double tl, uint32_t r, double tr,
                                  rt__bvh_wait *stack, int *sp, uint32_t *next)
{
    if (tl < INFINITY && tr < INFINITY) {
        if (tr < tl) { uint32_t u = l; double v = tl; l = r; tl = tr; r = u; tr = v; }
        stack[*sp].node = r;
        stack[*sp].t = tr;
        (*sp)++;
        *next = l;
        return 1;
    }
    if (tl < INFINITY) { *next = l; return 1; }
    if (tr < INFINITY) { *next = r; return 1; }
    return 0;
}

/* Pops the nearest waiting node still in front of tmax into *next; 0 when
 * none is left. */
static inline int rt__bvh_pop(rt__bvh_wait *stack, int *sp, double tmax, uint32_t *next)
{
    while (*sp > 0) {
        (*sp)--;
        if (stack[*sp].t < tmax) {
            *next = stack[*sp].node;
            return 1;
        }
    }
    return 0;
}
#endif
