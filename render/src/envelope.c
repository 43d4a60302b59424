/* rnd_envelope (render/envelope.h): per pixel column the first, lowest, highest and last point. */
#include "render/envelope.h"

#include <math.h>
#include <string.h>

/* The column of x: 0..columns-1. */
static long column_of(double x, double x0, double x1, int columns)
{
    double c = floor((x - x0) / (x1 - x0) * columns);
    return c < 0 ? 0 : c >= columns ? columns - 1 : (long)c;
}

size_t rnd_envelope(const double *x, const double *y, size_t n, double x0, double x1, int columns,
                    double *ox, double *oy)
{
    if (columns < 1 || !(x1 > x0) || n <= 4) {
        if (n) {
            memmove(ox, x, n * sizeof *ox);
            memmove(oy, y, n * sizeof *oy);
        }
        return n;
    }
    size_t out = 0, i = 0;
    while (i < n) {
        long col = column_of(x[i], x0, x1, columns);
        size_t first = i, lo = i, hi = i, last = i;
        for (i++; i < n && column_of(x[i], x0, x1, columns) == col; i++) {
            if (y[i] < y[lo]) lo = i;
            if (y[i] > y[hi]) hi = i;
            last = i;
        }
        /* first, then the extremes in the order they came, then last; each once */
        size_t keep[4] = {first, lo < hi ? lo : hi, lo < hi ? hi : lo, last};
        for (int k = 0; k < 4; k++) {
            if (k > 0 && keep[k] == keep[k - 1]) continue;
            ox[out] = x[keep[k]];
            oy[out] = y[keep[k]];
            out++;
        }
    }
    return out;
}
