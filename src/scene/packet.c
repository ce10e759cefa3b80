/* Closest hits of a packet of rays from one start point (a camera's rays
 * through neighbouring pixels): the BVH's inner nodes are tested once for
 * the whole packet instead of once per ray.
 *
 * All rays share the start o and, on every axis, the sign of the direction
 * (so the same face of a box is met first).  A ray's slab test computes
 * tn = fl(fl(f − o)·inv) and tf = fl(fl(fl(f − o)·inv)·SLACK) (bvh.h); for
 * a fixed box both are monotone in inv, so the smallest tn and the largest
 * tf over the packet come from its smallest or largest reciprocal, picked
 * by the sign of f − o.  A node the packet test rejects is therefore
 * rejected by every ray's own test: nothing any ray would have found is
 * lost, and no tolerance is added.  At a leaf each ray makes its own slab
 * test and its own shape tests, exactly as in one-by-one traversal. */
#include <math.h>
#include "scene/scene.h"

typedef struct packet {
    double o[3];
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
        double dn = f[p->near[a]] - p->o[a];
        double df = f[p->far[a]] - p->o[a];
        double tn = dn * (dn >= 0 ? p->inv_lo[a] : p->inv_hi[a]);
        double tf = df * (df >= 0 ? p->inv_hi[a] : p->inv_lo[a]) * RT_BVH_SLAB_SLACK;
        if (tn > t0) t0 = tn;
        if (tf < t1) t1 = tf;
    }
    return t0 <= t1 ? t0 : INFINITY;
}

/* Builds the packet of rays[0..n); 0 when they do not share a start or a
 * direction sign on some axis, or a direction component is too small for a
 * finite reciprocal (then the rays are traced one by one). */
static int packet_make(packet *p, const rt_ray *rays, const rt__bvh_ray *br, int n)
{
    int i, a;
    p->o[0] = br[0].o[0]; p->o[1] = br[0].o[1]; p->o[2] = br[0].o[2];
    for (a = 0; a < 3; a++) {
        p->near[a] = br[0].near[a];
        p->far[a] = br[0].far[a];
        p->inv_lo[a] = p->inv_hi[a] = br[0].inv[a];
    }
    for (i = 0; i < n; i++) {
        if (rays[i].start.x != rays[0].start.x || rays[i].start.y != rays[0].start.y ||
            rays[i].start.z != rays[0].start.z)
            return 0;
        for (a = 0; a < 3; a++) {
            double v = br[i].inv[a];
            if (br[i].near[a] != p->near[a] || !isfinite(v))
                return 0;
            if (v < p->inv_lo[a]) p->inv_lo[a] = v;
            if (v > p->inv_hi[a]) p->inv_hi[a] = v;
        }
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
    struct { uint32_t node; double t; } stack[RT_BVH_MAX_DEPTH];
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
    if (!packet_make(&p, rays, br, n)) {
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
    if (packet_enter(&nodes[0], &p, tmax) == INFINITY)
        sp = -1;
    while (sp >= 0) {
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
        } else {
            uint32_t l = node + 1, r = nd->index;
            double tl = packet_enter(&nodes[l], &p, tmax);
            double tr_ = packet_enter(&nodes[r], &p, tmax);
            if (tl < INFINITY && tr_ < INFINITY) {
                if (tr_ < tl) { uint32_t u = l; double v = tl; l = r; tl = tr_; r = u; tr_ = v; }
                stack[sp].node = r;
                stack[sp].t = tr_;
                sp++;
                node = l;
                continue;
            }
            if (tl < INFINITY) { node = l; continue; }
            if (tr_ < INFINITY) { node = r; continue; }
        }
        for (;;) {
            if (--sp < 0)
                break;
            if (stack[sp].t < tmax) {
                node = stack[sp].node;
                break;
            }
        }
    }
    for (i = 0; i < n; i++)
        found[i] = out[i].object != NULL;
}
