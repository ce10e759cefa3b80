/* The camera of Hill & Kelley's Camera class: set, slide, roll, pitch, yaw,
 * and the ray through an image position. */
#include <float.h>
#include "rt/camera.h"
#include "render/camera.h"

static const double deg = 3.14159265358979323846 / 180.0;

rt_status rt_camera_look_at(rt_camera *cam, rt_vec3 eye, rt_vec3 look, rt_vec3 up,
                            double view_angle, double aspect)
{
    rt_vec3 n, u, v;
    if (cam == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (!rt_vec3_is_finite(eye) || !rt_vec3_is_finite(look) || !rt_vec3_is_finite(up) ||
        !isfinite(view_angle) || !isfinite(aspect))
        return RT_ERR_NOT_FINITE;
    if (!(view_angle > 0 && view_angle < 180) || !(aspect > 0))
        return RT_ERR_INVALID_ARGUMENT;
    n = rt_vec3_sub(eye, look);
    if (rt_vec3_length(n) == 0)
        return RT_ERR_INVALID_ARGUMENT;
    n = rt_vec3_normalize(n);
    u = rt_vec3_cross(up, n);
    /* up parallel to the view direction leaves no horizontal: |up × n| is
     * then rounding noise, a few ulps of |up| (n is a unit vector) */
    if (!(rt_vec3_length(u) > 16 * DBL_EPSILON * rt_vec3_length(up)) ||
        !isfinite(rt_vec3_length(u)))
        return RT_ERR_INVALID_ARGUMENT;
    u = rt_vec3_normalize(u);
    v = rt_vec3_cross(n, u);
    cam->eye = eye;
    cam->n = n;
    cam->u = u;
    cam->v = v;
    cam->view_angle = view_angle;
    cam->aspect = aspect;
    return RT_OK;
}

void rt_camera_slide(rt_camera *cam, double du, double dv, double dn)
{
    if (cam == NULL)
        return;
    cam->eye = rt_vec3_add_scaled(cam->eye, cam->u, du);
    cam->eye = rt_vec3_add_scaled(cam->eye, cam->v, dv);
    cam->eye = rt_vec3_add_scaled(cam->eye, cam->n, dn);
}

/* Rotates the pair (a, b) in their plane: a' = c a − s b, b' = s a + c b. */
static void rotate_pair(rt_vec3 *a, rt_vec3 *b, double degrees)
{
    double c = cos(degrees * deg), s = sin(degrees * deg);
    rt_vec3 t = *a;
    *a = rt_vec3_sub(rt_vec3_scale(t, c), rt_vec3_scale(*b, s));
    *b = rt_vec3_add(rt_vec3_scale(t, s), rt_vec3_scale(*b, c));
}

void rt_camera_roll(rt_camera *cam, double degrees)  { if (cam) rotate_pair(&cam->u, &cam->v, degrees); }
void rt_camera_pitch(rt_camera *cam, double degrees) { if (cam) rotate_pair(&cam->v, &cam->n, degrees); }
void rt_camera_yaw(rt_camera *cam, double degrees)   { if (cam) rotate_pair(&cam->n, &cam->u, degrees); }

void rt__camera_prepare(const rt_camera *cam, int width, int height, rt__camera_frame *f)
{
    f->cam = cam;
    f->H = tan(0.5 * cam->view_angle * deg);
    f->W = f->H * cam->aspect;
    /* a = W (2x/width − 1) = x · 2W/width − W, and likewise for b: the
     * per-ray cost is then two multiply-adds */
    f->ax = 2.0 * f->W / width;
    f->by = 2.0 * f->H / height;
}

rt_ray rt_camera_ray(const rt_camera *cam, int width, int height, double x, double y)
{
    rt__camera_frame f;
    rt__camera_prepare(cam, width, height, &f);
    return rt__camera_frame_ray(&f, x, y);
}

rt_ray rt_camera_pixel_ray(const rt_camera *cam, int width, int height, int row, int col)
{
    return rt_camera_ray(cam, width, height, col + 0.5, row + 0.5);
}
