/* The phase machine: a pure function of (phase, event, conditions, parameters). */
#include <ctype.h>
#include <math.h>
#include <string.h>

#include "mission/msn_phase.h"
#include "msn_vec.h"

static const char *const phase_names[MSN_PHASE_COUNT] = {"SEARCH", "TRACK",      "PURSUIT",
                                                         "SHOOT",  "BREAK_AWAY", "ORBIT"};

void msn_phase_params_default(msn_phase_params *p)
{
    p->track_time = 4.0;
    p->shot_time = 1.0;
    p->start = MSN_PHASE_SEARCH;
}

int msn_phase_params_check(const msn_phase_params *p, char *err, size_t len)
{
    if (!p) return msn_fail(err, len, "mission", "no parameters");
    if (!(isfinite(p->track_time) && p->track_time > 0))
        return msn_fail(err, len, "mission.track_time", "must be > 0 s");
    if (!(isfinite(p->shot_time) && p->shot_time > 0))
        return msn_fail(err, len, "mission.shot_time", "must be > 0 s");
    if (p->start != MSN_PHASE_SEARCH && p->start != MSN_PHASE_ORBIT)
        return msn_fail(err, len, "mission.start", "a run starts in SEARCH or ORBIT");
    return 0;
}

const char *msn_phase_name(msn_phase phase)
{
    return phase >= 0 && phase < MSN_PHASE_COUNT ? phase_names[phase] : "?";
}

int msn_phase_parse(const char *name, const char *field, msn_phase *out, char *err, size_t len)
{
    if (!field) field = "phase";
    if (!name) return msn_fail(err, len, field, "no phase name");
    char up[32];
    size_t n = strlen(name);
    if (n < sizeof up) {
        for (size_t i = 0; i <= n; i++)
            up[i] =
                (name[i] == ' ' || name[i] == '-') ? '_' : (char)toupper((unsigned char)name[i]);
        for (int p = 0; p < MSN_PHASE_COUNT; p++)
            if (strcmp(up, phase_names[p]) == 0) {
                if (out) *out = (msn_phase)p;
                return 0;
            }
    }
    return msn_fail(err, len, field,
                    "unknown phase name '%s' (one of SEARCH, TRACK, PURSUIT, SHOOT, BREAK_AWAY, "
                    "ORBIT)",
                    name);
}

int msn_phase_is_tracking(msn_phase p)
{
    return p == MSN_PHASE_TRACK || p == MSN_PHASE_PURSUIT || p == MSN_PHASE_SHOOT ||
           p == MSN_PHASE_BREAK_AWAY;
}

static void result_init(msn_phase_result *o, msn_phase phase)
{
    memset(o, 0, sizeof *o);
    o->phase = phase;
}

static void go(msn_phase_result *o, msn_phase from, msn_phase to)
{
    o->phase = to;
    o->changed = to != from;
}

static void start(msn_phase_result *o, msn_timer t, double delay)
{
    o->timer[t] = MSN_TIMER_START;
    o->timer_delay[t] = delay;
}

static void cancel_all(msn_phase_result *o)
{
    for (int t = 0; t < MSN_TIMER_COUNT; t++)
        o->timer[t] = MSN_TIMER_CANCEL;
}

/* Detection in SEARCH or ORBIT: TRACK now, or start the dwell. */
static void detect(msn_phase_result *o, msn_phase from, double range, const msn_radar_params *r,
                   const msn_phase_params *pp, int after_dwell)
{
    if (r->dwell > 0 && !after_dwell) {
        start(o, MSN_TIMER_DWELL, r->dwell);
        snprintf(o->reason, sizeof o->reason, "target in beam at %.0f m: dwell %.3g s", range,
                 r->dwell);
        return;
    }
    go(o, from, MSN_PHASE_TRACK);
    cancel_all(o);
    start(o, MSN_TIMER_TRACK, pp->track_time);
    snprintf(o->reason, sizeof o->reason, "%s at %.0f m%s",
             from == MSN_PHASE_ORBIT ? "re-acquired" : "detected", range,
             after_dwell ? " after the dwell" : "");
}

static void lose(msn_phase_result *o, msn_phase from, const char *why)
{
    go(o, from, MSN_PHASE_ORBIT);
    cancel_all(o);
    snprintf(o->reason, sizeof o->reason, "lost in %s: %s", msn_phase_name(from), why);
}

