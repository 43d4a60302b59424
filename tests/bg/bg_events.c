/* Root functions, stop times and discrete variables in the IDA run (bg_sim_set_roots,
 * bg_sim_set_stop_time, bg_sim_set_discrete, bg_sim_reset), each against a closed form:
 * (1) a thermostat with hysteresis (bondgraph/models/thermostat.yaml): an RC charged from V0
 *     while d(heat) = 1, switched off when e_C rises through `high` and on again when it
 *     falls through `low`: the switching times are t1 = RC ln(V0/(V0 - high)), then
 *     + RC ln(high/low) and + RC ln((V0 - low)/(V0 - high)) alternately;
 * (2) a sampled controller: the same RC driven by a zero-order hold u_k = K (r - e_C(t_k))
 *     (a discrete variable) updated every Ts at a stop time: e_{k+1} = a e_k + (1 - a) u_k with a = exp(-Ts/(RC)),
 *     exact for a piecewise-constant input;
 * (3) the grouped Jacobian gives the same run as IDA's dense difference quotient;
 * (4) root functions of the unknowns (bg_sim_roots_read_unknowns) find (1)'s switches. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_ladder.h"
#include "bg_test_util.h"

#define V0 10.0
#define RC 0.1
#define HIGH 6.0
#define LOW 4.0

/* g0 = e_C - high, g1 = e_C - low (output column 0 is e(C1)). */
static int thermostat_roots(void *user, double t, const double *out, int n, double *g)
{
    (void)user;
    (void)t;
    (void)n;
    g[0] = out[0] - HIGH;
    g[1] = out[0] - LOW;
    return 0;
}

/* The same from the unknowns (bg_sim_roots_read_unknowns): e_C = q_C / C, C = 1e-3 F
 * (thermostat.yaml); user is the model, its state C1 the charge. */
static int thermostat_roots_of_q(void *user, double t, const double *out, int n, double *g)
{
    (void)t;
    const bg_model *m = user;
    const double *y = NULL;
    bg_model_current_unknowns(m, &y, NULL);
    if (out || n || !y) return -1; /* no output columns are given in this mode */
    const double e = y[bg_model_state_index(m, "C1", 0)] / 1.0e-3;
    g[0] = e - HIGH;
    g[1] = e - LOW;
    return 0;
}

