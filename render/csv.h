/* A CSV table writer for result files (rnd_ prefix).
 *
 * Numbers are written in their shortest form that reads back bit for bit (double-conversion's
 * shortest round trip: 0.1 as "0.1", not %.17g's "0.10000000000000001"). Rows are gathered
 * in a 64 KiB block and written a block of whole rows at a time, so the file never holds half
 * a row: a run that stops early (solver failure, observer stop) and closes the writer keeps
 * every row; rnd_csv_flush() writes the rows so far at any time.
 *
 * Units: every table the project writes, NAME.csv, has its units beside it in NAME.units.csv
 * (rnd_csv_write_units), a table "column,unit,description" with one row per column in the
 * table's order. The column names stay bare (alpha, not alpha_deg); the unit is SI or what
 * the value is in (deg where a table is in degrees), "1" for a pure number or a count, and
 * "-" for text (a status, a kind, a message).
 */
#ifndef SCANSIM_RENDER_CSV_H
#define SCANSIM_RENDER_CSV_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rnd_csv rnd_csv;

/* One column of a table: its name in the header, its unit and what it is. */
typedef struct rnd_csv_column {
    const char *name;
    const char *unit;        /* "1" a pure number, "-" text; NULL is written as "-" */
    const char *description; /* may be NULL */
} rnd_csv_column;

/* The units sidecar's path of table csv_path (NAME.csv -> NAME.units.csv; a name not ending
 * in .csv gets .units.csv appended) into out (outlen bytes). Returns out. */
char *rnd_csv_units_path(const char *csv_path, char *out, size_t outlen);

/* Write the units sidecar of the table csv_path: a header "column,unit,description" and one
 * row per column of cols[0..ncols-1] (descriptions quoted). Returns 0, or < 0 with a message
 * naming the sidecar in err (may be NULL). */
int rnd_csv_write_units(const char *csv_path, const rnd_csv_column *cols, int ncols, char *err,
                        size_t errlen);

/* rnd_csv_open with the header made of cols' names, and its units sidecar written
 * (rnd_csv_write_units). NULL on failure, with a message naming the file in err. */
rnd_csv *rnd_csv_open_columns(const char *path, const rnd_csv_column *cols, int ncols, char *err,
                              size_t errlen);

/* Create path and write the header line (ncols names). Returns NULL on failure and
 * writes a message naming the file into err (may be NULL). */
rnd_csv *rnd_csv_open(const char *path, const char *const *names, int ncols, char *err,
                      size_t errlen);

/* From now on format and write the rows on a thread of the writer's own, so that the caller
 * (a simulation) does not wait for them: rnd_csv_row copies the values and returns. The file
 * gets the same bytes. A failed write shows at a later rnd_csv_row (the rows in flight:
 * at most ~2 500), at rnd_csv_flush and at rnd_csv_close, with errno set; the file then still ends
 * with the last complete block of rows. rnd_csv_flush and rnd_csv_close wait until every
 * row so far is written; close joins the thread. Use one writer from one thread at a time,
 * as ever. Returns 0, or -1 (no thread could be started, or a write already failed): the
 * writer then stays as it was, writing in the foreground. */
int rnd_csv_write_in_background(rnd_csv *csv);

/* Add one row of ncols values (shortest round-trip form; NaN, an undefined value, as an empty
 * field; infinities as "inf",
 * "-inf"). Returns 0, or < 0 if a write failed (now or at an earlier block). */
int rnd_csv_row(rnd_csv *csv, const double *values);

/* Write the rows gathered so far to the file. Returns 0, or < 0 if a write failed. */
int rnd_csv_flush(rnd_csv *csv);

/* Close the file; safe on NULL. Returns 0, or < 0 if a write failed at any point. */
int rnd_csv_close(rnd_csv *csv);

#ifdef __cplusplus
}
#endif
#endif
