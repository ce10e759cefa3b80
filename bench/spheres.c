/*
 * spheres.c — bench_spheres: the spheres_N scene of
 * ../shared/scenes/gen_spheres.py built through rt's C API (same PRNG, same
 * layout, camera, light, floor and finishes as the .pov the script writes),
 * timed.  Run by bench/run.sh; usable on its own:
 *
 *   bench_spheres -n N [-W 1920] [-H 1080] [--runs 5] [--threads 1,2]
 *                 [--tests build,primary,closest,shadow,depth1]
 *                 [--budget 60] [--ppm out.ppm]
 *
 * Tests (each printed as one line "RT key=value ...", medians of --runs):
 *   build    creating + adding the N+1 objects, and rt_scene_commit (the
 *            acceleration structure, when there is one), timed separately;
 *            heap bytes per object from glibc mallinfo2() (uordblks+hblkhd,
 *            in-use bytes, before the first object and after commit; the
 *            commit part may be negative when commit repacks the objects) and
 *            the getrusage max-RSS delta of the first build, and (when rt has
 *            rt_set_allocator) the exact bytes rt holds after commit, counted
 *            by a wrapping allocator installed before anything else.
 *   primary  rt_render of an emissive-only version of the scene (every
 *            surface emissive = its pigment, no ambient/diffuse/specular, no
 *            lights): one closest hit per pixel and nothing else.
 *   closest  a bare loop over the same camera rays calling
 *            rt_scene_closest_hit (rows interleaved over pthreads), no
 *            shading: what "primary" must come within 10% of.
 *   shadow   rt_render of the scene as POV-Ray renders it: ambient 0.1,
 *            diffuse 0.7, specular 0.3 roughness 0.02, one light, shadows
 *            (primary + shadow rays).  No reflective or transparent material.
 *   frame    (for whole-process timing from outside) build, commit and one
 *            "shadow" frame with the last --threads value; prints nothing.
 *   depth1   "shadow" with rt_scene_set_trace_limits(1, ...): a render that
 *            can spawn no secondary ray at all.  shadow/depth1 near 1.0 shows
 *            that an opaque scene pays nothing for the secondary-ray code.
 * rays counted are camera rays (one per pixel).  Before timing a render the
 * frame time is estimated from a block_size-16 probe (one ray per 16x16
 * block over the whole image); a frame estimated above --budget seconds is
 * not run and printed as skipped.
 *
 * --ppm writes the POV-Ray-equivalent ("shadow") image, linear bytes (POV-Ray
 * with File_Gamma=1.0), and exits: bench/run.sh compares it with POV-Ray's.
 */
#define _GNU_SOURCE 1 /* mallinfo2 (glibc >= 2.33), clock_gettime */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
#  include <malloc.h>
#  define HAVE_MALLINFO2 1
#endif
#include "rt/rt.h"
#include "rt/image.h"
#include "spheres_layout.h"

#define MAX_RUNS 64
#define MAX_THREAD_CONFIGS 8

/* ---- the scene of gen_spheres.py ------------------------------------------ */

static const double PALETTE[8][3] = {
    {0.90, 0.20, 0.20}, {0.20, 0.80, 0.20}, {0.20, 0.40, 0.90}, {0.90, 0.80, 0.20},
    {0.80, 0.30, 0.80}, {0.20, 0.80, 0.80}, {0.95, 0.55, 0.15}, {0.75, 0.75, 0.75}};

/* POV-Ray's camera { location L look_at A right x*W/H angle 45 }: the
 * left-handed frame set directly (see rt/camera.h and the scenes README). */
