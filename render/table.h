/* Reading a numeric CSV table with a header line, such as a run's timeseries.csv (rnd_ prefix).
 *
 * Columns are found by name: a bare name ("alpha") or the name with a unit suffix ("alpha_rad",
 * "alpha_deg", "alpha[rad]"), with the factor that brings the value to SI units and radians. */
#ifndef SCANSIM_RENDER_TABLE_H
#define SCANSIM_RENDER_TABLE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rnd_table {
    int ncols;
    char **names; /* ncols column names from the header */
    size_t nrows;
    double *values; /* nrows * ncols, row-major; "nan" reads as NaN */
} rnd_table;

/* Reads path whole. Every row must have the header's number of fields, each a number, and end
 * with a newline (a last line without one is a truncated file); an empty field is NaN. Returns 0, or -1 with
 * "path:line: ..." in err (may be NULL) and *t left empty. */
int rnd_table_read(const char *path, rnd_table *t, char *err, size_t errlen);

/* Frees the table's memory and empties it; safe on NULL and on an empty table. */
void rnd_table_free(rnd_table *t);

/* The column called name, bare or with a unit suffix: "_rad", "_deg", "_s", "_m", "_km",
 * "_m_s", "_rad_s", "_deg_s", "_A", "_V", "_N_m", "_1", or any "[unit]" / " (unit)". Returns its
 * index, or -1 when there is none; *to_si (may be NULL) gets the factor to SI and radians
 * (pi/180 for degrees, 1000 for km, else 1). */
int rnd_table_column(const rnd_table *t, const char *name, double *to_si);

/* Value of column col in row r (col >= 0). */
static inline double rnd_table_at(const rnd_table *t, size_t r, int col)
{
    return t->values[r * (size_t)t->ncols + (size_t)col];
}

#ifdef __cplusplus
}
#endif
#endif
