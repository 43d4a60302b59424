/* The whole public API misused: NULL handles, out-of-range indices and keys, non-finite
 * numbers, calls out of order (after a failure, after a close, one results on two
 * simulations) and calls from inside callbacks (set_controller in an observer, in a controller
 * and in the event listener; run_until, reset, set_state, destroy from a callback). Each call
 * must return the status scansim.h documents for it, and nothing may crash (the suite also
 * runs under ASan/UBSan: `make test-asan`).
 *
 * Table-driven: every row is one call with the status it must return. A row's call runs on a
 * fresh fixture (a scene, a simulation of it, buffers), so rows are independent. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_test_util.h"
#include "scansim/scansim.h"

typedef struct fixture {
    scn_scene *scene;
    scn_sim *sim;
    scn_error err;
    char buf[256];
    double y[256];
    scn_sensors sensors;
} fixture;

/* A pointer-returning call counts as "failed with err.status" when it gives NULL. */
#define NULL_OR(p, f) ((p) ? 1 : (f)->err.status)
#define KP "servo.azimuth.K_p"

/* ---- scenes ---------------------------------------------------------------------------- */
static int load_null_path(fixture *f) { return NULL_OR(scn_scene_load(NULL, &f->err), f); }
static int load_missing(fixture *f) { return NULL_OR(scn_scene_load("/nonexistent/x.yaml", &f->err), f); }
static int load_missing_no_err(fixture *f) { (void)f; return scn_scene_load("/nonexistent/x.yaml", NULL) ? 1 : 0; }
static int load_directory(fixture *f) { return NULL_OR(scn_scene_load("/", &f->err), f); }
static int load_string_null(fixture *f) { return NULL_OR(scn_scene_load_string(NULL, 5, NULL, &f->err), f); }
static int load_string_nul_inside(fixture *f)
{
    static const char text[] = "scene: a\0until: 1\n";
    return NULL_OR(scn_scene_load_string(text, sizeof text - 1, "nul", &f->err), f);
}
static int load_string_not_a_map(fixture *f) { return NULL_OR(scn_scene_load_string("[1, 2]", 6, NULL, &f->err), f); }
static int load_string_bad_yaml(fixture *f) { return NULL_OR(scn_scene_load_string("a: [", 4, NULL, &f->err), f); }
static int copy_null(fixture *f) { (void)f; return scn_scene_copy(NULL) ? 1 : 0; }
static int free_null(fixture *f) { (void)f; scn_scene_free(NULL); return 0; }
static int name_null(fixture *f) { (void)f; return strcmp(scn_scene_name(NULL), ""); }
static int until_null(fixture *f) { (void)f; return scn_scene_until(NULL) != 0.0; }
static int outputs_null_scene(fixture *f) { scn_outputs o; (void)f; return scn_scene_outputs(NULL, &o); }
static int outputs_null_out(fixture *f) { return scn_scene_outputs(f->scene, NULL); }
static int write_null_scene(fixture *f) { return scn_scene_write(NULL, "/tmp/x.yaml", &f->err); }
static int write_null_path(fixture *f) { return scn_scene_write(f->scene, NULL, &f->err); }
static int write_unwritable(fixture *f) { return scn_scene_write(f->scene, "/nonexistent/dir/x.yaml", &f->err); }
static int write_full_disk(fixture *f) { return scn_scene_write(f->scene, "/dev/full", &f->err); }
static int set_null_scene(fixture *f) { return scn_scene_set(NULL, KP, 1.0, &f->err); }
static int set_null_key(fixture *f) { return scn_scene_set(f->scene, NULL, 1.0, &f->err); }
static int set_unknown_key(fixture *f) { return scn_scene_set(f->scene, "servo.nothing", 1.0, &f->err); }
static int set_empty_key(fixture *f) { return scn_scene_set(f->scene, "", 1.0, &f->err); }
static int set_nan(fixture *f) { return scn_scene_set(f->scene, KP, NAN, &f->err); }
static int set_inf(fixture *f) { return scn_scene_set(f->scene, KP, INFINITY, &f->err); }
static int set_index_past_end(fixture *f) { return scn_scene_set(f->scene, "aircraft.initial.position[3]", 1.0, &f->err); }
static int set_index_negative(fixture *f) { return scn_scene_set(f->scene, "aircraft.initial.position[-1]", 1.0, &f->err); }
static int set_index_huge(fixture *f) { return scn_scene_set(f->scene, "aircraft.initial.position[99999999999999999999]", 1.0, &f->err); }
static int set_step_missing(fixture *f) { return scn_scene_set(f->scene, "demand.azimuth.steps[99].t", 1.0, &f->err); }
static int set_name_as_number(fixture *f) { return scn_scene_set(f->scene, "demand.azimuth.type", 0.0, &f->err); }
static int get_null_scene(fixture *f) { double v; return scn_scene_get(NULL, KP, &v, &f->err); }
static int get_null_key(fixture *f) { double v; return scn_scene_get(f->scene, NULL, &v, &f->err); }
static int get_null_value(fixture *f) { return scn_scene_get(f->scene, KP, NULL, &f->err); }
static int get_unknown(fixture *f) { double v; return scn_scene_get(f->scene, "no.such.key", &v, &f->err); }
static int set_text_null_text(fixture *f) { return scn_scene_set_text(f->scene, KP, NULL, &f->err); }
static int set_text_null_scene(fixture *f) { return scn_scene_set_text(NULL, KP, "1", &f->err); }
static int set_text_null_key(fixture *f) { return scn_scene_set_text(f->scene, NULL, "1", &f->err); }
static int set_text_garbage(fixture *f) { return scn_scene_set_text(f->scene, KP, "[1, {", &f->err); }
static int set_text_nan(fixture *f) { return scn_scene_set_text(f->scene, KP, ".nan", &f->err); }
static int get_text_null_buf(fixture *f) { return scn_scene_get_text(f->scene, KP, NULL, 16, &f->err); }
static int get_text_zero_len(fixture *f) { return scn_scene_get_text(f->scene, KP, f->buf, 0, &f->err); }
static int get_text_too_short(fixture *f) { return scn_scene_get_text(f->scene, "aircraft.initial.position", f->buf, 4, &f->err); }
static int get_text_null_scene(fixture *f) { return scn_scene_get_text(NULL, KP, f->buf, sizeof f->buf, &f->err); }
static int key_info_negative(fixture *f) { scn_key_info i; (void)f; return scn_scene_key_info(-1, &i); }
static int key_info_past_end(fixture *f) { scn_key_info i; (void)f; return scn_scene_key_info(scn_scene_key_count(), &i); }
static int key_info_null_out(fixture *f) { (void)f; return scn_scene_key_info(0, NULL); }

