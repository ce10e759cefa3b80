#ifndef RT_SHADING_SHADE_H
#define RT_SHADING_SHADE_H
#include "scene/scene.h"
/* rt_shade without argument checks, for the renderer. */
RT_INTERNAL rt_color rt__shade(const rt_scene *s, const rt_ray *ray);
#endif
