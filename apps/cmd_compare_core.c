/* The comparison shared by validate and compare (cmd_compare_core.h). */
#include "cmd_compare_core.h"

#include <float.h>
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
    int n = 0;
    group(&g[n++], "position", "m", "x", "y", "z");
    group(&g[n++], "velocity", "m/s", "vx", "vy", "vz");
    group(&g[n++], "attitude", "rad", "psi", "theta", "phi");
    group(&g[n++], "body_rates", "rad/s", "p", "q", "r");
    group(&g[n++], "joint_angles", "rad", "alpha", "epsilon", NULL);
    group(&g[n++], "joint_rates", "rad/s", "alpha_dot", "epsilon_dot", NULL);
    group(&g[n++], "currents", "A", "i_az", "i_el", NULL);
    group(&g[n++], "energy", "J", "E_kinetic_rel", "E_potential", "E_servo");
    for (int k = 0; k < n; k++) {
        g[k].floor = cmd_cmp_floor_of_unit(g[k].unit);
        /* a flight's position and velocity, its kinetic and potential energy hold large
         * constant parts (5 km, 250 m/s, 3e8 J) that the integrators carry without error */
        g[k].from_start = !strcmp(g[k].name, "position") || !strcmp(g[k].name, "velocity") ||
                          !strcmp(g[k].name, "energy");
    }
    return n;
}

double cmd_cmp_floor_of_unit(const char *unit)
{
    /* 1 mm, 1 urad (0.2 arcsec), 10 urad/s, 0.1 mA, 0.1 mV, 1 mJ, 1 mW, 1 mN m, 1 us ... */
    static const struct { const char *unit; double floor; } t[] = {
        {"m", 1e-3},    {"km", 1e-6},  {"m/s", 1e-3}, {"m/s^2", 1e-3}, {"rad", 1e-6},
        {"rad/s", 1e-5}, {"rad/s^2", 1e-4}, {"deg", 1e-4}, {"deg/s", 1e-3}, {"A", 1e-4},
        {"V", 1e-4},    {"J", 1e-3},   {"W", 1e-3},   {"N m", 1e-3},  {"N", 1e-3},
        {"s", 1e-6},    {"1", 1e-9}};
    for (size_t k = 0; unit && k < sizeof t / sizeof t[0]; k++)
        if (!strcmp(unit, t[k].unit)) return t[k].floor;
    return 0;
}

