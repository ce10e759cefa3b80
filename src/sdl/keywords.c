/* The reserved words: the ones the subset implements, and the rest of
 * POV-Ray 3.7's vocabulary, so that those give "'radiosity' is not
 * supported" instead of "undeclared identifier". */
#include <string.h>
#include "sdl/sdl_internal.h"

typedef struct { const char *name; int id; } entry;

static const entry words[] = {
    {"camera", KW_CAMERA}, {"light_source", KW_LIGHT_SOURCE}, {"background", KW_BACKGROUND},
    {"global_settings", KW_GLOBAL_SETTINGS}, {"sphere", KW_SPHERE}, {"box", KW_BOX},
    {"cylinder", KW_CYLINDER}, {"cone", KW_CONE}, {"torus", KW_TORUS}, {"plane", KW_PLANE},
    {"disc", KW_DISC}, {"union", KW_UNION}, {"intersection", KW_INTERSECTION},
    {"difference", KW_DIFFERENCE}, {"merge", KW_MERGE}, {"object", KW_OBJECT},
    {"translate", KW_TRANSLATE}, {"rotate", KW_ROTATE}, {"scale", KW_SCALE},
    {"matrix", KW_MATRIX}, {"pigment", KW_PIGMENT}, {"finish", KW_FINISH},
    {"interior", KW_INTERIOR}, {"texture", KW_TEXTURE}, {"no_shadow", KW_NO_SHADOW},
    {"inverse", KW_INVERSE}, {"open", KW_OPEN}, {"sturm", KW_STURM}, {"hollow", KW_HOLLOW},
    {"perspective", KW_PERSPECTIVE}, {"location", KW_LOCATION}, {"look_at", KW_LOOK_AT},
    {"up", KW_UP}, {"right", KW_RIGHT}, {"sky", KW_SKY}, {"angle", KW_ANGLE},
    {"direction", KW_DIRECTION}, {"ambient", KW_AMBIENT}, {"diffuse", KW_DIFFUSE},
    {"specular", KW_SPECULAR}, {"roughness", KW_ROUGHNESS}, {"phong", KW_PHONG},
    {"phong_size", KW_PHONG_SIZE}, {"reflection", KW_REFLECTION}, {"emission", KW_EMISSION},
    {"ior", KW_IOR}, {"assumed_gamma", KW_ASSUMED_GAMMA}, {"ambient_light", KW_AMBIENT_LIGHT},
    {"max_trace_level", KW_MAX_TRACE_LEVEL}, {"color", KW_COLOR}, {"colour", KW_COLOR},
    {"rgb", KW_RGB}, {"rgbf", KW_RGBF}, {"rgbt", KW_RGBT}, {"rgbft", KW_RGBFT},
    {"red", KW_RED}, {"green", KW_GREEN}, {"blue", KW_BLUE}, {"filter", KW_FILTER},
    {"transmit", KW_TRANSMIT}, {"gray", KW_GRAY}, {"grey", KW_GRAY},
    {"x", KW_X}, {"y", KW_Y}, {"z", KW_Z}, {"t", KW_T}, {"pi", KW_PI},
    {"true", KW_TRUE}, {"yes", KW_TRUE}, {"on", KW_TRUE},
    {"false", KW_FALSE}, {"no", KW_FALSE}, {"off", KW_FALSE},
    {"image_width", KW_IMAGE_WIDTH}, {"image_height", KW_IMAGE_HEIGHT},
    {"version", KW_VERSION}, {"clock", KW_CLOCK},
    {"sin", KW_SIN}, {"cos", KW_COS}, {"tan", KW_TAN}, {"asin", KW_ASIN}, {"acos", KW_ACOS},
    {"atan", KW_ATAN}, {"atan2", KW_ATAN2}, {"sqrt", KW_SQRT}, {"pow", KW_POW},
    {"abs", KW_ABS}, {"exp", KW_EXP}, {"log", KW_LOG}, {"ln", KW_LN}, {"floor", KW_FLOOR},
    {"ceil", KW_CEIL}, {"int", KW_INT}, {"mod", KW_MOD}, {"min", KW_MIN}, {"max", KW_MAX},
    {"radians", KW_RADIANS}, {"degrees", KW_DEGREES}, {"vlength", KW_VLENGTH},
    {"vdot", KW_VDOT}, {"vcross", KW_VCROSS}, {"vnormalize", KW_VNORMALIZE},
    {"defined", KW_DEFINED}, {"select", KW_SELECT}, {"div", KW_DIV},
    /* POV-Ray 3.7 words outside the subset */
    {"aa_level", KW_UNSUPPORTED}, {"aa_threshold", KW_UNSUPPORTED}, {"absorption", KW_UNSUPPORTED},
    {"accuracy", KW_UNSUPPORTED}, {"adaptive", KW_UNSUPPORTED}, {"adc_bailout", KW_UNSUPPORTED},
    {"agate", KW_UNSUPPORTED}, {"agate_turb", KW_UNSUPPORTED}, {"albedo", KW_UNSUPPORTED},
    {"all", KW_UNSUPPORTED}, {"all_intersections", KW_UNSUPPORTED}, {"alpha", KW_UNSUPPORTED},
    {"altitude", KW_UNSUPPORTED}, {"always_sample", KW_UNSUPPORTED}, {"aoi", KW_UNSUPPORTED},
    {"aperture", KW_UNSUPPORTED}, {"append", KW_UNSUPPORTED}, {"arc_angle", KW_UNSUPPORTED},
    {"area_illumination", KW_UNSUPPORTED}, {"area_light", KW_UNSUPPORTED}, {"array", KW_UNSUPPORTED},
    {"asc", KW_UNSUPPORTED}, {"ascii", KW_UNSUPPORTED}, {"asinh", KW_UNSUPPORTED},
    {"acosh", KW_UNSUPPORTED}, {"atanh", KW_UNSUPPORTED}, {"atand", KW_UNSUPPORTED},
    {"autostop", KW_UNSUPPORTED}, {"average", KW_UNSUPPORTED}, {"b_spline", KW_UNSUPPORTED},
    {"bezier_spline", KW_UNSUPPORTED}, {"bicubic_patch", KW_UNSUPPORTED},
    {"black_hole", KW_UNSUPPORTED}, {"blob", KW_UNSUPPORTED}, {"blur_samples", KW_UNSUPPORTED},
    {"bounded_by", KW_UNSUPPORTED}, {"boxed", KW_UNSUPPORTED}, {"bozo", KW_UNSUPPORTED},
    {"brick", KW_UNSUPPORTED}, {"brick_size", KW_UNSUPPORTED}, {"brightness", KW_UNSUPPORTED},
    {"brilliance", KW_UNSUPPORTED}, {"bump_map", KW_UNSUPPORTED}, {"bump_size", KW_UNSUPPORTED},
    {"bumps", KW_UNSUPPORTED}, {"camera_direction", KW_UNSUPPORTED},
    {"camera_location", KW_UNSUPPORTED}, {"camera_right", KW_UNSUPPORTED},
    {"camera_up", KW_UNSUPPORTED}, {"caustics", KW_UNSUPPORTED}, {"cells", KW_UNSUPPORTED},
    {"charset", KW_UNSUPPORTED}, {"checker", KW_UNSUPPORTED}, {"chr", KW_UNSUPPORTED},
    {"circular", KW_UNSUPPORTED}, {"clipped_by", KW_UNSUPPORTED}, {"clock_delta", KW_UNSUPPORTED},
    {"clock_on", KW_UNSUPPORTED}, {"collect", KW_UNSUPPORTED}, {"color_map", KW_UNSUPPORTED},
    {"colour_map", KW_UNSUPPORTED}, {"component", KW_UNSUPPORTED}, {"composite", KW_UNSUPPORTED},
    {"concat", KW_UNSUPPORTED}, {"confidence", KW_UNSUPPORTED}, {"conic_sweep", KW_UNSUPPORTED},
    {"conserve_energy", KW_UNSUPPORTED}, {"contained_by", KW_UNSUPPORTED},
    {"control0", KW_UNSUPPORTED}, {"control1", KW_UNSUPPORTED}, {"coords", KW_UNSUPPORTED},
    {"cosh", KW_UNSUPPORTED}, {"count", KW_UNSUPPORTED}, {"crackle", KW_UNSUPPORTED},
    {"crand", KW_UNSUPPORTED}, {"cube", KW_UNSUPPORTED}, {"cubic", KW_UNSUPPORTED},
    {"cubic_spline", KW_UNSUPPORTED}, {"cubic_wave", KW_UNSUPPORTED}, {"cutaway_textures", KW_UNSUPPORTED},
    {"cylindrical", KW_UNSUPPORTED}, {"density", KW_UNSUPPORTED}, {"density_file", KW_UNSUPPORTED},
    {"density_map", KW_UNSUPPORTED}, {"dents", KW_UNSUPPORTED}, {"df3", KW_UNSUPPORTED},
    {"dimension_size", KW_UNSUPPORTED}, {"dimensions", KW_UNSUPPORTED},
    {"dispersion", KW_UNSUPPORTED}, {"dispersion_samples", KW_UNSUPPORTED}, {"dist_exp", KW_UNSUPPORTED},
    {"distance", KW_UNSUPPORTED}, {"double_illuminate", KW_UNSUPPORTED}, {"eccentricity", KW_UNSUPPORTED},
    {"error_bound", KW_UNSUPPORTED}, {"evaluate", KW_UNSUPPORTED}, {"exponent", KW_UNSUPPORTED},
    {"exterior", KW_UNSUPPORTED}, {"extinction", KW_UNSUPPORTED}, {"face_indices", KW_UNSUPPORTED},
    {"facets", KW_UNSUPPORTED}, {"fade_color", KW_UNSUPPORTED}, {"fade_colour", KW_UNSUPPORTED},
    {"fade_distance", KW_UNSUPPORTED}, {"fade_power", KW_UNSUPPORTED}, {"falloff", KW_UNSUPPORTED},
    {"falloff_angle", KW_UNSUPPORTED}, {"fclose", KW_UNSUPPORTED}, {"file_exists", KW_UNSUPPORTED},
    {"fisheye", KW_UNSUPPORTED}, {"flatness", KW_UNSUPPORTED},
    {"flip", KW_UNSUPPORTED}, {"focal_point", KW_UNSUPPORTED}, {"fog", KW_UNSUPPORTED},
    {"fog_alt", KW_UNSUPPORTED}, {"fog_offset", KW_UNSUPPORTED}, {"fog_type", KW_UNSUPPORTED},
    {"form", KW_UNSUPPORTED}, {"fresnel", KW_UNSUPPORTED}, {"frequency", KW_UNSUPPORTED},
    {"function", KW_UNSUPPORTED}, {"gather", KW_UNSUPPORTED}, {"gif", KW_UNSUPPORTED},
    {"global_lights", KW_UNSUPPORTED}, {"gradient", KW_UNSUPPORTED}, {"granite", KW_UNSUPPORTED},
    {"gray_threshold", KW_UNSUPPORTED}, {"height_field", KW_UNSUPPORTED}, {"hexagon", KW_UNSUPPORTED},
    {"hf_gray_16", KW_UNSUPPORTED}, {"hierarchy", KW_UNSUPPORTED}, {"hypercomplex", KW_UNSUPPORTED},
    {"iff", KW_UNSUPPORTED}, {"image_map", KW_UNSUPPORTED}, {"image_pattern", KW_UNSUPPORTED},
    {"importance", KW_UNSUPPORTED}, {"inside", KW_UNSUPPORTED}, {"inside_vector", KW_UNSUPPORTED},
    {"interior_texture", KW_UNSUPPORTED}, {"internal", KW_UNSUPPORTED}, {"interpolate", KW_UNSUPPORTED},
    {"intervals", KW_UNSUPPORTED}, {"irid", KW_UNSUPPORTED}, {"irid_wavelength", KW_UNSUPPORTED},
    {"isosurface", KW_UNSUPPORTED}, {"jitter", KW_UNSUPPORTED}, {"jpeg", KW_UNSUPPORTED},
    {"julia", KW_UNSUPPORTED}, {"julia_fractal", KW_UNSUPPORTED}, {"lambda", KW_UNSUPPORTED},
    {"lathe", KW_UNSUPPORTED}, {"leopard", KW_UNSUPPORTED}, {"light_group", KW_UNSUPPORTED},
    {"linear_spline", KW_UNSUPPORTED}, {"linear_sweep", KW_UNSUPPORTED}, {"load_file", KW_UNSUPPORTED},
    {"looks_like", KW_UNSUPPORTED}, {"low_error_factor", KW_UNSUPPORTED}, {"magnet", KW_UNSUPPORTED},
    {"major_radius", KW_UNSUPPORTED}, {"mandel", KW_UNSUPPORTED}, {"map_type", KW_UNSUPPORTED},
    {"marble", KW_UNSUPPORTED}, {"material", KW_UNSUPPORTED}, {"material_map", KW_UNSUPPORTED},
    {"max_extent", KW_UNSUPPORTED}, {"max_gradient", KW_UNSUPPORTED},
    {"max_intersections", KW_UNSUPPORTED}, {"max_iteration", KW_UNSUPPORTED},
    {"max_sample", KW_UNSUPPORTED}, {"media", KW_UNSUPPORTED}, {"media_attenuation", KW_UNSUPPORTED},
    {"media_interaction", KW_UNSUPPORTED}, {"mesh", KW_UNSUPPORTED}, {"mesh2", KW_UNSUPPORTED},
    {"metallic", KW_UNSUPPORTED}, {"method", KW_UNSUPPORTED}, {"metric", KW_UNSUPPORTED},
    {"minimum_reuse", KW_UNSUPPORTED}, {"mm_per_unit", KW_UNSUPPORTED}, {"mortar", KW_UNSUPPORTED},
    {"natural_spline", KW_UNSUPPORTED}, {"nearest_count", KW_UNSUPPORTED}, {"no_bump_scale", KW_UNSUPPORTED},
    {"no_image", KW_UNSUPPORTED}, {"no_radiosity", KW_UNSUPPORTED}, {"no_reflection", KW_UNSUPPORTED},
    {"noise_generator", KW_UNSUPPORTED}, {"normal", KW_UNSUPPORTED}, {"normal_indices", KW_UNSUPPORTED},
    {"normal_map", KW_UNSUPPORTED}, {"normal_vectors", KW_UNSUPPORTED}, {"number_of_waves", KW_UNSUPPORTED},
    {"octaves", KW_UNSUPPORTED}, {"offset", KW_UNSUPPORTED}, {"omega", KW_UNSUPPORTED},
    {"omnimax", KW_UNSUPPORTED}, {"once", KW_UNSUPPORTED}, {"onion", KW_UNSUPPORTED},
    {"orient", KW_UNSUPPORTED}, {"orientation", KW_UNSUPPORTED}, {"orthographic", KW_UNSUPPORTED},
    {"ovus", KW_UNSUPPORTED}, {"panoramic", KW_UNSUPPORTED}, {"parallel", KW_UNSUPPORTED},
    {"parametric", KW_UNSUPPORTED}, {"pass_through", KW_UNSUPPORTED}, {"pattern", KW_UNSUPPORTED},
    {"pavement", KW_UNSUPPORTED}, {"pgm", KW_UNSUPPORTED}, {"photons", KW_UNSUPPORTED},
    {"pigment_map", KW_UNSUPPORTED}, {"pigment_pattern", KW_UNSUPPORTED}, {"planar", KW_UNSUPPORTED},
    {"png", KW_UNSUPPORTED}, {"point_at", KW_UNSUPPORTED}, {"poly", KW_UNSUPPORTED},
    {"poly_wave", KW_UNSUPPORTED}, {"polygon", KW_UNSUPPORTED}, {"polynomial", KW_UNSUPPORTED},
    {"pot", KW_UNSUPPORTED}, {"povray_version", KW_UNSUPPORTED}, {"ppm", KW_UNSUPPORTED},
    {"precision", KW_UNSUPPORTED}, {"precompute", KW_UNSUPPORTED}, {"pretrace_end", KW_UNSUPPORTED},
    {"pretrace_start", KW_UNSUPPORTED}, {"prism", KW_UNSUPPORTED}, {"prod", KW_UNSUPPORTED},
    {"projected_through", KW_UNSUPPORTED}, {"pwr", KW_UNSUPPORTED}, {"quadratic_spline", KW_UNSUPPORTED},
    {"quadric", KW_UNSUPPORTED}, {"quartic", KW_UNSUPPORTED}, {"quaternion", KW_UNSUPPORTED},
    {"quick_color", KW_UNSUPPORTED}, {"quick_colour", KW_UNSUPPORTED}, {"quilted", KW_UNSUPPORTED},
    {"radial", KW_UNSUPPORTED}, {"radiosity", KW_UNSUPPORTED}, {"radius", KW_UNSUPPORTED},
    {"rainbow", KW_UNSUPPORTED}, {"ramp_wave", KW_UNSUPPORTED}, {"rand", KW_UNSUPPORTED},
    {"ratio", KW_UNSUPPORTED}, {"reciprocal", KW_UNSUPPORTED}, {"recursion_limit", KW_UNSUPPORTED},
    {"refraction", KW_UNSUPPORTED}, {"render", KW_UNSUPPORTED}, {"repeat", KW_UNSUPPORTED},
    {"ripples", KW_UNSUPPORTED}, {"samples", KW_UNSUPPORTED},
    {"save_file", KW_UNSUPPORTED}, {"scallop_wave", KW_UNSUPPORTED}, {"scattering", KW_UNSUPPORTED},
    {"seed", KW_UNSUPPORTED}, {"shadowless", KW_UNSUPPORTED}, {"sine_wave", KW_UNSUPPORTED},
    {"sinh", KW_UNSUPPORTED}, {"size", KW_UNSUPPORTED}, {"sky_sphere", KW_UNSUPPORTED},
    {"slice", KW_UNSUPPORTED}, {"slope", KW_UNSUPPORTED}, {"slope_map", KW_UNSUPPORTED},
    {"smooth", KW_UNSUPPORTED}, {"smooth_triangle", KW_UNSUPPORTED}, {"solid", KW_UNSUPPORTED},
    {"sor", KW_UNSUPPORTED}, {"spacing", KW_UNSUPPORTED}, {"spherical", KW_UNSUPPORTED},
    {"spiral1", KW_UNSUPPORTED}, {"spiral2", KW_UNSUPPORTED}, {"spline", KW_UNSUPPORTED},
    {"split_union", KW_UNSUPPORTED}, {"spotlight", KW_UNSUPPORTED}, {"spotted", KW_UNSUPPORTED},
    {"sqr", KW_UNSUPPORTED}, {"srgb", KW_UNSUPPORTED}, {"srgbf", KW_UNSUPPORTED},
    {"srgbt", KW_UNSUPPORTED}, {"srgbft", KW_UNSUPPORTED}, {"statistics", KW_UNSUPPORTED},
    {"str", KW_UNSUPPORTED}, {"strcmp", KW_UNSUPPORTED}, {"strength", KW_UNSUPPORTED},
    {"strlen", KW_UNSUPPORTED}, {"strlwr", KW_UNSUPPORTED}, {"strupr", KW_UNSUPPORTED},
    {"subsurface", KW_UNSUPPORTED}, {"substr", KW_UNSUPPORTED}, {"superellipsoid", KW_UNSUPPORTED},
    {"sum", KW_UNSUPPORTED}, {"sys", KW_UNSUPPORTED}, {"tanh", KW_UNSUPPORTED},
    {"target", KW_UNSUPPORTED}, {"text", KW_UNSUPPORTED}, {"texture_list", KW_UNSUPPORTED},
    {"texture_map", KW_UNSUPPORTED}, {"tga", KW_UNSUPPORTED}, {"thickness", KW_UNSUPPORTED},
    {"threshold", KW_UNSUPPORTED}, {"tiff", KW_UNSUPPORTED}, {"tightness", KW_UNSUPPORTED},
    {"tile2", KW_UNSUPPORTED}, {"tiles", KW_UNSUPPORTED}, {"tolerance", KW_UNSUPPORTED},
    {"toroidal", KW_UNSUPPORTED}, {"trace", KW_UNSUPPORTED}, {"transform", KW_UNSUPPORTED},
    {"triangle", KW_UNSUPPORTED}, {"triangle_wave", KW_UNSUPPORTED}, {"ttf", KW_UNSUPPORTED},
    {"turb_depth", KW_UNSUPPORTED}, {"turbulence", KW_UNSUPPORTED}, {"type", KW_UNSUPPORTED},
    {"u", KW_UNSUPPORTED}, {"u_steps", KW_UNSUPPORTED}, {"ultra_wide_angle", KW_UNSUPPORTED},
    {"uv_indices", KW_UNSUPPORTED}, {"uv_mapping", KW_UNSUPPORTED}, {"uv_vectors", KW_UNSUPPORTED},
    {"v", KW_UNSUPPORTED}, {"v_steps", KW_UNSUPPORTED}, {"val", KW_UNSUPPORTED},
    {"variance", KW_UNSUPPORTED}, {"vaxis_rotate", KW_UNSUPPORTED}, {"vertex_vectors", KW_UNSUPPORTED},
    {"vrotate", KW_UNSUPPORTED}, {"vstr", KW_UNSUPPORTED}, {"vturbulence", KW_UNSUPPORTED},
    {"warp", KW_UNSUPPORTED}, {"water_level", KW_UNSUPPORTED}, {"waves", KW_UNSUPPORTED},
    {"width", KW_UNSUPPORTED}, {"wood", KW_UNSUPPORTED}, {"wrinkles", KW_UNSUPPORTED},
    {"now", KW_UNSUPPORTED}, {"datetime", KW_UNSUPPORTED}, {"cutaway", KW_UNSUPPORTED},
    {"optional", KW_UNSUPPORTED}, {"tesselate", KW_UNSUPPORTED}, {"tessel", KW_UNSUPPORTED},
    {"input_file_name", KW_UNSUPPORTED}, {"frame_number", KW_UNSUPPORTED},
    {"initial_clock", KW_UNSUPPORTED}, {"initial_frame", KW_UNSUPPORTED},
    {"final_clock", KW_UNSUPPORTED}, {"final_frame", KW_UNSUPPORTED},
    {"bitwise_and", KW_UNSUPPORTED}, {"bitwise_or", KW_UNSUPPORTED}, {"bitwise_xor", KW_UNSUPPORTED},
    {"sint8", KW_UNSUPPORTED}, {"uint8", KW_UNSUPPORTED}, {"sint16be", KW_UNSUPPORTED},
    {"exr", KW_UNSUPPORTED}, {"hdr", KW_UNSUPPORTED}, 
    {"premultiplied", KW_UNSUPPORTED}, {"gamma", KW_UNSUPPORTED}, {"file_gamma", KW_UNSUPPORTED},
    {"mesh_camera", KW_UNSUPPORTED},
    {"user_defined", KW_UNSUPPORTED}, {"bend", KW_UNSUPPORTED},
    {"sphere_sweep", KW_UNSUPPORTED}, 
};

