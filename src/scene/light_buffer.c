/* Light buffers: building the per-cell object lists (see light_buffer.h).
 *
 * Why the lists are complete.  For a face of axis a and side s, a point q
 * seen from the light L in direction q − L lies in the face's pyramid when
 * s·(q − L)_a > 0, with face coordinates (q − L)_b / s(q − L)_a and
 * (q − L)_c / s(q − L)_a.  A box entirely in front of L on that face
 * projects (centrally) into the convex hull of its corners' projections, so
 * the rectangle of those covers every direction that meets the box; a box
 * that straddles the plane through L goes into every cell of the face.  A
 * feeler from p toward L meets a box only at points whose direction from L
 * is that of p − L, except within rounding of L itself: boxes that come
 * within RT_LIGHT_BUFFER_NEAR of L are put in every cell, and each rectangle
 * is widened by RT_LIGHT_BUFFER_MARGIN, far beyond the rounding of the
 * corners' projections and of the query's own division. */
#include <string.h>
#include "core/alloc.h"
#include "scene/light_buffer.h"

/* Widening of each box's rectangle, in face coordinates (a face spans
 * [−1, 1]): rounding moves a projection by ~1e-15. */
#define RT_LIGHT_BUFFER_MARGIN (1.0 / 4096)
/* A box within this distance of the light, relative to the scale of their
 * coordinates, is in every cell (directions from L are only defined to
 * ~ulp(|L|) / distance). */
#define RT_LIGHT_BUFFER_NEAR 1e-6

