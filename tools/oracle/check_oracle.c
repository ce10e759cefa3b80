/*
 * tools/oracle/check_oracle.c — an independent check of the oracle data
 * written by gen_oracle.c.  Exact rational arithmetic only (GMP mpq), no
 * MPFR, and none of the generator's code: it re-reads the text files (hex
 * float inputs, decimal roots) and verifies every ray from scratch.
 *
 *   gcc -std=c99 -O2 -Wall -Wextra -Wpedantic tools/oracle/check_oracle.c \
 *       -o check_oracle -lgmp
 *   ./check_oracle DIR          # checks DIR/<shape>.txt, exit 1 on any error
 *
 * For every ray, with t_k the listed roots (the 25-digit decimal, an exact
 * rational) and the bracket B_k = [t_k (1 - 2^-70), t_k (1 + 2^-70)]:
 *  - sphere, torus: the Sturm sequence of the exact implicit polynomial f
 *    (distinct real roots, multiplicities allowed) counts the roots in
 *    (0, inf); it must equal the number listed, each B_k must hold exactly
 *    one root (Sturm count 1), the brackets are disjoint, and the exact sign
 *    of f at the two ends of B_k decides crossing (sign change, entering iff
 *    f < 0 after) or touch (no change), which must agree with the listed
 *    kind, entering flag and the parity of the listed multiplicity;
 *  - cube: the six faces intersected one by one (rational times, closed
 *    face tests), coincident times merged, the status of the strict interior
 *    on either side evaluated exactly: must equal the list (times to 2^-75,
 *    surface sets, kinds, entering flags);
 *  - tapered cylinder: Sturm count of the side polynomial on the part of the
 *    ray with 0 <= z <= 1 and t > 0, plus the two disks (rational), a disk
 *    time that is also a side root being the rim; the listed roots must be
 *    exactly these events (each side root isolated by Sturm in its bracket,
 *    each disk time matched exactly), classified by the exact in/out status
 *    of the solid at the bracket ends; open ends drop their disk and turn a
 *    rim into an optional 'B' event;
 *  - plane, square, disk: the rational crossing and the exact region test;
 *  - degenerate rays: nothing listed.
 * Also: the listed t_hi is the double nearest the decimal and ulpfrac agrees
 * with it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <gmp.h>

#define MD 8
typedef struct { int d; mpq_t c[MD + 1]; } poly;

static long nerr, nrays, nroots;
static const char *cur_file;
static long cur_line;

static void fail(const char *what)
{
    nerr++;
    if (nerr < 50) fprintf(stderr, "check_oracle: %s:%ld: %s\n", cur_file, cur_line, what);
}

static void pinit(poly *p) { int i; p->d = -1; for (i = 0; i <= MD; i++) mpq_init(p->c[i]); }
static void pfree(poly *p) { int i; for (i = 0; i <= MD; i++) mpq_clear(p->c[i]); }
static void pnorm(poly *p) { while (p->d >= 0 && !mpq_sgn(p->c[p->d])) p->d--; }
static void pset0(poly *p) { int i; for (i = 0; i <= MD; i++) mpq_set_ui(p->c[i], 0, 1); p->d = -1; }
static void pcopy(poly *a, const poly *b)
{
    int i;
    if (a == b) return;
    pset0(a);
    for (i = 0; i <= b->d; i++) mpq_set(a->c[i], b->c[i]);
    a->d = b->d;
}
/* a = x + y t */
static void plin(poly *a, double x, double y)
{
    pset0(a); mpq_set_d(a->c[0], x); mpq_set_d(a->c[1], y); a->d = 1; pnorm(a);
}
/* a += k * b * c */
static void paddmul(poly *a, long k, const poly *b, const poly *c)
{
    int i, j;
    mpq_t m, kk;
    mpq_init(m); mpq_init(kk); mpq_set_si(kk, k, 1);
    for (i = 0; i <= b->d; i++)
        for (j = 0; j <= c->d; j++) {
            mpq_mul(m, b->c[i], c->c[j]); mpq_mul(m, m, kk);
            mpq_add(a->c[i + j], a->c[i + j], m);
            if (i + j > a->d) a->d = i + j;
        }
    pnorm(a);
    mpq_clear(m); mpq_clear(kk);
}
static void paddc(poly *a, const mpq_t k)
{
    mpq_add(a->c[0], a->c[0], k);
    if (a->d < 0) a->d = 0;
    pnorm(a);
}
static int psign(const poly *p, const mpq_t x)
{
    int i, s;
    mpq_t v; mpq_init(v);
    for (i = p->d; i >= 0; i--) { mpq_mul(v, v, x); mpq_add(v, v, p->c[i]); }
    s = mpq_sgn(v); mpq_clear(v);
    return s;
}
/* r = - (a mod b) */
static void pnegrem(poly *r, const poly *a, const poly *b)
{
    poly t; int i, k;
    mpq_t q, m; mpq_init(q); mpq_init(m);
    pinit(&t); pcopy(&t, a);
    while (t.d >= b->d) {
        k = t.d - b->d;
        mpq_div(q, t.c[t.d], b->c[b->d]);
        for (i = 0; i <= b->d; i++) { mpq_mul(m, q, b->c[i]); mpq_sub(t.c[i + k], t.c[i + k], m); }
        mpq_set_ui(t.c[t.d], 0, 1);
        pnorm(&t);
    }
    for (i = 0; i <= t.d; i++) mpq_neg(t.c[i], t.c[i]);
    pcopy(r, &t);
    pfree(&t); mpq_clear(q); mpq_clear(m);
}

