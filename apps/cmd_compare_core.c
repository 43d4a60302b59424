/* The comparison shared by validate and compare (cmd_compare_core.h). */
#include "cmd_compare_core.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/csv.h"
#include "scansim/units.h"
#include "render/figure.h"

static void group(cmd_cmp_group *g, const char *name, const char *unit, const char *c0,
                  const char *c1, const char *c2)
{
    memset(g, 0, sizeof *g);
    snprintf(g->name, sizeof g->name, "%s", name);
    snprintf(g->unit, sizeof g->unit, "%s", unit);
    const char *c[3] = {c0, c1, c2};
    for (int k = 0; k < 3 && c[k]; k++) snprintf(g->cols[g->ncols++], sizeof g->cols[0], "%s", c[k]);
}

int cmd_cmp_default_groups(cmd_cmp_group *g)
{
    group(&g[0], "position", "m", "x", "y", "z");
    group(&g[1], "attitude", "rad", "psi", "theta", "phi");
    group(&g[2], "joint_angles", "rad", "alpha", "epsilon", NULL);
    group(&g[3], "joint_rates", "rad/s", "alpha_dot", "epsilon_dot", NULL);
    group(&g[4], "currents", "A", "i_az", "i_el", NULL);
    group(&g[5], "energy", "J", "E_kinetic", "E_potential", "E_servo");
    return 6;
}

int cmd_cmp_column_groups(const char *list, cmd_cmp_group *g)
{
    int n = 0;
    const char *p = list;
    while (p && *p) {
        const char *q = strchr(p, ',');
        size_t len = q ? (size_t)(q - p) : strlen(p);
        if (len == 0 || len >= sizeof g[0].cols[0] || n >= CMD_CMP_MAXGROUPS) return -1;
        memset(&g[n], 0, sizeof g[n]);
        snprintf(g[n].name, sizeof g[n].name, "%.*s", (int)len, p);
        snprintf(g[n].cols[0], sizeof g[n].cols[0], "%.*s", (int)len, p);
        g[n].ncols = 1;
        n++;
        p = q ? q + 1 : NULL;
    }
    return n > 0 ? n : -1;
}

double cmd_cmp_tolerance(double rtol, double atol, double scale)
{
    return 1000.0 * (rtol * scale + atol);
}

/* Column name of table t (or of the extra table e), with the table that has it. */
static int find(const rnd_table *t, const rnd_table *e, const char *name, const rnd_table **in,
                double *to_si)
{
    int c = rnd_table_column(t, name, to_si);
    if (c >= 0) {
        *in = t;
        return c;
    }
    c = e ? rnd_table_column(e, name, to_si) : -1;
    *in = e;
    return c;
}

/* Value of column c of table t at time x (linear between rows; NaN outside). */
static double at_time(const rnd_table *t, int tc, int c, double x, size_t *hint)
{
    size_t n = t->nrows, i = *hint;
    if (n == 0) return NAN;
    const double slack = 1e-9 * fmax(1.0, fabs(x));
    while (i + 1 < n && rnd_table_at(t, i + 1, tc) <= x + slack) i++;
    while (i > 0 && rnd_table_at(t, i, tc) > x + slack) i--;
    *hint = i;
    double t0 = rnd_table_at(t, i, tc);
    if (fabs(t0 - x) <= slack) return rnd_table_at(t, i, c);
    if (i + 1 >= n || x < t0) return NAN;
    double t1 = rnd_table_at(t, i + 1, tc), w = (x - t0) / (t1 - t0);
    return (1 - w) * rnd_table_at(t, i, c) + w * rnd_table_at(t, i + 1, c);
}

/* The curves of one group on a common time base: a's times (of the table holding the
 * column), a's values, b's interpolated. Returns the number of points, 0 if absent. */
typedef struct series3 {
    double *t, *a, *b, *d;
    size_t n;
} series3;

