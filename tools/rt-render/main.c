/* rt-render: renders a POV-Ray scene file (the subset of docs/scene-format.md)
 * with rt.  Exit codes: 0 ok, 1 scene error, 2 bad command line, 3 I/O error. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE          /* madvise's MADV_HUGEPAGE on glibc */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#include <time.h>
#include <unistd.h>
#include "rt/rt.h"
#include "rt/sdl.h"
#include "rt/image.h"
#include "render.h"

#define MAX_LIST 64
#define POVRAY_INCLUDE_DIR "/usr/share/povray-3.7/include"

/* A large image buffer of `bytes` bytes, every one written by the render
 * before it is read.  A 1080p float image is 25 MB: in 4 KiB pages its
 * first touches were ~15 % of a render's time on a virtual machine (a page
 * fault each), so on Linux it is asked for in 2 MiB pages where the kernel
 * offers them on request.  Freed with free(). */
static void *image_alloc(size_t bytes)
{
#if defined(MADV_HUGEPAGE)
    const size_t huge = (size_t)2 << 20;
    if (bytes >= huge) {
        void *p = NULL;
        size_t whole = (bytes + huge - 1) / huge * huge;
        if (posix_memalign(&p, huge, whole) == 0) {
            (void)madvise(p, whole, MADV_HUGEPAGE);   /* only a hint */
            return p;
        }
    }
#endif
    return malloc(bytes ? bytes : 1);
}

/* Rows a thread renders at a time when the output is 8-bit (then only the
 * bytes are kept whole): 32 rows of 1080p floats are 0.7 MB, reused; a band
 * is one row of the core's 32-pixel tiles, and 34 bands of 1080p leave a
 * thread idle for at most one band at the end. */
#define RT_RENDER_TOOL_BAND 32

static void usage(FILE *f)
{
    fprintf(f,
"usage: rt-render SCENE.pov -o OUT.(png|ppm|pfm) [options]\n"
"  -o, --output FILE    output image; the format follows the extension\n"
"  -W, --width W        image width  (default 800)\n"
"  -H, --height H       image height (default 600)\n"
"      --aa N           N x N stratified supersampling, fixed seed (default 1)\n"
"      --adaptive T     with --aa N: one sample per pixel first, N x N only where\n"
"                       a neighbour differs by more than T (e.g. 0.1)\n"
"      --block B        one ray per B x B block (fast preview, --aa 1 only)\n"
"      --threads T      render with T threads (default 1)\n"
"      --depth D        override max_trace_level (1 = no secondary rays)\n"
"      --gamma G        8-bit encoding: default sRGB (POV-Ray 3.7 with\n"
"                       assumed_gamma 1.0); 1.0 = linear bytes (File_Gamma=1.0);\n"
"                       other G: v^(1/G).  PFM is always linear\n"
"      --stats          print ray counts and the time split on stderr\n"
"  -L, --include DIR    add an include directory (POV-Ray's +L); " POVRAY_INCLUDE_DIR "\n"
"                       is searched last when it exists\n"
"  -D NAME=VALUE        declare a float before parsing (POV-Ray's Declare=)\n"
"  -h, --help           this text\n"
"exit status: 0 ok, 1 scene error, 2 bad command line, 3 I/O error\n");
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(v))
        return 0;
    *out = v;
    return 1;
}

