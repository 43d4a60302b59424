/* The judges of one point on threads (tune_internal.h): each thread takes the next judge of
 * the order when it is free, so the slowest judge starts first and the others fill in. */
#define _POSIX_C_SOURCE 200809L
#include "runner_internal.h"
#include "tune_internal.h"

#include <pthread.h>
#include <stdio.h>

void std_judge_scratch(const std_tune *t, int j, const char *out_dir, char *buf, size_t len)
{
    snprintf(buf, len, "%s/.scratch/%s", out_dir, t->judges[j].name);
}

int std_judge_run_timed(const std_tune *t, int j, const double *x, const char *out_dir,
                        double *fig, char *msg, double *seconds)
{
    char scratch[1300];
    std_judge_scratch(t, j, out_dir, scratch, sizeof scratch);
    double t0 = std_now_s();
    int rc = std_judge_eval(t, &t->judges[j], x, scratch, fig, NULL, NULL, 0, NULL, msg, STD_JUDGE_MSG);
    *seconds = std_now_s() - t0;
    return rc;
}

typedef struct point_queue {
    const std_tune *t;
    std_point_judges *p;
    const char *out_dir;
    int next; /* position in the order */
    pthread_mutex_t lock;
} point_queue;

static void *judge_thread(void *arg)
{
    point_queue *q = arg;
    std_point_judges *p = q->p;
    for (;;) {
        pthread_mutex_lock(&q->lock);
        int k = q->next++;
        pthread_mutex_unlock(&q->lock);
        if (k >= q->t->njudges) break;
        int j = p->order[k]; /* each judge writes only its own slots: no lock needed */
        p->status[j] = std_judge_run_timed(q->t, j, p->x, q->out_dir, p->fig + p->off[j], p->msg[j], &p->seconds[j]);
    }
    return NULL;
}

void std_judges_on_threads(const std_tune *t, std_point_judges *p, const char *out_dir, int jobs)
{
    enum { MAX_THREADS = 64 };
    point_queue q = {.t = t, .p = p, .out_dir = out_dir};
    pthread_mutex_init(&q.lock, NULL);
    int nth = jobs < t->njudges ? jobs : t->njudges;
    pthread_t th[MAX_THREADS];
    int started = 0;
    for (int k = 1; k < nth && k < MAX_THREADS; k++)
        if (pthread_create(&th[started], NULL, judge_thread, &q) == 0) started++;
    judge_thread(&q); /* this thread works too */
    for (int k = 0; k < started; k++) pthread_join(th[k], NULL);
    pthread_mutex_destroy(&q.lock);
}
