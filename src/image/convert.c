/*
 * src/image/convert.c — float to 8-bit conversion (sRGB or linear) and the
 * argument checks the writers share.
 */
#include <math.h>
#include <stddef.h>

#include "rt/image.h"
#include "image_internal.h"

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

/* A value of the rt_transfer type that is neither enumerator is treated as
 * the default, sRGB (rt_image_to_byte has no way to report it). */
unsigned char rt_image_to_byte(float v, rt_transfer transfer)
{
    double d;

    /* !(v > 0) also catches NaN. */
    if (!(v > 0.0f))
        return 0;
    if (v >= 1.0f)
        return 255;
    d = (double)v;
    if (transfer != RT_TRANSFER_LINEAR) {
        /* IEC 61966-2-1 encoding. */
        d = d <= 0.0031308 ? 12.92 * d : 1.055 * pow(d, 1.0 / 2.4) - 0.055;
    }
    d = floor(255.0 * d + 0.5);
    if (d <= 0.0)
        return 0;
    if (d >= 255.0)
        return 255;
    return (unsigned char)d;
}

rt_status rt_image_to_bytes(const float *rgb, int width, int height,
                            rt_transfer transfer, unsigned char *bytes)
{
    size_t i, n;
    rt_status st;

    if (bytes == NULL || !rt__image_transfer_valid(transfer))
        return RT_ERR_INVALID_ARGUMENT;
    st = rt__image_check_size(rgb, width, height);
    if (st != RT_OK)
        return st;
    n = (size_t)width * (size_t)height * 3u;
    for (i = 0; i < n; ++i)
        bytes[i] = rt_image_to_byte(rgb[i], transfer);
    return RT_OK;
}
