/* Bad scene files give an error that names the file, the line and the key. Each case is a
 * small file written here, so the expected line is known exactly. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

static const char *write_scene(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s.yaml", name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

/* Load text; expect failure with status, line and field. */
static void expect_error(const char *name, const char *text, int status, int line, const char *field)
{
    const char *path = write_scene(name, text);
    scn_error err;
    scn_scene *s = scn_scene_load(path, &err);
    char buf[1024];
    printf("%-22s -> %s\n", name, scn_error_format(&err, buf, sizeof buf));
    assert_null(s);
    assert_int_equal(err.status, status);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, line);
    assert_string_equal(err.field, field);
    assert_true(strlen(err.message) > 0);
}

static void unknown_key(void **st)
{
    (void)st;
    expect_error("unknown_key", "scene: x\naircraft:\n  mass: 9000\n  wingspan: 9.4\n", SCN_ERR_INPUT,
                 4, "aircraft.wingspan");
}

static void wrong_type(void **st)
{
    (void)st;
    expect_error("wrong_type", "scene: x\nservo:\n  azimuth:\n    K_t: fast\n", SCN_ERR_INPUT, 4,
                 "servo.azimuth.K_t");
}

static void negative_mass(void **st)
{
    (void)st;
    expect_error("negative_mass", "scene: x\nantenna:\n  mass: -9\n", SCN_ERR_PARAMETER, 3,
                 "antenna.mass");
}

static void triangle_inequality(void **st)
{
    (void)st;
    /* Izz > Ixx + Iyy cannot come from any mass distribution; the tensor as a whole is at
     * fault, so the error points at the first line of the gimbal's mapping */
    expect_error("triangle", "scene: x\ngimbal:\n  Ixx: 0.1\n  Iyy: 0.1\n  Izz: 0.5\n",
                 SCN_ERR_PARAMETER, 3, "gimbal.inertia");
}

static void zero_inductance(void **st)
{
    (void)st;
    expect_error("zero_inductance", "scene: x\nservo:\n  elevation:\n    R_dc: 1.4\n    L_a: 0\n",
                 SCN_ERR_PARAMETER, 5, "servo.elevation.L_a");
}

static void yaml_syntax(void **st)
{
    (void)st;
    /* libyaml notices the unclosed flow sequence on the next line */
    expect_error("syntax", "scene: x\naircraft:\n  mass: [9000\n  fixed: true\n", SCN_ERR_PARSE, 4, "");
}

static void bad_enum_and_steps(void **st)
{
    (void)st;
    expect_error("bad_enum", "scene: x\ndemand:\n  mode: wander\n", SCN_ERR_INPUT, 3, "demand.mode");
    expect_error("steps_order",
                 "demand:\n  azimuth:\n    type: steps\n    steps:\n      - {t: 0.5, angle_deg: 1}\n"
                 "      - {t: 0.2, angle_deg: 2}\n",
                 SCN_ERR_INPUT, 6, "demand.azimuth.steps[1]");
}

static void rollout_before_rollin_ends(void **st)
{
    (void)st;
    /* at 6 g and 90 deg/s the roll-in takes pi acos(1/6) / (2 pi/2) = 0.893 s */
    expect_error("early_rollout",
                 "aircraft:\n  flight:\n    type: turn\n    turn_start: 1.0\n    turn_end: 1.3\n"
                 "    load_factor: 6\n    roll_rate_max_deg: 90\n",
                 SCN_ERR_PARAMETER, 5, "aircraft.flight.turn_end");
}

static void angle_in_radians_and_degrees(void **st)
{
    (void)st;
    /* which one was meant? neither wins: the first of the two is named */
    expect_error("both_forms", "scene: x\nscanner: {alpha: 0.5, alpha_deg: 45}\n", SCN_ERR_INPUT, 2,
                 "scanner.alpha");
    expect_error("both_forms_block", "scene: x\nscanner:\n  epsilon_deg: 10\n  epsilon: 0.1\n",
                 SCN_ERR_INPUT, 3, "scanner.epsilon_deg");
    expect_error("both_forms_step",
                 "demand:\n  azimuth:\n    type: steps\n    steps:\n"
                 "      - {t: 0.1, angle: 0.1, angle_deg: 5}\n",
                 SCN_ERR_INPUT, 5, "demand.azimuth.steps[0].angle");
    expect_error("both_forms_servo", "servo:\n  azimuth:\n    travel_deg: 60\n    travel: 1\n",
                 SCN_ERR_INPUT, 3, "servo.azimuth.travel_deg");
}

/* A key given twice is refused at the second, naming the first (it was: the last one won). */
static void repeated_keys(void **st)
{
    (void)st;
    expect_error("dup_until", "scene: x\nuntil: 1.2\nuntil: 0.5\n", SCN_ERR_INPUT, 3, "until");
    expect_error("dup_rtol", "scene: x\nsolver:\n  rtol: 1e-6\n  atol: 1e-8\n  rtol: 1e-3\n",
                 SCN_ERR_INPUT, 5, "solver.rtol");
    expect_error("dup_step_angle",
                 "demand:\n  azimuth:\n    type: steps\n    steps:\n"
                 "      - {t: 0.05, angle_deg: 5, angle_deg: 7}\n",
                 SCN_ERR_INPUT, 5, "demand.azimuth.steps[0].angle_deg");
    scn_error err;
    scn_scene *s = scn_scene_load(write_scene("dup_until_msg", "until: 1.2\nuntil: 0.5\n"), &err);
    assert_null(s);
    assert_non_null(strstr(err.message, "first at line 1"));
}

