/* rtrace_image: byte conversion, the PPM/PNG/PFM writers and rt_image_read. */
#if defined(__unix__) || defined(__unix) || \
    (defined(__APPLE__) && defined(__MACH__))
/* symlink(), setrlimit() and SIGXFSZ for the write-failure tests. */
#  define _XOPEN_SOURCE 600
#  define RT_TEST_POSIX 1
#else
#  define RT_TEST_POSIX 0
#endif

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <limits.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#if RT_TEST_POSIX
#  include <signal.h>
#  include <unistd.h>
#  include <sys/resource.h>
#endif

#include "rt/image.h"
#include "image/image_internal.h"
#include "image/srgb_table.h"

#ifndef RT_TEST_TMP_DIR
#  define RT_TEST_TMP_DIR "."
#endif
#define TMP(name) RT_TEST_TMP_DIR "/rt_image_test_" name

/* ---- helpers ------------------------------------------------------------ */

static int file_exists(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
        return 0;
    fclose(fp);
    return 1;
}

static void write_file(const char *path, const void *data, size_t len)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    if (len > 0)
        assert_int_equal(fwrite(data, 1, len, fp), len);
    assert_int_equal(fclose(fp), 0);
}

/* The whole file, malloc'd; *len is its size. */
static unsigned char *read_file(const char *path, size_t *len)
{
    unsigned char *data = NULL;
    size_t n = 0, cap = 0;
    int c;
    FILE *fp = fopen(path, "rb");

    assert_non_null(fp);
    while ((c = getc(fp)) != EOF) {
        if (n == cap) {
            cap = cap ? 2 * cap : 4096;
            data = (unsigned char *)realloc(data, cap);
            assert_non_null(data);
        }
        data[n++] = (unsigned char)c;
    }
    fclose(fp);
    *len = n;
    return data;
}

/* A non-square test image whose components are all different, with some
 * out of [0,1] and a NaN, so a transposition or a channel swap shows. */
enum { W = 5, H = 3 };
static void make_image(float *rgb)
{
    int i;
    for (i = 0; i < W * H * 3; ++i)
        rgb[i] = (float)i / (float)(W * H * 3 - 1);
    rgb[4] = 1.75f;
    rgb[10] = -0.25f;
    rgb[20] = (float)NAN;
}

/* Which entry of a table of cases is being checked, for failure messages. */
static int current_case = -1;

/* rt_image_read must fail with `want` and leave its outputs alone. */
static void expect_read_fails(const char *path, rt_status want)
{
    float sentinel_buf[1];
    float *out = sentinel_buf;
    int w = -7, h = -9;
    rt_status got = rt_image_read(path, &out, &w, &h);

    if (got != want)
        fail_msg("%s (case %d): status %d, expected %d", path, current_case,
                 (int)got, (int)want);
    if (out != sentinel_buf || w != -7 || h != -9)
        fail_msg("%s (case %d): outputs changed on failure", path, current_case);
}

static void expect_bytes_read_fail(const char *path, const void *data,
                                   size_t len, rt_status want)
{
    write_file(path, data, len);
    expect_read_fails(path, want);
    assert_int_equal(remove(path), 0);
}

/* Writes with `write_fn`, reads back, checks each value is byte/255. */
typedef rt_status (*writer_fn)(const char *, const float *, int, int,
                               rt_transfer);
static void check_8bit_round_trip(writer_fn write_fn, const char *path,
                                  rt_transfer transfer)
{
    float rgb[W * H * 3], *out = NULL;
    int w = 0, h = 0, i;

    make_image(rgb);
    assert_int_equal(write_fn(path, rgb, W, H, transfer), RT_OK);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_non_null(out);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    for (i = 0; i < W * H * 3; ++i) {
        float want = (float)rt_image_to_byte(rgb[i], transfer) / 255.0f;
        if (out[i] != want)
            fail_msg("component %d: read %.9g, expected %.9g", i,
                     (double)out[i], (double)want);
    }
    free(out);
    assert_int_equal(remove(path), 0);
}

/* ---- byte conversion ---------------------------------------------------- */

static void to_byte_zero_is_zero(void **state)
{
    (void)state;
    assert_int_equal(rt_image_to_byte(0.0f, RT_TRANSFER_SRGB), 0);
    assert_int_equal(rt_image_to_byte(0.0f, RT_TRANSFER_LINEAR), 0);
    assert_int_equal(rt_image_to_byte(-0.0f, RT_TRANSFER_SRGB), 0);
}

/* The table lookup equals the definition (pow) at both sides of every
 * threshold and on a stride through all floats of (0, 1). */
static void to_byte_srgb_matches_definition(void **state)
{
    uint32_t u, lo, hi;
    float one = 1.0f, low = 0x1p-16f;
    int k;
    (void)state;
    for (k = 1; k < 256; k++) {
        float t = rt__srgb_threshold[k], below = nextafterf(t, 0.0f);
        assert_int_equal(rt_image_to_byte(t, RT_TRANSFER_SRGB), rt__image_srgb_byte_reference(t));
        assert_true(rt__image_srgb_byte_reference(t) >= k);
        assert_int_equal(rt_image_to_byte(below, RT_TRANSFER_SRGB),
                         rt__image_srgb_byte_reference(below));
        assert_true(rt__image_srgb_byte_reference(below) < k);
    }
    /* the first and last float of every bucket (one comparison after the
     * lookup assumes no bucket holds two thresholds) */
    for (u = 0; u < RT_SRGB_BUCKETS; u++) {
        uint32_t e[2];
        int j;
        e[0] = RT_SRGB_BUCKET_FIRST + (u << RT_SRGB_BUCKET_SHIFT);
        e[1] = e[0] + (1u << RT_SRGB_BUCKET_SHIFT) - 1;
        for (j = 0; j < 2; j++) {
            float v;
            memcpy(&v, &e[j], sizeof v);
            if (v < 1.0f && rt_image_to_byte(v, RT_TRANSFER_SRGB) != rt__image_srgb_byte_reference(v))
                fail_msg("bucket %u end %a: table %d, definition %d", (unsigned)u, (double)v,
                         rt_image_to_byte(v, RT_TRANSFER_SRGB), rt__image_srgb_byte_reference(v));
        }
    }
    memcpy(&lo, &low, sizeof lo);
    memcpy(&hi, &one, sizeof hi);
    for (u = lo; u < hi; u += 61) {
        float v;
        memcpy(&v, &u, sizeof v);
        if (rt_image_to_byte(v, RT_TRANSFER_SRGB) != rt__image_srgb_byte_reference(v))
            fail_msg("%a: table %d, definition %d", (double)v,
                     rt_image_to_byte(v, RT_TRANSFER_SRGB), rt__image_srgb_byte_reference(v));
    }
}

