/* rt-render: the sampling loop (anti-aliasing, threads, progress). */
#ifndef RT_RENDER_TOOL_H
#define RT_RENDER_TOOL_H
#include "rt/rt.h"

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
    float *rgb;          /* out: width * height * 3                           */
    /* results */
    unsigned long long primary_rays;
    rt_render_stats stats;   /* rays by kind, shape tests (zero it first)  */
    unsigned long long refined_pixels;
    rt_status status;
} tool_render;

/* Renders into r->rgb; returns r->status. */
rt_status tool_render_run(tool_render *r);
#endif
