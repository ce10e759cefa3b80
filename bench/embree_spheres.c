/*
 * embree_spheres.c — bench_embree_spheres: the peer of bench_spheres on
 * Embree 3.  The same spheres_N scene (gen_spheres.py's PRNG, rounded as the
 * .pov file prints it; the floor plane as two triangles ±1000 wide), the same
 * camera rays (rt_camera_ray's formula with POV-Ray's camera, computed in
 * double, handed to Embree in float), two sphere variants:
 *   point  RTC_GEOMETRY_TYPE_SPHERE_POINT, Embree's native sphere
 *   user   RTC_GEOMETRY_TYPE_USER with a double-precision intersect /
 *          occluded callback (what a library of analytic shapes would do)
 * and rays traced one at a time (rtcIntersect1) or in coherent packets of 4,
 * 8 or 16 (2x2, 4x2, 4x4 pixels, RTC_INTERSECT_CONTEXT_FLAG_COHERENT).
 * bench/run.sh takes the best of them as "Embree".
 *
 *   bench_embree_spheres -n N [-W 1920] [-H 1080] [--runs 5] [--threads 1,2]
 *       [--variants point,user] [--packets 1,8,16] [--tests build,primary,shadow]
 *
 * Threads: the device is created with "threads=T" (Embree's own build
 * threads) and rays are traced by T pthreads (the caller plus T-1), rows of
 * packets interleaved.  Lines printed "EMB key=value ...":
 *   build    rtcCommitScene time (median of --runs builds, each a new scene),
 *            bytes per sphere: the Embree memory-monitor callback's net
 *            allocation after commit (vertex buffer + BVH), over N
 *   primary  closest hit of every camera ray (no shading)
 *   shadow   primary + for every hit facing the light an occlusion ray to it
 *            (rtcOccluded*), the rays rt's shading casts
 */
#define _GNU_SOURCE 1
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <time.h>
#include <embree3/rtcore.h>
#include "spheres_layout.h"

#define MAX_RUNS 64
#define MAX_CFG 8
#define PI 3.14159265358979323846

/* ---- scene data (as bench/spheres.c) ------------------------------------- */

