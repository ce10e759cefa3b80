/*
 * bench/accuracy/accuracy.c — speed against error of every hit method: the
 * textbook formula, its variants and rt's robust routine, per shape, on the
 * exact reference data of tests/data/oracle (see tools/oracle/gen_oracle.c).
 *
 * Run it through bench/accuracy.sh (builds rt, compiles this, writes
 * docs/accuracy.md and docs/accuracy.png).  Options:
 *   --data DIR      the oracle data (default tests/data/oracle)
 *   --md FILE       write the Markdown report there
 *   --png FILE      write the plot there
 *   --machine STR   --compiler STR   --command STR   lines for the report
 *   --quick         fewer, shorter timing passes (for a smoke test)
 *
 * Accuracy: every ray of a family is run once; the reported hits are matched
 * to the exact roots exactly as tests/test_oracle.c does (order-preserving,
 * most matches, then least error; a hit matches a root within
 * max(1e-9, 1e3 · drel) relative, drel = the root's conditioning), giving
 * missed crossing roots, false hits, wrong surface/entering flags, and the
 * max / median relative error and max ulps of t over matched crossings.
 *
 * Speed: ns per call = the median over TIMING_PASSES passes over the
 * family's rays (each pass repeated until it lasts >= PASS_NS), timed with
 * clock_gettime(CLOCK_MONOTONIC); every method is called through the same
 * function-pointer interface and its results feed a volatile sink.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "rt/shapes.h"
#include "oracle_match.h"
#include "methods.h"
#include "plot.h"

static int timing_passes = 9;
static double pass_ns = 1e6;       /* each pass lasts at least 1 ms */

/* ---- the oracle data: tests/oracle_match.h --------------------------------- */
#if ACC_MAX_HITS > ORACLE_MAX_HITS
#error "oracle_evaluate takes at most ORACLE_MAX_HITS hits"
#endif
typedef oracle_root root_t;
typedef oracle_case case_t;

typedef struct {
    const char *name;   /* data file tests/data/oracle/<name>.txt */
    int kind;           /* enum acc_kind */
    int marker;         /* plot marker */
    const char *marker_name;
} shape_desc;

static const shape_desc shapes[] = {
    { "sphere", K_SPHERE, 0, "circle" },
    { "cube", K_CUBE, 1, "square" },
    { "cylinder", K_TAPER, 2, "triangle" },
    { "frustum", K_TAPER, 3, "inverted triangle" },
    { "cone", K_TAPER, 4, "diamond" },
    { "plane", K_PLANE, 5, "plus" },
    { "square", K_SQUARE, 8, "hollow square" },
    { "disk", K_DISK, 9, "ring" },
    { "torus", K_TORUS, 7, "star" },
};
#define NSHAPES (int)(sizeof shapes / sizeof shapes[0])

/* the family left out of the summary rows (and of the plot): randomly
 * rotated grazing rays at k >= 13, where the input's rounding alone moves
 * the roots by more than the matching tolerance */
#define ILL_FAMILY "graze_rot_k13"

/* the well-conditioned families every shape has (those test_oracle.c holds
 * to 4 ulps): the plot's y is the max relative error over these */
static int is_well_conditioned(const char *fam)
{
    return !strcmp(fam, "easy") || !strcmp(fam, "far") || !strcmp(fam, "scale") ||
           !strcmp(fam, "graze_axis");
}

static case_t *load_cases(const char *dir, const char *name, long *ncase_out)
{
    char path[1024], err[1200];
    case_t *cases;
    snprintf(path, sizeof path, "%s/%s.txt", dir, name);
    cases = oracle_load(path, ncase_out, err, sizeof err);
    if (cases == NULL) { fprintf(stderr, "accuracy: %s\n", err); exit(1); }
    return cases;
}

/* ---- statistics ------------------------------------------------------------- */
typedef struct {
    char name[32];
    long rays, crossings, missed, falses, wrong, order;
    double maxrel, medrel, maxulps, ns;
    double ray_ns;           /* summary only: median over the rays of the
                              * cost of one call (ray_cost) */
    double *rel;             /* relative errors of matched crossings */
    long nrel, caprel;
} stats;

static void add_rel(stats *f, double v)
{
    if (f->nrel == f->caprel) {
        long cap = f->caprel ? 2 * f->caprel : 256;
        double *n = realloc(f->rel, (size_t)cap * sizeof *n);
        if (!n) { fprintf(stderr, "accuracy: out of memory\n"); exit(1); }
        f->rel = n; f->caprel = cap;
    }
    f->rel[f->nrel++] = v;
}

