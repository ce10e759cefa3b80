/* Boolean (CSG) objects: hit lists merged by inside/outside bookkeeping. */
#include <float.h>
#include <stdint.h>
#include <string.h>
#include "scene/object.h"
#include "scene/enter2.h"

/* Forced inlining: a leaf operand's hits are collected in its boolean's
 * frame (a recursive call's entry and exit cost a leaf more than its
 * bookkeeping). */
#if defined(__GNUC__)
#  define RT_CSG_INLINE __attribute__((always_inline)) inline
#else
#  define RT_CSG_INLINE inline
#endif

/*
 * Coincident surfaces (a cube minus an equal cube, a cylinder cut flush with
 * a face) give hits whose times differ only by rounding: the operands reach
 * the same surface through different transforms and solvers, each a few ulps
 * off.  Events closer than RT_CSG_TIE_REL · |t| are one event: all their
 * inside/outside changes are applied together and at most one hit comes out,
 * so equal faces cancel instead of speckling.  64 ulps covers the solvers'
 * error (≤ 4 ulps on well-conditioned hits) plus a few affine maps' rounding.
 */
#define RT_CSG_TIE_REL (64 * DBL_EPSILON)

static int has_inside(const rt_object *o)
{
    switch (o->kind) {
    case RT_SHAPE_SQUARE:
    case RT_SHAPE_DISK:
        return 0;
    case RT_SHAPE_TAPERED_CYLINDER:
        return o->flags == 0;
    default:
        return 1;
    }
}

rt_status rt_object_create_csg(rt_csg_op op, rt_object *a, rt_object *b, rt_object **out)
{
    rt_object *o;
    rt__csg *csg;
    if (a == NULL || b == NULL || out == NULL || a == b)
        return RT_ERR_INVALID_ARGUMENT;
    if (op != RT_CSG_UNION && op != RT_CSG_INTERSECTION && op != RT_CSG_DIFFERENCE)
        return RT_ERR_INVALID_ARGUMENT;
    if (!has_inside(a) || !has_inside(b))
        return RT_ERR_INVALID_ARGUMENT;
    if (a->owned || b->owned)
        return RT_ERR_ALREADY_OWNED;
    o = rt__malloc_sized(sizeof *o);   /* freed by rt__object_free */
    csg = rt__malloc(sizeof *csg);
    if (o == NULL || csg == NULL) {
        rt__free_sized(o, sizeof *o);
        rt__free(csg);
        return RT_ERR_OUT_OF_MEMORY;
    }
    rt__object_init(o, RT_SHAPE_BOOLEAN);
    csg->op = op;
    csg->a = a;
    csg->b = b;
    /* operands are frozen from here on, so their bounds are too */
    {
        rt_box ba = rt__object_solid_bounds(a), bb = rt__object_solid_bounds(b);
        rt__bvh_node_from_box(&csg->box_a, &ba);
        rt__bvh_node_from_box(&csg->box_b, &bb);
    }
    o->u.csg = csg;
    a->owned = b->owned = 1;
    a->frozen = b->frozen = 1;   /* operands change only through the whole */
    *out = o;
    return RT_OK;
}

static int combine(rt_csg_op op, int in_a, int in_b)
{
    switch (op) {
    case RT_CSG_UNION:        return in_a || in_b;
    case RT_CSG_INTERSECTION: return in_a && in_b;
    default:                  return in_a && !in_b;
    }
}

/*
 * Merges a = h[ia .. ia+na) and b = h[ib .. ib+nb) of boolean object o into
 * h[out ..), returning the count.  `in_a`, `in_b`: whether the ray starts
 * inside each operand.  Ties (see RT_CSG_TIE_REL) are resolved by a fixed
 * rule: the state change of the whole group decides whether a hit is
 * emitted; the hit is the first event of the group that alone would make
 * the same change (else the last).  The hits come out in o's parent space:
 * with `normals`, each normal is taken out through o's CTM (a cut face of a
 * difference turned to face out of the result); without, normals are not
 * set.  At most `limit` hits come out: the first ones of the whole list.
 * Written field by field: a struct assignment became a `rep movs`, whose
 * start-up cost was the largest single item of the merge.
 */
