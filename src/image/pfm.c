/*
 * src/image/pfm.c — Portable Float Map: writer ("PF", little-endian, bottom
 * row first) and reader ("PF" colour or "Pf" grey, either byte order).
 *
 * Floats are moved as 32-bit patterns with explicit byte order, so the file
 * is the same on every host and the values round-trip bit for bit.
 */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rt/alloc.h"
#include "rt/image.h"
#include "image_internal.h"

/* The format is IEEE binary32; refuse to build where float is not 4 bytes. */
typedef char rt__image_float_is_32_bits[sizeof(float) == 4 ? 1 : -1];

static void put_le32(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    p[0] = (unsigned char)(u & 0xffu);
    p[1] = (unsigned char)((u >> 8) & 0xffu);
    p[2] = (unsigned char)((u >> 16) & 0xffu);
    p[3] = (unsigned char)((u >> 24) & 0xffu);
}

static float get32(const unsigned char *p, int little_endian)
{
    uint32_t u;
    float f;
    if (little_endian)
        u = (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
            ((uint32_t)p[3] << 24);
    else
        u = (uint32_t)p[3] | ((uint32_t)p[2] << 8) | ((uint32_t)p[1] << 16) |
            ((uint32_t)p[0] << 24);
    memcpy(&f, &u, sizeof f);
    return f;
}

rt_status rt_image_write_pfm(const char *path, const float *rgb, int width,
                             int height)
{
    unsigned char *row;
    size_t count, i;
    FILE *fp;
    rt_status st;
    int y;

    if (path == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    st = rt__image_check_size(rgb, width, height);
    if (st != RT_OK)
        return st;

    count = (size_t)width * 3u;
    row = rt_malloc(count * 4u);
    if (row == NULL)
        return RT_ERR_OUT_OF_MEMORY;
    fp = rt__image_open_write(path);
    if (fp == NULL) {
        rt_free(row);
        return RT_ERR_IO;
    }

    /* A negative scale means little-endian; its magnitude is 1. */
    if (fprintf(fp, "PF\n%d %d\n-1.0\n", width, height) < 0)
        st = RT_ERR_IO;
    for (y = height - 1; st == RT_OK && y >= 0; --y) {
        const float *src = rgb + (size_t)y * count;
        for (i = 0; i < count; ++i)
            put_le32(row + 4 * i, src[i]);
        if (fwrite(row, 1, count * 4u, fp) != count * 4u)
            st = RT_ERR_IO;
    }
    rt_free(row);
    return rt__image_close_write(fp, path, st);
}

/* Reads a header number that must be followed by whitespace. */
static int read_field(FILE *fp, long *value)
{
    int c = rt__image_skip_space(fp, getc(fp), 0);

    if (!rt__image_read_uint(fp, c, INT_MAX, value, &c))
        return 0;
    return rt__image_is_space(c) && ungetc(c, fp) != EOF;
}

/* Reads the scale token and the single whitespace character after it.
 * Only its sign matters: negative is little-endian, positive big-endian.
 * The syntax is checked by hand ([+-]digits[.digits][(e|E)[+-]digits]) so
 * the result does not depend on the C locale; a zero scale is malformed.
 * Returns 1 on success. */
static int read_scale(FILE *fp, int *little_endian)
{
    int c = rt__image_skip_space(fp, getc(fp), 0);
    int negative = 0, digits = 0, nonzero = 0;

    if (c == '+' || c == '-') {
        negative = c == '-';
        c = getc(fp);
    }
    while (c >= '0' && c <= '9') {
        ++digits;
        nonzero |= c != '0';
        c = getc(fp);
    }
    if (c == '.') {
        c = getc(fp);
        while (c >= '0' && c <= '9') {
            ++digits;
            nonzero |= c != '0';
            c = getc(fp);
        }
    }
    if (digits == 0 || !nonzero)
        return 0;
    if (c == 'e' || c == 'E') {
        int exp_digits = 0;
        c = getc(fp);
        if (c == '+' || c == '-')
            c = getc(fp);
        while (c >= '0' && c <= '9') {
            ++exp_digits;
            c = getc(fp);
        }
        if (exp_digits == 0)
            return 0;
    }
    if (!rt__image_is_space(c))
        return 0;
    *little_endian = negative;
    return 1;
}

rt_status rt__image_read_pfm(FILE *fp, int channels, float **rgb_out,
                             int *width, int *height)
{
    long w, h;
    size_t row_len, i;
    unsigned char *row;
    float *out;
    rt_status st;
    int c, y, little_endian = 1;

    if (channels != 1 && channels != 3)
        return RT_ERR_IO;
    /* "PF"/"Pf" was consumed by the caller; whitespace must follow it. */
    c = getc(fp);
    if (!rt__image_is_space(c) || ungetc(c, fp) == EOF)
        return RT_ERR_IO;
    if (!read_field(fp, &w) || !read_field(fp, &h) ||
        !read_scale(fp, &little_endian))
        return RT_ERR_IO;
    st = rt__image_check_header_size(w, h);
    if (st != RT_OK)
        return st;

    row_len = (size_t)w * (size_t)channels * 4u;
    if (!rt__image_has_bytes(fp, row_len * (size_t)h))
        return RT_ERR_IO;
    out = (float *)malloc((size_t)w * (size_t)h * 3u * sizeof *out);
    row = rt_malloc(row_len);
    if (out == NULL || row == NULL) {
        free(out);
        rt_free(row);
        return RT_ERR_OUT_OF_MEMORY;
    }
    /* The file stores the bottom row first. */
    for (y = (int)h - 1; y >= 0; --y) {
        float *dst = out + (size_t)y * (size_t)w * 3u;
        if (fread(row, 1, row_len, fp) != row_len)
            break;
        if (channels == 3) {
            for (i = 0; i < (size_t)w * 3u; ++i)
                dst[i] = get32(row + 4 * i, little_endian);
        } else {
            for (i = 0; i < (size_t)w; ++i) {
                float g = get32(row + 4 * i, little_endian);
                dst[3 * i] = dst[3 * i + 1] = dst[3 * i + 2] = g;
            }
        }
    }
    rt_free(row);
    if (y >= 0) {
        free(out);
        return RT_ERR_IO;
    }
    *rgb_out = out;
    *width = (int)w;
    *height = (int)h;
    return RT_OK;
}
