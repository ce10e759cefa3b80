/* rt-render's sampling loop: one ray per pixel (or block) is one call of
 * the core's tiled loop; with anti-aliasing rows are handed out to worker
 * threads and each pixel gets N x N stratified samples jittered by a
 * fixed-seed hash of (pixel, sample) so that output is deterministic for any
 * thread count; adaptive mode takes one centre sample everywhere and then
 * N x N samples where a neighbour differs by more than a threshold. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "render.h"

typedef struct shared {
    tool_render *r;
    pthread_mutex_t lock;
    int next_row, rows_done, total_rows;
    int pass;            /* 0: first pass, 1: adaptive refinement */
    unsigned char *refine;
    unsigned long long rays, rays_total;
    double t0, last_draw;
    rt_status status;
} shared;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t mix(uint64_t x)
{
    x ^= x >> 30; x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27; x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
}

static double jitter(int px, int py, int s, int axis)
{
    uint64_t h = mix(((uint64_t)(unsigned)px << 40) ^ ((uint64_t)(unsigned)py << 16) ^
                     ((uint64_t)(unsigned)s << 2) ^ (uint64_t)axis ^ 0x853c49e6748fea9bULL);
    return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

static rt_status sample(const tool_render *r, double x, double y, rt_color *out,
                        rt_render_stats *stats)
{
    rt_ray ray = rt_camera_ray(r->cam, r->width, r->height, x, y);
    return rt_shade_counted(r->scene, &ray, out, stats);
}

static rt_status pixel_aa(const tool_render *r, int px, int py, float *dst, unsigned long long *rays,
                          rt_render_stats *stats)
{
    int n = r->aa, i, j;
    rt_color sum = rt_color_make(0, 0, 0);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            rt_color c;
            int s = j * n + i;
            double x = px + (i + jitter(px, py, s, 0)) / n;
            double y = py + (j + jitter(px, py, s, 1)) / n;
            rt_status st = sample(r, x, y, &c, stats);
            if (st != RT_OK)
                return st;
            sum = rt_color_add(sum, c);
        }
    *rays += (unsigned long long)n * (unsigned long long)n;
    sum = rt_color_scale(sum, 1.0 / (n * n));
    dst[0] = (float)sum.r;
    dst[1] = (float)sum.g;
    dst[2] = (float)sum.b;
    return RT_OK;
}

static rt_status do_row(shared *sh, int y, unsigned long long *rays, rt_render_stats *stats)
{
    tool_render *r = sh->r;
    int x;
    if (sh->pass == 1) {
        for (x = 0; x < r->width; x++) {
            if (sh->refine[(size_t)y * r->width + x]) {
                rt_status st = pixel_aa(r, x, y, r->rgb + ((size_t)y * r->width + x) * 3, rays, stats);
                if (st != RT_OK)
                    return st;
            }
        }
        return RT_OK;
    }
    /* pass 0 with one ray per pixel is run_whole's */
    for (x = 0; x < r->width; x++) {
        rt_status st = pixel_aa(r, x, y, r->rgb + ((size_t)y * r->width + x) * 3, rays, stats);
        if (st != RT_OK)
            return st;
    }
    return RT_OK;
}

static void draw(shared *sh, int final)
{
    double t = now(), el = t - sh->t0;
    double frac = sh->total_rows ? (double)sh->rows_done / sh->total_rows : 1;
    double rate = el > 0 ? (double)sh->rays / el : 0;
    double eta = frac > 0 ? el * (1 - frac) / frac : 0;
    int bar = (int)(frac * 30), i;
    char line[128];
    if (!final && t - sh->last_draw < 0.1)
        return;
    sh->last_draw = t;
    for (i = 0; i < 30; i++)
        line[i] = i < bar ? '#' : '.';
    line[30] = '\0';
    fprintf(stderr, "\r%s[%s] %5.1f%%  %.3g Mrays/s  ETA %4.0fs ",
            sh->pass ? "refine " : "render ", line, 100 * frac, rate / 1e6, eta);
    if (final)
        fputc('\n', stderr);
    fflush(stderr);
}

