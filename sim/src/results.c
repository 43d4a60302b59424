/* The results files of a run (scansim.h, "results files"): scene.resolved.yaml, timeseries.csv,
 * events.csv, summary.json and the plots. Rows are written whole (timeseries.csv in blocks of
 * whole rows, formatted and written on a thread of its writer, render/csv.h; events.csv
 * flushed as they come), so a run that stops early leaves valid files up to where it stopped;
 * every write is checked (a timeseries.csv write that fails shows a few rows later). */
#define _POSIX_C_SOURCE 200809L
#include "scansim/units.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "error_internal.h"
#include "mission/msn_phase.h"
#include "render/csv.h"
#include "render/figure.h"
#include "render/files.h"
#include "render/frames.h"
#include "render/keep.h"
#include "results_internal.h"
#include "results_mission.h"
#include "samples_internal.h"
#include "scene/scene.h"
#include "sim_internal.h"

/* The plots keep at most this many rows: beyond, bins of samples, each two rows with every
 * column's extremes (render/keep.h), so memory stays bounded on long runs and no peak is lost
 * (a plot is ~1000 px wide). */
#define PLOT_POINTS_MAX 16384

/* The least part of the time since a step that the response must spend inside the 2 % band at
 * the end to count as settled: SRV_SETTLE_TAIL of servo/rig/srv_metrics.h, the definition of
 * `scansim servo step` and the tune's judges (sim does not link the rig; tests/cli
 * cli_messages.sh checks that the two agree on a limit cycle). */
#define SETTLE_TAIL 0.1

/* The response of one axis to one demand step, followed sample by sample. */
typedef struct step_track {
    double t, from, to;       /* step time (s), angle before and after (rad) */
    double t_end;             /* next step or HUGE_VAL */
    double over;              /* largest excursion past `to`, towards the move (rad) */
    double t10, t90;          /* first times 10 % and 90 % of the move were reached (NaN: not yet) */
    double last_out;          /* last time outside the 2 % band (s) */
    double last_seen;         /* the last sample's time inside [t, t_end) (s) */
    int seen;                 /* samples inside [t, t_end) */
} step_track;

/* The response figures of one axis (summary.json "response"). */
typedef struct axis_response {
    double peak_error, sum_sq_error, peak_current;
    long n;
    int nsteps;
    step_track steps[MSN_MAX_STEPS];
} axis_response;

struct scn_results {
    char dir[512];
    char scene_file[512];
    char scene_name[128];
    scn_outputs outs;
    rnd_csv *ts;
    FILE *events;
    long rows;
    /* kept columns for the plots */
    rnd_keep keep;            /* the rows, in one block: one allocation, one release */
    double *col[64];          /* keep's columns */
    int failed;
    char error[1700];
    axis_response resp[2];
    double peak_pointing;     /* NaN while the pointing error was never defined */
    sim_mission_stats *mission; /* NULL unless the scene runs the mission */
    double t_last;
    rnd_frames *frames;       /* output.frames: the PNG frame writer, else NULL */
    rnd_canvas *canvas;       /* output.plots: the plots' pixels, made ready during the run */
    double r_S[3], beam_half_angle;
    scn_sim *fed_by;          /* the simulation that feeds these results, or NULL */
};

/* Prepare the step responses of an axis whose demand is a list of steps. */
static void response_init(axis_response *r, const msn_axis_demand *d, int steps_demand)
{
    memset(r, 0, sizeof *r);
    if (!steps_demand || d->type != MSN_DEMAND_STEPS) return;
    r->nsteps = d->nsteps;
    for (int k = 0; k < d->nsteps; k++) {
        step_track *st = &r->steps[k];
        st->t = d->steps[k].t;
        st->from = k == 0 ? d->angle : d->steps[k - 1].angle;
        st->to = d->steps[k].angle;
        st->t_end = k + 1 < d->nsteps ? d->steps[k + 1].t : HUGE_VAL;
        st->t10 = st->t90 = NAN;
        st->last_out = st->t;
    }
}

