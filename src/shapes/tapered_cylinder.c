/* The generic tapered cylinder (Hill & Kelley): side x² + y² = (1 + (s−1)z)²
 * for 0 <= z <= 1, base disk z = 0 (radius 1), cap disk z = 1 (radius s). */
#include "rt/shapes.h"

/*
 * Method.
 *
 * 1. Shift.  The ray is first moved to its point of closest approach P to
 *    O = (0,0,1/2), the centre of the bounding box: r(t) = P + c τ with
 *    t = t0 + τ.  Every hit lies within √1.25 of O, so P, τ c and every
 *    quantity below are O(1) (times powers of |c|): a far origin (|S| up to
 *    1e8) cancels nowhere except in forming P, whose rounding (ε|S|) moves
 *    the hit by about one ulp of t.  The parametrisation is exact, so no
 *    tolerance is involved.
 *
 * 2. Cone coordinates.  With k = s − 1 and u = 1 + k z (the radius at height
 *    z) the side is the unit double cone x² + y² = u², i.e. Q = 0 with the
 *    Minkowski form Q(p) = px² + py² − pu².  The ray is p = P~ + D τ with
 *    P~ = (Px, Py, 1 + k Pz), D = (cx, cy, k cz), so
 *        Q(τ) = A τ² + 2 B τ + C,
 *        A = <D,D>, B = <P~,D>, C = <P~,P~>.
 *    s = 1 is the plain cylinder (D_u = 0, P~_u = 1).
 *
 * 3. Discriminant without cancellation.  B² − AC is not formed from B² and
 *    AC (they cancel for grazing rays); Lagrange's identity for this metric
 *    gives it from the wedge P~ ∧ D:
 *        B² − AC = Lxu² + Lyu² − Lxy²,   Lij = P~i Dj − P~j Di,
 *    each Lij computed with an FMA (Kahan's difference of products, error
 *    ~1 ulp of Lij itself) and the final difference of squares as
 *    (h − |Lxy|)(h + |Lxy|), h = √(Lxu² + Lyu²).  The roots are then
 *    q/A and C/q with q = −(B + sign(B)√disc): no cancellation either.
 *
 * 4. Solid interval.  The closed solid is convex: it is the set
 *    {Q <= 0, on the u >= 0 nappe} ∩ {0 <= z <= 1}.  The ray's interval in it
 *    is the side interval clipped by the two slab planes (as for a box); the
 *    entry is whichever constraint binds last, the exit whichever binds
 *    first.  Hence a ray through the rim gets exactly one hit there (side or
 *    disk, never both, never neither), and entering/exiting alternate.
 *    Every crossing of the side sheet or of a disk is an end of this
 *    interval, so the open variants are the same interval with the hits on
 *    omitted disks dropped; there is_entering (entry = d·n < 0) stays right.
 *    For s = 0 the plane z = 1 is not a surface: it coincides with u = 0,
 *    the apex, and only selects the nappe, so a hit there is a side hit.
 *
 *    The side interval by the sign of A (no threshold: when A is rounding
 *    noise around 0 the far root is astronomically far and every branch
 *    clips to the same slab segment):
 *      A > 0  a chord [r1, r2] inside one nappe, kept if its midpoint has
 *             u >= 0 (rejects the mirror nappe beyond the apex);
 *      A < 0  two half-lines, one per nappe: [r2, ∞) if D_u > 0 (u grows
 *             along the ray) else (−∞, r1];
 *      A = 0  (ray parallel to a generator, or to the axis when s = 1)
 *             Q is linear: a half-line on the nappe D_u points into, the
 *             whole line or nothing.
 *
 * A ray that only touches the solid (zero-length interval) gives no hits.
 */

/* Error-free transformations (FMA): a*b = *p + *e and a + b = *s + *e
 * exactly.  They let the few sums below that cancel (the discriminant
 * near tangency, the quadratic's coefficients for a cone) be formed in
 * about twice the working precision, without any tolerance. */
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

