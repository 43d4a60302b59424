/* The sample table (scn_sensor_count/_info_get/_index/_value): every entry named once, the
 * lookup by name its inverse, each value the struct member of the same name (checked against
 * a list written here by hand from the struct's declaration), and timeseries.csv's header
 * the table's names in order. */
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

/* scn_sensors member by member, as scansim.h declares them, with the column name each has. */
typedef struct member {
    const char *name;
    size_t offset;
    int is_int;
} member;

#define M(n, f) {n, offsetof(scn_sensors, f), 0}
#define MI(n, f) {n, offsetof(scn_sensors, f), 1}
static const member members[] = {
    M("t", t), M("alpha", alpha), M("epsilon", epsilon), M("alpha_tach", alpha_tach),
    M("epsilon_tach", epsilon_tach), M("alpha_dot", alpha_dot), M("epsilon_dot", epsilon_dot),
    M("alpha_d", alpha_d), M("epsilon_d", epsilon_d), M("alpha_rate_d", alpha_rate_d),
    M("epsilon_rate_d", epsilon_rate_d), M("i_az", i_az), M("i_el", i_el), M("u_az", u_az),
    M("u_el", u_el), M("v_m_az", v_m_az), M("v_m_el", v_m_el), M("tau_az", tau_az),
    M("tau_el", tau_el), MI("mode_az", mode_az), MI("mode_el", mode_el), M("g_az", g_az),
    M("g_el", g_el), M("x", pos[0]), M("y", pos[1]), M("z", pos[2]), M("vx", vel[0]),
    M("vy", vel[1]), M("vz", vel[2]), M("psi", psi), M("theta", theta), M("phi", phi),
    M("p", pqr[0]), M("q", pqr[1]), M("r", pqr[2]), M("pointing_error", pointing_error),
    M("alpha_error", alpha_error), M("epsilon_error", epsilon_error), MI("phase", phase),
    M("target_x", target[0]), M("target_y", target[1]), M("target_z", target[2]),
    M("range", range), M("los_azimuth", los_azimuth), M("los_elevation", los_elevation),
    M("sideslip", sideslip),
};
#define NMEMBERS ((int)(sizeof members / sizeof members[0]))

static void names_unique_and_index_inverts(void **st)
{
    (void)st;
    int n = scn_sensor_count();
    assert_true(n > 0);
    for (int i = 0; i < n; i++) {
        scn_sensor_info a;
        assert_int_equal(scn_sensor_info_get(i, &a), 0);
        assert_true(a.name && a.name[0] && a.unit && a.unit[0] && a.description && a.description[0]);
        assert_int_equal(scn_sensor_index(a.name), i);
        for (int j = 0; j < i; j++) {
            scn_sensor_info b;
            scn_sensor_info_get(j, &b);
            assert_string_not_equal(a.name, b.name);
        }
    }
    scn_sensor_info x;
    assert_int_equal(scn_sensor_info_get(-1, &x), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sensor_info_get(n, &x), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sensor_info_get(0, NULL), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sensor_index("no_such_column"), -1);
    assert_int_equal(scn_sensor_index("alph"), -1); /* whole names only */
    assert_int_equal(scn_sensor_index(NULL), -1);
    assert_int_equal(scn_sensor_index("t"), 0); /* time first: the CSV's first column */
}

static void each_value_is_its_member(void **st)
{
    (void)st;
    /* every scalar member of scn_sensors is in the table, and nothing else */
    assert_int_equal(scn_sensor_count(), NMEMBERS);
    /* distinct values in every member (ints too: 1000 + k) */
    scn_sensors s;
    memset(&s, 0, sizeof s);
    for (int k = 0; k < NMEMBERS; k++) {
        char *p = (char *)&s + members[k].offset;
        if (members[k].is_int) *(int *)p = 1000 + k;
        else *(double *)p = 0.25 + k * 1.5;
    }
    s.boresight[0] = s.boresight[1] = s.boresight[2] = -7.0; /* not a column */
    for (int k = 0; k < NMEMBERS; k++) {
        int i = scn_sensor_index(members[k].name);
        if (i < 0) fail_msg("column %s missing", members[k].name);
        double want = members[k].is_int ? 1000 + k : 0.25 + k * 1.5;
        if (scn_sensor_value(&s, i) != want)
            fail_msg("%s: value %g, member holds %g", members[k].name, scn_sensor_value(&s, i), want);
    }
    assert_true(isnan(scn_sensor_value(NULL, 0)));
    assert_true(isnan(scn_sensor_value(&s, -1)));
    assert_true(isnan(scn_sensor_value(&s, scn_sensor_count())));
    /* units of a few entries, as the struct's comments give them */
    scn_sensor_info a;
    scn_sensor_info_get(scn_sensor_index("alpha"), &a);
    assert_string_equal(a.unit, "rad");
    scn_sensor_info_get(scn_sensor_index("i_az"), &a);
    assert_string_equal(a.unit, "A");
    scn_sensor_info_get(scn_sensor_index("vx"), &a);
    assert_string_equal(a.unit, "m/s");
}

static void csv_header_is_the_table(void **st)
{
    (void)st;
    scn_scene *s = load_shipped("servo-step");
    scn_error err;
    char buf[1024];
    assert_int_equal(scn_scene_set(s, "output.plots", 0, &err), 0);
    scn_results *res = scn_results_open(s, "header_run", &err);
    if (!res) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_string_equal(scn_results_dir(res), "header_run");
    scn_sim *sim = scn_sim_create(s, &err);
    assert_non_null(sim);
    scn_sim_set_results(sim, res);
    assert_int_equal(scn_sim_run_until(sim, 0.02, &err), 0); /* 1 kHz: rows at 0, 1, ..., 20 ms */
    scn_sensors last;
    scn_sim_sensors(sim, &last);
    long rows = scn_results_rows(res);
    assert_int_equal(rows, 21);
    assert_int_equal(scn_results_close(res, sim, 0, NULL, 0.0, &err), 0);
    scn_sim_destroy(sim);
    char *text = read_whole("header_run/timeseries.csv", NULL);
    /* the header, name by name */
    char *line = strtok(text, "\n");
    assert_non_null(line);
    char header[4096];
    snprintf(header, sizeof header, "%s", line);
    int i = 0;
    for (char *name = strtok(header, ","); name; name = strtok(NULL, ","), i++) {
        scn_sensor_info a;
        assert_int_equal(scn_sensor_info_get(i, &a), 0);
        assert_string_equal(name, a.name);
    }
    assert_int_equal(i, scn_sensor_count());
    /* as many lines after it as rows, the last at the time the run reached */
    free(text);
    text = read_whole("header_run/timeseries.csv", NULL);
    long lines = 0;
    const char *last_row = NULL;
    for (char *p = strchr(text, '\n'); p && p[1]; p = strchr(p + 1, '\n')) {
        lines++;
        last_row = p + 1;
    }
    assert_int_equal(lines, rows);
    assert_true(strtod(last_row, NULL) == last.t);
    free(text);
    scn_results_close(NULL, NULL, 0, NULL, 0, NULL); /* safe on NULL */
    assert_int_equal(scn_results_rows(NULL), 0);
    assert_string_equal(scn_results_dir(NULL), "");
    scn_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(names_unique_and_index_inverts),
        cmocka_unit_test(each_value_is_its_member),
        cmocka_unit_test(csv_header_is_the_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
