/* CSV writer: numbers in their shortest round-trip form (csv_number.h), whole rows gathered in
 * a block buffer and written a block of whole rows at a time, so the file never holds half a
 * row and a run that stops early (closed as it stops) keeps every row. A block that fails
 * half-written (a full disk) is cut off again, so the file still ends with a complete row.
 * Also each table's units sidecar (NAME.units.csv), written from its column table.
 *
 * In the background (rnd_csv_write_in_background) the rows' values are copied into batches
 * of CSV_BATCH_ROWS rows, which a thread of the writer's own formats and writes, in order,
 * with the same code as the foreground: the same bytes, the same cut-back on a failure. */
#define _POSIX_C_SOURCE 200809L /* fileno, dup, ftruncate, ftello */
#include "render/csv.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "csv_number.h"

/* Size of the row buffer: written out when the next row might not fit. */
#define CSV_BLOCK 65536

/* The background writer's batches: rows handed over at a time, and batches in flight (the
 * producer waits when all are, so memory stays bounded if the disk is slow: 0.75 MB for 46
 * columns). A small batch leaves little to format at close; handing one over costs a lock
 * and a wake-up. Rows come in bursts (a long integrator step gives many output rows at
 * once): with 8 batches maneuver-hold's run waited for the writer 4 times, ~0.6 ms. */
enum { CSV_BATCH_ROWS = 64, CSV_BATCHES = 32 };

/* The background writer's state; the fields under mu are shared, the rest belong to one side. */
typedef struct csv_background {
    pthread_t thread;
    pthread_mutex_t mu;
    pthread_cond_t work, room;   /* a batch is ready / a batch is free or all are done */
    double *values;              /* CSV_BATCHES batches of CSV_BATCH_ROWS rows of ncols */
    size_t rows[CSV_BATCHES];    /* rows in each batch handed over */
    int flush[CSV_BATCHES];      /* write the file after this batch (rnd_csv_flush, close) */
    int head, ready;             /* under mu: the first batch handed over, how many are */
    int closing;                 /* under mu: no more batches come */
    int failed, error;           /* under mu: a write failed, its errno */
    int fill;                    /* the producer's: the batch being filled */
    size_t filled;               /* the producer's: rows in it */
    int producer_failed;         /* the producer's: a failure was seen (errno kept) */
    int producer_error;
} csv_background;

