/*
 * src/image/ppm.c — binary PPM (P6): writer (8-bit, maxval 255) and reader
 * (maxval 1..65535, '#' comments in the header).
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "rt/alloc.h"
#include "rt/image.h"
#include "image_internal.h"

rt_status rt_image_write_ppm(const char *path, const float *rgb, int width,
                             int height, rt_transfer transfer)
{
    rt__image_source src;
    rt_status st = rt__image_source_init(&src, path, rgb, NULL, width, height, transfer);
    return st != RT_OK ? st : rt__image_write_ppm_source(path, &src, width, height);
}

rt_status rt__image_write_ppm_source(const char *path, const rt__image_source *src, int width,
                                     int height)
{
    unsigned char *row;
    size_t row_len = (size_t)width * 3u;
    FILE *fp;
    rt_status st = RT_OK;
    int y;

    row = rt_malloc(row_len);
    if (row == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    fp = rt__image_open_write(path);
    if (fp == NULL) {
        rt_free(row);
        return RT_ERR_IO;
    }
    if (fprintf(fp, "P6\n%d %d\n255\n", width, height) < 0)
        st = RT_ERR_IO;
    for (y = 0; st == RT_OK && y < height; ++y)
        if (fwrite(rt__image_source_row(src, y, width, row), 1, row_len, fp) != row_len)
            st = RT_ERR_IO;
    rt_free(row);
    return rt__image_close_write(fp, path, st);
}

/* Reads a header number that must be followed by whitespace or a comment. */
static int read_field(FILE *fp, long max, long *value)
{
    int c = rt__image_skip_space(fp, getc(fp), 1);

    if (!rt__image_read_uint(fp, c, max, value, &c))
        return 0;
    /* Put the delimiter back so the next field sees it. */
    return (rt__image_is_space(c) || c == '#') && ungetc(c, fp) != EOF;
}

rt_status rt__image_read_ppm(FILE *fp, float **rgb_out, int *width,
                             int *height)
{
    long w, h, maxval;
    size_t row_len, bps, count, i;
    unsigned char *row;
    float *out;
    rt_status st;
    int c, y;

    /* "P6" was consumed by the caller; a delimiter must follow it. */
    c = getc(fp);
    if (!(rt__image_is_space(c) || c == '#') || ungetc(c, fp) == EOF)
        return RT_ERR_IO;
    if (!read_field(fp, INT_MAX, &w) || !read_field(fp, INT_MAX, &h))
        return RT_ERR_IO;
    /* maxval is followed by exactly one whitespace character, then the
     * raster. */
    c = rt__image_skip_space(fp, getc(fp), 1);
    if (!rt__image_read_uint(fp, c, 65535L, &maxval, &c) || maxval < 1 ||
        !rt__image_is_space(c))
        return RT_ERR_IO;
    st = rt__image_check_header_size(w, h);
    if (st != RT_OK)
        return st;

    bps = maxval < 256 ? 1u : 2u;
    count = (size_t)w * 3u;
    row_len = count * bps;
    if (!rt__image_has_bytes(fp, row_len * (size_t)h))
        return RT_ERR_IO;

    out = (float *)malloc(count * (size_t)h * sizeof *out);
    row = rt_malloc(row_len);
    if (out == NULL || row == NULL) {
        free(out);
        rt_free(row);
        return RT_ERR_OUT_OF_MEMORY;
    }
    for (y = 0; y < (int)h; ++y) {
        float *dst = out + (size_t)y * count;
        if (fread(row, 1, row_len, fp) != row_len)
            break;
        for (i = 0; i < count; ++i) {
            long s = bps == 1u ? (long)row[i]
                               : ((long)row[2 * i] << 8) | (long)row[2 * i + 1];
            if (s > maxval)
                break;
            dst[i] = (float)s / (float)maxval;
        }
        if (i != count)
            break;
    }
    rt_free(row);
    if (y != (int)h) {
        free(out);
        return RT_ERR_IO;
    }
    *rgb_out = out;
    *width = (int)w;
    *height = (int)h;
    return RT_OK;
}
