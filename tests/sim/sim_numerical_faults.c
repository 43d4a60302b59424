/* Numerical faults (issue 14, item 4): a user controller that returns NaN or an infinity, and a
 * parameter that makes the model too stiff for the integrator (an error-amplifier gain of 1e9
 * against the voltage limits: the solver's steps collapse to ~1e-10 s and, unchecked, the run
 * creeps on for hours). Each must end the run with a clear message naming the time and the
 * signal, and leave valid results: complete timeseries rows up to the time of the fault and a
 * summary that says failed with the same message. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scansim/scansim.h"

typedef struct bad_controller {
    double t_bad;   /* from this time on the command is `bad` */
    double bad;
} bad_controller;

static int goes_bad(const scn_sensors *s, double *u, void *ud)
{
    const bad_controller *c = ud;
    *u = s->t >= c->t_bad ? c->bad : 2.0 * (s->alpha_d - s->alpha);
    return 0;
}

static scn_scene *servo_step(void)
{
    char path[512], buf[1024];
    snprintf(path, sizeof path, "%s/scenes/servo-step.yaml", SCANSIM_SOURCE_DIR);
    scn_error err;
    scn_scene *s = scn_scene_load(path, &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_set_text(s, "output.plots", "false", NULL), 0);
    return s;
}

/* Every line of the table has the header's number of fields, t increases, and the last row's t
 * is at most t_fault and within one output interval (1 ms) of it: one row per millisecond up
 * to the fault (at least one, the sample at t = 0). Returns the row count. */
static long check_table_up_to(const char *path, double t_fault)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char line[1 << 16];
    long rows = 0;
    int ncols = -1;
    double last = -1.0;
    while (fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        assert_true(n > 0 && line[n - 1] == '\n'); /* complete lines only */
        int fields = 1;
        for (const char *p = line; *p; p++) fields += *p == ',';
        if (ncols < 0) {
            ncols = fields;
            continue;
        }
        assert_int_equal(fields, ncols);
        double t = strtod(line, NULL);
        assert_true(t > last);
        last = t;
        rows++;
    }
    fclose(f);
    assert_true(rows >= 1 && rows >= (long)floor(t_fault / 1e-3));
    assert_true(last <= t_fault + 1e-12 && t_fault - last < 1e-3 + 1e-12);
    return rows;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    static char text[1 << 16];
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    return text;
}

/* Run scene (with an optional controller) into dir; returns the run's status and fills msg. */
static int run_into(scn_scene *scene, const char *dir, bad_controller *c, double until, char *msg,
                    size_t len, double *t_fault)
{
    scn_error err;
    char buf[1024];
    scn_results *res = scn_results_open(scene, dir, &err);
    if (!res) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim *sim = scn_sim_create(scene, &err);
    assert_non_null(sim);
    scn_sim_set_results(sim, res);
    if (c) assert_int_equal(scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, goes_bad, 1000.0, c), 0);
    int rc = scn_sim_run_until(sim, until, &err);
    snprintf(msg, len, "%s", err.message);
    *t_fault = scn_sim_time(sim);
    assert_int_equal(scn_results_close(res, sim, rc, err.message, 0.0, NULL), 0);
    /* the simulation still answers queries after the fault */
    scn_sensors s;
    assert_int_equal(scn_sim_sensors(sim, &s), 0);
    scn_sim_destroy(sim);
    return rc;
}

static void check_summary(const char *dir, const char *msg)
{
    char path[600];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    const char *sum = read_text(path);
    assert_non_null(strstr(sum, "\"status\": \"failed\""));
    assert_non_null(strstr(sum, msg));
}

static void controller_fault(double bad, const char *dir)
{
    scn_scene *scene = servo_step();
    bad_controller c = {.t_bad = 0.1, .bad = bad};
    char msg[512], path[600];
    double t_fault;
    int rc = run_into(scene, dir, &c, 0.3, msg, sizeof msg, &t_fault);
    assert_int_equal(rc, SCN_ERR_CALLBACK);
    /* the controller is sampled at 1 kHz: the first bad command is the sample at 0.1 s, and
     * the run stops there, naming the axis, what is wrong and when */
    assert_non_null(strstr(msg, "azimuth controller returned a non-finite command at t = 0.1"));
    assert_true(fabs(t_fault - 0.1) < 1e-9);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    long rows = check_table_up_to(path, t_fault);
    assert_true(rows == 100 || rows == 101); /* 0 ... 0.1 s at 1 kHz, the sample at 0.1 s itself may come first */
    check_summary(dir, "non-finite command");
    scn_scene_free(scene);
}

static void controller_nan(void **st) { (void)st; controller_fault(NAN, "faults_nan"); }
static void controller_inf(void **st) { (void)st; controller_fault(-INFINITY, "faults_inf"); }

/* An error-amplifier gain of 1e9 V/V (the model's is 5): the current loop chatters against the
 * power stage's limit on a time scale the integrator cannot resolve. The run must fail in
 * [t_min, t_max) (the azimuth axis at rest until its step at 0.05 s, then within 10 ms; the
 * elevation axis, which holds the antenna's weight, before its step at 0.6 s), within seconds
 * of wall time, naming one of the axis' servo states. */
static void too_stiff(const char *axis, double t_min, double t_max, const char *dir)
{
    scn_scene *scene = servo_step();
    char key[64], msg[512], path[600];
    snprintf(key, sizeof key, "servo.%s.K_ea", axis);
    assert_int_equal(scn_scene_set(scene, key, 1e9, NULL), 0);
    double t_fault, w0 = (double)clock() / CLOCKS_PER_SEC;
    int rc = run_into(scene, dir, NULL, 1.0, msg, sizeof msg, &t_fault);
    double wall = (double)clock() / CLOCKS_PER_SEC - w0;
    print_message("%s: %s (%.1f s cpu)\n", axis, msg, wall);
    assert_int_equal(rc, SCN_ERR_SOLVER);
    assert_non_null(strstr(msg, "too stiff for the solver at t = "));
    char signal[64];
    snprintf(signal, sizeof signal, "largest error in %s servo: ", axis);
    assert_non_null(strstr(msg, signal));
    double t_named = strtod(strstr(msg, "t = ") + 4, NULL);
    assert_true(t_named >= t_min && t_named < t_max);
    /* the message gives t to 9 significant digits (a relative rounding of at most 5e-9), and
     * the run stops one step of ~1e-11 s before it: compare within that rounding */
    assert_true(t_fault >= t_min && t_fault <= t_named * (1.0 + 5e-9));
    assert_true(wall < 60.0); /* unchecked it ran for more than 60 s and had not finished */
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    check_table_up_to(path, t_fault);
    check_summary(dir, "too stiff for the solver");
    scn_scene_free(scene);
}

static void stiff_azimuth(void **st) { (void)st; too_stiff("azimuth", 0.05, 0.06, "faults_stiff_az"); }
static void stiff_elevation(void **st) { (void)st; too_stiff("elevation", 0.0, 0.6, "faults_stiff_el"); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(controller_nan),
        cmocka_unit_test(controller_inf),
        cmocka_unit_test(stiff_azimuth),
        cmocka_unit_test(stiff_elevation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
