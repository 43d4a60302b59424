/* study_bench_sweep: runs per second of `scansim sweep` on 1 and 2 threads and on MPI with 1
 * and 2 worker ranks (mpirun -np 2, 3: rank 0 is the master), the parallel efficiency, and
 * the master's per-task overhead from a sweep of 1 ms runs; from them an estimate of the
 * efficiency at 100 and 1000 ranks (the model of docs/sweeps.md). Figures on a shared
 * machine move with its load: each configuration is run 3 times and the best is kept. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Run cmd; parse "N rows ... in T s" and the master's "U us per task". Returns 0 or -1. */
static int sweep(const char *cmd, long *rows, double *wall, double *us_task)
{
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    char line[2048];
    int got = 0;
    *us_task = NAN;
    while (fgets(line, sizeof line, p)) {
        const char *r = strstr(line, ": ");
        const char *in = strstr(line, " in ");
        if (strstr(line, " rows (") && in && r) {
            *rows = strtol(strstr(line, "yaml: ") + 6, NULL, 10);
            *wall = strtod(in + 4, NULL);
            got = 1;
        }
        const char *u = strstr(line, " s handling them (");
        if (u) *us_task = strtod(u + 18, NULL);
    }
    return pclose(p) == 0 && got ? 0 : -1;
}

static int best_of_3(const char *fmt, const char *out, long *rows, double *wall, double *us)
{
    char cmd[4096];
    *wall = HUGE_VAL;
    for (int k = 0; k < 3; k++) {
        double w, u;
        snprintf(cmd, sizeof cmd, fmt, out, k);
        if (sweep(cmd, rows, &w, &u)) {
            fprintf(stderr, "study_bench_sweep: failed: %s\n", cmd);
            return -1;
        }
        if (w < *wall) *wall = w, *us = u;
    }
    return 0;
}

int main(void)
{
    const char *cli = SCANSIM_CLI, *src = SCANSIM_SOURCE_DIR, *mpi = SCANSIM_MPIEXEC;
    const char *out = SCANSIM_BINARY_DIR "/bench-study"; /* the sweeps' output folders */
    const char *mpiopt = "--allow-run-as-root --oversubscribe";
    char fmt[3000];
    long rows = 0;
    double w1, w2, wm1 = NAN, wm2 = NAN, u, us_over = NAN, wall_over = NAN;
    snprintf(fmt, sizeof fmt, "rm -rf %%1$s/t1-%%2$d; %s sweep %s/bench/study_sweep.yaml --out %%1$s/t1-%%2$d -j 1", cli, src);
    if (best_of_3(fmt, out, &rows, &w1, &u)) return 1;
    snprintf(fmt, sizeof fmt, "rm -rf %%1$s/t2-%%2$d; %s sweep %s/bench/study_sweep.yaml --out %%1$s/t2-%%2$d -j 2", cli, src);
    if (best_of_3(fmt, out, &rows, &w2, &u)) return 1;
    int have_mpi = mpi[0] != '\0';
    if (have_mpi) {
        snprintf(fmt, sizeof fmt, "rm -rf %%1$s/m1-%%2$d; %s %s -np 2 %s sweep %s/bench/study_sweep.yaml --out %%1$s/m1-%%2$d", mpi, mpiopt, cli, src);
        if (best_of_3(fmt, out, &rows, &wm1, &u)) return 1;
        snprintf(fmt, sizeof fmt, "rm -rf %%1$s/m2-%%2$d; %s %s -np 3 %s sweep %s/bench/study_sweep.yaml --out %%1$s/m2-%%2$d", mpi, mpiopt, cli, src);
        if (best_of_3(fmt, out, &rows, &wm2, &u)) return 1;
        long orows;
        snprintf(fmt, sizeof fmt, "rm -rf %%1$s/o-%%2$d; %s %s -np 3 %s sweep %s/bench/study_overhead.yaml --out %%1$s/o-%%2$d", mpi, mpiopt, cli, src);
        if (best_of_3(fmt, out, &orows, &wall_over, &us_over)) return 1;
        wall_over /= (double)orows;
    }
    double T = w1 / (double)rows; /* one run, one core */
    printf("sweep of %ld runs of servo-step (0.6 s simulated each), best of 3:\n", rows);
    printf("  threads -j 1: %.3f s, %.2f runs/s (one run %.2f ms)\n", w1, rows / w1, 1e3 * T);
    printf("  threads -j 2: %.3f s, %.2f runs/s, efficiency %.2f\n", w2, rows / w2, w1 / (2 * w2));
    if (have_mpi) {
        printf("  mpirun -np 2 (1 worker):  %.3f s, %.2f runs/s, efficiency %.2f per worker\n", wm1, rows / wm1, w1 / wm1);
        printf("  mpirun -np 3 (2 workers): %.3f s, %.2f runs/s, efficiency %.2f per worker\n", wm2, rows / wm2, w1 / (2 * wm2));
        printf("master per-task overhead (400 runs of 1 ms under mpirun -np 3): %.1f us handling a task "
               "(receive, journal row, send), %.0f us of wall per task\n", us_over, 1e6 * wall_over);
        /* docs/sweeps.md, "Scaling": the master serves one task in t_m; P-1 workers ask for
         * one every T + l, so it is busy rho = (P-1) t_m / (T + l); a worker waits
         * l = t_m + 25 us (half the 50 us poll nap) + the queue, rho t_m / (2 (1 - rho))
         * (M/D/1). Past rho = 1 the master is the bottleneck: E = T / ((P-1) t_m). The end of a
         * sweep of N runs leaves workers idle for about half a run each: N / (N + (P-1)/2). */
        double tm = 1e-6 * us_over;
        double runs[2] = {T, 0.15};
        const char *what[2] = {"these runs", "maneuver-hold runs (~0.15 s)"};
        for (int k = 0; k < 2; k++)
            for (int P = 100; P <= 1000; P *= 10) {
                double Tk = runs[k], l = tm + 25e-6, rho = 0;
                for (int it = 0; it < 50; it++) { /* fixed point of rho(l), l(rho) */
                    rho = (P - 1.0) * tm / (Tk + l);
                    if (rho >= 1) break;
                    l = tm + 25e-6 + rho * tm / (2 * (1 - rho));
                }
                double E = rho >= 1 ? Tk / ((P - 1.0) * tm) : Tk / (Tk + l);
                E *= (P - 1.0) / P;
                double N = 100.0 * P, tail = N / (N + 0.5 * (P - 1.0));
                printf("  estimate at %4d ranks, %s: master busy %.0f %%, efficiency %.3f "
                       "(%.3f with the tail of a sweep of %.0f runs)\n",
                       P, what[k], 100 * fmin(rho, 1.0), E, E * tail, N);
            }
    } else
        printf("  (built without MPI: no mpirun figures)\n");
    return 0;
}
