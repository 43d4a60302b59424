/* Gains defined from others (docs/scene-format.md, "derived gains"): unless a scene sets them,
 *   K_vv = K_v                         (velocity loop gain = the position loop's rate gain)
 *   K_fv = N_2 R_vm G_cs R_cs / K_t    (cancels the rotor's viscous friction at a steady rate)
 *   K_gp = -K_v, K_gv = -(K_vv + K_fv) (turn the inertial rate demand into a joint rate demand)
 * follow their base values, so changing K_v alone does not double the feedforward. */
#include <stdio.h>
#include <string.h>

#include "scene/scene.h"
#include "scene_io.h"

typedef struct derived_gain {
    const char *name;           /* key below servo.<axis>. */
    const char *from;           /* for the resolved scene's comment */
    double (*value)(const srv_params *p);
} derived_gain;

static double k_vv(const srv_params *p) { return p->K_v; }
static double k_fv(const srv_params *p) { return p->N_2 * p->R_vm * p->G_cs * p->R_cs / p->K_t; }
static double k_gp(const srv_params *p) { return -p->K_v; }
static double k_gv(const srv_params *p) { return -(p->K_vv + p->K_fv); }

/* In dependency order: K_gv uses K_vv and K_fv. */
static const derived_gain gains[SCENE_NDERIVED] = {
    {"K_vv", "K_v", k_vv},
    {"K_fv", "N_2 R_vm G_cs R_cs / K_t", k_fv},
    {"K_gp", "-K_v", k_gp},
    {"K_gv", "-(K_vv + K_fv)", k_gv},
};

static double *member(srv_params *p, int k)
{
    double *m[SCENE_NDERIVED] = {&p->K_vv, &p->K_fv, &p->K_gp, &p->K_gv};
    return m[k];
}

/* The bit of a dotted key in scene.derived_explicit, or -1 when the key is not derived. */
int scene_derived_bit(const char *key)
{
    static const char *const axes[2] = {"servo.azimuth.", "servo.elevation."};
    for (int a = 0; a < 2; a++) {
        size_t n = strlen(axes[a]);
        if (strncmp(key, axes[a], n)) continue;
        for (int k = 0; k < SCENE_NDERIVED; k++)
            if (!strcmp(key + n, gains[k].name)) return a * SCENE_NDERIVED + k;
    }
    return -1;
}

void scene_mark_explicit(scn_scene *s, const char *key)
{
    int bit = scene_derived_bit(key);
    if (bit >= 0) s->derived_explicit |= 1u << bit;
}

void scene_apply_derived(scn_scene *s)
{
    srv_params *axis[2] = {&s->servo.azimuth, &s->servo.elevation};
    for (int a = 0; a < 2; a++)
        for (int k = 0; k < SCENE_NDERIVED; k++)
            if (!(s->derived_explicit & (1u << (a * SCENE_NDERIVED + k))))
                *member(axis[a], k) = gains[k].value(axis[a]);
}

const char *scene_derived_from(const scn_scene *s, const char *key)
{
    int bit = scene_derived_bit(key);
    if (bit < 0 || (s->derived_explicit & (1u << bit))) return NULL;
    return gains[bit % SCENE_NDERIVED].from;
}
