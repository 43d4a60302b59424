/* The tuning on MPI ranks (std_tune.h, std_tune_run_mpi) through the sweep's farm (farm.h):
 * rank 0 drives NLopt exactly as on threads, and for each point NLopt asks for, the farm
 * hands its judges, slowest first, one at a time to whichever worker rank is free. Every
 * rank loads the same tune file, so a task is a judge's index and the point's parameters, and
 * a result is the judge's status, its time, its figures and its message. */
#define _POSIX_C_SOURCE 200809L
#include "farm.h"
#include "study/std_run.h"
#include "tune_internal.h"

#include <stdio.h>
#include <string.h>

#define RESULT_MAX 2048

/* a task (a judge index and at most 64 parameters, std_tune_run_on's limit) fits the farm's
 * task, and a result (status, time, figures, message) this file's */
_Static_assert(sizeof(int) + 64 * sizeof(double) <= STD_FARM_TASK_MAX, "a tune task must fit a farm task");
_Static_assert(sizeof(int) + sizeof(double) * (1 + STD_JUDGE_FIGURES_MAX) + STD_JUDGE_MSG <= RESULT_MAX,
               "a judge's result must fit RESULT_MAX");

/* A worker's side: run one judge at the point it was sent. */
typedef struct judge_worker {
    const std_tune *t;
    const char *out_dir;
} judge_worker;

static int run_judge_task(void *user, const char *task, int len, char *result, size_t cap)
{
    const judge_worker *w = user;
    const std_tune *t = w->t;
    int j;
    double x[64], fig[STD_JUDGE_FIGURES_MAX], seconds = 0;
    char msg[STD_JUDGE_MSG];
    const char *names[STD_JUDGE_FIGURES_MAX];
    if (len != (int)(sizeof j + (size_t)t->nparams * sizeof *x)) return 0;
    memcpy(&j, task, sizeof j);
    memcpy(x, task + sizeof j, (size_t)t->nparams * sizeof *x);
    if (j < 0 || j >= t->njudges) return 0;
    int nf = std_judge_figure_names(&t->judges[j], names);
    int status = std_judge_run_timed(t, j, x, w->out_dir, fig, msg, &seconds);
    size_t nmsg = strlen(msg) + 1, n = sizeof status + sizeof seconds + (size_t)nf * sizeof *fig + nmsg;
    if (n > cap) return 0;
    char *p = result;
    memcpy(p, &status, sizeof status);
    p += sizeof status;
    memcpy(p, &seconds, sizeof seconds);
    p += sizeof seconds;
    memcpy(p, fig, (size_t)nf * sizeof *fig);
    p += (size_t)nf * sizeof *fig;
    memcpy(p, msg, nmsg);
    return (int)n;
}

/* The master's side: one batch per point. */
typedef struct judge_master {
    const std_tune *t;
    std_farm *farm;
    std_point_judges *p; /* the point being evaluated */
    int next;            /* position in p->order */
} judge_master;

static int next_judge(void *user, char *task, long *id)
{
    judge_master *m = user;
    if (m->next >= m->t->njudges) return -1;
    int j = m->p->order[m->next++];
    *id = j;
    memcpy(task, &j, sizeof j);
    memcpy(task + sizeof j, m->p->x, (size_t)m->t->nparams * sizeof *m->p->x);
    return (int)(sizeof j + (size_t)m->t->nparams * sizeof *m->p->x);
}

static void take_judge(void *user, long id, const char *result, int len)
{
    judge_master *m = user;
    std_point_judges *p = m->p;
    int j = (int)id, status;
    const char *names[STD_JUDGE_FIGURES_MAX];
    size_t nf = (size_t)std_judge_figure_names(&m->t->judges[j], names), head = sizeof status + sizeof(double);
    if (len <= 0 || (size_t)len <= head + nf * sizeof(double)) {
        p->status[j] = SCN_ERR_NOMEM;
        snprintf(p->msg[j], STD_JUDGE_MSG, "its rank could not run it (out of memory, or a task it could not read)");
        return;
    }
    memcpy(&status, result, sizeof status);
    memcpy(&p->seconds[j], result + sizeof status, sizeof(double));
    memcpy(p->fig + p->off[j], result + head, nf * sizeof(double));
    const char *msg = result + head + nf * sizeof(double);
    snprintf(p->msg[j], STD_JUDGE_MSG, "%.*s", (int)((size_t)len - head - nf * sizeof(double)), msg);
    p->status[j] = status;
}

static void run_on_ranks(void *user, const std_tune *t, std_point_judges *p)
{
    judge_master *m = user;
    m->p = p;
    m->next = 0;
    std_farm_batch b = {next_judge, take_judge, m};
    std_farm_run(m->farm, &b); /* fails only when the farm has no memory: the judges stay "not run" */
    (void)t;
}

int std_tune_run_mpi(const std_tune *t, const std_tune_options *opt, std_tune_result *res, char *err, size_t errlen)
{
    int rank, size;
    memset(res, 0, sizeof *res);
    if (std_mpi_start(&rank, &size)) {
        snprintf(err, errlen, "MPI_Init failed");
        return -1;
    }
    if (size == 1) {
        std_tune_options one = *opt;
        one.jobs = 1;
        return std_tune_run(t, &one, res, err, errlen);
    }
    if (rank != 0) {
        judge_worker w = {t, opt->out_dir};
        std_farm_work(run_judge_task, &w, RESULT_MAX);
        return 0;
    }
    std_farm f;
    int rc;
    if (std_farm_open(&f, RESULT_MAX)) {
        snprintf(err, errlen, "out of memory");
        rc = -1;
    } else {
        judge_master m = {.t = t, .farm = &f};
        std_judge_runner jr = {run_on_ranks, &m, size - 1 < t->njudges ? size - 1 : t->njudges};
        rc = std_tune_run_on(t, opt, &jr, res, err, errlen);
        res->tasks = f.handed;
        res->master_s = f.master_s;
    }
    std_farm_close(&f); /* the workers wait for an answer whatever happened */
    return rc;
}
