/* Keeping a long run's samples for its plots in bounded memory (rnd_ prefix), every peak kept.
 * Up to `cap` rows the samples are kept as they are. Beyond, the run is cut into bins of
 * `stride` consecutive samples (4, then 8, 16 ...: the stride doubles whenever the rows are
 * full again) and each bin is two rows: at the bin's first and last time, each column's lowest
 * and highest value in the bin, in the order they came. A line through the rows thus reaches
 * every column's extremes, each at most one bin from its time (with cap 16384 and a plot
 * ~1000 px wide, a bin is a fraction of a pixel); plain decimation lost a one-sample peak.
 * NaN (a column undefined there) is passed over inside a bin; a bin with no number is NaN. */
#ifndef SCANSIM_RENDER_KEEP_H
#define SCANSIM_RENDER_KEEP_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rnd_keep {
    int ncols, time_col;   /* columns per row; the one holding time (bins: first and last) */
    size_t cap;            /* rows at most (a multiple of 4) */
    size_t n;              /* rows kept */
    size_t stride, in_bin; /* samples per bin (1: rows are samples); samples in the last bin */
    double *block;         /* ncols columns of cap rows, column c at block + c * cap */
} rnd_keep;

/* Set up k for rows of ncols values, time in column time_col, at most cap rows (rounded down
 * to a multiple of 4, at least 8). Returns 0, or -1 (out of memory, bad arguments). */
int rnd_keep_init(rnd_keep *k, int ncols, int time_col, size_t cap);

/* Keep one sample of ncols values (in time order). */
void rnd_keep_add(rnd_keep *k, const double *values);

/* Column c of the kept rows (k->n values). */
static inline double *rnd_keep_column(const rnd_keep *k, int c)
{
    return k->block + (size_t)c * k->cap;
}

void rnd_keep_free(rnd_keep *k); /* safe on a zeroed or freed k */

#ifdef __cplusplus
}
#endif
#endif
