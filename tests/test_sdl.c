/* rt/sdl.h: the POV-Ray scene language subset — every construct, every
 * error message with its location, includes, limits, the camera mapping. */
#include <stdio.h>
#include <stdlib.h>
#include "test_util.h"
#include "rt/rt.h"
#include "rt/sdl.h"
#include "sdl/sdl_internal.h"

#define DATA RT_TEST_DATA_DIR "/sdl"

static rt_sdl_scene load_ok(const char *text)
{
    rt_sdl_scene s;
    rt_sdl_error e;
    rt_status st = rt_sdl_load_string(text, "t.pov", NULL, &s, &e);
    if (st != RT_OK)
        fail_msg("load failed: %s\nscene: %s", e.message, text);
    assert_int_equal(rt_scene_commit(s.scene), RT_OK);
    return s;
}

/* Loads text expecting an error of `kind` whose message contains `msg`
 * at line:col (0 = don't check). */
static void load_err(const char *text, rt_sdl_error_kind kind, int line, int col, const char *msg)
{
    rt_sdl_scene s;
    rt_sdl_error e;
    rt_status st = rt_sdl_load_string(text, "t.pov", NULL, &s, &e);
    if (st == RT_OK)
        fail_msg("expected an error for: %s", text);
    assert_null(s.scene);
    assert_int_equal(st, e.status);
    if (e.kind != kind || strstr(e.message, msg) == NULL || (line && e.line != line) ||
        (col && e.column != col))
        fail_msg("scene: %s\n got: %s (kind %d, %d:%d)\nwant: kind %d at %d:%d containing '%s'",
                 text, e.message, (int)e.kind, e.line, e.column, (int)kind, line, col, msg);
}

/* The first hit of a ray: its point and the object's material. */
static int trace(const rt_sdl_scene *s, rt_vec3 from, rt_vec3 dir, rt_vec3 *p, rt_material *m)
{
    rt_ray r = rt_ray_make(from, dir);
    rt_hitinfo h;
    int found = 0;
    assert_int_equal(rt_scene_closest_hit(s->scene, &r, &h, &found), RT_OK);
    if (found) {
        if (p) *p = h.point;
        if (m) assert_int_equal(rt_object_get_material(h.object, m), RT_OK);
    }
    return found;
}

static void hit_at(const char *scene, rt_vec3 from, rt_vec3 dir, double x, double y, double z)
{
    rt_sdl_scene s = load_ok(scene);
    rt_vec3 p = {0, 0, 0};
    if (!trace(&s, from, dir, &p, NULL))
        fail_msg("no hit in: %s", scene);
    if (fabs(p.x - x) > 1e-9 || fabs(p.y - y) > 1e-9 || fabs(p.z - z) > 1e-9)
        fail_msg("hit (%g %g %g), want (%g %g %g) in: %s", p.x, p.y, p.z, x, y, z, scene);
    rt_sdl_scene_release(&s);
}

#define V rt_vec3_make

static void shapes_map_onto_generic_shapes(void **state)
{
    (void)state;
    hit_at("sphere { <1,2,3>, 0.5 }", V(1, 2, -10), V(0, 0, 1), 1, 2, 2.5);
    hit_at("box { <2,2,2>, <-1,-1,-1> }", V(0, 0, -10), V(0, 0, 1), 0, 0, -1);
    hit_at("box { -1, 1 scale 0.5 }", V(0, 0, -10), V(0, 0, 1), 0, 0, -0.5);
    hit_at("cylinder { <0,-1,0>, <0,1,0>, 0.5 }", V(0, 0, -10), V(0, 0, 1), 0, 0, -0.5);
    hit_at("cylinder { <0,-1,0>, <0,1,0>, 0.5 }", V(0, 10, 0), V(0, -1, 0), 0, 1, 0);
    /* open: the ray down the axis passes through */
    {
        rt_sdl_scene s = load_ok("cylinder { <0,-1,0>, <0,1,0>, 0.5 open }");
        assert_false(trace(&s, V(0, 10, 0), V(0, -1, 0), NULL, NULL));
        rt_sdl_scene_release(&s);
    }
    hit_at("cone { <0,0,0>, 1, <0,2,0>, 0 }", V(0, 10, 0), V(0, -1, 0), 0, 2, 0);
    hit_at("cone { <0,2,0>, 0, <0,0,0>, 1 }", V(0, 0, -10), V(0, 0, 1), 0, 0, -1);
    hit_at("cone { <0,0,0>, 1, <0,2,0>, 0.5 }", V(0, 1, -10), V(0, 0, 1), 0, 1, -0.75);
    /* POV-Ray's torus lies in the x-z plane around y */
    hit_at("torus { 1, 0.25 }", V(1, 10, 0), V(0, -1, 0), 1, 0.25, 0);
    hit_at("torus { 1, 0.25 }", V(0, 0, -10), V(0, 0, 1), 0, 0, -1.25);
    hit_at("plane { y, -1 }", V(0.3, 10, 0.2), V(0, -1, 0), 0.3, -1, 0.2);
    hit_at("plane { <0,2,0>, 1 }", V(0, 10, 0), V(0, -1, 0), 0, 1, 0);
    hit_at("disc { <0,1,0>, y, 2 }", V(1.5, 10, 0), V(0, -1, 0), 1.5, 1, 0);
    {
        rt_sdl_scene s = load_ok("disc { <0,1,0>, y, 2 }");
        assert_false(trace(&s, V(2.5, 10, 0), V(0, -1, 0), NULL, NULL));
        rt_sdl_scene_release(&s);
    }
}

