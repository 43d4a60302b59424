/* The PID of examples/pid_2khz.c on servo-step, integrated by each solver.method, against a
 * reference run at the tolerances / 1000 (docs/solver-speed.md, "User controllers"). */
#define _POSIX_C_SOURCE 200809L
#include "sampled_input.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_clock.h"

bench_pid bench_pid_default(void)
{
    return (bench_pid){.kp = 80.0, .ki = 400.0, .kd = 5.0, .beta = 0.5, .T = 1.0 / 2000.0};
}

int bench_pid_step(const scn_sensors *s, double *u, void *user)
{
    bench_pid *c = user;
    const double q = 2.0 * 3.14159265358979323846 / 65536.0;
    double a = q * floor(s->alpha / q + 0.5);
    double v = c->kp * (c->beta * s->alpha_d - a) + c->ki * c->integral - c->kd * s->alpha_tach;
    if (v > 10.0) v = 10.0;
    else if (v < -10.0) v = -10.0;
    else c->integral += (s->alpha_d - a) * c->T;
    *u = v;
    return 0;
}

/* alpha and i_az at every output sample of one run */
typedef struct trace {
    double *alpha, *i_az;
    int n, cap;
} trace;

static int record(const scn_sensors *s, void *user)
{
    trace *tr = user;
    if (tr->n >= tr->cap) return 0;
    tr->alpha[tr->n] = s->alpha;
    tr->i_az[tr->n] = s->i_az;
    tr->n++;
    return 0;
}

/* The PID, recording its commands into u; or, if replay, the recorded commands played back
 * (the same input for another integrator: its difference from the reference is then the
 * integration error alone, not a resolver step taken one sample earlier or later). */
typedef struct commands {
    bench_pid pid;
    double *u;
    int n, cap, replay;
} commands;

static int command(const scn_sensors *s, double *u, void *user)
{
    commands *c = user;
    if (c->replay) {
        *u = c->n < c->cap ? c->u[c->n] : c->u[c->cap - 1];
        c->n++;
        return 0;
    }
    bench_pid_step(s, u, &c->pid);
    if (c->n < c->cap) c->u[c->n++] = *u;
    return 0;
}

typedef struct pid_run {
    double wall;  /* median (s) */
    scn_stats st; /* of the median run */
} pid_run;

/* One run of scene with the commands of c (NULL: the built-in control); the outputs into tr
 * if not NULL. Returns 0 or 1. */
static int run_once(const scn_scene *scene, commands *c, trace *tr, double *wall, scn_stats *st)
{
    scn_error err;
    char msg[1024];
    double t0 = bench_now();
    scn_sim *sim = scn_sim_create(scene, &err);
    int rc = sim ? 0 : 1;
    if (sim && c) {
        c->n = 0;
        c->pid = bench_pid_default();
        rc = scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, command, 2000.0, c);
    }
    if (!rc && tr) {
        tr->n = 0;
        rc = scn_sim_set_observer(sim, record, tr);
    }
    if (!rc) rc = scn_sim_run_until(sim, scn_scene_until(scene), &err);
    *wall = bench_now() - t0;
    if (sim) scn_sim_stats(sim, st);
    scn_sim_destroy(sim);
    if (rc) fprintf(stderr, "PID run: %s\n", scn_error_format(&err, msg, sizeof msg));
    return rc != 0;
}

/* runs runs of scene with the PID (median wall time). Returns 0 or 1. */
static int run_pid(const scn_scene *scene, int runs, commands *c, pid_run *out)
{
    double wall[64];
    scn_stats st[64];
    if (runs > 64) runs = 64;
    for (int r = 0; r < runs; r++)
        if (run_once(scene, c, NULL, &wall[r], &st[r])) return 1;
    double sorted[64];
    memcpy(sorted, wall, (size_t)runs * sizeof *wall);
    out->wall = bench_median(sorted, (size_t)runs);
    for (int r = 0; r < runs; r++)
        if (wall[r] == out->wall) out->st = st[r];
    return 0;
}

static double max_diff(const double *a, const double *b, int n)
{
    double m = 0.0;
    for (int k = 0; k < n; k++) m = fmax(m, fabs(a[k] - b[k]));
    return m;
}

static int trace_alloc(trace *tr, int cap)
{
    tr->alpha = calloc((size_t)cap, sizeof *tr->alpha);
    tr->i_az = calloc((size_t)cap, sizeof *tr->i_az);
    tr->n = 0;
    tr->cap = cap;
    return tr->alpha && tr->i_az ? 0 : 1;
}

