/* scansim sweep SWEEP.yaml [--out DIR] [-j N]
 * Runs every row of a sweep's design (docs/sweeps.md) on N threads, or on MPI ranks when
 * started by mpirun, and writes DIR/results.csv (one row per run, sorted by index) and the
 * plots the file asks for. Started again on the same DIR it resumes. */
#define _POSIX_C_SOURCE 200809L
#include "commands.h"
#include "study_args.h"
#include "study/std_plots.h"
#include "study/std_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim sweep SWEEP.yaml [--out DIR] [-j N]\n"
                "  runs the sweep's design and writes DIR/results.csv (index, parameters, status,\n"
                "  message, figures; sorted by index) and its plots. DIR defaults to out/<sweep>.\n"
                "  -j N: threads (default: the number of cores). Under mpirun every rank runs one\n"
                "  row at a time and rank 0 hands them out. Run again with the same DIR to resume.\n");
}

typedef struct progress_ctx {
    int tty;
} progress_ctx;

static void progress(long done, long total, void *user)
{
    const progress_ctx *c = user;
    if (c->tty) fprintf(stderr, "\rscansim sweep: %ld / %ld rows", done, total);
}

int cmd_sweep(int argc, char **argv)
{
    const char *file = NULL, *out = NULL;
    int jobs = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "-j") && i + 1 < argc) {
            if (study_parse_jobs("scansim sweep", argv[++i], 4096, &jobs)) return 2;
        } else if (argv[i][0] != '-' && !file) file = argv[i];
        else {
            fprintf(stderr, "scansim sweep: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (!file) {
        usage(stderr);
        return 2;
    }
    int mpi, rank, size, rc0 = study_start_mpi("scansim sweep", &mpi, &rank, &size);
    if (rc0) return rc0;
    char err[2048];
    std_sweep *sw = std_sweep_load(file, err, sizeof err);
    if (!sw) {
        if (rank == 0) fprintf(stderr, "scansim sweep: %s\n", err);
        std_mpi_stop();
        return 2;
    }
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", out ? out : "");
    if (!out) snprintf(dir, sizeof dir, "out/%s", sw->name);
    progress_ctx pc = {rank == 0 && isatty(STDERR_FILENO)};
    std_run_options opt = {.out_dir = dir, .jobs = jobs, .progress = progress, .user = &pc};
    std_run_report rep;
    int rc = mpi ? std_sweep_run_mpi(sw, &opt, &rep, err, sizeof err) : std_sweep_run(sw, &opt, &rep, err, sizeof err);
    if (pc.tty) fputc('\n', stderr);
    int code = 0;
    if (rank == 0) {
        if (rc < 0) {
            fprintf(stderr, "scansim sweep: %s\n", err);
            code = 1;
        } else {
            printf("scansim sweep: %s: %ld rows (%ld resumed, %ld run now, %ld failed) on %d %s in %.3f s -> %s/results.csv\n",
                   file, rep.rows, rep.resumed, rep.ran, rep.failed, rep.workers,
                   mpi && size > 1 ? "worker ranks" : "threads", rep.wall_s, dir);
            if (mpi && size > 1)
                printf("scansim sweep: master: %ld tasks, %.3g s handling them (%.3g us per task)\n",
                       rep.messages, rep.master_s, rep.messages ? 1e6 * rep.master_s / rep.messages : 0.0);
            int n = std_sweep_plots(sw, dir, err, sizeof err);
            if (n < 0) {
                fprintf(stderr, "scansim sweep: plots: %s\n", err);
                code = 1;
            }
        }
    }
    std_sweep_free(sw);
    std_mpi_stop();
    return code;
}
