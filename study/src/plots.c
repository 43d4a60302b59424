/* The sweep's plots through PLplot's cairo driver (std_plots.h). */
#define _POSIX_C_SOURCE 200809L
#include "study/std_plots.h"

#include <errno.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void std_table_free(std_table *t)
{
    for (int i = 0; t->names && i < t->ncols; i++) free(t->names[i]);
    free(t->names);
    free(t->v);
    memset(t, 0, sizeof *t);
}

/* Split one CSV line in place into at most max fields (quotes respected). */
static int split(char *line, char **f, int max)
{
    int n = 0, q = 0;
    char *start = line;
    for (char *p = line;; p++) {
        if (*p == '"') q = !q;
        if ((*p == ',' && !q) || *p == '\n' || *p == '\r' || *p == '\0') {
            int end = *p != ',';
            *p = '\0';
            if (n < max) f[n++] = start;
            start = p + 1;
            if (end) break;
        }
    }
    return n;
}

int std_table_read(const char *path, std_table *t, char *err, size_t len)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    size_t cap = 1 << 16;
    char *line = malloc(cap);
    char **fields = malloc(4096 * sizeof *fields);
    long rcap = 0;
    int rc = -1;
    if (!line || !fields || !fgets(line, (int)cap, f)) {
        snprintf(err, len, "%s: empty or unreadable", path);
        goto out;
    }
    t->ncols = split(line, fields, 4096);
    t->names = calloc((size_t)t->ncols, sizeof *t->names);
    for (int i = 0; t->names && i < t->ncols; i++) t->names[i] = strdup(fields[i]);
    while (fgets(line, (int)cap, f)) {
        if (t->nrows == rcap) {
            rcap = rcap ? 2 * rcap : 256;
            double *g = realloc(t->v, (size_t)rcap * (size_t)t->ncols * sizeof *g);
            if (!g) goto out;
            t->v = g;
        }
        int n = split(line, fields, 4096);
        for (int i = 0; i < t->ncols; i++) {
            char *end;
            double x = i < n ? strtod(fields[i], &end) : NAN;
            t->v[t->nrows * t->ncols + i] = i < n && end != fields[i] && *end == '\0' ? x : NAN;
        }
        t->nrows++;
    }
    rc = 0;
out:
    if (rc) snprintf(err, len, "%s: cannot read", path);
    free(line);
    free(fields);
    fclose(f);
    return rc;
}

int std_table_col(const std_table *t, const char *name)
{
    for (int i = 0; i < t->ncols; i++)
        if (!strcmp(t->names[i], name)) return i;
    return -1;
}

/* Start a PNG page (white background, black ink) in png; returns 0 or -1 (err filled). */
static int page_start(const char *png, char *err, size_t len)
{
    FILE *probe = fopen(png, "wb"); /* PLplot reports open failures only on stderr */
    if (!probe) {
        snprintf(err, len, "%s: cannot open for writing: %s", png, strerror(errno));
        return -1;
    }
    fclose(probe);
    plsdev("pngcairo");
    plsfnam(png);
    plspage(0, 0, 900, 640, 0, 0);
    plscolbg(255, 255, 255);
    plscol0(1, 0, 0, 0);
    plscol0(2, 30, 90, 200);
    plscol0(3, 200, 40, 40);
    plinit();
    plschr(0, 1.1);
    return 0;
}

static void range(const double *v, long n, long stride, double *lo, double *hi)
{
    *lo = HUGE_VAL;
    *hi = -HUGE_VAL;
    for (long i = 0; i < n; i++) {
        double x = v[i * stride];
        if (!isfinite(x)) continue;
        if (x < *lo) *lo = x;
        if (x > *hi) *hi = x;
    }
    if (*lo > *hi) *lo = 0, *hi = 1;
    if (*hi - *lo < 1e-12 * (fabs(*hi) + 1e-300)) {
        double d = fabs(*hi) > 0 ? 0.05 * fabs(*hi) : 1.0;
        *lo -= d;
        *hi += d;
    }
}

