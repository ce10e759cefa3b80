/*
 * seed_scene.c — the lecture's scene: a floor, copper, brass and
 * polished-silver spheres (McReynolds–Blythe materials), two coloured point
 * lights, shadows.  Writes a PNG (or PPM/PFM, by the output's extension).
 *
 *   seed_scene [-W width] [-H height] [-b block_size] [-o out.png]
 */
#include "example_util.h"

static rt_status add_sphere(rt_scene *scene, const char *material, double x, double y, double z)
{
    rt_object *ball;
    rt_material m;
    rt_mat4 ctm = rt_mat4_translate(rt_vec3_make(x, y, z));
    rt_status st = rt_material_lookup(material, &m);
    if (st == RT_OK)
        st = rt_object_create_sphere(&ball);
    if (st == RT_OK)
        st = example_add(scene, ball, &m, &ctm);
    return st;
}

static rt_status build(rt_scene *scene)
{
    rt_object *floor;
    rt_material grey;
    rt_light warm = {{-10, 15, 10}, {1.00, 0.85, 0.70}};
    rt_light cool = {{12, 10, 6}, {0.40, 0.55, 1.00}};
    /* the generic plane z = 0, turned so that its normal is +y */
    rt_mat4 floor_ctm = example_place(rt_vec3_make(0, 0, 0), rt_vec3_make(1, 0, 0), -90,
                                      rt_vec3_make(1, 1, 1));
    rt_status st;

    rt_material_init(&grey);
    grey.ambient = rt_color_make(0.06, 0.06, 0.06);
    grey.diffuse = rt_color_make(0.42, 0.42, 0.42);
    st = rt_object_create_plane(&floor);
    if (st == RT_OK) st = example_add(scene, floor, &grey, &floor_ctm);
    if (st == RT_OK) st = add_sphere(scene, "copper", -3, 1, 0);
    if (st == RT_OK) st = add_sphere(scene, "brass", 0, 1, -1);
    if (st == RT_OK) st = add_sphere(scene, "polished silver", 3, 1, 0);
    if (st == RT_OK) st = rt_scene_add_light(scene, &warm);
    if (st == RT_OK) st = rt_scene_add_light(scene, &cool);
    if (st == RT_OK) st = rt_scene_set_ambient(scene, rt_color_make(1, 1, 1));
    if (st == RT_OK) st = rt_scene_set_background(scene, rt_color_make(0.10, 0.10, 0.15));
    if (st == RT_OK) st = rt_scene_commit(scene);
    return st;
}

int main(int argc, char **argv)
{
    example_options o = {960, 540, 1, "seed_scene.png"};
    return example_main(argc, argv, "seed_scene", o, build, rt_vec3_make(0, 4, 12), rt_vec3_make(0, 1, 0), 35);
}
