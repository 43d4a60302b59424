/* Thinning a curve to what the pixels can show (rnd_ prefix): of the points that fall into one
 * pixel column keep the first, the lowest, the highest and the last, in their order. A line
 * through them covers the same pixels as the line through all points (the column's vertical
 * extent, and the joins to the neighbouring columns), so every peak stays while a 20 000-point
 * trace on a 700-pixel axis costs cairo 2 800 points. */
#ifndef SCANSIM_RENDER_ENVELOPE_H
#define SCANSIM_RENDER_ENVELOPE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Thin the n points (x[i], y[i]), x non-decreasing and finite, y finite, drawn with x0..x1
 * over `columns` pixel columns, into (ox, oy), which have room for n points and may be x and y
 * themselves (thinning in place); the order is kept.
 * Returns the number written (n itself when columns < 1 or x1 <= x0: nothing is dropped).
 * Points outside x0..x1 fall into the first or last column. */
size_t rnd_envelope(const double *x, const double *y, size_t n, double x0, double x1, int columns,
                    double *ox, double *oy);

#ifdef __cplusplus
}
#endif
#endif
