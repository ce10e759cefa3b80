/* The camera with its per-image constants worked out once. */
#ifndef RT_RENDER_CAMERA_H
#define RT_RENDER_CAMERA_H
#include "rt/camera.h"
#include "core/alloc.h"
typedef struct rt__camera_frame {
    const rt_camera *cam;
    double W, H;           /* half-width and half-height of the image plane */
    double ax, by;         /* 2W/width, 2H/height                          */
} rt__camera_frame;
RT_INTERNAL void rt__camera_prepare(const rt_camera *cam, int width, int height,
                                    rt__camera_frame *f);
/* rt_camera_ray, bit for bit, without recomputing the constants.  Inline:
 * returned through memory from another file, the ray was copied back with
 * 16-byte loads of 8-byte stores, a store-forwarding stall per ray. */
static inline rt_ray rt__camera_frame_ray(const rt__camera_frame *f, double x, double y)
{
    const rt_camera *cam = f->cam;
    double a = x * f->ax - f->W, b = f->H - y * f->by;
    rt_vec3 d = rt_vec3_neg(cam->n);
    d = rt_vec3_add_scaled(d, cam->u, a);
    d = rt_vec3_add_scaled(d, cam->v, b);
    return rt_ray_make(cam->eye, d);
}
#endif
