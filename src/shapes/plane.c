/* The generic plane z = 0 and its two bounded pieces: the square
 * |x|, |y| <= 1 and the unit disk x² + y² <= 1. */
#include "rt/shapes.h"
#include "shapes/plane.h"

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
