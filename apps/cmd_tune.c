/* scansim tune TUNE.yaml [--out DIR] [-j N] [--no-plots]
 * Tunes the file's parameters against its judges with NLopt (docs/sweeps.md, "Tuning"), the
 * judges of each point on N threads, or on MPI ranks when started by mpirun, and
 * writes DIR/results.csv (every evaluation), DIR/best.yaml, DIR/convergence.png and the
 * before/after step and Bode plots; prints the parameters and the constrained figures before
 * and after. */
#define _POSIX_C_SOURCE 200809L
#include "commands.h"
#include "study_args.h"
#include "study/std_run.h"
#include "study/std_tune.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim tune TUNE.yaml [--out DIR] [-j N] [--no-plots] [--quiet]\n"
                "  tunes the parameters against the judges (NLopt: a global method, then a local\n"
                "  derivative-free one); writes DIR/results.csv (every evaluation), best.yaml (the\n"
                "  scene with the tuned values), convergence.png, step_*.png, bode_*.png.\n"
                "  DIR defaults to out/<tune>; -j N threads for the judges (default: the cores).\n"
                "  Under mpirun rank 0 runs NLopt and hands each point's judges to the other ranks;\n"
                "  the files are the same whatever ran them.\n");
}

int cmd_tune(int argc, char **argv)
{
    const char *file = NULL, *out = NULL;
    std_tune_options opt = {.plots = 1};
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--no-plots")) opt.plots = 0;
        else if (!strcmp(argv[i], "--quiet")) opt.quiet = 1;
        else if (!strcmp(argv[i], "-j") && i + 1 < argc) {
            if (study_parse_jobs("scansim tune", argv[++i], 64, &opt.jobs)) return 2;
        } else if (argv[i][0] != '-' && !file) file = argv[i];
        else {
            fprintf(stderr, "scansim tune: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (!file) {
        usage(stderr);
        return 2;
    }
    int mpi, rank, size, rc0 = study_start_mpi("scansim tune", &mpi, &rank, &size);
    if (rc0) return rc0;
    char err[2048], dir[1024];
    std_tune *t = std_tune_load(file, err, sizeof err); /* every rank loads it: a task is a judge's index */
    if (!t) {
        if (rank == 0) fprintf(stderr, "scansim tune: %s\n", err);
        std_mpi_stop();
        return 2;
    }
    if (out) snprintf(dir, sizeof dir, "%s", out);
    else snprintf(dir, sizeof dir, "out/%s", t->name);
    opt.out_dir = dir;
    std_tune_result r;
    int rc = mpi ? std_tune_run_mpi(t, &opt, &r, err, sizeof err) : std_tune_run(t, &opt, &r, err, sizeof err);
    if (rank != 0 || rc < 0) { /* a worker rank has nothing to report */
        if (rc < 0) fprintf(stderr, "scansim tune: %s\n", err);
        std_tune_result_free(&r);
        std_tune_free(t);
        std_mpi_stop();
        return rc < 0 ? 1 : 0;
    }
    printf("scansim tune: %s: %ld evaluations (%ld %s, then %s) on %d %s in %.2f s; cost %.6g -> %.6g%s\n", file,
           r.evaluations, r.global_evaluations, t->global, t->local, r.workers,
           mpi && size > 1 ? "worker ranks" : "threads", r.wall_s, r.cost_start, r.cost_best,
           r.feasible ? "" : " (NO POINT MEETS EVERY CONSTRAINT)");
    if (mpi && size > 1)
        printf("scansim tune: master: %ld judges handed out, %.3g s handling them (%.3g us per judge)\n", r.tasks,
               r.master_s, r.tasks ? 1e6 * r.master_s / r.tasks : 0.0);
    printf("%-28s %14s %14s\n", "parameter", "start", "tuned");
    for (int i = 0; i < t->nparams; i++)
        printf("%-28s %14.6g %14.6g\n", t->params[i].name, t->params[i].base, r.x_best[i]);
    int off[256];
    if (t->njudges <= 256) {
        std_tune_figure_offsets(t, off);
        printf("%-34s %8s %12s %12s\n", "constraint", "bound", "start", "tuned");
        for (int c = 0; c < t->nconstraints; c++) {
            const std_figref *k = &t->constraints[c];
            int f = off[k->judge] + k->figure;
            double v = r.fig_best[f];
            int ok = k->upper ? v <= k->bound : v >= k->bound;
            printf("%-34s %s %6.4g %12.5g %12.5g  %s\n", k->text, k->upper ? "<=" : ">=", k->bound, r.fig_start[f], v,
                   ok ? "met" : "NOT MET");
        }
        for (int c = 0; c < t->ncost; c++) {
            int f = off[t->cost[c].judge] + t->cost[c].figure;
            printf("cost term %-24s x %-6g %12.5g %12.5g\n", t->cost[c].text, t->cost[c].weight, r.fig_start[f],
                   r.fig_best[f]);
        }
    }
    printf("scansim tune: -> %s/results.csv, %s/best.yaml%s\n", dir, dir, opt.plots ? ", plots" : "");
    std_tune_result_free(&r);
    std_tune_free(t);
    std_mpi_stop();
    return rc == 0 ? 0 : 1;
}
