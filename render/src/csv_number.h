/* Shortest round-trip formatting of a double for the CSV writer (render/ private): a C door
 * to double-conversion (C++), so csv.c stays C. */
#ifndef SCANSIM_RENDER_CSV_NUMBER_H
#define SCANSIM_RENDER_CSV_NUMBER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Longest text rnd_csv_number() writes, without the terminating NUL. */
#define RND_CSV_NUMBER_MAX 32

/* Write v into buf (at least RND_CSV_NUMBER_MAX + 1 chars) as the shortest decimal that reads
 * back to exactly v (double-conversion's ToShortest): "0.1", "1e-7", "0.00125", "250", "nan", "inf",
 * "-inf". Returns the number of chars written (the text is NUL-terminated). */
int rnd_csv_number(double v, char *buf);

#ifdef __cplusplus
}
#endif
#endif
