/* rt_shade: Hill & Kelley's shade(): emissive + ambient + per-light Lambert
 * and Blinn–Phong with shadow feelers, then the reflected and refracted rays,
 * recursively. */
#include "rt/shade.h"
#include "scene/scene.h"
#include "shading/spawn.h"
#include "shading/shade.h"
#include "shading/optics.h"
#include "core/vector.h"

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

/* A ray's closest hit made ready for shading: world point, unit normal
 * turned toward the viewer v = −d. */
typedef struct surface {
    rt__closest *found; /* the caller's, completed by rt__closest_finish */
    rt_hitinfo h;
    const rt_material *mat;
    rt_vec3 d, v;
    int flipped;        /* h.normal is the geometric normal reversed */
    double spawn_d;     /* rt__spawn_offset of h: every ray it spawns */
    const rt_object *skip_out; /* what rays leaving toward v need not test */
} surface;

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

/* Fills *sf for the hit `found` of `ray`; returns 0 (with *done set) when
 * the colour needs no geometry: no light and no secondary ray. */
static int surface_begin(const rt_scene *s, const rt_ray *ray, rt__closest *found,
                         surface *sf, rt_color *done)
{
    sf->found = found;
    sf->mat = rt__object_material(found->is_boolean ? found->hit.object : found->object);
    if (s->light_count == 0 && opaque_matte(sf->mat)) {
        *done = unlit(s, sf->mat);
        return 0;
    }
    rt__closest_finish(ray, found, &sf->h);
    sf->d = rt_vec3_normalize(ray->dir);
    sf->v = rt_vec3_neg(sf->d);
    /* Shade the side the viewer sees (the inside of an open tube, the
     * underside of a plane, glass from within): turn the normal toward v. */
    sf->flipped = rt_vec3_dot(sf->h.normal, sf->v) < 0;
    if (sf->flipped)
        sf->h.normal = rt_vec3_neg(sf->h.normal);
    sf->skip_out = self_skip(found, sf->flipped, 1);
    sf->spawn_d = rt__spawn_offset(ray, &sf->h);
    return 1;
}

/* The feeler from the surface toward light L; 0 when L is behind the
 * surface (no diffuse, no specular, no feeler). */
static int feeler_make(const surface *sf, const rt_light *L, rt_ray *feeler, rt_vec3 *sdir,
                       double *lambert)
{
    rt_vec3 to_light = rt_vec3_sub(L->position, sf->h.point);
    *sdir = rt_vec3_normalize(to_light);
    *lambert = rt_vec3_dot(sf->h.normal, *sdir);
    if (!(*lambert > 0))
        return 0;
    feeler->start = rt__spawn_origin_at(&sf->h, sf->spawn_d, to_light);
    feeler->dir = rt_vec3_sub(L->position, feeler->start);
    return 1;
}

/* Adds to *c the Lambert + Blinn–Phong of one unblocked light (`light`:
 * its colour after the feeler's filtering), n·h given (phong; not read
 * when the material has no visible highlight).  (Into *c, not returned: a
 * 24-byte struct comes back through memory and was reloaded with a
 * store-forwarding stall.) */
static void light_term(const rt__material_ref *mr, double lambert, double phong,
                       rt_color light, rt_color *c)
{
    const rt_material *mat = &mr->m;
    double spec_floor = mr->spec_floor;
    rt_color term = rt_color_scale(mat->diffuse, lambert);
    if (spec_floor < 1 && phong > spec_floor)      /* see RT_SPECULAR_NEGLIGIBLE */
        term = rt_color_add(term, rt_color_scale(mat->specular, pow(phong, mat->shininess)));
    c->r += light.r * term.r;
    c->g += light.g * term.g;
    c->b += light.b * term.b;
}

static void add_light_term_phong(const surface *sf, double lambert, double phong,
                                 rt_color light, rt_color *c)
{
    /* (sf->mat is the hit leaf's: &sf->h.object->mat->m) */
    light_term(sf->h.object->mat, lambert, phong, light, c);
}

