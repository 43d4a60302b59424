/* A discrete PID azimuth controller at 2 kHz with a 16-bit resolver, against the public API.
 *
 * The maths. Every T = 0.5 ms the controller reads the resolver angle quantised to 16 bits
 * per turn (q = 2 pi / 65536 = 96 urad) and the tachometer rate, and holds
 *     u_k = K_p (beta alpha_d - Q(alpha)) + K_i T sum(e) - K_d w_k,
 *     e = alpha_d - Q(alpha),  w = tachometer rate,  beta = 0.5 (set-point weight: a step in
 *     the demand kicks the P term by half, which keeps the overshoot down),
 * clamped to the scene's command limit servo.azimuth.u_max (10 V by default) with the
 * integration stopped while clamped (anti-windup), until the next
 * sample (zero-order hold). The simulation's built-in azimuth control is replaced: the
 * current amplifier sees exactly u_k.
 * It runs the servo-step scene (aircraft fixed, 5 deg azimuth step at 0.05 s) and prints the
 * tracking metrics: overshoot, 2 % settling time, rms error after settling, peak current.
 *
 * Usage: example_pid_2khz [SCENE.yaml [KEY=VALUE ...]]   (default: scenes/servo-step.yaml from
 * the source tree when built there, else give the path); any scene key can be changed, e.g.
 *   example_pid_2khz scenes/servo-step.yaml demand.azimuth.steps[0].angle_deg=2 gimbal.Izz=0.5 */
#include <math.h>
#include <stdio.h>

#include <scansim/scansim.h>

#include "step_experiment.h"

#define PI 3.14159265358979323846

typedef struct pid {
    double kp, ki, kd, beta, T, integral, u_max;
} pid;

static double quantise(double angle)
{
    const double q = 2.0 * PI / 65536.0;
    return q * floor(angle / q + 0.5);
}

static int pid_step(const scn_sensors *s, double *u, void *user)
{
    pid *c = user;
    double e = s->alpha_d - quantise(s->alpha);
    double v = c->kp * (c->beta * s->alpha_d - quantise(s->alpha)) + c->ki * c->integral -
               c->kd * s->alpha_tach;
    if (v > c->u_max) v = c->u_max;
    else if (v < -c->u_max) v = -c->u_max;
    else c->integral += e * c->T; /* integrate only while not clamped */
    *u = v;
    return 0;
}

int main(int argc, char **argv)
{
    scn_scene *scene = step_experiment_scene(argc, argv);
    if (!scene) return 2;
    pid c = {.kp = 80.0, .ki = 400.0, .kd = 5.0, .beta = 0.5, .T = 1.0 / 2000.0,
             .u_max = step_experiment_get(scene, "servo.azimuth.u_max")};
    if (!(c.u_max > 0)) {
        scn_scene_free(scene);
        return 2;
    }
    return step_experiment_run_scene(scene, "pid_2khz_16bit", pid_step, &c, 2000.0, 1.0, 0.3, 0.5);
}
