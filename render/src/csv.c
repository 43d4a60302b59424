/* CSV writer: whole rows, flushed after each, so partial runs stay readable. A row that fails
 * half-written (a full disk) is cut off again, so the file still ends with a complete row. */
#define _POSIX_C_SOURCE 200809L /* fileno, dup, ftruncate */
#include "render/csv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct rnd_csv {
    FILE *f;         /* NULL after a failed row: nothing more is written */
    int ncols;
    int failed;
    off_t good_end;  /* the file's length after the last complete row */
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

rnd_csv *rnd_csv_open(const char *path, const char *const *names, int ncols, char *err,
                      size_t errlen)
{
    if (!path || !names || ncols < 1) {
        if (err) snprintf(err, errlen, "%s: no columns", path ? path : "(null)");
        return NULL;
    }
    rnd_csv *csv = calloc(1, sizeof *csv);
    if (!csv) return NULL;
    csv->f = fopen(path, "w");
    if (!csv->f) {
        if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
        free(csv);
        return NULL;
    }
    csv->ncols = ncols;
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
    if (!csv || !values || !csv->f) return -1;
    for (int c = 0; c < csv->ncols; c++) fprintf(csv->f, c ? ",%.17g" : "%.17g", values[c]);
    if (fputc('\n', csv->f) == EOF || fflush(csv->f) != 0 || ferror(csv->f)) {
        int saved = errno;
        cut_to_last_row(csv);
        errno = saved; /* the caller names the reason */
        return -1;
    }
    csv->good_end = ftello(csv->f);
    return 0;
}

int rnd_csv_close(rnd_csv *csv)
{
    if (!csv) return 0;
    int rc = csv->failed ? -1 : 0;
    if (csv->f && fclose(csv->f) != 0) rc = -1;
    free(csv);
    return rc;
}
