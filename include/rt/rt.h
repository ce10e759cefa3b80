/*
 * rt/rt.h — the whole rt API in one include.
 *
 * rt is a Whitted-style ray tracer of analytic shapes: generic shapes
 * (rt/shapes.h) placed by 4x4 transforms into objects (rt/object.h), objects
 * and lights gathered in a scene (rt/scene.h), rays from a camera
 * (rt/camera.h) shaded by rt_shade (rt/shade.h) and whole images made by
 * rt_render (rt/render.h).  Image files are a separate library
 * (rt/image.h, link rtrace_image).
 */
#ifndef RT_RT_H
#define RT_RT_H
#include "rt/common.h"
#include "rt/alloc.h"
#include "rt/math.h"
#include "rt/ray.h"
#include "rt/hit.h"
#include "rt/shapes.h"
#include "rt/material.h"
#include "rt/object.h"
#include "rt/csg.h"
#include "rt/scene.h"
#include "rt/camera.h"
#include "rt/shade.h"
#include "rt/render.h"
#endif