int std_plot_histogram(const char *png, const char *title, const char *xlabel, const double *values,
                       long n, int nbins, char *err, size_t len)
{
    long k = 0;
    double *x = malloc((size_t)(n > 0 ? n : 1) * sizeof *x);
    if (!x) return snprintf(err, len, "out of memory"), -1;
    for (long i = 0; i < n; i++)
        if (isfinite(values[i])) x[k++] = values[i];
    if (k < 1) {
        free(x);
        snprintf(err, len, "%s: no finite values to plot", png);
        return -1;
    }
    if (nbins <= 0) nbins = (int)fmin(40, fmax(5, floor(sqrt((double)k))));
    double lo, hi;
    range(x, k, 1, &lo, &hi);
    double w = (hi - lo) / nbins;
    double *count = calloc((size_t)nbins, sizeof *count);
    if (!count) return free(x), snprintf(err, len, "out of memory"), -1;
    for (long i = 0; i < k; i++) {
        int b = (int)((x[i] - lo) / w);
        count[b < nbins ? (b < 0 ? 0 : b) : nbins - 1]++;
    }
    double cmax = 0, mean = 0, sd = 0;
    for (int b = 0; b < nbins; b++) cmax = fmax(cmax, count[b]);
    for (long i = 0; i < k; i++) mean += x[i] / k;
    for (long i = 0; i < k; i++) sd += (x[i] - mean) * (x[i] - mean) / (k > 1 ? k - 1 : 1);
    sd = sqrt(sd);
    if (page_start(png, err, len)) return free(x), free(count), -1;
    plcol0(1);
    plenv(lo, hi, 0, cmax * 1.12, 0, 0);
    char top[300];
    snprintf(top, sizeof top, "%s  (n = %ld, mean %.4g, sd %.3g)", title, k, mean, sd);
    pllab(xlabel, "runs", top);
    for (int b = 0; b < nbins; b++) {
        PLFLT bx[4] = {lo + b * w, lo + b * w, lo + (b + 1) * w, lo + (b + 1) * w};
        PLFLT by[4] = {0, count[b], count[b], 0};
        plcol0(2);
        plfill(4, bx, by);
        plcol0(1);
        plline(4, bx, by);
    }
    plend1();
    free(x);
    free(count);
    return 0;
}

