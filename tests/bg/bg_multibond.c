#define _DEFAULT_SOURCE /* M_PI */
/* Multibonds and multiport fields: the torque-free rigid body written with 3-D bonds, a
 * 3-port I field with a full inertia tensor and the Euler junction structure as one MGY
 * with the skew matrix [p x]/2 (rigid_body_mb.yaml). Checked against the scalar model in
 * principal axes (rigid_body.yaml), an independent formulation: in the turned frame the
 * body rates must be w_mb = Q w_principal; and against the invariants (energy, |p|). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_power_check.h"

/* Junction power balance from the reported e, f of every bond (bg_power_check.h); the junction
 * equations are exact, so rounding only: 1e-12 relative. */
#define POWER_BOUND 1e-12

static void same_motion_as_the_scalar_model(void **state)
{
    (void)state;
    bgt_power pw;
    bg_model *a = bgt_load("rigid_body"), *b = bgt_load_with_power("rigid_body_mb", &pw);
    assert_non_null(a);
    assert_non_null(b);
    bg_summary s;
    bg_model_summary(b, &s);
    assert_int_equal(s.states, 3); /* the field's three momenta */
    assert_int_equal(s.zcps, 0);
    bgt_run ra, rb;
    const double T = 60;
    assert_int_equal(bgt_simulate(a, &ra, T, 0.05, 1e-12, 1e-14), 0);
    assert_int_equal(bgt_simulate(b, &rb, T, 0.05, 1e-12, 1e-14), 0);
    assert_int_equal(ra.n, rb.n);
    const double c = cos(M_PI / 6), sn = sin(M_PI / 6);
    double worst = 0, w2min = 1, dE = 0, dL = 0;
    const int kE = bg_model_output_count(b) - 2; /* E_stored */
    double E0 = bgt_at(&rb, 0, kE), L0 = sqrt(bgt_at(&rb, 0, 3));
    size_t first_flip = 0;
    for (size_t i = 0; i < rb.n; i++) {
        double w1 = bgt_at(&ra, i, 0), w2 = bgt_at(&ra, i, 1), w3 = bgt_at(&ra, i, 2);
        double x[3] = {c * w1 - sn * w2, sn * w1 + c * w2, w3}; /* Q w_principal */
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(bgt_at(&rb, i, k) - x[k]));
        w2min = fmin(w2min, w2);
        if (!first_flip && w2 < 0) first_flip = i;
        dE = fmax(dE, fabs(bgt_at(&rb, i, kE) - E0) / E0);
        dL = fmax(dL, fabs(sqrt(bgt_at(&rb, i, 3)) - L0) / L0);
    }
    printf("multibond rigid body: max |w_mb - Q w_scalar| = %.2e rad/s over %.0f s (first flip "
           "at %.2f s); energy drift %.2e, |p| drift %.2e\n",
           worst, T, ra.t[first_flip], dE, dL);
    /* the two runs integrate the same ODE in different coordinates with rtol 1e-12; the
     * unstable phase of the flip amplifies their difference (measured 2.5e-9 rad/s); 1e-7
     * rad/s leaves a margin of 40, and a wrong tensor inverse or skew sign changes the
     * motion at order 1 */
    assert_true(first_flip > 0);
    assert_true(worst < 1e-7);
    assert_true(dE < 1e-8);
    assert_true(dL < 1e-8);
    /* power balance of the multibond junction and MGY at every sample */
    assert_true(bgt_worst_junction_imbalance(b, &rb, &pw, 1e-12, NULL) < POWER_BOUND);
    bgt_free(&ra);
    bgt_free(&rb);
    bg_model_destroy(a);
    bg_model_destroy(b);
}

