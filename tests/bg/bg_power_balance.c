/* Power balance checked from the outputs themselves, not from the engine's own sign tables:
 * (1) at every output sample, every 0- and 1-junction, TF, GY, MTF and MGY balances the power
 * e.f of its bonds, with e and f reported separately for every bond and the signs taken by the
 * test from the bond orientations as written in the model (tests/bg/bg_power_check.h); the
 * junction equations are exact, so only rounding remains: 1e-12 relative (~4500 eps, the
 * products of e and f of order 1e2 each being summed over up to 7 bonds);
 * (2) energy: in the RLC circuit the stored energy computed by the test from the states,
 * q^2/(2C) + p^2/(2L), changes by the integral of the source's power minus the resistor's;
 * (3) a deliberately wrong sign (one bond counted the other way at its junction) makes both
 * checks fail, so they can detect a consistent sign error. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_power_check.h"

/* Load a model with every bond's e and f as outputs, analyze and run it. */
static bg_model *load_and_run(const char *name, bgt_power *p, bgt_run *r, double T, double dt)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s.yaml", SCANSIM_SOURCE_DIR, name);
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bgt_power_setup(m, p), 0);
    if (bg_model_analyze(m, err, sizeof err)) fprintf(stderr, "%s\n", err);
    assert_int_equal(bg_model_summary(m, &(bg_summary){0}), 0);
    assert_int_equal(bgt_simulate(m, r, T, dt, 1e-9, 1e-11), 0);
    return m;
}

static void balance(const char *model, double T, double bound)
{
    bgt_power p;
    bgt_run r;
    bg_model *m = load_and_run(model, &p, &r, T, T / 500);
    long checked;
    double worst = bgt_worst_junction_imbalance(m, &r, &p, 1e-12, &checked);
    printf("%-16s worst junction power imbalance (from reported e, f) over %zu samples: %.2e "
           "(%ld element-samples compared)\n",
           model, r.n, worst, checked);
    assert_true(checked >= (long)r.n - 1); /* at least one element at (almost) every sample */
    assert_true(worst < bound);
    bgt_free(&r);
    bg_model_destroy(m);
}

static void models_without_break_variables(void **state)
{
    (void)state;
    balance("rlc", 0.05, 1e-12);
    balance("dc_motor", 0.2, 1e-12);
    balance("caps_parallel", 0.1, 1e-12);
    balance("caps_series", 0.2, 1e-12);
    balance("geared", 1.0, 1e-12);
    balance("pendulum", 2.0, 1e-12);
    balance("rigid_body", 20.0, 1e-12);
    balance("rigid_body_mb", 20.0, 1e-12); /* multibonds: 3-D junction, field, skew MGY */
    balance("geared_mb", 1.0, 1e-12);
    balance("rotating_force", 2.0, 1e-12);
    balance("mass_matrix", 2.0, 1e-12);
}

static void models_with_break_variables(void **state)
{
    (void)state;
    /* a break variable is read by its consumers while its own equation computes z*; the
     * junction between them balances only to the solver's tolerance on z - z* (rtol 1e-9):
     * 1e-7 bounds it */
    balance("resistive_loop", 2.0, 1e-7);
    balance("rc_derivative", 0.5, 1e-7);
}

/* Bond index by name (the test's own lookup over the model's bonds). */
static int bond_named(const bg_model *m, const char *name)
{
    for (int b = 0; b < bg_model_bond_count(m); b++) {
        const char *n;
        bg_model_bond(m, b, &n, NULL, NULL, NULL);
        if (!strcmp(n, name)) return b;
    }
    return -1;
}

/* Largest |E(t) - E(0) - integral of (P_source - P_R)| over the run, relative to max E, with
 * E = q^2/(2C) + p^2/(2L) from the states (outputs 2 and 3 of rlc.yaml) and the powers from the
 * reported e, f of bonds b1 [U, J] and b2 [J, R1]; sign_r is the sign given to the resistor's
 * power (-1 correct). Trapezoidal integration. */
static double energy_error(const bgt_run *r, const bgt_power *p, int bU, int bR, double sign_r)
{
    const double C = 1.0e-3, L = 2.0e-3;
    double E0 = 0, worst = 0, Emax = 0, work = 0;
    for (size_t i = 0; i < r->n; i++) {
        double q = bgt_at(r, i, 2), pl = bgt_at(r, i, 3);
        double E = q * q / (2 * C) + pl * pl / (2 * L);
        double P = bgt_bond_power(r, p, i, bU) + sign_r * bgt_bond_power(r, p, i, bR);
        if (i == 0) {
            E0 = E;
        } else {
            double Pprev = bgt_bond_power(r, p, i - 1, bU) +
                           sign_r * bgt_bond_power(r, p, i - 1, bR);
            work += 0.5 * (P + Pprev) * (r->t[i] - r->t[i - 1]);
        }
        Emax = fmax(Emax, E);
        worst = fmax(worst, fabs(E - E0 - work));
    }
    return worst / Emax;
}

static void energy_and_a_wrong_sign(void **state)
{
    (void)state;
    bgt_power p;
    bgt_run r;
    /* 50 Hz drive, resonance 707 rad/s: sampled at 1e-5 s the trapezoidal rule's relative
     * error is about (1414 rad/s * 1e-5 s)^2 / 12 = 1.7e-5 of the energy swing */
    bg_model *m = load_and_run("rlc", &p, &r, 0.05, 1e-5);
    int bU = bond_named(m, "b1"), bR = bond_named(m, "b2"), bL = bond_named(m, "bL");
    assert_true(bU >= 0 && bR >= 0 && bL >= 0);
    double good = energy_error(&r, &p, bU, bR, -1);
    double wrong = energy_error(&r, &p, bU, bR, +1);
    double jgood = bgt_worst_junction_imbalance(m, &r, &p, 1e-12, NULL);
    p.flip_bond = bL; /* bL counted as pointing out of J */
    p.flip_elem = bg_model_find_element(m, "J");
    double jwrong = bgt_worst_junction_imbalance(m, &r, &p, 1e-12, NULL);
    printf("rlc energy balance: relative error %.2e (resistor sign wrong: %.2e); junction "
           "imbalance %.2e (bL's sign wrong: %.2e)\n",
           good, wrong, jgood, jwrong);
    assert_true(good < 1e-4);   /* trapezoid error 1.7e-5 above, a margin of 6 */
    assert_true(wrong > 1e-2);  /* the dissipated energy is of the order of the stored one */
    assert_true(jgood < 1e-12);
    assert_true(jwrong > 1e-2); /* 2 |e f| of bL against the largest |e f| at J */
    bgt_free(&r);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(models_without_break_variables),
        cmocka_unit_test(models_with_break_variables),
        cmocka_unit_test(energy_and_a_wrong_sign),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
