/* Initial values of storage in derivative causality: q0/p0 set the start of the differential
 * break variables they depend on (RC charge law), inconsistent or non-free q0 are rejected with
 * a message naming the elements. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_test_util.h"

static const char pars[] = "parameters: {U: 10, R: 1.0, C1: 1.0, C2: 1.0, q10: 0, q20: 0}";

/* Runs rc_two_caps with the parameter line replaced by p and checks
 * e(J0) = U - (U - e0) exp(-t/(R (C1 + C2))), q(K1) = C1 e, q(K2) = C2 e at every sample. */
static void charge(const char *p, double U, double R, double C1, double C2, double e0)
{
    bg_model *m = bgt_load_variant("rc_two_caps", pars, p);
    assert_non_null(m);
    bg_summary s;
    bg_model_summary(m, &s);
    assert_int_equal(s.break_variables, 1); /* e of R1's bond: not an energy variable */
    bgt_run r;
    double tau = R * (C1 + C2), rtol = 1e-8;
    assert_int_equal(bgt_simulate(m, &r, 2 * tau, tau / 50, rtol, 1e-10), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double e = U - (U - e0) * exp(-r.t[i] / tau);
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - e));
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) / C1 - e));
        worst = fmax(worst, fabs(bgt_at(&r, i, 2) / C2 - e));
    }
    printf("%s: e(0) = %.12g (want %g), max error %.2e V\n", p, bgt_at(&r, 0, 0), e0, worst);
    /* the start value comes from a Newton solve (exact to ~1e-13 V); over 2 tau IDA's global
     * error stays within 100 rtol of the 10 V scale (local error control at rtol 1e-8 with a
     * decaying mode: errors do not grow) */
    assert_true(fabs(bgt_at(&r, 0, 0) - e0) < 1e-9 * U);
    assert_true(worst < 100 * rtol * U);
    bgt_free(&r);
    bg_model_destroy(m);
}

static void two_caps_charge_from_zero(void **state)
{
    (void)state;
    charge(pars, 10, 1, 1, 1, 0); /* the reviewer's case: 6.32 V at t = 2 s */
}

static void two_caps_charge_from_q0(void **state)
{
    (void)state;
    charge("parameters: {U: 10, R: 1.0, C1: 1.0, C2: 1.0, q10: 2, q20: 2}", 10, 1, 1, 1, 2);
    /* unequal capacitors, consistent charges q1/C1 = q2/C2 = 1.5 V */
    charge("parameters: {U: 10, R: 2.0, C1: 1.0e-3, C2: 3.0e-3, q10: 1.5e-3, q20: 4.5e-3}", 10, 2,
           1e-3, 3e-3, 1.5);
}

/* Simulation set-up must fail with a message containing every string of want. */
static void expect_sim_error(bg_model *m, const char *const *want, int nwant)
{
    assert_non_null(m);
    bg_sim_options o = {1, 0.1, 1e-8, 1e-10, 0, BG_JAC_COLORED};
    char err[512] = "";
    assert_true(bg_simulate(m, &o, NULL, NULL, NULL, err, sizeof err) < 0);
    printf("-> %s\n", err);
    for (int k = 0; k < nwant; k++) {
        if (!strstr(err, want[k])) fprintf(stderr, "missing \"%s\" in: %s\n", want[k], err);
        assert_non_null(strstr(err, want[k]));
    }
    bg_model_destroy(m);
}

static void inconsistent_q0_rejected(void **state)
{
    (void)state;
    /* both capacitors see the same effort: q1/C1 = 2 V and q2/C2 = 3 V cannot both hold */
    bg_model *m = bgt_load_variant("rc_two_caps", pars,
                                   "parameters: {U: 10, R: 1.0, C1: 1.0, C2: 1.0, q10: 2, q20: 3}");
    const char *want[] = {"rc_two_caps_variant.yaml:", "inconsistent", "K1 (q0 = 2)",
                          "K2 (q0 = 3)"};
    expect_sim_error(m, want, 4);
}

