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

/* fighter roll rates stay below about 300 deg/s: the bound of every aircraft rate here */
#define AIRCRAFT_RATE_MAX (360.0 * SCN_DEG)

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

/* As fail, for a key given in its key_deg form: the error names that form
 * ("aircraft.initial.pqr[1]" -> "aircraft.initial.pqr_deg[1]") at the key's line. */
static int fail_in_deg(scn_error *err, const scene_keylines *kl, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail_in_deg(scn_error *err, const scene_keylines *kl, const char *key, const char *fmt, ...)
{
    char msg[400], field[96];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const char *bracket = strchr(key, '[');
    size_t n = bracket ? (size_t)(bracket - key) : strlen(key);
    snprintf(field, sizeof field, "%.*s_deg%s", (int)n, key, bracket ? bracket : "");
    return scn_error_set(err, SCN_ERR_PARAMETER, NULL, scene_keylines_find(kl, key), field, "%s", msg);
}

/* Angles beyond their range (what: "the travel", "the bank range", ...): given in radians,
 * almost always radians where degrees were meant, and the message says so; given in degrees
 * (the key_deg form, which the file's loader or scn_scene_set recorded), simply out of range,
 * and the message names key_deg. */
static int check_angle(scn_error *err, const scene_keylines *kl, const char *key, double angle,
                       double limit, const char *what)
{
    if (fabs(angle) <= limit * (1.0 + 1e-12)) return SCN_OK;
    if (scene_keylines_in_deg(kl, key))
        return fail_in_deg(err, kl, key, "%.1f deg is beyond %s (+-%.1f deg)", angle / SCN_DEG, what,
                           limit / SCN_DEG);
    return fail(err, kl, key,
                "%.6g rad (%.1f deg) is beyond %s (+-%.1f deg; angles without _deg are "
                "in radians: key_deg takes degrees)", angle, angle / SCN_DEG, what, limit / SCN_DEG);
}

static int check_travel(scn_error *err, const scene_keylines *kl, const char *key, double angle,
                        double travel)
{
    return check_angle(err, kl, key, angle, travel, "the travel");
}

/* Rates beyond limit (what: "what the aircraft can follow", ...): radians again. */
static int check_rate(scn_error *err, const scene_keylines *kl, const char *key, double rate,
                      double limit, const char *what)
{
    if (fabs(rate) <= limit) return SCN_OK;
    if (scene_keylines_in_deg(kl, key))
        return fail_in_deg(err, kl, key, "%.0f deg/s is beyond %s (%.0f deg/s)", rate / SCN_DEG, what,
                           limit / SCN_DEG);
    return fail(err, kl, key,
                "%.6g rad/s (%.0f deg/s) is beyond %s (%.0f deg/s; rates without "
                "_deg are in rad/s: key_deg takes deg/s)", rate, rate / SCN_DEG, what, limit / SCN_DEG);
}

/* The aircraft's initial attitude and body rates (docs/model.md section 1: Cardan angles; the
 * heading error is wrapped to +-pi, so a heading of up to one turn either way means something;
 * the bank is within +-180 deg; rates within what the aircraft can fly, the roll rate's bound). */
static int check_initial(const scn_scene *s, const scene_keylines *kl, scn_error *err)
{
    const scene_aircraft_initial *in = &s->aircraft.initial;
    int rc;
    if ((rc = check_angle(err, kl, "aircraft.initial.theta", in->theta, 80.0 * SCN_DEG,
                          "the elevation range clear of the Cardan singularity at 90 deg")))
        return rc;
    if ((rc = check_angle(err, kl, "aircraft.initial.phi", in->phi, 180.0 * SCN_DEG, "the bank range")))
        return rc;
    if ((rc = check_angle(err, kl, "aircraft.initial.psi", in->psi, 360.0 * SCN_DEG,
                          "one turn of heading")))
        return rc;
    for (int i = 0; i < 3; i++) {
        char key[48];
        snprintf(key, sizeof key, "aircraft.initial.pqr[%d]", i);
        if ((rc = check_rate(err, kl, key, in->pqr[i], AIRCRAFT_RATE_MAX, "what the aircraft can follow"))) return rc;
    }
    return SCN_OK;
}

/* The servo's gains and bands where the model gives them a sign or a size (docs/servo.md):
 * the position loop's K_p and K_v and the velocity loop's K_vv must be > 0 (a negative gain is
 * positive feedback: the axis runs away; K_v = 0 leaves the virtual rate limit at zero); K_i,
 * the feedforward gains K_fv, K_gp, K_gv may be zero. The hysteresis of the mode switch must
 * be below rate_max (beyond it the axis never returns to position control). An integrator
 * band e_int the scene chose (one that differs from the axis's default, dflt) must lie within
 * the region where the integrator acts at all, |K_p dth| < K_v slew_max (beyond it the
 * integrator is frozen while slewing, so a wider band is never reached; with slew_max = 0,
 * the travel): that is where e_int given in radians for degrees shows. The default band is not
 * checked against the gains: raising K_p (a tuning, a sweep) shrinks the slew distance below
 * it, which only means the band's outer part is not reached, not that the scene is wrong. */
static int check_servo(const srv_params *p, const srv_params *dflt, const char *axis,
                       const scene_keylines *kl, scn_error *err)
{
    static const char *const gain[] = {"K_p", "K_v", "K_vv"};
    const double value[] = {p->K_p, p->K_v, p->K_vv};
    static const char *const unit[] = {"V/rad", "V s/rad", "V s/rad"};
    char key[64];
    for (int i = 0; i < 3; i++)
        if (!(value[i] > 0)) {
            snprintf(key, sizeof key, "%s.%s", axis, gain[i]);
            return fail(err, kl, key, "must be > 0 (%s): a gain of %g is %s", unit[i], value[i],
                        value[i] < 0 ? "positive feedback, the axis runs away" : "no feedback");
        }
    snprintf(key, sizeof key, "%s.hyst", axis);
    if (!(p->hyst < p->rate_max))
        return check_rate(err, kl, key, p->hyst, p->rate_max * (1.0 - 1e-12),
                          "rate_max, which the mode switch's hysteresis must stay below");
    if (p->e_int == dflt->e_int) return SCN_OK;
    double band = p->slew_max > 0 ? p->K_v * p->slew_max / p->K_p : p->travel;
    snprintf(key, sizeof key, "%s.e_int", axis);
    return check_angle(err, kl, key, p->e_int, band,
                       p->slew_max > 0 ? "the slew distance K_v slew_max / K_p, where the integrator stops"
                                       : "the travel");
}

/* The field of regard is in front of the aircraft: each servo's travel below 90 deg (the
 * radar's and the pointing's field functions, docs/mission.md, need it). */
static int check_servo_travel(const srv_params *p, const char *axis, const scene_keylines *kl,
                              scn_error *err)
{
    if (p->travel < SCN_PI / 2) return SCN_OK;
    char key[64];
    snprintf(key, sizeof key, "%s.travel", axis);
    return fail(err, kl, key, "%.6g rad (%.1f deg): must be in (0, 90) deg (the field of regard is "
                "in front of the aircraft)", p->travel, p->travel / SCN_DEG);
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
    if ((rc = check_initial(s, kl, err))) return rc;
    srv_params dflt[2];
    srv_params_default_azimuth(&dflt[0]);
    srv_params_default_elevation(&dflt[1]);
    for (int a = 0; a < 2; a++)
        if ((rc = check_servo(sp[a], &dflt[a], sname[a], kl, err))) return rc;
    for (int a = 0; a < 2; a++) {
        snprintf(key, sizeof key, "%s.rate_max", sname[a]);
        if ((rc = check_rate(err, kl, key, sp[a]->rate_max, servo_rate_limit, "what a scanner joint can follow"))) return rc;
        snprintf(key, sizeof key, "%s.slew_max", sname[a]);
        if ((rc = check_rate(err, kl, key, sp[a]->slew_max, servo_rate_limit, "what a scanner joint can follow"))) return rc;
        if ((rc = check_travel(err, kl, qkey[a], q0[a], sp[a]->travel))) return rc;
        if ((rc = check_rate(err, kl, rkey[a], r0[a], sp[a]->rate_max, "what the servo can follow (its rate_max)"))) return rc;
        const msn_axis_demand *d = a == 0 ? &s->demand.azimuth : &s->demand.elevation;
        if (s->demand.mode != SCENE_DEMAND_AXES) continue;
        snprintf(key, sizeof key, "%s.angle", dname[a]);
        if (d->type != MSN_DEMAND_SCAN && (rc = check_travel(err, kl, key, d->angle, sp[a]->travel)))
            return rc;
        for (int i = 0; d->type == MSN_DEMAND_STEPS && i < d->nsteps; i++) {
            snprintf(key, sizeof key, "%s.steps[%d].angle", dname[a], i);
            if ((rc = check_travel(err, kl, key, d->steps[i].angle, sp[a]->travel))) return rc;
        }
        const double reach = fabs(d->center) + fabs(d->amplitude);
        if (d->type == MSN_DEMAND_SCAN && reach > sp[a]->travel * (1.0 + 1e-12)) {
            /* the scan's reach, not the amplitude alone, is what leaves the travel */
            snprintf(key, sizeof key, "%s.amplitude", dname[a]);
            if (!scene_keylines_in_deg(kl, key)) return check_travel(err, kl, key, reach, sp[a]->travel);
            return fail_in_deg(err, kl, key, "the scan reaches |center| + amplitude = %.1f deg, beyond the "
                               "travel (+-%.1f deg)", reach / SCN_DEG, sp[a]->travel / SCN_DEG);
        }
    }
    const scene_flight *f = &s->aircraft.flight;
    const double n_max = s->aircraft.control.n_max;
    if (f->type == SCENE_FLIGHT_TURN && f->load_factor > n_max)
        return fail(err, kl, "aircraft.flight.load_factor",
                    "a level turn at %.3g g needs more than the control force limit n_max = %.3g g",
                    f->load_factor, n_max);
    if ((rc = check_rate(err, kl, "aircraft.flight.roll_rate_max", f->roll_rate_max, AIRCRAFT_RATE_MAX,
                         "what the aircraft can follow")))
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
    if ((rc = check_servo_travel(&s->servo.azimuth, "servo.azimuth", kl, err))) return rc;
    if ((rc = check_servo_travel(&s->servo.elevation, "servo.elevation", kl, err))) return rc;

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
