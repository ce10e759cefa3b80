/*
 * bench/accuracy/textbook_real.h — the textbook sphere and the textbook
 * closed-form (Ferrari) quartic, written once for a floating type REAL and
 * included by methods.c once per type (float, double, long double).
 *
 * Before including, define:
 *   REAL           the working type
 *   SUF(name)      name with the type's suffix pasted on
 *   R_SQRT R_CBRT R_ACOS R_COS   the type's <math.h> functions
 *   TB_WITH_QUARTIC  (optional) also the quartic solver and the torus; the
 *                  long double instance must come first (its quartic is
 *                  used by the others' Newton polish)
 *
 * Everything here is deliberately the textbook formula, with the textbook's
 * absolute zero test (|x| < 1e-9, Schwarze's EQN_EPS in Graphics Gems I),
 * not a robust method: this is what rt is measured against.
 */

/* ---- sphere: a t² + 2 b t + c = 0, disc = b² − a c ------------------------ */
static int SUF(sphere_textbook)(const rt_ray *ray, rt_hitinfo *h)
{
    const REAL Sx = (REAL)ray->start.x, Sy = (REAL)ray->start.y, Sz = (REAL)ray->start.z;
    const REAL cx = (REAL)ray->dir.x, cy = (REAL)ray->dir.y, cz = (REAL)ray->dir.z;
    REAL a = cx * cx + cy * cy + cz * cz;
    REAL b = Sx * cx + Sy * cy + Sz * cz;
    REAL c = Sx * Sx + Sy * Sy + Sz * Sz - 1;
    REAL disc = b * b - a * c, sq, t[2];
    int n = 0, i;

    if (disc < 0)
        return 0;
    sq = R_SQRT(disc);
    t[0] = (-b - sq) / a;
    t[1] = (-b + sq) / a;
    for (i = 0; i < 2; i++) {
        if (!(t[i] > 0))
            continue;
        h[n].t = (double)t[i];
        h[n].is_entering = i == 0;
        h[n].surface = 0;
        h[n].object = NULL;
        h[n].point = rt_ray_at(ray, h[n].t);
        h[n].normal = h[n].point;
        n++;
    }
    return n;
}

#ifdef TB_WITH_QUARTIC
/* ---- closed-form quadratic, cubic and quartic (Cardano, Ferrari) ----------
 * Coefficients ascending: c[i] multiplies x^i.  Roots unordered. */
#define TB_EPS ((REAL)1e-9)
#define TB_ISZERO(x) ((x) > -TB_EPS && (x) < TB_EPS)

static int SUF(tb_quadratic)(const REAL c[3], REAL s[2])
{
    REAL p = c[1] / (2 * c[2]), q = c[0] / c[2], D = p * p - q;
    if (TB_ISZERO(D)) {
        s[0] = -p;
        return 1;
    }
    if (D < 0)
        return 0;
    D = R_SQRT(D);
    s[0] = D - p;
    s[1] = -D - p;
    return 2;
}

static int SUF(tb_cubic)(const REAL c[4], REAL s[3])
{
    /* x³ + A x² + B x + C; x = y − A/3 gives y³ + 3 p y + 2 q = 0 */
    REAL A = c[2] / c[3], B = c[1] / c[3], C = c[0] / c[3];
    REAL sq_A = A * A;
    REAL p = (REAL)(1.0 / 3) * (-(REAL)(1.0 / 3) * sq_A + B);
    REAL q = (REAL)0.5 * ((REAL)(2.0 / 27) * A * sq_A - (REAL)(1.0 / 3) * A * B + C);
    REAL cb_p = p * p * p, D = q * q + cb_p, sub;
    int n, i;

    if (TB_ISZERO(D)) {
        if (TB_ISZERO(q)) {                      /* one triple root */
            s[0] = 0;
            n = 1;
        } else {                                 /* a single and a double root */
            REAL u = R_CBRT(-q);
            s[0] = 2 * u;
            s[1] = -u;
            n = 2;
        }
    } else if (D < 0) {                          /* casus irreducibilis: three real roots */
        REAL phi = (REAL)(1.0 / 3) * R_ACOS(-q / R_SQRT(-cb_p));
        REAL t = 2 * R_SQRT(-p);
        const REAL pi3 = (REAL)1.047197551196597746154214461093167628L;
        s[0] = t * R_COS(phi);
        s[1] = -t * R_COS(phi + pi3);
        s[2] = -t * R_COS(phi - pi3);
        n = 3;
    } else {                                     /* one real root */
        REAL sqrt_D = R_SQRT(D);
        REAL u = R_CBRT(sqrt_D - q), v = -R_CBRT(sqrt_D + q);
        s[0] = u + v;
        n = 1;
    }
    sub = (REAL)(1.0 / 3) * A;
    for (i = 0; i < n; i++)
        s[i] -= sub;
    return n;
}

