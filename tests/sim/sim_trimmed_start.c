/* servo.start: trimmed (srv_axis_trim_state) on the servo-step scene, on both engines: the
 * aircraft is held fixed and both joints start at rest on their demands, so with the current
 * and the integrators trimmed the whole model starts in equilibrium and nothing moves before
 * the first demand step at 0.05 s.
 *   - trimmed: |epsilon(t) - epsilon(0)| and |alpha(t) - alpha(0)| stay below 1e-9 rad over
 *     [0, 0.05] s. An exact equilibrium leaves only the integrator's rounding (measured 5e-17
 *     rad on both engines); the bound is 10 times the scene's atol (1e-10 rad), far below
 *     the sag of the rest start, which the test also checks: above 1e-4 rad (measured
 *     1.18e-3 rad = 0.07 deg), so the assertion tells the two starts apart;
 *   - the trimmed current holds the static load: i_el(0) = tau_el(0) / (N_2 K_t) to 1e-12
 *     relative (the gearbox spring's torque on the load is N_2 k_s delta and the motor's K_t i
 *     balances k_s delta: algebra, exact to rounding);
 *   - the two engines agree on epsilon over 0 to 0.3 s, through the azimuth step, within
 *     1e-8 rad (their difference with the rest start is 1e-10; trimmed, measured 4e-13). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

#define NMAX 400

typedef struct trace {
    int n;
    double t[NMAX], alpha[NMAX], epsilon[NMAX], i_el[NMAX], tau_el[NMAX];
} trace;

static int record(const scn_sensors *s, void *ud)
{
    trace *tr = ud;
    if (tr->n >= NMAX) return 0;
    tr->t[tr->n] = s->t;
    tr->alpha[tr->n] = s->alpha;
    tr->epsilon[tr->n] = s->epsilon;
    tr->i_el[tr->n] = s->i_el;
    tr->tau_el[tr->n] = s->tau_el;
    tr->n++;
    return 0;
}

/* Run servo-step on engine with servo.start = start until t_end into tr. */
static void run(const char *engine, const char *start, double t_end, trace *tr)
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(scn_scene_set_text(scene, "servo.start", start, &err), 0);
    assert_int_equal(scn_scene_set_text(scene, "engine", engine, &err), 0);
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    tr->n = 0;
    scn_sim_set_observer(sim, record, tr);
    if (scn_sim_run_until(sim, t_end, &err)) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    scn_sim_destroy(sim);
    scn_scene_free(scene);
    assert_true(tr->n > 10);
}

/* The largest excursion of the joints from their initial angles before the first step. */
static double excursion(const trace *tr)
{
    double big = 0.0;
    for (int k = 0; k < tr->n && tr->t[k] <= 0.05; k++)
        big = fmax(big, fmax(fabs(tr->epsilon[k] - tr->epsilon[0]), fabs(tr->alpha[k] - tr->alpha[0])));
    return big;
}

static void check_engine(const char *engine)
{
    static trace rest, trim;
    run(engine, "rest", 0.05, &rest);
    run(engine, "trimmed", 0.05, &trim);
    const double sag_rest = excursion(&rest), sag_trim = excursion(&trim);
    print_message("%s: joints' excursion before the first step: rest %.3g rad, trimmed %.3g rad\n",
                  engine, sag_rest, sag_trim);
    assert_true(sag_rest > 1e-4);
    assert_true(sag_trim < 1e-9);
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", NULL);
    assert_non_null(scene);
    double N_2 = 0, K_t = 0;
    assert_int_equal(scn_scene_get(scene, "servo.elevation.N_2", &N_2, NULL), 0);
    assert_int_equal(scn_scene_get(scene, "servo.elevation.K_t", &K_t, NULL), 0);
    scn_scene_free(scene);
    const double i_hold = trim.tau_el[0] / (N_2 * K_t);
    print_message("%s: i_el(0) = %.9g A, tau_el(0) / (N_2 K_t) = %.9g A\n", engine, trim.i_el[0], i_hold);
    assert_true(fabs(trim.tau_el[0]) > 1.0); /* the antenna's weight is held: a real load */
    assert_true(fabs(trim.i_el[0] - i_hold) <= 1e-12 * fabs(i_hold));
}

static void trimmed_simbody(void **st)
{
    (void)st;
    check_engine("simbody");
}

static void trimmed_bondgraph(void **st)
{
    (void)st;
    check_engine("bondgraph");
}

static void engines_agree(void **st)
{
    (void)st;
    static trace sb, bg;
    run("simbody", "trimmed", 0.3, &sb);
    run("bondgraph", "trimmed", 0.3, &bg);
    assert_int_equal(sb.n, bg.n);
    double worst = 0.0;
    for (int k = 0; k < sb.n; k++) {
        assert_true(fabs(sb.t[k] - bg.t[k]) < 1e-12);
        worst = fmax(worst, fabs(sb.epsilon[k] - bg.epsilon[k]));
    }
    print_message("trimmed start, epsilon over 0 to 0.3 s: engines differ by at most %.3g rad\n", worst);
    assert_true(worst < 1e-8);
}

/* A trim the axis cannot hold is refused, naming the limit, on both engines: the elevation
 * axis holds the antenna's weight with about 1 A, so a power stage limited to 1 mV cannot
 * supply (R_dc + R_cs) i. */
static void refused(const char *engine, const char *key, const char *limit)
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &err);
    assert_non_null(scene);
    assert_int_equal(scn_scene_set_text(scene, "servo.start", "trimmed", &err), 0);
    assert_int_equal(scn_scene_set_text(scene, "engine", engine, &err), 0);
    assert_int_equal(scn_scene_set(scene, key, 1e-3, &err), 0);
    scn_sim *sim = scn_sim_create(scene, &err);
    print_message("%s, %s small: %s\n", engine, key, sim ? "(created)" : scn_error_format(&err, msg, sizeof msg));
    assert_null(sim);
    assert_int_equal(err.status, SCN_ERR_PARAMETER);
    assert_string_equal(err.field, "servo.start");
    assert_non_null(strstr(err.message, limit));
    scn_scene_free(scene);
}

static void refused_trims(void **st)
{
    (void)st;
    refused("simbody", "servo.elevation.V_bus", "servo.elevation.V_bus");
    refused("bondgraph", "servo.elevation.V_bus", "servo.elevation.V_bus");
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(trimmed_simbody),
                                       cmocka_unit_test(trimmed_bondgraph),
                                       cmocka_unit_test(engines_agree),
                                       cmocka_unit_test(refused_trims)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
