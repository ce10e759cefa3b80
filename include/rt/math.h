/*
 * rt/math.h — small value types: 3-vectors, affine 4x4 matrices, colours.
 *
 * All plain structs, passed and returned by value, living on the caller's
 * stack.  The vector helpers are `static inline` so they cost nothing; the
 * matrix helpers that are not trivial (inverse, rotation) are functions.
 *
 * Conventions: points and directions are column vectors, p' = M p.  A matrix
 * is stored row-major, m[row][col]; the translation sits in m[0..2][3].
 * rt handles affine matrices only: the last row is (0 0 0 1).
 */
#ifndef RT_MATH_H
#define RT_MATH_H

#include <math.h>
#include "rt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_vec3 { double x, y, z; } rt_vec3;

/* A linear RGB colour; components are normally in [0,1] but may exceed 1
 * (lights, accumulated radiance) — clamping happens only on image output. */
typedef struct rt_color { double r, g, b; } rt_color;

/* An affine transform, m[row][col], column-vector convention. */
typedef struct rt_mat4 { double m[4][4]; } rt_mat4;

/* ---- vectors ---------------------------------------------------------- */
static inline rt_vec3 rt_vec3_make(double x, double y, double z)
{ rt_vec3 v; v.x = x; v.y = y; v.z = z; return v; }
static inline rt_vec3 rt_vec3_add(rt_vec3 a, rt_vec3 b)
{ return rt_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline rt_vec3 rt_vec3_sub(rt_vec3 a, rt_vec3 b)
{ return rt_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline rt_vec3 rt_vec3_scale(rt_vec3 a, double s)
{ return rt_vec3_make(a.x * s, a.y * s, a.z * s); }
static inline rt_vec3 rt_vec3_neg(rt_vec3 a)
{ return rt_vec3_make(-a.x, -a.y, -a.z); }
/* a + s*b */
static inline rt_vec3 rt_vec3_add_scaled(rt_vec3 a, rt_vec3 b, double s)
{ return rt_vec3_make(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z); }
static inline double rt_vec3_dot(rt_vec3 a, rt_vec3 b)
{ return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline rt_vec3 rt_vec3_cross(rt_vec3 a, rt_vec3 b)
{ return rt_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
                      a.x * b.y - a.y * b.x); }
static inline double rt_vec3_length(rt_vec3 a)
{ return sqrt(rt_vec3_dot(a, a)); }
/* a / |a|.  The zero vector has no direction: the result is then NaN, which
 * every rt function that takes a direction rejects. */
static inline rt_vec3 rt_vec3_normalize(rt_vec3 a)
{ return rt_vec3_scale(a, 1.0 / rt_vec3_length(a)); }
/* 1 when all three components are finite (not NaN, not infinite). */
static inline int rt_vec3_is_finite(rt_vec3 a)
{ return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* ---- colours ----------------------------------------------------------- */
static inline rt_color rt_color_make(double r, double g, double b)
{ rt_color c; c.r = r; c.g = g; c.b = b; return c; }
static inline rt_color rt_color_add(rt_color a, rt_color b)
{ return rt_color_make(a.r + b.r, a.g + b.g, a.b + b.b); }
/* component-wise product (a light's colour filtered by a coefficient) */
static inline rt_color rt_color_mul(rt_color a, rt_color b)
{ return rt_color_make(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline rt_color rt_color_scale(rt_color a, double s)
{ return rt_color_make(a.r * s, a.g * s, a.b * s); }

/* ---- matrices ---------------------------------------------------------- */
RT_API rt_mat4 rt_mat4_identity(void);
/* a * b: applying the result applies b first, then a. */
RT_API rt_mat4 rt_mat4_mul(const rt_mat4 *a, const rt_mat4 *b);
RT_API rt_mat4 rt_mat4_transpose(const rt_mat4 *a);
/* Inverts the affine matrix `a` into `*out`.
 * Returns RT_ERR_INVALID_ARGUMENT for NULL pointers or a last row that is not
 * (0 0 0 1), RT_ERR_NOT_FINITE for NaN/Inf entries, RT_ERR_SINGULAR_MATRIX
 * when the 3x3 part is singular or its condition number ‖A‖∞‖A⁻¹‖∞ exceeds
 * about 7e13 (1/(64 ε)).  Scale alone never makes a matrix singular.
 * `*out` is written only on RT_OK.  `out` may alias `a`. */
RT_API rt_status rt_mat4_inverse(const rt_mat4 *a, rt_mat4 *out);
RT_API rt_mat4 rt_mat4_translate(rt_vec3 offset);
RT_API rt_mat4 rt_mat4_scale(rt_vec3 factors);
/* Rotation by `radians` about `axis` (need not be unit length), right-handed:
 * counter-clockwise when looking down the axis toward the origin.  A zero or
 * non-finite axis gives a matrix of NaNs, which rt_object_set_transform
 * refuses. */
RT_API rt_mat4 rt_mat4_rotate(rt_vec3 axis, double radians);

/* M p, for a point (w = 1). */
static inline rt_vec3 rt_mat4_transform_point(const rt_mat4 *a, rt_vec3 p)
{
    return rt_vec3_make(
        a->m[0][0] * p.x + a->m[0][1] * p.y + a->m[0][2] * p.z + a->m[0][3],
        a->m[1][0] * p.x + a->m[1][1] * p.y + a->m[1][2] * p.z + a->m[1][3],
        a->m[2][0] * p.x + a->m[2][1] * p.y + a->m[2][2] * p.z + a->m[2][3]);
}
/* M d, for a direction (w = 0: translation ignored). */
static inline rt_vec3 rt_mat4_transform_dir(const rt_mat4 *a, rt_vec3 d)
{
    return rt_vec3_make(
        a->m[0][0] * d.x + a->m[0][1] * d.y + a->m[0][2] * d.z,
        a->m[1][0] * d.x + a->m[1][1] * d.y + a->m[1][2] * d.z,
        a->m[2][0] * d.x + a->m[2][1] * d.y + a->m[2][2] * d.z);
}
/* Mᵀ d: with M = the inverse CTM this maps a generic normal to a world
 * normal (M⁻ᵀ m') without forming the transpose. */
static inline rt_vec3 rt_mat4_transform_transposed(const rt_mat4 *a, rt_vec3 d)
{
    return rt_vec3_make(
        a->m[0][0] * d.x + a->m[1][0] * d.y + a->m[2][0] * d.z,
        a->m[0][1] * d.x + a->m[1][1] * d.y + a->m[2][1] * d.z,
        a->m[0][2] * d.x + a->m[1][2] * d.y + a->m[2][2] * d.z);
}

#ifdef __cplusplus
}
#endif
#endif /* RT_MATH_H */
