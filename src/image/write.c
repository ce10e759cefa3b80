/*
 * src/image/write.c — rt_image_write: picks the writer from the extension.
 */
#include <stddef.h>
#include <string.h>

#include "rt/image.h"
#include "image_internal.h"

/* ASCII-only lower case, independent of the C locale. */
static int lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

/* 1 if `ext` (without the dot) equals `want` (lower case), ignoring case. */
static int ext_is(const char *ext, const char *want)
{
    while (*ext != '\0' && lower((unsigned char)*ext) == *want) {
        ++ext;
        ++want;
    }
    return *ext == '\0' && *want == '\0';
}

/* The extension of the last path component (after its last '.'), or NULL. */
static const char *extension(const char *path)
{
    const char *dot = NULL, *p;

    for (p = path; *p != '\0'; ++p) {
        if (*p == '/' || *p == '\\')
            dot = NULL;
        else if (*p == '.')
            dot = p;
    }
    return dot != NULL ? dot + 1 : NULL;
}

rt_status rt_image_write(const char *path, const float *rgb, int width,
                         int height, rt_transfer transfer)
{
    const char *ext;

    if (path == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    ext = extension(path);
    if (ext == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (ext_is(ext, "ppm"))
        return rt_image_write_ppm(path, rgb, width, height, transfer);
    if (ext_is(ext, "png"))
        return rt_image_write_png(path, rgb, width, height, transfer);
    if (ext_is(ext, "pfm"))
        return rt_image_write_pfm(path, rgb, width, height);
    return RT_ERR_INVALID_ARGUMENT;
}

rt_status rt_image_write_bytes(const char *path, const unsigned char *bytes, int width,
                               int height, rt_transfer transfer)
{
    rt__image_source src;
    const char *ext = path != NULL ? extension(path) : NULL;
    rt_status st;

    if (ext == NULL || !(ext_is(ext, "ppm") || ext_is(ext, "png")))
        return RT_ERR_INVALID_ARGUMENT;
    st = rt__image_source_init(&src, path, NULL, bytes, width, height, transfer);
    if (st != RT_OK)
        return st;
    if (ext_is(ext, "ppm"))
        return rt__image_write_ppm_source(path, &src, width, height);
    return rt__image_write_png_source(path, &src, width, height);
}
