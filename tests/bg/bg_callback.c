/* A C callback drives a modulated source: cb(u) in an MSe expression. The callback returns a
 * value and its time derivative, so a capacitor in derivative causality on that source gets
 * the exact current; a second callback modulates a resistor. Checked against closed forms;
 * a callback that returns < 0 stops the run with BG_ERR_CALLBACK. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_test_util.h"

typedef struct drive {
    double amp, w; /* V, rad/s */
    int calls;
    double stop_at; /* s: return -1 from here on (0: never) */
} drive;

static int voltage(void *user, double t, bg_dual *out)
{
    drive *d = user;
    d->calls++;
    if (d->stop_at > 0 && t >= d->stop_at) return -1;
    out->v = d->amp * sin(d->w * t);
    out->d = d->amp * d->w * cos(d->w * t);
    return 0;
}

static int resistance(void *user, double t, bg_dual *out)
{
    (void)user;
    out->v = 2.0 + t; /* ohm, growing */
    out->d = 1.0;
    return 0;
}

/* U = cb(u) on a 0-junction with C (derivative causality) and R = cb(r) (conductance). */
static bg_model *build(drive *d)
{
    char err[256];
    bg_model *m = bg_model_create("callback");
    assert_int_equal(bg_model_set_callback(m, "u", voltage, d), 0);
    assert_int_equal(bg_model_set_callback(m, "r", resistance, NULL), 0);
    assert_true(bg_model_add_element(m, "U", BG_MSE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "N", BG_ZERO, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "C1", BG_C, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "cb(u)", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "C1", "c", "1e-3", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "cb(r)", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "N", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_bond(m, "N", "C1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_bond(m, "N", "R1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "f(U)", err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "f(R1)", err, sizeof err) >= 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    return m;
}

static void callback_drives_a_source_and_a_resistor(void **state)
{
    (void)state;
    drive d = {3.0, 40.0, 0, 0};
    bg_model *m = build(&d);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 0.5, 1e-3, 0, 0), 0);
    assert_true(d.calls > 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], U = 3 * sin(40 * t), dU = 120 * cos(40 * t);
        double iR = U / (2.0 + t), iS = 1e-3 * dU + iR;
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - iS) / 0.12);
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) - iR) / 1.5);
    }
    printf("callback-driven source: max relative error %.2e over %zu samples, %d calls\n", worst,
           r.n, d.calls);
    assert_true(worst < 1e-14); /* no state: exact evaluation, rounding only */
    bgt_free(&r);
    bg_model_destroy(m);
}

static void callback_can_stop_the_run(void **state)
{
    (void)state;
    drive d = {3.0, 40.0, 0, 0.25};
    bg_model *m = build(&d);
    bgt_run r;
    char err[256];
    memset(&r, 0, sizeof r);
    r.m = m;
    bg_sim_options o = {0.5, 1e-3, 0, 0, 0, BG_JAC_COLORED};
    assert_int_equal(bg_simulate(m, &o, bgt_observe, &r, NULL, err, sizeof err), BG_ERR_CALLBACK);
    assert_true(r.n > 0 && r.t[r.n - 1] < 0.25);
    bgt_free(&r);
    bg_model_destroy(m);
}

/* Modulated storage: a C whose capacitance varies in time, in both causalities.
 * Derivative causality (on a voltage source U = sin t): f = d(c e)/dt = c' e + c e'.
 * Integral causality (fed by a current source 1 A): q = t, e = q / c(t). */
static void modulated_capacitance(void **state)
{
    (void)state;
    char err[256];
    for (int integral = 0; integral < 2; integral++) {
        bg_model *m = bg_model_create("modulated_c");
        assert_true(bg_model_add_element(m, "S", integral ? BG_SF : BG_SE, err, sizeof err) >= 0);
        assert_true(bg_model_add_element(m, "C1", BG_C, err, sizeof err) >= 0);
        assert_int_equal(bg_model_set_field(m, "S", integral ? "f" : "e", integral ? "1" : "sin(t)",
                                            err, sizeof err),
                         0);
        assert_int_equal(bg_model_set_field(m, "C1", "c", "1 + 0.5*t", err, sizeof err), 0);
        assert_true(bg_model_add_bond(m, "S", "C1", NULL, err, sizeof err) >= 0);
        assert_true(bg_model_add_output(m, "e(C1)", err, sizeof err) >= 0);
        assert_true(bg_model_add_output(m, "f(C1)", err, sizeof err) >= 0);
        assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
        assert_int_equal(bg_model_is_derivative(m, "C1"), !integral);
        bgt_run r;
        assert_int_equal(bgt_simulate(m, &r, 2.0, 0.01, 1e-10, 1e-12), 0);
        double worst = 0;
        for (size_t i = 0; i < r.n; i++) {
            double t = r.t[i], c = 1 + 0.5 * t;
            if (integral)
                worst = fmax(worst, fabs(bgt_at(&r, i, 0) - t / c));
            else
                worst = fmax(worst, fabs(bgt_at(&r, i, 1) - (0.5 * sin(t) + c * cos(t))));
        }
        printf("modulated C, %s causality: max error %.2e\n", integral ? "integral" : "derivative",
               worst);
        /* derivative: exact duals, rounding only (1e-14); integral: q' = 1 integrated by BDF,
         * exact for a linear q, Newton tolerance only (1e-9) */
        assert_true(worst < (integral ? 1e-9 : 1e-14));
        bgt_free(&r);
        bg_model_destroy(m);
    }
}