/* ---- the error record, status names, the sample table ---------------------------------- */
static int error_clear_null(fixture *f) { (void)f; scn_error_clear(NULL); return 0; }
static int error_format_null_err(fixture *f) { return scn_error_format(NULL, f->buf, sizeof f->buf) == f->buf ? 0 : 1; }
static int error_format_zero_len(fixture *f)
{
    scn_error_format(&f->err, f->buf, 0);
    return 0;
}
static int error_format_null_buf(fixture *f) { return scn_error_format(&f->err, NULL, 0) == NULL ? 0 : 1; }
static int status_name_unknown(fixture *f) { (void)f; return strcmp(scn_status_name(12345), "SCN_UNKNOWN"); }
static int sensor_info_negative(fixture *f) { scn_sensor_info i; (void)f; return scn_sensor_info_get(-1, &i); }
static int sensor_info_past_end(fixture *f) { scn_sensor_info i; (void)f; return scn_sensor_info_get(scn_sensor_count(), &i); }
static int sensor_info_null_out(fixture *f) { (void)f; return scn_sensor_info_get(0, NULL); }
static int sensor_index_null(fixture *f) { (void)f; return scn_sensor_index(NULL); }
static int sensor_index_unknown(fixture *f) { (void)f; return scn_sensor_index("no_such_column"); }
static int sensor_value_null(fixture *f) { (void)f; return isnan(scn_sensor_value(NULL, 0)) ? 0 : 1; }
static int sensor_value_negative(fixture *f) { return isnan(scn_sensor_value(&f->sensors, -1)) ? 0 : 1; }
static int sensor_value_past_end(fixture *f) { return isnan(scn_sensor_value(&f->sensors, scn_sensor_count())) ? 0 : 1; }

/* ---- simulations ----------------------------------------------------------------------- */
static int ctrl_zero(const scn_sensors *s, double *u, void *ud) { (void)s; (void)ud; *u = 0; return 0; }

