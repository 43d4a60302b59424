/* Velocity control (paper figure 4) on the rig:
 * - steady state of a rate step: the required command is the viscous friction's current,
 *   u = G_cs R_cs R_vm N_2 w / K_t, which K_fv supplies exactly, so the steady rate equals the
 *   demand (to 1e-6 relative after 2 s; the loop's slowest pole is about -60 1/s). With
 *   K_fv = 0 the proportional loop must supply it: w_ss = K_vv w / (K_vv + K_f0) with
 *   K_f0 = G_cs R_cs R_vm N_2 / K_t, the analytic static gain (to 1e-6 relative).
 * - the rate limit as a soft end stop: a 100 deg/s demand towards the end never takes the
 *   axis past the travel limit (60 deg); in the ramp zone the rate exceeds theta_limit(theta)
 *   only by the tracking lag of a first-order loop of bandwidth lambda = b K_vv (b = N_2 K_t /
 *   (G_cs R_cs J_tot)) following a limit that falls at (rate_max / rate_ramp) * rate:
 *   lag <= (rate_max / rate_ramp) * rate_d / lambda; the axis ends within 0.1 deg of the end. */
#include "servo/rig/srv_rig.h"
#include "servo/srv_elements.h"
#include "servo_test_util.h"

#include <string.h>

typedef struct {
    double rate;
    double max_theta, max_excess;
    const srv_params *p;
} run_t;

static int demand(double t, double *th, double *rd, double *ue, void *user)
{
    const run_t *r = user;
    (void)t;
    *th = 0;
    *rd = r->rate;
    *ue = 0;
    return 0;
}

static int observer(const srv_rig_sample *s, void *user)
{
    run_t *r = user;
    double th = s->x[SRV_RIG_THETA_L];
    if (th > r->max_theta) r->max_theta = th;
    double ex = s->out->theta_m_dot - srv_rate_limit(r->p, th, 1.0);
    if (s->t > 0.2 && ex > r->max_excess) r->max_excess = ex;
    return 0;
}

static srv_rig_result run(const srv_params *p, run_t *r, double t_end)
{
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = p;
    c.J_L = srv_load_inertia_azimuth();
    c.mode0 = SRV_MODE_VELOCITY;
    c.t_end = t_end;
    c.dt_out = 1e-3;
    c.rtol = 1e-10;
    c.atol = 1e-12;
    c.demand = demand;
    c.user = r;
    srv_rig_result res;
    char err[256];
    int rc = srv_rig_run(&c, observer, r, &res, err, sizeof err);
    if (rc) print_message("%s\n", err);
    assert_int_equal(rc, 0);
    return res;
}

static void test_steady_rate(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_azimuth(&p);
    run_t r = {10 * SRV_TEST_DEG, -1e9, -1e9, &p};
    srv_rig_result res = run(&p, &r, 2.0);
    double w = res.x_end[SRV_OMEGA_M] / p.N_2;
    print_message("K_fv = %.5f: steady rate %.9f deg/s for 10 deg/s (rel err %.2e)\n", p.K_fv,
                  w / SRV_TEST_DEG, fabs(w - r.rate) / r.rate);
    assert_true(fabs(w - r.rate) < 1e-6 * r.rate);
    srv_params q = p;
    q.K_fv = 0;
    res = run(&q, &r, 2.0);
    w = res.x_end[SRV_OMEGA_M] / p.N_2;
    double Kf0 = p.G_cs * p.R_cs * p.R_vm * p.N_2 / p.K_t;
    double w_ss = p.K_vv * r.rate / (p.K_vv + Kf0);
    print_message("K_fv = 0: steady rate %.9f deg/s, analytic %.9f deg/s\n", w / SRV_TEST_DEG,
                  w_ss / SRV_TEST_DEG);
    assert_true(fabs(w - w_ss) < 1e-6 * r.rate);
    assert_true(fabs(w - r.rate) > 1e-4 * r.rate); /* the two cases are distinguishable */
}

static void test_end_stop(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_azimuth(&p);
    run_t r = {100 * SRV_TEST_DEG, -1e9, -1e9, &p};
    srv_rig_result res = run(&p, &r, 3.0);
    double th = res.x_end[SRV_RIG_THETA_L];
    print_message("end stop: max theta %.5f deg, final %.5f deg, max rate above the ramp limit "
                  "%.4f deg/s\n",
                  r.max_theta / SRV_TEST_DEG, th / SRV_TEST_DEG, r.max_excess / SRV_TEST_DEG);
    /* the approach to the stop is asymptotic (the permitted rate ramps to 0 there), so the
     * integrator may overshoot by its own error: the bound is the travel plus the angle's
     * absolute tolerance (1e-12 rad, c.atol in run()); the overshoot seen is ~1e-13 rad */
    assert_true(r.max_theta <= p.travel + 1e-12);
    assert_true(fabs(th - p.travel) < 0.1 * SRV_TEST_DEG);
    double J_tot = srv_load_inertia_azimuth() + p.N_2 * p.N_2 * p.J_m;
    double lambda = p.N_2 * p.K_t / (p.G_cs * p.R_cs * J_tot) * p.K_vv;
    double lag = p.rate_max / p.rate_ramp * r.rate / lambda;
    print_message("first-order lag bound %.4f deg/s\n", lag / SRV_TEST_DEG);
    assert_true(r.max_excess <= lag);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_steady_rate),
        cmocka_unit_test(test_end_stop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
