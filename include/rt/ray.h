/*
 * rt/ray.h — the ray r(t) = S + c t.
 */
#ifndef RT_RAY_H
#define RT_RAY_H

#include "rt/math.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A ray r(t) = start + dir * t.  `dir` need not be unit length and rt never
 * renormalises it: an object's hit routine inverse-transforms the world ray
 * into a generic ray with the *same* parameter t, so a hit time found on the
 * generic shape is the hit time on the world ray. */
typedef struct rt_ray {
    rt_vec3 start; /* S */
    rt_vec3 dir;   /* c */
} rt_ray;

static inline rt_ray rt_ray_make(rt_vec3 start, rt_vec3 dir)
{ rt_ray r; r.start = start; r.dir = dir; return r; }
/* r(t) */
static inline rt_vec3 rt_ray_at(const rt_ray *r, double t)
{ return rt_vec3_add_scaled(r->start, r->dir, t); }

#ifdef __cplusplus
}
#endif
#endif /* RT_RAY_H */
