/* The whole scanner as one bond graph (bondgraph/models/scanner.yaml):
 * (1) its analysis: 26 states, the gimbal's and antenna's inertia fields and masses in
 *     derivative causality, 18 ZCPs all of class 1 (the bodies' inertias coupled through the
 *     joints and the CG offsets), no break variable, DAE 26 + 0;
 * (2) a torque-free tumble (no gravity, drag, disturbance or aircraft control; the servos step
 *     to 5 deg and -3 deg meanwhile, their torques internal between the bodies): the test computes, from the reported
 *     positions, angles and velocities with its own kinematics, the total linear momentum and
 *     the angular momentum about the origin of N, sum of m r x v + R J omega over the three
 *     bodies, which must stay constant; it checks the joint kinematics omega_G = Rz(alpha)^T
 *     omega_B + alpha' z and omega_A = Ry(epsilon)^T omega_G + epsilon' y; and the energy
 *     balance E_stored(t) - E_stored(0) = integral of (P_in_az + P_in_el - P_dissipated);
 * (3) a 5 deg azimuth step with the aircraft held (its mass and inertia 1e12) against the
 *     servo rig (servo/rig, CVODE) on the rigid load J_L = 0.7324 kg m^2 that the gimbal box and
 *     antenna make about z_S at epsilon = 0. */
#define _DEFAULT_SOURCE
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "tests/test_rotations.h"
#include "bg_scanner_inputs.h"
#include "bg_rig.h"
#include "bg_test_util.h"

#define DEG (M_PI / 180.0)

#define NIN BGT_SCANNER_NINPUTS
#define inputs bgt_scanner_inputs

static int constant(void *user, double t, bg_dual *out)
{
    (void)t;
    *out = (bg_dual){*(const double *)user, 0};
    return 0;
}

/* Load the scanner with overrides, every input a constant from values[] (0 unless set). */
static bg_model *load_scanner(const char *const *names, const double *vals, int n, double *values);

/* The net power into the model, integrated by IDA with the states: the amplifiers' v_m i
 * minus every resistor's e f (the energy balance's right-hand side). */
static const char net_power[] =
    "e(az_SE_1)*f(az_J_e) + e(el_SE_1)*f(el_J_e) - e(az_R_dc)*f(az_R_dc) - e(az_R_cs)*f(az_R_cs)"
    " - e(az_R_6)*f(az_R_6) - e(az_R_s)*f(az_R_s) - e(el_R_dc)*f(el_R_dc) - "
    "e(el_R_cs)*f(el_R_cs) - e(el_R_6)*f(el_R_6) - e(el_R_s)*f(el_R_s) - e(R_13)[1]*f(R_13)[1] - "
    "e(R_13)[2]*f(R_13)[2] - e(R_13)[3]*f(R_13)[3]";
static int with_energy_integral;
static const char *scanner_file = "scanner.yaml";

static bg_model *load_scanner(const char *const *names, const double *vals, int n, double *values)
{
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s", SCANSIM_SOURCE_DIR, scanner_file);
    bg_model *m = bg_model_load_with(path, names, vals, n, err, sizeof err);
    if (!m) fprintf(stderr, "%s\n", err);
    assert_non_null(m);
    for (size_t k = 0; k < NIN; k++)
        assert_int_equal(bg_model_set_callback(m, inputs[k], constant, &values[k]), 0);
    if (with_energy_integral) {
        assert_true(bg_model_add_element(m, "W_net", BG_INT, err, sizeof err) >= 0);
        assert_int_equal(bg_model_set_field(m, "W_net", "u", net_power, err, sizeof err), 0);
        assert_true(bg_model_add_named_output(m, "W_net", "s(W_net)", err, sizeof err) >= 0);
    }
    if (bg_model_analyze(m, err, sizeof err)) fprintf(stderr, "%s\n", err);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    return m;
}

static int col(const bg_model *m, const char *name)
{
    for (int k = 0; k < bg_model_output_count(m); k++)
        if (!strcmp(bg_model_output_name(m, k), name)) return k;
    fail_msg("no output column %s", name);
    return -1;
}

