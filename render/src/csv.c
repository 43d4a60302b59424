/* CSV writer: numbers in their shortest round-trip form (csv_number.h), whole rows gathered in
 * a block buffer and written a block of whole rows at a time, so the file never holds half a
 * row and a run that stops early (closed as it stops) keeps every row. A block that fails
 * half-written (a full disk) is cut off again, so the file still ends with a complete row.
 * Also each table's units sidecar (NAME.units.csv), written from its column table. */
#define _POSIX_C_SOURCE 200809L /* fileno, dup, ftruncate, ftello */
#include "render/csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "csv_number.h"

/* Size of the row buffer: written out when the next row might not fit. */
#define CSV_BLOCK 65536

struct rnd_csv {
    FILE *f;
    int ncols;
    int failed;
    off_t good_end; /* the file's length after the last complete block of rows */
    size_t used;
    char block[CSV_BLOCK];
};

/* A write failed: close the file and cut it back to its last complete row. The stream is
 * closed through a duplicate descriptor first, because closing it may write the rest of its
 * buffer, which must not stay either. */
static void cut_to_last_row(rnd_csv *csv)
{
    csv->failed = 1;
    int fd = dup(fileno(csv->f));
    fclose(csv->f);
    csv->f = NULL;
    if (fd >= 0) {
        if (ftruncate(fd, csv->good_end) != 0) { /* nothing better to do: the row stays cut */ }
        close(fd);
    }
}

/* Write the buffered rows to the file. Returns 0 or -1. */
static int flush_block(rnd_csv *csv)
{
    if (csv->failed || !csv->f) return -1;
    if (csv->used) {
        if (fwrite(csv->block, 1, csv->used, csv->f) != csv->used || fflush(csv->f) != 0 || ferror(csv->f)) {
            int saved = errno;
            cut_to_last_row(csv);
            errno = saved; /* the caller names the reason */
        } else {
            csv->good_end = ftello(csv->f);
        }
    }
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
    if (fflush(csv->f) != 0 || ferror(csv->f)) { /* a full disk shows here, not at fopen */
        if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno ? errno : EIO));
        fclose(csv->f);
        free(csv);
        return NULL;
    }
    csv->good_end = ftello(csv->f);
    return csv;
}

int rnd_csv_row(rnd_csv *csv, const double *values)
{
    if (!csv || !values || csv->failed) return -1;
    const size_t row_max = (size_t)csv->ncols * (RND_CSV_NUMBER_MAX + 1) + 1;
    if (csv->used + row_max > CSV_BLOCK && flush_block(csv) < 0) return -1;
    char *p = csv->block + csv->used;
    for (int c = 0; c < csv->ncols; c++) {
        if (c) *p++ = ',';
        if (!isnan(values[c])) p += rnd_csv_number(values[c], p); /* NaN: undefined, left empty */
    }
    *p++ = '\n';
    csv->used = (size_t)(p - csv->block);
    return 0;
}

int rnd_csv_flush(rnd_csv *csv)
{
    return csv ? flush_block(csv) : 0;
}

int rnd_csv_close(rnd_csv *csv)
{
    if (!csv) return 0;
    int rc = flush_block(csv);
    if (csv->f && fclose(csv->f) != 0) rc = -1;
    free(csv);
    return rc;
}

char *rnd_csv_units_path(const char *csv_path, char *out, size_t outlen)
{
    size_t n = strlen(csv_path);
    if (n >= 4 && !strcmp(csv_path + n - 4, ".csv")) n -= 4;
    snprintf(out, outlen, "%.*s.units.csv", (int)n, csv_path);
    return out;
}

/* A CSV field in double quotes, inner quotes doubled. Returns < 0 if a write failed. */
static int put_quoted(FILE *f, const char *s)
{
    int bad = fputc('"', f) == EOF;
    for (; s && *s && !bad; s++) bad = (*s == '"' && fputc('"', f) == EOF) || fputc(*s, f) == EOF;
    return bad || fputc('"', f) == EOF ? -1 : 0;
}

int rnd_csv_write_units(const char *csv_path, const rnd_csv_column *cols, int ncols, char *err,
                        size_t errlen)
{
    char path[1200];
    if (!csv_path || !cols || ncols < 1) {
        if (err) snprintf(err, errlen, "%s: no columns", csv_path ? csv_path : "(null)");
        return -1;
    }
    rnd_csv_units_path(csv_path, path, sizeof path);
    FILE *f = fopen(path, "w");
    int bad = !f || fputs("column,unit,description\n", f) < 0;
    for (int c = 0; c < ncols && !bad; c++)
        bad = fprintf(f, "%s,%s,", cols[c].name, cols[c].unit && cols[c].unit[0] ? cols[c].unit : "-") < 0 ||
              put_quoted(f, cols[c].description) < 0 || fputc('\n', f) == EOF;
    int saved = errno;
    if (f && fclose(f) != 0) bad = 1, saved = errno;
    if (bad) {
        if (err) snprintf(err, errlen, "%s: cannot write: %s", path, strerror(saved ? saved : EIO));
        return -1;
    }
    return 0;
}

rnd_csv *rnd_csv_open_columns(const char *path, const rnd_csv_column *cols, int ncols, char *err,
                              size_t errlen)
{
    const char *names[256];
    if (!cols || ncols < 1 || ncols > 256) {
        if (err) snprintf(err, errlen, "%s: no columns, or too many", path ? path : "(null)");
        return NULL;
    }
    for (int c = 0; c < ncols; c++) names[c] = cols[c].name;
    rnd_csv *csv = rnd_csv_open(path, names, ncols, err, errlen);
    if (csv && rnd_csv_write_units(path, cols, ncols, err, errlen) < 0) {
        rnd_csv_close(csv);
        return NULL;
    }
    return csv;
}
