/* rt-render: the sampling loop (anti-aliasing, threads, progress). */
#ifndef RT_RENDER_TOOL_H
#define RT_RENDER_TOOL_H
#include <stddef.h>
#include "rt/rt.h"
#include "rt/image.h"

typedef struct tool_render {
    const rt_scene *scene;
    const rt_camera *cam;
    int width, height;
    int aa;              /* N: N x N stratified samples per pixel (1 = centre) */
    int adaptive;        /* refine with N x N only where neighbours differ    */
    double threshold;    /* adaptive: max channel difference                  */
    int block;           /* block size (aa == 1 only)                         */
    int threads;
    int progress;        /* draw a progress bar on stderr                     */
    float *rgb;          /* out: width * height * 3 (unused with `bytes`)     */
    unsigned char *bytes;/* out, instead of rgb (one ray per pixel or block
                            only): width * height * 3 bytes, rendered and
                            converted band by band on the tool's threads   */
    int band_rows;       /* with `bytes`: rows per band, whole blocks       */
    rt_transfer transfer;/* of `bytes`                                        */
    double gamma;        /* > 0 and not 1: floats raised to 1/gamma first     */
    /* results */
    unsigned long long primary_rays;
    rt_render_stats stats;   /* rays by kind, shape tests (zero it first)  */
    unsigned long long refined_pixels;
    rt_status status;
} tool_render;

/* rgb[0..n) raised to 1/gamma (clamped to [0, 1]) unless gamma is 0 or 1. */
void tool_apply_gamma(float *rgb, size_t n, double gamma);

/* Renders into r->rgb (and r->bytes); returns r->status. */
rt_status tool_render_run(tool_render *r);
#endif