static void response_sample(axis_response *r, double t, double theta, double error, double current)
{
    if (fabs(error) > r->peak_error) r->peak_error = fabs(error);
    if (fabs(current) > r->peak_current) r->peak_current = fabs(current);
    r->sum_sq_error += error * error;
    r->n++;
    for (int k = 0; k < r->nsteps; k++) {
        step_track *st = &r->steps[k];
        double move = st->to - st->from;
        if (t < st->t || t >= st->t_end || move == 0) continue;
        st->seen++;
        st->last_seen = t;
        double progress = (theta - st->from) / move;
        if (isnan(st->t10) && progress >= 0.1) st->t10 = t;
        if (isnan(st->t90) && progress >= 0.9) st->t90 = t;
        double past = (theta - st->to) * (move > 0 ? 1.0 : -1.0);
        if (past > st->over) st->over = past;
        if (fabs(theta - st->to) > 0.02 * fabs(move)) st->last_out = t;
    }
}

static int fail(scn_results *r, const char *path, const char *what)
{
    r->failed = 1;
    snprintf(r->error, sizeof r->error, "%s: %s", path, what);
    return -1;
}


static void results_free(scn_results *r)
{
    if (!r) return;
    rnd_csv_close(r->ts);
    rnd_canvas_destroy(r->canvas);
    rnd_frames_close(r->frames, NULL, NULL, 0);
    if (r->events) fclose(r->events);
    rnd_keep_free(&r->keep);
    free(r->mission);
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
    r->peak_pointing = NAN;
    int axes = scene->demand.mode == SCENE_DEMAND_AXES;
    response_init(&r->resp[0], &scene->demand.azimuth, axes);
    response_init(&r->resp[1], &scene->demand.elevation, axes);
    if (scene->demand.mode == SCENE_DEMAND_MISSION) {
        r->mission = calloc(1, sizeof *r->mission);
        if (!r->mission) {
            scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
            results_free(r);
            return NULL;
        }
        r->mission->active = 1;
        r->mission->beam_half_angle = scene->radar.beam_half_angle;
    }
    char path[1100];
    if (rnd_mkdir_p(r->dir, NULL, 0) != 0) {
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
        /* the columns and their units (timeseries.units.csv) from the sample table */
        rnd_csv_column cols[64];
        for (int c = 0; c < sim_sample_count; c++)
            cols[c] = (rnd_csv_column){sim_sample_table[c].name, sim_sample_table[c].unit,
                                       sim_sample_table[c].description};
        char msg[1300];
        snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
        r->ts = rnd_csv_open_columns(path, cols, sim_sample_count, msg, sizeof msg);
        if (!r->ts) {
            /* the writer says "file: why"; the record names the file apart */
            const char *why = strstr(msg, ": ");
            char file[1200];
            snprintf(file, sizeof file, "%.*s", why ? (int)(why - msg) : (int)strlen(msg), msg);
            scn_error_set(err, SCN_ERR_IO, file, 0, NULL, "%s", why ? why + 2 : msg);
            results_free(r);
            return NULL;
        }
        /* the rows are formatted and written on a thread of the writer's own, beside the
         * simulation (on a second core its ~10 ms for maneuver-hold leave the run's path);
         * if no thread can be started it writes them here, as before */
        (void)rnd_csv_write_in_background(r->ts);
    }
    if (r->outs.plots && (r->canvas = rnd_canvas_create()) != NULL)
        sim_results_plots_prepare(r->canvas); /* the pixels' page faults beside the run */
    if (r->outs.events) {
        snprintf(path, sizeof path, "%s/events.csv", r->dir);
        r->events = fopen(path, "w");
        if (!r->events || fprintf(r->events, "t,kind,detail\n") < 0 || fflush(r->events) != 0) {
            scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
            results_free(r);
            return NULL;
        }
        static const rnd_csv_column event_cols[3] = {
            {"t", "s", "simulated time of the event"},
            {"kind", "-", "what happened (step, demand, mode, turn, bank, phase, radar, detection, loss, shot, controller)"},
            {"detail", "-", "the event in words"}};
        char msg[1300];
        if (rnd_csv_write_units(path, event_cols, 3, msg, sizeof msg) < 0) {
            scn_error_set(err, SCN_ERR_IO, NULL, 0, NULL, "%s", msg);
            results_free(r);
            return NULL;
        }
    }
    if (r->outs.frames) {
        rnd_frame_options fo = rnd_frame_options_default();
        fo.width = (int)scene->output.frames_width;
        fo.height = (int)scene->output.frames_height;
        fo.fps = scene->output.frames_fps;
        fo.camera = (rnd_camera)scene->output.frames_camera;
        char msg[600] = "";
        if (rnd_frame_options_check(&fo, msg, sizeof msg) ||
            fo.width != scene->output.frames_width || fo.height != scene->output.frames_height) {
            scn_error_set(err, SCN_ERR_PARAMETER, scene->file, 0, "output.frames_*", "%s",
                          msg[0] ? msg : "the frame size must be whole pixels");
            results_free(r);
            return NULL;
        }
        r->frames = rnd_frames_open(r->dir, &fo, msg, sizeof msg);
        if (!r->frames) {
            scn_error_set(err, SCN_ERR_IO, NULL, 0, "output.frames", "%s", msg);
            results_free(r);
            return NULL;
        }
        memcpy(r->r_S, scene->scanner.r_S, sizeof r->r_S);
        r->beam_half_angle = scene->radar.beam_half_angle;
    }
    return r;
}

