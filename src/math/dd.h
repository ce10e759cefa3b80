/* Double-double building blocks (internal): error-free transforms of IEEE
 * double arithmetic in round-to-nearest, portable C99.
 *
 *   rt__dd_two_sum(a, b, &e):  s = fl(a + b) and e with s + e = a + b exactly
 *                              (Knuth; no condition on a, b).
 *   rt__dd_two_prod(a, b, &e): p = fl(a b) and e with p + e = a b exactly
 *                              (barring underflow/overflow of the parts).
 *
 * The product uses fma() only where the compiler says it is fast
 * (FP_FAST_FMA: a hardware instruction); elsewhere — baseline x86-64, where
 * fma() is a libm call — Dekker's split, which is plain arithmetic and
 * pipelines.  The split of a factor used in many products can be done once
 * (rt__dd_split, rt__dd_two_prod_split).  Requires double arithmetic
 * evaluated in double (FLT_EVAL_METHOD 0, as on every SSE2/ARM/RISC-V
 * target) and no contraction of a*b±c into an FMA behind the code's back
 * (ISO C mode: CMake builds with C_EXTENSIONS OFF). */
#ifndef RT_MATH_DD_H
#define RT_MATH_DD_H
#include <math.h>

/* 2^27 + 1: splits a double into two halves of 26 significant bits
 * (Dekker 1971); valid for |a| < 2^996 (the scaled value must not
 * overflow). */
#define RT__DD_SPLITTER 134217729.0

static inline double rt__dd_two_sum(double a, double b, double *e)
{
    double s = a + b, bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* s + e = a + b exactly when |a| >= |b| (or a == 0). */
static inline double rt__dd_fast_two_sum(double a, double b, double *e)
{
    double s = a + b;
    *e = b - (s - a);
    return s;
}

/* a = *hi + *lo, each with at most 26 significant bits. */
static inline void rt__dd_split(double a, double *hi, double *lo)
{
    double t = RT__DD_SPLITTER * a;
    *hi = t - (t - a);
    *lo = a - *hi;
}

/* The rounding error of p = fl(a b), from split factors a = ah + al,
 * b = bh + bl (Dekker's product). */
static inline double rt__dd_prod_err_split(double p, double ah, double al,
                                           double bh, double bl)
{
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

/* The two products with the error term from a fused multiply-add: one
 * instruction where the target has it — where the compiler says so
 * (FP_FAST_FMA), or in code compiled for such a target (a function with
 * __attribute__((target("fma"))) or inlined into one), where GNU C's
 * __builtin_fma is the instruction whatever FP_FAST_FMA says for the file.
 * The values are those of the split versions bit for bit: either way the
 * error term is the exact a b − p (a double when the product does not
 * underflow), and p is the same fl(a b). */
#if defined(__GNUC__)
#  define RT__DD_FMA __builtin_fma
#else
#  define RT__DD_FMA fma
#endif
static inline double rt__dd_two_prod_fma(double a, double b, double *e)
{
    double p = a * b;
    *e = RT__DD_FMA(a, b, -p);
    return p;
}
static inline double rt__dd_two_sqr_fma(double a, double *e)
{
    double p = a * a;
    *e = RT__DD_FMA(a, a, -p);
    return p;
}

#if defined(FP_FAST_FMA)
static inline double rt__dd_two_prod(double a, double b, double *e)
{
    return rt__dd_two_prod_fma(a, b, e);
}
static inline double rt__dd_two_sqr(double a, double *e)
{
    return rt__dd_two_sqr_fma(a, e);
}
#else
static inline double rt__dd_two_prod(double a, double b, double *e)
{
    double p = a * b, ah, al, bh, bl;
    rt__dd_split(a, &ah, &al);
    rt__dd_split(b, &bh, &bl);
    *e = rt__dd_prod_err_split(p, ah, al, bh, bl);
    return p;
}
static inline double rt__dd_two_sqr(double a, double *e)
{
    double p = a * a, ah, al;
    rt__dd_split(a, &ah, &al);
    *e = ((ah * ah - p) + 2.0 * ah * al) + al * al;
    return p;
}
#endif

#endif /* RT_MATH_DD_H */