static void transforms_follow_pov_conventions(void **state)
{
    (void)state;
    /* rotate x*90 maps y to z */
    hit_at("sphere { <0,1,0>, 0.1 rotate x*90 }", V(0, 0, -10), V(0, 0, 1), 0, 0, 0.9);
    /* y*90 maps z to x; z*90 maps x to y */
    hit_at("sphere { <0,0,1>, 0.1 rotate y*90 }", V(10, 0, 0), V(-1, 0, 0), 1.1, 0, 0);
    hit_at("sphere { <1,0,0>, 0.1 rotate z*90 }", V(0, 10, 0), V(0, -1, 0), 0, 1.1, 0);
    /* x first, then y: y -> z -> x */
    hit_at("sphere { <0,1,0>, 0.1 rotate <90,90,0> }", V(10, 0, 0), V(-1, 0, 0), 1.1, 0, 0);
    /* order of appearance */
    hit_at("sphere { 0, 1 scale 2 translate x*3 }", V(10, 0, 0), V(-1, 0, 0), 5, 0, 0);
    hit_at("sphere { 0, 1 translate x*3 scale 2 }", V(10, 0, 0), V(-1, 0, 0), 8, 0, 0);
    hit_at("sphere { 0, 1 scale <1,2,1> }", V(0, 10, 0), V(0, -1, 0), 0, 2, 0);
    /* matrix: row vectors, the 4th row translates */
    hit_at("sphere { 0, 0.1 matrix <1,0,0, 0,1,0, 0,0,1, 5,0,0> }", V(10, 0, 0), V(-1, 0, 0), 5.1, 0, 0);
    hit_at("sphere { <0,1,0>, 0.1 matrix <1,0,0, 1,1,0, 0,0,1, 0,0,0> }", V(1, 1, -10), V(0, 0, 1),
           1, 1, -0.1);
    /* object { NAME ... } applies its own transforms after the declared ones */
    hit_at("#declare S = sphere { 0, 1 scale 2 } object { S translate y*5 }", V(0, 10, 0),
           V(0, -1, 0), 0, 7, 0);
}

