/* One run of a sweep and its figures (std_run.h): a copy of the base scene with the row's
 * values set by key, run through the public API with the results writer attached (for
 * summary.json) and an observer that reduces the timeseries columns as the samples come. */
#define _POSIX_C_SOURCE 200809L
#include "study/std_run.h"
#include "summary_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Running reductions of the column figures. */
typedef struct fig_acc {
    const std_sweep *sw;
    double *val;      /* per figure: max, min, max_abs, sum, sum of squares, final, time above */
    double *sum, *sumsq, *prev_t, *prev_v;
    long *count;
} fig_acc;

static int observe(const scn_sensors *s, void *user)
{
    fig_acc *a = user;
    for (int k = 0; k < a->sw->nfigures; k++) {
        const std_figure *f = &a->sw->figures[k];
        if (f->from_summary || s->t < f->t_from - 1e-12 || s->t > f->t_to + 1e-12) continue;
        double v = scn_sensor_value(s, f->column) * f->scale;
        switch (f->reduce) {
        case STD_RED_MAX: if (!(v <= a->val[k])) a->val[k] = v; break;
        case STD_RED_MIN: if (!(v >= a->val[k])) a->val[k] = v; break;
        case STD_RED_MAX_ABS: if (!(fabs(v) <= a->val[k])) a->val[k] = fabs(v); break;
        case STD_RED_FINAL: a->val[k] = v; break;
        case STD_RED_MEAN: case STD_RED_RMS: a->sum[k] += v; a->sumsq[k] += v * v; break;
        case STD_RED_TIME_ABOVE: /* the interval to this sample counts if it started above */
            if (a->count[k] > 0 && a->prev_v[k] > f->bound) a->val[k] += s->t - a->prev_t[k];
            break;
        }
        a->prev_t[k] = s->t;
        a->prev_v[k] = v;
        a->count[k]++;
    }
    return 0;
}

static void acc_finish(fig_acc *a, double *fig)
{
    for (int k = 0; k < a->sw->nfigures; k++) {
        const std_figure *f = &a->sw->figures[k];
        if (f->from_summary) continue;
        long n = a->count[k];
        if (n == 0) fig[k] = NAN; /* the window saw no sample */
        else if (f->reduce == STD_RED_MEAN) fig[k] = a->sum[k] / n;
        else if (f->reduce == STD_RED_RMS) fig[k] = sqrt(a->sumsq[k] / n);
        else fig[k] = a->val[k];
    }
}

static void set_failure(std_outcome *o, const scn_error *e, const char *what)
{
    char m[1200];
    o->status = e->status ? e->status : SCN_ERR_INTERNAL;
    snprintf(o->message, sizeof o->message, "%s%s", what, scn_error_format(e, m, sizeof m));
}

