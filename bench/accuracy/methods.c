/*
 * bench/accuracy/methods.c — the methods compared by bench/accuracy.
 *
 * Each textbook method fills the same rt_hitinfo fields as rt's routine
 * (t, is_entering, surface, point, normal) so that the timings compare like
 * with like.  None has any special handling beyond what the textbook has.
 */
#include <math.h>
#include <stddef.h>
#include "methods.h"
#include "solve/solve.h"   /* rt__solve_quartic: rt's generic quartic solver */

/* ---- the sphere and the Ferrari quartic in three precisions -------------- */
#define TB_WITH_QUARTIC
#define REAL long double
#define SUF(name) ld_##name
#define R_SQRT sqrtl
#define R_CBRT cbrtl
#define R_ACOS acosl
#define R_COS cosl
#include "textbook_real.h"
#undef REAL
#undef SUF
#undef R_SQRT
#undef R_CBRT
#undef R_ACOS
#undef R_COS

#define REAL double
#define SUF(name) d_##name
#define R_SQRT sqrt
#define R_CBRT cbrt
#define R_ACOS acos
#define R_COS cos
#include "textbook_real.h"
#undef REAL
#undef SUF
#undef R_SQRT
#undef R_CBRT
#undef R_ACOS
#undef R_COS
#undef TB_WITH_QUARTIC

#define REAL float
#define SUF(name) f_##name
#define R_SQRT sqrtf
#define R_CBRT cbrtf
#define R_ACOS acosf
#define R_COS cosf
#include "textbook_real.h"
#undef REAL
#undef SUF
#undef R_SQRT
#undef R_CBRT
#undef R_ACOS
#undef R_COS

static void set_hit(rt_hitinfo *h, const rt_ray *ray, double t, int surface,
                    rt_vec3 normal)
{
    h->t = t;
    h->surface = surface;
    h->object = NULL;
    h->point = rt_ray_at(ray, t);
    h->normal = normal;
    h->is_entering = rt_vec3_dot(ray->dir, normal) < 0;
}

/* ---- sphere ---------------------------------------------------------------- */
static int m_sphere_tb(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return d_sphere_textbook(ray, h); }
static int m_sphere_tbf(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return f_sphere_textbook(ray, h); }
static int m_sphere_tbl(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return ld_sphere_textbook(ray, h); }
static int m_sphere_rt(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return rt_sphere_hit(ray, h); }

/* ---- cube: Kay–Kajiya slabs with divisions, no special case for c_i = 0 -- */
static int m_cube_tb(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{
    const double S[3] = { ray->start.x, ray->start.y, ray->start.z };
    const double c[3] = { ray->dir.x, ray->dir.y, ray->dir.z };
    double tnear = -INFINITY, tfar = INFINITY;
    int near_face = 0, far_face = 0, i, n = 0;
    (void)p; (void)f;
    for (i = 0; i < 3; i++) {
        double t1 = (-1.0 - S[i]) / c[i], t2 = (1.0 - S[i]) / c[i];
        int f1 = 2 * i + 1, f2 = 2 * i;          /* faces −x_i, +x_i */
        if (t1 > t2) {
            double x = t1; int y = f1;
            t1 = t2; t2 = x; f1 = f2; f2 = y;
        }
        if (t1 > tnear) { tnear = t1; near_face = f1; }
        if (t2 < tfar) { tfar = t2; far_face = f2; }
        if (tnear > tfar || tfar < 0)
            return 0;
    }
    {
        const double ts[2] = { tnear, tfar };
        const int fs[2] = { near_face, far_face };
        for (i = 0; i < 2; i++) {
            rt_vec3 nv = rt_vec3_make(0, 0, 0);
            double sg = fs[i] % 2 ? -1.0 : 1.0;
            if (!(ts[i] > 0))
                continue;
            if (fs[i] / 2 == 0) nv.x = sg; else if (fs[i] / 2 == 1) nv.y = sg; else nv.z = sg;
            set_hit(&h[n], ray, ts[i], fs[i], nv);
            h[n].is_entering = i == 0;
            n++;
        }
    }
    return n;
}
static int m_cube_rt(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return rt_cube_hit(ray, h); }

/* ---- tapered cylinder (Hill & Kelley): side quadratic B² − AC plus disks -- */
static void sort_hits(rt_hitinfo *h, int n)
{
    int i, j;
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && h[j].t < h[j - 1].t; j--) {
            rt_hitinfo x = h[j]; h[j] = h[j - 1]; h[j - 1] = x;
        }
}

