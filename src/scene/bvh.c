/* Binned SAH construction of the BVH. */
#include <float.h>
#include <string.h>
#include "scene/bvh.h"

#define BINS 16
#define MAX_LEAF 8          /* a leaf never holds more, but for depth limits */
/* SAH cost of a node visit relative to one object test.  Measured on
 * 1920×1080 primary rays over 10⁴ and 10⁶ spheres (bench/spheres.c): 0.5,
 * 1 and 2 are within the machine's noise in speed, while the memory per
 * object falls from 175 to 163 to 138 bytes; 1 keeps leaves small for the
 * costlier shapes (the torus). */
#define COST_TRAVERSE 1.0

/* What the builder moves around: the box (already rounded outward to the
 * floats the nodes store), its centre and the caller's index.  Kept in one
 * array and partitioned in place, so every pass reads memory in order. */
typedef struct prim {
    float lo[3], hi[3], c[3];
    uint32_t id;
} prim;

typedef struct box3 { float lo[3], hi[3]; } box3;

typedef struct builder {
    prim *prims;
    rt__bvh_node *nodes;
    size_t node_count, node_capacity;
} builder;

static void box_empty(box3 *b)
{
    int a;
    for (a = 0; a < 3; a++) { b->lo[a] = INFINITY; b->hi[a] = -INFINITY; }
}

/* (written as selects so the compiler emits branch-free min/max: the
 * builder's inner loop) */
static void box_grow(box3 *b, const float *lo, const float *hi)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = lo[a] < b->lo[a] ? lo[a] : b->lo[a];
        b->hi[a] = hi[a] > b->hi[a] ? hi[a] : b->hi[a];
    }
}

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

static float round_down(double v)
{
    float f = (float)v;
    return (double)f > v ? nextafterf(f, -INFINITY) : f;
}

static float round_up(double v)
{
    float f = (float)v;
    return (double)f < v ? nextafterf(f, INFINITY) : f;
}

static size_t new_node(builder *b)
{
    if (b->node_count == b->node_capacity) {
        size_t cap = b->node_capacity * 2;
        rt__bvh_node *p = rt__realloc_array(b->nodes, cap, sizeof *p);
        if (p == NULL)
            return (size_t)-1;
        b->nodes = p;
        b->node_capacity = cap;
    }
    return b->node_count++;
}

static int bin_of(float c, float lo, float scale)
{
    float f = (c - lo) * scale;
    /* compare before converting: a NaN or huge f has no int value */
    return !(f >= 0) ? 0 : f >= BINS ? BINS - 1 : (int)f;
}

