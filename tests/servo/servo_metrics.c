/* Step metrics (srv_step_metrics_compute) on the analytic step response of a second-order
 * system y = 1 - e^{-z w t} (cos(wd t) + z / sqrt(1 - z^2) sin(wd t)), z = 0.5, w = 10 rad/s,
 * sampled every 1e-5 s: overshoot = 100 exp(-pi z / sqrt(1 - z^2)) = 16.303 %; the 10 % and
 * 90 % times and the last exit from the 2 % band are found by bisection on the continuous
 * function. The metrics read samples, so they must agree to one sample interval (1e-5 s)
 * and the overshoot to the curvature error at the peak (< 1e-6 %).
 * A response that has not settled (a limit cycle about the target, a record that ends inside
 * the band only as it crosses it, a slow rise that never reaches 90 %) gives NaN, never the
 * record's end time. */
#include "servo/rig/srv_metrics.h"
#include "servo_test_util.h"

#include <stdlib.h>

static const double Z = 0.5, W = 10.0;

static double y_of(double t)
{
    double wd = W * sqrt(1 - Z * Z);
    return 1 - exp(-Z * W * t) * (cos(wd * t) + Z / sqrt(1 - Z * Z) * sin(wd * t));
}

static double bisect(double (*f)(double), double target, double a, double b)
{
    for (int k = 0; k < 200; k++) {
        double m = 0.5 * (a + b);
        if ((f(a) - target) * (f(m) - target) <= 0)
            b = m;
        else
            a = m;
    }
    return 0.5 * (a + b);
}

/* The analytic response y_of on n samples 10 us apart (2 s for 200001); the caller frees. */
static void sample_analytic(size_t n, double **t, double **y)
{
    *t = malloc(n * sizeof **t);
    *y = malloc(n * sizeof **y);
    assert_non_null(*t);
    assert_non_null(*y);
    for (size_t k = 0; k < n; k++) {
        (*t)[k] = 1e-5 * k;
        (*y)[k] = y_of((*t)[k]);
    }
}

static void test_second_order(void **state)
{
    (void)state;
    size_t n = 200001;
    double *t, *y;
    sample_analytic(n, &t, &y);
    srv_step_metrics m;
    assert_int_equal(srv_step_metrics_compute(t, y, y, n, 0, 0, 1, &m), 0);
    double os = 100 * exp(-3.14159265358979323846 * Z / sqrt(1 - Z * Z));
    double wd = W * sqrt(1 - Z * Z), tp = 3.14159265358979323846 / wd;
    double t10 = bisect(y_of, 0.1, 0, tp), t90 = bisect(y_of, 0.9, 0, tp);
    /* last exit from the band: scan the extrema k pi / wd backwards for the last one outside
     * the band, then bisect between it and the following extremum */
    int k = 1;
    while (fabs(y_of((k + 1) * tp) - 1) > 0.02) k++;
    double lo = k * tp, hi = (k + 1) * tp;
    double target = y_of(lo) > 1 ? 1.02 : 0.98;
    double ts = bisect(y_of, target, lo, hi);
    print_message("overshoot %.6f %% (exact %.6f), rise %.6f s (exact %.6f), settling %.6f s "
                  "(exact %.6f), peak %.6f\n",
                  m.overshoot_pct, os, m.rise_s, t90 - t10, m.settling_s, ts, m.peak_abs);
    assert_true(fabs(m.overshoot_pct - os) < 1e-6);
    assert_true(fabs(m.rise_s - (t90 - t10)) <= 2e-5);
    assert_true(fabs(m.settling_s - ts) <= 1e-5);
    assert_true(fabs(m.peak_abs - (1 + os / 100)) < 1e-8);
    /* a step of the other sign gives the same numbers */
    for (size_t j = 0; j < n; j++) y[j] = -y[j];
    srv_step_metrics m2;
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, n, 0, 0, -1, &m2), 0);
    assert_true(fabs(m2.overshoot_pct - m.overshoot_pct) < 1e-12);
    assert_true(m2.settling_s == m.settling_s && m2.peak_abs == 0);
    assert_true(srv_step_metrics_compute(t, y, NULL, n, 0, 1, 1, &m2) < 0); /* y_final == y0 */
    free(t);
    free(y);
}

/* A limit cycle about the target: y = 1 + 0.37 sin(2 pi 18 t) after a rise in 10 ms, the
 * shape of `scansim servo step --set servo.azimuth.K_p=5000` (theta_L 0.61 to 1.35 deg for a
 * 1 deg step). Whether the record ends outside the band or on a sample inside it while
 * crossing, it has not settled. */
static void test_limit_cycle_not_settled(void **state)
{
    (void)state;
    enum { N = 501 };
    double t[N], y[N];
    for (int k = 0; k < N; k++) {
        t[k] = 1e-3 * k;
        y[k] = t[k] < 0.01 ? 100 * t[k] : 1 + 0.37 * sin(2 * 3.14159265358979323846 * 18 * (t[k] - 0.01));
    }
    srv_step_metrics m;
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, N, 0, 0, 1, &m), 0);
    print_message("limit cycle: settling %g, rise %g, overshoot %g\n", m.settling_s, m.rise_s, m.overshoot_pct);
    assert_true(isnan(m.settling_s));
    assert_true(m.rise_s > 0 && m.rise_s < 0.01);
    /* ends on a sample inside the band while crossing it: t = 0.01 + 10 / 36 s */
    int n_in = 0;
    for (int k = 1; k < N; k++)
        if (fabs(y[k] - 1) <= 0.02 && fabs(y[k - 1] - 1) > 0.02 && t[k] > 0.1) {
            n_in = k + 1;
            break;
        }
    assert_true(n_in > 0);
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, (size_t)n_in, 0, 0, 1, &m), 0);
    assert_true(isnan(m.settling_s));
    /* a slow first-order rise cut before 90 %: neither risen nor settled */
    for (int k = 0; k < N; k++) y[k] = 1 - exp(-t[k] / 0.5);
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, N, 0, 0, 1, &m), 0);
    assert_true(isnan(m.rise_s) && isnan(m.settling_s) && m.overshoot_pct == 0);
}

/* The analytic response cut just after it enters the band for good (less than a tenth of the
 * record inside it) is not known to stay there: not settled; cut a second later it is. */
static void test_record_ends_too_soon(void **state)
{
    (void)state;
    size_t n = 200001;
    double *t, *y;
    sample_analytic(n, &t, &y);
    srv_step_metrics whole, cut;
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, n, 0, 0, 1, &whole), 0);
    size_t k_cut = (size_t)(whole.settling_s / 1e-5) + 1000; /* 10 ms after */
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, k_cut, 0, 0, 1, &cut), 0);
    assert_true(isnan(cut.settling_s));
    k_cut = (size_t)((whole.settling_s + 1.0) / 1e-5);
    assert_int_equal(srv_step_metrics_compute(t, y, NULL, k_cut, 0, 0, 1, &cut), 0);
    assert_true(cut.settling_s == whole.settling_s);
    free(t);
    free(y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_second_order),
                                       cmocka_unit_test(test_limit_cycle_not_settled),
                                       cmocka_unit_test(test_record_ends_too_soon)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