static int m_taper_tb(double s, unsigned flags, const rt_ray *ray, rt_hitinfo *h)
{
    const rt_vec3 S = ray->start, c = ray->dir;
    const double k = s - 1.0, F = 1.0 + k * S.z;
    double A = c.x * c.x + c.y * c.y - k * k * c.z * c.z;
    double B = S.x * c.x + S.y * c.y - F * k * c.z;
    double C = S.x * S.x + S.y * S.y - F * F;
    double disc = B * B - A * C, t;
    int n = 0, i;

    if (disc >= 0) {
        double sq = sqrt(disc), ts[2];
        ts[0] = (-B - sq) / A;
        ts[1] = (-B + sq) / A;
        for (i = 0; i < 2; i++) {
            double z = S.z + c.z * ts[i];
            if (z >= 0 && z <= 1 && ts[i] > 0) {
                rt_vec3 p = rt_ray_at(ray, ts[i]);
                set_hit(&h[n++], ray, ts[i], RT_CYL_SIDE,
                        rt_vec3_make(p.x, p.y, -k * (1.0 + k * p.z)));
            }
        }
    }
    if (!(flags & RT_CYL_OPEN_BASE)) {               /* base disk z = 0 */
        t = -S.z / c.z;
        if (t > 0) {
            double x = S.x + c.x * t, y = S.y + c.y * t;
            if (x * x + y * y <= 1) {
                set_hit(&h[n], ray, t, RT_CYL_BASE, rt_vec3_make(0, 0, -1));
                h[n++].point.z = 0;
            }
        }
    }
    if (s > 0 && !(flags & RT_CYL_OPEN_CAP)) {       /* cap disk z = 1 */
        t = (1.0 - S.z) / c.z;
        if (t > 0) {
            double x = S.x + c.x * t, y = S.y + c.y * t;
            if (x * x + y * y <= s * s) {
                set_hit(&h[n], ray, t, RT_CYL_CAP, rt_vec3_make(0, 0, 1));
                h[n++].point.z = 1;
            }
        }
    }
    sort_hits(h, n);
    return n;
}
static int m_taper_rt(double s, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ return rt_tapered_cylinder_hit(s, f, ray, h); }

/* ---- plane, square, disk: t = −Sz / cz ------------------------------------ */
static int planar_tb(int part, const rt_ray *ray, rt_hitinfo *h)
{
    double t = -ray->start.z / ray->dir.z, x, y;
    if (!(t > 0))
        return 0;
    x = ray->start.x + ray->dir.x * t;
    y = ray->start.y + ray->dir.y * t;
    if (part == K_SQUARE && !(fabs(x) <= 1 && fabs(y) <= 1))
        return 0;
    if (part == K_DISK && !(x * x + y * y <= 1))
        return 0;
    h[0].t = t;
    h[0].is_entering = ray->dir.z < 0;
    h[0].surface = 0;
    h[0].object = NULL;
    h[0].point = rt_vec3_make(x, y, 0);
    h[0].normal = rt_vec3_make(0, 0, 1);
    return 1;
}
static int m_plane_tb(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return planar_tb(K_PLANE, ray, h); }
static int m_square_tb(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return planar_tb(K_SQUARE, ray, h); }
static int m_disk_tb(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return planar_tb(K_DISK, ray, h); }
static int m_plane_rt(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return rt_plane_hit(ray, h); }
static int m_square_rt(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return rt_square_hit(ray, h); }
static int m_disk_rt(double p, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)p; (void)f; return rt_disk_hit(ray, h); }