static int create_null(fixture *f) { return NULL_OR(scn_sim_create(NULL, &f->err), f); }
static int create_null_no_err(fixture *f) { (void)f; return scn_sim_create(NULL, NULL) ? 1 : 0; }
static int destroy_null(fixture *f) { (void)f; scn_sim_destroy(NULL); return 0; }
static int run_null(fixture *f) { return scn_sim_run_until(NULL, 1.0, &f->err); }
static int run_nan(fixture *f) { return scn_sim_run_until(f->sim, NAN, &f->err); }
static int run_inf(fixture *f) { return scn_sim_run_until(f->sim, INFINITY, &f->err); }
static int run_backwards(fixture *f)
{
    if (scn_sim_run_until(f->sim, 0.01, NULL)) return 1;
    return scn_sim_run_until(f->sim, 0.005, &f->err);
}
static int run_null_err(fixture *f) { return scn_sim_run_until(f->sim, 0.001, NULL); }
static int advance_null(fixture *f) { return scn_sim_advance(NULL, 0.1, &f->err); }
static int advance_negative(fixture *f) { return scn_sim_advance(f->sim, -0.1, &f->err); }
static int advance_nan(fixture *f) { return scn_sim_advance(f->sim, NAN, &f->err); }
static int time_null(fixture *f) { (void)f; return scn_sim_time(NULL) != 0.0; }
static int sensors_null(fixture *f) { return scn_sim_sensors(NULL, &f->sensors); }
static int sensors_null_out(fixture *f) { return scn_sim_sensors(f->sim, NULL); }
static int energy_null(fixture *f) { scn_energy e; (void)f; return scn_sim_energy(NULL, &e); }
static int energy_null_out(fixture *f) { return scn_sim_energy(f->sim, NULL); }
static int stats_null(fixture *f) { scn_stats s; (void)f; return scn_sim_stats(NULL, &s); }
static int stats_null_out(fixture *f) { return scn_sim_stats(f->sim, NULL); }
static int demand_null(fixture *f) { (void)f; return scn_sim_set_demand(NULL, SCN_AXIS_AZIMUTH, 0.1); }
static int demand_axis_2(fixture *f) { return scn_sim_set_demand(f->sim, (scn_axis)2, 0.1); }
static int demand_axis_negative(fixture *f) { return scn_sim_set_demand(f->sim, (scn_axis)-1, 0.1); }
static int demand_nan(fixture *f) { return scn_sim_set_demand(f->sim, SCN_AXIS_ELEVATION, NAN); }
static int demand_inf(fixture *f) { return scn_sim_set_demand(f->sim, SCN_AXIS_ELEVATION, -INFINITY); }
static int controller_null(fixture *f) { (void)f; return scn_sim_set_controller(NULL, SCN_AXIS_AZIMUTH, ctrl_zero, 100, NULL); }
static int controller_axis_7(fixture *f) { return scn_sim_set_controller(f->sim, (scn_axis)7, ctrl_zero, 100, NULL); }
static int controller_rate_zero(fixture *f) { return scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, 0, NULL); }
static int controller_rate_nan(fixture *f) { return scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, NAN, NULL); }
static int controller_rate_inf(fixture *f) { return scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, INFINITY, NULL); }
/* 1 GHz: refused, and scn_sim_last_refusal names the argument and the range */
static int controller_rate_1ghz(fixture *f)
{
    int rc = scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, 1e9, NULL);
    const char *why = scn_sim_last_refusal(f->sim);
    if (!strstr(why, "rate_hz 1e+09") || !strstr(why, "(0, 100000] Hz")) return 1;
    return rc;
}
static int controller_rate_max(fixture *f) { return scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, SCN_CONTROLLER_RATE_MAX_HZ, NULL); }
static int controller_axis_7_says(fixture *f)
{
    int rc = scn_sim_set_controller(f->sim, (scn_axis)7, ctrl_zero, 100, NULL);
    return strstr(scn_sim_last_refusal(f->sim), "axis 7") ? rc : 1;
}
/* a refusal of another setter replaces the controller's, and a call that succeeds clears it */
static int last_refusal_follows_the_last_call(fixture *f)
{
    if (scn_sim_set_controller(f->sim, SCN_AXIS_AZIMUTH, ctrl_zero, 1e9, NULL) != SCN_ERR_ARGUMENT) return 1;
    int rc = scn_sim_set_demand(f->sim, (scn_axis)7, 0.0);
    if (!strstr(scn_sim_last_refusal(f->sim), "scn_sim_set_demand: axis 7")) return 1;
    double y[256];
    int n = scn_sim_state_size(f->sim);
    scn_sim_get_state(f->sim, y, n);
    y[2] = NAN;
    if (scn_sim_set_state(f->sim, y, n) != SCN_ERR_ARGUMENT) return 1;
    if (!strstr(scn_sim_last_refusal(f->sim), "y[2] is not finite")) return 1;
    if (scn_sim_set_demand(f->sim, SCN_AXIS_AZIMUTH, 0.01) || scn_sim_last_refusal(f->sim)[0]) return 1;
    return rc;
}
static int last_refusal_null(fixture *f) { (void)f; return scn_sim_last_refusal(NULL)[0] ? 1 : 0; }
static int last_refusal_none(fixture *f) { return scn_sim_last_refusal(f->sim)[0] ? 1 : 0; }
static int controller_remove_none(fixture *f) { return scn_sim_set_controller(f->sim, SCN_AXIS_ELEVATION, NULL, 0, NULL); }
static int observer_null(fixture *f) { (void)f; return scn_sim_set_observer(NULL, NULL, NULL); }
static int listener_null(fixture *f) { (void)f; return scn_sim_set_event_listener(NULL, NULL, NULL); }
static int interval_null(fixture *f) { (void)f; return scn_sim_output_interval(NULL) != 0.0; }
static int engine_null(fixture *f) { (void)f; return strcmp(scn_sim_engine(NULL), ""); }
static int reset_null(fixture *f) { return scn_sim_reset(NULL, &f->err); }
static int state_size_null(fixture *f) { (void)f; return scn_sim_state_size(NULL); }
static int get_state_null(fixture *f) { return scn_sim_get_state(NULL, f->y, 256); }
static int get_state_null_y(fixture *f) { return scn_sim_get_state(f->sim, NULL, 256); }
static int get_state_short(fixture *f) { return scn_sim_get_state(f->sim, f->y, scn_sim_state_size(f->sim) - 1); }
static int get_state_negative_n(fixture *f) { return scn_sim_get_state(f->sim, f->y, -5); }
static int set_state_null(fixture *f) { return scn_sim_set_state(NULL, f->y, 37); }
static int set_state_wrong_n(fixture *f) { return scn_sim_set_state(f->sim, f->y, scn_sim_state_size(f->sim) + 1); }
static int set_state_inf(fixture *f)
{
    int n = scn_sim_state_size(f->sim);
    scn_sim_get_state(f->sim, f->y, n);
    f->y[n - 1] = INFINITY;
    return scn_sim_set_state(f->sim, f->y, n);
}
static int request_stop_null(fixture *f) { (void)f; return scn_sim_request_stop(NULL); }

