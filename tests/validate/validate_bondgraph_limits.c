/* What the bond-graph engine does not do yet must be refused with a message, not run wrongly:
 * a user controller (the graph has no external servo mode) stops the run with SCN_ERR_STATE
 * naming the axis; without one the same scene runs. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

static int hold_zero(const scn_sensors *s, double *u, void *user)
{
    (void)s;
    (void)user;
    *u = 0.0;
    return 0;
}

static scn_sim *servo_step_on_bondgraph(void)
{
    scn_error err;
    scn_scene *sc = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &err);
    assert_non_null(sc);
    assert_int_equal(scn_scene_set_text(sc, "engine", "bondgraph", &err), 0);
    scn_sim *sim = scn_sim_create(sc, &err);
    scn_scene_free(sc);
    assert_non_null(sim);
    assert_string_equal(scn_sim_engine(sim), "bondgraph");
    return sim;
}

static void user_controller_refused(void **st)
{
    (void)st;
    scn_error err;
    char msg[1024];
    scn_sim *sim = servo_step_on_bondgraph();
    assert_int_equal(scn_sim_set_controller(sim, SCN_AXIS_ELEVATION, hold_zero, 1000.0, NULL), 0);
    int rc = scn_sim_run_until(sim, 0.01, &err);
    printf("%s\n", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(rc, SCN_ERR_STATE);
    assert_non_null(strstr(msg, "user-controller"));
    assert_non_null(strstr(msg, "elevation"));
    scn_sim_destroy(sim);
    /* the same scene without the controller runs */
    sim = servo_step_on_bondgraph();
    assert_int_equal(scn_sim_run_until(sim, 0.01, &err), 0);
    scn_sim_destroy(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(user_controller_refused)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
