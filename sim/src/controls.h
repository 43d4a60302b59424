/* The controls both engines share: from the time, the physical state (plant.h's flat layout:
 * position, Cardan angles, joint angles, velocity, body rates, joint rates) and the flight
 * plan's states, the inputs of both servo axes (demands, disturbance estimates, user
 * commands) and the aircraft's control loads. Nothing here knows which engine runs.
 * Internal to sim/. */
#ifndef SCANSIM_SIM_CONTROLS_H
#define SCANSIM_SIM_CONTROLS_H

#include "mission/msn_flight.h"
#include "plant_simbody/plant.h"
#include "sim_internal.h"

/* The states the controls integrate (the engine carries them): the flight plan's, then the
 * mission guidance's when a mission runs. And the root functions they add. */
enum { SIM_MAX_CSTATES = MSN_NPLAN + MSN_GS_COUNT, SIM_MAX_CROOTS = MSN_ROOT_COUNT };

typedef struct sim_controls {
    srv_inputs in[2];         /* per axis: theta_L, omega_L, demands, g, u_ext */
    double g_est[2];          /* aircraft inertial rate about each servo axis (rad/s) */
    msn_flight_demand flight; /* what the autopilot follows */
    double xc_dot[SIM_MAX_CSTATES]; /* derivatives of the controls' states */
    /* the mission (when one runs) */
    msn_point target;         /* the target at t */
    msn_los los;              /* the line of sight at t */
    msn_kin kin;              /* the aircraft and scanner as the mission reads them */
    double F_c[3], tau_c[3];  /* aircraft control force in N (N) and torque in B (N m) */
    double d[3];              /* disturbance force in N (N) */
} sim_controls;

/* Number of the controls' states and root functions for sim's scene. */
int sim_controls_nstates(const struct scn_sim *sim);
int sim_controls_nroots(const struct scn_sim *sim);

/* servo.start: trimmed for one axis (0 azimuth, 1 elevation), the same on both engines: its
 * states x[SRV_NSTATE] holding the static load tau_static at the inputs in
 * (srv_axis_trim_state). Returns SCN_OK, or SCN_ERR_PARAMETER naming servo.start and the limit
 * when the axis cannot hold the load within it. */
int sim_controls_trim_axis(const struct scn_sim *sim, int axis, double tau_static,
                           const srv_inputs *in, double *x, scn_error *err);

/* The controls' initial states xc from the initial physical state phys[PLANT_NY]. */
void sim_controls_initial(const struct scn_sim *sim, const double *phys, double *xc);

/* Evaluate the shared controls at t. phys[PLANT_NY], xc[sim_controls_nstates]. */
void sim_controls_eval(const struct scn_sim *sim, double t, const double *phys, const double *xc,
                       sim_controls *out);

/* The controls' root functions at the evaluation c into g[sim_controls_nroots]. */
void sim_controls_roots(const struct scn_sim *sim, const sim_controls *c, double *g);

/* The crossings each of those root functions is wanted for, as the solvers take them:
 * dir[sim_controls_nroots], -1 only falling, 0 both. */
void sim_controls_root_directions(const struct scn_sim *sim, int *dir);

/* The parts of the sensors that come from the physical state and the controls (everything but
 * the servo's own measurements: currents, commands, tachometers, torques). */
void sim_controls_sensors(const struct scn_sim *sim, double t, const double *phys,
                          const sim_controls *c, scn_sensors *o);

/* Nonzero while the boresight is held on a fixed inertial direction. */
int sim_holding_direction(const struct scn_sim *sim);

#endif