static void multibond_shape_errors(void **state)
{
    (void)state;
    char err[256];
    bg_model *m = bg_model_create("shapes");
    assert_true(bg_model_add_element(m, "W", BG_ONE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "I", BG_I, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    const char *J[] = {"1", "0", "0", "2"}; /* 2 x 2 on a 3-D bond */
    assert_int_equal(bg_model_set_matrix(m, "I", "i", 2, 2, J, err, sizeof err), 0);
    const char *u[] = {"1", "2", "3"};
    assert_int_equal(bg_model_set_matrix(m, "U", "e", 3, 1, u, err, sizeof err), 0);
    int b1 = bg_model_add_bond(m, "W", "I", NULL, err, sizeof err);
    int b2 = bg_model_add_bond(m, "U", "W", NULL, err, sizeof err);
    assert_int_equal(bg_model_set_bond_dim(m, b1, 3), 0);
    assert_int_equal(bg_model_set_bond_dim(m, b2, 3), 0);
    assert_true(bg_model_analyze(m, err, sizeof err) < 0);
    printf("%s\n", err);
    assert_non_null(strstr(err, "I: "));
    assert_non_null(strstr(err, "2 x 2"));
    bg_model_destroy(m);
}

/* A force fixed in a turning frame pushes a mass: a 2-D MTF with the rotation matrix R(w t)
 * in the causality that needs its inverse (declared orthogonal: R^T). Analytic:
 * v_N = F/(m w) (sin w t, 1 - cos w t), and the velocity in the turning frame is R^T v_N. */
static void orthogonal_mtf_in_the_inverse_causality(void **state)
{
    (void)state;
    const double m_ = 2.0, F = 3.0, w = 5.0;
    bgt_power pw;
    bg_model *m = bgt_load_with_power("rotating_force", &pw);
    assert_non_null(m);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 2.0, 1e-3, 1e-10, 1e-12), 0);
    double worst = 0, scale = F / (m_ * w);
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], c = cos(w * t), sn = sin(w * t);
        double vx = scale * sn, vy = scale * (1 - c);
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - vx) / scale);
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) - vy) / scale);
        worst = fmax(worst, fabs(bgt_at(&r, i, 2) - (c * vx + sn * vy)) / scale);
        worst = fmax(worst, fabs(bgt_at(&r, i, 3) - (-sn * vx + c * vy)) / scale);
    }
    double imb = bgt_worst_junction_imbalance(m, &r, &pw, 1e-12, NULL);
    printf("orthogonal MTF: max relative error %.2e (%ld steps), power imbalance %.1e\n", worst,
           r.steps, imb);
    /* integration error at rtol 1e-10 (measured 5.9e-9): bound 1e-7 */
    assert_true(worst < 1e-7);
    assert_true(imb < POWER_BOUND);
    bgt_free(&r);
    bg_model_destroy(m);
    /* the same matrix not declared orthogonal: this causality cannot be evaluated */
    char err[512];
    assert_int_equal(bgt_variant_error("rotating_force", "orthogonal: true", "orthogonal: false",
                                       err, sizeof err),
                     BG_ERR_CAUSALITY);
    printf("%s\n", err);
    assert_non_null(strstr(err, ": R: ")); /* names the MTF, and says what to do */
    assert_non_null(strstr(err, "declare it orthogonal"));
}

/* Geared inertia fields without compliance (2-D): J2 in derivative causality, one class-1
 * ZCP, and w1 = K^-1 T t with K = J1 + M^T J2 M. */
static void geared_inertia_fields(void **state)
{
    (void)state;
    bgt_power pw;
    bg_model *m = bgt_load_with_power("geared_mb", &pw);
    assert_non_null(m);
    bg_summary s;
    bg_model_summary(m, &s);
    assert_int_equal(s.states, 2);
    assert_int_equal(s.derivative_causality, 1);
    assert_int_equal(s.zcps, 1); /* one path of multibonds, not one per component */
    bg_zcp_class c;
    const char *a, *b;
    assert_int_equal(bg_model_zcp(m, 0, &c, &a, &b, NULL), 0);
    assert_int_equal(c, BG_ZCP_INT_DER);
    assert_string_equal(a, "J1");
    assert_string_equal(b, "J2");
    const double J1[2][2] = {{2.0e-3, 0}, {0, 3.0e-3}}, M[2][2] = {{0.05, 0.01}, {-0.02, 0.04}};
    const double J2[2][2] = {{0.8, 0.1}, {0.1, 0.5}}, T[2] = {0.5, -0.2};
    double K[2][2];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            K[i][j] = J1[i][j];
            for (int k = 0; k < 2; k++)
                for (int l = 0; l < 2; l++)
                    K[i][j] += M[k][i] * J2[k][l] * M[l][j];
        }
    double det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
    double acc[2] = {(K[1][1] * T[0] - K[0][1] * T[1]) / det,
                     (-K[1][0] * T[0] + K[0][0] * T[1]) / det};
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 1.0, 1e-2, 1e-10, 1e-12), 0);
    double worst = 0, scale = fmax(fabs(acc[0]), fabs(acc[1]));
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i];
        for (int k = 0; k < 2; k++) {
            worst = fmax(worst, fabs(bgt_at(&r, i, k) - acc[k] * t) / scale);
            double w2 = (M[k][0] * acc[0] + M[k][1] * acc[1]) * t;
            worst = fmax(worst, fabs(bgt_at(&r, i, 2 + k) - w2) / scale);
        }
    }
    printf("geared inertia fields: max error / max|w1'| = %.2e s (%ld steps)\n", worst, r.steps);
    /* linear growth: BDF is exact for it, only the Newton tolerance remains (1e-8 s) */
    assert_true(worst < 1e-8);
    assert_true(bgt_worst_junction_imbalance(m, &r, &pw, 1e-12, NULL) < POWER_BOUND);
    bgt_free(&r);
    bg_model_destroy(m);
}

