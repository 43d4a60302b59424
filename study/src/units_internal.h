/* The units sidecars of the study tables (units.c). Internal to study/. */
#ifndef SCANSIM_STUDY_UNITS_INTERNAL_H
#define SCANSIM_STUDY_UNITS_INTERNAL_H

#include <stddef.h>

#include "study/std_sweep.h"
#include "study/std_tune.h"

/* The unit of scene key `key` (dotted, with [i] indices, or key_deg) into out: the schema's,
 * "deg" (or "deg/s") for a key in degrees, "-" for a key that is not a number. */
void std_key_unit(const char *key, char *out, size_t len);

/* The unit a figure's name (or the last part of a dotted summary.json path) ends in:
 * settling_s "s", peak_error_deg "deg", energy_J.kinetic "J"; "1" for a plain number. */
void std_name_unit(const char *name, char *out, size_t len);

/* The unit of figure f's value (its column's or summary path's, times its scale). */
void std_figure_unit(const std_figure *f, char *out, size_t len);

/* Write the sidecar of a sweep's table (results.csv or journal.csv) at csv_path. Returns 0 or
 * -1 with err filled. */
int std_sweep_write_units(const std_sweep *sw, const char *csv_path, char *err, size_t len);

/* Write the sidecar of a tune's results.csv at csv_path. Returns 0 or -1 with err filled. */
int std_tune_write_units(const std_tune *t, const char *csv_path, char *err, size_t len);

#endif