static void pov_camera(rt_camera *cam, int width, int height)
{
    rt_vec3 L = rt_vec3_make(3.0, 2.6, -5.2), A = rt_vec3_make(0, -0.25, 0);
    rt_vec3 D = rt_vec3_normalize(rt_vec3_sub(A, L));
    rt_vec3 R = rt_vec3_normalize(rt_vec3_cross(rt_vec3_make(0, 1, 0), D));
    rt_vec3 U = rt_vec3_normalize(rt_vec3_cross(D, R));
    double aspect = (double)width / height;
    double half_h = tan(0.5 * 45.0 * 3.14159265358979323846 / 180.0) / aspect;
    cam->eye = L;
    cam->u = R;
    cam->v = U;
    cam->n = rt_vec3_neg(D);
    cam->aspect = aspect;
    cam->view_angle = 2.0 * atan(half_h) * 180.0 / 3.14159265358979323846;
}

enum { SCENE_EMISSIVE, SCENE_POV };

static rt_material pov_material(const double rgb[3], int kind, double ambient,
                                double diffuse, double specular, double roughness)
{
    rt_material m;
    rt_color pig = rt_color_make(rgb[0], rgb[1], rgb[2]);
    rt_material_init(&m);
    if (kind == SCENE_EMISSIVE) {
        m.emissive = pig;
        m.ambient = m.diffuse = m.specular = rt_color_make(0, 0, 0);
        m.shininess = 0;
    } else {
        m.emissive = rt_color_make(0, 0, 0);
        m.ambient = rt_color_scale(pig, ambient);
        m.diffuse = rt_color_scale(pig, diffuse);
        m.specular = rt_color_make(specular, specular, specular);
        m.shininess = specular > 0 ? 1.0 / roughness : 0;
    }
    return m;
}

static int check(rt_status st, const char *what)
{
    if (st != RT_OK) {
        fprintf(stderr, "bench_spheres: %s: %s\n", what, rt_status_string(st));
        exit(1);
    }
    return 0;
}

/* Builds the scene (not committed); *plane_out gets the floor object. */
static rt_scene *build_scene(long n, const double *c, double r, int kind,
                             const rt_object **plane_out)
{
    rt_scene *scene;
    rt_object *o;
    rt_material mats[8], floor_m;
    static const double grey[3] = {0.6, 0.6, 0.6};
    rt_mat4 rot, tr, m;
    long i;
    int k;
    check(rt_scene_create(&scene), "rt_scene_create");
    /* commit builds on every core, like Embree's default device */
    check(rt_scene_set_build_threads(scene, 0), "rt_scene_set_build_threads");
    check(rt_scene_set_background(scene, rt_color_make(0.10, 0.10, 0.15)), "background");
    if (kind == SCENE_POV) {
        rt_light light;
        light.position = rt_vec3_make(5, 8, -6);
        light.color = rt_color_make(1, 1, 1);
        check(rt_scene_add_light(scene, &light), "add light");
        check(rt_scene_set_ambient(scene, rt_color_make(1, 1, 1)), "ambient");
    }
    /* plane { y, -1.05 }: the generic plane z = 0 (normal +z) turned to
     * normal +y (rotation by -90 degrees about x), moved down 1.05 */
    check(rt_object_create_plane(&o), "plane");
    rot = rt_mat4_rotate(rt_vec3_make(1, 0, 0), -0.5 * 3.14159265358979323846);
    tr = rt_mat4_translate(rt_vec3_make(0, -1.05, 0));
    m = rt_mat4_mul(&tr, &rot);
    check(rt_object_set_transform(o, &m), "plane transform");
    floor_m = pov_material(grey, kind, 0.1, 0.7, 0.0, 1.0);
    check(rt_object_set_material(o, &floor_m), "plane material");
    check(rt_scene_add_object(scene, o), "add plane");
    *plane_out = o;
    for (k = 0; k < 8; k++)
        mats[k] = pov_material(PALETTE[k], kind, 0.1, 0.7, 0.3, 0.02);
    for (i = 0; i < n; i++) {
        rt_mat4 t, s;
        check(rt_object_create_sphere(&o), "sphere");
        t = rt_mat4_translate(rt_vec3_make(c[3 * i], c[3 * i + 1], c[3 * i + 2]));
        s = rt_mat4_scale(rt_vec3_make(r, r, r));
        m = rt_mat4_mul(&t, &s);
        check(rt_object_set_transform(o, &m), "sphere transform");
        check(rt_object_set_material(o, &mats[i % 8]), "sphere material");
        check(rt_scene_add_object(scene, o), "add sphere");
    }
    return scene;
}