static void analysis_counts(void **state)
{
    (void)state;
    static double values[NIN];
    bg_model *m = load_scanner(NULL, NULL, 0, values);
    bg_summary s;
    assert_int_equal(bg_model_summary(m, &s), 0);
    printf("scanner: %d elements, %d bonds, %d states, %d in derivative causality, %d ZCPs, %d "
           "break variables, DAE %d + %d\n",
           s.elements, s.bonds, s.states, s.derivative_causality, s.zcps, s.break_variables,
           s.differential, s.algebraic);
    assert_int_equal(s.states, 26);
    assert_int_equal(s.derivative_causality, 4);
    assert_true(bg_model_is_derivative(m, "I_G") && bg_model_is_derivative(m, "M_G"));
    assert_true(bg_model_is_derivative(m, "I_A") && bg_model_is_derivative(m, "M_A"));
    assert_false(bg_model_is_derivative(m, "I_B") || bg_model_is_derivative(m, "I_9"));
    assert_int_equal(s.zcps, 18);
    assert_int_equal(s.zcps_truncated, 0);
    for (int k = 0; k < s.zcps; k++) {
        bg_zcp_class c;
        assert_int_equal(bg_model_zcp(m, k, &c, NULL, NULL, NULL), 0);
        assert_int_equal(c, BG_ZCP_INT_DER);
    }
    assert_int_equal(s.break_variables, 0);
    assert_int_equal(s.differential, 26);
    assert_int_equal(s.algebraic, 0);
    bg_model_destroy(m);
    /* the welded variant (scanner.yaml included, the aircraft's fields replaced by zero flow
     * sources): the ZCPs between the scanner's own bodies remain, 6 of them */
    scanner_file = "scanner_fixed.yaml";
    m = load_scanner(NULL, NULL, 0, values);
    scanner_file = "scanner.yaml";
    assert_int_equal(bg_model_summary(m, &s), 0);
    printf("scanner_fixed: %d states, %d in derivative causality, %d ZCPs, DAE %d + %d\n",
           s.states, s.derivative_causality, s.zcps, s.differential, s.algebraic);
    assert_int_equal(s.states, 20);
    assert_int_equal(s.derivative_causality, 4);
    assert_int_equal(s.zcps, 6);
    assert_int_equal(s.break_variables, 0);
    bg_model_destroy(m);
}

/* A scene passes all its values by name: more than 64 overrides (every servo parameter of
 * both axes and the bodies', at their defaults) load, and the 66th is still checked: a
 * misspelt last name is refused by name (bg_model_load_with cut the list at 64 silently). */
static void many_overrides_by_name(void **state)
{
    (void)state;
    static const char *const servo[] = {"K_t", "R_dc", "L_a", "R_cs", "G_cs", "K_ea", "T_ea",
                                        "A_p", "V_bus", "J_m", "R_vm", "k_s", "c_s", "N_2",
                                        "K_p", "K_v", "K_i", "u_i_max", "T_aw", "u_max"};
    static const double az[] = {0.12, 1.2, 2.0e-3, 0.05, 20, 5, 5e-4, 10, 48, 6.0e-5,
                                2.0e-5, 7.0, 1.0e-4, 60, 110, 8, 30, 3, 0.05, 10};
    static const double el[] = {0.10, 1.4, 1.8e-3, 0.05, 20, 5, 5e-4, 10, 48, 4.5e-5,
                                2.0e-5, 6.0, 1.0e-4, 50, 700, 24, 300, 8, 0.05, 10};
    static const char *const body[] = {"m_B", "Ixx", "Iyy", "Izz", "Jxz", "m_G", "cGx", "cGz",
                                       "JGxx", "JGyy", "JGzz", "m_A", "cAx", "cAz", "JAxx",
                                       "JAyy", "JAzz", "rSx", "rSz", "c_d", "g", "n_max",
                                       "attitude_wn", "attitude_zeta", "translation_wn",
                                       "translation_zeta"};
    static const double bv[] = {9295, 12875, 75674, 85552, 1331, 12, -0.05, 0.04, 0.25, 0.30,
                                0.35, 9, 0.06, 0.01, 0.60, 0.32, 0.32, 5.8, 0.4, 120,
                                9.80665, 9, 1.5, 0.8, 0.3, 0.9};
    static char names[80][32];
    const char *np[80];
    double vals[80];
    int n = 0;
    for (int k = 0; k < 20; k++) {
        snprintf(names[n], 32, "az_%s", servo[k]);
        vals[n++] = az[k];
        snprintf(names[n], 32, "el_%s", servo[k]);
        vals[n++] = el[k];
    }
    for (int k = 0; k < 26; k++) {
        snprintf(names[n], 32, "%s", body[k]);
        vals[n++] = bv[k];
    }
    for (int k = 0; k < n; k++)
        np[k] = names[k];
    assert_true(n > 64);
    static double values[NIN];
    bg_model *m = load_scanner(np, vals, n, values);
    bg_summary s;
    assert_int_equal(bg_model_summary(m, &s), 0);
    assert_int_equal(s.states, 26);
    assert_int_equal(s.zcps, 18);
    bg_model_destroy(m);
    /* the last of them misspelt: refused by its name */
    snprintf(names[n - 1], 32, "translation_zet");
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/bondgraph/models/scanner.yaml", SCANSIM_SOURCE_DIR);
    assert_null(bg_model_load_with(path, np, vals, n, err, sizeof err));
    printf("%d overrides; misspelt: %s\n", n, err);
    assert_non_null(strstr(err, "no parameter 'translation_zet'"));
}

