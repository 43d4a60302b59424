/* Dynamic work distribution over MPI ranks (farm_mpi.c), the one mechanism behind the sweep
 * (a task is a row) and the tuning (a task is one judge of one point) under mpirun. Rank 0
 * is the master: it hands one task at a time to whichever worker rank asks, so long and short
 * tasks balance; a worker sends its last task's result with its request for the next. The
 * master works in batches (a sweep is one batch; a tuning one batch per point NLopt asks
 * for); between batches the workers wait for work. Internal to study/; only built with MPI.
 */
#ifndef SCANSIM_STUDY_FARM_H
#define SCANSIM_STUDY_FARM_H

#include <stddef.h>

/* Largest task (bytes): a row index, or a judge index and its point's parameters. */
#define STD_FARM_TASK_MAX 1024

/* The master's side. Zero-initialise, then std_farm_open. */
typedef struct std_farm {
    int workers;        /* worker ranks (size - 1) */
    int *waiting;       /* ranks whose request is not answered yet */
    int nwaiting;
    long *held;         /* held[rank]: the id of the task that rank runs, or -1 */
    int busy;           /* tasks handed out and not back */
    int stopped;        /* workers told to stop */
    char *result;       /* the receive buffer */
    size_t result_cap;
    long handed;        /* tasks handed out so far */
    double master_s;    /* time spent receiving results and handing out tasks (s) */
} std_farm;

/* One batch of tasks, as the master sees it. */
typedef struct std_farm_batch {
    /* Write the next task into task (at most STD_FARM_TASK_MAX bytes), set *id to what the
     * caller wants back with its result, return the length (>= 1), or -1 when this batch has
     * no task left to hand out (now). */
    int (*next)(void *user, char *task, long *id);
    /* The result of task id: len bytes (0 when the worker could not run it for want of
     * memory). */
    void (*take)(void *user, long id, const char *result, int len);
    void *user;
} std_farm_batch;

/* Set up the master for results of at most result_cap bytes. Call on rank 0 only, between
 * MPI_Init and MPI_Finalize, with at least two ranks. Returns 0 or -1 (out of memory: call
 * std_farm_close all the same, it still stops the workers). */
int std_farm_open(std_farm *f, size_t result_cap);

/* Hand out the batch's tasks and take their results; returns when next() gives no more and
 * every task handed out is back. Returns 0 or -1 (not opened). */
int std_farm_run(std_farm *f, const std_farm_batch *b);

/* Tell every worker to stop (after the last batch) and free; safe on a zeroed farm. */
void std_farm_close(std_farm *f);

/* A worker's task: run task (len bytes), write its result (at least 1, at most cap bytes)
 * into result and return its length. */
typedef int (*std_farm_task_fn)(void *user, const char *task, int len, char *result, size_t cap);

/* A worker rank's loop: ask rank 0 for tasks and run them with fn until told to stop.
 * Returns 0, or -1 when it could not allocate its result buffer (it still answers every
 * task, with an empty result, and stops when told). */
int std_farm_work(std_farm_task_fn fn, void *user, size_t result_cap);

#endif