/* ---- timing ---------------------------------------------------------------- */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static size_t heap_in_use(void)
{
#ifdef HAVE_MALLINFO2
    struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
#else
    return 0;
#endif
}

static long max_rss_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

/* rt's own allocations, counted through rt_set_allocator (rt/alloc.h, when
 * this rt has it): exact bytes rt holds, including its block headers. */
#ifdef RT_ALLOC_H
#  define HAVE_RT_ALLOCATOR 1
static rt_alloc_fn base_alloc;
static void *base_alloc_user;
static long long rt_live, rt_peak;

static void *counting_alloc(void *user, void *ptr, size_t old_size, size_t new_size)
{
    void *r = base_alloc(base_alloc_user, ptr, old_size, new_size);
    long long d = 0, cur;
    (void)user;
    if (new_size == 0)
        d = ptr ? -(long long)old_size : 0;
    else if (r != NULL)
        d = (long long)new_size - (ptr ? (long long)old_size : 0);
    cur = __atomic_add_fetch(&rt_live, d, __ATOMIC_RELAXED);
    if (cur > __atomic_load_n(&rt_peak, __ATOMIC_RELAXED))
        __atomic_store_n(&rt_peak, cur, __ATOMIC_RELAXED);
    return r;
}
#endif

static long long rt_bytes_live(void)
{
#ifdef HAVE_RT_ALLOCATOR
    return __atomic_load_n(&rt_live, __ATOMIC_RELAXED);
#else
    return -1;
#endif
}

/* ---- the bare closest-hit loop ------------------------------------------- */

typedef struct loop_job {
    const rt_scene *scene;
    const rt_camera *cam;
    const rt_object *plane;
    int width, height, tid, nthreads, block;
    long sphere_hits, plane_hits;
    double tsum;
} loop_job;

static void *loop_thread(void *arg)
{
    loop_job *j = arg;
    int row, col, B = j->block;
    for (row = j->tid * B; row < j->height; row += j->nthreads * B)
        for (col = 0; col < j->width; col += B) {
            rt_ray ray = rt_camera_ray(j->cam, j->width, j->height,
                                       col + 0.5 * B, row + 0.5 * B);
            rt_hitinfo hit;
            int found = 0;
            rt_scene_closest_hit(j->scene, &ray, &hit, &found);
            if (found) {
                j->tsum += hit.t;
                if (hit.object == j->plane)
                    j->plane_hits++;
                else
                    j->sphere_hits++;
            }
        }
    return NULL;
}

/* One pass of the loop with `threads` threads; block > 1 samples one ray per
 * block (the probe).  Returns seconds; hit counts into *sh, *ph. */
static double closest_loop(const rt_scene *scene, const rt_camera *cam,
                           const rt_object *plane, int width, int height,
                           int threads, int block, long *sh, long *ph)
{
    loop_job jobs[RT_MAX_THREADS];
    pthread_t tids[RT_MAX_THREADS];
    double t0 = now();
    int i;
    *sh = *ph = 0;
    for (i = 0; i < threads; i++) {
        loop_job *j = &jobs[i];
        memset(j, 0, sizeof *j);
        j->scene = scene;
        j->cam = cam;
        j->plane = plane;
        j->width = width;
        j->height = height;
        j->tid = i;
        j->nthreads = threads;
        j->block = block;
    }
    for (i = 1; i < threads; i++)
        if (pthread_create(&tids[i], NULL, loop_thread, &jobs[i]) != 0) {
            fprintf(stderr, "bench_spheres: pthread_create failed\n");
            exit(1);
        }
    loop_thread(&jobs[0]);
    for (i = 1; i < threads; i++)
        pthread_join(tids[i], NULL);
    for (i = 0; i < threads; i++) {
        *sh += jobs[i].sphere_hits;
        *ph += jobs[i].plane_hits;
    }
    return now() - t0;
}

