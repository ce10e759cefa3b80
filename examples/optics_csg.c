/*
 * optics_csg.c — reflection, refraction and boolean objects: a mirror
 * sphere, a glass sphere (Fresnel-weighted), a sphere minus a cube, and the
 * classic CSG solid (cube ∩ sphere) minus three cylinders, over a floor.
 *
 *   optics_csg [-W width] [-H height] [-b block_size] [-o out.png]
 */
#include "example_util.h"

static rt_material matte(double r, double g, double b)
{
    rt_material m;
    rt_material_init(&m);
    m.ambient = rt_color_make(0.1 * r, 0.1 * g, 0.1 * b);
    m.diffuse = rt_color_make(0.7 * r, 0.7 * g, 0.7 * b);
    m.specular = rt_color_make(0.4, 0.4, 0.4);
    m.shininess = 50;
    return m;
}

/* A configured leaf for a boolean object (not added to the scene). */
static rt_object *leaf(rt_status (*create)(rt_object **), const rt_material *m, rt_mat4 ctm,
                       rt_status *st)
{
    rt_object *o = NULL;
    if (*st != RT_OK)
        return NULL;
    *st = create(&o);
    if (*st == RT_OK) *st = rt_object_set_material(o, m);
    if (*st == RT_OK) *st = rt_object_set_transform(o, &ctm);
    if (*st != RT_OK) {
        rt_object_destroy(o);
        return NULL;
    }
    return o;
}

static rt_status cylinder(rt_object **out) { return rt_object_create_tapered_cylinder(1, 0, out); }

/* a op b; on failure destroys both */
static rt_object *combine(rt_csg_op op, rt_object *a, rt_object *b, rt_status *st)
{
    rt_object *o = NULL;
    if (*st == RT_OK)
        *st = rt_object_create_csg(op, a, b, &o);
    if (*st != RT_OK) {
        rt_object_destroy(a);
        rt_object_destroy(b);
        return NULL;
    }
    return o;
}

static rt_status build(rt_scene *scene)
{
    const rt_vec3 X = {1, 0, 0}, Y = {0, 1, 0}, one = {1, 1, 1};
    rt_material floor_m = matte(0.8, 0.8, 0.8), red = matte(0.9, 0.25, 0.2),
                gold = matte(0.95, 0.8, 0.3), blue = matte(0.2, 0.45, 0.9),
                pink = matte(0.9, 0.3, 0.6), green = matte(0.2, 0.8, 0.3), mirror, glass;
    rt_light key = {{-6, 12, 9}, {1, 1, 1}};
    rt_light fill = {{8, 5, 6}, {0.3, 0.3, 0.35}};
    rt_object *o = NULL, *a, *b, *c;
    rt_status st = RT_OK;
    int i;

    rt_material_init(&mirror);
    mirror.ambient = rt_color_make(0.01, 0.01, 0.01);
    mirror.diffuse = rt_color_make(0.05, 0.05, 0.05);
    mirror.specular = rt_color_make(0.8, 0.8, 0.8);
    mirror.shininess = 200;
    mirror.reflectivity = rt_color_make(0.85, 0.85, 0.85);
    rt_material_init(&glass);
    glass.ambient = glass.diffuse = rt_color_make(0, 0, 0);
    glass.specular = rt_color_make(0.9, 0.9, 0.9);
    glass.shininess = 300;
    glass.transparency = rt_color_make(0.95, 0.95, 0.95);
    glass.ior = 1.5;
    glass.fresnel = 1;

    st = rt_object_create_plane(&o);
    if (st == RT_OK) {
        rt_mat4 m = example_place(rt_vec3_make(0, 0, 0), X, -90, one);
        st = example_add(scene, o, &floor_m, &m);
    }
    if (st == RT_OK) st = rt_object_create_sphere(&o);
    if (st == RT_OK) {
        rt_mat4 m = example_place(rt_vec3_make(-1.3, 1, -1.5), X, 0, one);
        st = example_add(scene, o, &mirror, &m);
    }
    if (st == RT_OK) st = rt_object_create_sphere(&o);
    if (st == RT_OK) {
        rt_mat4 m = example_place(rt_vec3_make(1.3, 0.9, 1.5), X, 0, rt_vec3_make(0.9, 0.9, 0.9));
        st = example_add(scene, o, &glass, &m);
    }
    /* sphere minus a cube taking out one octant */
    a = leaf(rt_object_create_sphere, &red, example_place(rt_vec3_make(0, 0, 0), X, 0, one), &st);
    b = leaf(rt_object_create_cube, &gold,
             example_place(rt_vec3_make(0.75, 0.75, 0.75), X, 0, rt_vec3_make(0.75, 0.75, 0.75)), &st);
    o = combine(RT_CSG_DIFFERENCE, a, b, &st);
    if (st == RT_OK) {
        rt_mat4 m = example_place(rt_vec3_make(-4.2, 1.1, 0.5), Y, -30, rt_vec3_make(1.1, 1.1, 1.1));
        st = example_add(scene, o, NULL, &m);
    }
    /* (cube ∩ sphere) minus three axis cylinders */
    a = leaf(rt_object_create_cube, &blue, example_place(rt_vec3_make(0, 0, 0), X, 0, one), &st);
    b = leaf(rt_object_create_sphere, &pink, example_place(rt_vec3_make(0, 0, 0), X, 0,
                                                           rt_vec3_make(1.35, 1.35, 1.35)), &st);
    o = combine(RT_CSG_INTERSECTION, a, b, &st);
    for (i = 0; i < 3; i++) {
        /* the generic cylinder runs z = 0..1: stretch to −2..2 and turn it */
        static const rt_vec3 axes[3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(0, 0, -2));
        rt_mat4 s = rt_mat4_scale(rt_vec3_make(0.55, 0.55, 4)), ts = rt_mat4_mul(&t, &s);
        rt_mat4 r = i < 2 ? rt_mat4_rotate(axes[i], 1.5707963267948966) : rt_mat4_identity();
        c = leaf(cylinder, &green, rt_mat4_mul(&r, &ts), &st);
        o = combine(RT_CSG_DIFFERENCE, o, c, &st);
    }
    if (st == RT_OK) {
        rt_mat4 t = rt_mat4_translate(rt_vec3_make(3.9, 1.45, -0.8));
        rt_mat4 ry = rt_mat4_rotate(Y, -0.61), rx = rt_mat4_rotate(X, 0.44);
        rt_mat4 tr = rt_mat4_mul(&t, &ry), m = rt_mat4_mul(&tr, &rx);
        st = example_add(scene, o, NULL, &m);
    }
    if (st == RT_OK) st = rt_scene_add_light(scene, &key);
    if (st == RT_OK) st = rt_scene_add_light(scene, &fill);
    if (st == RT_OK) st = rt_scene_set_ambient(scene, rt_color_make(1, 1, 1));
    if (st == RT_OK) st = rt_scene_set_background(scene, rt_color_make(0.3, 0.45, 0.7));
    if (st == RT_OK) st = rt_scene_set_trace_limits(scene, 8, 1.0 / 255);
    if (st == RT_OK) st = rt_scene_commit(scene);
    return st;
}

int main(int argc, char **argv)
{
    example_options o = {960, 540, 1, "optics_csg.png"};
    return example_main(argc, argv, "optics_csg", o, build, rt_vec3_make(0, 3.5, 10), rt_vec3_make(0, 1, 0), 42);
}
