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

typedef struct sim_controls {
    srv_inputs in[2];         /* per axis: theta_L, omega_L, demands, g, u_ext */
    double g_est[2];          /* aircraft inertial rate about each servo axis (rad/s) */
    msn_flight_demand flight; /* what the autopilot follows */
    double plan_dot[MSN_NPLAN];
    double F_c[3], tau_c[3];  /* aircraft control force in N (N) and torque in B (N m) */
    double d[3];              /* disturbance force in N (N) */
} sim_controls;

/* Evaluate the shared controls at t. phys[PLANT_NY], plan[MSN_NPLAN]. */
void sim_controls_eval(const struct scn_sim *sim, double t, const double *phys, const double *plan,
                       sim_controls *out);

/* The parts of the sensors that come from the physical state and the controls (everything but
 * the servo's own measurements: currents, commands, tachometers, torques). */
void sim_controls_sensors(const struct scn_sim *sim, double t, const double *phys,
                          const sim_controls *c, scn_sensors *o);

/* Nonzero while the boresight is held on a fixed inertial direction. */
int sim_holding_direction(const struct scn_sim *sim);

#endif
