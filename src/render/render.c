/* rt_render: one ray per block (the textbook's color_rect loop) into a
 * caller-owned float RGB buffer, for the whole image or a region of it,
 * split into tiles that worker threads take one at a time. */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "rt/render.h"
#include "scene/scene.h"
#include "shading/shade.h"
#include "render/camera.h"
#include "core/alloc.h"
#ifdef RT_HAVE_THREADS
#include <pthread.h>
#endif

void rt_render_options_init(rt_render_options *o, int width, int height)
{
    if (o == NULL)
        return;
    memset(o, 0, sizeof *o);
    o->width = width;
    o->height = height;
    o->block_size = 1;
    o->x0 = 0;
    o->y0 = 0;
    o->x1 = width;
    o->y1 = height;
    o->threads = 1;
    o->tile_size = 32;
}

static rt_status check(const rt_scene *scene, const rt_camera *cam,
                       const rt_render_options *o, const float *rgb)
{
    if (scene == NULL || cam == NULL || o == NULL || rgb == NULL)
        return RT_ERR_INVALID_ARGUMENT;
    if (o->width < 1 || o->height < 1)
        return RT_ERR_INVALID_ARGUMENT;
    if ((size_t)o->width > RT_MAX_PIXELS / (size_t)o->height)
        return RT_ERR_IMAGE_TOO_LARGE;
    if (o->block_size < 1 || (o->block_size > o->width && o->block_size > o->height))
        return RT_ERR_INVALID_ARGUMENT;
    if (o->x0 < 0 || o->y0 < 0 || o->x1 > o->width || o->y1 > o->height ||
        o->x0 >= o->x1 || o->y0 >= o->y1)
        return RT_ERR_INVALID_ARGUMENT;
    if (o->threads < 0 || o->threads > RT_MAX_THREADS || o->tile_size < 1)
        return RT_ERR_INVALID_ARGUMENT;
    if (!scene->committed)
        return RT_ERR_SCENE_NOT_COMMITTED;
    return RT_OK;
}

/* The shared state of one render. */
typedef struct job {
    const rt_scene *scene;
    rt__camera_frame frame;
    const rt_render_options *o;
    float *rgb;
    int buf_x0, buf_y0, buf_width;  /* the pixel at rgb[0], and the row length */
    int tile;                 /* tile side in pixels, whole blocks          */
    int tx0, ty0, tiles_x;    /* tile grid over the region, image-aligned   */
    int tile_count;
    long long pixels_total;
    /* guarded by `lock` when threads run */
    int next_tile;
    long long pixels_done;
    int cancelled;
    rt_status status;
    rt_render_stats stats;
#ifdef RT_HAVE_THREADS
    pthread_mutex_t lock;
#endif
} job;

/* Side of the square of blocks whose rays are traced as one packet (8:
 * spheres_10000 1080p 14 % less CPU than 4, seed.pov the same; 2 was worse
 * than 4 on both; docs/performance.md). */
#define RT_RENDER_PACKET_SIDE 8
typedef char rt__render_packet_fits[RT_RENDER_PACKET_SIDE * RT_RENDER_PACKET_SIDE <= RT_PACKET_MAX ? 1 : -1];

/* Where pixel (x, y) goes: base + ((y − y0) * stride + x − x0) * 3. */
typedef struct target {
    float *base;
    int x0, y0, stride;
} target;

/* Fills the pixels of block (bx, by), clipped to [x0,x1) × [y0,y1). */
static void fill_block(const target *t, int B, int bx, int by, int x0, int y0, int x1, int y1,
                       rt_color c)
{
    int px0 = bx * B, px1 = px0 + B, py0 = by * B, py1 = py0 + B, x, y;
    if (px0 < x0) px0 = x0;
    if (px1 > x1) px1 = x1;
    if (py0 < y0) py0 = y0;
    if (py1 > y1) py1 = y1;
    for (y = py0; y < py1; y++) {
        float *row = t->base + ((size_t)(y - t->y0) * (size_t)t->stride) * 3;
        for (x = px0; x < px1; x++) {
            float *p = row + 3 * (size_t)(x - t->x0);
            p[0] = (float)c.r;
            p[1] = (float)c.g;
            p[2] = (float)c.b;
        }
    }
}