static void thermostat_run(int of_unknowns)
{
    bg_model *m = bgt_load("thermostat");
    assert_non_null(m);
    char err[512];
    bg_sim_options o = {1.0, 0, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    assert_non_null(s);
    const int dir[2] = {+1, -1}; /* off when rising through high, on when falling through low */
    if (of_unknowns) assert_int_equal(bg_sim_roots_read_unknowns(s, 1), 0);
    assert_int_equal(bg_sim_set_roots(s, 2, dir, of_unknowns ? thermostat_roots_of_q : thermostat_roots,
                                      m, err, sizeof err), 0);
    double want = RC * log(V0 / (V0 - HIGH)), worst_t = 0, worst_e = 0;
    int switches = 0;
    while (switches < 8) {
        int rc = bg_sim_advance(s, 1.0, err, sizeof err);
        assert_int_equal(rc, BG_ROOT);
        int found[2];
        assert_int_equal(bg_sim_roots_found(s, found), 0);
        double out[4];
        assert_int_equal(bg_sim_outputs(s, out), 0);
        int heating = bg_sim_discrete(s, "heat") != 0;
        /* heating: only the rising crossing of high can fire, cooling only the falling one
         * of low (the direction filter does the hysteresis) */
        assert_int_equal(found[0], heating ? 1 : 0);
        assert_int_equal(found[1], heating ? 0 : -1);
        worst_t = fmax(worst_t, fabs(bg_sim_time(s) - want));
        worst_e = fmax(worst_e, fabs(out[0] - (heating ? HIGH : LOW)));
        assert_int_equal(bg_sim_set_discrete(s, "heat", heating ? 0 : 1), 0);
        assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
        want += heating ? RC * log(HIGH / LOW) : RC * log((V0 - LOW) / (V0 - HIGH));
        switches++;
    }
    printf("thermostat (roots of the %s): 8 switches, max |t - t_closed form| = %.2e s, "
           "|e_C - threshold| = %.2e V (%ld steps)\n",
           of_unknowns ? "unknowns" : "outputs", worst_t, worst_e, bg_sim_steps(s));
    /* IDA locates a root to about 100 unit roundoffs of t (its root tolerance), the state at
     * rtol 1e-10: 1e-8 s and 1e-8 V are far above both and far below any wrong switching
     * (a missed hysteresis band moves the times by 40 ms) */
    assert_true(worst_t < 1e-8);
    assert_true(worst_e < 1e-8);
    assert_int_equal(bg_sim_set_discrete(s, "nothing", 1), BG_ERR_ARGUMENT);
    assert_true(isnan(bg_sim_discrete(s, "nothing")));
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

static void thermostat_with_hysteresis(void **state)
{
    (void)state;
    thermostat_run(0);
}

/* bg_sim_roots_read_unknowns: the root functions of the unknowns find the same switches. */
static void thermostat_roots_of_unknowns(void **state)
{
    (void)state;
    thermostat_run(1);
    assert_int_equal(bg_sim_roots_read_unknowns(NULL, 1), BG_ERR_ARGUMENT);
}

/* The RC with a sampled proportional controller on d(heat) used as the held voltage. */
static void sampled_controller_at_stop_times(void **state)
{
    (void)state;
    bg_model *m = bgt_load_variant("thermostat", "e: \"V0*d(heat)\"", "e: \"d(heat)\"");
    assert_non_null(m);
    const double Ts = 0.02, K = 3.0, r = 5.0, a = exp(-Ts / RC);
    for (int jac = 0; jac < 2; jac++) {
        char err[512];
        bg_sim_options o = {0, 0, 1e-10, 1e-12, 0, jac ? BG_JAC_DENSE_DQ : BG_JAC_COLORED};
        bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
        assert_non_null(s);
        double e = 0, worst = 0, out[4];
        for (int k = 0; k < 25; k++) {
            double u = K * (r - e); /* the controller sees the sampled e_C(t_k) */
            assert_int_equal(bg_sim_set_discrete(s, "heat", u), 0);
            assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
            assert_int_equal(bg_sim_set_stop_time(s, (k + 1) * Ts), 0);
            assert_int_equal(bg_sim_advance(s, (k + 1) * Ts, err, sizeof err), 0);
            assert_int_equal(bg_sim_outputs(s, out), 0);
            e = a * e + (1 - a) * u; /* the closed-form recurrence */
            worst = fmax(worst, fabs(out[0] - e));
            e = out[0];
        }
        printf("sampled controller (%s Jacobian): max |e_C - recurrence| = %.2e V, %ld steps\n",
               jac ? "dense DQ" : "grouped", worst, bg_sim_steps(s));
        /* each interval is an exponential integrated at rtol 1e-10 from its restart; the
         * error bound 1e-7 V is 20 rtol of the 5 V level, and a hold updated one sample late
         * or not at all misses the recurrence by volts. (Without the stop time IDA steps past
         * t_k and interpolates back, as accurate here since the change waits for the reset;
         * the stop matters for inputs that change inside a callback at t_k.) */
        assert_true(worst < 1e-7);
        bg_sim_destroy(s);
    }
    bg_model_destroy(m);
}

/* The grouped Jacobian on a 40-section RLC ladder (80 unknowns): the pattern of the sorted
 * equations is banded (each section talks to its neighbours), so a handful of groups covers
 * all 80 columns, and the run matches the one with IDA's dense difference quotient: both
 * solve the same DAE to rtol 1e-10, only the Newton iterations differ, so the outputs agree
 * to a few rtol of the largest state (bound 1e-8 of the 1e-2 scale of the currents). */
static void grouped_jacobian_on_a_ladder(void **state)
{
    (void)state;
    bg_model *m = bgt_ladder(40);
    assert_non_null(m);
    char err[512];
    assert_true(bg_model_add_output(m, "f(L39)", err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "e(C20)", err, sizeof err) >= 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    double out[2][8];
    int groups[2];
    long steps[2];
    for (int j = 0; j < 2; j++) {
        bg_sim_options o = {0.05, 0, 1e-10, 1e-12, 0, j ? BG_JAC_DENSE_DQ : BG_JAC_COLORED};
        bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
        assert_non_null(s);
        assert_int_equal(bg_sim_advance(s, 0.05, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out[j]), 0);
        groups[j] = bg_sim_jacobian_groups(s);
        steps[j] = bg_sim_steps(s);
        bg_sim_destroy(s);
    }
    printf("ladder of 40: %d groups (dense DQ: %d columns), %ld vs %ld steps, |diff| %.2e, %.2e\n",
           groups[0], groups[1], steps[0], steps[1], fabs(out[0][0] - out[1][0]),
           fabs(out[0][1] - out[1][1]));
    assert_int_equal(groups[1], 80);
    assert_true(groups[0] <= 4);
    assert_true(fabs(out[0][0] - out[1][0]) < 1e-8);
    assert_true(fabs(out[0][1] - out[1][1]) < 1e-8);
    bg_model_destroy(m);
}

/* Discrete variables through the C API, and their errors. */
static void discrete_variable_errors(void **state)
{
    (void)state;
    char err[512];
    bg_model *m = bg_model_create("d");
    assert_true(bg_model_add_discrete(m, "mode", 1, err, sizeof err) >= 0);
    assert_true(bg_model_add_discrete(m, "mode", 2, err, sizeof err) < 0);
    assert_non_null(strstr(err, "'mode' is declared twice"));
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "d(mod)", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "1", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "R1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_analyze(m, err, sizeof err) < 0);
    printf("%s\n", err);
    assert_non_null(strstr(err, "U: d(mod): no discrete variable"));
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(thermostat_with_hysteresis),
        cmocka_unit_test(thermostat_roots_of_unknowns),
        cmocka_unit_test(sampled_controller_at_stop_times),
        cmocka_unit_test(grouped_jacobian_on_a_ladder),
        cmocka_unit_test(discrete_variable_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