/* A scatter of column fy against column fx. */
static int scatter(const std_table *t, int cx, int cy, const char *png, const char *title, char *err, size_t len)
{
    double xlo, xhi, ylo, yhi;
    range(t->v + cx, t->nrows, t->ncols, &xlo, &xhi);
    range(t->v + cy, t->nrows, t->ncols, &ylo, &yhi);
    double mx = 0.04 * (xhi - xlo), my = 0.06 * (yhi - ylo);
    if (page_start(png, err, len)) return -1;
    plcol0(1);
    plenv(xlo - mx, xhi + mx, ylo - my, yhi + my, 0, 0);
    pllab(t->names[cx], t->names[cy], title);
    plcol0(3);
    plssym(0, 1.6);
    for (long i = 0; i < t->nrows; i++) {
        PLFLT x = t->v[i * t->ncols + cx], y = t->v[i * t->ncols + cy];
        if (isfinite(x) && isfinite(y)) plpoin(1, &x, &y, 17);
    }
    plend1();
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Half the width of a map cell along column c: half the smallest gap between its distinct
 * values on a grid (few distinct values), else the range over 3 sqrt(n) (random designs). */
static double half_cell(const std_table *t, int c, double lo, double hi)
{
    long n = t->nrows, k = 0;
    double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
    double fallback = (hi - lo) / (3.0 * ceil(sqrt((double)(n > 0 ? n : 1))));
    if (!v) return fallback;
    for (long i = 0; i < n; i++)
        if (isfinite(t->v[i * t->ncols + c])) v[k++] = t->v[i * t->ncols + c];
    qsort(v, (size_t)k, sizeof *v, cmp_double);
    long distinct = k > 0;
    double gap = HUGE_VAL;
    for (long i = 1; i < k; i++)
        if (v[i] > v[i - 1]) {
            distinct++;
            gap = fmin(gap, v[i] - v[i - 1]);
        }
    free(v);
    return distinct > 1 && distinct * 2 <= k ? 0.5 * gap : fallback;
}

/* A map of column cz over columns cx, cy: every run a coloured square, with a colour bar. */
static int map2(const std_table *t, int cx, int cy, int cz, const char *png, const char *title, char *err, size_t len)
{
    double xlo, xhi, ylo, yhi, zlo, zhi;
    range(t->v + cx, t->nrows, t->ncols, &xlo, &xhi);
    range(t->v + cy, t->nrows, t->ncols, &ylo, &yhi);
    range(t->v + cz, t->nrows, t->ncols, &zlo, &zhi);
    double hx = half_cell(t, cx, xlo, xhi), hy = half_cell(t, cy, ylo, yhi);
    double mx = fmax(hx, 0.03 * (xhi - xlo)), my = fmax(hy, 0.03 * (yhi - ylo));
    if (page_start(png, err, len)) return -1;
    plcol0(1);
    pladv(0);
    plvpor(0.13, 0.8, 0.12, 0.9);
    plwind(xlo - mx, xhi + mx, ylo - my, yhi + my);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab(t->names[cx], t->names[cy], title);
    plspal1("cmap1_blue_red.pal", 1);
    long n = t->nrows;
    for (long i = 0; i < n; i++) {
        double x = t->v[i * t->ncols + cx], y = t->v[i * t->ncols + cy], z = t->v[i * t->ncols + cz];
        if (!isfinite(x) || !isfinite(y)) continue;
        if (!isfinite(z)) continue; /* failed runs: crosses, drawn on top below */
        plcol1((z - zlo) / (zhi - zlo));
        PLFLT bx[4] = {x - hx, x - hx, x + hx, x + hx}, by[4] = {y - hy, y + hy, y + hy, y - hy};
        plfill(4, bx, by);
    }
    plcol0(1);
    plssym(0, 1.4);
    for (long i = 0; i < n; i++) {
        PLFLT px = t->v[i * t->ncols + cx], py = t->v[i * t->ncols + cy];
        if (isfinite(px) && isfinite(py) && !isfinite(t->v[i * t->ncols + cz])) plpoin(1, &px, &py, 5);
    }
    PLFLT cw, ch;
    PLINT opts[] = {PL_COLORBAR_GRADIENT};
    PLINT lopt[] = {PL_COLORBAR_LABEL_RIGHT};
    const char *labels[] = {t->names[cz]};
    PLINT nax[] = {0};
    const char *axo[] = {"bcvtm"};
    PLFLT tick[] = {0};
    PLINT sub[] = {0};
    PLFLT vals0[] = {zlo, zhi};
    const PLFLT *vals[] = {vals0};
    PLINT nv[] = {2};
    plcol0(1);
    plcolorbar(&cw, &ch, PL_COLORBAR_GRADIENT, PL_POSITION_RIGHT, 0.03, 0, 0.04, 0.78, 0, 1, 1, 0, 0, 0, 0,
               1, lopt, labels, 1, axo, tick, sub, nv, vals);
    (void)opts;
    (void)nax;
    plend1();
    return 0;
}

int std_sweep_plots(const std_sweep *sw, const char *dir, char *err, size_t len)
{
    if (!sw->hist[0] && !sw->scatter[0][0] && !sw->heatmap[0][0]) return 0;
    char path[1200], png[1400], title[300];
    snprintf(path, sizeof path, "%s/results.csv", dir);
    std_table t;
    if (std_table_read(path, &t, err, len)) return -1;
    int made = 0, rc = 0;
    if (sw->hist[0]) {
        int c = std_table_col(&t, sw->hist);
        double *col = malloc((size_t)(t.nrows > 0 ? t.nrows : 1) * sizeof *col);
        for (long i = 0; col && i < t.nrows; i++) col[i] = t.v[i * t.ncols + c];
        snprintf(png, sizeof png, "%s/hist_%s.png", dir, sw->hist);
        snprintf(title, sizeof title, "%s: %s", sw->name, sw->hist);
        if (col && std_plot_histogram(png, title, sw->hist, col, t.nrows, 0, err, len) == 0) made++;
        else rc = -1;
        free(col);
    }
    if (sw->scatter[0][0] && rc == 0) {
        snprintf(png, sizeof png, "%s/scatter_%s_%s.png", dir, sw->scatter[1], sw->scatter[0]);
        snprintf(title, sizeof title, "%s: %s against %s", sw->name, sw->scatter[1], sw->scatter[0]);
        if (scatter(&t, std_table_col(&t, sw->scatter[0]), std_table_col(&t, sw->scatter[1]), png, title, err, len) == 0) made++;
        else rc = -1;
    }
    if (sw->heatmap[0][0] && rc == 0) {
        snprintf(png, sizeof png, "%s/map_%s.png", dir, sw->heatmap[2]);
        snprintf(title, sizeof title, "%s: %s", sw->name, sw->heatmap[2]);
        if (map2(&t, std_table_col(&t, sw->heatmap[0]), std_table_col(&t, sw->heatmap[1]),
                 std_table_col(&t, sw->heatmap[2]), png, title, err, len) == 0) made++;
        else rc = -1;
    }
    std_table_free(&t);
    return rc ? -1 : made;
}
