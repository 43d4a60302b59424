/* The aircraft's controls (msn_ prefix): what makes the free rigid body fly the guidance's
 * msn_flight_demand. docs/model.md, "Aircraft controls".
 *  - attitude [GY_15..GY_17]: a PD on each Cardan angle eta = (phi, theta, psi) with the
 *    demand's rate and acceleration fed forward, Q_i = I_i (eta_d'' + wn^2 e + 2 zeta wn e'),
 *    heading error wrapped to +-pi, mapped to a body torque tau_c = W^T Q where eta' = W omega;
 *  - translation [SF_17, GY_18]: F_c = m (a_d + K_px (x_d - x) + K_dx (v_d - v)) - m g z_N
 *    (the last term holds the weight, like lift), its magnitude limited to n_max m g. */
#ifndef SCANSIM_MISSION_MSN_AUTOPILOT_H
#define SCANSIM_MISSION_MSN_AUTOPILOT_H

#include "mission/msn_flight_demand.h"

typedef struct msn_autopilot {
    double mass;                  /* kg */
    double Ixx, Iyy, Izz;         /* principal-axis inertias used for the gains (kg m^2) */
    double g;                     /* m/s^2 */
    double att_wn, att_zeta;      /* attitude loop (rad/s, 1) */
    double pos_wn, pos_zeta;      /* translation loop (rad/s, 1) */
    double n_max;                 /* force limit (g) */
} msn_autopilot;

/* The aircraft's state as the autopilot reads it. */
typedef struct msn_aircraft_state {
    double pos[3], vel[3];        /* CG in N (m, m/s) */
    double psi, theta, phi;       /* Cardan angles (rad) */
    double pqr[3];                /* body rates (rad/s) */
} msn_aircraft_state;

/* Control force F_c in N (N) and torque tau_c in B (N m) that follow d from state s. */
void msn_autopilot_loads(const msn_autopilot *ap, const msn_aircraft_state *s,
                         const msn_flight_demand *d, double F_c[3], double tau_c[3]);

/* a wrapped to [-pi, pi). */
double msn_wrap_pi(double a);

#endif
