#define _DEFAULT_SOURCE /* M_PI */
/* Linear circuits and drives against their closed-form solutions: the series RLC step
 * response and a DC motor with load (GY), both x' = A x + b with 2 states, solved exactly as
 * x(t) = x_ss + exp(A t) (x0 - x_ss) with the closed-form 2x2 matrix exponential. The DC motor
 * also with the kept Jacobian (BG_JAC_KEPT) against the same closed form, and its selected
 * output columns (bg_sim_select_outputs) against every column. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>

#include "bg_test_util.h"

/* x(t) for x' = A x + b, x(0) = x0 (2x2; A invertible). */
static void affine2(const double A[2][2], const double b[2], const double x0[2], double t,
                    double x[2])
{
    double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    double xs[2] = {-(A[1][1] * b[0] - A[0][1] * b[1]) / det,
                    -(-A[1][0] * b[0] + A[0][0] * b[1]) / det};
    double s = 0.5 * (A[0][0] + A[1][1]), disc = s * s - det, c, k;
    if (disc < 0) {
        double w = sqrt(-disc);
        c = cos(w * t);
        k = sin(w * t) / w;
    } else if (disc > 0) {
        double w = sqrt(disc);
        c = cosh(w * t);
        k = sinh(w * t) / w;
    } else {
        c = 1;
        k = t;
    }
    double es = exp(s * t), d0 = x0[0] - xs[0], d1 = x0[1] - xs[1];
    double E[2][2] = {{es * (c + k * (A[0][0] - s)), es * k * A[0][1]},
                      {es * k * A[1][0], es * (c + k * (A[1][1] - s))}};
    x[0] = xs[0] + E[0][0] * d0 + E[0][1] * d1;
    x[1] = xs[1] + E[1][0] * d0 + E[1][1] * d1;
}

/* x(t) for x' = A x + b sin(w t), x(0) = x0: the particular solution Im[(i w I - A)^-1 b
 * e^{i w t}] plus the homogeneous part exp(A t) (x0 - x_p(0)). */
static void sine2(const double A[2][2], const double b[2], double w, const double x0[2], double t,
                  double x[2])
{
    double complex M[2][2] = {{I * w - A[0][0], -A[0][1]}, {-A[1][0], I * w - A[1][1]}};
    double complex det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    double complex c0 = (M[1][1] * b[0] - M[0][1] * b[1]) / det;
    double complex c1 = (-M[1][0] * b[0] + M[0][0] * b[1]) / det;
    double complex e = cexp(I * w * t);
    double xp0[2] = {cimag(c0), cimag(c1)}, d[2] = {x0[0] - xp0[0], x0[1] - xp0[1]};
    double h[2], zero[2] = {0, 0};
    affine2(A, zero, d, t, h); /* exp(A t) d (b = 0: the steady state is 0) */
    x[0] = cimag(c0 * e) + h[0];
    x[1] = cimag(c1 * e) + h[1];
}

/* The circuit (rlc.yaml): 10 sin(2 pi 50 t) V on R = 1 ohm, L = 2 mH, C = 1 mF. */
static void rlc_sine_response(void **state)
{
    (void)state;
    const double R = 1.0, L = 2.0e-3, C = 1.0e-3, w = 2 * M_PI * 50;
    bg_model *m = bgt_load("rlc");
    assert_non_null(m);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 0.1, 1e-4, 1e-10, 1e-12), 0);
    const double A[2][2] = {{-R / L, -1 / C}, {1 / L, 0}}, b[2] = {10, 0}, x0[2] = {0, 0};
    double ei = 0, eq = 0, imax = 0, qmax = 0;
    for (size_t i = 0; i < r.n; i++) {
        double x[2];
        sine2(A, b, w, x0, r.t[i], x);
        /* columns: e(R1) = R i, f(L1) = p / L, q(C1), p(L1) */
        ei = fmax(ei, fabs(bgt_at(&r, i, 1) - x[0] / L));
        ei = fmax(ei, fabs(bgt_at(&r, i, 0) / R - x[0] / L));
        ei = fmax(ei, fabs(bgt_at(&r, i, 3) - x[0]) / L);
        eq = fmax(eq, fabs(bgt_at(&r, i, 2) - x[1]));
        imax = fmax(imax, fabs(x[0] / L));
        qmax = fmax(qmax, fabs(x[1]));
    }
    printf("RLC 50 Hz: max |i - exact| / max|i| = %.2e, max |q - exact| / max|q| = %.2e (%ld "
           "steps)\n",
           ei / imax, eq / qmax, r.steps);
    assert_true(ei / imax < 1e-7); /* as for the step response */
    assert_true(eq / qmax < 1e-7);
    bgt_free(&r);
    bg_model_destroy(m);
}

