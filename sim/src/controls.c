/* The controls both engines share (see controls.h). */
#include "controls.h"

#include <math.h>
#include <string.h>

#include "error_internal.h"
#include "mission/msn_autopilot.h"
#include "mission/msn_demand.h"

int sim_holding_direction(const struct scn_sim *sim)
{
    return sim->scene.demand.mode == SCENE_DEMAND_HOLD_INERTIAL && !sim->disc.fixed_override[0] &&
           !sim->disc.fixed_override[1];
}

int sim_controls_nstates(const struct scn_sim *sim) { return MSN_NPLAN + (sim->mission ? MSN_GS_COUNT : 0); }

int sim_controls_nroots(const struct scn_sim *sim) { return sim->mission ? MSN_ROOT_COUNT : 0; }

/* The aircraft and scanner as the mission reads them. */
static void kin_from_phys(const struct scn_sim *sim, const double *y, msn_kin *k)
{
    for (int i = 0; i < 3; i++) {
        k->pos[i] = y[PLANT_Y_X + i];
        k->vel[i] = y[PLANT_Y_VX + i];
        k->pqr[i] = y[PLANT_Y_P + i];
        k->r_S[i] = sim->scene.scanner.r_S[i];
    }
    k->psi = y[PLANT_Y_PSI];
    k->theta = y[PLANT_Y_THETA];
    k->phi = y[PLANT_Y_PHI];
    k->alpha = y[PLANT_Y_ALPHA];
    k->epsilon = y[PLANT_Y_EPSILON];
    k->alpha_dot = y[PLANT_Y_ALPHA_DOT];
    k->epsilon_dot = y[PLANT_Y_EPSILON_DOT];
}

int sim_controls_trim_axis(const struct scn_sim *sim, int axis, double tau_static,
                           const srv_inputs *in, double *x, scn_error *err)
{
    const scn_scene *s = &sim->scene;
    const char *name = axis ? "elevation" : "azimuth";
    const char *limit = srv_axis_trim_state(axis ? &s->servo.elevation : &s->servo.azimuth,
                                            sim->disc.mode[axis], tau_static, in, x);
    if (!limit) return SCN_OK;
    return scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, "servo.start",
                         "trimmed: the %s axis cannot hold its initial load within servo.%s.%s",
                         name, name, limit);
}

void sim_controls_initial(const struct scn_sim *sim, const double *phys, double *xc)
{
    for (int i = 0; i < MSN_NPLAN; i++) xc[i] = sim->plan0[i];
    if (!sim->mission) return;
    msn_kin k;
    kin_from_phys(sim, phys, &k);
    msn_guidance_init(&sim->scene.guidance, &k, xc + MSN_NPLAN);
}

void sim_controls_roots(const struct scn_sim *sim, const sim_controls *c, double *g)
{
    if (!sim->mission) return;
    msn_radar_roots(&sim->mission->radar, &c->los, g);
    /* the closest approach only matters while searching: tracking, the boresight follows the
     * line of sight and beam_closing hovers about 0, so the root is held off (every phase
     * change restarts the integrator, which starts its roots afresh) */
    if (msn_phase_is_tracking(sim->mission->phase)) g[MSN_ROOT_APPROACH] = 1.0;
}

void sim_controls_root_directions(const struct scn_sim *sim, int *dir)
{
    for (int k = 0; k < sim_controls_nroots(sim); k++) dir[k] = 0;
    /* the closest approach is the falling crossing (closing turns to opening); a rising one
     * (the boresight turning back towards the line of sight) would only stop and restart the
     * integrator, for the phase rule to ignore it */
    if (sim->mission) dir[MSN_ROOT_APPROACH] = -1;
}

