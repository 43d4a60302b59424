/* Helpers of the study tests: write a sweep file around a YAML body. */
#ifndef SCANSIM_TESTS_STUDY_UTIL_H
#define SCANSIM_TESTS_STUDY_UTIL_H

#include <stdio.h>

/* Write path with a header naming the servo-step scene of the source tree, then body. */
static inline int write_sweep(const char *path, const char *body)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fprintf(f, "sweep: t\nscene: %s/scenes/servo-step.yaml\n%s", SCANSIM_SOURCE_DIR, body);
    return fclose(f);
}

#endif
