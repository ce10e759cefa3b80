/* The generic unit sphere x² + y² + z² = 1. */
#include "rt/shapes.h"
#include "shapes/sphere.h"

/* S·S − 1 to a few ulps of the result even when S lies near the sphere and
 * the difference cancels: the products are split exactly with fma and the
 * sum is compensated (Ogita–Rump–Oishi Dot2).  Used only in that case. */
static double norm2_minus_one_accurate(rt_vec3 S)
{
    double p[3] = {S.x * S.x, S.y * S.y, S.z * S.z};
    double e = fma(S.x, S.x, -p[0]) + fma(S.y, S.y, -p[1]) + fma(S.z, S.z, -p[2]);
    double s = -1.0;
    int i;
    for (i = 0; i < 3; i++) {       /* TwoSum(s, p[i]) */
        double t = s + p[i], z = t - s;
        e += (s - (t - z)) + (p[i] - z);
        s = t;
    }
    return s + e;
}

/*
 * The textbook solves a t² + 2b t + c = 0 with the discriminant b² − ac, which
 * cancels catastrophically for far origins (b² ≈ ac) and for grazing rays.
 * Here (Haines et al., Ray Tracing Gems ch. 7) the discriminant comes from the
 * ray's perpendicular offset l from the centre: disc = a (1 − |l|²), with
 * 1 − |l|² formed as (1 − |l|)(1 + |l|) near tangency, which keeps full
 * relative accuracy there; the two roots are then c/q and q/a (no
 * cancellation).
 */
int rt__sphere_roots(const rt_ray *ray, double *t0_out, double *t1_out)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    double a = rt_vec3_dot(c, c);
    double b, k, disc, q, t0, t1, cc;
    rt_vec3 l;

    if (!(a > 0) || !isfinite(a))
        return 0;
    b = -rt_vec3_dot(S, c);            /* the textbook's −b            */
    k = b / a;                         /* time of closest approach     */
    l = rt_vec3_add_scaled(S, c, k);   /* perpendicular offset         */
    disc = 1.0 - rt_vec3_dot(l, l);
    /* near tangency (|1 − l·l| small) the subtraction would keep only the
     * rounding of l·l: factor it as (1 − |l|)(1 + |l|), exact when l is */
    if (fabs(disc) < 0.5) {
        double len_l = rt_vec3_length(l);
        disc = (1.0 - len_l) * (1.0 + len_l);
    }
    disc *= a;
    if (!(disc >= 0) || !isfinite(disc))
        return 0;
    cc = rt_vec3_dot(S, S) - 1.0;
    if (!isfinite(cc))
        return 0;                      /* |S|² overflows: beyond double range */
    /* below 1/2 the subtraction has cancelled bits away: redo it exactly */
    if (fabs(cc) < 0.5)
        cc = norm2_minus_one_accurate(S);
    q = b + (b >= 0 ? sqrt(disc) : -sqrt(disc));
    if (q == 0) {                      /* S at the centre-tangent point: b = disc = 0 */
        t0 = t1 = 0;
    } else {
        t0 = cc / q;
        t1 = q / a;
    }
    if (t0 > t1) { double tmp = t0; t0 = t1; t1 = tmp; }
    *t0_out = t0;
    *t1_out = t1;
    return 1;
}

int rt_sphere_hit(const rt_ray *ray, rt_hitinfo hits[RT_SPHERE_MAX_HITS])
{
    double t0, t1;
    int n = 0;
    if (!rt__sphere_roots(ray, &t0, &t1))
        return 0;
    if (t0 > 0) {
        hits[n].t = t0;
        hits[n].is_entering = 1;
        n++;
    }
    if (t1 > 0) {
        hits[n].t = t1;
        hits[n].is_entering = 0;
        n++;
    }
    for (int i = 0; i < n; i++) {
        hits[i].surface = 0;
        hits[i].object = NULL;
        hits[i].point = rt_ray_at(ray, hits[i].t);
        hits[i].normal = hits[i].point;
    }
    return n;
}
