/* Materials: defaults, validation and the McReynolds–Blythe table. */
#include <string.h>
#include "rt/material.h"
#include "shading/material.h"

void rt_material_init(rt_material *m)
{
    if (m == NULL)
        return;
    m->ambient = rt_color_make(0.1, 0.1, 0.1);
    m->diffuse = rt_color_make(0.7, 0.7, 0.7);
    m->specular = rt_color_make(0, 0, 0);
    m->emissive = rt_color_make(0, 0, 0);
    m->shininess = 1;
    m->reflectivity = rt_color_make(0, 0, 0);
    m->transparency = rt_color_make(0, 0, 0);
    m->ior = 1;
    m->fresnel = 0;
}

static int color_ok(rt_color c, rt_status *st)
{
    if (!isfinite(c.r) || !isfinite(c.g) || !isfinite(c.b)) {
        *st = RT_ERR_NOT_FINITE;
        return 0;
    }
    if (c.r < 0 || c.g < 0 || c.b < 0) {
        *st = RT_ERR_INVALID_ARGUMENT;
        return 0;
    }
    return 1;
}

rt_status rt_material_validate(const rt_material *m)
{
    rt_status st = RT_OK;
    if (m == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!color_ok(m->ambient, &st) || !color_ok(m->diffuse, &st) ||
        !color_ok(m->specular, &st) || !color_ok(m->emissive, &st) ||
        !color_ok(m->reflectivity, &st) || !color_ok(m->transparency, &st))
        return st;
    if (!isfinite(m->ior))
        return RT_ERR_NOT_FINITE;
    if (!(m->ior > 0))
        return RT_ERR_INVALID_ARGUMENT;
    if (!isfinite(m->shininess))
        return RT_ERR_NOT_FINITE;
    if (m->shininess < 0)
        return RT_ERR_INVALID_ARGUMENT;
    return RT_OK;
}

/* McReynolds & Blythe, SIGGRAPH '99 course "Advanced Graphics Programming
 * Techniques Using OpenGL", table of material properties (ambient, diffuse,
 * specular RGB and the specular exponent, the table's "shininess" ×128). */
static const struct {
    const char *name;
    double a[3], d[3], s[3];
    double exponent;
} table[] = {
    {"brass", {0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
     {0.992157, 0.941176, 0.807843}, 27.8974},
    {"bronze", {0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144},
     {0.393548, 0.271906, 0.166721}, 25.6},
    {"polished bronze", {0.25, 0.148, 0.06475}, {0.4, 0.2368, 0.1036},
     {0.774597, 0.458561, 0.200621}, 76.8},
    {"chrome", {0.25, 0.25, 0.25}, {0.4, 0.4, 0.4},
     {0.774597, 0.774597, 0.774597}, 76.8},
    {"copper", {0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828},
     {0.256777, 0.137622, 0.086014}, 12.8},
    {"polished copper", {0.2295, 0.08825, 0.0275}, {0.5508, 0.2118, 0.066},
     {0.580594, 0.223257, 0.0695701}, 51.2},
    {"gold", {0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648},
     {0.628281, 0.555802, 0.366065}, 51.2},
    {"polished gold", {0.24725, 0.2245, 0.0645}, {0.34615, 0.3143, 0.0903},
     {0.797357, 0.723991, 0.208006}, 83.2},
    {"pewter", {0.105882, 0.058824, 0.113725}, {0.427451, 0.470588, 0.541176},
     {0.333333, 0.333333, 0.521569}, 9.84615},
    {"silver", {0.19225, 0.19225, 0.19225}, {0.50754, 0.50754, 0.50754},
     {0.508273, 0.508273, 0.508273}, 51.2},
    {"polished silver", {0.23125, 0.23125, 0.23125}, {0.2775, 0.2775, 0.2775},
     {0.773911, 0.773911, 0.773911}, 89.6},
    {"emerald", {0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568},
     {0.633, 0.727811, 0.633}, 76.8},
    {"jade", {0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63},
     {0.316228, 0.316228, 0.316228}, 12.8},
    {"obsidian", {0.05375, 0.05, 0.06625}, {0.18275, 0.17, 0.22525},
     {0.332741, 0.328634, 0.346435}, 38.4},
    {"pearl", {0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829},
     {0.296648, 0.296648, 0.296648}, 11.264},
    {"ruby", {0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136},
     {0.727811, 0.626959, 0.626959}, 76.8},
    {"turquoise", {0.1, 0.18725, 0.1745}, {0.396, 0.74151, 0.69102},
     {0.297254, 0.30829, 0.306678}, 12.8},
    {"black plastic", {0.0, 0.0, 0.0}, {0.01, 0.01, 0.01},
     {0.50, 0.50, 0.50}, 32.0},
    {"black rubber", {0.02, 0.02, 0.02}, {0.01, 0.01, 0.01},
     {0.4, 0.4, 0.4}, 10.0},
};

#define TABLE_SIZE (sizeof table / sizeof table[0])

rt_status rt_material_lookup(const char *name, rt_material *out)
{
    size_t i;
    if (name == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    for (i = 0; i < TABLE_SIZE; i++) {
        if (strcmp(name, table[i].name) == 0) {
            rt_material m;
            rt_material_init(&m);
            m.ambient = rt_color_make((table[i].a[0]), (table[i].a[1]), (table[i].a[2]));
            m.diffuse = rt_color_make((table[i].d[0]), (table[i].d[1]), (table[i].d[2]));
            m.specular = rt_color_make((table[i].s[0]), (table[i].s[1]), (table[i].s[2]));
            m.shininess = (table[i].exponent);
            *out = m;
            return RT_OK;
        }
    }
    return RT_ERR_NOT_FOUND;
}

size_t rt_material_count(void) { return TABLE_SIZE; }

const char *rt_material_name(size_t index)
{
    return index < TABLE_SIZE ? table[index].name : NULL;
}

double rt__specular_floor(const rt_material *m)
{
    if (!(m->specular.r > 0 || m->specular.g > 0 || m->specular.b > 0))
        return 2;
    if (!(m->shininess > 0))
        return 0;
    return pow(RT_SPECULAR_NEGLIGIBLE, 1.0 / m->shininess);
}