typedef struct v3 { double x, y, z; } v3;
static v3 mk(double x, double y, double z) { v3 v; v.x = x; v.y = y; v.z = z; return v; }
static v3 sub(v3 a, v3 b) { return mk(a.x - b.x, a.y - b.y, a.z - b.z); }
static double dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static v3 cross(v3 a, v3 b)
{ return mk(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static v3 unit(v3 a) { double l = sqrt(dot(a, a)); return mk(a.x / l, a.y / l, a.z / l); }

/* rt_camera_ray for POV-Ray's camera of spheres_N.pov (see bench/spheres.c) */
typedef struct camera { v3 eye, u, v, d; double W, H; int width, height; } camera;

static void make_camera(camera *cam, int width, int height)
{
    v3 L = mk(3.0, 2.6, -5.2), A = mk(0, -0.25, 0);
    v3 D = unit(sub(A, L)), R = unit(cross(mk(0, 1, 0), D)), U = unit(cross(D, R));
    double aspect = (double)width / height, half_h = tan(0.5 * 45.0 * PI / 180.0) / aspect;
    double va = 2.0 * atan(half_h) * 180.0 / PI;
    cam->eye = L;
    cam->u = R;
    cam->v = U;
    cam->d = D;
    cam->H = tan(0.5 * va * PI / 180.0);
    cam->W = cam->H * aspect;
    cam->width = width;
    cam->height = height;
}

static v3 camera_dir(const camera *c, double x, double y)
{
    double a = c->W * (2.0 * x / c->width - 1.0), b = c->H * (1.0 - 2.0 * y / c->height);
    return mk(c->d.x + a * c->u.x + b * c->v.x, c->d.y + a * c->u.y + b * c->v.y,
              c->d.z + a * c->u.z + b * c->v.z);
}

static const double LIGHT[3] = {5, 8, -6};

/* ---- memory monitor -------------------------------------------------------- */

static long long mem_now, mem_peak;

static bool memory_monitor(void *user, ssize_t bytes, bool post)
{
    long long cur;
    (void)user;
    (void)post;
    cur = __atomic_add_fetch(&mem_now, (long long)bytes, __ATOMIC_RELAXED);
    if (cur > __atomic_load_n(&mem_peak, __ATOMIC_RELAXED))
        __atomic_store_n(&mem_peak, cur, __ATOMIC_RELAXED);
    return true;
}

/* ---- user-geometry sphere, double precision --------------------------------- */

typedef struct user_spheres { const double *c; double r; } user_spheres;

static void user_bounds(const struct RTCBoundsFunctionArguments *args)
{
    const user_spheres *s = args->geometryUserPtr;
    const double *c = s->c + 3 * (size_t)args->primID;
    struct RTCBounds *b = args->bounds_o;
    b->lower_x = (float)(c[0] - s->r) - 1e-6f;
    b->lower_y = (float)(c[1] - s->r) - 1e-6f;
    b->lower_z = (float)(c[2] - s->r) - 1e-6f;
    b->upper_x = (float)(c[0] + s->r) + 1e-6f;
    b->upper_y = (float)(c[1] + s->r) + 1e-6f;
    b->upper_z = (float)(c[2] + s->r) + 1e-6f;
}

/* SoA access into an RTCRayHitN / RTCRayN of N lanes */
#define RF(p, N, k, i) (((float *)(p))[(k) * (N) + (i)])
#define RU(p, N, k, i) (((unsigned *)(p))[(k) * (N) + (i)])
enum { R_OX, R_OY, R_OZ, R_TNEAR, R_DX, R_DY, R_DZ, R_TIME, R_TFAR, R_MASK, R_ID, R_FLAGS };
enum { H_NX = 12, H_NY, H_NZ, H_U, H_V, H_PRIM, H_GEOM, H_INST };

/* Smallest root of |o + t d - c|^2 = r^2 in (tnear, tfar), or -1. */
static double sphere_root(const double *c, double r, const float *ray, unsigned N, unsigned i,
                          v3 *o_out, v3 *d_out)
{
    v3 o = mk(RF(ray, N, R_OX, i), RF(ray, N, R_OY, i), RF(ray, N, R_OZ, i));
    v3 d = mk(RF(ray, N, R_DX, i), RF(ray, N, R_DY, i), RF(ray, N, R_DZ, i));
    v3 oc = sub(o, mk(c[0], c[1], c[2]));
    double a = dot(d, d), b = dot(oc, d), cc = dot(oc, oc) - r * r;
    double disc = b * b - a * cc, sq, t;
    double tnear = RF(ray, N, R_TNEAR, i), tfar = RF(ray, N, R_TFAR, i);
    *o_out = o;
    *d_out = d;
    if (disc < 0)
        return -1;
    sq = sqrt(disc);
    /* numerically stable pair of roots */
    {
        double q = b > 0 ? -(b + sq) : -(b - sq);
        double t0 = q / a, t1 = cc / q;
        if (t0 > t1) { double x = t0; t0 = t1; t1 = x; }
        t = t0 > tnear ? t0 : t1;
    }
    return t > tnear && t < tfar ? t : -1;
}

static void user_intersect(const struct RTCIntersectFunctionNArguments *args)
{
    const user_spheres *s = args->geometryUserPtr;
    const double *c = s->c + 3 * (size_t)args->primID;
    unsigned N = args->N, i;
    float *rh = (float *)args->rayhit;
    for (i = 0; i < N; i++) {
        v3 o, d;
        double t;
        if (args->valid[i] != -1)
            continue;
        t = sphere_root(c, s->r, rh, N, i, &o, &d);
        if (t < 0)
            continue;
        RF(rh, N, R_TFAR, i) = (float)t;
        RF(rh, N, H_NX, i) = (float)(o.x + t * d.x - c[0]);
        RF(rh, N, H_NY, i) = (float)(o.y + t * d.y - c[1]);
        RF(rh, N, H_NZ, i) = (float)(o.z + t * d.z - c[2]);
        RF(rh, N, H_U, i) = 0;
        RF(rh, N, H_V, i) = 0;
        RU(rh, N, H_PRIM, i) = args->primID;
        RU(rh, N, H_GEOM, i) = args->geomID;
        RU(rh, N, H_INST, i) = args->context->instID[0];
    }
}

static void user_occluded(const struct RTCOccludedFunctionNArguments *args)
{
    const user_spheres *s = args->geometryUserPtr;
    const double *c = s->c + 3 * (size_t)args->primID;
    unsigned N = args->N, i;
    float *r = (float *)args->ray;
    for (i = 0; i < N; i++) {
        v3 o, d;
        if (args->valid[i] != -1)
            continue;
        if (sphere_root(c, s->r, r, N, i, &o, &d) >= 0)
            RF(r, N, R_TFAR, i) = -INFINITY;
    }
}

/* ---- scene ------------------------------------------------------------------ */

enum { VAR_POINT, VAR_USER };
static const char *const VARIANT_NAME[] = {"point", "user"};

static RTCScene build_scene(RTCDevice dev, int variant, long n, const double *c, double r,
                            user_spheres *us, unsigned *plane_id, double *t_commit)
{
    RTCScene scene = rtcNewScene(dev);
    RTCGeometry g;
    float *vb;
    unsigned *ib;
    struct timespec t0, t1;
    long i;
    /* the floor y = -1.05: two triangles */
    g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                 3 * sizeof(float), 4);
    ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                 3 * sizeof(unsigned), 2);
    {
        static const float X[4] = {-1000, 1000, 1000, -1000}, Z[4] = {-1000, -1000, 1000, 1000};
        int k;
        for (k = 0; k < 4; k++) {
            vb[3 * k] = X[k];
            vb[3 * k + 1] = -1.05f;
            vb[3 * k + 2] = Z[k];
        }
        ib[0] = 0; ib[1] = 1; ib[2] = 2;
        ib[3] = 0; ib[4] = 2; ib[5] = 3;
    }
    rtcCommitGeometry(g);
    *plane_id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);

    if (variant == VAR_POINT) {
        g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                     4 * sizeof(float), (size_t)n);
        for (i = 0; i < n; i++) {
            vb[4 * i] = (float)c[3 * i];
            vb[4 * i + 1] = (float)c[3 * i + 1];
            vb[4 * i + 2] = (float)c[3 * i + 2];
            vb[4 * i + 3] = (float)r;
        }
    } else {
        us->c = c;
        us->r = r;
        g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, (unsigned)n);
        rtcSetGeometryUserData(g, us);
        rtcSetGeometryBoundsFunction(g, user_bounds, NULL);
        rtcSetGeometryIntersectFunction(g, user_intersect);
        rtcSetGeometryOccludedFunction(g, user_occluded);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    rtcCommitScene(scene);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    *t_commit = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    return scene;
}

