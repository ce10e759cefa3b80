/*
 * rt/common.h — things every rt header needs: the export macro, the status
 * codes every fallible call returns, and the library version.
 */
#ifndef RT_COMMON_H
#define RT_COMMON_H

#include <stddef.h>
#include "rt/version.h"

/* RT_API marks the public symbols; everything else is hidden in the shared
 * library.  RT_STATIC_DEFINE is set when building or using the static
 * library (CMake does this through the targets). */
#if defined(_WIN32) && !defined(RT_STATIC_DEFINE)
#  ifdef RT_BUILDING_LIBRARY
#    define RT_API __declspec(dllexport)
#  else
#    define RT_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define RT_API __attribute__((visibility("default")))
#else
#  define RT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Largest image rt renders or writes, in pixels (2^28: 3 GiB of floats). */
#define RT_MAX_PIXELS ((size_t)1 << 28)

/*
 * Every rt call that can fail returns an rt_status.  RT_OK is zero, so
 * `if (rt_x(...) != RT_OK)` and `if (rt_x(...))` both work.  On any error the
 * call has changed nothing the caller can see (no half-built objects, no
 * output written) unless its documentation says otherwise.
 * docs/errors.md lists when each status occurs.
 */
typedef enum rt_status {
    RT_OK = 0,
    RT_ERR_INVALID_ARGUMENT,  /* NULL pointer, out-of-range parameter        */
    RT_ERR_NOT_FINITE,        /* a NaN or infinity in a vector or matrix      */
    RT_ERR_SINGULAR_MATRIX,   /* a transform that cannot be inverted          */
    RT_ERR_OUT_OF_MEMORY,     /* an allocation failed                         */
    RT_ERR_IMAGE_TOO_LARGE,   /* width x height exceeds RT_MAX_PIXELS         */
    RT_ERR_SCENE_COMMITTED,   /* tried to change a committed scene/object     */
    RT_ERR_SCENE_NOT_COMMITTED, /* tried to trace a scene before commit       */
    RT_ERR_ALREADY_OWNED,     /* object already belongs to a scene            */
    RT_ERR_NOT_FOUND,         /* e.g. an unknown material name                */
    RT_ERR_IO,                /* a file could not be opened/read/written      */
    RT_ERR_UNSUPPORTED,       /* a feature not compiled in (e.g. PNG)         */
    RT_ERR_CANCELLED,         /* a render stopped by its progress callback    */
    RT_ERR_SCENE_FILE         /* a scene file has an error (see its message)  */
} rt_status;

/* Most threads one call may use (rt_render's `threads`,
 * rt_scene_set_build_threads). */
#define RT_MAX_THREADS 256

/* A short English description of `status`; never NULL.  The string is
 * static: the caller must not free it. Unknown values give "unknown status". */
RT_API const char *rt_status_string(rt_status status);

/* The version the library was built as (compare with RT_VERSION_* of the
 * headers you compiled against). */
RT_API int rt_version_major(void);
RT_API int rt_version_minor(void);
RT_API int rt_version_patch(void);

#ifdef __cplusplus
}
#endif
#endif /* RT_COMMON_H */