int cmd_cmp_sidecar_unit(const char *csv_path, const char *name, char *unit, size_t len)
{
    char path[1200], line[1024];
    rnd_csv_units_path(csv_path, path, sizeof path);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    int found = -1;
    size_t n = strlen(name);
    while (found && fgets(line, sizeof line, f)) /* column,unit,"description" */
        if (!strncmp(line, name, n) && line[n] == ',') {
            const char *u = line + n + 1;
            size_t ul = strcspn(u, ",\r\n");
            snprintf(unit, len, "%.*s", (int)ul, u);
            found = 0;
        }
    fclose(f);
    return found;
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
    double a_end, b0, b_end; /* a's last time, b's first and last */
    double da, db;           /* each run's sample interval (mean) */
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
    s->a_end = rnd_table_at(ta, n - 1, tca);
    s->b0 = tb->nrows ? rnd_table_at(tb, 0, tcb) : NAN;
    s->b_end = tb->nrows ? rnd_table_at(tb, tb->nrows - 1, tcb) : NAN;
    const double da = n > 1 ? (s->a_end - rnd_table_at(ta, 0, tca)) / (double)(n - 1) : 0.0;
    const double db = tb->nrows > 1 ? (s->b_end - s->b0) / (double)(tb->nrows - 1) : 0.0;
    s->da = da;
    s->db = db;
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

static int plot_group(const char *dir, const cmd_cmp_group *g, int changes, series3 *s, int ns,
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
    snprintf(ytop, sizeof ytop, changes ? "%s - at t = 0 (%s)" : "%s (%s)", g->name, unit);
    snprintf(ybot, sizeof ybot, "%s - %s (%s)", la, lb, unit);
    snprintf(title, sizeof title, "%s: %s (solid) and %s (dashed)", g->name, la, lb);
    rnd_axes ax[2] = {{.title = title, .ylabel = ytop, .curves = top, .ncurves = nt},
                      {.xlabel = "t (s)", .ylabel = ybot, .curves = bot, .ncurves = nb, .shared_x = 1}};
    snprintf(path, sizeof path, "%s/%s.png", dir, g->name);
    return rnd_plot_axes(path, 1000, 720, ax, 2, err, errlen);
}

/* Whether one run ends before the other. Two runs sampled up to the same time T each end
 * within their own sample interval d before it (T - d < end <= T), so the one that ends
 * first is short only if it ends more than its own interval before the other: the same
 * --until at 333 Hz and 1 kHz ends together, a 1 kHz run 0.8 s shorter than a 1 Hz one
 * does not. */
int cmd_cmp_one_ends_first(double a_end, double da, double b_end, double db)
{
    const double slack = 1e-9 * fmax(1.0, fmax(fabs(a_end), fabs(b_end)));
    const double own = a_end < b_end ? da : db;
    return fabs(a_end - b_end) > own + slack;
}

static int one_ends_first(const cmd_cmp_row *r)
{
    return cmd_cmp_one_ends_first(r->a_end, r->da, r->b_end, r->db);
}

/* Whether t lies within [b0, b_end] (the interpolation's slack). */
static int in_span(const series3 *s, double t)
{
    const double slack = 1e-9 * fmax(1.0, fabs(t));
    return t >= s->b0 - slack && t <= s->b_end + slack;
}

static double tolerance_of(const cmd_cmp_tol *tol, const cmd_cmp_group *g, double scale, double *floor)
{
    *floor = NAN;
    if (tol->kind == CMD_CMP_TOL_SOLVER) return cmd_cmp_tolerance(tol->rtol, tol->atol, scale);
    if (tol->kind != CMD_CMP_TOL_RELATIVE) return NAN;
    *floor = tol->atol >= 0 ? tol->atol : g->floor;
    return tol->rtol * scale + *floor;
}

int cmd_cmp_run(const rnd_table *a, const rnd_table *e_a, const rnd_table *b, const rnd_table *e_b,
                const cmd_cmp_group *groups, int ngroups, const cmd_cmp_tol *tol,
                const char *plot_dir, const char *label_a, const char *label_b, cmd_cmp_row *rows,
                char *err, size_t errlen)
{
    int over = 0;
    for (int gi = 0; gi < ngroups; gi++) {
        const cmd_cmp_group *g = &groups[gi];
        cmd_cmp_row *r = &rows[gi];
        memset(r, 0, sizeof *r);
        r->group = g;
        r->tol = r->floor = NAN;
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
        /* each column against its own tolerance (its own scale) over the span both runs
         * cover; the row shows the column nearest to (or furthest over) its tolerance */
        double worst = -1;
        const int changes = present && g->from_start && tol->kind == CMD_CMP_TOL_SOLVER;
        for (int k = 0; k < g->ncols && changes; k++) /* x(t) - x(0) in both runs */
            for (size_t i = s[k].n; i-- > 0;) {
                s[k].a[i] -= s[k].a[0];
                s[k].b[i] -= s[k].b[0];
                s[k].d[i] = s[k].a[i] - s[k].b[i];
            }
        for (int k = 0; k < g->ncols && present; k++) {
            double scale = 0, dmax = 0, tmax = NAN, t_from = NAN, t_to = NAN, t_bad = NAN;
            int common = 0, bad = 0;
            for (size_t i = 0; i < s[k].n; i++) {
                if (!in_span(&s[k], s[k].t[i])) continue; /* one run ended (or began) first */
                if (!common++) t_from = s[k].t[i];
                t_to = s[k].t[i];
                if (!isfinite(s[k].a[i]) || !isfinite(s[k].b[i])) {
                    if (!bad++) t_bad = s[k].t[i];
                    continue;
                }
                scale = fmax(scale, fmax(fabs(s[k].a[i]), fabs(s[k].b[i])));
                double d = fabs(s[k].d[i]);
                if (d > dmax || isnan(tmax)) {
                    dmax = d;
                    tmax = s[k].t[i];
                }
            }
            double fl, tl = tolerance_of(tol, g, scale, &fl);
            /* no common sample, then non-finite values, rank first */
            double ratio = !common ? HUGE_VAL : bad ? DBL_MAX : !isnan(tl) ? (tl > 0 ? dmax / tl : dmax > 0 ? DBL_MAX / 2 : 0) : dmax;
            if (ratio > worst) {
                worst = ratio;
                r->common = common;
                r->nonfinite = bad;
                r->t_nonfinite = t_bad;
                r->max_abs = dmax;
                r->t_at = tmax;
                r->scale = scale;
                r->tol = tl;
                r->floor = fl;
                r->t_from = t_from;
                r->t_to = t_to;
                r->a_start = s[k].n ? s[k].t[0] : NAN;
                r->b_start = s[k].b0;
                r->a_end = s[k].a_end;
                r->b_end = s[k].b_end;
                r->da = s[k].da;
                r->db = s[k].db;
                snprintf(r->column, sizeof r->column, "%s", g->cols[k]);
            }
        }
        if (present && tol->kind != CMD_CMP_TOL_NONE) {
            int short_span = r->common && one_ends_first(r);
            r->over = !r->common || r->nonfinite || !(r->max_abs <= r->tol) || (tol->same_span && short_span);
            over += r->over;
        } else if (!present && tol->kind == CMD_CMP_TOL_SOLVER) {
            /* validate writes every group on both engines: one missing is a failure, not a pass */
            r->over = 1;
            over++;
        }
        int rc = present && plot_dir ? plot_group(plot_dir, g, changes, s, g->ncols, label_a, label_b, err, errlen) : 0;
        for (int k = 0; k < g->ncols; k++) series_free(&s[k]);
        if (rc < 0) return -1;
    }
    return over;
}

/* What a row adds to its figures: no common time, non-finite values, and (span) a shorter
 * run. */
static void row_note(const cmd_cmp_row *r, int span, char *buf, size_t len)
{
    buf[0] = '\0';
    if (!r->present) snprintf(buf, len, "not in both runs");
    else if (!r->common) snprintf(buf, len, "no common time: A spans t = %.6g to %.6g s, B %.6g to %.6g s", r->a_start,
                                   r->a_end, r->b_start, r->b_end);
    else {
        size_t k = 0;
        if (r->nonfinite)
            k = (size_t)snprintf(buf, len, "%d non-finite samples from t = %.6g s, left out of max |diff|",
                                 r->nonfinite, r->t_nonfinite);
        if (span && k < len && one_ends_first(r))
            snprintf(buf + k, len - k, "%scompared to t = %.6g s: %s ends first (A at %.6g s, B at %.6g s)",
                     k ? "; " : "", r->t_to, r->a_end < r->b_end ? "A" : "B", r->a_end, r->b_end);
    }
}

void cmd_cmp_print(FILE *out, const char *scene, const cmd_cmp_row *rows, int n)
{
    if (scene) fprintf(out, "%s\n", scene);
    fprintf(out, "  %-13s %-7s %-13s %12s %10s %12s  %s\n", "group", "unit", "column", "max |diff|",
            "at t (s)", "tolerance", "");
    for (int i = 0; i < n; i++) {
        const cmd_cmp_row *r = &rows[i];
        const char *unit = r->group->unit[0] ? r->group->unit : "-";
        char note[160];
        row_note(r, 0, note, sizeof note); /* the span: the caller's heading says it */
        if (!r->present || !r->common) { /* no difference to show: never a NaN */
            fprintf(out, "  %-13s %-7s %-13s %12s %10s %12s  %s(%s)\n", r->group->name, unit,
                    r->present ? r->column : "-", "-", "-", "-", r->over ? "OVER " : "", note);
            continue;
        }
        char tol[32] = "-";
        if (!isnan(r->tol)) snprintf(tol, sizeof tol, "%.3g", r->tol);
        fprintf(out, "  %-13s %-7s %-13s %12.3e %10.4g %12s  %s%s%s%s%s\n", r->group->name, unit,
                r->column[0] ? r->column : r->group->cols[0], r->max_abs, r->t_at, tol,
                isnan(r->tol) ? "" : r->over ? "OVER" : "ok", note[0] && !isnan(r->tol) ? " " : "",
                note[0] ? "(" : "", note, note[0] ? ")" : "");
    }
}

int cmd_cmp_csv_header(FILE *csv, const char *path, char *err, size_t errlen)
{
    /* one row per signal group: the differences are in the unit the row names */
    static const rnd_csv_column cols[] = {
        {"scene", "-", "scene file (validate; empty in compare)"},
        {"group", "-", "signal group"},
        {"unit", "-", "the unit of this row's max_abs_diff, scale and tolerance"},
        {"column", "-", "the group's column nearest its tolerance (the largest difference when none was asked)"},
        {"max_abs_diff", "row's unit", "largest |A - B| of that column over the run (validate: of the changes from t = 0 for position, velocity, energy)"},
        {"t", "s", "time of the largest difference"},
        {"scale", "row's unit", "largest |value| of that column in either run"},
        {"tolerance", "row's unit", "allowed difference; empty when none was asked"},
        {"pass", "1", "1 within the tolerance, 0 over it"},
        {"t_from", "s", "start of the compared span: the times both runs cover"},
        {"t_to", "s", "end of the compared span (the shorter run's end when one ends first)"},
        {"note", "-", "why figures are missing or partial: no common time, non-finite values"}};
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
        char note[160];
        row_note(r, 1, note, sizeof note);
        if (!r->present || !r->common) { /* empty figures, never NaN */
            fprintf(csv, "%s,%s,%s,%s,,,,,%s,,,\"%s\"\n", scene ? scene : "", r->group->name, r->group->unit,
                    r->present ? r->column : "", r->present && !isnan(r->tol) ? "0" : "", note);
            continue;
        }
        fprintf(csv, "%s,%s,%s,%s,%.17g,%.17g,%.17g,", scene ? scene : "", r->group->name,
                r->group->unit, r->column, r->max_abs, r->t_at, r->scale);
        if (isnan(r->tol)) fprintf(csv, ",,");
        else fprintf(csv, "%.17g,%d,", r->tol, !r->over);
        fprintf(csv, "%.17g,%.17g,\"%s\"\n", r->t_from, r->t_to, note);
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
