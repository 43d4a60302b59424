/* Scene parameters by dotted key (scn_scene_set/get/set_text/get_text, scn_scene_key_info):
 * each kind of key, the errors and that a refused value leaves the scene as it was, that a
 * change made in C runs exactly like the same change written in the file, and that every key
 * of the schema reads back as text that sets the scene to the same resolved file. */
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

#define DEG (3.14159265358979323846 / 180.0)

static void set_ok(scn_scene *s, const char *key, double v)
{
    scn_error err;
    char buf[1024];
    if (scn_scene_set(s, key, v, &err)) fail_msg("set %s: %s", key, scn_error_format(&err, buf, sizeof buf));
}

static double get(const scn_scene *s, const char *key)
{
    scn_error err;
    char buf[1024];
    double v = NAN;
    if (scn_scene_get(s, key, &v, &err)) fail_msg("get %s: %s", key, scn_error_format(&err, buf, sizeof buf));
    return v;
}

static void each_kind_of_key(void **st)
{
    (void)st;
    scn_scene *s = load_shipped("servo-step");
    /* a number */
    set_ok(s, "servo.azimuth.K_p", 123.5);
    assert_true(get(s, "servo.azimuth.K_p") == 123.5);
    /* an angle by its _deg form: stored in radians, read back in either form */
    set_ok(s, "scanner.alpha_deg", 10.0);
    assert_true(get(s, "scanner.alpha") == 10.0 * DEG);
    assert_true(fabs(get(s, "scanner.alpha_deg") - (10.0)) <= 1e-12);
    /* one component of a vector; the others stay */
    double y0 = get(s, "aircraft.initial.position[0]"), y1 = get(s, "aircraft.initial.position[1]");
    set_ok(s, "aircraft.initial.position[2]", -3000.0);
    assert_true(get(s, "aircraft.initial.position[2]") == -3000.0);
    assert_true(get(s, "aircraft.initial.position[0]") == y0);
    assert_true(get(s, "aircraft.initial.position[1]") == y1);
    /* a component of an angle vector, in degrees */
    set_ok(s, "aircraft.initial.pqr_deg[1]", 10.0);
    assert_true(get(s, "aircraft.initial.pqr[1]") == 10.0 * DEG);
    assert_true(fabs(get(s, "aircraft.initial.pqr_deg[1]") - 10.0) <= 1e-12);
    assert_true(get(s, "aircraft.initial.pqr[0]") == 0.0);
    set_ok(s, "aircraft.initial.pqr[1]", 0.0);
    /* a step of a steps demand (servo-step: one azimuth step at 0.05 s to 5 deg) */
    assert_true(get(s, "demand.azimuth.steps[0].t") == 0.05);
    assert_true(fabs(get(s, "demand.azimuth.steps[0].angle") - (5.0 * DEG)) <= 1e-15);
    set_ok(s, "demand.azimuth.steps[0].t", 0.1);
    set_ok(s, "demand.azimuth.steps[0].angle_deg", 7.0);
    assert_true(get(s, "demand.azimuth.steps[0].t") == 0.1);
    assert_true(get(s, "demand.azimuth.steps[0].angle") == 7.0 * DEG);
    /* a bool, both ways */
    assert_true(get(s, "aircraft.fixed") == 1.0);
    set_ok(s, "aircraft.fixed", 0);
    assert_true(get(s, "aircraft.fixed") == 0.0);
    set_ok(s, "aircraft.fixed", 1);
    assert_true(get(s, "aircraft.fixed") == 1.0);
    /* a name, by its text; scn_scene_get gives its index among the names */
    scn_error err;
    char text[256];
    assert_int_equal(scn_scene_set_text(s, "demand.azimuth.type", "scan", &err), 0);
    assert_int_equal(scn_scene_get_text(s, "demand.azimuth.type", text, sizeof text, &err), 0);
    assert_string_equal(text, "scan");
    assert_true(get(s, "demand.azimuth.type") == 2.0); /* fixed, steps, scan */
    /* numbers by text as well */
    assert_int_equal(scn_scene_set_text(s, "servo.elevation.K_v", "3.25", &err), 0);
    assert_true(get(s, "servo.elevation.K_v") == 3.25);
    assert_int_equal(scn_scene_set_text(s, "environment.disturbance", "[1, 2, 3]", &err), 0);
    assert_true(get(s, "environment.disturbance[1]") == 2.0);
    scn_scene_free(s);
}

