/* The units sidecars of a sweep's and a tune's tables (results.csv, journal.csv ->
 * results.units.csv, journal.units.csv, render/csv.h): a parameter's unit is its scene key's
 * (the schema table, as `scansim scene keys` lists it; "deg" for a key given as key_deg), a
 * reduction's that of its timeseries column (scaled as the figure says), a summary.json
 * figure's and a tune judge's from the unit its name ends in (peak_error_deg, settling_s). */
#define _POSIX_C_SOURCE 200809L
#include "units_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/csv.h"
#include "scansim/scansim.h"
#include "scansim/units.h"

/* "rad..." as "deg..." (rad/s -> deg/s); anything else unchanged. */
static void in_degrees(const char *unit, char *out, size_t len)
{
    if (!strncmp(unit, "rad", 3)) snprintf(out, len, "deg%s", unit + 3);
    else snprintf(out, len, "%s", unit);
}

void std_key_unit(const char *key, char *out, size_t len)
{
    char k[200];
    size_t n = 0;
    for (const char *p = key; *p && n + 1 < sizeof k; p++) { /* drop [i] indices */
        if (*p == '[') {
            while (*p && *p != ']') p++;
            if (!*p) break;
            continue;
        }
        k[n++] = *p;
    }
    k[n] = '\0';
    int deg = n > 4 && !strcmp(k + n - 4, "_deg");
    if (deg) k[n - 4] = '\0';
    const char *unit = NULL;
    char *steps = strstr(k, ".steps.");
    if (steps) /* a step of a demand: its time or its angle */
        unit = !strcmp(steps + 7, "t") ? "s" : "rad";
    for (int i = 0, count = scn_scene_key_count(); !unit && i < count; i++) {
        scn_key_info info;
        if (scn_scene_key_info(i, &info) == 0 && !strcmp(info.key, k)) unit = info.unit[0] ? info.unit : "-";
    }
    if (!unit) unit = "-";
    if (deg) in_degrees(unit, out, len);
    else snprintf(out, len, "%s", unit);
}

void std_name_unit(const char *name, char *out, size_t len)
{
    static const struct { const char *suffix, *unit; } suffixes[] = {
        {"_rad2_s", "rad^2 s"}, {"_deg_s", "deg s"}, {"_pct", "%"}, {"_deg", "deg"}, {"_db", "dB"},
        {"_hz", "Hz"}, {"_A", "A"}, {"_J", "J"}, {"_W", "W"}, {"_s", "s"}};
    const char *last = strrchr(name, '.');
    last = last ? last + 1 : name;
    size_t n = strlen(last);
    for (size_t i = 0; i < sizeof suffixes / sizeof suffixes[0]; i++) {
        size_t m = strlen(suffixes[i].suffix);
        if (n > m && !strcmp(last + n - m, suffixes[i].suffix)) {
            snprintf(out, len, "%s", suffixes[i].unit);
            return;
        }
    }
    /* a member of a section named with its unit (energy_J.kinetic) */
    const char *sec = strchr(name, '.');
    if (sec && sec - name > 2 && !strncmp(sec - 2, "_J", 2)) snprintf(out, len, "J");
    else snprintf(out, len, "1");
}

void std_figure_unit(const std_figure *f, char *out, size_t len)
{
    if (f->from_summary) {
        std_name_unit(f->summary, out, len);
        return;
    }
    scn_sensor_info info;
    const char *base = scn_sensor_info_get(f->column, &info) == 0 ? info.unit : "-";
    if (f->reduce == STD_RED_TIME_ABOVE) base = "s";
    if (f->scale == 1.0 || f->reduce == STD_RED_TIME_ABOVE) snprintf(out, len, "%s", base);
    else if (fabs(f->scale - SCN_R2D) < 1e-9 * SCN_R2D && !strncmp(base, "rad", 3)) in_degrees(base, out, len);
    else snprintf(out, len, "(1/%.17g) %s", f->scale, base); /* the value is x scale */
}

/* The columns' units, as text kept in units[][48]. */
typedef struct unit_table {
    rnd_csv_column *cols;
    char (*units)[48];
    int n, cap;
} unit_table;

static void add(unit_table *t, const char *name, const char *unit, const char *description)
{
    if (t->n >= t->cap) return;
    snprintf(t->units[t->n], sizeof t->units[t->n], "%s", unit);
    t->cols[t->n] = (rnd_csv_column){name, t->units[t->n], description};
    t->n++;
}

