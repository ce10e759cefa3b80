/* Mirror and Snell directions, Schlick's Fresnel term, and the media a ray
 * travels through. */
#ifndef RT_SHADING_OPTICS_H
#define RT_SHADING_OPTICS_H
#include "rt/math.h"
#include "core/alloc.h"

/* Where a ray of the ray tree is: its depth (1 = primary), its weight (the
 * largest channel of the product of coefficients that led to it), and the
 * media around it.  Media are tracked two deep: the index of the medium the
 * ray is in and of the one outside that, enough for glass in air and for an
 * object inside a transparent one with air around both. */
typedef struct rt__path {
    int depth;
    double weight;
    double ior_here;
    double ior_outside;
} rt__path;

RT_INTERNAL void rt__path_init(rt__path *p);
/* The indices on both sides of a surface of index `ior` crossed by a ray of
 * path p: from n1 into n2. */
RT_INTERNAL void rt__path_media(const rt__path *p, int entering, double ior,
                                double *n1, double *n2);
/* The media of the refracted ray after crossing. */
RT_INTERNAL void rt__path_cross(const rt__path *p, int entering, double ior, rt__path *next);

/* d − 2 (d·m) m, for unit d and m. */
RT_INTERNAL rt_vec3 rt__reflect(rt_vec3 d, rt_vec3 m);
/* Snell's law for unit d and unit m facing against d, eta = n1/n2: writes the
 * unit refracted direction and returns 1, or returns 0 on total internal
 * reflection (*t untouched). */
RT_INTERNAL int rt__refract(rt_vec3 d, rt_vec3 m, double eta, rt_vec3 *t);
/* Schlick's approximation of the Fresnel reflectance between media n1 and
 * n2, with cos_i and cos_t the cosines of the incident and refracted angles
 * (it uses the larger angle, as the exact Fresnel terms are symmetric). */
RT_INTERNAL double rt__schlick(double n1, double n2, double cos_i, double cos_t);
#endif
