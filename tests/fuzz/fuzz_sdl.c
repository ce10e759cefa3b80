/*
 * libFuzzer target: the scene-file loader (rt/sdl.h) on arbitrary text.
 *
 * The first input byte picks an allocation to refuse (bit 7 set: the
 * (byte & 0x7f)-th request of the rt allocator, see rt/alloc.h), the rest is
 * the scene text.  Checked (abort() on violation):
 *   - a load returns RT_OK or one of its documented statuses;
 *   - on failure *out is all zeros, err says why (status equal, a kind other
 *     than NONE, a NUL-terminated non-empty message) and nothing is leaked
 *     (LeakSanitizer, and the allocator's live-block count returns to 0);
 *   - on success the scene commits and renders a tiny image.
 * Inputs that could make the loader read outside the run's directory
 * (an #include together with a '/') are skipped; #include of a plain name
 * finds the files beside the run (scripts/fuzz.sh runs it in
 * tests/fuzz/corpus/sdl_include).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rt/rt.h"
#include "rt/sdl.h"
#include "../fail_alloc.h"

static void check_failed(int line, const char *what)
{
    fprintf(stderr, "fuzz_sdl: check failed at line %d: %s\n", line, what);
    abort();
}
#define CHECK(c) do { if (!(c)) check_failed(__LINE__, #c); } while (0)

static fail_alloc fa;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int installed;
    rt_sdl_options opts;
    rt_sdl_scene out, zero;
    rt_sdl_error err;
    rt_status st;
    char *text;
    long fail_at = 0;

    if (!installed) {
        CHECK(rt_set_allocator(fail_alloc_fn, &fa) == RT_OK);
        installed = 1;
    }
    if (size > 0) {
        if (data[0] & 0x80)
            fail_at = data[0] & 0x7f;
        data++;
        size--;
    }
    text = malloc(size + 1);
    CHECK(text != NULL);
    memcpy(text, data, size);
    text[size] = '\0';
    if (strstr(text, "include") != NULL && strchr(text, '/') != NULL) {
        free(text);
        return 0;
    }

    rt_sdl_options_init(&opts);
    opts.image_width = 16;
    opts.image_height = 12;
    opts.max_include_depth = 8;
    memset(&out, 0x5a, sizeof out);
    memset(&zero, 0, sizeof zero);
    fail_alloc_arm(&fa, fail_at);
    st = rt_sdl_load_string(text, "fuzz.pov", &opts, &out, &err);
    fail_alloc_disarm(&fa);
    if (st != RT_OK) {
        CHECK(st == RT_ERR_SCENE_FILE || st == RT_ERR_UNSUPPORTED || st == RT_ERR_IO ||
              st == RT_ERR_OUT_OF_MEMORY);
        CHECK(memcmp(&out, &zero, sizeof out) == 0);
        CHECK(err.status == st);
        CHECK(err.kind != RT_SDL_ERR_NONE);
        CHECK(memchr(err.message, '\0', sizeof err.message) != NULL);
        CHECK(err.message[0] != '\0');
        if (fa.refused)
            CHECK(st == RT_ERR_OUT_OF_MEMORY || st == RT_ERR_IO);
    } else {
        rt_render_options ro;
        float rgb[8 * 6 * 3];
        CHECK(out.scene != NULL);
        CHECK(err.kind == RT_SDL_ERR_NONE);
        CHECK(rt_scene_commit(out.scene) == RT_OK);
        rt_render_options_init(&ro, 8, 6);
        st = rt_render(out.scene, &out.camera, &ro, rgb);
        CHECK(st == RT_OK);
        rt_sdl_scene_release(&out);
        CHECK(out.scene == NULL);
    }
    CHECK(fa.live == 0);
    free(text);
    return 0;
}
