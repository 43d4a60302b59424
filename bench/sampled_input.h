/* The 2 kHz PID controller of examples/pid_2khz.c (16-bit resolver) for the benchmarks, and the
 * comparison of the integrators on that sampled-input run (docs/solver-speed.md, "User
 * controllers"). */
#ifndef SCANSIM_BENCH_SAMPLED_INPUT_H
#define SCANSIM_BENCH_SAMPLED_INPUT_H

#include "scansim/scansim.h"

/* The PID's gains and its integrator state. */
typedef struct bench_pid {
    double kp, ki, kd, beta, T, integral;
} bench_pid;

/* examples/pid_2khz.c's gains at 2 kHz, integrator at 0. */
bench_pid bench_pid_default(void);

/* The controller (scn_controller_fn): user is a bench_pid. Returns 0. */
int bench_pid_step(const scn_sensors *s, double *u, void *user);

/* Run scene (servo-step) with the PID on azimuth with each solver.method, and once with the
 * tolerances / 1000 as the reference; print per method steps, rhs, Jacobians, LU set-ups,
 * wall time (median of runs runs, of at most 3 for esdirk), the ratio to builtin_wall (the
 * built-in control's wall time, s) and the largest differences from the reference in alpha
 * and i_az at the output samples, the reference's commands played back. The scene's solver
 * keys are restored. Returns 0, or 1 with a message on stderr. */
int bench_sampled_compare(scn_scene *scene, double builtin_wall, int runs);

/* The built-in control's run of the scene at scene_path (servo-step), then
 * bench_sampled_compare (sim_bench_scenes --sampled). Returns 0 or 1. */
int bench_sampled_main(const char *scene_path, int runs);

#endif
