/* The scene's flight plan as a guidance law (msn_ prefix): straight flight, or a coordinated
 * level turn with half-cosine bank ramps in and out. Pure functions of the plan, its discrete
 * state and its three continuous states (planned north, east position and track heading),
 * which the simulation integrates with the rest of the state so the demands stay smooth.
 *
 * A coordinated level turn at bank phi has track rate g tan(phi) / V and centripetal
 * acceleration g tan(phi), so its load factor is 1 / cos(phi); the bank ramps between 0 and
 * phi_f = acos(1/n) as phi_f (1 - cos(pi tau / T)) / 2 with T = pi phi_f / (2 roll_rate_max),
 * so the peak roll rate is roll_rate_max and the rate is continuous (fed forward). */
#ifndef SCANSIM_MISSION_MSN_FLIGHT_H
#define SCANSIM_MISSION_MSN_FLIGHT_H

#include "mission/msn_flight_demand.h"

/* The plan, fixed when the simulation starts. */
typedef struct msn_flight_plan {
    int turn;               /* 0 straight, 1 a level turn */
    double turn_start;      /* s */
    double turn_end;        /* s; 0 = never */
    double turn_sign;       /* +1 right, -1 left */
    double bank_final;      /* acos(1 / load factor) (rad) */
    double roll_rate_max;   /* rad/s; 0 = a bank step */
    double speed;           /* horizontal speed V (m/s) */
    double climb;           /* vertical speed (m/s, down positive) */
    double z0;              /* initial down position (m) */
    double g;               /* m/s^2 */
} msn_flight_plan;

/* The plan's discrete state: changes only at its events. */
typedef struct msn_flight_phase {
    int turning;            /* 0 before the turn, 1 in it, 2 rolled out after it */
    int bank_ramp_done;     /* the bank demand reached its final value */
    double ramp_start;      /* s: when the present ramp started */
} msn_flight_phase;

/* Continuous states of the plan. */
enum { MSN_PLAN_N = 0, MSN_PLAN_E = 1, MSN_PLAN_HEADING = 2, MSN_NPLAN = 3 };

/* Make the plan from the initial position and velocity in N (m, m/s), the initial heading
 * (used when hovering), the turn settings and g; fills plan and the plan's initial states
 * x0[MSN_NPLAN]. load_factor < 1 is treated as straight flight. */
void msn_flight_plan_make(msn_flight_plan *plan, double x0[MSN_NPLAN], const double pos[3],
                          const double vel[3], double psi0, int turn, double turn_start,
                          double turn_end, int turn_right, double load_factor,
                          double roll_rate_max, double g);

/* Duration of one bank ramp (s); 0 for a bank step. */
double msn_flight_ramp_time(const msn_flight_plan *plan);

/* The next time the plan changes its discrete state after t (HUGE_VAL if none). */
double msn_flight_next_event(const msn_flight_plan *plan, const msn_flight_phase *ph);

/* What changes at the event at t (call when msn_flight_next_event(...) <= t): 1 the turn
 * starts, 2 the roll-out starts, 3 a bank ramp ended; 0 nothing. */
int msn_flight_apply_event(const msn_flight_plan *plan, msn_flight_phase *ph, double t);

/* The flight demand at t from the plan states x[MSN_NPLAN], and the states' derivatives. */
void msn_flight_demand_at(const msn_flight_plan *plan, const msn_flight_phase *ph, double t,
                          const double x[MSN_NPLAN], msn_flight_demand *out,
                          double xdot[MSN_NPLAN]);

/* Bank demand at t (rad) with its rate and acceleration. */
void msn_flight_bank(const msn_flight_plan *plan, const msn_flight_phase *ph, double t,
                     double *phi, double *phi_dot, double *phi_ddot);

#endif