int std_run_one(const std_sweep *sw, const double *x, long index, const char *dir, std_outcome *o)
{
    (void)index;
    int nf = sw->nfigures;
    o->status = 0;
    o->message[0] = '\0';
    for (int k = 0; k < nf; k++) o->figures[k] = NAN;
    scn_error e;
    scn_error_clear(&e);
    scn_scene *sc = scn_scene_copy(sw->base);
    double *buf = calloc((size_t)(nf > 0 ? nf : 1) * 5, sizeof *buf);
    long *count = calloc((size_t)(nf > 0 ? nf : 1), sizeof *count);
    if (!sc || !buf || !count) {
        o->status = SCN_ERR_NOMEM;
        snprintf(o->message, sizeof o->message, "out of memory");
        goto done;
    }
    for (int j = 0; j < sw->nparams; j++) {
        if (scn_scene_set(sc, sw->params[j].key, x[j], &e)) {
            set_failure(o, &e, "");
            goto done;
        }
    }
    /* Only summary.json is needed; the plots also must stay off (PLplot is not thread-safe). */
    static const char *const off[] = {"output.timeseries", "output.events", "output.plots", "output.frames"};
    for (size_t i = sw->keep_runs ? 2 : 0; i < sizeof off / sizeof off[0]; i++) scn_scene_set(sc, off[i], 0, NULL);
    scn_scene_set(sc, "output.summary", 1, NULL);
    fig_acc acc = {sw, buf, buf + nf, buf + 2 * nf, buf + 3 * nf, buf + 4 * nf, count};
    for (int k = 0; k < nf; k++) {
        std_reduce r = sw->figures[k].reduce;
        acc.val[k] = r == STD_RED_MAX ? -INFINITY : r == STD_RED_MIN ? INFINITY : 0.0;
    }
    scn_results *res = scn_results_open(sc, dir, &e);
    if (!res) {
        set_failure(o, &e, "");
        goto done;
    }
    scn_sim *sim = scn_sim_create(sc, &e);
    if (!sim) {
        set_failure(o, &e, "");
        scn_results_close(res, NULL, e.status, o->message, 0, NULL);
        goto done;
    }
    scn_sim_set_results(sim, res);
    scn_sim_set_observer(sim, observe, &acc);
    int rc = scn_sim_run_until(sim, sw->until, &e);
    if (rc) set_failure(o, &e, "");
    scn_error ce;
    if (scn_results_close(res, sim, rc, o->message, 0.0, &ce) && !rc) set_failure(o, &ce, "results: ");
    scn_sim_destroy(sim);
    if (o->status) goto done;
    acc_finish(&acc, o->figures);
    char path[1100];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    std_summary_figures(sw->figures, nf, path, o->figures, o->message, sizeof o->message);
    if (o->message[0]) o->status = SCN_ERR_INPUT;
done:
    if (o->status) /* one row per line: no line breaks in a message */
        for (char *p = o->message; *p; p++)
            if (*p == '\n' || *p == '\r') *p = ' ';
    free(buf);
    free(count);
    scn_scene_free(sc);
    return o->status;
}

/* A message as one CSV field. */
static int csv_field(char *buf, size_t len, const char *s)
{
    size_t k = 0;
    if (k < len) buf[k++] = '"';
    for (; *s && k + 2 < len; s++) {
        if (*s == '"') buf[k++] = '"';
        buf[k++] = *s;
    }
    if (k + 1 >= len) return -1;
    buf[k++] = '"';
    buf[k] = '\0';
    return (int)k;
}

int std_row_format(const std_sweep *sw, long index, const double *x, const std_outcome *o,
                   char *buf, size_t len)
{
    size_t k = (size_t)snprintf(buf, len, "%ld", index);
    for (int j = 0; j < sw->nparams && k < len; j++) k += (size_t)snprintf(buf + k, len - k, ",%.17g", x[j]);
    if (k + 2 >= len) return -1;
    k += (size_t)snprintf(buf + k, len - k, ",%s,", o->status ? scn_status_name(o->status) : "ok");
    int w = csv_field(buf + k, len - k, o->message);
    if (w < 0) return -1;
    k += (size_t)w;
    for (int i = 0; i < sw->nfigures && k < len; i++)
        k += isfinite(o->figures[i]) ? (size_t)snprintf(buf + k, len - k, ",%.17g", o->figures[i])
                                     : (size_t)snprintf(buf + k, len - k, ",");
    if (k + 2 >= len) return -1;
    buf[k++] = '\n';
    buf[k] = '\0';
    return (int)k;
}

int std_header_format(const std_sweep *sw, char *buf, size_t len)
{
    size_t k = (size_t)snprintf(buf, len, "index");
    for (int j = 0; j < sw->nparams && k < len; j++) k += (size_t)snprintf(buf + k, len - k, ",%s", sw->params[j].name);
    if (k < len) k += (size_t)snprintf(buf + k, len - k, ",status,message");
    for (int i = 0; i < sw->nfigures && k < len; i++) k += (size_t)snprintf(buf + k, len - k, ",%s", sw->figures[i].name);
    if (k + 2 >= len) return -1;
    buf[k++] = '\n';
    buf[k] = '\0';
    return (int)k;
}
