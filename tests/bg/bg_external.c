/* External differential states, callbacks that read the unknowns, and stops at model events
 * (bg_model_set_external_states, bg_model_current_unknowns, bg_sim_stop_at_events): a harmonic
 * oscillator split between the graph and the caller. The graph holds x (an integrator with
 * x' = cb(v)); the caller holds z as an external state with z' = -x, and cb(v) answers z read
 * from the unknowns under evaluation. So x = sin t, z = cos t (x0 = 0, z0 = 1), a closed form
 * neither side has alone. An event when x rises through 1/2 must end bg_sim_advance with
 * BG_EVENT at t = pi/6.
 * Tolerances: at rtol 1e-10, atol 1e-12 over 2 s the global error of IDA's BDF on this
 * non-stiff oscillator stays within about 100 rtol (a quarter period holds ~100 steps whose
 * local errors add); 1e-7 is asserted. The event time is located by IDA's root finder to
 * about 1e-10 s; 1e-7 s is asserted. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "bondgraph/bg.h"
#include "scansim/units.h"

typedef struct ctx {
    bg_model *m;
    int iz, ix; /* where z and x sit in the unknowns */
} ctx;

static int velocity(void *user, double t, bg_dual *out)
{
    (void)t;
    ctx *c = user;
    const double *y = NULL, *yp = NULL;
    bg_model_current_unknowns(c->m, &y, &yp);
    if (!y) return -1;
    out->v = y[c->iz];
    out->d = yp[c->iz];
    return 0;
}

static int zdot(void *user, double t, const double *y, double *ydot)
{
    (void)t;
    ctx *c = user;
    ydot[0] = -y[c->ix];
    return 0;
}

static void oscillator(void **st)
{
    (void)st;
    char err[512];
    ctx c = {0};
    bg_model *m = c.m = bg_model_create("split_oscillator");
    assert_non_null(m);
    assert_true(bg_model_add_element(m, "x", BG_INT, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "x", "u", "cb(v)", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "x", "y0", "0", err, sizeof err), 0);
    /* a power part for the graph to have bonds: x drives a resistor (no state) */
    assert_true(bg_model_add_element(m, "U", BG_MSE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "s(x)", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "1", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "R1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_discrete(m, "crossed", 0, err, sizeof err) >= 0);
    int ev = bg_model_add_event(m, "s(x) - 0.5", 1, 0, err, sizeof err);
    assert_true(ev >= 0);
    assert_int_equal(bg_model_event_action(m, ev, "crossed", 0, "1", err, sizeof err), 0);
    assert_true(bg_model_add_named_output(m, "x_out", "s(x)", err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_callback(m, "v", velocity, &c), 0);
    const double z0 = 1.0;
    assert_int_equal(bg_model_set_external_states(m, 1, &z0, zdot, &c), 0);
    if (bg_model_analyze(m, err, sizeof err)) fail_msg("%s", err);
    assert_int_equal(bg_model_current_unknowns(m, NULL, NULL), 2);
    c.ix = bg_model_state_index(m, "x", 0);
    assert_int_equal(c.ix, 0);
    assert_int_equal(bg_model_state_index(m, "x", 1), -1);
    assert_int_equal(bg_model_state_index(m, "nothing", 0), -1);
    /* a named output keeps its expression, which tells its kind (bg.units.csv, bg.png) */
    assert_string_equal(bg_model_output_name(m, 0), "x_out");
    assert_string_equal(bg_model_output_text(m, 0), "s(x)");
    assert_null(bg_model_output_text(m, 1)); /* E_stored */
    c.iz = 1; /* the external states come after the graph's */
    bg_sim_options opt = {.t_end = 2.0, .rtol = 1e-10, .atol = 1e-12};
    bg_sim *s = bg_sim_create(m, &opt, err, sizeof err);
    if (!s) fail_msg("%s", err);
    assert_int_equal(bg_sim_stop_at_events(s, 1), 0);
    int rc = bg_sim_advance(s, 2.0, err, sizeof err);
    assert_int_equal(rc, BG_EVENT);
    printf("event at t = %.12f s (pi/6 = %.12f), crossed = %g\n", bg_sim_time(s), SCN_PI / 6,
           bg_sim_discrete(s, "crossed"));
    assert_true(fabs(bg_sim_time(s) - SCN_PI / 6) < 1e-7);
    assert_true(bg_sim_discrete(s, "crossed") == 1.0);
    rc = bg_sim_advance(s, 2.0, err, sizeof err);
    assert_int_equal(rc, 0);
    double y[2];
    assert_int_equal(bg_sim_state(s, y, NULL), 2);
    printf("t = 2: x %.12f (sin 2 = %.12f), z %.12f (cos 2 = %.12f)\n", y[0], sin(2.0), y[1], cos(2.0));
    assert_true(fabs(y[0] - sin(2.0)) < 1e-7);
    assert_true(fabs(y[1] - cos(2.0)) < 1e-7);
    /* the unknowns can be replaced whole; a wrong count is refused */
    const double y2[2] = {0.0, 1.0};
    assert_int_equal(bg_sim_set_unknowns(s, y2, 3), BG_ERR_ARGUMENT);
    assert_int_equal(bg_sim_set_unknowns(s, y2, 2), 0);
    assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
    bg_sim_destroy(s);
    /* outside an evaluation there are no unknowns to read */
    const double *yy = (const double *)1;
    bg_model_current_unknowns(NULL, &yy, NULL);
    assert_null(yy);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(oscillator)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
