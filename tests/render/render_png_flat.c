/* The flat-image PNG writer (render/png.h, rnd_png_write_bgrx_flat; issue 15) is lossless:
 * libpng reads back the pixels written, for images that exercise each of its matches (runs of
 * a byte, of a pixel, rows repeated), none of them (noise: every byte a literal), the longest
 * and shortest matches, a row stride wider than the image, and sizes of 1 pixel and wider than
 * a row's match limit; its files are checked by libpng (chunk CRCs, the zlib stream's
 * checksum). And a plot-like image comes out far smaller than raw. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/png.h"

static uint32_t rng = 12345;
static uint8_t next_byte(void)
{
    rng = rng * 1103515245u + 12345u;
    return (uint8_t)(rng >> 16);
}

/* Write w x h BGRX pixels (stride bytes a row) and read them back with libpng; the file's size
 * in *bytes. */
static void round_trip(const uint8_t *bgrx, int w, int h, size_t stride, long *bytes)
{
    char err[256] = "";
    assert_int_equal(rnd_png_write_bgrx_flat("flat.png", bgrx, w, h, stride, err, sizeof err), 0);
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_file(&img, "flat.png"));
    assert_int_equal(img.width, (unsigned)w);
    assert_int_equal(img.height, (unsigned)h);
    img.format = PNG_FORMAT_BGRA;
    uint8_t *back = malloc(PNG_IMAGE_SIZE(img));
    assert_non_null(back);
    assert_true(png_image_finish_read(&img, NULL, back, 0, NULL));
    assert_int_equal(img.warning_or_error, 0);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) /* blue, green, red; the fourth byte is not written */
                if (back[((size_t)y * w + x) * 4 + c] != bgrx[(size_t)y * stride + 4 * x + c])
                    fail_msg("pixel (%d, %d) channel %d differs", x, y, c);
    free(back);
    FILE *f = fopen("flat.png", "rb");
    fseek(f, 0, SEEK_END);
    *bytes = ftell(f);
    fclose(f);
}

static void lossless(void **st)
{
    (void)st;
    enum { W = 700, H = 90 };
    const size_t stride = 4 * W + 64; /* wider than the image */
    uint8_t *img = malloc(stride * H);
    assert_non_null(img);
    long bytes;
    memset(img, 0xff, stride * H); /* white: runs of one byte and repeated rows */
    round_trip(img, W, H, stride, &bytes);
    assert_true(bytes < 3 * W * H / 50);
    for (size_t i = 0; i < stride * H; i++) img[i] = next_byte(); /* noise: literals */
    round_trip(img, W, H, stride, &bytes);
    for (int y = 0; y < H; y++) /* a plot: white, a grid, a colour run, a trace, text-like noise */
        for (int x = 0; x < W; x++) {
            uint8_t *p = img + (size_t)y * stride + 4 * x;
            p[0] = p[1] = p[2] = 0xff;
            if (x % 100 == 0 || y % 30 == 0) p[0] = p[1] = p[2] = 0;
            if (y > 40 && y < 50 && x > 10 && x < 600) p[0] = 180, p[1] = 119, p[2] = 31;
            if (abs(y - (45 + (int)(30.0 * (x % 97) / 97.0))) < 2) p[0] = 40, p[1] = 39, p[2] = 214;
            if (y > 70 && x < 50) p[0] = p[1] = p[2] = next_byte();
            if (x == y) p[1] = 1; /* a single differing byte in a run */
        }
    round_trip(img, W, H, stride, &bytes);
    assert_true(bytes < 3 * W * H / 10);
    round_trip(img, 1, 1, stride, &bytes);   /* one pixel */
    round_trip(img, 1, H, stride, &bytes);   /* one column */
    round_trip(img, W, 1, stride, &bytes);   /* one row: no row above */
    round_trip(img, 86, 3, stride, &bytes);  /* a row of 259 bytes: one past the longest match */
    round_trip(img, 85, 3, stride, &bytes);  /* 256 */
    free(img);
    char err[256] = "";
    uint8_t px[4] = {0};
    assert_int_equal(rnd_png_write_bgrx_flat("no/such/dir/f.png", px, 1, 1, 4, err, sizeof err), -1);
    assert_non_null(strstr(err, "no/such/dir/f.png"));
    assert_int_equal(rnd_png_write_bgrx_flat("f.png", px, 0, 1, 4, err, sizeof err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lossless),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
