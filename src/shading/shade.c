/* rt_shade: Hill & Kelley's shade(): emissive + ambient + per-light Lambert
 * and Blinn–Phong with shadow feelers, then the reflected and refracted rays,
 * recursively. */
#include "rt/shade.h"
#include "scene/scene.h"
#include "shading/spawn.h"
#include "shading/shade.h"
#include "shading/optics.h"

static double max_channel(rt_color c)
{
    /* (selects, not fmax: that is a libm call here and this is per ray) */
    double m = c.r > c.g ? c.r : c.g;
    return m > c.b ? m : c.b;
}

/* What a surface shows with no light on it: emission and ambient. */
static rt_color unlit(const rt_scene *s, const rt_material *mat)
{
    return rt_color_add(mat->emissive, rt_color_mul(s->ambient, mat->ambient));
}

static int opaque_matte(const rt_material *mat)
{
    return max_channel(mat->reflectivity) <= 0 && max_channel(mat->transparency) <= 0;
}

/* The local illumination at world hit `h` (normal already facing the viewer
 * v) seen along `ray`; `skip` is the object the feelers leave if they cannot
 * meet it again (they all leave on the normal's side), or NULL. */
static rt_color shade_local(const rt_scene *s, const rt_ray *ray, const rt_hitinfo *h,
                            rt_vec3 v, const rt_object *skip, rt__trace *tr)
{
    const rt_material *mat = rt__object_material(h->object);
    double spec_floor = h->object->mat->spec_floor;
    rt_color c = unlit(s, mat);
    size_t i;
    for (i = 0; i < s->light_count; i++) {
        const rt_light *L = &s->lights[i];
        rt_vec3 to_light = rt_vec3_sub(L->position, h->point);
        rt_vec3 sdir = rt_vec3_normalize(to_light);
        double lambert = rt_vec3_dot(h->normal, sdir), phong;
        rt_color light = L->color, term;
        rt_ray feeler;
        if (!(lambert > 0))
            continue;            /* light behind the surface: no diffuse, no specular */
        feeler.start = rt__spawn_origin(ray, h, to_light);
        feeler.dir = rt_vec3_sub(L->position, feeler.start);
        tr->stats.shadow_rays++;
        if (rt__scene_shadow_skip(s, &feeler, skip, tr, &light))
            continue;
        term = rt_color_scale(mat->diffuse, lambert);
        if (spec_floor < 1) {
            phong = rt_vec3_dot(h->normal, rt_vec3_normalize(rt_vec3_add(sdir, v)));
            if (phong > spec_floor)      /* see RT_SPECULAR_NEGLIGIBLE */
                term = rt_color_add(term, rt_color_scale(mat->specular, pow(phong, mat->shininess)));
        }
        c = rt_color_add(c, rt_color_mul(light, term));
    }
    return c;
}

/* The object a ray leaving the hit on the side the shading normal faces
 * (outward: toward the viewer) or the other side cannot meet again, or NULL
 * (rt__object_self_hit).  `flipped`: the shading normal is the geometric
 * one turned toward the viewer. */
static const rt_object *self_skip(const rt__closest *found, int flipped, int outward)
{
    if (found->is_boolean)
        return NULL;            /* the leaf is inside a boolean: keep it */
    switch (rt__object_self_hit(found->object)) {
    case RT_SELF_HIT_NEVER:
        return found->object;
    case RT_SELF_HIT_INWARD:
        /* the geometric normal points out of the solid */
        return outward != flipped ? found->object : NULL;
    default:
        return NULL;
    }
}

static rt_color trace(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                      const rt__path *path, rt__trace *tr);
static rt_color shade_found(const rt_scene *s, const rt_ray *ray, const rt__closest *hit,
                            const rt__path *path, rt__trace *tr);

rt_color rt__trace_ray(const rt_scene *s, const rt_ray *ray, const rt__path *path, rt__trace *tr)
{
    return trace(s, ray, NULL, path, tr);
}

/* rt__trace_ray with the object `skip` (the one the ray leaves and cannot
 * meet again, or NULL) left out of the closest-hit search. */
static rt_color trace(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                      const rt__path *path, rt__trace *tr)
{
    rt__closest found;
    if (!rt__scene_closest_skip(s, ray, skip, &found, tr))
        return s->background;
    return shade_found(s, ray, &found, path, tr);
}

