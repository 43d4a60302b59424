/* The results files of a run (scansim.h, "results files"): scene.resolved.yaml, timeseries.csv,
 * events.csv, summary.json and the plots. Rows are written whole (timeseries.csv in blocks of
 * whole rows, render/csv.h; events.csv flushed as they come), so a run that stops early leaves
 * valid files up to where it stopped; every write is checked. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "error_internal.h"
#include "render/csv.h"
#include "results_internal.h"
#include "samples_internal.h"
#include "scene/scene.h"

/* The plots keep at most this many points per column: beyond it every other point is dropped
 * and the stride doubles, so memory stays bounded on long runs (a plot is ~1000 px wide). */
#define PLOT_POINTS_MAX 16384

struct scn_results {
    char dir[512];
    char scene_file[512];
    char scene_name[128];
    scn_outputs outs;
    rnd_csv *ts;
    FILE *events;
    long rows;
    /* kept columns for the plots */
    double *col[64];
    size_t n, stride, skipped;
    int failed;
    char error[1700];
};

static int fail(scn_results *r, const char *path, const char *what)
{
    r->failed = 1;
    snprintf(r->error, sizeof r->error, "%s: %s", path, what);
    return -1;
}

/* mkdir -p */
static int sim_mkdir_p(const char *path)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

static void results_free(scn_results *r)
{
    if (!r) return;
    rnd_csv_close(r->ts);
    if (r->events) fclose(r->events);
    for (int c = 0; c < sim_sample_count; c++) free(r->col[c]);
    free(r);
}

scn_results *scn_results_open(const scn_scene *scene, const char *dir, scn_error *err)
{
    scn_error_clear(err);
    if (!scene) {
        scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "scene is NULL");
        return NULL;
    }
    scn_results *r = calloc(1, sizeof *r);
    if (!r) {
        scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
        return NULL;
    }
    scn_scene_outputs(scene, &r->outs);
    snprintf(r->dir, sizeof r->dir, "%s", dir ? dir : r->outs.dir);
    snprintf(r->scene_file, sizeof r->scene_file, "%s", scene->file);
    snprintf(r->scene_name, sizeof r->scene_name, "%s", scene->scene);
    r->stride = 1;
    char path[1100];
    if (sim_mkdir_p(r->dir) != 0) {
        scn_error_set(err, SCN_ERR_IO, r->dir, 0, NULL, "cannot create directory: %s", strerror(errno));
        results_free(r);
        return NULL;
    }
    snprintf(path, sizeof path, "%s/scene.resolved.yaml", r->dir);
    if (scn_scene_write(scene, path, err)) {
        results_free(r);
        return NULL;
    }
    if (r->outs.timeseries) {
        const char *names[64];
        for (int c = 0; c < sim_sample_count; c++) names[c] = sim_sample_table[c].name;
        char msg[600];
        snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
        r->ts = rnd_csv_open(path, names, sim_sample_count, msg, sizeof msg);
        if (!r->ts) {
            scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "%s", msg);
            results_free(r);
            return NULL;
        }
    }
    if (r->outs.events) {
        snprintf(path, sizeof path, "%s/events.csv", r->dir);
        r->events = fopen(path, "w");
        if (!r->events || fprintf(r->events, "t,kind,detail\n") < 0 || fflush(r->events) != 0) {
            scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
            results_free(r);
            return NULL;
        }
    }
    return r;
}

const char *scn_results_dir(const scn_results *r) { return r ? r->dir : ""; }

long scn_results_rows(const scn_results *r) { return r ? r->rows : 0; }

int sim_results_failed(const scn_results *r) { return r->failed; }

const char *sim_results_error(const scn_results *r) { return r->error; }

/* Keep one sample for the plots, thinning the kept points when they reach the cap. */
static int keep_for_plots(scn_results *r, const scn_sensors *s)
{
    if (r->skipped + 1 < r->stride && r->n > 0) {
        r->skipped++;
        return 0;
    }
    r->skipped = 0;
    if (!r->col[0]) {
        for (int c = 0; c < sim_sample_count; c++)
            if (!(r->col[c] = malloc(PLOT_POINTS_MAX * sizeof(double)))) return -1;
    }
    if (r->n == PLOT_POINTS_MAX) {
        for (int c = 0; c < sim_sample_count; c++)
            for (size_t i = 0; i < PLOT_POINTS_MAX / 2; i++) r->col[c][i] = r->col[c][2 * i];
        r->n = PLOT_POINTS_MAX / 2;
        r->stride *= 2;
    }
    for (int c = 0; c < sim_sample_count; c++) r->col[c][r->n] = sim_sample_value(s, c);
    r->n++;
    return 0;
}