typedef struct { int n; poly s[MD + 2]; } sturm;
static void sturm_make(sturm *S, const poly *f)
{
    int i;
    for (i = 0; i < MD + 2; i++) pinit(&S->s[i]);
    pcopy(&S->s[0], f);
    pset0(&S->s[1]);
    for (i = 1; i <= f->d; i++) {
        mpq_t k; mpq_init(k); mpq_set_si(k, i, 1);
        mpq_mul(S->s[1].c[i - 1], f->c[i], k);
        mpq_clear(k);
    }
    S->s[1].d = f->d - 1; pnorm(&S->s[1]);
    S->n = 2;
    while (S->s[S->n - 1].d > 0) {
        pnegrem(&S->s[S->n], &S->s[S->n - 2], &S->s[S->n - 1]);
        if (S->s[S->n].d < 0) break;
        S->n++;
    }
    if (S->s[S->n - 1].d < 0) S->n--;
}
static void sturm_free(sturm *S) { int i; for (i = 0; i < MD + 2; i++) pfree(&S->s[i]); }
/* sign variations at x (inf = +1 / -1 for +inf / -inf, else 0 and x used) */
static int sturm_var(const sturm *S, const mpq_t x, int inf)
{
    int i, v = 0, last = 0, s;
    for (i = 0; i < S->n; i++) {
        const poly *p = &S->s[i];
        if (p->d < 0) continue;
        if (inf) s = mpq_sgn(p->c[p->d]) * ((inf < 0 && (p->d & 1)) ? -1 : 1);
        else s = psign(p, x);
        if (s == 0) continue;
        if (last && s != last) v++;
        last = s;
    }
    return v;
}
/* distinct roots in (a, b]; a_inf/b_inf for infinite ends */
static int sturm_count(const sturm *S, const mpq_t a, int a_inf, const mpq_t b, int b_inf)
{
    return sturm_var(S, a, a_inf) - sturm_var(S, b, b_inf);
}

/* parse a decimal d.ddd...e[+-]XX into an exact rational */
static int parse_dec(mpq_t q, const char *s)
{
    char digits[128];
    int nd = 0, exp10 = 0, neg = 0, frac = 0;
    mpz_t z, p;
    if (*s == '-') { neg = 1; s++; } else if (*s == '+') s++;
    for (; *s && *s != 'e' && *s != 'E'; s++) {
        if (*s == '.') { frac = 1; continue; }
        if (*s < '0' || *s > '9' || nd >= 120) return 0;
        digits[nd++] = *s;
        if (frac) exp10--;
    }
    digits[nd] = 0;
    if (*s) exp10 += atoi(s + 1);
    mpz_init_set_str(z, digits, 10); mpz_init(p);
    if (neg) mpz_neg(z, z);
    if (exp10 >= 0) {
        mpz_ui_pow_ui(p, 10, (unsigned long)exp10); mpz_mul(z, z, p);
        mpq_set_z(q, z);
    } else {
        mpz_ui_pow_ui(p, 10, (unsigned long)-exp10);
        mpq_set_num(q, z); mpq_set_den(q, p); mpq_canonicalize(q);
    }
    mpz_clear(z); mpz_clear(p);
    return 1;
}

