/* rt_scene: the object and light lists, commit, closest-hit and shadow queries. */
#include <float.h>
#include <stddef.h>
#include <string.h>
#include "scene/scene.h"
#include "core/vector.h"
#include "scene/enter2.h"
#include "shapes/sphere.h"
#include "shapes/plane.h"

static int is_black(rt_color c) { return !(c.r > 0 || c.g > 0 || c.b > 0); }

rt_status rt_scene_create(rt_scene **out)
{
    rt_scene *s;
    if (out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    s = rt__malloc(sizeof *s);
    if (s == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    memset(s, 0, sizeof *s);
    s->objects = NULL;
    s->lights = NULL;
    s->max_depth = 5;
    s->min_weight = 1.0 / 255;
    s->build_threads = 1;
    *out = s;
    return RT_OK;
}

void rt_scene_destroy(rt_scene *scene)
{
    size_t i;
    if (scene == NULL)
        return;
    for (i = 0; i < scene->object_count; i++)
        rt__object_free(scene->objects[i]);
    rt__free(scene->objects);
    rt__free(scene->lights);
    rt__bvh_release(&scene->bvh);
    rt__light_buffers_release(&scene->light_buffers, scene->light_count);
    rt__free(scene);
}

/* Grows *array (of `size`-byte items) to hold at least need items. */
static rt_status grow(void **array, size_t *capacity, size_t need, size_t size)
{
    size_t cap = *capacity ? *capacity : 8;
    void *p;
    if (need <= *capacity)
        return RT_OK;
    while (cap < need) {
        if (cap > ((size_t)-1) / 2)
            return RT_ERR_OUT_OF_MEMORY;
        cap *= 2;
    }
    p = rt__realloc_array(*array, cap, size);
    if (p == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    *array = p;
    *capacity = cap;
    return RT_OK;
}

rt_status rt_scene_add_object(rt_scene *scene, rt_object *obj)
{
    rt_status st;
    void *objects;
    if (scene == NULL || obj == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    if (obj->owned)
        return RT_ERR_ALREADY_OWNED;
    objects = scene->objects;
    st = grow(&objects, &scene->object_capacity, scene->object_count + 1,
              sizeof *scene->objects);
    scene->objects = objects;
    if (st != RT_OK)
        return st;
    scene->objects[scene->object_count++] = obj;
    obj->owned = 1;
    return RT_OK;
}

static int color_valid(rt_color c, rt_status *st)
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

rt_status rt_scene_add_light(rt_scene *scene, const rt_light *light)
{
    rt_status st = RT_OK;
    void *lights;
    if (scene == NULL || light == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    if (!rt_vec3_is_finite(light->position))
        return RT_ERR_NOT_FINITE;
    if (!color_valid(light->color, &st))
        return st;
    lights = scene->lights;
    st = grow(&lights, &scene->light_capacity, scene->light_count + 1,
              sizeof *scene->lights);
    scene->lights = lights;
    if (st != RT_OK)
        return st;
    scene->lights[scene->light_count++] = *light;
    return RT_OK;
}

rt_status rt_scene_set_ambient(rt_scene *scene, rt_color ambient)
{
    rt_status st = RT_OK;
    if (scene == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    if (!color_valid(ambient, &st))
        return st;
    scene->ambient = ambient;
    return RT_OK;
}

rt_status rt_scene_set_background(rt_scene *scene, rt_color background)
{
    rt_status st = RT_OK;
    if (scene == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    if (!color_valid(background, &st))
        return st;
    scene->background = background;
    return RT_OK;
}

rt_status rt_scene_set_trace_limits(rt_scene *scene, int max_depth, double min_weight)
{
    if (scene == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    if (!isfinite(min_weight))
        return RT_ERR_NOT_FINITE;
    if (max_depth < 1 || max_depth > RT_MAX_TRACE_DEPTH || !(min_weight >= 0 && min_weight <= 1))
        return RT_ERR_INVALID_ARGUMENT;
    scene->max_depth = max_depth;
    scene->min_weight = min_weight;
    return RT_OK;
}

rt_status rt_scene_set_build_threads(rt_scene *scene, int threads)
{
    if (scene == NULL || threads < 0 || threads > RT_MAX_THREADS)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_ERR_SCENE_COMMITTED;
    scene->build_threads = threads;
    return RT_OK;
}

/* Bounds the BVH can hold: finite in its single-precision boxes.  Anything
 * else (planes, objects beyond 3e38) is tested outside the BVH. */
static int is_bounded(const rt_box *b)
{
    double v[6] = {b->lo.x, b->lo.y, b->lo.z, b->hi.x, b->hi.y, b->hi.z};
    int i;
    for (i = 0; i < 6; i++)
        if (!(fabs(v[i]) < FLT_MAX))
            return 0;
    return 1;
}

/* What testing an object costs the closest-hit loop, relative to a sphere:
 * each shape's hit routine over the oracle families (bench/accuracy.sh,
 * docs/accuracy.md, 2026-12-13: sphere 17.9 ns, cube 40.4, cylinders
 * 72-74, planar 4.7-5.1, torus 134) over the sphere's, rounded.  The BVH
 * builder weighs leaves by it, so costly shapes (tori) get small leaves and
 * cheap ones share. */
static float test_cost(const rt_object *o)
{
    switch (o->kind) {
    case RT_SHAPE_SPHERE:           return 1.0f;
    case RT_SHAPE_CUBE:             return 2.0f;
    case RT_SHAPE_TAPERED_CYLINDER: return 4.0f;
    case RT_SHAPE_PLANE:
    case RT_SHAPE_SQUARE:
    case RT_SHAPE_DISK:             return 0.25f;
    case RT_SHAPE_TORUS:            return 7.5f;
    case RT_SHAPE_BOOLEAN:          /* its operands' tests and the merge */
        return test_cost(o->u.csg->a) + test_cost(o->u.csg->b) + 1.0f;
    default:                        return 1.0f;
    }
}

/* Each leaf's world_cond: the condition numbers multiplied down its chain. */
static void set_world_cond(rt_object *o, double parent)
{
    double cond = parent * rt__object_condition(o);
    o->world_cond = (float)cond;
    if (o->kind == RT_SHAPE_BOOLEAN) {
        set_world_cond(o->u.csg->a, cond);
        set_world_cond(o->u.csg->b, cond);
    }
}

static int any_transparent(const rt_object *o)
{
    if (o->kind == RT_SHAPE_BOOLEAN)
        return any_transparent(o->u.csg->a) || any_transparent(o->u.csg->b);
    return !is_black(rt__object_material(o)->transparency);
}

/* ---- one block per distinct material ------------------------------------ */

/* rt_material's 20 coefficients are contiguous doubles (the colors are three
 * doubles, and ior, the last, sits at 19 doubles), so one memcpy reads
 * them as words. */
typedef char material_words_contiguous[(sizeof(rt_color) == 3 * sizeof(double) &&
                                        offsetof(rt_material, ior) == 19 * sizeof(double))
                                           ? 1 : -1];
#define MATERIAL_WORDS 20

/* Validation lets no coefficient be negative or NaN, so a word's sign bit is
 * set only on -0: with it dropped (the words doubled), equal coefficients
 * are equal words and different ones different. */
static void material_words(const rt_material *m, uint64_t w[MATERIAL_WORDS])
{
    memcpy(w, m, MATERIAL_WORDS * sizeof *w);
}

/* The doubled words in pairs, each plus its own odd constant, multiplied
 * and summed (NH: half the multiplies of a product per word; an odd factor
 * keeps a change in either word a change in the sum), then mixed
 * (murmur3's finalizer: the sum's high bits reach the table index).  The
 * former per-coefficient -0 test, copy and multiply were 280 instructions a
 * call, 42 % of the merge (callgrind 2026-12-17). */
static uint64_t material_hash(const rt_material *m)
{
    static const uint64_t key[MATERIAL_WORDS] = {
        0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL, 0x165667b19e3779f9ULL,
        0x85ebca77c2b2ae63ULL, 0x27d4eb2f165667c5ULL, 0xff51afd7ed558ccdULL,
        0xc4ceb9fe1a85ec53ULL, 0x94d049bb133111ebULL, 0xbf58476d1ce4e5b9ULL,
        0x2545f4914f6cdd1dULL, 0xd6e8feb86659fd93ULL, 0xa0761d6478bd642fULL,
        0xe7037ed1a0b428dbULL, 0x8ebc6af09c88c6e3ULL, 0x589965cc75374cc3ULL,
        0x1d8e4e27c47d124fULL, 0xcbf29ce484222325ULL, 0x2127599bf4325c37ULL,
        0x5851f42d4c957f2dULL, 0x14057b7ef767814fULL};
    uint64_t w[MATERIAL_WORDS], h = (uint64_t)(m->fresnel != 0);
    int i;
    material_words(m, w);
    for (i = 0; i < MATERIAL_WORDS; i += 2)
        h += (2 * w[i] + key[i]) * (2 * w[i + 1] + key[i + 1]);
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
}

/* Equal coefficients (== on doubles, -0 == +0: the words' differences
 * with the sign bits dropped) and the same Fresnel switch. */
static int material_eq(const rt_material *a, const rt_material *b)
{
    uint64_t x[MATERIAL_WORDS], y[MATERIAL_WORDS], d = 0;
    int i;
    material_words(a, x);
    material_words(b, y);
    for (i = 0; i < MATERIAL_WORDS; i++)
        d |= x[i] ^ y[i];
    return (d << 1) == 0 && (a->fresnel != 0) == (b->fresnel != 0);
}

/* A set of the distinct material blocks met so far: open addressing, grown
 * as it fills (a scene has few distinct materials, and a table sized for
 * every object would be 16 MiB cleared at 10^6 objects). */
typedef struct material_set {
    rt__material_ref **slot;   /* power-of-two size */
    size_t mask, count;
} material_set;

/* Doubles the set (0 when out of memory). */
static int set_grow(material_set *set)
{
    size_t size = 2 * (set->mask + 1), i;
    rt__material_ref **slot = rt__calloc(size, sizeof *slot);
    if (slot == NULL)
        return 0;
    for (i = 0; i <= set->mask; i++)
        if (set->slot[i] != NULL) {
            size_t k = (size_t)material_hash(&set->slot[i]->m) & (size - 1);
            while (slot[k] != NULL)
                k = (k + 1) & (size - 1);
            slot[k] = set->slot[i];
        }
    rt__free((void *)set->slot);
    set->slot = slot;
    set->mask = size - 1;
    return 1;
}

/* Points every object with a material equal to an earlier one at that one
 * (shading reads one block per material; duplicates are freed). */
static rt_status share_materials(material_set *set, rt_object *o)
{
    if (o->kind == RT_SHAPE_BOOLEAN) {
        rt_status st = share_materials(set, o->u.csg->a);
        if (st != RT_OK)
            return st;
        st = share_materials(set, o->u.csg->b);
        if (st != RT_OK)
            return st;
    }
    if (o->mat != &rt__default_material) {
        uint64_t h = material_hash(&o->mat->m);
        size_t k = (size_t)h & set->mask;
        while (set->slot[k] != NULL && set->slot[k] != o->mat &&
               !material_eq(&set->slot[k]->m, &o->mat->m))
            k = (k + 1) & set->mask;
        if (set->slot[k] == NULL) {
            /* at most half full */
            if (2 * (set->count + 1) > set->mask + 1) {
                if (!set_grow(set))
                    return RT_ERR_OUT_OF_MEMORY;
                k = (size_t)h & set->mask;
                while (set->slot[k] != NULL)
                    k = (k + 1) & set->mask;
            }
            set->slot[k] = o->mat;
            set->count++;
        } else if (set->slot[k] != o->mat) {
            set->slot[k]->refs++;
            rt__material_release(o->mat);
            o->mat = set->slot[k];
        }
    }
    return RT_OK;
}

static rt_status build_light_buffers(rt_scene *s)
{
    size_t n = s->object_count - s->loose_count, i;
    rt_box *boxes;
    rt_status st;
    if (n == 0 || n > RT_LIGHT_BUFFER_MAX_OBJECTS || s->light_count == 0)
        return RT_OK;
    boxes = rt__realloc_array(NULL, n, sizeof *boxes);
    if (boxes == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    for (i = 0; i < n; i++)
        boxes[i] = rt__object_parent_bounds(s->bvh_objects[i]);
    st = rt__light_buffers_build(&s->light_buffers, s->lights, s->light_count, boxes, n);
    rt__free(boxes);
    return st;
}

/* The bounds pass of commit, BOUNDS_CHUNK objects a job (run on the build
 * threads: the bounds, their rounding to floats and the condition numbers
 * were ~2/3 of a single pass over 10^6 objects, the material merging,
 * which cannot be split, the rest).  Each job leaves its chunk's bounded
 * objects' prims at the chunk's start, in order, and their count. */
#define BOUNDS_CHUNK ((size_t)1 << 13)
typedef struct bounds_pass {
    rt_object **objects;
    rt__bvh_prim *prims;
    size_t n, *bounded;
} bounds_pass;

static void bounds_job(void *arg, size_t c)
{
    bounds_pass *bp = (bounds_pass *)arg;
    size_t i = c * BOUNDS_CHUNK, k = i;
    size_t end = bp->n - i < BOUNDS_CHUNK ? bp->n : i + BOUNDS_CHUNK;
    for (; i < end; i++) {
        rt_object *o = bp->objects[i];
        rt_box b;
        set_world_cond(o, 1);
        b = rt__object_parent_bounds(o);
        if (is_bounded(&b))
            rt__bvh_prim_set(&bp->prims[k++], &b, (uint32_t)i, test_cost(o));
    }
    bp->bounded[c] = k - c * BOUNDS_CHUNK;
}

/* The material merging pass of commit, on the caller's thread (it may
 * allocate and frees), while the build threads build the BVH's subtrees:
 * it touches the objects and their materials, the builder only its prims
 * and nodes.  Also each object's transparency and frozen flag. */
typedef struct merge_pass {
    rt_scene *scene;
    material_set *set;
    int transparency;
    rt_status st;
} merge_pass;

static void merge_side(void *arg)
{
    merge_pass *mp = (merge_pass *)arg;
    size_t i;
    for (i = 0; i < mp->scene->object_count; i++) {
        rt_object *o = mp->scene->objects[i];
        mp->st = share_materials(mp->set, o);
        if (mp->st != RT_OK)
            return;
        mp->transparency |= any_transparent(o);
        o->frozen = 1;
    }
}

/* Commit in two passes over the objects, in the order they were made (in
 * memory too: once in BVH order every visit is a cache miss): their
 * world_cond set and their bounds turned into BVH prims (or the object
 * set aside as loose), on the build threads; then the BVH build, during
 * whose subtree tasks this thread merges the materials (merging them
 * before the build left the build threads idle for ~0.05 s at 10^6, the
 * merging being serial).  Then the object array reordered to match: BVH
 * leaf order first, then the
 * loose objects in the order they were added (both queries walk it in
 * that order, and no second array is kept).  Merging equal material blocks
 * changes nothing a failed commit must undo; anything else that fails
 * leaves the scene as it was. */
rt_status rt_scene_commit(rt_scene *scene)
{
    size_t i, n, nb = 0, nl = 0, c, chunks;
    material_set set;
    bounds_pass bp;
    merge_pass mp;
    rt_status st = RT_OK;
    rt__bvh_prim *prims;
    rt_object **ordered;
    rt__bvh bvh;
    if (scene == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (scene->committed)
        return RT_OK;
    n = scene->object_count;
    memset(&bvh, 0, sizeof bvh);
    mp.scene = scene;
    mp.set = &set;
    mp.transparency = 0;
    mp.st = RT_OK;
    set.mask = 63;
    set.count = 0;
    set.slot = rt__calloc(set.mask + 1, sizeof *set.slot);
    prims = rt__bvh_alloc_large(n ? n : 1, sizeof *prims);
    ordered = rt__bvh_alloc_large(n ? n : 1, sizeof *ordered);
    chunks = (n + BOUNDS_CHUNK - 1) / BOUNDS_CHUNK;
    bp.bounded = rt__realloc_array(NULL, chunks ? chunks : 1, sizeof *bp.bounded);
    if (set.slot == NULL || prims == NULL || ordered == NULL || bp.bounded == NULL) {
        st = RT_ERR_OUT_OF_MEMORY;
        goto done;
    }
    /* the bounds on the build threads (they only read the objects' shape
     * and CTM, and write world_cond); then, on this thread, the chunks'
     * prims moved together and the loose objects (the ids a chunk skipped)
     * to the end of `ordered`, last first; the material merging runs on
     * this thread during the build (merge_side) */
    bp.objects = scene->objects;
    bp.prims = prims;
    bp.n = n;
    rt__bvh_parallel(scene->build_threads, bounds_job, &bp, chunks);
    for (c = 0; c < chunks; c++) {
        size_t start = c * BOUNDS_CHUNK, len = n - start < BOUNDS_CHUNK ? n - start : BOUNDS_CHUNK;
        if (bp.bounded[c] < len) {
            size_t j = start, k;
            for (k = 0; k < bp.bounded[c]; k++) {
                while (j < prims[start + k].id)
                    ordered[n - 1 - nl++] = scene->objects[j++];
                j++;
            }
            while (j < start + len)
                ordered[n - 1 - nl++] = scene->objects[j++];
        }
        if (nb != start)
            memmove(prims + nb, prims + start, bp.bounded[c] * sizeof *prims);
        nb += bp.bounded[c];
    }
    if (nb < RT_BVH_MIN_OBJECTS) {
        merge_side(&mp);
        st = mp.st;
        if (st != RT_OK)
            goto done;
        nb = 0;                 /* the plain loop over every object */
        for (i = 0; i < n; i++)
            ordered[i] = scene->objects[i];
    } else {
        st = rt__bvh_build_prims(&bvh, prims, nb, scene->build_threads, merge_side, &mp);
        if (st == RT_OK && mp.st != RT_OK) {
            rt__bvh_release(&bvh);
            st = mp.st;
        }
        if (st != RT_OK)
            goto done;
        /* the leaves index the object array directly from here on */
        for (i = 0; i < nl / 2; i++) {
            rt_object *t = ordered[nb + i];
            ordered[nb + i] = ordered[n - 1 - i];
            ordered[n - 1 - i] = t;
        }
        for (i = 0; i < nb; i++)
            ordered[i] = scene->objects[prims[i].id];
    }
    /* (only the light buffers can fail from here) */
    rt__free(scene->objects);
    scene->objects = ordered;
    scene->object_capacity = n ? n : 1;
    scene->bvh = bvh;
    scene->bvh_objects = (const rt_object **)ordered;
    scene->loose = (const rt_object **)ordered + nb;
    scene->loose_count = n - nb;
    ordered = NULL;
    st = build_light_buffers(scene);
    if (st != RT_OK)
        rt__bvh_release(&scene->bvh);   /* the next commit builds both */
done:
    rt__free((void *)set.slot);
    rt__free(bp.bounded);
    rt__free(prims);
    rt__free((void *)ordered);
    if (st != RT_OK) {
        for (i = 0; i < scene->object_count; i++)
            scene->objects[i]->frozen = 0;
        return st;
    }
    scene->has_transparency = mp.transparency;
    scene->committed = 1;
    return RT_OK;
}

size_t rt_scene_object_count(const rt_scene *scene) { return scene ? scene->object_count : 0; }
size_t rt_scene_light_count(const rt_scene *scene) { return scene ? scene->light_count : 0; }

/* The running closest hit of a query (hit.t = +inf while nothing is hit). */
typedef rt__closest closest;

/* Whether plane o may be met by `ray` at a time in (0, tmax): that time from
 * the generic ray's z components alone, formed by the very operations of
 * rt__object_generic_ray and rt__plane_time.  rt__plane_time gives this
 * time or no hit (it also refuses non-finite x and y components, and
 * cz = 0), so a time outside (0, tmax), or NaN, is no hit either way; only
 * inside it does the full test decide.  Exact, no tolerance: a feeler or
 * ray that does not cross the floor is dismissed for two dot products and
 * a division instead of the whole generic ray. */
static int plane_may_hit(const rt_object *o, const rt_ray *ray, double tmax)
{
    double sz, cz, u;
    if (o->general) {
        const rt_mat4 *m = &o->x.affine->inv;
        sz = m->m[2][0] * ray->start.x + m->m[2][1] * ray->start.y + m->m[2][2] * ray->start.z +
             m->m[2][3];
        cz = m->m[2][0] * ray->dir.x + m->m[2][1] * ray->dir.y + m->m[2][2] * ray->dir.z;
    } else {
        sz = (ray->start.z - o->x.sim.t[2]) * o->x.sim.inv_s;
        cz = ray->dir.z * o->x.sim.inv_s;
    }
    u = -sz / cz;
    return u > 0 && u < tmax;
}

void rt__closest_test(const rt_object *o, const rt_ray *ray, rt__trace *tr, rt__closest *c)
{
    if (o->kind == RT_SHAPE_BOOLEAN) {
        size_t f, n;
        int inside;
        if (rt__object_collect(o, ray, tr, 0, 1, 1, &f, &n, &inside) && n > 0 &&
            tr->hits[f].t < c->hit.t) {
            const rt_hitinfo *h = &tr->hits[f];   /* the point is set later */
            c->hit.t = h->t;
            c->hit.is_entering = h->is_entering;
            c->hit.surface = h->surface;
            c->hit.object = h->object;
            c->hit.normal = h->normal;
            c->object = o;
            c->is_boolean = 1;
        }
    } else if (o->kind == RT_SHAPE_SPHERE) {
        /* the cheap part first: the times; the record only for a new best */
        rt_ray g = rt__object_generic_ray(o, ray);
        double t0, t1, t;
        tr->stats.shape_tests[RT_SHAPE_SPHERE]++;
        if (!rt__sphere_roots(&g, &t0, &t1))
            return;
        t = t0 > 0 ? t0 : t1;
        if (t > 0 && t < c->hit.t) {
            c->hit.t = t;
            c->hit.is_entering = t0 > 0;
            c->hit.surface = 0;
            c->hit.normal = rt_ray_at(&g, t);
            c->object = o;
            c->is_boolean = 0;
        }
    } else if (o->kind == RT_SHAPE_PLANE) {
        /* a scene's floor meets every ray: its time alone, as for spheres */
        rt_ray g;
        double t;
        tr->stats.shape_tests[RT_SHAPE_PLANE]++;
        if (!plane_may_hit(o, ray, c->hit.t))
            return;
        g = rt__object_generic_ray(o, ray);
        if (rt__plane_time(&g, &t) && t < c->hit.t) {
            c->hit.t = t;
            c->hit.is_entering = g.dir.z < 0;
            c->hit.surface = 0;
            c->hit.normal = rt_vec3_make(0, 0, 1);
            c->object = o;
            c->is_boolean = 0;
        }
    } else {
        rt_hitinfo hits[RT_MAX_SHAPE_HITS];
        rt_ray g = rt__object_generic_ray(o, ray);
        tr->stats.shape_tests[o->kind]++;
        /* hits come sorted, so the first is this object's closest */
        if (rt__shape_hit(o, &g, hits) > 0 && hits[0].t < c->hit.t) {
            c->hit = hits[0];
            c->object = o;
            c->is_boolean = 0;
        }
    }
}



int rt__scene_closest_deferred(const rt_scene *s, const rt_ray *ray, rt__closest *out,
                               rt__trace *tr)
{
    return rt__scene_closest_skip(s, ray, NULL, out, tr);
}

int rt__scene_closest_skip(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                           rt__closest *out, rt__trace *tr)
{
    closest c;
    size_t i;
    c.hit.t = INFINITY;
    c.object = NULL;
    c.is_boolean = 0;
    for (i = 0; i < s->loose_count; i++)
        if (s->loose[i] != skip)
            rt__closest_test(s->loose[i], ray, tr, &c);
    if (s->bvh.node_count > 0) {
        /* front to back (rt__bvh_descend, rt__bvh_pop) */
        rt__bvh_wait stack[RT_BVH_MAX_DEPTH];
        const rt__bvh_node *nodes = s->bvh.nodes;
        int sp = 0;
        uint32_t node = 0;
        rt__bvh_ray br;
        rt__bvh_ray_init(&br, ray->start, ray->dir);
        if (rt__bvh_enter(&nodes[0], &br, c.hit.t) < INFINITY)
            for (;;) {
                const rt__bvh_node *n = &nodes[node];
                if (n->count > 0) {
                    uint32_t k;
                    for (k = 0; k < n->count; k++)
                        if (s->bvh_objects[n->index + k] != skip)
                            rt__closest_test(s->bvh_objects[n->index + k], ray, tr, &c);
                } else {
                    double tc[2];
                    bvh_enter2(&nodes[node + 1], &nodes[n->index], &br, c.hit.t, tc);
                    if (rt__bvh_descend(node + 1, tc[0], n->index, tc[1], stack, &sp, &node))
                        continue;
                }
                if (!rt__bvh_pop(stack, &sp, c.hit.t, &node))
                    break;
            }
    }
    if (c.object == NULL)
        return 0;
    *out = c;
    return 1;
}

void rt__closest_finish(const rt_ray *ray, rt__closest *c, rt_hitinfo *hit)
{
    if (c->is_boolean) {
        /* collect gave a world normal and the leaf object already */
        c->hit.point = rt_ray_at(ray, c->hit.t);
        c->hit.normal = rt_vec3_normalize(c->hit.normal);
    } else {
        rt__hit_to_world(c->object, ray, &c->hit);
    }
    *hit = c->hit;
}

int rt__scene_closest(const rt_scene *s, const rt_ray *ray, rt_hitinfo *hit, rt__trace *tr)
{
    rt__closest c;
    if (!rt__scene_closest_deferred(s, ray, &c, tr))
        return 0;
    rt__closest_finish(ray, &c, hit);
    return 1;
}

/* What a feeler keeps crossing one surface of `leaf`; 0 when opaque. */
static rt_color crossing(const rt_object *leaf)
{
    return rt__object_material(leaf)->transparency;
}


/* Crossings of one object by a feeler over (0,1): returns 1 when blocked,
 * else filters *keep by what each crossing lets through. */
int rt__shadow_roots(const rt_scene *s, const rt_object *o, double t0, double t1,
                     rt_color *keep)
{
    const double t[2] = { t0, t1 };
    int k;
    for (k = 0; k < 2; k++) {
        if (!(t[k] > 0 && t[k] < 1))
            continue;
        if (!s->has_transparency)
            return 1;
        *keep = rt_color_mul(*keep, crossing(o));
        if (is_black(*keep))
            return 1;
    }
    return 0;
}

int rt__shadow_test(const rt_scene *s, const rt_object *o, const rt_ray *ray, rt__trace *tr,
                    rt_color *keep)
{
    if (!o->casts_shadow)
        return 0;
    if (o->kind == RT_SHAPE_BOOLEAN) {
        size_t f, n, k;
        int inside;
        /* opaque: the first hit decides; else every crossing filters */
        if (!rt__object_collect(o, ray, tr, 0, 0, s->has_transparency ? SIZE_MAX : 1, &f, &n,
                                &inside))
            return 0;
        for (k = f; k < f + n && tr->hits[k].t < 1; k++) {
            if (!s->has_transparency)
                return 1;
            *keep = rt_color_mul(*keep, crossing(tr->hits[k].object));
            if (is_black(*keep))
                return 1;
        }
    } else if (o->kind == RT_SHAPE_SPHERE) {
        /* the times are all a feeler needs: no hit records */
        rt_ray g = rt__object_generic_ray(o, ray);
        double t[2];
        tr->stats.shape_tests[RT_SHAPE_SPHERE]++;
        if (!rt__sphere_roots(&g, &t[0], &t[1]))
            return 0;
        return rt__shadow_roots(s, o, t[0], t[1], keep);
    } else if (o->kind == RT_SHAPE_PLANE) {
        /* a floor meets most feelers' lines: its time alone */
        rt_ray g;
        double t;
        tr->stats.shape_tests[RT_SHAPE_PLANE]++;
        if (!plane_may_hit(o, ray, 1.0))
            return 0;
        g = rt__object_generic_ray(o, ray);
        if (!rt__plane_time(&g, &t))
            return 0;
        return rt__shadow_roots(s, o, t, NAN, keep);
    } else {
        rt_hitinfo hits[RT_MAX_SHAPE_HITS];
        rt_ray g = rt__object_generic_ray(o, ray);
        int n, k;
        tr->stats.shape_tests[o->kind]++;
        n = rt__shape_hit(o, &g, hits);
        for (k = 0; k < n && hits[k].t < 1; k++) {
            if (!s->has_transparency)
                return 1;
            *keep = rt_color_mul(*keep, crossing(o));
            if (is_black(*keep))
                return 1;
        }
    }
    return 0;
}

int rt__scene_shadow(const rt_scene *s, const rt_ray *ray, rt__trace *tr, rt_color *light)
{
    return rt__scene_shadow_skip(s, ray, NULL, tr, light);
}

/* The loose objects, then the objects of the feeler's cell of buffer lb,
 * for rt__scene_shadow_light.  The slab set-up is made only when the cell
 * lists any object: from `inv` (inv[0], inv[RT_PACKET_MAX],
 * inv[2 * RT_PACKET_MAX]: a lane of rt__feeler_cells) or, when NULL, by
 * rt__bvh_ray_init.  A loose plane is dismissed inline when plane_may_hit
 * proves it missed (the same verdict as rt__shadow_test).  Inlined into both
 * callers: called per feeler, its register saves and restores were a fifth
 * of its cost. */
/* rt__bvh_enter(n, r, tmax) < INFINITY without r->near, r->far: each
 * axis's near and far plane picked by inv's sign, as they are (the same
 * products, so the same verdict; NaN from 0 · ∞ constrains nothing, as
 * there).  Setting up near and far per feeler cost more than the selects. */
static inline int enters_by_sign(const rt__bvh_node *n, const rt__bvh_ray *r, double tmax)
{
    const float *f = n->lo;    /* lo[0..2] then hi[0..2] */
    double t0 = 0, t1 = tmax;
    int a;
    for (a = 0; a < 3; a++) {
        double lo = (f[a] - r->o[a]) * r->inv[a], hi = (f[3 + a] - r->o[a]) * r->inv[a];
        double tn = r->inv[a] < 0 ? hi : lo;
        double tf = (r->inv[a] < 0 ? lo : hi) * RT_BVH_SLAB_SLACK;
        if (tn > t0) t0 = tn;
        if (tf < t1) t1 = tf;
    }
    return t0 <= t1;
}
/* A loose object a feeler toward the light need not test: the one it
 * leaves, or a plane it provably does not cross before t = 1 (counted as
 * the plane test it is). */
static inline int loose_dismissed(const rt_object *o, const rt_object *skip, const rt_ray *ray,
                                  rt__trace *tr)
{
    if (o == skip)
        return 1;
    if (o->kind == RT_SHAPE_PLANE && o->casts_shadow && !plane_may_hit(o, ray, 1.0)) {
        tr->stats.shape_tests[RT_SHAPE_PLANE]++;
        return 1;
    }
    return 0;
}


#if defined(__GNUC__)
#  define RT_SCENE_INLINE __attribute__((always_inline)) inline
#else
#  define RT_SCENE_INLINE inline
#endif
static RT_SCENE_INLINE int shadow_cell(const rt_scene *s, const rt_ray *ray,
                                       const rt__light_buffer *lb, uint32_t cell,
                                       const double *inv, const rt_object *skip,
                                       rt__trace *tr, rt_color *color, int filter)
{
    rt_color keep = rt_color_make(1, 1, 1);
    rt__bvh_ray br;
    uint32_t k = lb->start[cell], end = lb->start[cell + 1];
    size_t i;
    int a;
    /* the loose objects: first those dismissed without a call (the
     * common case: the floor, which a feeler above it does not cross),
     * then from the first one that needs its test (a loop with calls in it
     * moved a dozen registers in and out around it for every feeler) */
    for (i = 0; i < s->loose_count && loose_dismissed(s->loose[i], skip, ray, tr); i++)
        ;
    if (i < s->loose_count)
        for (; i < s->loose_count; i++)
            if (!loose_dismissed(s->loose[i], skip, ray, tr) &&
                rt__shadow_test(s, s->loose[i], ray, tr, &keep))
                return 1;
    if (k == end) {
        *color = filter ? rt_color_mul(*color, keep) : keep;
        return 0;
    }
    if (inv == NULL) {
        rt__bvh_ray_init(&br, ray->start, ray->dir);    /* (3 divisions) */
    } else {
        br.o[0] = ray->start.x; br.o[1] = ray->start.y; br.o[2] = ray->start.z;
        for (a = 0; a < 3; a++)
            br.inv[a] = inv[a * RT_PACKET_MAX];     /* (near, far: not read) */
    }
    /* in increasing index: the order of the BVH's depth-first walk, so the
     * filtered light is the same product */
    for (; k < end; k++) {
        const rt_object *o = s->bvh_objects[lb->items[k]];
        if (o == skip || !enters_by_sign(&s->light_buffers.boxes[lb->items[k]], &br, 1.0))
            continue;
        if (rt__shadow_test(s, o, ray, tr, &keep))
            return 1;
    }
    *color = filter ? rt_color_mul(*color, keep) : keep;
    return 0;
}

int rt__scene_shadow_light(const rt_scene *s, const rt_ray *ray, size_t light,
                           const rt_object *skip, rt__trace *tr, rt_color *color)
{
    uint32_t cell;
    if (s->light_buffers.per_light == NULL)
        return rt__scene_shadow_skip(s, ray, skip, tr, color);
    /* the feeler ends at the light: its direction seen from there */
    cell = rt__light_buffer_cell(rt_vec3_neg(ray->dir));
    if (cell == RT_LIGHT_BUFFER_NO_CELL)
        return rt__scene_shadow_skip(s, ray, skip, tr, color);
    return shadow_cell(s, ray, &s->light_buffers.per_light[light], cell, NULL, skip, tr, color, 1);
}

/* For n feelers with directions d[0..2][i], the parts of
 * rt__light_buffer_cell(−d) that vector loops do well, by its operations
 * lane by lane (src/core/vector.h): base[i] = RES² · face (−1 for
 * RT_LIGHT_BUFFER_NO_CELL) and the face coordinates' scaled values fu[i],
 * fv[i] before truncation (rt__light_buffer_cell_at finishes); and inv[a][i],
 * the reciprocals of rt__bvh_ray_init.  gcc 12 vectorizes only plain selects
 * of doubles, and it moves an operation on a select's result into the arms
 * (a division, an addition of a constant), after which it vectorizes
 * nothing: hence the selects first, on loaded values, then the divisions,
 * then the arithmetic.  The face's axis is picked by the scalar routine's
 * tie rule as weights e0, e1, e2 (one of them 1: exact blends of the finite
 * components).  Lanes without a cell compute garbage that no one reads (rt
 * makes no promise about floating-point flags). */
static RT_VECTOR_CLONES void feeler_lanes(int n, const double *restrict dx,
                                          const double *restrict dy, const double *restrict dz,
                                          double *restrict base, double *restrict fu,
                                          double *restrict fv, double *restrict ix,
                                          double *restrict iy, double *restrict iz)
{
    const double half = 0.5 * RT_LIGHT_BUFFER_RES;
    double k[RT_PACKET_MAX], f0[RT_PACKET_MAX], f1[RT_PACKET_MAX], fs[RT_PACKET_MAX];
    int i;
    for (i = 0; i < n; i++) {
        double x = -dx[i], y = -dy[i], z = -dz[i];
        double ax = fabs(x), ay = fabs(y), az = fabs(z);
        double m1 = ay >= az ? ay : az, m0 = ax >= az ? ax : m1;
        double w1 = ay >= az ? y : z, w0 = ax >= az ? x : w1, w = ax >= ay ? w0 : w1;
        double e0 = ax >= ay ? 1.0 : 0.0, e1 = ay >= az ? 1.0 : 0.0;
        e0 = ax >= az ? e0 : 0.0;
        f0[i] = e0;
        f1[i] = e0 > 0 ? 0.0 : e1;
        fs[i] = w > 0 ? 0.0 : 1.0;      /* the positive or negative face */
        k[i] = ax >= ay ? m0 : m1;
        ix[i] = ax >= DBL_MIN ? dx[i] : 1.0;
        iy[i] = ay >= DBL_MIN ? dy[i] : 1.0;
        iz[i] = az >= DBL_MIN ? dz[i] : 1.0;
    }
    for (i = 0; i < n; i++) {
        k[i] = half / k[i];
        ix[i] = 1.0 / ix[i];
        iy[i] = 1.0 / iy[i];
        iz[i] = 1.0 / iz[i];
    }
    for (i = 0; i < n; i++) {
        double x = -dx[i], y = -dy[i], z = -dz[i];
        double ax = fabs(x), ay = fabs(y), az = fabs(z);
        double e0 = f0[i], e1 = f1[i], e2 = 1 - e0 - e1;
        double m = e0 * ax + e1 * ay + e2 * az;
        double u = e0 * y + e1 * z + e2 * x, v = e0 * z + e1 * x + e2 * y;
        double face = 2 * (e1 + 2 * e2) + fs[i];
        double ok = ax <= DBL_MAX ? 1.0 : 0.0;
        ok = ay <= DBL_MAX ? ok : 0.0;
        ok = az <= DBL_MAX ? ok : 0.0;
        ok = m > 0 ? ok : 0.0;
        ok = k[i] <= DBL_MAX ? ok : 0.0;
        fu[i] = u * k[i] + half;
        fv[i] = v * k[i] + half;
        /* (a product, not a select: gcc would move the face's arithmetic
         * into the select's arm) */
        base[i] = face * (RT_LIGHT_BUFFER_RES * RT_LIGHT_BUFFER_RES) * ok + (ok - 1);
    }
    for (i = 0; i < n; i++) {
        ix[i] = fabs(dx[i]) >= DBL_MIN ? ix[i] : copysign(INFINITY, dx[i]);
        iy[i] = fabs(dy[i]) >= DBL_MIN ? iy[i] : copysign(INFINITY, dy[i]);
        iz[i] = fabs(dz[i]) >= DBL_MIN ? iz[i] : copysign(INFINITY, dz[i]);
    }
}

void rt__feeler_cells(int n, const double *const dir[3], uint32_t *cell,
                      double inv[3][RT_PACKET_MAX])
{
    double base[RT_PACKET_MAX], fu[RT_PACKET_MAX], fv[RT_PACKET_MAX];
    int i;
    feeler_lanes(n, dir[0], dir[1], dir[2], base, fu, fv, inv[0], inv[1], inv[2]);
    for (i = 0; i < n; i++)
        cell[i] = base[i] < 0 ? RT_LIGHT_BUFFER_NO_CELL
                              : (uint32_t)base[i] + rt__light_buffer_cell_at(fu[i], fv[i]);
}

void rt__scene_shadow_light_packet(const rt_scene *s, const rt_ray *rays,
                                   const double *const dir[3], const rt_object *const *skip,
                                   int n, size_t light, rt__trace *tr, rt_color *keep,
                                   int *blocked)
{
    const rt__light_buffer *lb;
    double inv[3][RT_PACKET_MAX];
    uint32_t cell[RT_PACKET_MAX];
    int i;
    /* (the filter of a white light is exactly what gets through: 1 · x = x) */
    if (s->light_buffers.per_light == NULL) {
        for (i = 0; i < n; i++) {
            keep[i] = rt_color_make(1, 1, 1);
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip[i], tr, &keep[i]);
        }
        return;
    }
    lb = &s->light_buffers.per_light[light];
    rt__feeler_cells(n, dir, cell, inv);
    for (i = 0; i < n; i++)
        if (cell[i] == RT_LIGHT_BUFFER_NO_CELL) {
            keep[i] = rt_color_make(1, 1, 1);
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip[i], tr, &keep[i]);
        } else {
            blocked[i] = shadow_cell(s, &rays[i], lb, cell[i], &inv[0][i], skip[i], tr,
                                     &keep[i], 0);
        }
}

int rt__scene_shadow_skip(const rt_scene *s, const rt_ray *ray, const rt_object *skip,
                          rt__trace *tr, rt_color *light)
{
    rt_color keep = rt_color_make(1, 1, 1);
    size_t i;
    for (i = 0; i < s->loose_count; i++)
        if (s->loose[i] != skip && rt__shadow_test(s, s->loose[i], ray, tr, &keep))
            return 1;
    if (s->bvh.node_count > 0) {
        /* any order will do; stop at the first opaque blocker */
        uint32_t stack[RT_BVH_MAX_DEPTH];
        int sp = 0;
        uint32_t node = 0;
        rt__bvh_ray br;
        rt__bvh_ray_init(&br, ray->start, ray->dir);
        for (;;) {
            const rt__bvh_node *n = &s->bvh.nodes[node];
            if (rt__bvh_enter(n, &br, 1.0) < INFINITY) {
                if (n->count > 0) {
                    uint32_t k;
                    for (k = 0; k < n->count; k++) {
                        const rt_object *o = s->bvh_objects[n->index + k];
                        if (o != skip && rt__shadow_test(s, o, ray, tr, &keep))
                            return 1;
                    }
                } else {
                    stack[sp++] = n->index;
                    node = node + 1;
                    continue;
                }
            }
            if (sp == 0)
                break;
            node = stack[--sp];
        }
    }
    *light = rt_color_mul(*light, keep);
    return 0;
}

rt_status rt_scene_closest_hit(const rt_scene *scene, const rt_ray *ray,
                               rt_hitinfo *hit, int *found)
{
    if (scene == NULL || ray == NULL || hit == NULL || found == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    rt__trace tr;
    rt_hitinfo h;
    rt_status st;
    rt__trace_init(&tr);
    *found = 0;
    if (rt__scene_closest(scene, ray, &h, &tr)) {
        *hit = h;
        *found = 1;
    }
    st = tr.status;
    rt__trace_release(&tr);
    if (st != RT_OK)
        *found = 0;
    return st;
}

rt_status rt_scene_occluded(const rt_scene *scene, const rt_ray *ray, int *occluded)
{
    if (scene == NULL || ray == NULL || occluded == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    rt__trace tr;
    rt_status st;
    rt_color light = rt_color_make(1, 1, 1);
    rt__trace_init(&tr);
    *occluded = rt__scene_shadow(scene, ray, &tr, &light) || is_black(light);
    st = tr.status;
    rt__trace_release(&tr);
    return st;
}
