/* The checks a scene passes after its keys are read (and after every scn_scene_set): those of
 * the modules that own the parameters (plant, servo axes), located in the file, and the
 * scene's own rules (docs/scene-format.md). */
#include "scansim/units.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "keylines.h"
#include "scene/scene.h"

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

static int fail(scn_error *err, const scene_keylines *kl, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail(scn_error *err, const scene_keylines *kl, const char *key, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return scn_error_set(err, SCN_ERR_PARAMETER, NULL, scene_keylines_find(kl, key), key, "%s", msg);
}

/* Turn a module's "field: message" into an error on the scene key prefix.field. */
static int module_check(scn_error *err, const scene_keylines *kl, int rc, const char *msg,
                        const char *prefix)
{
    if (rc == 0) return SCN_OK;
    char field[96] = "", full[160];
    const char *colon = strchr(msg, ':');
    size_t n = colon ? (size_t)(colon - msg) : 0;
    if (n >= sizeof field) n = sizeof field - 1;
    memcpy(field, msg, n);
    field[n] = '\0';
    snprintf(full, sizeof full, "%s%s%s", prefix, prefix[0] ? "." : "", field);
    const char *text = colon ? colon + 1 : msg;
    while (*text == ' ') text++;
    return fail(err, kl, full, "%s", text);
}

/* The plant names a few fields by its own struct names: the scene keys that set them. */
static void plant_field_to_key(const char *msg, char *out, size_t len)
{
    static const char *const renames[][2] = {
        {"c_d", "aircraft.drag"}, {"g", "environment.g"}, {"r_S", "scanner.r_S"}};
    snprintf(out, len, "%s", msg);
    for (int i = 0; i < COUNT(renames); i++) {
        size_t k = strlen(renames[i][0]);
        if (!strncmp(msg, renames[i][0], k) && (msg[k] == ':' || msg[k] == '['))
            snprintf(out, len, "%s%s", renames[i][1], msg + k);
    }
}

/* Angles beyond the travel: almost always radians where degrees were meant. */
static int check_travel(scn_error *err, const scene_keylines *kl, const char *key, double angle,
                        double travel)
{
    if (fabs(angle) <= travel * (1.0 + 1e-12)) return SCN_OK;
    return fail(err, kl, key,
                "%.6g rad (%.1f deg) is beyond the travel of +-%.1f deg (angles without _deg are "
                "in radians: key_deg takes degrees)", angle, angle / SCN_DEG, travel / SCN_DEG);
}

static int check_rate(scn_error *err, const scene_keylines *kl, const char *key, double rate,
                      double limit, const char *what)
{
    if (fabs(rate) <= limit) return SCN_OK;
    return fail(err, kl, key,
                "%.6g rad/s (%.0f deg/s) is beyond what %s can follow (%.0f deg/s; rates without "
                "_deg are in rad/s)", rate, rate / SCN_DEG, what, limit / SCN_DEG);
}

/* Values that parse and pass each module's checks but make no sense for this system
 * (docs/scene-format.md, "values that make no sense"). */
static int check_sense(const scn_scene *s, const scene_keylines *kl, scn_error *err)
{
    const srv_params *sp[2] = {&s->servo.azimuth, &s->servo.elevation};
    static const char *const sname[2] = {"servo.azimuth", "servo.elevation"};
    static const char *const dname[2] = {"demand.azimuth", "demand.elevation"};
    const double q0[2] = {s->scanner.alpha, s->scanner.epsilon};
    const double r0[2] = {s->scanner.alpha_dot, s->scanner.epsilon_dot};
    static const char *const qkey[2] = {"scanner.alpha", "scanner.epsilon"};
    static const char *const rkey[2] = {"scanner.alpha_dot", "scanner.epsilon_dot"};
    const double servo_rate_limit = 360.0 * SCN_DEG; /* a mechanical scanner's joints */
    char key[96];
    int rc;
    for (int a = 0; a < 2; a++) {
        snprintf(key, sizeof key, "%s.rate_max", sname[a]);
        if ((rc = check_rate(err, kl, key, sp[a]->rate_max, servo_rate_limit, "a scanner joint"))) return rc;
        snprintf(key, sizeof key, "%s.slew_max", sname[a]);
        if ((rc = check_rate(err, kl, key, sp[a]->slew_max, servo_rate_limit, "a scanner joint"))) return rc;
        if ((rc = check_travel(err, kl, qkey[a], q0[a], sp[a]->travel))) return rc;
        if ((rc = check_rate(err, kl, rkey[a], r0[a], sp[a]->rate_max, "the servo (its rate_max)"))) return rc;
        const msn_axis_demand *d = a == 0 ? &s->demand.azimuth : &s->demand.elevation;
        if (s->demand.mode != SCENE_DEMAND_AXES) continue;
        snprintf(key, sizeof key, "%s.angle", dname[a]);
        if (d->type != MSN_DEMAND_SCAN && (rc = check_travel(err, kl, key, d->angle, sp[a]->travel)))
            return rc;
        for (int i = 0; d->type == MSN_DEMAND_STEPS && i < d->nsteps; i++) {
            snprintf(key, sizeof key, "%s.steps[%d].angle", dname[a], i);
            if ((rc = check_travel(err, kl, key, d->steps[i].angle, sp[a]->travel))) return rc;
        }
        if (d->type == MSN_DEMAND_SCAN) {
            snprintf(key, sizeof key, "%s.amplitude", dname[a]);
            if ((rc = check_travel(err, kl, key, fabs(d->center) + fabs(d->amplitude), sp[a]->travel)))
                return rc;
        }
    }
    const scene_flight *f = &s->aircraft.flight;
    const double n_max = s->aircraft.control.n_max;
    if (f->type == SCENE_FLIGHT_TURN && f->load_factor > n_max)
        return fail(err, kl, "aircraft.flight.load_factor",
                    "a level turn at %.3g g needs more than the control force limit n_max = %.3g g",
                    f->load_factor, n_max);
    /* fighter roll rates stay below about 300 deg/s */
    if ((rc = check_rate(err, kl, "aircraft.flight.roll_rate_max", f->roll_rate_max, 360.0 * SCN_DEG,
                         "the aircraft")))
        return rc;
    return SCN_OK;
}

int scene_validate(const scn_scene *s, const scene_keylines *kl, scn_error *err)
{
    char msg[256], mapped[300];
    plant_params pp = scene_plant_params(s);
    int rc = plant_params_check(&pp, msg, sizeof msg);
    if (rc) {
        plant_field_to_key(msg, mapped, sizeof mapped);
        return module_check(err, kl, rc, mapped, "");
    }
    rc = srv_params_check(&s->servo.azimuth, msg, sizeof msg);
    if ((rc = module_check(err, kl, rc, msg, "servo.azimuth"))) return rc;
    rc = srv_params_check(&s->servo.elevation, msg, sizeof msg);
    if ((rc = module_check(err, kl, rc, msg, "servo.elevation"))) return rc;

    /* the mission's modules, with the travel and rate limits of the servos */
    msn_target *tg = malloc(sizeof *tg);
    if (!tg) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    rc = msn_target_init(tg, &s->target, msg, sizeof msg);
    free(tg);
    char *nw = strstr(msg, ".n_waypoints:"); /* the module counts what the file lists */
    if (nw) memmove(nw + 1, nw + 3, strlen(nw + 3) + 1);
    if ((rc = module_check(err, kl, rc, msg, ""))) return rc;
    msn_radar_params rp = scene_radar_params(s);
    if ((rc = module_check(err, kl, msn_radar_params_check(&rp, msg, sizeof msg), msg, ""))) return rc;
    if ((rc = module_check(err, kl, msn_phase_params_check(&s->mission, msg, sizeof msg), msg, ""))) return rc;
    if ((rc = module_check(err, kl, msn_guidance_params_check(&s->guidance, msg, sizeof msg), msg, ""))) return rc;
    msn_pointing_params pt = scene_pointing_params(s);
    if ((rc = module_check(err, kl, msn_pointing_params_check(&pt, msg, sizeof msg), msg, ""))) return rc;

    const double *d = s->demand.direction;
    if (!(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 0))
        return fail(err, kl, "demand.direction", "must not be zero");
    const scene_flight *f = &s->aircraft.flight;
    if (f->type == SCENE_FLIGHT_TURN && !(f->load_factor >= 1.0))
        return fail(err, kl, "aircraft.flight.load_factor", "a level turn needs a load factor >= 1");
    /* the roll-out starts from the full bank: the roll-in must be over by turn_end */
    double roll_in = f->roll_rate_max > 0 && f->load_factor >= 1.0
                         ? SCN_PI * acos(1.0 / f->load_factor) / (2.0 * f->roll_rate_max)
                         : 0.0;
    if (f->type == SCENE_FLIGHT_TURN && f->turn_end > 0 && !(f->turn_end >= f->turn_start + roll_in))
        return fail(err, kl, "aircraft.flight.turn_end",
                    "must be at least turn_start + %.3f s (the roll-in at this load factor and roll "
                    "rate), or 0 for never", roll_in);
    if (fabs(s->aircraft.initial.theta) > 80.0 * SCN_DEG)
        return fail(err, kl, "aircraft.initial.theta", "|theta| must be <= 80 deg (Cardan singularity)");
    const msn_axis_demand *ad[2] = {&s->demand.azimuth, &s->demand.elevation};
    static const char *const axis[2] = {"demand.azimuth", "demand.elevation"};
    for (int a = 0; a < 2; a++)
        for (int i = 1; i < ad[a]->nsteps; i++)
            if (!(ad[a]->steps[i].t > ad[a]->steps[i - 1].t)) {
                char key[64];
                snprintf(key, sizeof key, "%s.steps[%d]", axis[a], i);
                return fail(err, kl, key, "step times must increase");
            }
    return check_sense(s, kl, err);
}