/* test_oracle.c's matching (oracle_match.h), into f */
static void evaluate(const case_t *c, const rt_hitinfo *h, int nh, stats *f)
{
    oracle_match m;
    int i;
    oracle_evaluate(c, h, nh, &m);
    f->crossings += m.crossings;
    f->missed += m.missed;
    f->falses += m.falses;
    f->wrong += m.surface + m.entering;
    f->order += m.order;
    for (i = 0; i < m.nmatched; i++) {
        if (m.ulps[i] > f->maxulps) f->maxulps = m.ulps[i];
        if (m.rel[i] > f->maxrel) f->maxrel = m.rel[i];
        add_rel(f, m.rel[i]);
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median_of(double *v, long n)
{
    if (n <= 0) return 0;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* ---- timing ------------------------------------------------------------------- */
static volatile double sink;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double run_pass(const acc_method *m, const case_t *cs, long count, long reps)
{
    rt_hitinfo h[ACC_MAX_HITS];
    double s = 0, t0, t1;
    long rep, i;
    t0 = now_ns();
    for (rep = 0; rep < reps; rep++)
        for (i = 0; i < count; i++) {
            int n = m->fn(cs[i].param, cs[i].flags, &cs[i].ray, h);
            s += n;
            if (n > 0) s += h[n - 1].t;
        }
    t1 = now_ns();
    sink += s;
    return t1 - t0;
}

/* The cost of one call on one ray: RAY_CALLS calls of the same ray timed
 * together, the least of RAY_REPEATS such timings, less the timer's own
 * cost (timer_ns).  The branch predictor learns the ray in the repeats, so
 * this is a lower estimate for the ray; its median over the rays is the
 * "median cost per call" (the families' ns/call above time mixed passes). */
#define RAY_CALLS 32
#define RAY_REPEATS 3
static double timer_ns;

static double ray_cost(const acc_method *m, const case_t *c)
{
    rt_hitinfo h[ACC_MAX_HITS];
    double best = 1e300, s = 0;
    int rep, k;
    for (rep = 0; rep < RAY_REPEATS; rep++) {
        double t0 = now_ns(), t1;
        for (k = 0; k < RAY_CALLS; k++) {
            int n = m->fn(c->param, c->flags, &c->ray, h);
            s += n;
        }
        t1 = now_ns();
        if (t1 - t0 < best) best = t1 - t0;
    }
    sink += s;
    best = (best - timer_ns) / RAY_CALLS;
    return best > 0 ? best : 0;
}

static void measure_timer(void)
{
    double v[64];
    int i;
    for (i = 0; i < 64; i++) {
        double t0 = now_ns();
        v[i] = now_ns() - t0;
    }
    timer_ns = median_of(v, 64);
}

static double time_family(const acc_method *m, const case_t *cs, long count)
{
    double v[64];
    long reps = 1;
    int p;
    while (run_pass(m, cs, count, reps) < pass_ns && reps < (1L << 24))
        reps *= 2;
    for (p = 0; p < timing_passes && p < 64; p++)
        v[p] = run_pass(m, cs, count, reps) / ((double)reps * (double)count);
    return median_of(v, p);
}

/* ---- the results ------------------------------------------------------------- */
#define MAXFAM 32
typedef struct {
    const shape_desc *shape;
    const acc_method *method;
    int nfam;
    stats fam[MAXFAM];
    stats sum;               /* all families but ILL_FAMILY */
    double well_maxrel;      /* max rel error over the well-conditioned families */
    long well_miss;          /* missed + false there */
} result;

static result *results;
static int nresults;

static void run_shape(const char *dir, const shape_desc *sd)
{
    long ncase, i;
    case_t *cases = load_cases(dir, sd->name, &ncase);
    int first[MAXFAM], count[MAXFAM], nf = 0, mi, fi;

    for (i = 0; i < ncase; i++) {
        if (nf == 0 || strcmp(cases[first[nf - 1]].fam, cases[i].fam)) {
            if (nf == MAXFAM) { fprintf(stderr, "accuracy: too many families\n"); exit(1); }
            first[nf] = (int)i;
            count[nf] = 0;
            nf++;
        }
        count[nf - 1]++;
    }
    for (mi = 0; mi < acc_nmethods; mi++) {
        const acc_method *m = &acc_methods[mi];
        result *res;
        double wsum = 0;
        if (m->kind != sd->kind) continue;
        res = &results[nresults++];
        memset(res, 0, sizeof *res);
        res->shape = sd;
        res->method = m;
        res->nfam = nf;
        snprintf(res->sum.name, sizeof res->sum.name, "all but %s", ILL_FAMILY);
        for (fi = 0; fi < nf; fi++) {
            stats *f = &res->fam[fi];
            const case_t *cs = &cases[first[fi]];
            int in_sum = strcmp(cs->fam, ILL_FAMILY) != 0;
            snprintf(f->name, sizeof f->name, "%s", cs->fam);
            for (i = 0; i < count[fi]; i++) {
                rt_hitinfo h[ACC_MAX_HITS];
                int nh;
                memset(h, 0, sizeof h);
                nh = m->fn(cs[i].param, cs[i].flags, &cs[i].ray, h);
                f->rays++;
                if (nh < 0 || nh > ACC_MAX_HITS) { f->falses++; f->order++; continue; }
                evaluate(&cs[i], h, nh, f);
            }
            f->ns = time_family(m, cs, count[fi]);
            if (in_sum) {
                stats *s = &res->sum;
                s->rays += f->rays; s->crossings += f->crossings; s->missed += f->missed;
                s->falses += f->falses; s->wrong += f->wrong; s->order += f->order;
                if (f->maxrel > s->maxrel) s->maxrel = f->maxrel;
                if (f->maxulps > s->maxulps) s->maxulps = f->maxulps;
                for (i = 0; i < f->nrel; i++) add_rel(s, f->rel[i]);
                s->ns += f->ns * (double)f->rays;
                wsum += (double)f->rays;
            }
            if (is_well_conditioned(f->name)) {
                if (f->maxrel > res->well_maxrel) res->well_maxrel = f->maxrel;
                res->well_miss += f->missed + f->falses;
            }
            f->medrel = median_of(f->rel, f->nrel);
        }
        res->sum.medrel = median_of(res->sum.rel, res->sum.nrel);
        if (wsum > 0) res->sum.ns /= wsum;
        {
            double *rc = malloc((size_t)ncase * sizeof *rc);
            long nr = 0;
            if (!rc) { fprintf(stderr, "accuracy: out of memory\n"); exit(1); }
            for (i = 0; i < ncase; i++)
                if (strcmp(cases[i].fam, ILL_FAMILY))
                    rc[nr++] = ray_cost(m, &cases[i]);
            res->sum.ray_ns = median_of(rc, nr);
            free(rc);
        }
    }
    free(cases);
}

/* ---- printing ----------------------------------------------------------------- */
static void fmt_e(char *buf, size_t n, double v, long nrel)
{
    if (nrel == 0) snprintf(buf, n, "-");
    else snprintf(buf, n, "%.2e", v);
}

static void print_row(FILE *fp, int md, const char *shape, const char *method, const stats *f)
{
    char mx[32], me[32], ul[32];
    fmt_e(mx, sizeof mx, f->maxrel, f->nrel);
    fmt_e(me, sizeof me, f->medrel, f->nrel);
    if (f->nrel) snprintf(ul, sizeof ul, "%.3g", f->maxulps); else snprintf(ul, sizeof ul, "-");
    if (md)
        fprintf(fp, "| %s | %s | %s | %ld | %ld | %ld | %ld | %ld | %s | %s | %s | %.1f |\n",
                shape, method, f->name, f->rays, f->crossings, f->missed, f->falses, f->wrong,
                mx, me, ul, f->ns);
    else
        fprintf(fp, "%-8s %-17s %-20s %5ld %5ld %6ld %6ld %5ld %9s %9s %9s %8.1f\n",
                shape, method, f->name, f->rays, f->crossings, f->missed, f->falses, f->wrong,
                mx, me, ul, f->ns);
}

static void print_header(FILE *fp, int md)
{
    if (md)
        fprintf(fp, "| shape | method | family | rays | crossings | missed | false | wrong | "
                    "max rel | median rel | max ulps | ns/call |\n"
                    "|---|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
    else
        fprintf(fp, "%-8s %-17s %-20s %5s %5s %6s %6s %5s %9s %9s %9s %8s\n", "shape", "method",
                "family", "rays", "cross", "missed", "false", "wrong", "max_rel", "med_rel",
                "max_ulps", "ns/call");
}

static int has_miss(const stats *s) { return s->missed > 0 || s->falses > 0; }

static void write_md(const char *path, const char *png, const char *machine,
                     const char *compiler, const char *command, const acc_point *pts)
{
    FILE *fp = fopen(path, "w");
    int i, fi, st;
    const char *pngname;
    if (!fp) { fprintf(stderr, "accuracy: cannot write %s\n", path); exit(1); }
    pngname = strrchr(png, '/');
    pngname = pngname ? pngname + 1 : png;
    fprintf(fp, "# Speed against error of the hit routines\n\n");
    fprintf(fp, "Generated by `%s` (do not edit: rerun it).  Machine: %s.  Compiler: %s.\n\n",
            command, machine, compiler);
    fprintf(fp, "Every ray of every family of the exact reference data (`tests/data/oracle/*.txt`, "
                "1024-bit roots) is run once per method; hits are matched to the exact roots as "
                "in `tests/test_oracle.c` (a hit matches a root within max(1e-9, 1e3 x drel) "
                "relative error, drel = the root's conditioning).  **missed** = crossing roots "
                "with no matching hit, **false** = hits matching no root, **wrong** = matched "
                "hits with a wrong surface id or is_entering flag; max/median relative error and "
                "max ulps of t are over matched crossing roots.  **ns/call** = median over %d "
                "timing passes over the family's rays (clock_gettime(CLOCK_MONOTONIC), every "
                "method called through the same function pointer, results kept live); in "
                "the summary rows it is the ray-weighted mean of the families' medians.  "
                "Timings on a shared machine vary from run to run (by up to about +-40%% here); compare methods within one run.\n\n", timing_passes);
    fprintf(fp, "![speed against error](%s)\n\n", pngname);
    fprintf(fp, "The plot: one point per (shape, method); x = ns/call over all families "
                "except `%s`, y = max relative error of t over the well-conditioned families "
                "(easy, far, scale, graze_axis).  A method with any missed or false root in "
                "the families except `%s` is also drawn as a cross at y = 1 (a miss is an "
                "error of order 1), joined to its point by a dashed line.\n\n",
            ILL_FAMILY, ILL_FAMILY);
    fprintf(fp, "## Legend\n\n| point | shape (marker) | method | colour |\n|--:|---|---|---|\n");
    for (i = 0; i < nresults; i++)
        fprintf(fp, "| %d | %s (%s) | %s | %s %s |\n", pts[i].label, results[i].shape->name,
                results[i].shape->marker_name, results[i].method->name,
                acc_style_hex(results[i].method->style), acc_style_names[results[i].method->style]);
    fprintf(fp, "\n## Summary: all families except `%s`\n\n", ILL_FAMILY);
    fprintf(fp, "The last two columns are the plotted values: the max relative error over the "
                "well-conditioned families easy, far, scale, graze_axis (those "
                "`tests/test_oracle.c` holds to 4 ulps) and the missed + false roots there.\n\n");
    fprintf(fp, "**ns/ray** = the median over the rays of the cost of one call (%d calls of the "
                "same ray timed together, the least of %d timings; the branch predictor learns "
                "the ray, so this is a lower estimate), beside ns/call, the ray-weighted mean "
                "of the families' medians.\n\n", RAY_CALLS, RAY_REPEATS);
    fprintf(fp, "| shape | method | rays | crossings | missed | false | wrong | max rel | "
                "median rel | max ulps | ns/call | ns/ray | max rel, well-cond. | missed+false, well-cond. |\n"
                "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
    for (i = 0; i < nresults; i++) {
        const stats *f = &results[i].sum;
        char mx[32], me[32], wm[32];
        fmt_e(mx, sizeof mx, f->maxrel, f->nrel);
        fmt_e(me, sizeof me, f->medrel, f->nrel);
        fmt_e(wm, sizeof wm, results[i].well_maxrel, f->nrel);
        fprintf(fp, "| %s | %s | %ld | %ld | %ld | %ld | %ld | %s | %s | %.3g | %.1f | %.1f | %s | %ld |\n",
                results[i].shape->name, results[i].method->name, f->rays, f->crossings,
                f->missed, f->falses, f->wrong, mx, me, f->maxulps, f->ns, f->ray_ns, wm,
                results[i].well_miss);
    }
    fprintf(fp, "\n## Methods\n\n");
    for (st = 0; st < acc_nmethods; st++) {
        const acc_method *m = &acc_methods[st];
        const char *kinds[] = { "sphere", "cube", "tapered cylinder (cylinder, frustum, cone)",
                                "plane", "square", "disk", "torus" };
        fprintf(fp, "- %s / **%s**: %s\n", kinds[m->kind], m->name, m->desc);
    }
    fprintf(fp, "\n## All families\n\n");
    print_header(fp, 1);
    for (i = 0; i < nresults; i++) {
        for (fi = 0; fi < results[i].nfam; fi++)
            print_row(fp, 1, results[i].shape->name, results[i].method->name, &results[i].fam[fi]);
        print_row(fp, 1, results[i].shape->name, results[i].method->name, &results[i].sum);
    }
    fclose(fp);
}

int main(int argc, char **argv)
{
    const char *dir = "tests/data/oracle", *md = NULL, *png = NULL;
    const char *machine = "unknown", *compiler = "unknown", *command = "bench/accuracy.sh";
    acc_point *pts;
    int i, fi;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) { timing_passes = 5; pass_ns = 1e5; continue; }
        if (i + 1 >= argc) { fprintf(stderr, "accuracy: %s needs a value\n", argv[i]); return 2; }
        if (!strcmp(argv[i], "--data")) dir = argv[++i];
        else if (!strcmp(argv[i], "--md")) md = argv[++i];
        else if (!strcmp(argv[i], "--png")) png = argv[++i];
        else if (!strcmp(argv[i], "--machine")) machine = argv[++i];
        else if (!strcmp(argv[i], "--compiler")) compiler = argv[++i];
        else if (!strcmp(argv[i], "--command")) command = argv[++i];
        else { fprintf(stderr, "accuracy: unknown option %s\n", argv[i]); return 2; }
    }

    measure_timer();
    results = calloc((size_t)NSHAPES * (size_t)acc_nmethods, sizeof *results);
    pts = calloc((size_t)NSHAPES * (size_t)acc_nmethods, sizeof *pts);
    if (!results || !pts) { fprintf(stderr, "accuracy: out of memory\n"); return 1; }
    for (i = 0; i < NSHAPES; i++)
        run_shape(dir, &shapes[i]);

    printf("Per shape, method and family (machine: %s; %s)\n\n", machine, compiler);
    print_header(stdout, 0);
    for (i = 0; i < nresults; i++) {
        for (fi = 0; fi < results[i].nfam; fi++)
            print_row(stdout, 0, results[i].shape->name, results[i].method->name, &results[i].fam[fi]);
        print_row(stdout, 0, results[i].shape->name, results[i].method->name, &results[i].sum);
        printf("\n");
    }
    printf("Summary (all families except %s; ns/call: the ray-weighted mean of the families'\n"
           "medians; ns/ray: the median over the rays of the cost of one call)\n\n", ILL_FAMILY);
    print_header(stdout, 0);
    for (i = 0; i < nresults; i++) {
        print_row(stdout, 0, results[i].shape->name, results[i].method->name, &results[i].sum);
        printf("%-8s %-17s %-20s %62s %8.1f\n", "", "", "  median ns/ray", "", results[i].sum.ray_ns);
    }

    for (i = 0; i < nresults; i++) {
        const stats *s = &results[i].sum;
        pts[i].ns = s->ns;
        pts[i].err = results[i].well_maxrel;
        pts[i].has_miss = has_miss(s);
        pts[i].style = results[i].method->style;
        pts[i].marker = results[i].shape->marker;
        pts[i].label = i + 1;
        snprintf(pts[i].text, sizeof pts[i].text, "%.8s %.17s", results[i].shape->name,
                 results[i].method->name);
    }
    if (png) {
        rt_status st = acc_plot(pts, nresults, "speed against error of the hit routines", png, 960, 600);
        if (st != RT_OK) {
            fprintf(stderr, "accuracy: writing %s: %s\n", png, rt_status_string(st));
            return 1;
        }
        printf("\nwrote %s\n", png);
    }
    if (md) {
        write_md(md, png ? png : "accuracy.png", machine, compiler, command, pts);
        printf("wrote %s\n", md);
    }
    for (i = 0; i < nresults; i++) {
        for (fi = 0; fi < results[i].nfam; fi++) free(results[i].fam[fi].rel);
        free(results[i].sum.rel);
    }
    free(results);
    free(pts);
    return sink == 12345.678 ? 3 : 0;   /* keeps the sink live */
}
