/* The sphere's roots without the hit records, for the closest-hit path. */
#ifndef RT_SHAPES_SPHERE_H
#define RT_SHAPES_SPHERE_H
#include "rt/ray.h"
#include "core/alloc.h"
/* The two roots t0 <= t1 of |S + c t|² = 1, or 0 when the ray misses (or is
 * degenerate).  The numerics of rt_sphere_hit. */
RT_INTERNAL int rt__sphere_roots(const rt_ray *ray, double *t0, double *t1);

/* For n rays given as arrays (start o[axis][i], direction d[axis][i]) and a
 * sphere placed by a similarity (generic ray ((o − t)·k, d·k), formed as
 * rt__object_generic_ray forms it): test[i] = 0 for every ray that
 * rt__sphere_roots surely reports as a miss, found by the very operations of
 * its common path, so the verdict is the same bit for bit; test[i] = 1
 * for the others.  A loop the compiler vectorizes (src/core/vector.h): the
 * packet leaf's filter. */
RT_INTERNAL void rt__sphere_sure_misses(int n, const double *const o[3],
                                        const double *const d[3], const double t[3],
                                        double k, double *test);
#endif
