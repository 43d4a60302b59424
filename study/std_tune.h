/* Tuning parameters of a scene against judges (library scansim_study, std_ prefix;
 * docs/sweeps.md, "Tuning").
 *
 * A tune file names the parameters to tune (dotted scene keys with bounds), keys that follow
 * them (K_vv = K_v, K_gp = -K_v, ...), the judges that give figures (a step or a scan of one
 * servo axis on its rigid load, a Bode analysis of one loop, or any scene with sweep
 * figures), a cost (weighted figures) and constraints (figure <= or >= a bound). It is solved
 * with NLopt: a global method on the whole box, then a local derivative-free one from the
 * best point found. The judges of one evaluation run in parallel: on threads, or on MPI
 * ranks (std_tune_run_mpi); the results do not depend on which.
 * Judge figures (referred to as "<judge>.<figure>"):
 *   step: overshoot_pct, settling_s, rise_s, peak_current_A, iae_deg_s (integral of |error|),
 *         ise_rad2_s (integral of error^2), error_after_deg (largest |error| from 0.25 s after
 *         the step to the end), energy_J (electrical energy drawn from the bus, integral of
 *         v_m i)
 *   scan: error_max_deg (after the first period), error_rms_deg, peak_current_A, energy_J
 *   bode: phase_margin_deg, gain_margin_db, gain_margin_low_db (both capped at 100 dB),
 *         crossover_hz, bandwidth_hz, resonance_db (closed-loop peak over its low-frequency
 *         gain)
 *   rate:  error_ff_deg, error_noff_deg (peak pointing error with and without the disturbance
 *         feedforward), ff_ratio (their ratio; docs/model.md section 5 asks <= 1/3)
 *   scene: the judge's own figures (as in a sweep file)
 */
#ifndef SCANSIM_STUDY_STD_TUNE_H
#define SCANSIM_STUDY_STD_TUNE_H

#include "servo/rig/srv_bode.h"
#include "study/std_sweep.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Kinds of judges. */
typedef enum std_judge_kind {
    STD_JUDGE_STEP, STD_JUDGE_SCAN, STD_JUDGE_BODE, STD_JUDGE_SCENE,
    STD_JUDGE_RATE /* an aircraft-rate step of deg/s at 0.1 s while holding a fixed direction */
} std_judge_kind;

/* Most figures a judge gives. */
#define STD_JUDGE_FIGURES_MAX 32

/* One judge. */
typedef struct std_judge {
    char name[64];
    std_judge_kind kind;
    int axis;              /* 0 azimuth, 1 elevation (step, scan, bode) */
    double deg;            /* step size / scan amplitude (deg) / aircraft rate (deg/s) */
    double hz;             /* scan frequency (Hz) */
    double until;          /* simulated time (s) */
    srv_loop loop;         /* bode */
    scn_scene *scene;      /* scene judge: its scene file as it is, or (no file named) a copy of the
                            * tune's scene with `set:`; else NULL */
    std_figure *figures;   /* scene judge's figures */
    int nfigures;
    int line;
} std_judge;

/* A reference to one judge figure. */
typedef struct std_figref {
    char text[160];        /* "judge.figure" */
    int judge, figure;     /* indices */
    double weight;         /* cost term weight */
    double bound;          /* constraint bound */
    int upper;             /* constraint: 1 figure <= bound, 0 figure >= bound */
    int line;
} std_figref;

/* A key that follows a tuned one: value = factor * value(from) + offset. */
typedef struct std_follow {
    char key[160];
    int from;              /* index of the tuned parameter */
    double factor, offset;
} std_follow;

/* A loaded tune file. */
typedef struct std_tune {
    char file[512];
    char name[128];
    char scene_file[1024];
    scn_scene *base;       /* the tune's scene with `set:` applied */
    std_param *params;     /* dist = UNIFORM: lo, hi are the bounds; base is the start value */
    int nparams;
    std_follow *follows;
    int nfollows;
    std_judge *judges;
    int njudges;
    std_figref *cost;
    int ncost;
    std_figref *constraints;
    int nconstraints;
    char global[32], local[32]; /* NLopt algorithm names (e.g. "GN_ISRES", "LN_COBYLA") */
    int global_evals, local_evals;
    unsigned long seed;
} std_tune;

