/*
 * rt/csg.h — boolean (CSG) objects: union, intersection and difference of
 * any two objects, themselves objects (so they nest to any depth).
 *
 * A boolean object works on hit lists: each operand's sorted list of hits
 * (with is_entering) is merged by inside/outside bookkeeping into the list of
 * the places where the ray enters or leaves the combined solid.  Each
 * reported hit keeps the surface id, normal and `object` of the operand
 * surface that bounds the result — the leaf object, so it is shaded with the
 * leaf's material — with the normal flipped on the carved surfaces of a
 * difference (the subtracted solid's surface seen from outside the result).
 * Such a list has no fixed length, so boolean objects are the reason
 * rt_intersection grows.
 *
 * Operands keep their own CTMs, taken relative to the boolean object; the
 * boolean object's own CTM (rt_object_set_transform) then places the whole.
 * Operands must be solids that bound a volume (sphere, tapered cylinder
 * without open ends, cube, torus, boolean objects, and the plane as the
 * half-space z <= 0); the square, the disk and open cylinders have no inside
 * and are refused.
 */
#ifndef RT_CSG_H
#define RT_CSG_H

#include "rt/object.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_csg_op {
    RT_CSG_UNION = 0,      /* inside a or inside b                        */
    RT_CSG_INTERSECTION,   /* inside a and inside b                       */
    RT_CSG_DIFFERENCE      /* inside a and not inside b                   */
} rt_csg_op;

/*
 * Creates the boolean object `a op b` in *out (identity CTM).  On RT_OK the
 * new object owns a and b (they are destroyed with it, and may no longer be
 * changed or added anywhere); on failure the caller still owns a and b and
 * *out is unchanged.  Errors: RT_ERR_INVALID_ARGUMENT (NULL, a == b, unknown
 * op, an operand without an inside), RT_ERR_ALREADY_OWNED (a or b already
 * belongs to a scene or another boolean object), RT_ERR_OUT_OF_MEMORY.
 */
RT_API rt_status rt_object_create_csg(rt_csg_op op, rt_object *a, rt_object *b,
                                      rt_object **out);

#ifdef __cplusplus
}
#endif
#endif /* RT_CSG_H */