/* The same with n·h from the direction to the light sdir (one ray). */
static void add_light_term(const surface *sf, rt_vec3 sdir, double lambert, rt_color light,
                           rt_color *c)
{
    double phong = 0;
    if (sf->h.object->mat->spec_floor < 1)
        phong = rt_vec3_dot(sf->h.normal, rt_vec3_normalize(rt_vec3_add(sdir, sf->v)));
    add_light_term_phong(sf, lambert, phong, light, c);
}

/* The local illumination at the surface. */
static rt_color shade_local(const rt_scene *s, const surface *sf, rt__trace *tr)
{
    rt_color c = unlit(s, sf->mat);
    size_t i;
    for (i = 0; i < s->light_count; i++) {
        const rt_light *L = &s->lights[i];
        rt_color light = L->color;
        rt_vec3 sdir;
        double lambert;
        rt_ray feeler;
        if (!feeler_make(sf, L, &feeler, &sdir, &lambert))
            continue;
        tr->stats.shadow_rays++;
        /* every feeler leaves on the normal's side */
        if (rt__scene_shadow_light(s, &feeler, i, sf->skip_out, tr, &light))
            continue;
        add_light_term(sf, sdir, lambert, light, &c);
    }
    return c;
}

static rt_color trace(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                      const rt__path *path, rt__trace *tr);

rt_color rt__trace_ray(const rt_scene *s, const rt_ray *ray, const rt__path *path, rt__trace *tr)
{
    return trace(s, ray, NULL, path, tr);
}

/* The local colour c at the surface plus what its reflected and refracted
 * rays bring. */
static rt_color surface_end(const rt_scene *s, const surface *sf, rt_color c,
                            const rt__path *path, rt__trace *tr)
{
    const rt_material *mat = sf->mat;
    const rt_hitinfo *h = &sf->h;
    rt_color kr, kt;
    int entering = h->is_entering;

    if (path->depth >= s->max_depth)
        return c;
    if (opaque_matte(mat))
        return c;               /* no secondary rays at all */
    kr = mat->reflectivity;
    kt = mat->transparency;
    {
        rt__path next = *path;
        rt_vec3 t_dir = sf->v;
        int tir = 0;
        double cos_i = rt_vec3_dot(h->normal, sf->v);
        if (max_channel(kt) > 0) {
            double n1, n2;
            rt__path_media(path, entering, mat->ior, &n1, &n2);
            tir = !rt__refract(sf->d, h->normal, n1 / n2, &t_dir);
            if (tir) {
                kr = rt_color_add(kr, kt);     /* all the energy is reflected */
                kt = rt_color_make(0, 0, 0);
            } else if (mat->fresnel) {
                double R = rt__schlick(n1, n2, cos_i, -rt_vec3_dot(h->normal, t_dir));
                kr = rt_color_add(kr, rt_color_scale(kt, R));
                kt = rt_color_scale(kt, 1 - R);
            }
        }
        next.depth = path->depth + 1;
        if (max_channel(kr) * path->weight >= s->min_weight) {
            rt_ray r;
            r.dir = rt__reflect(sf->d, h->normal);
            r.start = rt__spawn_origin_at(h, sf->spawn_d, r.dir);
            next.weight = path->weight * max_channel(kr);
            next.ior_here = path->ior_here;
            next.ior_outside = path->ior_outside;
            tr->stats.reflected_rays++;
            c = rt_color_add(c, rt_color_mul(kr, trace(s, &r, sf->skip_out, &next, tr)));
        }
        if (max_channel(kt) * path->weight >= s->min_weight) {
            rt_ray r;
            r.dir = t_dir;
            r.start = rt__spawn_origin_at(h, sf->spawn_d, r.dir);
            next.weight = path->weight * max_channel(kt);
            rt__path_cross(path, entering, mat->ior, &next);
            tr->stats.refracted_rays++;
            /* the transmitted ray leaves on the side away from the viewer */
            c = rt_color_add(c, rt_color_mul(kt, trace(s, &r, self_skip(sf->found, sf->flipped, 0),
                                                       &next, tr)));
        }
    }
    return c;
}

/* rt__trace_ray with the object `skip` (the one the ray leaves and cannot
 * meet again, or NULL) left out of the closest-hit search. */