static int SUF(tb_quartic)(const REAL c[5], REAL s[4])
{
    /* x⁴ + A x³ + B x² + C x + D; x = y − A/4 gives y⁴ + p y² + q y + r */
    REAL A = c[3] / c[4], B = c[2] / c[4], C = c[1] / c[4], D = c[0] / c[4];
    REAL sq_A = A * A;
    REAL p = -(REAL)(3.0 / 8) * sq_A + B;
    REAL q = (REAL)(1.0 / 8) * sq_A * A - (REAL)0.5 * A * B + C;
    REAL r = -(REAL)(3.0 / 256) * sq_A * sq_A + (REAL)(1.0 / 16) * sq_A * B
             - (REAL)0.25 * A * C + D;
    REAL k[4], z, u, v, sub;
    int n, i;

    if (TB_ISZERO(r)) {                          /* y (y³ + p y + q) = 0 */
        k[0] = q;
        k[1] = p;
        k[2] = 0;
        k[3] = 1;
        n = SUF(tb_cubic)(k, s);
        s[n++] = 0;
    } else {
        /* the resolvent cubic z³ − p/2 z² − r z + (r p / 2 − q² / 8) = 0 */
        k[0] = (REAL)0.5 * r * p - (REAL)(1.0 / 8) * q * q;
        k[1] = -r;
        k[2] = -(REAL)0.5 * p;
        k[3] = 1;
        (void)SUF(tb_cubic)(k, s);
        z = s[0];                                /* one real root of it */
        u = z * z - r;
        v = 2 * z - p;
        if (TB_ISZERO(u))
            u = 0;
        else if (u > 0)
            u = R_SQRT(u);
        else
            return 0;
        if (TB_ISZERO(v))
            v = 0;
        else if (v > 0)
            v = R_SQRT(v);
        else
            return 0;
        /* two quadratics y² ± v y + (z ∓ u) */
        k[0] = z - u;
        k[1] = q < 0 ? -v : v;
        k[2] = 1;
        n = SUF(tb_quadratic)(k, s);
        k[0] = z + u;
        k[1] = q < 0 ? v : -v;
        k[2] = 1;
        n += SUF(tb_quadratic)(k, s + n);
    }
    sub = (REAL)0.25 * A;
    for (i = 0; i < n; i++)
        s[i] -= sub;
    return n;
}

/* The torus quartic in t expanded directly from S and c (no shift, no
 * normalisation): with a = c·c, b = S·c, K = S·S + 1 − r²,
 *   (a t² + 2 b t + K)² − 4 ((cx² + cy²) t² + 2 (Sx cx + Sy cy) t + Sx² + Sy²). */
static void SUF(torus_quartic)(double rr, const rt_ray *ray, REAL k[5])
{
    const REAL Sx = (REAL)ray->start.x, Sy = (REAL)ray->start.y, Sz = (REAL)ray->start.z;
    const REAL cx = (REAL)ray->dir.x, cy = (REAL)ray->dir.y, cz = (REAL)ray->dir.z;
    const REAL r = (REAL)rr;
    REAL a = cx * cx + cy * cy + cz * cz;
    REAL b = Sx * cx + Sy * cy + Sz * cz;
    REAL K = Sx * Sx + Sy * Sy + Sz * Sz + 1 - r * r;
    k[4] = a * a;
    k[3] = 4 * a * b;
    k[2] = 4 * b * b + 2 * a * K - 4 * (cx * cx + cy * cy);
    k[1] = 4 * b * K - 8 * (Sx * cx + Sy * cy);
    k[0] = K * K - 4 * (Sx * Sx + Sy * Sy);
}

/* The roots of the torus quartic by Ferrari in REAL; if `polish`, each root
 * then gets one Newton step on the quartic evaluated in long double. */
static int SUF(torus_ferrari_roots)(double r, const rt_ray *ray, int polish, double t[4])
{
    REAL k[5], s[4];
    int n, i;
    SUF(torus_quartic)(r, ray, k);
    n = SUF(tb_quartic)(k, s);
    if (polish) {
        long double kl[5];
        ld_torus_quartic(r, ray, kl);
        for (i = 0; i < n; i++) {
            long double x = (long double)s[i];
            long double f = (((kl[4] * x + kl[3]) * x + kl[2]) * x + kl[1]) * x + kl[0];
            long double d = ((4 * kl[4] * x + 3 * kl[3]) * x + 2 * kl[2]) * x + kl[1];
            if (d != 0)
                x -= f / d;
            t[i] = (double)x;
        }
    } else {
        for (i = 0; i < n; i++)
            t[i] = (double)s[i];
    }
    return n;
}

#undef TB_EPS
#undef TB_ISZERO
#endif /* TB_WITH_QUARTIC */
