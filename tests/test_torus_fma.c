/* The copies of rt_torus_hit (src/shapes/torus.c: a portable one, and where
 * the toolchain builds them, copies whose double-double products take their
 * error term from a hardware fma) give the same hits bit for bit: hit
 * count, t, point, normal, entering flag, surface and object, on the oracle
 * rays, on those rays moved by an ulp, and on seeded random rays of every
 * kind (crossing, grazing, starting in the tube, horizontal, far origins,
 * scaled directions).  The equality holds wherever Dekker's split is exact
 * (factors below 2^996 in magnitude, math/dd.h), which the torus ensures by
 * rescaling directions whose |c|² is beyond the double range (checked on
 * directions scaled by 2^k up to |k| = 1020). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>
#include "rt/shapes.h"
#include "oracle_match.h"

#ifndef RT_TEST_DATA_DIR
#define RT_TEST_DATA_DIR "tests/data"
#endif

/* internal (src/shapes/torus.c): copy 0 portable, 1 fma + AVX2, 2 fma +
 * AVX-512; -1 when this build or CPU has no such copy */
int rt__torus_hit_copy(int copy, double r, const rt_ray *ray,
                       rt_hitinfo hits[RT_TORUS_MAX_HITS]);

#define NCOPIES 3
#define NRANDOM 100000

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static int same_vec(rt_vec3 a, rt_vec3 b)
{
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

/* Every available copy, and the dispatched rt_torus_hit, against the
 * portable copy on one ray; returns how many copies took part. */
static int check_ray(double r, const rt_ray *ray)
{
    rt_hitinfo want[RT_TORUS_MAX_HITS], got[RT_TORUS_MAX_HITS];
    int nwant = rt__torus_hit_copy(0, r, ray, want), ncopies = 0;
    assert_true(nwant >= 0 && nwant <= RT_TORUS_MAX_HITS);
    for (int copy = 1; copy <= NCOPIES; copy++) {
        int n = copy < NCOPIES ? rt__torus_hit_copy(copy, r, ray, got)
                               : rt_torus_hit(r, ray, got);
        if (n < 0)
            continue;           /* not built, or not this CPU */
        ncopies++;
        if (n != nwant)
            fail_msg("copy %d: %d hits, portable %d (r = %a, S = (%a, %a, %a), c = (%a, %a, %a))",
                     copy, n, nwant, r, ray->start.x, ray->start.y, ray->start.z,
                     ray->dir.x, ray->dir.y, ray->dir.z);
        for (int i = 0; i < n; i++) {
            if (!same_bits(got[i].t, want[i].t) || !same_vec(got[i].point, want[i].point) ||
                !same_vec(got[i].normal, want[i].normal) ||
                got[i].is_entering != want[i].is_entering ||
                got[i].surface != want[i].surface || got[i].object != want[i].object)
                fail_msg("copy %d, hit %d: t = %a, normal = (%a, %a, %a); portable t = %a, "
                         "normal = (%a, %a, %a) (r = %a, S = (%a, %a, %a), c = (%a, %a, %a))",
                         copy, i, got[i].t, got[i].normal.x, got[i].normal.y,
                         got[i].normal.z, want[i].t, want[i].normal.x, want[i].normal.y,
                         want[i].normal.z, r, ray->start.x, ray->start.y, ray->start.z,
                         ray->dir.x, ray->dir.y, ray->dir.z);
        }
    }
    return ncopies;
}

static unsigned long long rng = 0x9E3779B97F4A7C15ull;
static unsigned long long next_u64(void)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return rng;
}
static double urand(void) { return (double)(next_u64() >> 11) * (1.0 / 9007199254740992.0); }
static double srand1(void) { return 2.0 * urand() - 1.0; }

/* The oracle rays as they are and with one coordinate moved by an ulp
 * (near-tangent rays cross from two roots to none there). */
static void torus_copies_agree_on_oracle_rays(void **state)
{
    char path[1024], err[1200];
    long count = 0, used = 0;
    oracle_case *cs;
    (void)state;
    (void)oracle_evaluate;      /* only the loader of oracle_match.h is used here */
    snprintf(path, sizeof path, "%s/oracle/torus.txt", RT_TEST_DATA_DIR);
    cs = oracle_load(path, &count, err, sizeof err);
    if (cs == NULL)
        fail_msg("%s", err);
    for (long i = 0; i < count; i++) {
        used += check_ray(cs[i].param, &cs[i].ray);
        for (int j = 0; j < 4; j++) {
            rt_ray moved = cs[i].ray;
            double *v[6] = { &moved.start.x, &moved.start.y, &moved.start.z,
                             &moved.dir.x, &moved.dir.y, &moved.dir.z };
            double *p = v[next_u64() % 6];
            *p = nextafter(*p, (next_u64() & 1) ? INFINITY : -INFINITY);
            (void)check_ray(cs[i].param, &moved);
        }
    }
    free(cs);
    assert_true(used > 0);      /* at least rt_torus_hit itself took part */
}

