/*
 * test_oracle.c — the generic shapes' hit routines against the exact
 * reference data in tests/data/oracle/<shape>.txt (written by
 * tools/oracle/gen_oracle.c at 1024 bits, verified by check_oracle.c with
 * exact rationals and Sturm sequences; regenerate with tools/oracle/run.sh).
 * This suite needs no MPFR: it reads the exact double inputs (hex floats)
 * and the exact roots (nearest double + fraction of an ulp).
 *
 * For every shape and case family it measures: missed crossing roots, false
 * roots (a reported hit matching no exact root within a tolerance derived
 * from the root's conditioning), wrong surface ids, wrong is_entering flags,
 * hits out of order / not positive, the max and median relative error of t
 * and the max error in ulps (over crossing roots), and ns per call; it
 * prints a table and asserts the bars:
 *   sphere, cube, cylinder, frustum, cone, plane, square, disk: 0 missed,
 *     0 false, 0 wrong surface/entering, 0 badly ordered, in every family
 *     but graze_rot_k13 (randomly rotated grazing at k >= 13: reported
 *     only); max error <= 4 ulps on easy, far, scale, graze_axis;
 *   torus: 0 missed / false / wrong / badly ordered and max relative error
 *     <= 1e-13 in every family but graze_rot_k13.
 * A touch (tangent) root may be reported (as up to two hits) or not; so may
 * a hit exactly on the rim of a square, a disk or an open tube end.
 *
 * KNOWN FAILURES (reported, not asserted; see known_failures[] below), as
 * measured when this suite was written — the lead engineer decides:
 *   none.  (torus/graze_axis/relerr was 3.8e-8 and torus/graze_rot/relerr
 *   6.8e-9, then 2.2e-11; torus/easy 2.3e-11, torus/inside 7.7e-12,
 *   torus/top 7.0e-4 before the extended polish.  rt_torus_hit now polishes
 *   with the torus function in double-double along the original ray — no
 *   long double — and all torus families are within ~0.5 ulp.)
 * Set RT_ORACLE_VERBOSE=1 to print each family's worst ray (exact inputs).
 */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "test_util.h"
#include "rt/shapes.h"
#include "oracle_match.h"

#ifndef RT_TEST_DATA_DIR
#define RT_TEST_DATA_DIR "tests/data"
#endif

/* "shape/family/metric" entries that are known to miss their bar: printed,
 * not asserted.  metric is one of: missed false surface entering order
 * ulps relerr. */
static const char *const known_failures[] = {
    NULL
};

enum { K_SPHERE, K_CUBE, K_TAPER, K_PLANE, K_SQUARE, K_DISK, K_TORUS };

typedef struct { const char *name; int kind; int maxhits; } shape_desc;
static const shape_desc shapes[] = {
    { "sphere", K_SPHERE, RT_SPHERE_MAX_HITS },
    { "cube", K_CUBE, RT_CUBE_MAX_HITS },
    { "cylinder", K_TAPER, RT_TAPERED_CYLINDER_MAX_HITS },
    { "frustum", K_TAPER, RT_TAPERED_CYLINDER_MAX_HITS },
    { "cone", K_TAPER, RT_TAPERED_CYLINDER_MAX_HITS },
    { "plane", K_PLANE, RT_PLANE_MAX_HITS },
    { "square", K_SQUARE, RT_PLANE_MAX_HITS },
    { "disk", K_DISK, RT_PLANE_MAX_HITS },
    { "torus", K_TORUS, RT_TORUS_MAX_HITS },
};
#define NSHAPES (int)(sizeof shapes / sizeof shapes[0])

typedef oracle_root root_t;
typedef oracle_case case_t;

typedef struct {
    char name[32];
    long rays, crossings, touches, missed, falses, surface, entering, order;
    double maxrel, maxulps, ns;
    long worst;          /* case index of the max ulps error, -1 none */
    double worst_t, worst_drel, worst_exact;
    double *rel;         /* relative errors of matched crossings */
    long nrel, caprel;
    int first, count;    /* the family's cases in the shape's array */
} fam_stats;

static long cur_case;

