/* Internal view of rt_scene, shared by the scene, shading and rendering code. */
#ifndef RT_SCENE_SCENE_H
#define RT_SCENE_SCENE_H
#include "rt/scene.h"
#include "scene/object.h"

struct rt_scene {
    rt_object **objects;
    size_t object_count, object_capacity;
    rt_light *lights;
    size_t light_count, light_capacity;
    rt_color ambient;
    rt_color background;
    int max_depth;         /* see rt_scene_set_trace_limits                 */
    double min_weight;
    int committed;
};

/* Closest hit at t > 0 as a world hit; returns 1 if found.  No argument
 * checks: the public wrappers and the renderer have done them. */
RT_INTERNAL int rt__scene_closest(const rt_scene *s, const rt_ray *ray, rt_hitinfo *hit);
/* 1 if some object is hit at 0 < t < 1. */
RT_INTERNAL int rt__scene_occluded(const rt_scene *s, const rt_ray *ray);
#endif