typedef struct {
    char kind; int ent; unsigned mask; double hi, ulpfrac; int mult;
    mpq_t t;   /* decimal */
} lroot;

#define MAXR 8
typedef struct {
    char fam[64]; int k; double param; unsigned flags; double S[3], c[3];
    int n; lroot r[MAXR];
} lray;

static int parse_line(char *line, lray *R)
{
    char *tok[8 * MAXR + 16];
    int nt = 0, i;
    char *p = strtok(line, " \t\r\n");
    while (p && nt < (int)(sizeof tok / sizeof tok[0])) { tok[nt++] = p; p = strtok(NULL, " \t\r\n"); }
    if (nt < 11) return 0;
    snprintf(R->fam, sizeof R->fam, "%s", tok[0]);
    R->k = atoi(tok[1]); R->param = strtod(tok[2], NULL); R->flags = (unsigned)strtoul(tok[3], NULL, 10);
    for (i = 0; i < 3; i++) { R->S[i] = strtod(tok[4 + i], NULL); R->c[i] = strtod(tok[7 + i], NULL); }
    R->n = atoi(tok[10]);
    if (R->n < 0 || R->n > MAXR || nt != 11 + 8 * R->n) return 0;
    for (i = 0; i < R->n; i++) {
        char **f = tok + 11 + 8 * i;
        lroot *r = &R->r[i];
        r->kind = f[0][0]; r->ent = atoi(f[1]); r->mask = (unsigned)strtoul(f[2], NULL, 10);
        r->hi = strtod(f[3], NULL); r->ulpfrac = strtod(f[4], NULL); r->mult = atoi(f[6]);
        if (!parse_dec(r->t, f[7])) return 0;
    }
    return 1;
}

/* the listed hi / ulpfrac must describe the decimal */
static void check_repr(const lroot *r)
{
    mpq_t d, u; int e;
    double fr;
    mpq_init(d); mpq_init(u);
    mpq_set_d(d, r->hi);
    mpq_sub(d, r->t, d);
    frexp(r->hi, &e);
    mpq_set_d(u, ldexp(1.0, e - 53));
    mpq_div(d, d, u);
    fr = mpq_get_d(d);
    if (fabs(fr) > 0.5 + 1e-6) fail("t_hi is not the double nearest the root");
    if (fabs(fr - r->ulpfrac) > 2e-6) fail("ulpfrac disagrees with the decimal root");
    mpq_clear(d); mpq_clear(u);
}

/* q * (1 + s 2^-e) */
static void qscale(mpq_t out, const mpq_t q, int s, unsigned e)
{
    mpq_t k; mpq_init(k);
    mpq_set_ui(k, 1, 1); mpq_div_2exp(k, k, e);
    if (s < 0) mpq_neg(k, k);
    mpq_set_ui(out, 1, 1); mpq_add(out, out, k); mpq_mul(out, out, q);
    mpq_clear(k);
}
static int qclose(const mpq_t a, const mpq_t b, unsigned e)   /* |a-b| <= 2^-e |b| */
{
    mpq_t d, m; int r;
    mpq_init(d); mpq_init(m);
    mpq_sub(d, a, b); mpq_abs(d, d);
    mpq_abs(m, b); mpq_div_2exp(m, m, e);
    r = mpq_cmp(d, m) <= 0;
    mpq_clear(d); mpq_clear(m);
    return r;
}
/* P_i(t) exactly */
static void coord(mpq_t x, const lray *R, int i, const mpq_t t)
{
    mpq_t a; mpq_init(a);
    mpq_set_d(a, R->c[i]); mpq_mul(x, a, t); mpq_set_d(a, R->S[i]); mpq_add(x, x, a);
    mpq_clear(a);
}

enum { S_SPHERE, S_CUBE, S_TAPER, S_PLANE, S_SQUARE, S_DISK, S_TORUS };

