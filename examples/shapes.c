/*
 * shapes.c — every generic shape, each placed by its own CTM (non-uniform
 * scales, rotations, translations), in McReynolds–Blythe materials, lit by
 * two lights with shadows.
 *
 *   shapes [-W width] [-H height] [-b block_size] [-o out.png]
 */
#include "example_util.h"

/* Adds a just-created object in a named material. */
static rt_status add(rt_scene *scene, rt_object *obj, const char *material, rt_mat4 ctm)
{
    rt_material m;
    rt_status st = rt_material_lookup(material, &m);
    if (st != RT_OK) {
        rt_object_destroy(obj);
        return st;
    }
    return example_add(scene, obj, &m, &ctm);
}

static rt_status build(rt_scene *scene)
{
    const rt_vec3 X = {1, 0, 0}, Y = {0, 1, 0}, Z = {0, 0, 1};
    rt_object *o = NULL;
    rt_material grey;
    rt_light key = {{-8, 12, 10}, {1.0, 0.95, 0.9}};
    rt_light fill = {{10, 6, 8}, {0.35, 0.4, 0.5}};
    rt_status st;

    rt_material_init(&grey);
    grey.ambient = rt_color_make(0.05, 0.05, 0.05);
    grey.diffuse = rt_color_make(0.5, 0.5, 0.5);
    st = rt_object_create_plane(&o);
    if (st == RT_OK) {
        rt_mat4 floor = example_place(rt_vec3_make(0, 0, 0), X, -90, rt_vec3_make(1, 1, 1));
        st = example_add(scene, o, &grey, &floor);
    }
    /* back row: sphere (an ellipsoid), cylinder, cone, tapered cylinder */
    if (st == RT_OK)
        st = rt_object_create_sphere(&o);
    if (st == RT_OK)
        st = add(scene, o, "gold",
                 example_place(rt_vec3_make(-4.5, 1, -2), Z, 30, rt_vec3_make(1.2, 0.7, 0.7)));
    if (st == RT_OK)
        st = rt_object_create_tapered_cylinder(1, 0, &o);
    if (st == RT_OK)
        st = add(scene, o, "copper",
                 example_place(rt_vec3_make(-1.5, 0, -2), X, -90, rt_vec3_make(0.7, 0.7, 2)));
    if (st == RT_OK)
        st = rt_object_create_tapered_cylinder(0, 0, &o);
    if (st == RT_OK)
        st = add(scene, o, "brass",
                 example_place(rt_vec3_make(1.5, 0, -2), X, -90, rt_vec3_make(0.9, 0.9, 2.2)));
    if (st == RT_OK)
        st = rt_object_create_tapered_cylinder(0.4, 0, &o);
    if (st == RT_OK)
        st = add(scene, o, "chrome",
                 example_place(rt_vec3_make(4.5, 1.8, -2), X, 70, rt_vec3_make(0.8, 0.8, 1.6)));
    /* front row: cube, torus, square, disk */
    if (st == RT_OK)
        st = rt_object_create_cube(&o);
    if (st == RT_OK)
        st = add(scene, o, "pewter",
                 example_place(rt_vec3_make(-4.2, 0.6, 1.5), Y, 35, rt_vec3_make(0.9, 0.6, 0.6)));
    if (st == RT_OK)
        st = rt_object_create_torus(0.3, &o);
    if (st == RT_OK)
        st = add(scene, o, "ruby",
                 example_place(rt_vec3_make(-1.3, 1.15, 1.5), X, -60, rt_vec3_make(1.0, 1.0, 1.0)));
    if (st == RT_OK)
        st = rt_object_create_square(&o);
    if (st == RT_OK)
        st = add(scene, o, "jade",
                 example_place(rt_vec3_make(1.5, 1.0, 1.2), Y, 30, rt_vec3_make(0.8, 1.0, 1)));
    if (st == RT_OK)
        st = rt_object_create_disk(&o);
    if (st == RT_OK)
        st = add(scene, o, "turquoise",
                 example_place(rt_vec3_make(4.3, 1.0, 1.5), Y, -35, rt_vec3_make(0.9, 0.9, 1)));
    if (st == RT_OK) st = rt_scene_add_light(scene, &key);
    if (st == RT_OK) st = rt_scene_add_light(scene, &fill);
    if (st == RT_OK) st = rt_scene_set_ambient(scene, rt_color_make(1, 1, 1));
    if (st == RT_OK) st = rt_scene_set_background(scene, rt_color_make(0.08, 0.08, 0.12));
    if (st == RT_OK) st = rt_scene_commit(scene);
    return st;
}

int main(int argc, char **argv)
{
    example_options o = {960, 540, 1, "shapes.png"};
    return example_main(argc, argv, "shapes", o, build, rt_vec3_make(0, 5, 11), rt_vec3_make(0, 0.9, 0), 40);
}
