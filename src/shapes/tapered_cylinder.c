/* The generic tapered cylinder (Hill & Kelley): side x² + y² = (1 + (s−1)z)²
 * for 0 <= z <= 1, base disk z = 0 (radius 1), cap disk z = 1 (radius s). */
#include "rt/shapes.h"
#include "shapes/direction_scale.h"
#include "core/vector.h"

/*
 * Method.
 *
 * 1. Cone coordinates.  With k = s − 1 and u = 1 + k z (the radius at
 *    height z) the side is the unit double cone x² + y² = u², i.e. Q = 0
 *    for the Minkowski form Q(p) = px² + py² − pu².  The ray is
 *    p = P + D t with P = (Sx, Sy, 1 + k Sz), D = (cx, cy, k cz), so
 *        Q(t) = A t² + 2 B t + C,  A = <D,D>, B = <P,D>, C = <P,P>.
 *    s = 1 is the plain cylinder (Du = 0, Pu = 1).
 *
 * 2. No cancellation.  Everything is formed from the exact inputs S and c
 *    (no shifted origin, whose rounding would cost ulps) with error-free
 *    products (FMA) and compensated sums, i.e. in about twice the working
 *    precision: Pu = 1 + k Sz is kept as pu + pul; A, B, C are compensated
 *    sums of exact products.  The discriminant is not B² − AC (which
 *    cancels for far origins and grazing rays) but, by Lagrange's identity
 *    for this metric, the wedge P ∧ D:
 *        B² − AC = Lxu² + Lyu² − Lxy²,   Lij = Pi Dj − Pj Di,
 *    each Lij a double-double, the sum compensated.  The roots are q/A and
 *    C/q with q = −(B + sign(B)√disc).  Measured against a quad-precision
 *    reference: at most 3 ulps of t on easy, far (|S| to 1e8), scaled
 *    (|c| from 1e-8 to 1e8), axis-aligned grazing and inside rays.
 *
 * 3. Solid interval.  The closed solid is convex: it is the set
 *    {Q <= 0, on the u >= 0 nappe} ∩ {0 <= z <= 1}.  The ray's interval in
 *    it is the side interval clipped by the two slab planes (as for a box):
 *    the entry is whichever constraint binds last, the exit whichever binds
 *    first.  Hence a ray through the rim gets exactly one hit there (side
 *    or disk, never both, never neither) and entering/exiting alternate.
 *    Every crossing of the side sheet or of a disk is an end of this
 *    interval, so an open variant is the same interval with the hits on its
 *    omitted disks dropped; there is_entering (d·n < 0) stays right.
 *    For s = 0 the plane z = 1 is not a surface: it is u = 0, the apex, and
 *    only bounds the nappe, so a hit there is a side hit.
 *
 *    The side interval follows the sign of A, with no threshold (when A is
 *    rounding noise around 0 the far root is astronomically far and every
 *    branch clips to the same slab segment):
 *      A > 0  a chord [r1, r2] inside one nappe, kept if its midpoint has
 *             u >= 0 (this rejects the mirror nappe beyond the apex);
 *      A < 0  two half-lines, one per nappe: [r2, ∞) if Du > 0 (u grows
 *             along the ray), else (−∞, r1];
 *      A = 0  (ray parallel to a generator, or to the axis when s = 1)
 *             Q is linear: a half-line on the nappe Du points into, the
 *             whole line (parallel to the axis, inside) or nothing.
 *
 * A ray that only touches the solid (zero-length interval) gives no hits.
 * The routine has no tolerance at all.
 */

/* Error-free transformations: a*b = *p + *e and a + b = *s + *e exactly
 * (the first by FMA, the second by Knuth's TwoSum). */
static void two_prod(double a, double b, double *p, double *e)
{
    *p = a * b;
    *e = fma(a, b, -*p);
}

static void two_sum(double a, double b, double *s, double *e)
{
    double x = a + b, bb = x - a;
    *s = x;
    *e = (a - (x - bb)) + (b - bb);
}