/* ---- renders ------------------------------------------------------------- */

static double render_once(const rt_scene *scene, const rt_camera *cam, int width,
                          int height, int threads, int block, float *rgb,
                          rt_render_stats *stats)
{
    rt_render_options o;
    double t0;
    rt_render_options_init(&o, width, height);
    o.threads = threads;
    o.block_size = block;
    o.stats = stats;
    t0 = now();
    check(rt_render(scene, cam, &o, rgb), "rt_render");
    return now() - t0;
}

static long probe_rays(int width, int height, int block)
{
    return (long)((width + block - 1) / block) * ((height + block - 1) / block);
}

typedef struct config {
    long n;
    int width, height, runs;
    int threads[MAX_THREAD_CONFIGS], nthreads;
    double budget;
} config;

static void print_skip(const config *cf, const char *test, int threads, double est)
{
    printf("RT n=%ld test=%s threads=%d skipped=1 est_frame_s=%.1f budget_s=%.0f\n",
           cf->n, test, threads, est, cf->budget);
    fflush(stdout);
}

static void print_time(const config *cf, const char *test, int threads,
                       double *samples, int runs, const char *extra)
{
    double rays = (double)cf->width * cf->height;
    double med = median(samples, runs);
    printf("RT n=%ld test=%s threads=%d median_s=%.6f min_s=%.6f runs=%d rays=%.0f "
           "mrays_s=%.4f ns_ray=%.2f%s%s\n",
           cf->n, test, threads, med, samples[0], runs, rays, rays / med * 1e-6,
           med / rays * 1e9, extra ? " " : "", extra ? extra : "");
    fflush(stdout);
}

static void time_render(const config *cf, const char *test, const rt_scene *scene,
                        const rt_camera *cam, float *rgb, int threads)
{
    double samples[MAX_RUNS], est;
    rt_render_stats stats;
    char extra[256];
    int r;
    /* probe: one ray per 16x16 block, same rays spread over the image */
    est = render_once(scene, cam, cf->width, cf->height, threads, 16, rgb, NULL) *
          ((double)cf->width * cf->height / (double)probe_rays(cf->width, cf->height, 16));
    if (est > cf->budget) {
        print_skip(cf, test, threads, est);
        return;
    }
    for (r = 0; r < cf->runs; r++) {
        memset(&stats, 0, sizeof stats);
        samples[r] = render_once(scene, cam, cf->width, cf->height, threads, 1, rgb, &stats);
    }
    if (stats.primary_rays == 0)
        snprintf(extra, sizeof extra, "stats=n/a");
    else
        snprintf(extra, sizeof extra,
                 "stats_primary=%llu stats_shadow=%llu stats_reflected=%llu stats_refracted=%llu",
                 (unsigned long long)stats.primary_rays, (unsigned long long)stats.shadow_rays,
                 (unsigned long long)stats.reflected_rays,
                 (unsigned long long)stats.refracted_rays);
    print_time(cf, test, threads, samples, cf->runs, extra);
}

static void time_loop(const config *cf, const rt_scene *scene, const rt_camera *cam,
                      const rt_object *plane, int threads)
{
    double samples[MAX_RUNS], est;
    long sh = 0, ph = 0;
    char extra[128];
    int r;
    est = closest_loop(scene, cam, plane, cf->width, cf->height, threads, 16, &sh, &ph) *
          ((double)cf->width * cf->height / (double)probe_rays(cf->width, cf->height, 16));
    if (est > cf->budget) {
        print_skip(cf, "closest", threads, est);
        return;
    }
    for (r = 0; r < cf->runs; r++)
        samples[r] = closest_loop(scene, cam, plane, cf->width, cf->height, threads, 1,
                                  &sh, &ph);
    snprintf(extra, sizeof extra, "sphere_hits=%ld plane_hits=%ld", sh, ph);
    print_time(cf, "closest", threads, samples, cf->runs, extra);
}