static const entry directives[] = {
    {"version", KW_D_VERSION}, {"declare", KW_D_DECLARE}, {"local", KW_D_LOCAL},
    {"undef", KW_D_UNDEF}, {"if", KW_D_IF}, {"ifdef", KW_D_IFDEF}, {"ifndef", KW_D_IFNDEF},
    {"else", KW_D_ELSE}, {"elseif", KW_D_ELSEIF}, {"end", KW_D_END}, {"macro", KW_D_MACRO},
    {"include", KW_D_INCLUDE}, {"debug", KW_D_DEBUG}, {"warning", KW_D_WARNING},
    {"error", KW_D_ERROR}, {"while", KW_D_WHILE}, {"for", KW_D_FOR}, {"switch", KW_D_SWITCH},
    {"case", KW_D_CASE}, {"range", KW_D_RANGE}, {"break", KW_D_BREAK},
    {"default", KW_D_DEFAULT}
};

static unsigned hash_word(const char *s, int len)
{
    unsigned h = 2166136261u;
    int i;
    for (i = 0; i < len; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

#define NWORDS (sizeof words / sizeof words[0])

/* Fills the context's open-addressing index of the word table (slot value
 * = entry index + 1, 0 empty).  Per context, so no shared mutable state. */
void rt__sdl_keyword_index(unsigned short slots[RT_SDL_KW_SLOTS])
{
    size_t i;
    memset(slots, 0, RT_SDL_KW_SLOTS * sizeof slots[0]);
    for (i = 0; i < NWORDS; i++) {
        unsigned h = hash_word(words[i].name, (int)strlen(words[i].name)) & (RT_SDL_KW_SLOTS - 1);
        while (slots[h] != 0)
            h = (h + 1) & (RT_SDL_KW_SLOTS - 1);
        slots[h] = (unsigned short)(i + 1);
    }
}

int rt__sdl_keyword(const unsigned short slots[RT_SDL_KW_SLOTS], const char *text, int len)
{
    unsigned h = hash_word(text, len) & (RT_SDL_KW_SLOTS - 1);
    while (slots[h] != 0) {
        const entry *e = &words[slots[h] - 1];
        if ((int)strlen(e->name) == len && memcmp(e->name, text, (size_t)len) == 0)
            return e->id;
        h = (h + 1) & (RT_SDL_KW_SLOTS - 1);
    }
    return KW_NONE;
}

int rt__sdl_directive(const char *text, int len)
{
    size_t i;
    for (i = 0; i < sizeof directives / sizeof directives[0]; i++)
        if ((int)strlen(directives[i].name) == len &&
            memcmp(directives[i].name, text, (size_t)len) == 0)
            return directives[i].id;
    return KW_NONE;
}
