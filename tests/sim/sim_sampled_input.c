/* A user controller's sampled input (docs/solver-speed.md, "User controllers"): the 2 kHz PID
 * of examples/pid_2khz.c (16-bit resolver) on azimuth, servo-step cut to 0.2 s (the 5 deg step
 * at 0.05 s and its settling: 400 samples, each a restart).
 *
 * The resolver makes the command depend on which side of a quantisation level alpha falls, so
 * two integrators a little apart may take a resolver step one sample apart and then differ by
 * a resolver count: to compare the integration alone, the reference run (CVODE BDF at the
 * tolerances / 1000) records its commands and every other run plays them back. Then
 *   - the kept Jacobian (sb_kept_jacobian: the structured Jacobian reused across a restart
 *     at a sample) and the difference-quotient Jacobian (formed afresh at every restart) must
 *     both stay within the global-error bound of sim_jacobian_agree.c against the reference:
 *     200 weighted tolerances rtol |y| + atol_y at every output sample of alpha and i_az
 *     (a BDF run's global error over a few thousand steps with its local error held below 1
 *     in that norm is 10 to 100 such units; measured here: 6.6 for both). A stale matrix only
 *     slows Newton (the residual is exact), so it must not cost steps either: at most 10 %
 *     (plus 5) more than the difference-quotient run. And it must be kept: a Jacobian is then
 *     formed only when the kept one is 51 steps old (CVODE's own limit) or Newton failed, so
 *     at most steps / 51 + convergence failures + 2 of them (measured 197; without keeping,
 *     one per restart: 419);
 *   - solver.method: esdirk (ARKODE's ESDIRK547L2SA) must meet the same bound: it controls
 *     the same local error in the same weighted norm, so its global error is of the same
 *     order (measured: 61, in i_az). */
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

#define T_END 0.2
#define RATE_HZ 2000.0
#define NCMD 402  /* T_END * RATE_HZ + the sample at 0 and one spare */
#define NOUT 202  /* at the scene's 1 kHz output rate */
#define PI 3.14159265358979323846

/* examples/pid_2khz.c's law; if replay, the recorded commands instead */
typedef struct commands {
    double integral;
    double u[NCMD];
    int n, replay;
} commands;

static int command(const scn_sensors *s, double *u, void *user)
{
    commands *c = user;
    if (c->replay) {
        assert_true(c->n < NCMD);
        *u = c->u[c->n++];
        return 0;
    }
    const double kp = 80.0, ki = 400.0, kd = 5.0, beta = 0.5, q = 2.0 * PI / 65536.0;
    double a = q * floor(s->alpha / q + 0.5);
    double v = kp * (beta * s->alpha_d - a) + ki * c->integral - kd * s->alpha_tach;
    if (v > 10.0) v = 10.0;
    else if (v < -10.0) v = -10.0;
    else c->integral += (s->alpha_d - a) / RATE_HZ;
    *u = v;
    if (c->n < NCMD) c->u[c->n++] = v;
    return 0;
}

typedef struct trace {
    int n;
    double alpha[NOUT], i_az[NOUT];
} trace;

static int record(const scn_sensors *s, void *ud)
{
    trace *tr = ud;
    if (tr->n < NOUT) {
        tr->alpha[tr->n] = s->alpha;
        tr->i_az[tr->n] = s->i_az;
        tr->n++;
    }
    return 0;
}

/* servo-step to T_END with method and jacobian, tolerances divided by tighten, the commands
 * of c; the scene's rtol and atol into *rtol, *atol. */
static void run(const char *method, const char *jacobian, double tighten, commands *c, trace *tr,
                scn_stats *st, double *rtol, double *atol)
{
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(scn_scene_set_text(scene, "solver.method", method, &err), 0);
    assert_int_equal(scn_scene_set_text(scene, "solver.jacobian", jacobian, &err), 0);
    assert_int_equal(scn_scene_get(scene, "solver.rtol", rtol, &err), 0);
    assert_int_equal(scn_scene_get(scene, "solver.atol", atol, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.rtol", *rtol / tighten, &err), 0);
    assert_int_equal(scn_scene_set(scene, "solver.atol", *atol / tighten, &err), 0);
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    c->n = 0;
    c->integral = 0.0;
    tr->n = 0;
    assert_int_equal(scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, command, RATE_HZ, c), 0);
    assert_int_equal(scn_sim_set_observer(sim, record, tr), 0);
    if (scn_sim_run_until(sim, T_END, &err) != 0) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    scn_sim_stats(sim, st);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

/* The largest difference from ref over the samples of alpha and i_az, in weighted tolerances. */
static double weighted_error(const trace *a, const trace *ref, double rtol, double atol, double atol_i)
{
    assert_int_equal(a->n, ref->n);
    double worst = 0;
    for (int k = 0; k < a->n; k++) {
        worst = fmax(worst, fabs(a->alpha[k] - ref->alpha[k]) / (rtol * fabs(ref->alpha[k]) + atol));
        worst = fmax(worst, fabs(a->i_az[k] - ref->i_az[k]) / (rtol * fabs(ref->i_az[k]) + atol_i));
    }
    return worst;
}

static void test_methods_and_kept_jacobian_agree(void **state)
{
    (void)state;
    commands *c = calloc(1, sizeof *c);
    trace *ref = calloc(1, sizeof *ref), *tr = calloc(1, sizeof *tr);
    assert_non_null(c);
    assert_non_null(ref);
    assert_non_null(tr);
    scn_stats sr, kept, dq, esd;
    double rtol = 0, atol = 0;
    run("bdf", "structured", 1000.0, c, ref, &sr, &rtol, &atol);
    assert_true(c->n >= NCMD - 2);
    assert_true(ref->n >= NOUT - 1);
    srv_params p;
    srv_params_default_azimuth(&p);
    double tol[SRV_NSTATE];
    srv_axis_tolerances(&p, atol, tol); /* the current's tolerance as the engine sets it */
    c->replay = 1;
    run("bdf", "structured", 1.0, c, tr, &kept, &rtol, &atol);
    double e_kept = weighted_error(tr, ref, rtol, atol, tol[SRV_I]);
    run("bdf", "difference", 1.0, c, tr, &dq, &rtol, &atol);
    double e_dq = weighted_error(tr, ref, rtol, atol, tol[SRV_I]);
    run("esdirk", "structured", 1.0, c, tr, &esd, &rtol, &atol);
    double e_esd = weighted_error(tr, ref, rtol, atol, tol[SRV_I]);
    print_message("errors against the reference (weighted tolerances): bdf kept Jacobian %.1f, "
                  "bdf difference quotients %.1f, esdirk %.1f\n", e_kept, e_dq, e_esd);
    print_message("steps / rhs / Jacobians: kept %ld / %ld / %ld, difference %ld / %ld / %ld, "
                  "esdirk %ld / %ld / %ld\n", kept.steps, kept.rhs_evals, kept.jac_evals, dq.steps,
                  dq.rhs_evals, dq.jac_evals, esd.steps, esd.rhs_evals, esd.jac_evals);
    assert_true(e_kept < 200.0);
    assert_true(e_dq < 200.0);
    assert_true(e_esd < 200.0);
    assert_true(kept.steps <= 1.1 * (double)dq.steps + 5);
    assert_true(kept.jac_evals <= kept.steps / 51 + kept.nonlin_conv_fails + 2);
    assert_true(dq.jac_evals >= NCMD - 2); /* the counter counts what it should */
    free(c);
    free(ref);
    free(tr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_methods_and_kept_jacobian_agree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
