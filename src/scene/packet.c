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
#include <float.h>
#include <math.h>
#include <stdint.h>
#include "scene/scene.h"
#include "shapes/sphere.h"
#include "shapes/plane.h"
#include "core/vector.h"
#if defined(__SSE2__)
#  include <emmintrin.h>
#endif

typedef struct packet {
    double o_near[3], o_far[3];    /* the start coordinate giving the least
                                      tn, the greatest tf                   */
    double inv_lo[3], inv_hi[3];   /* smallest and largest reciprocal        */
    int near[3], far[3];           /* as in rt__bvh_ray, common to all rays */
    int one_start;                 /* every ray starts at o_near (= o_far)   */
    /* per axis inv_lo, inv_hi, o_near, o_far, each twice: packet_enter2
     * loads a pair with one MOVUPD instead of broadcasting a double with
     * two SSE2 instructions (packet_pairs) */
    double pair[3][4][2];
} packet;

/* p->pair from the rest of *p. */
static void packet_pairs(packet *p)
{
    int a, k;
    for (a = 0; a < 3; a++)
        for (k = 0; k < 2; k++) {
            p->pair[a][0][k] = p->inv_lo[a];
            p->pair[a][1][k] = p->inv_hi[a];
            p->pair[a][2][k] = p->o_near[a];
            p->pair[a][3][k] = p->o_far[a];
        }
}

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

/* packet_enter of the two children of an inner node at once, lane c for
 * child c: the same values, side by side.  With SSE2 (every x86-64) the
 * lanes are one register's two doubles, and max/min are MAXPD/MINPD,
 * which return their second operand unless the first is greater (less),
 * as packet_enter's comparisons do.  The reciprocal packet_enter selects
 * by the sign of f − o is the one giving the lesser product for tn (the
 * greater for tf): inv_lo and inv_hi have one sign and rounding is
 * monotone, so MINPD (MAXPD) of both products is that product (equal
 * products are the same double; a NaN f − o makes both NaN). */
#if defined(__SSE2__)
static inline void packet_enter2(const rt__bvh_node *l, const rt__bvh_node *r, const packet *p,
                          double tmax, double t[2])
{
    const __m128d zero = _mm_setzero_pd(), slack = _mm_set1_pd(RT_BVH_SLAB_SLACK);
    const float *fl = l->lo, *fr = r->lo;   /* lo then hi, as in packet_enter */
    __m128d t0 = zero, t1 = _mm_set1_pd(tmax);
    int a;
    for (a = 0; a < 3; a++) {
        const __m128d lo = _mm_loadu_pd(p->pair[a][0]), hi = _mm_loadu_pd(p->pair[a][1]);
        __m128d fn = _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(&fl[p->near[a]]),
                                                  _mm_load_ss(&fr[p->near[a]])));
        __m128d ff = _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(&fl[p->far[a]]),
                                                  _mm_load_ss(&fr[p->far[a]])));
        __m128d dn = _mm_sub_pd(fn, _mm_loadu_pd(p->pair[a][2]));
        __m128d df = _mm_sub_pd(ff, _mm_loadu_pd(p->pair[a][3]));
        __m128d tn = _mm_min_pd(_mm_mul_pd(dn, lo), _mm_mul_pd(dn, hi));
        __m128d tf = _mm_mul_pd(_mm_max_pd(_mm_mul_pd(df, lo), _mm_mul_pd(df, hi)), slack);
        t0 = _mm_max_pd(tn, t0);
        t1 = _mm_min_pd(tf, t1);
    }
    /* t0 <= t1 ? t0 : inf */
    {
        __m128d met = _mm_cmple_pd(t0, t1);
        _mm_storeu_pd(t, _mm_or_pd(_mm_and_pd(met, t0),
                                   _mm_andnot_pd(met, _mm_set1_pd(INFINITY))));
    }
}
#else
static inline void packet_enter2(const rt__bvh_node *l, const rt__bvh_node *r, const packet *p,
                          double tmax, double t[2])
{
    t[0] = packet_enter(l, p, tmax);
    t[1] = packet_enter(r, p, tmax);
}
#endif

/* A packet's rays as arrays, for the loops the compiler vectorizes:
 * starts, directions, reciprocals (rt__bvh_ray_init's) and each ray's best
 * time so far (closest hit: a copy of its out[i].hit.t; feelers: 1, or −inf
 * once blocked). */
typedef struct packet_rays {
    double o[3][RT_PACKET_MAX], d[3][RT_PACKET_MAX], inv[3][RT_PACKET_MAX];
    double best[RT_PACKET_MAX];
} packet_rays;

/* rays[0..n) into r: the reciprocals as rt__bvh_ray_init forms them (a
 * component below DBL_MIN gives ±inf by its sign bit).  one_start: every
 * ray starts at rays[0].start (a camera's), which is then copied out
 * without reading the others. */