/* ---- results --------------------------------------------------------------------------- */
static int results_open_null(fixture *f) { return NULL_OR(scn_results_open(NULL, "/tmp", &f->err), f); }
static int results_open_unwritable(fixture *f) { return NULL_OR(scn_results_open(f->scene, "/proc/no/such", &f->err), f); }
static int results_open_over_file(fixture *f) { return NULL_OR(scn_results_open(f->scene, "/dev/null/x", &f->err), f); }
static int set_results_null(fixture *f) { (void)f; return scn_sim_set_results(NULL, NULL); }
static int results_dir_null(fixture *f) { (void)f; return strcmp(scn_results_dir(NULL), ""); }
static int results_rows_null(fixture *f) { (void)f; return (int)scn_results_rows(NULL); }
static int results_close_null(fixture *f) { return scn_results_close(NULL, f->sim, 0, "", 0, &f->err); }

/* ---- out of order ---------------------------------------------------------------------- */
/* A scene that fails part-way: pitching through the 89 deg Cardan limit (docs/model.md). */
static int fail_the_run(fixture *f)
{
    scn_scene_set_text(f->scene, "aircraft.fixed", "false", NULL);
    scn_scene_set_text(f->scene, "aircraft.initial.theta_deg", "80", NULL);
    scn_scene_set_text(f->scene, "aircraft.initial.pqr", "[0, 3, 0]", NULL);
    scn_sim_destroy(f->sim);
    f->sim = scn_sim_create(f->scene, NULL);
    if (!f->sim) return 1;
    int rc = scn_sim_run_until(f->sim, 1.0, &f->err);
    return rc == SCN_ERR_SOLVER || rc == SCN_ERR_PLANT ? 0 : 1;
}
static int run_after_failure(fixture *f)
{
    if (fail_the_run(f)) return 1;
    return scn_sim_run_until(f->sim, 1.0, &f->err);
}
static int queries_after_failure(fixture *f)
{
    if (fail_the_run(f)) return 1;
    scn_stats st;
    return scn_sim_sensors(f->sim, &f->sensors) | scn_sim_stats(f->sim, &st);
}
static int reset_after_failure_runs(fixture *f)
{
    if (fail_the_run(f)) return 1;
    if (scn_sim_reset(f->sim, &f->err)) return f->err.status;
    return scn_sim_run_until(f->sim, 0.01, &f->err); /* the limit is ~0.05 s away */
}
static int results_two_sims(fixture *f)
{
    scn_results *res = scn_results_open(f->scene, "api_misuse_out/two", &f->err);
    scn_sim *other = scn_sim_create(f->scene, NULL);
    if (!res || !other) return 1;
    int a = scn_sim_set_results(f->sim, res);
    int b = scn_sim_set_results(other, res);
    scn_results_close(res, f->sim, 0, "", 0, NULL);
    scn_sim_destroy(other);
    return a ? 1 : b;
}
/* Closed with sim NULL while a simulation feeds it: the sim must be detached anyway, or the
 * next run writes into freed memory. */
static int run_after_close_without_sim(fixture *f)
{
    scn_results *res = scn_results_open(f->scene, "api_misuse_out/close", &f->err);
    if (!res || scn_sim_set_results(f->sim, res)) return 1;
    if (scn_sim_run_until(f->sim, 0.01, &f->err)) return 1;
    if (scn_results_close(res, NULL, 0, "", 0, &f->err)) return 1;
    return scn_sim_run_until(f->sim, 0.02, &f->err);
}
/* Destroyed while feeding results: closing them afterwards must not touch the freed sim. */
static int close_after_destroy(fixture *f)
{
    scn_results *res = scn_results_open(f->scene, "api_misuse_out/destroy", &f->err);
    if (!res || scn_sim_set_results(f->sim, res)) return 1;
    if (scn_sim_run_until(f->sim, 0.01, &f->err)) return 1;
    scn_sim_destroy(f->sim);
    f->sim = NULL;
    return scn_results_close(res, NULL, 0, "", 0, &f->err);
}

