/*
 * tests/oracle_match.h — reading the exact reference data of
 * tests/data/oracle/<shape>.txt (tools/oracle/gen_oracle.c) and matching a
 * hit routine's hits to its exact roots.  One definition for the test that
 * holds the bars (tests/test_oracle.c) and the speed-against-error report
 * (bench/accuracy/accuracy.c), so both count misses the same way.
 * Header-only (static functions); C99; needs only libm and rt/shapes.h.
 */
#ifndef RT_TESTS_ORACLE_MATCH_H
#define RT_TESTS_ORACLE_MATCH_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rt/shapes.h"

#define ORACLE_MAXROOTS 8
#define ORACLE_MAX_HITS 8       /* >= every method's hit count */

typedef struct oracle_root {
    char kind;          /* 'C' crossing, 'T' touch, 'B' boundary */
    int entering;
    unsigned mask;      /* surface ids the root may carry */
    double hi, ulpfrac; /* the exact root: nearest double + fraction of an ulp */
    double drel;        /* its conditioning (relative change per input ulp) */
} oracle_root;

typedef struct oracle_case {
    char fam[32];
    int k;
    double param;
    unsigned flags;
    rt_ray ray;
    int n;
    oracle_root r[ORACLE_MAXROOTS];
} oracle_case;

static double oracle_ulp_of(double x)
{
    int e;
    frexp(x, &e);
    return ldexp(1.0, e - 53);
}

/* signed error of t against the exact root, in ulps of the root */
static double oracle_err_ulps(double t, const oracle_root *r)
{
    return (t - r->hi) / oracle_ulp_of(r->hi) - r->ulpfrac;
}

/* a hit matches a root within max(1e-9, 1e3 · drel) relative */
static double oracle_tolerance(const oracle_root *r)
{
    double rel = 1e3 * r->drel;
    if (rel < 1e-9) rel = 1e-9;
    return rel * r->hi;
}

/* One data line (format: the header of each data file); 0 if malformed. */
static int oracle_parse_case(const char *line, oracle_case *c)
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
    if (c->n < 0 || c->n > ORACLE_MAXROOTS) return 0;
    for (i = 0; i < c->n; i++) {
        oracle_root *r = &c->r[i];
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
        (void)strtol(p, &e, 10); p = e;                      /* multiplicity: info only */
        (void)strtod(p, &e); if (e == p) return 0; p = e;    /* decimal root */
    }
    return 1;
}

/* Every case of the file at `path` (malloc'ed; the caller frees), or NULL
 * with a message in err (cannot open, bad line, out of memory, empty). */
static oracle_case *oracle_load(const char *path, long *count, char *err, size_t err_size)
{
    char line[8192];
    FILE *fp = fopen(path, "r");
    oracle_case *cases = NULL;
    long n = 0, cap = 0;
    int bad = 0;
    if (fp == NULL) { snprintf(err, err_size, "cannot open %s", path); return NULL; }
    while (!bad && fgets(line, sizeof line, fp)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        if (n == cap) {
            oracle_case *grown;
            cap = cap ? 2 * cap : 1024;
            grown = realloc(cases, (size_t)cap * sizeof *grown);
            if (grown == NULL) { snprintf(err, err_size, "out of memory"); bad = 1; break; }
            cases = grown;
        }
        if (!oracle_parse_case(line, &cases[n])) {
            snprintf(err, err_size, "%s: bad line: %.80s", path, line);
            bad = 1;
        }
        n++;
    }
    fclose(fp);
    if (!bad && n == 0) { snprintf(err, err_size, "%s: no cases", path); bad = 1; }
    if (bad) { free(cases); return NULL; }
    *count = n;
    return cases;
}

/* What one case's hits scored. */
typedef struct oracle_match {
    int crossings, touches;       /* the exact roots of the case, by kind */
    int missed;                   /* crossing roots no hit matched */
    int falses;                   /* hits matching no root */
    int surface, entering;        /* matched hits with a wrong id / flag */
    int order;                    /* hits not positive, not finite or out of order */
    int nmatched;                 /* matched crossings, with for each: */
    double t[ORACLE_MAX_HITS];    /*   the hit time, */
    double ulps[ORACLE_MAX_HITS]; /*   |error| in ulps of the root, */
    double rel[ORACLE_MAX_HITS];  /*   relative error, */
    double exact[ORACLE_MAX_HITS], drel[ORACLE_MAX_HITS]; /* the root */
} oracle_match;

/* Matches hits h0[0..nh) (nh <= ORACLE_MAX_HITS) to the case's exact roots:
 * the order-preserving matching with the most matches, then the least
 * error (sum of |error| / tolerance); a crossing root takes one hit, a
 * touch or boundary root up to two (a tangent may be reported twice). */
static void oracle_evaluate(const oracle_case *c, const rt_hitinfo *h0, int nh, oracle_match *m)
{
    int slot_root[2 * ORACLE_MAXROOTS], ns = 0, i, j;
    double t[ORACLE_MAX_HITS];
    rt_hitinfo h[ORACLE_MAX_HITS];
    int best[ORACLE_MAX_HITS + 1][2 * ORACLE_MAXROOTS + 1];
    double cost[ORACLE_MAX_HITS + 1][2 * ORACLE_MAXROOTS + 1];
    int choice[ORACLE_MAX_HITS + 1][2 * ORACLE_MAXROOTS + 1];
    int match_of_hit[ORACLE_MAX_HITS];
    int root_hits[ORACLE_MAXROOTS];

    memset(m, 0, sizeof *m);
    for (i = 0; i < c->n; i++) {
        slot_root[ns++] = i;
        if (c->r[i].kind != 'C') slot_root[ns++] = i;
        if (c->r[i].kind == 'C') m->crossings++; else m->touches++;
    }
    for (i = 0; i < nh; i++) {
        h[i] = h0[i];
        if (!(h[i].t > 0) || !isfinite(h[i].t) || (i > 0 && h[i].t < h[i - 1].t)) m->order++;
    }
    /* keep the matching meaningful even if the order is wrong */
    for (i = 1; i < nh; i++)
        for (j = i; j > 0 && h[j].t < h[j - 1].t; j--) { rt_hitinfo x = h[j]; h[j] = h[j - 1]; h[j - 1] = x; }
    for (i = 0; i < nh; i++) t[i] = h[i].t;

    /* best[i][j]: most matches of the first i hits with the first j slots;
     * cost: sum of |error| / tolerance; choice: 1 hit unmatched, 2 slot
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
                const oracle_root *r = &c->r[slot_root[j - 1]];
                double d = fabs(t[i - 1] - r->hi), tol = oracle_tolerance(r);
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
        const oracle_root *r;
        if (ri < 0) { m->falses++; continue; }
        r = &c->r[ri];
        root_hits[ri]++;
        if (h[i].surface < 0 || h[i].surface > 31 || !(r->mask & (1u << h[i].surface))) m->surface++;
        if (r->kind == 'C') {
            double eu = fabs(oracle_err_ulps(h[i].t, r));
            int k = m->nmatched++;
            if (h[i].is_entering != r->entering) m->entering++;
            m->t[k] = h[i].t;
            m->ulps[k] = eu;
            m->rel[k] = eu * oracle_ulp_of(r->hi) / r->hi;
            m->exact[k] = r->hi;
            m->drel[k] = r->drel;
        }
    }
    for (i = 0; i < c->n; i++)
        if (c->r[i].kind == 'C' && root_hits[i] == 0) m->missed++;
}
#endif
