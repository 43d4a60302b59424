/* The performance specs of docs/model.md section 5 on the scanner's load inertia about each axis
 * (azimuth: gimbal + antenna about Z_S with CG offsets; elevation: antenna about Y_G),
 * simulated by the rig (CVODE BDF, rtol 1e-8) with the default gains:
 * - 5 deg position step: overshoot <= 10 %, 2 % settling <= 0.25 s (both signs);
 * - 0.25 Hz, +-60 deg sinusoidal scan: peak error <= 0.5 deg after the first period;
 * - 20 deg/s step of aircraft rate while holding a fixed inertial direction: peak pointing
 *   error with the disturbance feedforward <= 1/3 of that without it (K_gp = K_gv = 0);
 * - loop margins from the linearised model: phase margin >= 45 deg, gain margins >= 6 dB.
 * The bounds are the spec's own; the measured values are printed. */
#include "servo/rig/srv_bode.h"
#include "servo/rig/srv_metrics.h"
#include "servo/rig/srv_rig.h"
#include "servo_test_util.h"

#include <stdlib.h>
#include <string.h>

enum { NMAX = 20001 };
typedef struct {
    int kind; /* 0 step, 1 scan, 2 aircraft rate step */
    double amp;
    size_t n;
    double t[NMAX], y[NMAX], i[NMAX];
    double peak_err;
} run_t;

static const double T_RATE = 0.1; /* time of the aircraft-rate step (s) */

static int demand(double t, double *th, double *rd, double *ue, void *user)
{
    const run_t *r = user;
    double w = 2 * 3.14159265358979323846 * 0.25;
    *ue = 0;
    if (r->kind == 0) {
        *th = r->amp;
        *rd = 0;
    } else if (r->kind == 1) {
        *th = r->amp * sin(w * t);
        *rd = r->amp * w * cos(w * t);
    } else {
        /* fixed inertial direction 0: joint demand = -psi(t); inertial rate demand 0 */
        *th = t > T_RATE ? -r->amp * (t - T_RATE) : 0.0;
        *rd = 0.0;
    }
    return 0;
}

static double base_rate(double t, void *user)
{
    const run_t *r = user;
    return r->kind == 2 && t >= T_RATE ? r->amp : 0.0;
}

static int observer(const srv_rig_sample *s, void *user)
{
    run_t *r = user;
    if (s->event == 1) return 0;
    double e;
    if (r->kind == 1)
        e = s->t >= 4.0 ? s->out->theta_d - s->x[SRV_RIG_THETA_L] : 0.0;
    else /* pointing error: boresight inertial angle psi + theta_L minus the fixed target 0 */
        e = s->x[SRV_RIG_PSI] + s->x[SRV_RIG_THETA_L];
    if (r->kind != 0 && fabs(e) > r->peak_err) r->peak_err = fabs(e);
    if (r->n < NMAX) {
        r->t[r->n] = s->t;
        r->y[r->n] = s->x[SRV_RIG_THETA_L];
        r->i[r->n] = s->out->i;
        r->n++;
    }
    return 0;
}

static void run(const srv_params *p, double J_L, run_t *r, double t_end)
{
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = p;
    c.J_L = J_L;
    c.t_end = t_end;
    c.dt_out = 1e-3;
    c.demand = demand;
    c.base_rate = base_rate;
    c.user = r;
    c.auto_switch = 1;
    double br[1] = {T_RATE};
    if (r->kind == 2) {
        c.t_breaks = br;
        c.n_breaks = 1;
    }
    char err[256];
    int rc = srv_rig_run(&c, observer, r, NULL, err, sizeof err);
    if (rc) print_message("%s\n", err);
    assert_int_equal(rc, 0);
}

static void specs(srv_params *p, double J_L, const char *name)
{
    run_t *r = calloc(1, sizeof *r);
    assert_non_null(r);
    for (int sign = -1; sign <= 1; sign += 2) {
        memset(r, 0, sizeof *r);
        r->kind = 0;
        r->amp = sign * 5 * SRV_TEST_DEG;
        run(p, J_L, r, 1.0);
        srv_step_metrics m;
        assert_int_equal(srv_step_metrics_compute(r->t, r->y, r->i, r->n, 0, 0, r->amp, &m), 0);
        print_message(
            "%s step %+d deg: overshoot %.2f %%, settling %.3f s, rise %.3f s, peak i %.2f A\n",
            name, sign * 5, m.overshoot_pct, m.settling_s, m.rise_s, m.peak_abs);
        assert_true(m.overshoot_pct <= 10.0);
        assert_true(m.settling_s <= 0.25);
        /* it does reach and hold the target (the metric is not vacuous) */
        assert_true(fabs(r->y[r->n - 1] - r->amp) < 0.02 * fabs(r->amp));
    }
    memset(r, 0, sizeof *r);
    r->kind = 1;
    r->amp = 60 * SRV_TEST_DEG;
    run(p, J_L, r, 12.0);
    print_message("%s scan 0.25 Hz +-60 deg: peak error after the first period %.4f deg\n", name,
                  r->peak_err / SRV_TEST_DEG);
    assert_true(r->peak_err <= 0.5 * SRV_TEST_DEG);

    memset(r, 0, sizeof *r);
    r->kind = 2;
    r->amp = 20 * SRV_TEST_DEG;
    run(p, J_L, r, 2.0);
    double with_ff = r->peak_err;
    srv_params q = *p;
    q.K_gp = 0;
    q.K_gv = 0;
    memset(r, 0, sizeof *r);
    r->kind = 2;
    r->amp = 20 * SRV_TEST_DEG;
    run(&q, J_L, r, 2.0);
    double without = r->peak_err;
    print_message("%s aircraft rate step 20 deg/s: peak pointing error %.4f deg with feedforward, "
                  "%.4f deg without (ratio %.3f)\n",
                  name, with_ff / SRV_TEST_DEG, without / SRV_TEST_DEG, with_ff / without);
    assert_true(with_ff <= without / 3.0);
    free(r);

    for (int l = 0; l < 3; l++) {
        srv_margins m;
        double lo = l == SRV_LOOP_CURRENT ? 1.0 : 0.01, hi = l == SRV_LOOP_CURRENT ? 1e5 : 1e3;
        assert_int_equal(srv_bode_sweep(p, J_L, (srv_loop)l, lo, hi, 3000, NULL, &m), 0);
        print_message("%s %s loop: PM %.1f deg at %.2f Hz, GM %.1f dB, lower GM %.1f dB, "
                      "bandwidth %.2f Hz\n",
                      name, srv_loop_name((srv_loop)l), m.phase_margin_deg, m.f_crossover_hz,
                      m.gain_margin_db, m.gain_margin_low_db, m.bandwidth_hz);
        assert_true(m.phase_margin_deg >= 45.0);
        assert_true(m.gain_margin_db >= 6.0);
        assert_true(m.gain_margin_low_db >= 6.0);
    }
}

static void test_azimuth(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_azimuth(&p);
    specs(&p, srv_load_inertia_azimuth(), "azimuth");
}

static void test_elevation(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_elevation(&p);
    specs(&p, srv_load_inertia_elevation(), "elevation");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_azimuth),
        cmocka_unit_test(test_elevation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
