/* The sphere's roots without the hit records, for the closest-hit path. */
#ifndef RT_SHAPES_SPHERE_H
#define RT_SHAPES_SPHERE_H
#include "rt/ray.h"
#include "core/alloc.h"
/* The two roots t0 <= t1 of |S + c t|² = 1, or 0 when the ray misses (or is
 * degenerate).  The numerics of rt_sphere_hit. */
RT_INTERNAL int rt__sphere_roots(const rt_ray *ray, double *t0, double *t1);
#endif
