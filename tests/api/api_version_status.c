/* The public API's version, status names and error record (c_api/include/scansim/scansim.h). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

static void version_matches_header(void **state)
{
    (void)state;
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", SCN_VERSION_MAJOR, SCN_VERSION_MINOR,
             SCN_VERSION_PATCH);
    assert_string_equal(scn_version(), expect);
    assert_int_equal(scn_version_number(), SCN_VERSION_NUMBER);
}

static void every_status_has_a_distinct_name(void **state)
{
    (void)state;
    const int codes[] = {SCN_OK,        SCN_ERR_ARGUMENT, SCN_ERR_NOMEM,   SCN_ERR_IO,
                         SCN_ERR_PARSE, SCN_ERR_INPUT,    SCN_ERR_PARAMETER, SCN_ERR_SOLVER,
                         SCN_ERR_CALLBACK, SCN_ERR_PLANT, SCN_ERR_STATE,   SCN_ERR_INTERNAL};
    const size_t n = sizeof codes / sizeof codes[0];
    for (size_t i = 0; i < n; i++) {
        assert_string_not_equal(scn_status_name(codes[i]), "SCN_UNKNOWN");
        assert_true(i == 0 ? codes[i] == 0 : codes[i] < 0);
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(scn_status_name(codes[i]), scn_status_name(codes[j]));
    }
    assert_string_equal(scn_status_name(12345), "SCN_UNKNOWN");
}

static void error_record_names_file_line_and_field(void **state)
{
    (void)state;
    /* records filled by the library itself, through the public API only */
    scn_error err;
    char buf[1024], expect[1400];
    const char *text = "scene: x\nservo:\n  azimuth:\n    L_a: 0\n";
    assert_null(scn_scene_load_string(text, strlen(text), "bad.yaml", &err));
    assert_int_equal(err.status, SCN_ERR_PARAMETER);
    assert_string_equal(err.file, "bad.yaml");
    assert_int_equal(err.line, 4);
    assert_string_equal(err.field, "servo.azimuth.L_a");
    assert_true(strlen(err.message) > 0);
    snprintf(expect, sizeof expect, "bad.yaml:4: servo.azimuth.L_a: %s", err.message);
    assert_string_equal(scn_error_format(&err, buf, sizeof buf), expect);
    assert_non_null(strstr(buf, "must be > 0"));
    /* no line: the file and the message */
    assert_null(scn_scene_load("no/such/scene.yaml", &err));
    assert_int_equal(err.status, SCN_ERR_IO);
    assert_int_equal(err.line, 0);
    assert_string_equal(err.field, "");
    snprintf(expect, sizeof expect, "no/such/scene.yaml: %s", err.message);
    assert_string_equal(scn_error_format(&err, buf, sizeof buf), expect);
    /* no file: the key and the message */
    scn_scene *s = scn_scene_create_default();
    assert_int_equal(scn_scene_set(s, "servo.azimuth.K_q", 1.0, &err), SCN_ERR_INPUT);
    assert_string_equal(err.file, "");
    snprintf(expect, sizeof expect, "servo.azimuth.K_q: %s", err.message);
    assert_string_equal(scn_error_format(&err, buf, sizeof buf), expect);
    scn_scene_free(s);
    /* truncation keeps a NUL and the start of the text */
    char tiny[8];
    scn_error_format(&err, tiny, sizeof tiny);
    assert_int_equal(strlen(tiny), 7);
    assert_memory_equal(tiny, "servo.a", 7);
    /* clear: every part empty, and a cleared record formats as its status name */
    scn_error_clear(&err);
    assert_int_equal(err.status, SCN_OK);
    assert_string_equal(err.file, "");
    assert_int_equal(err.line, 0);
    assert_string_equal(err.field, "");
    assert_string_equal(err.message, "");
    assert_string_equal(scn_error_format(&err, buf, sizeof buf), "SCN_OK");
    assert_string_equal(scn_error_format(NULL, buf, sizeof buf), "");
    scn_error_clear(NULL); /* safe on NULL */
    /* a success clears what an earlier failure left */
    assert_null(scn_scene_load("no/such/scene.yaml", &err));
    s = scn_scene_create_default();
    assert_int_equal(scn_scene_set(s, "until", 2.0, &err), 0);
    assert_int_equal(err.status, SCN_OK);
    assert_string_equal(err.file, "");
    scn_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(version_matches_header),
        cmocka_unit_test(every_status_has_a_distinct_name),
        cmocka_unit_test(error_record_names_file_line_and_field),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