static RT_VECTOR_CLONES void packet_rays_fill(packet_rays *r, const rt_ray *rays, int n,
                                              int one_start)
{
    int i, a;
    if (one_start) {
        const double x = rays[0].start.x, y = rays[0].start.y, z = rays[0].start.z;
        for (i = 0; i < n; i++) {
            r->o[0][i] = x;
            r->o[1][i] = y;
            r->o[2][i] = z;
        }
    } else {
        for (i = 0; i < n; i++) {
            r->o[0][i] = rays[i].start.x;
            r->o[1][i] = rays[i].start.y;
            r->o[2][i] = rays[i].start.z;
        }
    }
    for (i = 0; i < n; i++) {
        r->d[0][i] = rays[i].dir.x;
        r->d[1][i] = rays[i].dir.y;
        r->d[2][i] = rays[i].dir.z;
    }
    /* two loops, so that gcc 12 vectorizes both (in one it sinks the
     * division into a branch of the second select); ±DBL_MIN stands in
     * for a tiny component so that no lane divides by 0 */
    for (a = 0; a < 3; a++) {
        const double *d = r->d[a];
        double *inv = r->inv[a];
        for (i = 0; i < n; i++)
            inv[i] = 1.0 / (fabs(d[i]) >= DBL_MIN ? d[i] : copysign(DBL_MIN, d[i]));
        for (i = 0; i < n; i++)
            inv[i] = fabs(d[i]) >= DBL_MIN ? inv[i] : copysign(INFINITY, d[i]);
    }
}

/* Builds the packet of the n rays in r; 0 when they do not share a
 * direction sign on some axis, or a direction component is too small for a
 * finite reciprocal (then the rays are traced one by one).  A reciprocal is
 * never NaN, so the signs agree exactly when the least and the greatest
 * agree, and all are finite when those two are. */
/* The least and greatest of v[0..n), n >= 1: NaN if v[0] is, other NaNs
 * skipped (as a running "v[i] < lo ? v[i] : lo" from lo = v[0] does);
 * 8 running extremes, for vectors (the extremes of a set do not depend
 * on the order they are taken in). */
static RT_VECTOR_CLONES void least_greatest(const double *v, int n, double *lo, double *hi)
{
    double l[8], h[8];
    int i = 0, k;
    for (k = 0; k < 8; k++)
        l[k] = h[k] = v[0];
    for (; i + 8 <= n; i += 8)
        for (k = 0; k < 8; k++) {
            l[k] = v[i + k] < l[k] ? v[i + k] : l[k];
            h[k] = v[i + k] > h[k] ? v[i + k] : h[k];
        }
    for (; i < n; i++) {
        l[0] = v[i] < l[0] ? v[i] : l[0];
        h[0] = v[i] > h[0] ? v[i] : h[0];
    }
    for (k = 1; k < 8; k++) {
        l[0] = l[k] < l[0] ? l[k] : l[0];
        h[0] = h[k] > h[0] ? h[k] : h[0];
    }
    *lo = l[0];
    *hi = h[0];
}

