/* Helpers shared by the render_* frame tests: reading a PNG back, comparing files, making
 * directories, and a hand-written saved run. */
#ifndef SCANSIM_TESTS_RENDER_TEST_UTIL_H
#define SCANSIM_TESTS_RENDER_TEST_UTIL_H

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* An RGB image read back from a PNG. */
typedef struct rgb_image {
    int w, h;
    unsigned char *px; /* w*h*3 */
} rgb_image;

/* Reads an 8-bit RGB PNG; returns 0 or -1. */
static inline int read_png_rgb(const char *path, rgb_image *img)
{
    img->w = img->h = 0;
    img->px = NULL;
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, path)) return -1;
    im.format = PNG_FORMAT_RGB;
    img->w = (int)im.width;
    img->h = (int)im.height;
    img->px = malloc(PNG_IMAGE_SIZE(im));
    if (!img->px || !png_image_finish_read(&im, NULL, img->px, 0, NULL)) {
        png_image_free(&im);
        free(img->px);
        img->px = NULL;
        return -1;
    }
    return 0;
}

static inline const unsigned char *pixel(const rgb_image *img, int x, int y)
{
    return img->px + 3 * ((size_t)y * img->w + x);
}

/* The whole content of a file (malloc'd, with a NUL after it), or NULL; *n its length. */
static inline unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *b = malloc(len > 0 ? (size_t)len + 1 : 1);
    *n = b ? fread(b, 1, len > 0 ? (size_t)len : 0, f) : 0;
    if (b) b[*n] = 0;
    fclose(f);
    return b;
}

/* 1 when both files exist and hold the same bytes. */
static inline int same_bytes(const char *a, const char *b)
{
    size_t na = 0, nb = 0;
    unsigned char *x = slurp(a, &na), *y = slurp(b, &nb);
    int same = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

static inline int file_exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* Number of frame_*.png files in dir/frames (0 when the directory is absent). */
static inline int count_frames(const char *dir)
{
    char p[1024];
    int n = 0;
    for (;; n++) {
        snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir, n);
        if (!file_exists(p)) break;
    }
    return n;
}

#endif
