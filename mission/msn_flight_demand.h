/* What the aircraft's autopilot is asked to follow: the output of every guidance law (a flight
 * plan, the pursuit phases) and the input of the aircraft controls (msn_autopilot.h).
 * Angles are Cardan angles eta = (phi, theta, psi) (bank, elevation, heading); positions in N
 * (north, east, down). Every member must be continuous in time inside one guidance phase, so
 * the integrator needs no restart. */
#ifndef SCANSIM_MISSION_FLIGHT_DEMAND_H
#define SCANSIM_MISSION_FLIGHT_DEMAND_H

typedef struct msn_flight_demand {
    double x_d[3], v_d[3], a_d[3];   /* position (m), velocity (m/s), acceleration (m/s^2) in N */
    double eta_d[3];                 /* attitude demand (phi, theta, psi) (rad) */
    double eta_d_dot[3];             /* its rate (rad/s) */
    double eta_d_ddot[3];            /* its acceleration (rad/s^2), fed forward */
} msn_flight_demand;

#endif
