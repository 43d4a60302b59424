/* The sweep journal and results.csv (journal.h).
 * Why a journal: rows finish in any order (threads, ranks), and a sweep killed part-way must
 * keep what it finished. Each row is appended as one whole line with one fputs and flushed,
 * so after a kill the file holds complete lines and at most one partial last line; the reader
 * keeps a line only if it ends in '\n' and has the right number of fields. */
#define _POSIX_C_SOURCE 200809L
#include "journal.h"
#include "units_internal.h"
#include "render/files.h"
#include "study/std_run.h"

#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>


/* Fields of a CSV line (quotes respected), or -1 when a quote is left open. */
static int field_count(const char *line)
{
    int n = 1, q = 0;
    for (const char *p = line; *p && *p != '\n'; p++) {
        if (*p == '"') q = !q;
        else if (*p == ',' && !q) n++;
    }
    return q ? -1 : n;
}

static int expected_fields(const std_sweep *sw) { return 1 + sw->nparams + 2 + sw->nfigures; }

static void first_line(const std_sweep *sw, long rows, char *buf, size_t len)
{
    snprintf(buf, len, "# scansim sweep journal v1 hash=%016" PRIx64 " rows=%ld\n", sw->hash, rows);
}

/* Read a whole file into a NUL-terminated buffer (NULL if it cannot be read). */
static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 65536, k = 0;
    char *b = malloc(cap + 1);
    size_t r;
    while (b && (r = fread(b + k, 1, cap - k, f)) > 0) {
        k += r;
        if (k == cap) {
            char *g = realloc(b, 2 * cap + 1);
            if (!g) {
                free(b);
                b = NULL;
                break;
            }
            b = g;
            cap *= 2;
        }
    }
    fclose(f);
    if (b) b[k] = '\0';
    *n = k;
    return b;
}

/* Visit the valid rows of journal text t (after its two header lines); stops at the first
 * invalid or partial line and returns the offset where valid text ends. */
typedef void (*row_fn)(long index, const char *line, size_t linelen, void *user);
static size_t scan_rows(const std_sweep *sw, long rows, const char *t, size_t n, row_fn fn, void *user)
{
    size_t off = 0;
    for (int h = 0; h < 2; h++) {
        const char *nl = memchr(t + off, '\n', n - off);
        if (!nl) return 0;
        off = (size_t)(nl - t) + 1;
    }
    unsigned char *seen = calloc((size_t)rows + 1, 1);
    while (off < n && seen) {
        const char *nl = memchr(t + off, '\n', n - off);
        if (!nl) break; /* a half-written last row */
        char *end;
        long idx = strtol(t + off, &end, 10);
        size_t ll = (size_t)(nl - (t + off)) + 1;
        char *copy = malloc(ll + 1);
        if (!copy) break;
        memcpy(copy, t + off, ll);
        copy[ll] = '\0';
        int good = end != t + off && *end == ',' && idx >= 0 && idx < rows && !seen[idx] &&
                   field_count(copy) == expected_fields(sw);
        if (good && fn) fn(idx, copy, ll, user);
        free(copy);
        if (!good) break;
        seen[idx] = 1;
        off += ll;
    }
    free(seen);
    return off;
}

static void mark_done(long index, const char *line, size_t ll, void *user)
{
    (void)line;
    (void)ll;
    std_journal *j = user;
    j->done[index] = 1;
    j->ndone++;
}

