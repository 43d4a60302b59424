/* Keeping a long run's samples for its plots, every peak kept (render/keep.h). */
#include "render/keep.h"

#include <math.h>
#include <stdlib.h>

int rnd_keep_init(rnd_keep *k, int ncols, int time_col, size_t cap)
{
    *k = (rnd_keep){0};
    cap -= cap % 4;
    if (ncols < 1 || time_col < 0 || time_col >= ncols || cap < 8) return -1;
    k->block = malloc((size_t)ncols * cap * sizeof *k->block);
    if (!k->block) return -1;
    k->ncols = ncols;
    k->time_col = time_col;
    k->cap = cap;
    k->stride = 1;
    return 0;
}

void rnd_keep_free(rnd_keep *k)
{
    if (!k) return;
    free(k->block);
    *k = (rnd_keep){0};
}

/* The m values v[0..m-1] (in time order) as a bin's two: the lowest and the highest, the one
 * that came first into *a. NaNs are passed over; none but NaNs gives NaN twice. */
static void extremes(const double *v, int m, double *a, double *b)
{
    int lo = -1, hi = -1;
    for (int i = 0; i < m; i++) {
        if (isnan(v[i])) continue;
        if (lo < 0 || v[i] < v[lo]) lo = i;
        if (hi < 0 || v[i] > v[hi]) hi = i;
    }
    if (lo < 0) {
        *a = *b = NAN;
        return;
    }
    *a = v[lo < hi ? lo : hi];
    *b = v[lo < hi ? hi : lo];
}

/* Rows r .. r+m-1 of every column as two rows at out, out+1 (out <= r: in place). */
static void merge_rows(rnd_keep *k, size_t r, int m, size_t out)
{
    for (int c = 0; c < k->ncols; c++) {
        double *col = rnd_keep_column(k, c);
        if (c == k->time_col) {
            double first = col[r], last = col[r + (size_t)m - 1];
            col[out] = first;
            col[out + 1] = last;
        } else {
            double v[4];
            for (int i = 0; i < m; i++) v[i] = col[r + (size_t)i];
            extremes(v, m, &col[out], &col[out + 1]);
        }
    }
}

/* The rows are full: halve them. Samples as rows become bins of 4 (two rows each); bins
 * become bins of twice as many samples. */
static void compress(rnd_keep *k)
{
    for (size_t r = 0, out = 0; r < k->n; r += 4, out += 2) merge_rows(k, r, 4, out);
    k->n /= 2;
    k->stride = k->stride == 1 ? 4 : 2 * k->stride;
    k->in_bin = k->stride; /* every bin is complete */
}

void rnd_keep_add(rnd_keep *k, const double *values)
{
    if (!k->block) return;
    if (k->stride == 1 && k->n < k->cap) { /* samples kept as they are */
        for (int c = 0; c < k->ncols; c++) rnd_keep_column(k, c)[k->n] = values[c];
        k->n++;
        return;
    }
    if (k->stride == 1 || (k->in_bin == k->stride && k->n == k->cap)) compress(k);
    if (k->in_bin == k->stride) { /* a new bin: two rows, both the sample */
        for (int c = 0; c < k->ncols; c++) {
            double *col = rnd_keep_column(k, c);
            col[k->n] = col[k->n + 1] = values[c];
        }
        k->n += 2;
        k->in_bin = 1;
        return;
    }
    /* into the last bin: its two rows and the sample make its two rows again */
    const size_t a = k->n - 2;
    for (int c = 0; c < k->ncols; c++) {
        double *col = rnd_keep_column(k, c);
        if (c == k->time_col) {
            col[a + 1] = values[c];
        } else {
            double v[3] = {col[a], col[a + 1], values[c]};
            extremes(v, 3, &col[a], &col[a + 1]);
        }
    }
    k->in_bin++;
}