static void trace_free(trace *tr)
{
    free(tr->alpha);
    free(tr->i_az);
}

int bench_sampled_compare(scn_scene *scene, double builtin_wall, int runs)
{
    scn_error err;
    double rtol = 0, atol = 0, rate = 0;
    scn_scene_get(scene, "solver.rtol", &rtol, &err);
    scn_scene_get(scene, "solver.atol", &atol, &err);
    scn_scene_get(scene, "output.rate", &rate, &err);
    const int cap = (int)(scn_scene_until(scene) * rate) + 2;
    const int ncmd = (int)(scn_scene_until(scene) * 2000.0) + 2;
    trace ref, tr;
    commands rec = {.cap = ncmd}, live = {.cap = 0};
    rec.u = calloc((size_t)ncmd, sizeof *rec.u);
    int bad = trace_alloc(&ref, cap) | trace_alloc(&tr, cap) | !rec.u;
    pid_run f = {0};
    /* the reference: BDF at the tolerances / 1000, its commands recorded */
    scn_scene_set(scene, "solver.rtol", rtol / 1000, &err);
    scn_scene_set(scene, "solver.atol", atol / 1000, &err);
    if (!bad) bad = run_once(scene, &rec, &ref, &f.wall, &f.st);
    scn_scene_set(scene, "solver.rtol", rtol, &err);
    scn_scene_set(scene, "solver.atol", atol, &err);
    if (!bad)
        printf("2 kHz PID on azimuth (examples/pid_2khz.c), rtol %g; reference (tolerances / 1000): "
               "%ld steps, %.3f s; dalpha, di_az: largest differences from it at the output "
               "samples with its command sequence replayed; times in ms (plant, ctrl, linalg, jac, rest as in the scene table)\n"
               "%-10s %7s %6s %6s %5s %5s %5s %5s %6s %8s %10s %10s | %6s %6s %6s %6s %6s\n",
               rtol, f.st.steps, f.wall, "method", "wall_s", "steps", "rhs", "jac", "lu", "etf", "ncf",
               "plant", "x_builtin", "dalpha_rad", "di_az_A", "plant", "ctrl", "linalg", "jac", "rest");
    rec.replay = 1;
    const char *methods[] = {"bdf", "esdirk"};
    for (int k = 0; !bad && k < 2; k++) {
        scn_scene_set_text(scene, "solver.method", methods[k], &err);
        double w;
        scn_stats st;
        /* esdirk takes ~4x as long: the median of 3 is enough to tell */
        bad = run_pid(scene, k ? (runs < 3 ? runs : 3) : runs, &live, &f) ||
              run_once(scene, &rec, &tr, &w, &st);
        if (bad) break;
        const scn_stats *s = &f.st;
        printf("%-10s %7.4f %6ld %6ld %5ld %5ld %5ld %5ld %6ld %8.2f %10.3g %10.3g | %6.1f %6.1f %6.1f %6.1f %6.1f\n",
               methods[k], f.wall, s->steps, s->rhs_evals, s->jac_evals, s->lin_setups, s->err_test_fails,
               s->nonlin_conv_fails, s->plant_evals, f.wall / builtin_wall,
               max_diff(tr.alpha, ref.alpha, ref.n), max_diff(tr.i_az, ref.i_az, ref.n),
               1e3 * s->time_plant, 1e3 * s->time_controls, 1e3 * s->time_linear,
               1e3 * s->time_jacobian,
               1e3 * (f.wall - s->time_plant - s->time_controls - s->time_linear - s->time_jacobian));
    }
    scn_scene_set_text(scene, "solver.method", "bdf", &err);
    free(rec.u);
    trace_free(&ref);
    trace_free(&tr);
    return bad;
}

int bench_sampled_main(const char *scene_path, int runs)
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(scene_path, &err);
    if (!scene) {
        fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
        return 1;
    }
    pid_run builtin;
    int bad = run_pid(scene, runs, NULL, &builtin);
    if (!bad)
        printf("%s, built-in control (bdf): %.4f s, %ld steps, %ld rhs, %ld Jacobians\n",
               scn_scene_name(scene), builtin.wall, builtin.st.steps, builtin.st.rhs_evals,
               builtin.st.jac_evals);
    if (!bad) bad = bench_sampled_compare(scene, builtin.wall, runs);
    scn_scene_free(scene);
    return bad;
}
