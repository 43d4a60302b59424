/* The sample table (samples.c). Internal to sim/. */
#ifndef SCANSIM_SIM_SAMPLES_INTERNAL_H
#define SCANSIM_SIM_SAMPLES_INTERNAL_H

#include <stddef.h>

#include "scansim/scansim.h"

typedef struct sim_sample_column {
    const char *name, *unit, *description;
    size_t offset;  /* of the member in scn_sensors */
    int is_int;     /* the member is an int (a mode) */
} sim_sample_column;

extern const sim_sample_column sim_sample_table[];
extern const int sim_sample_count;

/* Value of column i of s (0 <= i < sim_sample_count). */
double sim_sample_value(const scn_sensors *s, int i);

#endif
