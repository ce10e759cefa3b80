/*
 * inverse_residual.c — ‖M·M⁻¹ − I‖∞ for CTMs built from translate/rotate/
 * scale with condition numbers 1 … 1e12, for three ways to invert the 3×3
 * part: the adjugate, Gauss–Jordan with partial pivoting (rt_mat4_inverse),
 * and the adjugate followed by one Newton–Schulz step X ← X(2I − AX).
 * Prints the median and max residual per condition number (200 seeded
 * random matrices each).  Results: docs/numerics.md.
 *
 *   cc -std=c99 -O2 -Iinclude -Ibuild/gcc/include tools/numerics/inverse_residual.c \
 *      build/gcc/librtrace.a -lm -lpthread -o /tmp/inverse_residual && /tmp/inverse_residual
 */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <rt/rt.h>

static unsigned long long rng = 5;
static double uniform(void)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static double residual(const rt_mat4 *m, const rt_mat4 *inv)
{
    rt_mat4 p = rt_mat4_mul(m, inv);
    double r = 0;
    int i, j;
    for (i = 0; i < 3; i++) {
        double row = 0;
        for (j = 0; j < 4; j++)
            row += fabs(p.m[i][j] - (i == j ? 1.0 : 0.0));
        if (row > r) r = row;
    }
    return r;
}

/* the textbook adjugate: cofactors over the determinant */
static int adjugate(const rt_mat4 *a, rt_mat4 *out)
{
    const double (*m)[4] = a->m;
    double c[3][3], det;
    int i, j;
    c[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    c[0][1] = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    c[0][2] = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    c[1][0] = m[0][2] * m[2][1] - m[0][1] * m[2][2];
    c[1][1] = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    c[1][2] = m[0][1] * m[2][0] - m[0][0] * m[2][1];
    c[2][0] = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    c[2][1] = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    c[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    det = m[0][0] * c[0][0] + m[0][1] * c[0][1] + m[0][2] * c[0][2];
    if (det == 0) return 0;
    *out = rt_mat4_identity();
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) out->m[i][j] = c[j][i] / det;
    for (i = 0; i < 3; i++)
        out->m[i][3] = -(out->m[i][0] * m[0][3] + out->m[i][1] * m[1][3] + out->m[i][2] * m[2][3]);
    return 1;
}

/* one Newton–Schulz step on the linear part, translation recomputed */
static rt_mat4 refine(const rt_mat4 *m, const rt_mat4 *x)
{
    rt_mat4 ax = rt_mat4_mul(m, x), r = *x, two;
    int i, j, k;
    two = rt_mat4_identity();
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            two.m[i][j] = (i == j ? 2.0 : 0.0) - ax.m[i][j];
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double s = 0;
            for (k = 0; k < 3; k++) s += x->m[i][k] * two.m[k][j];
            r.m[i][j] = s;
        }
    for (i = 0; i < 3; i++)
        r.m[i][3] = -(r.m[i][0] * m->m[0][3] + r.m[i][1] * m->m[1][3] + r.m[i][2] * m->m[2][3]);
    return r;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    enum { N = 200 };
    int e;
    printf("| condition | adjugate median | adjugate max | rt_mat4_inverse (Gauss-Jordan, partial pivoting) median | max | adjugate + 1 Newton-Schulz step median | max |\n");
    printf("|---|---|---|---|---|---|---|\n");
    for (e = 0; e <= 12; e += 2) {
        double r[3][N];
        int i, m;
        for (i = 0; i < N; i++) {
            /* R1 · S · R2 with singular values 1 … 10^e, then a translation */
            rt_vec3 a1 = rt_vec3_make(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
            rt_vec3 a2 = rt_vec3_make(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
            double smin = pow(10, 6 * uniform() - 3);
            rt_mat4 R1 = rt_mat4_rotate(a1, 6.3 * uniform()), R2 = rt_mat4_rotate(a2, 6.3 * uniform());
            rt_mat4 S = rt_mat4_scale(rt_vec3_make(smin, smin * pow(10, e * uniform()), smin * pow(10, e)));
            rt_mat4 T = rt_mat4_translate(rt_vec3_make(100 * uniform(), -50 * uniform(), 10 * uniform()));
            rt_mat4 RS = rt_mat4_mul(&R1, &S), RSR = rt_mat4_mul(&RS, &R2), M = rt_mat4_mul(&T, &RSR);
            rt_mat4 inv, gj, nr;
            if (!adjugate(&M, &inv) || rt_mat4_inverse(&M, &gj) != RT_OK) {
                r[0][i] = r[1][i] = r[2][i] = INFINITY;
                continue;
            }
            nr = refine(&M, &inv);
            r[0][i] = residual(&M, &inv);
            r[1][i] = residual(&M, &gj);
            r[2][i] = residual(&M, &nr);
        }
        printf("| 1e%d |", e);
        for (m = 0; m < 3; m++) {
            qsort(r[m], N, sizeof r[m][0], cmp);
            printf(" %.2g | %.2g |", r[m][N / 2], r[m][N - 1]);
        }
        printf("\n");
    }
    return 0;
}
