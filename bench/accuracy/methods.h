/*
 * bench/accuracy/methods.h — the hit methods bench/accuracy compares: the
 * textbook formulas (and variants) and rt's own hit routines.
 */
#ifndef ACC_METHODS_H
#define ACC_METHODS_H

#include "rt/shapes.h"

/* room for the hits of any method (a textbook method may report more than
 * the shape's RT_*_MAX_HITS on degenerate input) */
#define ACC_MAX_HITS 8

enum acc_kind { K_SPHERE, K_CUBE, K_TAPER, K_PLANE, K_SQUARE, K_DISK, K_TORUS };

/* colour class of a method in the plot */
enum acc_style {
    ST_TEXTBOOK = 0,  /* textbook formula in double               */
    ST_FLOAT,         /* textbook in float                         */
    ST_LONGDOUBLE,    /* textbook in long double                   */
    ST_POLISH,        /* textbook in double + long-double Newton   */
    ST_LD_POLISH,     /* textbook in long double + Newton          */
    ST_OTHER,         /* another solver                            */
    ST_RT,            /* rt's routine                              */
    ST_COUNT
};

/* param = s (tapered cylinder) or r (torus); flags = RT_CYL_OPEN_* */
typedef int (*acc_hit_fn)(double param, unsigned flags, const rt_ray *ray,
                          rt_hitinfo hits[ACC_MAX_HITS]);

typedef struct acc_method {
    int kind;          /* enum acc_kind the method applies to */
    const char *name;  /* short name for the tables           */
    const char *desc;  /* one line for docs/accuracy.md       */
    acc_hit_fn fn;
    int style;         /* enum acc_style                      */
} acc_method;

extern const acc_method acc_methods[];
extern const int acc_nmethods;

extern const char *const acc_style_names[ST_COUNT];

#endif