int std_journal_open(const std_sweep *sw, const char *dir, std_journal *j, char *err, size_t len)
{
    memset(j, 0, sizeof *j);
    j->rows = std_sweep_rows(sw);
    snprintf(j->dir, sizeof j->dir, "%s", dir);
    snprintf(j->path, sizeof j->path, "%s/journal.csv", dir);
    if (rnd_mkdir_p(dir, NULL, 0)) {
        snprintf(err, len, "%s: cannot create directory: %s", dir, strerror(errno));
        return -1;
    }
    if (!(j->done = calloc((size_t)j->rows + 1, 1))) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    char head[256], hdr[65536];
    first_line(sw, j->rows, head, sizeof head);
    if (std_header_format(sw, hdr, sizeof hdr) < 0) {
        snprintf(err, len, "%s: the header is too long", j->path);
        return -1;
    }
    size_t n = 0;
    char *t = slurp(j->path, &n);
    if (t && n > 0) {
        if (strncmp(t, head, strlen(head)) || strncmp(t + strlen(head), hdr, strlen(hdr))) {
            snprintf(err, len, "%s belongs to another sweep (or another version of this file): use another --out "
                     "or remove the directory", j->path);
            free(t);
            return -1;
        }
        size_t valid = scan_rows(sw, j->rows, t, n, mark_done, j);
        free(t);
        if (valid < n && truncate(j->path, (off_t)valid) != 0) { /* cut a half-written row */
            snprintf(err, len, "%s: cannot cut the half-written last row: %s", j->path, strerror(errno));
            return -1;
        }
        j->f = fopen(j->path, "a");
    } else {
        free(t);
        j->f = fopen(j->path, "w");
        if (j->f && (fputs(head, j->f) < 0 || fputs(hdr, j->f) < 0 || fflush(j->f) != 0)) {
            fclose(j->f);
            j->f = NULL;
        }
    }
    if (!j->f || std_sweep_write_units(sw, j->path, err, len)) { /* journal.units.csv */
        if (!j->f) snprintf(err, len, "%s: cannot write: %s", j->path, strerror(errno));
        return -1;
    }
    return 0;
}

int std_journal_append(std_journal *j, long index, const char *line)
{
    if (fputs(line, j->f) < 0 || fflush(j->f) != 0) return -1;
    if (!j->done[index]) j->ndone++;
    j->done[index] = 1;
    return 0;
}

typedef struct collect {
    char **lines;
    long failed;
    int status_field;
} collect;

static void keep_line(long index, const char *line, size_t ll, void *user)
{
    collect *c = user;
    c->lines[index] = malloc(ll + 1);
    if (c->lines[index]) memcpy(c->lines[index], line, ll + 1);
    const char *p = line;
    for (int k = 0; k < c->status_field && p; k++) p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL;
    if (p && strncmp(p, "ok,", 3)) c->failed++;
}

int std_journal_results(const std_sweep *sw, std_journal *j, long *failed, char *err, size_t len)
{
    if (j->f) fflush(j->f);
    size_t n = 0;
    char *t = slurp(j->path, &n);
    collect c = {calloc((size_t)j->rows + 1, sizeof(char *)), 0, 1 + sw->nparams};
    char path[1200], tmp[1300], hdr[65536];
    snprintf(path, sizeof path, "%s/results.csv", j->dir);
    snprintf(tmp, sizeof tmp, "%s/results.csv.tmp", j->dir);
    int rc = -1;
    FILE *f = NULL;
    if (!t || !c.lines) {
        snprintf(err, len, "%s: cannot read: %s", j->path, strerror(errno));
        goto out;
    }
    scan_rows(sw, j->rows, t, n, keep_line, &c);
    std_header_format(sw, hdr, sizeof hdr);
    f = fopen(tmp, "w");
    int bad = !f || fputs(hdr, f) < 0;
    for (long i = 0; i < j->rows && !bad; i++)
        if (c.lines[i]) bad = fputs(c.lines[i], f) < 0;
    if (f) bad |= fclose(f) != 0;
    if (bad || rename(tmp, path) != 0) {
        snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
        goto out;
    }
    if (std_sweep_write_units(sw, path, err, len)) goto out; /* results.units.csv */
    *failed = c.failed;
    rc = 0;
out:
    for (long i = 0; c.lines && i < j->rows; i++) free(c.lines[i]);
    free(c.lines);
    free(t);
    return rc;
}

void std_journal_close(std_journal *j)
{
    if (j->f) fclose(j->f);
    j->f = NULL;
    free(j->done);
    j->done = NULL;
}