/* Load and check a tune file. Returns NULL with "file:line: key: message" in err. */
std_tune *std_tune_load(const char *path, char *err, size_t errlen);

/* Free; safe on NULL. */
void std_tune_free(std_tune *t);

/* Names of the figures judge j gives (count returned; names[] point to static or judge
 * storage). */
int std_judge_figure_names(const std_judge *j, const char **names);

/* Evaluate judge j at parameter values x (the tune's parameters and follows set on a copy of
 * the judge's scene). fig[] receives its figures. A scene judge writes its summary.json in
 * scratch (a folder no other evaluation uses at the same time). curve_x/curve_y (may be NULL)
 * receive the step response (t s, theta deg) or the Bode closed loop (f Hz, |T| dB) for plots:
 * *n points, at most cap. Returns 0 or a scn_status with msg filled. Thread-safe. */
int std_judge_eval(const std_tune *t, const std_judge *j, const double *x, const char *scratch,
                   double *fig, double *curve_x, double *curve_y, size_t cap, size_t *n, char *msg,
                   size_t len);

/* A scene with the tune's parameters x and follows set (a copy of base). Returns NULL with
 * msg filled when a value is refused. */
scn_scene *std_tune_scene(const std_tune *t, const scn_scene *base, const double *x, char *msg,
                          size_t len);

/* Options of a tuning run. */
typedef struct std_tune_options {
    const char *out_dir;   /* DIR (not NULL) */
    int jobs;              /* threads for the judges; <= 0: the core count */
    int plots;             /* nonzero: convergence, step and Bode plots */
    int quiet;             /* nonzero: no per-evaluation line on stderr */
} std_tune_options;

/* What a tuning run found. */
typedef struct std_tune_result {
    double *x_best;        /* nparams values (owned: free with std_tune_result_free) */
    double *fig_best;      /* every judge figure at x_best, in judge order */
    double *fig_start;     /* the same at the start values */
    double cost_best, cost_start;
    double violation_best; /* largest normalised constraint violation at x_best (<= 0: feasible) */
    int feasible;          /* x_best meets every constraint */
    long evaluations;
    long global_evaluations;
    int workers;           /* threads, or worker ranks under MPI, that ran the judges */
    long tasks;            /* MPI: judges handed out to the worker ranks (0 on threads) */
    double master_s;       /* MPI: rank 0's time spent receiving results and handing out judges */
    double wall_s;
} std_tune_result;

void std_tune_result_free(std_tune_result *r);

/* Run the tuning: DIR/results.csv (every evaluation), DIR/best.yaml (the scene with the best
 * values written in), and when asked the plots. Returns 0 (feasible best found), 1 (no
 * feasible point), < 0 with err filled on an I/O or set-up failure. */
int std_tune_run(const std_tune *t, const std_tune_options *opt, std_tune_result *res, char *err,
                 size_t errlen);

/* Run the tuning on MPI ranks: rank 0 drives NLopt and writes DIR as std_tune_run does; the
 * judges of each point NLopt asks for are handed out one at a time to whichever worker rank
 * is free (the sweep's work distribution), a judge that fails on a rank is recorded in the
 * point's row as on threads. opt->jobs is ignored (one judge per rank). Call between
 * MPI_Init and MPI_Finalize (std_mpi_start) on every rank with the same tune; on one rank it
 * runs serially. Returns as std_tune_run on rank 0 (res filled there), 0 on the other ranks
 * (res zeroed); -1 with err filled when built without MPI. results.csv and best.yaml are
 * byte for byte those of std_tune_run with any number of threads. */
int std_tune_run_mpi(const std_tune *t, const std_tune_options *opt, std_tune_result *res, char *err,
                     size_t errlen);

/* Offsets of each judge's first figure in a flat figure array; returns the total count. */
int std_tune_figure_offsets(const std_tune *t, int *offset);

#ifdef __cplusplus
}
#endif
#endif