static int packet_make(packet *p, const packet_rays *r, int n)
{
    int a;
    for (a = 0; a < 3; a++) {
        double lo, hi, olo, ohi;
        int pos;
        least_greatest(r->inv[a], n, &lo, &hi);  /* a reciprocal is never NaN */
        least_greatest(r->o[a], n, &olo, &ohi);  /* a NaN start is skipped */
        if ((lo < 0) != (hi < 0) || !(fabs(lo) <= DBL_MAX && fabs(hi) <= DBL_MAX))
            return 0;
        p->near[a] = lo < 0 ? 3 + a : a;         /* as rt__bvh_ray_init */
        p->far[a] = lo < 0 ? a : 3 + a;
        p->inv_lo[a] = lo;
        p->inv_hi[a] = hi;
        /* f − o is least at the greatest o: with inv > 0 that gives the
         * least tn and (at the least o) the greatest tf; inv < 0 swaps */
        pos = lo > 0;
        p->o_near[a] = pos ? ohi : olo;
        p->o_far[a] = pos ? olo : ohi;
    }
    p->one_start = 0;
    packet_pairs(p);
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

/* The greatest of the rays' best times (never NaN, so the order in which
 * the maximum is taken does not matter: 8 running maxima, for vectors). */
static RT_VECTOR_CLONES double farthest_best(const packet_rays *r, int n)
{
    double m[8];
    int i = 0, k;
    for (k = 0; k < 8; k++)
        m[k] = r->best[0];
    for (; i + 8 <= n; i += 8)
        for (k = 0; k < 8; k++)
            m[k] = r->best[i + k] > m[k] ? r->best[i + k] : m[k];
    for (; i < n; i++)
        m[0] = r->best[i] > m[0] ? r->best[i] : m[0];
    for (k = 1; k < 8; k++)
        m[0] = m[k] > m[0] ? m[k] : m[0];
    return m[0];
}

/* Bit i set for each g[i] >= 0, i < n <= 64 (false for NaN).  gcc and
 * clang do not vectorize the scalar form; SSE2 (every x86-64) compares two
 * lanes and gathers their verdicts with one MOVMSKPD. */
static uint64_t nonnegative_bits(const double *g, int n)
{
    uint64_t bits = 0;
    int i = 0;
#if defined(__SSE2__)
    const __m128d zero = _mm_setzero_pd();
    for (; i + 2 <= n; i += 2)
        bits |= (uint64_t)_mm_movemask_pd(_mm_cmpge_pd(_mm_loadu_pd(g + i), zero)) << i;
#endif
    for (; i < n; i++)
        bits |= (uint64_t)(g[i] >= 0) << i;
    return bits;
}

/* Bit i set for each nonzero byte f[i], i < n <= 64.  SSE2 (every x86-64)
 * gathers 16 bytes' top bits with one PMOVMSKB (the bytes are 0 or -1). */
static uint64_t byte_bits(const signed char *f, int n)
{
    uint64_t bits = 0;
    int i = 0;
#if defined(__SSE2__)
    for (; i + 16 <= n; i += 16)
        bits |= (uint64_t)(unsigned)_mm_movemask_epi8(
                    _mm_loadu_si128((const __m128i *)(const void *)(f + i))) << i;
#endif
    for (; i < n; i++)
        bits |= (uint64_t)(f[i] != 0) << i;
    return bits;
}

/* Bit i of the result is set exactly when ray i's own slab test of the box
 * with near faces fn and far faces ff meets it (rt__bvh_enter over
 * [0, best]: the same operations, with the face order common to the
 * packet).  t0 is never NaN nor below 0, t1 never NaN: t1 − t0 >= 0
 * exactly when t0 <= t1 and t0 < inf, rt__bvh_enter's "met" (a difference
 * of finite doubles keeps its sign; inf − inf is NaN).  A packet has at
 * most 64 rays (RT_PACKET_MAX), one bit each. */
static RT_VECTOR_CLONES uint64_t leaf_mask(const double fn[3], const double ff[3],
                                           const packet_rays *r, int n)
{
    const double nx = fn[0], ny = fn[1], nz = fn[2], fx = ff[0], fy = ff[1], fz = ff[2];
    double gap[RT_PACKET_MAX];
    int i;
    for (i = 0; i < n; i++) {       /* selects, not branches */
        double t0 = 0, t1 = r->best[i], tn, tf;
        tn = (nx - r->o[0][i]) * r->inv[0][i];
        tf = (fx - r->o[0][i]) * r->inv[0][i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        tn = (ny - r->o[1][i]) * r->inv[1][i];
        tf = (fy - r->o[1][i]) * r->inv[1][i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        tn = (nz - r->o[2][i]) * r->inv[2][i];
        tf = (fz - r->o[2][i]) * r->inv[2][i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        gap[i] = t1 - t0;
    }
    return nonnegative_bits(gap, n);
}

/* leaf_mask for rays that all start at one point o: f − o is then one
 * number per face for the whole packet, dn[a] = fn[a] − o[a] and
 * df[a] = ff[a] − o[a], the very doubles each lane would form.  The
 * verdicts are bytes: for a camera's 64 rays gcc packs them in the vector
 * loop and PMOVMSKB reads 16 at a time (for the few feelers of a shadow
 * packet the byte loop stays scalar, so leaf_mask keeps doubles). */
static RT_VECTOR_CLONES uint64_t leaf_mask_one(const double dn[3], const double df[3],
                                               const packet_rays *r, int n)
{
    const double nx = dn[0], ny = dn[1], nz = dn[2], fx = df[0], fy = df[1], fz = df[2];
    const double *ix = r->inv[0], *iy = r->inv[1], *iz = r->inv[2], *best = r->best;
    signed char in[RT_PACKET_MAX];  /* verdicts as bytes 0 or -1, for byte_bits */
    int i;
    for (i = 0; i < n; i++) {       /* leaf_mask's operations, f − o hoisted */
        double t0 = 0, t1 = best[i], tn, tf;
        tn = nx * ix[i];
        tf = fx * ix[i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        tn = ny * iy[i];
        tf = fy * iy[i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        tn = nz * iz[i];
        tf = fz * iz[i] * RT_BVH_SLAB_SLACK;
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
        in[i] = (signed char)-(t1 - t0 >= 0);
    }
    return byte_bits(in, n);
}

/* The index of the lowest set bit of a nonzero b. */
static int lowest_bit(uint64_t b)
{
#if defined(__GNUC__)
    return __builtin_ctzll(b);
#else
    int i = 0;
    while (!(b & 1)) { b >>= 1; i++; }
    return i;
#endif
}

/* The rays of the packet that enter leaf nd by their own slab tests: their
 * indices in idx, increasing; returns how many (the work is by the rays
 * that enter, not by the packet's size). */
static int leaf_enter(const rt__bvh_node *nd, const packet *p, const packet_rays *r, int n,
                      int *idx)
{
    const float *f = nd->lo;
    double fn[3], ff[3];
    uint64_t bits;
    int i, m = 0;
    for (i = 0; i < 3; i++) {
        fn[i] = f[p->near[i]];
        ff[i] = f[p->far[i]];
    }
    if (p->one_start) {
        for (i = 0; i < 3; i++) {
            fn[i] -= p->o_near[i];
            ff[i] -= p->o_near[i];
        }
        bits = leaf_mask_one(fn, ff, r, n);
    } else {
        bits = leaf_mask(fn, ff, r, n);
    }
    for (; bits != 0; bits &= bits - 1)
        idx[m++] = lowest_bit(bits);
    return m;
}

/* The packet's rays in o's generic coordinates, formed as
 * rt__object_generic_ray forms them. */
static RT_VECTOR_CLONES void generic_rays(const rt_object *o, const packet_rays *r, int n,
                                          double gs[3][RT_PACKET_MAX],
                                          double gc[3][RT_PACKET_MAX])
{
    int i, a;
    if (o->general) {
        const rt_mat4 *m = &o->x.affine->inv;
        for (a = 0; a < 3; a++)
            for (i = 0; i < n; i++) {   /* rt_mat4_transform_point, _dir */
                gs[a][i] = m->m[a][0] * r->o[0][i] + m->m[a][1] * r->o[1][i] +
                           m->m[a][2] * r->o[2][i] + m->m[a][3];
                gc[a][i] = m->m[a][0] * r->d[0][i] + m->m[a][1] * r->d[1][i] +
                           m->m[a][2] * r->d[2][i];
            }
    } else {
        const double k = o->x.sim.inv_s;
        for (a = 0; a < 3; a++)
            for (i = 0; i < n; i++) {
                gs[a][i] = (r->o[a][i] - o->x.sim.t[a]) * k;
                gc[a][i] = r->d[a][i] * k;
            }
    }
}

/* The vector loops of the shapes, built in this file's copies for each
 * vector width (src/core/vector.h). */
static RT_VECTOR_CLONES void sphere_roots(int n, const double *const o[3],
                                          const double *const d[3], const double t[3],
                                          double k, double *state, double *t0, double *t1)
{
    rt__sphere_packet_roots(n, o, d, t, k, state, t0, t1);
}

static RT_VECTOR_CLONES void sphere_roots_one(int n, const double s[3], double cc,
                                              const double *const d[3], double k,
                                              double *state, double *t0, double *t1)
{
    rt__sphere_packet_roots_one(n, s, cc, d, k, state, t0, t1);
}

static RT_VECTOR_CLONES void plane_times(int n, const double *const s[3],
                                         const double *const c[3], double *t)
{
    rt__plane_times(n, s, c, t);
}

/* The largest magnitude of the rays' start and direction components, or
 * +inf when one is not finite (NaN included): each ray's, element by
 * element, then 8 running maxima (loops the compiler vectorizes). */
static RT_VECTOR_CLONES double packet_extent(const packet_rays *r, int n)
{
    double w[RT_PACKET_MAX], m[8];
    int i = 0, k;
    for (i = 0; i < n; i++) {
        double e = fabs(r->o[0][i]), v;
        v = fabs(r->o[1][i]); e = v > e ? v : e;
        v = fabs(r->o[2][i]); e = v > e ? v : e;
        v = fabs(r->d[0][i]); e = v > e ? v : e;
        v = fabs(r->d[1][i]); e = v > e ? v : e;
        v = fabs(r->d[2][i]); e = v > e ? v : e;
        /* a NaN fails its comparison above: count it as infinite */
        v = r->o[0][i] + r->o[1][i] + r->o[2][i] + r->d[0][i] + r->d[1][i] + r->d[2][i];
        w[i] = v == v ? e : INFINITY;
    }
    for (k = 0; k < 8; k++)
        m[k] = 0;
    for (i = 0; i + 8 <= n; i += 8)
        for (k = 0; k < 8; k++)
            m[k] = w[i + k] > m[k] ? w[i + k] : m[k];
    for (; i < n; i++)
        m[0] = w[i] > m[0] ? w[i] : m[0];
    for (k = 1; k < 8; k++)
        m[0] = m[k] > m[0] ? m[k] : m[0];
    return m[0];
}

/* packet_extent of a camera grid (see rt__scene_closest_packet) that
 * packet_make_grid accepted: one start point, not NaN, and every direction
 * component between those of the four corner rays, whose largest
 * magnitude is then the grid's (a NaN corner component counts as
 * infinite, as in packet_extent). */
static double grid_extent(const packet_rays *r, int n, int grid_w)
{
    const int corner[4] = { 0, grid_w - 1, n - grid_w, n - 1 };
    double e = 0;
    int a, k;
    for (a = 0; a < 3; a++) {
        double v = fabs(r->o[a][0]);
        e = v > e ? v : e;
        for (k = 0; k < 4; k++) {
            v = r->d[a][corner[k]];
            v = v == v ? fabs(v) : INFINITY;
            e = v > e ? v : e;
        }
    }
    return e;
}

/* Whether o's generic rays for a packet of extent `ext` (packet_extent)
 * have only finite components: each is at most four terms of
 * |entry| · max(ext, 1) (a similarity: (ext + |t|) · |1/s|), and four
 * roundings grow that by less than 2, so 8 · b · max(ext, 1) <= DBL_MAX
 * suffices, b the largest magnitude among the map's entries.  Written so
 * that NaN or inf anywhere gives 0. */
static int generic_rays_finite(const rt_object *o, double ext)
{
    double b = 0, e = ext > 1 ? ext : 1;
    int a, k;
    if (o->general) {
        const rt_mat4 *m = &o->x.affine->inv;
        for (a = 0; a < 3; a++)
            for (k = 0; k < 4; k++)
                b = fabs(m->m[a][k]) > b || m->m[a][k] != m->m[a][k] ? fabs(m->m[a][k]) : b;
    } else {
        for (a = 0; a < 3; a++)
            e = fabs(o->x.sim.t[a]) + ext > e || o->x.sim.t[a] != o->x.sim.t[a]
                    ? fabs(o->x.sim.t[a]) + ext : e;
        b = fabs(o->x.sim.inv_s);
    }
    return 8.0 * b * e <= DBL_MAX;
}

/* The z components of o's generic rays (generic_rays' a = 2: the same
 * operations). */
static RT_VECTOR_CLONES void generic_rays_z(const rt_object *o, const packet_rays *r, int n,
                                            double *gz, double *cz)
{
    int i;
    if (o->general) {
        const rt_mat4 *m = &o->x.affine->inv;
        for (i = 0; i < n; i++) {
            gz[i] = m->m[2][0] * r->o[0][i] + m->m[2][1] * r->o[1][i] +
                    m->m[2][2] * r->o[2][i] + m->m[2][3];
            cz[i] = m->m[2][0] * r->d[0][i] + m->m[2][1] * r->d[1][i] +
                    m->m[2][2] * r->d[2][i];
        }
    } else {
        const double k = o->x.sim.inv_s, tz = o->x.sim.t[2];
        for (i = 0; i < n; i++) {
            gz[i] = (r->o[2][i] - tz) * k;
            cz[i] = r->d[2][i] * k;
        }
    }
}

static RT_VECTOR_CLONES void plane_times_finite(int n, const double *sz, const double *cz,
                                                double *t)
{
    rt__plane_times_finite(n, sz, cz, t);
}

/* The closest-hit tests of the loose objects (unbounded: every ray meets
 * them), each ray in the order one ray alone would test them, from no hit:
 * out[i] and r->best[i] are set for every ray.  A plane (a scene's floor)
 * is tested for all rays at once: the generic rays formed as
 * rt__object_generic_ray forms them, the times by rt__plane_times. */
static void loose_test(const rt_scene *s, const rt_ray *rays, int n, packet_rays *r,
                       double extent, rt__closest *out, rt__trace *tr)
{
    double gs[3][RT_PACKET_MAX], gc[3][RT_PACKET_MAX], t[RT_PACKET_MAX];
    const double *const sp[3] = { gs[0], gs[1], gs[2] };
    const double *const cp[3] = { gc[0], gc[1], gc[2] };
    double ext = extent;                    /* packet_extent, when needed */
    size_t k;
    int i;
    for (k = 0; k < s->loose_count; k++) {
        const rt_object *o = s->loose[k];
        if (o->kind != RT_SHAPE_PLANE) {
            if (k == 0)
                for (i = 0; i < n; i++) {
                    out[i].hit.t = INFINITY;
                    out[i].object = NULL;
                    out[i].is_boolean = 0;
                }
            for (i = 0; i < n; i++)
                rt__closest_test(o, &rays[i], tr, &out[i]);
            continue;
        }
        if (ext < 0)
            ext = packet_extent(r, n);
        if (generic_rays_finite(o, ext)) {  /* x and y play no part then */
            generic_rays_z(o, r, n, gs[2], gc[2]);
            plane_times_finite(n, gs[2], gc[2], t);
        } else {
            generic_rays(o, r, n, gs, gc);
            plane_times(n, sp, cp, t);
        }
        tr->stats.shape_tests[RT_SHAPE_PLANE] += (uint64_t)n;
        if (k == 0) {
            /* the first object: each ray's time is the plane's or +inf
             * (what "t < inf" below would leave), set in one pass */
            for (i = 0; i < n; i++)
                r->best[i] = t[i] < INFINITY ? t[i] : INFINITY;   /* NaN: no hit */
            for (i = 0; i < n; i++) {
                out[i].hit.t = r->best[i];
                out[i].is_boolean = 0;
                out[i].object = NULL;
                if (r->best[i] < INFINITY) {
                    out[i].hit.is_entering = gc[2][i] < 0;
                    out[i].hit.surface = 0;
                    out[i].hit.normal = rt_vec3_make(0, 0, 1);
                    out[i].object = o;
                }
            }
            continue;
        }
        for (i = 0; i < n; i++)
            if (t[i] < out[i].hit.t) {      /* false for NaN: no hit */
                out[i].hit.t = t[i];
                out[i].hit.is_entering = gc[2][i] < 0;
                out[i].hit.surface = 0;
                out[i].hit.normal = rt_vec3_make(0, 0, 1);
                out[i].object = o;
                out[i].is_boolean = 0;
            }
    }
    if (s->loose_count == 0)
        for (i = 0; i < n; i++) {
            out[i].hit.t = INFINITY;
            out[i].object = NULL;
            out[i].is_boolean = 0;
        }
    if (s->loose_count != 1 || s->loose[0]->kind != RT_SHAPE_PLANE)
        for (i = 0; i < n; i++)
            r->best[i] = out[i].hit.t;
}

/* The starts and directions of the rays idx[0..m) of r, side by side in
 * go, gd (for a leaf's vector loops); returns 1. */
static int gather(const packet_rays *r, const int *idx, int m, double go[3][RT_PACKET_MAX],
                  double gd[3][RT_PACKET_MAX])
{
    int j, a;
    for (j = 0; j < m; j++)
        for (a = 0; a < 3; a++) {
            go[a][j] = r->o[a][idx[j]];
            gd[a][j] = r->d[a][idx[j]];
        }
    return 1;
}

/* The directions of the rays idx[0..m) of r, side by side in gd; returns
 * 1. */
static int gather_dirs(const packet_rays *r, const int *idx, int m,
                       double gd[3][RT_PACKET_MAX])
{
    int j, a;
    for (j = 0; j < m; j++)
        for (a = 0; a < 3; a++)
            gd[a][j] = r->d[a][idx[j]];
    return 1;
}

/* Below this many rays entering a leaf, its spheres are tested ray by ray
 * without the all-rays roots (gathering the rays costs about what the
 * vector loop saves).  Flat: 1, 4 and 8 gave 329.6, 329.5 and 331.1 M
 * instructions (callgrind, 10^4 spheres, 960x540 primary rays). */
#define RT_PACKET_FILTER_MIN 4
/* The same for rays from one start point (only their directions are
 * gathered): 1, 2 and 4 gave 212.5, 212.3 and 212.8 M instructions at
 * 10^4 and 550.2, 548.8 and 555.8 M at 10^6 (rt_render alone, callgrind,
 * 960x540 primary rays). */
#define RT_PACKET_FILTER_MIN_ONE 2

/* The closest-hit tests of leaf nd for the m rays idx[0..m) that enter it.
 * For a sphere placed by a similarity (most objects of big scenes) the
 * roots of all of them come at once (rt__sphere_packet_roots: the same
 * doubles, bit for bit), and only the rays it leaves to rt__sphere_roots'
 * other paths are tested one by one.  Every ray meets the leaf's objects in
 * the order one ray alone would.  Returns whether some ray's best time
 * changed. */
static int leaf_test(const rt_scene *s, const rt__bvh_node *nd, const packet *p,
                     const rt_ray *rays, const int *idx, int m, packet_rays *r,
                     rt__closest *out, rt__trace *tr)
{
    double go[3][RT_PACKET_MAX], gd[3][RT_PACKET_MAX];
    const double *const o[3] = { go[0], go[1], go[2] };
    const double *const d[3] = { gd[0], gd[1], gd[2] };
    double state[RT_PACKET_MAX], t0[RT_PACKET_MAX], t1[RT_PACKET_MAX];
    int gathered = 0, changed = 0, j;
    uint32_t k;
    for (k = 0; k < nd->count; k++) {
        const rt_object *obj = s->bvh_objects[nd->index + k];
        if (obj->kind == RT_SHAPE_SPHERE && !obj->general &&
            m >= (p->one_start ? RT_PACKET_FILTER_MIN_ONE : RT_PACKET_FILTER_MIN)) {
            double gs[3];                  /* the generic start, one start point */
            if (p->one_start) {
                /* one start point: only the directions are gathered */
                double cc;
                if (!gathered)
                    gathered = gather_dirs(r, idx, m, gd);
                cc = rt__sphere_generic_start(p->o_near, obj->x.sim.t, obj->x.sim.inv_s, gs);
                sphere_roots_one(m, gs, cc, d, obj->x.sim.inv_s, state, t0, t1);
            } else {
                if (!gathered)
                    gathered = gather(r, idx, m, go, gd);
                sphere_roots(m, o, d, obj->x.sim.t, obj->x.sim.inv_s, state, t0, t1);
            }
            for (j = 0; j < m; j++) {
                int i = idx[j];
                double t;
                if (state[j] == 2) {       /* rt__sphere_roots' other paths */
                    rt__closest_test(obj, &rays[i], tr, &out[i]);
                    changed |= out[i].hit.t != r->best[i];
                    r->best[i] = out[i].hit.t;
                    continue;
                }
                /* what rt__closest_test does with the roots */
                tr->stats.shape_tests[RT_SHAPE_SPHERE]++;
                t = t0[j] > 0 ? t0[j] : t1[j];
                if (state[j] == 1 && t > 0 && t < out[i].hit.t) {
                    out[i].hit.t = t;
                    out[i].hit.is_entering = t0[j] > 0;
                    out[i].hit.surface = 0;
                    if (p->one_start) {    /* rt_ray_at of the generic ray, as below */
                        const double k = obj->x.sim.inv_s;
                        out[i].hit.normal = rt_vec3_make(gs[0] + t * (gd[0][j] * k),
                                                         gs[1] + t * (gd[1][j] * k),
                                                         gs[2] + t * (gd[2][j] * k));
                    } else {
                        rt_ray g = rt__object_generic_ray(obj, &rays[i]);
                        out[i].hit.normal = rt_ray_at(&g, t);
                    }
                    out[i].object = obj;
                    out[i].is_boolean = 0;
                    r->best[i] = t;
                    changed = 1;
                }
            }
        } else {
            for (j = 0; j < m; j++) {
                int i = idx[j];
                rt__closest_test(obj, &rays[i], tr, &out[i]);
                changed |= out[i].hit.t != r->best[i];
                r->best[i] = out[i].hit.t;
            }
        }
    }
    return changed;
}

/* Starts fetching the objects of a leaf the packet will visit: in a big
 * scene they lie anywhere in memory (wherever the caller allocated them),
 * and the fetch overlaps the work on the nearer child. */
static void prefetch_leaf(const rt_scene *s, const rt__bvh_node *nd)
{
    uint32_t k;
    for (k = 0; k < nd->count; k++) {
        const char *o = (const char *)s->bvh_objects[nd->index + k];
        RT_PREFETCH(o);
        RT_PREFETCH(o + sizeof(rt_object) - 1);
    }
}

/* packet_make for a camera's grid of n rays, grid_w to a row (see
 * rt__scene_closest_packet): the least and greatest reciprocal on an axis
 * are among the four corner rays' (a reciprocal is monotone in its
 * component where the signs agree, and the corners' agreeing means all
 * agree), and all rays start at rays[0]'s start. */
static int packet_make_grid(packet *p, const packet_rays *r, int n, int grid_w)
{
    const int corner[4] = { 0, grid_w - 1, n - grid_w, n - 1 };
    int a, k;
    for (a = 0; a < 3; a++) {
        double lo = r->inv[a][0], hi = lo;
        for (k = 1; k < 4; k++) {
            double v = r->inv[a][corner[k]];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        if ((lo < 0) != (hi < 0) || !(fabs(lo) <= DBL_MAX && fabs(hi) <= DBL_MAX))
            return 0;
        if (!(r->o[a][0] == r->o[a][0]))
            return 0;
        p->near[a] = lo < 0 ? 3 + a : a;
        p->far[a] = lo < 0 ? a : 3 + a;
        p->inv_lo[a] = lo;
        p->inv_hi[a] = hi;
        p->o_near[a] = r->o[a][0];
        p->o_far[a] = r->o[a][0];
    }
    p->one_start = 1;
    packet_pairs(p);
    return 1;
}

void rt__scene_closest_packet(const rt_scene *s, const rt_ray *rays, int n, int grid_w,
                              rt__closest *out, int *found, rt__trace *tr)
{
    packet_rays r;
    int idx[RT_PACKET_MAX];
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
    packet_rays_fill(&r, rays, n, grid_w > 0);
    if (grid_w > 0 && n % grid_w == 0 ? !packet_make_grid(&p, &r, n, grid_w)
                                      : !packet_make(&p, &r, n)) {
        for (i = 0; i < n; i++)
            found[i] = rt__scene_closest_deferred(s, &rays[i], &out[i], tr);
        return;
    }
    loose_test(s, rays, n, &r, p.one_start ? grid_extent(&r, n, grid_w) : -1, out, tr);
    /* front to back as in rt__scene_closest_skip, with the packet's entry
     * times and the farthest of its best hits as the cut-off */
    tmax = farthest_best(&r, n);
    if (packet_enter(&nodes[0], &p, tmax) < INFINITY)
        for (;;) {
            const rt__bvh_node *nd = &nodes[node];
            if (nd->count > 0) {
                int m = leaf_enter(nd, &p, &r, n, idx);
                /* no ray enters it (40 % of the leaves visited at 10^6):
                 * its objects are not even read */
                if (m > 0 && leaf_test(s, nd, &p, rays, idx, m, &r, out, tr))
                    tmax = farthest_best(&r, n);
            } else {
                double tc[2];
                packet_enter2(&nodes[node + 1], &nodes[nd->index], &p, tmax, tc);
                if (tc[0] < INFINITY) prefetch_leaf(s, &nodes[node + 1]);
                if (tc[1] < INFINITY) prefetch_leaf(s, &nodes[nd->index]);
                if (rt__bvh_descend(node + 1, tc[0], nd->index, tc[1], stack, &sp, &node))
                    continue;
            }
            if (!rt__bvh_pop(stack, &sp, tmax, &node))
                break;
        }
    for (i = 0; i < n; i++)
        found[i] = out[i].object != NULL;
}

/* A shadow packet's leaf: the feelers still active that enter it (their
 * best time is 1, a blocked one's −inf, so leaf_enter drops it) test its
 * objects, each feeler in the order one feeler alone would, a sphere's roots
 * for all of them at once (as in leaf_test).  Returns
 * how many feelers the leaf blocked. */
static int shadow_leaf(const rt_scene *s, const rt__bvh_node *nd, const packet *p,
                       const rt_ray *rays, const rt_object *const *skip, int n,
                       packet_rays *r, rt__trace *tr, rt_color *keep, int *blocked)
{
    double go[3][RT_PACKET_MAX], gd[3][RT_PACKET_MAX];
    double state[RT_PACKET_MAX], t0[RT_PACKET_MAX], t1[RT_PACKET_MAX];
    const double *const o[3] = { go[0], go[1], go[2] };
    const double *const d[3] = { gd[0], gd[1], gd[2] };
    int idx[RT_PACKET_MAX];
    int m = leaf_enter(nd, p, r, n, idx), gathered = 0, newly = 0, j;
    uint32_t k;
    for (k = 0; k < nd->count && newly < m; k++) {
        const rt_object *obj = s->bvh_objects[nd->index + k];
        int filtered = obj->kind == RT_SHAPE_SPHERE && !obj->general && obj->casts_shadow &&
                       m >= RT_PACKET_FILTER_MIN;
        if (filtered) {
            if (!gathered)
                gathered = gather(r, idx, m, go, gd);
            sphere_roots(m, o, d, obj->x.sim.t, obj->x.sim.inv_s, state, t0, t1);
        }
        for (j = 0; j < m; j++) {
            int i = idx[j];
            if (blocked[i] || obj == (skip ? skip[i] : NULL))
                continue;
            if (filtered && state[j] != 2) {
                /* what rt__shadow_test does with the roots */
                tr->stats.shape_tests[RT_SHAPE_SPHERE]++;
                if (state[j] == 0 || !rt__shadow_roots(s, obj, t0[j], t1[j], &keep[i]))
                    continue;
                blocked[i] = 1;
                r->best[i] = -INFINITY;
                newly++;
                continue;
            }
            if (rt__shadow_test(s, obj, &rays[i], tr, &keep[i])) {
                blocked[i] = 1;
                r->best[i] = -INFINITY;
                newly++;
            }
        }
    }
    return newly;
}

void rt__scene_shadow_packet(const rt_scene *s, const rt_ray *rays,
                             const rt_object *const *skip, int n, rt__trace *tr,
                             rt_color *light, int *blocked)
{
    rt_color keep[RT_PACKET_MAX];
    packet_rays r;
    double gs[3][RT_PACKET_MAX], gc[3][RT_PACKET_MAX], t[RT_PACKET_MAX];
    const double *const gsp[3] = { gs[0], gs[1], gs[2] };
    const double *const gcp[3] = { gc[0], gc[1], gc[2] };
    packet p;
    const rt__bvh_node *nodes = s->bvh.nodes;
    uint32_t stack[RT_BVH_MAX_DEPTH];
    double ext = -1;                       /* packet_extent, when needed */
    size_t k;
    int sp = 0, i, left = 0;
    uint32_t node = 0;

    if (n < 2 || n > RT_PACKET_MAX || s->bvh.node_count == 0) {
        for (i = 0; i < n; i++)
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip ? skip[i] : NULL, tr, &light[i]);
        return;
    }
    packet_rays_fill(&r, rays, n, 0);
    if (!packet_make(&p, &r, n) || !packet_is_tight(&p)) {
        for (i = 0; i < n; i++)
            blocked[i] = rt__scene_shadow_skip(s, &rays[i], skip ? skip[i] : NULL, tr, &light[i]);
        return;
    }
    /* the loose objects first, each feeler testing them in the order
     * rt__scene_shadow_skip does; a plane's times for all at once */
    for (i = 0; i < n; i++) {
        keep[i] = rt_color_make(1, 1, 1);
        blocked[i] = 0;
    }
    for (k = 0; k < s->loose_count; k++) {
        const rt_object *o = s->loose[k];
        int planes = o->kind == RT_SHAPE_PLANE && o->casts_shadow;
        if (planes) {                      /* as in loose_test */
            if (ext < 0)
                ext = packet_extent(&r, n);
            if (generic_rays_finite(o, ext)) {
                generic_rays_z(o, &r, n, gs[2], gc[2]);
                plane_times_finite(n, gs[2], gc[2], t);
            } else {
                generic_rays(o, &r, n, gs, gc);
                plane_times(n, gsp, gcp, t);
            }
        }
        for (i = 0; i < n; i++) {
            if (blocked[i] || o == (skip ? skip[i] : NULL))
                continue;
            if (planes) {                  /* rt__shadow_test's plane branch */
                tr->stats.shape_tests[RT_SHAPE_PLANE]++;
                blocked[i] = rt__shadow_roots(s, o, t[i], NAN, &keep[i]);
            } else {
                blocked[i] = rt__shadow_test(s, o, &rays[i], tr, &keep[i]);
            }
        }
    }
    for (i = 0; i < n; i++) {
        left += !blocked[i];
        r.best[i] = blocked[i] ? -INFINITY : 1.0;
    }
    /* depth first, left child first: every feeler meets its leaves in the
     * order one feeler alone would, so filtered light is the same product.
     * A node's two children are tested together (the packet test does not
     * change as feelers are blocked, so when it is made does not matter);
     * only those the packet meets are visited. */
    if (left > 0 && packet_enter(&nodes[0], &p, 1.0) < INFINITY)
        for (;;) {
            const rt__bvh_node *nd = &nodes[node];
            if (nd->count > 0) {
                left -= shadow_leaf(s, nd, &p, rays, skip, n, &r, tr, keep, blocked);
                if (left == 0)
                    break;
            } else {
                double tc[2];
                packet_enter2(&nodes[node + 1], &nodes[nd->index], &p, 1.0, tc);
                if (tc[0] < INFINITY) {
                    if (tc[1] < INFINITY)
                        stack[sp++] = nd->index;
                    node = node + 1;
                    continue;
                }
                if (tc[1] < INFINITY) {
                    node = nd->index;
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
