/* Plots of a tuning run (tune_plots.c). Internal to study/. */
#ifndef SCANSIM_STUDY_TUNE_INTERNAL_H
#define SCANSIM_STUDY_TUNE_INTERNAL_H

#include "study/std_tune.h"

/* DIR/convergence.png from the cost and the largest constraint violation of every
 * evaluation (n of each; cost NaN where infeasible). Returns 0 or -1 with err filled. */
int std_tune_plot_convergence(const char *dir, const char *name, const double *cost,
                              const double *violation, long n, char *err, size_t len);

/* DIR/step_<judge>.png or DIR/bode_<judge>.png: the judge's curve at the start values and at
 * the best values. Scan and scene judges are skipped (returns 0). Returns 0 or -1. */
int std_tune_plot_judge(const std_tune *t, int judge, const double *x_start, const double *x_best,
                        const char *dir, char *err, size_t len);

#endif
