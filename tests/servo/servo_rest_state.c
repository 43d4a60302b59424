/* Initial conditions and static loads.
 * - srv_axis_rest_state (docs/model.md section 7): i = 0, integrators 0, twist from the static load:
 *   the load torque tau_L equals the requested static torque to rounding, the twist rate is 0,
 *   and (since i = 0) the rotor sees only the spring: omega_m' = -tau_s / J_m.
 * - A static unbalance (the elevation antenna's CG offset under 1 g: tau = -m g (0.06 cos e +
 *   0.01 sin e), about 5.3 N m) held by the position loop: after 40 s (about 10 integral time
 *   constants) the position error is below 1e-3 deg and the current equals the static value
 *   tau / (N_2 K_t) to 1e-4 relative (the torque balance of the gearing and GY_2).
 * - Non-finite inputs are refused; the rig names a bad configuration field. */
#include "servo/rig/srv_rig.h"
#include "servo/srv_axis.h"
#include "servo_test_util.h"

#include <string.h>

static void test_rest_state(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_elevation(&p);
    double x[SRV_NSTATE], xd[SRV_NSTATE];
    double tau = 5.3;
    srv_axis_rest_state(&p, 0.2, tau, x);
    assert_true(x[SRV_I] == 0 && x[SRV_OMEGA_M] == 0 && x[SRV_U_I] == 0 && x[SRV_X_B] == 0 &&
                x[SRV_X_EA] == 0);
    srv_inputs in = {0.2, 0.0, 0.2, 0.0, 0.0, 0.0};
    srv_outputs o;
    assert_int_equal(srv_axis_deriv(&p, SRV_MODE_POSITION, x, &in, xd, &o), 0);
    assert_true(fabs(o.tau_L - tau) < 1e-12 * tau);
    assert_true(xd[SRV_DELTA] == 0.0);
    assert_true(fabs(xd[SRV_OMEGA_M] + o.tau_s / p.J_m) < 1e-12 * fabs(o.tau_s / p.J_m));
    assert_true(o.u == 0.0 && o.P_in == 0.0);
}

static void test_non_finite(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_azimuth(&p);
    double x[SRV_NSTATE] = {0}, xd[SRV_NSTATE];
    srv_inputs in = {0};
    in.omega_L = NAN;
    assert_true(srv_axis_deriv(&p, SRV_MODE_POSITION, x, &in, xd, NULL) < 0);
    assert_true(isnan(xd[SRV_I]));
    in.omega_L = 0;
    x[SRV_DELTA] = INFINITY;
    assert_true(srv_axis_deriv(&p, SRV_MODE_VELOCITY, x, &in, xd, NULL) < 0);
    /* the rig names the field */
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = &p;
    c.J_L = 0;
    c.t_end = 1;
    char err[256] = "";
    assert_true(srv_rig_run(&c, NULL, NULL, NULL, err, sizeof err) < 0);
    print_message("  %s\n", err);
    assert_non_null(strstr(err, "J_L"));
    srv_params q = p;
    q.L_a = -1;
    c.p = &q;
    c.J_L = 1;
    assert_true(srv_rig_run(&c, NULL, NULL, NULL, err, sizeof err) < 0);
    print_message("  %s\n", err);
    assert_non_null(strstr(err, "L_a"));
}

static int hold(double t, double *th, double *rd, double *ue, void *user)
{
    (void)t;
    (void)user;
    *th = 10 * SRV_TEST_DEG;
    *rd = 0;
    *ue = 0;
    return 0;
}

typedef struct {
    double peak;
} obs_t;

static int observer(const srv_rig_sample *s, void *user)
{
    obs_t *o = user;
    double e = fabs(s->x[SRV_RIG_THETA_L] - 10 * SRV_TEST_DEG);
    if (e > o->peak) o->peak = e;
    return 0;
}

static void test_gravity_hold(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_elevation(&p);
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = &p;
    c.J_L = srv_load_inertia_elevation();
    c.theta0 = 10 * SRV_TEST_DEG;
    c.t_end = 40.0;
    c.dt_out = 1e-2;
    c.demand = hold;
    c.load = srv_test_gravity_elevation;
    c.auto_switch = 1;
    srv_rig_result r;
    obs_t o = {0};
    char err[256];
    assert_int_equal(srv_rig_run(&c, observer, &o, &r, err, sizeof err), 0);
    double e = r.x_end[SRV_RIG_THETA_L] - 10 * SRV_TEST_DEG;
    double tau_g = srv_test_gravity_elevation(0, 10 * SRV_TEST_DEG, 0, NULL);
    double i_static = -tau_g / (p.N_2 * p.K_t);
    print_message(
        "gravity hold (elevation, %.3f N m): peak sag %.4f deg, error after 40 s %.2e deg, "
        "i %.6f A (static %.6f A), u_i %.6f V\n",
        tau_g, o.peak / SRV_TEST_DEG, e / SRV_TEST_DEG, r.x_end[SRV_I], i_static, r.x_end[SRV_U_I]);
    assert_true(fabs(e) < 1e-3 * SRV_TEST_DEG);
    assert_true(fabs(r.x_end[SRV_I] - i_static) < 1e-4 * i_static);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rest_state),
        cmocka_unit_test(test_non_finite),
        cmocka_unit_test(test_gravity_hold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
