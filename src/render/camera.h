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
/* rt_camera_ray, bit for bit, without recomputing the constants. */
RT_INTERNAL rt_ray rt__camera_frame_ray(const rt__camera_frame *f, double x, double y);
#endif
