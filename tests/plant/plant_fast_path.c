/* The default path of plant_create (no System::realize: Simbody's lazy kinematics, gravity and
 * loads through its inverse-dynamics and M operators; with a fixed aircraft a 2-dof tree with
 * the aircraft as Ground, which is then B) against the reference path of plant_create_reference
 * (Simbody's force subsystem, realize(Acceleration), the Free mobilizer locked for a fixed
 * aircraft), on random states and loads, free and fixed aircraft: plant_deriv, plant_query,
 * plant_static_joint_torques and plant_load_response.
 * Tolerance 1e-12 of each quantity's scale (the largest magnitude among the entries of its
 * kind, e.g. all accelerations; for the static torques the size of the weights' moments): both are the same rigid-body equations, evaluated by
 * Simbody's same recursions in a different order (and in B instead of N for a fixed aircraft),
 * so they differ by rounding, a few 1e-16 relative to that scale; a wrong frame, sign or
 * missing load would show at 1e-3 or more. (The static torques' bound adds the reference's own
 * rounding of levers found as differences of positions in N, see there.) */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plant_simbody/plant.h"
#include "plant_testutil.h"

#define TRIALS 200
#define TOL 1e-12

static double uniform(double lo, double hi) { return lo + (hi - lo) * (double)rand() / RAND_MAX; }

/* A random state of pl (theta within +-80 deg) and random loads of the size of the scenes'. */
static void random_case(const plant *pl, double y[PLANT_NY], plant_inputs *in)
{
    plant_initial ic;
    ic.pos[0] = uniform(-1e4, 1e4);
    ic.pos[1] = uniform(-1e4, 1e4);
    ic.pos[2] = uniform(-8e3, -100);
    ic.psi = uniform(-3.1, 3.1);
    ic.theta = uniform(-1.4, 1.4);
    ic.phi = uniform(-3.1, 3.1);
    for (int k = 0; k < 3; k++) {
        ic.vel[k] = uniform(-300, 300);
        ic.pqr[k] = uniform(-2, 2);
    }
    ic.alpha = uniform(-3, 3);
    ic.epsilon = uniform(-1.5, 1.5);
    ic.alpha_dot = uniform(-3, 3);
    ic.epsilon_dot = uniform(-3, 3);
    char err[256];
    assert_int_equal(plant_set_initial(pl, &ic, y, err, sizeof err), 0);
    in->tau_az = uniform(-50, 50);
    in->tau_el = uniform(-50, 50);
    for (int k = 0; k < 3; k++) {
        in->F_c[k] = uniform(-6e5, 6e5);
        in->tau_c[k] = uniform(-1e5, 1e5);
        in->d[k] = uniform(-1e4, 1e4);
    }
}

/* max |a_i - b_i| / max(max |b_i|, floor) over n entries: the error relative to the scale. */
static double scaled_diff(const double *a, const double *b, int n, double floor)
{
    double big = floor, d = 0.0;
    for (int i = 0; i < n; i++) {
        big = fmax(big, fabs(b[i]));
        d = fmax(d, fabs(a[i] - b[i]));
    }
    return d / big;
}

