/*
 * bench/accuracy/plot.h — the speed-against-error scatter plot, drawn into a
 * float RGB buffer (own raster primitives and a small built-in bitmap font)
 * and written with rt_image_write_png.
 */
#ifndef ACC_PLOT_H
#define ACC_PLOT_H

#include "rt/common.h"

typedef struct acc_point {
    double ns;          /* x: median ns per call                         */
    double err;         /* y: max relative error of the matched roots    */
    int has_miss;       /* missed or false roots: drawn at y = 1, marked */
    int style;          /* enum acc_style: the colour                    */
    int marker;         /* shape: 0 circle, 1 square, 2 triangle, 3 inverted
                           triangle, 4 diamond, 5 cross, ...             */
    int label;          /* the number drawn next to the point            */
    char text[64];      /* the legend line                               */
} acc_point;

/* the colour of a style, sRGB-encoded components in [0,1] */
void acc_style_colour(int style, float rgb[3]);
/* the hex colour of a style, "#rrggbb", for the Markdown legend */
const char *acc_style_hex(int style);

/* draws the plot (width x height) and writes it as PNG to path */
rt_status acc_plot(const acc_point *pts, int n, const char *title,
                   const char *path, int width, int height);

#endif
