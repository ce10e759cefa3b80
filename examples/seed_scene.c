/*
 * seed_scene.c — the lecture's scene: a floor, copper, brass and
 * polished-silver spheres (McReynolds–Blythe materials), two coloured point
 * lights, shadows.  Writes a PNG (or PPM/PFM, by the output's extension).
 *
 *   seed_scene [-W width] [-H height] [-b block_size] [-o out.png]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <rt/rt.h>
#include <rt/image.h>

static void usage(FILE *f)
{
    fprintf(f, "usage: seed_scene [-W width] [-H height] [-b block_size] [-o out.png|.ppm|.pfm]\n"
               "defaults: -W 960 -H 540 -b 1 -o seed_scene.png\n");
}

static int parse_int(const char *s, int *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || v < 1 || v > 100000)
        return 0;
    *out = (int)v;
    return 1;
}

/* Adds `obj` with material `m` and transform `ctm` to the scene; on any
 * error the object is destroyed and the status returned. */
static rt_status add(rt_scene *scene, rt_object *obj, const rt_material *m, const rt_mat4 *ctm)
{
    rt_status st = rt_object_set_material(obj, m);
    if (st == RT_OK)
        st = rt_object_set_transform(obj, ctm);
    if (st == RT_OK)
        st = rt_scene_add_object(scene, obj);
    if (st != RT_OK)
        rt_object_destroy(obj);
    return st;
}

static rt_status add_sphere(rt_scene *scene, const char *material, double x, double y, double z)
{
    rt_object *ball;
    rt_material m;
    rt_mat4 ctm = rt_mat4_translate(rt_vec3_make(x, y, z));
    rt_status st = rt_material_lookup(material, &m);
    if (st == RT_OK)
        st = rt_object_create_sphere(&ball);
    if (st == RT_OK)
        st = add(scene, ball, &m, &ctm);
    return st;
}

static rt_status build(rt_scene *scene)
{
    rt_object *floor;
    rt_material grey;
    rt_light warm = {{-10, 15, 10}, {1.00, 0.85, 0.70}};
    rt_light cool = {{12, 10, 6}, {0.40, 0.55, 1.00}};
    /* the generic plane z = 0, turned so that its normal is +y */
    rt_mat4 floor_ctm = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -1.5707963267948966);
    rt_status st;

    rt_material_init(&grey);
    grey.ambient = rt_color_make(0.06, 0.06, 0.06);
    grey.diffuse = rt_color_make(0.42, 0.42, 0.42);
    st = rt_object_create_plane(&floor);
    if (st == RT_OK) st = add(scene, floor, &grey, &floor_ctm);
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
    int width = 960, height = 540, block = 1, i;
    const char *out = "seed_scene.png";
    rt_scene *scene = NULL;
    rt_camera cam;
    rt_render_options opts;
    float *rgb;
    rt_status st;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int ok = i + 1 < argc;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) { usage(stdout); return 0; }
        else if (ok && strcmp(a, "-W") == 0) ok = parse_int(argv[++i], &width);
        else if (ok && strcmp(a, "-H") == 0) ok = parse_int(argv[++i], &height);
        else if (ok && strcmp(a, "-b") == 0) ok = parse_int(argv[++i], &block);
        else if (ok && strcmp(a, "-o") == 0) out = argv[++i];
        else ok = 0;
        if (!ok) { usage(stderr); return 2; }
    }

    rgb = malloc(sizeof(float) * 3 * (size_t)width * (size_t)height);
    if (rgb == NULL) { fprintf(stderr, "seed_scene: out of memory\n"); return 1; }
    st = rt_scene_create(&scene);
    if (st == RT_OK) st = build(scene);
    if (st == RT_OK)
        st = rt_camera_look_at(&cam, rt_vec3_make(0, 4, 12), rt_vec3_make(0, 1, 0),
                               rt_vec3_make(0, 1, 0), 35, (double)width / height);
    if (st == RT_OK) {
        rt_render_options_init(&opts, width, height);
        opts.block_size = block;
        st = rt_render(scene, &cam, &opts, rgb);
    }
    if (st == RT_OK) {
        st = rt_image_write(out, rgb, width, height, RT_TRANSFER_SRGB);
        if (st == RT_OK)
            printf("wrote %s (%dx%d, block %d)\n", out, width, height, block);
    }
    if (st != RT_OK)
        fprintf(stderr, "seed_scene: %s%s\n", rt_status_string(st),
                st == RT_ERR_UNSUPPORTED ? " (PNG needs libpng: apt-get install libpng-dev, or use -o out.ppm)" : "");
    rt_scene_destroy(scene);
    free(rgb);
    return st == RT_OK ? 0 : 1;
}
