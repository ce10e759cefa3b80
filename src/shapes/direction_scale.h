/* Generic rays whose direction is far from unit length.  An object scaled by
 * an extreme factor (1e-150, 1e150) hands its shape directions of that
 * length; products of their components then underflow or overflow, and the
 * error-free products (fma, Dekker) of the shape routines stop being exact.
 * Scaling the direction by a power of two is exact, and the hit times scale
 * back exactly: r(t) = S + (2^e c)(2^-e t). */
#ifndef RT_SHAPES_DIRECTION_SCALE_H
#define RT_SHAPES_DIRECTION_SCALE_H
#include <math.h>
#include "rt/ray.h"
#include "core/alloc.h"

/* Directions with their largest component within 2^±RT_DIR_EXP_LIMIT are
 * used as they are: squares and products with the origin (|S| < 2^100
 * inside any sensible scene) then stay at least 53 bits above the
 * subnormals and far below overflow. */
#define RT_DIR_EXP_LIMIT 400
/* The same range for |c|², for routines that have it at hand (the
 * sphere's common path): (2^±RT_DIR_EXP_LIMIT)², kept beside it. */
#define RT_DIR_NORM2_MIN 0x1p-800
#define RT_DIR_NORM2_MAX 0x1p800

/* If ray's direction is outside that range (and finite, non-zero), sets
 * *scaled to the ray with its direction scaled into [1, 2) and *e to the
 * exponent to scale its times back with (t = ldexp(t_scaled, *e)), and
 * returns 1; otherwise returns 0. */
static inline int rt__direction_rescale(const rt_ray *ray, rt_ray *scaled, int *e)
{
    const rt_vec3 c = ray->dir;
    double m;
    int x;
    if (!rt_vec3_is_finite(c))
        return 0;                   /* (a NaN would hide the largest component) */
    m = fabs(c.x) > fabs(c.y) ? fabs(c.x) : fabs(c.y);
    m = m > fabs(c.z) ? m : fabs(c.z);
    if (!(m > 0))
        return 0;
    x = ilogb(m);
    if (x >= -RT_DIR_EXP_LIMIT && x <= RT_DIR_EXP_LIMIT)
        return 0;
    *e = -x;
    scaled->start = ray->start;
    scaled->dir = rt_vec3_make(ldexp(c.x, -x), ldexp(c.y, -x), ldexp(c.z, -x));
    return 1;
}
#endif
