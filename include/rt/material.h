/*
 * rt/material.h — surface coefficients for rt_shade, and the built-in table
 * of McReynolds & Blythe's real materials.
 */
#ifndef RT_MATERIAL_H
#define RT_MATERIAL_H

#include <stddef.h>
#include "rt/math.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Per R, G, B channel coefficients of the Phong/Blinn model used by rt_shade:
 *   colour = emissive + ambient_light * ambient
 *          + Σ lights not in shadow: I * (diffuse * max(0, m·s)
 *                                           + specular * max(0, m·h)^shininess)
 *          + reflectivity * (colour seen along the mirror ray)
 *          + transparency * (colour seen along the refracted ray)
 * With `fresnel` set, the transparent part is split by Schlick's
 * approximation R(θ) of the Fresnel reflectance: the mirror ray gets
 * reflectivity + transparency·R(θ) and the refracted ray transparency·(1−R(θ)).
 * Total internal reflection sends the refracted weight to the mirror ray.
 *
 * Plain data: copy it, keep it on the stack.  Initialise with
 * rt_material_init() (or rt_material_lookup()) so that fields added in later
 * versions get their defaults.
 */
typedef struct rt_material {
    rt_color ambient;      /* ka                                          */
    rt_color diffuse;      /* kd                                          */
    rt_color specular;     /* ks                                          */
    rt_color emissive;     /* light the surface gives off itself          */
    double shininess;      /* the specular exponent f, >= 0               */
    rt_color reflectivity; /* kr: weight of the mirror ray, default 0     */
    rt_color transparency; /* kt: weight of the refracted ray, default 0;
                              also what a shadow feeler keeps at each
                              crossing of this surface                    */
    double ior;            /* index of refraction of the inside, > 0,
                              default 1 (the medium outside everything is 1) */
    int fresnel;           /* nonzero: Schlick weighting, see above        */
} rt_material;

/* A plain matte grey: ambient 0.1, diffuse 0.7, no specular, no emission,
 * opaque, not reflective, ior 1, no Fresnel weighting. */
RT_API void rt_material_init(rt_material *m);

/* Checks that every coefficient is finite and >= 0 and the ior > 0
 * (RT_ERR_NOT_FINITE, RT_ERR_INVALID_ARGUMENT otherwise). */
RT_API rt_status rt_material_validate(const rt_material *m);

/*
 * The table of McReynolds & Blythe, "Advanced Graphics Programming Techniques
 * Using OpenGL" (SIGGRAPH '99 course notes, §"Lighting": material
 * coefficients), the source Hill & Kelley's ch. 8 table reproduces:
 * "brass", "bronze", "polished bronze", "chrome", "copper",
 * "polished copper", "gold", "polished gold", "pewter", "silver",
 * "polished silver", "emerald", "jade", "obsidian", "pearl", "ruby",
 * "turquoise", "black plastic", "black rubber".
 * Names are matched exactly, lower case, words separated by one space.
 * The table's alpha column is not used (rt has no transparency here).
 */

/* Copies the named material into *out.  RT_ERR_NOT_FOUND for an unknown name
 * (out unchanged), RT_ERR_INVALID_ARGUMENT for NULL. */
RT_API rt_status rt_material_lookup(const char *name, rt_material *out);
/* Number of entries in the table. */
RT_API size_t rt_material_count(void);
/* The name of entry `index` (a static string, do not free), or NULL when
 * index >= rt_material_count(). */
RT_API const char *rt_material_name(size_t index);

#ifdef __cplusplus
}
#endif
#endif /* RT_MATERIAL_H */
