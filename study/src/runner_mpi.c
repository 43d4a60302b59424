/* The sweep on MPI ranks (std_run.h). Rank 0 is the master: it owns the journal and hands
 * out one row at a time to whichever worker reports (its previous row's line travels with the
 * request), so long and short runs balance. Every rank computes the same design from the
 * file, so a task is just its row index. The master polls with MPI_Iprobe and sleeps 50 us
 * between polls instead of blocking in MPI_Recv: OpenMPI's blocking receive spins and would
 * take a core from a worker on a machine with as many ranks as cores. */
#define _POSIX_C_SOURCE 200809L
#include "journal.h"
#include "runner_internal.h"
#include "study/std_run.h"

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { TAG_RESULT = 1, TAG_WORK = 2, TAG_STOP = 3 };

int std_mpi_available(void) { return 1; }

int std_mpi_start(int *rank, int *size)
{
    int flag = 0;
    MPI_Initialized(&flag);
    if (!flag) {
        int provided;
        if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return -1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
}

void std_mpi_stop(void)
{
    int init = 0, fin = 0;
    MPI_Initialized(&init);
    MPI_Finalized(&fin);
    if (init && !fin) MPI_Finalize();
}

static void nap(void)
{
    struct timespec ts = {0, 50000};
    nanosleep(&ts, NULL);
}

static int worker_loop(const std_sweep *sw, const std_run_options *opt, const double *design, int rank)
{
    char *line = malloc(STD_LINE_MAX);
    if (!line) return -1;
    int len = 0; /* an empty result is the first request */
    for (;;) {
        MPI_Send(line, len, MPI_CHAR, 0, TAG_RESULT, MPI_COMM_WORLD);
        long idx;
        MPI_Status st;
        MPI_Recv(&idx, 1, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        if (st.MPI_TAG == TAG_STOP) break;
        char dir[1200];
        std_run_dir(sw, opt->out_dir, idx, rank, dir, sizeof dir);
        len = std_run_row(sw, design, idx, dir, line, STD_LINE_MAX);
        if (len < 0) len = snprintf(line, STD_LINE_MAX, "%ld,overlong\n", idx); /* journal rejects it */
    }
    free(line);
    return 0;
}

int std_sweep_run_mpi(const std_sweep *sw, const std_run_options *opt, std_run_report *rep,
                      char *err, size_t errlen)
{
    int rank, size;
    if (std_mpi_start(&rank, &size)) {
        snprintf(err, errlen, "MPI_Init failed");
        return -1;
    }
    if (size == 1) return std_sweep_run(sw, &(std_run_options){.out_dir = opt->out_dir, .jobs = 1,
                                                                .stop_after = opt->stop_after,
                                                                .progress = opt->progress, .user = opt->user},
                                        rep, err, errlen);
    double *design = std_design_make(sw);
    std_journal j;
    memset(&j, 0, sizeof j);
    int ok = design != NULL;
    if (rank == 0 && ok && std_journal_open(sw, opt->out_dir, &j, err, errlen)) ok = 0;
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!ok) {
        if (rank == 0 && !design) snprintf(err, errlen, "out of memory for the design");
        std_journal_close(&j);
        free(design);
        return rank == 0 ? -1 : 0;
    }
    if (rank != 0) {
        worker_loop(sw, opt, design, rank);
        free(design);
        return 0;
    }
    std_run_report r = {.rows = j.rows, .resumed = j.ndone, .workers = size - 1};
    double t0 = std_now_s();
    char *line = malloc(STD_LINE_MAX + 1);
    long next = 0, handed = 0;
    int active = size - 1, io_failed = 0;
    while (active > 0 && line) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            nap();
            continue;
        }
        double ta = std_now_s();
        int n;
        MPI_Recv(line, STD_LINE_MAX, MPI_CHAR, st.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &st);
        MPI_Get_count(&st, MPI_CHAR, &n);
        if (n > 0) {
            line[n] = '\0';
            long idx = strtol(line, NULL, 10);
            if (idx < 0 || idx >= j.rows || std_journal_append(&j, idx, line)) {
                io_failed = 1;
                snprintf(err, errlen, "%s: cannot append row %ld", j.path, idx);
            } else {
                r.ran++;
                if (opt->progress) opt->progress(j.ndone, j.rows, opt->user);
            }
        }
        while (next < j.rows && j.done[next]) next++;
        int stop = io_failed || next >= j.rows || (opt->stop_after > 0 && handed >= opt->stop_after);
        if (stop) {
            MPI_Send(&next, 1, MPI_LONG, st.MPI_SOURCE, TAG_STOP, MPI_COMM_WORLD);
            active--;
        } else {
            MPI_Send(&next, 1, MPI_LONG, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
            next++; /* handed out: not handed again (it is marked done when it comes back) */
            handed++;
        }
        r.master_s += std_now_s() - ta;
    }
    r.messages = handed;
    free(line);
    free(design);
    int rc = 0;
    if (io_failed) rc = -1;
    else if (std_journal_results(sw, &j, &r.failed, err, errlen)) rc = -1;
    else if (j.ndone < j.rows) rc = 1;
    std_journal_close(&j);
    r.wall_s = std_now_s() - t0;
    if (rep) *rep = r;
    return rc;
}