/* ---- torus ------------------------------------------------------------------ */
/* hits from the roots of the quartic in t: ascending, t > 0, normal = ∇F/4 */
static int torus_hits(double r, const rt_ray *ray, double *t, int n, rt_hitinfo *h)
{
    int i, j, m = 0;
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && t[j] < t[j - 1]; j--) {
            double x = t[j]; t[j] = t[j - 1]; t[j - 1] = x;
        }
    for (i = 0; i < n; i++) {
        rt_vec3 p;
        double g;
        if (!(t[i] > 0) || !isfinite(t[i]))
            continue;
        p = rt_ray_at(ray, t[i]);
        g = rt_vec3_dot(p, p) + 1.0 - r * r;
        set_hit(&h[m++], ray, t[i], 0, rt_vec3_make(g * p.x - 2 * p.x, g * p.y - 2 * p.y, g * p.z));
    }
    return m;
}
static int m_torus_tb(double r, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{
    double t[4];
    int n = d_torus_ferrari_roots(r, ray, 0, t);
    (void)f;
    return torus_hits(r, ray, t, n, h);
}
static int m_torus_tb_newton(double r, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{
    double t[4];
    int n = d_torus_ferrari_roots(r, ray, 1, t);
    (void)f;
    return torus_hits(r, ray, t, n, h);
}
static int m_torus_ld_newton(double r, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{
    double t[4];
    int n = ld_torus_ferrari_roots(r, ray, 1, t);
    (void)f;
    return torus_hits(r, ray, t, n, h);
}
static int m_torus_yuksel_raw(double r, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{
    double k[5], t[4];
    int n;
    (void)f;
    d_torus_quartic(r, ray, k);
    n = rt__solve_quartic(k, 0.0, INFINITY, t);
    return torus_hits(r, ray, t, n, h);
}
static int m_torus_rt(double r, unsigned f, const rt_ray *ray, rt_hitinfo *h)
{ (void)f; return rt_torus_hit(r, ray, h); }

const char *const acc_style_names[ST_COUNT] = {
    "textbook (double)", "textbook in float", "textbook in long double",
    "textbook + long-double Newton", "textbook in long double + Newton",
    "other solver", "rt"
};

const acc_method acc_methods[] = {
    { K_SPHERE, "textbook", "a t^2 + 2b t + c, disc = b^2 - ac, roots (-b +- sqrt(disc))/a, double",
      m_sphere_tb, ST_TEXTBOOK },
    { K_SPHERE, "tb-float", "the same formula in float (inputs rounded to float)",
      m_sphere_tbf, ST_FLOAT },
    { K_SPHERE, "tb-ldouble", "the same formula in long double (x87 80-bit)",
      m_sphere_tbl, ST_LONGDOUBLE },
    { K_SPHERE, "rt", "rt_sphere_hit", m_sphere_rt, ST_RT },
    { K_CUBE, "textbook", "Kay-Kajiya slabs, (+-1 - S_i)/c_i, no special case for c_i = 0",
      m_cube_tb, ST_TEXTBOOK },
    { K_CUBE, "rt", "rt_cube_hit", m_cube_rt, ST_RT },
    { K_TAPER, "textbook", "Hill & Kelley: side B^2 - AC in double, 0<=z<=1, plus base/cap disks",
      m_taper_tb, ST_TEXTBOOK },
    { K_TAPER, "rt", "rt_tapered_cylinder_hit", m_taper_rt, ST_RT },
    { K_PLANE, "textbook", "t = -Sz/cz", m_plane_tb, ST_TEXTBOOK },
    { K_PLANE, "rt", "rt_plane_hit", m_plane_rt, ST_RT },
    { K_SQUARE, "textbook", "t = -Sz/cz, then |x|,|y| <= 1", m_square_tb, ST_TEXTBOOK },
    { K_SQUARE, "rt", "rt_square_hit", m_square_rt, ST_RT },
    { K_DISK, "textbook", "t = -Sz/cz, then x^2 + y^2 <= 1", m_disk_tb, ST_TEXTBOOK },
    { K_DISK, "rt", "rt_disk_hit", m_disk_rt, ST_RT },
    { K_TORUS, "textbook", "quartic in t from S, c; Ferrari (resolvent cubic + 2 quadratics), "
      "|x| < 1e-9 zero tests, double", m_torus_tb, ST_TEXTBOOK },
    { K_TORUS, "tb+newton", "the same, then one Newton step per root on the quartic in long double",
      m_torus_tb_newton, ST_POLISH },
    { K_TORUS, "tb-ld+newton", "Ferrari entirely in long double, then one long-double Newton step",
      m_torus_ld_newton, ST_LD_POLISH },
    { K_TORUS, "yuksel-raw", "rt's generic quartic solver (rt__solve_quartic, Yuksel bracketing) "
      "on the textbook quartic in t", m_torus_yuksel_raw, ST_OTHER },
    { K_TORUS, "rt", "rt_torus_hit", m_torus_rt, ST_RT },
};
const int acc_nmethods = (int)(sizeof acc_methods / sizeof acc_methods[0]);