static rt_color trace(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                      const rt__path *path, rt__trace *tr)
{
    rt__closest found;
    surface sf;
    rt_color c;
    if (!rt__scene_closest_skip(s, ray, skip, &found, tr))
        return s->background;
    if (!surface_begin(s, ray, &found, &sf, &c))
        return c;
    return surface_end(s, &sf, shade_local(s, &sf, tr), path, tr);
}

rt_color rt__shade(const rt_scene *s, const rt_ray *ray, rt__trace *tr)
{
    rt__path primary;
    rt__path_init(&primary);
    tr->stats.primary_rays++;
    return rt__trace_ray(s, ray, &primary, tr);
}

/* Fewest BVH nodes for which the feelers of a packet are traced together:
 * below it a tree is so shallow that the packet's bookkeeping costs more
 * than the inner node tests it saves (measured, docs/performance.md). */
#define RT_SHADOW_PACKET_MIN_NODES 64

/* The feelers of a packet's surfaces toward one light, traced in packets of
 * those that leave the same object (neighbouring points of one surface:
 * close start points, nearly parallel feelers). */
static void shadow_groups(const rt_scene *s, const rt_ray *feeler, const rt_object *const *skip,
                          const surface *sf, const int *who, int m, rt__trace *tr,
                          rt_color *light, int *blocked)
{
    rt_ray g[RT_PACKET_MAX];
    const rt_object *gs[RT_PACKET_MAX];
    rt_color gl[RT_PACKET_MAX];
    int idx[RT_PACKET_MAX], gb[RT_PACKET_MAX], done[RT_PACKET_MAX], i, j, k;
    for (i = 0; i < m; i++)
        done[i] = 0;
    for (i = 0; i < m; i++) {
        const rt_object *o;
        int n = 0;
        if (done[i])
            continue;
        o = sf[who[i]].found->object;
        for (j = i; j < m; j++) {
            if (done[j] || sf[who[j]].found->object != o)
                continue;
            done[j] = 1;
            idx[n] = j;
            g[n] = feeler[j];
            gs[n] = skip[j];
            gl[n++] = light[j];
        }
        rt__scene_shadow_packet(s, g, gs, n, tr, gl, gb);
        for (k = 0; k < n; k++) {
            light[idx[k]] = gl[k];
            blocked[idx[k]] = gb[k];
        }
    }
}

typedef rt__vec3s vec3s;

/* v[0..n) = rt_vec3_normalize(v[i]): the same operations, in a loop the
 * compiler vectorizes (src/core/vector.h): a packet's square roots and
 * divisions side by side instead of one after another. */
static RT_VECTOR_CLONES void normalize_all(vec3s *v, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        double k = 1.0 / sqrt(v->x[i] * v->x[i] + v->y[i] * v->y[i] + v->z[i] * v->z[i]);
        v->x[i] *= k;
        v->y[i] *= k;
        v->z[i] *= k;
    }
}

/* rt__light_feelers lane by lane, with feeler_make's, rt__spawn_origin_at's
 * and add_light_term's operations (the same bits).  (The spawn offset's sign
 * as a product with ±1, the exact negation: gcc vectorizes only plain
 * selects of loaded values.) */
static RT_VECTOR_CLONES void light_lanes(const rt__surfaces *restrict u, int n, double lx,
                                         double ly, double lz, double *restrict lambert,
                                         double *restrict phong, vec3s *restrict st,
                                         vec3s *restrict fd)
{
    int i;
    for (i = 0; i < n; i++) {
        double tx = lx - u->p.x[i], ty = ly - u->p.y[i], tz = lz - u->p.z[i];
        double k = 1.0 / sqrt(tx * tx + ty * ty + tz * tz);
        double sx = tx * k, sy = ty * k, sz = tz * k;
        double nx = u->n.x[i], ny = u->n.y[i], nz = u->n.z[i];
        double side = tx * nx + ty * ny + tz * nz < 0 ? -1.0 : 1.0;
        double d = u->d[i] * side;
        double hx = sx + u->v.x[i], hy = sy + u->v.y[i], hz = sz + u->v.z[i];
        double kh = 1.0 / sqrt(hx * hx + hy * hy + hz * hz);
        double ox = u->p.x[i] + d * nx, oy = u->p.y[i] + d * ny, oz = u->p.z[i] + d * nz;
        lambert[i] = nx * sx + ny * sy + nz * sz;
        phong[i] = nx * (hx * kh) + ny * (hy * kh) + nz * (hz * kh);
        st->x[i] = ox;
        st->y[i] = oy;
        st->z[i] = oz;
        fd->x[i] = lx - ox;
        fd->y[i] = ly - oy;
        fd->z[i] = lz - oz;
    }
}

