/*
 * solve/solve.h — internal real-root finders for polynomials of degree <= 4.
 *
 * Coefficients are in ascending order: coef[i] multiplies x^i, so
 * coef[0] + coef[1] x + ... + coef[n] x^n.  Nothing here allocates.
 *
 * Method (after C. Yuksel, "High-Performance Polynomial Root Finding for
 * Graphics", HPG 2022): the real roots of P in [lo, hi] are isolated by the
 * roots of P' (found the same way, recursively, down to a quadratic solved in
 * closed form).  Between two consecutive critical points P is monotonic, so a
 * sign change there brackets exactly one root, which a safeguarded
 * Newton/bisection iteration refines to full double precision.  A value of P
 * within its own rounding-error bound counts as zero: a critical point where
 * that happens is reported as a (touching or multiple) root, once.
 */
#ifndef RT_SOLVE_SOLVE_H
#define RT_SOLVE_SOLVE_H

#include "core/alloc.h" /* RT_INTERNAL */

#define RT__POLY_MAX_DEGREE 4

/* P(x) by Horner.  *deriv (if not NULL) gets P'(x); *err_bound (if not NULL)
 * gets a bound on |computed P(x) − exact P(x)| (rounding of the evaluation
 * only: the coefficients are taken as exact). */
RT_INTERNAL double rt__poly_eval(const double *coef, int degree, double x,
                                 double *deriv, double *err_bound);

/* The real roots of a x² + b x + c = 0, ascending; returns how many (0..2).
 * Degenerates to the linear case when a = 0 (0 or 1 root; none when a = b =
 * 0).  A double root is returned once.  Accurate to a few ulps for any
 * finite coefficients (they are scaled by a power of two first and the
 * discriminant is formed with an FMA-compensated product). */
RT_INTERNAL int rt__solve_quadratic(double a, double b, double c,
                                    double roots[2]);

/* The one root of P in the bracket [a, b] (a < b), where P(a) has sign
 * `sign_a` (+1 or −1) and P(b) the opposite sign; fa and fb are P(a), P(b)
 * (used for the first guess).  Safeguarded Newton/bisection: converges to
 * full precision and never leaves the bracket. */
RT_INTERNAL double rt__poly_refine_root(const double *coef, int degree,
                                        double a, double b, int sign_a,
                                        double fa, double fb);

/* All distinct real roots of the polynomial of degree <= 4 in [lo, hi],
 * ascending; returns how many (at most `degree`).  lo and/or hi may be
 * infinite: they are then replaced by a bound on the roots' magnitude
 * (Fujiwara).  Leading zero coefficients lower the degree; the zero
 * polynomial and NaN input give 0 roots. */
RT_INTERNAL int rt__poly_roots(const double *coef, int degree, double lo,
                               double hi, double *roots);

/* Convenience wrappers of rt__poly_roots. */
RT_INTERNAL int rt__solve_cubic(const double coef[4], double lo, double hi,
                                double roots[3]);
RT_INTERNAL int rt__solve_quartic(const double coef[5], double lo, double hi,
                                  double roots[4]);

#endif /* RT_SOLVE_SOLVE_H */
