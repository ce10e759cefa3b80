/*
 * src/image/read.c — rt_image_read: recognises the format by its magic
 * number (not the file name) and hands over to the reader.
 */
#include <stdio.h>

#include "rt/image.h"
#include "image_internal.h"

rt_status rt_image_read(const char *path, float **rgb_out, int *width,
                        int *height)
{
    FILE *fp;
    rt_status st;
    int c0, c1;

    if (path == NULL || rgb_out == NULL || width == NULL || height == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    fp = fopen(path, "rb");
    if (fp == NULL)
        return RT_ERR_IO;
    c0 = getc(fp);
    c1 = getc(fp);
    if (c0 == 'P' && c1 == '6')
        st = rt__image_read_ppm(fp, rgb_out, width, height);
    else if (c0 == 'P' && c1 == 'F')
        st = rt__image_read_pfm(fp, 3, rgb_out, width, height);
    else if (c0 == 'P' && c1 == 'f')
        st = rt__image_read_pfm(fp, 1, rgb_out, width, height);
    else if (c0 == 0x89 && c1 == 'P')
        st = rt__image_read_png(fp, rgb_out, width, height);
    else
        st = RT_ERR_IO;
    (void)fclose(fp);
    return st;
}
