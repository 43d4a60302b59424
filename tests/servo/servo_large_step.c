/* Large position steps (20 and 40 deg, both signs, both axes) on the rig: no slow tail.
 *
 * Before the large-move remedy (docs/servo.md, "Large moves") the integral wound up while the
 * error was large and left a tail u_i / K_p that decayed on K_p / K_i (3.7 s azimuth): after a
 * 20 deg azimuth step the error was still 0.25 deg at 1 s, after 40 deg 0.37 deg, and the
 * elevation 40 deg step overshot 9.9 % (its linear braking line needs 595 rad/s^2 at the 480
 * deg/s it reached, 10 A gives 107). Asserted here, on the load inertia of each axis:
 * - the law itself: srv_position_integrator_gain and the clamp of the P term against their
 *   formulas (exact, or 1e-12 rel);
 * - the slew respects the rated maximum velocity: peak load rate <= 1.05 slew_max (the
 *   velocity loop overshoots its target by about 3 % as the current limit releases);
 * - overshoot < 2 % of the step: the axis never leaves the 2 % band on the far side;
 * - settling into the 2 % band, and staying there up to 3 s, by
 *   T = |step| / slew_max + slew_max / (2 a_max) + 0.25 s: a move limited to slew_max after an
 *   acceleration at the current limit (a_max = N_2 K_t 10 A / J_tot) needs |step| / slew_max +
 *   slew_max / (2 a_max) to get there; the last part of it, from inside the linear region
 *   (|K_p dth| < K_v slew_max, 8.7 deg az, 4.1 deg el), is the small-signal loop's response,
 *   which the 5 deg step spec (docs/model.md section 5) bounds at 0.25 s;
 * - no slow tail: |error| <= 0.1 deg from T to 3 s, the 2 % band of the spec's 5 deg step
 *   (after a slew the axis points as well as after the spec step). The tail left by the
 *   integral wound in the final approach is about (K_i / K_p) e_int tau (1 + 2 ln(d_s / 2
 *   e_int)) = 0.034 deg az, 0.028 deg el (docs/servo.md). */
#include "servo/rig/srv_metrics.h"
#include "servo/rig/srv_rig.h"
#include "servo/srv_elements.h"
#include "servo_test_util.h"
#include "servo_step_rig.h"

#include <stdlib.h>
#include <string.h>

