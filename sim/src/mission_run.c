/* The mission inside the simulation (demand.mode: mission; docs/mission.md section 7): its
 * runtime state, the start in SEARCH, the radar's root functions and the phase timers turned
 * into phase transitions, each a discrete change after which the integrator restarts. */
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controls.h"
#include "error_internal.h"
#include "mission_run.h"
#include "results_internal.h"
#include "results_mission.h"


int sim_mission_create(scn_sim *sim, scn_error *err)
{
    if (sim->scene.demand.mode != SCENE_DEMAND_MISSION) return SCN_OK;
    sim_mission *m = calloc(1, sizeof *m);
    if (!m) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    sim->mission = m;
    char msg[300];
    if (msn_target_init(&m->target, &sim->scene.target, msg, sizeof msg))
        return scn_error_set(err, SCN_ERR_PARAMETER, sim->scene.file, 0, NULL, "%s", msg);
    m->radar = scene_radar_params(&sim->scene);
    m->pointing = scene_pointing_params(&sim->scene);
    return SCN_OK;
}

/* The shared controls at the present state (for the line of sight and the demand in force). */
static void controls_now(scn_sim *sim, sim_controls *c)
{
    double phys[PLANT_NY], xc[SIM_MAX_CSTATES];
    sim->ops->physical(sim->engine, phys, xc);
    sim_controls_eval(sim, sim->t, phys, xc, c);
}

/* Apply a transition result at the present time: timers, the event row, the new phase. */
static int apply(scn_sim *sim, const msn_phase_result *res, const sim_controls *c)
{
    sim_mission *m = sim->mission;
    const double t = sim->t;
    for (int i = 0; i < MSN_TIMER_COUNT; i++) {
        if (res->timer[i] == MSN_TIMER_START) {
            m->timer_armed[i] = 1;
            m->timer_due[i] = t + res->timer_delay[i];
        } else if (res->timer[i] == MSN_TIMER_CANCEL) {
            m->timer_armed[i] = 0;
        }
    }
    msn_phase old = m->phase;
    int rc = 0;
    if (res->shot) sim_results_mission_news(sim->results, t, SIM_NEWS_SHOT, c->los.range);
    if (res->changed && res->phase == MSN_PHASE_TRACK && !msn_phase_is_tracking(old)) {
        sim_results_mission_news(sim->results, t, SIM_NEWS_DETECTION, c->los.range);
        rc = sim_emit_event(sim, t, "detection", "target detected at %.0f m, %.2f deg off the boresight",
                            c->los.range, c->los.off_boresight * SCN_R2D);
    }
    if (!rc && res->changed && res->phase == MSN_PHASE_ORBIT) {
        sim_results_mission_news(sim->results, t, SIM_NEWS_LOSS, c->los.range);
        rc = sim_emit_event(sim, t, "loss", "track lost at %.0f m: %s", c->los.range, res->reason);
    }
    if (!rc && res->shot)
        rc = sim_emit_event(sim, t, "shot", "fired at %.0f m (line of sight %.2f deg off the boresight)",
                            c->los.range, c->los.off_boresight * SCN_R2D);
    if (!rc && res->reason[0] && res->changed)
        rc = sim_emit_event(sim, t, "phase", "%s -> %s: %s", msn_phase_name(old),
                            msn_phase_name(res->phase), res->reason);
    else if (!rc && res->reason[0]) /* the radar's news inside a phase (a timer armed or cancelled) */
        rc = sim_emit_event(sim, t, "radar", "%s: %s", msn_phase_name(old), res->reason);
    if (res->changed) {
        double a0[2], r0[2];
        /* the demand in force, from the memory of the phase being left: the new phase's
         * demand starts from it (bumpless for the servos) */
        msn_pointing_eval(&m->pointing, &m->pmem, t, &c->kin, &c->los, a0, r0);
        double phys[PLANT_NY], xc[SIM_MAX_CSTATES];
        sim->ops->physical(sim->engine, phys, xc);
        m->phase = res->phase;
        const msn_point *tg = msn_phase_is_tracking(m->phase) ? &c->target : NULL;
        msn_guidance_enter(&sim->scene.guidance, m->phase, t, xc + MSN_NPLAN, tg, &m->gmem);
        msn_pointing_enter(&m->pointing, m->phase, t, a0, r0, &c->kin, &c->los, &m->pmem);
        sim->need_restart = 1;
    }
    return rc;
}

int sim_mission_start(scn_sim *sim)
{
    sim_mission *m = sim->mission;
    if (!m) return 0;
    memset(m->timer_armed, 0, sizeof m->timer_armed);
    double phys[PLANT_NY], xc[SIM_MAX_CSTATES];
    sim->ops->physical(sim->engine, phys, xc);
    m->phase = sim->scene.mission.start == MSN_PHASE_ORBIT ? MSN_PHASE_ORBIT : MSN_PHASE_SEARCH;
    msn_guidance_enter(&sim->scene.guidance, m->phase, sim->t, xc + MSN_NPLAN, NULL, &m->gmem);
    memset(&m->pmem, 0, sizeof m->pmem);
    const double a0[2] = {phys[PLANT_Y_ALPHA], phys[PLANT_Y_EPSILON]}, r0[2] = {0.0, 0.0};
    sim_controls c;
    sim_controls_eval(sim, sim->t, phys, xc, &c); /* kin and the line of sight at t = 0 */
    msn_pointing_enter(&m->pointing, m->phase, sim->t, a0, r0, &c.kin, NULL, &m->pmem);
    controls_now(sim, &c);
    /* a target already detectable is detected now, from SEARCH or ORBIT alike */
    msn_phase_result res;
    if (msn_phase_start(msn_radar_flags(&m->radar, &c.los), c.los.range, &m->radar, &sim->scene.mission, &res))
        return 0;
    return apply(sim, &res, &c);
}

double sim_mission_next_timer(const scn_sim *sim)
{
    double next = HUGE_VAL;
    const sim_mission *m = sim->mission;
    for (int i = 0; m && i < MSN_TIMER_COUNT; i++)
        if (m->timer_armed[i]) next = fmin(next, m->timer_due[i]);
    return next;
}

static int transition(scn_sim *sim, int is_timer, int id, int direction)
{
    sim_mission *m = sim->mission;
    sim_controls c;
    controls_now(sim, &c);
    msn_phase_event ev = {is_timer, id, direction, c.los.range, c.los.elevation,
                          m->timer_armed[MSN_TIMER_DWELL]};
    msn_phase_result res;
    if (msn_phase_transition(m->phase, &ev, msn_radar_flags(&m->radar, &c.los), &m->radar,
                             &sim->scene.mission, &res))
        return 0;
    return apply(sim, &res, &c);
}

int sim_mission_timers(scn_sim *sim, double t)
{
    sim_mission *m = sim->mission;
    const double eps = 1e-12 * fmax(1.0, fabs(t));
    for (int i = 0; m && i < MSN_TIMER_COUNT; i++) {
        if (!m->timer_armed[i] || m->timer_due[i] > t + eps) continue;
        m->timer_armed[i] = 0;
        sim->stats.time_events++;
        int rc = transition(sim, 1, i, 0);
        if (rc) return rc;
    }
    return 0;
}

int sim_mission_roots(scn_sim *sim, const int *roots)
{
    for (int i = 0; sim->mission && i < MSN_ROOT_COUNT; i++) {
        if (!roots[i]) continue;
        int rc = transition(sim, 0, i, roots[i]); /* not a mode switch: root_events counts those */
        if (rc) return rc;
    }
    return 0;
}
