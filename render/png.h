/* PNG files from 8-bit BGRX pixel buffers through libpng (rnd_ prefix). */
#ifndef SCANSIM_RENDER_PNG_H
#define SCANSIM_RENDER_PNG_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes an RGB PNG of w x h pixels from bgrx (4 bytes a pixel: blue, green, red, unused; row 0
 * at the top; stride bytes between rows), with zlib level 0..9 and PNG filter 0 none, 1 sub,
 * 2 up, 3 average, 4 Paeth. The file is written as path + ".tmp" and renamed, so path is either
 * complete or absent. Returns 0, or -1 with a message naming the file in err (may be NULL). */
int rnd_png_write_bgrx(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                       int level, int filter, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
