/* Binned SAH construction of the BVH, optionally on several threads.
 *
 * Outline.  One pass converts the double boxes into 32-byte prims (float
 * boxes rounded outward, the caller's index, the item's cost) and finds the
 * root's box and centroid box, and a binning pass bins the root (16 bins on
 * the axis of the centres' longest extent, the bins holding item boxes and
 * centre boxes, so that the children's boxes and centre boxes are unions of
 * bins and need no pass of their own).  A node is then split with one pass
 * over its prims (scatter): each goes to its child's place in another
 * buffer and into that child's bins.  Nodes of at most SMALL_PRIMS prims
 * are split by an exact sweep instead.
 *
 * Threads.  Nodes of more than TASK_PRIMS prims (the "top") are split in
 * jobs of about CHUNK_PRIMS prims: one pass a node, which moves each prim
 * to its child's place in the other buffer and bins it for that child (the
 * children's split axes and grids are known from the bins before the pass),
 * so that below the root no top node needs a binning pass; the jobs' bins
 * are merged in job order, so the result does not depend on which thread
 * did which job.  Below the top every subtree is a task built
 * by one thread into its own slice of a scratch node array; the slices are
 * compacted in place, depth first, at the end.  Chunk and task boundaries only
 * depend on the input, never on the number of threads: the tree is the same
 * for any thread count (and without threads).  A task partitions into its
 * thread's scratch and back, the items ending in their leaves' places.
 * Worker threads never allocate: every buffer is made by the calling thread
 * beforehand. */
#if defined(__linux__)
#  define _DEFAULT_SOURCE 1   /* madvise and MADV_HUGEPAGE */
#endif
#ifdef RT_HAVE_THREADS
#  define _POSIX_C_SOURCE 200809L
#  include <pthread.h>
#  include <unistd.h>
#endif
#include <float.h>
#include <stddef.h>
#include <string.h>
#if defined(__linux__)
#  include <sys/mman.h>
#endif
#include "scene/bvh.h"
#include "core/vector.h"

#define BINS 16
/* SAH cost of a node visit relative to one sphere test (the costs given to
 * rt__bvh_build are relative to the same test): TRAVERSE_SMALL for trees of
 * up to 2^TRAVERSE_SMALL_LOG2 items, TRAVERSE_LARGE from 2^TRAVERSE_LARGE_LOG2
 * items on, linear in log2(n) between.  A visit costs more the less of the
 * node array the caches hold: in instructions a visit is about a third of a
 * sphere test (callgrind: ~40 against ~130), and while the nodes fit in the
 * caches that is about its cost in time too, so bigger leaves only add
 * sphere tests (10^4: 1.0 is best); at 10^6 the visits miss the caches, and
 * leaves of ~3 spheres (2.5) trace as fast with a third of the nodes.
 * Measured (bench/spheres.c, 1920x1080 primary rays, 1 thread, Mrays/s of
 * the fastest of 5 runs, best of 3 to 4 interleaved rounds on a busy
 * 2-core machine; nodes bytes per sphere at 10^6):
 *   traverse  max leaf  B/sphere   10^4    10^6   (old builder: 50.5 B,
 *     1.0        8        50.5     6.11    3.56    6.01 and 3.63 Mrays/s)
 *     2.0        8        25.3     5.85    3.57
 *     2.5        8        19.9     5.60    3.59
 *     3.0        8        16.1     5.36     -
 *   (callgrind instructions per ray at 10^4: 2002, 2136, 2231, 2343, the
 *   old builder 2002; at 10^6: 2436 at 1.0, 2683 at 2.5: the time follows
 *   them only where the nodes are cached.)  One constant cannot give both
 *   the 10^4 speed and 20 bytes at 10^6: hence the dependence on n. */
#define TRAVERSE_SMALL 1.0
#define TRAVERSE_LARGE 2.5
#define TRAVERSE_SMALL_LOG2 15   /* 2^15 items: ~1.5 MB of nodes, an L2   */
#define TRAVERSE_LARGE_LOG2 19   /* 2^19 items: ~10 MB of nodes at 2.5    */
/* Subtrees of at most TASK_PRIMS prims are built by one thread each (small
 * enough for a few dozen tasks at 10^6 to balance the threads, big enough
 * that the top, split chunk-wise, is only a few levels); top nodes are
 * processed in chunks of CHUNK_PRIMS prims (256 KB of prims: several chunks
 * per thread even at the lowest top node). */
#define TASK_PRIMS ((size_t)1 << 15)
#define CHUNK_PRIMS ((size_t)1 << 13)
/* Most threads a build uses (more cores than this gain nothing here). */
#define MAX_THREADS 64

/* What the builder moves around: the box (already rounded outward to the
 * floats the nodes store), the caller's index and the item's cost.  The
 * centre is recomputed from the box where needed. */
typedef rt__bvh_prim prim;

typedef struct box3 { float lo[3], hi[3]; } box3;

/* A bin's box as two 4-float rows, so that growing it by an item is one
 * 4-lane min and one 4-lane max (gcc and clang turn the 4-lane selects of
 * bin_grow into minps/maxps; over 3 lanes they stay scalar).  The item's
 * 32 bytes are lo[3], hi[3], id, cost: lo holds bytes 0..15 of the prim
 * (lo[0..2], then hi[0] as a dead lane) and hi bytes 8..23 (lo[2] as a
 * dead lane, then hi[0..2]), so every lane is a box coordinate, never the
 * id's bits.  The box is lo[0..2] and hi[1..3]. */
typedef struct bin_box { float lo[4], hi[4]; } bin_box;
/* (the layout bins_add reads the prims by: fails to compile otherwise) */
typedef char prim_layout_check[offsetof(prim, hi) == 3 * sizeof(float) &&
                               offsetof(prim, id) == 6 * sizeof(float) ? 1 : -1];

/* The bins of a node's split axis. */
typedef struct bins {
    bin_box box[BINS];
    bin_box cen[BINS];       /* the bins' centre boxes (rows not shifted: lo[0..2],
                                hi[0..2]), so that the partition need not grow
                                the children's                               */
    double cost[BINS];
    size_t n[BINS];
} bins;

/* A chosen split: axis < 0 for a leaf; bin == BINS for the count split. */
typedef struct split {
    int axis, bin;
    box3 lbox, rbox;         /* the children's boxes (binned splits only) */
    box3 lcen, rcen;         /* and their centre boxes (splits from bins)  */
} split;

static void box_empty(box3 *b)
{
    int a;
    for (a = 0; a < 3; a++) { b->lo[a] = INFINITY; b->hi[a] = -INFINITY; }
}

/* (written as selects so the compiler emits branch-free min/max: the
 * builder's inner loop; a NaN side leaves the box as it was) */
static void box_grow(box3 *b, const float *lo, const float *hi)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = lo[a] < b->lo[a] ? lo[a] : b->lo[a];
        b->hi[a] = hi[a] > b->hi[a] ? hi[a] : b->hi[a];
    }
}

static void bin_empty(bin_box *b)
{
    int a;
    for (a = 0; a < 4; a++) { b->lo[a] = INFINITY; b->hi[a] = -INFINITY; }
}

/* (the selects of box_grow over 4 lanes; a NaN side leaves the box as it
 * was, as there) */
