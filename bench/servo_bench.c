/* Servo benchmark: prints the median cost of one srv_axis_deriv call (ns) and of one rig run
 * (5 deg position step on the rigid load, 1 s simulated, CVODE BDF rtol 1e-8) per axis, without
 * an observer and with one reading every 1 ms sample (as scansim tune's judges), with
 * CVODE's counters (steps, right-hand sides, Jacobians, factorisations, Newton iterations,
 * error-test and convergence failures). Figures, not a test. */
#define _POSIX_C_SOURCE 200809L
#include "servo/rig/srv_rig.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_clock.h"

static int step_demand(double t, double *th, double *rd, double *ue, void *user)
{
    (void)t;
    (void)user;
    *th = 5.0 * 3.14159265358979323846 / 180.0;
    *rd = 0;
    *ue = 0;
    return 0;
}

/* An observer that reads every sample, as the tuning judges do (study/src/tune_judges.c). */
static int read_sample(const srv_rig_sample *s, void *user)
{
    *(double *)user += s->x[SRV_RIG_THETA_L] + s->out->i;
    return 0;
}

int main(void)
{
    for (int axis = 0; axis < 2; axis++) {
        srv_params p;
        double J;
        if (axis == 0) {
            srv_params_default_azimuth(&p);
            J = srv_load_inertia_azimuth();
        } else {
            srv_params_default_elevation(&p);
            J = srv_load_inertia_elevation();
        }
        enum { REPS = 15, CALLS = 200000 };
        double per[REPS], sink = 0;
        double x[SRV_NSTATE] = {1e-4, 2.0, 50.0, 0.01, 0.1, 0.2}, xd[SRV_NSTATE];
        srv_inputs in = {0.1, 0.8, 0.2, 1.0, 0.05, 0.0};
        srv_outputs o;
        for (int r = 0; r < REPS; r++) {
            double t0 = bench_now();
            for (int k = 0; k < CALLS; k++) {
                in.theta_L = 0.1 + 1e-9 * k;
                srv_axis_deriv(&p, SRV_MODE_POSITION, x, &in, xd, &o);
                sink += xd[SRV_I];
            }
            per[r] = (bench_now() - t0) / CALLS * 1e9;
        }
        bench_median(per, REPS);
        srv_rig_config c;
        memset(&c, 0, sizeof c);
        c.p = &p;
        c.J_L = J;
        c.t_end = 1.0;
        c.dt_out = 1e-3;
        c.demand = step_demand;
        c.auto_switch = 1;
        double run[REPS];
        srv_rig_result res;
        for (int r = 0; r < REPS; r++) {
            double t0 = bench_now();
            if (srv_rig_run(&c, NULL, NULL, &res, NULL, 0) < 0) {
                fprintf(stderr, "servo_bench: rig run failed\n");
                return 1;
            }
            run[r] = bench_now() - t0;
        }
        bench_median(run, REPS);
        double run_obs[REPS], obs_sink = 0;
        for (int r = 0; r < REPS; r++) {
            double t0 = bench_now();
            if (srv_rig_run(&c, read_sample, &obs_sink, NULL, NULL, 0) < 0) {
                fprintf(stderr, "servo_bench: rig run failed\n");
                return 1;
            }
            run_obs[r] = bench_now() - t0;
        }
        bench_median(run_obs, REPS);
        printf("%s: srv_axis_deriv median %.1f ns/call (min %.1f); rig 5 deg step, 1 s: median "
               "%.2f ms (min %.2f; with a 1 kHz observer %.2f ms), %ld steps, %ld rhs calls, %ld "
               "Jacobians (%ld rhs), %ld factorisations, %ld Newton iterations, %ld error-test "
               "and %ld convergence failures (checksum %g)\n",
               axis == 0 ? "azimuth" : "elevation", per[REPS / 2], per[0], run[REPS / 2] * 1e3,
               run[0] * 1e3, run_obs[REPS / 2] * 1e3, res.n_steps, res.n_rhs, res.n_jac,
               res.n_rhs_jac, res.n_lin_setups, res.n_newton_iters, res.n_err_fails,
               res.n_conv_fails, sink + obs_sink);
    }
    return 0;
}
