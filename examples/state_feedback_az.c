/* A state-feedback (pole placement) azimuth controller with integral action, against the
 * public API.
 *
 * The maths. With the current loop closed (i = u / (G_cs R_cs) at low frequency) and the
 * gearbox taken as rigid, the azimuth axis is a double integrator
 *     theta'' = b u,   b = N_2 K_t / (G_cs R_cs (J_L + N_2^2 J_m))
 * (docs/model.md). N_2, K_t, G_cs, R_cs and J_m are read from the scene
 * (servo.azimuth.*; defaults 60, 0.12 N m/A, 1 V/V, 1 ohm, 6e-5 kg m^2); the load J_L =
 * 0.7324 kg m^2 is the gimbal and antenna about Z_S at the default masses, so b = 7.59 rad/s^2
 * per V by default. With the
 * state x = (z, e, w), z' = e = theta - theta_d, w = theta', the law u = -(k1 z + k2 e + k3 w)
 * gives the characteristic polynomial s^3 + b k3 s^2 + b k2 s + b k1. The demand enters through
 * the integral only (u = -(k1 z + k2 theta + k3 w)), so the closed loop from theta_d to theta
 * has no zero and the step response shows the placed poles. Placing them at -p (a real pole)
 * and at |s| = p with damping zeta = 0.8 gives
 *     k3 = (1 + 2 zeta) p / b,  k2 = (1 + 2 zeta) p^2 / b,  k1 = p^3 / b.
 * p = 20 rad/s keeps the loop well below the gearbox resonance (about 67 Hz). The law runs at
 * 2 kHz on the resolver angle and the tachometer, held between samples.
 * It runs the servo-step scene and prints overshoot, settling, rms error and peak current.
 *
 * Usage: example_state_feedback_az [SCENE.yaml [KEY=VALUE ...]]   e.g. servo.azimuth.K_t=0.1 */
#include <math.h>
#include <stdio.h>

#include <scansim/scansim.h>

#include "step_experiment.h"

#define PI 3.14159265358979323846

typedef struct sfb {
    double k1, k2, k3, z, T, u_max;
} sfb;

static int sfb_step(const scn_sensors *s, double *u, void *user)
{
    sfb *c = user;
    double e = s->alpha - s->alpha_d;
    double v = -(c->k1 * c->z + c->k2 * s->alpha + c->k3 * s->alpha_tach);
    if (v > c->u_max) v = c->u_max;
    else if (v < -c->u_max) v = -c->u_max;
    else c->z += e * c->T; /* anti-windup: hold the integral while clamped */
    *u = v;
    return 0;
}

int main(int argc, char **argv)
{
    scn_scene *scene = step_experiment_scene(argc, argv);
    if (!scene) return 2;
    const double J_L = 0.7324; /* kg m^2: gimbal and antenna about Z_S (docs/model.md) */
    const double N_2 = step_experiment_get(scene, "servo.azimuth.N_2");
    const double K_t = step_experiment_get(scene, "servo.azimuth.K_t");
    const double G_cs = step_experiment_get(scene, "servo.azimuth.G_cs");
    const double R_cs = step_experiment_get(scene, "servo.azimuth.R_cs");
    const double J_m = step_experiment_get(scene, "servo.azimuth.J_m");
    const double u_max = step_experiment_get(scene, "servo.azimuth.u_max");
    const double b = N_2 * K_t / (G_cs * R_cs * (J_L + N_2 * N_2 * J_m));
    if (!(b > 0) || !(u_max > 0)) {
        scn_scene_free(scene);
        return 2;
    }
    const double p = 20.0, zeta = 0.8;
    sfb c = {.k1 = p * p * p / b, .k2 = (1 + 2 * zeta) * p * p / b, .k3 = (1 + 2 * zeta) * p / b,
             .T = 1.0 / 2000.0, .u_max = u_max};
    printf("b=%.3f rad/s^2/V gains: k1=%.1f V/(rad s) k2=%.1f V/rad k3=%.2f V s/rad (poles at %.0f rad/s)\n",
           b, c.k1, c.k2, c.k3, p);
    return step_experiment_run_scene(scene, "state_feedback_pole_placement", sfb_step, &c, 2000.0,
                                     1.2, 0.5, 1.0);
}