void rt__light_feelers(const rt__surfaces *u, int n, rt_vec3 light, rt__feelers *f)
{
    light_lanes(u, n, light.x, light.y, light.z, f->lambert, f->phong, &f->start, &f->dir);
}

/* The lit surfaces of a packet (live[i]) in packet order, lane q for
 * packet slot lit[q]: as arrays for rt__light_feelers, with each one's skip
 * object and material. */
typedef struct lit_surfaces {
    rt__surfaces soa;
    const rt_object *skip_of[RT_PACKET_MAX];
    const rt__material_ref *mat_of[RT_PACKET_MAX];
    int lit[RT_PACKET_MAX], n;
} lit_surfaces;

static void lit_put(lit_surfaces *ls, int q, int i, const surface *u)
{
    rt__surfaces *a = &ls->soa;
    a->p.x[q] = u->h.point.x; a->p.y[q] = u->h.point.y; a->p.z[q] = u->h.point.z;
    a->n.x[q] = u->h.normal.x; a->n.y[q] = u->h.normal.y; a->n.z[q] = u->h.normal.z;
    a->v.x[q] = u->v.x; a->v.y[q] = u->v.y; a->v.z[q] = u->v.z;
    a->d[q] = u->spawn_d;
    ls->skip_of[q] = u->skip_out;
    ls->mat_of[q] = u->h.object->mat;
    ls->lit[q] = i;
}

/* surface_begin for the hits of a packet: the normals and the view
 * directions of non-boolean hits normalized all at once, the rest as
 * surface_begin (rt__closest_finish, rt__hit_to_world: the same numbers);
 * the lit ones also into *ls. */
static void surfaces_begin(const rt_scene *s, const rt_ray *rays, rt__closest *found,
                           const int *hit, int n, surface *sf, rt_color *out, int *live,
                           lit_surfaces *ls)
{
    vec3s nrm, dir;
    int who[RT_PACKET_MAX], lane[RT_PACKET_MAX], m = 0, i, j;
    ls->n = 0;
    for (i = 0; i < n; i++) {
        rt__closest *f = &found[i];
        live[i] = 0;
        if (!hit[i]) {
            out[i] = s->background;
            continue;
        }
        if (f->is_boolean) {
            if ((live[i] = surface_begin(s, &rays[i], f, &sf[i], &out[i])) != 0) {
                out[i] = unlit(s, sf[i].mat);
                lit_put(ls, ls->n++, i, &sf[i]);
            }
            continue;
        }
        sf[i].found = f;
        sf[i].mat = rt__object_material(f->object);
        if (s->light_count == 0 && opaque_matte(sf[i].mat)) {
            out[i] = unlit(s, sf[i].mat);
            continue;
        }
        live[i] = 1;
        out[i] = unlit(s, sf[i].mat);
        {
            rt_vec3 n0 = rt__object_normal_out(f->object, f->hit.normal);
            nrm.x[m] = n0.x; nrm.y[m] = n0.y; nrm.z[m] = n0.z;
            dir.x[m] = rays[i].dir.x; dir.y[m] = rays[i].dir.y; dir.z[m] = rays[i].dir.z;
        }
        lane[m] = ls->n++;
        who[m++] = i;
    }
    normalize_all(&nrm, m);
    normalize_all(&dir, m);
    for (j = 0; j < m; j++) {
        surface *u = &sf[who[j]];
        rt__closest *f = u->found;
        /* rt__hit_to_world's point and normal, straight into the surface
         * field by field from registers (f->hit is not read again: the
         * surface's copy is the one shading uses) */
        rt_vec3 P = rt_ray_at(&rays[who[j]], f->hit.t);
        rt_vec3 N = rt_vec3_make(nrm.x[j], nrm.y[j], nrm.z[j]);
        rt_vec3 d = rt_vec3_make(dir.x[j], dir.y[j], dir.z[j]), v = rt_vec3_neg(d);
        u->h.t = f->hit.t;
        u->h.is_entering = f->hit.is_entering;
        u->h.surface = f->hit.surface;
        u->h.object = f->object;
        u->h.point = P;
        u->d = d;
        u->v = v;
        u->flipped = rt_vec3_dot(N, v) < 0;
        u->h.normal = u->flipped ? rt_vec3_neg(N) : N;
        u->skip_out = self_skip(f, u->flipped, 1);
        u->spawn_d = rt__spawn_offset(&rays[who[j]], &u->h);
        lit_put(ls, lane[j], who[j], u);
    }
}

