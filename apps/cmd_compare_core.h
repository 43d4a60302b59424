/* The comparison shared by `scansim validate` (one scene on both engines) and `scansim compare`
 * (two saved runs): signal groups, the largest absolute difference of each with its time and
 * tolerance, the events' sequence, a CSV of the rows and one overlay plot per group (both runs
 * and their difference). Tolerances: docs/validation.md. */
#ifndef SCANSIM_APPS_CMD_COMPARE_CORE_H
#define SCANSIM_APPS_CMD_COMPARE_CORE_H

#include <stdio.h>

#include "render/table.h"

/* The widest group (columns). */
enum { CMD_CMP_MAXCOLS = 4, CMD_CMP_MAXGROUPS = 32 };

/* A signal group: a name, a unit for the table and its columns, and the absolute floor of
 * compare's relative tolerance (in the unit; cmd_cmp_floor_of_unit). */
typedef struct cmd_cmp_group {
    char name[32];
    char unit[16];
    int ncols;
    char cols[CMD_CMP_MAXCOLS][32];
    double floor;
    int from_start; /* validate (CMD_CMP_TOL_SOLVER): compare the changes from the first sample,
                     * x(t) - x(0), with the scale S their largest |value| (position, velocity,
                     * energy: a large constant part carries no integration error) */
} cmd_cmp_group;

/* How the tolerance of a column is made from S, the largest |value| of it in either run. */
typedef enum cmd_cmp_tol_kind {
    CMD_CMP_TOL_NONE,     /* no tolerance: only the differences */
    CMD_CMP_TOL_SOLVER,   /* validate: the error budget of solver tolerances rtol, atol,
                           * 1000 (rtol S + atol) (docs/validation.md) */
    CMD_CMP_TOL_RELATIVE  /* compare: rtol S + the group's floor (or atol when >= 0) */
} cmd_cmp_tol_kind;

typedef struct cmd_cmp_tol {
    cmd_cmp_tol_kind kind;
    double rtol, atol;
    int same_span;        /* a row whose compared span is shorter than either run is over
                           * (validate: both engines must reach the end) */
} cmd_cmp_tol;

/* The result of one group. */
typedef struct cmd_cmp_row {
    char scene[64];
    const cmd_cmp_group *group;
    int present;      /* 0: a column is missing from either run (no figures) */
    int common;       /* samples of A inside the time span both runs cover (0: none) */
    int nonfinite;    /* samples in that span where A or B is NaN or infinite */
    double t_nonfinite; /* the first of them (s) */
    char column[32];  /* the column of the largest difference */
    double max_abs;   /* largest |a - b| over the compared span (finite samples) */
    double t_at;      /* when (s) */
    double scale;     /* largest |value| of that column in either run */
    double tol;       /* tolerance (NaN: none asked) */
    double floor;     /* the absolute part of a relative tolerance (NaN: none) */
    double t_from, t_to; /* the compared span (s): A's samples within B's times */
    double da, db; /* each run's sample interval (s): cmd_cmp_one_ends_first */
    double a_start, b_start, a_end, b_end; /* each run's first and last time (of the tables
                                              holding the column) */
    int over;         /* max_abs > tol, or non-finite values, or (same_span) a short span */
} cmd_cmp_row;

/* The floor of compare's relative tolerance for a signal in unit: far below what a run
 * resolves, so that it only matters for a signal that stays near 0 (m 1e-3, rad 1e-6, rad/s
 * 1e-5, A 1e-4, J 1e-3 ...; 0 for a unit it does not know). */
double cmd_cmp_floor_of_unit(const char *unit);

/* The unit of column name in the units sidecar of the table at csv_path (NAME.units.csv,
 * render/csv.h) into unit (len bytes). Returns 0, or -1 (no sidecar, no such row). */
int cmd_cmp_sidecar_unit(const char *csv_path, const char *name, char *unit, size_t len);

/* The default groups of `validate` (and of `compare` without --columns): aircraft position,
 * velocity, attitude, body rates, joint angles, joint rates, motor currents, energy terms
 * (position, velocity and energy from_start). Fills g (room for
 * CMD_CMP_MAXGROUPS) and returns their number. */
int cmd_cmp_default_groups(cmd_cmp_group *g);

/* One group per column of the comma-separated list (at most CMD_CMP_MAXGROUPS). Returns their
 * number, or -1 (empty list, too many, a name too long). */
int cmd_cmp_column_groups(const char *list, cmd_cmp_group *g);

/* Tolerance of a column at the solver tolerances rtol, atol (docs/validation.md):
 * 1000 (rtol scale + atol), scale the largest |value| of the column in either run. */
double cmd_cmp_tolerance(double rtol, double atol, double scale);

/* Compare runs a and b (tables with a column t; the other columns by name, b interpolated
 * linearly onto a's times) over the groups, into rows[ngroups], on the time span both cover
 * (a's samples from b's first time to its last: a shorter run is compared as far as it goes,
 * and the row says so). e_a, e_b (may be NULL) are extra tables searched for columns a and b
 * lack (the energy terms of validate). If plot_dir is not NULL, writes plot_dir/<group>.png
 * with label_a and label_b in the legends. Returns the number of groups over their tolerance,
 * or < 0 with a message in err (a plot could not be written). */
int cmd_cmp_run(const rnd_table *a, const rnd_table *e_a, const rnd_table *b, const rnd_table *e_b,
                const cmd_cmp_group *groups, int ngroups, const cmd_cmp_tol *tol,
                const char *plot_dir, const char *label_a, const char *label_b, cmd_cmp_row *rows,
                char *err, size_t errlen);

/* 1 if the run that ends first (A ending at a_end with sample interval da, B at b_end with
 * db) ends more than its own sample interval before the other: a shorter run, not the same
 * run on another output grid. */
int cmd_cmp_one_ends_first(double a_end, double da, double b_end, double db);

/* Print the rows as a table to out (the scene's name heading them when scene is not NULL). A
 * row without common samples says so; one with non-finite values says when they start. */
void cmd_cmp_print(FILE *out, const char *scene, const cmd_cmp_row *rows, int n);

/* Write the header of the comparison table csv (open on path: validate.csv, compare.csv) and
 * its units sidecar (render/csv.h): scene, group, unit, column, max_abs_diff, t, scale,
 * tolerance, pass, t_from, t_to, note. Returns 0, or < 0 with a message naming the file in
 * err. */
int cmd_cmp_csv_header(FILE *csv, const char *path, char *err, size_t errlen);

/* Append the rows to an open CSV (header written by the caller with cmd_cmp_csv_header). */
void cmd_cmp_csv_rows(FILE *csv, const char *scene, const cmd_cmp_row *rows, int n);

/* Compare the events of two runs (dir_a/events.csv and dir_b/events.csv: t,kind,detail): the
 * same kinds in the same order and each time within dt_max (s). Writes one summary line and
 * what differs to out. Returns 0 when they agree, 1 when not, -1 when a file cannot be read
 * (message in err). *largest gets the largest time difference (s). */
int cmd_cmp_events(const char *dir_a, const char *dir_b, double dt_max, FILE *out,
                   double *largest, char *err, size_t errlen);

#endif
