/* Values defined from others (docs/scene-format.md, "derived values"): unless a scene sets
 * them, they follow their base values, so changing a base alone keeps them consistent:
 *   K_vv = K_v                         (velocity loop gain = the position loop's rate gain)
 *   K_fv = N_2 R_vm G_cs R_cs / K_t    (cancels the rotor's viscous friction at a steady rate)
 *   K_gp = -K_v, K_gv = -(K_vv + K_fv) (turn the inertial rate demand into a joint rate demand)
 *   demand.<axis>.ramp = 1 / frequency (a scan's amplitude ramps in over one period, so the
 *                                       servo is not asked for full rate from rest)
 *   guidance.n_max = aircraft.control.n_max (the guidance demands no more than the controls give) */
#include <stdio.h>
#include <string.h>

#include "scene/scene.h"
#include "scene_io.h"

typedef struct derived_value {
    const char *key;
    const char *from;                         /* for the resolved scene's comment */
    double (*value)(const scn_scene *s);
    double *(*member)(scn_scene *s);
} derived_value;

#define SERVO_GAIN(axis, name, expr, text)                                                   \
    static double axis##_##name(const scn_scene *s) { const srv_params *p = &s->servo.axis; return expr; } \
    static double *axis##_##name##_m(scn_scene *s) { return &s->servo.axis.name; }
SERVO_GAIN(azimuth, K_vv, p->K_v, "K_v")
SERVO_GAIN(azimuth, K_fv, p->N_2 * p->R_vm * p->G_cs * p->R_cs / p->K_t, "")
SERVO_GAIN(azimuth, K_gp, -p->K_v, "")
SERVO_GAIN(azimuth, K_gv, -(p->K_vv + p->K_fv), "")
SERVO_GAIN(elevation, K_vv, p->K_v, "K_v")
SERVO_GAIN(elevation, K_fv, p->N_2 * p->R_vm * p->G_cs * p->R_cs / p->K_t, "")
SERVO_GAIN(elevation, K_gp, -p->K_v, "")
SERVO_GAIN(elevation, K_gv, -(p->K_vv + p->K_fv), "")

static double scan_ramp(const msn_axis_demand *d) { return d->frequency > 0 ? 1.0 / d->frequency : 0.0; }
static double az_ramp(const scn_scene *s) { return scan_ramp(&s->demand.azimuth); }
static double el_ramp(const scn_scene *s) { return scan_ramp(&s->demand.elevation); }
static double *az_ramp_m(scn_scene *s) { return &s->demand.azimuth.ramp; }
static double *el_ramp_m(scn_scene *s) { return &s->demand.elevation.ramp; }

static double guidance_n_max(const scn_scene *s) { return s->aircraft.control.n_max; }
static double *guidance_n_max_m(scn_scene *s) { return &s->guidance.n_max; }

/* In dependency order: K_gv uses K_vv and K_fv. */
static const derived_value values[SCENE_NDERIVED] = {
    {"servo.azimuth.K_vv", "K_v", azimuth_K_vv, azimuth_K_vv_m},
    {"servo.azimuth.K_fv", "N_2 R_vm G_cs R_cs / K_t", azimuth_K_fv, azimuth_K_fv_m},
    {"servo.azimuth.K_gp", "-K_v", azimuth_K_gp, azimuth_K_gp_m},
    {"servo.azimuth.K_gv", "-(K_vv + K_fv)", azimuth_K_gv, azimuth_K_gv_m},
    {"servo.elevation.K_vv", "K_v", elevation_K_vv, elevation_K_vv_m},
    {"servo.elevation.K_fv", "N_2 R_vm G_cs R_cs / K_t", elevation_K_fv, elevation_K_fv_m},
    {"servo.elevation.K_gp", "-K_v", elevation_K_gp, elevation_K_gp_m},
    {"servo.elevation.K_gv", "-(K_vv + K_fv)", elevation_K_gv, elevation_K_gv_m},
    {"demand.azimuth.ramp", "1 / frequency", az_ramp, az_ramp_m},
    {"demand.elevation.ramp", "1 / frequency", el_ramp, el_ramp_m},
    {"guidance.n_max", "aircraft.control.n_max", guidance_n_max, guidance_n_max_m},
};

int scene_derived_bit(const char *key)
{
    for (int k = 0; k < SCENE_NDERIVED; k++)
        if (!strcmp(key, values[k].key)) return k;
    return -1;
}

void scene_mark_explicit(scn_scene *s, const char *key)
{
    int bit = scene_derived_bit(key);
    if (bit >= 0) s->derived_explicit |= 1u << bit;
}

void scene_apply_derived(scn_scene *s)
{
    for (int k = 0; k < SCENE_NDERIVED; k++)
        if (!(s->derived_explicit & (1u << k))) *values[k].member(s) = values[k].value(s);
}

const char *scene_derived_from(const scn_scene *s, const char *key)
{
    int bit = scene_derived_bit(key);
    if (bit < 0 || (s->derived_explicit & (1u << bit))) return NULL;
    return values[bit].from;
}

const char *scene_derived_key(int i) { return i >= 0 && i < SCENE_NDERIVED ? values[i].key : NULL; }
