/*
 * rt/shapes.h — the generic shapes and their hit routines.
 *
 * A generic shape sits at a fixed place in its own coordinates; an rt_object
 * moves it into the world with a CTM.  Each hit routine takes a *generic*
 * ray r(t) = S + c t (c of any non-zero length: after an inverse transform it
 * is never unit length) and reports every hit at a positive time t > 0, in
 * increasing order, each with: t, is_entering, surface id, the generic hit
 * point S + c t and the generic outward normal (not normalised).  `object`
 * is set to NULL.  The routine returns the number of hits written.
 *
 * A ray that only touches a surface (tangent) may be reported as an entering
 * hit followed by an exiting hit at the same time, or not at all; a ray that
 * crosses a surface is always reported.  Rays with a zero, NaN or infinite
 * start or direction give 0 hits and raise no floating-point exception
 * beyond the inexact/invalid flags NaN arithmetic sets.
 *
 * Hit points on flat faces (disks, cube faces, plane/square/disk) are snapped
 * exactly onto the face: e.g. a cube hit on the +x face has point.x == 1.
 *
 * These routines are a stable part of the API: use them to test shapes or to
 * build your own objects.  They allocate nothing and are thread-safe.
 * The conventions are drawn in docs/shapes.md.
 */
#ifndef RT_SHAPES_H
#define RT_SHAPES_H

#include "rt/hit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The kinds of shape an rt_object can have. */
typedef enum rt_shape_kind {
    RT_SHAPE_SPHERE = 0,
    RT_SHAPE_TAPERED_CYLINDER,
    RT_SHAPE_CUBE,
    RT_SHAPE_PLANE,
    RT_SHAPE_SQUARE,
    RT_SHAPE_DISK,
    RT_SHAPE_TORUS,
    RT_SHAPE_BOOLEAN
} rt_shape_kind;

/* Most hits any single (non-boolean) generic shape can report. */
#define RT_MAX_SHAPE_HITS 4

/* An axis-aligned box lo..hi. */
typedef struct rt_box { rt_vec3 lo, hi; } rt_box;

/* ---- unit sphere: x² + y² + z² = 1 ----------------------------------------
 * Up to 2 hits; surface 0; normal = the hit point. */
#define RT_SPHERE_MAX_HITS 2
RT_API int rt_sphere_hit(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS]);

/* ---- tapered cylinder (Hill & Kelley) ---------------------------------------
 * Side x² + y² = (1 + (s − 1) z)² for 0 <= z <= 1; base disk z = 0, radius 1;
 * cap disk z = 1, radius s.  s = 1: the plain cylinder; s = 0: the cone (no
 * cap).  0 <= s <= 1.  Surfaces: RT_CYL_SIDE, RT_CYL_BASE, RT_CYL_CAP.
 * `flags` may contain RT_CYL_OPEN_BASE and/or RT_CYL_OPEN_CAP to leave that
 * disk out (an open tube: then a ray may enter through the side and leave
 * through the open end without a second hit).  Up to 2 hits.
 * is_entering is 1 exactly when c·n < 0 (for the closed solid this is the
 * usual inside/outside rule; for open tubes it says which side is hit).
 * For the cone (s = 0) a hit at the apex is a side hit with normal +z.
 * s outside [0,1] or NaN gives 0 hits. */
enum { RT_CYL_SIDE = 0, RT_CYL_BASE = 1, RT_CYL_CAP = 2 };
#define RT_CYL_OPEN_BASE 1u
#define RT_CYL_OPEN_CAP  2u
#define RT_TAPERED_CYLINDER_MAX_HITS 2
RT_API int rt_tapered_cylinder_hit(double s, unsigned flags, const rt_ray *ray,
                                   rt_hitinfo hits[RT_TAPERED_CYLINDER_MAX_HITS]);

/* ---- cube [-1,1]³ -------------------------------------------------------------
 * Up to 2 hits.  Surfaces 0..5: +x, -x, +y, -y, +z, -z (RT_CUBE_*).  A ray
 * through an edge or corner reports one of the faces that meet there. */
enum { RT_CUBE_POS_X = 0, RT_CUBE_NEG_X, RT_CUBE_POS_Y, RT_CUBE_NEG_Y,
       RT_CUBE_POS_Z, RT_CUBE_NEG_Z };
#define RT_CUBE_MAX_HITS 2
RT_API int rt_cube_hit(const rt_ray *ray, rt_hitinfo hits[RT_CUBE_MAX_HITS]);

/* ---- plane z = 0, square |x|,|y| <= 1 in z = 0, disk x² + y² <= 1 in z = 0 ---
 * One hit at most; normal +z; is_entering = 1 when the ray comes from z > 0
 * (the plane bounds the half-space z <= 0).  A ray lying in the plane gives
 * no hit.  Surface 0. */
#define RT_PLANE_MAX_HITS 1
RT_API int rt_plane_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS]);
RT_API int rt_square_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS]);
RT_API int rt_disk_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS]);

/* ---- torus ------------------------------------------------------------------
 * Axis z, major radius 1, minor (tube) radius r, 0 < r < 1:
 * (x² + y² + z² + 1 − r²)² = 4 (x² + y²).  Up to 4 hits; surface 0.
 * r outside (0,1) or NaN gives 0 hits. */
#define RT_TORUS_MAX_HITS 4
RT_API int rt_torus_hit(double r, const rt_ray *ray,
                        rt_hitinfo hits[RT_TORUS_MAX_HITS]);

#ifdef __cplusplus
}
#endif
#endif /* RT_SHAPES_H */