static void implicit(poly *f, const lray *R, int sh)
{
    poly p, w; int i;
    mpq_t k, one;
    pinit(&p); pinit(&w); mpq_init(k); mpq_init(one); mpq_set_ui(one, 1, 1);
    pset0(f);
    if (sh == S_SPHERE || sh == S_TORUS) {
        for (i = 0; i < 3; i++) { plin(&p, R->S[i], R->c[i]); paddmul(f, 1, &p, &p); }
        if (sh == S_SPHERE) { mpq_neg(k, one); paddc(f, k); }
        else {
            mpq_set_d(k, R->param); mpq_mul(k, k, k); mpq_sub(k, one, k);
            paddc(f, k);                     /* |P|^2 + 1 - r^2 */
            pcopy(&w, f); pset0(f); paddmul(f, 1, &w, &w);
            for (i = 0; i < 2; i++) { plin(&p, R->S[i], R->c[i]); paddmul(f, -4, &p, &p); }
        }
    } else if (sh == S_TAPER) {
        /* x^2 + y^2 - (1 + (s-1) z)^2 */
        for (i = 0; i < 2; i++) { plin(&p, R->S[i], R->c[i]); paddmul(f, 1, &p, &p); }
        plin(&p, R->S[2], R->c[2]);
        mpq_set_d(k, R->param); mpq_sub(k, k, one);
        mpq_mul(p.c[0], p.c[0], k); mpq_mul(p.c[1], p.c[1], k); pnorm(&p);
        paddc(&p, one);
        paddmul(f, -1, &p, &p);
    }
    pfree(&p); pfree(&w); mpq_clear(k); mpq_clear(one);
}

static void check_poly_solid(const lray *R, int sh)
{
    poly f; sturm S; mpq_t z, a, b; int i, tot;
    pinit(&f); mpq_init(z); mpq_init(a); mpq_init(b);
    implicit(&f, R, sh);
    sturm_make(&S, &f);
    if (psign(&f, z) == 0) fail("ray starts on the surface");
    tot = sturm_count(&S, z, 0, z, 1);
    if (tot != R->n) fail("number of roots in (0,inf) differs from the Sturm count");
    for (i = 0; i < R->n; i++) {
        const lroot *r = &R->r[i];
        int sa, sb, cross;
        qscale(a, r->t, -1, 70); qscale(b, r->t, 1, 70);
        sa = psign(&f, a); sb = psign(&f, b);
        if (!sa || !sb) { fail("bracket end is a root"); continue; }
        if (sturm_count(&S, a, 0, b, 0) != 1) fail("bracket does not isolate exactly one root");
        if (i > 0) {
            mpq_t pb; mpq_init(pb); qscale(pb, R->r[i - 1].t, 1, 70);
            if (mpq_cmp(pb, a) >= 0) fail("roots not increasing / brackets overlap");
            mpq_clear(pb);
        }
        cross = sa != sb;
        if (cross != (r->kind == 'C')) fail("crossing/touch classification differs");
        if (cross && r->ent != (sb < 0)) fail("entering flag differs");
        if (((r->mult & 1) != 0) != cross) fail("multiplicity parity inconsistent with the sign change");
        if (r->mask != 1u) fail("surface mask");
    }
    sturm_free(&S); pfree(&f); mpq_clear(z); mpq_clear(a); mpq_clear(b);
}

/* ------ cube ------ */
static int cube_inside(const lray *R, const mpq_t t)
{
    int i, in = 1;
    mpq_t x; mpq_init(x);
    for (i = 0; i < 3; i++) { coord(x, R, i, t); mpq_abs(x, x); if (mpq_cmp_ui(x, 1, 1) >= 0) in = 0; }
    mpq_clear(x);
    return in;
}
typedef struct { mpq_t t; unsigned mask; } xev;