static int table_init(unit_table *t, int cap)
{
    t->n = 0;
    t->cap = cap;
    t->cols = calloc((size_t)cap, sizeof *t->cols);
    t->units = calloc((size_t)cap, sizeof *t->units);
    return t->cols && t->units ? 0 : -1;
}

static int table_write(unit_table *t, const char *csv_path, char *err, size_t len)
{
    int rc = t->cols && t->units ? rnd_csv_write_units(csv_path, t->cols, t->n, err, len) : -1;
    if (!t->cols || !t->units) snprintf(err, len, "%s: out of memory", csv_path);
    free(t->cols);
    free(t->units);
    return rc;
}

static void add_params(unit_table *t, const std_param *params, int n)
{
    char unit[48];
    for (int i = 0; i < n; i++) {
        std_key_unit(params[i].key, unit, sizeof unit);
        add(t, params[i].name, unit, params[i].key); /* described by its scene key */
    }
}

int std_sweep_write_units(const std_sweep *sw, const char *csv_path, char *err, size_t len)
{
    unit_table t;
    char unit[48];
    if (table_init(&t, 3 + sw->nparams + sw->nfigures) < 0) return table_write(&t, csv_path, err, len);
    add(&t, "index", "1", "row of the design");
    add_params(&t, sw->params, sw->nparams);
    add(&t, "status", "-", "ok, or the error code of a failed run");
    add(&t, "message", "-", "why a run failed");
    static const char *const reductions[] = {"max", "min", "max_abs", "mean", "rms", "final", "time_above"};
    char (*what)[160] = calloc((size_t)(sw->nfigures ? sw->nfigures : 1), sizeof *what);
    for (int i = 0; what && i < sw->nfigures; i++) {
        const std_figure *f = &sw->figures[i];
        scn_sensor_info info;
        if (f->from_summary) snprintf(what[i], sizeof what[i], "summary.json %s", f->summary);
        else snprintf(what[i], sizeof what[i], "%s of timeseries column %s",
                      (unsigned)f->reduce < 7 ? reductions[f->reduce] : "reduction",
                      scn_sensor_info_get(f->column, &info) == 0 ? info.name : "?");
        std_figure_unit(f, unit, sizeof unit);
        add(&t, f->name, unit, what[i]);
    }
    if (!what) t.n = 0; /* out of memory: table_write reports it */
    int rc = t.n ? table_write(&t, csv_path, err, len) : -1;
    if (!t.n) {
        free(t.cols), free(t.units);
        snprintf(err, len, "%s: out of memory", csv_path);
    }
    free(what);
    return rc;
}

int std_tune_write_units(const std_tune *tu, const char *csv_path, char *err, size_t len)
{
    unit_table t;
    int nfig = std_tune_figure_offsets(tu, NULL);
    if (table_init(&t, 6 + tu->nparams + nfig) < 0) return table_write(&t, csv_path, err, len);
    /* the judges' figure columns are "judge.figure": kept for the table's lifetime */
    char (*names)[200] = calloc((size_t)(nfig ? nfig : 1), sizeof *names);
    if (!names) {
        free(t.cols), free(t.units);
        snprintf(err, len, "%s: out of memory", csv_path);
        return -1;
    }
    add(&t, "evaluation", "1", "evaluation number");
    add(&t, "phase", "-", "start, global or local");
    add_params(&t, tu->params, tu->nparams);
    add(&t, "status", "-", "ok, or the error code of a failed evaluation");
    add(&t, "message", "-", "why an evaluation failed");
    add(&t, "cost", "1", "the weighted cost");
    add(&t, "violation", "1", "the constraints' total violation (0: feasible)");
    int k = 0;
    char unit[48];
    for (int j = 0; j < tu->njudges; j++) {
        const char *fn[STD_JUDGE_FIGURES_MAX];
        int n = std_judge_figure_names(&tu->judges[j], fn);
        for (int i = 0; i < n && k < nfig; i++, k++) {
            snprintf(names[k], sizeof names[k], "%s.%s", tu->judges[j].name, fn[i]);
            if (tu->judges[j].kind == STD_JUDGE_SCENE) std_figure_unit(&tu->judges[j].figures[i], unit, sizeof unit);
            else std_name_unit(fn[i], unit, sizeof unit);
            add(&t, names[k], unit, "a judge's figure");
        }
    }
    int rc = table_write(&t, csv_path, err, len);
    free(names);
    return rc;
}