static void compare(int fixed)
{
    plant_params par = tu_params(9.80665, 120.0, 1.0);
    par.fixed_aircraft = fixed;
    char err[256];
    plant *fast = plant_create(&par, err, sizeof err);
    plant *ref = plant_create_reference(&par, err, sizeof err);
    assert_non_null(fast);
    assert_non_null(ref);
    double worst[6] = {0};
    /* the static torques are components of the weights' moments, which may cancel: their
     * scale is the size of those moments, g (m_G |c_G| + m_A |c_A|) */
    const double moment_scale =
        par.g * (par.gimbal.mass * norm3(par.gimbal.cg) + par.antenna.mass * norm3(par.antenna.cg));
    const double lever_min = fmin(norm3(par.gimbal.cg), norm3(par.antenna.cg));
    srand(fixed ? 1234 : 4321);
    for (int t = 0; t < TRIALS; t++) {
        double y[PLANT_NY], yf[PLANT_NY], yr[PLANT_NY];
        plant_inputs in;
        random_case(fast, y, &in);
        assert_int_equal(plant_deriv(fast, 0.0, y, &in, yf), 0);
        assert_int_equal(plant_deriv(ref, 0.0, y, &in, yr), 0);
        /* the positions' rates (velocities, Cardan rates) and the accelerations apart */
        worst[0] = fmax(worst[0], scaled_diff(yf, yr, PLANT_NQ, 1e-300));
        worst[1] = fmax(worst[1], scaled_diff(yf + PLANT_NQ, yr + PLANT_NQ, PLANT_NY - PLANT_NQ, 1e-300));
        if (fixed)
            for (int i = 0; i < 6; i++) assert_true(yf[PLANT_Y_X + i] == 0.0 && yf[PLANT_Y_VX + i] == 0.0);

        plant_outputs of, orf;
        assert_int_equal(plant_query(fast, 0.0, y, &of), 0);
        assert_int_equal(plant_query(ref, 0.0, y, &orf), 0);
        /* poses: origins (m) and rotations apart */
        const plant_pose *pf[3] = {&of.aircraft, &of.gimbal, &of.antenna};
        const plant_pose *pr[3] = {&orf.aircraft, &orf.gimbal, &orf.antenna};
        for (int b = 0; b < 3; b++) {
            worst[2] = fmax(worst[2], scaled_diff(pf[b]->p, pr[b]->p, 3, 1.0));
            worst[2] = fmax(worst[2], scaled_diff(pf[b]->R, pr[b]->R, 9, 1.0));
        }
        const double af[] = {of.alpha, of.epsilon, of.psi, of.theta, of.phi};
        const double ar[] = {orf.alpha, orf.epsilon, orf.psi, orf.theta, orf.phi};
        worst[2] = fmax(worst[2], scaled_diff(af, ar, 5, 1.0));
        const double rf[] = {of.alpha_dot, of.epsilon_dot, of.psi_dot, of.theta_dot, of.phi_dot,
                             of.pqr[0], of.pqr[1], of.pqr[2]};
        const double rr[] = {orf.alpha_dot, orf.epsilon_dot, orf.psi_dot, orf.theta_dot,
                             orf.phi_dot, orf.pqr[0], orf.pqr[1], orf.pqr[2]};
        worst[3] = fmax(worst[3], scaled_diff(rf, rr, 8, 1.0));
        worst[3] = fmax(worst[3], scaled_diff(of.sys_cg, orf.sys_cg, 3, 1.0));
        worst[3] = fmax(worst[3], scaled_diff(of.v_cg, orf.v_cg, 3, 1.0));
        worst[3] = fmax(worst[3], scaled_diff(of.sys_v_cg, orf.sys_v_cg, 3, 1.0));
        const double ef[] = {of.kinetic, of.potential}, er[] = {orf.kinetic, orf.potential};
        worst[3] = fmax(worst[3], scaled_diff(ef, er, 2, 1.0));
        worst[3] = fmax(worst[3], scaled_diff(of.H, orf.H, 3, 1.0));
        worst[3] = fmax(worst[3], scaled_diff(of.P, orf.P, 3, 1.0));

        double tf[2], tr[2];
        assert_int_equal(plant_static_joint_torques(fast, y, tf), 0);
        assert_int_equal(plant_static_joint_torques(ref, y, tr), 0);
        /* the reference subtracts positions in N, |x_N| up to 1.4e4 m, to get levers of a few
         * cm: its rounding is eps |x_N| / |c| relative, above 1e-12; the test's bound is 4 times
         * that (the default path works in B with a fixed aircraft, or in N, as accurately) */
        const double lever_rounding = 4.0 * 2.2e-16 * norm3(y + PLANT_Y_X) / lever_min;
        worst[4] = fmax(worst[4], scaled_diff(tf, tr, 2, moment_scale) / (1.0 + lever_rounding / TOL));

        double rsf[PLANT_NLOAD][PLANT_NY], rsr[PLANT_NLOAD][PLANT_NY];
        assert_int_equal(plant_load_response(fast, y, rsf), 0);
        assert_int_equal(plant_load_response(ref, y, rsr), 0);
        /* each load's column on its own scale (torque and force responses differ by 1e6) */
        for (int k = 0; k < PLANT_NLOAD; k++)
            if (!fixed || k < 2) worst[5] = fmax(worst[5], scaled_diff(rsf[k], rsr[k], PLANT_NY, 1e-300));
            else
                for (int i = 0; i < PLANT_NY; i++) assert_true(rsf[k][i] == 0.0);
    }
    print_message("%s aircraft, %d states: rates %.2g, accelerations %.2g, poses and angles %.2g, "
                  "rates, CG, energies, momenta %.2g, static torques %.2g (of the bound), load response %.2g "
                  "(of each scale)\n",
                  fixed ? "fixed" : "free", TRIALS, worst[0], worst[1], worst[2], worst[3], worst[4],
                  worst[5]);
    for (int k = 0; k < 6; k++) assert_true(worst[k] < TOL);
    plant_destroy(fast);
    plant_destroy(ref);
}

static void test_free_aircraft(void **state)
{
    (void)state;
    compare(0);
}

static void test_fixed_aircraft(void **state)
{
    (void)state;
    compare(1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_free_aircraft), cmocka_unit_test(test_fixed_aircraft)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
