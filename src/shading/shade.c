/* rt_shade: the Phong/Blinn model with shadow feelers (Hill & Kelley's shade()). */
#include "rt/shade.h"
#include "scene/scene.h"
#include "shading/spawn.h"
#include "shading/shade.h"

/* The local illumination at a world hit seen along `ray`. */
static rt_color shade_hit(const rt_scene *s, const rt_ray *ray, const rt_hitinfo *hit)
{
    const rt_material *mat = &hit->object->material;
    rt_color c = rt_color_add(mat->emissive, rt_color_mul(s->ambient, mat->ambient));
    rt_vec3 v = rt_vec3_normalize(rt_vec3_neg(ray->dir));
    rt_hitinfo h = *hit;
    size_t i;

    /* Shade the side the viewer sees (the inside of an open tube, the
     * underside of a plane): turn the normal toward v. */
    if (rt_vec3_dot(h.normal, v) < 0)
        h.normal = rt_vec3_neg(h.normal);

    for (i = 0; i < s->light_count; i++) {
        const rt_light *L = &s->lights[i];
        rt_vec3 to_light = rt_vec3_sub(L->position, h.point);
        rt_vec3 sdir = rt_vec3_normalize(to_light);
        double lambert = rt_vec3_dot(h.normal, sdir), phong;
        rt_ray feeler;
        rt_color term;
        if (!(lambert > 0))
            continue;            /* light behind the surface: no diffuse, no specular */
        feeler.start = rt__spawn_origin(ray, &h, to_light);
        feeler.dir = rt_vec3_sub(L->position, feeler.start);
        if (rt__scene_occluded(s, &feeler))
            continue;
        term = rt_color_scale(mat->diffuse, lambert);
        phong = rt_vec3_dot(h.normal, rt_vec3_normalize(rt_vec3_add(sdir, v)));
        if (phong > 0)
            term = rt_color_add(term, rt_color_scale(mat->specular, pow(phong, mat->shininess)));
        c = rt_color_add(c, rt_color_mul(L->color, term));
    }
    /* Reflected and refracted contributions are added here (issue 4). */
    return c;
}

rt_color rt__shade(const rt_scene *s, const rt_ray *ray)
{
    rt_hitinfo hit;
    if (!rt__scene_closest(s, ray, &hit))
        return s->background;
    return shade_hit(s, ray, &hit);
}

rt_status rt_shade(const rt_scene *scene, const rt_ray *ray, rt_color *out)
{
    if (scene == NULL || ray == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    *out = rt__shade(scene, ray);
    return RT_OK;
}
