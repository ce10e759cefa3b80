/*
 * src/image/convert.c — float to 8-bit conversion (sRGB or linear) and the
 * argument checks the writers share.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "rt/image.h"
#include "image_internal.h"
#include "srgb_table.h"

int rt__image_transfer_valid(rt_transfer transfer)
{
    return transfer == RT_TRANSFER_SRGB || transfer == RT_TRANSFER_LINEAR;
}

rt_status rt__image_check_size(const void *p, int width, int height)
{
    if (p == NULL || width < 1 || height < 1)
        return RT_ERR_INVALID_ARGUMENT;
    /* width * height could overflow; divide instead. */
    if ((size_t)width > RT_MAX_PIXELS / (size_t)height)
        return RT_ERR_IMAGE_TOO_LARGE;
    return RT_OK;
}

/* The IEC 61966-2-1 encoding of v in (0, 1), rounded to the nearest of 255
 * levels: the definition the tables of srgb_table.h reproduce exactly. */
unsigned char rt__image_srgb_byte_reference(float v)
{
    double d;
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    d = (double)v;
    d = d <= 0.0031308 ? 12.92 * d : 1.055 * pow(d, 1.0 / 2.4) - 0.055;
    d = floor(255.0 * d + 0.5);
    if (d <= 0.0)
        return 0;
    if (d >= 255.0)
        return 255;
    return (unsigned char)d;
}

/* One sample (the body of rt_image_to_byte, inlined into the row loop: a
 * call per sample was most of the conversion's time). */
static unsigned char sample_to_byte(float v, rt_transfer transfer)
{
    /* !(v > 0) also catches NaN. */
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    if (transfer != RT_TRANSFER_LINEAR) {
        /* pow per sample was most of an image write: the byte is the count
         * of thresholds at or below v, started from v's bucket, which holds
         * at most one threshold (the generator checks it) */
        uint32_t u;
        unsigned b;
        memcpy(&u, &v, sizeof u);
        if (u < RT_SRGB_BUCKET_FIRST)
            return 0;                   /* below the first threshold */
        b = rt__srgb_bucket[(u - RT_SRGB_BUCKET_FIRST) >> RT_SRGB_BUCKET_SHIFT];
        b += v >= rt__srgb_threshold[b + 1];
        return (unsigned char)b;
    }
    /* v is in (0, 1) here, so the sum is positive and truncation is floor
     * (floor() itself is a libm call per sample without SSE4.1) */
    return (unsigned char)(int)(255.0 * (double)v + 0.5);
}

/* A value of the rt_transfer type that is neither enumerator is treated as
 * the default, sRGB (rt_image_to_byte has no way to report it). */
unsigned char rt_image_to_byte(float v, rt_transfer transfer)
{
    return sample_to_byte(v, transfer);
}

void rt__image_samples_to_bytes(const float *src, size_t n, rt_transfer transfer,
                                unsigned char *dst)
{
    size_t i;
    for (i = 0; i < n; ++i)
        dst[i] = sample_to_byte(src[i], transfer);
}

rt_status rt_image_to_bytes(const float *rgb, int width, int height,
                            rt_transfer transfer, unsigned char *bytes)
{
    size_t n;
    rt_status st;

    if (bytes == NULL || !rt__image_transfer_valid(transfer))
        return RT_ERR_INVALID_ARGUMENT;
    st = rt__image_check_size(rgb, width, height);
    if (st != RT_OK)
        return st;
    n = (size_t)width * (size_t)height * 3u;
    rt__image_samples_to_bytes(rgb, n, transfer, bytes);
    return RT_OK;
}

const unsigned char *rt__image_source_row(const rt__image_source *src, int y, int width,
                                          unsigned char *row)
{
    size_t row_len = (size_t)width * 3u;
    if (src->bytes != NULL)
        return src->bytes + (size_t)y * row_len;
    rt__image_samples_to_bytes(src->rgb + (size_t)y * row_len, row_len, src->transfer, row);
    return row;
}

rt_status rt__image_source_init(rt__image_source *src, const char *path, const float *rgb,
                                const unsigned char *bytes, int width, int height,
                                rt_transfer transfer)
{
    if (path == NULL || !rt__image_transfer_valid(transfer))
        return RT_ERR_INVALID_ARGUMENT;
    src->rgb = rgb;
    src->bytes = bytes;
    src->transfer = transfer;
    return rt__image_check_size(rgb != NULL ? (const void *)rgb : (const void *)bytes, width,
                                height);
}
