#include "shading/optics.h"

void rt__path_init(rt__path *p)
{
    p->depth = 1;
    p->weight = 1;
    p->ior_here = 1;       /* primary rays start in air (vacuum) */
    p->ior_outside = 1;
}

void rt__path_media(const rt__path *p, int entering, double ior, double *n1, double *n2)
{
    if (entering) {
        *n1 = p->ior_here;
        *n2 = ior;
    } else {
        *n1 = ior;
        *n2 = p->ior_outside;
    }
}

void rt__path_cross(const rt__path *p, int entering, double ior, rt__path *next)
{
    if (entering) {
        next->ior_here = ior;
        next->ior_outside = p->ior_here;
    } else {
        next->ior_here = p->ior_outside;
        next->ior_outside = 1;
    }
}

rt_vec3 rt__reflect(rt_vec3 d, rt_vec3 m)
{
    return rt_vec3_add_scaled(d, m, -2 * rt_vec3_dot(d, m));
}

int rt__refract(rt_vec3 d, rt_vec3 m, double eta, rt_vec3 *t)
{
    double c1 = -rt_vec3_dot(d, m);
    double k = 1 - eta * eta * (1 - c1 * c1);
    if (k < 0)
        return 0;
    *t = rt_vec3_normalize(rt_vec3_add(rt_vec3_scale(d, eta), rt_vec3_scale(m, eta * c1 - sqrt(k))));
    return 1;
}

double rt__schlick(double n1, double n2, double cos_i, double cos_t)
{
    double r0 = (n1 - n2) / (n1 + n2), c = n1 <= n2 ? cos_i : cos_t, x;
    r0 *= r0;
    x = 1 - c;
    return r0 + (1 - r0) * x * x * x * x * x;
}
