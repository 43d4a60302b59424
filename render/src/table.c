/* A numeric CSV table read whole, with columns looked up by name and unit suffix. */
#define _POSIX_C_SOURCE 200809L
#include "scansim/units.h"
#include "render/table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *read_all(const char *path, size_t *len, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err) snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) break;
        char *nb = realloc(buf, 2 * cap + 1);
        if (!nb) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        if (err) snprintf(err, errlen, "%s: %s", path, buf ? "read error" : "out of memory");
        free(buf);
        return NULL;
    }
    buf[n] = 0;
    *len = n;
    return buf;
}

void rnd_table_free(rnd_table *t)
{
    if (!t) return;
    for (int i = 0; t->names && i < t->ncols; i++)
        free(t->names[i]);
    free(t->names);
    free(t->values);
    memset(t, 0, sizeof *t);
}

static int fail(rnd_table *t, char *buf, char *err, size_t errlen, const char *path, size_t line,
                const char *msg)
{
    if (err) snprintf(err, errlen, "%s:%zu: %s", path, line, msg);
    free(buf);
    rnd_table_free(t);
    return -1;
}

int rnd_table_read(const char *path, rnd_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    size_t len;
    char *buf = read_all(path, &len, err, errlen);
    if (!buf) return -1;
    char *nl = strchr(buf, '\n');
    if (!nl)
        return fail(t, buf, err, errlen, path, 1,
                    len ? "the header line has no end (file truncated?)"
                        : "empty file: no header line");
    *nl = 0;
    if (nl > buf && nl[-1] == '\r') nl[-1] = 0;
    /* header */
    int ncols = 1;
    for (char *p = buf; *p; p++)
        ncols += *p == ',';
    t->names = calloc((size_t)ncols, sizeof *t->names);
    if (!t->names) return fail(t, buf, err, errlen, path, 1, "out of memory");
    t->ncols = ncols;
    char *p = buf;
    for (int i = 0; i < ncols; i++) {
        char *e = strchr(p, ',');
        if (e) *e = 0;
        while (*p == ' ')
            p++;
        if (!*p) return fail(t, buf, err, errlen, path, 1, "an empty column name in the header");
        t->names[i] = strdup(p);
        if (!t->names[i]) return fail(t, buf, err, errlen, path, 1, "out of memory");
        p = e ? e + 1 : p + strlen(p);
    }
    /* rows */
    size_t cap = 1024, line = 1;
    t->values = malloc(cap * (size_t)ncols * sizeof(double));
    if (!t->values) return fail(t, buf, err, errlen, path, 1, "out of memory");
    char msg[256];
    for (p = nl + 1; *p;) {
        line++;
        char *end = strchr(p, '\n');
        if (!end)
            return fail(t, buf, err, errlen, path, line,
                        "the last line has no end (file truncated?)");
        *end = 0;
        if (end > p && end[-1] == '\r') end[-1] = 0;
        if (!*p) { /* a blank line */
            p = end + 1;
            continue;
        }
        if (t->nrows == cap) {
            double *nv = realloc(t->values, 2 * cap * (size_t)ncols * sizeof(double));
            if (!nv) return fail(t, buf, err, errlen, path, line, "out of memory");
            t->values = nv;
            cap *= 2;
        }
        double *row = t->values + t->nrows * (size_t)ncols;
        char *q = p;
        for (int i = 0; i < ncols; i++) {
            char *stop;
            errno = 0;
            double v = strtod(q, &stop);
            if (stop == q && (*q == ',' || (*q == 0 && i == ncols - 1))) {
                v = NAN; /* an empty field is an undefined value */
            } else if (stop == q || (*stop && *stop != ',')) {
                if (*q == 0 || *q == ',')
                    snprintf(msg, sizeof msg, "%s: no value (expected %d fields)", t->names[i],
                             ncols);
                else
                    snprintf(msg, sizeof msg, "%s: not a number: '%.40s'", t->names[i], q);
                return fail(t, buf, err, errlen, path, line, msg);
            }
            if (*stop == ',' && i == ncols - 1) {
                snprintf(msg, sizeof msg, "more than the header's %d fields", ncols);
                return fail(t, buf, err, errlen, path, line, msg);
            }
            if (*stop != ',' && i < ncols - 1) {
                snprintf(msg, sizeof msg, "%d fields where the header has %d (%s missing)", i + 1,
                         ncols, t->names[i + 1]);
                return fail(t, buf, err, errlen, path, line, msg);
            }
            row[i] = v;
            q = *stop ? stop + 1 : stop;
        }
        t->nrows++;
        p = end + 1;
    }
    free(buf);
    return 0;
}

static const struct {
    const char *suffix;
    double to_si;
} units[] = {
    {"rad", 1.0},   {"deg", SCN_PI / 180.0},   {"s", 1.0}, {"m", 1.0}, {"km", 1000.0}, {"m_s", 1.0},
    {"rad_s", 1.0}, {"deg_s", SCN_PI / 180.0}, {"A", 1.0}, {"V", 1.0}, {"N_m", 1.0},   {"1", 1.0}};

/* Factor for a bracketed unit text such as "deg" or "deg/s". */
static double bracket_factor(const char *u, size_t n)
{
    if (n >= 3 && !strncmp(u, "deg", 3)) return SCN_PI / 180.0;
    if (n == 2 && !strncmp(u, "km", 2)) return 1000.0;
    return 1.0;
}

int rnd_table_column(const rnd_table *t, const char *name, double *to_si)
{
    size_t n = strlen(name);
    for (int i = 0; i < t->ncols; i++) {
        const char *c = t->names[i];
        if (strncmp(c, name, n)) continue;
        const char *rest = c + n;
        double f = -1.0;
        if (!*rest)
            f = 1.0;
        else if (*rest == '_') {
            for (size_t k = 0; k < sizeof units / sizeof units[0]; k++)
                if (!strcmp(rest + 1, units[k].suffix)) f = units[k].to_si;
        } else if (*rest == '[' || (*rest == ' ' && rest[1] == '(')) {
            const char *u = rest + (*rest == '[' ? 1 : 2), *close = strpbrk(u, "])");
            if (close && !close[1]) f = bracket_factor(u, (size_t)(close - u));
        }
        if (f > 0) {
            if (to_si) *to_si = f;
            return i;
        }
    }
    return -1;
}