static void bin_grow(bin_box *restrict b, const float *restrict lo, const float *restrict hi)
{
    int a;
    RT_LANE_LOOP
    for (a = 0; a < 4; a++) {
        b->lo[a] = lo[a] < b->lo[a] ? lo[a] : b->lo[a];
        b->hi[a] = hi[a] > b->hi[a] ? hi[a] : b->hi[a];
    }
}

/* The area of bin box b (box_area's arithmetic, on lo[0..2], hi[1..3]). */
static double bin_area(const bin_box *b)
{
    double d[3];
    int a;
    for (a = 0; a < 3; a++) {
        d[a] = (double)b->hi[a + 1] - (double)b->lo[a];
        if (!(d[a] > 0)) d[a] = 0;
    }
    return d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
}

/* b grown by bin box g */
static void box_grow_bin(box3 *b, const bin_box *g) { box_grow(b, g->lo, g->hi + 1); }

static double box_area(const box3 *b)
{
    double d[3];
    int a;
    for (a = 0; a < 3; a++) {
        d[a] = (double)b->hi[a] - (double)b->lo[a];
        if (!(d[a] > 0)) d[a] = 0;
    }
    return d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
}

/* The float next below f (f neither -inf nor NaN): nextafterf(f, -inf),
 * without the library call (prim_set rounds six sides of every item at
 * commit: the calls were a sixth of commit's pass over 10^6 objects, perf
 * 2026-12-14), on the float's bits. */
