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
 *   torus/graze_axis/relerr 3.8e-8, torus/graze_rot/relerr 6.8e-9 (2.2e-11
 *   since the long-double polish of rt_torus_hit, which also brought
 *   torus/easy (was 2.3e-11), torus/inside (7.7e-12) and torus/top (7.0e-4,
 *   near-4-fold root) under the bar: removed from the list)
 * Set RT_ORACLE_VERBOSE=1 to print each family's worst ray (exact inputs).
 */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "test_util.h"
#include "rt/shapes.h"

#ifndef RT_TEST_DATA_DIR
#define RT_TEST_DATA_DIR "tests/data"
#endif

/* "shape/family/metric" entries that are known to miss their bar: printed,
 * not asserted.  metric is one of: missed false surface entering order
 * ulps relerr. */
static const char *const known_failures[] = {
    "torus/graze_axis/relerr",
    "torus/graze_rot/relerr",
#if LDBL_MANT_DIG != 64
    /* without x87 extended precision rt_torus_hit polishes in double */
    "torus/easy/relerr",
    "torus/inside/relerr",
    "torus/top/relerr",
#endif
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

#define MAXROOTS 8
typedef struct {
    char kind;          /* 'C' crossing, 'T' touch, 'B' boundary */
    int entering;
    unsigned mask;
    double hi, ulpfrac, drel;
} root_t;

typedef struct {
    char fam[32];
    int k;
    double param;
    unsigned flags;
    rt_ray ray;
    int n;
    root_t r[MAXROOTS];
} case_t;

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

static double ulp_of(double x)
{
    int e;
    frexp(x, &e);
    return ldexp(1.0, e - 53);
}

/* signed error of t against the exact root, in ulps of the root */
static double err_ulps(double t, const root_t *r)
{
    return (t - r->hi) / ulp_of(r->hi) - r->ulpfrac;
}

static double tolerance(const root_t *r)
{
    double rel = 1e3 * r->drel;
    if (rel < 1e-9) rel = 1e-9;
    return rel * r->hi;
}

static int parse_case(const char *line, case_t *c)
{
    char *e;
    const char *p = line;
    int n, i;
    double v[6];
    if (sscanf(p, "%31s %d%n", c->fam, &c->k, &n) != 2) return 0;
    p += n;
    c->param = strtod(p, &e); p = e;
    c->flags = (unsigned)strtoul(p, &e, 10); p = e;
    for (i = 0; i < 6; i++) { v[i] = strtod(p, &e); if (e == p) return 0; p = e; }
    c->ray.start = rt_vec3_make(v[0], v[1], v[2]);
    c->ray.dir = rt_vec3_make(v[3], v[4], v[5]);
    c->n = (int)strtol(p, &e, 10); if (e == p) return 0; p = e;
    if (c->n < 0 || c->n > MAXROOTS) return 0;
    for (i = 0; i < c->n; i++) {
        root_t *r = &c->r[i];
        char kind[4];
        while (*p == ' ') p++;
        if (sscanf(p, "%3s%n", kind, &n) != 1) return 0;
        p += n;
        r->kind = kind[0];
        r->entering = (int)strtol(p, &e, 10); p = e;
        r->mask = (unsigned)strtoul(p, &e, 10); p = e;
        r->hi = strtod(p, &e); if (e == p) return 0; p = e;
        r->ulpfrac = strtod(p, &e); p = e;
        r->drel = strtod(p, &e); p = e;
        (void)strtol(p, &e, 10); p = e;            /* multiplicity: info only */
        (void)strtod(p, &e); if (e == p) return 0; p = e;   /* decimal root */
    }
    return 1;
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

/* match the reported hits to the exact roots: an order-preserving matching
 * that maximises the number of matches (then minimises the error); a
 * crossing root takes one hit, a touch or boundary root up to two */
static void evaluate(const case_t *c, const rt_hitinfo *h0, int nh, fam_stats *f)
{
    int slot_root[2 * MAXROOTS], ns = 0, i, j;
    double t[RT_MAX_SHAPE_HITS];
    rt_hitinfo h[RT_MAX_SHAPE_HITS];
    int best[RT_MAX_SHAPE_HITS + 1][2 * MAXROOTS + 1];
    double cost[RT_MAX_SHAPE_HITS + 1][2 * MAXROOTS + 1];
    int choice[RT_MAX_SHAPE_HITS + 1][2 * MAXROOTS + 1];
    int match_of_hit[RT_MAX_SHAPE_HITS];
    int root_hits[MAXROOTS];

    for (i = 0; i < c->n; i++) {
        slot_root[ns++] = i;
        if (c->r[i].kind != 'C') slot_root[ns++] = i;
        if (c->r[i].kind == 'C') f->crossings++; else f->touches++;
    }
    for (i = 0; i < nh; i++) {
        h[i] = h0[i];
        if (!(h[i].t > 0) || !isfinite(h[i].t) || (i > 0 && h[i].t < h[i - 1].t)) f->order++;
    }
    /* keep the matching meaningful even if the order is wrong */
    for (i = 1; i < nh; i++)
        for (j = i; j > 0 && h[j].t < h[j - 1].t; j--) { rt_hitinfo x = h[j]; h[j] = h[j - 1]; h[j - 1] = x; }
    for (i = 0; i < nh; i++) t[i] = h[i].t;

    /* best[i][j]: most matches of the first i hits with the first j slots,
     * cost: sum of |error|/tolerance; choice: 1 hit unmatched, 2 slot
     * unused, 3 matched */
    for (i = 0; i <= nh; i++)
        for (j = 0; j <= ns; j++) {
            best[i][j] = 0; cost[i][j] = 0; choice[i][j] = 0;
            if (i > 0) { best[i][j] = best[i - 1][j]; cost[i][j] = cost[i - 1][j]; choice[i][j] = 1; }
            if (j > 0 && (choice[i][j] == 0 || best[i][j - 1] > best[i][j] ||
                          (best[i][j - 1] == best[i][j] && cost[i][j - 1] < cost[i][j]))) {
                best[i][j] = best[i][j - 1]; cost[i][j] = cost[i][j - 1]; choice[i][j] = 2;
            }
            if (i > 0 && j > 0) {
                const root_t *r = &c->r[slot_root[j - 1]];
                double d = fabs(t[i - 1] - r->hi), tol = tolerance(r);
                if (d <= tol) {
                    int b = best[i - 1][j - 1] + 1;
                    double cc = cost[i - 1][j - 1] + d / tol;
                    if (b > best[i][j] || (b == best[i][j] && cc < cost[i][j])) {
                        best[i][j] = b; cost[i][j] = cc; choice[i][j] = 3;
                    }
                }
            }
        }
    for (i = 0; i < nh; i++) match_of_hit[i] = -1;
    {
        int x = nh, y = ns;
        while (x > 0 || y > 0) {
            int ch = choice[x][y];
            if (ch == 3) { match_of_hit[x - 1] = slot_root[y - 1]; x--; y--; }
            else if (ch == 1) x--;
            else y--;
        }
    }
    for (i = 0; i < c->n; i++) root_hits[i] = 0;
    for (i = 0; i < nh; i++) {
        int ri = match_of_hit[i];
        const root_t *r;
        if (ri < 0) { f->falses++; continue; }
        r = &c->r[ri];
        root_hits[ri]++;
        if (h[i].surface < 0 || h[i].surface > 31 || !(r->mask & (1u << h[i].surface))) f->surface++;
        if (r->kind == 'C') {
            double eu = fabs(err_ulps(h[i].t, r)), rel = eu * ulp_of(r->hi) / r->hi;
            if (h[i].is_entering != r->entering) f->entering++;
            if (eu > f->maxulps) {
                f->maxulps = eu; f->worst = cur_case; f->worst_t = h[i].t;
                f->worst_drel = r->drel; f->worst_exact = r->hi;
            }
            if (rel > f->maxrel) f->maxrel = rel;
            add_rel(f, rel);
        }
    }
    for (i = 0; i < c->n; i++)
        if (c->r[i].kind == 'C' && root_hits[i] == 0) f->missed++;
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
    char path[1024], line[8192];
    FILE *fp;
    case_t *cases = NULL;
    long ncase = 0, cap = 0, i;
    fam_stats fams[32];
    int nf = 0, fi, torus = sd->kind == K_TORUS;

    snprintf(path, sizeof path, "%s/oracle/%s.txt", RT_TEST_DATA_DIR, sd->name);
    fp = fopen(path, "r");
    if (!fp) fail_msg("cannot open %s", path);
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (ncase == cap) {
            case_t *n;
            cap = cap ? 2 * cap : 1024;
            n = realloc(cases, (size_t)cap * sizeof *n);
            assert_non_null(n);
            cases = n;
        }
        if (!parse_case(line, &cases[ncase])) { fclose(fp); fail_msg("%s: bad line: %.80s", path, line); }
        ncase++;
    }
    fclose(fp);
    assert_true(ncase > 0);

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
