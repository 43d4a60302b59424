/* Values that parse but make no sense are refused with file:line:key (docs/scene-format.md,
 * "values that make no sense"), one test per rule; derived gains follow their base gain unless
 * the scene sets them. Each bad case is written next to a good one that differs only in the
 * value, so the refusal is the rule's and not some other key's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

#define DEG (3.14159265358979323846 / 180.0)

static scn_scene *load_text(const char *name, const char *text, scn_error *err)
{
    char path[256];
    snprintf(path, sizeof path, "%s.yaml", name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return scn_scene_load(path, err);
}

/* bad must be refused at line with field; good (the same file with a sensible value) loads. */
static void refused(const char *name, const char *bad, const char *good, int line, const char *field)
{
    scn_error err;
    char buf[1024];
    scn_scene *s = load_text(name, bad, &err);
    printf("%-20s -> %s\n", name, scn_error_format(&err, buf, sizeof buf));
    assert_null(s);
    assert_int_equal(err.status, SCN_ERR_PARAMETER);
    assert_int_equal(err.line, line);
    assert_string_equal(err.field, field);
    char gname[64];
    snprintf(gname, sizeof gname, "%s_ok", name);
    s = load_text(gname, good, &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_scene_free(s);
}

static void initial_angle_beyond_travel(void **st)
{
    (void)st; /* 45 rad by mistake: 2578 deg */
    refused("alpha_rad", "scene: x\nscanner:\n  alpha: 45\n", "scene: x\nscanner:\n  alpha_deg: 45\n",
            3, "scanner.alpha");
    refused("eps_rad", "scene: x\nscanner:\n  epsilon: -1.2\n", "scene: x\nscanner:\n  epsilon: -1.0\n",
            3, "scanner.epsilon");
}

static void step_and_fixed_demands_beyond_travel(void **st)
{
    (void)st;
    refused("step_rad",
            "scene: x\ndemand:\n  azimuth:\n    type: steps\n    steps:\n      - {t: 0.1, angle: 5}\n",
            "scene: x\ndemand:\n  azimuth:\n    type: steps\n    steps:\n      - {t: 0.1, angle_deg: 5}\n",
            6, "demand.azimuth.steps[0].angle");
    refused("fixed_rad", "scene: x\ndemand:\n  elevation:\n    type: fixed\n    angle: 2\n",
            "scene: x\ndemand:\n  elevation:\n    type: fixed\n    angle: 1\n", 5, "demand.elevation.angle");
}

static void scan_beyond_travel(void **st)
{
    (void)st; /* centre 20 deg + amplitude 50 deg reaches 70 deg */
    refused("scan_wide",
            "scene: x\ndemand:\n  azimuth:\n    type: scan\n    center_deg: 20\n    amplitude_deg: 50\n",
            "scene: x\ndemand:\n  azimuth:\n    type: scan\n    center_deg: 10\n    amplitude_deg: 50\n",
            6, "demand.azimuth.amplitude_deg");
}

static void load_factor_above_n_max(void **st)
{
    (void)st;
    refused("n_above", "scene: x\naircraft:\n  flight:\n    type: turn\n    load_factor: 12\n",
            "scene: x\naircraft:\n  flight:\n    type: turn\n    load_factor: 9\n", 5,
            "aircraft.flight.load_factor");
}

static void rates_beyond_what_can_be_followed(void **st)
{
    (void)st; /* 90 rad/s where 90 deg/s was meant */
    refused("roll_rad", "scene: x\naircraft:\n  flight:\n    roll_rate_max: 90\n",
            "scene: x\naircraft:\n  flight:\n    roll_rate_max_deg: 90\n", 4, "aircraft.flight.roll_rate_max");
    refused("rate_max_rad", "scene: x\nservo:\n  azimuth:\n    rate_max: 120\n",
            "scene: x\nservo:\n  azimuth:\n    rate_max_deg: 120\n", 4, "servo.azimuth.rate_max");
    refused("alpha_dot_fast", "scene: x\nscanner:\n  alpha_dot_deg: 200\n",
            "scene: x\nscanner:\n  alpha_dot_deg: 100\n", 3, "scanner.alpha_dot_deg");
}

/* The aircraft's initial attitude and body rates in radians by mistake (the aircraft rolled
 * 14 turns from phi = 90 rad). */
static void initial_attitude_and_rates(void **st)
{
    (void)st;
    refused("phi_rad", "scene: x\naircraft:\n  initial:\n    phi: 90\n",
            "scene: x\naircraft:\n  initial:\n    phi_deg: 90\n", 4, "aircraft.initial.phi");
    refused("psi_rad", "scene: x\naircraft:\n  initial:\n    psi: 1000\n",
            "scene: x\naircraft:\n  initial:\n    psi_deg: 270\n", 4, "aircraft.initial.psi");
    refused("theta_rad", "scene: x\naircraft:\n  initial:\n    theta: 10\n",
            "scene: x\naircraft:\n  initial:\n    theta_deg: 10\n", 4, "aircraft.initial.theta");
    refused("pqr_rad", "scene: x\naircraft:\n  initial:\n    pqr: [0, 10, 0]\n",
            "scene: x\naircraft:\n  initial:\n    pqr_deg: [0, 10, 0]\n", 4, "aircraft.initial.pqr[1]");
    scn_error err;
    scn_scene *s = load_text("theta_msg", "scene: x\naircraft:\n  initial:\n    theta: 10\n", &err);
    assert_null(s);
    assert_non_null(strstr(err.message, "573.0 deg"));
    assert_non_null(strstr(err.message, "key_deg takes degrees"));
}

/* The servo's hysteresis and integrator band in radians by mistake, and gains of the wrong
 * sign (a negative K_p runs the axis away); K_i may be zero. */
static void servo_bands_and_gains(void **st)
{
    (void)st;
    refused("hyst_rad", "scene: x\nservo:\n  azimuth:\n    hyst: 3\n",
            "scene: x\nservo:\n  azimuth:\n    hyst_deg: 3\n", 4, "servo.azimuth.hyst");
    refused("e_int_rad", "scene: x\nservo:\n  azimuth:\n    e_int: 0.5\n",
            "scene: x\nservo:\n  azimuth:\n    e_int_deg: 0.5\n", 4, "servo.azimuth.e_int");
    /* a stiffer position loop alone shrinks the slew distance (0.2 deg at K_p 5000) below the
     * default band: the default is not held to it (a tuning raises K_p), one the scene sets is */
    refused("e_int_beyond_slew", "scene: x\nservo:\n  azimuth:\n    K_p: 5000\n    e_int_deg: 0.4\n",
            "scene: x\nservo:\n  azimuth:\n    K_p: 5000\n", 5, "servo.azimuth.e_int_deg");
    refused("kp_negative", "scene: x\nservo:\n  azimuth:\n    K_p: -110\n",
            "scene: x\nservo:\n  azimuth:\n    K_p: 110\n", 4, "servo.azimuth.K_p");
    refused("kv_zero", "scene: x\nservo:\n  elevation:\n    K_v: 0\n",
            "scene: x\nservo:\n  elevation:\n    K_v: 20\n", 4, "servo.elevation.K_v");
    refused("kvv_negative", "scene: x\nservo:\n  elevation:\n    K_vv: -24\n",
            "scene: x\nservo:\n  elevation:\n    K_i: 0\n", 4, "servo.elevation.K_vv");
}

/* A value given in degrees (key_deg) that is out of range is named as written, and the
 * message does not suggest radians: from a file (with its line), and from scn_scene_set_text
 * with a key_deg, a vector's component included. */
static void degrees_out_of_range_named_as_written(void **st)
{
    (void)st;
    scn_error err;
    scn_scene *s = load_text("theta_deg", "scene: x\naircraft:\n  initial:\n    theta_deg: 85\n", &err);
    assert_null(s);
    assert_int_equal(err.line, 4);
    assert_string_equal(err.field, "aircraft.initial.theta_deg");
    assert_non_null(strstr(err.message, "85.0 deg is beyond"));
    assert_null(strstr(err.message, "radians"));
    s = load_text("hyst_deg", "scene: x\nservo:\n  azimuth:\n    hyst_deg: 400\n", &err);
    assert_null(s);
    assert_string_equal(err.field, "servo.azimuth.hyst_deg");
    assert_null(strstr(err.message, "rad/s"));
    s = load_text("plain", "scene: x\n", &err);
    assert_non_null(s);
    assert_int_equal(scn_scene_set_text(s, "aircraft.initial.pqr_deg[1]", "400", &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "aircraft.initial.pqr_deg[1]");
    assert_null(strstr(err.message, "rad/s"));
    /* in radians, the hint stays */
    assert_int_equal(scn_scene_set_text(s, "aircraft.initial.theta", "1.5", &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "aircraft.initial.theta");
    assert_non_null(strstr(err.message, "key_deg takes degrees"));
    scn_scene_free(s);
}

static void radians_and_degrees_both_given(void **st)
{
    (void)st;
    scn_error err;
    scn_scene *s = load_text("both", "scene: x\nscanner:\n  alpha: 0.5\n  alpha_deg: 45\n", &err);
    assert_null(s);
    assert_int_equal(err.status, SCN_ERR_INPUT);
    assert_int_equal(err.line, 3);
    assert_string_equal(err.field, "scanner.alpha");
}

/* The same refusals through scn_scene_set: the scene is left as it was. */
static void setters_apply_the_same_rules(void **st)
{
    (void)st;
    scn_scene *s = scn_scene_create_default();
    scn_error err;
    assert_int_equal(scn_scene_set(s, "scanner.alpha", 45.0, &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "scanner.alpha");
    double v = -1;
    assert_int_equal(scn_scene_get(s, "scanner.alpha", &v, &err), SCN_OK);
    assert_true(v == 0.0);
    assert_int_equal(scn_scene_set_text(s, "aircraft.flight.type", "turn", &err), SCN_OK);
    assert_int_equal(scn_scene_set(s, "aircraft.flight.load_factor", 9.5, &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "aircraft.flight.load_factor");
    scn_scene_free(s);
}

/* K_v alone changed: K_gp = -K_v and K_gv = -(K_vv + K_fv) with K_vv = K_v follow it, unless the
 * scene sets them; the resolved scene says which were derived. */
static void derived_gains_follow_their_base(void **st)
{
    (void)st;
    scn_error err;
    char buf[1024];
    scn_scene *s = load_text("kv", "scene: x\nservo:\n  elevation:\n    K_v: 12\n", &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    double K_gp, K_vv, K_fv, K_gv;
    scn_scene_get(s, "servo.elevation.K_gp", &K_gp, &err);
    scn_scene_get(s, "servo.elevation.K_vv", &K_vv, &err);
    scn_scene_get(s, "servo.elevation.K_fv", &K_fv, &err);
    scn_scene_get(s, "servo.elevation.K_gv", &K_gv, &err);
    assert_true(K_gp == -12.0 && K_vv == 12.0);
    assert_true(K_gv == -(K_vv + K_fv));
    /* a setter on the base moves the derived gains too, an explicit derived gain stays */
    assert_int_equal(scn_scene_set(s, "servo.azimuth.K_gp", -5.0, &err), SCN_OK);
    assert_int_equal(scn_scene_set(s, "servo.azimuth.K_v", 10.0, &err), SCN_OK);
    double az_gp, az_vv;
    scn_scene_get(s, "servo.azimuth.K_gp", &az_gp, &err);
    scn_scene_get(s, "servo.azimuth.K_vv", &az_vv, &err);
    assert_true(az_gp == -5.0 && az_vv == 10.0);
    assert_int_equal(scn_scene_write(s, "kv.resolved.yaml", &err), SCN_OK);
    FILE *f = fopen("kv.resolved.yaml", "r");
    assert_non_null(f);
    char line[256];
    int derived_gp = 0, explicit_gp = 0;
    while (fgets(line, sizeof line, f)) {
        if (strstr(line, "K_gp: -12") && strstr(line, "derived: -K_v")) derived_gp++;
        if (strstr(line, "K_gp: -5 ") && !strstr(line, "derived")) explicit_gp++;
    }
    fclose(f);
    assert_int_equal(derived_gp, 1);
    assert_int_equal(explicit_gp, 1);
    scn_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(initial_angle_beyond_travel),
        cmocka_unit_test(step_and_fixed_demands_beyond_travel),
        cmocka_unit_test(scan_beyond_travel),
        cmocka_unit_test(load_factor_above_n_max),
        cmocka_unit_test(rates_beyond_what_can_be_followed),
        cmocka_unit_test(initial_attitude_and_rates),
        cmocka_unit_test(servo_bands_and_gains),
        cmocka_unit_test(radians_and_degrees_both_given),
        cmocka_unit_test(degrees_out_of_range_named_as_written),
        cmocka_unit_test(setters_apply_the_same_rules),
        cmocka_unit_test(derived_gains_follow_their_base),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
