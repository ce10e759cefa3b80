/*
 * rt/hit.h — hit records: one hit (rt_hitinfo) and the list of all hits of
 * a ray with an object (rt_intersection).
 */
#ifndef RT_HIT_H
#define RT_HIT_H

#include <stddef.h>
#include "rt/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

struct rt_object;

/* One place where a ray crosses (or touches) a surface. */
typedef struct rt_hitinfo {
    double t;            /* hit time: the point is ray.start + ray.dir * t   */
    int is_entering;     /* 1 if the ray enters the solid here, 0 if it exits */
    int surface;         /* which face of the shape, see rt/shapes.h          */
    const struct rt_object *object; /* the object hit; NULL from a generic hit
                                       routine (no object involved)          */
    rt_vec3 point;       /* hit point (generic or world coordinates, per call) */
    rt_vec3 normal;      /* outward normal at the point. Generic routines give
                            the generic normal, not necessarily unit length;
                            world hits give a unit normal                     */
} rt_hitinfo;

/*
 * All hits of a ray with an object, at positive times, in increasing order
 * of t.  The list has no fixed capacity (boolean objects can have any number
 * of hits): it grows on the heap as needed.
 *
 * Ownership: the caller owns the struct; call rt_intersection_init() before
 * first use and rt_intersection_release() when done.  The same list may be
 * reused for many queries (each query overwrites it) and only ever grows.
 */
typedef struct rt_intersection {
    rt_hitinfo *hits;    /* hits[0 .. count-1]; owned by the list            */
    size_t count;
    size_t capacity;
} rt_intersection;

/* Makes an empty list.  Allocates nothing. */
RT_API void rt_intersection_init(rt_intersection *list);
/* Frees the list's storage and leaves it empty (re-usable).  NULL is a no-op. */
RT_API void rt_intersection_release(rt_intersection *list);

#ifdef __cplusplus
}
#endif
#endif /* RT_HIT_H */
