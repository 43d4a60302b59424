/* For each shipped scene and both Newton Jacobians (structured, difference): wall time (median
 * of 7 runs), real-time factor, CVODE's counters, plant evaluations, and where the time goes
 * (plant, controls and servo, linear algebra, Jacobian forming, the rest: CVODE itself), with
 * the floor: plant evaluations times the measured cost of one. Then the same runs with the
 * scene's default outputs written (timeseries.csv, events.csv, summary.json, plots) into a
 * temporary directory, as `scansim run` writes them: each output kind alone (timeseries.csv,
 * events.csv, summary.json, the plots) as its cost over the run without outputs, then all of
 * them; then the whole `scansim run SCENE --out DIR` process (start-up, scene, run, outputs,
 * exit) with the default outputs and with none, and `scansim --help` (start-up and exit
 * alone), as wall and CPU time medians; and the 2 kHz PID controller of examples/pid_2khz.c
 * against the built-in control on the servo-step scene.
 * Usage: sim_bench_scenes [SCENE.yaml ...] (default: the shipped servo-step and maneuver-hold);
 * sim_bench_scenes --sampled: only the PID comparison (bench/sampled_input.c). */
#define _DEFAULT_SOURCE /* wait4 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_clock.h"
#include "sampled_input.h"

#include "scansim/scansim.h"

#define RUNS 7

extern char **environ;

typedef struct run_figures {
    double wall; /* median (s) */
    double best; /* fastest run (s): on a shared machine the one least slowed by others */
    scn_stats st; /* of the median run */
} run_figures;

/* Run scene RUNS times; outputs into dir if dir is not NULL.
 * Returns 0 or 1 (message printed). */
static int measure(const scn_scene *scene, const char *dir, run_figures *out)
{
    double wall[RUNS];
    scn_stats st[RUNS];
    for (int r = 0; r < RUNS; r++) {
        scn_error err;
        char msg[1024];
        double t0 = bench_now();
        scn_sim *sim = scn_sim_create(scene, &err);
        scn_results *res = sim && dir ? scn_results_open(scene, dir, &err) : NULL;
        if (!sim || (dir && !res)) {
            fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
            scn_sim_destroy(sim);
            return 1;
        }
        scn_sim_set_results(sim, res);
        int rc = scn_sim_run_until(sim, scn_scene_until(scene), &err);
        if (res && scn_results_close(res, sim, rc, rc ? err.message : NULL, bench_now() - t0, &err))
            rc = 1;
        wall[r] = bench_now() - t0;
        scn_sim_stats(sim, &st[r]);
        scn_sim_destroy(sim);
        if (rc) {
            fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
            return 1;
        }
    }
    double sorted[RUNS];
    memcpy(sorted, wall, sizeof wall);
    out->wall = bench_median(sorted, RUNS);
    out->best = wall[0];
    for (int r = 1; r < RUNS; r++)
        if (wall[r] < out->best) out->best = wall[r];
    for (int r = 0; r < RUNS; r++)
        if (wall[r] == out->wall) out->st = st[r];
    return 0;
}

/* Run argv (argv[0] a path) RUNS times with its output to /dev/null; the medians of its wall
 * and CPU (user + system) time. Returns 0, or 1 if it could not run or failed. */
static int measure_process(char *const *argv, double *wall_s, double *cpu_s)
{
    double wall[RUNS], cpu[RUNS];
    for (int r = 0; r < RUNS; r++) {
        /* the child's freopen would flush a copy of what this process has buffered (the
         * figures printed so far, when stdout is a file) */
        fflush(stdout);
        fflush(stderr);
        double t0 = bench_now();
        pid_t pid = fork();
        if (pid < 0) return 1;
        if (pid == 0) {
            if (!freopen("/dev/null", "w", stdout)) _exit(126);
            execve(argv[0], argv, environ);
            _exit(127);
        }
        int status = 0;
        struct rusage ru;
        if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            fprintf(stderr, "%s %s: failed (status %d)\n", argv[0], argv[1], status);
            return 1;
        }
        wall[r] = bench_now() - t0;
        cpu[r] = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
                 (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
    }
    *wall_s = bench_median(wall, RUNS);
    *cpu_s = bench_median(cpu, RUNS);
    return 0;
}

/* The whole `scansim run` process on path, with the default outputs and with none, and
 * `scansim --help`. Returns 0 or 1. */
static int measure_cli(const char *name, const char *path, const char *dir, double T)
{
    char exe[] = SCANSIM_BINARY_DIR "/bin/scansim";
    char run[] = "run", out[] = "--out", set[] = "--set", help[] = "--help";
    char scene[1024], outdir[1024];
    char off[4][32] = {"output.timeseries=false", "output.events=false", "output.summary=false",
                       "output.plots=false"};
    snprintf(scene, sizeof scene, "%s", path);
    snprintf(outdir, sizeof outdir, "%s/cli", dir);
    char *with[] = {exe, run, scene, out, outdir, NULL};
    char *none[] = {exe, run, scene, out, outdir, set, off[0], set, off[1], set, off[2], set, off[3], NULL};
    char *start[] = {exe, help, NULL};
    double w[3], c[3];
    if (measure_process(with, &w[0], &c[0]) || measure_process(none, &w[1], &c[1]) ||
        measure_process(start, &w[2], &c[2]))
        return 1;
    printf("%-14s scansim run (whole process, median of %d): default outputs %.4f s wall "
           "(%.0fx real time), %.4f s CPU; no outputs %.4f s wall, %.4f s CPU; start-up and "
           "exit (scansim --help) %.4f s wall, %.4f s CPU\n",
           name, RUNS, w[0], T / w[0], c[0], w[1], c[1], w[2], c[2]);
    return 0;
}

