#ifndef RT_SCENE_INTERSECTION_H
#define RT_SCENE_INTERSECTION_H
#include "rt/hit.h"
#include "core/alloc.h"
/* Makes room for at least `capacity` hits; the list is unchanged on failure. */
RT_INTERNAL rt_status rt__intersection_reserve(rt_intersection *list, size_t capacity);
#endif