/* Compensated sum of n terms (Ogita, Rump & Oishi's Sum2): as accurate as
 * if summed in twice the working precision, then rounded once. */
static double sum2(const double *x, int n)
{
    double s = 0, e = 0, err;
    for (int i = 0; i < n; i++) {
        two_sum(s, x[i], &s, &err);
        e += err;
    }
    return s + e;
}

/* hi + lo ≈ a b − c d − f (f a small correction), to about ε² |a b|. */
static void wedge(double a, double b, double c, double d, double f,
                  double *hi, double *lo)
{
    double p, pe, q, qe, s, se;
    two_prod(a, b, &p, &pe);
    two_prod(c, d, &q, &qe);
    two_sum(p, -q, &s, &se);
    se += (pe - qe) - f;
    two_sum(s, se, hi, lo);
}

static RT_FMA_CLONES int cylinder_hit(double s, unsigned flags, const rt_ray *ray,
                        rt_hitinfo hits[RT_TAPERED_CYLINDER_MAX_HITS])
{
    const rt_vec3 S = ray->start, c = ray->dir;
    const double k = s - 1.0;
    double cc, A, B, C, Pu, Pul, Du, Lxy, Lxyl, Lxu, Lxul, Lyu, Lyul;
    double disc, q, r1, r2;
    double lo = -INFINITY, hi = INFINITY;
    int lo_surf = RT_CYL_SIDE, hi_surf = RT_CYL_SIDE, n = 0;

    if (!(s >= 0.0 && s <= 1.0))
        return 0;
    if (!rt_vec3_is_finite(S) || !rt_vec3_is_finite(c))
        return 0;
    cc = rt_vec3_dot(c, c);
    if (!(cc > 0) || !isfinite(cc))
        return 0;

    /* 1-2. the quadratic in cone coordinates; Pu + Pul = 1 + k Sz */
    {
        double kz, kze, x[8];
        two_prod(k, S.z, &kz, &kze);
        two_sum(1.0, kz, &Pu, &Pul);
        Pul += kze;
        Du = k * c.z;
        two_prod(c.x, c.x, &x[0], &x[1]);
        two_prod(c.y, c.y, &x[2], &x[3]);
        two_prod(-Du, Du, &x[4], &x[5]);
        A = sum2(x, 6);
        two_prod(S.x, c.x, &x[0], &x[1]);
        two_prod(S.y, c.y, &x[2], &x[3]);
        two_prod(-Pu, Du, &x[4], &x[5]);
        x[6] = -Pul * Du;
        B = sum2(x, 7);
        two_prod(S.x, S.x, &x[0], &x[1]);
        two_prod(S.y, S.y, &x[2], &x[3]);
        two_prod(-Pu, Pu, &x[4], &x[5]);
        x[6] = -2.0 * Pu * Pul;
        C = sum2(x, 7);

        /* the discriminant from the wedge P ∧ D, each Lij = hi + lo */
        wedge(S.x, c.y, S.y, c.x, 0.0, &Lxy, &Lxyl);
        wedge(S.x, Du, Pu, c.x, Pul * c.x, &Lxu, &Lxul);
        wedge(S.y, Du, Pu, c.y, Pul * c.y, &Lyu, &Lyul);
        two_prod(Lxu, Lxu, &x[0], &x[1]);
        two_prod(Lyu, Lyu, &x[2], &x[3]);
        two_prod(-Lxy, Lxy, &x[4], &x[5]);
        x[6] = 2.0 * (Lxu * Lxul + Lyu * Lyul - Lxy * Lxyl);
        disc = sum2(x, 7);
    }

    /* 3a. the side interval [lo, hi] (on the u >= 0 nappe) */
    if (A != 0) {
        if (disc < 0) {
            if (A > 0)
                return 0;              /* the ray misses the cone     */
            disc = 0;                  /* A < 0: rounding near the apex */
        }
        q = -(B + (B >= 0 ? sqrt(disc) : -sqrt(disc)));
        if (q == 0) {
            r1 = r2 = 0;               /* B = disc = 0: apex/tangent at S */
        } else {
            r1 = q / A;
            r2 = C / q;
            if (r1 > r2) { double tmp = r1; r1 = r2; r2 = tmp; }
        }
        if (A > 0) {
            if (Pu + Du * (0.5 * r1 + 0.5 * r2) < 0)
                return 0;              /* chord on the mirror nappe   */
            lo = r1;
            hi = r2;
        } else if (Du > 0) {
            lo = r2;
        } else {
            hi = r1;
        }
    } else if (B != 0) {
        double r = -C / (2.0 * B);
        if (B > 0) {                   /* inside for t <= r            */
            if (Du > 0)
                return 0;
            hi = r;
        } else {
            if (Du < 0)
                return 0;
            lo = r;
        }
    } else if (C > 0) {
        return 0;                      /* parallel to the axis, outside */
    }

    /* 3b. clip by the slab 0 <= z <= 1 */
    if (c.z != 0) {
        double tb = -S.z / c.z;        /* z = 0 */
        double tc = (1.0 - S.z) / c.z; /* z = 1 (for s = 0: u = 0, the apex) */
        int cap = s > 0 ? RT_CYL_CAP : RT_CYL_SIDE;
        if (c.z > 0) {
            if (tb > lo) { lo = tb; lo_surf = RT_CYL_BASE; }
            if (tc < hi) { hi = tc; hi_surf = cap; }
        } else {
            if (tc > lo) { lo = tc; lo_surf = cap; }
            if (tb < hi) { hi = tb; hi_surf = RT_CYL_BASE; }
        }
    } else if (!(S.z >= 0 && S.z <= 1)) {
        return 0;
    }
    if (!(lo < hi))
        return 0;                      /* missed, or only touched      */

    /* report the ends at t > 0 that are surfaces of this variant */
    {
        const double ts[2] = { lo, hi };
        const int surf[2] = { lo_surf, hi_surf };
        for (int i = 0; i < 2; i++) {
            rt_hitinfo *hit = &hits[n];
            if (!(ts[i] > 0) || !isfinite(ts[i]))
                continue;
            if ((surf[i] == RT_CYL_BASE && (flags & RT_CYL_OPEN_BASE)) ||
                (surf[i] == RT_CYL_CAP && (flags & RT_CYL_OPEN_CAP)))
                continue;
            hit->t = ts[i];
            hit->is_entering = i == 0;
            hit->surface = surf[i];
            hit->object = NULL;
            hit->point = rt_ray_at(ray, ts[i]);
            switch (surf[i]) {
            case RT_CYL_BASE:
                hit->point.z = 0;
                hit->normal = rt_vec3_make(0, 0, -1);
                break;
            case RT_CYL_CAP:
                hit->point.z = 1;
                hit->normal = rt_vec3_make(0, 0, 1);
                break;
            default:
                hit->normal = rt_vec3_make(hit->point.x, hit->point.y,
                                           -k * (1.0 + k * hit->point.z));
                if (hit->normal.x == 0 && hit->normal.y == 0 &&
                    hit->normal.z == 0)
                    hit->normal.z = 1; /* the cone's apex: use the axis */
                break;
            }
            n++;
        }
    }
    return n;
}

int rt_tapered_cylinder_hit(double s, unsigned flags, const rt_ray *ray,
                            rt_hitinfo hits[RT_TAPERED_CYLINDER_MAX_HITS])
{
    rt_ray scaled;
    int e, n, i, kept = 0;
    if (!rt__direction_rescale(ray, &scaled, &e))
        return cylinder_hit(s, flags, ray, hits);
    /* far from unit length: the same hits of the scaled ray, times back */
    n = cylinder_hit(s, flags, &scaled, hits);
    for (i = 0; i < n; i++) {
        double t = ldexp(hits[i].t, e);
        if (isfinite(t) && t > 0) {
            hits[kept] = hits[i];
            hits[kept++].t = t;
        }
    }
    return kept;
}