/* key fails with status, the field names the key, and the resolved scene is byte-identical */
static void expect_refused(scn_scene *s, const char *key, int rc, int status)
{
    (void)s;
    assert_int_equal(rc, status);
    write_resolved(s, "after.yaml");
    if (!files_equal("before.yaml", "after.yaml")) fail_msg("%s: a refused value changed the scene", key);
}

static void errors_name_the_key_and_change_nothing(void **st)
{
    (void)st;
    scn_scene *s = load_shipped("servo-step");
    write_resolved(s, "before.yaml");
    scn_error err;
    char buf[1024];
    /* unknown key */
    expect_refused(s, "K_q", scn_scene_set(s, "servo.azimuth.K_q", 1.0, &err), SCN_ERR_INPUT);
    assert_int_equal(err.status, SCN_ERR_INPUT);
    assert_string_equal(err.field, "servo.azimuth.K_q");
    printf("unknown key   -> %s\n", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_get(s, "servo.azimuth.K_q", &(double){0}, &err), SCN_ERR_INPUT);
    expect_refused(s, "steps[1]", scn_scene_set(s, "demand.azimuth.steps[1].t", 0.5, &err), SCN_ERR_INPUT);
    assert_string_equal(err.field, "demand.azimuth.steps[1].t"); /* only the steps it has */
    expect_refused(s, "[3]", scn_scene_set(s, "aircraft.initial.position[3]", 1.0, &err), SCN_ERR_INPUT);
    /* wrong kind: a name as a number, a whole vector as a number, a bool that is neither */
    expect_refused(s, "type", scn_scene_set(s, "demand.azimuth.type", 1.0, &err), SCN_ERR_INPUT);
    assert_string_equal(err.field, "demand.azimuth.type");
    expect_refused(s, "position", scn_scene_set(s, "aircraft.initial.position", 1.0, &err), SCN_ERR_INPUT);
    expect_refused(s, "fixed", scn_scene_set(s, "aircraft.fixed", 0.5, &err), SCN_ERR_INPUT);
    expect_refused(s, "fixed text", scn_scene_set_text(s, "aircraft.fixed", "maybe", &err), SCN_ERR_INPUT);
    assert_string_equal(err.field, "aircraft.fixed");
    expect_refused(s, "K_p text", scn_scene_set_text(s, "servo.azimuth.K_p", "fast", &err), SCN_ERR_INPUT);
    assert_string_equal(err.field, "servo.azimuth.K_p");
    expect_refused(s, "mode", scn_scene_set_text(s, "demand.mode", "wander", &err), SCN_ERR_INPUT);
    assert_string_equal(err.field, "demand.mode");
    assert_non_null(strstr(err.message, "hold_inertial")); /* says what it takes */
    expect_refused(s, "NaN", scn_scene_set(s, "until", NAN, &err), SCN_ERR_INPUT);
    /* refused by the key's range and by the module's check (the servo's L_a > 0) */
    expect_refused(s, "mass", scn_scene_set(s, "antenna.mass", -1.0, &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "antenna.mass");
    expect_refused(s, "L_a", scn_scene_set(s, "servo.elevation.L_a", 0.0, &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "servo.elevation.L_a");
    assert_string_equal(err.file, ""); /* no file: the key is the place */
    assert_int_equal(err.line, 0);
    printf("L_a = 0       -> %s\n", scn_error_format(&err, buf, sizeof buf));
    expect_refused(s, "L_a text", scn_scene_set_text(s, "servo.elevation.L_a", "0", &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "servo.elevation.L_a");
    /* a scene rule: |theta| <= 80 deg */
    expect_refused(s, "theta", scn_scene_set(s, "aircraft.initial.theta_deg", 85.0, &err), SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "aircraft.initial.theta_deg"); /* named as it was set */
    /* NULL arguments */
    assert_int_equal(scn_scene_set(NULL, "until", 1.0, &err), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_set(s, NULL, 1.0, &err), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_get(s, "until", NULL, &err), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_set_text(s, "until", NULL, &err), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_get_text(s, "until", NULL, 0, &err), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_key_info(-1, &(scn_key_info){0}), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_scene_key_info(scn_scene_key_count(), &(scn_key_info){0}), SCN_ERR_ARGUMENT);
    scn_scene_free(s);
}

/* Run a scene to t_end; the sensors there. */
static scn_sensors run_to(const scn_scene *s, double t_end)
{
    scn_error err;
    char buf[1024];
    scn_sim *sim = scn_sim_create(s, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    if (scn_sim_run_until(sim, t_end, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sensors out;
    assert_int_equal(scn_sim_sensors(sim, &out), 0);
    scn_sim_destroy(sim);
    return out;
}

static void a_change_in_c_runs_like_the_change_in_the_file(void **st)
{
    (void)st;
    /* servo-step with a stiffer azimuth loop and a 3 deg step at 0.08 s, once from the file's
     * text and once set in C; the run is deterministic, so the sensors agree exactly */
    size_t len;
    char path[512];
    snprintf(path, sizeof path, "%s/scenes/servo-step.yaml", SCANSIM_SOURCE_DIR);
    char *text = read_whole(path, &len);
    const char *from = "      - {t: 0.05, angle_deg: 5}\n";
    char *at = strstr(text, from);
    assert_non_null(at);
    char changed[8192];
    snprintf(changed, sizeof changed, "%.*s      - {t: 0.08, angle_deg: 3}\n%s"
                                      "servo:\n  azimuth:\n    K_p: 150\n    K_v: 2.5\n",
             (int)(at - text), text, at + strlen(from));
    scn_error err;
    char buf[1024];
    scn_scene *file = scn_scene_load_string(changed, strlen(changed), "changed.yaml", &err);
    if (!file) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_scene *c = load_shipped("servo-step");
    scn_sensors plain = run_to(c, 0.4);
    set_ok(c, "servo.azimuth.K_p", 150);
    assert_int_equal(scn_scene_set_text(c, "servo.azimuth.K_v", "2.5", &err), 0);
    set_ok(c, "demand.azimuth.steps[0].t", 0.08);
    set_ok(c, "demand.azimuth.steps[0].angle_deg", 3);
    scn_sensors a = run_to(file, 0.4), b = run_to(c, 0.4);
    int differ = 0;
    for (int i = 0; i < scn_sensor_count(); i++) {
        double va = scn_sensor_value(&a, i), vb = scn_sensor_value(&b, i);
        assert_true(va == vb || (isnan(va) && isnan(vb))); /* NaN: undefined in both runs */
        differ += scn_sensor_value(&a, i) != scn_sensor_value(&plain, i);
    }
    /* and the change did change the run (so the equality above says something) */
    assert_true(fabs(a.alpha - 3.0 * DEG) < 0.05 * 3.0 * DEG);
    assert_true(fabs(plain.alpha - 5.0 * DEG) < 0.05 * 5.0 * DEG);
    assert_true(differ > 5);
    printf("alpha at 0.4 s: %.9f deg (file) %.9f deg (set), %.9f deg unchanged\n", a.alpha / DEG,
           b.alpha / DEG, plain.alpha / DEG);
    free(text);
    scn_scene_free(file);
    scn_scene_free(c);
}

/* Over every key of the schema: get_text, then set_text of that text leaves the resolved scene
 * byte-identical. A key of a list's elements ("target.segments[i].kind") reads the element
 * default and is not a key to set (one element is: target.segments[0].kind). Returns the number
 * of keys checked, those of list elements included. */
static int text_round_trip_every_key(scn_scene *s, const char *label)
{
    write_resolved(s, "rt_before.yaml");
    /* a derived value set as text becomes the scene's own (it stops following its base): the
     * `derived` list, set back last, makes it follow again */
    char derived[2048];
    scn_error derr;
    assert_int_equal(scn_scene_get_text(s, "derived", derived, sizeof derived, &derr), 0);
    int n = scn_scene_key_count(), checked = 0;
    for (int i = 0; i < n; i++) {
        scn_key_info k;
        assert_int_equal(scn_scene_key_info(i, &k), 0);
        char text[2048], buf[1024];
        scn_error err;
        if (scn_scene_get_text(s, k.key, text, sizeof text, &err))
            fail_msg("%s: get_text %s: %s", label, k.key, scn_error_format(&err, buf, sizeof buf));
        if (strstr(k.key, "[i].")) {
            assert_int_equal(scn_scene_set_text(s, k.key, text, &err), SCN_ERR_INPUT);
            checked++;
            continue;
        }
        if (scn_scene_set_text(s, k.key, text, &err))
            fail_msg("%s: set_text %s '%s': %s", label, k.key, text, scn_error_format(&err, buf, sizeof buf));
        if (scn_scene_set_text(s, "derived", derived, &err))
            fail_msg("%s: set_text derived '%s': %s", label, derived, scn_error_format(&err, buf, sizeof buf));
        write_resolved(s, "rt_after.yaml");
        if (!files_equal("rt_before.yaml", "rt_after.yaml"))
            fail_msg("%s: %s = '%s' read back as text changes the scene", label, k.key, text);
        checked++;
    }
    printf("%s: %d keys read and set back as text, resolved scene unchanged\n", label, checked);
    return checked;
}

static void every_key_reads_back_as_text(void **st)
{
    (void)st;
    scn_scene *d = scn_scene_create_default();
    assert_non_null(d);
    int n = text_round_trip_every_key(d, "default");
    assert_int_equal(n, scn_scene_key_count());
    assert_true(n > 100); /* the schema has every section: aircraft, servos, demand, ... */
    scn_scene *m = load_shipped("maneuver-hold"), *s = load_shipped("servo-step");
    text_round_trip_every_key(m, "maneuver-hold");
    text_round_trip_every_key(s, "servo-step");
    /* a steps list as text: the list itself */
    char text[512];
    scn_error err;
    assert_int_equal(scn_scene_get_text(s, "demand.azimuth.steps", text, sizeof text, &err), 0);
    char t0[64], a0[64], expect[200];
    assert_int_equal(scn_scene_get_text(s, "demand.azimuth.steps[0].t", t0, sizeof t0, &err), 0);
    assert_int_equal(scn_scene_get_text(s, "demand.azimuth.steps[0].angle", a0, sizeof a0, &err), 0);
    snprintf(expect, sizeof expect, "[{t: %s, angle: %s}]", t0, a0);
    assert_string_equal(text, expect);
    assert_string_equal(t0, "0.05");
    assert_int_equal(scn_scene_set_text(s, "demand.azimuth.steps", "[{t: 0.1, angle_deg: 2}, {t: 0.3, angle_deg: 4}]", &err), 0);
    assert_true(get(s, "demand.azimuth.steps[1].angle") == 4.0 * DEG);
    assert_int_equal(scn_scene_set_text(s, "demand.azimuth.steps", "[{t: 0.3, angle: 0}, {t: 0.1, angle: 0}]", &err),
                     SCN_ERR_INPUT);
    assert_string_equal(err.field, "demand.azimuth.steps[1]");
    /* text keys take the text as it is, colons and all */
    assert_int_equal(scn_scene_set_text(s, "description", "a: b, # c", &err), 0);
    assert_int_equal(scn_scene_get_text(s, "description", text, sizeof text, &err), 0);
    assert_string_equal(text, "a: b, # c");
    scn_scene_free(d);
    scn_scene_free(m);
    scn_scene_free(s);
}

static void key_info_describes_every_key(void **st)
{
    (void)st;
    int n = scn_scene_key_count(), angles = 0, found_kp = 0, found_segment_kind = 0;
    for (int i = 0; i < n; i++) {
        scn_key_info k;
        assert_int_equal(scn_scene_key_info(i, &k), 0);
        assert_true(k.key[0] && k.kind && k.unit && k.doc && k.doc[0]);
        for (int j = 0; j < i; j++) {
            scn_key_info o;
            scn_scene_key_info(j, &o);
            assert_string_not_equal(k.key, o.key);
        }
        if (!strcmp(k.kind, "number")) assert_true(k.unit[0]);
        if (!strcmp(k.kind, "name")) assert_true(k.values[0]);
        angles += k.angle;
        if (!strcmp(k.key, "servo.azimuth.K_p")) {
            found_kp = 1;
            assert_string_equal(k.unit, "V/rad");
            assert_string_equal(k.kind, "number");
        }
        if (!strcmp(k.key, "scanner.alpha")) assert_true(k.angle);
        if (!strcmp(k.key, "target.segments[i].kind")) { /* the keys of a list's elements */
            found_segment_kind = 1;
            assert_string_equal(k.kind, "name");
            scn_scene *d = scn_scene_create_default();
            char text[64];
            scn_error err;
            assert_int_equal(scn_scene_get_text(d, k.key, text, sizeof text, &err), 0);
            assert_string_equal(text, "straight"); /* what an element without kind is */
            scn_scene_free(d);
        }
        if (!strcmp(k.key, "target.segments[i].turn_rate")) assert_true(k.angle);
    }
    assert_true(found_kp);
    assert_true(found_segment_kind);
    assert_true(angles > 10);
}

static void load_string_is_load(void **st)
{
    (void)st;
    const char *names[] = {"servo-step", "maneuver-hold"};
    for (int i = 0; i < 2; i++) {
        char path[512], buf[1024];
        snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, names[i]);
        size_t len;
        char *text = read_whole(path, &len);
        scn_error err;
        scn_scene *a = scn_scene_load(path, &err);
        scn_scene *b = scn_scene_load_string(text, len, path, &err);
        if (!a || !b) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
        write_resolved(a, "from_file.yaml");
        write_resolved(b, "from_text.yaml");
        assert_true(files_equal("from_file.yaml", "from_text.yaml"));
        free(text);
        scn_scene_free(a);
        scn_scene_free(b);
    }
}

static void load_string_reads_len_bytes(void **st)
{
    (void)st;
    /* the bytes after len are not read: the unknown key there is never seen */
    const char *text = "scene: short\nbogus: 1\n";
    scn_error err;
    char buf[1024];
    scn_scene *s = scn_scene_load_string(text, strlen("scene: short\n"), NULL, &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_string_equal(scn_scene_name(s), "short");
    scn_scene_free(s);
    assert_null(scn_scene_load_string(text, strlen(text), NULL, &err));
    assert_string_equal(err.file, "(memory)");
    assert_int_equal(err.line, 2);
    assert_string_equal(err.field, "bogus");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_kind_of_key),
        cmocka_unit_test(errors_name_the_key_and_change_nothing),
        cmocka_unit_test(a_change_in_c_runs_like_the_change_in_the_file),
        cmocka_unit_test(every_key_reads_back_as_text),
        cmocka_unit_test(key_info_describes_every_key),
        cmocka_unit_test(load_string_is_load),
        cmocka_unit_test(load_string_reads_len_bytes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