static void searching(msn_phase phase, const msn_phase_event *ev, unsigned flags,
                      const msn_radar_params *r, const msn_phase_params *pp, msn_phase_result *o)
{
    if (ev->is_timer) {
        if (ev->id == MSN_TIMER_DWELL && msn_radar_detectable(flags))
            detect(o, phase, ev->range, r, pp, 1);
        return;
    }
    if (ev->id == MSN_ROOT_APPROACH) {
        /* the closest approach of a pass: still searching with the target detectable here
         * means the pass began inside one integrator step (the beam root never changed sign at
         * a step's end); a dwell already running was begun by the beam root itself */
        if (ev->direction < 0 && msn_radar_detectable(flags) && !ev->dwell_armed)
            detect(o, phase, ev->range, r, pp, 0);
        return;
    }
    const unsigned bit = 1u << ev->id, before = ev->direction > 0 ? flags & ~bit : flags | bit;
    const int now = msn_radar_detectable(flags), was = msn_radar_detectable(before);
    if (now && !was) detect(o, phase, ev->range, r, pp, 0);
    if (!now && was && r->dwell > 0) {
        o->timer[MSN_TIMER_DWELL] = MSN_TIMER_CANCEL;
        snprintf(o->reason, sizeof o->reason, "target left the beam during the dwell");
    }
}

static void tracking(msn_phase phase, const msn_phase_event *ev, unsigned flags,
                     const msn_radar_params *r, const msn_phase_params *pp, msn_phase_result *o)
{
    char why[96];
    if (ev->is_timer) {
        if (ev->id == MSN_TIMER_LOSS) {
            snprintf(why, sizeof why, "outside the beam for %.3g s", r->loss_time);
            lose(o, phase, why);
        } else if (ev->id == MSN_TIMER_TRACK && phase == MSN_PHASE_TRACK) {
            if (flags & MSN_IN_SHOOT) { /* already inside the shooting range: fire now */
                go(o, phase, MSN_PHASE_SHOOT);
                o->shot = 1;
                start(o, MSN_TIMER_SHOT, pp->shot_time);
                snprintf(o->reason, sizeof o->reason,
                         "shot at %.0f m (tracked inside the "
                         "shooting range)",
                         ev->range);
            } else {
                go(o, phase, MSN_PHASE_PURSUIT);
                snprintf(o->reason, sizeof o->reason, "track established for %.3g s: pursue",
                         pp->track_time);
            }
        } else if (ev->id == MSN_TIMER_SHOT && phase == MSN_PHASE_SHOOT) {
            go(o, phase, MSN_PHASE_BREAK_AWAY);
            snprintf(o->reason, sizeof o->reason, "missile away: break away");
        }
        return;
    }
    const int up = ev->direction > 0;
    switch (ev->id) {
    case MSN_ROOT_DEAD_ANGLE:
        if (up)
            lose(o, phase,
                 ev->elevation < 0 ? "dead angle below the aircraft"
                                   : "dead angle above the aircraft");
        break;
    case MSN_ROOT_FIELD:
        if (!up) lose(o, phase, "outside the field of regard");
        break;
    case MSN_ROOT_RANGE:
        if (!up) lose(o, phase, "beyond the detection range");
        break;
    case MSN_ROOT_BEAM:
        if (up) {
            o->timer[MSN_TIMER_LOSS] = MSN_TIMER_CANCEL;
            if (r->loss_time > 0) snprintf(o->reason, sizeof o->reason, "back in the beam");
        } else if (r->loss_time > 0) {
            start(o, MSN_TIMER_LOSS, r->loss_time);
            snprintf(o->reason, sizeof o->reason, "out of the beam: loss in %.3g s unless back",
                     r->loss_time);
        } else {
            lose(o, phase, "outside the beam");
        }
        break;
    case MSN_ROOT_SHOOT:
        if (up && phase == MSN_PHASE_PURSUIT) {
            go(o, phase, MSN_PHASE_SHOOT);
            o->shot = 1;
            start(o, MSN_TIMER_SHOT, pp->shot_time);
            snprintf(o->reason, sizeof o->reason, "shot at %.0f m", ev->range);
        }
        break;
    default:
        break;
    }
}

int msn_phase_transition(msn_phase phase, const msn_phase_event *ev, unsigned flags,
                         const msn_radar_params *r, const msn_phase_params *pp, msn_phase_result *o)
{
    if (!ev || !r || !pp || !o) return -1;
    if (phase < 0 || phase >= MSN_PHASE_COUNT) return -1;
    if (ev->id < 0 || ev->id >= (ev->is_timer ? MSN_TIMER_COUNT : MSN_ROOT_COUNT)) return -1;
    result_init(o, phase);
    if (!ev->is_timer) { /* the crossed root's function is 0: its bit comes from the direction */
        const unsigned bit = 1u << ev->id;
        flags = ev->direction > 0 ? flags | bit : flags & ~bit;
    }
    if (msn_phase_is_tracking(phase))
        tracking(phase, ev, flags, r, pp, o);
    else
        searching(phase, ev, flags, r, pp, o);
    return 0;
}

int msn_phase_start(unsigned flags, double range, const msn_radar_params *r,
                    const msn_phase_params *pp, msn_phase_result *o)
{
    if (!r || !pp || !o) return -1;
    result_init(o, MSN_PHASE_SEARCH);
    if (msn_radar_detectable(flags)) detect(o, MSN_PHASE_SEARCH, range, r, pp, 0);
    return 0;
}
