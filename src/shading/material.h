/* Internal helpers of the material model. */
#ifndef RT_SHADING_MATERIAL_H
#define RT_SHADING_MATERIAL_H
#include "rt/material.h"
#include "core/alloc.h"

/*
 * The Blinn–Phong term ks·(m·h)^f is skipped (pow is the costliest call of
 * shading) when it is below RT_SPECULAR_NEGLIGIBLE = 2^-40 of ks: too small
 * to change a float pixel of any visible brightness (a float keeps 24 bits).
 * Returns the m·h below which that holds: (2^-40)^(1/f); 2 (never) for a
 * material without specular, 0 (always compute) for f = 0.
 */
#define RT_SPECULAR_NEGLIGIBLE 0x1p-40
RT_INTERNAL double rt__specular_floor(const rt_material *m);
#endif