/* The stepping API with a controller in the loop: a C callback reads a value the caller
 * changes between steps (a set-point switched at t = 0.5 s, then bg_sim_reset). An RC circuit
 * U = cb(u) -- R -- C: e_C follows the set-point with time constant RC; compared with the
 * analytic step responses on both sides of the switch. */
typedef struct setpoint {
    double u; /* V */
} setpoint;

static int setpoint_cb(void *user, double t, bg_dual *out)
{
    (void)t;
    out->v = ((setpoint *)user)->u;
    out->d = 0;
    return 0;
}

static void stepping_with_a_switch(void **state)
{
    (void)state;
    char err[256];
    setpoint sp = {2.0};
    bg_model *m = bg_model_create("stepping");
    assert_int_equal(bg_model_set_callback(m, "u", setpoint_cb, &sp), 0);
    assert_true(bg_model_add_element(m, "U", BG_MSE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "J", BG_ONE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "C1", BG_C, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "cb(u)", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "100", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "C1", "c", "1e-3", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "J", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_bond(m, "J", "R1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_bond(m, "J", "C1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "e(C1)", err, sizeof err) >= 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {0, 0, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    assert_non_null(s);
    const double tau = 0.1;
    double out[3], worst = 0;
    for (int k = 1; k <= 100; k++) {
        double t = 0.01 * k;
        if (k == 51) { /* the controller switches the set-point at t = 0.5 s */
            sp.u = -1.0;
            assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
        }
        assert_int_equal(bg_sim_advance(s, t, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        double e50 = 2.0 * (1 - exp(-0.5 / tau));
        double x = t <= 0.5 + 1e-12 ? 2.0 * (1 - exp(-t / tau))
                                    : -1.0 + (e50 + 1.0) * exp(-(t - 0.5) / tau);
        worst = fmax(worst, fabs(out[0] - x));
    }
    assert_true(fabs(bg_sim_time(s) - 1.0) < 1e-12);
    printf("stepping with a set-point switch: max |e_C - exact| = %.2e V (%ld steps)\n", worst,
           bg_sim_steps(s));
    /* IDA at rtol 1e-10 on a 2 V signal, restarted at the switch: 1e-7 V bounds it */
    assert_true(worst < 1e-7);
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

/* Vector signal blocks: an integrator of three inputs and a function of its outputs, which
 * modulates a resistor. y' = (1, 2t, cos t), y(0) = (1, 0, 0): y = (1 + t, t^2, sin t); the
 * function z = (y1 y2, y3^2); R = 1 + z2 carries a current U / R from a 1 V source. */
static void vector_signal_blocks(void **state)
{
    (void)state;
    char err[256];
    bg_model *m = bg_model_create("signals");
    assert_true(bg_model_add_element(m, "Y", BG_INT, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "Z", BG_FUN, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    const char *u[] = {"1", "2*t", "cos(t)"}, *y0[] = {"1", "0", "0"};
    const char *z[] = {"s(Y)[1]*s(Y)[2]", "s(Y)[3]^2"};
    assert_int_equal(bg_model_set_matrix(m, "Y", "u", 3, 1, u, err, sizeof err), 0);
    assert_int_equal(bg_model_set_matrix(m, "Y", "y0", 3, 1, y0, err, sizeof err), 0);
    assert_int_equal(bg_model_set_matrix(m, "Z", "y", 2, 1, z, err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "1", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "1 + s(Z)[2]", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "R1", NULL, err, sizeof err) >= 0);
    const char *outs[] = {"s(Y)[1]", "s(Y)[2]", "s(Y)[3]", "s(Z)[1]", "f(R1)"};
    for (int k = 0; k < 5; k++)
        assert_true(bg_model_add_output(m, outs[k], err, sizeof err) >= 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_summary sm;
    bg_model_summary(m, &sm);
    assert_int_equal(sm.states, 3);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 2.0, 0.01, 1e-10, 1e-12), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], y[3] = {1 + t, t * t, sin(t)};
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(bgt_at(&r, i, k) - y[k]));
        worst = fmax(worst, fabs(bgt_at(&r, i, 3) - y[0] * y[1]));
        worst = fmax(worst, fabs(bgt_at(&r, i, 4) - 1 / (1 + y[2] * y[2])));
    }
    printf("vector signal blocks: max error %.2e\n", worst);
    /* polynomial parts are exact for BDF; sin t is integrated to rtol 1e-10: bound 1e-8 */
    assert_true(worst < 1e-8);
    bgt_free(&r);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(callback_drives_a_source_and_a_resistor),
        cmocka_unit_test(callback_can_stop_the_run),
        cmocka_unit_test(modulated_capacitance),
        cmocka_unit_test(stepping_with_a_switch),
        cmocka_unit_test(vector_signal_blocks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