static void torus_copies_agree_on_random_rays(void **state)
{
    static const double radii[] = { 0.5, 0.25, 0.1, 1e-2, 1e-3, 1e-4, 0.9, 0.999 };
    const double two_pi = 6.283185307179586;
    (void)state;
    for (int i = 0; i < NRANDOM; i++) {
        double r = radii[next_u64() % 8];
        rt_ray ray;
        switch (next_u64() % 6) {
        case 0:                 /* anywhere around the torus */
            ray.start = rt_vec3_make(3 * srand1(), 3 * srand1(), 3 * srand1());
            ray.dir = rt_vec3_make(srand1(), srand1(), srand1());
            break;
        case 1: {               /* through a point at distance r (1 ± 2^-k) from the core circle */
            double th = two_pi * urand(), ph = two_pi * urand(), t = 4 * urand();
            double rr = r * (1 + ldexp(srand1(), -(int)(next_u64() % 50)));
            rt_vec3 p = rt_vec3_make((1 + rr * cos(ph)) * cos(th), (1 + rr * cos(ph)) * sin(th),
                                     rr * sin(ph));
            ray.dir = rt_vec3_make(srand1(), srand1(), srand1());
            ray.start = rt_vec3_add_scaled(p, ray.dir, -t);
            break;
        }
        case 2: {               /* starting in the tube */
            double th = two_pi * urand(), ph = two_pi * urand(), rr = r * urand();
            ray.start = rt_vec3_make((1 + rr * cos(ph)) * cos(th), (1 + rr * cos(ph)) * sin(th),
                                     rr * sin(ph));
            ray.dir = rt_vec3_make(srand1(), srand1(), srand1());
            break;
        }
        case 3: {               /* direction scaled by 2^-40 ... 2^40 */
            double s = ldexp(1.0, (int)(next_u64() % 81) - 40);
            ray.start = rt_vec3_make(3 * srand1(), 3 * srand1(), 3 * srand1());
            ray.dir = rt_vec3_make(s * srand1(), s * srand1(), s * srand1());
            break;
        }
        case 4:                 /* horizontal, some along an axis */
            ray.start = rt_vec3_make(3 * srand1(), 3 * srand1(), 1.1 * r * srand1());
            ray.dir = rt_vec3_make(srand1(), (next_u64() & 1) ? 0.0 : srand1(), 0.0);
            break;
        default: {              /* far origin, up to 2^30 away */
            double f = ldexp(1.0, (int)(next_u64() % 31));
            rt_vec3 p = rt_vec3_make(srand1(), srand1(), r * srand1());
            ray.dir = rt_vec3_make(srand1(), srand1(), srand1());
            ray.start = rt_vec3_add_scaled(p, ray.dir, -f);
            break;
        }
        }
        (void)check_ray(r, &ray);
    }
}

/* Directions scaled by 2^k for |c|² beyond the double range (the torus
 * rescales them by a power of two): every copy gives the hits of the
 * unscaled ray, t scaled by 2^-k exactly and the same point and normal bit
 * for bit, all finite.  (Before the polish ran on the rescaled direction,
 * Dekker's split overflowed for k >= 998 and k <= -994 and the portable
 * copy returned NaN normals.) */
static void torus_scaled_directions_give_the_same_hits(void **state)
{
    static const int ks[] = { -1000, -994, -800, -600, 600, 800, 998, 1000, 1020 };
    (void)state;
    for (int i = 0; i < 2000; i++) {
        static const double radii[] = { 0.5, 0.1, 1e-2, 1e-4 };
        double r = radii[i % 4], th = 6.283185307179586 * urand(), m;
        rt_vec3 p = rt_vec3_make(cos(th), sin(th), 0.5 * r * srand1());
        rt_ray ray;
        int e;
        ray.dir = rt_vec3_make(srand1(), srand1(), srand1());
        m = fmax(fabs(ray.dir.x), fmax(fabs(ray.dir.y), fabs(ray.dir.z)));
        (void)frexp(m, &e);     /* largest component into [1/2, 1) */
        ray.dir = rt_vec3_make(ldexp(ray.dir.x, -e), ldexp(ray.dir.y, -e), ldexp(ray.dir.z, -e));
        if (fmin(fabs(ray.dir.x), fmin(fabs(ray.dir.y), fabs(ray.dir.z))) < 0x1p-20)
            continue;           /* keep 2^-1000 c normal: the scaling exact */
        ray.start = rt_vec3_add_scaled(p, ray.dir, -4.0);
        for (int copy = 0; copy < NCOPIES; copy++) {
            rt_hitinfo want[RT_TORUS_MAX_HITS], got[RT_TORUS_MAX_HITS];
            int nwant = rt__torus_hit_copy(copy, r, &ray, want);
            if (nwant < 0)
                continue;
            for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
                rt_ray sc = ray;
                int n;
                sc.dir = rt_vec3_make(ldexp(ray.dir.x, ks[j]), ldexp(ray.dir.y, ks[j]),
                                      ldexp(ray.dir.z, ks[j]));
                n = rt__torus_hit_copy(copy, r, &sc, got);
                if (n != nwant)
                    fail_msg("copy %d, k = %d: %d hits, unscaled %d", copy, ks[j], n, nwant);
                for (int h = 0; h < n; h++) {
                    if (!isfinite(got[h].normal.x) || !isfinite(got[h].normal.y) ||
                        !isfinite(got[h].normal.z) ||
                        !same_bits(got[h].t, ldexp(want[h].t, -ks[j])) ||
                        !same_vec(got[h].normal, want[h].normal) ||
                        !same_vec(got[h].point, want[h].point) ||
                        got[h].is_entering != want[h].is_entering)
                        fail_msg("copy %d, k = %d, hit %d: t = %a, normal = (%a, %a, %a); "
                                 "unscaled t = %a, normal = (%a, %a, %a)",
                                 copy, ks[j], h, got[h].t, got[h].normal.x, got[h].normal.y,
                                 got[h].normal.z, want[h].t, want[h].normal.x,
                                 want[h].normal.y, want[h].normal.z);
                }
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(torus_copies_agree_on_oracle_rays),
        cmocka_unit_test(torus_copies_agree_on_random_rays),
        cmocka_unit_test(torus_scaled_directions_give_the_same_hits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
