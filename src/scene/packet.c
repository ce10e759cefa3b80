/* Packets of rays through the BVH: the closest hits of a camera's rays
 * through neighbouring pixels (one start point), and the shadow feelers of
 * neighbouring hit points toward one light.  The BVH's inner nodes are
 * tested once for the whole packet instead of once per ray.
 *
 * All rays share, on every axis, the sign of the direction (so the same
 * face of a box is met first).  A ray's slab test computes
 * tn = fl(fl(f − o)·inv) and tf = fl(fl(fl(f − o)·inv)·SLACK) (bvh.h).  For
 * a fixed box both are monotone in o and in inv (rounding is monotone), so
 * the smallest tn and the largest tf over the packet come from an end of
 * the interval of start points (which end: by the sign of inv) and an end
 * of the interval of reciprocals (by the sign of f − o).  A node the packet
 * test rejects is therefore rejected by every ray's own test: nothing any
 * ray would have found is lost, and no tolerance is added.  At a leaf each
 * ray makes its own slab test and its own shape tests, exactly as one ray
 * alone would (a leaf's box lies inside its ancestors'). */
#include <math.h>
#include "scene/scene.h"

typedef struct packet {
    double o_near[3], o_far[3];    /* the start coordinate giving the least
                                      tn, the greatest tf                   */
    double inv_lo[3], inv_hi[3];   /* smallest and largest reciprocal        */
    int near[3], far[3];           /* as in rt__bvh_ray, common to all rays */
} packet;

/* Entry time of the packet into node n over [0, tmax], or +inf when no ray
 * of the packet can meet it (see the top of the file). */
static double packet_enter(const rt__bvh_node *n, const packet *p, double tmax)
{
    const float *f = n->lo;
    double t0 = 0, t1 = tmax;
    int a;
    for (a = 0; a < 3; a++) {
        double dn = f[p->near[a]] - p->o_near[a];
        double df = f[p->far[a]] - p->o_far[a];
        double tn = dn * (dn >= 0 ? p->inv_lo[a] : p->inv_hi[a]);
        double tf = df * (df >= 0 ? p->inv_hi[a] : p->inv_lo[a]) * RT_BVH_SLAB_SLACK;
        if (tn > t0) t0 = tn;
        if (tf < t1) t1 = tf;
    }
    return t0 <= t1 ? t0 : INFINITY;
}

/* Builds the packet of rays[0..n) (prepared in br); 0 when they do not
 * share a direction sign on some axis, or a direction component is too
 * small for a finite reciprocal (then the rays are traced one by one). */
static int packet_make(packet *p, const rt__bvh_ray *br, int n)
{
    double o_lo[3], o_hi[3];
    int i, a;
    for (a = 0; a < 3; a++) {
        p->near[a] = br[0].near[a];
        p->far[a] = br[0].far[a];
        p->inv_lo[a] = p->inv_hi[a] = br[0].inv[a];
        o_lo[a] = o_hi[a] = br[0].o[a];
    }
    for (i = 0; i < n; i++)
        for (a = 0; a < 3; a++) {
            double v = br[i].inv[a], o = br[i].o[a];
            if (br[i].near[a] != p->near[a] || !isfinite(v))
                return 0;
            if (v < p->inv_lo[a]) p->inv_lo[a] = v;
            if (v > p->inv_hi[a]) p->inv_hi[a] = v;
            if (o < o_lo[a]) o_lo[a] = o;
            if (o > o_hi[a]) o_hi[a] = o;
        }
    for (a = 0; a < 3; a++) {
        /* f − o is least at the greatest o: with inv > 0 that gives the
         * least tn and (at the least o) the greatest tf; inv < 0 swaps */
        int pos = p->inv_lo[a] > 0;
        p->o_near[a] = pos ? o_hi[a] : o_lo[a];
        p->o_far[a] = pos ? o_lo[a] : o_hi[a];
    }
    return 1;
}

/* Most spread of a shadow packet's start points, in units of the feelers'
 * length along each axis (o_hi − o_lo)·|inv|, for which the packet test is
 * used.  The packet bounds every combination of start point and direction,
 * so on an axis where the spread is large against the direction the test
 * passes nearly every box; then one feeler at a time is cheaper.  (Speed
 * only: the packet test is conservative for any spread.) */
#define RT_PACKET_SPREAD_MAX 0.0625

static int packet_is_tight(const packet *p)
{
    int a;
    for (a = 0; a < 3; a++) {
        /* o_near and o_far are the two ends of the start points' interval;
         * the reciprocals all have one sign, the largest magnitude at an end */
        double width = fabs(p->o_near[a] - p->o_far[a]);
        double inv = p->inv_lo[a] > 0 ? p->inv_hi[a] : -p->inv_lo[a];
        if (width * inv > RT_PACKET_SPREAD_MAX)
            return 0;
    }
    return 1;
}

static double farthest_best(const rt__closest *c, int n)
{
    double m = c[0].hit.t;
    int i;
    for (i = 1; i < n; i++)
        if (c[i].hit.t > m) m = c[i].hit.t;
    return m;
}