static void rlc_step_response(void **state)
{
    (void)state;
    const double R = 1.0, L = 2.0e-3, C = 1.0e-3, U = 10;
    bg_model *m = bgt_load("rlc_step");
    assert_non_null(m);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 0.03, 1e-4, 1e-10, 1e-12), 0);
    /* states (p = L i, q): p' = U - R p / L - q / C, q' = p / L */
    const double A[2][2] = {{-R / L, -1 / C}, {1 / L, 0}}, b[2] = {U, 0}, x0[2] = {0, 0};
    double ei = 0, eq = 0, imax = 0, qmax = 0;
    for (size_t i = 0; i < r.n; i++) {
        double x[2];
        affine2(A, b, x0, r.t[i], x);
        ei = fmax(ei, fabs(bgt_at(&r, i, 0) - x[0] / L));
        eq = fmax(eq, fabs(bgt_at(&r, i, 1) - x[1]));
        imax = fmax(imax, fabs(x[0] / L));
        qmax = fmax(qmax, fabs(x[1]));
        assert_true(fabs(bgt_at(&r, i, 2) - bgt_at(&r, i, 1) / C) <= 1e-12 * U); /* e = q / c */
    }
    printf(
        "RLC step: max |i - exact| / max|i| = %.2e, max |q - exact| / max|q| = %.2e (%ld steps)\n",
        ei / imax, eq / qmax, r.steps);
    /* IDA (BDF) with rtol 1e-10: the global error over ~20 oscillation periods stays within a
     * few hundred rtol; 1e-7 of the peak is a bound with margin that a wrong equation (a sign,
     * a factor) misses by orders of magnitude. */
    assert_true(ei / imax < 1e-7);
    assert_true(eq / qmax < 1e-7);
    bgt_free(&r);
    bg_model_destroy(m);
}

static void dc_motor_with_load(void **state)
{
    (void)state;
    const double V = 24, Ra = 1.2, La = 2.0e-3, K = 0.12, J = 6.0e-5 + 4.0e-4, b = 2.0e-5,
                 TL = 0.05;
    bg_model *m = bgt_load("dc_motor");
    assert_non_null(m);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 0.2, 1e-4, 1e-10, 1e-12), 0);
    /* states (p_L = La i, p_J = J w): p_L' = V - Ra i - K w, p_J' = K i - b w - TL */
    const double A[2][2] = {{-Ra / La, -K / J}, {K / La, -b / J}}, bb[2] = {V, -TL}, x0[2] = {0, 0};
    double ei = 0, ew = 0, imax = 0, wmax = 0;
    for (size_t i = 0; i < r.n; i++) {
        double x[2];
        affine2(A, bb, x0, r.t[i], x);
        ei = fmax(ei, fabs(bgt_at(&r, i, 0) - x[0] / La));
        ew = fmax(ew, fabs(bgt_at(&r, i, 1) - x[1] / J));
        imax = fmax(imax, fabs(x[0] / La));
        wmax = fmax(wmax, fabs(x[1] / J));
        /* the gyrator's torque is K i exactly */
        assert_true(fabs(bgt_at(&r, i, 2) - K * bgt_at(&r, i, 0)) <= 1e-14 * K * imax);
    }
    double w_ss = (K * V - Ra * TL) / (Ra * b + K * K); /* steady state, from A x + b = 0 */
    printf("DC motor: max |i - exact| / max|i| = %.2e, max |w - exact| / max|w| = %.2e; "
           "w(0.2 s) = %.6f, w_ss = %.6f rad/s (%ld steps)\n",
           ei / imax, ew / wmax, bgt_at(&r, r.n - 1, 1), w_ss, r.steps);
    assert_true(ei / imax < 1e-7); /* same argument as the RLC test */
    assert_true(ew / wmax < 1e-7);
    bgt_free(&r);
    bg_model_destroy(m);
}