/* ---- from inside callbacks ------------------------------------------------------------- */
/* What one callback tried, with the statuses it got. */
typedef struct inside {
    scn_sim *sim;
    int calls;
    int rc_controller, rc_remove, rc_run, rc_reset, rc_state, rc_demand, rc_results, rc_query;
    int rc_observer;
} inside;

static void try_everything(inside *in)
{
    scn_sim *sim = in->sim;
    if (in->calls++) return;
    double y[64];
    int n = scn_sim_state_size(sim);
    scn_sensors s;
    in->rc_controller = scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, ctrl_zero, 100, NULL);
    in->rc_remove = scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, NULL, 0, NULL);
    in->rc_run = scn_sim_run_until(sim, 1.0, NULL);
    in->rc_reset = scn_sim_reset(sim, NULL);
    scn_sim_get_state(sim, y, n);
    in->rc_state = scn_sim_set_state(sim, y, n);
    in->rc_demand = scn_sim_set_demand(sim, SCN_AXIS_ELEVATION, 0.1);
    in->rc_results = scn_sim_set_results(sim, NULL);
    in->rc_query = scn_sim_sensors(sim, &s);
    scn_sim_destroy(sim); /* refused: the run goes on */
}

static int obs_inside(const scn_sensors *s, void *ud)
{
    (void)s;
    try_everything(ud);
    return 0;
}
static int ctrl_inside(const scn_sensors *s, double *u, void *ud)
{
    (void)s;
    try_everything(ud);
    *u = 0;
    return 0;
}
static int listener_inside(double t, const char *kind, const char *detail, void *ud)
{
    (void)t; (void)kind; (void)detail;
    try_everything(ud);
    return 0;
}
static int observer_removes_itself(const scn_sensors *s, void *ud)
{
    inside *in = ud;
    (void)s;
    in->calls++;
    in->rc_observer = scn_sim_set_observer(in->sim, NULL, NULL);
    return 0;
}
static int observer_requests_stop(const scn_sensors *s, void *ud)
{
    inside *in = ud;
    if (s->t >= 0.005) in->rc_observer = scn_sim_request_stop(in->sim);
    return 0;
}

/* 0 when every change was refused with SCN_ERR_STATE, the query answered and the run, which
 * went on after the callback, ended normally; else the first unexpected status. */
static int refused_inside(inside *in, int run_rc)
{
    const int changes[] = {in->rc_controller, in->rc_remove, in->rc_run, in->rc_reset,
                           in->rc_state, in->rc_demand, in->rc_results};
    if (in->calls == 0) return 1;
    for (size_t k = 0; k < sizeof changes / sizeof changes[0]; k++)
        if (changes[k] != SCN_ERR_STATE) return changes[k] ? changes[k] : 1;
    return in->rc_query ? in->rc_query : run_rc;
}
static int calls_in_observer(fixture *f)
{
    inside in = {.sim = f->sim};
    scn_sim_set_observer(f->sim, obs_inside, &in);
    int rc = scn_sim_run_until(f->sim, 0.02, &f->err);
    return refused_inside(&in, rc);
}
static int calls_in_controller(fixture *f)
{
    inside in = {.sim = f->sim};
    if (scn_sim_set_controller(f->sim, SCN_AXIS_ELEVATION, ctrl_inside, 500, &in)) return 1;
    int rc = scn_sim_run_until(f->sim, 0.02, &f->err);
    return refused_inside(&in, rc);
}
static int calls_in_listener(fixture *f)
{
    inside in = {.sim = f->sim};
    scn_sim_set_event_listener(f->sim, listener_inside, &in);
    int rc = scn_sim_run_until(f->sim, 0.1, &f->err); /* the azimuth step at 0.05 s */
    return refused_inside(&in, rc);
}
/* The listener called by set_controller itself (its "controller" event), outside a run. */
static int calls_in_listener_of_set_controller(fixture *f)
{
    inside in = {.sim = f->sim};
    scn_sim_set_event_listener(f->sim, listener_inside, &in);
    if (scn_sim_set_controller(f->sim, SCN_AXIS_ELEVATION, ctrl_zero, 500, NULL)) return 1;
    return refused_inside(&in, scn_sim_run_until(f->sim, 0.01, &f->err));
}
static int observer_removed_inside(fixture *f)
{
    inside in = {.sim = f->sim};
    scn_sim_set_observer(f->sim, observer_removes_itself, &in);
    int rc = scn_sim_run_until(f->sim, 0.02, &f->err);
    return rc ? rc : in.calls != 1 ? 1 : in.rc_observer;
}
/* A stop requested from an observer ends the run at the next step with SCN_ERR_INTERRUPTED,
 * before t_end; the next call goes on to t_end. */