void rt__scene_closest_packet(const rt_scene *s, const rt_ray *rays, int n, rt__closest *out,
                              int *found, rt__trace *tr)
{
    rt__bvh_ray br[RT_PACKET_MAX];
    packet p;
    const rt__bvh_node *nodes = s->bvh.nodes;
    rt__bvh_wait stack[RT_BVH_MAX_DEPTH];
    int sp = 0, i;
    uint32_t node = 0;
    double tmax;

    if (n < 2 || n > RT_PACKET_MAX || s->bvh.node_count == 0) {
        for (i = 0; i < n; i++)
            found[i] = rt__scene_closest_deferred(s, &rays[i], &out[i], tr);
        return;
    }
    for (i = 0; i < n; i++)
        rt__bvh_ray_init(&br[i], rays[i].start, rays[i].dir);
    if (!packet_make(&p, br, n)) {
        for (i = 0; i < n; i++)
            found[i] = rt__scene_closest_deferred(s, &rays[i], &out[i], tr);
        return;
    }
    for (i = 0; i < n; i++) {
        size_t k;
        out[i].hit.t = INFINITY;
        out[i].object = NULL;
        out[i].is_boolean = 0;
        for (k = 0; k < s->loose_count; k++)
            rt__closest_test(s->loose[k], &rays[i], tr, &out[i]);
    }
    /* front to back as in rt__scene_closest_skip, with the packet's entry
     * times and the farthest of its best hits as the cut-off */
    tmax = farthest_best(out, n);
    if (packet_enter(&nodes[0], &p, tmax) < INFINITY)
        for (;;) {
            const rt__bvh_node *nd = &nodes[node];
            if (nd->count > 0) {
                for (i = 0; i < n; i++) {
                    uint32_t k;
                    if (rt__bvh_enter(nd, &br[i], out[i].hit.t) == INFINITY)
                        continue;
                    for (k = 0; k < nd->count; k++)
                        rt__closest_test(s->bvh_objects[nd->index + k], &rays[i], tr, &out[i]);
                }
                tmax = farthest_best(out, n);
            } else if (rt__bvh_descend(node + 1, packet_enter(&nodes[node + 1], &p, tmax),
                                       nd->index, packet_enter(&nodes[nd->index], &p, tmax),
                                       stack, &sp, &node)) {
                continue;
            }
            if (!rt__bvh_pop(stack, &sp, tmax, &node))
                break;
        }
    for (i = 0; i < n; i++)
        found[i] = out[i].object != NULL;
}

void rt__scene_shadow_packet(const rt_scene *s, const rt_ray *rays,
                             const rt_object *const *skip, int n, rt__trace *tr,
                             rt_color *light, int *blocked)
{
    rt__bvh_ray br[RT_PACKET_MAX];
    rt_color keep[RT_PACKET_MAX];
    int active[RT_PACKET_MAX];
    packet p;
    const rt__bvh_node *nodes = s->bvh.nodes;
    uint32_t stack[RT_BVH_MAX_DEPTH];
    int sp = 0, i, left = 0;
    uint32_t node = 0;

    if (n < 2 || n > RT_PACKET_MAX || s->bvh.node_count == 0) {
        for (i = 0; i < n; i++)
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip ? skip[i] : NULL, tr, &light[i]);
        return;
    }
    for (i = 0; i < n; i++)
        rt__bvh_ray_init(&br[i], rays[i].start, rays[i].dir);
    if (!packet_make(&p, br, n) || !packet_is_tight(&p)) {
        for (i = 0; i < n; i++)
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip ? skip[i] : NULL, tr, &light[i]);
        return;
    }
    /* the loose objects first, per feeler, as rt__scene_shadow_skip does */
    for (i = 0; i < n; i++) {
        const rt_object *sk = skip ? skip[i] : NULL;
        size_t k;
        keep[i] = rt_color_make(1, 1, 1);
        blocked[i] = 0;
        for (k = 0; k < s->loose_count && !blocked[i]; k++)
            if (s->loose[k] != sk && rt__shadow_test(s, s->loose[k], &rays[i], tr, &keep[i]))
                blocked[i] = 1;
        active[i] = !blocked[i];
        left += active[i];
    }
    /* depth first, left child first: every feeler meets its leaves in the
     * order one feeler alone would, so filtered light is the same product */
    while (left > 0) {
        const rt__bvh_node *nd = &nodes[node];
        if (packet_enter(nd, &p, 1.0) < INFINITY) {
            if (nd->count > 0) {
                for (i = 0; i < n; i++) {
                    uint32_t k;
                    if (!active[i] || rt__bvh_enter(nd, &br[i], 1.0) == INFINITY)
                        continue;
                    for (k = 0; k < nd->count; k++) {
                        const rt_object *o = s->bvh_objects[nd->index + k];
                        if (o != (skip ? skip[i] : NULL) &&
                            rt__shadow_test(s, o, &rays[i], tr, &keep[i])) {
                            blocked[i] = 1;
                            active[i] = 0;
                            left--;
                            break;
                        }
                    }
                }
            } else {
                stack[sp++] = nd->index;
                node = node + 1;
                continue;
            }
        }
        if (sp == 0)
            break;
        node = stack[--sp];
    }
    for (i = 0; i < n; i++)
        if (!blocked[i])
            light[i] = rt_color_mul(light[i], keep[i]);
}
