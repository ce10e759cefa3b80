/* Internal view of rt_object, shared by the scene, shading and CSG code. */
#ifndef RT_SCENE_OBJECT_H
#define RT_SCENE_OBJECT_H
#include "rt/object.h"
#include "rt/csg.h"
#include "core/alloc.h"
#include "scene/trace.h"

struct rt_object {
    rt_shape_kind kind;
    unsigned flags;        /* tapered cylinder: RT_CYL_OPEN_*               */
    double param;          /* taper s, or torus minor radius r             */
    int owned;             /* belongs to a scene                            */
    int frozen;            /* its scene is committed                        */
    int casts_shadow;      /* blocks shadow feelers (default 1)             */
    double cond;           /* ‖A‖∞‖A⁻¹‖∞ of the CTM's 3×3 part A            */
    double world_cond;     /* product of cond along the CSG chain to the
                              world, set at scene commit                    */
    int similarity;        /* CTM = translate(ctm[.][3]) · scale(ctm[0][0]):
                              the generic ray is (S − T)/s, c/s             */
    rt_mat4 ctm;           /* M                                             */
    rt_mat4 inv;           /* M⁻¹, cached by rt_object_set_transform        */
    rt_material material;
    /* boolean objects only (kind RT_SHAPE_BOOLEAN) */
    rt_csg_op op;
    rt_object *a, *b;
};

/* The world ray in the object's generic coordinates (same t). */
static inline rt_ray rt__object_generic_ray(const rt_object *o, const rt_ray *world)
{
    if (o->similarity) {
        /* fewer operations, and one rounding less than the matrix form */
        double k = o->inv.m[0][0];
        return rt_ray_make(rt_vec3_make((world->start.x - o->ctm.m[0][3]) * k,
                                        (world->start.y - o->ctm.m[1][3]) * k,
                                        (world->start.z - o->ctm.m[2][3]) * k),
                           rt_vec3_scale(world->dir, k));
    }
    return rt_ray_make(rt_mat4_transform_point(&o->inv, world->start),
                       rt_mat4_transform_dir(&o->inv, world->dir));
}

/* Hits of a generic ray with the object's generic shape (generic points and
 * normals), t > 0, increasing; returns the count (<= RT_MAX_SHAPE_HITS). */
RT_INTERNAL int rt__shape_hit(const rt_object *o, const rt_ray *generic,
                              rt_hitinfo hits[RT_MAX_SHAPE_HITS]);

/* All hits of `o` with `ray`, given in o's parent space, appended to the
 * scratch of `tr` at index `base`: *count hits, increasing t, with `object`
 * the leaf hit and `normal` in the parent space (not normalised; point not
 * set).  *inside tells whether the ray starts inside the solid.  Returns 0
 * (with tr->status set) when scratch space could not be allocated. */
RT_INTERNAL int rt__object_collect(const rt_object *o, const rt_ray *ray, rt__trace *tr,
                                   size_t base, size_t *count, int *inside);

/* Frees o and, for a boolean object, its operands (whoever owns it). */
RT_INTERNAL void rt__object_free(rt_object *o);

/* The generic box of a shape in its own space, and the box of an object in
 * its parent's space (its CTM applied). */
RT_INTERNAL rt_box rt__object_parent_bounds(const rt_object *o);

/* Turns a generic hit into a world hit: point on the world ray at the same
 * t, unit normal M⁻ᵀ m', object = o. */
RT_INTERNAL void rt__hit_to_world(const rt_object *o, const rt_ray *world,
                                  rt_hitinfo *hit);
#endif
