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
 * Plain data: copy it, keep it on the stack.  Initialise with
 * rt_material_init() (or rt_material_lookup()) so that fields added in later
 * versions get their defaults.
 */
typedef struct rt_material {
    rt_color ambient;    /* ka                                            */
    rt_color diffuse;    /* kd                                            */
    rt_color specular;   /* ks                                            */
    rt_color emissive;   /* light the surface gives off itself            */
    double shininess;    /* the specular exponent f, >= 0                 */
} rt_material;

/* A plain matte grey: ambient 0.1, diffuse 0.7, no specular, no emission. */
RT_API void rt_material_init(rt_material *m);

/* Checks that every coefficient is finite and >= 0 (RT_ERR_NOT_FINITE,
 * RT_ERR_INVALID_ARGUMENT otherwise). */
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
