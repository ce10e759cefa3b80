/* The camera: frame, rays through the centre and corners, slide/roll/pitch/yaw. */
#include "test_util.h"
#include "rt/camera.h"

static rt_camera standard(void)
{
    rt_camera cam;
    /* 90° vertical view, aspect 2: H = 1, W = 2 */
    assert_int_equal(rt_camera_look_at(&cam, rt_vec3_make(0, 0, 5), rt_vec3_make(0, 0, 0),
                                       rt_vec3_make(0, 1, 0), 90, 2), RT_OK);
    return cam;
}

static void camera_frame_is_orthonormal_and_looks_along_minus_n(void **state)
{
    rt_camera cam = standard();
    (void)state;
    assert_vec_near(cam.n, 0, 0, 1, 0);
    assert_vec_near(cam.u, 1, 0, 0, 0);
    assert_vec_near(cam.v, 0, 1, 0, 0);
}

static void camera_centre_ray_goes_straight_ahead(void **state)
{
    rt_camera cam = standard();
    rt_ray r = rt_camera_ray(&cam, 200, 100, 100, 50);
    (void)state;
    assert_vec_near(r.start, 0, 0, 5, 0);
    assert_vec_near(r.dir, 0, 0, -1, 0);
}

static void camera_corner_rays_reach_the_image_plane_corners(void **state)
{
    rt_camera cam = standard();
    rt_ray tl = rt_camera_ray(&cam, 200, 100, 0, 0);
    rt_ray br = rt_camera_ray(&cam, 200, 100, 200, 100);
    rt_ray px = rt_camera_pixel_ray(&cam, 200, 100, 0, 0);
    (void)state;
    assert_vec_near(tl.dir, -2, 1, -1, 1e-15);
    assert_vec_near(br.dir, 2, -1, -1, 1e-15);
    /* pixel (0,0)'s centre is half a pixel in: x = 0.5, y = 0.5 */
    assert_vec_near(px.dir, -2 + 2 * 0.5 / 100, 1 - 0.5 / 50, -1, 1e-15);
}

static void camera_slide_moves_the_eye_in_camera_axes(void **state)
{
    rt_camera cam = standard();
    (void)state;
    rt_camera_slide(&cam, 1, 2, -3);
    assert_vec_near(cam.eye, 1, 2, 2, 1e-15);
}

static void camera_roll_pitch_yaw_rotate_the_frame(void **state)
{
    rt_camera cam = standard();
    (void)state;
    rt_camera_roll(&cam, 90);      /* u → v direction */
    assert_vec_near(cam.u, 0, -1, 0, 1e-15);
    assert_vec_near(cam.v, 1, 0, 0, 1e-15);
    cam = standard();
    rt_camera_pitch(&cam, 90);
    assert_vec_near(cam.v, 0, 0, -1, 1e-15);
    assert_vec_near(cam.n, 0, 1, 0, 1e-15);
    cam = standard();
    rt_camera_yaw(&cam, 90);
    assert_vec_near(cam.n, -1, 0, 0, 1e-15);
    assert_vec_near(cam.u, 0, 0, 1, 1e-15);
    /* still orthonormal and right-handed */
    assert_near(rt_vec3_dot(rt_vec3_cross(cam.u, cam.v), cam.n), 1, 1e-15);
}

static void camera_bad_arguments_are_refused_and_camera_unchanged(void **state)
{
    rt_camera cam = standard(), before = cam;
    rt_vec3 e = rt_vec3_make(0, 0, 5), o = rt_vec3_make(0, 0, 0), y = rt_vec3_make(0, 1, 0);
    (void)state;
    assert_int_equal(rt_camera_look_at(&cam, e, e, y, 60, 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_camera_look_at(&cam, e, o, rt_vec3_make(0, 0, 1), 60, 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_camera_look_at(&cam, e, o, y, 180, 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_camera_look_at(&cam, e, o, y, 0, 1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_camera_look_at(&cam, e, o, y, 60, -1), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_camera_look_at(&cam, e, o, rt_vec3_make(NAN, 1, 0), 60, 1), RT_ERR_NOT_FINITE);
    assert_int_equal(rt_camera_look_at(NULL, e, o, y, 60, 1), RT_ERR_INVALID_ARGUMENT);
    assert_true(memcmp(&cam, &before, sizeof cam) == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(camera_frame_is_orthonormal_and_looks_along_minus_n),
        cmocka_unit_test(camera_centre_ray_goes_straight_ahead),
        cmocka_unit_test(camera_corner_rays_reach_the_image_plane_corners),
        cmocka_unit_test(camera_slide_moves_the_eye_in_camera_axes),
        cmocka_unit_test(camera_roll_pitch_yaw_rotate_the_frame),
        cmocka_unit_test(camera_bad_arguments_are_refused_and_camera_unchanged),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
