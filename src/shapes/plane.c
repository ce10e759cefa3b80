/* The generic plane z = 0 and its two bounded pieces: the square
 * |x|, |y| <= 1 and the unit disk x² + y² <= 1. */
#include "rt/shapes.h"
#include <float.h>
#include "shapes/plane.h"
#include "core/vector.h"

/* Which part of the plane z = 0 a routine keeps. */
enum plane_part { PART_PLANE, PART_SQUARE, PART_DISK };

/* The time from rt__plane_time.  The hit point has z set to exactly 0; the
 * square/disk test is made on that point (boundary included), so a
 * reported point always satisfies it. */
static int plane_part_hit(enum plane_part part, const rt_ray *ray,
                          rt_hitinfo hits[RT_PLANE_MAX_HITS])
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double t;
    rt_vec3 p;

    if (!rt__plane_time(ray, &t))
        return 0;
    p = rt_vec3_make(S.x + c.x * t, S.y + c.y * t, 0.0);
    if (part == PART_SQUARE && !(fabs(p.x) <= 1 && fabs(p.y) <= 1))
        return 0;
    if (part == PART_DISK && !(p.x * p.x + p.y * p.y <= 1))
        return 0;
    hits[0].t = t;
    hits[0].is_entering = c.z < 0;     /* coming down from z > 0 */
    hits[0].surface = 0;
    hits[0].object = NULL;
    hits[0].point = p;
    hits[0].normal = rt_vec3_make(0, 0, 1);
    return 1;
}

int rt_plane_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS])
{
    return plane_part_hit(PART_PLANE, ray, hits);
}

int rt_square_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS])
{
    return plane_part_hit(PART_SQUARE, ray, hits);
}

int rt_disk_hit(const rt_ray *ray, rt_hitinfo hits[RT_PLANE_MAX_HITS])
{
    return plane_part_hit(PART_DISK, ray, hits);
}

RT_VECTOR_CLONES void rt__plane_times(int n, const double *const s[3], const double *const c[3],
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
