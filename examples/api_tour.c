/* A tour of the public API in the order a user meets it (docs/c-api.md walks through it):
 * load a scene, change a gain by its key, install a controller, observe, write the results,
 * reset and run again, read and write the state.
 *
 * The experiment: on the servo-step scene (aircraft fixed, a 5 deg azimuth step at 0.05 s),
 *  1. the built-in azimuth control with K_p raised by half (servo.azimuth.K_p set by key),
 *     its results written as `scansim run` writes them;
 *  2. after scn_sim_reset, the same step with a user PD controller at 1 kHz on azimuth;
 *  3. the state saved at 0.2 s, the run continued to 0.4 s, the state set back and the
 *     stretch run again: the same end, within the solver's tolerance.
 *
 * Usage: example_api_tour [SCENE.yaml [KEY=VALUE ...]]   results go to the scene's output.dir
 * (change it with output.dir=DIR). Exit code 0 when every step worked. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <scansim/scansim.h>

#ifndef SCANSIM_SOURCE_DIR
#define SCANSIM_SOURCE_DIR "."
#endif

#define DEG (3.14159265358979323846 / 180.0)

/* Print what went wrong and return the status (for `return fail(...)`). */
static int fail(const char *what, const scn_error *err)
{
    char msg[1024];
    fprintf(stderr, "%s: %s\n", what, scn_error_format(err, msg, sizeof msg));
    return err->status ? err->status : 1;
}

/* A PD controller on the resolver angle and the tachometer, held between samples. */
typedef struct pd {
    double kp, kd, u_max;
} pd;

static int pd_step(const scn_sensors *s, double *u, void *user)
{
    const pd *c = user;
    double v = c->kp * (s->alpha_d - s->alpha) - c->kd * s->alpha_tach;
    *u = fmax(-c->u_max, fmin(c->u_max, v));
    return 0;
}

/* An observer: the largest azimuth angle seen after the step. */
static int watch_peak(const scn_sensors *s, void *user)
{
    double *peak = user;
    if (s->alpha > *peak) *peak = s->alpha;
    return 0;
}

int main(int argc, char **argv)
{
    scn_error err;
    /* 1. a scene from a file; KEY=VALUE arguments change any key as a file would */
    const char *path = argc > 1 ? argv[1] : SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml";
    scn_scene *scene = scn_scene_load(path, &err);
    if (!scene) return fail("load", &err);
    for (int i = 2; i < argc; i++) {
        char key[256];
        const char *eq = strchr(argv[i], '=');
        snprintf(key, sizeof key, "%.*s", eq ? (int)(eq - argv[i]) : 0, argv[i]);
        if (!eq || scn_scene_set_text(scene, key, eq + 1, &err)) {
            fprintf(stderr, "expected KEY=VALUE with a scene key, got '%s'\n", argv[i]);
            scn_scene_free(scene);
            return 2;
        }
    }
    /* 2. a gain by its dotted key: the same checks as the file */
    double kp;
    if (scn_scene_get(scene, "servo.azimuth.K_p", &kp, &err) ||
        scn_scene_set(scene, "servo.azimuth.K_p", 1.5 * kp, &err))
        return fail("servo.azimuth.K_p", &err);
    char msg[1024];
    if (scn_scene_set(scene, "servo.azimuth.L_a", 0.0, &err) == 0) return 1; /* refused: */
    printf("refused, the scene unchanged: %s\n", scn_error_format(&err, msg, sizeof msg));

    /* 3. a simulation with the results files attached and an observer */
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) return fail("create", &err);
    scn_results *res = scn_results_open(scene, NULL, &err);
    if (!res) return fail("results", &err);
    scn_sim_set_results(sim, res);
    double peak = 0;
    scn_sim_set_observer(sim, watch_peak, &peak);
    double until = scn_scene_until(scene);
    int rc = scn_sim_run_until(sim, until, &err);
    if (rc) fail("run", &err);
    long rows = scn_results_rows(res);
    if (scn_results_close(res, sim, rc, rc ? err.message : "", 0.0, &err)) return fail("close", &err);
    if (rc) return 1;
    scn_outputs outs;
    scn_scene_outputs(scene, &outs);
    printf("built-in control, K_p = %.0f V/rad: peak %.3f deg, %ld rows in %s/\n", 1.5 * kp,
           peak / DEG, rows, outs.dir);

    /* 4. back to t = 0 and the same step with a user controller on azimuth */
    if ((rc = scn_sim_reset(sim, &err))) return fail("reset", &err);
    double u_max;
    scn_scene_get(scene, "servo.azimuth.u_max", &u_max, &err);
    pd c = {.kp = 60.0, .kd = 4.0, .u_max = u_max};
    scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, pd_step, 1000.0, &c);
    peak = 0;
    if ((rc = scn_sim_run_until(sim, 0.2, &err))) return fail("run with PD", &err);

    /* 5. the state: save it at 0.2 s, go on to 0.4 s, set it back and run the stretch again */
    int n = scn_sim_state_size(sim);
    double *y = malloc((size_t)n * sizeof *y);
    if (!y || scn_sim_get_state(sim, y, n)) return 1;
    scn_sensors first, again;
    if ((rc = scn_sim_run_until(sim, 0.4, &err))) return fail("run to 0.4 s", &err);
    scn_sim_sensors(sim, &first);
    printf("PD at 1 kHz: alpha(0.4 s) = %.4f deg, peak %.3f deg\n", first.alpha / DEG, peak / DEG);
    scn_sim_destroy(sim);
    sim = scn_sim_create(scene, &err); /* a second simulation, brought to 0.2 s, given the state */
    if (!sim) return fail("create", &err);
    scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, pd_step, 1000.0, &c);
    if (scn_sim_run_until(sim, 0.2, &err) || scn_sim_set_state(sim, y, n) ||
        scn_sim_run_until(sim, 0.4, &err))
        return fail("rerun from the saved state", &err);
    scn_sim_sensors(sim, &again);
    double rtol;
    scn_scene_get(scene, "solver.rtol", &rtol, &err);
    double diff = fabs(first.alpha - again.alpha);
    printf("from the saved state: alpha(0.4 s) = %.4f deg, |difference| %.2g rad (rtol %g)\n",
           again.alpha / DEG, diff, rtol);
    free(y);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
    return diff < 1e3 * rtol ? 0 : 1;
}