static int stop_requested_inside(fixture *f)
{
    inside in = {.sim = f->sim};
    scn_sim_set_observer(f->sim, observer_requests_stop, &in);
    int rc = scn_sim_run_until(f->sim, 0.05, &f->err);
    double t = scn_sim_time(f->sim);
    if (in.rc_observer || !(t >= 0.005 && t < 0.05)) return 1;
    scn_sim_set_observer(f->sim, NULL, NULL);
    if (scn_sim_run_until(f->sim, 0.05, NULL) || scn_sim_time(f->sim) != 0.05) return 1;
    return rc;
}
/* The same inside one integrator step that spans many output samples (servo-step at rest
 * before its step at 0.05 s, sampled at 100 kHz): the run ends at the sample the request came
 * from, not at the end of the step, and the next call delivers the following samples once. */
typedef struct long_step {
    scn_sim *sim;
    double t_request, t_last;
    int replayed;
} long_step;
static int observer_requests_stop_once(const scn_sensors *s, void *ud)
{
    long_step *ls = ud;
    if (s->t <= ls->t_last) ls->replayed = 1;
    ls->t_last = s->t;
    if (s->t >= 0.005 && ls->t_request < 0) {
        ls->t_request = s->t;
        scn_sim_request_stop(ls->sim);
    }
    return 0;
}
static int stop_requested_inside_a_long_step(fixture *f)
{
    scn_scene_set_text(f->scene, "output.rate", "1e5", NULL);
    scn_sim_destroy(f->sim);
    f->sim = scn_sim_create(f->scene, NULL);
    if (!f->sim) return 1;
    long_step ls = {.sim = f->sim, .t_request = -1, .t_last = -1};
    scn_sim_set_observer(f->sim, observer_requests_stop_once, &ls);
    int rc = scn_sim_run_until(f->sim, 0.04, &f->err);
    if (ls.t_request < 0 || scn_sim_time(f->sim) != ls.t_request) return 1;
    if (scn_sim_run_until(f->sim, 0.04, NULL) || scn_sim_time(f->sim) != 0.04 || ls.replayed) return 1;
    return rc;
}
static int stop_requested_before_run(fixture *f)
{
    scn_sim_request_stop(f->sim);
    int rc = scn_sim_run_until(f->sim, 0.05, &f->err);
    return scn_sim_time(f->sim) == 0.0 ? rc : 1;
}

typedef struct misuse {
    const char *call;
    int (*run)(fixture *f);
    int expect;
} misuse;