static void to_byte_one_is_255(void **state)
{
    (void)state;
    assert_int_equal(rt_image_to_byte(1.0f, RT_TRANSFER_SRGB), 255);
    assert_int_equal(rt_image_to_byte(1.0f, RT_TRANSFER_LINEAR), 255);
}

static void to_byte_clamps_above_one(void **state)
{
    (void)state;
    assert_int_equal(rt_image_to_byte(1.0001f, RT_TRANSFER_SRGB), 255);
    assert_int_equal(rt_image_to_byte(7.5f, RT_TRANSFER_LINEAR), 255);
    assert_int_equal(rt_image_to_byte(FLT_MAX, RT_TRANSFER_SRGB), 255);
    assert_int_equal(rt_image_to_byte((float)INFINITY, RT_TRANSFER_SRGB), 255);
    assert_int_equal(rt_image_to_byte((float)INFINITY, RT_TRANSFER_LINEAR), 255);
}

static void to_byte_clamps_below_zero(void **state)
{
    (void)state;
    assert_int_equal(rt_image_to_byte(-0.5f, RT_TRANSFER_SRGB), 0);
    assert_int_equal(rt_image_to_byte(-FLT_MIN, RT_TRANSFER_LINEAR), 0);
    assert_int_equal(rt_image_to_byte(-FLT_MAX, RT_TRANSFER_SRGB), 0);
    assert_int_equal(rt_image_to_byte(-(float)INFINITY, RT_TRANSFER_LINEAR), 0);
}

static void to_byte_nan_is_zero(void **state)
{
    (void)state;
    assert_int_equal(rt_image_to_byte((float)NAN, RT_TRANSFER_SRGB), 0);
    assert_int_equal(rt_image_to_byte((float)NAN, RT_TRANSFER_LINEAR), 0);
    assert_int_equal(rt_image_to_byte(-(float)NAN, RT_TRANSFER_SRGB), 0);
}

static void to_byte_srgb_half_is_188(void **state)
{
    /* 1.055 * 0.5^(1/2.4) - 0.055 = 0.73536; * 255 = 187.52 */
    (void)state;
    assert_int_equal(rt_image_to_byte(0.5f, RT_TRANSFER_SRGB), 188);
}

static void to_byte_linear_half_is_128(void **state)
{
    /* floor(127.5 + 0.5): halves round up */
    (void)state;
    assert_int_equal(rt_image_to_byte(0.5f, RT_TRANSFER_LINEAR), 128);
    assert_int_equal(rt_image_to_byte(0.25f, RT_TRANSFER_LINEAR), 64);
    assert_int_equal(rt_image_to_byte(1.0f / 255.0f, RT_TRANSFER_LINEAR), 1);
}

static void to_byte_srgb_uses_linear_segment_near_black(void **state)
{
    /* below 0.0031308 the curve is 12.92 v: 0.001 -> 3.29 -> 3 */
    (void)state;
    assert_int_equal(rt_image_to_byte(0.001f, RT_TRANSFER_SRGB), 3);
    assert_int_equal(rt_image_to_byte(0.0031308f, RT_TRANSFER_SRGB), 10);
    /* 0.18 (mid grey) -> 0.4614 -> 117.66 -> 118 */
    assert_int_equal(rt_image_to_byte(0.18f, RT_TRANSFER_SRGB), 118);
}

static void to_byte_matches_reference_formula_and_is_monotonic(void **state)
{
    int i, prev_s = 0, prev_l = 0;
    (void)state;
    for (i = 0; i <= 65536; ++i) {
        float v = (float)i / 65536.0f;
        double d = (double)v;
        double s = d <= 0.0031308 ? 12.92 * d : 1.055 * pow(d, 1.0 / 2.4) - 0.055;
        int want_s = (int)floor(255.0 * s + 0.5);
        int want_l = (int)floor(255.0 * d + 0.5);
        int got_s = rt_image_to_byte(v, RT_TRANSFER_SRGB);
        int got_l = rt_image_to_byte(v, RT_TRANSFER_LINEAR);
        if (want_s > 255) want_s = 255;
        if (got_s != want_s || got_l != want_l)
            fail_msg("v = %.9g: srgb %d (want %d), linear %d (want %d)",
                     (double)v, got_s, want_s, got_l, want_l);
        assert_true(got_s >= prev_s);
        assert_true(got_l >= prev_l);
        prev_s = got_s;
        prev_l = got_l;
    }
}

/* The linear rounding at every half-way point (k - 0.5)/255 and the floats
 * either side of it: the fast path truncates instead of calling floor(). */
static void linear_to_byte_rounds_at_every_half_way_point(void **state)
{
    int k, j;
    (void)state;
    for (k = 1; k <= 255; ++k) {
        float v = (float)((k - 0.5) / 255.0);
        for (j = 0; j < 4; ++j)
            v = nextafterf(v, 0.0f);
        for (j = 0; j < 9; ++j, v = nextafterf(v, 2.0f)) {
            int want = (int)floor(255.0 * (double)v + 0.5);
            if (want > 255) want = 255;
            if (rt_image_to_byte(v, RT_TRANSFER_LINEAR) != want)
                fail_msg("v = %.9g: %d, want %d", (double)v,
                         rt_image_to_byte(v, RT_TRANSFER_LINEAR), want);
        }
    }
}

static void to_bytes_converts_every_component_in_order(void **state)
{
    float rgb[W * H * 3];
    unsigned char bytes[W * H * 3];
    int i;
    (void)state;
    make_image(rgb);
    assert_int_equal(rt_image_to_bytes(rgb, W, H, RT_TRANSFER_SRGB, bytes), RT_OK);
    for (i = 0; i < W * H * 3; ++i)
        assert_int_equal(bytes[i], rt_image_to_byte(rgb[i], RT_TRANSFER_SRGB));
    assert_int_equal(rt_image_to_bytes(rgb, W, H, RT_TRANSFER_LINEAR, bytes), RT_OK);
    for (i = 0; i < W * H * 3; ++i)
        assert_int_equal(bytes[i], rt_image_to_byte(rgb[i], RT_TRANSFER_LINEAR));
}