static int bad(const char *fmt, const char *arg)
{
    fprintf(stderr, "rt-render: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(rt-render --help for usage)\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *scene_path = NULL, *out_path = NULL;
    const char *incs[MAX_LIST + 1];
    const char *def_names[MAX_LIST];
    char *def_buf[MAX_LIST];
    double def_values[MAX_LIST];
    size_t ninc = 0, ndef = 0, i;
    int width = 800, height = 600, aa = 1, block = 1, threads = 1, depth = 0, stats = 0;
    int adaptive = 0, rc = 0;
    double gamma = 0, threshold = 0.1;
    rt_sdl_options so;
    rt_sdl_scene sc;
    rt_sdl_error err;
    rt_status st;
    struct stat sb;
    tool_render r;
    double t0, t1, t2, t3;
    float *rgb = NULL;
    unsigned char *bytes = NULL;
    int is_pfm = 0, banded = 0, band_rows = RT_RENDER_TOOL_BAND;
    int a;

    for (a = 1; a < argc; a++) {
        const char *o = argv[a];
        const char *v = a + 1 < argc ? argv[a + 1] : NULL;
#define NEED() do { if (v == NULL) { rc = bad("option %s needs a value", o); goto done; } a++; } while (0)
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            usage(stdout);
            goto done;
        } else if (!strcmp(o, "-o") || !strcmp(o, "--output")) {
            NEED(); out_path = v;
        } else if (!strcmp(o, "-W") || !strcmp(o, "--width")) {
            NEED(); if (!parse_int(v, 1, 1 << 16, &width)) { rc = bad("bad width '%s'", v); goto done; }
        } else if (!strcmp(o, "-H") || !strcmp(o, "--height")) {
            NEED(); if (!parse_int(v, 1, 1 << 16, &height)) { rc = bad("bad height '%s'", v); goto done; }
        } else if (!strcmp(o, "--aa")) {
            NEED(); if (!parse_int(v, 1, 64, &aa)) { rc = bad("bad --aa '%s' (1..64)", v); goto done; }
        } else if (!strcmp(o, "--adaptive")) {
            NEED();
            if (!parse_double(v, &threshold) || threshold < 0) { rc = bad("bad --adaptive threshold '%s'", v); goto done; }
            adaptive = 1;
        } else if (!strcmp(o, "--block")) {
            NEED(); if (!parse_int(v, 1, 1 << 16, &block)) { rc = bad("bad --block '%s'", v); goto done; }
        } else if (!strcmp(o, "--threads")) {
            NEED(); if (!parse_int(v, 1, 1024, &threads)) { rc = bad("bad --threads '%s'", v); goto done; }
        } else if (!strcmp(o, "--depth")) {
            NEED(); if (!parse_int(v, 1, RT_MAX_TRACE_DEPTH, &depth)) { rc = bad("bad --depth '%s'", v); goto done; }
        } else if (!strcmp(o, "--gamma")) {
            NEED(); if (!parse_double(v, &gamma) || !(gamma > 0)) { rc = bad("bad --gamma '%s'", v); goto done; }
        } else if (!strcmp(o, "--stats")) {
            stats = 1;
        } else if (!strcmp(o, "-L") || !strcmp(o, "--include") || !strncmp(o, "-L", 2)) {
            const char *d;
            if (o[1] == 'L' && o[2] != '\0') d = o + 2;
            else { NEED(); d = v; }
            if (ninc == MAX_LIST) { rc = bad("too many -L options (%s)", d); goto done; }
            incs[ninc++] = d;
        } else if (!strcmp(o, "-D") || (!strncmp(o, "-D", 2) && o[2] != '\0')) {
            const char *d, *eq;
            size_t n;
            if (o[2] != '\0') d = o + 2;
            else { NEED(); d = v; }
            eq = strchr(d, '=');
            if (eq == NULL || eq == d) { rc = bad("-D needs NAME=VALUE, got '%s'", d); goto done; }
            if (ndef == MAX_LIST) { rc = bad("too many -D options (%s)", d); goto done; }
            n = (size_t)(eq - d);
            def_buf[ndef] = malloc(n + 1);
            if (def_buf[ndef] == NULL) { fprintf(stderr, "rt-render: out of memory\n"); rc = 3; goto done; }
            memcpy(def_buf[ndef], d, n);
            def_buf[ndef][n] = '\0';
            if (!parse_double(eq + 1, &def_values[ndef])) {
                free(def_buf[ndef]);
                rc = bad("-D value is not a number: '%s'", d);
                goto done;
            }
            def_names[ndef] = def_buf[ndef];
            ndef++;
        } else if (o[0] == '-' && o[1] != '\0') {
            rc = bad("unknown option '%s'", o);
            goto done;
        } else if (scene_path == NULL) {
            scene_path = o;
        } else {
            rc = bad("more than one scene file ('%s')", o);
            goto done;
        }
#undef NEED
    }
    if (scene_path == NULL) { rc = bad("no scene file given%s", ""); goto done; }
    if (out_path == NULL) { rc = bad("no output file given (-o OUT.png)%s", ""); goto done; }
    {
        const char *dot = strrchr(out_path, '.');
        if (dot == NULL || (strcmp(dot, ".png") && strcmp(dot, ".ppm") && strcmp(dot, ".pfm") &&
                            strcmp(dot, ".PNG") && strcmp(dot, ".PPM") && strcmp(dot, ".PFM"))) {
            rc = bad("the output must end in .png, .ppm or .pfm: '%s'", out_path);
            goto done;
        }
        if ((!strcmp(dot, ".png") || !strcmp(dot, ".PNG")) && !rt_image_png_supported()) {
            fprintf(stderr, "rt-render: this build cannot write PNG (no libpng); use .ppm or .pfm\n");
            rc = 2;
            goto done;
        }
    }
    if ((size_t)width * (size_t)height > RT_MAX_PIXELS) { rc = bad("image too large%s", ""); goto done; }
    if (block > (width > height ? width : height)) { rc = bad("--block is larger than the image%s", ""); goto done; }
    if (stat(POVRAY_INCLUDE_DIR, &sb) == 0 && S_ISDIR(sb.st_mode))
        incs[ninc++] = POVRAY_INCLUDE_DIR;

    rt_sdl_options_init(&so);
    so.image_width = width;
    so.image_height = height;
    so.include_dirs = incs;
    so.include_dir_count = ninc;
    so.define_names = def_names;
    so.define_values = def_values;
    so.define_count = ndef;

    t0 = now();
    st = rt_sdl_load_file(scene_path, &so, &sc, &err);
    t1 = now();
    if (st != RT_OK) {
        fprintf(stderr, "%s\n", err.message);
        rc = (err.kind == RT_SDL_ERR_IO && err.line == 0) ? 3 :
             err.kind == RT_SDL_ERR_MEMORY ? 3 : 1;
        goto done;
    }
    if (depth > 0 && rt_scene_set_trace_limits(sc.scene, depth, 1.0 / 255.0) != RT_OK) {
        fprintf(stderr, "rt-render: cannot set --depth %d\n", depth);
        rc = 2;
        goto release;
    }
    /* the BVH build uses the render's threads too (same tree either way) */
    st = rt_scene_set_build_threads(sc.scene, threads);
    if (st == RT_OK)
        st = rt_scene_commit(sc.scene);
    t2 = now();
    if (st != RT_OK) {
        fprintf(stderr, "rt-render: %s: cannot prepare the scene: %s\n", scene_path, rt_status_string(st));
        rc = 1;
        goto release;
    }
    {
        const char *dot = strrchr(out_path, '.');
        is_pfm = !strcmp(dot, ".pfm") || !strcmp(dot, ".PFM");
    }
    /* one ray per pixel or block into an 8-bit file: band by band, each
     * thread through its own band buffer */
    banded = !is_pfm && aa <= 1;
    band_rows = (RT_RENDER_TOOL_BAND + block - 1) / block * block;
    if (band_rows > height)
        band_rows = height;
    if (banded)
        bytes = image_alloc((size_t)width * (size_t)height * 3);
    else
        rgb = image_alloc((size_t)width * (size_t)height * 3 * sizeof *rgb);
    if (banded ? bytes == NULL : rgb == NULL) {
        fprintf(stderr, "rt-render: out of memory for a %dx%d image\n", width, height);
        rc = 3;
        goto release;
    }
    memset(&r, 0, sizeof r);
    r.scene = sc.scene;
    r.cam = &sc.camera;
    r.width = width;
    r.height = height;
    r.aa = aa;
    r.adaptive = adaptive;
    r.threshold = threshold;
    r.block = aa > 1 ? 1 : block;
    r.threads = threads;
    r.progress = isatty(2);
    r.rgb = rgb;
    r.bytes = banded ? bytes : NULL;
    r.band_rows = band_rows;
    r.transfer = gamma > 0 ? RT_TRANSFER_LINEAR : RT_TRANSFER_SRGB;
    r.gamma = gamma;
    st = tool_render_run(&r);
    t3 = now();
    if (st != RT_OK) {
        fprintf(stderr, "rt-render: rendering failed: %s\n", rt_status_string(st));
        rc = 1;
        goto release;
    }
    if (is_pfm && gamma > 0 && fabs(gamma - 1.0) > 1e-12)
        fprintf(stderr, "rt-render: note: PFM is always linear; --gamma ignored\n");
    else if (!banded)
        tool_apply_gamma(rgb, (size_t)width * (size_t)height * 3, gamma);
    st = banded ? rt_image_write_bytes(out_path, bytes, width, height, r.transfer)
                : rt_image_write(out_path, rgb, width, height, r.transfer);
    if (st != RT_OK) {
        fprintf(stderr, "rt-render: cannot write '%s': %s\n", out_path, rt_status_string(st));
        rc = 3;
        goto release;
    }
    if (stats) {
        double rt_s = t3 - t2;
        fprintf(stderr, "scene      %s: %lu objects, %lu lights, %dx%d, aa %d%s\n", scene_path,
                (unsigned long)sc.object_count, (unsigned long)sc.light_count, width, height, aa,
                adaptive ? " adaptive" : "");
        static const char *shape_names[] = {"sphere", "tapered cylinder", "cube", "plane",
                                            "square", "disk", "torus", "boolean"};
        unsigned long long all = r.stats.primary_rays + r.stats.shadow_rays +
                                 r.stats.reflected_rays + r.stats.refracted_rays;
        size_t k;
        fprintf(stderr, "rays       primary %llu, shadow %llu, reflected %llu, refracted %llu",
                (unsigned long long)r.stats.primary_rays, (unsigned long long)r.stats.shadow_rays,
                (unsigned long long)r.stats.reflected_rays, (unsigned long long)r.stats.refracted_rays);
        if (adaptive) fprintf(stderr, " (%llu pixels refined)", r.refined_pixels);
        fprintf(stderr, "\ntests     ");
        for (k = 0; k < sizeof shape_names / sizeof shape_names[0]; k++)
            if (r.stats.shape_tests[k])
                fprintf(stderr, " %s %llu", shape_names[k], (unsigned long long)r.stats.shape_tests[k]);
        fprintf(stderr, "\n");
        fprintf(stderr, "speed      %.0f rays/s (all kinds)\n", rt_s > 0 ? (double)all / rt_s : 0.0);
        fprintf(stderr, "time       parse %.3f s, build %.3f s, render %.3f s (%d thread%s)\n",
                t1 - t0, t2 - t1, rt_s, threads, threads == 1 ? "" : "s");
        fprintf(stderr, "speed      %.0f primary rays/s\n", rt_s > 0 ? (double)r.primary_rays / rt_s : 0.0);
    }
release:
    rt_sdl_scene_release(&sc);
done:
    free(rgb);
    free(bytes);
    for (i = 0; i < ndef; i++)
        free(def_buf[i]);
    return rc;
}
