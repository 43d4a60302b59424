/* Pieces the thread and MPI runners share (runner.c). Internal to study/. */
#ifndef SCANSIM_STUDY_RUNNER_INTERNAL_H
#define SCANSIM_STUDY_RUNNER_INTERNAL_H

#include "study/std_sweep.h"

#include <stddef.h>

/* Longest results.csv line a run may give. */
#define STD_LINE_MAX 65536

/* Monotonic wall clock (s). */
double std_now_s(void);

/* The folder a run writes into: DIR/runs/<index> when the sweep keeps its runs, else the
 * worker's scratch folder DIR/.scratch/<worker>. */
void std_run_dir(const std_sweep *sw, const char *out, long index, int worker, char *buf, size_t len);

/* Run row index of design and format its results.csv line into line. Returns the length or -1. */
int std_run_row(const std_sweep *sw, const double *design, long index, const char *dir,
                char *line, size_t len);

#endif