/* The colour along `ray` whose closest hit is `found`. */
static rt_color shade_found(const rt_scene *s, const rt_ray *ray, const rt__closest *hit,
                            const rt__path *path, rt__trace *tr)
{
    rt__closest found = *hit;
    rt_hitinfo h;
    const rt_material *mat;
    rt_vec3 d, v;
    rt_color c, kr, kt;
    int entering, flipped;

    mat = rt__object_material(found.is_boolean ? found.hit.object : found.object);
    /* no light and no secondary ray: the hit's geometry is never used */
    if (s->light_count == 0 && opaque_matte(mat))
        return unlit(s, mat);
    rt__closest_finish(ray, &found, &h);
    d = rt_vec3_normalize(ray->dir);
    v = rt_vec3_neg(d);
    entering = h.is_entering;
    /* Shade the side the viewer sees (the inside of an open tube, the
     * underside of a plane, glass from within): turn the normal toward v. */
    flipped = rt_vec3_dot(h.normal, v) < 0;
    if (flipped)
        h.normal = rt_vec3_neg(h.normal);
    c = shade_local(s, ray, &h, v, self_skip(&found, flipped, 1), tr);

    if (path->depth >= s->max_depth)
        return c;
    if (opaque_matte(mat))
        return c;               /* no secondary rays at all */
    kr = mat->reflectivity;
    kt = mat->transparency;

    {
        rt__path next = *path;
        rt_vec3 t_dir = v;
        int tir = 0;
        double cos_i = rt_vec3_dot(h.normal, v);
        if (max_channel(kt) > 0) {
            double n1, n2;
            rt__path_media(path, entering, mat->ior, &n1, &n2);
            tir = !rt__refract(d, h.normal, n1 / n2, &t_dir);
            if (tir) {
                kr = rt_color_add(kr, kt);     /* all the energy is reflected */
                kt = rt_color_make(0, 0, 0);
            } else if (mat->fresnel) {
                double R = rt__schlick(n1, n2, cos_i, -rt_vec3_dot(h.normal, t_dir));
                kr = rt_color_add(kr, rt_color_scale(kt, R));
                kt = rt_color_scale(kt, 1 - R);
            }
        }
        next.depth = path->depth + 1;
        if (max_channel(kr) * path->weight >= s->min_weight) {
            rt_ray r;
            r.dir = rt__reflect(d, h.normal);
            r.start = rt__spawn_origin(ray, &h, r.dir);
            next.weight = path->weight * max_channel(kr);
            next.ior_here = path->ior_here;
            next.ior_outside = path->ior_outside;
            tr->stats.reflected_rays++;
            c = rt_color_add(c, rt_color_mul(kr, trace(s, &r, self_skip(&found, flipped, 1),
                                                       &next, tr)));
        }
        if (max_channel(kt) * path->weight >= s->min_weight) {
            rt_ray r;
            r.dir = t_dir;
            r.start = rt__spawn_origin(ray, &h, r.dir);
            next.weight = path->weight * max_channel(kt);
            rt__path_cross(path, entering, mat->ior, &next);
            tr->stats.refracted_rays++;
            /* the transmitted ray leaves on the side away from the viewer */
            c = rt_color_add(c, rt_color_mul(kt, trace(s, &r, self_skip(&found, flipped, 0),
                                                       &next, tr)));
        }
    }
    return c;
}

rt_color rt__shade(const rt_scene *s, const rt_ray *ray, rt__trace *tr)
{
    rt__path primary;
    rt__path_init(&primary);
    tr->stats.primary_rays++;
    return rt__trace_ray(s, ray, &primary, tr);
}

void rt__shade_packet(const rt_scene *s, const rt_ray *rays, int n, rt_color *out,
                      rt__trace *tr)
{
    rt__closest found[RT_PACKET_MAX];
    int hit[RT_PACKET_MAX], i;
    rt__path primary;
    rt__path_init(&primary);
    rt__scene_closest_packet(s, rays, n, found, hit, tr);
    for (i = 0; i < n; i++) {
        tr->stats.primary_rays++;
        out[i] = hit[i] ? shade_found(s, &rays[i], &found[i], &primary, tr) : s->background;
    }
}

rt_status rt_shade(const rt_scene *scene, const rt_ray *ray, rt_color *out)
{
    return rt_shade_counted(scene, ray, out, NULL);
}

rt_status rt_shade_counted(const rt_scene *scene, const rt_ray *ray, rt_color *out,
                           rt_render_stats *stats)
{
    rt__trace tr;
    rt_color c;
    rt_status st;
    if (scene == NULL || ray == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    rt__trace_init(&tr);
    c = rt__shade(scene, ray, &tr);
    st = tr.status;
    if (stats != NULL)
        rt__stats_add(stats, &tr.stats);
    rt__trace_release(&tr);
    if (st == RT_OK)
        *out = c;
    return st;
}
