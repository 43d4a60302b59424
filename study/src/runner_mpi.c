/* The sweep on MPI ranks (std_run.h) through the farm (farm.h): rank 0 owns the journal and
 * hands out one row at a time to whichever worker asks, so long and short runs balance.
 * Every rank computes the same design from the file, so a task is just its row index and a
 * result is the row's results.csv line. */
#define _POSIX_C_SOURCE 200809L
#include "farm.h"
#include "journal.h"
#include "runner_internal.h"
#include "study/std_run.h"

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

/* A worker's side: run the row and give its line. */
typedef struct row_worker {
    const std_sweep *sw;
    const std_run_options *opt;
    const double *design; /* NULL when this rank had no memory for it */
    int rank;
} row_worker;

static int run_row_task(void *user, const char *task, int len, char *line, size_t cap)
{
    const row_worker *w = user;
    long idx;
    if (len != (int)sizeof idx || !w->design) return 0; /* the master records the row as not run */
    memcpy(&idx, task, sizeof idx);
    char dir[1200];
    std_run_dir(w->sw, w->opt->out_dir, idx, w->rank, dir, sizeof dir);
    int n = std_run_row(w->sw, w->design, idx, dir, line, cap);
    return n < 0 ? 0 : n;
}

/* The master's side: the next missing row, and the journal. */
typedef struct row_master {
    const std_sweep *sw;
    const std_run_options *opt;
    std_journal *j;
    std_run_report *r;
    long next, handed;
    int io_failed;
    char *err;
    size_t errlen;
} row_master;

static int next_row(void *user, char *task, long *id)
{
    row_master *m = user;
    while (m->next < m->j->rows && m->j->done[m->next]) m->next++;
    if (m->io_failed || m->next >= m->j->rows || (m->opt->stop_after > 0 && m->handed >= m->opt->stop_after))
        return -1;
    *id = m->next++; /* handed out: not handed again (it is marked done when it comes back) */
    m->handed++;
    memcpy(task, id, sizeof *id);
    return (int)sizeof *id;
}

static void take_row(void *user, long id, const char *result, int len)
{
    row_master *m = user;
    if (len <= 0 || len > STD_LINE_MAX || m->io_failed) {
        if (!m->io_failed)
            snprintf(m->err, m->errlen, "row %ld: its rank could not run it (out of memory, or a line over %d bytes)",
                     id, STD_LINE_MAX);
        m->io_failed = 1;
        return;
    }
    char *line = (char *)result; /* the farm's buffer has room for the terminator */
    line[len] = '\0';
    if (strtol(line, NULL, 10) != id || std_journal_append(m->j, id, line)) {
        m->io_failed = 1;
        snprintf(m->err, m->errlen, "%s: cannot append row %ld", m->j->path, id);
        return;
    }
    m->r->ran++;
    if (m->opt->progress) m->opt->progress(m->j->ndone, m->j->rows, m->opt->user);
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
    if (rank != 0) {
        row_worker w = {sw, opt, design, rank};
        std_farm_work(run_row_task, &w, STD_LINE_MAX);
        free(design);
        return 0;
    }
    std_run_report r = {.workers = size - 1};
    double t0 = std_now_s();
    std_journal j;
    memset(&j, 0, sizeof j);
    std_farm f;
    int rc = 0;
    if (std_farm_open(&f, STD_LINE_MAX) || !design) {
        snprintf(err, errlen, "out of memory");
        rc = -1;
    } else if (std_journal_open(sw, opt->out_dir, &j, err, errlen))
        rc = -1;
    r.rows = j.rows;
    r.resumed = j.ndone;
    row_master m = {.sw = sw, .opt = opt, .j = &j, .r = &r, .err = err, .errlen = errlen};
    std_farm_batch rows = {next_row, take_row, &m};
    if (rc == 0) std_farm_run(&f, &rows);
    r.messages = f.handed;
    r.master_s = f.master_s;
    std_farm_close(&f); /* also when the set-up failed: the workers wait for an answer */
    free(design);
    if (rc == 0) {
        if (m.io_failed) rc = -1;
        else if (std_journal_results(sw, &j, &r.failed, err, errlen)) rc = -1;
        else if (j.ndone < j.rows) rc = 1;
    }
    std_journal_close(&j);
    r.wall_s = std_now_s() - t0;
    if (rep) *rep = r;
    return rc;
}