static void to_bytes_rejects_bad_arguments(void **state)
{
    float rgb[3] = {0.5f, 0.5f, 0.5f};
    unsigned char bytes[3] = {1, 2, 3};
    (void)state;
    assert_int_equal(rt_image_to_bytes(NULL, 1, 1, RT_TRANSFER_SRGB, bytes), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_to_bytes(rgb, 1, 1, RT_TRANSFER_SRGB, NULL), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_to_bytes(rgb, 0, 1, RT_TRANSFER_SRGB, bytes), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_to_bytes(rgb, 1, -1, RT_TRANSFER_SRGB, bytes), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_to_bytes(rgb, 1, 1, (rt_transfer)7, bytes), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_to_bytes(rgb, INT_MAX, INT_MAX, RT_TRANSFER_SRGB, bytes), RT_ERR_IMAGE_TOO_LARGE);
    assert_int_equal(rt_image_to_bytes(rgb, 1 << 14, (1 << 14) + 1, RT_TRANSFER_SRGB, bytes), RT_ERR_IMAGE_TOO_LARGE);
    /* nothing was written */
    assert_int_equal(bytes[0], 1);
    assert_int_equal(bytes[2], 3);
}

/* ---- PPM ---------------------------------------------------------------- */

static void ppm_file_is_p6_header_then_rows_top_first(void **state)
{
    const char *path = TMP("layout.ppm");
    float rgb[W * H * 3];
    unsigned char *data;
    size_t len;
    static const char header[] = "P6\n5 3\n255\n";
    (void)state;
    make_image(rgb);
    assert_int_equal(rt_image_write_ppm(path, rgb, W, H, RT_TRANSFER_LINEAR), RT_OK);
    data = read_file(path, &len);
    assert_int_equal(len, sizeof header - 1 + W * H * 3);
    assert_memory_equal(data, header, sizeof header - 1);
    /* pixel (x=1, y=2), green: component (2*W + 1)*3 + 1 */
    assert_int_equal(data[sizeof header - 1 + (2 * W + 1) * 3 + 1],
                     rt_image_to_byte(rgb[(2 * W + 1) * 3 + 1], RT_TRANSFER_LINEAR));
    free(data);
    assert_int_equal(remove(path), 0);
}

static void ppm_round_trip_equals_bytes_over_255(void **state)
{
    (void)state;
    check_8bit_round_trip(rt_image_write_ppm, TMP("rt_srgb.ppm"), RT_TRANSFER_SRGB);
    check_8bit_round_trip(rt_image_write_ppm, TMP("rt_linear.ppm"), RT_TRANSFER_LINEAR);
}

