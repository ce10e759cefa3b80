/*
 * rt/camera.h — the pinhole camera of Hill & Kelley's Camera class.
 *
 * The camera has an eye point and an orthonormal frame u (right), v (up),
 * n (backwards: the camera looks along −n).  The image plane is at distance
 * 1 in front of the eye, with half-height H = tan(view_angle / 2) and
 * half-width W = H · aspect.  The ray through image position (x, y), where
 * x runs 0..width left to right and y runs 0..height top to bottom, is
 *     r(t) = eye + t · (−n + W (2x/width − 1) u + H (1 − 2y/height) v)
 * (the direction is not normalised: t = 1 is the image plane).  Pixel
 * (row, col) is sampled through its centre, x = col + ½, y = row + ½.
 *
 * rt_camera is a plain value: keep it on the stack, copy it freely.
 */
#ifndef RT_CAMERA_H
#define RT_CAMERA_H

#include "rt/ray.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rt_camera {
    rt_vec3 eye;
    rt_vec3 u, v, n;       /* orthonormal.  rt_camera_look_at makes them
                              right-handed (u × v = n); a left-handed frame
                              (POV-Ray's) may be set directly: the ray
                              formula above works for either             */
    double view_angle;     /* vertical field of view, degrees, in (0, 180) */
    double aspect;         /* width / height of the image plane, > 0        */
} rt_camera;

/* Places the camera at `eye` looking at `look`, with `up` giving the
 * vertical (any vector not parallel to the view direction).
 * Errors, *cam unchanged: RT_ERR_INVALID_ARGUMENT (NULL; eye == look; up
 * parallel to the view direction or zero; view angle outside (0, 180);
 * aspect <= 0), RT_ERR_NOT_FINITE. */
RT_API rt_status rt_camera_look_at(rt_camera *cam, rt_vec3 eye, rt_vec3 look,
                                   rt_vec3 up, double view_angle_degrees,
                                   double aspect);

/* Moves the eye by du along u, dv along v and dn along n. */
RT_API void rt_camera_slide(rt_camera *cam, double du, double dv, double dn);
/* Rotates the frame about n (roll), u (pitch) or v (yaw) by `degrees`,
 * with the textbook's sign conventions. */
RT_API void rt_camera_roll(rt_camera *cam, double degrees);
RT_API void rt_camera_pitch(rt_camera *cam, double degrees);
RT_API void rt_camera_yaw(rt_camera *cam, double degrees);

/* The ray through image position (x, y) of a width × height image (see the
 * top of this file).  width, height >= 1. */
RT_API rt_ray rt_camera_ray(const rt_camera *cam, int width, int height,
                            double x, double y);
/* The ray through the centre of pixel (row, col). */
RT_API rt_ray rt_camera_pixel_ray(const rt_camera *cam, int width, int height,
                                  int row, int col);

#ifdef __cplusplus
}
#endif
#endif /* RT_CAMERA_H */