int rt_tapered_cylinder_hit(double s, unsigned flags, const rt_ray *ray,
                            rt_hitinfo hits[RT_TAPERED_CYLINDER_MAX_HITS])
{
    const rt_vec3 S = ray->start, c = ray->dir;
    const double k = s - 1.0;
    double cc, A, B, C, Pu, Pul, Du, Lxy, Lxyl, Lxu, Lxul, Lyu, Lyul;
    double disc, q, r1, r2;
    double lo = -INFINITY, hi = INFINITY;
    int lo_surf = RT_CYL_SIDE, hi_surf = RT_CYL_SIDE, n = 0;
    rt_vec3 P;

    if (!(s >= 0.0 && s <= 1.0))
        return 0;
    if (!rt_vec3_is_finite(S) || !rt_vec3_is_finite(c))
        return 0;
    cc = rt_vec3_dot(c, c);
    if (!(cc > 0) || !isfinite(cc))
        return 0;

    P = S;

    /* 2. the quadratic in cone coordinates; P~u = pu + pul exactly */
    {
        double kz, kze, x[8];
        two_prod(k, P.z, &kz, &kze);
        two_sum(1.0, kz, &Pu, &Pul);
        Pul += kze;
        Du = k * c.z;
        two_prod(c.x, c.x, &x[0], &x[1]);
        two_prod(c.y, c.y, &x[2], &x[3]);
        two_prod(-Du, Du, &x[4], &x[5]);
        A = sum2(x, 6);
        two_prod(P.x, c.x, &x[0], &x[1]);
        two_prod(P.y, c.y, &x[2], &x[3]);
        two_prod(-Pu, Du, &x[4], &x[5]);
        x[6] = -Pul * Du;
        B = sum2(x, 7);
        two_prod(P.x, P.x, &x[0], &x[1]);
        two_prod(P.y, P.y, &x[2], &x[3]);
        two_prod(-Pu, Pu, &x[4], &x[5]);
        x[6] = -2.0 * Pu * Pul;
        C = sum2(x, 7);

        /* 3. the discriminant from the wedge P~ ∧ D, each Lij = hi + lo */
        wedge(P.x, c.y, P.y, c.x, 0.0, &Lxy, &Lxyl);
        wedge(P.x, Du, Pu, c.x, Pul * c.x, &Lxu, &Lxul);
        wedge(P.y, Du, Pu, c.y, Pul * c.y, &Lyu, &Lyul);
        two_prod(Lxu, Lxu, &x[0], &x[1]);
        two_prod(Lyu, Lyu, &x[2], &x[3]);
        two_prod(-Lxy, Lxy, &x[4], &x[5]);
        x[6] = 2.0 * (Lxu * Lxul + Lyu * Lyul - Lxy * Lxyl);
        disc = sum2(x, 7);
    }

    /* 4a. the side interval [lo, hi] (on the u >= 0 nappe) */
    if (A != 0) {
        if (disc < 0) {
            if (A > 0)
                return 0;              /* the ray misses the cone     */
            disc = 0;                  /* A < 0: rounding near the apex */
        }
        q = -(B + (B >= 0 ? sqrt(disc) : -sqrt(disc)));
        if (q == 0) {
            r1 = r2 = 0;               /* B = disc = 0: apex/tangent at P */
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
        if (B > 0) {                   /* inside for τ <= r            */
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

    /* 4b. clip by the slab 0 <= z <= 1 */
    if (c.z != 0) {
        double tb = -P.z / c.z;        /* z = 0 */
        double tc = (1.0 - P.z) / c.z; /* z = 1 (for s = 0: u = 0, the apex) */
        int cap = s > 0 ? RT_CYL_CAP : RT_CYL_SIDE;
        if (c.z > 0) {
            if (tb > lo) { lo = tb; lo_surf = RT_CYL_BASE; }
            if (tc < hi) { hi = tc; hi_surf = cap; }
        } else {
            if (tc > lo) { lo = tc; lo_surf = cap; }
            if (tb < hi) { hi = tb; hi_surf = RT_CYL_BASE; }
        }
    } else if (!(P.z >= 0 && P.z <= 1)) {
        return 0;
    }
    if (!(lo < hi))
        return 0;                      /* missed, or only touched      */

    /* 5. report the ends at t > 0 that are surfaces of this variant */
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