static int series_of(const rnd_table *a, const rnd_table *ea, const rnd_table *b,
                     const rnd_table *eb, const char *name, series3 *s)
{
    const rnd_table *ta, *tb;
    double fa = 1, fb = 1;
    int ca = find(a, ea, name, &ta, &fa), cb = find(b, eb, name, &tb, &fb);
    memset(s, 0, sizeof *s);
    if (ca < 0 || cb < 0 || !ta || !tb) return 0;
    int tca = rnd_table_column(ta, "t", NULL), tcb = rnd_table_column(tb, "t", NULL);
    if (tca < 0 || tcb < 0 || ta->nrows == 0) return 0;
    size_t n = ta->nrows;
    s->t = malloc(n * sizeof *s->t);
    s->a = malloc(n * sizeof *s->a);
    s->b = malloc(n * sizeof *s->b);
    s->d = malloc(n * sizeof *s->d);
    if (!s->t || !s->a || !s->b || !s->d) return -1;
    size_t hint = 0;
    for (size_t i = 0; i < n; i++) {
        s->t[i] = rnd_table_at(ta, i, tca);
        s->a[i] = fa * rnd_table_at(ta, i, ca);
        s->b[i] = fb * at_time(tb, tcb, cb, s->t[i], &hint);
        s->d[i] = s->a[i] - s->b[i];
    }
    s->n = n;
    return 1;
}

static void series_free(series3 *s)
{
    free(s->t);
    free(s->a);
    free(s->b);
    free(s->d);
}

/* The plots show angles in degrees, as the run's own plots do (the table keeps the file's rad):
 * the curves of a group in rad or rad/s converted in place, and the unit the plot names. */
static const char *plot_unit(const cmd_cmp_group *g, series3 *s, int ns)
{
    const char *unit = g->unit[0] ? g->unit : "-";
    const char *deg = !strcmp(unit, "rad") ? "deg" : !strcmp(unit, "rad/s") ? "deg/s" : NULL;
    if (!deg) return unit;
    for (int k = 0; k < ns; k++)
        for (size_t i = 0; i < s[k].n; i++) {
            s[k].a[i] *= SCN_R2D;
            s[k].b[i] *= SCN_R2D;
            s[k].d[i] *= SCN_R2D;
        }
    return deg;
}

static int plot_group(const char *dir, const cmd_cmp_group *g, series3 *s, int ns,
                      const char *la, const char *lb, char *err, size_t errlen)
{
    rnd_curve top[2 * CMD_CMP_MAXCOLS], bot[CMD_CMP_MAXCOLS];
    char names[3 * CMD_CMP_MAXCOLS][64];
    int nt = 0, nb = 0;
    for (int k = 0; k < ns; k++) {
        if (!s[k].n) continue;
        /* one legend entry per column: the title says which run is dashed */
        snprintf(names[nt], sizeof names[0], "%s", g->cols[k]);
        top[nt] = (rnd_curve){names[nt], s[k].t, s[k].a, s[k].n, k, RND_LINE, 0};
        nt++;
        top[nt] = (rnd_curve){NULL, s[k].t, s[k].b, s[k].n, k, RND_DASHED, 0};
        nt++;
        snprintf(names[2 * CMD_CMP_MAXCOLS + nb], sizeof names[0], "%s", g->cols[k]);
        bot[nb] = (rnd_curve){names[2 * CMD_CMP_MAXCOLS + nb], s[k].t, s[k].d, s[k].n, k, RND_LINE, 0};
        nb++;
    }
    if (!nt) return 0;
    char ytop[160], ybot[256], title[256], path[1200];
    /* a power of ten the values need is the figure's to write into these labels */
    const char *unit = plot_unit(g, s, ns);
    snprintf(ytop, sizeof ytop, "%s (%s)", g->name, unit);
    snprintf(ybot, sizeof ybot, "%s - %s (%s)", la, lb, unit);
    snprintf(title, sizeof title, "%s: %s (solid) and %s (dashed)", g->name, la, lb);
    rnd_axes ax[2] = {{.title = title, .ylabel = ytop, .curves = top, .ncurves = nt},
                      {.xlabel = "t (s)", .ylabel = ybot, .curves = bot, .ncurves = nb, .shared_x = 1}};
    snprintf(path, sizeof path, "%s/%s.png", dir, g->name);
    return rnd_plot_axes(path, 1000, 720, ax, 2, err, errlen);
}

