/* Plots of a sweep's results.csv (library scansim_study, std_ prefix): a histogram of one
 * figure, a scatter of a figure against one parameter, a map of a figure over two parameters.
 * PLplot keeps global state: call from one thread at a time. */
#ifndef SCANSIM_STUDY_STD_PLOTS_H
#define SCANSIM_STUDY_STD_PLOTS_H

#include "study/std_sweep.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The columns of a results.csv: ncols names and nrows x ncols values (NaN where empty or not
 * a number), row-major. */
typedef struct std_table {
    char **names;
    int ncols;
    double *v;
    long nrows;
} std_table;

/* Read a CSV file with a header line. Returns 0 or -1 with err filled. */
int std_table_read(const char *path, std_table *t, char *err, size_t len);

/* Column index by name, or -1. */
int std_table_col(const std_table *t, const char *name);

/* Free a table (safe on a zeroed one). */
void std_table_free(std_table *t);

/* Write the plots the sweep asks for (DIR/hist_<fig>.png, scatter_<fig>_<param>.png,
 * map_<fig>.png) from DIR/results.csv. Returns the number written, or -1 with err filled. */
int std_sweep_plots(const std_sweep *sw, const char *dir, char *err, size_t len);

/* A histogram of values[n] (NaN skipped) with nbins bins (0: about sqrt(n), 5..40) into
 * png. Returns 0 or -1 with err filled. */
int std_plot_histogram(const char *png, const char *title, const char *xlabel, const double *values,
                       long n, int nbins, char *err, size_t len);

#ifdef __cplusplus
}
#endif
#endif