/* ---- tracing ------------------------------------------------------------------- */

typedef struct job {
    RTCScene scene;
    const camera *cam;
    unsigned plane_id;
    int packet, shadows, tid, nthreads;
    long sphere_hits, plane_hits, shadow_rays;
} job;

static void intersect_n(int P, const int *valid, RTCScene s, struct RTCIntersectContext *ctx,
                        void *rh)
{
    switch (P) {
    case 1: rtcIntersect1(s, ctx, rh); break;
    case 4: rtcIntersect4(valid, s, ctx, rh); break;
    case 8: rtcIntersect8(valid, s, ctx, rh); break;
    default: rtcIntersect16(valid, s, ctx, rh); break;
    }
}

static void occluded_n(int P, const int *valid, RTCScene s, struct RTCIntersectContext *ctx,
                       void *r)
{
    switch (P) {
    case 1: rtcOccluded1(s, ctx, r); break;
    case 4: rtcOccluded4(valid, s, ctx, r); break;
    case 8: rtcOccluded8(valid, s, ctx, r); break;
    default: rtcOccluded16(valid, s, ctx, r); break;
    }
}

static void *trace_thread(void *arg)
{
    job *j = arg;
    const camera *cam = j->cam;
    int P = j->packet;
    int pw = P == 16 ? 4 : P == 8 ? 4 : P == 4 ? 2 : 1, ph = P / pw;
    int trow, x0, i;
    struct RTCIntersectContext ctx;
    /* 64-byte aligned room for an RTCRayHit16 (20 fields x 16 lanes) */
    static const size_t BUF_FLOATS = 20 * 16;
    void *rhp = NULL, *srp = NULL;
    float *rh, *sr;
    /* Embree loads the valid masks as vectors: keep them 64-byte aligned */
    union { int v[16]; double align_[8]; } RTC_ALIGN(64) valid_u, svalid_u;
    int *valid = valid_u.v, *svalid = svalid_u.v;
    if (posix_memalign(&rhp, 64, BUF_FLOATS * sizeof(float)) != 0 ||
        posix_memalign(&srp, 64, BUF_FLOATS * sizeof(float)) != 0) {
        fprintf(stderr, "bench_embree_spheres: out of memory\n");
        exit(1);
    }
    rh = rhp;
    sr = srp;
    rtcInitIntersectContext(&ctx);
    if (P > 1)
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (trow = j->tid * ph; trow < cam->height; trow += j->nthreads * ph)
        for (x0 = 0; x0 < cam->width; x0 += pw) {
            int any_shadow = 0;
            for (i = 0; i < P; i++) {
                int x = x0 + i % pw, y = trow + i / pw;
                v3 d;
                valid[i] = x < cam->width && y < cam->height ? -1 : 0;
                d = camera_dir(cam, x + 0.5, y + 0.5);
                RF(rh, P, R_OX, i) = (float)cam->eye.x;
                RF(rh, P, R_OY, i) = (float)cam->eye.y;
                RF(rh, P, R_OZ, i) = (float)cam->eye.z;
                RF(rh, P, R_TNEAR, i) = 0;
                RF(rh, P, R_DX, i) = (float)d.x;
                RF(rh, P, R_DY, i) = (float)d.y;
                RF(rh, P, R_DZ, i) = (float)d.z;
                RF(rh, P, R_TIME, i) = 0;
                RF(rh, P, R_TFAR, i) = INFINITY;
                RU(rh, P, R_MASK, i) = ~0u;
                RU(rh, P, R_ID, i) = 0;
                RU(rh, P, R_FLAGS, i) = 0;
                RU(rh, P, H_GEOM, i) = RTC_INVALID_GEOMETRY_ID;
                RU(rh, P, H_INST, i) = RTC_INVALID_GEOMETRY_ID;
            }
            intersect_n(P, valid, j->scene, &ctx, rh);
            for (i = 0; i < P; i++) {
                unsigned gid = RU(rh, P, H_GEOM, i);
                svalid[i] = 0;
                if (valid[i] != -1 || gid == RTC_INVALID_GEOMETRY_ID)
                    continue;
                if (gid == j->plane_id)
                    j->plane_hits++;
                else
                    j->sphere_hits++;
                if (j->shadows) {
                    float t = RF(rh, P, R_TFAR, i);
                    float px = RF(rh, P, R_OX, i) + t * RF(rh, P, R_DX, i);
                    float py = RF(rh, P, R_OY, i) + t * RF(rh, P, R_DY, i);
                    float pz = RF(rh, P, R_OZ, i) + t * RF(rh, P, R_DZ, i);
                    float nx = RF(rh, P, H_NX, i), ny = RF(rh, P, H_NY, i), nz = RF(rh, P, H_NZ, i);
                    float lx = (float)LIGHT[0] - px, ly = (float)LIGHT[1] - py,
                          lz = (float)LIGHT[2] - pz;
                    /* the normal turned toward the viewer, as rt_shade does */
                    if (nx * RF(rh, P, R_DX, i) + ny * RF(rh, P, R_DY, i) +
                        nz * RF(rh, P, R_DZ, i) > 0) {
                        nx = -nx; ny = -ny; nz = -nz;
                    }
                    if (nx * lx + ny * ly + nz * lz <= 0)
                        continue;
                    svalid[i] = -1;
                    any_shadow = 1;
                    RF(sr, P, R_OX, i) = px;
                    RF(sr, P, R_OY, i) = py;
                    RF(sr, P, R_OZ, i) = pz;
                    RF(sr, P, R_TNEAR, i) = 1e-4f;
                    RF(sr, P, R_DX, i) = lx;
                    RF(sr, P, R_DY, i) = ly;
                    RF(sr, P, R_DZ, i) = lz;
                    RF(sr, P, R_TIME, i) = 0;
                    RF(sr, P, R_TFAR, i) = 1.0f;
                    RU(sr, P, R_MASK, i) = ~0u;
                    RU(sr, P, R_ID, i) = 0;
                    RU(sr, P, R_FLAGS, i) = 0;
                }
            }
            if (any_shadow) {
                if (P == 1)
                    j->shadow_rays++;
                else
                    for (i = 0; i < P; i++)
                        j->shadow_rays += svalid[i] == -1;
                occluded_n(P, svalid, j->scene, &ctx, sr);
            }
        }
    free(rh);
    free(sr);
    return NULL;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double trace_image(RTCScene scene, const camera *cam, unsigned plane_id, int packet,
                          int shadows, int threads, long *sh, long *ph, long *shadow_rays)
{
    job jobs[64];
    pthread_t tids[64];
    double t0 = now();
    int i;
    for (i = 0; i < threads; i++) {
        memset(&jobs[i], 0, sizeof jobs[i]);
        jobs[i].scene = scene;
        jobs[i].cam = cam;
        jobs[i].plane_id = plane_id;
        jobs[i].packet = packet;
        jobs[i].shadows = shadows;
        jobs[i].tid = i;
        jobs[i].nthreads = threads;
    }
    for (i = 1; i < threads; i++)
        if (pthread_create(&tids[i], NULL, trace_thread, &jobs[i]) != 0) {
            fprintf(stderr, "bench_embree_spheres: pthread_create failed\n");
            exit(1);
        }
    trace_thread(&jobs[0]);
    for (i = 1; i < threads; i++)
        pthread_join(tids[i], NULL);
    *sh = *ph = *shadow_rays = 0;
    for (i = 0; i < threads; i++) {
        *sh += jobs[i].sphere_hits;
        *ph += jobs[i].plane_hits;
        *shadow_rays += jobs[i].shadow_rays;
    }
    return now() - t0;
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

static int parse_list(const char *s, int *out, int max)
{
    int n = 0;
    while (*s && n < max) {
        char *end;
        long v = strtol(s, &end, 10);
        if (end == s)
            return -1;
        out[n++] = (int)v;
        s = *end == ',' ? end + 1 : end;
    }
    return n;
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_embree_spheres -n N [-W w] [-H h] [--runs R] [--threads 1,2]\n"
                    "       [--variants point,user] [--packets 1,4,8,16] [--tests build,primary,shadow]\n");
    exit(2);
}

static void error_handler(void *user, enum RTCError code, const char *str)
{
    (void)user;
    fprintf(stderr, "bench_embree_spheres: Embree error %d: %s\n", (int)code, str);
    exit(1);
}

int main(int argc, char **argv)
{
    long n = 100;
    int width = 1920, height = 1080, runs = 5;
    int threads[MAX_CFG] = {1, 2}, nthreads = 2, packets[MAX_CFG] = {1, 8, 16}, npackets = 3;
    const char *variants = "point,user", *tests = "build,primary,shadow";
    double *centres, radius;
    camera cam;
    int i, ti, v;

    for (i = 1; i < argc; i += 2) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (val == NULL)
            usage();
        if (!strcmp(a, "-n")) n = atol(val);
        else if (!strcmp(a, "-W")) width = atoi(val);
        else if (!strcmp(a, "-H")) height = atoi(val);
        else if (!strcmp(a, "--runs")) runs = atoi(val);
        else if (!strcmp(a, "--threads")) nthreads = parse_list(val, threads, MAX_CFG);
        else if (!strcmp(a, "--packets")) npackets = parse_list(val, packets, MAX_CFG);
        else if (!strcmp(a, "--variants")) variants = val;
        else if (!strcmp(a, "--tests")) tests = val;
        else usage();
    }
    if (n < 1 || width < 1 || height < 1 || runs < 1 || runs > MAX_RUNS || nthreads < 1 ||
        npackets < 1)
        usage();
    for (i = 0; i < nthreads; i++)
        if (threads[i] < 1 || threads[i] > 64)
            usage();
    for (i = 0; i < npackets; i++)
        if (packets[i] != 1 && packets[i] != 4 && packets[i] != 8 && packets[i] != 16)
            usage();
    centres = make_centres(n, &radius);
    if (centres == NULL)
        return 1;
    make_camera(&cam, width, height);

    for (ti = 0; ti < nthreads; ti++) {
        char cfg[64];
        RTCDevice dev;
        int T = threads[ti];
        snprintf(cfg, sizeof cfg, "threads=%d", T);
        dev = rtcNewDevice(cfg);
        if (dev == NULL) {
            fprintf(stderr, "bench_embree_spheres: rtcNewDevice(\"%s\") failed\n", cfg);
            return 1;
        }
        rtcSetDeviceErrorFunction(dev, error_handler, NULL);
        rtcSetDeviceMemoryMonitorFunction(dev, memory_monitor, NULL);
        for (v = 0; v < 2; v++) {
            user_spheres us;
            unsigned plane_id = 0;
            RTCScene scene = NULL;
            double tc[MAX_RUNS];
            long long mem0, mem1 = 0;
            int r, p;
            if (!strstr(variants, VARIANT_NAME[v]))
                continue;
            mem0 = __atomic_load_n(&mem_now, __ATOMIC_RELAXED);
            for (r = 0; r < (strstr(tests, "build") ? runs : 1); r++) {
                if (scene)
                    rtcReleaseScene(scene);
                scene = build_scene(dev, v, n, centres, radius, &us, &plane_id, &tc[r]);
                if (r == 0)
                    mem1 = __atomic_load_n(&mem_now, __ATOMIC_RELAXED);
            }
            if (strstr(tests, "build"))
                printf("EMB n=%ld test=build variant=%s threads=%d runs=%d commit_median_s=%.6f "
                       "bytes_per_object=%.1f mem_source=embree-memory-monitor\n",
                       n, VARIANT_NAME[v], T, runs, median(tc, runs),
                       (double)(mem1 - mem0) / (double)n);
            fflush(stdout);
            for (p = 0; p < npackets; p++) {
                int shadows;
                for (shadows = 0; shadows < 2; shadows++) {
                    double s[MAX_RUNS], med, rays = (double)width * height;
                    long sh = 0, ph = 0, srays = 0;
                    if (!strstr(tests, shadows ? "shadow" : "primary"))
                        continue;
                    trace_image(scene, &cam, plane_id, packets[p], shadows, T, &sh, &ph, &srays);
                    for (r = 0; r < runs; r++)
                        s[r] = trace_image(scene, &cam, plane_id, packets[p], shadows, T, &sh,
                                           &ph, &srays);
                    med = median(s, runs);
                    printf("EMB n=%ld test=%s variant=%s packet=%d threads=%d median_s=%.6f "
                           "min_s=%.6f runs=%d rays=%.0f mrays_s=%.4f ns_ray=%.2f "
                           "sphere_hits=%ld plane_hits=%ld shadow_rays=%ld\n",
                           n, shadows ? "shadow" : "primary", VARIANT_NAME[v], packets[p], T,
                           med, s[0], runs, rays, rays / med * 1e-6, med / rays * 1e9, sh, ph,
                           srays);
                    fflush(stdout);
                }
            }
            rtcReleaseScene(scene);
        }
        rtcReleaseDevice(dev);
    }
    free(centres);
    return 0;
}
