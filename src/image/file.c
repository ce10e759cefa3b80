/*
 * src/image/file.c — opening/closing output files and the header parsing
 * shared by the PPM and PFM readers.
 */
#if defined(__unix__) || defined(__unix) || \
    (defined(__APPLE__) && defined(__MACH__))
/* fileno() and fstat(), to tell a regular file from a device or a pipe. */
#  define _POSIX_C_SOURCE 200112L
#  define RT_IMAGE_POSIX 1
#else
#  define RT_IMAGE_POSIX 0
#endif

#include <limits.h>
#include <stdio.h>

#if RT_IMAGE_POSIX
#  include <sys/types.h>
#  include <sys/stat.h>
#endif

#include "rt/image.h"
#include "image_internal.h"

FILE *rt__image_open_write(const char *path)
{
    return fopen(path, "wb");
}

/* 1 unless `fp` is known not to be a regular file. */
static int is_regular_file(FILE *fp)
{
#if RT_IMAGE_POSIX
    struct stat sb;
    int fd = fileno(fp);

    if (fd < 0 || fstat(fd, &sb) != 0)
        return 0;  /* cannot tell: do not delete */
    return S_ISREG(sb.st_mode) ? 1 : 0;
#else
    (void)fp;
    return 1;
#endif
}

rt_status rt__image_close_write(FILE *fp, const char *path, rt_status status)
{
    int regular;

    if (status == RT_OK && ferror(fp))
        status = RT_ERR_IO;
    regular = is_regular_file(fp);
    if (fclose(fp) != 0 && status == RT_OK)
        status = RT_ERR_IO;
    if (status != RT_OK && regular)
        (void)remove(path);
    return status;
}

int rt__image_is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' ||
           c == '\r';
}

int rt__image_skip_space(FILE *fp, int c, int comments)
{
    for (;;) {
        if (rt__image_is_space(c)) {
            c = getc(fp);
        } else if (comments && c == '#') {
            do
                c = getc(fp);
            while (c != '\n' && c != '\r' && c != EOF);
        } else {
            return c;
        }
    }
}

int rt__image_read_uint(FILE *fp, int c, long max, long *value, int *next)
{
    long v = 0;

    if (c < '0' || c > '9')
        return 0;
    do {
        int d = c - '0';
        if (v > (max - d) / 10)
            return 0;
        v = v * 10 + d;
        c = getc(fp);
    } while (c >= '0' && c <= '9');
    *value = v;
    *next = c;
    return 1;
}

rt_status rt__image_check_header_size(long width, long height)
{
    if (width < 1 || height < 1)
        return RT_ERR_IO;
    if (width > INT_MAX || height > INT_MAX ||
        (size_t)width > RT_MAX_PIXELS / (size_t)height)
        return RT_ERR_IMAGE_TOO_LARGE;
    return RT_OK;
}

int rt__image_has_bytes(FILE *fp, size_t needed)
{
    long here, end;

    here = ftell(fp);
    if (here < 0)
        return 1;
    if (fseek(fp, 0L, SEEK_END) != 0) {
        return fseek(fp, here, SEEK_SET) == 0;
    }
    end = ftell(fp);
    if (fseek(fp, here, SEEK_SET) != 0)
        return 0;
    if (end < here)
        return 1;
    return (unsigned long)(end - here) >= needed;
}
