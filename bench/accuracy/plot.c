/*
 * bench/accuracy/plot.c — raster primitives, a 5x8 bitmap font and the
 * speed-against-error scatter plot of bench/accuracy.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rt/image.h"
#include "plot.h"
#include "methods.h"

/* ---- canvas ----------------------------------------------------------------- */
typedef struct { int w, h; float *px; } canvas;

static void put(canvas *c, int x, int y, const float col[3])
{
    float *p;
    if (x < 0 || y < 0 || x >= c->w || y >= c->h)
        return;
    p = c->px + ((size_t)y * (size_t)c->w + (size_t)x) * 3;
    p[0] = col[0]; p[1] = col[1]; p[2] = col[2];
}

static void rect(canvas *c, int x0, int y0, int x1, int y1, const float col[3])
{
    int x, y;
    for (y = y0; y <= y1; y++)
        for (x = x0; x <= x1; x++)
            put(c, x, y, col);
}

static void line(canvas *c, int x0, int y0, int x1, int y1, const float col[3], int dash)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int e = dx + dy, e2, i = 0;
    for (;;) {
        if (!dash || (i / dash) % 2 == 0)
            put(c, x0, y0, col);
        i++;
        if (x0 == x1 && y0 == y1)
            break;
        e2 = 2 * e;
        if (e2 >= dy) { e += dy; x0 += sx; }
        if (e2 <= dx) { e += dx; y0 += sy; }
    }
}

/* a filled marker of radius r centred at (x, y); an outline of `edge` first */
static void marker(canvas *c, int kind, int x, int y, int r, const float col[3],
                   const float edge[3])
{
    int pass;
    for (pass = 0; pass < 2; pass++) {
        int rr = pass == 0 ? r + 1 : r, i, j;
        const float *cl = pass == 0 ? edge : col;
        for (j = -rr; j <= rr; j++)
            for (i = -rr; i <= rr; i++) {
                int in;
                switch (kind) {
                case 0: in = i * i + j * j <= rr * rr + rr / 2; break;              /* circle */
                case 1: in = 1; break;                                              /* square */
                case 2: in = 2 * abs(i) <= j + rr; break;                           /* triangle up */
                case 3: in = 2 * abs(i) <= rr - j; break;                           /* triangle down */
                case 4: in = abs(i) + abs(j) <= rr; break;                          /* diamond */
                case 5: in = abs(i) <= rr / 3 || abs(j) <= rr / 3; break;           /* plus */
                case 6: in = abs(i - j) <= rr / 3 || abs(i + j) <= rr / 3; break;   /* cross */
                case 8: in = abs(i) >= rr - 2 || abs(j) >= rr - 2; break;           /* hollow square */
                case 9: in = i * i + j * j <= rr * rr + rr / 2 &&                   /* ring */
                             i * i + j * j >= (rr - 3) * (rr - 3); break;
                default: in = (abs(i) <= rr / 3 || abs(j) <= rr / 3 ||              /* star */
                               abs(i - j) <= rr / 4 || abs(i + j) <= rr / 4) &&
                              i * i + j * j <= rr * rr; break;
                }
                if (in)
                    put(c, x + i, y + j, cl);
            }
    }
}

/* ---- font: 5 columns x 8 rows ('#' set; row 7 the descender), drawn for this
 * plot; upper case is drawn as lower case, unknown characters as blanks ---- */