void rt__shade_packet(const rt_scene *s, const rt_ray *rays, int n, int grid_w,
                      rt_color *out, rt__trace *tr)
{
    rt__closest found[RT_PACKET_MAX];
    surface sf[RT_PACKET_MAX];
    lit_surfaces ls;
    int hit[RT_PACKET_MAX], live[RT_PACKET_MAX], feeler_packets, nl, i;
    size_t l;
    rt__path primary;
    rt__path_init(&primary);
    rt__scene_closest_packet(s, rays, n, grid_w, found, hit, tr);
    tr->stats.primary_rays += (uint64_t)n;
    surfaces_begin(s, rays, found, hit, n, sf, out, live, &ls);
    nl = ls.n;
    feeler_packets = s->bvh.node_count >= RT_SHADOW_PACKET_MIN_NODES &&
                     s->light_buffers.per_light == NULL;
    /* one light at a time, the feelers of the whole packet together; each
     * surface adds its lights in the same order as shade_local */
    for (l = 0; l < s->light_count; l++) {
        const rt_light *L = &s->lights[l];
        const rt_color color = L->color;
        rt_ray feeler[RT_PACKET_MAX];
        const rt_object *skip[RT_PACKET_MAX];
        rt_color light[RT_PACKET_MAX];
        rt__feelers fl;
        vec3s fdir;
        int who[RT_PACKET_MAX], cj[RT_PACKET_MAX], blocked[RT_PACKET_MAX], m = 0, j;
        /* feeler_make for every live surface at once; the surfaces that
         * face the light get a feeler */
        rt__light_feelers(&ls.soa, nl, L->position, &fl);
        for (j = 0; j < nl; j++) {
            if (!(fl.lambert[j] > 0))
                continue;
            feeler[m].start = rt_vec3_make(fl.start.x[j], fl.start.y[j], fl.start.z[j]);
            feeler[m].dir = rt_vec3_make(fl.dir.x[j], fl.dir.y[j], fl.dir.z[j]);
            fdir.x[m] = fl.dir.x[j];
            fdir.y[m] = fl.dir.y[j];
            fdir.z[m] = fl.dir.z[j];
            skip[m] = ls.skip_of[j];
            cj[m] = j;
            who[m++] = ls.lit[j];
        }
        tr->stats.shadow_rays += (uint64_t)m;
        if (feeler_packets) {
            for (j = 0; j < m; j++)
                light[j] = color;
            shadow_groups(s, feeler, skip, sf, who, m, tr, light, blocked);
        } else {        /* light buffers, or a tree too small for packets */
            const double *const fdp[3] = {fdir.x, fdir.y, fdir.z};
            rt__scene_shadow_light_packet(s, feeler, fdp, skip, m, l, tr, light, blocked);
        }
        for (j = 0; j < m; j++)
            if (!blocked[j]) {
                /* (the light buffers give the filter, applied here) */
                rt_color lj = feeler_packets ? light[j] : rt_color_mul(color, light[j]);
                light_term(ls.mat_of[cj[j]], fl.lambert[cj[j]], fl.phong[cj[j]], lj,
                           &out[who[j]]);
            }
    }
    /* (surface_end's first test inline: most surfaces spawn nothing, and a
     * call that returns a colour goes through memory) */
    for (i = 0; i < n; i++)
        if (live[i] && !opaque_matte(sf[i].mat))
            out[i] = surface_end(s, &sf[i], out[i], &primary, tr);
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