static uint32_t float_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static float bits_float(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The bits of the float next below the one of bits u, when `below`, else
 * u.  Without branches: whether the conversion rounded up is a coin toss
 * to the branch predictor (six of them an object in the bounds pass). */
static uint32_t bits_below_if(uint32_t u, int below)
{
    const uint32_t zero = (uint32_t)0 - (uint32_t)((u << 1) == 0);   /* either zero */
    const uint32_t take = (uint32_t)0 - (uint32_t)below;
    /* magnitude one down when positive (+inf: FLT_MAX), one up when
     * negative; either zero: -FLT_TRUE_MIN */
    uint32_t d = u + ((u >> 31) << 1) - 1;
    d = (d & ~zero) | (0x80000001u & zero);
    return (d & take) | (u & ~take);
}

static float round_down(double v)
{
    float f = (float)v;
    return bits_float(bits_below_if(float_bits(f), (double)f > v));
}

static float round_up(double v)
{
    float f = (float)v;   /* (the negation of the float below -f) */
    return bits_float(bits_below_if(float_bits(-f), (double)f < v) ^ 0x80000000u);
}

/* The one definition of an item's centre (binning and partition must agree
 * bit for bit); halves first so that no finite box overflows. */
static void centroid(const prim *p, float c[3])
{
    int a;
    for (a = 0; a < 3; a++)
        c[a] = 0.5f * p->lo[a] + 0.5f * p->hi[a];
}

static int bin_of(float c, float lo, float scale)
{
    float f = (c - lo) * scale;
    /* clamp before converting: a NaN or huge f has no int value.  (gcc
     * makes branches of these selects; each is taken the same way but for
     * degenerate boxes, since the scale puts every centre of the node below
     * BINS: clamping at BINS - 1 instead mispredicted in the last bin.) */
    f = f >= 0 ? f : 0;
    f = f < BINS ? f : BINS - 1;
    return (int)f;
}

/* Per-axis bin scales over the centroid box (0: the axis cannot split). */
static void bin_scales(const box3 *cbox, float scale[3])
{
    int a;
    for (a = 0; a < 3; a++) {
        double extent = (double)cbox->hi[a] - (double)cbox->lo[a];
        /* (just under BINS / extent: the largest centroid still lands in
         * the last bin after float rounding) */
        scale[a] = extent > 0 ? (float)(BINS * (1 - 1e-6) / extent) : 0;
    }
}

static void bins_empty(bins *B)
{
    int k;
    for (k = 0; k < BINS; k++) {
        bin_empty(&B->box[k]);
        bin_empty(&B->cen[k]);
        B->cost[k] = 0;
        B->n[k] = 0;
    }
}

/* The items into the bins of axis a.  (With unit costs the cost sums are
 * the counts: filled in by bins_costs, saving the binning loop a chain of
 * additions.  The centre is worked out for the three axes at once over the
 * item's two bin rows, bit for bit that of centroid: lane x is lo[x] and
 * hi[x + 1]; lane 3, lo's hi[0] with hi's lo[2], is a dead lane of real
 * coordinates.) */
static void bins_add(bins *restrict B, const prim *restrict p, size_t n, const box3 *cbox,
                     const float scale[3], int unit_costs, int a)
{
    const float clo = cbox->lo[a], sc = scale[a];
    size_t i;
    for (i = 0; i < n; i++) {
        float lo[4], hi[4], c[4];
        int x, k;
        memcpy(lo, (const char *)&p[i], sizeof lo);
        memcpy(hi, (const char *)&p[i] + 2 * sizeof(float), sizeof hi);
        RT_LANE_LOOP
        for (x = 0; x < 4; x++)
            c[x] = 0.5f * lo[x] + 0.5f * hi[(x + 1) & 3];
        k = bin_of(c[a], clo, sc);
        B->n[k]++;
        if (!unit_costs)
            B->cost[k] += p[i].cost;
        bin_grow(&B->box[k], lo, hi);
        bin_grow(&B->cen[k], c, c);
    }
}

/* The axis of box b's longest side (the first of equal ones). */
static int longest_axis(const box3 *b)
{
    double e0 = (double)b->hi[0] - b->lo[0], e1 = (double)b->hi[1] - b->lo[1];
    double e2 = (double)b->hi[2] - b->lo[2];
    return e0 >= e1 && e0 >= e2 ? 0 : e1 >= e2 ? 1 : 2;
}

static void bins_costs(bins *B, int unit_costs)
{
    int k;
    if (unit_costs)
        for (k = 0; k < BINS; k++)
            B->cost[k] = (double)B->n[k];
}

/* into += from (boxes: exact in any order; costs: callers merge in a fixed
 * order) */
static void bins_merge(bins *into, const bins *from)
{
    int k;
    for (k = 0; k < BINS; k++) {
        bin_grow(&into->box[k], from->box[k].lo, from->box[k].hi);
        bin_grow(&into->cen[k], from->cen[k].lo, from->cen[k].hi);
        into->cost[k] += from->cost[k];
        into->n[k] += from->n[k];
    }
}

/* The SAH choice for a node of n items with box `box`, from its bins on
 * axis a.  A leaf when it is cheapest and small enough; else the cheapest
 * binned split; the count split when there is none (all centres equal) or
 * deep down (so that the rest of the depth budget halves any count down to
 * a leaf).  The sweep skips empty bins: a split at an empty bin has the
 * same two sides as the split at the next bin up, which the sweep (upwards
 * ties win) sees first. */
static void choose_split(const bins *B, int a, const box3 *box, size_t n, int depth,
                         double traverse, split *s)
{
    double area = box_area(box), leaf_cost = 0, best = INFINITY;
    int k;
    s->axis = -1;
    s->bin = 0;
    for (k = 0; k < BINS; k++)
        leaf_cost += B->cost[k];
    if (n > 1) {
        int at[BINS], m = 0, j;
        double left_area[BINS], left_cost[BINS], rc = 0;
        bin_box acc;   /* (the sweeps grow 4-lane rows, as bins_add) */
        for (k = 0; k < BINS; k++)
            if (B->n[k] > 0)
                at[m++] = k;
        if (m >= 2) {
            bin_empty(&acc);
            left_cost[0] = 0;
            for (j = 0; j < m - 1; j++) {
                bin_grow(&acc, B->box[at[j]].lo, B->box[at[j]].hi);
                left_area[j] = bin_area(&acc);
                left_cost[j] = (j > 0 ? left_cost[j - 1] : 0) + B->cost[at[j]];
            }
            bin_empty(&acc);
            for (j = m - 1; j > 0; j--) {
                double cost;
                bin_grow(&acc, B->box[at[j]].lo, B->box[at[j]].hi);
                rc += B->cost[at[j]];
                cost = traverse +
                       (left_area[j - 1] * left_cost[j - 1] + bin_area(&acc) * rc) / area;
                if (cost < best) {
                    best = cost;
                    s->axis = a;
                    s->bin = at[j];
                }
            }
        }
    }
    if (s->axis >= 0) {
        box_empty(&s->lbox);
        box_empty(&s->rbox);
        box_empty(&s->lcen);
        box_empty(&s->rcen);
        for (k = 0; k < BINS; k++) {
            const bin_box *c = &B->cen[k];
            box_grow_bin(k < s->bin ? &s->lbox : &s->rbox, &B->box[k]);
            box_grow(k < s->bin ? &s->lcen : &s->rcen, c->lo, c->hi);
        }
    }
    if (n <= RT_BVH_MAX_LEAF && (!(best < leaf_cost) || depth >= RT_BVH_MAX_DEPTH / 2)) {
        s->axis = -1;
    } else if (n > RT_BVH_MAX_LEAF && (s->axis < 0 || depth >= RT_BVH_MAX_DEPTH / 2)) {
        s->axis = 0;
        s->bin = BINS;
    }
}

/* Nodes of at most SMALL_PRIMS items (most of the nodes) skip the bins:
 * exact SAH over the centres sorted on the split axis, which for so few
 * items costs less than emptying and sweeping BINS bins (and is no worse). */
#define SMALL_PRIMS 16

/* Every node is split on one axis, that of its centres' longest extent
 * (the binned builder of Wald, "On fast construction of SAH-based bounding
 * volume hierarchies", 2007, bins that axis only): a third of the binning,
 * sweeping and sorting of trying all three.  Measured on bench/spheres.c
 * and random boxes (2026-12-17), three axes against one:
 *   callgrind, the whole run of `-n 200000 --tests build --runs 1`: 1243M
 *     -> 1161M instructions with the other steps of that day (three axes
 *     only in the leaf-sized nodes, SMALL_PRIMS: 1320M), rt_scene_commit
 *     at 10^4 54.9M -> 31.7M (the first steps included);
 *   rt_render's instructions, `-n 10000 -W 960 -H 540 --tests primary
 *     --threads 1`: 281.99M -> 282.69M (+0.25 %; three axes in the small
 *     nodes: 282.40M);
 *   the tree's SAH cost (node visit 1, item 1), spheres at 10^4 / 10^6:
 *     48.39 / 344.50 -> 49.59 / 354.02 (+2.5 %, +2.8 %; three axes in the
 *     small nodes: 48.80 / 347.40, so most of it is there);
 *   primary rays, 1 thread, interleaved rounds on the busy machine: within
 *     the noise (see docs/performance.md). */

/* The choice of choose_split for n <= SMALL_PRIMS items, on the axis of
 * their centres' longest extent as there: for a binned split, p is copied
 * in that axis' order to dst (which is p or does not overlap it); the left
 * child's count is returned (s->bin is BINS for the count split, which
 * moves nothing, else 0). */
static size_t small_split(prim *p, prim *dst, size_t n, const box3 *box, int depth,
                          double traverse, split *s)
{
    float cen[SMALL_PRIMS][3], key[SMALL_PRIMS];
    unsigned char o[SMALL_PRIMS];
    bin_box acc, row[SMALL_PRIMS];   /* (the sweeps grow 4-lane rows, as bins_add) */
    box3 cb;
    double area = box_area(box), best = INFINITY, leaf_cost = 0, rc;
    double left_area[SMALL_PRIMS], pre[SMALL_PRIMS];
    size_t i, j, best_j = 0;
    int a;
    s->axis = -1;
    s->bin = 0;
    if (depth >= RT_BVH_MAX_DEPTH / 2) {
        if (n <= RT_BVH_MAX_LEAF)
            return 0;
        s->axis = 0;
        s->bin = BINS;
        return n / 2;
    }
    box_empty(&cb);
    for (i = 0; i < n; i++) {
        centroid(&p[i], cen[i]);
        box_grow(&cb, cen[i], cen[i]);
        leaf_cost += p[i].cost;
        memcpy(row[i].lo, (const char *)&p[i], sizeof row[i].lo);
        memcpy(row[i].hi, (const char *)&p[i] + 2 * sizeof(float), sizeof row[i].hi);
    }
    a = longest_axis(&cb);
    for (i = 0; i < n; i++) {   /* insertion sort: stable, NaN stays put */
        float k = cen[i][a];
        for (j = i; j > 0 && key[j - 1] > k; j--) {
            key[j] = key[j - 1];
            o[j] = o[j - 1];
        }
        key[j] = k;
        o[j] = (unsigned char)i;
    }
    bin_empty(&acc);
    for (j = 0; j + 1 < n; j++) {
        bin_grow(&acc, row[o[j]].lo, row[o[j]].hi);
        left_area[j] = bin_area(&acc);
        pre[j] = (j > 0 ? pre[j - 1] : 0) + p[o[j]].cost;
    }
    bin_empty(&acc);
    rc = 0;
    for (j = n - 1; j > 0; j--) {
        double cost;
        size_t better;
        bin_grow(&acc, row[o[j]].lo, row[o[j]].hi);
        rc += p[o[j]].cost;
        cost = traverse + (left_area[j - 1] * pre[j - 1] + bin_area(&acc) * rc) / area;
        /* (selects: which split wins is a coin toss to the predictor) */
        better = (size_t)0 - (size_t)(cost < best);
        best_j = (j & better) | (best_j & ~better);
        best = cost < best ? cost : best;
    }
    if (n <= RT_BVH_MAX_LEAF && !(best < leaf_cost)) {
        s->axis = -1;
        return 0;
    }
    if (best_j == 0) {         /* no finite cost (infinite boxes) */
        s->axis = 0;
        s->bin = BINS;
        return n / 2;
    }
    s->axis = a;
    box_empty(&s->lbox);
    box_empty(&s->rbox);
    for (i = 0; i < best_j; i++)
        box_grow(&s->lbox, p[o[i]].lo, p[o[i]].hi);
    for (; i < n; i++)
        box_grow(&s->rbox, p[o[i]].lo, p[o[i]].hi);
    if (dst != p) {
        for (i = 0; i < n; i++)
            dst[i] = p[o[i]];
    } else {
        prim tmp[SMALL_PRIMS];
        for (i = 0; i < n; i++)
            tmp[i] = p[o[i]];
        memcpy(p, tmp, n * sizeof *p);
    }
    return best_j;
}

/* The grid a node's children are binned on: axis[side], lo[side],
 * scale[side] for the right (side 0) and the left child (side 1). */
typedef struct child_grids {
    int axis[2];
    float lo[2], scale[2];
} child_grids;

static void child_grid(child_grids *g, int left, const box3 *cbox)
{
    float scale[3];
    int a = longest_axis(cbox);
    bin_scales(cbox, scale);
    g->axis[left] = a;
    g->lo[left] = cbox->lo[a];
    g->scale[left] = scale[a];
}

/* The partition of a node's n items p, on its split `bin` of axis a (grid
 * lo, sc), into another buffer, the left ones to dst[l...] and the right
 * ones to dst[r...], in order, each binned on the way for the child it
 * goes to (side[1]: the left child's bins, side[0] the right's, both
 * emptied by the caller; their grids g).  One pass instead of a partition
 * and a binning pass for each child.  The destination and the bins are
 * selected by masks and indices, never branched to: the side is a coin
 * toss to the branch predictor (gcc turns `left ? l : r` into a branch). */
static void scatter(const prim *restrict p, size_t n, prim *restrict dst, size_t l, size_t r,
                    int a, float lo, float sc, int bin, bins *const side[2],
                    const child_grids *g, int unit)
{
    /* (the grids in locals: the stores into the bins could alias them) */
    const int ax[2] = {g->axis[0], g->axis[1]};
    const float clo[2] = {g->lo[0], g->lo[1]}, csc[2] = {g->scale[0], g->scale[1]};
    size_t i;
    for (i = 0; i < n; i++) {
        float plo[4], phi[4], c[4];
        int x, k, left;
        bins *B;
        size_t at, m;
        memcpy(plo, (const char *)&p[i], sizeof plo);
        memcpy(phi, (const char *)&p[i] + 2 * sizeof(float), sizeof phi);
        RT_LANE_LOOP
        for (x = 0; x < 4; x++)   /* (bins_add's centre, bit for bit) */
            c[x] = 0.5f * plo[x] + 0.5f * phi[(x + 1) & 3];
        left = bin_of(c[a], lo, sc) < bin;
        m = (size_t)0 - (size_t)left;
        at = r + ((l - r) & m);
        l += (size_t)left;
        r += (size_t)left ^ 1;
        dst[at] = p[i];
        B = side[left];
        k = bin_of(c[ax[left]], clo[left], csc[left]);
        B->n[k]++;
        if (!unit)
            B->cost[k] += p[i].cost;
        bin_grow(&B->box[k], plo, phi);
        bin_grow(&B->cen[k], c, c);
    }
}

/* Box and centroid box of p[0..n), grown into b and cb. */
static void bounds_of(const prim *p, size_t n, box3 *b, box3 *cb)
{
    size_t i;
    for (i = 0; i < n; i++) {
        float c[3];
        centroid(&p[i], c);
        box_grow(b, p[i].lo, p[i].hi);
        box_grow(cb, c, c);
    }
}

/* ---- subtrees: one thread each ------------------------------------------- */

/* A run of a node's prims, [first, first + n) of the buffer they are in,
 * binned on the node's split axis and bin grid: the top bins a node's
 * children while it partitions it (one run per child and job), so that no
 * node below the root needs a binning pass of its own. */
typedef struct run {
    size_t first, n;
    bins B;
} run;

typedef struct task {
    size_t first, n;         /* prims[first .. first+n)                       */
    size_t run0, runs;       /* its root's runs in the builder's array         */
    box3 box, cbox;
    int depth;
    double traverse;         /* the SAH cost of a node visit                  */
    size_t slice;            /* where its nodes go in the scratch array       */
    int in_spare;            /* its prims were left in the spare buffer       */
    rt__bvh_node *nodes;     /* its slice of the scratch array (2n - 1 fit)   */
    size_t node_count;       /* local indices; leaves index the prims          */
} task;

static void set_box(rt__bvh_node *node, const box3 *b)
{
    int a;
    for (a = 0; a < 3; a++) {
        node->lo[a] = b->lo[a];
        node->hi[a] = b->hi[a];
    }
}

/* A subtree task's build on one thread: its nodes, and the thread's
 * scratch (items, where a node's children are partitioned to, and bins). */
typedef struct subtree {
    task *t;
    prim *prims;             /* the items' final places: the task's at t->first */
    prim *scratch;           /* TASK_PRIMS: the task's item i at scratch[i - first] */
    bins *stack;             /* SUBTREE_BINS: the bins of the nodes being built,
                                two a depth                                  */
    int unit;
} subtree;

/* Nodes are binned (above SMALL_PRIMS items) down to depth
 * RT_BVH_MAX_DEPTH / 2, below which choose_split always takes the count
 * split (so they need no bins): two bins a depth down to there. */
#define SUBTREE_BINS (2 * (RT_BVH_MAX_DEPTH / 2 + 1))

/* The subtree over items [first, first+n), which are in the scratch when
 * in_scratch, else in place; B: the node's bins (its parent's pass filled
 * them: valid) or where to bin it (not valid). */
static void build_subtree(subtree *st, size_t first, size_t n, const box3 *box, const box3 *cbox,
                          int depth, int in_scratch, bins *B, int valid)
{
    task *t = st->t;
    size_t id = t->node_count++, mid;
    rt__bvh_node *node = &t->nodes[id];
    prim *fin = st->prims + first, *other = st->scratch + (first - t->first);
    prim *p = in_scratch ? other : fin;
    box3 lb, rb, lc, rc;
    split s;
    float scale[3];
    bins *cb[2] = {NULL, NULL};   /* the children's bins (right, left) */
    int moved = 0;                /* the children are in the other buffer */
    set_box(node, box);
    node->axis = 0;
    box_empty(&lc);
    box_empty(&rc);
    if (n <= SMALL_PRIMS) {
        /* (the children's centre boxes are not needed: they are small; a
         * binned split leaves the items in place) */
        mid = small_split(p, fin, n, box, depth, t->traverse, &s);
        if (s.axis >= 0 && s.bin != BINS)
            in_scratch = 0;
    } else if (depth >= RT_BVH_MAX_DEPTH / 2) {
        s.axis = 0;            /* (choose_split's verdict for any bins) */
        s.bin = BINS;
        mid = 0;
    } else {
        const int a = longest_axis(cbox);
        bin_scales(cbox, scale);
        if (!valid) {
            bins_empty(B);
            bins_add(B, p, n, cbox, scale, st->unit, a);
        }
        bins_costs(B, st->unit);
        choose_split(B, a, box, n, depth, t->traverse, &s);
        mid = 0;
    }
    if (s.axis < 0) {
        if (in_scratch)        /* (leaves index the final places) */
            memcpy(fin, p, n * sizeof *p);
        node->index = (uint32_t)first;
        node->count = (uint16_t)n;
        return;
    }
    if (depth + 1 <= RT_BVH_MAX_DEPTH / 2) {
        cb[1] = &st->stack[2 * (depth + 1)];
        cb[0] = cb[1] + 1;
    }
    if (s.bin == BINS) {
        mid = n / 2;
        box_empty(&lb);
        box_empty(&rb);
        bounds_of(p, mid, &lb, &lc);
        bounds_of(p + mid, n - mid, &rb, &rc);
    } else {
        if (n > SMALL_PRIMS) {
            const int a = s.axis;
            child_grids g;
            size_t k;
            mid = 0;
            for (k = 0; k < (size_t)s.bin; k++)
                mid += B->n[k];
            lc = s.lcen;
            rc = s.rcen;
            child_grid(&g, 1, &lc);
            child_grid(&g, 0, &rc);
            bins_empty(cb[0]);   /* (depth < RT_BVH_MAX_DEPTH / 2 here) */
            bins_empty(cb[1]);
            scatter(p, n, in_scratch ? fin : other, 0, mid, a, cbox->lo[a], scale[a], s.bin, cb,
                    &g, st->unit);
            in_scratch = !in_scratch;
            moved = 1;
        }
        lb = s.lbox;
        rb = s.rbox;
    }
    node->count = 0;
    node->axis = (uint16_t)s.axis;
    build_subtree(st, first, mid, &lb, &lc, depth + 1, in_scratch, cb[1], moved);
    t->nodes[id].index = (uint32_t)t->node_count;
    build_subtree(st, first + mid, n - mid, &rb, &rc, depth + 1, in_scratch, cb[0], moved);
}

/* ---- a pool of workers that run numbered jobs ------------------------------ */

/* (worker: which of the pool's threads runs the job, 0 the caller's, for
 * per-thread scratch) */
typedef void (*job_fn)(void *arg, size_t job, int worker);

typedef struct pool {
    int threads;             /* workers started + the caller                  */
#ifdef RT_HAVE_THREADS
    pthread_mutex_t lock;
    pthread_cond_t go, done;
    unsigned generation;
    int quit;
    job_fn fn;
    void *arg;
    size_t jobs, next, finished;
    pthread_t ids[MAX_THREADS];
    struct pool_worker { struct pool *P; int index; } slot[MAX_THREADS];
#endif
} pool;

#ifdef RT_HAVE_THREADS
/* Takes jobs until none is left; called and returns with the lock held. */
static void take_jobs(pool *P, int index)
{
    while (P->next < P->jobs) {
        size_t j = P->next++;
        job_fn fn = P->fn;
        void *arg = P->arg;
        pthread_mutex_unlock(&P->lock);
        fn(arg, j, index);
        pthread_mutex_lock(&P->lock);
        if (++P->finished == P->jobs)
            pthread_cond_signal(&P->done);
    }
}

static void *worker(void *arg)
{
    const struct pool_worker *w = (const struct pool_worker *)arg;
    pool *P = w->P;
    unsigned seen = 0;
    pthread_mutex_lock(&P->lock);
    for (;;) {
        while (P->generation == seen && !P->quit)
            pthread_cond_wait(&P->go, &P->lock);
        if (P->quit)
            break;
        seen = P->generation;
        take_jobs(P, w->index);
    }
    pthread_mutex_unlock(&P->lock);
    return NULL;
}
#endif

/* Starts up to threads - 1 workers (0: one per online core); fewer when the
 * system refuses, which changes nothing but the speed. */
static void pool_start(pool *P, int threads)
{
    P->threads = 1;
#ifdef RT_HAVE_THREADS
    if (threads == 0) {
        long c = sysconf(_SC_NPROCESSORS_ONLN);
        threads = c < 1 ? 1 : c > MAX_THREADS ? MAX_THREADS : (int)c;
    }
    if (threads > MAX_THREADS)
        threads = MAX_THREADS;
    if (threads <= 1)
        return;
    P->generation = 0;
    P->quit = 0;
    P->jobs = P->next = P->finished = 0;
    if (pthread_mutex_init(&P->lock, NULL) != 0)
        return;
    if (pthread_cond_init(&P->go, NULL) != 0) {
        pthread_mutex_destroy(&P->lock);
        return;
    }
    if (pthread_cond_init(&P->done, NULL) != 0) {
        pthread_cond_destroy(&P->go);
        pthread_mutex_destroy(&P->lock);
        return;
    }
    for (;;) {
        struct pool_worker *w = &P->slot[P->threads - 1];
        w->P = P;
        w->index = P->threads;
        if (P->threads >= threads || pthread_create(&P->ids[P->threads - 1], NULL, worker, w) != 0)
            break;
        P->threads++;
    }
    if (P->threads == 1) {
        pthread_cond_destroy(&P->done);
        pthread_cond_destroy(&P->go);
        pthread_mutex_destroy(&P->lock);
    }
#else
    (void)threads;
#endif
}

/* Runs fn(arg, j) for j < jobs on the pool, with side(side_arg) (when not
 * NULL) on the calling thread first while the workers start on the jobs
 * (without workers: side alone, then the jobs). */
static void pool_run_side(pool *P, job_fn fn, void *arg, size_t jobs, void (*side)(void *),
                          void *side_arg)
{
    size_t j;
#ifdef RT_HAVE_THREADS
    if (P->threads > 1 && (jobs > 1 || (jobs > 0 && side != NULL))) {
        pthread_mutex_lock(&P->lock);
        P->fn = fn;
        P->arg = arg;
        P->jobs = jobs;
        P->next = P->finished = 0;
        P->generation++;
        pthread_cond_broadcast(&P->go);
        if (side != NULL) {
            pthread_mutex_unlock(&P->lock);
            side(side_arg);
            pthread_mutex_lock(&P->lock);
        }
        take_jobs(P, 0);
        while (P->finished < P->jobs)
            pthread_cond_wait(&P->done, &P->lock);
        pthread_mutex_unlock(&P->lock);
        return;
    }
#else
    (void)P;
#endif
    if (side != NULL)
        side(side_arg);
    for (j = 0; j < jobs; j++)
        fn(arg, j, 0);
}

static void pool_run(pool *P, job_fn fn, void *arg, size_t jobs)
{
    pool_run_side(P, fn, arg, jobs, NULL, NULL);
}

static void pool_stop(pool *P)
{
#ifdef RT_HAVE_THREADS
    int i;
    if (P->threads <= 1)
        return;
    pthread_mutex_lock(&P->lock);
    P->quit = 1;
    pthread_cond_broadcast(&P->go);
    pthread_mutex_unlock(&P->lock);
    for (i = 0; i < P->threads - 1; i++)
        pthread_join(P->ids[i], NULL);
    pthread_cond_destroy(&P->done);
    pthread_cond_destroy(&P->go);
    pthread_mutex_destroy(&P->lock);
#else
    (void)P;
#endif
    P->threads = 1;
}

typedef struct parallel_call {
    void (*fn)(void *arg, size_t job);
    void *arg;
} parallel_call;

static void parallel_job(void *arg, size_t job, int worker)
{
    const parallel_call *c = (const parallel_call *)arg;
    (void)worker;
    c->fn(c->arg, job);
}

void rt__bvh_parallel(int threads, void (*fn)(void *arg, size_t job), void *arg, size_t jobs)
{
    pool P;
    parallel_call c;
    c.fn = fn;
    c.arg = arg;
    P.threads = 1;
    if (jobs > 1)
        pool_start(&P, threads);
    pool_run(&P, parallel_job, &c, jobs);
    pool_stop(&P);
}

/* The bins of build_subtree in a thread's scratch, in nodes of the
 * scratch array (after the thread's prims: as many as the largest task,
 * min(n, TASK_PRIMS); prims and nodes are both 32 bytes). */
#define WORKER_BIN_NODES \
    ((SUBTREE_BINS * sizeof(bins) + sizeof(rt__bvh_node) - 1) / sizeof(rt__bvh_node))
typedef char prim_node_size_check[sizeof(prim) == sizeof(rt__bvh_node) ? 1 : -1];

/* ---- the whole build --------------------------------------------------------- */

/* A node of the top: an inner node, or (task != NONE) a task's subtree. */
#define NO_TASK ((size_t)-1)
typedef struct top_node {
    rt__bvh_node node;       /* inner: index = right child's top index         */
    size_t task, at;         /* the task; the index in the final array         */
} top_node;

/* One job of the top: at the start, the bounds of a chunk of CHUNK_PRIMS
 * prims; then, a binning pass's chunk, or a group of consecutive runs of
 * the node being split (at least CHUNK_PRIMS prims but in the last group),
 * partitioned into the other buffer and binned for the children. */
typedef struct chunk {
    box3 box, cbox;          /* setup: bounds                                   */
    int unit;                /* setup: all its costs are 1                     */
    size_t first, n;         /* the group's prims (in src)                      */
    size_t left;             /* how many go left                               */
    size_t lpos, rpos;       /* where its left and right ones go (in dst)      */
} chunk;

typedef struct builder {
    size_t n;
    int unit;                /* every cost is 1: the bins count, not add      */
    double traverse;         /* the SAH cost of a node visit                   */
    prim *prims, *spare;     /* spare: scratch prims (aliases the node scratch) */
    rt__bvh_node *scratch;   /* 2n + top nodes: the tasks' slices, and then
                                the final array, compacted in place         */
    top_node *top;
    size_t top_count, top_capacity;
    task *tasks;
    size_t task_count, task_capacity;
    size_t *order;           /* tasks, biggest first                            */
    chunk *chunks;
    run *runs;               /* every top node's and task root's runs          */
    size_t run_count, run_capacity;
    pool pool;
    /* the top node being split (read by the jobs): its prims are in src
     * and go to dst, the other buffer */
    prim *src, *dst;
    size_t first, count;
    size_t run0;             /* binning pass: its runs; split: the children's
                                (left ones, then right ones, one per group)  */
    size_t groups;
    size_t worker_prims;     /* prims in each thread's task scratch, which is
                                at the start of scratch (before the slices) */
    size_t workers;          /* the slices' start: the threads' scratch size */
    int axis;                /* the axis binned                                */
    box3 cbox;
    float scale[3];
    split s;
    bins B;                  /* its runs merged                                */
    child_grids grids;       /* the children's */
} builder;

static size_t chunk_len(const builder *b, size_t c)
{
    size_t start = c * CHUNK_PRIMS;
    return b->count - start < CHUNK_PRIMS ? b->count - start : CHUNK_PRIMS;
}

static void setup_job(void *arg, size_t c, int worker)
{
    builder *b = (builder *)arg;
    chunk *ch = &b->chunks[c];
    size_t i, start = c * CHUNK_PRIMS, end = start + chunk_len(b, c);
    int unit = 1;
    (void)worker;
    box_empty(&ch->box);
    box_empty(&ch->cbox);
    for (i = start; i < end; i++)
        unit &= b->prims[i].cost == 1.0f;
    ch->unit = unit;
    bounds_of(b->prims + start, end - start, &ch->box, &ch->cbox);
}

/* The binning pass of a node the top has no runs for (the root, and the
 * children of a count split): chunk c becomes run run0 + c. */
static void bin_job(void *arg, size_t c, int worker)
{
    builder *b = (builder *)arg;
    run *r = &b->runs[b->run0 + c];
    bins B;
    (void)worker;
    r->first = b->first + c * CHUNK_PRIMS;
    r->n = chunk_len(b, c);
    bins_empty(&B);   /* (on the stack: see scatter_job) */
    bins_add(&B, b->src + r->first, r->n, &b->cbox, b->scale, b->unit, b->axis);
    r->B = B;
}

/* Group g of the node being split: its prims to their places in dst (the
 * groups' left parts in group order, then their right parts: the children
 * are split from there, the buffers swapping roles at each level of the
 * top), in order, each binned for the child it goes to on the way.  The
 * destination and the child's bins are selected, not branched to: the
 * side is a coin toss to the branch predictor. */
static void scatter_job(void *arg, size_t g, int worker)
{
    builder *b = (builder *)arg;
    const chunk *ch = &b->chunks[g];
    run *lr = &b->runs[b->run0 + g], *rr = &b->runs[b->run0 + b->groups + g];
    bins B[2], *side[2];
    (void)worker;
    /* (binned on this thread's stack, then copied: neighbouring runs are
     * other threads' and share cache lines with these) */
    side[0] = &B[0];
    side[1] = &B[1];
    bins_empty(side[0]);
    bins_empty(side[1]);
    scatter(b->src + ch->first, ch->n, b->dst, ch->lpos, ch->rpos, b->axis, b->cbox.lo[b->axis],
            b->scale[b->axis], b->s.bin, side, &b->grids, b->unit);
    lr->first = ch->lpos;
    lr->n = ch->left;
    lr->B = B[1];
    rr->first = ch->rpos;
    rr->n = ch->n - ch->left;
    rr->B = B[0];
}

/* Task j's prims back from spare, where the top left them, before any
 * task writes nodes over spare. */
static void copy_back_job(void *arg, size_t j, int worker)
{
    builder *b = (builder *)arg;
    const task *t = &b->tasks[j];
    (void)worker;
    if (t->in_spare)
        memcpy(b->prims + t->first, b->spare + t->first, t->n * sizeof *b->prims);
}

static void task_job(void *arg, size_t j, int worker)
{
    builder *b = (builder *)arg;
    task *t = &b->tasks[b->order[j]];
    subtree st;
    bins *B = NULL;
    int valid = 0;
    t->nodes = b->scratch + t->slice;
    t->node_count = 0;
    st.t = t;
    st.prims = b->prims;
    st.scratch = (prim *)(void *)(b->scratch +
                                  (size_t)worker * (b->worker_prims + WORKER_BIN_NODES));
    st.stack = (bins *)(void *)(st.scratch + b->worker_prims);
    st.unit = b->unit;
    if (t->depth <= RT_BVH_MAX_DEPTH / 2)
        B = &st.stack[2 * t->depth];
    if (B != NULL && t->runs > 0 && t->n > SMALL_PRIMS) {
        size_t r;
        bins_empty(B);
        for (r = 0; r < t->runs; r++)   /* (in run order: the costs' sums) */
            bins_merge(B, &b->runs[t->run0 + r].B);
        valid = 1;
    }
    build_subtree(&st, t->first, t->n, &t->box, &t->cbox, t->depth, 0, B, valid);
}

static double traverse_cost(size_t n)
{
    double f = (log2((double)n) - TRAVERSE_SMALL_LOG2) / (TRAVERSE_LARGE_LOG2 - TRAVERSE_SMALL_LOG2);
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    return TRAVERSE_SMALL + f * (TRAVERSE_LARGE - TRAVERSE_SMALL);
}

static size_t chunks_of(size_t n) { return (n + CHUNK_PRIMS - 1) / CHUNK_PRIMS; }

/* At most how many nodes the top of a tree over n prims has: its inner
 * nodes have more than TASK_PRIMS prims each, those of one depth disjoint
 * ones, and it is less than RT_BVH_MAX_DEPTH deep; one task more than inner
 * nodes.  (The scratch array is allocated with room for them from the
 * start: growing it after the top made realloc copy all of it.) */
static size_t max_top(size_t n) { return 2 * RT_BVH_MAX_DEPTH * (n / TASK_PRIMS) + 1; }

static size_t new_top(builder *b)
{
    if (b->top_count >= max_top(b->n))   /* (cannot happen: the slices' room) */
        return (size_t)-1;
    if (b->top_count == b->top_capacity) {
        size_t cap = b->top_capacity ? 2 * b->top_capacity : 64;
        top_node *p = rt__realloc_array(b->top, cap, sizeof *p);
        if (p == NULL)
            return (size_t)-1;
        b->top = p;
        b->top_capacity = cap;
    }
    memset(&b->top[b->top_count], 0, sizeof *b->top);
    b->top[b->top_count].task = NO_TASK;
    return b->top_count++;
}

/* The index of `count` new runs (SIZE_MAX when out of memory). */
static size_t new_runs(builder *b, size_t count)
{
    if (b->run_capacity - b->run_count < count) {
        size_t cap = b->run_capacity ? 2 * b->run_capacity : 256;
        run *p;
        while (cap - b->run_count < count)
            cap *= 2;
        p = rt__realloc_array(b->runs, cap, sizeof *p);
        if (p == NULL)
            return (size_t)-1;
        b->runs = p;
        b->run_capacity = cap;
    }
    b->run_count += count;
    return b->run_count - count;
}

/* How many of run r's prims go left of split s. */
static size_t run_left(const run *r, const split *s)
{
    size_t n = 0;
    int k;
    for (k = 0; k < s->bin; k++)
        n += r->B.n[k];
    return n;
}

/* The top over [first .. first+n) of prims (in_spare: of spare), binned
 * in runs run0 .. run0+runs (none: not binned yet); returns 0 when out of
 * memory. */
static int build_top(builder *b, size_t first, size_t n, const box3 *box, const box3 *cbox,
                     int depth, int in_spare, size_t run0, size_t runs)
{
    prim *src = in_spare ? b->spare : b->prims;
    size_t id = new_top(b), mid, c, r, g, at;
    box3 lb, rb, lc, rc;
    if (id == (size_t)-1)
        return 0;
    if (n <= TASK_PRIMS) {
        task *t;
        if (b->task_count == b->task_capacity) {
            size_t cap = b->task_capacity ? 2 * b->task_capacity : 64;
            task *p = rt__realloc_array(b->tasks, cap, sizeof *p);
            if (p == NULL)
                return 0;
            b->tasks = p;
            b->task_capacity = cap;
        }
        t = &b->tasks[b->task_count];
        t->first = first;
        t->n = n;
        t->run0 = run0;
        t->runs = runs;
        t->box = *box;
        t->cbox = *cbox;
        t->depth = depth;
        /* (2 first + its top index after the threads' scratch: no slice
         * overlaps the next, and each starts after its place in the final
         * array, which is the number of top nodes before it (at most id)
         * plus the nodes of the tasks before it (at most 2 first):
         * compacted in place in order) */
        t->slice = b->workers + 2 * first + id;
        t->traverse = b->traverse;
        t->node_count = 0;
        t->in_spare = in_spare;
        b->top[id].task = b->task_count++;
        return 1;
    }
    b->src = src;
    b->dst = in_spare ? b->prims : b->spare;
    b->first = first;
    b->count = n;
    b->cbox = *cbox;
    b->axis = longest_axis(cbox);
    bin_scales(cbox, b->scale);
    if (runs == 0) {
        runs = chunks_of(n);
        run0 = new_runs(b, runs);
        if (run0 == (size_t)-1)
            return 0;
        b->run0 = run0;
        pool_run(&b->pool, bin_job, b, runs);
    }
    bins_empty(&b->B);
    for (r = 0; r < runs; r++)     /* (in run order: the costs' sums) */
        bins_merge(&b->B, &b->runs[run0 + r].B);
    bins_costs(&b->B, b->unit);
    choose_split(&b->B, b->axis, box, n, depth, b->traverse, &b->s);
    box_empty(&lc);
    box_empty(&rc);
    if (b->s.bin == BINS) {   /* (n > TASK_PRIMS: never a leaf) */
        mid = n / 2;
        box_empty(&lb);
        box_empty(&rb);
        bounds_of(src + first, mid, &lb, &lc);
        bounds_of(src + first + mid, n - mid, &rb, &rc);
        run0 = runs = 0;       /* (the children are binned anew) */
    } else {
        /* the runs in groups of at least CHUNK_PRIMS prims (the last may
         * have fewer), each a job; where each group's prims go */
        g = 0;
        b->chunks[0].first = first;
        b->chunks[0].n = b->chunks[0].left = 0;
        for (r = 0; r < runs; r++) {
            chunk *ch = &b->chunks[g];
            ch->n += b->runs[run0 + r].n;
            ch->left += run_left(&b->runs[run0 + r], &b->s);
            if (ch->n >= CHUNK_PRIMS && r + 1 < runs) {
                ch[1].first = ch->first + ch->n;
                ch[1].n = ch[1].left = 0;
                g++;
            }
        }
        b->groups = g + 1;
        mid = 0;
        for (c = 0; c < b->groups; c++)
            mid += b->chunks[c].left;
        for (c = 0, at = first; c < b->groups; c++) {
            b->chunks[c].lpos = at;
            at += b->chunks[c].left;
        }
        for (c = 0; c < b->groups; c++) {
            b->chunks[c].rpos = at;
            at += b->chunks[c].n - b->chunks[c].left;
        }
        lc = b->s.lcen;
        rc = b->s.rcen;
        child_grid(&b->grids, 1, &lc);
        child_grid(&b->grids, 0, &rc);
        run0 = new_runs(b, 2 * b->groups);
        if (run0 == (size_t)-1)
            return 0;
        b->run0 = run0;
        pool_run(&b->pool, scatter_job, b, b->groups);
        runs = b->groups;
        in_spare = !in_spare;
        lb = b->s.lbox;
        rb = b->s.rbox;
    }
    b->top[id].node.count = 0;
    b->top[id].node.axis = (uint16_t)b->s.axis;
    set_box(&b->top[id].node, box);
    if (!build_top(b, first, mid, &lb, &lc, depth + 1, in_spare, run0, runs))
        return 0;
    b->top[id].node.index = (uint32_t)b->top_count;
    return build_top(b, first + mid, n - mid, &rb, &rc, depth + 1, in_spare,
                     runs ? run0 + runs : 0, runs);
}

static void free_builder(builder *b)
{
    rt__free(b->scratch);
    rt__free(b->top);
    rt__free(b->tasks);
    rt__free(b->order);
    rt__free(b->chunks);
    rt__free(b->runs);
}

/* Sorts the task order biggest first (insertion sort on a few dozen; the
 * order only balances the threads, the tree does not depend on it). */
static void order_tasks(builder *b)
{
    size_t i, j;
    for (i = 0; i < b->task_count; i++) {
        size_t t = i;
        for (j = i; j > 0 && b->tasks[b->order[j - 1]].n < b->tasks[t].n; j--)
            b->order[j] = b->order[j - 1];
        b->order[j] = t;
    }
}

void rt__bvh_prim_set(rt__bvh_prim *p, const rt_box *box, uint32_t id, float cost)
{
    p->lo[0] = round_down(box->lo.x); p->hi[0] = round_up(box->hi.x);
    p->lo[1] = round_down(box->lo.y); p->hi[1] = round_up(box->hi.y);
    p->lo[2] = round_down(box->lo.z); p->hi[2] = round_up(box->hi.z);
    p->id = id;
    p->cost = cost;
}

void *rt__bvh_alloc_large(size_t count, size_t size)
{
    void *p = rt__realloc_array(NULL, count, size);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    /* only whole huge pages inside the block; the advice changes no byte
     * of it (and a refusal changes nothing but the speed) */
    if (p != NULL) {
        const uintptr_t H = (uintptr_t)2 << 20;
        uintptr_t lo = ((uintptr_t)p + H - 1) & ~(H - 1);
        uintptr_t hi = ((uintptr_t)p + count * size) & ~(H - 1);
        if (hi > lo)
            (void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
    }
#endif
    return p;
}

rt_status rt__bvh_build_prims(rt__bvh *bvh, rt__bvh_prim *prims, size_t n, int threads,
                              void (*side)(void *arg), void *side_arg)
{
    builder b;
    box3 box, cbox;
    size_t i, c, total;
    rt__bvh_node *out;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0)
        return RT_OK;
    if (n > UINT32_MAX / 2)
        return RT_ERR_OUT_OF_MEMORY;
    memset(&b, 0, sizeof b);
    b.n = n;
    b.traverse = traverse_cost(n);
    b.pool.threads = 1;
    b.prims = prims;
    if (n > TASK_PRIMS)
        pool_start(&b.pool, threads);
    /* (the threads' task scratch first: growing the array for it after
     * the top made realloc copy all of it) */
    b.worker_prims = n < TASK_PRIMS ? n : TASK_PRIMS;
    b.workers = (size_t)b.pool.threads * (b.worker_prims + WORKER_BIN_NODES);
    b.scratch = rt__bvh_alloc_large(b.workers + 2 * n + max_top(n), sizeof *b.scratch);
    /* (a node of m prims has at most m / CHUNK_PRIMS + 1 groups) */
    b.chunks = rt__realloc_array(NULL, chunks_of(n) + 1, sizeof *b.chunks);
    if (b.scratch == NULL || b.chunks == NULL)
        goto fail;
    /* (prim and node are both 32 bytes of floats and integers: the scratch
     * nodes hold the top's spare prims until the tasks run) */
    b.spare = (prim *)(void *)b.scratch;
    b.first = 0;
    b.count = n;
    pool_run(&b.pool, setup_job, &b, chunks_of(n));
    box_empty(&box);
    box_empty(&cbox);
    b.unit = 1;
    for (c = 0; c < chunks_of(n); c++) {
        box_grow(&box, b.chunks[c].box.lo, b.chunks[c].box.hi);
        box_grow(&cbox, b.chunks[c].cbox.lo, b.chunks[c].cbox.hi);
        b.unit &= b.chunks[c].unit;
    }
    if (!build_top(&b, 0, n, &box, &cbox, 0, 0, 0, 0))
        goto fail;
    /* (before the scratch array moves or gets nodes) */
    pool_run(&b.pool, copy_back_job, &b, b.task_count);
    b.order = rt__realloc_array(NULL, b.task_count, sizeof *b.order);
    /* (the slices reach workers + 2n + top_count: see build_top) */
    out = b.scratch;
    if (b.order == NULL)
        goto fail;
    order_tasks(&b);
    pool_run_side(&b.pool, task_job, &b, b.task_count, side, side_arg);
    pool_stop(&b.pool);

    /* the final array, depth first: top nodes and the tasks' slices, moved
     * down in place (in this order each lands at or before its slice and
     * after everything placed so far) */
    total = 0;
    for (i = 0; i < b.top_count; i++) {
        b.top[i].at = total;
        total += b.top[i].task == NO_TASK ? 1 : b.tasks[b.top[i].task].node_count;
    }
    for (i = 0; i < b.top_count; i++) {
        const top_node *t = &b.top[i];
        if (t->task == NO_TASK) {
            out[t->at] = t->node;
            out[t->at].index = (uint32_t)b.top[t->node.index].at;
        } else {
            const task *k = &b.tasks[t->task];
            rt__bvh_node *o = out + t->at;
            size_t j;
            memmove(o, out + k->slice, k->node_count * sizeof *o);
            for (j = 0; j < k->node_count; j++)
                if (o[j].count == 0)
                    o[j].index += (uint32_t)t->at;
        }
    }
    out = rt__realloc_array(b.scratch, total, sizeof *out);
    if (out == NULL)
        goto fail;
    b.scratch = NULL;
    free_builder(&b);
    bvh->nodes = out;
    bvh->node_count = total;
    bvh->item_count = n;
    return RT_OK;
fail:
    pool_stop(&b.pool);
    free_builder(&b);
    memset(bvh, 0, sizeof *bvh);
    return RT_ERR_OUT_OF_MEMORY;
}

rt_status rt__bvh_build_threads(rt__bvh *bvh, const rt_box *boxes, const float *costs,
                                size_t n, int threads)
{
    prim *p;
    uint32_t *items;
    rt_status st;
    size_t i;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0)
        return RT_OK;
    if (n > UINT32_MAX / 2)
        return RT_ERR_OUT_OF_MEMORY;
    p = rt__bvh_alloc_large(n, sizeof *p);
    items = rt__realloc_array(NULL, n, sizeof *items);
    if (p == NULL || items == NULL) {
        rt__free(p);
        rt__free(items);
        return RT_ERR_OUT_OF_MEMORY;
    }
    for (i = 0; i < n; i++)
        rt__bvh_prim_set(&p[i], &boxes[i], (uint32_t)i, costs ? costs[i] : 1.0f);
    st = rt__bvh_build_prims(bvh, p, n, threads, NULL, NULL);
    if (st == RT_OK) {
        for (i = 0; i < n; i++)
            items[i] = p[i].id;
        bvh->items = items;
    } else {
        rt__free(items);
    }
    rt__free(p);
    return st;
}

rt_status rt__bvh_build(rt__bvh *bvh, const rt_box *boxes, const float *costs, size_t n)
{
    return rt__bvh_build_threads(bvh, boxes, costs, n, 0);
}

void rt__bvh_node_from_box(rt__bvh_node *n, const rt_box *box)
{
    memset(n, 0, sizeof *n);
    n->lo[0] = round_down(box->lo.x); n->hi[0] = round_up(box->hi.x);
    n->lo[1] = round_down(box->lo.y); n->hi[1] = round_up(box->hi.y);
    n->lo[2] = round_down(box->lo.z); n->hi[2] = round_up(box->hi.z);
}

void rt__bvh_release(rt__bvh *bvh)
{
    rt__free(bvh->nodes);
    rt__free(bvh->items);
    memset(bvh, 0, sizeof *bvh);
}