int cmd_cmp_run(const rnd_table *a, const rnd_table *e_a, const rnd_table *b, const rnd_table *e_b,
                const cmd_cmp_group *groups, int ngroups, double rtol, double atol,
                const char *plot_dir, const char *label_a, const char *label_b, cmd_cmp_row *rows,
                char *err, size_t errlen)
{
    int over = 0;
    for (int gi = 0; gi < ngroups; gi++) {
        const cmd_cmp_group *g = &groups[gi];
        cmd_cmp_row *r = &rows[gi];
        memset(r, 0, sizeof *r);
        r->group = g;
        r->tol = NAN;
        series3 s[CMD_CMP_MAXCOLS];
        int present = 1;
        for (int k = 0; k < g->ncols; k++) {
            int rc = series_of(a, e_a, b, e_b, g->cols[k], &s[k]);
            if (rc < 0) {
                for (int j = 0; j <= k; j++) series_free(&s[j]);
                snprintf(err, errlen, "out of memory");
                return -1;
            }
            present &= rc;
        }
        r->present = present;
        /* each column against its own tolerance (its own scale); the row shows the column
         * nearest to (or furthest over) its tolerance */
        double worst = -1;
        for (int k = 0; k < g->ncols && present; k++) {
            double scale = 0, dmax = 0, tmax = 0;
            for (size_t i = 0; i < s[k].n; i++) {
                scale = fmax(scale, fmax(fabs(s[k].a[i]), fabs(s[k].b[i])));
                double d = fabs(s[k].d[i]);
                if (d > dmax || (isnan(d) && !isnan(dmax))) {
                    dmax = d; /* a NaN (one run ended early) is the largest difference */
                    tmax = s[k].t[i];
                }
            }
            double tol = rtol > 0 ? cmd_cmp_tolerance(rtol, atol, scale) : NAN;
            double ratio = isnan(dmax) ? HUGE_VAL : rtol > 0 ? dmax / tol : dmax;
            if (ratio > worst) {
                worst = ratio;
                r->max_abs = dmax;
                r->t_at = tmax;
                r->scale = scale;
                r->tol = tol;
                snprintf(r->column, sizeof r->column, "%s", g->cols[k]);
            }
        }
        if (present && rtol > 0) {
            r->over = !(r->max_abs <= r->tol);
            over += r->over;
        }
        int rc = present && plot_dir ? plot_group(plot_dir, g, s, g->ncols, label_a, label_b, err, errlen) : 0;
        for (int k = 0; k < g->ncols; k++) series_free(&s[k]);
        if (rc < 0) return -1;
    }
    return over;
}

void cmd_cmp_print(FILE *out, const char *scene, const cmd_cmp_row *rows, int n)
{
    if (scene) fprintf(out, "%s\n", scene);
    fprintf(out, "  %-13s %-7s %-12s %12s %10s %12s  %s\n", "group", "unit", "column", "max |diff|",
            "at t (s)", "tolerance", "");
    for (int i = 0; i < n; i++) {
        const cmd_cmp_row *r = &rows[i];
        if (!r->present) {
            fprintf(out, "  %-13s %-7s %-12s %12s %10s %12s  (not in both runs)\n", r->group->name,
                    r->group->unit, "-", "-", "-", "-");
            continue;
        }
        char tol[32] = "-";
        if (!isnan(r->tol)) snprintf(tol, sizeof tol, "%.3g", r->tol);
        fprintf(out, "  %-13s %-7s %-12s %12.3e %10.4g %12s  %s\n", r->group->name,
                r->group->unit[0] ? r->group->unit : "-",
                r->column[0] ? r->column : r->group->cols[0], r->max_abs, r->t_at, tol,
                isnan(r->tol) ? "" : r->over ? "OVER" : "ok");
    }
}

int cmd_cmp_csv_header(FILE *csv, const char *path, char *err, size_t errlen)
{
    /* one row per signal group: the differences are in the unit the row names */
    static const rnd_csv_column cols[] = {
        {"scene", "-", "scene file (validate; empty in compare)"},
        {"group", "-", "signal group"},
        {"unit", "-", "the unit of this row's max_abs_diff, scale and tolerance"},
        {"column", "-", "timeseries.csv column with the largest difference in the group"},
        {"max_abs_diff", "row's unit", "largest |A - B| of that column over the run"},
        {"t", "s", "time of the largest difference"},
        {"scale", "row's unit", "largest |value| of that column in either run"},
        {"tolerance", "row's unit", "allowed difference; empty when none was asked"},
        {"pass", "1", "1 within the tolerance, 0 over it"}};
    enum { NCOLS = sizeof cols / sizeof cols[0] };
    int bad = 0;
    for (int c = 0; c < NCOLS && !bad; c++) bad = fprintf(csv, c ? ",%s" : "%s", cols[c].name) < 0;
    if (bad || fputc('\n', csv) == EOF) {
        snprintf(err, errlen, "%s: cannot write", path);
        return -1;
    }
    return rnd_csv_write_units(path, cols, NCOLS, err, errlen);
}

