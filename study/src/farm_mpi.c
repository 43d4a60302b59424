/* Dynamic work distribution over MPI ranks (farm.h). The master polls with MPI_Iprobe and
 * sleeps 50 us between polls instead of blocking in MPI_Recv: OpenMPI's blocking receive
 * spins and would take a core from a worker on a machine with as many ranks as cores. The
 * tasks and results travel as bytes (MPI_BYTE): the ranks run the same build, so a double
 * arrives bit for bit, which is what keeps the results independent of who ran what. */
#define _POSIX_C_SOURCE 200809L
#include "farm.h"
#include "runner_internal.h"

#include <mpi.h>
#include <stdlib.h>
#include <time.h>

enum { TAG_RESULT = 1, TAG_WORK = 2, TAG_STOP = 3 };

static void nap(void)
{
    struct timespec ts = {0, 50000};
    nanosleep(&ts, NULL);
}

int std_farm_open(std_farm *f, size_t result_cap)
{
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    *f = (std_farm){.workers = size - 1, .result_cap = result_cap};
    f->waiting = calloc((size_t)size, sizeof *f->waiting);
    f->held = malloc((size_t)size * sizeof *f->held);
    f->result = malloc(result_cap + 1);
    if (!f->waiting || !f->held || !f->result) return -1;
    for (int r = 0; r < size; r++) f->held[r] = -1;
    return 0;
}

/* Receive one message from a worker if one is there (else nap); returns its rank or -1.
 * *t_start: when the receive began (the master's time for the task starts there). */
static int receive(std_farm *f, int *len, double *t_start)
{
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
        nap();
        return -1;
    }
    *t_start = std_now_s();
    MPI_Recv(f->result, (int)f->result_cap, MPI_BYTE, st.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &st);
    MPI_Get_count(&st, MPI_BYTE, len);
    return st.MPI_SOURCE;
}

int std_farm_run(std_farm *f, const std_farm_batch *b)
{
    if (!f->waiting || !f->held || !f->result) return -1;
    int more = 1;
    char task[STD_FARM_TASK_MAX];
    for (;;) {
        double ta = std_now_s();
        while (more && f->nwaiting > 0) {
            long id = 0;
            int n = b->next(b->user, task, &id);
            if (n < 0) {
                more = 0;
                break;
            }
            int r = f->waiting[--f->nwaiting];
            f->held[r] = id;
            MPI_Send(task, n, MPI_BYTE, r, TAG_WORK, MPI_COMM_WORLD);
            f->busy++;
            f->handed++;
        }
        f->master_s += std_now_s() - ta;
        if (!more && f->busy == 0) return 0;
        int len = 0, r = receive(f, &len, &ta);
        if (r < 0) continue;
        if (f->held[r] >= 0) { /* a result; an empty message from an idle rank is its first request */
            b->take(b->user, f->held[r], f->result, len);
            f->held[r] = -1;
            f->busy--;
        }
        f->waiting[f->nwaiting++] = r;
        f->master_s += std_now_s() - ta;
    }
}

void std_farm_close(std_farm *f)
{
    while (f->stopped < f->workers) {
        if (f->waiting && f->nwaiting > 0) {
            MPI_Send(NULL, 0, MPI_BYTE, f->waiting[--f->nwaiting], TAG_STOP, MPI_COMM_WORLD);
            f->stopped++;
            continue;
        }
        /* a worker whose first request has not come in yet (or, without memory for the
         * lists, any worker): answer its request with stop */
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            nap();
            continue;
        }
        MPI_Recv(f->result, f->result ? (int)f->result_cap : 0, MPI_BYTE, st.MPI_SOURCE, TAG_RESULT,
                 MPI_COMM_WORLD, &st);
        MPI_Send(NULL, 0, MPI_BYTE, st.MPI_SOURCE, TAG_STOP, MPI_COMM_WORLD);
        f->stopped++;
    }
    free(f->waiting);
    free(f->held);
    free(f->result);
    f->waiting = NULL;
    f->held = NULL;
    f->result = NULL;
    f->nwaiting = 0;
}

int std_farm_work(std_farm_task_fn fn, void *user, size_t result_cap)
{
    char task[STD_FARM_TASK_MAX];
    char *result = malloc(result_cap);
    int rc = result ? 0 : -1, len = 0; /* an empty message is the first request */
    for (;;) {
        MPI_Send(result, len, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        MPI_Status st;
        MPI_Recv(task, (int)sizeof task, MPI_BYTE, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        if (st.MPI_TAG == TAG_STOP) break;
        int n = 0;
        MPI_Get_count(&st, MPI_BYTE, &n);
        len = result ? fn(user, task, n, result, result_cap) : 0;
        if (len < 0 || (size_t)len > result_cap) len = 0; /* the master records it as not run */
    }
    free(result);
    return rc;
}
