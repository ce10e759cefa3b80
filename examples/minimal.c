/* minimal.c — the shortest complete rt program: one lit sphere to a PPM. */
#include <stdio.h>
#include <stdlib.h>
#include <rt/rt.h>
#include <rt/image.h>

int main(void)
{
    enum { W = 320, H = 240 };
    rt_scene *scene;
    rt_object *ball;
    rt_material gold;
    rt_light light = {{5, 5, 5}, {1, 1, 1}};
    rt_camera cam;
    rt_render_options opts;
    float *rgb = malloc(sizeof(float) * W * H * 3);
    rt_status st;

    if (rgb == NULL || rt_scene_create(&scene) != RT_OK)
        return 1;
    rt_object_create_sphere(&ball);
    rt_material_lookup("gold", &gold);
    rt_object_set_material(ball, &gold);
    rt_scene_add_object(scene, ball);               /* the scene owns it now */
    rt_scene_add_light(scene, &light);
    rt_scene_set_ambient(scene, rt_color_make(1, 1, 1));
    rt_scene_commit(scene);

    rt_camera_look_at(&cam, rt_vec3_make(0, 0, 4), rt_vec3_make(0, 0, 0),
                      rt_vec3_make(0, 1, 0), 40, (double)W / H);
    rt_render_options_init(&opts, W, H);
    st = rt_render(scene, &cam, &opts, rgb);
    if (st == RT_OK)
        st = rt_image_write_ppm("minimal.ppm", rgb, W, H, RT_TRANSFER_SRGB);
    if (st != RT_OK)
        fprintf(stderr, "minimal: %s\n", rt_status_string(st));
    rt_scene_destroy(scene);
    free(rgb);
    return st == RT_OK ? 0 : 1;
}
