/* Two slab tests of one ray side by side (single-ray BVH walks, boolean
 * operands). */
#ifndef RT_SCENE_ENTER2_H
#define RT_SCENE_ENTER2_H
#include "scene/bvh.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* rt__bvh_enter of two nodes l, r (an inner node's children, a boolean's
 * operand boxes) for one ray, into t[0], t[1]: the same operations side
 * by side.  With SSE2 (every x86-64)
 * the lanes are one register's two doubles, and max/min are MAXPD/MINPD,
 * which return their second operand unless the first is greater (less),
 * as rt__bvh_enter's comparisons do (NaN included); the floats widen
 * exactly.  (packet_enter2 in packet.c does the same for packets.) */
#if defined(__SSE2__)
static inline void bvh_enter2(const rt__bvh_node *l, const rt__bvh_node *r,
                              const rt__bvh_ray *br, double tmax, double t[2])
{
    const __m128d slack = _mm_set1_pd(RT_BVH_SLAB_SLACK);
    const float *fl = l->lo, *fr = r->lo;   /* lo then hi, as in rt__bvh_enter */
    __m128d t0 = _mm_setzero_pd(), t1 = _mm_set1_pd(tmax);
    int a;
    for (a = 0; a < 3; a++) {
        const __m128d o = _mm_set1_pd(br->o[a]), inv = _mm_set1_pd(br->inv[a]);
        __m128d fn = _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(&fl[br->near[a]]),
                                                  _mm_load_ss(&fr[br->near[a]])));
        __m128d ff = _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(&fl[br->far[a]]),
                                                  _mm_load_ss(&fr[br->far[a]])));
        __m128d tn = _mm_mul_pd(_mm_sub_pd(fn, o), inv);
        __m128d tf = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(ff, o), inv), slack);
        t0 = _mm_max_pd(tn, t0);
        t1 = _mm_min_pd(tf, t1);
    }
    {
        __m128d met = _mm_cmple_pd(t0, t1);   /* t0 <= t1 ? t0 : inf */
        _mm_storeu_pd(t, _mm_or_pd(_mm_and_pd(met, t0),
                                   _mm_andnot_pd(met, _mm_set1_pd(INFINITY))));
    }
}
#else
static inline void bvh_enter2(const rt__bvh_node *l, const rt__bvh_node *r,
                              const rt__bvh_ray *br, double tmax, double t[2])
{
    t[0] = rt__bvh_enter(l, br, tmax);
    t[1] = rt__bvh_enter(r, br, tmax);
}
#endif
#endif
