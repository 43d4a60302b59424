/* The bond-graph engine's kept Jacobian (BG_JAC_KEPT, bondgraph/src/jac_kept.c): dF/dy and
 * dF/dy' formed apart and recombined for each new cj; formed again only when BG_KEPT_MAX_AGE
 * (51) steps old, after a Newton convergence failure, at a restart (mode switches, flight-plan
 * events), or when IDA asks with a cj within its own factor of the last one (its first request
 * after a restart, Newton's after a failure with the matrix it had).
 *
 * Each of servo-step and maneuver-hold runs on the bond-graph engine three times: a reference
 * with IDA's own difference quotients formed at every request (solver.jacobian: difference) at
 * the tolerances / 100, then the kept Jacobian (the default) and the difference quotients at
 * the scene's tolerances. Then
 *   - the angles alpha and epsilon of both runs must stay within the global-error bound of
 *     tests/sim/sim_sampled_input.c against the reference: 200 weighted tolerances
 *     rtol |x| + atol at every output sample (measured: at most 11);
 *   - every signal (the angles, i_az, i_el) must be as accurate with the kept matrix as with
 *     fresh ones: its error at most 1.5 times the difference run's plus 20. The currents are
 *     weighed here with the scene's atol, far below what IDA's weights make of them (the graph's
 *     unknowns are flux linkages and voltages), so their errors are large in this norm (up to
 *     2400 on servo-step), the same for both runs (measured within 13 %);
 *   - a stale matrix only slows Newton (the residual is exact), so the kept one must not cost
 *     steps: at most 10 % (plus 5) more than the difference quotients (measured +3 % and
 *     +6 %). Keeping the matrix until a restart, whatever its age or Newton's failures, fails
 *     here on both scenes (+10 % steps, 45 Newton failures on maneuver-hold, where alpha's
 *     error grows from 1.2 to 7.7);
 *   - and it must be kept: at most steps / 51 + Newton failures + 2 per event + 2 matrices
 *     formed (measured 44 and 45), fewer than half of the difference run's (240 and 164). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scansim/scansim.h"

#define NOUT 2200 /* samples: maneuver-hold 20 s at 100 Hz, servo-step 1.2 s at 1 kHz */

typedef struct trace {
    int n;
    double x[4][NOUT]; /* alpha, epsilon, i_az, i_el */
} trace;

static int record(const scn_sensors *s, void *ud)
{
    trace *tr = ud;
    if (tr->n < NOUT) {
        tr->x[0][tr->n] = s->alpha;
        tr->x[1][tr->n] = s->epsilon;
        tr->x[2][tr->n] = s->i_az;
        tr->x[3][tr->n] = s->i_el;
        tr->n++;
    }
    return 0;
}

/* scene on the bond-graph engine with jacobian, tolerances divided by tighten; the scene's rtol
 * and atol into *rtol, *atol. */
static void run(const char *scene_file, const char *jacobian, double tighten, trace *tr,
                scn_stats *st, double *rtol, double *atol)
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(scene_file, &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(scn_scene_set_text(scene, "engine", "bondgraph", &err), 0);
    assert_int_equal(scn_scene_set_text(scene, "solver.jacobian", jacobian, &err), 0);
    assert_int_equal(scn_scene_get(scene, "solver.rtol", rtol, &err), 0);
    assert_int_equal(scn_scene_get(scene, "solver.atol", atol, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.rtol", *rtol / tighten, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.atol", *atol / tighten, &err), 0);
    const double until = scn_scene_until(scene);
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    tr->n = 0;
    assert_int_equal(scn_sim_set_observer(sim, record, tr), 0);
    if (scn_sim_run_until(sim, until, &err) != 0) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    scn_sim_stats(sim, st);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

/* The largest difference from ref over the samples of signal c, in weighted tolerances. */
static double weighted_error(const trace *a, const trace *ref, int c, double rtol, double atol)
{
    assert_int_equal(a->n, ref->n);
    double worst = 0;
    for (int k = 0; k < a->n; k++)
        worst = fmax(worst, fabs(a->x[c][k] - ref->x[c][k]) / (rtol * fabs(ref->x[c][k]) + atol));
    return worst;
}

static void check_scene(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, name);
    trace *ref = calloc(1, sizeof *ref), *tr = calloc(1, sizeof *tr);
    assert_non_null(ref);
    assert_non_null(tr);
    scn_stats sr, kept, dq;
    double rtol = 0, atol = 0;
    run(path, "difference", 100.0, ref, &sr, &rtol, &atol);
    assert_true(ref->n > 100);
    double e_kept[4], e_dq[4];
    run(path, "structured", 1.0, tr, &kept, &rtol, &atol);
    for (int c = 0; c < 4; c++) e_kept[c] = weighted_error(tr, ref, c, rtol, atol);
    run(path, "difference", 1.0, tr, &dq, &rtol, &atol);
    for (int c = 0; c < 4; c++) e_dq[c] = weighted_error(tr, ref, c, rtol, atol);
    const long restarts = dq.root_events + dq.time_events;
    print_message("%s: errors against the reference (weighted tolerances) of alpha, epsilon, "
                  "i_az, i_el: kept %.1f %.1f %.1f %.1f, difference quotients %.1f %.1f %.1f %.1f\n",
                  name, e_kept[0], e_kept[1], e_kept[2], e_kept[3], e_dq[0], e_dq[1], e_dq[2],
                  e_dq[3]);
    print_message("%s: steps / residuals / Jacobians / Newton failures: kept %ld / %ld / %ld / "
                  "%ld, difference %ld / %ld / %ld / %ld; events %ld\n", name, kept.steps,
                  kept.rhs_evals, kept.jac_evals, kept.nonlin_conv_fails, dq.steps, dq.rhs_evals,
                  dq.jac_evals, dq.nonlin_conv_fails, restarts);
    for (int c = 0; c < 2; c++) { /* the angles: IDA's error weights are the scene's there */
        assert_true(e_kept[c] < 200.0);
        assert_true(e_dq[c] < 200.0);
    }
    for (int c = 0; c < 4; c++) /* every signal as accurate as with fresh matrices */
        assert_true(e_kept[c] <= 1.5 * e_dq[c] + 20.0);
    assert_true(kept.steps <= 1.1 * (double)dq.steps + 5);
    assert_true(kept.jac_evals <= kept.steps / 51 + kept.nonlin_conv_fails + 2 * restarts + 2);
    assert_true(2 * kept.jac_evals < dq.jac_evals);
    free(ref);
    free(tr);
}

static void test_servo_step(void **state)
{
    (void)state;
    check_scene("servo-step");
}

static void test_maneuver_hold(void **state)
{
    (void)state;
    check_scene("maneuver-hold");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_servo_step),
        cmocka_unit_test(test_maneuver_hold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