static double coord(rt_vec3 v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

/* Cell range [*i0, *i1] covered by face coordinates [lo, hi] (widened). */
static void cell_range(double lo, double hi, int *i0, int *i1)
{
    double k = 0.5 * RT_LIGHT_BUFFER_RES;
    lo = (lo - RT_LIGHT_BUFFER_MARGIN + 1) * k;
    hi = (hi + RT_LIGHT_BUFFER_MARGIN + 1) * k;
    *i0 = lo <= 0 ? 0 : lo >= RT_LIGHT_BUFFER_RES - 1 ? RT_LIGHT_BUFFER_RES - 1 : (int)lo;
    *i1 = hi <= 0 ? 0 : hi >= RT_LIGHT_BUFFER_RES - 1 ? RT_LIGHT_BUFFER_RES - 1 : (int)hi;
}

/* Marks in cover[] (one byte a cell) the cells whose cone may meet box b
 * seen from L. */
static void cover_box(unsigned char *cover, rt_vec3 L, const rt_box *b)
{
    double scale = 0, gap = 0;
    int f, k;
    for (k = 0; k < 3; k++) {
        double lo = coord(b->lo, k), hi = coord(b->hi, k), l = coord(L, k);
        double g = l < lo ? lo - l : l > hi ? l - hi : 0;
        gap = g > gap ? g : gap;
        scale = fabs(lo) > scale ? fabs(lo) : scale;
        scale = fabs(hi) > scale ? fabs(hi) : scale;
        scale = fabs(l) > scale ? fabs(l) : scale;
    }
    if (!(gap > RT_LIGHT_BUFFER_NEAR * (1 + scale))) {
        memset(cover, 1, RT_LIGHT_BUFFER_CELLS);   /* at (or next to) L */
        return;
    }
    for (f = 0; f < 6; f++) {
        int a = f / 2, ua = (a + 1) % 3, va = (a + 2) % 3, front = 0, behind = 0, c;
        double sgn = f % 2 == 0 ? 1 : -1, umin = 1e300, umax = -1e300, vmin = 1e300,
               vmax = -1e300;
        int i0, i1, j0, j1, i, j;
        for (c = 0; c < 8; c++) {
            rt_vec3 q = rt_vec3_make(c & 1 ? b->hi.x : b->lo.x, c & 2 ? b->hi.y : b->lo.y,
                                     c & 4 ? b->hi.z : b->lo.z);
            rt_vec3 d = rt_vec3_sub(q, L);
            double m = sgn * coord(d, a);
            if (m > 0) {
                double u = coord(d, ua) / m, v = coord(d, va) / m;
                front++;
                umin = u < umin ? u : umin; umax = u > umax ? u : umax;
                vmin = v < vmin ? v : vmin; vmax = v > vmax ? v : vmax;
            } else {
                behind++;
            }
        }
        if (front == 0)
            continue;           /* the box is behind this face */
        if (behind > 0) {
            i0 = j0 = 0;        /* it straddles the plane through L */
            i1 = j1 = RT_LIGHT_BUFFER_RES - 1;
        } else {
            cell_range(umin, umax, &i0, &i1);
            cell_range(vmin, vmax, &j0, &j1);
        }
        for (i = i0; i <= i1; i++)
            for (j = j0; j <= j1; j++)
                cover[(f * RT_LIGHT_BUFFER_RES + i) * RT_LIGHT_BUFFER_RES + j] = 1;
    }
}

static rt_status build_one(rt__light_buffer *lb, rt_vec3 L, const rt_box *boxes, size_t n,
                           unsigned char *cover)
{
    size_t i, total = 0;
    uint32_t c;
    memset(lb->start, 0, sizeof lb->start);
    lb->light = L;
    lb->items = NULL;
    /* count, then fill: cell c's items go to [start[c], start[c+1]) */
    memset(cover, 0, n * RT_LIGHT_BUFFER_CELLS);
    for (i = 0; i < n; i++) {
        cover_box(cover + i * RT_LIGHT_BUFFER_CELLS, L, &boxes[i]);
        for (c = 0; c < RT_LIGHT_BUFFER_CELLS; c++)
            lb->start[c + 1] += cover[i * RT_LIGHT_BUFFER_CELLS + c];
    }
    for (c = 0; c < RT_LIGHT_BUFFER_CELLS; c++)
        lb->start[c + 1] += lb->start[c];
    total = lb->start[RT_LIGHT_BUFFER_CELLS];
    lb->items = rt__realloc_array(NULL, total ? total : 1, sizeof *lb->items);
    if (lb->items == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    for (c = 0; c < RT_LIGHT_BUFFER_CELLS; c++) {
        uint32_t k = lb->start[c];
        for (i = 0; i < n; i++)         /* increasing object index */
            if (cover[i * RT_LIGHT_BUFFER_CELLS + c])
                lb->items[k++] = (uint16_t)i;
    }
    return RT_OK;
}

rt_status rt__light_buffers_build(rt__light_buffers *lb, const rt_light *lights,
                                  size_t light_count, const rt_box *boxes, size_t box_count)
{
    unsigned char *cover;
    size_t l, i;
    rt_status st = RT_OK;
    memset(lb, 0, sizeof *lb);
    if (light_count == 0 || box_count == 0 || box_count > RT_LIGHT_BUFFER_MAX_OBJECTS)
        return RT_OK;
    lb->per_light = rt__realloc_array(NULL, light_count, sizeof *lb->per_light);
    lb->boxes = rt__realloc_array(NULL, box_count, sizeof *lb->boxes);
    cover = rt__realloc_array(NULL, box_count, RT_LIGHT_BUFFER_CELLS);
    if (lb->per_light == NULL || lb->boxes == NULL || cover == NULL) {
        st = RT_ERR_OUT_OF_MEMORY;
        light_count = 0;
    }
    for (i = 0; st == RT_OK && i < box_count; i++)
        rt__bvh_node_from_box(&lb->boxes[i], &boxes[i]);
    for (l = 0; l < light_count; l++) {
        if (st == RT_OK)
            st = build_one(&lb->per_light[l], lights[l].position, boxes, box_count, cover);
        else
            lb->per_light[l].items = NULL;
    }
    rt__free(cover);
    if (st != RT_OK)
        rt__light_buffers_release(lb, light_count);
    return st;
}

void rt__light_buffers_release(rt__light_buffers *lb, size_t light_count)
{
    size_t l;
    if (lb->per_light != NULL)
        for (l = 0; l < light_count; l++)
            rt__free(lb->per_light[l].items);
    rt__free(lb->per_light);
    rt__free(lb->boxes);
    memset(lb, 0, sizeof *lb);
}