/* The DC motor stepped with the kept Jacobian: the closed form as above, fewer Jacobians than
 * IDA's own needs; then the selected columns equal bg_sim_outputs' and the others are left. */
static void dc_motor_kept_jacobian_and_selected_outputs(void **state)
{
    (void)state;
    const double V = 24, Ra = 1.2, La = 2.0e-3, K = 0.12, J = 6.0e-5 + 4.0e-4, b = 2.0e-5,
                 TL = 0.05;
    const double A[2][2] = {{-Ra / La, -K / J}, {K / La, -b / J}}, bb[2] = {V, -TL}, x0[2] = {0, 0};
    bg_model *m = bgt_load("dc_motor");
    assert_non_null(m);
    char err[512];
    long jacobians[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        bg_sim_options o = {.t_end = 0.2, .rtol = 1e-10, .atol = 1e-12,
                            .jacobian = k ? BG_JAC_DENSE_DQ : BG_JAC_KEPT};
        bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
        assert_non_null(s);
        double ei = 0, imax = 0, out[5];
        for (int i = 1; i <= 200; i++) {
            assert_int_equal(bg_sim_advance(s, 1e-3 * i, err, sizeof err), 0);
            assert_int_equal(bg_sim_outputs(s, out), 0);
            double x[2];
            affine2(A, bb, x0, bg_sim_time(s), x);
            ei = fmax(ei, fabs(out[0] - x[0] / La));
            imax = fmax(imax, fabs(x[0] / La));
        }
        assert_true(ei / imax < 1e-7);
        bg_sim_counts c;
        assert_int_equal(bg_sim_counters(s, &c), 0);
        assert_int_equal(c.steps, bg_sim_steps(s));
        assert_int_equal(c.residuals, bg_sim_residual_evals(s));
        jacobians[k] = c.jacobians;
        printf("DC motor, %s Jacobian: max |i - exact| / max|i| = %.2e, %ld steps, %ld "
               "residuals, %ld Jacobians (%ld requests answered from the kept one)\n",
               k ? "IDA's" : "kept", ei / imax, c.steps, c.residuals, c.jacobians, c.jac_reused);
        if (k == 0) { /* selected columns: f(La) and e(bK) of f(La), f(Jr), e(bK), E, P */
            const int cols[2] = {0, 2}, bad[1] = {5};
            assert_int_equal(bg_sim_select_outputs(s, bad, 1), BG_ERR_ARGUMENT);
            assert_int_equal(bg_sim_select_outputs(s, cols, 2), 0);
            double sel[5] = {-1, -1, -1, -1, -1};
            assert_int_equal(bg_sim_outputs_selected(s, sel), 0);
            assert_true(sel[0] == out[0] && sel[2] == out[2]);
            assert_true(sel[1] == -1 && sel[3] == -1 && sel[4] == -1);
        }
        bg_sim_destroy(s);
    }
    assert_true(jacobians[0] < jacobians[1]);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rlc_step_response),
        cmocka_unit_test(rlc_sine_response),
        cmocka_unit_test(dc_motor_with_load),
        cmocka_unit_test(dc_motor_kept_jacobian_and_selected_outputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