static void check_events(const lray *R, xev *E, int ne, int (*inside)(const lray *, const mpq_t))
{
    int i;
    mpq_t a, b;
    mpq_init(a); mpq_init(b);
    if (ne != R->n) { fail("event count differs"); goto out; }
    for (i = 0; i < ne; i++) {
        const lroot *r = &R->r[i];
        int ia, ib;
        if (!qclose(r->t, E[i].t, 75)) { fail("event time differs"); continue; }
        if (r->mask != E[i].mask) fail("surface set differs");
        qscale(a, E[i].t, -1, 200); qscale(b, E[i].t, 1, 200);
        if (i > 0 && mpq_cmp(E[i - 1].t, a) >= 0) fail("events too close for the bracket");
        if (i + 1 < ne && mpq_cmp(E[i + 1].t, b) <= 0) fail("events too close for the bracket");
        ia = inside(R, a); ib = inside(R, b);
        if ((ia != ib) != (r->kind == 'C')) fail("crossing/touch classification differs");
        if (ia != ib && r->ent != ib) fail("entering flag differs");
    }
out:
    mpq_clear(a); mpq_clear(b);
}
static void sort_xev(xev *E, int n)
{
    int i, j;
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && mpq_cmp(E[j - 1].t, E[j].t) > 0; j--) {
            mpq_swap(E[j - 1].t, E[j].t);
            { unsigned m = E[j - 1].mask; E[j - 1].mask = E[j].mask; E[j].mask = m; }
        }
}
static int merge_xev(xev *E, int n)
{
    int i, j, m = 0;
    sort_xev(E, n);
    for (i = 0; i < n; i++) {
        if (m > 0 && mpq_equal(E[m - 1].t, E[i].t)) { E[m - 1].mask |= E[i].mask; continue; }
        if (m != i) { mpq_set(E[m].t, E[i].t); E[m].mask = E[i].mask; }
        m++;
    }
    for (j = m; j < n; j++) E[j].mask = 0;
    return m;
}

static void check_cube(const lray *R)
{
    xev E[6]; int ne = 0, ax, sg, o, i;
    mpq_t x, y;
    mpq_init(x); mpq_init(y);
    for (i = 0; i < 6; i++) mpq_init(E[i].t);
    for (ax = 0; ax < 3; ax++) {
        if (R->c[ax] == 0) continue;
        for (sg = 0; sg < 2; sg++) {
            int ok = 1;
            mpq_set_si(x, sg ? -1 : 1, 1); mpq_set_d(y, R->S[ax]); mpq_sub(x, x, y);
            mpq_set_d(y, R->c[ax]); mpq_div(x, x, y);
            if (mpq_sgn(x) <= 0) continue;
            for (o = 0; o < 3; o++) {
                if (o == ax) continue;
                coord(y, R, o, x); mpq_abs(y, y);
                if (mpq_cmp_ui(y, 1, 1) > 0) ok = 0;
            }
            if (ok) { mpq_set(E[ne].t, x); E[ne].mask = 1u << (2 * ax + sg); ne++; }
        }
    }
    ne = merge_xev(E, ne);
    check_events(R, E, ne, cube_inside);
    for (i = 0; i < 6; i++) mpq_clear(E[i].t);
    mpq_clear(x); mpq_clear(y);
}

