/* Binned SAH construction of the BVH. */
#include <float.h>
#include <string.h>
#include "scene/bvh.h"

#define BINS 16
#define MAX_LEAF 8          /* a leaf never holds more, but for depth limits */
/* SAH costs relative to one object test: a node visit costs about one
 * box test, which is cheaper than the cheapest shape. */
#define COST_TRAVERSE 0.5

typedef struct { double lo[3], hi[3]; } box3;

typedef struct builder {
    const rt_box *boxes;
    double (*centre)[3];
    uint32_t *items;
    rt__bvh_node *nodes;
    size_t node_count, node_capacity;
} builder;

static void box_empty(box3 *b)
{
    int a;
    for (a = 0; a < 3; a++) { b->lo[a] = INFINITY; b->hi[a] = -INFINITY; }
}

static void box_grow(box3 *b, const rt_box *r)
{
    double lo[3] = {r->lo.x, r->lo.y, r->lo.z}, hi[3] = {r->hi.x, r->hi.y, r->hi.z};
    int a;
    for (a = 0; a < 3; a++) {
        if (lo[a] < b->lo[a]) b->lo[a] = lo[a];
        if (hi[a] > b->hi[a]) b->hi[a] = hi[a];
    }
}

static double box_area(const box3 *b)
{
    double d[3];
    int a;
    for (a = 0; a < 3; a++) {
        d[a] = b->hi[a] - b->lo[a];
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

/* Builds the subtree over items[first .. first+n); returns 0 on failure. */
static int build(builder *b, size_t first, size_t n, int depth)
{
    size_t id = new_node(b), i, best_split = 0;
    box3 bounds, cbounds;
    int a, best_axis = -1;
    double best_cost;
    if (id == (size_t)-1)
        return 0;
    box_empty(&bounds);
    box_empty(&cbounds);
    for (i = first; i < first + n; i++) {
        const double *c = b->centre[b->items[i]];
        box_grow(&bounds, &b->boxes[b->items[i]]);
        for (a = 0; a < 3; a++) {
            if (c[a] < cbounds.lo[a]) cbounds.lo[a] = c[a];
            if (c[a] > cbounds.hi[a]) cbounds.hi[a] = c[a];
        }
    }
    for (a = 0; a < 3; a++) {
        b->nodes[id].lo[a] = round_down(bounds.lo[a]);
        b->nodes[id].hi[a] = round_up(bounds.hi[a]);
    }
    b->nodes[id].axis = 0;

    /* binned SAH over the centroids, on each axis */
    best_cost = (double)n;                     /* cost of making a leaf */
    if (n > 1) {
        double area = box_area(&bounds);
        for (a = 0; a < 3; a++) {
            box3 bin_box[BINS], left;
            size_t bin_n[BINS] = {0}, left_n = 0;
            double left_area[BINS], extent = cbounds.hi[a] - cbounds.lo[a], scale;
            int k;
            if (!(extent > 0))
                continue;
            scale = BINS / extent;
            for (k = 0; k < BINS; k++)
                box_empty(&bin_box[k]);
            for (i = first; i < first + n; i++) {
                int bi = (int)((b->centre[b->items[i]][a] - cbounds.lo[a]) * scale);
                if (bi >= BINS) bi = BINS - 1;
                bin_n[bi]++;
                box_grow(&bin_box[bi], &b->boxes[b->items[i]]);
            }
            box_empty(&left);
            for (k = 0; k < BINS - 1; k++) {
                int c;
                for (c = 0; c < 3; c++) {
                    if (bin_box[k].lo[c] < left.lo[c]) left.lo[c] = bin_box[k].lo[c];
                    if (bin_box[k].hi[c] > left.hi[c]) left.hi[c] = bin_box[k].hi[c];
                }
                left_area[k] = box_area(&left);
            }
            {
                box3 right;
                size_t right_n = 0;
                box_empty(&right);
                for (k = BINS - 1; k > 0; k--) {
                    int c;
                    double cost;
                    for (c = 0; c < 3; c++) {
                        if (bin_box[k].lo[c] < right.lo[c]) right.lo[c] = bin_box[k].lo[c];
                        if (bin_box[k].hi[c] > right.hi[c]) right.hi[c] = bin_box[k].hi[c];
                    }
                    right_n += bin_n[k];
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
            mid = first + n / 2;
        } else {
            /* partition: centroids in bins below best_split go left */
            double extent = cbounds.hi[best_axis] - cbounds.lo[best_axis];
            double scale = BINS / extent;
            size_t lo_i = first, hi_i = first + n;
            while (lo_i < hi_i) {
                int bi = (int)((b->centre[b->items[lo_i]][best_axis] - cbounds.lo[best_axis]) * scale);
                if (bi >= BINS) bi = BINS - 1;
                if ((size_t)bi < best_split) {
                    lo_i++;
                } else {
                    uint32_t t = b->items[lo_i];
                    b->items[lo_i] = b->items[--hi_i];
                    b->items[hi_i] = t;
                }
            }
            mid = lo_i;
        }
        b->nodes[id].count = 0;
        b->nodes[id].axis = (uint16_t)best_axis;
        if (!build(b, first, mid - first, depth + 1))
            return 0;
        b->nodes[id].index = (uint32_t)b->node_count;
        return build(b, mid, first + n - mid, depth + 1);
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
    b.boxes = boxes;
    b.centre = rt__realloc_array(NULL, n, sizeof *b.centre);
    b.items = rt__realloc_array(NULL, n, sizeof *b.items);
    b.node_capacity = n + 1;
    b.nodes = rt__realloc_array(NULL, b.node_capacity, sizeof *b.nodes);
    if (b.centre == NULL || b.items == NULL || b.nodes == NULL) {
        rt__free(b.centre);
        rt__free(b.items);
        rt__free(b.nodes);
        return RT_ERR_OUT_OF_MEMORY;
    }
    for (i = 0; i < n; i++) {
        b.items[i] = (uint32_t)i;
        b.centre[i][0] = 0.5 * (boxes[i].lo.x + boxes[i].hi.x);
        b.centre[i][1] = 0.5 * (boxes[i].lo.y + boxes[i].hi.y);
        b.centre[i][2] = 0.5 * (boxes[i].lo.z + boxes[i].hi.z);
    }
    ok = build(&b, 0, n, 0);
    rt__free(b.centre);
    if (!ok) {
        rt__free(b.items);
        rt__free(b.nodes);
        return RT_ERR_OUT_OF_MEMORY;
    }
    {   /* the exact node array: the builder's has an unused tail */
        rt__bvh_node *p = rt__realloc_array(NULL, b.node_count, sizeof *p);
        if (p == NULL) {
            rt__free(b.items);
            rt__free(b.nodes);
            return RT_ERR_OUT_OF_MEMORY;
        }
        memcpy(p, b.nodes, b.node_count * sizeof *p);
        rt__free(b.nodes);
        b.nodes = p;
    }
    bvh->nodes = b.nodes;
    bvh->node_count = b.node_count;
    bvh->items = b.items;
    bvh->item_count = n;
    return RT_OK;
}

void rt__bvh_release(rt__bvh *bvh)
{
    rt__free(bvh->nodes);
    rt__free(bvh->items);
    memset(bvh, 0, sizeof *bvh);
}
