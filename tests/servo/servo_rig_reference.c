/* The rig's solver settings (its own vector operations, block Newton solver and difference
 * quotients, stability limit detection only at long steps: docs/solver-speed.md, "The servo
 * rig") keep the results within the solver tolerance: each run at the default tolerances
 * (rtol 1e-8, atol 1e-10) is compared, sample by sample at 1 ms, with the same run at
 * tolerances / 100, the reference (its own error is ~100 times smaller, so the difference is
 * the default run's error).
 *
 * The bound: CVODE holds each step's local error to rtol |y| + atol per component in the RMS
 * norm; the global error of a run is the local errors carried and damped by the closed loop.
 * For a quantity y of peak |y|_max the bound is K (rtol |y|_max + atol_y) with K = 100: the
 * loop damps the slow errors over its settling time (0.1 to 0.3 s, ~100 to 300 steps, each
 * error well under the tolerance on average) and nothing grows them, so the carried error
 * stays a few tens of tolerances at most; 100 leaves room for the restarts and the mode
 * switches (each root located to the tolerance). The measured ratios are printed (0.4 to 26
 * when this test was written: the load rate and the current carry the most). The cases: the 5 deg
 * steps of servo_bench (azimuth), the elevation taking up the antenna's weight during a step (a
 * load torque from t = 0, i = 0), and a 50 deg scan that switches position <-> velocity (CVODE
 * restarts at every switch). Also checked: the counters the rig reports are consistent (Jacobians
 * formed, failures counted over the restarts). */
#include "servo/rig/srv_rig.h"
#include "servo/srv_axis.h"
#include "servo_test_util.h"

#include <stdio.h>
#include <string.h>

enum { NMAX = 2101 };

typedef struct run_rec {
    size_t n;
    double t[NMAX], theta[NMAX], omega[NMAX], i[NMAX];
} run_rec;

typedef struct demand_def {
    double theta0;   /* start (rad) */
    double step;     /* step to theta0 + step (rad), or 0 */
    double scan_amp; /* scan amplitude (rad) at 0.5 Hz, or 0 */
} demand_def;

static int demand(double t, double *th, double *rd, double *ue, void *user)
{
    const demand_def *d = user;
    const double w = 2 * 3.14159265358979323846 * 0.5;
    *th = d->theta0 + d->step + d->scan_amp * sin(w * t);
    *rd = d->scan_amp * w * cos(w * t);
    *ue = 0;
    return 0;
}

static int record(const srv_rig_sample *s, void *user)
{
    run_rec *r = user;
    if (s->event != 0 || r->n >= NMAX) return 0;
    r->t[r->n] = s->t;
    r->theta[r->n] = s->x[SRV_RIG_THETA_L];
    r->omega[r->n] = s->x[SRV_RIG_OMEGA_IN];
    r->i[r->n] = s->x[SRV_I];
    r->n++;
    return 0;
}

/* max |a - b| over the samples and max |a| */
static void compare(const double *a, const double *b, size_t n, double *diff, double *peak)
{
    *diff = 0;
    *peak = 0;
    for (size_t k = 0; k < n; k++) {
        *diff = fmax(*diff, fabs(a[k] - b[k]));
        *peak = fmax(*peak, fabs(a[k]));
    }
}

static void check_case(const char *name, int elevation, const demand_def *d, int with_load,
                       double t_end)
{
    srv_params p;
    if (elevation)
        srv_params_default_elevation(&p);
    else
        srv_params_default_azimuth(&p);
    double a_axis[SRV_NSTATE];
    const double rtol = 1e-8, atol = 1e-10;
    srv_axis_tolerances(&p, atol, a_axis);
    static run_rec run, ref;
    srv_rig_result res[2];
    for (int k = 0; k < 2; k++) {
        run_rec *r = k == 0 ? &run : &ref;
        memset(r, 0, sizeof *r);
        srv_rig_config c;
        memset(&c, 0, sizeof c);
        c.p = &p;
        c.J_L = elevation ? srv_load_inertia_elevation() : srv_load_inertia_azimuth();
        c.theta0 = d->theta0;
        c.t_end = t_end;
        c.dt_out = 1e-3;
        c.rtol = k == 0 ? rtol : rtol / 100;
        c.atol = k == 0 ? atol : atol / 100;
        c.demand = demand;
        c.load = with_load ? srv_test_gravity_elevation : NULL;
        c.user = (void *)d;
        c.auto_switch = 1;
        char err[256];
        if (srv_rig_run(&c, record, r, &res[k], err, sizeof err)) fail_msg("%s: %s", name, err);
    }
    assert_int_equal(run.n, ref.n);
    for (size_t k = 0; k < run.n; k++)
        assert_true(run.t[k] == ref.t[k]);
    const double K = 100;
    double dth, pth, dom, pom, di, pi;
    compare(run.theta, ref.theta, run.n, &dth, &pth);
    compare(run.omega, ref.omega, run.n, &dom, &pom);
    compare(run.i, ref.i, run.n, &di, &pi);
    double tol_th = rtol * pth + atol, tol_om = rtol * pom + atol,
           tol_i = rtol * pi + a_axis[SRV_I];
    print_message(
        "%s: %zu samples, %d/%d switches, %ld steps (reference %ld); max |d theta_L| "
        "%.2e rad = %.1f tol, |d Omega_L| %.2e rad/s = %.1f tol, |d i| %.2e A = %.1f tol\n",
        name, run.n, res[0].n_switches, res[1].n_switches, res[0].n_steps, res[1].n_steps, dth,
        dth / tol_th, dom, dom / tol_om, di, di / tol_i);
    assert_true(dth <= K * tol_th);
    assert_true(dom <= K * tol_om);
    assert_true(di <= K * tol_i);
    assert_int_equal(res[0].n_switches, res[1].n_switches);
    /* the counters: a Jacobian costs one rhs per coupled state (8), every step at least one
     * Newton iteration, and the tighter run takes more steps */
    assert_true(res[0].n_jac > 0);
    assert_int_equal(res[0].n_rhs_jac, 8 * res[0].n_jac);
    assert_true(res[0].n_newton_iters >= res[0].n_steps);
    assert_true(res[0].n_lin_setups >= res[0].n_jac);
    assert_true(res[1].n_steps > res[0].n_steps);
}

static void test_step_azimuth(void **state)
{
    (void)state;
    demand_def d = {0.0, 5 * SRV_TEST_DEG, 0.0};
    check_case("azimuth 5 deg step", 0, &d, 0, 1.0);
}

static void test_step_elevation_weight(void **state)
{
    (void)state;
    demand_def d = {10 * SRV_TEST_DEG, 5 * SRV_TEST_DEG, 0.0};
    check_case("elevation 5 deg step taking up the weight", 1, &d, 1, 1.0);
}

static void test_scan_switches(void **state)
{
    (void)state;
    demand_def d = {0.0, 0.0, 50 * SRV_TEST_DEG};
    check_case("azimuth 50 deg scan with mode switches", 0, &d, 0, 2.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_step_azimuth),
        cmocka_unit_test(test_step_elevation_weight),
        cmocka_unit_test(test_scan_switches),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
