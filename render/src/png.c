/* PNG writing with libpng: BGRX rows in, RGB out (each row converted here, then written). */
#include "render/png.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct png_job {
    char *err;
    size_t errlen;
    const char *path;
} png_job;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_job *j = png_get_error_ptr(png);
    if (j->err) snprintf(j->err, j->errlen, "%s: libpng: %s", j->path, msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static const int filters[5] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG,
                               PNG_FILTER_PAETH};

/* One row of w BGRX pixels as RGB bytes. Done here rather than by libpng's transforms
 * (png_set_bgr, png_set_filler), which cost a fifth of the encoding time of a plot. */
static void bgrx_to_rgb(const uint8_t *bgrx, int w, png_bytep rgb)
{
    for (int x = 0; x < w; x++, bgrx += 4, rgb += 3) {
        rgb[0] = bgrx[2];
        rgb[1] = bgrx[1];
        rgb[2] = bgrx[0];
    }
}

/* The libpng part, separate so that setjmp's restrictions on locals stay in one frame. */
static int encode(FILE *f, const uint8_t *bgrx, int w, int h, size_t stride, int level, int filter,
                  png_job *job, png_bytep rgb)
{
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, job, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        if (job->err) snprintf(job->err, job->errlen, "%s: libpng: out of memory", job->path);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, level);
    /* zlib's hash table at half its default size: it is slid every 32 KiB of input, which at
     * level 1 is ~40 % of the instructions; the plots encode ~8 % faster, 0.02 % larger */
    png_set_compression_mem_level(png, 7);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, filters[filter]);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        bgrx_to_rgb(bgrx + (size_t)y * stride, w, rgb);
        png_write_row(png, rgb);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int rnd_png_write_bgrx(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                       int level, int filter, char *err, size_t errlen)
{
    if (!path || !bgrx || w < 1 || h < 1 || level < 0 || level > 9 || filter < 0 || filter > 4) {
        if (err) snprintf(err, errlen, "%s: bad PNG arguments", path ? path : "(null)");
        return -1;
    }
    size_t n = strlen(path) + 5;
    char *tmp = malloc(n);
    png_bytep rgb = malloc((size_t)w * 3);
    if (!tmp || !rgb) {
        free(tmp);
        free(rgb);
        if (err) snprintf(err, errlen, "%s: out of memory", path);
        return -1;
    }
    snprintf(tmp, n, "%s.tmp", path);
    png_job job = {err, errlen, path};
    int rc = -1;
    FILE *f = fopen(tmp, "wb");
    if (f) setvbuf(f, NULL, _IOFBF, (size_t)1 << 16); /* libpng writes 8 KiB at a time */
    if (!f) {
        if (err) snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
    } else {
        rc = encode(f, bgrx, w, h, stride, level, filter, &job, rgb);
        if (fclose(f) != 0 && rc == 0) {
            if (err) snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
            rc = -1;
        }
        if (rc == 0 && rename(tmp, path) != 0) {
            if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
            rc = -1;
        }
        if (rc != 0) remove(tmp);
    }
    free(tmp);
    free(rgb);
    return rc;
}