void sim_controls_eval(const struct scn_sim *sim, double t, const double *y, const double *xc,
                       sim_controls *c)
{
    const scn_scene *s = &sim->scene;
    memset(c, 0, sizeof *c);
    const double alpha = y[PLANT_Y_ALPHA];
    /* disturbance estimates: the aircraft's inertial rate about each servo axis */
    c->g_est[0] = y[PLANT_Y_R];
    c->g_est[1] = -y[PLANT_Y_P] * sin(alpha) + y[PLANT_Y_Q] * cos(alpha);

    double th_d[2], rate_joint[2];
    const sim_mission *m = sim->mission;
    if (m) {
        msn_target_eval(&m->target, t, &c->target);
        kin_from_phys(sim, y, &c->kin);
        msn_los_eval(&c->kin, &c->target, &c->los);
        msn_pointing_eval(&m->pointing, &m->pmem, t, &c->kin, &c->los, th_d, rate_joint);
    } else if (sim_holding_direction(sim)) {
        msn_hold_demand(y[PLANT_Y_PSI], y[PLANT_Y_THETA], y[PLANT_Y_PHI], y + PLANT_Y_P,
                        s->demand.direction, th_d, rate_joint);
    } else {
        const msn_axis_demand *ad[2] = {&s->demand.azimuth, &s->demand.elevation};
        for (int a = 0; a < 2; a++) {
            if (sim->disc.fixed_override[a]) {
                th_d[a] = sim->disc.override_angle[a];
                rate_joint[a] = 0.0;
            } else {
                msn_axis_demand_at(ad[a], sim->disc.step_index[a], t, &th_d[a], &rate_joint[a]);
            }
        }
    }
    const int iq[2] = {PLANT_Y_ALPHA, PLANT_Y_EPSILON}, iu[2] = {PLANT_Y_ALPHA_DOT, PLANT_Y_EPSILON_DOT};
    for (int a = 0; a < 2; a++) {
        srv_inputs *in = &c->in[a];
        in->theta_L = y[iq[a]];
        in->omega_L = y[iu[a]];
        in->theta_d = th_d[a];
        /* the rate demand is inertial (joint rate + aircraft rate about the axis); the
         * disturbance feedforward K_g g takes the aircraft rate back out (docs/servo.md) */
        in->rate_d = rate_joint[a] + c->g_est[a];
        in->g = s->demand.feedforward ? c->g_est[a] : 0.0;
        in->u_ext = sim->disc.u_ext[a];
    }
    msn_flight_demand_at(&sim->plan, &sim->disc.flight, t, xc, &c->flight, c->xc_dot);
    if (m) /* the mission's guidance replaces the flight plan */
        msn_guidance_eval(&s->guidance, &m->gmem, t, xc + MSN_NPLAN,
                          msn_phase_is_tracking(m->phase) ? &c->target : NULL, c->xc_dot + MSN_NPLAN,
                          &c->flight);
    if (s->aircraft.fixed) return;
    const plant_body *b = &s->aircraft.body;
    const scene_aircraft_control *ac = &s->aircraft.control;
    const msn_autopilot ap = {b->mass, b->Ixx, b->Iyy, b->Izz, s->environment.g,
                              ac->attitude_wn, ac->attitude_zeta, ac->translation_wn,
                              ac->translation_zeta, ac->n_max};
    msn_aircraft_state st;
    for (int k = 0; k < 3; k++) {
        st.pos[k] = y[PLANT_Y_X + k];
        st.vel[k] = y[PLANT_Y_VX + k];
        st.pqr[k] = y[PLANT_Y_P + k];
        c->d[k] = s->environment.disturbance[k];
    }
    st.psi = y[PLANT_Y_PSI];
    st.theta = y[PLANT_Y_THETA];
    st.phi = y[PLANT_Y_PHI];
    msn_autopilot_loads(&ap, &st, &c->flight, c->F_c, c->tau_c);
}

void sim_controls_sensors(const struct scn_sim *sim, double t, const double *y,
                          const sim_controls *c, scn_sensors *o)
{
    memset(o, 0, sizeof *o);
    o->t = t;
    o->alpha = y[PLANT_Y_ALPHA];
    o->epsilon = y[PLANT_Y_EPSILON];
    o->alpha_dot = y[PLANT_Y_ALPHA_DOT];
    o->epsilon_dot = y[PLANT_Y_EPSILON_DOT];
    o->alpha_d = c->in[0].theta_d;
    o->epsilon_d = c->in[1].theta_d;
    o->alpha_rate_d = c->in[0].rate_d;
    o->epsilon_rate_d = c->in[1].rate_d;
    o->mode_az = (int)sim->disc.mode[0];
    o->mode_el = (int)sim->disc.mode[1];
    o->g_az = c->g_est[0];
    o->g_el = c->g_est[1];
    for (int k = 0; k < 3; k++) {
        o->pos[k] = y[PLANT_Y_X + k];
        o->vel[k] = y[PLANT_Y_VX + k];
        o->pqr[k] = y[PLANT_Y_P + k];
    }
    o->psi = y[PLANT_Y_PSI];
    o->theta = y[PLANT_Y_THETA];
    o->phi = y[PLANT_Y_PHI];
    double R[9];
    msn_cardan_matrix(o->psi, o->theta, o->phi, R);
    msn_boresight(R, o->alpha, o->epsilon, o->boresight);
    o->alpha_error = o->alpha_d - o->alpha;
    o->epsilon_error = o->epsilon_d - o->epsilon;
    o->pointing_error = sim_holding_direction(sim) ? msn_angle_between(o->boresight, sim->scene.demand.direction)
                                                   : NAN;
    o->phase = -1;
    o->range = o->los_azimuth = o->los_elevation = o->sideslip = NAN;
    for (int k = 0; k < 3; k++) o->target[k] = NAN;
    if (sim->mission) {
        o->phase = (int)sim->mission->phase;
        for (int k = 0; k < 3; k++) o->target[k] = c->target.pos[k];
        o->range = c->los.range;
        o->los_azimuth = c->los.azimuth;
        o->los_elevation = c->los.elevation;
        msn_kin_flow_angles(&c->kin, &o->sideslip, NULL);
        /* the angle between boresight and line of sight, where the scanner follows the target */
        o->pointing_error = msn_phase_is_tracking(sim->mission->phase) ? c->los.off_boresight : NAN;
    }
}
