/*
 * example_util.h — the little the example programs share: command-line
 * options and "configure an object, then hand it to its owner".
 * Not part of the library.
 */
#ifndef RT_EXAMPLE_UTIL_H
#define RT_EXAMPLE_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <rt/rt.h>
#include <rt/image.h>

typedef struct example_options {
    int width, height, block;
    const char *out;
} example_options;

/* -W width -H height -b block_size -o out.{png,ppm,pfm}; returns 0 to go
 * on, or the exit code (0 after --help, 2 on a bad command line). */
static int example_parse(int argc, char **argv, const char *name, example_options *o)
{
    int i;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int ok = i + 1 < argc;
        int *target = NULL;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            printf("usage: %s [-W width] [-H height] [-b block_size] [-o out.png|.ppm|.pfm]\n"
                   "defaults: -W %d -H %d -b %d -o %s\n", name, o->width, o->height, o->block, o->out);
            return -1;
        }
        if (ok && strcmp(a, "-W") == 0) target = &o->width;
        else if (ok && strcmp(a, "-H") == 0) target = &o->height;
        else if (ok && strcmp(a, "-b") == 0) target = &o->block;
        else if (ok && strcmp(a, "-o") == 0) { o->out = argv[++i]; continue; }
        if (target != NULL) {
            char *end;
            long v = strtol(argv[++i], &end, 10);
            if (*argv[i] != '\0' && *end == '\0' && v >= 1 && v <= 100000) {
                *target = (int)v;
                continue;
            }
        }
        fprintf(stderr, "%s: bad argument '%s' (try --help)\n", name, a);
        return 2;
    }
    return 0;
}

/* Gives `obj` a material and a transform and adds it to the scene; on any
 * error the object is destroyed and the status returned. */
static rt_status example_add(rt_scene *scene, rt_object *obj, const rt_material *m,
                             const rt_mat4 *ctm)
{
    rt_status st = m ? rt_object_set_material(obj, m) : RT_OK;
    if (st == RT_OK && ctm)
        st = rt_object_set_transform(obj, ctm);
    if (st == RT_OK)
        st = rt_scene_add_object(scene, obj);
    if (st != RT_OK)
        rt_object_destroy(obj);
    return st;
}

/* translate(t) · rotate(axis, degrees) · scale(s) */
static rt_mat4 example_place(rt_vec3 t, rt_vec3 axis, double degrees, rt_vec3 s)
{
    rt_mat4 T = rt_mat4_translate(t), R = rt_mat4_identity(), S = rt_mat4_scale(s), TR;
    if (degrees != 0)
        R = rt_mat4_rotate(axis, degrees * 3.14159265358979323846 / 180);
    TR = rt_mat4_mul(&T, &R);
    return rt_mat4_mul(&TR, &S);
}

/* Renders the committed scene from `eye` toward `look` (y up) and writes
 * the image; prints what it wrote or why it failed. Returns the exit code. */
static int example_render(const char *name, const rt_scene *scene, const example_options *o,
                          rt_vec3 eye, rt_vec3 look, double view_angle)
{
    rt_camera cam;
    rt_render_options opts;
    float *rgb = malloc(sizeof(float) * 3 * (size_t)o->width * (size_t)o->height);
    rt_status st = rgb ? RT_OK : RT_ERR_OUT_OF_MEMORY;
    if (st == RT_OK)
        st = rt_camera_look_at(&cam, eye, look, rt_vec3_make(0, 1, 0), view_angle,
                               (double)o->width / o->height);
    if (st == RT_OK) {
        rt_render_options_init(&opts, o->width, o->height);
        opts.block_size = o->block;
        st = rt_render(scene, &cam, &opts, rgb);
    }
    if (st == RT_OK)
        st = rt_image_write(o->out, rgb, o->width, o->height, RT_TRANSFER_SRGB);
    free(rgb);
    if (st != RT_OK) {
        fprintf(stderr, "%s: %s%s\n", name, rt_status_string(st),
                st == RT_ERR_UNSUPPORTED ? " (PNG needs libpng: apt-get install libpng-dev, or use -o out.ppm)" : "");
        return 1;
    }
    printf("wrote %s (%dx%d, block %d)\n", o->out, o->width, o->height, o->block);
    return 0;
}
/* The whole of an example's main(): options, the scene from `build`
 * (which adds the lights and objects and commits), the render, the file.
 * `eye`, `look`, `view_angle` place the camera. */
static int example_main(int argc, char **argv, const char *name, example_options o,
                        rt_status (*build)(rt_scene *), rt_vec3 eye, rt_vec3 look,
                        double view_angle)
{
    rt_scene *scene = NULL;
    rt_status st;
    int rc = example_parse(argc, argv, name, &o);
    if (rc != 0)
        return rc < 0 ? 0 : rc;
    st = rt_scene_create(&scene);
    if (st == RT_OK)
        st = build(scene);
    if (st != RT_OK) {
        fprintf(stderr, "%s: %s\n", name, rt_status_string(st));
        rt_scene_destroy(scene);
        return 1;
    }
    rc = example_render(name, scene, &o, eye, look, view_angle);
    rt_scene_destroy(scene);
    return rc;
}
#endif
