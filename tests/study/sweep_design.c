/* The designs (study/std_sweep.h): grid order, Latin hypercube strata, Monte Carlo moments,
 * tolerances around the base scene's value, and determinism in the seed. */
#include "study/std_sweep.h"
#include "study_test_util.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <cmocka.h>

static std_sweep *load(const char *body)
{
    char err[2048];
    assert_int_equal(write_sweep("design.yaml", body), 0);
    std_sweep *sw = std_sweep_load("design.yaml", err, sizeof err);
    if (!sw) print_message("%s\n", err);
    assert_non_null(sw);
    return sw;
}

/* Nested-loop order, last parameter fastest; a range's levels include both ends. */
static void test_grid(void **state)
{
    (void)state;
    std_sweep *sw = load("design: {type: grid}\nparameters:\n"
                         "  - {key: servo.azimuth.K_p, values: [1, 2, 3]}\n"
                         "  - {key: servo.azimuth.K_v, uniform: [10, 20], levels: 3}\n"
                         "figures: [{name: s, summary: solver.steps}]\n");
    assert_int_equal(std_sweep_rows(sw), 9);
    double *x = std_design_make(sw);
    assert_non_null(x);
    for (int r = 0; r < 9; r++) {
        assert_true(x[2 * r] == 1 + r / 3);
        assert_true(x[2 * r + 1] == 10 + 5 * (r % 3));
    }
    free(x);
    std_sweep_free(sw);
}

/* LHS: each parameter has exactly one point in each of the n equal-probability strata
 * (exact property of the construction: checked through the parameter's own CDF). */
static void test_lhs_strata(void **state)
{
    (void)state;
    std_sweep *sw = load("design: {type: lhs, samples: 50, seed: 3}\nparameters:\n"
                         "  - {key: servo.azimuth.K_p, uniform: [100, 120]}\n"
                         "  - {key: servo.azimuth.K_v, normal: [8, 0.5]}\n"
                         "  - {key: gimbal.Izz, tolerance: 0.1}\n"
                         "figures: [{name: s, summary: solver.steps}]\n");
    long n = std_sweep_rows(sw);
    assert_int_equal(n, 50);
    double *x = std_design_make(sw);
    double base = sw->params[2].base;
    assert_true(fabs(base - 0.35) < 1e-12); /* the default gimbal Izz (docs/model.md) */
    for (int j = 0; j < 3; j++) {
        int hit[50] = {0};
        for (long r = 0; r < n; r++) {
            double v = x[r * 3 + j], u;
            if (j == 0) u = (v - 100) / 20;
            else if (j == 1) u = gsl_cdf_ugaussian_P((v - 8) / 0.5);
            else u = (v / base - 0.9) / 0.2;
            int s = (int)floor(u * 50);
            assert_true(s >= 0 && s < 50);
            hit[s]++;
        }
        for (int s = 0; s < 50; s++) assert_int_equal(hit[s], 1);
    }
    free(x);
    std_sweep_free(sw);
}

/* Monte Carlo: sample mean and sd of a normal within 4 standard errors (n = 20000: the
 * mean's standard error is sd/sqrt(n) = 0.0035, the sd's about sd/sqrt(2n) = 0.0025);
 * a tolerance stays inside base (1 +- tol); the same seed gives the same rows, another seed
 * others. */
static void test_monte_carlo(void **state)
{
    (void)state;
    const char *body = "design: {type: monte_carlo, samples: 20000, seed: %d}\nparameters:\n"
                       "  - {key: servo.azimuth.K_v, normal: [8, 0.5]}\n"
                       "  - {key: antenna.Izz, tolerance: \"10%%\"}\n"
                       "figures: [{name: s, summary: solver.steps}]\n";
    char text[512];
    snprintf(text, sizeof text, body, 11);
    std_sweep *a = load(text);
    double *x = std_design_make(a);
    double m = 0, s = 0, lo = HUGE_VAL, hi = -HUGE_VAL, base = a->params[1].base;
    long n = std_sweep_rows(a);
    for (long r = 0; r < n; r++) m += x[2 * r] / n;
    for (long r = 0; r < n; r++) s += (x[2 * r] - m) * (x[2 * r] - m) / (n - 1);
    for (long r = 0; r < n; r++) lo = fmin(lo, x[2 * r + 1]), hi = fmax(hi, x[2 * r + 1]);
    print_message("MC normal: mean %.5f sd %.5f; tolerance [%.5f, %.5f] of base %.5f\n", m, sqrt(s), lo, hi, base);
    assert_true(fabs(m - 8) < 4 * 0.5 / sqrt(n));
    assert_true(fabs(sqrt(s) - 0.5) < 4 * 0.5 / sqrt(2.0 * n));
    assert_true(lo >= 0.9 * base && hi <= 1.1 * base);
    assert_true(lo < 0.901 * base && hi > 1.099 * base); /* it does use the whole band */
    double *again = std_design_make(a);
    for (long r = 0; r < 2 * n; r++) assert_true(x[r] == again[r]);
    snprintf(text, sizeof text, body, 12);
    std_sweep *b = load(text);
    double *other = std_design_make(b);
    int differ = 0;
    for (long r = 0; r < 2 * n; r++) differ += x[r] != other[r];
    assert_true(differ > n);
    free(x);
    free(again);
    free(other);
    std_sweep_free(a);
    std_sweep_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid),
        cmocka_unit_test(test_lhs_strata),
        cmocka_unit_test(test_monte_carlo),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
