/* rt_render: one ray per block (the textbook's color_rect loop), into a
 * caller-owned float RGB buffer, for the whole image or a region of it. */
#include "rt/render.h"
#include "scene/scene.h"
#include "shading/shade.h"

void rt_render_options_init(rt_render_options *o, int width, int height)
{
    if (o == NULL)
        return;
    o->width = width;
    o->height = height;
    o->block_size = 1;
    o->x0 = 0;
    o->y0 = 0;
    o->x1 = width;
    o->y1 = height;
}

static rt_status check(const rt_scene *scene, const rt_camera *cam,
                       const rt_render_options *o, const float *rgb)
{
    if (scene == NULL || cam == NULL || o == NULL || rgb == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (o->width < 1 || o->height < 1)
        return RT_ERR_INVALID_ARGUMENT;
    if ((size_t)o->width > RT_MAX_PIXELS / (size_t)o->height)
        return RT_ERR_IMAGE_TOO_LARGE;
    if (o->block_size < 1 || (o->block_size > o->width && o->block_size > o->height))
        return RT_ERR_INVALID_ARGUMENT;
    if (o->x0 < 0 || o->y0 < 0 || o->x1 > o->width || o->y1 > o->height ||
        o->x0 >= o->x1 || o->y0 >= o->y1)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    return RT_OK;
}

rt_status rt_render(const rt_scene *scene, const rt_camera *cam,
                    const rt_render_options *o, float *rgb)
{
    rt_status st = check(scene, cam, o, rgb);
    int B, bx0, bx1, by0, by1, bx, by;
    rt__trace tr;
    if (st != RT_OK)
        return st;
    rt__trace_init(&tr);
    B = o->block_size;
    /* the blocks that overlap the region, counted on the whole image's grid */
    bx0 = o->x0 / B;
    by0 = o->y0 / B;
    bx1 = (o->x1 - 1) / B;
    by1 = (o->y1 - 1) / B;
    for (by = by0; by <= by1; by++) {
        int py0 = by * B, py1 = py0 + B;
        if (py0 < o->y0) py0 = o->y0;
        if (py1 > o->y1) py1 = o->y1;
        for (bx = bx0; bx <= bx1; bx++) {
            int px0 = bx * B, px1 = px0 + B, x, y;
            rt_ray ray = rt_camera_ray(cam, o->width, o->height,
                                       bx * B + 0.5 * B, by * B + 0.5 * B);
            rt_color c = rt__shade(scene, &ray, &tr);
            if (px0 < o->x0) px0 = o->x0;
            if (px1 > o->x1) px1 = o->x1;
            for (y = py0; y < py1; y++) {
                float *row = rgb + ((size_t)y * (size_t)o->width) * 3;
                for (x = px0; x < px1; x++) {
                    row[3 * x + 0] = (float)c.r;
                    row[3 * x + 1] = (float)c.g;
                    row[3 * x + 2] = (float)c.b;
                }
            }
        }
    }
    st = tr.status;
    rt__trace_release(&tr);
    return st;
}
