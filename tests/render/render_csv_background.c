/* The CSV writer's background thread (render/csv.h, rnd_csv_write_in_background; issue 15):
 * the file gets the same bytes as written in the foreground, rnd_csv_flush leaves every row so
 * far on disk, and a write that fails part-way (a file size limit: EFBIG) is reported by a
 * later rnd_csv_row, by rnd_csv_flush and by rnd_csv_close, with the file still a prefix of the
 * foreground's that ends with a complete row. `make test-tsan` runs it under ThreadSanitizer
 * (label tsan). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "render/csv.h"
#include "render_test_util.h"

enum { NCOLS = 7, NROWS = 5000 };

static const char *const names[NCOLS] = {"t", "a", "b", "c", "d", "e", "f"};

/* Row r of the table: a time, values of every magnitude and sign from a fixed generator, and
 * the special values (NaN left empty, infinities, -0, subnormals) now and then. */
static void row_values(int r, double v[NCOLS])
{
    static uint64_t state;
    if (r == 0) state = 0x9e3779b97f4a7c15u;
    v[0] = 0.01 * r;
    for (int c = 1; c < NCOLS; c++) {
        state = state * 6364136223846793005u + 1442695040888963407u;
        double u = (double)(state >> 11) / 9007199254740992.0; /* [0, 1) */
        v[c] = (u - 0.5) * pow(10.0, (double)((int)(state % 41) - 20));
    }
    if (r % 97 == 0) v[2] = NAN;
    if (r % 101 == 0) v[3] = INFINITY, v[4] = -INFINITY;
    if (r % 103 == 0) v[5] = -0.0, v[6] = 4.9e-324;
}

/* The whole file, NUL-terminated (free it); fails the test if it cannot be read. */
static char *read_file(const char *path, size_t *len)
{
    char *buf = (char *)slurp(path, len);
    assert_non_null(buf);
    return buf;
}

static long count_lines(const char *path)
{
    size_t n;
    char *buf = read_file(path, &n);
    long lines = 0;
    for (size_t i = 0; i < n; i++) lines += buf[i] == '\n';
    free(buf);
    return lines;
}

/* The whole table written in the foreground, to compare with. */
static void write_foreground(const char *path)
{
    char err[256];
    rnd_csv *c = rnd_csv_open(path, names, NCOLS, err, sizeof err);
    assert_non_null(c);
    double v[NCOLS];
    for (int r = 0; r < NROWS; r++) {
        row_values(r, v);
        assert_int_equal(rnd_csv_row(c, v), 0);
    }
    assert_int_equal(rnd_csv_close(c), 0);
}

static void same_bytes_as_foreground(void **st)
{
    (void)st;
    write_foreground("fg.csv");
    char err[256];
    rnd_csv *c = rnd_csv_open("bg.csv", names, NCOLS, err, sizeof err);
    assert_non_null(c);
    assert_int_equal(rnd_csv_write_in_background(c), 0);
    assert_int_equal(rnd_csv_write_in_background(c), 0); /* a second call changes nothing */
    double v[NCOLS];
    for (int r = 0; r < NROWS; r++) {
        row_values(r, v);
        assert_int_equal(rnd_csv_row(c, v), 0);
        if (r == 1234) { /* flushed: every row so far is in the file, the writer still open */
            assert_int_equal(rnd_csv_flush(c), 0);
            assert_int_equal(count_lines("bg.csv"), 1 + 1235);
        }
    }
    assert_int_equal(rnd_csv_close(c), 0);
    size_t na, nb;
    char *a = read_file("fg.csv", &na), *b = read_file("bg.csv", &nb);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, na);
    assert_int_equal(count_lines("bg.csv"), 1 + NROWS);
    free(a);
    free(b);

    /* a table with fewer rows than one batch, and one with none: written at close */
    c = rnd_csv_open("few.csv", names, NCOLS, err, sizeof err);
    assert_non_null(c);
    assert_int_equal(rnd_csv_write_in_background(c), 0);
    for (int r = 0; r < 3; r++) {
        row_values(r, v);
        assert_int_equal(rnd_csv_row(c, v), 0);
    }
    assert_int_equal(rnd_csv_close(c), 0);
    assert_int_equal(count_lines("few.csv"), 4);
    c = rnd_csv_open("none.csv", names, NCOLS, err, sizeof err);
    assert_non_null(c);
    assert_int_equal(rnd_csv_write_in_background(c), 0);
    assert_int_equal(rnd_csv_close(c), 0);
    assert_int_equal(count_lines("none.csv"), 1);
}

/* The disk fills up part-way: a file size limit of 150 000 bytes (two of the writer's 64 KiB
 * blocks fit, the third does not), SIGXFSZ ignored so that the write fails with EFBIG. */
static void failure_reported_rows_kept(void **st)
{
    (void)st;
    write_foreground("fg.csv");
    const rlim_t limit = 150000;
    struct rlimit saved;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &saved), 0);
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim = {limit, saved.rlim_max};
    char err[256];
    rnd_csv *c = rnd_csv_open("cut.csv", names, NCOLS, err, sizeof err);
    assert_non_null(c);
    assert_int_equal(rnd_csv_write_in_background(c), 0);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
    double v[NCOLS];
    int failed_at = -1;
    for (int r = 0; r < NROWS && failed_at < 0; r++) {
        row_values(r, v);
        errno = 0;
        if (rnd_csv_row(c, v) < 0) {
            failed_at = r;
            assert_int_equal(errno, EFBIG);
        }
    }
    row_values(failed_at + 1, v);
    assert_int_equal(rnd_csv_row(c, v), -1); /* and stays failed */
    errno = 0;
    assert_int_equal(rnd_csv_flush(c), -1);
    assert_int_equal(errno, EFBIG);
    errno = 0;
    assert_int_equal(rnd_csv_close(c), -1);
    assert_int_equal(errno, EFBIG);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &saved), 0);
    signal(SIGXFSZ, old_handler);
    size_t na, nb;
    char *a = read_file("fg.csv", &na), *b = read_file("cut.csv", &nb);
    assert_true(nb > 0 && nb <= limit);
    assert_memory_equal(a, b, nb); /* what was written is the foreground's, unchanged */
    assert_int_equal(b[nb - 1], '\n');  /* ending with a complete row */
    /* the rows of the complete blocks, and the failure shown some batches after them (in
     * flight: at most 32 batches of 64 rows, and a block's ~450 rows) */
    long rows = count_lines("cut.csv") - 1;
    assert_true(rows > 500);
    assert_true(failed_at >= rows && failed_at < rows + 2600);
    free(a);
    free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_bytes_as_foreground),
        cmocka_unit_test(failure_reported_rows_kept),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