static size_t merge(const rt_object *o, rt_hitinfo *h, size_t ia, size_t na, size_t ib,
                    size_t nb, size_t out, int in_a, int in_b, int normals, size_t limit)
{
    const rt_csg_op op = o->u.csg->op;
    size_t i = 0, j = 0, m = 0;
    int res = combine(op, in_a, in_b);
    while ((i < na || j < nb) && m < limit) {
        /* the group starts at the earliest pending event */
        double t0 = (j >= nb || (i < na && h[ia + i].t <= h[ib + j].t)) ? h[ia + i].t : h[ib + j].t;
        double tol = RT_CSG_TIE_REL * fabs(t0);
        int pre_a = in_a, pre_b = in_b, after;
        size_t gi = i, gj = j, chosen = 0;
        int chosen_from_b = -1;
        for (;;) {
            int take_a = i < na && h[ia + i].t - t0 <= tol;
            int take_b = j < nb && h[ib + j].t - t0 <= tol;
            if (!take_a && !take_b)
                break;
            if (take_a && take_b)
                take_a = h[ia + i].t <= h[ib + j].t;
            if (take_a) in_a = h[ia + i++].is_entering;
            else        in_b = h[ib + j++].is_entering;
        }
        after = combine(op, in_a, in_b);
        if (after != res) {
            /* pick the responsible event: first in the group (in list
             * order, a before b) whose change alone gives `after` */
            rt_hitinfo *to = &h[out + m];
            const rt_hitinfo *from;
            size_t k;
            for (k = gi; k < i && chosen_from_b < 0; k++)
                if (combine(op, h[ia + k].is_entering, pre_b) == after) {
                    chosen = ia + k;
                    chosen_from_b = 0;
                }
            for (k = gj; k < j && chosen_from_b < 0; k++)
                if (combine(op, pre_a, h[ib + k].is_entering) == after) {
                    chosen = ib + k;
                    chosen_from_b = 1;
                }
            if (chosen_from_b < 0) {
                chosen_from_b = j > gj;
                chosen = chosen_from_b ? ib + j - 1 : ia + i - 1;
            }
            from = &h[chosen];
            to->t = from->t;
            to->is_entering = after;
            to->surface = from->surface;
            to->object = from->object;
            if (normals) {
                rt_vec3 n = from->normal;
                if (op == RT_CSG_DIFFERENCE && chosen_from_b)
                    n = rt_vec3_neg(n);
                to->normal = rt__object_normal_out(o, n);
            }
            m++;
        }
        res = after;
    }
    return m;
}

/*
 * merge() when the result follows one operand's state alone (the other's
 * fixed state makes `combine` the identity in it: a ∪ b or a − b with the
 * ray never in b, a ∩ b with the ray always in b, and the same for b with
 * a in a union or an intersection) and that operand is not a difference's
 * cut: its list h[ia .. ia+na) merged into h[out ..), which may be h[ia ..]
 * itself (each group gives at most one hit, written at or before the
 * group's first).  The same groups, choices and hits as merge() with the
 * other list empty; returns the count.
 */
static RT_CSG_INLINE size_t merge_one(const rt_object *o, rt_hitinfo *h, size_t ia, size_t na,
                                       size_t out, int in, int normals, size_t limit)
{
    size_t i = 0, m = 0;
    int res = in;
    while (i < na && m < limit) {
        double t0 = h[ia + i].t;
        double tol = RT_CSG_TIE_REL * fabs(t0);
        size_t gi = i, k, chosen;
        while (i < na && h[ia + i].t - t0 <= tol)
            in = h[ia + i++].is_entering;
        if (in != res) {
            /* merge's choice: the first event whose change alone gives
             * `in` (the group's last one has it, so one is found) */
            const rt_hitinfo *from;
            rt_hitinfo *to = &h[out + m];
            double t;
            int surface;
            const rt_object *leaf;
            for (k = gi; h[ia + k].is_entering != in; k++)
                ;
            chosen = ia + k;
            from = &h[chosen];
            t = from->t;        /* (read before `to`, which may be `from`) */
            surface = from->surface;
            leaf = from->object;
            if (normals)
                to->normal = rt__object_normal_out(o, from->normal);
            to->t = t;
            to->is_entering = in;
            to->surface = surface;
            to->object = leaf;
            m++;
        }
        res = in;
    }
    return m;
}

/* Room for `need` scratch hits: the test inline, the growth out of line. */
static int reserve(rt__trace *tr, size_t need)
{
    return need <= tr->capacity || rt__trace_reserve(tr, need);
}

/* A leaf's hits for its generic ray g, written by the shape straight into
 * the scratch at base (room is made for the most any shape gives) and
 * completed there: the leaf, and the normal in the parent space (no
 * local array copied into place). */