static void stats_add(rt_render_stats *to, const rt_render_stats *from)
{
    size_t k;
    to->primary_rays += from->primary_rays;
    to->shadow_rays += from->shadow_rays;
    to->reflected_rays += from->reflected_rays;
    to->refracted_rays += from->refracted_rays;
    for (k = 0; k < sizeof from->shape_tests / sizeof from->shape_tests[0]; k++)
        to->shape_tests[k] += from->shape_tests[k];
}

static void *worker(void *arg)
{
    shared *sh = arg;
    for (;;) {
        int y;
        unsigned long long rays = 0;
        rt_render_stats stats;
        rt_status st;
        memset(&stats, 0, sizeof stats);
        pthread_mutex_lock(&sh->lock);
        if (sh->status != RT_OK || sh->next_row >= sh->r->height) {
            pthread_mutex_unlock(&sh->lock);
            return NULL;
        }
        y = sh->next_row++;
        pthread_mutex_unlock(&sh->lock);
        st = do_row(sh, y, &rays, &stats);
        pthread_mutex_lock(&sh->lock);
        sh->rays += rays;
        stats_add(&sh->r->stats, &stats);
        sh->rows_done++;
        if (st != RT_OK && sh->status == RT_OK)
            sh->status = st;
        if (sh->r->progress)
            draw(sh, 0);
        pthread_mutex_unlock(&sh->lock);
    }
}

void tool_apply_gamma(float *rgb, size_t n, double gamma)
{
    size_t k;
    if (!(gamma > 0) || fabs(gamma - 1.0) <= 1e-12)
        return;
    for (k = 0; k < n; k++)
        rgb[k] = rgb[k] > 0 ? (float)pow(rgb[k] > 1 ? 1.0 : rgb[k], 1.0 / gamma) : 0.0f;
}

static int on_progress(const rt_progress_args *a)
{
    shared *sh = a->user;
    sh->rays = (unsigned long long)(a->fraction * (double)sh->rays_total);
    draw(sh, 0);
    return 0;
}

/* One band thread: takes the next band of rows, renders it on this thread
 * through its own band buffer and converts it into the bytes.  The
 * conversion so runs beside the other threads' rendering, and no thread
 * waits at the end of each band for the slowest tile of the others, as
 * when the core's threads rendered the bands one after another (seed.pov,
 * 1080p, 2 threads: 0.18–0.22 s that way, against 0.16–0.17 s for one call
 * over the whole image; docs/performance.md). */
static void *band_worker(void *arg)
{
    shared *sh = arg;
    tool_render *r = sh->r;
    int b = r->block;
    float *rgb = malloc((size_t)r->width * (size_t)r->band_rows * 3 * sizeof *rgb);
    pthread_mutex_lock(&sh->lock);
    if (rgb == NULL && sh->status == RT_OK)
        sh->status = RT_ERR_OUT_OF_MEMORY;
    pthread_mutex_unlock(&sh->lock);
    for (;;) {
        rt_render_options o;
        rt_render_stats stats;
        rt_status st;
        int y0, rows;
        pthread_mutex_lock(&sh->lock);
        if (sh->status != RT_OK || sh->next_row >= r->height) {
            pthread_mutex_unlock(&sh->lock);
            break;
        }
        y0 = sh->next_row;
        sh->next_row += r->band_rows;
        pthread_mutex_unlock(&sh->lock);
        rows = r->height - y0 < r->band_rows ? r->height - y0 : r->band_rows;
        memset(&stats, 0, sizeof stats);
        rt_render_options_init(&o, r->width, r->height);
        o.block_size = b;
        o.region_only = 1;
        o.y0 = y0;
        o.y1 = y0 + rows;
        o.stats = &stats;
        st = rt_render(r->scene, r->cam, &o, rgb);
        if (st == RT_OK) {
            tool_apply_gamma(rgb, (size_t)r->width * (size_t)rows * 3, r->gamma);
            st = rt_image_to_bytes(rgb, r->width, rows, r->transfer,
                                   r->bytes + (size_t)y0 * (size_t)r->width * 3);
        }
        pthread_mutex_lock(&sh->lock);
        stats_add(&r->stats, &stats);
        sh->rays += (unsigned long long)((r->width + b - 1) / b) *
                    (unsigned long long)((rows + b - 1) / b);
        sh->rows_done += rows;
        if (st != RT_OK && sh->status == RT_OK)
            sh->status = st;
        if (r->progress)
            draw(sh, 0);
        pthread_mutex_unlock(&sh->lock);
    }
    free(rgb);
    return NULL;
}

