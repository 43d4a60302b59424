/* The structured Newton Jacobian (sim/src/sb_jacobian.c) against CVODE's difference quotients
 * of the whole model (solver.jacobian: difference), on the two shipped scenes whose step sizes
 * the servo sets (servo-step: rtol 1e-8, the steps; maneuver-hold: rtol 1e-6, a 6 g turn with
 * the scanner holding a direction).
 *
 * A Jacobian only steers the Newton iteration: the residual is exact, so Newton converges to
 * the same corrector whatever the iteration matrix, and the error test judges the solution. So
 * the two runs must agree to within their global errors, and the cheaper Jacobian must not cost
 * steps:
 *   - each run is compared, at every output sample of the joint angles, the aircraft's Cardan
 *     angles and the servo currents, with a reference run at tolerances / 1000, in units of
 *     the weighted tolerance rtol |y| + atol_y (atol_y: the scene's atol for angles,
 *     srv_axis_tolerances' for the currents). The global error of a BDF run over ~2000 steps
 *     with its local error held below 1 in that norm is typically 10 to 100 such units: the
 *     bound is 200 for both runs and for their difference (measured with this and two other
 *     Jacobian variants: 7 to 112, worst in the bank angle phi of maneuver-hold's roll-in,
 *     and it follows the step pattern, not the Jacobian: the difference-quotient run's own is
 *     33 to 51). A Jacobian that broke the iteration would show in the counters below;
 *   - the steps and the error-test failures of the structured run are at most 10 % (plus 5 for
 *     small counts) above the difference-quotient run's, and its right-hand sides fewer (it
 *     spends none on Jacobian columns).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scansim/scansim.h"
#include "servo/srv_axis.h"
#include "servo/srv_params.h"

#define NMAX 2100
#define NCOMP 7

typedef struct trace {
    int n;
    double v[NMAX][NCOMP];
} trace;

static const char *const comp_name[NCOMP] = {"alpha", "epsilon", "psi", "theta", "phi", "i_az", "i_el"};

static int record(const scn_sensors *s, void *ud)
{
    trace *tr = ud;
    if (tr->n >= NMAX) return 0;
    double *v = tr->v[tr->n++];
    v[0] = s->alpha;
    v[1] = s->epsilon;
    v[2] = s->psi;
    v[3] = s->theta;
    v[4] = s->phi;
    v[5] = s->i_az;
    v[6] = s->i_el;
    return 0;
}

/* Run the scene with the given Jacobian and its tolerances divided by tighten; the scene's
 * own rtol and the components' absolute tolerances go to *rtol and atol_comp. */
static void run(const char *path, const char *jacobian, double tighten, trace *tr, scn_stats *st,
                double *rtol, double atol_comp[NCOMP])
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(path, &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(scn_scene_set_text(scene, "solver.jacobian", jacobian, &err), 0);
    double atol = 0;
    assert_int_equal(scn_scene_get(scene, "solver.rtol", rtol, &err), 0);
    assert_int_equal(scn_scene_get(scene, "solver.atol", &atol, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.rtol", *rtol / tighten, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.atol", atol / tighten, &err), 0);
    /* the currents' tolerance as the engine sets it, from the default axis parameters the
     * shipped scenes keep */
    srv_params p[2];
    srv_params_default_azimuth(&p[0]);
    srv_params_default_elevation(&p[1]);
    for (int c = 0; c < 5; c++) atol_comp[c] = atol;
    for (int a = 0; a < 2; a++) {
        double t[SRV_NSTATE];
        srv_axis_tolerances(&p[a], atol, t);
        atol_comp[5 + a] = t[SRV_I];
    }
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    tr->n = 0;
    scn_sim_set_observer(sim, record, tr);
    if (scn_sim_run_until(sim, scn_scene_until(scene), &err) != 0)
        fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    scn_sim_stats(sim, st);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

/* The largest difference between two traces over every sample and component, in units of
 * the weighted tolerance rtol |y| + atol_c; its component in *which. */
static double largest_difference(const trace *a, const trace *b, double rtol,
                                 const double atol[NCOMP], int *which)
{
    double worst = 0;
    *which = 0;
    for (int i = 0; i < a->n; i++)
        for (int c = 0; c < NCOMP; c++) {
            double w = rtol * fmax(fabs(a->v[i][c]), fabs(b->v[i][c])) + atol[c];
            double d = fabs(a->v[i][c] - b->v[i][c]) / w;
            if (d > worst) {
                worst = d;
                *which = c;
            }
        }
    return worst;
}

static void compare(const char *scene)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, scene);
    trace *a = malloc(sizeof *a), *b = malloc(sizeof *b), *ref = malloc(sizeof *ref);
    assert_non_null(a);
    assert_non_null(b);
    assert_non_null(ref);
    scn_stats sa, sb, sr;
    double rtol = 0, atol[NCOMP];
    run(path, "structured", 1.0, a, &sa, &rtol, atol);
    run(path, "difference", 1.0, b, &sb, &rtol, atol);
    run(path, "difference", 1000.0, ref, &sr, &rtol, atol);
    assert_int_equal(a->n, b->n);
    assert_int_equal(a->n, ref->n);
    assert_true(a->n > 100);
    int c_ab, c_a, c_b;
    double d_ab = largest_difference(a, b, rtol, atol, &c_ab);
    double e_a = largest_difference(a, ref, rtol, atol, &c_a);
    double e_b = largest_difference(b, ref, rtol, atol, &c_b);
    print_message("%s: structured vs difference %.2f weighted tolerances (%s); global error "
                  "against a run at tolerances / 1000: structured %.2f (%s), difference %.2f (%s)\n",
                  scene, d_ab, comp_name[c_ab], e_a, comp_name[c_a], e_b, comp_name[c_b]);
    print_message("%s: steps %ld vs %ld, error-test failures %ld vs %ld, rhs %ld vs %ld, "
                  "Jacobians %ld vs %ld\n", scene, sa.steps, sb.steps, sa.err_test_fails,
                  sb.err_test_fails, sa.rhs_evals, sb.rhs_evals, sa.jac_evals, sb.jac_evals);
    assert_true(d_ab < 200.0);
    assert_true(e_a < 200.0);
    assert_true(e_b < 200.0);
    assert_true(sa.steps <= 1.1 * (double)sb.steps + 5);
    assert_true(sa.err_test_fails <= 1.1 * (double)sb.err_test_fails + 5);
    assert_true(sa.rhs_evals < sb.rhs_evals);
    free(a);
    free(b);
    free(ref);
}

static void test_servo_step(void **state)
{
    (void)state;
    compare("servo-step");
}

static void test_maneuver_hold(void **state)
{
    (void)state;
    compare("maneuver-hold");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_servo_step),
        cmocka_unit_test(test_maneuver_hold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