int sim_results_sample(scn_results *r, const scn_sensors *s)
{
    if (r->failed) return -1;
    if (r->ts) {
        double v[64];
        for (int c = 0; c < sim_sample_count; c++) v[c] = sim_sample_value(s, c);
        if (rnd_csv_row(r->ts, v) < 0) {
            char path[1100];
            snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
            return fail(r, path, strerror(errno ? errno : EIO));
        }
    }
    if (r->outs.plots && keep_for_plots(r, s) < 0) r->outs.plots = 0; /* out of memory: no plots */
    r->rows++;
    return 0;
}

int sim_results_event(scn_results *r, double t, const char *kind, const char *detail)
{
    if (r->failed) return -1;
    if (!r->events) return 0;
    int bad = fprintf(r->events, "%.17g,%s,\"", t, kind) < 0;
    for (const char *p = detail; *p && !bad; p++) bad = fputs(*p == '"' ? "\"\"" : (char[2]){*p, 0}, r->events) < 0;
    bad |= fputs("\"\n", r->events) < 0;
    bad |= fflush(r->events) != 0;
    if (bad) {
        char path[1100];
        snprintf(path, sizeof path, "%s/events.csv", r->dir);
        return fail(r, path, strerror(errno ? errno : EIO));
    }
    return 0;
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fputc('\\', f);
        if ((unsigned char)*s < 0x20) fprintf(f, "\\u%04x", *s);
        else fputc(*s, f);
    }
    fputc('"', f);
}

static int write_summary(const scn_results *r, const char *path, scn_sim *sim, int rc,
                         const char *message, double wall)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    scn_stats st;
    scn_energy e;
    scn_sim_stats(sim, &st);
    int have_e = scn_sim_energy(sim, &e) == 0;
    double t = scn_sim_time(sim);
    fprintf(f, "{\n  \"scene\": ");
    json_string(f, r->scene_file);
    fprintf(f, ",\n  \"engine\": ");
    json_string(f, scn_sim_engine(sim));
    fprintf(f, ",\n  \"status\": \"%s\",\n", rc ? "failed" : "ok");
    fprintf(f, "  \"message\": ");
    json_string(f, message ? message : "");
    fprintf(f, ",\n  \"simulated_time_s\": %.9g,\n  \"wall_time_s\": %.6g,\n", t, wall);
    fprintf(f, "  \"real_time_factor\": %.6g,\n  \"output_rows\": %ld,\n", wall > 0 ? t / wall : 0.0, r->rows);
    fprintf(f, "  \"solver\": {\"integrator\": \"CVODE BDF, dense\", \"steps\": %ld, \"rhs_evals\": %ld, "
               "\"jacobian_evals\": %ld, \"linear_setups\": %ld, \"error_test_failures\": %ld, "
               "\"nonlinear_failures\": %ld, \"mode_switches\": %ld, \"time_events\": %ld, "
               "\"last_step_s\": %.6g}",
            st.steps, st.rhs_evals, st.jac_evals, st.lin_setups, st.err_test_fails,
            st.nonlin_conv_fails, st.root_events, st.time_events, st.last_step);
    if (have_e) {
        double in = e.electrical_in + e.control_work + e.drag_work + e.disturbance_work;
        double change = e.kinetic + e.potential + e.servo_stored - e.initial_total;
        fprintf(f, ",\n  \"energy_J\": {\"kinetic\": %.9g, \"potential\": %.9g, \"servo_stored\": %.9g, "
                   "\"electrical_in\": %.9g, \"control_work\": %.9g, \"drag_work\": %.9g, "
                   "\"disturbance_work\": %.9g, \"dissipated\": %.9g, \"servo_work\": %.9g, "
                   "\"balance_residual\": %.6g}",
                e.kinetic, e.potential, e.servo_stored, e.electrical_in, e.control_work, e.drag_work,
                e.disturbance_work, e.dissipated, e.servo_work, in - e.dissipated - change);
    }
    fprintf(f, "\n}\n");
    int bad = ferror(f);
    return fclose(f) == 0 && !bad ? 0 : -1;
}

int scn_results_close(scn_results *r, scn_sim *sim, int run_status, const char *message,
                      double wall_s, scn_error *err)
{
    scn_error_clear(err);
    if (!r) return SCN_OK;
    int rc = SCN_OK;
    char path[1100];
    snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
    if (r->ts && rnd_csv_close(r->ts) < 0) rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "write failed");
    r->ts = NULL;
    snprintf(path, sizeof path, "%s/events.csv", r->dir);
    if (r->events && fclose(r->events) != 0 && !rc) rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "write failed");
    r->events = NULL;
    if (r->outs.plots && r->n >= 2) { /* plots of what was computed, also after a failure */
        char perr[600];
        if (sim_results_plots(r->dir, r->scene_name, r->col, r->n, perr, sizeof perr) && !rc)
            rc = scn_error_set(err, SCN_ERR_IO, NULL, 0, NULL, "plots: %s", perr);
    }
    snprintf(path, sizeof path, "%s/summary.json", r->dir);
    if (r->outs.summary && sim && write_summary(r, path, sim, run_status, message, wall_s) && !rc)
        rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
    results_free(r);
    return rc;
}