static RT_CSG_INLINE int collect_leaf(const rt_object *o, const rt_ray *g, rt__trace *tr,
                                      size_t base, int normals, size_t *first, size_t *count,
                                      int *inside)
{
    rt_hitinfo *h;
    int n, i;
    tr->stats.shape_tests[o->kind]++;
    if (!reserve(tr, base + RT_MAX_SHAPE_HITS))
        return 0;
    h = &tr->hits[base];
    n = rt__shape_hit(o, g, h);
    for (i = 0; i < n; i++) {
        h[i].object = o;
        if (normals)
            h[i].normal = rt__object_normal_out(o, h[i].normal);
    }
    *first = base;
    *count = (size_t)n;
    /* with no crossing the ray is wholly inside or outside: only the
     * plane's half-space is unbounded enough to contain a whole ray */
    *inside = n > 0 ? !h[0].is_entering : (o->kind == RT_SHAPE_PLANE && g->start.z < 0);
    return 1;
}

/* rt__object_collect of a boolean's operand x (whole list) for the
 * boolean's local ray, a leaf's hits collected here (RT_CSG_INLINE). */
static RT_CSG_INLINE int collect_operand(const rt_object *x, const rt_ray *local, rt__trace *tr,
                                         size_t base, int normals, size_t *first,
                                         size_t *count, int *inside)
{
    if (x->kind != RT_SHAPE_BOOLEAN) {
        rt_ray g = rt__object_generic_ray(x, local);
        return collect_leaf(x, &g, tr, base, normals, first, count, inside);
    }
    return rt__object_collect(x, local, tr, base, normals, SIZE_MAX, first, count, inside);
}

int rt__object_collect(const rt_object *o, const rt_ray *ray, rt__trace *tr, size_t base,
                       int normals, size_t limit, size_t *first, size_t *count, int *inside)
{
    rt_ray local = rt__object_generic_ray(o, ray);
    rt__bvh_ray br;
    double te[2];
    const rt__csg *g;
    size_t fa, na, fb, nb, out;
    int in_a, in_b, meets_a, meets_b;
    if (o->kind != RT_SHAPE_BOOLEAN)
        return collect_leaf(o, &local, tr, base, normals, first, count, inside);
    tr->stats.shape_tests[RT_SHAPE_BOOLEAN]++;
    /* An operand whose box the ray (t >= 0) misses has no hits and the ray
     * does not start inside it; the slab test is conservative, so this
     * changes no result, only skips work. */
    g = o->u.csg;
    rt__bvh_ray_init(&br, local.start, local.dir);
    bvh_enter2(&g->box_a, &g->box_b, &br, INFINITY, te);
    meets_a = te[0] < INFINITY;
    fa = fb = base;
    na = nb = 0;
    in_a = in_b = 0;
    if (!meets_a && g->op != RT_CSG_UNION) {
        *first = base;
        *count = 0;              /* a ∩ b and a − b lie inside a */
        *inside = 0;
        return 1;
    }
    meets_b = te[1] < INFINITY;
    if (!meets_b && g->op == RT_CSG_INTERSECTION) {
        *first = base;
        *count = 0;              /* a ∩ b lies inside b */
        *inside = 0;
        return 1;
    }
    /* a's list where it lands, b's after it (the scratch a used beyond
     * its list is free again), the merged list after b's */
    /* an operand's whole list: every event can change the result */
    if (meets_a &&
        !collect_operand(g->a, &local, tr, base, normals, &fa, &na, &in_a))
        return 0;
    if (na == 0 && !in_a && g->op != RT_CSG_UNION) {
        /* the ray is never in a, so never in a ∩ b or a − b: b cannot
         * matter (the merge would give no hit, and not inside) */
        *first = base;
        *count = 0;
        *inside = 0;
        return 1;
    }
    fb = fa + na;
    if (meets_b &&
        !collect_operand(g->b, &local, tr, fb, normals, &fb, &nb, &in_b))
        return 0;
    *inside = combine(g->op, in_a, in_b);
    /* One list empty: when the other operand's state then decides nothing
     * the result has no hits (merge would emit none); when it decides
     * alone, its list is merged in place (merge_one). */
    if (nb == 0 || na == 0) {
        int lone = nb == 0 ? in_b : in_a;
        int c0 = nb == 0 ? combine(g->op, 0, lone) : combine(g->op, lone, 0);
        int c1 = nb == 0 ? combine(g->op, 1, lone) : combine(g->op, lone, 1);
        if (c0 == c1) {
            *first = base;
            *count = 0;
            return 1;
        }
        if (nb == 0 && c1) {
            *first = fa;
            *count = merge_one(o, tr->hits, fa, na, fa, in_a, normals, limit);
            return 1;
        }
        if (na == 0 && c1) {    /* (never a difference: there it is !b) */
            *first = fb;
            *count = merge_one(o, tr->hits, fb, nb, fb, in_b, normals, limit);
            return 1;
        }
    }
    out = fb + nb;
    if (!reserve(tr, out + na + nb))
        return 0;
    *first = out;
    *count = merge(o, tr->hits, fa, na, fb, nb, out, in_a, in_b, normals, limit);
    return 1;
}
