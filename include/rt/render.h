/*
 * rt/render.h — rendering an image (or a part of one) into a float buffer.
 */
#ifndef RT_RENDER_H
#define RT_RENDER_H

#include "rt/camera.h"
#include "rt/shade.h"

#ifdef __cplusplus
extern "C" {
#endif

#include <stdint.h>

/* Passed to a progress callback. */
typedef struct rt_progress_args {
    double fraction;       /* 0..1, of the region's pixels finished          */
    void *user;            /* rt_render_options.progress_user                */
} rt_progress_args;

/* Called from the caller's thread only: after its first finished tile, then
 * at most every RT_PROGRESS_INTERVAL_MS milliseconds, and once at the end
 * with fraction 1 (unless cancelled or failed); returning
 * nonzero asks the render to stop (it then returns RT_ERR_CANCELLED after
 * the tiles in flight finish).  Must not call back into rt_render. */
typedef int (*rt_progress_fn)(const rt_progress_args *args);
#define RT_PROGRESS_INTERVAL_MS 100


/*
 * What to render.  Initialise with rt_render_options_init() so that fields
 * added later get their defaults.
 *
 * block_size: one ray per block_size × block_size block of pixels, through
 * the block's centre, and the whole block filled with its colour (the
 * textbook's fast preview; 1 = one ray per pixel).  Blocks are aligned to
 * the image's top-left corner; blocks at the right and bottom edges are cut.
 *
 * The region [x0, x1) × [y0, y1) selects the pixels to write, so callers can
 * split an image into rows or tiles (and render them from several threads).
 * Blocks stay aligned to the whole image, so any split gives exactly the
 * same pixels as one call for the whole image.
 */
typedef struct rt_render_options {
    int width, height;     /* image size in pixels, >= 1                    */
    int block_size;        /* >= 1, at most max(width, height)               */
    int x0, y0, x1, y1;    /* region; default the whole image               */
    int threads;           /* 1 (default): the caller's thread only; 0: one
                              per core; n: n threads (POSIX threads).  The
                              image is the same, bit for bit, for any n.  */
    int tile_size;         /* pixels per tile side handed to a thread (rounded
                              up to whole blocks), default 32              */
    rt_progress_fn progress; /* optional, NULL by default                   */
    void *progress_user;
    rt_render_stats *stats;  /* optional: counters added into *stats        */
    int region_only;       /* 0 (default): rgb is the whole width × height
                              image; 1: rgb holds just the region, rows of
                              x1 − x0 pixels from (x0, y0), so a caller can
                              render a large image in bands through a small
                              buffer (the pixels are the same either way) */
} rt_render_options;

/* Defaults: block_size 1, the whole width × height image, one thread,
 * tiles of 32, no progress callback, no stats, a whole-image buffer. */
RT_API void rt_render_options_init(rt_render_options *opts, int width, int height);

/*
 * Renders the region of the image into `rgb`, a caller-owned buffer of
 * width * height * 3 floats laid out rgb[(y * width + x) * 3 + c], row 0 at
 * the top (with region_only: (x1 − x0) * (y1 − y0) * 3 floats laid out
 * rgb[((y − y0) * (x1 − x0) + x − x0) * 3 + c]); pixels outside the region
 * are not touched.  The colours are
 * linear and not clamped.
 * Errors (buffer untouched): RT_ERR_INVALID_ARGUMENT (NULL; width, height
 * < 1; block_size < 1 or larger than the image; a region outside the image
 * or empty; threads < 0 or > RT_MAX_THREADS; tile_size < 1),
 * RT_ERR_IMAGE_TOO_LARGE (width * height > RT_MAX_PIXELS),
 * RT_ERR_SCENE_NOT_COMMITTED.  Errors during the render: RT_ERR_CANCELLED
 * (the progress callback asked to stop: finished tiles are in the buffer,
 * the others untouched), RT_ERR_OUT_OF_MEMORY.
 * Stack: neighbouring camera rays are traced and shaded together in
 * packets of up to 8 × 8 blocks, which takes about 60 KiB of each rendering
 * thread's stack (measured: 1000 glass and mirror spheres with two lights
 * render at depth 1 and at depth 10 in a 64 KiB stack, not in 60 KiB);
 * deeper ray trees need a few KiB more per level; threads the render starts
 * get the system's default.
 */
RT_API rt_status rt_render(const rt_scene *scene, const rt_camera *cam,
                           const rt_render_options *opts, float *rgb);

#ifdef __cplusplus
}
#endif
#endif /* RT_RENDER_H */