/* Renders tile `k` of the job: every block overlapping it, through the
 * block's centre, the pixels clipped to tile ∩ region; the rays of each
 * square of RT_RENDER_PACKET_SIDE² blocks are traced as one packet.  The
 * colours go to `scratch` (tile² pixels) and then row by row to the
 * image: written straight, each packet's short row pieces missed the caches
 * one by one (a quarter of a 2-thread render's time on 10⁴ spheres), whole
 * rows stream.  Returns the number of pixels written. */
static long long render_tile(const job *j, int k, float *scratch, rt__trace *tr)
{
    const rt_render_options *o = j->o;
    const int B = o->block_size, P = RT_RENDER_PACKET_SIDE;
    int x0 = (j->tx0 + k % j->tiles_x) * j->tile, y0 = (j->ty0 + k / j->tiles_x) * j->tile;
    int x1 = x0 + j->tile, y1 = y0 + j->tile, bx0, by0, bx1, by1, qx, qy, y;
    target t;
    if (x0 < o->x0) x0 = o->x0;
    if (y0 < o->y0) y0 = o->y0;
    if (x1 > o->x1) x1 = o->x1;
    if (y1 > o->y1) y1 = o->y1;
    t.base = scratch; t.x0 = x0; t.y0 = y0; t.stride = x1 - x0;
    bx0 = x0 / B; by0 = y0 / B; bx1 = (x1 - 1) / B; by1 = (y1 - 1) / B;
    for (qy = by0; qy <= by1; qy += P)
        for (qx = bx0; qx <= bx1; qx += P) {
            rt_ray rays[RT_PACKET_MAX];
            rt_color c[RT_PACKET_MAX];
            int n = 0, i, bx, by, w = (qx + P <= bx1 + 1 ? P : bx1 + 1 - qx);
            for (by = qy; by < qy + P && by <= by1; by++)
                for (bx = qx; bx < qx + P && bx <= bx1; bx++)
                    rays[n++] = rt__camera_frame_ray(&j->frame, bx * B + 0.5 * B,
                                                     by * B + 0.5 * B);
            /* a grid of w columns, monotone in both (see rt__scene_closest_packet) */
            rt__shade_packet(j->scene, rays, n, w, c, tr);
            i = 0;
            if (B == 1) {           /* a block is a pixel inside the tile */
                for (by = qy; by < qy + P && by <= by1; by++) {
                    float *p = t.base + ((size_t)(by - y0) * (size_t)t.stride +
                                         (size_t)(qx - x0)) * 3;
                    for (bx = qx; bx < qx + P && bx <= bx1; bx++, p += 3, i++) {
                        p[0] = (float)c[i].r;
                        p[1] = (float)c[i].g;
                        p[2] = (float)c[i].b;
                    }
                }
                continue;
            }
            for (by = qy; by < qy + P && by <= by1; by++)
                for (bx = qx; bx < qx + P && bx <= bx1; bx++)
                    fill_block(&t, B, bx, by, x0, y0, x1, y1, c[i++]);
        }
    for (y = y0; y < y1; y++)
        memcpy(j->rgb + ((size_t)(y - j->buf_y0) * (size_t)j->buf_width +
                         (size_t)(x0 - j->buf_x0)) * 3,
               scratch + (size_t)(y - y0) * (size_t)(x1 - x0) * 3,
               (size_t)(x1 - x0) * 3 * sizeof *scratch);
    return (long long)(x1 - x0) * (y1 - y0);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static void lock(job *j, int threaded)
{
#ifdef RT_HAVE_THREADS
    if (threaded) pthread_mutex_lock(&j->lock);
#else
    (void)j; (void)threaded;
#endif
}

static void unlock(job *j, int threaded)
{
#ifdef RT_HAVE_THREADS
    if (threaded) pthread_mutex_unlock(&j->lock);
#else
    (void)j; (void)threaded;
#endif
}

/* Takes tiles until none are left or the render is cancelled.  The caller's
 * own thread (`reporter`) also reports progress, at a bounded rate. */
static void work(job *j, int threaded, int reporter)
{
    rt__trace tr;
    double last = -1e300;     /* the first finished tile is always reported */
    /* one tile of colours, per thread and render (a tile clipped to the
     * region is never wider or taller than the region) */
    int rw = j->o->x1 - j->o->x0, rh = j->o->y1 - j->o->y0;
    size_t tw = (size_t)(j->tile < rw ? j->tile : rw), th = (size_t)(j->tile < rh ? j->tile : rh);
    float *scratch = rt__realloc_array(NULL, tw * th, 3 * sizeof(float));
    if (scratch == NULL) {
        lock(j, threaded);
        if (j->status == RT_OK)
            j->status = RT_ERR_OUT_OF_MEMORY;
        unlock(j, threaded);
        return;
    }
    rt__trace_init(&tr);
    for (;;) {
        int k;
        long long done;
        lock(j, threaded);
        k = j->cancelled || j->status != RT_OK ? j->tile_count : j->next_tile++;
        unlock(j, threaded);
        if (k >= j->tile_count)
            break;
        done = render_tile(j, k, scratch, &tr);
        lock(j, threaded);
        j->pixels_done += done;
        done = j->pixels_done;
        if (tr.status != RT_OK && j->status == RT_OK)
            j->status = tr.status;
        unlock(j, threaded);
        if (reporter && j->o->progress != NULL && now_ms() - last >= RT_PROGRESS_INTERVAL_MS &&
            done < j->pixels_total) {
            rt_progress_args a;
            a.fraction = (double)done / (double)j->pixels_total;
            a.user = j->o->progress_user;
            last = now_ms();
            if (j->o->progress(&a)) {
                lock(j, threaded);
                j->cancelled = 1;
                unlock(j, threaded);
            }
        }
    }
    lock(j, threaded);
    rt__stats_add(&j->stats, &tr.stats);
    if (tr.status != RT_OK && j->status == RT_OK)
        j->status = tr.status;
    unlock(j, threaded);
    rt__trace_release(&tr);
    rt__free(scratch);
}

#ifdef RT_HAVE_THREADS
static void *worker(void *arg)
{
    work(arg, 1, 0);
    return NULL;
}
#endif

rt_status rt_render(const rt_scene *scene, const rt_camera *cam,
                    const rt_render_options *o, float *rgb)
{
    rt_status st = check(scene, cam, o, rgb);
    int threads, tx1, ty1;
    job j;
    if (st != RT_OK)
        return st;
    memset(&j, 0, sizeof j);
    j.scene = scene;
    rt__camera_prepare(cam, o->width, o->height, &j.frame);
    j.o = o;
    j.rgb = rgb;
    j.buf_x0 = o->region_only ? o->x0 : 0;
    j.buf_y0 = o->region_only ? o->y0 : 0;
    j.buf_width = o->region_only ? o->x1 - o->x0 : o->width;
    /* whole blocks per tile, so no block is shaded twice */
    j.tile = (o->tile_size + o->block_size - 1) / o->block_size * o->block_size;
    if (j.tile > o->width && j.tile > o->height)
        j.tile = (o->width > o->height ? o->width : o->height);
    j.tx0 = o->x0 / j.tile;
    j.ty0 = o->y0 / j.tile;
    tx1 = (o->x1 - 1) / j.tile;
    ty1 = (o->y1 - 1) / j.tile;
    j.tiles_x = tx1 - j.tx0 + 1;
    j.tile_count = j.tiles_x * (ty1 - j.ty0 + 1);
    j.pixels_total = (long long)(o->x1 - o->x0) * (o->y1 - o->y0);
    j.status = RT_OK;

    threads = o->threads;
    if (threads == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n < 1 ? 1 : n > RT_MAX_THREADS ? RT_MAX_THREADS : (int)n;
    }
    if (threads > j.tile_count)
        threads = j.tile_count;
#ifdef RT_HAVE_THREADS
    if (threads > 1) {
        pthread_t ids[RT_MAX_THREADS];
        int started = 0, i;
        if (pthread_mutex_init(&j.lock, NULL) != 0)
            threads = 1;
        for (i = 1; i < threads; i++) {
            if (pthread_create(&ids[started], NULL, worker, &j) != 0)
                break;           /* fewer threads: same image, just slower */
            started++;
        }
        work(&j, 1, 1);
        for (i = 0; i < started; i++)
            pthread_join(ids[i], NULL);
        if (threads > 1)
            pthread_mutex_destroy(&j.lock);
    } else
#endif
    {
        work(&j, 0, 1);
    }
    if (o->progress != NULL && !j.cancelled && j.status == RT_OK) {
        rt_progress_args a;
        a.fraction = 1;
        a.user = o->progress_user;
        o->progress(&a);
    }
    if (o->stats != NULL)
        rt__stats_add(o->stats, &j.stats);
    if (j.status != RT_OK)
        return j.status;
    return j.cancelled ? RT_ERR_CANCELLED : RT_OK;
}
