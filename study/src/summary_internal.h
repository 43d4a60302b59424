/* Reading figures out of a run's summary.json by dotted path (summary.c). Internal. */
#ifndef SCANSIM_STUDY_SUMMARY_INTERNAL_H
#define SCANSIM_STUDY_SUMMARY_INTERNAL_H

#include "study/std_sweep.h"

#include <stddef.h>

/* For every summary figure of figs[n], set out[k] from the number at its dotted path in the
 * JSON file path ("solver.steps"), times its scale. A path that is missing or not a number
 * writes a message naming it into msg (left "" when all are found). Returns 0 or -1. */
int std_summary_figures(const std_figure *figs, int n, const char *path, double *out, char *msg,
                        size_t len);

#endif