/* Builds the subtree over prims[first .. first+n); returns 0 on failure. */
static int build(builder *b, size_t first, size_t n, int depth)
{
    size_t id = new_node(b), i, best_split = 0;
    prim *p = b->prims + first;
    box3 bounds, cbounds;
    int a, best_axis = -1;
    double best_cost;
    float scale[3];
    if (id == (size_t)-1)
        return 0;
    box_empty(&bounds);
    box_empty(&cbounds);
    for (i = 0; i < n; i++) {
        box_grow(&bounds, p[i].lo, p[i].hi);
        box_grow(&cbounds, p[i].c, p[i].c);
    }
    for (a = 0; a < 3; a++) {
        b->nodes[id].lo[a] = bounds.lo[a];
        b->nodes[id].hi[a] = bounds.hi[a];
    }
    b->nodes[id].axis = 0;

    /* binned SAH over the centroids, all three axes in one pass */
    best_cost = (double)n;                     /* cost of making a leaf */
    if (n > 1) {
        box3 bin_box[3][BINS];
        size_t bin_n[3][BINS];
        double area = box_area(&bounds);
        int k;
        for (a = 0; a < 3; a++) {
            double extent = (double)cbounds.hi[a] - (double)cbounds.lo[a];
            /* (just under BINS / extent: the largest centroid still lands
             * in the last bin after float rounding) */
            scale[a] = extent > 0 ? (float)(BINS * (1 - 1e-6) / extent) : 0;
            for (k = 0; k < BINS; k++) {
                box_empty(&bin_box[a][k]);
                bin_n[a][k] = 0;
            }
        }
        for (i = 0; i < n; i++)
            for (a = 0; a < 3; a++) {
                int bi = bin_of(p[i].c[a], cbounds.lo[a], scale[a]);
                bin_n[a][bi]++;
                box_grow(&bin_box[a][bi], p[i].lo, p[i].hi);
            }
        for (a = 0; a < 3; a++) {
            box3 left, right;
            double left_area[BINS];
            size_t right_n = 0;
            if (scale[a] == 0)
                continue;
            box_empty(&left);
            for (k = 0; k < BINS - 1; k++) {
                box_grow(&left, bin_box[a][k].lo, bin_box[a][k].hi);
                left_area[k] = box_area(&left);
            }
            box_empty(&right);
            for (k = BINS - 1; k > 0; k--) {
                size_t left_n;
                double cost;
                box_grow(&right, bin_box[a][k].lo, bin_box[a][k].hi);
                right_n += bin_n[a][k];
                left_n = n - right_n;
                if (left_n == 0 || right_n == 0)
                    continue;
                cost = COST_TRAVERSE + (left_area[k - 1] * (double)left_n +
                                        box_area(&right) * (double)right_n) / area;
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = (size_t)k;
                }
            }
        }
    }
    /* Halve by count when SAH finds nothing better than a big leaf (all
     * centroids equal, heavy overlap), and always in the lower half of the
     * depth budget, so that 32 more levels split any count down to a leaf. */
    if ((best_axis < 0 && n > MAX_LEAF) || (n > MAX_LEAF && depth >= RT_BVH_MAX_DEPTH / 2)) {
        best_axis = 0;
        best_split = BINS;   /* marker: split by count */
    }
    if (best_axis < 0) {
        b->nodes[id].index = (uint32_t)first;
        b->nodes[id].count = (uint16_t)n;
        return 1;
    }
    {
        size_t mid;
        if (best_split == BINS) {
            mid = n / 2;
        } else {
            /* partition: centroids in bins below best_split go left */
            size_t lo_i = 0, hi_i = n;
            while (lo_i < hi_i) {
                if ((size_t)bin_of(p[lo_i].c[best_axis], cbounds.lo[best_axis], scale[best_axis]) <
                    best_split) {
                    lo_i++;
                } else {
                    prim t = p[lo_i];
                    p[lo_i] = p[--hi_i];
                    p[hi_i] = t;
                }
            }
            mid = lo_i;
        }
        b->nodes[id].count = 0;
        b->nodes[id].axis = (uint16_t)best_axis;
        if (!build(b, first, mid, depth + 1))
            return 0;
        b->nodes[id].index = (uint32_t)b->node_count;
        return build(b, first + mid, n - mid, depth + 1);
    }
}

rt_status rt__bvh_build(rt__bvh *bvh, const rt_box *boxes, size_t n)
{
    builder b;
    size_t i;
    int ok;
    memset(bvh, 0, sizeof *bvh);
    if (n == 0)
        return RT_OK;
    if (n > UINT32_MAX / 2)
        return RT_ERR_OUT_OF_MEMORY;
    memset(&b, 0, sizeof b);
    b.prims = rt__realloc_array(NULL, n, sizeof *b.prims);
    bvh->items = rt__realloc_array(NULL, n, sizeof *bvh->items);
    b.node_capacity = n + 1;
    b.nodes = rt__realloc_array(NULL, b.node_capacity, sizeof *b.nodes);
    if (b.prims == NULL || bvh->items == NULL || b.nodes == NULL)
        goto fail;
    for (i = 0; i < n; i++) {
        prim *p = &b.prims[i];
        double lo[3] = {boxes[i].lo.x, boxes[i].lo.y, boxes[i].lo.z};
        double hi[3] = {boxes[i].hi.x, boxes[i].hi.y, boxes[i].hi.z};
        int a;
        for (a = 0; a < 3; a++) {
            p->lo[a] = round_down(lo[a]);
            p->hi[a] = round_up(hi[a]);
            p->c[a] = (float)(0.5 * (lo[a] + hi[a]));
        }
        p->id = (uint32_t)i;
    }
    ok = build(&b, 0, n, 0);
    if (!ok)
        goto fail;
    for (i = 0; i < n; i++)
        bvh->items[i] = b.prims[i].id;
    rt__free(b.prims);
    b.prims = NULL;
    {   /* the exact node array: the builder's has an unused tail */
        rt__bvh_node *p = rt__realloc_array(NULL, b.node_count, sizeof *p);
        if (p == NULL)
            goto fail;
        memcpy(p, b.nodes, b.node_count * sizeof *p);
        rt__free(b.nodes);
        b.nodes = p;
    }
    bvh->nodes = b.nodes;
    bvh->node_count = b.node_count;
    bvh->item_count = n;
    return RT_OK;
fail:
    rt__free(b.prims);
    rt__free(b.nodes);
    rt__free(bvh->items);
    memset(bvh, 0, sizeof *bvh);
    return RT_ERR_OUT_OF_MEMORY;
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
