/* The Cardan limit on both engines (docs/model.md, section 7): W(eta) has 1/cos(theta), so an
 * engine whose aircraft reaches |theta| > 89 deg stops with SCN_ERR_PLANT instead of
 * integrating through the singularity.
 *   - The tumble scene (tests/validate/tumble.yaml: no gravity, no drag) pitching up at
 *     q = 1 rad/s with p = r = 0 reaches 89 deg near t = 1.553 s. Both engines fail there
 *     with SCN_ERR_PLANT and the plant's words, at times within 1 ms of each other; the last
 *     output sample of each is below the limit and less than 1 ms (one sample, 1 kHz) before
 *     the failure, so neither stops early nor passes the limit.
 *   - scn_sim_set_state refuses a state with theta = 89.5 deg (SCN_ERR_PLANT) and takes one
 *     with 88 deg, on both engines. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scansim/scansim.h"

#define DEG (3.14159265358979323846 / 180.0)
#define LIMIT_WORDS "beyond +-89 deg: Cardan angles are singular at +-90 deg"

typedef struct {
    double t, theta; /* the last output sample */
} last_sample;

static int remember(const scn_sensors *s, void *user)
{
    last_sample *l = user;
    l->t = s->t;
    l->theta = s->theta;
    return 0;
}

static scn_scene *tumble(const char *engine, double theta0)
{
    scn_error err;
    char buf[1024];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/tests/validate/tumble.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_set_text(scene, "engine", engine, &err), 0);
    assert_int_equal(scn_scene_set(scene, "aircraft.initial.pqr[0]", 0.0, &err), 0);
    assert_int_equal(scn_scene_set(scene, "aircraft.initial.pqr[1]", 1.0, &err), 0);
    assert_int_equal(scn_scene_set(scene, "aircraft.initial.pqr[2]", 0.0, &err), 0);
    assert_int_equal(scn_scene_set(scene, "aircraft.initial.theta", theta0, &err), 0);
    return scene;
}

/* Run the pitching tumble on engine: the status, the time it stopped at, the last sample. */
static int run(const char *engine, double *t_fail, last_sample *last, char *msg, size_t len)
{
    scn_error err;
    scn_scene *scene = tumble(engine, 0.0);
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, len));
    last->t = last->theta = NAN;
    assert_int_equal(scn_sim_set_observer(sim, remember, last), 0);
    int rc = scn_sim_run_until(sim, 2.0, &err);
    scn_error_format(&err, msg, len);
    *t_fail = scn_sim_time(sim);
    printf("%s: %s at t = %.9g s, last sample t = %.9g s theta = %.6f deg: %s\n", engine,
           scn_status_name(rc), *t_fail, last->t, last->theta / DEG, msg);
    scn_sim_destroy(sim);
    return rc;
}

static void both_engines_stop_at_the_limit(void **st)
{
    (void)st;
    double t_sb, t_bg;
    last_sample l_sb, l_bg;
    char m_sb[1024], m_bg[1024];
    int rc_sb = run("simbody", &t_sb, &l_sb, m_sb, sizeof m_sb);
    int rc_bg = run("bondgraph", &t_bg, &l_bg, m_bg, sizeof m_bg);
    assert_int_equal(rc_sb, SCN_ERR_PLANT);
    assert_int_equal(rc_bg, SCN_ERR_PLANT);
    assert_non_null(strstr(m_sb, LIMIT_WORDS));
    assert_non_null(strstr(m_bg, LIMIT_WORDS));
    /* q = 1 rad/s reaches 89 deg = 1.5533 rad near 1.553 s (the scanning servos' reaction
     * torques change q a little) */
    assert_true(t_sb > 1.50 && t_sb < 1.56);
    assert_true(fabs(t_sb - t_bg) < 1e-3);
    const last_sample *l[2] = {&l_sb, &l_bg};
    const double tf[2] = {t_sb, t_bg};
    for (int k = 0; k < 2; k++) {
        assert_true(fabs(l[k]->theta) <= 89.0 * DEG);
        assert_true(l[k]->theta > 88.9 * DEG);
        assert_true(tf[k] - l[k]->t >= 0 && tf[k] - l[k]->t < 1e-3);
    }
}

/* The index of theta in engine's state vector: the first entry that differs by exactly the
 * difference of two initial thetas (g = 0: the servos' rest states do not depend on it). */
static int theta_index(const char *engine, double *y, int *n)
{
    scn_error err;
    char buf[1024];
    double *y2 = NULL;
    int k = -1;
    for (int pass = 0; pass < 2; pass++) {
        scn_scene *scene = tumble(engine, pass ? 0.2 : 0.1);
        scn_sim *sim = scn_sim_create(scene, &err);
        scn_scene_free(scene);
        if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
        *n = scn_sim_state_size(sim);
        assert_true(*n > 0 && *n <= 4096);
        assert_int_equal(scn_sim_get_state(sim, pass ? (y2 = malloc(*n * sizeof *y2)) : y, *n), 0);
        scn_sim_destroy(sim);
    }
    for (int i = 0; i < *n && k < 0; i++)
        if (fabs(y2[i] - y[i] - 0.1) < 1e-12) k = i;
    free(y2);
    return k;
}

static void set_state_refuses_beyond_the_limit(void **st)
{
    (void)st;
    static const char *const engines[2] = {"simbody", "bondgraph"};
    for (int k = 0; k < 2; k++) {
        scn_error err;
        char buf[1024];
        static double y[4096];
        int n = 0;
        int i = theta_index(engines[k], y, &n);
        assert_true(i >= 0);
        scn_scene *scene = tumble(engines[k], 0.1);
        scn_sim *sim = scn_sim_create(scene, &err);
        scn_scene_free(scene);
        if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
        y[i] = 89.5 * DEG;
        assert_int_equal(scn_sim_set_state(sim, y, n), SCN_ERR_PLANT);
        y[i] = 88.0 * DEG;
        assert_int_equal(scn_sim_set_state(sim, y, n), 0);
        scn_sim_destroy(sim);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(both_engines_stop_at_the_limit),
                                       cmocka_unit_test(set_state_refuses_beyond_the_limit)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
