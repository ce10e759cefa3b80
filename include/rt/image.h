/*
 * rt/image.h — writing rendered images to files (library rtrace_image).
 *
 * This module lives outside the dependency-free core: the core never opens a
 * file.  It writes the float RGB buffers that rt_render fills:
 * `rgb[(y * width + x) * 3 + c]`, row 0 at the top, linear colour.
 *
 *   - PPM (binary P6, 8-bit): always available.
 *   - PNG (8-bit RGB): when the library was built with libpng
 *     (rt_image_png_supported() says so), otherwise RT_ERR_UNSUPPORTED.
 *     The file records its colour space: an sRGB chunk for
 *     RT_TRANSFER_SRGB, a gAMA chunk of 1.0 for RT_TRANSFER_LINEAR.
 *   - PFM (32-bit float RGB, little-endian, bottom row first as the format
 *     requires): always linear, never clamped.
 *
 * Float to 8-bit: each component is clamped to [0,1], optionally encoded with
 * the sRGB transfer curve (the default) and then rounded to the nearest of
 * 0..255: byte = floor(255 * v + 0.5).  NaN is written as 0.
 *
 * All functions return RT_OK, RT_ERR_INVALID_ARGUMENT (NULL pointer, width or
 * height < 1, a `transfer` that is not an rt_transfer value),
 * RT_ERR_IMAGE_TOO_LARGE (width * height over RT_MAX_PIXELS, see
 * rt/common.h), RT_ERR_OUT_OF_MEMORY or RT_ERR_IO (the file could not be
 * created or fully written; a partly written file is removed — unless the
 * path is not a regular file, e.g. a device or a pipe, which is never
 * deleted).  Arguments are checked before the file is opened, so on
 * RT_ERR_INVALID_ARGUMENT / RT_ERR_IMAGE_TOO_LARGE nothing is touched; an
 * existing file at `path` is replaced.  They print nothing, never abort and
 * are thread-safe for distinct paths.
 */
#ifndef RT_IMAGE_H
#define RT_IMAGE_H

#include <stddef.h>
#include "rt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rt_transfer {
    RT_TRANSFER_SRGB = 0,  /* IEC 61966-2-1 piecewise curve (default)       */
    RT_TRANSFER_LINEAR     /* bytes are round(255 * clamp(v))               */
} rt_transfer;

/* Converts one linear component to an 8-bit value as described above (sRGB
 * by exact threshold tables: the same bytes as the pow formula, faster).
 * A `transfer` that is neither enumerator is treated as RT_TRANSFER_SRGB. */
RT_API unsigned char rt_image_to_byte(float v, rt_transfer transfer);

/* Converts a float RGB buffer into caller-owned `bytes` (width*height*3),
 * component by component with rt_image_to_byte.  Writes nothing on error. */
RT_API rt_status rt_image_to_bytes(const float *rgb, int width, int height,
                                   rt_transfer transfer, unsigned char *bytes);

RT_API rt_status rt_image_write_ppm(const char *path, const float *rgb,
                                    int width, int height, rt_transfer transfer);
/* PNG is written for speed (zlib level 1 with run-length matching, the Sub
 * filter): about 3x faster than libpng's defaults for files about 25 %
 * larger on rendered frames; recompress with an optimiser when size
 * matters. */
RT_API rt_status rt_image_write_png(const char *path, const float *rgb,
                                    int width, int height, rt_transfer transfer);
RT_API rt_status rt_image_write_pfm(const char *path, const float *rgb,
                                    int width, int height);

/* 1 if this build can write PNG. */
RT_API int rt_image_png_supported(void);

/* Picks the format from the path's extension (.ppm, .png, .pfm, any case);
 * RT_ERR_INVALID_ARGUMENT for another extension.  `transfer` is ignored for
 * PFM. */
RT_API rt_status rt_image_write(const char *path, const float *rgb,
                                int width, int height, rt_transfer transfer);

/* Writes 8-bit RGB (width*height*3 bytes, row 0 at the top, as made by
 * rt_image_to_bytes with `transfer`) as PPM or PNG, picked by the path's
 * extension; `transfer` is recorded where the format has a place for it
 * (PNG's sRGB or gAMA chunk).  For callers that convert an image in parts
 * (a render in bands) and so never hold it as floats.  The caller keeps
 * `bytes`.  RT_ERR_INVALID_ARGUMENT for a NULL argument, a bad transfer or
 * another extension (PFM holds floats only), RT_ERR_IMAGE_TOO_LARGE,
 * RT_ERR_OUT_OF_MEMORY, RT_ERR_IO (a partly written file is removed),
 * RT_ERR_UNSUPPORTED for PNG in a build without libpng. */
RT_API rt_status rt_image_write_bytes(const char *path, const unsigned char *bytes,
                                      int width, int height, rt_transfer transfer);

/* Reading back, for tests and tools.  The format is recognised from the
 * file's contents (its magic number), not its name:
 *   - PPM: binary P6, '#' comments in the header, maxval 1..65535 (values
 *     are sample/maxval, which is byte/255 for the usual maxval 255);
 *   - PNG: any bit depth and colour type, converted to 8-bit RGB (palette
 *     expanded, grey replicated, 16-bit scaled, alpha dropped without
 *     compositing; colour-space chunks ignored); RT_ERR_UNSUPPORTED in a
 *     build without libpng;
 *   - PFM: "PF" (RGB) or "Pf" (grey, replicated to RGB), either byte order
 *     (negative scale little-endian, positive big-endian), values bit-exact.
 * On RT_OK `*rgb_out` is a malloc'd buffer of width*height*3 floats (row 0
 * at the top) that the caller frees with free(); for 8-bit formats the
 * values are byte/255 (no inverse transfer curve applied).
 * RT_ERR_IO on a missing, unreadable, truncated or malformed file (or one
 * of another format); RT_ERR_IMAGE_TOO_LARGE when its header declares more
 * than RT_MAX_PIXELS pixels.  On any error nothing is allocated and the
 * three outputs are left unchanged. */
RT_API rt_status rt_image_read(const char *path, float **rgb_out,
                               int *width, int *height);

#ifdef __cplusplus
}
#endif
#endif /* RT_IMAGE_H */