static void materials_map_pov_finishes(void **state)
{
    rt_sdl_scene s;
    rt_material m;
    (void)state;
    s = load_ok("sphere { 0, 1 pigment { rgb <0.5, 0.25, 1> } finish { ambient 0.2 diffuse 0.8 "
                "specular 0.4 roughness 0.02 reflection 0.3 } interior { ior 1.5 } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), NULL, &m));
    assert_near(m.ambient.r, 0.1, 1e-12); assert_near(m.ambient.g, 0.05, 1e-12);
    assert_near(m.diffuse.b, 0.8, 1e-12); assert_near(m.diffuse.g, 0.2, 1e-12);
    assert_near(m.specular.r, 0.4, 1e-12); assert_near(m.specular.b, 0.4, 1e-12);
    assert_near(m.shininess, 50, 1e-9);
    assert_near(m.reflectivity.g, 0.3, 1e-12);
    assert_near(m.ior, 1.5, 1e-12);
    assert_near(m.transparency.r, 0, 0);
    rt_sdl_scene_release(&s);
    /* filter: ambient and diffuse scaled by 1 - f - t, transparency f*C + t */
    s = load_ok("sphere { 0, 1 pigment { rgbft <1, 0.5, 0, 0.4, 0.2> } finish { ambient 1 diffuse 1 } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), NULL, &m));
    assert_near(m.ambient.r, 0.4, 1e-12); assert_near(m.diffuse.g, 0.2, 1e-12);
    assert_near(m.transparency.r, 0.6, 1e-12); assert_near(m.transparency.g, 0.4, 1e-12);
    assert_near(m.transparency.b, 0.2, 1e-12);
    rt_sdl_scene_release(&s);
    /* defaults: black pigment, ambient 0.1, diffuse 0.6; phong -> Blinn x4 */
    s = load_ok("sphere { 0, 1 finish { phong 0.5 phong_size 10 emission 0.5 } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), NULL, &m));
    assert_near(m.diffuse.r, 0, 0); assert_near(m.specular.g, 0.5, 1e-12);
    assert_near(m.shininess, 40, 1e-12);
    rt_sdl_scene_release(&s);
    /* per-channel ambient; declared textures, pigments, finishes; colour ids */
    s = load_ok("#declare P = pigment { color red 0.5 green 1 }\n"
                "#declare F = finish { ambient rgb <0.2, 0.4, 0.6> diffuse 0.5 }\n"
                "#declare T = texture { pigment { P } finish { F specular 0.1 } }\n"
                "sphere { 0, 1 texture { T } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), NULL, &m));
    assert_near(m.ambient.r, 0.1, 1e-12); assert_near(m.ambient.g, 0.4, 1e-12);
    assert_near(m.ambient.b, 0, 0); assert_near(m.diffuse.g, 0.5, 1e-12);
    assert_near(m.specular.r, 0.1, 1e-12);
    rt_sdl_scene_release(&s);
}

static void csg_builds_trees_and_inherits_textures(void **state)
{
    rt_sdl_scene s;
    rt_material m;
    rt_vec3 p = {0, 0, 0};
    (void)state;
    /* difference: the box cuts the sphere; the cut face has the box's colour */
    s = load_ok("difference { sphere { 0, 1 pigment { rgb x } } box { <-2,-2,-2>, <2,2,0> "
                "pigment { rgb y } } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), &p, &m));
    assert_near(p.z, 0, 1e-9);
    assert_near(m.diffuse.g, 0.6, 1e-12);
    rt_sdl_scene_release(&s);
    /* intersection; the CSG's texture goes to children without one */
    s = load_ok("intersection { sphere { <0.5,0,0>, 1 } sphere { <-0.5,0,0>, 1 pigment { rgb z } }"
                " pigment { rgb x } }");
    assert_true(trace(&s, V(0.4, 0, -5), V(0, 0, 1), &p, &m));
    assert_near(m.diffuse.b, 0.6, 1e-12);           /* the right side's surface: sphere 2 */
    assert_true(trace(&s, V(-0.4, 0, -5), V(0, 0, 1), &p, &m));
    assert_near(m.diffuse.r, 0.6, 1e-12);           /* inherited */
    rt_sdl_scene_release(&s);
    /* union keeps separate objects; merge is one boolean object */
    s = load_ok("union { sphere { 0, 1 } sphere { x*3, 1 } translate y }");
    assert_int_equal(s.object_count, 2);
    rt_sdl_scene_release(&s);
    s = load_ok("merge { sphere { 0, 1 } sphere { x, 1 } }");
    assert_int_equal(s.object_count, 1);
    rt_sdl_scene_release(&s);
    /* inverse inside an intersection is a difference */
    s = load_ok("intersection { sphere { 0, 1 } box { <-2,-2,-2>, <2,2,0> inverse } }");
    assert_true(trace(&s, V(0, 0, -5), V(0, 0, 1), &p, NULL));
    assert_near(p.z, 0, 1e-9);
    rt_sdl_scene_release(&s);
    /* inverse plane flips the half-space; transforms of the CSG move all */
    hit_at("difference { box { -1, 1 } plane { y, 0 inverse } translate y*3 }", V(0, 10, 0),
           V(0, -1, 0), 0, 3, 0);
    hit_at("#declare D = difference { box { -1, 1 } sphere { <0,1,0>, 0.5 } }\n"
           "object { D rotate x*180 }", V(0, -10, 0), V(0, 1, 0), 0, -0.5, 0);
    /* no_shadow is accepted on leaves and CSG */
    s = load_ok("difference { sphere { 0, 1 } sphere { x, 0.5 } no_shadow } sphere { y*3, 1 no_shadow }");
    rt_sdl_scene_release(&s);
}

static void expressions_evaluate_like_pov(void **state)
{
    rt_sdl_scene s;
    (void)state;
    s = load_ok(
        "#macro CHECK(A, B) #if (abs((A) - (B)) > 1e-9) #error \"check failed\" #end #end\n"
        "CHECK(2 + 3 * 4, 14) CHECK(-2 * -3, 6) CHECK((1 + 2) * 3, 9) CHECK(7 / 2, 3.5)\n"
        "CHECK(-(1), -1) CHECK(+4, 4) CHECK(2 - 3 - 4, -5)\n"
        "#declare Vv = <1, 2, 3> * 2 + 1;\n"
        "CHECK(Vv.x, 3) CHECK(Vv.y, 5) CHECK(Vv.z, 7) CHECK((x + y * 2).y, 2) CHECK(z.z, 1)\n"
        "CHECK(<1,2,3>.x, 1) CHECK((<4,6,8> / 2).z, 4) CHECK((<1,2,3> * <2,2,2>).z, 6)\n"
        "#declare C = rgb <0.2, 0.4, 0.6>;\n"
        "CHECK(C.red, 0.2) CHECK(C.green, 0.4) CHECK(C.blue, 0.6) CHECK((C * 2).blue, 1.2)\n"
        "CHECK((rgbf <1,2,3,4>).filter, 4) CHECK((rgbt 0.5).transmit, 0.5) CHECK((rgbft <1,2,3,4,5>).t, 4)\n"
        "CHECK(pi, 3.14159265358979) CHECK(sin(pi / 2), 1) CHECK(cos(0), 1) CHECK(tan(0), 0)\n"
        "CHECK(sqrt(16), 4) CHECK(pow(2, 10), 1024) CHECK(abs(-3), 3) CHECK(radians(180), pi)\n"
        "CHECK(degrees(pi), 180) CHECK(min(3, 1, 2), 1) CHECK(max(3, 1, 2), 3)\n"
        "CHECK(mod(7, 3), 1) CHECK(int(-2.5), -2) CHECK(floor(-2.5), -3) CHECK(vlength(<3,4,0>), 5)\n"
        "CHECK(vdot(x, y), 0) CHECK(vcross(x, y).z, 1) CHECK(atan2(1, 1), pi / 4)\n"
        "CHECK(1 < 2, 1) CHECK(2 <= 2, 1) CHECK(1 > 2, 0) CHECK(2 >= 3, 0) CHECK(1 = 1, 1)\n"
        "CHECK(1 != 1, 0) CHECK(1 & 0, 0) CHECK(1 | 0, 1) CHECK(!0, 1) CHECK((1 ? 5 : 6), 5)\n"
        "CHECK(true, 1) CHECK(off, 0) CHECK(image_width, 800) CHECK(image_height, 600)\n"
        "CHECK(version, 3.7) CHECK(1e2, 100) CHECK(.5, 0.5) CHECK(defined(C), 1) CHECK(defined(Q), 0)\n"
        "#version 3.6; CHECK(version, 3.6)\n"
        "CHECK(select(-1, 1, 2), 1) CHECK(<1,2,3,4>.t, 4)\n");
    rt_sdl_scene_release(&s);
}

static void directives_and_macros(void **state)
{
    rt_sdl_scene s;
    rt_sdl_options o;
    rt_sdl_error e;
    const char *names[] = {"R", "PX"};
    double vals[] = {2, 5};
    rt_vec3 p = {0, 0, 0};
    (void)state;
    s = load_ok(
        "#declare A = 1;\n"
        "#if (A) #declare B = 1; #else #error \"if\" #end\n"
        "#if (0) #error \"if0\" #elseif (A = 1) #declare E = 1; #else #error \"elseif\" #end\n"
        "#if (0) #error \"nested\" #if (1) #end #else #declare F = 1; #end\n"
        "#ifdef (B) #declare G = 1; #else #error \"ifdef\" #end\n"
        "#ifndef (Nope) #declare H = 1; #end\n"
        "#ifdef (Nope) #error \"ifdef2\" #end\n"
        "#undef H #ifdef (H) #error \"undef\" #end\n"
        "#macro Add(P, Q) (P + Q) #end\n"
        "#macro Twice(P) Add(P, P) #end\n"
        "#macro Local() #local L = 5; L #end\n"
        "#if (Twice(3) != 6) #error \"macro\" #end\n"
        "#if (Local() != 5) #error \"local\" #end\n"
        "#ifdef (L) #error \"local leaked\" #end\n"
        "#macro Ball(Pos, Col) sphere { Pos, 1 pigment { rgb Col } } #end\n"
        "Ball(<0, 0, 0>, <1, 0, 0>) Ball(x * 4, y)\n"
        "#debug \"ignored\" #warning \"also ignored\"\n"
        "/* block /* nested */ comment */ // line comment\n");
    assert_int_equal(s.object_count, 2);
    rt_sdl_scene_release(&s);
    /* -D style defines override #ifndef defaults */
    rt_sdl_options_init(&o);
    o.define_names = names;
    o.define_values = vals;
    o.define_count = 2;
    assert_int_equal(rt_sdl_load_file(DATA "/defaults.pov", &o, &s, &e), RT_OK);
    assert_int_equal(rt_scene_commit(s.scene), RT_OK);
    assert_true(trace(&s, V(5, 10, 0), V(0, -1, 0), &p, NULL));
    assert_near(p.y, 2, 1e-9);
    rt_sdl_scene_release(&s);
    o.define_count = 0;
    assert_int_equal(rt_sdl_load_file(DATA "/defaults.pov", &o, &s, &e), RT_OK);
    assert_int_equal(rt_scene_commit(s.scene), RT_OK);
    assert_true(trace(&s, V(0, 10, 0), V(0, -1, 0), &p, NULL));
    assert_near(p.y, 1, 1e-9);
    rt_sdl_scene_release(&s);
    /* a bad define name */
    names[0] = "sphere";
    o.define_count = 1;
    assert_int_equal(rt_sdl_load_file(DATA "/defaults.pov", &o, &s, &e), RT_ERR_SCENE_FILE);
    assert_non_null(strstr(e.message, "cannot declare 'sphere'"));
}

static void includes_nest_and_search_the_path(void **state)
{
    rt_sdl_scene s;
    rt_sdl_options o;
    rt_sdl_error e;
    const char *dirs[] = {DATA "/lib"};
    rt_vec3 p = {0, 0, 0};
    rt_material m;
    (void)state;
    rt_sdl_options_init(&o);
    /* without the include path lib.inc is not found: error in b.inc */
    assert_int_equal(rt_sdl_load_file(DATA "/nested.pov", &o, &s, &e), RT_ERR_IO);
    assert_int_equal(e.kind, RT_SDL_ERR_IO);
    assert_non_null(strstr(e.message, "inc/b.inc:3:1: error: cannot find include file 'lib.inc'"));
    o.include_dirs = dirs;
    o.include_dir_count = 1;
    assert_int_equal(rt_sdl_load_file(DATA "/nested.pov", &o, &s, &e), RT_OK);
    assert_int_equal(rt_scene_commit(s.scene), RT_OK);
    assert_true(trace(&s, V(1, 2, -10), V(0, 0, 1), &p, &m));
    assert_near(p.z, 2, 1e-9);
    assert_near(m.diffuse.b, 0.5, 1e-12);
    rt_sdl_scene_release(&s);
    /* an error inside an included file names that file and line */
    assert_int_equal(rt_sdl_load_file(DATA "/bad_inc.pov", &o, &s, &e), RT_ERR_UNSUPPORTED);
    assert_non_null(strstr(e.message, "inc/bad.inc:3:25: error: 'bozo' is not supported"));
    assert_int_equal(e.line, 3);
    assert_int_equal(e.column, 25);
    /* self-inclusion stops at the limit */
    assert_int_equal(rt_sdl_load_file(DATA "/self.pov", &o, &s, &e), RT_ERR_SCENE_FILE);
    assert_int_equal(e.kind, RT_SDL_ERR_LIMIT);
    /* a missing top-level file: I/O error without a line */
    assert_int_equal(rt_sdl_load_file(DATA "/missing.pov", &o, &s, &e), RT_ERR_IO);
    assert_int_equal(e.line, 0);
}

static void pov_includes_load_or_fail_clearly(void **state)
{
    rt_sdl_scene s;
    rt_sdl_options o;
    rt_sdl_error e;
    const char *dirs[] = {"/usr/share/povray-3.7/include"};
    FILE *f = fopen("/usr/share/povray-3.7/include/colors.inc", "r");
    (void)state;
    if (f == NULL) {
        skip();   /* povray-includes not installed */
    }
    fclose(f);
    rt_sdl_options_init(&o);
    o.include_dirs = dirs;
    o.include_dir_count = 1;
    assert_int_equal(rt_sdl_load_string("#include \"colors.inc\" sphere { 0, 1 pigment { color "
                                        "Gray50 } }", "c.pov", &o, &s, &e), RT_OK);
    rt_sdl_scene_release(&s);
    /* a colors.inc macro that uses #switch: a clear error inside colors.inc */
    assert_int_equal(rt_sdl_load_string("#include \"colors.inc\" #declare C = CH2RGB(100);",
                                        "c.pov", &o, &s, &e), RT_ERR_UNSUPPORTED);
    assert_non_null(strstr(e.message, "colors.inc:"));
    assert_non_null(strstr(e.message, "'#switch' is not supported"));
    /* other includes fail at their first unsupported construct */
    assert_int_not_equal(rt_sdl_load_string("#include \"textures.inc\"", "c.pov", &o, &s, &e), RT_OK);
    assert_non_null(strstr(e.message, "is not supported"));
    assert_int_not_equal(rt_sdl_load_string("#include \"shapes.inc\"", "c.pov", &o, &s, &e), RT_OK);
    assert_true(e.kind != RT_SDL_ERR_NONE);
}

static void errors_name_file_line_column(void **state)
{
    (void)state;
    load_err("global_settings {\n  radiosity { }\n}", RT_SDL_ERR_UNSUPPORTED, 2, 3,
             "t.pov:2:3: error: 'radiosity' is not supported (see docs/scene-format.md)");
    load_err("sphere { 0, 1 pigment { checker } }", RT_SDL_ERR_UNSUPPORTED, 1, 25, "'checker' is not supported");
    load_err("sphere { 0, 1 normal { bumps } }", RT_SDL_ERR_UNSUPPORTED, 1, 15, "'normal' is not supported");
    load_err("mesh { }", RT_SDL_ERR_UNSUPPORTED, 1, 1, "'mesh' is not supported");
    load_err("light_source { 0, rgb 1 spotlight }", RT_SDL_ERR_UNSUPPORTED, 1, 25, "'spotlight'");
    load_err("camera { orthographic }", RT_SDL_ERR_UNSUPPORTED, 1, 10, "'orthographic'");
    load_err("#while (1) #end", RT_SDL_ERR_UNSUPPORTED, 1, 1, "'#while' is not supported");
    load_err("#frobnicate", RT_SDL_ERR_SYNTAX, 1, 1, "unknown directive '#frobnicate'");
    load_err("sphere { 0 1 ", RT_SDL_ERR_SYNTAX, 1, 14, "expected an object modifier or '}', found end of file");
    load_err("sphere { 0, }", RT_SDL_ERR_SYNTAX, 1, 13, "expected a numeric expression, found '}'");
    load_err("sphere { 0, 1 } }", RT_SDL_ERR_SYNTAX, 1, 17, "expected a scene item");
    load_err("box { <1,2,3>, <1,5,6> }", RT_SDL_ERR_SEMANTIC, 1, 1, "the box has no volume");
    load_err("sphere { 0, -1 }", RT_SDL_ERR_SEMANTIC, 1, 13, "the radius of the sphere must be > 0");
    load_err("sphere { 0, 1 scale 0 }", RT_SDL_ERR_SEMANTIC, 1, 15, "scale by 0");
    load_err("sphere { Foo, 1 }", RT_SDL_ERR_SEMANTIC, 1, 10, "undeclared identifier 'Foo'");
    load_err("Foo", RT_SDL_ERR_SEMANTIC, 1, 1, "undeclared identifier 'Foo'");
    load_err("#declare S = sphere { 0, 1 }\nS", RT_SDL_ERR_SYNTAX, 2, 1, "write 'object { S }'");
    load_err("#declare P = pigment { rgb 1 }\nsphere { P, 1 }", RT_SDL_ERR_SEMANTIC, 2, 10,
             "'P' is a pigment, expected a numeric expression");
    load_err("sphere { <1,2>, 1 }", RT_SDL_ERR_SEMANTIC, 1, 10, "expected a 3-component vector");
    load_err("#declare A = 1; sphere { 0, A.x }", RT_SDL_ERR_SEMANTIC, 1, 30, "'.x' of a float");
    load_err("#declare A = <1,2,3>; sphere { 0, A.q }", RT_SDL_ERR_SYNTAX, 1, 37, "unknown component '.q'");
    load_err("sphere { 0, 1/0 }", RT_SDL_ERR_SEMANTIC, 1, 14, "division by zero");
    load_err("sphere { 0, sqrt(-1) }", RT_SDL_ERR_SEMANTIC, 1, 13, "sqrt of a negative number");
    load_err("sphere { 0, 1 open }", RT_SDL_ERR_SEMANTIC, 1, 15, "'open' applies only to cylinder and cone");
    load_err("torus { 1, 1 }", RT_SDL_ERR_UNSUPPORTED, 1, 12, "minor radius (1) is not smaller");
    load_err("cylinder { 0, 0, 1 }", RT_SDL_ERR_SEMANTIC, 1, 1, "end points coincide");
    load_err("disc { 0, y, 1, 0.5 }", RT_SDL_ERR_UNSUPPORTED, 1, 15, "a disc with a hole");
    load_err("plane { 0, 1 }", RT_SDL_ERR_SEMANTIC, 1, 9, "normal is the zero vector");
    load_err("difference { sphere { 0, 1 } disc { 0, y, 1 } }", RT_SDL_ERR_UNSUPPORTED, 1, 1,
             "cannot combine these objects");
    load_err("sphere { 0, 1 inverse }", RT_SDL_ERR_UNSUPPORTED, 1, 1, "'inverse' is supported only");
    load_err("union { }", RT_SDL_ERR_SEMANTIC, 1, 1, "'union' has no objects");
    load_err("sphere { 0, 1 finish { specular 0.5 phong 0.5 } }", RT_SDL_ERR_UNSUPPORTED, 1, 47,
             "both 'specular' and 'phong'");
    load_err("sphere { 0, 1 finish { reflection { 0.5 } } }", RT_SDL_ERR_UNSUPPORTED, 1, 24,
             "block form 'reflection");
    load_err("sphere { 0, 1 finish { roughness 0 } }", RT_SDL_ERR_SEMANTIC, 1, 24, "roughness must be > 0");
    load_err("sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgb 1 } } }",
             RT_SDL_ERR_UNSUPPORTED, 1, 45, "layered textures");
    load_err("global_settings { assumed_gamma 2.2 }", RT_SDL_ERR_UNSUPPORTED, 1, 19, "assumed_gamma 2.2");
    load_err("global_settings { max_trace_level 0 }", RT_SDL_ERR_SEMANTIC, 1, 19, "max_trace_level must be in");
    load_err("camera { location 0 look_at 0 }", RT_SDL_ERR_SEMANTIC, 1, 1, "this camera has no valid view");
    load_err("camera { angle 200 }", RT_SDL_ERR_SEMANTIC, 1, 10, "camera angle must be in (0, 180)");
    load_err("camera { rotate y*10 }", RT_SDL_ERR_UNSUPPORTED, 1, 10, "camera transformations");
    load_err("#if (1)\nsphere { 0, 1 }", RT_SDL_ERR_SYNTAX, 1, 1, "this #if has no matching #end");
    load_err("#if (0)\nsphere { 0, 1 }", RT_SDL_ERR_SYNTAX, 1, 1, "'#if' has no matching #end");
    load_err("#end", RT_SDL_ERR_SYNTAX, 1, 1, "'#end' without a matching #if or #macro");
    load_err("#else", RT_SDL_ERR_SYNTAX, 1, 1, "'#else' without a matching #if");
    load_err("#if 1 #end", RT_SDL_ERR_SYNTAX, 1, 5, "expected '(' before the condition, found number 1");
    load_err("#if (<1,2,3>) #end", RT_SDL_ERR_SEMANTIC, 1, 6, "expected a float, found a vector");
    load_err("#declare 5 = 1;", RT_SDL_ERR_SYNTAX, 1, 10, "expected an identifier to declare");
    load_err("#declare sphere = 1;", RT_SDL_ERR_SYNTAX, 1, 10, "'sphere' is a reserved word");
    load_err("#declare A 1;", RT_SDL_ERR_SYNTAX, 1, 12, "expected '=' after the identifier");
    load_err("#macro M(A) A #end\nsphere { 0, M(1, 2) }", RT_SDL_ERR_SEMANTIC, 2, 16, "macro 'M' takes 1 argument");
    load_err("#macro M(A, B) A #end\nsphere { 0, M(1) }", RT_SDL_ERR_SEMANTIC, 2, 16, "macro 'M' takes 2 arguments, got 1");
    load_err("#macro M(A) A #end\nsphere { 0, M }", RT_SDL_ERR_SYNTAX, 2, 15, "expected '(' after macro name 'M'");
    load_err("#macro M(A)\nsphere { 0, 1 }", RT_SDL_ERR_SYNTAX, 1, 1, "'#macro' has no matching #end");
    load_err("#error \"stop here\"", RT_SDL_ERR_SEMANTIC, 1, 1, "#error: stop here");
    load_err("#include \"no_such_file.inc\"", RT_SDL_ERR_IO, 1, 1, "cannot find include file 'no_such_file.inc'");
    load_err("sphere { 0, 1 } @", RT_SDL_ERR_SYNTAX, 1, 17, "unexpected character '@'");
    load_err("/* open comment", RT_SDL_ERR_SYNTAX, 1, 1, "unterminated comment");
    load_err("#include \"abc", RT_SDL_ERR_SYNTAX, 1, 10, "unterminated string");
    load_err("sphere { 0, 1 pigment { rgbf <1,1,1> } }", RT_SDL_ERR_SEMANTIC, 1, 25, "'rgbf' needs 4 components");
    load_err("light_source { 0, rgb -1 }", RT_SDL_ERR_UNSUPPORTED, 1, 1, "negative light colours");
    load_err("union { sphere { 0, 1 } light_source { 0, rgb 1 } }", RT_SDL_ERR_UNSUPPORTED, 1, 25,
             "a light_source inside an object");
}

static void deep_nesting_hits_limits_not_the_stack(void **state)
{
    enum { N = 5000 };
    char *buf = malloc(N * 20 + 100);
    size_t k = 0;
    int i;
    (void)state;
    assert_non_null(buf);
    /* parentheses */
    k = (size_t)sprintf(buf, "#declare X = ");
    for (i = 0; i < N; i++) buf[k++] = '(';
    buf[k++] = '1';
    for (i = 0; i < N; i++) buf[k++] = ')';
    buf[k++] = ';';
    buf[k] = '\0';
    load_err(buf, RT_SDL_ERR_LIMIT, 0, 0, "nesting deeper than 200 levels");
    /* unary minus chains */
    k = (size_t)sprintf(buf, "#declare X = ");
    for (i = 0; i < N; i++) buf[k++] = '-';
    buf[k++] = '1';
    buf[k] = '\0';
    load_err(buf, RT_SDL_ERR_LIMIT, 0, 0, "nesting deeper than 200 levels");
    /* vectors */
    k = (size_t)sprintf(buf, "#declare X = ");
    for (i = 0; i < N; i++) k += (size_t)sprintf(buf + k, "<");
    buf[k] = '\0';
    load_err(buf, RT_SDL_ERR_LIMIT, 0, 0, "nesting deeper than 200 levels");
    /* CSG */
    k = 0;
    for (i = 0; i < N; i++) k += (size_t)sprintf(buf + k, "union{");
    buf[k] = '\0';
    load_err(buf, RT_SDL_ERR_LIMIT, 0, 0, "nesting deeper than 200 levels");
    /* #if blocks */
    k = 0;
    for (i = 0; i < N; i++) k += (size_t)sprintf(buf + k, "#if(1)");
    buf[k] = '\0';
    load_err(buf, RT_SDL_ERR_LIMIT, 0, 0, "#if blocks nested deeper than 200");
    /* recursion through macros */
    load_err("#macro R(N) R(N + 1) #end R(0)", RT_SDL_ERR_LIMIT, 1, 13,
             "#include files and macro calls nested deeper than 64");
    load_err("#macro R(N) union { R(N) } #end R(0)", RT_SDL_ERR_LIMIT, 0, 0, "deeper than");
    free(buf);
    /* 150 levels are fine */
    {
        char b2[150 * 8 + 64];
        rt_sdl_scene s;
        k = 0;
        for (i = 0; i < 150; i++) k += (size_t)sprintf(b2 + k, "union{");
        k += (size_t)sprintf(b2 + k, "sphere{0,1}");
        for (i = 0; i < 150; i++) b2[k++] = '}';
        b2[k] = '\0';
        s = load_ok(b2);
        assert_int_equal(s.object_count, 1);
        rt_sdl_scene_release(&s);
    }
}

/* POV-Ray's pixel ray: D + ((i+0.5)/W - 0.5) R + (0.5 - (j+0.5)/H) U. */
static void camera_rays_match_pov(void **state)
{
    const int W = 160, H = 90;
    rt_sdl_scene s;
    rt_vec3 loc = V(0, 4, -12), look = V(0, 1, 0), D, R, U;
    double angle = 55, rl = (double)W / H;
    int i, j;
    (void)state;
    s = load_ok("camera { perspective location <0, 4, -12> look_at <0, 1, 0> "
                "right x*image_width/image_height angle 55 }");
    /* the scene was parsed with image 800x600: reparse for W x H */
    rt_sdl_scene_release(&s);
    {
        rt_sdl_options o;
        rt_sdl_error e;
        rt_sdl_options_init(&o);
        o.image_width = W;
        o.image_height = H;
        assert_int_equal(rt_sdl_load_string("camera { perspective location <0, 4, -12> look_at "
                                            "<0, 1, 0> right x*image_width/image_height angle 55 }",
                                            "c.pov", &o, &s, &e), RT_OK);
    }
    assert_true(s.has_camera);
    D = rt_vec3_scale(rt_vec3_normalize(rt_vec3_sub(look, loc)), 0.5 * rl / tan(angle * RT_SDL_PI / 360));
    R = rt_vec3_scale(rt_vec3_normalize(rt_vec3_cross(V(0, 1, 0), D)), rl);
    U = rt_vec3_normalize(rt_vec3_cross(D, R));
    for (j = 0; j < H; j += 17)
        for (i = 0; i < W; i += 23) {
            rt_ray r = rt_camera_pixel_ray(&s.camera, W, H, j, i);
            rt_vec3 want = rt_vec3_add(D, rt_vec3_add(rt_vec3_scale(R, (i + 0.5) / W - 0.5),
                                                      rt_vec3_scale(U, 0.5 - (j + 0.5) / H)));
            rt_vec3 got = r.dir;
            double k = rt_vec3_length(want) / rt_vec3_length(got);
            assert_vec_near(r.start, 0, 4, -12, 1e-12);
            assert_vec_near(rt_vec3_scale(got, k), want.x, want.y, want.z, 1e-12);
        }
    /* the top-left pixel looks left and up: not mirrored */
    {
        rt_ray r = rt_camera_pixel_ray(&s.camera, W, H, 0, 0);
        assert_true(r.dir.x < 0);
        assert_true(r.dir.y > -0.3);
    }
    rt_sdl_scene_release(&s);
    /* defaults: POV-Ray's camera when there is none */
    s = load_ok("sphere { z*5, 1 }");
    assert_false(s.has_camera);
    assert_near(s.camera.aspect, 1.33, 1e-12);
    rt_sdl_scene_release(&s);
    assert_int_equal(rt_sdl_pov_camera(V(0, 0, 0), 1, V(0, 5, 0), V(0, 0, 1), V(1, 0, 0), V(0, 1, 0),
                                       V(0, 1, 0), 60, &s.camera), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_sdl_pov_camera(V(0, 0, 0), 0, V(0, 0, 0), V(0, 0, 1), V(1, 0, 0), V(0, 1, 0),
                                       V(0, 1, 0), 60, NULL), RT_ERR_INVALID_ARGUMENT);
}

static void settings_and_lights(void **state)
{
    rt_sdl_scene s;
    rt_color c;
    rt_ray r = rt_ray_make(V(0, 0, 0), V(0, 0, 1));
    (void)state;
    s = load_ok("#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb 0.5 "
                "max_trace_level 7 }\nbackground { color rgb <0.1, 0.2, 0.3> }\n"
                "light_source { <1, 2, 3> color rgb <1, 0.5, 0.25> translate x }\n"
                "light_source { 0, 1 }");
    assert_int_equal(s.max_trace_level, 7);
    assert_int_equal(s.light_count, 2);
    assert_near(s.version, 3.7, 0);
    assert_int_equal(rt_shade(s.scene, &r, &c), RT_OK);
    assert_near(c.g, 0.2, 1e-12);
    rt_sdl_scene_release(&s);
    /* flat colour: ambient 1 * ambient_light 1 * pigment, exactly */
    s = load_ok("sphere { z*5, 1 pigment { rgb <0.25, 0.5, 1> } finish { ambient 1 diffuse 0 } }");
    assert_int_equal(rt_shade(s.scene, &r, &c), RT_OK);
    assert_near(c.r, 0.25, 1e-12);
    assert_near(c.b, 1, 1e-12);
    rt_sdl_scene_release(&s);
}

static void api_arguments(void **state)
{
    rt_sdl_scene s;
    rt_sdl_error e;
    rt_sdl_options o;
    (void)state;
    assert_int_equal(rt_sdl_load_string(NULL, "x", NULL, &s, &e), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_sdl_load_file(NULL, NULL, &s, &e), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_sdl_load_string("", NULL, NULL, NULL, &e), RT_ERR_INVALID_ARGUMENT);
    /* errors without an error struct still return the status, no leaks */
    assert_int_equal(rt_sdl_load_string("sphere {", NULL, NULL, &s, NULL), RT_ERR_SCENE_FILE);
    assert_null(s.scene);
    rt_sdl_options_init(&o);
    o.image_width = 0;
    assert_int_equal(rt_sdl_load_string("", NULL, &o, &s, &e), RT_ERR_INVALID_ARGUMENT);
    rt_sdl_options_init(&o);
    o.include_dir_count = 1;
    assert_int_equal(rt_sdl_load_string("", NULL, &o, &s, &e), RT_ERR_INVALID_ARGUMENT);
    /* an empty scene is fine */
    assert_int_equal(rt_sdl_load_string("", NULL, NULL, &s, &e), RT_OK);
    assert_int_equal(e.kind, RT_SDL_ERR_NONE);
    assert_string_equal(e.message, "");
    rt_sdl_scene_release(&s);
    rt_sdl_scene_release(&s);
    rt_sdl_scene_release(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(shapes_map_onto_generic_shapes),
        cmocka_unit_test(transforms_follow_pov_conventions),
        cmocka_unit_test(materials_map_pov_finishes),
        cmocka_unit_test(csg_builds_trees_and_inherits_textures),
        cmocka_unit_test(expressions_evaluate_like_pov),
        cmocka_unit_test(directives_and_macros),
        cmocka_unit_test(includes_nest_and_search_the_path),
        cmocka_unit_test(pov_includes_load_or_fail_clearly),
        cmocka_unit_test(errors_name_file_line_column),
        cmocka_unit_test(deep_nesting_hits_limits_not_the_stack),
        cmocka_unit_test(camera_rays_match_pov),
        cmocka_unit_test(settings_and_lights),
        cmocka_unit_test(api_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