static const struct { char ch; const char *rows[8]; } font_src[] = {
    { '0', { ".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###.", "....." } },
    { '1', { "..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.", "....." } },
    { '2', { ".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####", "....." } },
    { '3', { "#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###.", "....." } },
    { '4', { "...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#.", "....." } },
    { '5', { "#####", "#....", "####.", "....#", "....#", "#...#", ".###.", "....." } },
    { '6', { "..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###.", "....." } },
    { '7', { "#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#...", "....." } },
    { '8', { ".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###.", "....." } },
    { '9', { ".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##..", "....." } },
    { 'a', { ".....", ".....", ".###.", "....#", ".####", "#...#", ".####", "....." } },
    { 'b', { "#....", "#....", "####.", "#...#", "#...#", "#...#", "####.", "....." } },
    { 'c', { ".....", ".....", ".###.", "#....", "#....", "#....", ".###.", "....." } },
    { 'd', { "....#", "....#", ".####", "#...#", "#...#", "#...#", ".####", "....." } },
    { 'e', { ".....", ".....", ".###.", "#...#", "#####", "#....", ".###.", "....." } },
    { 'f', { "..##.", ".#...", "####.", ".#...", ".#...", ".#...", ".#...", "....." } },
    { 'g', { ".....", ".....", ".####", "#...#", "#...#", ".####", "....#", ".###." } },
    { 'h', { "#....", "#....", "####.", "#...#", "#...#", "#...#", "#...#", "....." } },
    { 'i', { "..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###.", "....." } },
    { 'j', { "...#.", ".....", "..##.", "...#.", "...#.", "...#.", "#..#.", ".##.." } },
    { 'k', { "#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "....." } },
    { 'l', { ".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.", "....." } },
    { 'm', { ".....", ".....", "##.#.", "#.#.#", "#.#.#", "#.#.#", "#.#.#", "....." } },
    { 'n', { ".....", ".....", "####.", "#...#", "#...#", "#...#", "#...#", "....." } },
    { 'o', { ".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###.", "....." } },
    { 'p', { ".....", ".....", "####.", "#...#", "#...#", "####.", "#....", "#...." } },
    { 'q', { ".....", ".....", ".####", "#...#", "#...#", ".####", "....#", "....#" } },
    { 'r', { ".....", ".....", "#.##.", "##..#", "#....", "#....", "#....", "....." } },
    { 's', { ".....", ".....", ".####", "#....", ".###.", "....#", "####.", "....." } },
    { 't', { ".#...", ".#...", "####.", ".#...", ".#...", ".#..#", "..##.", "....." } },
    { 'u', { ".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#", "....." } },
    { 'v', { ".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#..", "....." } },
    { 'w', { ".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#.", "....." } },
    { 'x', { ".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "....." } },
    { 'y', { ".....", ".....", "#...#", "#...#", "#...#", ".####", "....#", ".###." } },
    { 'z', { ".....", ".....", "#####", "...#.", "..#..", ".#...", "#####", "....." } },
    { '.', { ".....", ".....", ".....", ".....", ".....", ".##..", ".##..", "....." } },
    { ',', { ".....", ".....", ".....", ".....", ".....", ".##..", "..#..", ".#..." } },
    { '-', { ".....", ".....", ".....", ".###.", ".....", ".....", ".....", "....." } },
    { '+', { ".....", "..#..", "..#..", "#####", "..#..", "..#..", ".....", "....." } },
    { '/', { "....#", "...#.", "...#.", "..#..", ".#...", ".#...", "#....", "....." } },
    { '(', { "...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#.", "....." } },
    { ')', { ".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#...", "....." } },
    { ':', { ".....", ".##..", ".##..", ".....", ".##..", ".##..", ".....", "....." } },
    { '=', { ".....", ".....", "#####", ".....", "#####", ".....", ".....", "....." } },
    { '_', { ".....", ".....", ".....", ".....", ".....", ".....", "#####", "....." } },
    { '*', { ".....", "..#..", "#.#.#", ".###.", "#.#.#", "..#..", ".....", "....." } },
    { '%', { "##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##", "....." } },
    { '<', { "....#", "...#.", "..#..", ".#...", "..#..", "...#.", "....#", "....." } },
    { '>', { "#....", ".#...", "..#..", "...#.", "..#..", ".#...", "#....", "....." } },
    { '|', { "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.." } },
    { '[', { ".###.", ".#...", ".#...", ".#...", ".#...", ".#...", ".###.", "....." } },
    { ']', { ".###.", "...#.", "...#.", "...#.", "...#.", "...#.", ".###.", "....." } },
};

static const char *const *glyph(char ch)
{
    size_t i;
    if (ch >= 'A' && ch <= 'Z')
        ch = (char)(ch - 'A' + 'a');
    for (i = 0; i < sizeof font_src / sizeof font_src[0]; i++)
        if (font_src[i].ch == ch)
            return font_src[i].rows;
    return NULL;            /* space and anything unknown: blank */
}

#define GLYPH_W 6           /* advance per character at scale 1 */
#define GLYPH_H 9

static int text_width(const char *s, int scale) { return (int)strlen(s) * GLYPH_W * scale; }

/* draws s with its top-left corner at (x, y) */
static void text(canvas *c, int x, int y, const char *s, int scale, const float col[3])
{
    for (; *s; s++, x += GLYPH_W * scale) {
        const char *const *g = glyph(*s);
        int i, j;
        if (!g)
            continue;
        for (j = 0; j < 8; j++)
            for (i = 0; i < 5; i++)
                if (g[j][i] == '#')
                    rect(c, x + i * scale, y + j * scale, x + i * scale + scale - 1,
                         y + j * scale + scale - 1, col);
    }
}

/* ---- colours ------------------------------------------------------------------ */
static const char *const style_hex[ST_COUNT] = {
    "#d62728",  /* textbook: red              */
    "#ff7f0e",  /* float: orange              */
    "#9467bd",  /* long double: purple        */
    "#8c564b",  /* + Newton: brown            */
    "#e377c2",  /* long double + Newton: pink */
    "#2ca02c",  /* other solver: green        */
    "#1f77b4",  /* rt: blue                   */
};

const char *acc_style_hex(int style)
{
    return style >= 0 && style < ST_COUNT ? style_hex[style] : "#000000";
}

void acc_style_colour(int style, float rgb[3])
{
    unsigned v = (unsigned)strtoul(acc_style_hex(style) + 1, NULL, 16);
    rgb[0] = (float)((v >> 16) & 255) / 255.0f;
    rgb[1] = (float)((v >> 8) & 255) / 255.0f;
    rgb[2] = (float)(v & 255) / 255.0f;
}

/* ---- the plot ---------------------------------------------------------------- */
typedef struct { int x0, y0, x1, y1; } box;

static int overlaps(box a, box b)
{
    const int pad = 3;
    return a.x0 <= b.x1 + pad && b.x0 <= a.x1 + pad && a.y0 <= b.y1 + pad && b.y0 <= a.y1 + pad;
}

rt_status acc_plot(const acc_point *pts, int n, const char *title, const char *path,
                   int W, int H)
{
    static const float white[3] = { 1, 1, 1 }, black[3] = { 0, 0, 0 };
    static const float grid[3] = { 0.88f, 0.88f, 0.88f }, grid2[3] = { 0.95f, 0.95f, 0.95f };
    static const float dark[3] = { 0.25f, 0.25f, 0.25f };
    const int L = 88, R = W - 330, T = 56, B = H - 64;  /* plot area */
    const double ylo = -17, yhi = 0.6;                 /* log10 of the error range */
    double xlo = 1e300, xhi = -1e300;
    canvas c;
    box *placed;
    int np = 0, i, d, lx;
    char buf[64];
    rt_status st;

    c.w = W; c.h = H;
    c.px = malloc((size_t)W * (size_t)H * 3 * sizeof(float));
    placed = malloc((size_t)(3 * n + 1) * sizeof *placed);
    if (!c.px || !placed) { free(c.px); free(placed); return RT_ERR_OUT_OF_MEMORY; }
    rect(&c, 0, 0, W - 1, H - 1, white);

    for (i = 0; i < n; i++) {
        double lg = log10(pts[i].ns > 0 ? pts[i].ns : 1e-3);
        if (lg < xlo) xlo = lg;
        if (lg > xhi) xhi = lg;
    }
    if (n == 0) { xlo = 0; xhi = 3; }
    xlo = floor(xlo - 0.05);
    xhi = ceil(xhi + 0.05);
    if (xhi - xlo < 2) xhi = xlo + 2;

#define XPIX(lg) (L + (int)lround(((lg) - xlo) / (xhi - xlo) * (R - L)))
#define YPIX(lg) (B - (int)lround(((lg) - ylo) / (yhi - ylo) * (B - T)))

    /* grid, ticks and tick labels */
    for (d = (int)xlo; d <= (int)xhi; d++) {
        int m;
        for (m = 2; m <= 9 && d < (int)xhi; m++) {
            int x = XPIX(d + log10((double)m));
            line(&c, x, T, x, B, grid2, 0);
            line(&c, x, B, x, B + 4, black, 0);
        }
        line(&c, XPIX(d), T, XPIX(d), B, grid, 0);
        line(&c, XPIX(d), B, XPIX(d), B + 8, black, 0);
        snprintf(buf, sizeof buf, "%.0f", pow(10.0, d));
        text(&c, XPIX(d) - text_width(buf, 2) / 2, B + 12, buf, 2, black);
    }
    for (d = (int)ylo; d <= 0; d++) {
        int y = YPIX(d);
        line(&c, L, y, R, y, grid, 0);
        line(&c, L - 6, y, L, y, black, 0);
        if (d % 2 == 0) {
            if (d == 0) snprintf(buf, sizeof buf, "1");
            else snprintf(buf, sizeof buf, "1e%d", d);
            text(&c, L - 10 - text_width(buf, 2), y - 8, buf, 2, black);
        }
    }
    /* the "missed" line at 1 */
    line(&c, L, YPIX(0) - 1, R, YPIX(0) - 1, dark, 4);
    /* axes */
    line(&c, L, T, L, B, black, 0);
    line(&c, L, B, R, B, black, 0);
    line(&c, R, T, R, B, black, 0);
    line(&c, L, T, R, T, black, 0);
    text(&c, (L + R) / 2 - text_width("median ns per call", 2) / 2, B + 36,
         "median ns per call", 2, black);
    text(&c, 8, 6, title, 2, black);
    text(&c, 8, 30, "y: max rel error of t on easy, far, scale, graze_axis;  x at 1: misses", 2, dark);

    /* the points: first the miss markers and their stems */
    for (i = 0; i < n; i++) {
        float col[3];
        double ey = pts[i].err > 0 ? log10(pts[i].err) : ylo;
        int x = XPIX(log10(pts[i].ns)), y;
        if (ey < ylo) ey = ylo;
        if (ey > yhi) ey = yhi;
        y = YPIX(ey);
        acc_style_colour(pts[i].style, col);
        if (pts[i].has_miss) {
            int ym = YPIX(0);
            line(&c, x, y, x, ym, col, 3);
            marker(&c, 6, x, ym, 7, col, white);
            placed[np].x0 = x - 8; placed[np].x1 = x + 8;
            placed[np].y0 = ym - 8; placed[np].y1 = ym + 8; np++;
        }
    }
    for (i = 0; i < n; i++) {
        float col[3];
        double ey = pts[i].err > 0 ? log10(pts[i].err) : ylo;
        int x = XPIX(log10(pts[i].ns)), y;
        if (ey < ylo) ey = ylo;
        if (ey > yhi) ey = yhi;
        y = YPIX(ey);
        acc_style_colour(pts[i].style, col);
        marker(&c, pts[i].marker, x, y, 6, col, black);
        placed[np].x0 = x - 7; placed[np].x1 = x + 7;
        placed[np].y0 = y - 7; placed[np].y1 = y + 7; np++;
    }
    /* the labels, placed around each point where they overlap nothing: the
     * nearest free spot on rings of growing distance, with a leader line when
     * not adjacent */
    for (i = 0; i < n; i++) {
        static const int dir[8][2] = { { 1, 0 }, { 0, -1 }, { 0, 1 }, { -1, 0 },
                                       { 1, -1 }, { 1, 1 }, { -1, -1 }, { -1, 1 } };
        double ey = pts[i].err > 0 ? log10(pts[i].err) : ylo;
        int x = XPIX(log10(pts[i].ns)), y, k, ring, w, found = 0;
        box b = { 0, 0, 0, 0 }, first = { 0, 0, 0, 0 };
        float col[3];
        if (ey < ylo) ey = ylo;
        if (ey > yhi) ey = yhi;
        y = YPIX(ey);
        snprintf(buf, sizeof buf, "%d", pts[i].label);
        w = text_width(buf, 2) - 2;
        for (ring = 1; ring <= 5 && !found; ring++)
            for (k = 0; k < 8 && !found; k++) {
                int j, ok = 1;
                int cx = x + dir[k][0] * (ring * 12 + w / 2 + 2), cy = y + dir[k][1] * ring * 16;
                b.x0 = cx - w / 2; b.x1 = b.x0 + w;
                b.y0 = cy - 7; b.y1 = cy + 8;
                if (ring == 1 && k == 0) first = b;
                if (b.x0 < L + 1 || b.x1 > R - 1 || b.y0 < T + 1 || b.y1 > B - 1) continue;
                for (j = 0; j < np && ok; j++)
                    if (overlaps(b, placed[j])) ok = 0;
                if (ok) {
                    found = 1;
                    if (ring > 1) {
                        int lx2 = b.x0 > x ? b.x0 - 2 : b.x1 < x ? b.x1 + 2 : x;
                        int ly2 = b.y0 > y ? b.y0 - 2 : b.y1 < y ? b.y1 + 2 : y;
                        acc_style_colour(pts[i].style, col);
                        line(&c, x, y, lx2, ly2, col, 0);
                    }
                }
            }
        if (!found)
            b = first;
        acc_style_colour(pts[i].style, col);
        rect(&c, b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1, white);
        text(&c, b.x0, b.y0, buf, 2, col);
        placed[np++] = b;
    }

    /* the legend: one line per point */
    lx = R + 16;
    text(&c, lx, T - 2, "point  shape method", 2, black);
    for (i = 0; i < n; i++) {
        float col[3];
        int y = T + 22 + i * 20;
        if (y > H - 20)
            break;
        acc_style_colour(pts[i].style, col);
        snprintf(buf, sizeof buf, "%2d", pts[i].label);
        text(&c, lx, y, buf, 2, col);
        marker(&c, pts[i].marker, lx + 36, y + 7, 5, col, black);
        text(&c, lx + 50, y, pts[i].text, 2, black);
    }
#undef XPIX
#undef YPIX
    st = rt_image_write_png(path, c.px, W, H, RT_TRANSFER_LINEAR);
    free(c.px);
    free(placed);
    return st;
}
