/* The plane's numerics for the closest-hit path (no hit records). */
#ifndef RT_SHAPES_PLANE_H
#define RT_SHAPES_PLANE_H
#include <float.h>
#include <math.h>
#include "rt/ray.h"
#include "core/alloc.h"

/* When the generic ray S + c·t meets z = 0: t = −Sz / cz, one correctly
 * rounded division, exact to half an ulp for any |c| and any far origin.
 * A ray parallel to the plane (cz = 0, in it or not), starting on it
 * (t = 0), or not finite gives no hit (0); no tolerance is used.  The
 * verdict and time of rt_plane_hit and its square and disk. */
static inline int rt__plane_time(const rt_ray *g, double *t)
{
    const rt_vec3 S = g->start, c = g->dir;
    double u;
    if (!rt_vec3_is_finite(S) || !rt_vec3_is_finite(c) || c.z == 0)
        return 0;
    u = -S.z / c.z;
    if (!(u > 0) || !isfinite(u))
        return 0;
    *t = u;
    return 1;
}

/* rt__plane_time for n generic rays given by components (x, y, z of start
 * and direction: s[0..2][i], c[0..2][i]): t[i] = the time, or NaN for no
 * hit.  The same operations and verdicts, as selects the compiler can
 * vectorize (src/core/vector.h); a lane without a hit divides 0 by 1, so
 * for finite rays no floating-point flag is raised that rt__plane_time
 * would not raise (for a NaN component the vector compares may raise
 * "invalid"). */
RT_INTERNAL void rt__plane_times(int n, const double *const s[3], const double *const c[3],
                                 double *t);
#endif