/* Booleans take true or false (YAML 1.2 core), as a 1 was already refused; yes was taken. */
static void booleans_true_or_false(void **st)
{
    (void)st;
    expect_error("bool_yes", "scene: x\naircraft:\n  fixed: yes\n", SCN_ERR_INPUT, 3, "aircraft.fixed");
    expect_error("bool_one", "scene: x\naircraft:\n  fixed: 1\n", SCN_ERR_INPUT, 3, "aircraft.fixed");
    expect_error("bool_off", "scene: x\noutput:\n  plots: off\n", SCN_ERR_INPUT, 3, "output.plots");
    scn_error err;
    scn_scene *s = scn_scene_load(write_scene("bool_true", "scene: x\naircraft:\n  fixed: true\n"), &err);
    assert_non_null(s);
    scn_scene_free(s);
}

/* The travel limit of the field of regard names the servo key and its line (it named the
 * radar's internal copy, radar.az_travel, without a line). */
static void travel_beyond_the_field_of_regard(void **st)
{
    (void)st;
    expect_error("travel_95", "scene: x\nuntil: 0.1\nservo:\n  azimuth:\n    travel_deg: 95\n",
                 SCN_ERR_PARAMETER, 5, "servo.azimuth.travel");
    expect_error("travel_el", "scene: x\nservo:\n  elevation:\n    travel: 1.6\n",
                 SCN_ERR_PARAMETER, 4, "servo.elevation.travel");
    scn_error err;
    scn_scene *s = scn_scene_load(write_scene("travel_85", "scene: x\nservo:\n  azimuth:\n    travel_deg: 85\n"), &err);
    assert_non_null(s);
    scn_scene_free(s);
}

/* mission.start takes the phases a run can start in, and only those */
static void mission_start_search_or_orbit(void **st)
{
    (void)st;
    expect_error("start_track", "scene: x\nmission:\n  start: track\n", SCN_ERR_INPUT, 3, "mission.start");
    scn_error err;
    scn_scene *s = scn_scene_load(write_scene("start_orbit", "scene: x\nmission:\n  start: orbit\n"), &err);
    assert_non_null(s);
    char text[32];
    assert_int_equal(scn_scene_get_text(s, "mission.start", text, sizeof text, &err), 0);
    assert_string_equal(text, "orbit");
    scn_scene_free(s);
}

static void missing_file(void **st)
{
    (void)st;
    scn_error err;
    assert_null(scn_scene_load("no/such/scene.yaml", &err));
    assert_int_equal(err.status, SCN_ERR_IO);
    assert_string_equal(err.file, "no/such/scene.yaml");
}

static void shipped_scenes_load_and_round_trip(void **st)
{
    (void)st;
    const char *names[] = {"servo-step", "maneuver-hold"};
    for (int i = 0; i < 2; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, names[i]);
        scn_error err;
        scn_scene *s = scn_scene_load(path, &err);
        char buf[1024];
        if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
        assert_string_equal(scn_scene_name(s), names[i]);
        /* the resolved copy loads back and resolves to the same text */
        assert_int_equal(scn_scene_write(s, "resolved.yaml", &err), 0);
        scn_scene *back = scn_scene_load("resolved.yaml", &err);
        if (!back) fail_msg("resolved copy: %s", scn_error_format(&err, buf, sizeof buf));
        assert_int_equal(scn_scene_write(back, "resolved2.yaml", &err), 0);
        FILE *a = fopen("resolved.yaml", "r"), *b = fopen("resolved2.yaml", "r");
        char la[512], lb[512];
        int line = 0;
        while (fgets(la, sizeof la, a)) {
            line++;
            assert_non_null(fgets(lb, sizeof lb, b));
            if (line > 2) assert_string_equal(la, lb); /* lines 1-2 name the source file */
        }
        fclose(a);
        fclose(b);
        scn_scene_free(back);
        scn_scene_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(unknown_key),        cmocka_unit_test(wrong_type),
        cmocka_unit_test(negative_mass),      cmocka_unit_test(triangle_inequality),
        cmocka_unit_test(zero_inductance),    cmocka_unit_test(yaml_syntax),
        cmocka_unit_test(bad_enum_and_steps), cmocka_unit_test(rollout_before_rollin_ends),
        cmocka_unit_test(angle_in_radians_and_degrees), cmocka_unit_test(missing_file),
        cmocka_unit_test(repeated_keys),      cmocka_unit_test(booleans_true_or_false),
        cmocka_unit_test(travel_beyond_the_field_of_regard),
        cmocka_unit_test(mission_start_search_or_orbit),
        cmocka_unit_test(shipped_scenes_load_and_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
