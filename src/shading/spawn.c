#include <float.h>
#include "shading/spawn.h"
#include "scene/object.h"

/* The offset and its bound: spawn.h (inline: one per surface). */

rt_vec3 rt__spawn_origin(const rt_ray *ray, const rt_hitinfo *hit, rt_vec3 dir)
{
    return rt__spawn_origin_at(hit, rt__spawn_offset(ray, hit), dir);
}
