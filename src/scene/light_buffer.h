/* Light buffers (Haines & Greenberg, "The Light Buffer", IEEE CG&A 1986):
 * for each point light, a cube of directions around it, RT_LIGHT_BUFFER_RES²
 * cells a face, each listing the bounded objects whose box meets the cell's
 * cone.  A shadow feeler toward the light tests the objects of the one cell
 * its direction falls in, instead of walking the BVH: for a scene of a few
 * objects most cells hold none or one.  Built at commit only for scenes of
 * at most RT_LIGHT_BUFFER_MAX_OBJECTS bounded objects (with more, the lists
 * grow long and the BVH, or packets of feelers, wins). */
#ifndef RT_SCENE_LIGHT_BUFFER_H
#define RT_SCENE_LIGHT_BUFFER_H
#include <float.h>
#include <math.h>
#include <stdint.h>
#include "rt/scene.h"
#include "scene/bvh.h"

/* Cells per face side (16: measured on seed.pov and csg.pov,
 * docs/performance.md). */
#define RT_LIGHT_BUFFER_RES 16
#define RT_LIGHT_BUFFER_CELLS (6 * RT_LIGHT_BUFFER_RES * RT_LIGHT_BUFFER_RES)
/* Most bounded objects for which light buffers are built. */
#define RT_LIGHT_BUFFER_MAX_OBJECTS 64

typedef struct rt__light_buffer {
    rt_vec3 light;                           /* the light's position          */
    uint32_t start[RT_LIGHT_BUFFER_CELLS + 1]; /* cell c: items[start[c] ..
                                                start[c+1])                 */
    uint16_t *items;   /* indices of the scene's bounded objects, increasing
                          in each cell (the BVH's leaf order)             */
} rt__light_buffer;

typedef struct rt__light_buffers {
    rt__light_buffer *per_light;  /* one per light; NULL when not built     */
    rt__bvh_node *boxes;          /* bounded object i's box, for slab tests */
} rt__light_buffers;

/* Builds the buffers of `lights` over the boxes of the bounded objects
 * (boxes[i] for object i of the BVH order); leaves *lb empty when there are
 * more than RT_LIGHT_BUFFER_MAX_OBJECTS objects or no lights. */
RT_INTERNAL rt_status rt__light_buffers_build(rt__light_buffers *lb, const rt_light *lights,
                                              size_t light_count, const rt_box *boxes,
                                              size_t box_count);
RT_INTERNAL void rt__light_buffers_release(rt__light_buffers *lb, size_t light_count);

/* No cell: a zero, infinite or NaN direction. */
#define RT_LIGHT_BUFFER_NO_CELL UINT32_MAX

/* The cell within its face of the scaled face coordinates fu = u·m + RES/2,
 * fv = v·m + RES/2 (finite: |u|, |v| <= the largest component, so both are
 * within [0, RES] up to rounding). */
static inline uint32_t rt__light_buffer_cell_at(double fu, double fv)
{
    int i = (int)fu, j = (int)fv;
    if (i > RT_LIGHT_BUFFER_RES - 1) i = RT_LIGHT_BUFFER_RES - 1;
    if (j > RT_LIGHT_BUFFER_RES - 1) j = RT_LIGHT_BUFFER_RES - 1;
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    return (uint32_t)(i * RT_LIGHT_BUFFER_RES + j);
}

/* The cell of direction d (from the light toward a point), or
 * RT_LIGHT_BUFFER_NO_CELL.  Face f of axis a = f / 2 (positive side for even
 * f) has coordinates u, v = the next two axes in cyclic order over |d_a|. */
static inline uint32_t rt__light_buffer_cell(rt_vec3 d)
{
    double ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z), m, u, v;
    int face;
    if (!(ax <= DBL_MAX && ay <= DBL_MAX && az <= DBL_MAX))
        return RT_LIGHT_BUFFER_NO_CELL;
    if (ax >= ay && ax >= az) {
        face = d.x > 0 ? 0 : 1; m = ax; u = d.y; v = d.z;
    } else if (ay >= az) {
        face = d.y > 0 ? 2 : 3; m = ay; u = d.z; v = d.x;
    } else {
        face = d.z > 0 ? 4 : 5; m = az; u = d.x; v = d.y;
    }
    if (!(m > 0))
        return RT_LIGHT_BUFFER_NO_CELL;
    m = 0.5 * RT_LIGHT_BUFFER_RES / m;      /* one division: the lists' margin
                                              covers its extra rounding */
    if (!(m <= DBL_MAX))
        return RT_LIGHT_BUFFER_NO_CELL;     /* a subnormal direction: its
                                               scale overflows (0 · inf) */
    return (uint32_t)(face * RT_LIGHT_BUFFER_RES * RT_LIGHT_BUFFER_RES) +
           rt__light_buffer_cell_at(u * m + 0.5 * RT_LIGHT_BUFFER_RES,
                                    v * m + 0.5 * RT_LIGHT_BUFFER_RES);
}
#endif
