/* rt_status_string and the version queries. */
#include "rt/common.h"

const char *rt_status_string(rt_status status)
{
    switch (status) {
    case RT_OK:                      return "ok";
    case RT_ERR_INVALID_ARGUMENT:    return "invalid argument";
    case RT_ERR_NOT_FINITE:          return "a value is NaN or infinite";
    case RT_ERR_SINGULAR_MATRIX:     return "the matrix is singular (cannot be inverted)";
    case RT_ERR_OUT_OF_MEMORY:       return "out of memory";
    case RT_ERR_IMAGE_TOO_LARGE:     return "the image is too large";
    case RT_ERR_SCENE_COMMITTED:     return "the scene is committed and can no longer be changed";
    case RT_ERR_SCENE_NOT_COMMITTED: return "the scene must be committed before it is traced";
    case RT_ERR_ALREADY_OWNED:       return "the object already belongs to a scene or boolean object";
    case RT_ERR_NOT_FOUND:           return "not found";
    case RT_ERR_IO:                  return "input/output error";
    case RT_ERR_UNSUPPORTED:         return "not supported by this build";
    case RT_ERR_CANCELLED:           return "cancelled by the progress callback";
    case RT_ERR_SCENE_FILE:          return "the scene file has an error";
    }
    return "unknown status";
}

int rt_version_major(void) { return RT_VERSION_MAJOR; }
int rt_version_minor(void) { return RT_VERSION_MINOR; }
int rt_version_patch(void) { return RT_VERSION_PATCH; }
