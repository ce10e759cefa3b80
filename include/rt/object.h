/*
 * rt/object.h — an object: a generic shape, a material and a CTM.
 *
 * The CTM (current transformation matrix) M places the generic shape in the
 * world.  Setting it computes and caches M⁻¹ once.  To hit the object, the
 * world ray is transformed by M⁻¹ into a generic ray (direction not
 * renormalised), the generic shape's hit routine runs, and because the hit
 * time t is the same on both rays the world hit point is the world ray at t;
 * the world normal is M⁻ᵀ m' (m' the generic normal), normalised.
 *
 * Ownership: rt_object_create_* give the caller a new object.  The caller
 * either destroys it with rt_object_destroy() or hands it over to a scene
 * (rt_scene_add_object), which then owns it and destroys it with itself.
 * An object belongs to at most one scene.
 *
 * Thread safety: an object may be read (hit) from many threads at once.  Once
 * its scene is committed the object is frozen: the setters return
 * RT_ERR_SCENE_COMMITTED.
 */
#ifndef RT_OBJECT_H
#define RT_OBJECT_H

#include "rt/shapes.h"
#include "rt/material.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_object rt_object;

/* Create an object of the named generic shape with the identity CTM and the
 * rt_material_init() material.  On RT_OK, *out is a new object owned by the
 * caller; on failure *out is left unchanged.  Errors: RT_ERR_INVALID_ARGUMENT
 * (NULL out, parameter out of range), RT_ERR_OUT_OF_MEMORY. */
RT_API rt_status rt_object_create_sphere(rt_object **out);
RT_API rt_status rt_object_create_cube(rt_object **out);
RT_API rt_status rt_object_create_plane(rt_object **out);
RT_API rt_status rt_object_create_square(rt_object **out);
RT_API rt_status rt_object_create_disk(rt_object **out);
/* 0 <= s <= 1 (s = 1 cylinder, s = 0 cone); flags: RT_CYL_OPEN_BASE |
 * RT_CYL_OPEN_CAP or 0 (see rt/shapes.h). */
RT_API rt_status rt_object_create_tapered_cylinder(double s, unsigned flags,
                                                   rt_object **out);
/* 0 < r < 1: the minor (tube) radius of the generic torus. */
RT_API rt_status rt_object_create_torus(double r, rt_object **out);

/* Destroys an object the caller owns.  NULL is a no-op.  An object owned by a
 * scene is destroyed with the scene; passing one here does nothing. */
RT_API void rt_object_destroy(rt_object *obj);

/* The object's shape. */
RT_API rt_shape_kind rt_object_shape(const rt_object *obj);

/* Sets the CTM and caches its inverse.  A CTM that is only a translation
 * and a uniform scale is stored as such (4 numbers, and a cheaper ray
 * transform); any other takes a 256-byte block for the matrix and its
 * inverse.  Refused, with the object unchanged: RT_ERR_INVALID_ARGUMENT
 * (NULL, or a last row other than 0 0 0 1), RT_ERR_NOT_FINITE,
 * RT_ERR_SINGULAR_MATRIX, RT_ERR_SCENE_COMMITTED, RT_ERR_OUT_OF_MEMORY. */
RT_API rt_status rt_object_set_transform(rt_object *obj, const rt_mat4 *ctm);
/* Copies the CTM / its cached inverse into *out.  Every entry equals the one
 * set (and rt_mat4_inverse's), though for a translation + uniform scale a
 * zero entry may come back as +0 where −0 was given. */
RT_API rt_status rt_object_get_transform(const rt_object *obj, rt_mat4 *out);
RT_API rt_status rt_object_get_inverse_transform(const rt_object *obj, rt_mat4 *out);

/* Copies *material into the object (the caller keeps its own copy).  On a
 * boolean object it becomes the material of every object in it.  Objects
 * with equal materials share one copy once their scene is committed.
 * Refused, object unchanged: RT_ERR_INVALID_ARGUMENT, RT_ERR_NOT_FINITE
 * (see rt_material_validate), RT_ERR_SCENE_COMMITTED, RT_ERR_OUT_OF_MEMORY. */
RT_API rt_status rt_object_set_material(rt_object *obj, const rt_material *material);
RT_API rt_status rt_object_get_material(const rt_object *obj, rt_material *out);

/* Whether the object blocks shadow feelers (default 1).  An object that
 * casts no shadow is still seen, reflected and refracted (POV-Ray's
 * no_shadow).  RT_ERR_INVALID_ARGUMENT, RT_ERR_SCENE_COMMITTED. */
RT_API rt_status rt_object_set_casts_shadow(rt_object *obj, int casts_shadow);

/* World-space axis-aligned bounds: the generic box through the CTM.  Planes
 * are unbounded (infinite components). */
RT_API rt_status rt_object_bounds(const rt_object *obj, rt_box *out);

/*
 * All hits of the world ray with the object, at t > 0, in increasing order,
 * written into `list` (which is overwritten and grows as needed): world hit
 * points, unit outward world normals, `object` = obj.
 * Errors: RT_ERR_INVALID_ARGUMENT (NULL), RT_ERR_OUT_OF_MEMORY (list left
 * empty).  A ray with NaN/Inf components or a zero direction gives RT_OK and
 * no hits.  Thread-safe for distinct lists.
 */
RT_API rt_status rt_object_hit(const rt_object *obj, const rt_ray *ray,
                               rt_intersection *list);

#ifdef __cplusplus
}
#endif
#endif /* RT_OBJECT_H */