static void ppm_reader_accepts_comments_and_any_whitespace(void **state)
{
    const char *path = TMP("comments.ppm");
    static const char file[] =
        "P6# after magic\n# a comment line\n3 # width\n\t# another\r\n 1\v\f255\n"
        "\x00\x80\xff" "\x01\x02\x03" "\x10\x20\x30";
    float *out = NULL;
    int w = 0, h = 0;
    (void)state;
    write_file(path, file, sizeof file - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, 3);
    assert_int_equal(h, 1);
    assert_true(out[0] == 0.0f);
    assert_true(out[1] == 128.0f / 255.0f);
    assert_true(out[2] == 1.0f);
    assert_true(out[8] == 48.0f / 255.0f);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void ppm_reader_scales_by_maxval_including_16_bit(void **state)
{
    const char *path = TMP("maxval.ppm");
    static const char small[] = "P6\n1 1\n15\n\x00\x0f\x05";
    static const char wide[] = "P6\n1 1\n1000\n\x00\x00\x03\xe8\x01\xf4";
    float *out = NULL;
    int w = 0, h = 0;
    (void)state;
    write_file(path, small, sizeof small - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_true(out[0] == 0.0f && out[1] == 1.0f && out[2] == 5.0f / 15.0f);
    free(out);
    write_file(path, wide, sizeof wide - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_true(out[0] == 0.0f && out[1] == 1.0f && out[2] == 0.5f);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void malformed_ppm_is_io_error(void **state)
{
    static const struct { const char *data; size_t len; } cases[] = {
#define CASE(s) { s, sizeof s - 1 }
        CASE("P6"),
        CASE("P6\n"),
        CASE("P6\n2 2\n"),
        CASE("P6\n2 2\n255"),                  /* no delimiter after maxval */
        CASE("P62 2\n255\n\x01\x02\x03"),      /* no delimiter after magic */
        CASE("P6\n0 1\n255\n"),
        CASE("P6\n1 0\n255\n"),
        CASE("P6\n-1 1\n255\n\x01\x02\x03"),
        CASE("P6\n1x 1\n255\n\x01\x02\x03"),
        CASE("P6\n1 1\n0\n\x00\x00\x00"),       /* maxval 0 */
        CASE("P6\n1 1\n65536\n\x00\x00\x00\x00\x00\x00"),
        CASE("P6\n99999999999999999999 1\n255\n\x00\x00\x00"),
        CASE("P6\n1 1\n255#c\n\x00\x00\x00"),   /* comment glued to maxval */
        CASE("P6\n1 1\n15\n\x10\x00\x00"),      /* sample above maxval */
        CASE("P6\n2 2\n255\n\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b"), /* 1 byte short */
        CASE("P6\n1 1\n1000\n\x00\x00\x00\x00\x00"),                       /* 16-bit, short */
        CASE("P3\n1 1\n255\n0 0 0\n"),          /* ASCII PPM: not supported */
        CASE("P5\n1 1\n255\n\x00"),
#undef CASE
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        current_case = (int)i;
        expect_bytes_read_fail(TMP("bad.ppm"), cases[i].data, cases[i].len, RT_ERR_IO);
    }
    current_case = -1;
}

static void header_over_max_pixels_is_image_too_large(void **state)
{
    static const char ppm[] = "P6\n65536 65536\n255\n\x00\x00\x00";
    static const char pfm[] = "PF\n16385 16384\n-1.0\n\x00\x00\x00\x00";
    (void)state;
    expect_bytes_read_fail(TMP("huge.ppm"), ppm, sizeof ppm - 1, RT_ERR_IMAGE_TOO_LARGE);
    expect_bytes_read_fail(TMP("huge.pfm"), pfm, sizeof pfm - 1, RT_ERR_IMAGE_TOO_LARGE);
}

/* ---- PFM ---------------------------------------------------------------- */

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

static void pfm_file_is_little_endian_bottom_row_first(void **state)
{
    const char *path = TMP("layout.pfm");
    static const char header[] = "PF\n5 3\n-1.0\n";
    const size_t hl = sizeof header - 1;
    float rgb[W * H * 3];
    unsigned char *data;
    size_t len;
    int x, y, c;
    (void)state;
    make_image(rgb);
    assert_int_equal(rt_image_write_pfm(path, rgb, W, H), RT_OK);
    data = read_file(path, &len);
    assert_int_equal(len, hl + (size_t)W * H * 3 * 4);
    assert_memory_equal(data, header, hl);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x)
            for (c = 0; c < 3; ++c) {
                size_t file_index = ((size_t)(H - 1 - y) * W + (size_t)x) * 3 + (size_t)c;
                assert_int_equal(le32(data + hl + 4 * file_index),
                                 bits(rgb[(y * W + x) * 3 + c]));
            }
    free(data);
    assert_int_equal(remove(path), 0);
}

static void pfm_round_trip_is_bit_exact(void **state)
{
    const char *path = TMP("round.pfm");
    float rgb[W * H * 3], *out = NULL;
    int w = 0, h = 0;
    (void)state;
    make_image(rgb);
    rgb[0] = 1e30f;
    rgb[1] = -123.456f;
    rgb[2] = FLT_MIN / 8.0f;     /* subnormal */
    rgb[3] = -0.0f;
    rgb[5] = (float)INFINITY;
    rgb[6] = -(float)INFINITY;
    rgb[7] = 65504.25f;
    assert_int_equal(rt_image_write_pfm(path, rgb, W, H), RT_OK);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    assert_memory_equal(out, rgb, sizeof rgb);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void pfm_reader_accepts_big_endian_and_other_scales(void **state)
{
    const char *path = TMP("be.pfm");
    /* 2x1, positive scale = big-endian.  1.0f = 3f800000, 0.5f = 3f000000,
     * 2.0f = 40000000, -1.0f = bf800000 */
    static const char be[] = "PF 2\t1\n+2.5e0\n"
        "\x3f\x80\x00\x00" "\x3f\x00\x00\x00" "\x40\x00\x00\x00"
        "\xbf\x80\x00\x00" "\x00\x00\x00\x00" "\x3f\x80\x00\x00";
    static const char le[] = "PF\n1 2\n-.5\n"
        "\x00\x00\x00\x40" "\x00\x00\x00\x00" "\x00\x00\x00\x00"  /* bottom */
        "\x00\x00\x80\x3f" "\x00\x00\x00\x3f" "\x00\x00\x80\xbf"; /* top */
    float *out = NULL;
    int w = 0, h = 0;
    (void)state;
    write_file(path, be, sizeof be - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, 2);
    assert_int_equal(h, 1);
    assert_true(out[0] == 1.0f && out[1] == 0.5f && out[2] == 2.0f);
    assert_true(out[3] == -1.0f && out[4] == 0.0f && out[5] == 1.0f);
    free(out);
    write_file(path, le, sizeof le - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, 1);
    assert_int_equal(h, 2);
    assert_true(out[0] == 1.0f && out[1] == 0.5f && out[2] == -1.0f);
    assert_true(out[3] == 2.0f && out[4] == 0.0f && out[5] == 0.0f);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void pfm_reader_replicates_greyscale_pf(void **state)
{
    const char *path = TMP("grey.pfm");
    static const char file[] = "Pf\n2 1\n-1.0\n"
        "\x00\x00\x80\x3f" "\x00\x00\x00\x3f";
    float *out = NULL;
    int w = 0, h = 0;
    (void)state;
    write_file(path, file, sizeof file - 1);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, 2);
    assert_int_equal(h, 1);
    assert_true(out[0] == 1.0f && out[1] == 1.0f && out[2] == 1.0f);
    assert_true(out[3] == 0.5f && out[4] == 0.5f && out[5] == 0.5f);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void malformed_pfm_is_io_error(void **state)
{
    static const struct { const char *data; size_t len; } cases[] = {
#define CASE(s) { s, sizeof s - 1 }
        CASE("PF"),
        CASE("PF\n1 1\n"),
        CASE("PF\n1 1\n-1.0"),                     /* no delimiter */
        CASE("PF\n1 1\n0.0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\n-0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\nabc\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\n-e5\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\n1.0e\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\n-1,0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PF\n1 1\n-1.0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"), /* 1 short */
        CASE("Pf\n2 1\n-1.0\n\x00\x00\x00\x00\x00\x00\x00"),                   /* 1 short */
        CASE("PF\n0 1\n-1.0\n"),
        CASE("PF\n# no comments\n1 1\n-1.0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
        CASE("PFX1 1\n-1.0\n\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"),
#undef CASE
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        current_case = (int)i;
        expect_bytes_read_fail(TMP("bad.pfm"), cases[i].data, cases[i].len, RT_ERR_IO);
    }
    current_case = -1;
}

/* ---- PNG ---------------------------------------------------------------- */

/* Small PNGs made outside libpng (tests/../gen: zlib + CRC by hand). */
static const unsigned char png_grey8_2x2[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02,
    0x08, 0x00, 0x00, 0x00, 0x00, 0x57, 0xdd, 0x52, 0xf8, 0x00, 0x00, 0x00,
    0x0e, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x08, 0x65, 0x58,
    0xf5, 0x1f, 0x00, 0x03, 0xad, 0x01, 0xff, 0x67, 0xfb, 0xca, 0x09, 0x00,
    0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
static const unsigned char png_grey2_3x1[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01,
    0x02, 0x00, 0x00, 0x00, 0x00, 0x74, 0x3b, 0x53, 0xc9, 0x00, 0x00, 0x00,
    0x0a, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x90, 0x01, 0x00, 0x00,
    0x1e, 0x00, 0x1d, 0xe6, 0xb0, 0x4b, 0x56, 0x00, 0x00, 0x00, 0x00, 0x49,
    0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
static const unsigned char png_rgba8_2x1[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01,
    0x08, 0x06, 0x00, 0x00, 0x00, 0xf4, 0x22, 0x7f, 0x8a, 0x00, 0x00, 0x00,
    0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xe0, 0x12, 0x91, 0x63,
    0xd0, 0x30, 0xb2, 0xf9, 0x0f, 0x00, 0x04, 0x46, 0x01, 0xd2, 0x37, 0xe2,
    0x8a, 0x14, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42,
    0x60, 0x82,
};
static const unsigned char png_grey_alpha8_1x2[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x02,
    0x08, 0x04, 0x00, 0x00, 0x00, 0x33, 0x88, 0x7e, 0xac, 0x00, 0x00, 0x00,
    0x0e, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x67, 0x60, 0x38,
    0xd1, 0x00, 0x00, 0x02, 0x39, 0x01, 0x50, 0x10, 0xd6, 0x14, 0xf1, 0x00,
    0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
static const unsigned char png_palette_trns_2x2[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02,
    0x08, 0x03, 0x00, 0x00, 0x00, 0x45, 0x68, 0xfd, 0x16, 0x00, 0x00, 0x00,
    0x09, 0x50, 0x4c, 0x54, 0x45, 0xff, 0x00, 0x00, 0x00, 0xff, 0x00, 0x00,
    0x00, 0xff, 0x2d, 0x4a, 0xcd, 0x8a, 0x00, 0x00, 0x00, 0x01, 0x74, 0x52,
    0x4e, 0x53, 0x00, 0x40, 0xe6, 0xd8, 0x66, 0x00, 0x00, 0x00, 0x0e, 0x49,
    0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x64, 0x60, 0x62, 0x04,
    0x00, 0x00, 0x0f, 0x00, 0x05, 0x2b, 0xdc, 0x64, 0x4f, 0x00, 0x00, 0x00,
    0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
static const unsigned char png_rgb16_1x2[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x02,
    0x10, 0x02, 0x00, 0x00, 0x00, 0x46, 0x73, 0xfd, 0x33, 0x00, 0x00, 0x00,
    0x16, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x68, 0x68,
    0xf8, 0xff, 0x9f, 0x81, 0x99, 0xf9, 0xd7, 0x2f, 0x5f, 0x5f, 0x00, 0x23,
    0x5b, 0x05, 0x93, 0x75, 0x37, 0x03, 0x19, 0x00, 0x00, 0x00, 0x00, 0x49,
    0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};
static const unsigned char png_adam7_rgb8_3x3[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
    0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x03,
    0x08, 0x02, 0x00, 0x00, 0x01, 0xae, 0x4d, 0x12, 0x7e, 0x00, 0x00, 0x00,
    0x2a, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x48, 0x39, 0xc1,
    0x20, 0x92, 0x76, 0x82, 0x81, 0x29, 0xe5, 0x94, 0x58, 0xda, 0x29, 0x06,
    0xae, 0xd4, 0x13, 0x0c, 0x3c, 0xa9, 0xa7, 0x18, 0x18, 0x53, 0x4e, 0x72,
    0xa7, 0x9e, 0x14, 0x4d, 0x3b, 0x09, 0x00, 0xa8, 0xce, 0x0b, 0x02, 0xd9,
    0xad, 0x7f, 0xc9, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae,
    0x42, 0x60, 0x82,
};

static void png_round_trip_equals_bytes_over_255(void **state)
{
    (void)state;
    if (!rt_image_png_supported())
        skip();
    check_8bit_round_trip(rt_image_write_png, TMP("rt_srgb.png"), RT_TRANSFER_SRGB);
    check_8bit_round_trip(rt_image_write_png, TMP("rt_linear.png"), RT_TRANSFER_LINEAR);
}

/* 1 if the PNG in `data` has a chunk of type `type`. */
static int png_has_chunk(const unsigned char *data, size_t len, const char *type)
{
    size_t pos = 8;
    while (pos + 12 <= len) {
        size_t n = (size_t)data[pos] << 24 | (size_t)data[pos + 1] << 16 |
                   (size_t)data[pos + 2] << 8 | (size_t)data[pos + 3];
        if (memcmp(data + pos + 4, type, 4) == 0)
            return 1;
        pos += 12 + n;
    }
    return 0;
}

/* Bytes made by rt_image_to_bytes and written by rt_image_write_bytes give
 * the same file, byte for byte, as the float writer. */
static void write_bytes_gives_the_float_writers_file(void **state)
{
    static const char *const paths[][2] = {
        {TMP("f.ppm"), TMP("b.ppm")}, {TMP("f.png"), TMP("b.png")}};
    float rgb[W * H * 3];
    unsigned char bytes[W * H * 3];
    int k, t;
    (void)state;
    make_image(rgb);
    for (k = 0; k < 2; k++)
        for (t = 0; t < 2; t++) {
            rt_transfer tr = t ? RT_TRANSFER_LINEAR : RT_TRANSFER_SRGB;
            unsigned char *a, *b;
            size_t na, nb;
            if (k == 1 && !rt_image_png_supported()) {
                assert_int_equal(rt_image_write_bytes(paths[k][1], bytes, W, H, tr),
                                 RT_ERR_UNSUPPORTED);
                continue;
            }
            assert_int_equal(rt_image_to_bytes(rgb, W, H, tr, bytes), RT_OK);
            assert_int_equal(rt_image_write(paths[k][0], rgb, W, H, tr), RT_OK);
            assert_int_equal(rt_image_write_bytes(paths[k][1], bytes, W, H, tr), RT_OK);
            a = read_file(paths[k][0], &na);
            b = read_file(paths[k][1], &nb);
            assert_int_equal(na, nb);
            assert_memory_equal(a, b, na);
            free(a);
            free(b);
            assert_int_equal(remove(paths[k][0]), 0);
            assert_int_equal(remove(paths[k][1]), 0);
        }
}

static void write_bytes_rejects_bad_arguments(void **state)
{
    unsigned char bytes[W * H * 3] = {0};
    FILE *f;
    (void)state;
    assert_int_equal(rt_image_write_bytes(TMP("x.pfm"), bytes, W, H, RT_TRANSFER_SRGB),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(TMP("x.jpg"), bytes, W, H, RT_TRANSFER_SRGB),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(NULL, bytes, W, H, RT_TRANSFER_SRGB),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(TMP("x.ppm"), NULL, W, H, RT_TRANSFER_SRGB),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(TMP("x.ppm"), bytes, 0, H, RT_TRANSFER_SRGB),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(TMP("x.ppm"), bytes, W, H, (rt_transfer)7),
                     RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_write_bytes(TMP("x.ppm"), bytes, 1 << 30, 1 << 30,
                                          RT_TRANSFER_SRGB), RT_ERR_IMAGE_TOO_LARGE);
    /* nothing was created */
    f = fopen(TMP("x.ppm"), "rb");
    assert_null(f);
}

static void png_records_srgb_chunk_or_linear_gamma(void **state)
{
    const char *path = TMP("chunks.png");
    float rgb[W * H * 3];
    unsigned char *data;
    size_t len;
    (void)state;
    if (!rt_image_png_supported())
        skip();
    make_image(rgb);
    assert_int_equal(rt_image_write_png(path, rgb, W, H, RT_TRANSFER_SRGB), RT_OK);
    data = read_file(path, &len);
    assert_memory_equal(data, "\x89PNG\r\n\x1a\n", 8);
    assert_true(png_has_chunk(data, len, "IHDR"));
    assert_true(png_has_chunk(data, len, "sRGB"));
    assert_false(png_has_chunk(data, len, "gAMA"));
    assert_true(png_has_chunk(data, len, "IEND"));
    free(data);
    assert_int_equal(rt_image_write_png(path, rgb, W, H, RT_TRANSFER_LINEAR), RT_OK);
    data = read_file(path, &len);
    assert_false(png_has_chunk(data, len, "sRGB"));
    assert_true(png_has_chunk(data, len, "gAMA"));
    free(data);
    assert_int_equal(remove(path), 0);
}

static void check_png_fixture(const unsigned char *png, size_t len, int want_w,
                              int want_h, const unsigned char *want)
{
    const char *path = TMP("fixture.png");
    float *out = NULL;
    int w = 0, h = 0, i;

    write_file(path, png, len);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, want_w);
    assert_int_equal(h, want_h);
    for (i = 0; i < want_w * want_h * 3; ++i)
        if (out[i] != (float)want[i] / 255.0f)
            fail_msg("component %d: read %.9g (%g/255), expected %d/255", i,
                     (double)out[i], (double)out[i] * 255.0, want[i]);
    free(out);
    assert_int_equal(remove(path), 0);
}

static void png_reader_converts_grey_alpha_palette_16_bit_and_interlaced(void **state)
{
    static const unsigned char grey8[] = {0, 0, 0, 85, 85, 85, 170, 170, 170, 255, 255, 255};
    static const unsigned char grey2[] = {0, 0, 0, 85, 85, 85, 255, 255, 255};
    static const unsigned char rgba[] = {10, 20, 30, 40, 50, 60};
    static const unsigned char grey_alpha[] = {7, 7, 7, 200, 200, 200};
    static const unsigned char palette[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 255, 0};
    static const unsigned char rgb16[] = {0, 128, 255, 3, 250, 77};
    unsigned char adam7[27];
    int x, y;
    (void)state;
    if (!rt_image_png_supported())
        skip();
    for (y = 0; y < 3; ++y)
        for (x = 0; x < 3; ++x) {
            adam7[(y * 3 + x) * 3 + 0] = (unsigned char)(10 * x + y);
            adam7[(y * 3 + x) * 3 + 1] = (unsigned char)(100 + x);
            adam7[(y * 3 + x) * 3 + 2] = (unsigned char)(200 + y);
        }
    check_png_fixture(png_grey8_2x2, sizeof png_grey8_2x2, 2, 2, grey8);
    check_png_fixture(png_grey2_3x1, sizeof png_grey2_3x1, 3, 1, grey2);
    check_png_fixture(png_rgba8_2x1, sizeof png_rgba8_2x1, 2, 1, rgba);
    check_png_fixture(png_grey_alpha8_1x2, sizeof png_grey_alpha8_1x2, 1, 2, grey_alpha);
    check_png_fixture(png_palette_trns_2x2, sizeof png_palette_trns_2x2, 2, 2, palette);
    check_png_fixture(png_rgb16_1x2, sizeof png_rgb16_1x2, 1, 2, rgb16);
    check_png_fixture(png_adam7_rgb8_3x3, sizeof png_adam7_rgb8_3x3, 3, 3, adam7);
}

static void truncated_or_corrupt_png_is_io_error(void **state)
{
    const char *path = TMP("bad.png");
    const unsigned char *good = png_grey8_2x2;
    const size_t n = sizeof png_grey8_2x2;
    unsigned char copy[sizeof png_grey8_2x2];
    size_t cut;
    (void)state;
    if (!rt_image_png_supported())
        skip();
    /* every prefix: signature only, inside IHDR, inside IDAT, no IEND, ... */
    for (cut = 2; cut < n; ++cut) {
        current_case = (int)cut;
        expect_bytes_read_fail(path, good, cut, RT_ERR_IO);
    }
    current_case = -1;
    /* a flipped bit in the IDAT data breaks its CRC */
    memcpy(copy, good, n);
    copy[n - 12 - 6] ^= 0x01;
    expect_bytes_read_fail(path, copy, n, RT_ERR_IO);
    /* a broken signature */
    memcpy(copy, good, n);
    copy[4] = 'X';
    expect_bytes_read_fail(path, copy, n, RT_ERR_IO);
}

static void png_without_libpng_is_unsupported(void **state)
{
    const char *path = TMP("unsupported.png");
    float rgb[3] = {0.5f, 0.5f, 0.5f};
    (void)state;
    if (rt_image_png_supported())
        skip();
    assert_int_equal(rt_image_write_png(path, rgb, 1, 1, RT_TRANSFER_SRGB), RT_ERR_UNSUPPORTED);
    assert_false(file_exists(path));
    assert_int_equal(rt_image_write(path, rgb, 1, 1, RT_TRANSFER_SRGB), RT_ERR_UNSUPPORTED);
    assert_false(file_exists(path));
    expect_bytes_read_fail(path, png_grey8_2x2, sizeof png_grey8_2x2, RT_ERR_UNSUPPORTED);
}

/* ---- arguments, failures, dispatch ------------------------------------- */

static void writers_reject_bad_arguments_and_create_nothing(void **state)
{
    const char *path = TMP("args.ppm");
    float rgb[3] = {0.5f, 0.5f, 0.5f};
    int f;
    (void)state;
    for (f = 0; f < 4; ++f) {
        writer_fn fn = f == 0 ? rt_image_write_ppm : f == 1 ? rt_image_write_png
                     : f == 2 ? rt_image_write : NULL;
        if (fn != NULL) {
            assert_int_equal(fn(NULL, rgb, 1, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, NULL, 1, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, 0, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, 1, 0, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, -3, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, 1, INT_MIN, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, 1, 1, (rt_transfer)-1), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, 1, 1, (rt_transfer)2), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(fn(path, rgb, INT_MAX, INT_MAX, RT_TRANSFER_SRGB), RT_ERR_IMAGE_TOO_LARGE);
            assert_int_equal(fn(path, rgb, 1 << 14, (1 << 14) + 1, RT_TRANSFER_SRGB), RT_ERR_IMAGE_TOO_LARGE);
            assert_int_equal(fn(path, rgb, (int)RT_MAX_PIXELS + 1, 1, RT_TRANSFER_LINEAR), RT_ERR_IMAGE_TOO_LARGE);
        } else {
            assert_int_equal(rt_image_write_pfm(NULL, rgb, 1, 1), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(rt_image_write_pfm(path, NULL, 1, 1), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(rt_image_write_pfm(path, rgb, 0, 1), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(rt_image_write_pfm(path, rgb, 1, -1), RT_ERR_INVALID_ARGUMENT);
            assert_int_equal(rt_image_write_pfm(path, rgb, INT_MAX, INT_MAX), RT_ERR_IMAGE_TOO_LARGE);
            assert_int_equal(rt_image_write_pfm(path, rgb, 1 << 14, (1 << 14) + 1), RT_ERR_IMAGE_TOO_LARGE);
        }
        assert_false(file_exists(path));
    }
}

static void read_rejects_bad_arguments(void **state)
{
    float *out = NULL;
    int w = 0, h = 0;
    (void)state;
    assert_int_equal(rt_image_read(NULL, &out, &w, &h), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_read(TMP("x.ppm"), NULL, &w, &h), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_read(TMP("x.ppm"), &out, NULL, &h), RT_ERR_INVALID_ARGUMENT);
    assert_int_equal(rt_image_read(TMP("x.ppm"), &out, &w, NULL), RT_ERR_INVALID_ARGUMENT);
    assert_null(out);
}

static void write_into_missing_directory_is_io_error_and_leaves_no_file(void **state)
{
    float rgb[W * H * 3];
    static const char *const paths[] = {
        TMP("no_such_dir/a.ppm"), TMP("no_such_dir/a.png"), TMP("no_such_dir/a.pfm")
    };
    size_t i;
    (void)state;
    make_image(rgb);
    assert_int_equal(rt_image_write_ppm(paths[0], rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_IO);
    assert_int_equal(rt_image_write_pfm(paths[2], rgb, W, H), RT_ERR_IO);
    assert_int_equal(rt_image_write_png(paths[1], rgb, W, H, RT_TRANSFER_SRGB),
                     rt_image_png_supported() ? RT_ERR_IO : RT_ERR_UNSUPPORTED);
    for (i = 0; i < 3; ++i) {
        if (i != 1 || rt_image_png_supported())
            assert_int_equal(rt_image_write(paths[i], rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_IO);
        assert_false(file_exists(paths[i]));
    }
    assert_int_equal(rt_image_write_ppm("", rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_IO);
}

static void reading_missing_empty_or_unknown_file_is_io_error(void **state)
{
    (void)state;
    expect_read_fails(TMP("does_not_exist.ppm"), RT_ERR_IO);
    expect_read_fails(RT_TEST_TMP_DIR, RT_ERR_IO);   /* a directory */
    expect_bytes_read_fail(TMP("empty.ppm"), "", 0, RT_ERR_IO);
    expect_bytes_read_fail(TMP("one.ppm"), "P", 1, RT_ERR_IO);
    expect_bytes_read_fail(TMP("gif.png"), "GIF89a\x01\x00\x01\x00", 10, RT_ERR_IO);
}

static void write_dispatches_on_extension_ignoring_case(void **state)
{
    static const struct { const char *path; const char *magic; size_t len; int png; } cases[] = {
        { TMP("dispatch.ppm"), "P6\n", 3, 0 },
        { TMP("dispatch.Ppm"), "P6\n", 3, 0 },
        { TMP("dispatch.pfm"), "PF\n", 3, 0 },
        { TMP("dispatch.PFM"), "PF\n", 3, 0 },
        { TMP("dispatch.png"), "\x89PNG\r\n\x1a\n", 8, 1 },
        { TMP("dispatch.PNG"), "\x89PNG\r\n\x1a\n", 8, 1 },
        { TMP("dispatch.x.pNg"), "\x89PNG\r\n\x1a\n", 8, 1 },
    };
    float rgb[W * H * 3], *out;
    unsigned char *data;
    size_t i, len;
    int w, h;
    (void)state;
    make_image(rgb);
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        if (cases[i].png && !rt_image_png_supported()) {
            assert_int_equal(rt_image_write(cases[i].path, rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_UNSUPPORTED);
            continue;
        }
        assert_int_equal(rt_image_write(cases[i].path, rgb, W, H, RT_TRANSFER_LINEAR), RT_OK);
        data = read_file(cases[i].path, &len);
        assert_true(len > cases[i].len);
        assert_memory_equal(data, cases[i].magic, cases[i].len);
        free(data);
        out = NULL;
        assert_int_equal(rt_image_read(cases[i].path, &out, &w, &h), RT_OK);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        free(out);
        assert_int_equal(remove(cases[i].path), 0);
    }
}

static void write_rejects_unknown_or_missing_extension(void **state)
{
    static const char *const paths[] = {
        TMP("unknown.jpg"), TMP("noext"), TMP("trailing."), TMP("dir.png/file"),
        TMP("image.png.bak"), TMP("image.pngx"), TMP("image.pn"), TMP("image.PPM ")
    };
    float rgb[3] = {0.5f, 0.5f, 0.5f};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof paths / sizeof paths[0]; ++i) {
        assert_int_equal(rt_image_write(paths[i], rgb, 1, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
        assert_false(file_exists(paths[i]));
    }
    assert_int_equal(rt_image_write(NULL, rgb, 1, 1, RT_TRANSFER_SRGB), RT_ERR_INVALID_ARGUMENT);
    /* the transfer is ignored for PFM */
    assert_int_equal(rt_image_write(TMP("ignored.pfm"), rgb, 1, 1, (rt_transfer)9), RT_OK);
    assert_int_equal(remove(TMP("ignored.pfm")), 0);
}

static void write_replaces_an_existing_file(void **state)
{
    const char *path = TMP("replace.ppm");
    float rgb[3] = {1.0f, 0.0f, 0.5f}, *out = NULL;
    int w = 0, h = 0;
    (void)state;
    write_file(path, "old contents that are longer than the new image file", 52);
    assert_int_equal(rt_image_write_ppm(path, rgb, 1, 1, RT_TRANSFER_LINEAR), RT_OK);
    assert_int_equal(rt_image_read(path, &out, &w, &h), RT_OK);
    assert_int_equal(w, 1);
    assert_true(out[0] == 1.0f && out[1] == 0.0f && out[2] == 128.0f / 255.0f);
    free(out);
    assert_int_equal(remove(path), 0);
}

#if RT_TEST_POSIX
/* A file-size limit makes the write fail part-way (EFBIG): the partial file
 * must be gone afterwards. */
static void failed_write_removes_the_partial_file(void **state)
{
    static const char *const paths[] = {
        TMP("partial.ppm"), TMP("partial.pfm"), TMP("partial.png")
    };
    enum { N = 64 };
    float *rgb = (float *)malloc(N * N * 3 * sizeof *rgb);
    struct rlimit old_limit, limit;
    void (*old_handler)(int);
    rt_status st[3];
    uint32_t seed = 12345u;
    int i;
    (void)state;
    assert_non_null(rgb);
    for (i = 0; i < N * N * 3; ++i) { /* noise, so PNG cannot compress it */
        seed = seed * 1664525u + 1013904223u;
        rgb[i] = (float)(seed >> 24) / 255.0f;
    }
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    old_handler = signal(SIGXFSZ, SIG_IGN);
    limit = old_limit;
    limit.rlim_cur = 1000;
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &limit), 0);
    st[0] = rt_image_write_ppm(paths[0], rgb, N, N, RT_TRANSFER_SRGB);
    st[1] = rt_image_write_pfm(paths[1], rgb, N, N);
    st[2] = rt_image_write_png(paths[2], rgb, N, N, RT_TRANSFER_SRGB);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old_limit), 0);
    signal(SIGXFSZ, old_handler);
    free(rgb);
    assert_int_equal(st[0], RT_ERR_IO);
    assert_int_equal(st[1], RT_ERR_IO);
    assert_int_equal(st[2], rt_image_png_supported() ? RT_ERR_IO : RT_ERR_UNSUPPORTED);
    for (i = 0; i < 3; ++i)
        assert_false(file_exists(paths[i]));
}

/* A failed write to something that is not a regular file (here a symlink to
 * /dev/full) is reported but never deletes it. */
static void failed_write_to_a_device_reports_io_and_keeps_it(void **state)
{
    const char *link_path = TMP("full.ppm");
    float rgb[W * H * 3];
    (void)state;
    if (!file_exists("/dev/full"))
        skip();
    (void)remove(link_path);
    assert_int_equal(symlink("/dev/full", link_path), 0);
    make_image(rgb);
    assert_int_equal(rt_image_write_ppm(link_path, rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_IO);
    assert_int_equal(rt_image_write_pfm(link_path, rgb, W, H), RT_ERR_IO);
    if (rt_image_png_supported())
        assert_int_equal(rt_image_write_png(link_path, rgb, W, H, RT_TRANSFER_SRGB), RT_ERR_IO);
    assert_true(file_exists(link_path));   /* the link is still there */
    assert_int_equal(remove(link_path), 0);
    assert_true(file_exists("/dev/full"));
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(to_byte_zero_is_zero),
        cmocka_unit_test(to_byte_one_is_255),
        cmocka_unit_test(to_byte_srgb_matches_definition),
        cmocka_unit_test(to_byte_clamps_above_one),
        cmocka_unit_test(to_byte_clamps_below_zero),
        cmocka_unit_test(to_byte_nan_is_zero),
        cmocka_unit_test(to_byte_srgb_half_is_188),
        cmocka_unit_test(to_byte_linear_half_is_128),
        cmocka_unit_test(to_byte_srgb_uses_linear_segment_near_black),
        cmocka_unit_test(to_byte_matches_reference_formula_and_is_monotonic),
        cmocka_unit_test(linear_to_byte_rounds_at_every_half_way_point),
        cmocka_unit_test(to_bytes_converts_every_component_in_order),
        cmocka_unit_test(to_bytes_rejects_bad_arguments),
        cmocka_unit_test(ppm_file_is_p6_header_then_rows_top_first),
        cmocka_unit_test(ppm_round_trip_equals_bytes_over_255),
        cmocka_unit_test(ppm_reader_accepts_comments_and_any_whitespace),
        cmocka_unit_test(ppm_reader_scales_by_maxval_including_16_bit),
        cmocka_unit_test(malformed_ppm_is_io_error),
        cmocka_unit_test(header_over_max_pixels_is_image_too_large),
        cmocka_unit_test(pfm_file_is_little_endian_bottom_row_first),
        cmocka_unit_test(pfm_round_trip_is_bit_exact),
        cmocka_unit_test(pfm_reader_accepts_big_endian_and_other_scales),
        cmocka_unit_test(pfm_reader_replicates_greyscale_pf),
        cmocka_unit_test(malformed_pfm_is_io_error),
        cmocka_unit_test(png_round_trip_equals_bytes_over_255),
        cmocka_unit_test(png_records_srgb_chunk_or_linear_gamma),
        cmocka_unit_test(write_bytes_gives_the_float_writers_file),
        cmocka_unit_test(write_bytes_rejects_bad_arguments),
        cmocka_unit_test(png_reader_converts_grey_alpha_palette_16_bit_and_interlaced),
        cmocka_unit_test(truncated_or_corrupt_png_is_io_error),
        cmocka_unit_test(png_without_libpng_is_unsupported),
        cmocka_unit_test(writers_reject_bad_arguments_and_create_nothing),
        cmocka_unit_test(read_rejects_bad_arguments),
        cmocka_unit_test(write_into_missing_directory_is_io_error_and_leaves_no_file),
        cmocka_unit_test(reading_missing_empty_or_unknown_file_is_io_error),
        cmocka_unit_test(write_dispatches_on_extension_ignoring_case),
        cmocka_unit_test(write_rejects_unknown_or_missing_extension),
        cmocka_unit_test(write_replaces_an_existing_file),
#if RT_TEST_POSIX
        cmocka_unit_test(failed_write_removes_the_partial_file),
        cmocka_unit_test(failed_write_to_a_device_reports_io_and_keeps_it),
#endif
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