const char *scn_results_dir(const scn_results *r) { return r ? r->dir : ""; }

long scn_results_rows(const scn_results *r) { return r ? r->rows : 0; }


void sim_results_attach(scn_results *r, scn_sim *sim) { r->fed_by = sim; }

scn_sim *sim_results_fed_by(const scn_results *r) { return r->fed_by; }

const char *sim_results_error(const scn_results *r) { return r->error; }

/* Keep one sample's values v for the plots (render/keep.h). Returns 0, or -1 without memory. */
static int keep_for_plots(scn_results *r, const double *v)
{
    if (!r->keep.block) {
        /* one block, not a block per column: each column's 128 KiB was an mmap of its own,
         * and their munmaps at close (TLB flushes on every core, once the PNG threads run)
         * cost ~5 ms */
        if (rnd_keep_init(&r->keep, sim_sample_count, scn_sensor_index("t"), PLOT_POINTS_MAX)) return -1;
        for (int c = 0; c < sim_sample_count; c++) r->col[c] = rnd_keep_column(&r->keep, c);
    }
    rnd_keep_add(&r->keep, v);
    return 0;
}

int sim_results_sample(scn_results *r, const scn_sensors *s)
{
    if (r->failed) return -1;
    double v[64];
    if (r->ts || r->outs.plots)
        for (int c = 0; c < sim_sample_count; c++) v[c] = sim_sample_value(s, c);
    if (r->ts && rnd_csv_row(r->ts, v) < 0) {
        char path[1100];
        snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
        return fail(r, path, strerror(errno ? errno : EIO));
    }
    if (r->outs.plots && keep_for_plots(r, v) < 0) r->outs.plots = 0; /* out of memory: no plots */
    if (r->frames) {
        rnd_frame_state f = rnd_frame_state_default();
        f.t = s->t;
        rnd_frame_state_set_poses(&f, s->psi, s->theta, s->phi, s->pos, s->alpha, s->epsilon, r->r_S);
        f.alpha_d = s->alpha_d;
        f.epsilon_d = s->epsilon_d;
        f.mode_az = s->mode_az;
        f.mode_el = s->mode_el;
        f.pointing_error = s->pointing_error;
        f.beam_half_angle = r->beam_half_angle;
        f.has_target = isfinite(s->target[0]) && isfinite(s->target[1]) && isfinite(s->target[2]);
        memcpy(f.target_N, s->target, sizeof f.target_N);
        f.range = s->range;
        f.phase = s->phase >= 0 ? msn_phase_name((msn_phase)s->phase) : NULL;
        if (rnd_frames_add(r->frames, &f) < 0) return fail(r, r->dir, rnd_frames_error(r->frames));
    }
    response_sample(&r->resp[0], s->t, s->alpha, s->alpha_error, s->i_az);
    response_sample(&r->resp[1], s->t, s->epsilon, s->epsilon_error, s->i_el);
    if (isfinite(s->pointing_error) && !(s->pointing_error <= r->peak_pointing)) r->peak_pointing = s->pointing_error;
    if (r->mission) sim_mission_stats_sample(r->mission, s->pointing_error);
    r->t_last = s->t;
    r->rows++;
    return 0;
}

void sim_results_mission_news(scn_results *r, double t, int what, double range)
{
    if (r && r->mission) sim_mission_stats_news(r->mission, t, (sim_mission_news)what, range);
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


/* A number, or null where it is undefined. */
static void json_number(FILE *f, double v, double scale)
{
    if (isfinite(v)) fprintf(f, "%.6g", v * scale);
    else fputs("null", f);
}

/* v in its shortest form that reads back to the same double; null if not finite. */
static void json_exact(FILE *f, double v)
{
    if (!isfinite(v)) {
        fputs("null", f);
        return;
    }
    char text[32];
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(text, sizeof text, "%.*g", prec, v);
        if (strtod(text, NULL) == v) break;
    }
    fputs(text, f);
}

