/* Affine 4x4 matrices: products, inverse, builders. */
#include <float.h>
#include "rt/math.h"

rt_mat4 rt_mat4_identity(void)
{
    rt_mat4 r = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    return r;
}

rt_mat4 rt_mat4_mul(const rt_mat4 *a, const rt_mat4 *b)
{
    rt_mat4 r;
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            r.m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] +
                        a->m[i][2] * b->m[2][j] + a->m[i][3] * b->m[3][j];
    return r;
}

rt_mat4 rt_mat4_transpose(const rt_mat4 *a)
{
    rt_mat4 r;
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            r.m[i][j] = a->m[j][i];
    return r;
}

/*
 * Inverse of the affine matrix [A t; 0 1] = [A⁻¹  −A⁻¹t; 0 1], with A⁻¹ by
 * Gauss–Jordan elimination with partial pivoting.  Measured against the
 * adjugate formula (tools/numerics/inverse_residual.c, docs/numerics.md) it
 * keeps ‖M·M⁻¹ − I‖ 5–20× smaller once the condition number passes 1e4,
 * and equal below.
 * Singularity is judged by the condition number: A is refused when
 * κ∞(A) = ‖A‖∞‖A⁻¹‖∞ exceeds RT_MAX_CONDITION, where the inverse would have
 * no correct digits left to speak of.  A uniformly tiny but well-conditioned
 * matrix (scale 1e-6) is accepted, a rank-deficient one of any scale refused.
 */
#define RT_MAX_CONDITION (1.0 / (64 * DBL_EPSILON))   /* ≈ 7e13 */

rt_status rt_mat4_inverse(const rt_mat4 *a, rt_mat4 *out)
{
    double g[3][6], na = 0, ni = 0;
    rt_mat4 r;
    int i, j, k;

    if (a == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            if (!isfinite(a->m[i][j]))
                return RT_ERR_NOT_FINITE;
    if (a->m[3][0] != 0 || a->m[3][1] != 0 || a->m[3][2] != 0 || a->m[3][3] != 1)
        return RT_ERR_INVALID_ARGUMENT;

    for (i = 0; i < 3; i++) {
        double row = fabs(a->m[i][0]) + fabs(a->m[i][1]) + fabs(a->m[i][2]);
        if (row > na) na = row;
        for (j = 0; j < 3; j++) {
            g[i][j] = a->m[i][j];
            g[i][j + 3] = i == j;
        }
    }
    for (k = 0; k < 3; k++) {
        int p = k;
        double piv;
        for (i = k + 1; i < 3; i++)
            if (fabs(g[i][k]) > fabs(g[p][k]))
                p = i;
        if (g[p][k] == 0)
            return RT_ERR_SINGULAR_MATRIX;
        for (j = 0; j < 6; j++) {
            double t = g[k][j];
            g[k][j] = g[p][j];
            g[p][j] = t;
        }
        piv = g[k][k];
        for (j = k; j < 6; j++)
            g[k][j] /= piv;
        for (i = 0; i < 3; i++) {
            double f = g[i][k];
            if (i == k || f == 0)
                continue;
            for (j = k; j < 6; j++)
                g[i][j] -= f * g[k][j];
        }
    }
    r = rt_mat4_identity();
    for (i = 0; i < 3; i++) {
        double row = 0;
        for (j = 0; j < 3; j++) {
            r.m[i][j] = g[i][j + 3];
            row += fabs(r.m[i][j]);
        }
        if (row > ni) ni = row;
    }
    if (!(na * ni <= RT_MAX_CONDITION))
        return RT_ERR_SINGULAR_MATRIX;
    for (i = 0; i < 3; i++)
        r.m[i][3] = -(r.m[i][0] * a->m[0][3] + r.m[i][1] * a->m[1][3] + r.m[i][2] * a->m[2][3]);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (!isfinite(r.m[i][j]))
                return RT_ERR_SINGULAR_MATRIX;
    *out = r;
    return RT_OK;
}

rt_mat4 rt_mat4_translate(rt_vec3 d)
{
    rt_mat4 r = rt_mat4_identity();
    r.m[0][3] = d.x;
    r.m[1][3] = d.y;
    r.m[2][3] = d.z;
    return r;
}

rt_mat4 rt_mat4_scale(rt_vec3 s)
{
    rt_mat4 r = rt_mat4_identity();
    r.m[0][0] = s.x;
    r.m[1][1] = s.y;
    r.m[2][2] = s.z;
    return r;
}

/* Rodrigues' formula.  Quarter and half turns give exact 0/±1 entries:
 * cos(π/2) is 6e-17 in doubles, not 0, and would otherwise leak into every
 * product.  A sine or cosine below one ulp of 1 is snapped to 0 — smaller
 * than the rounding every unit-sized entry of the matrix already carries. */
rt_mat4 rt_mat4_rotate(rt_vec3 axis, double radians)
{
    rt_mat4 r = rt_mat4_identity();
    double len = rt_vec3_length(axis), c, s, t, x, y, z;
    if (!(len > 0) || !isfinite(len) || !isfinite(radians)) {
        int i, j;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 4; j++)
                r.m[i][j] = NAN;
        return r;
    }
    x = axis.x / len;
    y = axis.y / len;
    z = axis.z / len;
    c = cos(radians);
    s = sin(radians);
    if (fabs(c) < DBL_EPSILON) c = 0;   /* quarter turns */
    if (fabs(s) < DBL_EPSILON) s = 0;   /* half turns */
    t = 1 - c;
    r.m[0][0] = t * x * x + c;     r.m[0][1] = t * x * y - s * z; r.m[0][2] = t * x * z + s * y;
    r.m[1][0] = t * x * y + s * z; r.m[1][1] = t * y * y + c;     r.m[1][2] = t * y * z - s * x;
    r.m[2][0] = t * x * z - s * y; r.m[2][1] = t * y * z + s * x; r.m[2][2] = t * z * z + c;
    return r;
}
