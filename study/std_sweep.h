/* Sweep files and their designs (library scansim_study, std_ prefix; docs/sweeps.md).
 *
 * A sweep file names a base scene, the parameters to vary by their dotted scene keys (set with
 * scn_scene_set, so with the same checks as a scene file), a design (full grid, Latin
 * hypercube or Monte Carlo, with a seed) and the figures to record per run. The design is a
 * pure function of the file: every rank and every thread computes the same rows.
 * Errors name the file, line and key: "sweep.yaml:12: parameters[1].tolerance: must be > 0".
 */
#ifndef SCANSIM_STUDY_STD_SWEEP_H
#define SCANSIM_STUDY_STD_SWEEP_H

#include "scansim/scansim.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How one parameter varies. */
typedef enum std_dist {
    STD_DIST_VALUES,    /* a list of values (grid levels; LHS/MC pick among them) */
    STD_DIST_UNIFORM,   /* uniform on [lo, hi] (grid: `levels` evenly spaced values) */
    STD_DIST_NORMAL,    /* normal (mean, sd); LHS and Monte Carlo only */
    STD_DIST_TOLERANCE  /* uniform on base (1 +- tol), base = the base scene's value */
} std_dist;

/* One varied parameter. */
typedef struct std_param {
    char key[160];      /* dotted scene key, e.g. "servo.elevation.K_p" */
    char name[160];     /* column name in results.csv (default: the key) */
    std_dist dist;
    double *values;     /* STD_DIST_VALUES: nvalues values */
    int nvalues;
    double lo, hi;      /* UNIFORM (TOLERANCE: filled from base and tol) */
    double mean, sd;    /* NORMAL */
    double tol;         /* TOLERANCE: relative, e.g. 0.1 for +-10 % */
    double base;        /* the base scene's value of the key */
    int levels;         /* grid levels of a range (UNIFORM, TOLERANCE) */
    int line;           /* line in the sweep file */
} std_param;

/* How a figure reduces a timeseries column over its window. */
typedef enum std_reduce {
    STD_RED_MAX, STD_RED_MIN, STD_RED_MAX_ABS, STD_RED_MEAN, STD_RED_RMS, STD_RED_FINAL,
    STD_RED_TIME_ABOVE /* total time (s) during which value > bound */
} std_reduce;

/* One figure recorded per run. */
typedef struct std_figure {
    char name[64];       /* column name in results.csv */
    int from_summary;    /* 1: a summary.json figure by dotted path, 0: a timeseries reduction */
    char summary[128];   /* dotted path in summary.json, e.g. "solver.steps" */
    int column;          /* sample-table index (scn_sensor_index) */
    std_reduce reduce;
    double t_from, t_to; /* window (s); t_to = INFINITY means to the end */
    double bound;        /* STD_RED_TIME_ABOVE */
    double scale;        /* the value is multiplied by scale (e.g. 57.29578 for rad -> deg) */
    int line;
} std_figure;

/* Most figures a sweep records per run. */
#define STD_FIGURES_MAX 256

/* The design kinds. */
typedef enum std_design_kind { STD_DESIGN_GRID, STD_DESIGN_LHS, STD_DESIGN_MONTE_CARLO } std_design_kind;

/* A loaded sweep file. */
typedef struct std_sweep {
    char file[512];          /* the sweep file */
    char name[128];          /* `sweep:` */
    char scene_file[1024];   /* the base scene, resolved against the sweep file's folder */
    scn_scene *base;         /* the base scene with the sweep's `set:` overrides applied */
    double until;            /* simulated end time of every run (s) */
    std_param *params;
    int nparams;
    std_design_kind design;
    long samples;            /* LHS / Monte Carlo rows */
    unsigned long seed;
    std_figure *figures;
    int nfigures;
    int keep_runs;           /* nonzero: every run writes its own DIR/runs/<index>/ */
    char hist[64];           /* plots: histogram of this figure ("" none) */
    char scatter[2][64];     /* plots: scatter of figure [1] against parameter [0] */
    char heatmap[3][64];     /* plots: figure [2] over parameters [0] and [1] */
    uint64_t hash;           /* of the sweep file's and the base scene's text: resume guard */
} std_sweep;

/* Load and check a sweep file. Returns NULL on failure with "file:line: key: message" in err
 * (err may be NULL). */
std_sweep *std_sweep_load(const char *path, char *err, size_t errlen);

/* Free a sweep; safe on NULL. */
void std_sweep_free(std_sweep *sw);

/* Number of rows (runs) of the design: the product of the levels for a grid, else samples. */
long std_sweep_rows(const std_sweep *sw);

/* The design: rows x nparams values, row-major, into a new array (free() it); row r of a grid
 * varies the last parameter fastest. Deterministic for a given file (seeded Mersenne Twister).
 * Returns NULL when out of memory. */
double *std_design_make(const std_sweep *sw);

/* Index of parameter / figure name in sw, or -1. */
int std_sweep_param_index(const std_sweep *sw, const char *name);
int std_sweep_figure_index(const std_sweep *sw, const char *name);

#ifdef __cplusplus
}
#endif
#endif
