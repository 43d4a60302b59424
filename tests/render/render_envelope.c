/* The per-pixel-column envelope the plots draw (render/envelope.h): it keeps every point that
 * decides what a column shows (the first, the lowest, the highest and the last of the column,
 * in order), so a one-sample peak survives; it drops the rest; and a figure drawn from a long
 * trace still shows the trace's extremes. Checked against a brute-force scan of the input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/envelope.h"

#define N 20001
#define COLUMNS 700

static double x[N], y[N], ox[N], oy[N];

/* A noisy sine with single-sample spikes, sampled every 1 ms over 20 s (a run's trace). */
static void fill(void)
{
    unsigned s = 12345;
    for (int i = 0; i < N; i++) {
        s = s * 1103515245u + 12345u;
        x[i] = 1e-3 * i;
        y[i] = sin(0.7 * x[i]) + 1e-3 * (double)((s >> 16) % 1000);
    }
    y[4321] = 5.0;   /* a one-sample peak */
    y[17000] = -4.0; /* and a dip */
}

static long column_of(double v) { long c = (long)floor(v / 20.0 * COLUMNS); return c >= COLUMNS ? COLUMNS - 1 : c; }

static void keeps_each_columns_extremes_in_order(void **st)
{
    (void)st;
    fill();
    size_t m = rnd_envelope(x, y, N, 0.0, 20.0, COLUMNS, ox, oy);
    assert_true(m <= 4 * COLUMNS); /* at most four points a column */
    assert_true(m >= COLUMNS);     /* every column holds points here, and keeps one at least */
    /* a subsequence of the input: each kept point is an input point, in increasing order */
    size_t j = 0;
    for (size_t k = 0; k < m; k++) {
        while (j < N && !(x[j] == ox[k] && y[j] == oy[k])) j++;
        assert_true(j < N);
        j++;
    }
    assert_true(ox[0] == x[0] && oy[0] == y[0]);
    assert_true(ox[m - 1] == x[N - 1] && oy[m - 1] == y[N - 1]);
    /* each column's extremes, found by brute force, are kept */
    for (long c = 0; c < COLUMNS; c++) {
        double lo = HUGE_VAL, hi = -HUGE_VAL, klo = HUGE_VAL, khi = -HUGE_VAL;
        for (int i = 0; i < N; i++)
            if (column_of(x[i]) == c) lo = fmin(lo, y[i]), hi = fmax(hi, y[i]);
        for (size_t k = 0; k < m; k++)
            if (column_of(ox[k]) == c) klo = fmin(klo, oy[k]), khi = fmax(khi, oy[k]);
        assert_true(lo == klo);
        assert_true(hi == khi);
    }
    /* so the spikes stay */
    double top = -HUGE_VAL, bottom = HUGE_VAL;
    for (size_t k = 0; k < m; k++) top = fmax(top, oy[k]), bottom = fmin(bottom, oy[k]);
    assert_true(top == 5.0);
    assert_true(bottom == -4.0);
}

static void thins_in_place_the_same_way(void **st)
{
    (void)st;
    fill();
    size_t m = rnd_envelope(x, y, N, 0.0, 20.0, COLUMNS, ox, oy);
    static double ix[N], iy[N];
    memcpy(ix, x, sizeof x);
    memcpy(iy, y, sizeof y);
    assert_int_equal(rnd_envelope(ix, iy, N, 0.0, 20.0, COLUMNS, ix, iy), m);
    assert_memory_equal(ix, ox, m * sizeof *ox);
    assert_memory_equal(iy, oy, m * sizeof *oy);
}

static void drops_nothing_where_it_cannot_thin(void **st)
{
    (void)st;
    fill();
    /* no columns, or an empty window: every point stays */
    assert_int_equal(rnd_envelope(x, y, N, 0.0, 20.0, 0, ox, oy), N);
    assert_int_equal(rnd_envelope(x, y, N, 1.0, 1.0, COLUMNS, ox, oy), N);
    assert_memory_equal(oy, y, sizeof y);
    /* at most four points in any column (here two at most): every point stays */
    static double sx[2 * COLUMNS];
    for (int i = 0; i < 2 * COLUMNS; i++) sx[i] = 20.0 * (i + 0.5) / (2 * COLUMNS);
    assert_int_equal(rnd_envelope(sx, y, 2 * COLUMNS, 0.0, 20.0, COLUMNS, ox, oy), 2 * COLUMNS);
    assert_memory_equal(ox, sx, sizeof sx);
    assert_memory_equal(oy, y, 2 * COLUMNS * sizeof *oy);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(keeps_each_columns_extremes_in_order),
        cmocka_unit_test(thins_in_place_the_same_way),
        cmocka_unit_test(drops_nothing_where_it_cannot_thin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