/* "response": per axis the peak and rms tracking error, the peak current and each step's
 * overshoot, 10-90 % rise and 2 % settling times (null where the run ended first). */
static void write_response(FILE *f, const scn_results *r)
{
    static const char *const name[2] = {"azimuth", "elevation"};
    fprintf(f, ",\n  \"response\": {");
    for (int a = 0; a < 2; a++) {
        const axis_response *ar = &r->resp[a];
        fprintf(f, "%s\n    \"%s\": {\"peak_error_deg\": ", a ? "," : "", name[a]);
        json_number(f, ar->n ? ar->peak_error : NAN, SCN_R2D);
        fprintf(f, ", \"rms_error_deg\": ");
        json_number(f, ar->n ? sqrt(ar->sum_sq_error / (double)ar->n) : NAN, SCN_R2D);
        fprintf(f, ", \"peak_current_A\": ");
        json_number(f, ar->n ? ar->peak_current : NAN, 1.0);
        fprintf(f, ", \"steps\": [");
        for (int k = 0; k < ar->nsteps; k++) {
            const step_track *st = &ar->steps[k];
            double move = st->to - st->from;
            /* settled: the last time outside the band is followed by samples inside it, for
             * at least SETTLE_TAIL of the time since the step (a limit cycle crossing the band
             * as the run ends has not settled) */
            int settled = st->seen > 0 && st->last_out < st->last_seen &&
                          st->last_seen - st->last_out >= SETTLE_TAIL * (st->last_seen - st->t);
            fprintf(f, "%s\n      {\"t_s\": %.6g, \"from_deg\": %.6g, \"to_deg\": %.6g, \"overshoot_pct\": ",
                    k ? "," : "", st->t, st->from * SCN_R2D, st->to * SCN_R2D);
            json_number(f, st->seen && move != 0 ? 100.0 * st->over / fabs(move) : NAN, 1.0);
            fprintf(f, ", \"rise_s\": ");
            json_number(f, st->t90 - st->t10, 1.0);
            fprintf(f, ", \"settling_s\": ");
            json_number(f, settled ? st->last_out - st->t : NAN, 1.0);
            fputc('}', f);
        }
        fprintf(f, "%s]}", ar->nsteps ? "\n    " : "");
    }
    fprintf(f, ",\n    \"peak_pointing_error_deg\": ");
    json_number(f, r->peak_pointing, SCN_R2D);
    fprintf(f, "\n  }");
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
    fprintf(f, ",\n  \"status\": \"%s\",\n", rc == SCN_ERR_INTERRUPTED ? "interrupted" : rc ? "failed" : "ok");
    fprintf(f, "  \"message\": ");
    json_string(f, message ? message : "");
    /* the time reached in its shortest exact form: a run stopped at an output sample ends at
     * the very time of timeseries.csv's last row (28.560000000000002, which %.9g rounded
     * below the row's own time) */
    fprintf(f, ",\n  \"simulated_time_s\": ");
    json_exact(f, t);
    fprintf(f, ",\n  \"wall_time_s\": %.6g,\n", wall);
    fprintf(f, "  \"real_time_factor\": %.6g,\n  \"output_rows\": %ld,\n", wall > 0 ? t / wall : 0.0, r->rows);
    /* the engine's integrator; the Simbody engine's as solver.method chose it */
    const char *integrator = sim->ops->integrator;
    if (sim->ops == &sim_engine_simbody && sim->scene.solver.method == SCENE_METHOD_ESDIRK)
        integrator = SIM_SIMBODY_ESDIRK_NAME;
    fprintf(f, "  \"solver\": {\"integrator\": \"%s\", \"steps\": %ld, \"rhs_evals\": %ld, "
               "\"jacobian_evals\": %ld, \"linear_setups\": %ld, \"error_test_failures\": %ld, "
               "\"nonlinear_failures\": %ld, \"mode_switches\": %ld, \"time_events\": %ld, "
               "\"last_step_s\": %.6g}",
            integrator, st.steps, st.rhs_evals, st.jac_evals, st.lin_setups, st.err_test_fails,
            st.nonlin_conv_fails, st.root_events, st.time_events, st.last_step);
    if (have_e) {
        /* an integral the engine does not carry is NaN (the bond-graph engine's six), written
         * null, and so is the residual built from it: no balance is claimed that was not
         * computed. initial_total, the energy at t = 0 the change is counted from, and every
         * term in its shortest exact form make the residual reproducible from this file alone
         * (to rounding: a residual of 1e-3 J beside 3e8 J of drag work needs all 17 digits). */
        double in = e.electrical_in + e.control_work + e.drag_work + e.disturbance_work;
        double change = e.kinetic + e.potential + e.servo_stored - e.initial_total;
        const struct { const char *name; double v; } en[] = {
            {"kinetic", e.kinetic}, {"potential", e.potential}, {"servo_stored", e.servo_stored},
            {"initial_total", e.initial_total}, {"electrical_in", e.electrical_in},
            {"control_work", e.control_work}, {"drag_work", e.drag_work},
            {"disturbance_work", e.disturbance_work}, {"dissipated", e.dissipated},
            {"servo_work", e.servo_work}, {"balance_residual", in - e.dissipated - change}};
        fprintf(f, ",\n  \"energy_J\": {");
        for (size_t k = 0; k < sizeof en / sizeof en[0]; k++) {
            fprintf(f, "%s\"%s\": ", k ? ", " : "", en[k].name);
            json_exact(f, en[k].v);
        }
        fputc('}', f);
    }
    write_response(f, r);
    if (r->mission) sim_mission_stats_json(f, r->mission);
    fprintf(f, "\n}\n");
    int bad = ferror(f);
    return fclose(f) == 0 && !bad ? 0 : -1;
}