static const misuse table[] = {
    {"scn_scene_load(NULL)", load_null_path, SCN_ERR_ARGUMENT},
    {"scn_scene_load(missing file)", load_missing, SCN_ERR_IO},
    {"scn_scene_load(missing file, err NULL)", load_missing_no_err, 0},
    {"scn_scene_load(a directory)", load_directory, SCN_ERR_IO},
    {"scn_scene_load_string(NULL)", load_string_null, SCN_ERR_ARGUMENT},
    {"scn_scene_load_string(NUL inside)", load_string_nul_inside, SCN_ERR_PARSE},
    {"scn_scene_load_string(a list)", load_string_not_a_map, SCN_ERR_INPUT},
    {"scn_scene_load_string(bad YAML)", load_string_bad_yaml, SCN_ERR_PARSE},
    {"scn_scene_copy(NULL)", copy_null, 0},
    {"scn_scene_free(NULL)", free_null, 0},
    {"scn_scene_name(NULL)", name_null, 0},
    {"scn_scene_until(NULL)", until_null, 0},
    {"scn_scene_outputs(NULL, out)", outputs_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_outputs(scene, NULL)", outputs_null_out, SCN_ERR_ARGUMENT},
    {"scn_scene_write(NULL)", write_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_write(path NULL)", write_null_path, SCN_ERR_ARGUMENT},
    {"scn_scene_write(unwritable)", write_unwritable, SCN_ERR_IO},
    {"scn_scene_write(/dev/full)", write_full_disk, SCN_ERR_IO},
    {"scn_scene_set(NULL)", set_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_set(key NULL)", set_null_key, SCN_ERR_ARGUMENT},
    {"scn_scene_set(unknown key)", set_unknown_key, SCN_ERR_INPUT},
    {"scn_scene_set(empty key)", set_empty_key, SCN_ERR_INPUT},
    {"scn_scene_set(NaN)", set_nan, SCN_ERR_INPUT},
    {"scn_scene_set(Inf)", set_inf, SCN_ERR_INPUT},
    {"scn_scene_set(position[3])", set_index_past_end, SCN_ERR_INPUT},
    {"scn_scene_set(position[-1])", set_index_negative, SCN_ERR_INPUT},
    {"scn_scene_set(position[1e20])", set_index_huge, SCN_ERR_INPUT},
    {"scn_scene_set(steps[99].t)", set_step_missing, SCN_ERR_INPUT},
    {"scn_scene_set(a name as number)", set_name_as_number, SCN_ERR_INPUT},
    {"scn_scene_get(NULL)", get_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_get(key NULL)", get_null_key, SCN_ERR_ARGUMENT},
    {"scn_scene_get(value NULL)", get_null_value, SCN_ERR_ARGUMENT},
    {"scn_scene_get(unknown key)", get_unknown, SCN_ERR_INPUT},
    {"scn_scene_set_text(text NULL)", set_text_null_text, SCN_ERR_ARGUMENT},
    {"scn_scene_set_text(NULL)", set_text_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_set_text(key NULL)", set_text_null_key, SCN_ERR_ARGUMENT},
    {"scn_scene_set_text(bad YAML)", set_text_garbage, SCN_ERR_PARSE},
    {"scn_scene_set_text(.nan)", set_text_nan, SCN_ERR_INPUT},
    {"scn_scene_get_text(buf NULL)", get_text_null_buf, SCN_ERR_ARGUMENT},
    {"scn_scene_get_text(len 0)", get_text_zero_len, SCN_ERR_ARGUMENT},
    {"scn_scene_get_text(buf too short)", get_text_too_short, SCN_ERR_ARGUMENT},
    {"scn_scene_get_text(NULL)", get_text_null_scene, SCN_ERR_ARGUMENT},
    {"scn_scene_key_info(-1)", key_info_negative, SCN_ERR_ARGUMENT},
    {"scn_scene_key_info(count)", key_info_past_end, SCN_ERR_ARGUMENT},
    {"scn_scene_key_info(0, NULL)", key_info_null_out, SCN_ERR_ARGUMENT},
    {"scn_error_clear(NULL)", error_clear_null, 0},
    {"scn_error_format(NULL)", error_format_null_err, 0},
    {"scn_error_format(len 0)", error_format_zero_len, 0},
    {"scn_error_format(buf NULL)", error_format_null_buf, 0},
    {"scn_status_name(12345)", status_name_unknown, 0},
    {"scn_sensor_info_get(-1)", sensor_info_negative, SCN_ERR_ARGUMENT},
    {"scn_sensor_info_get(count)", sensor_info_past_end, SCN_ERR_ARGUMENT},
    {"scn_sensor_info_get(0, NULL)", sensor_info_null_out, SCN_ERR_ARGUMENT},
    {"scn_sensor_index(NULL)", sensor_index_null, -1},
    {"scn_sensor_index(unknown)", sensor_index_unknown, -1},
    {"scn_sensor_value(NULL)", sensor_value_null, 0},
    {"scn_sensor_value(-1)", sensor_value_negative, 0},
    {"scn_sensor_value(count)", sensor_value_past_end, 0},
    {"scn_sim_create(NULL)", create_null, SCN_ERR_ARGUMENT},
    {"scn_sim_create(NULL, err NULL)", create_null_no_err, 0},
    {"scn_sim_destroy(NULL)", destroy_null, 0},
    {"scn_sim_run_until(NULL)", run_null, SCN_ERR_ARGUMENT},
    {"scn_sim_run_until(NaN)", run_nan, SCN_ERR_ARGUMENT},
    {"scn_sim_run_until(Inf)", run_inf, SCN_ERR_ARGUMENT},
    {"scn_sim_run_until(before now)", run_backwards, SCN_ERR_ARGUMENT},
    {"scn_sim_run_until(err NULL)", run_null_err, 0},
    {"scn_sim_advance(NULL)", advance_null, SCN_ERR_ARGUMENT},
    {"scn_sim_advance(-0.1)", advance_negative, SCN_ERR_ARGUMENT},
    {"scn_sim_advance(NaN)", advance_nan, SCN_ERR_ARGUMENT},
    {"scn_sim_time(NULL)", time_null, 0},
    {"scn_sim_sensors(NULL)", sensors_null, SCN_ERR_ARGUMENT},
    {"scn_sim_sensors(out NULL)", sensors_null_out, SCN_ERR_ARGUMENT},
    {"scn_sim_energy(NULL)", energy_null, SCN_ERR_ARGUMENT},
    {"scn_sim_energy(out NULL)", energy_null_out, SCN_ERR_ARGUMENT},
    {"scn_sim_stats(NULL)", stats_null, SCN_ERR_ARGUMENT},
    {"scn_sim_stats(out NULL)", stats_null_out, SCN_ERR_ARGUMENT},
    {"scn_sim_set_demand(NULL)", demand_null, SCN_ERR_ARGUMENT},
    {"scn_sim_set_demand(axis 2)", demand_axis_2, SCN_ERR_ARGUMENT},
    {"scn_sim_set_demand(axis -1)", demand_axis_negative, SCN_ERR_ARGUMENT},
    {"scn_sim_set_demand(NaN)", demand_nan, SCN_ERR_ARGUMENT},
    {"scn_sim_set_demand(-Inf)", demand_inf, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(NULL)", controller_null, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(axis 7)", controller_axis_7, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(rate 0)", controller_rate_zero, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(rate NaN)", controller_rate_nan, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(rate Inf)", controller_rate_inf, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(rate 1e9)", controller_rate_1ghz, SCN_ERR_ARGUMENT},
    {"scn_sim_set_controller(rate SCN_CONTROLLER_RATE_MAX_HZ)", controller_rate_max, 0},
    {"scn_sim_set_controller(axis 7), its refusal", controller_axis_7_says, SCN_ERR_ARGUMENT},
    {"scn_sim_last_refusal after other setters", last_refusal_follows_the_last_call, SCN_ERR_ARGUMENT},
    {"scn_sim_last_refusal(NULL)", last_refusal_null, 0},
    {"scn_sim_last_refusal(nothing refused)", last_refusal_none, 0},
    {"scn_sim_set_controller(remove none)", controller_remove_none, 0},
    {"scn_sim_set_observer(NULL)", observer_null, SCN_ERR_ARGUMENT},
    {"scn_sim_set_event_listener(NULL)", listener_null, SCN_ERR_ARGUMENT},
    {"scn_sim_output_interval(NULL)", interval_null, 0},
    {"scn_sim_engine(NULL)", engine_null, 0},
    {"scn_sim_reset(NULL)", reset_null, SCN_ERR_ARGUMENT},
    {"scn_sim_state_size(NULL)", state_size_null, 0},
    {"scn_sim_get_state(NULL)", get_state_null, SCN_ERR_ARGUMENT},
    {"scn_sim_get_state(y NULL)", get_state_null_y, SCN_ERR_ARGUMENT},
    {"scn_sim_get_state(n short)", get_state_short, SCN_ERR_ARGUMENT},
    {"scn_sim_get_state(n -5)", get_state_negative_n, SCN_ERR_ARGUMENT},
    {"scn_sim_set_state(NULL)", set_state_null, SCN_ERR_ARGUMENT},
    {"scn_sim_set_state(n + 1)", set_state_wrong_n, SCN_ERR_ARGUMENT},
    {"scn_sim_set_state(Inf)", set_state_inf, SCN_ERR_ARGUMENT},
    {"scn_sim_request_stop(NULL)", request_stop_null, SCN_ERR_ARGUMENT},
    {"scn_results_open(NULL)", results_open_null, SCN_ERR_ARGUMENT},
    {"scn_results_open(unwritable dir)", results_open_unwritable, SCN_ERR_IO},
    {"scn_results_open(dir under a file)", results_open_over_file, SCN_ERR_IO},
    {"scn_sim_set_results(NULL)", set_results_null, SCN_ERR_ARGUMENT},
    {"scn_results_dir(NULL)", results_dir_null, 0},
    {"scn_results_rows(NULL)", results_rows_null, 0},
    {"scn_results_close(NULL)", results_close_null, 0},
    {"run_until after a failure", run_after_failure, SCN_ERR_STATE},
    {"queries after a failure", queries_after_failure, 0},
    {"reset after a failure, then run", reset_after_failure_runs, 0},
    {"one results fed by two sims", results_two_sims, SCN_ERR_STATE},
    {"run after results closed with sim NULL", run_after_close_without_sim, 0},
    {"results closed after the sim was destroyed", close_after_destroy, 0},
    {"changes from an observer", calls_in_observer, 0},
    {"changes from a controller", calls_in_controller, 0},
    {"changes from the event listener", calls_in_listener, 0},
    {"changes from the listener of set_controller", calls_in_listener_of_set_controller, 0},
    {"observer removed from inside", observer_removed_inside, 0},
    {"stop requested from an observer", stop_requested_inside, SCN_ERR_INTERRUPTED},
    {"stop requested from an observer inside a long step", stop_requested_inside_a_long_step, SCN_ERR_INTERRUPTED},
    {"stop requested before the run", stop_requested_before_run, SCN_ERR_INTERRUPTED},
};

static void every_misuse_returns_its_documented_status(void **st)
{
    (void)st;
    scn_scene *base = load_shipped("servo-step");
    scn_scene_set_text(base, "output.plots", "false", NULL);
    int bad = 0;
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++) {
        fixture f;
        memset(&f, 0, sizeof f);
        f.scene = scn_scene_copy(base);
        f.sim = scn_sim_create(f.scene, NULL);
        assert_non_null(f.sim);
        int got = table[k].run(&f);
        if (got != table[k].expect) {
            char msg[1024];
            print_error("%s: got %d (%s), expected %d (%s); err: %s\n", table[k].call, got,
                        scn_status_name(got), table[k].expect, scn_status_name(table[k].expect),
                        scn_error_format(&f.err, msg, sizeof msg));
            bad++;
        }
        scn_sim_destroy(f.sim);
        scn_scene_free(f.scene);
    }
    scn_scene_free(base);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(every_misuse_returns_its_documented_status)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
