/* The sweep on threads (std_run.h): a pool of workers takes the next missing row (dynamic
 * distribution under one mutex), runs it in its own scratch folder and appends the row to the
 * journal under the same mutex. */
#define _POSIX_C_SOURCE 200809L
#include "journal.h"
#include "runner_internal.h"
#include "study/std_run.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

int std_core_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n >= 1 ? (int)n : 1;
}

double std_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void std_run_dir(const std_sweep *sw, const char *out, long index, int worker, char *buf, size_t len)
{
    if (sw->keep_runs) snprintf(buf, len, "%s/runs/%06ld", out, index);
    else snprintf(buf, len, "%s/.scratch/%d", out, worker);
}

int std_run_row(const std_sweep *sw, const double *design, long index, const char *dir,
                char *line, size_t len)
{
    double figs[STD_FIGURES_MAX];
    std_outcome o = {.figures = figs};
    if (sw->nfigures > STD_FIGURES_MAX) return -1; /* the loader refuses more */
    std_run_one(sw, design + index * sw->nparams, index, dir, &o);
    return std_row_format(sw, index, design + index * sw->nparams, &o, line, len);
}

typedef struct pool {
    const std_sweep *sw;
    const std_run_options *opt;
    const double *design;
    std_journal *j;
    pthread_mutex_t lock;
    long next;          /* next row to consider */
    long started, ran;
    int io_failed;
    char err[1300];
} pool;

typedef struct worker_arg {
    pool *p;
    int id;
} worker_arg;

static void *worker(void *argp)
{
    worker_arg *a = argp;
    pool *p = a->p;
    char *line = malloc(STD_LINE_MAX);
    for (;;) {
        pthread_mutex_lock(&p->lock);
        while (p->next < p->j->rows && p->j->done[p->next]) p->next++;
        int stop = !line || p->io_failed || p->next >= p->j->rows ||
                   (p->opt->stop_after > 0 && p->started >= p->opt->stop_after);
        long idx = p->next++;
        if (!stop) p->started++;
        pthread_mutex_unlock(&p->lock);
        if (stop) break;
        char dir[1200];
        std_run_dir(p->sw, p->opt->out_dir, idx, a->id, dir, sizeof dir);
        int n = std_run_row(p->sw, p->design, idx, dir, line, STD_LINE_MAX);
        pthread_mutex_lock(&p->lock);
        if (n < 0 || std_journal_append(p->j, idx, line)) {
            p->io_failed = 1;
            snprintf(p->err, sizeof p->err, "%s: cannot append row %ld", p->j->path, idx);
        } else {
            p->ran++;
            if (p->opt->progress) p->opt->progress(p->j->ndone, p->j->rows, p->opt->user);
        }
        pthread_mutex_unlock(&p->lock);
    }
    free(line);
    return NULL;
}

int std_sweep_run(const std_sweep *sw, const std_run_options *opt, std_run_report *rep,
                  char *err, size_t errlen)
{
    std_run_report r = {0};
    double t0 = std_now_s();
    std_journal j;
    if (std_journal_open(sw, opt->out_dir, &j, err, errlen)) {
        std_journal_close(&j);
        return -1;
    }
    double *design = std_design_make(sw);
    if (!design) {
        snprintf(err, errlen, "out of memory for the design");
        std_journal_close(&j);
        return -1;
    }
    r.rows = j.rows;
    r.resumed = j.ndone;
    int jobs = opt->jobs > 0 ? opt->jobs : std_core_count();
    long missing = j.rows - j.ndone;
    if (jobs > missing) jobs = missing > 0 ? (int)missing : 1;
    r.workers = jobs;
    pool p = {.sw = sw, .opt = opt, .design = design, .j = &j};
    pthread_mutex_init(&p.lock, NULL);
    pthread_t *th = calloc((size_t)jobs, sizeof *th);
    worker_arg *args = calloc((size_t)jobs, sizeof *args);
    int started = 0;
    for (int k = 0; th && args && k < jobs; k++) {
        args[k] = (worker_arg){&p, k};
        if (pthread_create(&th[k], NULL, worker, &args[k]) != 0) break;
        started++;
    }
    if (started == 0 && missing > 0) { /* no thread at all: run on this one */
        worker_arg a = {&p, 0};
        worker(&a);
    }
    for (int k = 0; k < started; k++) pthread_join(th[k], NULL);
    free(th);
    free(args);
    pthread_mutex_destroy(&p.lock);
    free(design);
    r.ran = p.ran;
    int rc = 0;
    if (p.io_failed) {
        snprintf(err, errlen, "%s", p.err);
        rc = -1;
    } else if (std_journal_results(sw, &j, &r.failed, err, errlen))
        rc = -1;
    else if (j.ndone < j.rows)
        rc = 1;
    std_journal_close(&j);
    r.wall_s = std_now_s() - t0;
    if (rep) *rep = r;
    return rc;
}

int std_mpi_launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK") ||
           getenv("MPI_LOCALNRANKS");
}