static int call_hit(const shape_desc *sd, const case_t *c, rt_hitinfo *h)
{
    switch (sd->kind) {
    case K_SPHERE: return rt_sphere_hit(&c->ray, h);
    case K_CUBE: return rt_cube_hit(&c->ray, h);
    case K_TAPER: return rt_tapered_cylinder_hit(c->param, c->flags, &c->ray, h);
    case K_PLANE: return rt_plane_hit(&c->ray, h);
    case K_SQUARE: return rt_square_hit(&c->ray, h);
    case K_DISK: return rt_disk_hit(&c->ray, h);
    default: return rt_torus_hit(c->param, &c->ray, h);
    }
}

static void add_rel(fam_stats *f, double v)
{
    if (f->nrel == f->caprel) {
        long cap = f->caprel ? 2 * f->caprel : 256;
        double *n = realloc(f->rel, (size_t)cap * sizeof *n);
        assert_non_null(n);
        f->rel = n; f->caprel = cap;
    }
    f->rel[f->nrel++] = v;
}

/* the case's hits matched to its exact roots (oracle_match.h), into f */
static void evaluate(const case_t *c, const rt_hitinfo *h, int nh, fam_stats *f)
{
    oracle_match m;
    int i;
    oracle_evaluate(c, h, nh, &m);
    f->crossings += m.crossings;
    f->touches += m.touches;
    f->missed += m.missed;
    f->falses += m.falses;
    f->surface += m.surface;
    f->entering += m.entering;
    f->order += m.order;
    for (i = 0; i < m.nmatched; i++) {
        if (m.ulps[i] > f->maxulps) {
            f->maxulps = m.ulps[i]; f->worst = cur_case; f->worst_t = m.t[i];
            f->worst_drel = m.drel[i]; f->worst_exact = m.exact[i];
        }
        if (m.rel[i] > f->maxrel) f->maxrel = m.rel[i];
        add_rel(f, m.rel[i]);
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int is_known(const char *shape, const char *fam, const char *metric)
{
    char key[128];
    int i;
    snprintf(key, sizeof key, "%.31s/%.31s/%.31s", shape, fam, metric);
    for (i = 0; known_failures[i]; i++)
        if (!strcmp(known_failures[i], key)) return 1;
    return 0;
}

static int n_fail;

static void bar(const char *shape, const char *fam, const char *metric, int ok, double val,
                const char *limit)
{
    if (ok) return;
    if (is_known(shape, fam, metric)) {
        printf("  KNOWN FAILURE %s/%s: %s = %g (bar %s)\n", shape, fam, metric, val, limit);
        return;
    }
    printf("  FAIL %s/%s: %s = %g (bar %s)\n", shape, fam, metric, val, limit);
    n_fail++;
}

static void run_shape(const shape_desc *sd)
{
    char path[1024], err[1200];
    case_t *cases;
    long ncase = 0, i;
    fam_stats fams[32];
    int nf = 0, fi, torus = sd->kind == K_TORUS;

    snprintf(path, sizeof path, "%s/oracle/%s.txt", RT_TEST_DATA_DIR, sd->name);
    cases = oracle_load(path, &ncase, err, sizeof err);
    if (cases == NULL) fail_msg("%s", err);

    memset(fams, 0, sizeof fams);
    for (fi = 0; fi < 32; fi++) fams[fi].worst = -1;
    for (i = 0; i < ncase; i++) {
        if (nf == 0 || strcmp(fams[nf - 1].name, cases[i].fam)) {
            assert_true(nf < 32);
            snprintf(fams[nf].name, sizeof fams[nf].name, "%s", cases[i].fam);
            fams[nf].first = (int)i;
            nf++;
        }
        fams[nf - 1].count++;
    }

    printf("\n%-8s %-14s %5s %5s %5s %6s %5s %5s %5s %5s %9s %9s %9s %7s\n", sd->name, "family",
           "rays", "cross", "touch", "missed", "false", "surf", "enter", "order",
           "max_rel", "med_rel", "max_ulps", "ns/call");
    for (fi = 0; fi < nf; fi++) {
        fam_stats *f = &fams[fi];
        rt_hitinfo h[RT_MAX_SHAPE_HITS];
        int reps, rep;
        clock_t c0, c1;
        double sink = 0;
        for (i = f->first; i < f->first + f->count; i++) {
            int nh;
            memset(h, 0, sizeof h);
            cur_case = i;
            nh = call_hit(sd, &cases[i], h);
            f->rays++;
            if (nh < 0 || nh > sd->maxhits) { f->falses++; f->order++; continue; }
            evaluate(&cases[i], h, nh, f);
        }
        /* timing: enough repetitions for ~2 ms of clock() */
        reps = 4;
        for (;;) {
            c0 = clock();
            for (rep = 0; rep < reps; rep++)
                for (i = f->first; i < f->first + f->count; i++)
                    sink += call_hit(sd, &cases[i], h);
            c1 = clock();
            if ((double)(c1 - c0) / CLOCKS_PER_SEC > 2e-3 || reps > 1 << 16) break;
            reps *= 4;
        }
        f->ns = (double)(c1 - c0) / CLOCKS_PER_SEC * 1e9 / ((double)reps * f->count) + 0 * sink;
        {
            double med = 0;
            if (f->nrel) { qsort(f->rel, (size_t)f->nrel, sizeof(double), cmp_double); med = f->rel[f->nrel / 2]; }
            printf("%-8s %-14s %5ld %5ld %5ld %6ld %5ld %5ld %5ld %5ld %9.2e %9.2e %9.2f %7.1f\n",
                   sd->name, f->name, f->rays, f->crossings, f->touches, f->missed, f->falses,
                   f->surface, f->entering, f->order, f->maxrel, med, f->maxulps, f->ns);
        }
    }
    if (getenv("RT_ORACLE_VERBOSE"))
        for (fi = 0; fi < nf; fi++) {
            const fam_stats *f = &fams[fi];
            const case_t *c;
            if (f->worst < 0) continue;
            c = &cases[f->worst];
            printf("  worst %s/%s: k=%d param=%a flags=%u S=(%a,%a,%a) c=(%a,%a,%a) "
                   "t=%.17g exact~%.17g drel=%.2e (%.1f ulps)\n", sd->name, f->name, c->k,
                   c->param, c->flags, c->ray.start.x, c->ray.start.y, c->ray.start.z,
                   c->ray.dir.x, c->ray.dir.y, c->ray.dir.z, f->worst_t, f->worst_exact,
                   f->worst_drel, f->maxulps);
        }
    /* the bars */
    for (fi = 0; fi < nf; fi++) {
        fam_stats *f = &fams[fi];
        const char *n = f->name;
        if (!strcmp(n, "graze_rot_k13")) continue;     /* ill-conditioned band: reported only */
        bar(sd->name, n, "missed", f->missed == 0, (double)f->missed, "0");
        bar(sd->name, n, "false", f->falses == 0, (double)f->falses, "0");
        bar(sd->name, n, "surface", f->surface == 0, (double)f->surface, "0");
        bar(sd->name, n, "entering", f->entering == 0, (double)f->entering, "0");
        bar(sd->name, n, "order", f->order == 0, (double)f->order, "0");
        if (torus)
            bar(sd->name, n, "relerr", f->maxrel <= 1e-13, f->maxrel, "1e-13");
        else if (!strcmp(n, "easy") || !strcmp(n, "far") || !strcmp(n, "scale") ||
                 !strcmp(n, "graze_axis"))
            bar(sd->name, n, "ulps", f->maxulps <= 4, f->maxulps, "4");
    }
    for (fi = 0; fi < nf; fi++) free(fams[fi].rel);
    free(cases);
}

static void test_shape(void **state)
{
    const shape_desc *sd = *state;
    n_fail = 0;
    run_shape(sd);
    if (n_fail) fail_msg("%s: %d bar(s) missed (see the table)", sd->name, n_fail);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        { "oracle_sphere", test_shape, NULL, NULL, (void *)&shapes[0] },
        { "oracle_cube", test_shape, NULL, NULL, (void *)&shapes[1] },
        { "oracle_cylinder", test_shape, NULL, NULL, (void *)&shapes[2] },
        { "oracle_frustum", test_shape, NULL, NULL, (void *)&shapes[3] },
        { "oracle_cone", test_shape, NULL, NULL, (void *)&shapes[4] },
        { "oracle_plane", test_shape, NULL, NULL, (void *)&shapes[5] },
        { "oracle_square", test_shape, NULL, NULL, (void *)&shapes[6] },
        { "oracle_disk", test_shape, NULL, NULL, (void *)&shapes[7] },
        { "oracle_torus", test_shape, NULL, NULL, (void *)&shapes[8] },
    };
    (void)NSHAPES;
    return cmocka_run_group_tests(tests, NULL, NULL);
}