static void cross_add(const double *a, const double *b, double k, double *o)
{
    o[0] += k * (a[1] * b[2] - a[2] * b[1]);
    o[1] += k * (a[2] * b[0] - a[0] * b[2]);
    o[2] += k * (a[0] * b[1] - a[1] * b[0]);
}

/* Linear momentum P and angular momentum H about the origin of N from one output row, with
 * the parameters of docs/model.md section 2. Also the joint-kinematics residual. */
static void momenta(const bg_model *m, const double *o, double *P, double *H, double *kin)
{
    const double mB = 9295, mG = 12, mA = 9, rS[3] = {5.8, 0, 0.4}, cG[3] = {-0.05, 0, 0.04},
                 cA[3] = {0.06, 0, 0.01};
    const double JB[3][3] = {{12875, 0, -1331}, {0, 75674, 0}, {-1331, 0, 85552}};
    const double JG[3] = {0.25, 0.30, 0.35}, JA[3] = {0.60, 0.32, 0.32};
    double RNB[3][3], Rz[3][3], Ry[3][3], Rx[3][3], RNG[3][3], RNA[3][3];
    rot(2, o[col(m, "psi")], Rz);
    rot(1, o[col(m, "theta")], Ry);
    rot(0, o[col(m, "phi")], Rx);
    mm(Rz, Ry, RNB);
    mm(RNB, Rx, RNB);
    double Ra[3][3], Re[3][3];
    rot(2, o[col(m, "alpha")], Ra);
    rot(1, o[col(m, "epsilon")], Re);
    mm(RNB, Ra, RNG);
    mm(RNG, Re, RNA);
    double rB[3] = {o[col(m, "x")], o[col(m, "y")], o[col(m, "z")]}, rG[3], rA[3], t[3];
    mv(RNB, rS, t);
    double pS[3] = {rB[0] + t[0], rB[1] + t[1], rB[2] + t[2]};
    mv(RNG, cG, t);
    for (int k = 0; k < 3; k++)
        rG[k] = pS[k] + t[k];
    mv(RNA, cA, t);
    for (int k = 0; k < 3; k++)
        rA[k] = pS[k] + t[k];
    double vB[3] = {o[col(m, "vx")], o[col(m, "vy")], o[col(m, "vz")]};
    double vG[3] = {o[col(m, "vGx")], o[col(m, "vGy")], o[col(m, "vGz")]};
    double vA[3] = {o[col(m, "vAx")], o[col(m, "vAy")], o[col(m, "vAz")]};
    double wB[3] = {o[col(m, "p")], o[col(m, "q")], o[col(m, "r")]};
    double wG[3] = {o[col(m, "wGx")], o[col(m, "wGy")], o[col(m, "wGz")]};
    double wA[3] = {o[col(m, "wAx")], o[col(m, "wAy")], o[col(m, "wAz")]};
    for (int k = 0; k < 3; k++) {
        P[k] = mB * vB[k] + mG * vG[k] + mA * vA[k];
        H[k] = 0;
    }
    cross_add(rB, vB, mB, H);
    cross_add(rG, vG, mG, H);
    cross_add(rA, vA, mA, H);
    double hB[3], hG[3] = {JG[0] * wG[0], JG[1] * wG[1], JG[2] * wG[2]},
                  hA[3] = {JA[0] * wA[0], JA[1] * wA[1], JA[2] * wA[2]};
    for (int i = 0; i < 3; i++)
        hB[i] = JB[i][0] * wB[0] + JB[i][1] * wB[1] + JB[i][2] * wB[2];
    mv(RNB, hB, hB);
    mv(RNG, hG, hG);
    mv(RNA, hA, hA);
    for (int k = 0; k < 3; k++)
        H[k] += hB[k] + hG[k] + hA[k];
    /* joint kinematics: omega_G = Rz^T omega_B + alpha' z, omega_A = Ry^T omega_G + eps' y */
    double RaT[3][3], ReT[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            RaT[i][j] = Ra[j][i];
            ReT[i][j] = Re[j][i];
        }
    double g1[3], a1[3];
    mv(RaT, wB, g1);
    g1[2] += o[col(m, "alpha_dot")];
    mv(ReT, wG, a1);
    a1[1] += o[col(m, "epsilon_dot")];
    *kin = 0;
    for (int k = 0; k < 3; k++)
        *kin = fmax(*kin, fmax(fabs(g1[k] - wG[k]), fabs(a1[k] - wA[k])));
}

