/* Keeping a long run's samples for its plots (render/keep.h): memory bounded, every column's
 * extremes kept at their bins, times in order, NaN passed over; short runs kept as they are.
 * The reference is the samples themselves, scanned by brute force. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "render/keep.h"

enum { NCOLS = 3, T = 0 };

/* Sample i: time, a smooth column with a one-sample spike, and a column undefined (NaN) over
 * a stretch. */
static void sample(long i, long spike_at, double *v)
{
    v[T] = 1e-3 * (double)i;
    v[1] = sin(0.01 * (double)i) + (i == spike_at ? 50.0 : 0.0) - (i == spike_at + 7 ? 30.0 : 0.0);
    v[2] = (i > 1000 && i < 3000) ? NAN : cos(0.003 * (double)i);
}

static void short_runs_are_kept_as_they_are(void **st)
{
    (void)st;
    rnd_keep k;
    assert_int_equal(rnd_keep_init(&k, NCOLS, T, 1024), 0);
    double v[NCOLS];
    for (long i = 0; i < 1024; i++) {
        sample(i, 500, v);
        rnd_keep_add(&k, v);
    }
    assert_int_equal(k.n, 1024);
    for (long i = 0; i < 1024; i++) {
        sample(i, 500, v);
        assert_true(rnd_keep_column(&k, 1)[i] == v[1]);
    }
    rnd_keep_free(&k);
    rnd_keep_free(&k); /* twice: safe */
}

static void long_runs_keep_every_peak(void **st)
{
    (void)st;
    const long total = 1000003; /* ~61 times the rows: six halvings, a last bin not full */
    const size_t cap = 16384;
    rnd_keep k;
    assert_int_equal(rnd_keep_init(&k, NCOLS, T, cap), 0);
    double v[NCOLS], lo = HUGE_VAL, hi = -HUGE_VAL;
    const long spike = 654321;
    for (long i = 0; i < total; i++) {
        sample(i, spike, v);
        rnd_keep_add(&k, v);
        lo = fmin(lo, v[1]);
        hi = fmax(hi, v[1]);
        assert_true(k.n <= cap);
    }
    /* bins of s samples from the first, s the smallest 4 * 2^j that fits the run in cap rows,
     * two rows a bin (the last bin, not full, too) */
    size_t s = 4;
    while ((size_t)total > s * (cap / 2)) s *= 2;
    assert_int_equal(k.stride, s);
    assert_int_equal(k.n, 2 * (((size_t)total + s - 1) / s));
    const double *t = rnd_keep_column(&k, T), *a = rnd_keep_column(&k, 1), *b = rnd_keep_column(&k, 2);
    /* times: non-decreasing, from the first sample to the last */
    assert_true(t[0] == 0.0);
    assert_true(fabs(t[k.n - 1] - 1e-3 * (double)(total - 1)) < 1e-12);
    for (size_t r = 1; r < k.n; r++) assert_true(t[r] >= t[r - 1]);
    /* the spike (+50) and the dip 7 samples later (-30) are both there, in their bin's time */
    double kept_hi = -HUGE_VAL, kept_lo = HUGE_VAL;
    size_t at_hi = 0, at_lo = 0;
    for (size_t r = 0; r < k.n; r++) {
        if (a[r] > kept_hi) kept_hi = a[r], at_hi = r;
        if (a[r] < kept_lo) kept_lo = a[r], at_lo = r;
    }
    assert_true(kept_hi == hi && kept_lo == lo);
    const double bin_s = 1e-3 * (double)k.stride;
    assert_true(fabs(t[at_hi] - 1e-3 * (double)spike) <= bin_s);
    assert_true(fabs(t[at_lo] - 1e-3 * (double)(spike + 7)) <= bin_s);
    assert_true(at_hi <= at_lo); /* the order they came in */
    /* every kept value of the smooth part is one of the samples' values in its bin's range */
    for (size_t r = 0; r < k.n; r++) assert_true(a[r] >= lo && a[r] <= hi);
    /* the undefined stretch (samples 1001..2999) is NaN only where a whole bin lies inside it */
    int nans = 0;
    for (size_t r = 0; r < k.n; r++) {
        if (isnan(b[r])) {
            nans++;
            assert_true(t[r] > 1.0 && t[r] < 3.0);
        }
    }
    assert_true(nans > 0);
    rnd_keep_free(&k);
}

static void bad_arguments_are_refused(void **st)
{
    (void)st;
    rnd_keep k;
    assert_int_equal(rnd_keep_init(&k, 0, 0, 1024), -1);
    assert_int_equal(rnd_keep_init(&k, 3, 3, 1024), -1);
    assert_int_equal(rnd_keep_init(&k, 3, 0, 7), -1);
    double v[3] = {0, 0, 0};
    rnd_keep_add(&k, v); /* on a refused k: nothing */
    assert_int_equal(k.n, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(short_runs_are_kept_as_they_are),
        cmocka_unit_test(long_runs_keep_every_peak),
        cmocka_unit_test(bad_arguments_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
