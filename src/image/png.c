/*
 * src/image/png.c — PNG through libpng (when built with RT_HAVE_PNG=1).
 *
 * Writing: 8-bit RGB, not interlaced.  The colour space is recorded: an
 * sRGB chunk for RT_TRANSFER_SRGB, a gAMA chunk of 1.0 for
 * RT_TRANSFER_LINEAR (so viewers do not take linear bytes for sRGB).
 *
 * Reading: any PNG libpng decodes, converted with libpng transforms to
 * 8-bit RGB: palette expanded, grey replicated, 16-bit scaled to 8, alpha
 * (or tRNS) dropped without compositing.  Colour-space chunks are ignored.
 *
 * libpng reports errors by longjmp; the error handler below jumps back
 * silently (the default one prints to stderr) and warnings are discarded.
 * Every setjmp lives in a function (write_body/read_body) whose locals
 * are not needed after the jump; what must survive it (the buffers to free)
 * is owned by the caller's frame.
 */
#include <stdio.h>
#include <stdlib.h>

#include "rt/alloc.h"
#include "rt/image.h"
#include "image_internal.h"

#if RT_HAVE_PNG
#include <setjmp.h>
#include <png.h>
#include <zlib.h>           /* Z_RLE: libpng-dev depends on zlib1g-dev */

#ifndef PNG_UINT_31_MAX
#  define PNG_UINT_31_MAX ((png_uint_32)0x7fffffffL)
#endif