struct rnd_csv {
    FILE *f;
    int ncols;
    int failed;
    off_t good_end; /* the file's length after the last complete block of rows */
    size_t used;
    csv_background *bg; /* NULL: rows are formatted and written by the caller */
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
    csv->bg = NULL;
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

/* Format one row into the block buffer, writing the buffer out first when the row might not
 * fit. Returns 0 or -1 (errno set). */
static int format_row(rnd_csv *csv, const double *values)
{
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

/* The background writer: takes the batches in order, formats and writes them as the
 * foreground would; after a failure it only gives the batches back. */
static void *background_main(void *arg)
{
    rnd_csv *csv = arg;
    csv_background *bg = csv->bg;
    const size_t stride = (size_t)csv->ncols;
    pthread_mutex_lock(&bg->mu);
    for (;;) {
        while (!bg->ready && !bg->closing) pthread_cond_wait(&bg->work, &bg->mu);
        if (!bg->ready) break; /* closing, and everything is written */
        int b = bg->head, failed = bg->failed;
        size_t rows = bg->rows[b];
        int flush = bg->flush[b];
        pthread_mutex_unlock(&bg->mu);
        /* the batch is this thread's until it is given back: no lock while formatting */
        const double *v = bg->values + (size_t)b * CSV_BATCH_ROWS * stride;
        int rc = failed ? -1 : 0;
        for (size_t r = 0; r < rows && rc == 0; r++) rc = format_row(csv, v + r * stride);
        if (rc == 0 && flush) rc = flush_block(csv);
        int error = errno;
        pthread_mutex_lock(&bg->mu);
        if (rc < 0 && !bg->failed) {
            bg->failed = 1;
            bg->error = error ? error : EIO;
        }
        bg->head = (bg->head + 1) % CSV_BATCHES;
        bg->ready--;
        pthread_cond_signal(&bg->room);
    }
    pthread_mutex_unlock(&bg->mu);
    return NULL;
}

/* Hand the batch being filled to the writer (flush: and have the file written after it) and
 * take the next one, waiting while none is free; with wait_all, wait until every batch is
 * written. Returns 0, or -1 with errno set once the writer has failed. */
static int hand_over(csv_background *bg, int flush, int wait_all)
{
    pthread_mutex_lock(&bg->mu);
    if (bg->filled || flush) {
        bg->rows[bg->fill] = bg->filled;
        bg->flush[bg->fill] = flush;
        bg->ready++;
        pthread_cond_signal(&bg->work);
        bg->fill = (bg->fill + 1) % CSV_BATCHES;
        bg->filled = 0;
    }
    while (bg->ready == CSV_BATCHES || (wait_all && bg->ready)) pthread_cond_wait(&bg->room, &bg->mu);
    int failed = bg->failed, error = bg->error;
    pthread_mutex_unlock(&bg->mu);
    if (failed) {
        bg->producer_failed = 1;
        bg->producer_error = error;
        errno = error;
        return -1;
    }
    return 0;
}

/* Stop the writer after the rows so far are written, and free it. Returns 0 or -1 (errno). */
static int background_stop(rnd_csv *csv)
{
    csv_background *bg = csv->bg;
    int rc = bg->producer_failed ? -1 : hand_over(bg, 1, 1);
    pthread_mutex_lock(&bg->mu);
    bg->closing = 1;
    pthread_cond_signal(&bg->work);
    pthread_mutex_unlock(&bg->mu);
    pthread_join(bg->thread, NULL);
    if (bg->producer_failed) errno = bg->producer_error;
    pthread_mutex_destroy(&bg->mu);
    pthread_cond_destroy(&bg->work);
    pthread_cond_destroy(&bg->room);
    free(bg->values);
    free(bg);
    csv->bg = NULL;
    return rc;
}

int rnd_csv_write_in_background(rnd_csv *csv)
{
    if (!csv || csv->failed) return -1;
    if (csv->bg) return 0;
    csv_background *bg = calloc(1, sizeof *bg);
    double *values = malloc((size_t)CSV_BATCHES * CSV_BATCH_ROWS * (size_t)csv->ncols * sizeof(double));
    if (!bg || !values) {
        free(bg);
        free(values);
        return -1;
    }
    bg->values = values;
    if (pthread_mutex_init(&bg->mu, NULL) != 0) {
        free(values);
        free(bg);
        return -1;
    }
    if (pthread_cond_init(&bg->work, NULL) != 0) {
        pthread_mutex_destroy(&bg->mu);
        free(values);
        free(bg);
        return -1;
    }
    if (pthread_cond_init(&bg->room, NULL) != 0) {
        pthread_cond_destroy(&bg->work);
        pthread_mutex_destroy(&bg->mu);
        free(values);
        free(bg);
        return -1;
    }
    csv->bg = bg; /* before the thread starts: it reads csv->bg */
    if (pthread_create(&bg->thread, NULL, background_main, csv) != 0) {
        csv->bg = NULL;
        pthread_cond_destroy(&bg->room);
        pthread_cond_destroy(&bg->work);
        pthread_mutex_destroy(&bg->mu);
        free(values);
        free(bg);
        return -1;
    }
    return 0;
}

int rnd_csv_row(rnd_csv *csv, const double *values)
{
    if (!csv || !values) return -1;
    csv_background *bg = csv->bg;
    if (!bg) return csv->failed ? -1 : format_row(csv, values);
    if (bg->producer_failed) {
        errno = bg->producer_error;
        return -1;
    }
    double *slot = bg->values + ((size_t)bg->fill * CSV_BATCH_ROWS + bg->filled) * (size_t)csv->ncols;
    memcpy(slot, values, (size_t)csv->ncols * sizeof *values);
    if (++bg->filled == CSV_BATCH_ROWS) return hand_over(bg, 0, 0);
    return 0;
}

int rnd_csv_flush(rnd_csv *csv)
{
    if (!csv) return 0;
    if (csv->bg) {
        if (csv->bg->producer_failed) {
            errno = csv->bg->producer_error;
            return -1;
        }
        return hand_over(csv->bg, 1, 1);
    }
    return flush_block(csv);
}

int rnd_csv_close(rnd_csv *csv)
{
    if (!csv) return 0;
    int rc = csv->bg ? background_stop(csv) : 0;
    int saved = errno;
    if (rc == 0) rc = flush_block(csv);
    else errno = saved;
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
