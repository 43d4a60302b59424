/* The first output sample of a mission scene (t = 0, delivered just after the mission starts)
 * is the same on both engines: the bond-graph engine caches the shared controls by (t, y), and
 * the mission's start changes the demands at the same (t, y), so its first sample used to show
 * the controls from before the start (alpha_rate_d NaN, u_az clamped at -10 V, v_m_az -48 V)
 * while the Simbody engine showed 0. search-orbit starts at rest in SEARCH: at t = 0 both
 * engines give the same commands, motor voltages and rate demands to within 1e-9 (the
 * engines' states are equal at t = 0, and so are these functions of them). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "scansim/scansim.h"

static int first_only(const scn_sensors *s, void *user)
{
    scn_sensors *first = user;
    if (s->t == 0.0) *first = *s;
    return 0;
}

static scn_sensors first_sample(const char *engine)
{
    scn_error err;
    char buf[1024];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/search-orbit.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_set_text(scene, "engine", engine, &err), 0);
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sensors first = {.t = NAN};
    scn_sim_set_observer(sim, first_only, &first);
    if (scn_sim_run_until(sim, 0.05, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim_destroy(sim);
    assert_true(first.t == 0.0);
    return first;
}

static void first_sample_agrees(void **st)
{
    (void)st;
    scn_sensors a = first_sample("simbody"), b = first_sample("bondgraph");
    const struct { const char *name; double sa, sb; } v[] = {
        {"u_az", a.u_az, b.u_az},          {"u_el", a.u_el, b.u_el},
        {"v_m_az", a.v_m_az, b.v_m_az},    {"v_m_el", a.v_m_el, b.v_m_el},
        {"alpha_rate_d", a.alpha_rate_d, b.alpha_rate_d},
        {"epsilon_rate_d", a.epsilon_rate_d, b.epsilon_rate_d}};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
        printf("  %-15s simbody %.9g, bondgraph %.9g\n", v[k].name, v[k].sa, v[k].sb);
        assert_true(isfinite(v[k].sb));
        assert_true(fabs(v[k].sa - v[k].sb) <= 1e-9);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(first_sample_agrees)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