static void error_fn(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void warning_fn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* zlib's speed/size knob (1 fastest … 9 smallest), see write_body */
#define RT_PNG_ZLIB_LEVEL 1
#define RT_PNG_ZLIB_STRATEGY Z_RLE

static void raise_limits(png_structp png)
{
#ifdef PNG_SET_USER_LIMITS_SUPPORTED
    /* libpng's default (1000000 x 1000000) also binds the writer; our own
     * limit is RT_MAX_PIXELS, checked separately. */
    png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
#else
    (void)png;
#endif
}

static rt_status write_body(png_structp png, png_infop info, FILE *fp,
                            const rt__image_source *src, int width, int height,
                            unsigned char *row)
{
    int y;

    if (setjmp(png_jmpbuf(png)))
        return RT_ERR_IO;
    png_init_io(png, fp);
    raise_limits(png);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    /* Rendered frames: the Sub filter, zlib level 1 with run-length
     * matching only (Z_RLE).  A 1920x1080 seed_scene frame: 0.041 s, 395 kB;
     * level 3 with full matching: 0.053 s, 403 kB; libpng's default
     * (adaptive filters, level 6): 0.132 s, 314 kB.  spheres_10000: 0.059 s,
     * 1.23 MB against 0.072 s, 1.05 MB.  The encoder is serial after the
     * render, so its time counts whole. */
    png_set_compression_level(png, RT_PNG_ZLIB_LEVEL);
    png_set_compression_strategy(png, RT_PNG_ZLIB_STRATEGY);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    if (src->transfer == RT_TRANSFER_SRGB)
        png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    else
        png_set_gAMA_fixed(png, info, (png_fixed_point)100000);
    png_write_info(png, info);
    for (y = 0; y < height; ++y)
        png_write_row(png, rt__image_source_row(src, y, width, row));
    png_write_end(png, NULL);
    return RT_OK;
}
#endif /* RT_HAVE_PNG */

int rt_image_png_supported(void)
{
    return RT_HAVE_PNG ? 1 : 0;
}

rt_status rt_image_write_png(const char *path, const float *rgb, int width,
                             int height, rt_transfer transfer)
{
    rt__image_source src;
    rt_status st = rt__image_source_init(&src, path, rgb, NULL, width, height, transfer);
    return st != RT_OK ? st : rt__image_write_png_source(path, &src, width, height);
}

rt_status rt__image_write_png_source(const char *path, const rt__image_source *src, int width,
                                     int height)
{
#if RT_HAVE_PNG
    rt_status st;
    unsigned char *row;
    png_structp png;
    png_infop info;
    FILE *fp;

    row = rt_malloc((size_t)width * 3u);
    if (row == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, error_fn,
                                  warning_fn);
    if (png == NULL) {
        rt_free(row);
        return RT_ERR_OUT_OF_MEMORY;
    }
    info = png_create_info_struct(png);
    if (info == NULL) {
        png_destroy_write_struct(&png, NULL);
        rt_free(row);
        return RT_ERR_OUT_OF_MEMORY;
    }
    fp = rt__image_open_write(path);
    if (fp == NULL) {
        png_destroy_write_struct(&png, &info);
        rt_free(row);
        return RT_ERR_IO;
    }
    st = write_body(png, info, fp, src, width, height, row);
    png_destroy_write_struct(&png, &info);
    rt_free(row);
    return rt__image_close_write(fp, path, st);
#else
    (void)path; (void)src; (void)width; (void)height;
    return RT_ERR_UNSUPPORTED;
#endif
}

#if RT_HAVE_PNG
/* What read_body allocates; lives in the caller so it survives a longjmp. */
struct read_buffers {
    unsigned char *bytes;
    float *out;
};

static rt_status read_body(png_structp png, png_infop info, FILE *fp,
                           struct read_buffers *buf, int *width, int *height)
{
    png_uint_32 w, h, y;
    int depth, color, passes, pass;
    size_t row_len, n, i;
    rt_status st;

    if (setjmp(png_jmpbuf(png)))
        return RT_ERR_IO;
    png_init_io(png, fp);
    png_set_sig_bytes(png, 8);
    raise_limits(png);
    png_read_info(png, info);
    w = png_get_image_width(png, info);
    h = png_get_image_height(png, info);
    depth = png_get_bit_depth(png, info);
    color = png_get_color_type(png, info);
    st = rt__image_check_header_size((long)w, (long)h);
    if (st != RT_OK)
        return st;

    if (color == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (depth == 16) {
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
        png_set_scale_16(png);
#else
        png_set_strip_16(png);
#endif
    }
    if ((color & PNG_COLOR_MASK_ALPHA) ||
        png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_strip_alpha(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);

    row_len = (size_t)w * 3u;
    if (png_get_bit_depth(png, info) != 8 || png_get_channels(png, info) != 3 ||
        png_get_rowbytes(png, info) != row_len)
        return RT_ERR_IO;
    n = row_len * (size_t)h;
    buf->bytes = rt_malloc(n);
    if (buf->bytes == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    /* Every pass visits every row; the buffer keeps earlier passes. */
    for (pass = 0; pass < passes; ++pass)
        for (y = 0; y < h; ++y)
            png_read_row(png, buf->bytes + (size_t)y * row_len, NULL);
    png_read_end(png, NULL);

    buf->out = (float *)malloc(n * sizeof *buf->out);
    if (buf->out == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    for (i = 0; i < n; ++i)
        buf->out[i] = (float)buf->bytes[i] / 255.0f;
    *width = (int)w;
    *height = (int)h;
    return RT_OK;
}
#endif /* RT_HAVE_PNG */

rt_status rt__image_read_png(FILE *fp, float **rgb_out, int *width,
                             int *height)
{
#if RT_HAVE_PNG
    static const unsigned char tail[6] = {'N', 'G', '\r', '\n', 0x1a, '\n'};
    unsigned char sig[6];
    struct read_buffers buf;
    png_structp png;
    png_infop info;
    rt_status st;
    int w = 0, h = 0;
    size_t i;

    /* The caller consumed the first two bytes of the signature, "\x89P". */
    if (fread(sig, 1, sizeof sig, fp) != sizeof sig)
        return RT_ERR_IO;
    for (i = 0; i < sizeof sig; ++i)
        if (sig[i] != tail[i])
            return RT_ERR_IO;

    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, error_fn,
                                 warning_fn);
    if (png == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    info = png_create_info_struct(png);
    if (info == NULL) {
        png_destroy_read_struct(&png, NULL, NULL);
        return RT_ERR_OUT_OF_MEMORY;
    }
    buf.bytes = NULL;
    buf.out = NULL;
    st = read_body(png, info, fp, &buf, &w, &h);
    png_destroy_read_struct(&png, &info, NULL);
    rt_free(buf.bytes);
    if (st != RT_OK) {
        free(buf.out);
        return st;
    }
    *rgb_out = buf.out;
    *width = w;
    *height = h;
    return RT_OK;
#else
    (void)fp;
    (void)rgb_out;
    (void)width;
    (void)height;
    return RT_ERR_UNSUPPORTED;
#endif
}
