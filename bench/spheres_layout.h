/* bench/spheres_layout.h — the sphere centres and radius of
 * ../shared/scenes/gen_spheres.py, rebuilt without parsing, for both
 * bench_spheres (rt) and bench_embree_spheres (Embree): one definition so the
 * two programs trace bit-identical geometry. */
#ifndef RT_BENCH_SPHERES_LAYOUT_H
#define RT_BENCH_SPHERES_LAYOUT_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The double that "%.6f" printing and strtod give back, without printing:
 * k / 1e6 with k the nearest integer (correctly rounded division gives the
 * double nearest the decimal, as strtod does); values within 1e-6 of a
 * rounding tie take the slow exact path. */
static double round6(double v, char *buf, size_t size)
{
    double x = v * 1e6, k = floor(x), f = x - k;
    if (fabs(f - 0.5) < 1e-6) {
        snprintf(buf, size, "%.6f", v);
        return strtod(buf, NULL);
    }
    if (f > 0.5)
        k += 1;
    return k / 1e6;
}

/* n centres (x, y, z interleaved; malloc'ed, the caller frees) drawn with
 * gen_spheres.py's PCG-style generator and rounded as it prints them
 * (%.6f), and the radius it declares ("%.9g" of 0.35 * 2 / n^(1/3)). */
static double *make_centres(long n, double *radius)
{
    unsigned long long s = 0x853C49E6748FEA9BULL;
    double *c = malloc((size_t)n * 3 * sizeof *c);
    long i;
    int k;
    char buf[64];
    if (c == NULL)
        return NULL;
    for (i = 0; i < n; i++)
        for (k = 0; k < 3; k++) {
            double u;
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            u = (double)(s >> 11) * (1.0 / 9007199254740992.0);
            c[3 * i + k] = round6(2.0 * u - 1.0, buf, sizeof buf);
        }
    snprintf(buf, sizeof buf, "%.9g", 0.35 * 2.0 / pow((double)n, 1.0 / 3.0));
    *radius = strtod(buf, NULL);
    return c;
}
#endif
