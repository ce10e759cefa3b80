/*
 * rt/sdl.h — scene files: a documented subset of POV-Ray 3.7's scene
 * description language (library rtrace_sdl).
 *
 * This module lives outside the dependency-free core (it reads files with
 * stdio).  It turns a .pov file into an rt_scene plus the camera and the
 * settings the scene asks for.  The language it accepts — and the way POV-Ray
 * finishes map onto rt_material — is written down in docs/scene-format.md.
 * Anything outside the subset is an error, never silently ignored.
 *
 * Errors: every function returns an rt_status.  When loading fails, the
 * caller's rt_sdl_error (if not NULL) receives the location and a message of
 * the form
 *     scene.pov:14:3: error: 'radiosity' is not supported (see docs/scene-format.md)
 * The message lives in the struct itself (a fixed buffer): nothing to free.
 * The library never prints, aborts or exits, and frees everything it
 * allocated on every error path.
 *
 * Thread safety: loads are independent; any number may run at once.
 */
#ifndef RT_SDL_H
#define RT_SDL_H

#include <stddef.h>
#include "rt/scene.h"
#include "rt/camera.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Size of rt_sdl_error's buffers, including the terminating NUL. */
#define RT_SDL_MESSAGE_SIZE 512
#define RT_SDL_PATH_SIZE 256

/* What went wrong, in more detail than the rt_status. */
typedef enum rt_sdl_error_kind {
    RT_SDL_ERR_NONE = 0,
    RT_SDL_ERR_SYNTAX,       /* expected one thing, found another           */
    RT_SDL_ERR_UNSUPPORTED,  /* a POV-Ray construct outside the subset      */
    RT_SDL_ERR_SEMANTIC,     /* undeclared identifier, wrong type, a value
                                out of range (negative radius, scale 0 ...),
                                #error                                      */
    RT_SDL_ERR_LIMIT,        /* nesting deeper than the limits below        */
    RT_SDL_ERR_IO,           /* a scene or include file could not be read   */
    RT_SDL_ERR_MEMORY        /* an allocation failed                        */
} rt_sdl_error_kind;

/*
 * Where and why a load failed.  Caller-owned (keep it on the stack).
 * `file` is the path as written in the #include or given to the loader
 * (truncated to fit); line and column count from 1 (0 when the error has no
 * place, e.g. an unreadable top-level file).  `message` is the complete
 * "file:line:col: error: text" line without a trailing newline.
 */
typedef struct rt_sdl_error {
    rt_status status;
    rt_sdl_error_kind kind;
    char file[RT_SDL_PATH_SIZE];
    int line, column;
    char message[RT_SDL_MESSAGE_SIZE];
} rt_sdl_error;

/*
 * How to load.  Initialise with rt_sdl_options_init() so that fields added
 * later get their defaults.  The loader copies what it needs: the arrays
 * need only live during the call.
 */
typedef struct rt_sdl_options {
    int image_width, image_height;   /* the values of the scene's
                                        image_width / image_height keywords
                                        (default 800 x 600, POV-Ray's)      */
    const char *const *include_dirs; /* searched, in order, after the
                                        including file's own directory
                                        (POV-Ray's +L / Library_Path)      */
    size_t include_dir_count;
    const char *const *define_names; /* floats declared before parsing,    */
    const double *define_values;     /* like POV-Ray's Declare=NAME=VALUE  */
    size_t define_count;
    int max_include_depth;           /* nested #include + macro calls,
                                        default 64                          */
    int max_block_depth;             /* nested braces / CSG / parentheses /
                                        vectors, default 200                */
} rt_sdl_options;

/* Defaults as listed above; no include dirs, no defines. */
RT_API void rt_sdl_options_init(rt_sdl_options *opts);

/*
 * A loaded scene.  `scene` is owned by the caller and NOT committed (commit
 * it, then trace or render; release with rt_sdl_scene_release() or
 * rt_scene_destroy()).
 */
typedef struct rt_sdl_scene {
    rt_scene *scene;
    rt_camera camera;         /* POV-Ray's camera, mapped so that
                                 rt_camera_ray(x, y) of an image_width x
                                 image_height image is POV-Ray's pixel ray   */
    int has_camera;           /* 0: the scene had no camera (POV-Ray's default
                                 camera was used)                           */
    int image_width, image_height; /* as given in the options               */
    int max_trace_level;      /* global_settings max_trace_level (default 5),
                                 already set on the scene                   */
    double assumed_gamma;     /* global_settings assumed_gamma (1.0)        */
    double version;           /* the last #version seen (3.7 by default)    */
    size_t object_count;      /* rt objects added to the scene               */
    size_t light_count;
} rt_sdl_scene;

/*
 * Loads the scene file at `path`.  On RT_OK `*out` holds the new scene
 * (`err`, if given, is set to RT_SDL_ERR_NONE and an empty message).  On
 * failure `*out` is zeroed, nothing is left allocated and `err` (if not
 * NULL) says why.  `opts` may be NULL for the defaults.
 * Statuses: RT_ERR_INVALID_ARGUMENT (NULL path/out, bad options),
 * RT_ERR_SCENE_FILE (a syntax, semantic or limit error in the scene),
 * RT_ERR_UNSUPPORTED (a construct outside the subset), RT_ERR_IO (a file
 * could not be read),
 * RT_ERR_OUT_OF_MEMORY.  `err->kind` separates them further.
 */
RT_API rt_status rt_sdl_load_file(const char *path, const rt_sdl_options *opts,
                                  rt_sdl_scene *out, rt_sdl_error *err);

/* Like rt_sdl_load_file, for a scene held in memory.  `name` is used in
 * messages and its directory (if it has one) for #include; NULL means
 * "<string>" and the current directory.  `text` need only live during the
 * call. */
RT_API rt_status rt_sdl_load_string(const char *text, const char *name,
                                    const rt_sdl_options *opts,
                                    rt_sdl_scene *out, rt_sdl_error *err);

/* Destroys the scene (if any) and zeroes *s.  NULL is a no-op. */
RT_API void rt_sdl_scene_release(rt_sdl_scene *s);

/*
 * POV-Ray's perspective camera as an rt_camera: with D = the direction
 * (length set from `angle`, POV-Ray's horizontal field of view, when
 * angle > 0), R = right, U = up (as POV-Ray derives them from look_at and
 * sky), the ray of rt_camera_ray(x, y) in a W x H image points along
 * D + (x/W − 0.5)·R + (0.5 − y/H)·U.  `look_at` is used when has_look_at.
 * RT_ERR_INVALID_ARGUMENT (NULL, zero vectors, look_at = location, sky
 * parallel to the view, angle outside [0, 180)), RT_ERR_NOT_FINITE.
 */
RT_API rt_status rt_sdl_pov_camera(rt_vec3 location, int has_look_at, rt_vec3 look_at,
                                   rt_vec3 direction, rt_vec3 right, rt_vec3 up,
                                   rt_vec3 sky, double angle_degrees,
                                   rt_camera *out);

#ifdef __cplusplus
}
#endif
#endif /* RT_SDL_H */
