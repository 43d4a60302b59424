/* The checks a scene passes after its keys are read (and after every scn_scene_set): those of
 * the modules that own the parameters (plant, servo axes), located in the file, and the
 * scene's own rules (docs/scene-format.md). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "error_internal.h"
#include "keylines.h"
#include "scene/scene.h"

#define DEG (3.14159265358979323846 / 180.0)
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

    const double *d = s->demand.direction;
    if (!(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 0))
        return fail(err, kl, "demand.direction", "must not be zero");
    const scene_flight *f = &s->aircraft.flight;
    if (f->type == SCENE_FLIGHT_TURN && !(f->load_factor >= 1.0))
        return fail(err, kl, "aircraft.flight.load_factor", "a level turn needs a load factor >= 1");
    /* the roll-out starts from the full bank: the roll-in must be over by turn_end */
    double roll_in = f->roll_rate_max > 0 && f->load_factor >= 1.0
                         ? 3.14159265358979323846 * acos(1.0 / f->load_factor) / (2.0 * f->roll_rate_max)
                         : 0.0;
    if (f->type == SCENE_FLIGHT_TURN && f->turn_end > 0 && !(f->turn_end >= f->turn_start + roll_in))
        return fail(err, kl, "aircraft.flight.turn_end",
                    "must be at least turn_start + %.3f s (the roll-in at this load factor and roll "
                    "rate), or 0 for never", roll_in);
    if (fabs(s->aircraft.initial.theta) > 80.0 * DEG)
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
    return SCN_OK;
}