/* Starts `worker` on r->threads threads (the caller's one of them) and
 * waits for them; fewer start if the system refuses some: the same image. */
static void run_threads(shared *sh, void *(*fn)(void *))
{
    int n = sh->r->threads < 1 ? 1 : sh->r->threads, i, started = 0;
    pthread_t *th = NULL;
    if (n > 1 && (th = malloc((size_t)(n - 1) * sizeof *th)) != NULL)
        for (i = 0; i < n - 1; i++) {
            if (pthread_create(&th[i], NULL, fn, sh) != 0)
                break;
            started++;
        }
    fn(sh);
    for (i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    free(th);
}

/* One ray per pixel or block over the whole image: into floats, one call
 * of the core's own tiled, threaded loop (square tiles keep neighbouring
 * rays together, which a row at a time would not); into bytes, bands of
 * rows on the tool's threads (band_worker). */
static rt_status run_whole(shared *sh)
{
    tool_render *r = sh->r;
    int b = r->aa <= 1 ? r->block : 1;
    rt_status st;
    sh->total_rows = r->height;
    sh->rays_total = (unsigned long long)((r->width + b - 1) / b) *
                     (unsigned long long)((r->height + b - 1) / b);
    sh->t0 = now();
    sh->last_draw = 0;
    if (r->bytes != NULL) {
        sh->next_row = 0;
        sh->rows_done = 0;
        run_threads(sh, band_worker);
        st = sh->status;
    } else {
        rt_render_options o;
        rt_render_options_init(&o, r->width, r->height);
        o.block_size = b;
        o.threads = r->threads < 1 ? 1 : r->threads;
        o.stats = &r->stats;
        if (r->progress) {
            o.progress = on_progress;
            o.progress_user = sh;
        }
        st = rt_render(r->scene, r->cam, &o, r->rgb);
    }
    if (st == RT_OK) {
        sh->rays = sh->rays_total;
        sh->rows_done = sh->total_rows;
    }
    if (r->progress)
        draw(sh, 1);
    return st;
}

static rt_status run_pass(shared *sh)
{
    sh->next_row = 0;
    sh->rows_done = 0;
    sh->total_rows = sh->r->height;
    sh->t0 = now();
    sh->last_draw = 0;
    run_threads(sh, worker);
    if (sh->r->progress)
        draw(sh, 1);
    return sh->status;
}

static double diff(const float *a, const float *b)
{
    double m = 0;
    int c;
    for (c = 0; c < 3; c++) {
        double d = a[c] > b[c] ? a[c] - b[c] : b[c] - a[c];
        if (d > m) m = d;
    }
    return m;
}

rt_status tool_render_run(tool_render *r)
{
    shared sh;
    memset(&sh, 0, sizeof sh);
    sh.r = r;
    sh.status = RT_OK;
    if (pthread_mutex_init(&sh.lock, NULL) != 0)
        return r->status = RT_ERR_OUT_OF_MEMORY;
    r->status = r->aa <= 1 || r->adaptive ? run_whole(&sh) : run_pass(&sh);
    if (r->status == RT_OK && r->adaptive && r->aa > 1) {
        size_t w = (size_t)r->width, h = (size_t)r->height, x, y;
        sh.refine = calloc(w * h, 1);
        if (sh.refine == NULL) {
            r->status = RT_ERR_OUT_OF_MEMORY;
        } else {
            for (y = 0; y < h; y++)
                for (x = 0; x < w; x++) {
                    const float *p = r->rgb + (y * w + x) * 3;
                    int f = 0;
                    if (x + 1 < w && diff(p, p + 3) > r->threshold) { f = 1; sh.refine[y * w + x + 1] = 1; }
                    if (y + 1 < h && diff(p, p + w * 3) > r->threshold) { f = 1; sh.refine[(y + 1) * w + x] = 1; }
                    if (f) sh.refine[y * w + x] = 1;
                }
            for (x = 0; x < w * h; x++)
                r->refined_pixels += sh.refine[x];
            sh.pass = 1;
            sh.status = RT_OK;
            r->status = run_pass(&sh);
            free(sh.refine);
        }
    }
    r->primary_rays = sh.rays;
    pthread_mutex_destroy(&sh.lock);
    return r->status;
}