/* ------ tapered cylinder ------ */
static poly TF;   /* side polynomial of the current ray */
static int taper_inside(const lray *R, const mpq_t t)
{
    int in;
    mpq_t z; mpq_init(z);
    coord(z, R, 2, t);
    in = mpq_sgn(z) > 0 && mpq_cmp_ui(z, 1, 1) < 0 && psign(&TF, t) < 0;
    mpq_clear(z);
    return in;
}
static void check_taper(const lray *R)
{
    double s = R->param;
    sturm S;
    mpq_t zl, zh, zero, q, x, y, a, b;
    int lo_inf = 0, hi_inf = 0, empty = 0, nside = 0, i, d, nexp = 0;
    int disk_ok[3] = { 0, 0, 0 }, disk_rim[3] = { 0, 0, 0 }, seen_disk[3] = { 0, 0, 0 };
    mpq_t dq[3];
    mpq_inits(zl, zh, zero, q, x, y, a, b, dq[1], dq[2], (mpq_ptr)0);
    implicit(&TF, R, S_TAPER);
    sturm_make(&S, &TF);
    /* the slab 0 <= z <= 1 in t, intersected with t > 0 */
    if (R->c[2] == 0) {
        if (R->S[2] < 0 || R->S[2] > 1) empty = 1;
        hi_inf = 1; mpq_set_ui(zl, 0, 1);
    } else {
        mpq_set_d(x, -R->S[2]); mpq_set_d(y, R->c[2]); mpq_div(x, x, y);       /* z = 0 */
        mpq_set_d(q, 1 - 0.0); mpq_set_d(a, R->S[2]); mpq_sub(q, q, a); mpq_div(q, q, y); /* z = 1 */
        if (mpq_cmp(x, q) < 0) { mpq_set(zl, x); mpq_set(zh, q); } else { mpq_set(zl, q); mpq_set(zh, x); }
        if (mpq_sgn(zh) <= 0) empty = 1;
        if (mpq_sgn(zl) < 0) mpq_set_ui(zl, 0, 1);
    }
    if (!empty) {
        nside = sturm_count(&S, zl, lo_inf, zh, hi_inf);
        if (mpq_sgn(zl) > 0 && psign(&TF, zl) == 0) nside++;
    }
    /* disks */
    for (d = 1; d <= 2; d++) {
        if (R->c[2] == 0 || (d == 2 && s == 0)) continue;
        mpq_set_d(q, d == 1 ? 0.0 : 1.0); mpq_set_d(a, R->S[2]); mpq_sub(q, q, a);
        mpq_set_d(a, R->c[2]); mpq_div(q, q, a);
        if (mpq_sgn(q) <= 0) continue;
        coord(x, R, 0, q); coord(y, R, 1, q);
        mpq_mul(x, x, x); mpq_mul(y, y, y); mpq_add(x, x, y);
        mpq_set_d(a, d == 1 ? 1.0 : s); mpq_mul(a, a, a);
        if (mpq_cmp(x, a) > 0) continue;
        disk_ok[d] = 1; mpq_set(dq[d], q);
        disk_rim[d] = psign(&TF, q) == 0;
    }
    nexp = nside;
    for (d = 1; d <= 2; d++)
        if (disk_ok[d] && !disk_rim[d] && !(R->flags & (unsigned)d)) nexp++;
    if (nexp != R->n) fail("tapered cylinder: event count differs");
    for (i = 0; i < R->n; i++) {
        const lroot *r = &R->r[i];
        int ia, ib, isdisk = 0;
        unsigned mask = 0;
        char kind;
        for (d = 1; d <= 2; d++)
            if (disk_ok[d] && qclose(r->t, dq[d], 75)) isdisk = d;
        if (isdisk) {
            d = isdisk;
            mpq_set(q, dq[d]);
            qscale(a, q, -1, 200); qscale(b, q, 1, 200);
            if (!(R->flags & (unsigned)d)) mask |= 1u << d;
            if (disk_rim[d]) mask |= 1u;
            if (seen_disk[d]++) fail("disk event listed twice");
        } else if (!empty && !hi_inf && qclose(r->t, zh, 75) && psign(&TF, zh) == 0) {
            /* a side root exactly at the slab end without a disk there: the
             * cone's apex */
            qscale(a, zh, -1, 200); qscale(b, zh, 1, 200);
            mask = 1u;
        } else if (!empty && mpq_sgn(zl) > 0 && qclose(r->t, zl, 75) && psign(&TF, zl) == 0) {
            qscale(a, zl, -1, 200); qscale(b, zl, 1, 200);
            mask = 1u;
        } else {
            qscale(a, r->t, -1, 70); qscale(b, r->t, 1, 70);
            if (psign(&TF, a) == 0 || psign(&TF, b) == 0 || sturm_count(&S, a, 0, b, 0) != 1)
                fail("side root not isolated by its bracket");
            if (empty || mpq_cmp(a, zl) <= 0 || (!hi_inf && mpq_cmp(b, zh) >= 0))
                fail("side root outside 0 < z < 1 or t > 0");
            mask = 1u;
        }
        if (i > 0 && !qclose(R->r[i - 1].t, r->t, 75) && mpq_cmp(R->r[i - 1].t, r->t) >= 0)
            fail("roots not increasing");
        if (r->mask != mask) fail("tapered cylinder: surface set differs");
        ia = taper_inside(R, a); ib = taper_inside(R, b);
        kind = ia != ib ? 'C' : 'T';
        if (isdisk && disk_rim[isdisk] && (R->flags & (unsigned)isdisk)) kind = 'B';
        if (kind != r->kind) fail("tapered cylinder: kind differs");
        if (kind == 'C' && r->ent != ib) fail("tapered cylinder: entering flag differs");
    }
    sturm_free(&S);
    mpq_clears(zl, zh, zero, q, x, y, a, b, dq[1], dq[2], (mpq_ptr)0);
}

