/* Pieces of a tuning run shared by its files: the ways to run the judges of one point
 * (threads: tune_threads.c, MPI ranks: tune_mpi.c) and the plots (tune_plots.c). Internal to
 * study/. */
#ifndef SCANSIM_STUDY_TUNE_INTERNAL_H
#define SCANSIM_STUDY_TUNE_INTERNAL_H

#include "study/std_tune.h"

#include <stddef.h>

/* Longest message a judge's failure gives. */
#define STD_JUDGE_MSG 600

/* The judges of one point, whoever runs them. */
typedef struct std_point_judges {
    const double *x;             /* the point: nparams values */
    const int *off;              /* each judge's first figure in fig (std_tune_figure_offsets) */
    const int *order;            /* the judges in the order to start them (the slowest first) */
    double *fig;                 /* out: every judge's figures */
    int *status;                 /* out, per judge: 0 or the scn_status it failed with */
    char (*msg)[STD_JUDGE_MSG];  /* out, per judge: why it failed ("" when ok) */
    double *seconds;             /* out, per judge: how long it ran (s); only the order uses it */
} std_point_judges;

/* A way to run the judges of one point. What each judge gives does not depend on the way:
 * the figures, status and message of judge j are those of std_judge_eval on its own. */
typedef struct std_judge_runner {
    void (*run)(void *user, const std_tune *t, std_point_judges *p);
    void *user;
    int workers;                 /* threads or worker ranks (for the result) */
} std_judge_runner;

/* std_tune_run with the judges run by jr. */
int std_tune_run_on(const std_tune *t, const std_tune_options *opt, const std_judge_runner *jr,
                    std_tune_result *res, char *err, size_t errlen);

/* The scratch folder of judge j: DIR/.scratch/<judge> (one evaluation uses it at a time). */
void std_judge_scratch(const std_tune *t, int j, const char *out_dir, char *buf, size_t len);

/* Run judge j of the point x as std_judge_eval does, timing it. Returns the status. */
int std_judge_run_timed(const std_tune *t, int j, const double *x, const char *out_dir,
                        double *fig, char *msg, double *seconds);

/* The judges' threads: jobs threads (at most the number of judges) take the next judge of
 * the order when free. */
void std_judges_on_threads(const std_tune *t, std_point_judges *p, const char *out_dir, int jobs);

/* DIR/convergence.png from the cost and the largest constraint violation of every
 * evaluation (n of each; cost NaN where infeasible). Returns 0 or -1 with err filled. */
int std_tune_plot_convergence(const char *dir, const char *name, const double *cost,
                              const double *violation, long n, char *err, size_t len);

/* DIR/step_<judge>.png or DIR/bode_<judge>.png: the judge's curve at the start values and at
 * the best values. Scan and scene judges are skipped (returns 0). Returns 0 or -1. */
int std_tune_plot_judge(const std_tune *t, int judge, const double *x_start, const double *x_best,
                        const char *dir, char *err, size_t len);

#endif
