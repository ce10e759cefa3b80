/* Helpers shared by the cmocka suites. */
#ifndef RT_TEST_UTIL_H
#define RT_TEST_UTIL_H
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include <cmocka.h>

/* Distance in units in the last place between two finite doubles. */
static inline double ulps_between(double a, double b)
{
    int64_t ia, ib;
    memcpy(&ia, &a, sizeof ia);
    memcpy(&ib, &b, sizeof ib);
    /* map the sign-magnitude bit patterns onto one ordered integer line and
     * subtract as integers (a double subtraction would round away the
     * distance between nearby values) */
    if (ia < 0) ia = INT64_MIN - ia;
    if (ib < 0) ib = INT64_MIN - ib;
    return ia >= ib ? (double)((uint64_t)ia - (uint64_t)ib)
                    : (double)((uint64_t)ib - (uint64_t)ia);
}

#define assert_near(a, b, tol) do { \
        double a_ = (a), b_ = (b), t_ = (tol); \
        if (!(fabs(a_ - b_) <= t_)) \
            fail_msg("%s = %.17g, expected %.17g (tolerance %g)", #a, a_, b_, t_); \
    } while (0)

#define assert_ulps(a, b, n) do { \
        double a_ = (a), b_ = (b); \
        if (!(ulps_between(a_, b_) <= (n))) \
            fail_msg("%s = %.17g, expected %.17g (%.0f ulps apart, allowed %d)", \
                     #a, a_, b_, ulps_between(a_, b_), (int)(n)); \
    } while (0)

#define assert_vec_near(v, X, Y, Z, tol) do { \
        assert_near((v).x, (X), (tol)); assert_near((v).y, (Y), (tol)); \
        assert_near((v).z, (Z), (tol)); } while (0)
#endif
