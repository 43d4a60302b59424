/* Bond-graph engine benchmark: for each test model, the median cost of one residual
 * evaluation F(t, y, y') (ns, and ns per bond), and the IDA steps and wall time per simulated
 * second at rtol 1e-8, atol 1e-10. Prints a table; not a test.
 * Usage: bg_bench [MODEL.yaml ...] (default: the models in bondgraph/models). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bondgraph/bg.h"
#include "bg_ladder.h" /* tests/bg */
#include "bg_scanner_inputs.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Simulated time per model (s): a few periods of its dynamics. */
static double horizon(const char *name)
{
    if (strstr(name, "rigid_body")) return 20;
    if (strstr(name, "rotating_force")) return 2;
    if (strstr(name, "pendulum")) return 5;
    if (strstr(name, "resistive_loop") || strstr(name, "geared")) return 1;
    if (strstr(name, "dc_motor")) return 0.2;
    return 0.05;
}

static void bench_model(bg_model *m, const char *label, double T);

static void bench(const char *path)
{
    char err[512];
    bg_model *m = bg_model_load(path, err, sizeof err);
    if (!m || bg_model_analyze(m, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        bg_model_destroy(m);
        return;
    }
    const char *base = strrchr(path, '/');
    bench_model(m, base ? base + 1 : path, horizon(path));
    bg_model_destroy(m);
}

static void bench_model(bg_model *m, const char *label, double T)
{
    char err[512];
    bg_summary s;
    bg_model_summary(m, &s);
    int n = s.differential + s.algebraic;
    static double y[4096], yp[4096], res[4096];
    if (n > 4096) return;
    for (int i = 0; i < n; i++) {
        y[i] = 0.1 * (i + 1);
        yp[i] = 0.01 * (i + 1);
    }
    enum { REPS = 21 };
    const int CALLS = s.bonds > 100 ? 2000 : 20000;
    double med[REPS];
    for (int r = 0; r < REPS; r++) {
        double t0 = now();
        for (int k = 0; k < CALLS; k++)
            bg_model_residual(m, 1e-3 * k, y, yp, res);
        med[r] = (now() - t0) / CALLS * 1e9;
    }
    qsort(med, REPS, sizeof med[0], cmp);
    /* the same run with IDA's dense difference-quotient Jacobian and with the grouped one */
    double wall[2];
    long steps[2] = {0, 0};
    int groups[2] = {n, n}, rc = 0;
    long evals[2] = {0, 0};
    wall[0] = wall[1] = INFINITY;
    for (int rep = 0; rep < 6; rep++) { /* alternating, the faster of three each (warm caches) */
        int j = rep % 2;
        bg_sim_options o = {T, T / 100, 1e-8, 1e-10, 0, j ? BG_JAC_COLORED : BG_JAC_DENSE_DQ};
        double t0 = now();
        bg_sim *sim = bg_sim_create(m, &o, err, sizeof err);
        for (int k = 1; sim && k <= 100 && !rc; k++)
            rc = bg_sim_advance(sim, k == 100 ? T : k * T / 100, err, sizeof err);
        wall[j] = fmin(wall[j], now() - t0);
        rc |= !sim;
        steps[j] = bg_sim_steps(sim);
        groups[j] = bg_sim_jacobian_groups(sim);
        evals[j] = bg_sim_residual_evals(sim);
        bg_sim_destroy(sim);
    }
    printf("%-20s %5d %4d %9.1f %9.2f   %8.3g %10.0f %10.3g %6d %10.3g %8.2f %8ld %8ld%s\n", label,
           s.bonds, n, med[REPS / 2], med[REPS / 2] / s.bonds, T, steps[1] / T, wall[0] / T,
           groups[1], wall[1] / T, wall[0] / wall[1], evals[0], evals[1],
           rc ? "  (simulation failed)" : "");
}

static int constant(void *user, double t, bg_dual *out)
{
    (void)t;
    *out = (bg_dual){*(const double *)user, 0};
    return 0;
}

/* A model with C inputs: every callback of names[] a constant, the first (a position demand)
 * 5 deg, the others 0: a 5 deg azimuth step. */
static void bench_with_inputs(const char *file, const char *const *names, int n, double T)
{
    static double values[64];
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s", SCANSIM_SOURCE_DIR, file);
    bg_model *m = bg_model_load(path, err, sizeof err);
    for (int k = 0; m && k < n && k < 64; k++) {
        values[k] = k == 0 ? 5 * 3.14159265358979323846 / 180 : 0;
        bg_model_set_callback(m, names[k], constant, &values[k]);
    }
    if (!m || bg_model_analyze(m, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        bg_model_destroy(m);
        return;
    }
    bench_model(m, file, T);
    bg_model_destroy(m);
}

int main(int argc, char **argv)
{
    static const char *const models[] = {
        "rlc",           "rlc_step",       "dc_motor",      "caps_parallel", "caps_series",
        "geared",        "resistive_loop", "rc_derivative", "pendulum",      "rigid_body",
        "rigid_body_mb", "geared_mb",      "rotating_force"};
    printf("%-20s %5s %4s %9s %9s   %8s %10s %10s %6s %10s %8s %8s %8s\n", "model", "bonds", "n",
           "F ns", "ns/bond", "T sim s", "steps/s", "wall s/s", "groups", "grouped", "speed-up",
           "F DQ", "F grp");
    printf("(wall s/s: IDA's dense difference-quotient Jacobian, n residuals each; grouped: the\n"
           " pattern's column groups, 'groups' residuals each; both with the dense LU. F DQ, F grp:\n"
           " residual evaluations of the whole run, Jacobians included)\n");
    if (argc > 1) {
        for (int i = 1; i < argc; i++)
            bench(argv[i]);
        return 0;
    }
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bondgraph/models/%s.yaml", SCANSIM_SOURCE_DIR, models[i]);
        bench(path);
    }
    for (int n = 10; n <= 100; n *= 10) {
        bg_model *m = bgt_ladder(n);
        char label[32];
        snprintf(label, sizeof label, "rlc_ladder_%d (API)", n);
        if (m) bench_model(m, label, 0.05);
        bg_model_destroy(m);
    }
    /* the servo axis and the whole scanner, a 5 deg azimuth step for 0.5 s */
    static const char *const servo_inputs[] = {"theta_d", "rate_d", "g"};
    bench_with_inputs("servo_axis.yaml", servo_inputs, 3, 0.5);
    const char *scanner_inputs[BGT_SCANNER_NINPUTS + 1];
    scanner_inputs[0] = "az_theta_d";
    int n = 1;
    for (size_t k = 0; k < BGT_SCANNER_NINPUTS; k++)
        if (strcmp(bgt_scanner_inputs[k], "az_theta_d")) scanner_inputs[n++] = bgt_scanner_inputs[k];
    bench_with_inputs("scanner.yaml", scanner_inputs, n, 0.5);
    return 0;
}
