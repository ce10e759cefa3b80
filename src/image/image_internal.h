/*
 * src/image/image_internal.h — helpers shared by the rtrace_image sources.
 * Not installed; nothing here is part of the API.  Every symbol is rt__
 * prefixed and hidden from the shared library.
 */
#ifndef RT_IMAGE_INTERNAL_H
#define RT_IMAGE_INTERNAL_H

#include <stdio.h>
#include <stddef.h>
#include "rt/image.h"

#if defined(__GNUC__) && __GNUC__ >= 4
#  define RT_IMAGE_INTERNAL __attribute__((visibility("hidden")))
#else
#  define RT_IMAGE_INTERNAL
#endif

/* RT_HAVE_PNG comes from the build (0 or 1); default to "no libpng". */
#ifndef RT_HAVE_PNG
#  define RT_HAVE_PNG 0
#endif

/* The sRGB byte of v by its definition (pow per call): what the tables in
 * srgb_table.h reproduce; kept for the tests that prove it. */
RT_IMAGE_INTERNAL unsigned char rt__image_srgb_byte_reference(float v);

/* rt_image_to_byte over n samples: src[i] -> dst[i]. */
RT_IMAGE_INTERNAL void rt__image_samples_to_bytes(const float *src, size_t n,
                                                  rt_transfer transfer, unsigned char *dst);

/* What a writer writes: floats to convert, or bytes already converted
 * (exactly one of the two pointers is set), and their transfer curve. */
typedef struct rt__image_source {
    const float *rgb;
    const unsigned char *bytes;
    rt_transfer transfer;
} rt__image_source;

/* Row y of `src` as width * 3 bytes: a pointer into src->bytes, or `row`
 * filled from src->rgb. */
RT_IMAGE_INTERNAL const unsigned char *rt__image_source_row(const rt__image_source *src, int y,
                                                            int width, unsigned char *row);

/* The checks every writer makes (path, transfer, pointer and size: see
 * rt__image_check_size), then *src set to floats `rgb` or bytes `bytes`
 * (one of them NULL).  RT_OK, or the error to return. */
RT_IMAGE_INTERNAL rt_status rt__image_source_init(rt__image_source *src, const char *path,
                                                  const float *rgb, const unsigned char *bytes,
                                                  int width, int height, rt_transfer transfer);

/* The PPM and PNG writers over a source (arguments checked by the caller). */
RT_IMAGE_INTERNAL rt_status rt__image_write_ppm_source(const char *path,
                                                       const rt__image_source *src,
                                                       int width, int height);
RT_IMAGE_INTERNAL rt_status rt__image_write_png_source(const char *path,
                                                       const rt__image_source *src,
                                                       int width, int height);

/* 1 if `transfer` is one of the rt_transfer enumerators. */
RT_IMAGE_INTERNAL int rt__image_transfer_valid(rt_transfer transfer);

/* The checks every writer makes on (pointer, width, height):
 * RT_ERR_INVALID_ARGUMENT for a NULL pointer or a dimension < 1,
 * RT_ERR_IMAGE_TOO_LARGE for width * height > RT_MAX_PIXELS (no overflow). */
RT_IMAGE_INTERNAL rt_status rt__image_check_size(const void *p, int width,
                                                 int height);

/* Opens `path` for writing in binary mode; NULL if that fails. */
RT_IMAGE_INTERNAL FILE *rt__image_open_write(const char *path);

/* Ends a write started with rt__image_open_write: checks the stream's error
 * indicator and fclose(); when `status` (the writer's result so far) or the
 * close is not RT_OK the file is removed — but only if it is a regular file
 * (where that can be told), so a failed write to a device or a pipe never
 * deletes it.  Returns the final status. */
RT_IMAGE_INTERNAL rt_status rt__image_close_write(FILE *fp, const char *path,
                                                  rt_status status);

/* Readers used by rt_image_read.  Each is given a stream positioned just
 * after the first two bytes of the file (the magic number rt_image_read
 * looked at).  On RT_OK they set the three outputs; otherwise they leave
 * them alone and have freed everything they allocated.  They never close
 * `fp`. */
RT_IMAGE_INTERNAL rt_status rt__image_read_ppm(FILE *fp, float **rgb_out,
                                               int *width, int *height);
/* `channels` is 3 for "PF" (colour) or 1 for "Pf" (grey, replicated). */
RT_IMAGE_INTERNAL rt_status rt__image_read_pfm(FILE *fp, int channels,
                                               float **rgb_out, int *width,
                                               int *height);
/* Returns RT_ERR_UNSUPPORTED when the build has no libpng. */
RT_IMAGE_INTERNAL rt_status rt__image_read_png(FILE *fp, float **rgb_out,
                                               int *width, int *height);

/* Header parsing shared by the PPM and PFM readers. */

/* 1 for the header whitespace of PPM/PFM: space, \t, \n, \v, \f, \r. */
RT_IMAGE_INTERNAL int rt__image_is_space(int c);

/* `c` is the character just read.  Skips whitespace and, if `comments`,
 * '#' comments that run to the end of the line.  Returns the first other
 * character (already consumed) or EOF. */
RT_IMAGE_INTERNAL int rt__image_skip_space(FILE *fp, int c, int comments);

/* Reads a decimal unsigned integer whose first digit is `c` (already
 * consumed).  Fails (returns 0) on no digit or a value over `max`.  On
 * success stores the value and the character after the number (consumed)
 * in *next and returns 1. */
RT_IMAGE_INTERNAL int rt__image_read_uint(FILE *fp, int c, long max,
                                          long *value, int *next);

/* Checks a width/height read from a file header: RT_ERR_IO if < 1,
 * RT_ERR_IMAGE_TOO_LARGE if the product is over RT_MAX_PIXELS. */
RT_IMAGE_INTERNAL rt_status rt__image_check_header_size(long width,
                                                        long height);

/* 0 if the stream is known to hold fewer than `needed` more bytes (so a
 * reader can reject a truncated file before allocating for it), 1 if it
 * holds enough or its size cannot be told.  Leaves the position unchanged
 * (returns 0 if it cannot restore it). */
RT_IMAGE_INTERNAL int rt__image_has_bytes(FILE *fp, size_t needed);

#endif /* RT_IMAGE_INTERNAL_H */