static void test_law(void **state)
{
    (void)state;
    for (int ax = 0; ax < 2; ax++) {
        srv_params p;
        if (ax)
            srv_params_default_elevation(&p);
        else
            srv_params_default_azimuth(&p);
        const double e = p.e_int, d_s = p.K_v * p.slew_max / p.K_p;
        /* exactly linear inside e_int (and inside half the slew band) */
        assert_true(srv_position_integrator_gain(&p, 0.0) == 1.0);
        assert_true(srv_position_integrator_gain(&p, e) == 1.0);
        assert_true(srv_position_integrator_gain(&p, -0.5 * e) == 1.0);
        /* beyond e_int: w dth = e_int (2 - e_int / |dth|) sign(dth) */
        double r = srv_position_integrator_gain(&p, -1.5 * e) * (-1.5 * e);
        assert_true(fabs(r - (-e * (2.0 - 1.0 / 1.5))) < 1e-12 * e);
        /* C1 at e_int: the slope of f(dth) = w(dth) dth is 1 on both sides, from one-sided
         * differences of the function itself over h = 1e-6 e_int. Left: f is linear there,
         * so only rounding counts (about 1e-16 / 1e-6 = 1e-10), bound 1e-6. Right: f =
         * e_int (2 - e_int / dth) has f'' = -2 / e_int, so the forward difference is off by
         * h / e_int = 1e-6, bound 1e-5. A kink at e_int from either side (say the band
         * edge moved, or f flattening just inside it) changes a slope by O(1). */
        double h = 1e-6 * e;
        double f_e = srv_position_integrator_gain(&p, e) * e;
        double sl = (f_e - srv_position_integrator_gain(&p, e - h) * (e - h)) / h;
        double sr = (srv_position_integrator_gain(&p, e + h) * (e + h) - f_e) / h;
        assert_true(fabs(sl - 1.0) < 1e-6);
        assert_true(fabs(sr - 1.0) < 1e-5);
        /* slew gate: 0 at and beyond the slew band, half-way down the smoothstep at 3/4 of it */
        assert_true(srv_position_integrator_gain(&p, d_s) == 0.0);
        assert_true(srv_position_integrator_gain(&p, -2.0 * d_s) == 0.0);
        double x = 0.75 * d_s / e, sat = (2.0 - 1.0 / x) / x;
        assert_true(fabs(srv_position_integrator_gain(&p, 0.75 * d_s) - 0.5 * sat) < 1e-12);
        /* the P term is clamped to K_v slew_max; the rate term is not */
        srv_position_out o;
        double u = srv_position_control(&p, 0.0, 30 * SRV_TEST_DEG, 0.0, 0.0, 1.0, 0.0, &o);
        assert_true(o.slewing == 1);
        assert_true(fabs(u - (p.K_v * p.slew_max - p.K_v * 1.0)) < 1e-12 * p.K_v * p.slew_max);
        u = srv_position_control(&p, 0.0, 0.5 * d_s, 0.0, 0.0, 0.0, 0.0, &o);
        assert_true(o.slewing == 0 && u == p.K_p * 0.5 * d_s);
        /* slew_max = 0 and e_int = 0 give the plain law */
        p.slew_max = 0;
        p.e_int = 0;
        assert_true(srv_position_integrator_gain(&p, 1.0) == 1.0);
        u = srv_position_control(&p, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, &o);
        assert_true(u == p.K_p && o.slewing == 0);
    }
}

static void test_large_steps(void **state)
{
    (void)state;
    srv_step_run *r = calloc(1, sizeof *r);
    assert_non_null(r);
    const double steps[] = {20, -20, 40, -40};
    for (int ax = 0; ax < 2; ax++) {
        srv_params p;
        if (ax)
            srv_params_default_elevation(&p);
        else
            srv_params_default_azimuth(&p);
        const double J_L = ax ? srv_load_inertia_elevation() : srv_load_inertia_azimuth();
        const double a_max = srv_step_accel_limit(&p, J_L);
        for (int k = 0; k < 4; k++) {
            char err[256];
            int rc = srv_step_run_on_rig(&p, J_L, steps[k] * SRV_TEST_DEG, 3.0, r, err, sizeof err);
            if (rc) print_message("%s\n", err);
            assert_int_equal(rc, 0);
            srv_step_metrics m;
            assert_int_equal(srv_step_metrics_compute(r->t, r->y, NULL, r->n, 0, 0, r->amp, &m), 0);
            const double T = fabs(r->amp) / p.slew_max + p.slew_max / (2 * a_max) + 0.25;
            double tail = 0, e_1s = 0;
            for (size_t j = 0; j < r->n; j++) {
                double e = fabs(r->y[j] - r->amp);
                if (r->t[j] >= T && e > tail) tail = e;
                if (r->t[j] >= 1.0 && e > e_1s) e_1s = e;
            }
            print_message("%s step %+.0f deg: overshoot %.2f %%, 2 %% settling %.3f s (bound %.3f "
                          "s), peak rate %.1f deg/s, max |error| after %.3f s %.4f deg, after 1 s "
                          "%.4f deg\n",
                          ax ? "elevation" : "azimuth", steps[k], m.overshoot_pct, m.settling_s, T,
                          r->peak_rate / SRV_TEST_DEG, T, tail / SRV_TEST_DEG, e_1s / SRV_TEST_DEG);
            assert_true(r->peak_rate <= 1.05 * p.slew_max);
            assert_true(m.overshoot_pct < 2.0);
            assert_true(m.settling_s <= T);
            assert_true(tail <= 0.1 * SRV_TEST_DEG);
        }
    }
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_law),
        cmocka_unit_test(test_large_steps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