/* A 2-port I field with a full mass matrix in mixed causality (mass_matrix.yaml): port 1
 * (force F1) integral, port 2 (imposed velocity) derivative. Analytic: v1 = (F1 t - m12 v2)/m1,
 * F2 = m12 F1/m1 + (m2 - m12^2/m1) V0 w cos(w t), p = M v, E = p.v/2. */
static void mass_matrix_in_mixed_causality(void **state)
{
    (void)state;
    const double m1 = 2, m2 = 3, m12 = 0.5, F1 = 4, V0 = 0.2, w = 3;
    bgt_power pw;
    bg_model *m = bgt_load_with_power("mass_matrix", &pw);
    assert_non_null(m);
    bg_summary s;
    bg_model_summary(m, &s);
    assert_int_equal(s.states, 1); /* p1 only: port 2 is in derivative causality */
    assert_int_equal(s.derivative_causality, 1);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 2.0, 1e-2, 1e-10, 1e-12), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], v2 = V0 * sin(w * t), v1 = (F1 * t - m12 * v2) / m1;
        double F2 = m12 * F1 / m1 + (m2 - m12 * m12 / m1) * V0 * w * cos(w * t);
        double p1 = m1 * v1 + m12 * v2, p2 = m12 * v1 + m2 * v2;
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - v1) / 4);
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) - F2) / 4);
        worst = fmax(worst, fabs(bgt_at(&r, i, 2) - p1) / 8);
        worst = fmax(worst, fabs(bgt_at(&r, i, 3) - p2) / 8);
        worst = fmax(worst, fabs(bgt_at(&r, i, bg_model_output_count(m) - 2) - 0.5 * (p1 * v1 + p2 * v2)) / 8);
    }
    printf("mass matrix, mixed causality: max relative error %.2e (%ld steps)\n", worst, r.steps);
    /* p1 grows linearly (exact for BDF); v2 and F2 are exact duals: Newton tolerance only */
    assert_true(worst < 1e-8);
    assert_true(bgt_worst_junction_imbalance(m, &r, &pw, 1e-12, NULL) < POWER_BOUND);
    bgt_free(&r);
    bg_model_destroy(m);
}

/* Components of one body's angular velocity in different causalities (pin_body.yaml): the
 * pin fixes the rates about x and y (derivative causality, the efforts are the reaction
 * torques), the drive torque T turns the body about z (integral causality). Euler's equations
 * with w = (0, 0, w): w = T t / Jzz and reaction torques (Jxz w' - Jyz w^2, Jyz w' + Jxz w^2). */
static void pin_joint_mixed_components(void **state)
{
    (void)state;
    const double Jxz = 0.02, Jyz = -0.03, Jzz = 0.35, T = 0.7;
    bgt_power pw;
    bg_model *m = bgt_load_with_power("pin_body", &pw);
    assert_non_null(m);
    bg_summary s;
    bg_model_summary(m, &s);
    assert_int_equal(s.states, 1); /* p_z only: the x, y ports are in derivative causality */
    assert_int_equal(s.derivative_causality, 1);
    assert_true(bg_model_is_derivative(m, "IG"));
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 2.0, 1e-2, 1e-10, 1e-12), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], w = T * t / Jzz, dw = T / Jzz;
        double want[5] = {w, Jxz * dw - Jyz * w * w, Jyz * dw + Jxz * w * w, 0, 0};
        for (int k = 0; k < 5; k++)
            worst = fmax(worst, fabs(bgt_at(&r, i, k) - want[k]) / fmax(1, fabs(want[k])));
    }
    double imb = bgt_worst_junction_imbalance(m, &r, &pw, 1e-12, NULL);
    printf("pin joint, mixed components: max relative error %.2e (%ld steps), power %.1e\n",
           worst, r.steps, imb);
    /* w grows linearly (exact for BDF), the reactions are exact duals of it: the Newton
     * tolerance remains (1e-8) */
    assert_true(worst < 1e-8);
    assert_true(imb < POWER_BOUND);
    bgt_free(&r);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_motion_as_the_scalar_model),
        cmocka_unit_test(multibond_shape_errors),
        cmocka_unit_test(orthogonal_mtf_in_the_inverse_causality),
        cmocka_unit_test(geared_inertia_fields),
        cmocka_unit_test(mass_matrix_in_mixed_causality),
        cmocka_unit_test(pin_joint_mixed_components),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
