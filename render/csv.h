/* A CSV table writer for result files (rnd_ prefix).
 *
 * Numbers are written in their shortest form that reads back bit for bit (double-conversion's
 * shortest round trip: 0.1 as "0.1", not %.17g's "0.10000000000000001"). Rows are gathered
 * in a 64 KiB block and written a block of whole rows at a time, so the file never holds half
 * a row: a run that stops early (solver failure, observer stop) and closes the writer keeps
 * every row; rnd_csv_flush() writes the rows so far at any time.
 */
#ifndef SCANSIM_RENDER_CSV_H
#define SCANSIM_RENDER_CSV_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rnd_csv rnd_csv;

/* Create path and write the header line (ncols names). Returns NULL on failure and
 * writes a message naming the file into err (may be NULL). */
rnd_csv *rnd_csv_open(const char *path, const char *const *names, int ncols, char *err,
                      size_t errlen);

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
