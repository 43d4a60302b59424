/* The scene's defaults, what loading derives, and the small accessors of the public API. */
#include <float.h>
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "scene_io.h"


void scene_defaults(scn_scene *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->scene, sizeof s->scene, "default");
    s->engine = SCENE_ENGINE_SIMBODY;
    s->until = 1.0;
    plant_params pp = plant_params_default();
    s->aircraft.body = pp.aircraft;
    s->aircraft.fixed = pp.fixed_aircraft;
    s->aircraft.drag = pp.c_d;
    s->gimbal = pp.gimbal;
    s->antenna = pp.antenna;
    memcpy(s->scanner.r_S, pp.r_S, sizeof pp.r_S);
    s->environment.g = pp.g;
    s->aircraft.initial.position[2] = -5000.0; /* 5 km altitude (Z down) */
    s->aircraft.initial.velocity[0] = 250.0;   /* 250 m/s north */
    srv_params_default_azimuth(&s->servo.azimuth);
    srv_params_default_elevation(&s->servo.elevation);
    s->servo.start = SCENE_SERVO_START_REST;
    s->aircraft.control.attitude_wn = 1.5;
    s->aircraft.control.attitude_zeta = 0.8;
    s->aircraft.control.translation_wn = 0.3;
    s->aircraft.control.translation_zeta = 0.9;
    s->aircraft.control.n_max = 9.0;
    s->aircraft.flight.type = SCENE_FLIGHT_STRAIGHT;
    s->aircraft.flight.load_factor = 1.0;
    s->aircraft.flight.direction = 1;
    s->aircraft.flight.roll_rate_max = 180.0 * SCN_DEG;
    s->demand.mode = SCENE_DEMAND_AXES;
    s->demand.feedforward = 1;
    s->demand.direction[0] = 1.0;
    msn_target_params_default(&s->target);
    msn_radar_params_default(&s->radar);
    msn_phase_params_default(&s->mission);
    msn_guidance_params_default(&s->guidance);
    msn_pointing_params_default(&s->pointing);
    s->solver.rtol = 1e-6;
    s->solver.atol = 1e-8;
    s->output.dir[0] = '\0'; /* "" = out/<scene name>, resolved when the scene is loaded */
    s->output.rate = 200.0;
    s->output.timeseries = s->output.events = s->output.summary = s->output.plots = 1;
    s->output.frames_width = 960;
    s->output.frames_height = 540;
    s->output.frames_fps = 25;
}

void scene_normalize(scn_scene *s)
{
    double *d = s->demand.direction;
    double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    /* a vector already of unit length within rounding is left alone: dividing again moves it
     * by an ulp, so the resolved scene would not load back to the same direction */
    if (n > 0 && fabs(n - 1.0) > 4 * DBL_EPSILON)
        for (int i = 0; i < 3; i++) d[i] /= n;
    if (!s->output.dir[0]) snprintf(s->output.dir, sizeof s->output.dir, "out/%s", s->scene);
    scene_apply_derived(s);
}

plant_params scene_plant_params(const scn_scene *s)
{
    plant_params p;
    memset(&p, 0, sizeof p);
    p.aircraft = s->aircraft.body;
    p.gimbal = s->gimbal;
    p.antenna = s->antenna;
    memcpy(p.r_S, s->scanner.r_S, sizeof p.r_S);
    p.c_d = s->aircraft.drag;
    p.g = s->environment.g;
    p.fixed_aircraft = s->aircraft.fixed;
    return p;
}

plant_initial scene_plant_initial(const scn_scene *s)
{
    const scene_aircraft_initial *a = &s->aircraft.initial;
    plant_initial ic;
    memset(&ic, 0, sizeof ic);
    memcpy(ic.pos, a->position, sizeof ic.pos);
    memcpy(ic.vel, a->velocity, sizeof ic.vel);
    memcpy(ic.pqr, a->pqr, sizeof ic.pqr);
    ic.psi = a->psi;
    ic.theta = a->theta;
    ic.phi = a->phi;
    ic.alpha = s->scanner.alpha;
    ic.epsilon = s->scanner.epsilon;
    ic.alpha_dot = s->scanner.alpha_dot;
    ic.epsilon_dot = s->scanner.epsilon_dot;
    return ic;
}

msn_radar_params scene_radar_params(const scn_scene *s)
{
    msn_radar_params r = s->radar;
    r.az_travel = s->servo.azimuth.travel;
    r.el_travel = s->servo.elevation.travel;
    return r;
}

msn_pointing_params scene_pointing_params(const scn_scene *s)
{
    msn_pointing_params p = s->pointing;
    p.travel[0] = s->servo.azimuth.travel;
    p.travel[1] = s->servo.elevation.travel;
    p.rate_max = fmin(s->servo.azimuth.rate_max, s->servo.elevation.rate_max);
    return p;
}

int scene_enum_index(const scene_key *k, const char *name)
{
    for (int i = 0; k->names && k->names[i]; i++)
        if (!strcmp(name, k->names[i])) return k->values ? k->values[i] : i;
    return -1;
}

const char *scene_enum_name(const scene_key *k, int v)
{
    for (int i = 0; k->names && k->names[i]; i++)
        if ((k->values ? k->values[i] : i) == v) return k->names[i];
    return "?";
}

void scene_enum_list(const scene_key *k, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; k->names && k->names[i] && n < len; i++)
        n += (size_t)snprintf(buf + n, len - n, "%s%s", i ? ", " : "", k->names[i]);
}

char *scene_format_number(char *buf, size_t len, double v)
{
    /* the integer digits at least, so 20 reads "20" and not "2e+01" */
    int digits = fabs(v) >= 1.0 && fabs(v) < 1e17 ? (int)floor(log10(fabs(v))) + 1 : 1;
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec > digits ? prec : digits, v);
        if (strtod(buf, NULL) == v) break;
    }
    return buf;
}

/* ---- public accessors ---------------------------------------------------------------- */
scn_scene *scn_scene_create_default(void)
{
    scn_scene *s = calloc(1, sizeof *s);
    if (s) {
        scene_defaults(s);
        scene_normalize(s);
    }
    return s;
}

scn_scene *scn_scene_copy(const scn_scene *s)
{
    if (!s) return NULL;
    scn_scene *c = malloc(sizeof *c);
    if (c) *c = *s;
    return c;
}

void scn_scene_free(scn_scene *s) { free(s); }

const char *scn_scene_name(const scn_scene *s) { return s ? s->scene : ""; }

double scn_scene_until(const scn_scene *s) { return s ? s->until : 0.0; }

int scn_scene_outputs(const scn_scene *s, scn_outputs *out)
{
    if (!s || !out) return SCN_ERR_ARGUMENT;
    memset(out, 0, sizeof *out);
    snprintf(out->dir, sizeof out->dir, "%s", s->output.dir);
    out->rate = s->output.rate;
    out->timeseries = s->output.timeseries;
    out->events = s->output.events;
    out->summary = s->output.summary;
    out->plots = s->output.plots;
    out->frames = s->output.frames;
    return SCN_OK;
}