static void torque_free_tumble(void **state)
{
    (void)state;
    static double values[NIN];
    for (size_t k = 0; k < NIN; k++) { /* the servos move while the aircraft tumbles */
        if (!strcmp(inputs[k], "az_theta_d")) values[k] = 5 * DEG;
        if (!strcmp(inputs[k], "el_theta_d")) values[k] = -3 * DEG;
    }
    const char *names[] = {"g", "c_d", "p0", "q0", "r0", "vx0", "vy0"};
    const double vals[] = {0, 0, 0.3, -0.2, 0.25, 200, 10};
    with_energy_integral = 1;
    bg_model *m = load_scanner(names, vals, 7, values);
    with_energy_integral = 0;
    char err[1024];
    bg_sim_options o = {2.0, 1e-4, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    if (!s) fprintf(stderr, "%s\n", err);
    assert_non_null(s);
    assert_int_equal(bg_sim_set_discrete(s, "aircraft_control", 0), 0);
    assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
    int n = bg_model_output_count(m);
    double out[256], P0[3], H0[3], E0 = 0, W = 0, prevP = 0, dP = 0, dH = 0, dE = 0, kin = 0;
    double Hs = 0, Ps = 0, Emax = 0, Wabs = 0, Erot0 = 0;
    int cE = n - 2, cD = n - 1, cA = col(m, "P_in_az"), cL = col(m, "P_in_el");
    const int N = 2000;
    for (int k = 0; k <= N; k++) {
        double t = 2.0 * k / N;
        if (k) assert_int_equal(bg_sim_advance(s, t, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        double P[3], H[3], kk, pw = out[cA] + out[cL] - out[cD];
        momenta(m, out, P, H, &kk);
        if (k == 0) {
            memcpy(P0, P, sizeof P);
            memcpy(H0, H, sizeof H);
            E0 = out[cE];
            Hs = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
            Ps = sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]);
        } else {
            W += 0.5 * (pw + prevP) * (2.0 / N);
        }
        Wabs += (fabs(out[cA]) + fabs(out[cL]) + out[cD]) * (2.0 / N);
        if (k == 0) { /* rotational kinetic energy of the aircraft, for scale */
            double p = out[col(m, "p")], q = out[col(m, "q")], r = out[col(m, "r")];
            Erot0 = 0.5 * (12875 * p * p + 75674 * q * q + 85552 * r * r - 2 * 1331 * p * r);
        }
        prevP = pw;
        for (int j = 0; j < 3; j++) {
            dP = fmax(dP, fabs(P[j] - P0[j]) / Ps);
            dH = fmax(dH, fabs(H[j] - H0[j]) / Hs);
        }
        kin = fmax(kin, kk);
        Emax = fmax(Emax, out[cE]);
        dE = fmax(dE, fabs(out[cE] - E0 - out[col(m, "W_net")]));
    }
    printf("tumble (2 s, %ld steps): |P - P0|/|P0| %.2e, |H - H0|/|H0| %.2e, joint kinematics "
           "%.2e rad/s, energy balance %.2e J (servo energy turnover %.3g J, rotational energy "
           "%.3g J, stored %.3g J), alpha %.4f deg\n",
           bg_sim_steps(s), dP, dH, kin, dE, Wabs, Erot0, Emax, out[col(m, "alpha")] / DEG);
    /* P and H: only the integration error of the 26 states at rtol 1e-10 (measured 2e-14 and
     * 7e-10); bound 1e-7 relative: a wrong sign in an MTF, a missing Euler junction or a
     * reaction torque that does not reach the aircraft changes H at order 1e-3 or more. The
     * kinematics are exact junction equations (rounding: 1e-12 rad/s). The energy balance:
     * W_net, the integral of P_in - P_dissipated (an integrator added to the model, so at the
     * solver's accuracy), against the change of E_stored, which holds the 1.9e8 J of the
     * translation (rounding alone is 1e-8 J there); bound 1e-3 J, 2e-7 of the aircraft's
     * rotational energy and 1e-4 of the servos' energy turnover (printed): a missing term in
     * E_stored or in the dissipation is of that order or larger */
    assert_true(dP < 1e-7);
    assert_true(dH < 1e-7);
    assert_true(kin < 1e-12);
    assert_true(dE < 1e-3);
    assert_true(dE < 1e-4 * Wabs);
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

typedef struct rig_trace {
    double th[501];
    int n;
} rig_trace;

static int rig_observe(const srv_rig_sample *s, void *user)
{
    rig_trace *r = user;
    if (!s->event && r->n < 501) r->th[r->n++] = s->x[SRV_RIG_THETA_L];
    return 0;
}
static int rig_demand(double t, double *theta_d, double *rate_d, double *u_ext, void *user)
{
    (void)t;
    *theta_d = *(const double *)user;
    *rate_d = *u_ext = 0;
    return 0;
}

/* A step of one axis with the aircraft held (mass and inertia 1e12, no gravity, controls
 * off) against the rig on that axis's rigid load: azimuth J_L = JGzz + m_G (cGx^2 + cGy^2) +
 * JAzz + m_A (cAx^2 + cAy^2) at epsilon = 0, elevation JAyy + m_A (cAx^2 + cAz^2), the other
 * axis held by its own servo. */
static void step_against_the_rig(int elevation, double angle, int welded)
{
    srv_params p;
    srv_rig_config cfg = bgt_rig_config(&p, elevation, 0.5, rig_demand, &angle);
    static rig_trace rig;
    memset(&rig, 0, sizeof rig);
    char err[1024];
    assert_int_equal(srv_rig_run(&cfg, rig_observe, &rig, NULL, err, sizeof err), 0);

    static double values[NIN];
    for (size_t k = 0; k < NIN; k++)
        values[k] = !strcmp(inputs[k], elevation ? "el_theta_d" : "az_theta_d") ? angle : 0;
    const char *names[] = {"m_B", "Ixx", "Iyy", "Izz", "Jxz", "g"};
    const double vals[] = {1e12, 1e12, 1e12, 1e12, 0, 0};
    scanner_file = welded ? "scanner_fixed.yaml" : "scanner.yaml";
    /* welded: only g = 0 (the rig has no gravity load on the antenna's offset CG) */
    bg_model *m = welded ? load_scanner(names + 5, vals + 5, 1, values)
                         : load_scanner(names, vals, 6, values);
    scanner_file = "scanner.yaml";
    bg_sim_options o = {0.5, 1e-3, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    assert_non_null(s);
    assert_int_equal(bg_sim_set_discrete(s, "aircraft_control", 0), 0);
    assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
    double out[256], worst = 0, other = 0, peak = 0, settle = 0;
    int ca = col(m, elevation ? "epsilon" : "alpha"), ce = col(m, elevation ? "alpha" : "epsilon");
    for (int k = 0; k <= 500; k++) {
        if (k) assert_int_equal(bg_sim_advance(s, k * 1e-3, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        worst = fmax(worst, fabs(out[ca] - rig.th[k]));
        other = fmax(other, fabs(out[ce]));
        peak = fmax(peak, out[ca]);
        if (fabs(out[ca] - angle) > 0.02 * angle) settle = k * 1e-3; /* last time outside 2 % */
    }
    printf("%s %.0f deg step, aircraft %s: max |angle - rig| = %.2e deg, the other axis within "
           "%.2e deg; overshoot %.2f %%, 2 %% settling %.3f s (%ld steps)\n",
           elevation ? "elevation" : "azimuth", angle / DEG,
           welded ? "welded (scanner_fixed.yaml)" : "held (1e12)", worst / DEG, other / DEG,
           100 * (peak / angle - 1), settle + 1e-3, bg_sim_steps(s));
    /* the rig's load is rigid; here the other axis moves by the printed amount under the
     * coupling (its offset CG), which changes the load by about 2 m_A c_Ax c_Az times that
     * angle, and the aircraft is 1e12: bound 1e-4 deg on the step */
    assert_true(worst < 1e-4 * DEG);
    /* docs/model.md section 5: overshoot <= 10 %, 2 % settling <= 0.25 s (docs/servo.md
     * measures 0.72 % and 0.210 s az, 0.45 % and 0.126 s el on the rig; here at 1 ms) */
    assert_true(peak / angle - 1 <= 0.10);
    assert_true(settle + 1e-3 <= 0.25);
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

static void azimuth_step_against_the_rig(void **state)
{
    (void)state;
    step_against_the_rig(0, 5 * DEG, 0);
    step_against_the_rig(0, 5 * DEG, 1);
}

static void elevation_step_against_the_rig(void **state)
{
    (void)state;
    step_against_the_rig(1, 5 * DEG, 0);
    step_against_the_rig(1, 5 * DEG, 1);
}

/* The aircraft's controls, each against a closed form (their signs and gains):
 * - translation: a 10 m step of x_d. F_c = m_B (wn^2 e - 2 zeta wn x') acts on the whole mass
 *   m = m_B + m_G + m_A, drag c_d: x'' = (m_B/m)(wn^2 (x_d - x) - 2 zeta wn x') - (c_d/m) x',
 *   a linear second-order equation solved here by its characteristic roots. The scanner's
 *   bodies move with the aircraft (servos holding): bound 1e-3 of the step.
 * - roll: a 0.1 rad step of phi_d. Q = Ixx (wn^2 e - 2 zeta wn phi') on the roll inertia; the
 *   product of inertia Jxz changes the effective roll inertia by Jxz^2/(Ixx Izz) = 0.16 %, the
 *   scanner bodies by < 0.1 %: phi follows the ideal second-order step to 1 % of the step (a
 *   wrong sign or gain diverges or misses by tens of percent). */
static void aircraft_controls(void **state)
{
    (void)state;
    const double wt = 0.3, zt = 0.9, wa = 1.5, za = 0.8, mB = 9295, m = 9295 + 12 + 9, cd = 120;
    for (int which = 0; which < 2; which++) {
        static double values[NIN];
        for (size_t k = 0; k < NIN; k++)
            values[k] = !strcmp(inputs[k], which ? "eta_d_phi" : "x_d_x") ? (which ? 0.1 : 10) : 0;
        bg_model *m_ = load_scanner(NULL, NULL, 0, values);
        char err[1024];
        double T = which ? 6 : 30;
        bg_sim_options o = {T, 0.01, 1e-9, 1e-11, 0, BG_JAC_COLORED};
        bg_sim *s = bg_sim_create(m_, &o, err, sizeof err);
        assert_non_null(s);
        int c = col(m_, which ? "phi" : "x");
        double out[256], worst = 0;
        /* closed form: y'' + a y' + b y = b r, y(0) = y'(0) = 0 */
        double a = which ? 2 * za * wa : (mB / m) * 2 * zt * wt + cd / m;
        double b = which ? wa * wa : (mB / m) * wt * wt, r = which ? 0.1 : 10;
        double re = -a / 2, disc = b - a * a / 4; /* underdamped for both: disc > 0 */
        double wd = sqrt(disc);
        for (int k = 0; k <= 300; k++) {
            double t = T * k / 300;
            if (k) assert_int_equal(bg_sim_advance(s, t, err, sizeof err), 0);
            assert_int_equal(bg_sim_outputs(s, out), 0);
            double y = r * (1 - exp(re * t) * (cos(wd * t) - re / wd * sin(wd * t)));
            worst = fmax(worst, fabs(out[c] - y) / r);
        }
        printf("aircraft %s step: max |response - closed form| = %.2e of the step, final %.5g "
               "(%ld steps)\n",
               which ? "roll" : "x", worst, out[c], bg_sim_steps(s));
        assert_true(worst < (which ? 1e-2 : 1e-3));
        bg_sim_destroy(s);
        bg_model_destroy(m_);
    }
}

/* docs/model.md section 5's scan specification on the whole scanner: a 0.25 Hz, +-60 deg
 * azimuth scan followed with a peak error <= 0.5 deg after the first period, here while the
 * aircraft flies at 200 m/s and banks to 0.5 rad (its roll reaches the azimuth axis only through
 * g, fed forward). Near the travel ends the ramped rate limit puts the axis into velocity mode
 * and back: the file's own events. */
static int scan_theta(void *user, double t, bg_dual *out)
{
    double A = *(const double *)user, w = 2 * M_PI * 0.25;
    *out = (bg_dual){A * sin(w * t), A * w * cos(w * t)};
    return 0;
}
static int scan_rate(void *user, double t, bg_dual *out)
{
    double A = *(const double *)user, w = 2 * M_PI * 0.25;
    *out = (bg_dual){A * w * cos(w * t), -A * w * w * sin(w * t)};
    return 0;
}

static void scan_while_banking(void **state)
{
    (void)state;
    static double values[NIN], A = 60 * DEG;
    for (size_t k = 0; k < NIN; k++)
        values[k] = !strcmp(inputs[k], "v_d_x") ? 200 : !strcmp(inputs[k], "eta_d_phi") ? 0.5 : 0;
    const char *names[] = {"vx0"};
    const double vals[] = {200};
    bg_model *m = load_scanner(names, vals, 1, values);
    assert_int_equal(bg_model_set_callback(m, "az_theta_d", scan_theta, &A), 0);
    assert_int_equal(bg_model_set_callback(m, "az_rate_d", scan_rate, &A), 0);
    char err[1024];
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {8, 0, 1e-8, 1e-10, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    assert_non_null(s);
    int ce = col(m, "alpha_error"), cp = col(m, "phi");
    double out[256], peak = 0;
    for (int k = 1; k <= 800; k++) {
        assert_int_equal(bg_sim_advance(s, k * 0.01, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        if (k * 0.01 > 4) peak = fmax(peak, fabs(out[ce]));
    }
    printf("scan 0.25 Hz +-60 deg while banking: peak error after the first period %.3f deg, "
           "phi %.3f rad, %ld mode switches, %ld steps\n",
           peak / DEG, out[cp], bg_sim_event_count(s), bg_sim_steps(s));
    assert_true(peak <= 0.5 * DEG);              /* the specification */
    assert_true(fabs(out[cp] - 0.5) < 0.01);     /* the bank reached (8 s, wn 1.5 rad/s) */
    assert_true(bg_sim_event_count(s) >= 2);     /* velocity mode near the ends and back */
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(analysis_counts),
        cmocka_unit_test(many_overrides_by_name),
        cmocka_unit_test(torque_free_tumble),
        cmocka_unit_test(azimuth_step_against_the_rig),
        cmocka_unit_test(elevation_step_against_the_rig),
        cmocka_unit_test(aircraft_controls),
        cmocka_unit_test(scan_while_banking),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
