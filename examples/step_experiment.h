/* The harness both controller examples share: load a scene (default: the servo-step scene,
 * a 5 deg azimuth step at 0.05 s with the aircraft fixed), change any of its keys from the
 * command line, put the user's controller on the azimuth axis through the public API, run it,
 * and print the tracking metrics:
 *   overshoot_pct, settling_s (2 % band), rms_error_urad (after settle_window s), peak_current_a,
 * with the definitions of `scansim servo step` and summary.json (docs/servo.md, "Step
 * metrics"): the overshoot is the largest excursion beyond the target in % of the step, 0 when
 * the response never passes it; the settling time is the last time outside the band, and "not
 * settled" when the run ends outside it or inside it for less than a tenth of the time since
 * the step.
 * The step's time and target angle are read from the scene ("demand.azimuth.steps[0].t" and
 * ".angle"), so a changed step is measured as it is.
 *
 * Usage: PROGRAM [SCENE.yaml [KEY=VALUE ...]]   e.g.
 *   example_pid_2khz scenes/servo-step.yaml demand.azimuth.steps[0].angle_deg=2 gimbal.Izz=0.5
 * Exit code 0 if the axis settled within max_settle s, 1 if not or the run failed, 2 for a
 * bad scene or argument. Only scansim/scansim.h is used. */
#ifndef SCANSIM_EXAMPLES_STEP_EXPERIMENT_H
#define SCANSIM_EXAMPLES_STEP_EXPERIMENT_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <scansim/scansim.h>

#ifndef SCANSIM_SOURCE_DIR
#define SCANSIM_SOURCE_DIR "."
#endif

typedef struct step_metrics {
    double t_step, start, target, window; /* step time (s), angle before and after (rad), rms from (s) */
    double peak, peak_current, settle_t, sq, t_last;
    int out_at_end;
    long n;
} step_metrics;

static int step_metrics_watch(const scn_sensors *s, void *user)
{
    step_metrics *m = user;
    if (s->t < m->t_step) return 0;
    const double size = fabs(m->target - m->start), sign = m->target >= m->start ? 1.0 : -1.0;
    if (sign * (s->alpha - m->start) > m->peak) m->peak = sign * (s->alpha - m->start);
    if (fabs(s->i_az) > m->peak_current) m->peak_current = fabs(s->i_az);
    m->t_last = s->t - m->t_step;
    m->out_at_end = !(fabs(s->alpha - m->target) <= 0.02 * size);
    if (m->out_at_end) m->settle_t = s->t - m->t_step;
    else if (s->t - m->t_step > m->window) {
        m->sq += (s->alpha - m->target) * (s->alpha - m->target);
        m->n++;
    }
    return 0;
}

/* Load argv[1] (or the default scene) and apply each KEY=VALUE of argv[2..]. NULL with a
 * message on stderr if anything is refused. */
static scn_scene *step_experiment_scene(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml";
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(path, &err);
    if (!scene) {
        fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
        return NULL;
    }
    for (int i = 2; i < argc; i++) {
        char key[256];
        const char *eq = strchr(argv[i], '=');
        if (!eq || eq == argv[i] || (size_t)(eq - argv[i]) >= sizeof key) {
            fprintf(stderr, "expected KEY=VALUE, got '%s'\n", argv[i]);
            scn_scene_free(scene);
            return NULL;
        }
        snprintf(key, sizeof key, "%.*s", (int)(eq - argv[i]), argv[i]);
        if (scn_scene_set_text(scene, key, eq + 1, &err)) {
            fprintf(stderr, "%s: %s\n", argv[i], scn_error_format(&err, msg, sizeof msg));
            scn_scene_free(scene);
            return NULL;
        }
    }
    return scene;
}

/* A number the scene has (key as `scansim scene keys` lists it); NaN with a message if not. */
static double step_experiment_get(const scn_scene *scene, const char *key)
{
    double v = NAN;
    scn_error err;
    char msg[1024];
    if (scn_scene_get(scene, key, &v, &err)) fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
    return v;
}

/* Run the experiment on scene (freed here). Returns the exit code described above. */
static int step_experiment_run_scene(scn_scene *scene, const char *name, scn_controller_fn fn,
                                     void *controller, double rate_hz, double until, double window,
                                     double max_settle)
{
    scn_error err;
    char msg[1024];
    step_metrics m = {.window = window};
    if (scn_scene_get(scene, "demand.azimuth.steps[0].t", &m.t_step, &err) ||
        scn_scene_get(scene, "demand.azimuth.steps[0].angle", &m.target, &err) ||
        scn_scene_get(scene, "demand.azimuth.angle", &m.start, &err)) {
        fprintf(stderr, "the scene needs an azimuth step: %s\n", scn_error_format(&err, msg, sizeof msg));
        scn_scene_free(scene);
        return 2;
    }
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!sim) {
        fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
        return 1;
    }
    scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, fn, rate_hz, controller);
    scn_sim_set_observer(sim, step_metrics_watch, &m);
    int rc = scn_sim_run_until(sim, until, &err);
    scn_sim_destroy(sim);
    if (rc) {
        fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
        return 1;
    }
    const double size = fabs(m.target - m.start);
    printf("controller=%s\n", name);
    printf("step=%.4g deg at %.4g s\n", (m.target - m.start) * 180.0 / 3.14159265358979323846, m.t_step);
    /* peak is the largest move towards the target: beyond the step it overshot, else 0 */
    const double overshoot = m.peak > size ? 100.0 * (m.peak - size) / size : 0.0;
    const int settled = m.t_last > 0 && !m.out_at_end && m.t_last - m.settle_t >= 0.1 * m.t_last;
    printf("overshoot_pct=%.3f\n", overshoot);
    if (settled) printf("settling_s=%.4f\n", m.settle_t);
    else printf("settling_s=not settled\n");
    printf("rms_error_urad=%.2f\n", m.n > 0 ? 1e6 * sqrt(m.sq / (double)m.n) : 0.0);
    printf("peak_current_a=%.3f\n", m.peak_current);
    return settled && m.settle_t < max_settle ? 0 : 1;
}

#endif
