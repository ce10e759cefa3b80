/* The plane's numerics for the closest-hit path (no hit records). */
#ifndef RT_SHAPES_PLANE_H
#define RT_SHAPES_PLANE_H
#include <float.h>
#include <math.h>
#include "rt/ray.h"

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
 * vectorize (its caller is built for vectors, src/core/vector.h); a lane without a hit divides 0 by 1, so
 * for finite rays no floating-point flag is raised that rt__plane_time
 * would not raise (for a NaN component the vector compares may raise
 * "invalid"). */
static inline void rt__plane_times(int n, const double *const s[3], const double *const c[3],
                                   double *t)
{
    int i;
    for (i = 0; i < n; i++) {
        /* isfinite(x) is |x| <= DBL_MAX */
        double m = fabs(s[0][i]), u, num, den;
        m = fabs(s[1][i]) > m ? fabs(s[1][i]) : m;
        m = fabs(s[2][i]) > m ? fabs(s[2][i]) : m;
        m = fabs(c[0][i]) > m ? fabs(c[0][i]) : m;
        m = fabs(c[1][i]) > m ? fabs(c[1][i]) : m;
        m = fabs(c[2][i]) > m ? fabs(c[2][i]) : m;
        m = s[0][i] == s[0][i] ? m : INFINITY;      /* NaN: not finite */
        m = s[1][i] == s[1][i] ? m : INFINITY;
        m = s[2][i] == s[2][i] ? m : INFINITY;
        m = c[0][i] == c[0][i] ? m : INFINITY;
        m = c[1][i] == c[1][i] ? m : INFINITY;
        m = c[2][i] == c[2][i] ? m : INFINITY;
        den = c[2][i] != 0 ? c[2][i] : 1.0;
        den = m <= DBL_MAX ? den : 1.0;
        num = c[2][i] != 0 ? -s[2][i] : 0.0;
        num = m <= DBL_MAX ? num : 0.0;
        u = num / den;
        u = u > 0 ? u : NAN;
        u = fabs(u) <= DBL_MAX ? u : NAN;
        t[i] = u;
    }
}

/* rt__plane_times for rays whose every component is known to be finite:
 * only the z components are read (sz[i], cz[i]).  With finite input the
 * verdicts and times are rt__plane_time's: the same division where cz != 0,
 * and no hit where cz = 0.  t must not overlap sz or cz. */
static inline void rt__plane_times_finite(int n, const double *sz, const double *cz,
                                          double *t)
{
    int i;
    /* three loops: in one, gcc 12 sinks the division into a select's arm
     * and gives up vectorizing (for finite sz, dividing by 1 raises no flag) */
    for (i = 0; i < n; i++)
        t[i] = cz[i] != 0 ? cz[i] : 1.0;
    for (i = 0; i < n; i++)
        t[i] = -sz[i] / t[i];
    for (i = 0; i < n; i++) {
        double u = cz[i] != 0 ? t[i] : NAN;
        u = u > 0 ? u : NAN;
        t[i] = fabs(u) <= DBL_MAX ? u : NAN;
    }
}
#endif