int scn_results_close(scn_results *r, scn_sim *sim, int run_status, const char *message,
                      double wall_s, scn_error *err)
{
    scn_error_clear(err);
    if (!r) return SCN_OK;
    scn_error local;
    if (!err) err = &local; /* the summary needs the message of a failed close */
    int rc = SCN_OK;
    char path[1100];
    snprintf(path, sizeof path, "%s/timeseries.csv", r->dir);
    if (r->ts && rnd_csv_close(r->ts) < 0) rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "write failed: %s", strerror(errno ? errno : EIO));
    r->ts = NULL;
    snprintf(path, sizeof path, "%s/events.csv", r->dir);
    if (r->events && fclose(r->events) != 0 && !rc) rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "write failed: %s", strerror(errno ? errno : EIO));
    r->events = NULL;
    char ferr[600];
    if (r->frames && rnd_frames_close(r->frames, NULL, ferr, sizeof ferr) < 0 && !rc)
        rc = scn_error_set(err, SCN_ERR_IO, NULL, 0, "output.frames", "%s", ferr);
    r->frames = NULL;
    /* the plots after the tables and frames are complete and their threads joined: PLplot
     * ends the process on an error of its own (plexit calls exit), which must not cost the
     * rows still queued for timeseries.csv, nor draw text beside the frames' threads */
    scn_error plot_err;
    int plot_rc = SCN_OK;
    scn_error_clear(&plot_err);
    if (r->outs.plots && r->keep.n >= 2) { /* plots of what was computed, also after a failure */
        char perr[600];
        if (sim_results_plots(r->canvas, r->dir, r->scene_name, r->col, r->keep.n, perr, sizeof perr))
            plot_rc = scn_error_set(&plot_err, SCN_ERR_IO, NULL, 0, NULL, "plots: %s", perr);
        if (r->mission && sim_mission_figures(r->dir, r->scene_name, r->col, r->keep.n, r->mission, perr, sizeof perr) && !plot_rc)
            plot_rc = scn_error_set(&plot_err, SCN_ERR_IO, NULL, 0, NULL, "mission figures: %s", perr);
    }
    if (plot_rc && !rc) {
        *err = plot_err;
        rc = plot_rc;
    }
    /* a results file that failed makes the run a failure: the summary must not say ok */
    char why[1200];
    if (rc && !run_status) {
        scn_error_format(err, why, sizeof why);
        run_status = rc;
        message = why;
    }
    snprintf(path, sizeof path, "%s/summary.json", r->dir);
    if (r->outs.summary && sim && write_summary(r, path, sim, run_status, message, wall_s) && !rc)
        rc = scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
    /* the sim that feeds r (whichever was passed) must not write into what is freed here */
    if (r->fed_by && r->fed_by->results == r) r->fed_by->results = NULL;
    if (sim && sim->results == r) sim->results = NULL;
    results_free(r);
    return rc;
}
