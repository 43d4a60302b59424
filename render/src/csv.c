/* CSV writer: numbers in their shortest round-trip form (csv_number.h), whole rows gathered in
 * a block buffer and written a block of whole rows at a time, so the file never holds half a
 * row and a run that stops early (closed as it stops) keeps every row. */
#include "render/csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv_number.h"

/* Size of the row buffer: written out when the next row might not fit. */
#define CSV_BLOCK 65536

struct rnd_csv {
    FILE *f;
    int ncols;
    int failed;
    size_t used;
    char block[CSV_BLOCK];
};

/* Write the buffered rows to the file. Returns 0 or -1. */
static int flush_block(rnd_csv *csv)
{
    if (csv->used && (fwrite(csv->block, 1, csv->used, csv->f) != csv->used || fflush(csv->f) != 0))
        csv->failed = 1;
    csv->used = 0;
    return csv->failed ? -1 : 0;
}

rnd_csv *rnd_csv_open(const char *path, const char *const *names, int ncols, char *err,
                      size_t errlen)
{
    if (!path || !names || ncols < 1 || (size_t)ncols * (RND_CSV_NUMBER_MAX + 1) + 1 > CSV_BLOCK) {
        if (err) snprintf(err, errlen, "%s: no columns, or too many", path ? path : "(null)");
        return NULL;
    }
    rnd_csv *csv = malloc(sizeof *csv);
    if (!csv) return NULL;
    csv->ncols = ncols;
    csv->failed = 0;
    csv->used = 0;
    csv->f = fopen(path, "w");
    if (!csv->f) {
        if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
        free(csv);
        return NULL;
    }
    for (int c = 0; c < ncols; c++) fprintf(csv->f, c ? ",%s" : "%s", names[c]);
    fputc('\n', csv->f);
    if (fflush(csv->f) != 0) csv->failed = 1;
    return csv;
}

int rnd_csv_row(rnd_csv *csv, const double *values)
{
    if (!csv || !values) return -1;
    const size_t row_max = (size_t)csv->ncols * (RND_CSV_NUMBER_MAX + 1) + 1;
    if (csv->used + row_max > CSV_BLOCK) flush_block(csv);
    char *p = csv->block + csv->used;
    for (int c = 0; c < csv->ncols; c++) {
        if (c) *p++ = ',';
        if (!isnan(values[c])) p += rnd_csv_number(values[c], p); /* NaN: undefined, left empty */
    }
    *p++ = '\n';
    csv->used = (size_t)(p - csv->block);
    return csv->failed ? -1 : 0;
}

int rnd_csv_flush(rnd_csv *csv)
{
    return csv ? flush_block(csv) : 0;
}

int rnd_csv_close(rnd_csv *csv)
{
    if (!csv) return 0;
    int rc = flush_block(csv);
    if (fclose(csv->f) != 0) rc = -1;
    free(csv);
    return rc;
}