static void q0_outside_a_loop_checked(void **state)
{
    (void)state;
    /* caps_series: Cb in derivative causality has q = C (U - q_a/C) fixed by the source and
     * Ca; U(0) = 0 and q_a(0) = 0 give q_b(0) = 0, so q0 = 1e-3 C cannot hold */
    bg_model *m = bgt_load_variant("caps_series", "Cb: {type: C, c: C, q0: 0}",
                                   "Cb: {type: C, c: C, q0: 1.0e-3}");
    const char *want[] = {"caps_series_variant.yaml:9: Cb:", "q0 = 0.001",
                          "not a free initial condition", "give q0 = 0"};
    expect_sim_error(m, want, 4);
    /* Ca charged to 1e-3 C: then q_b(0) = -1e-3 C, and the given q0 = 0 is refused */
    m = bgt_load_variant("caps_series", "Ca: {type: C, c: C, q0: 0}",
                         "Ca: {type: C, c: C, q0: 1.0e-3}");
    const char *want2[] = {"Cb:", "q0 = 0 is not a free", "give q0 = -0.001"};
    expect_sim_error(m, want2, 3);
    /* a model without unknowns (caps_parallel): the same check */
    m = bgt_load_variant("caps_parallel", "Ca: {type: C, c: C1}", "Ca: {type: C, c: C1, q0: 5}");
    const char *want3[] = {"caps_parallel_variant.yaml:8: Ca:", "q0 = 5",
                           "not a free initial condition"};
    expect_sim_error(m, want3, 3);
}

/* The dual with inertias: a flow source F into a 0-junction with a conductance-causal R and a
 * 1-junction with I1, I2 in derivative causality (common flow f). (I1 + I2) f' = R (F - f), so
 * f = F - (F - f0) exp(-t R/(I1 + I2)); p0 = I1 f0 and I2 f0 set f0 through the break. */
static void two_inertias_from_p0(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/two_inertias.yaml", SCANSIM_BINARY_DIR);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("bondgraph: two_inertias\n"
          "parameters: {F: 4, R: 3.0, I1: 0.5, I2: 1.0}\n"
          "elements:\n"
          "  F0: {type: Sf, f: F}\n"
          "  N:  {type: \"0\"}\n"
          "  R1: {type: R, r: R}\n"
          "  J:  {type: \"1\"}\n"
          "  M1: {type: I, i: I1, p0: 0.5, causality: derivative}\n"
          "  M2: {type: I, i: I2, p0: 1.0, causality: derivative}\n"
          "bonds:\n  - [F0, N]\n  - [N, R1]\n  - [N, J]\n  - [J, M1]\n  - [J, M2]\n"
          "outputs: [f(M1), p(M2)]\n",
          f);
    fclose(f);
    char err[512];
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_summary s;
    bg_model_summary(m, &s);
    assert_int_equal(s.break_variables, 1);
    assert_int_equal(s.differential, 1);
    bgt_run r;
    double F = 4, tau = 1.5 / 3.0, f0 = 1, rtol = 1e-8, worst = 0;
    assert_int_equal(bgt_simulate(m, &r, 3 * tau, tau / 50, rtol, 1e-10), 0);
    for (size_t i = 0; i < r.n; i++) {
        double fl = F - (F - f0) * exp(-r.t[i] / tau);
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - fl));
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) - 1.0 * fl));
    }
    printf("two inertias: f(0) = %.12g (want 1), max error %.2e\n", bgt_at(&r, 0, 0), worst);
    assert_true(fabs(bgt_at(&r, 0, 0) - f0) < 1e-9 * F); /* Newton start, as for the caps */
    assert_true(worst < 100 * rtol * F);                 /* as in charge() */
    bgt_free(&r);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(two_caps_charge_from_zero), cmocka_unit_test(two_caps_charge_from_q0),
        cmocka_unit_test(two_inertias_from_p0),      cmocka_unit_test(inconsistent_q0_rejected),
        cmocka_unit_test(q0_outside_a_loop_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