static void check_planar(const lray *R, int sh)
{
    mpq_t q, x, y;
    int n = 0, cmp = -1;
    char kind = 'C';
    mpq_inits(q, x, y, (mpq_ptr)0);
    if (R->c[2] != 0) {
        mpq_set_d(q, -R->S[2]); mpq_set_d(x, R->c[2]); mpq_div(q, q, x);
        if (mpq_sgn(q) > 0) {
            coord(x, R, 0, q); coord(y, R, 1, q);
            if (sh == S_SQUARE) {
                mpq_abs(x, x); mpq_abs(y, y);
                cmp = mpq_cmp_ui(x, 1, 1); if (mpq_cmp_ui(y, 1, 1) > cmp) cmp = mpq_cmp_ui(y, 1, 1);
            } else if (sh == S_DISK) {
                mpq_mul(x, x, x); mpq_mul(y, y, y); mpq_add(x, x, y); cmp = mpq_cmp_ui(x, 1, 1);
            }
            if (cmp < 0) n = 1;
            else if (cmp == 0) { n = 1; kind = 'B'; }
        }
    }
    if (n != R->n) fail("planar: event count differs");
    else if (n) {
        if (!qclose(R->r[0].t, q, 75)) fail("planar: time differs");
        if (R->r[0].kind != kind) fail("planar: kind differs");
        if (kind == 'C' && R->r[0].ent != (R->c[2] < 0)) fail("planar: entering differs");
        if (R->r[0].mask != 1u) fail("planar: mask");
    }
    mpq_clears(q, x, y, (mpq_ptr)0);
}

static int check_file(const char *dir, const char *name, int sh)
{
    char path[1024], line[8192];
    FILE *f;
    lray R;
    int i;
    long e0 = nerr;
    snprintf(path, sizeof path, "%s/%s.txt", dir, name);
    f = fopen(path, "r");
    if (!f) { fprintf(stderr, "check_oracle: cannot open %s\n", path); nerr++; return 0; }
    cur_file = path; cur_line = 0;
    for (i = 0; i < MAXR; i++) mpq_init(R.r[i].t);
    while (fgets(line, sizeof line, f)) {
        cur_line++;
        if (line[0] == '#') continue;
        if (!parse_line(line, &R)) { fail("cannot parse line"); continue; }
        nrays++; nroots += R.n;
        for (i = 0; i < R.n; i++) check_repr(&R.r[i]);
        if (!strcmp(R.fam, "degenerate")) { if (R.n) fail("degenerate ray with roots"); continue; }
        switch (sh) {
        case S_SPHERE: case S_TORUS: check_poly_solid(&R, sh); break;
        case S_CUBE: check_cube(&R); break;
        case S_TAPER: check_taper(&R); break;
        default: check_planar(&R, sh); break;
        }
    }
    for (i = 0; i < MAXR; i++) mpq_clear(R.r[i].t);
    fclose(f);
    fprintf(stderr, "check_oracle: %-9s %s\n", name, nerr == e0 ? "ok" : "ERRORS");
    return 1;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : ".";
    pinit(&TF);
    check_file(dir, "sphere", S_SPHERE);
    check_file(dir, "cube", S_CUBE);
    check_file(dir, "cylinder", S_TAPER);
    check_file(dir, "frustum", S_TAPER);
    check_file(dir, "cone", S_TAPER);
    check_file(dir, "plane", S_PLANE);
    check_file(dir, "square", S_SQUARE);
    check_file(dir, "disk", S_DISK);
    check_file(dir, "torus", S_TORUS);
    pfree(&TF);
    fprintf(stderr, "check_oracle: %ld rays, %ld roots, %ld errors\n", nrays, nroots, nerr);
    return nerr ? 1 : 0;
}