static int has_test(const char *list, const char *name)
{
    size_t len = strlen(name);
    const char *p = list;
    while ((p = strstr(p, name)) != NULL) {
        if ((p == list || p[-1] == ',') && (p[len] == '\0' || p[len] == ','))
            return 1;
        p += len;
    }
    return 0;
}

static void usage(void)
{
    fprintf(stderr,
            "usage: bench_spheres -n N [-W w] [-H h] [--runs R] [--threads 1,2]\n"
            "       [--tests build,primary,closest,shadow,depth1] [--budget sec] [--ppm file]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    config cf;
    const char *tests = "build,primary,closest,shadow,depth1", *ppm = NULL;
    double *centres, radius;
    rt_camera cam;
    float *rgb;
    const rt_object *plane;
    rt_scene *scene;
    int i;

    memset(&cf, 0, sizeof cf);
    cf.n = 100;
    cf.width = 1920;
    cf.height = 1080;
    cf.runs = 5;
    cf.threads[0] = 1;
    cf.threads[1] = 2;
    cf.nthreads = 2;
    cf.budget = 60;
    for (i = 1; i < argc; i += 2) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (v == NULL)
            usage();
        if (!strcmp(a, "-n")) cf.n = atol(v);
        else if (!strcmp(a, "-W")) cf.width = atoi(v);
        else if (!strcmp(a, "-H")) cf.height = atoi(v);
        else if (!strcmp(a, "--runs")) cf.runs = atoi(v);
        else if (!strcmp(a, "--budget")) cf.budget = atof(v);
        else if (!strcmp(a, "--tests")) tests = v;
        else if (!strcmp(a, "--ppm")) ppm = v;
        else if (!strcmp(a, "--threads")) {
            char *end;
            const char *p = v;
            cf.nthreads = 0;
            while (*p && cf.nthreads < MAX_THREAD_CONFIGS) {
                long t = strtol(p, &end, 10);
                if (end == p || t < 1 || t > RT_MAX_THREADS)
                    usage();
                cf.threads[cf.nthreads++] = (int)t;
                p = *end == ',' ? end + 1 : end;
            }
        } else
            usage();
    }
    if (cf.n < 1 || cf.width < 1 || cf.height < 1 || cf.runs < 1 || cf.runs > MAX_RUNS ||
        cf.nthreads < 1)
        usage();

#ifdef HAVE_RT_ALLOCATOR
    rt_get_allocator(&base_alloc, &base_alloc_user);
    check(rt_set_allocator(counting_alloc, NULL), "rt_set_allocator");
#endif
    centres = make_centres(cf.n, &radius);
    rgb = malloc((size_t)cf.width * cf.height * 3 * sizeof *rgb);
    if (centres == NULL || rgb == NULL) {
        fprintf(stderr, "bench_spheres: out of memory\n");
        return 1;
    }
    pov_camera(&cam, cf.width, cf.height);

    if (ppm != NULL) {
        scene = build_scene(cf.n, centres, radius, SCENE_POV, &plane);
        check(rt_scene_commit(scene), "commit");
        render_once(scene, &cam, cf.width, cf.height, cf.threads[cf.nthreads - 1], 1, rgb, NULL);
        check(rt_image_write_ppm(ppm, rgb, cf.width, cf.height, RT_TRANSFER_LINEAR), "write ppm");
        rt_scene_destroy(scene);
        free(rgb);
        free(centres);
        return 0;
    }

    if (has_test(tests, "frame")) {
        /* the whole-process run: build, commit, one frame, no probe */
        scene = build_scene(cf.n, centres, radius, SCENE_POV, &plane);
        check(rt_scene_commit(scene), "commit");
        render_once(scene, &cam, cf.width, cf.height, cf.threads[cf.nthreads - 1], 1, rgb, NULL);
        rt_scene_destroy(scene);
    }

    if (has_test(tests, "build")) {
        double t_add[MAX_RUNS], t_commit[MAX_RUNS];
        size_t heap0 = 0, heap_add = 0, heap_commit = 0;
        long long rt0 = 0, rt1 = 0;
        long rss0 = 0, rss1 = 0;
        int r;
        for (r = 0; r < cf.runs; r++) {
            double t0, t1;
            if (r == 0) {
                heap0 = heap_in_use();
                rss0 = max_rss_kb();
                rt0 = rt_bytes_live();
            }
            t0 = now();
            scene = build_scene(cf.n, centres, radius, SCENE_POV, &plane);
            t1 = now();
            if (r == 0)
                heap_add = heap_in_use();
            check(rt_scene_commit(scene), "commit");
            t_commit[r] = now() - t1;
            t_add[r] = t1 - t0;
            if (r == 0) {
                heap_commit = heap_in_use();
                rss1 = max_rss_kb();
                rt1 = rt_bytes_live();
            }
            rt_scene_destroy(scene);
        }
        printf("RT n=%ld test=build runs=%d add_median_s=%.6f commit_median_s=%.6f "
               "heap_bytes_per_object=%.1f heap_commit_bytes_per_object=%.1f "
               "rss_bytes_per_object=%.1f rt_alloc_bytes_per_object=%.1f mem_source=%s\n",
               cf.n, cf.runs, median(t_add, cf.runs), median(t_commit, cf.runs),
               heap0 || heap_commit ? ((double)heap_commit - (double)heap0) / (double)(cf.n + 1) : -1.0,
               heap0 || heap_commit ? ((double)heap_commit - (double)heap_add) / (double)(cf.n + 1) : -1.0,
               (double)(rss1 - rss0) * 1024.0 / (double)(cf.n + 1),
               rt0 >= 0 ? (double)(rt1 - rt0) / (double)(cf.n + 1) : -1.0,
#ifdef HAVE_MALLINFO2
               "mallinfo2"
#else
               "rss-only"
#endif
        );
        fflush(stdout);
    }

    if (has_test(tests, "primary") || has_test(tests, "closest")) {
        int t;
        scene = build_scene(cf.n, centres, radius, SCENE_EMISSIVE, &plane);
        check(rt_scene_commit(scene), "commit");
        for (t = 0; t < cf.nthreads; t++) {
            if (has_test(tests, "primary"))
                time_render(&cf, "primary", scene, &cam, rgb, cf.threads[t]);
            if (has_test(tests, "closest"))
                time_loop(&cf, scene, &cam, plane, cf.threads[t]);
        }
        rt_scene_destroy(scene);
    }

    if (has_test(tests, "shadow") || has_test(tests, "depth1")) {
        int t;
        scene = build_scene(cf.n, centres, radius, SCENE_POV, &plane);
        check(rt_scene_commit(scene), "commit");
        for (t = 0; t < cf.nthreads; t++)
            if (has_test(tests, "shadow"))
                time_render(&cf, "shadow", scene, &cam, rgb, cf.threads[t]);
        rt_scene_destroy(scene);
        if (has_test(tests, "depth1")) {
            scene = build_scene(cf.n, centres, radius, SCENE_POV, &plane);
            check(rt_scene_set_trace_limits(scene, 1, 1.0 / 255), "trace limits");
            check(rt_scene_commit(scene), "commit");
            time_render(&cf, "depth1", scene, &cam, rgb, cf.threads[0]);
            rt_scene_destroy(scene);
        }
    }
    free(rgb);
    free(centres);
    return 0;
}
