/* Running a sweep (library scansim_study, std_ prefix; docs/sweeps.md).
 *
 * Every row of the design is one run of the base scene with the row's parameter values set by
 * their dotted keys. A run that fails (a value the scene's checks refuse, a solver failure) is
 * a row with its status and message; it does not stop the sweep. Rows are appended to
 * DIR/journal.csv as they complete, each line written whole and flushed; DIR/results.csv is
 * the journal's rows sorted by index, written at the end (and again by every later start).
 * Starting again on the same DIR resumes: the journal's complete rows are kept (a half-written
 * last line is cut off) and only the missing rows are run. The rows do not depend on the
 * number of threads or ranks, or on which ran what.
 */
#ifndef SCANSIM_STUDY_STD_RUN_H
#define SCANSIM_STUDY_STD_RUN_H

#include "study/std_sweep.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* What one run gives. */
typedef struct std_outcome {
    int status;          /* 0 ok, else the scn_status of what failed */
    char message[400];   /* why it failed ("" when ok) */
    double *figures;     /* nfigures values (NaN where not computed); owned by the caller */
} std_outcome;

/* Run row `index` with parameter values x[nparams]; the results writer works in dir (only
 * summary.json unless the sweep keeps its runs). Fills out (out->figures must hold nfigures
 * values). Returns out->status. Thread-safe: runs share nothing. */
int std_run_one(const std_sweep *sw, const double *x, long index, const char *dir,
                std_outcome *out);

/* Format one results.csv line (with '\n') into buf; returns its length or -1 if too long. */
int std_row_format(const std_sweep *sw, long index, const double *x, const std_outcome *o,
                   char *buf, size_t len);

/* The results.csv header line (with '\n') into buf; returns its length or -1. */
int std_header_format(const std_sweep *sw, char *buf, size_t len);

/* Options of std_sweep_run; zero-initialise, then set what you need. */
typedef struct std_run_options {
    const char *out_dir;  /* DIR (not NULL) */
    int jobs;             /* threads; <= 0: the number of online cores */
    long stop_after;      /* > 0: take no new run after this many were started (tests) */
    /* Called after every completed row on the thread that wrote it (may be NULL). */
    void (*progress)(long done, long total, void *user);
    void *user;
} std_run_options;

/* What a sweep did. */
typedef struct std_run_report {
    long rows;            /* rows of the design */
    long resumed;         /* rows found complete in the journal */
    long ran;             /* rows run now */
    long failed;          /* rows of results.csv with a status other than ok */
    int workers;          /* threads, or worker ranks under MPI */
    double wall_s;        /* wall time of this start (s) */
    double master_s;      /* MPI: the master's time spent handling results and sending work */
    long messages;        /* MPI: tasks handed out */
} std_run_report;

/* Run the sweep on threads. Returns 0 when every row is in results.csv (failed runs
 * included), 1 when stopped by stop_after before that, < 0 with err filled on an I/O error or
 * when DIR holds another sweep's journal. report may be NULL. */
int std_sweep_run(const std_sweep *sw, const std_run_options *opt, std_run_report *report,
                  char *err, size_t errlen);

/* Nonzero when the process was started by mpirun/mpiexec (or a PMI launcher). */
int std_mpi_launched(void);

/* Nonzero when scansim_study was built with MPI. */
int std_mpi_available(void);

/* Run the sweep on MPI ranks: rank 0 hands out rows one at a time to whichever rank asks
 * (dynamic distribution) and writes the journal and results.csv; opt->jobs is ignored (one
 * run per rank). Call between MPI_Init and MPI_Finalize on every rank. On one rank it runs
 * serially. Returns as std_sweep_run on rank 0 (report filled there), 0 on the other ranks;
 * -1 with err filled when built without MPI. */
int std_sweep_run_mpi(const std_sweep *sw, const std_run_options *opt, std_run_report *report,
                      char *err, size_t errlen);

/* Initialise MPI (MPI_Init_thread, funneled) unless it already is, and give this process's
 * rank and the number of ranks (0 and 1 when built without MPI). Returns 0 or -1. */
int std_mpi_start(int *rank, int *size);

/* Finalise MPI if it is initialised and not yet finalised; safe to call always. */
void std_mpi_stop(void);

/* Number of online cores (>= 1). */
int std_core_count(void);

#ifdef __cplusplus
}
#endif
#endif