static void print_row(const char *name, const char *jac, double T, const run_figures *f)
{
    const scn_stats *s = &f->st;
    double per_plant = s->plant_evals ? s->time_plant / (double)s->plant_evals : 0.0;
    double other = f->wall - s->time_plant - s->time_controls - s->time_linear - s->time_jacobian;
    printf("%-14s %-10s %7.4f %7.0f %7.4f %7.0f %6ld %6ld %4ld %4ld %4ld %6ld %5.2f | %6.1f %6.1f %6.1f %6.1f %6.1f | %6.1f\n",
           name, jac, f->wall, T / f->wall, f->best, T / f->best, s->steps, s->rhs_evals, s->jac_evals,
           s->err_test_fails, s->nonlin_conv_fails, s->plant_evals, 1e6 * per_plant,
           1e3 * s->time_plant, 1e3 * s->time_controls, 1e3 * s->time_linear,
           1e3 * s->time_jacobian, 1e3 * other, 1e3 * (double)s->plant_evals * per_plant);
}

int main(int argc, char **argv)
{
    const char *defaults[] = {SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml",
                              SCANSIM_SOURCE_DIR "/scenes/maneuver-hold.yaml"};
    if (argc > 1 && strcmp(argv[1], "--sampled") == 0)
        return bench_sampled_main(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", RUNS);
    int n = argc > 1 ? argc - 1 : 2;
    char dir[] = "/tmp/scansim_bench_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    printf("median of %d runs (best_s, bRTF: the fastest of them), no outputs; times in ms: plant (Simbody), ctrl (shared controls "
           "and both servo axes), linalg (dense LU and solves), jac (forming Jacobians, without "
           "their plant and ctrl calls), rest (wall minus those: CVODE itself, root functions' "
           "bookkeeping); floor = plant evaluations x the measured cost of one (us/pl); etf, ncf "
           "= error-test and convergence failures\n", RUNS);
    printf("%-14s %-10s %7s %7s %7s %7s %6s %6s %4s %4s %4s %6s %5s | %6s %6s %6s %6s %6s | %6s\n", "scene",
           "jacobian", "wall_s", "RTF", "best_s", "bRTF", "steps", "rhs", "jac", "etf", "ncf", "plant", "us/pl",
           "plant", "ctrl", "linalg", "jac", "rest", "floor");
    int bad = 0;
    for (int i = 0; i < n && !bad; i++) {
        const char *path = argc > 1 ? argv[i + 1] : defaults[i];
        scn_error err;
        char msg[1024];
        scn_scene *scene = scn_scene_load(path, &err);
        if (!scene) {
            fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
            return 1;
        }
        const double T = scn_scene_until(scene);
        run_figures plain, dq, outs;
        const char *jac_text[2] = {"structured", "difference"};
        for (int j = 0; j < 2 && !bad; j++) {
            scn_scene_set_text(scene, "solver.jacobian", jac_text[1 - j], &err);
            bad = measure(scene, NULL, j ? &plain : &dq);
        }
        if (bad) break;
        print_row(scn_scene_name(scene), "difference", T, &dq);
        print_row(scn_scene_name(scene), "structured", T, &plain);
        /* the outputs as `scansim run` writes them: each kind alone, then all (the scene's
         * defaults) */
        static const char *const kinds[] = {"output.timeseries", "output.events",
                                            "output.summary", "output.plots"};
        double alone[4] = {0};
        for (int k = 0; k < 4 && !bad; k++) {
            run_figures one;
            for (int o = 0; o < 4; o++) scn_scene_set(scene, kinds[o], o == k, &err);
            bad = measure(scene, dir, &one);
            alone[k] = one.wall - plain.wall;
        }
        for (int o = 0; o < 4; o++) scn_scene_set(scene, kinds[o], 1, &err);
        if (!bad) bad = measure(scene, dir, &outs);
        if (!bad)
            printf("%-14s outputs over the run alone (+ms): timeseries.csv %.1f, events.csv %.1f, "
                   "summary.json %.1f, plots %.1f; all (the defaults) %.4f s (%.0fx real time, "
                   "+%.1f ms; fastest %.4f s, %.0fx)\n",
                   scn_scene_name(scene), 1e3 * alone[0], 1e3 * alone[1], 1e3 * alone[2],
                   1e3 * alone[3], outs.wall, T / outs.wall, 1e3 * (outs.wall - plain.wall),
                   outs.best, T / outs.best);
        if (!bad) bad = measure_cli(scn_scene_name(scene), path, dir, T);
        if (!bad && scn_scene_until(scene) <= 2.0 && strstr(path, "servo-step"))
            bad = bench_sampled_compare(scene, plain.wall, RUNS);
        scn_scene_free(scene);
    }
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
    return bad;
}