void cmd_cmp_csv_rows(FILE *csv, const char *scene, const cmd_cmp_row *rows, int n)
{
    for (int i = 0; i < n; i++) {
        const cmd_cmp_row *r = &rows[i];
        if (!r->present) {
            fprintf(csv, "%s,%s,%s,,,,,,\n", scene ? scene : "", r->group->name, r->group->unit);
            continue;
        }
        fprintf(csv, "%s,%s,%s,%s,%.17g,%.17g,%.17g,", scene ? scene : "", r->group->name,
                r->group->unit, r->column, r->max_abs, r->t_at, r->scale);
        if (isnan(r->tol)) fprintf(csv, ",\n");
        else fprintf(csv, "%.17g,%d\n", r->tol, !r->over);
    }
}

/* events.csv: t,kind,"detail" per line after the header. */
typedef struct event_list {
    double *t;
    char (*kind)[32];
    int n;
} event_list;

static int read_events(const char *path, event_list *ev, char *err, size_t errlen)
{
    memset(ev, 0, sizeof *ev);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open", path);
        return -1;
    }
    char line[2048];
    int cap = 0, first = 1;
    while (fgets(line, sizeof line, f)) {
        if (first) {
            first = 0;
            continue;
        }
        char *comma = strchr(line, ',');
        if (!comma) continue;
        if (ev->n == cap) {
            cap = cap ? 2 * cap : 64;
            double *t = realloc(ev->t, (size_t)cap * sizeof *t);
            char(*k)[32] = t ? realloc(ev->kind, (size_t)cap * sizeof *k) : NULL;
            if (t) ev->t = t;
            if (!t || !k) {
                fclose(f);
                snprintf(err, errlen, "out of memory");
                return -1;
            }
            ev->kind = k;
        }
        ev->t[ev->n] = strtod(line, NULL);
        char *end = strchr(comma + 1, ',');
        snprintf(ev->kind[ev->n], sizeof ev->kind[0], "%.*s", end ? (int)(end - comma - 1) : 31, comma + 1);
        ev->n++;
    }
    fclose(f);
    return 0;
}

int cmd_cmp_events(const char *dir_a, const char *dir_b, double dt_max, FILE *out,
                   double *largest, char *err, size_t errlen)
{
    event_list a, b;
    char path_a[1100], path_b[1100];
    snprintf(path_a, sizeof path_a, "%s/events.csv", dir_a);
    snprintf(path_b, sizeof path_b, "%s/events.csv", dir_b);
    *largest = 0;
    if (read_events(path_a, &a, err, errlen)) return -1;
    if (read_events(path_b, &b, err, errlen)) {
        free(a.t);
        free(a.kind);
        return -1;
    }
    int bad = a.n != b.n;
    if (bad) fprintf(out, "  events: %d against %d\n", a.n, b.n);
    int n = a.n < b.n ? a.n : b.n;
    for (int i = 0; i < n; i++) {
        double d = fabs(a.t[i] - b.t[i]);
        *largest = fmax(*largest, d);
        if (strcmp(a.kind[i], b.kind[i]) || !(d <= dt_max)) {
            if (!bad) fprintf(out, "  event %d differs: %s at %.6f s against %s at %.6f s\n", i + 1,
                              a.kind[i], a.t[i], b.kind[i], b.t[i]);
            bad = 1;
        }
    }
    fprintf(out, "  events: %d, %s, largest time difference %.3g s (tolerance %.3g s)\n", a.n,
            bad ? "DIFFER" : "same sequence", *largest, dt_max);
    free(a.t);
    free(a.kind);
    free(b.t);
    free(b.kind);
    return bad;
}
