/* Internal view of rt_object, shared by the scene, shading and CSG code. */
#ifndef RT_SCENE_OBJECT_H
#define RT_SCENE_OBJECT_H
#include "rt/object.h"
#include "rt/csg.h"
#include "core/alloc.h"
#include "scene/trace.h"
#include "scene/bvh.h"

/* A general CTM and its inverse: allocated only for objects whose CTM is
 * not a similarity (translation + uniform scale). */
typedef struct rt__affine {
    rt_mat4 ctm;           /* M                                             */
    rt_mat4 inv;           /* M⁻¹, cached by rt_object_set_transform        */
} rt__affine;

/* A material shared by reference: by the leaves of a boolean object given
 * one material, and by every object of a scene with equal coefficients
 * (merged at commit).  The default material is one static block. */
typedef struct rt__material_ref {
    rt_material m;
    double spec_floor;     /* rt__specular_floor(&m), cached               */
    size_t refs;
} rt__material_ref;

/* A boolean object's operands (allocated for boolean objects only). */
typedef struct rt__csg {
    rt_csg_op op;
    rt_object *a, *b;
    /* the operands' solid bounds in the boolean object's space, as BVH
     * nodes: a ray that misses one skips it (and, for an intersection or
     * the first operand of a difference, the whole object) */
    rt__bvh_node box_a, box_b;
} rt__csg;

/* Sized to what the object uses: 64 bytes on LP64 (a similarity CTM is
 * stored as 5 numbers; a general CTM in a separate 256-byte block whose
 * pointer takes the same place), plus a material block when not shared. */
struct rt_object {
    unsigned int kind : 8;      /* rt_shape_kind                            */
    unsigned int flags : 8;     /* tapered cylinder: RT_CYL_OPEN_*          */
    unsigned int owned : 1;     /* belongs to a scene or a boolean object   */
    unsigned int frozen : 1;    /* its scene is committed, or an operand    */
    unsigned int casts_shadow : 1; /* blocks shadow feelers (default 1)     */
    unsigned int general : 1;   /* the CTM is not a similarity: x.affine    */
    float world_cond;      /* ‖A‖∞‖A⁻¹‖∞ multiplied down the CSG chain to the
                              world (A: the CTM's 3×3 part), set at commit;
                              only sizes the secondary-ray offset, so single
                              precision is plenty                          */
    union {
        struct { double t[3], s, inv_s; } sim; /* CTM = translate(t) · scale(s) */
        rt__affine *affine;                    /* when `general`               */
    } x;
    rt__material_ref *mat; /* never NULL                                     */
    union {
        double param;      /* taper s, or torus minor radius r              */
        rt__csg *csg;      /* RT_SHAPE_BOOLEAN                               */
    } u;
};

/* The general CTM block, or NULL for a similarity. */
static inline rt__affine *rt__object_affine(const rt_object *o)
{
    return o->general ? o->x.affine : NULL;
}

RT_INTERNAL extern rt__material_ref rt__default_material;

static inline const rt_material *rt__object_material(const rt_object *o)
{
    return &o->mat->m;
}

/* The world ray in the object's generic coordinates (same t). */
static inline rt_ray rt__object_generic_ray(const rt_object *o, const rt_ray *world)
{
    if (!o->general) {
        /* fewer operations, and one rounding less than the matrix form */
        double k = o->x.sim.inv_s;
        return rt_ray_make(rt_vec3_make((world->start.x - o->x.sim.t[0]) * k,
                                        (world->start.y - o->x.sim.t[1]) * k,
                                        (world->start.z - o->x.sim.t[2]) * k),
                           rt_vec3_scale(world->dir, k));
    }
    return rt_ray_make(rt_mat4_transform_point(&o->x.affine->inv, world->start),
                       rt_mat4_transform_dir(&o->x.affine->inv, world->dir));
}

/* A normal of o's generic space in o's parent space, M⁻ᵀ n (not normalised;
 * a similarity only scales it, which the final normalisation undoes). */
static inline rt_vec3 rt__object_normal_out(const rt_object *o, rt_vec3 n)
{
    return o->general ? rt_mat4_transform_transposed(&o->x.affine->inv, n) : n;
}

/* How a ray that leaves a surface point of o can meet o again.  Every
 * surface of a sphere, cube or tapered cylinder (open or closed, any taper)
 * lies on the boundary of a convex solid, and a CTM keeps that true; so a
 * ray leaving it toward the outer side of its geometric normal stays in the
 * open half-space beyond the tangent plane and never meets o again.  A flat
 * shape is never met again whichever side the ray leaves by.  The scene
 * skips o for such secondary rays and shadow feelers: exact, no tolerance,
 * and no test of the surface the ray starts on (whose start point is, by
 * design, within rounding of it). */
typedef enum rt__self_hit {
    RT_SELF_HIT_ANY,        /* torus, boolean: the ray may meet o again       */
    RT_SELF_HIT_INWARD,     /* convex: only a ray leaving toward the inside   */
    RT_SELF_HIT_NEVER       /* flat                                           */
} rt__self_hit;

static inline rt__self_hit rt__object_self_hit(const rt_object *o)
{
    switch ((rt_shape_kind)o->kind) {
    case RT_SHAPE_SPHERE:
    case RT_SHAPE_CUBE:
    case RT_SHAPE_TAPERED_CYLINDER:
        return RT_SELF_HIT_INWARD;
    case RT_SHAPE_PLANE:
    case RT_SHAPE_SQUARE:
    case RT_SHAPE_DISK:
        return RT_SELF_HIT_NEVER;
    default:
        return RT_SELF_HIT_ANY;
    }
}

/* Bounds of the solid (the plane's half-space, not its surface) in o's
 * parent space. */
RT_INTERNAL rt_box rt__object_solid_bounds(const rt_object *o);

/* A fresh object of `kind`: identity CTM, the default material. */
RT_INTERNAL void rt__object_init(rt_object *o, rt_shape_kind kind);
/* ‖A‖∞‖A⁻¹‖∞ of the object's own CTM. */
RT_INTERNAL double rt__object_condition(const rt_object *o);
/* Drops one reference to a material block (frees it at zero). */
RT_INTERNAL void rt__material_release(rt__material_ref *m);

/* Hits of a generic ray with the object's generic shape (generic points and
 * normals), t > 0, increasing; returns the count (<= RT_MAX_SHAPE_HITS). */
RT_INTERNAL int rt__shape_hit(const rt_object *o, const rt_ray *generic,
                              rt_hitinfo hits[RT_MAX_SHAPE_HITS]);

/* All hits of `o` with `ray`, given in o's parent space, in the scratch of
 * `tr` at index *first >= base (the scratch from `base` on is the call's to
 * use): *count hits, increasing t, with `object` the leaf hit and, when
 * `normals` is nonzero, `normal` in the parent space (not normalised); the
 * point is not set, nor the normal without `normals` (a shadow feeler needs
 * only times and leaves).  A boolean object gives at most `limit` hits, the
 * first ones (a leaf all of its few).  *inside tells whether the ray starts
 * inside the solid.  Returns 0 (with tr->status set) when scratch space
 * could not be allocated. */
RT_INTERNAL int rt__object_collect(const rt_object *o, const rt_ray *ray, rt__trace *tr,
                                   size_t base, int normals, size_t limit, size_t *first,
                                   size_t *count, int *inside);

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
