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
 * the adjugate (cofactors) over the determinant.  The cofactor form is exact
 * for the rotations/scales/translations rt builds and costs one division.
 * Singularity is judged relative to the matrix's own scale: |det| must exceed
 * a few ulps of the product of the row norms (Hadamard's bound), so a
 * uniformly tiny but well-conditioned matrix (scale 1e-6) is accepted and a
 * rank-deficient one of any scale is refused.
 */
rt_status rt_mat4_inverse(const rt_mat4 *a, rt_mat4 *out)
{
    const double (*m)[4];
    double c[3][3], det, bound, r0, r1, r2, inv_det;
    rt_mat4 r;
    int i, j;

    if (a == NULL || out == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            if (!isfinite(a->m[i][j]))
                return RT_ERR_NOT_FINITE;
    if (a->m[3][0] != 0 || a->m[3][1] != 0 || a->m[3][2] != 0 || a->m[3][3] != 1)
        return RT_ERR_INVALID_ARGUMENT;
    m = a->m;

    /* cofactors of the 3x3 part, c[i][j] = cofactor of m[i][j] */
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

    r0 = sqrt(m[0][0] * m[0][0] + m[0][1] * m[0][1] + m[0][2] * m[0][2]);
    r1 = sqrt(m[1][0] * m[1][0] + m[1][1] * m[1][1] + m[1][2] * m[1][2]);
    r2 = sqrt(m[2][0] * m[2][0] + m[2][1] * m[2][1] + m[2][2] * m[2][2]);
    bound = r0 * r1 * r2;
    /* 16 ulps of the Hadamard bound: below that the determinant is rounding
     * noise and the "inverse" would be meaningless. */
    if (!(fabs(det) > 16.0 * DBL_EPSILON * bound) || !isfinite(1.0 / det))
        return RT_ERR_SINGULAR_MATRIX;

    inv_det = 1.0 / det;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            r.m[i][j] = c[j][i] * inv_det;   /* adjugate = cofactorsᵀ */
    for (i = 0; i < 3; i++)
        r.m[i][3] = -(r.m[i][0] * m[0][3] + r.m[i][1] * m[1][3] + r.m[i][2] * m[2][3]);
    r.m[3][0] = r.m[3][1] = r.m[3][2] = 0;
    r.m[3][3] = 1;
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
