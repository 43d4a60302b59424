/* Aircraft guidance per mission phase (msn_guidance): a virtual aircraft, integrated with the
 * system, whose smooth trajectory is the demand the autopilot follows (msn_flight_demand).
 *
 * The virtual aircraft flies coordinated, with the nose on the velocity (zero sideslip and
 * angle of attack in the demand: psi_d = chi, theta_d = gamma). Its MSN_GS_COUNT states are
 * position, speed V, heading chi, flight-path angle gamma, bank phi, and the rates of V, gamma
 * and phi. Speed, flight-path angle and bank each follow a bounded second-order law
 *     x'' = (r_max tanh(k (c - x) / r_max) - x') / tau,  k = 1 / (4 tau),
 * so |x'| <= r_max always (x' relaxes towards a value inside +-r_max) and, with the command c
 * clamped to |c| <= x_max - r_max tau, |x| <= x_max (beyond that point x' decays at least as
 * fast as exp(-t / tau), so it travels at most r_max tau further). The heading turns with the
 * bank: chi' = g tan(phi) / V. The phase only changes the command c (a function of the state,
 * the target and t), never a state: a phase switch is bumpless in position, velocity,
 * acceleration, attitude and attitude rate (only the attitude acceleration steps).
 * Load factor bound: docs/mission.md section 4; msn_guidance_params_check() rejects limits
 * whose worst case exceeds n_max. */
#ifndef SCANSIM_MISSION_MSN_GUIDANCE_H
#define SCANSIM_MISSION_MSN_GUIDANCE_H

#include <stddef.h>

#include "mission/msn_flight_demand.h"
#include "mission/msn_kin.h"
#include "mission/msn_phase.h"

/* Indices of the guidance states (the simulation integrates them). */
enum {
    MSN_GS_N = 0,     /* demand position north (m) */
    MSN_GS_E = 1,     /* east (m) */
    MSN_GS_D = 2,     /* down (m) */
    MSN_GS_V = 3,     /* speed (m/s) */
    MSN_GS_V_DOT = 4, /* its rate (m/s^2) */
    MSN_GS_CHI = 5,   /* heading of the velocity (rad, not wrapped) */
    MSN_GS_GAMMA = 6, /* flight-path angle, > 0 climbing (rad) */
    MSN_GS_GAMMA_DOT = 7,
    MSN_GS_PHI = 8, /* bank (rad), > 0 right wing down */
    MSN_GS_PHI_DOT = 9,
    MSN_GS_COUNT = 10
};

typedef struct msn_guidance_params {
    double speed_cruise;   /* SEARCH, TRACK, ORBIT (m/s); default 250 */
    double speed_pursuit;  /* PURSUIT, SHOOT (m/s); default 320 */
    double speed_break;    /* BREAK_AWAY (m/s); default 300 */
    double speed_min;      /* lowest speed the law accepts (m/s) > 0; default 80 */
    double accel_max;      /* |V'| bound (m/s^2); default 8 */
    double speed_tau;      /* speed lag (s); default 1 */
    double bank_max;       /* |phi| bound (rad); default 70 deg */
    double roll_rate_max;  /* |phi'| bound (rad/s); default 30 deg/s */
    double roll_tau;       /* roll-rate lag (s); default 0.25 */
    double gamma_max;      /* |gamma| bound (rad), < 80 deg; default 20 deg */
    double gamma_rate_max; /* |gamma'| bound (rad/s); default 4 deg/s */
    double gamma_tau;      /* flight-path rate lag (s); default 0.5 */
    double heading_gain;   /* small-error heading rate per heading error (1/s); default 0.15 */
    double altitude_gain;  /* small-error climb rate per altitude error (1/s); default 0.1 */
    double altitude_min;   /* PURSUIT never aims below this altitude (m, up); default 300 */
    double orbit_radius;   /* ORBIT circle radius at cruise speed (m); default 6000 */
    int orbit_right;       /* 1: ORBIT circles to the right (clockwise from above); default 1 */
    double break_offset;   /* BREAK_AWAY keeps the target this far off the nose (rad), below
                              the azimuth travel; default 50 deg */
    double n_max;          /* load factor bound (g), <= 9; default 9 */
} msn_guidance_params;

/* Discrete memory, set only at a phase switch by msn_guidance_enter(). */
typedef struct msn_guidance_memory {
    msn_phase phase;
    double t_enter; /* (s) */
    double h_ref;   /* altitude held (m, up) in SEARCH, TRACK, BREAK_AWAY, ORBIT */
    int side;       /* BREAK_AWAY: +1 keeps the target on the right, -1 on the left */
} msn_guidance_memory;

/* Defaults above. p must not be NULL. */
void msn_guidance_params_default(msn_guidance_params *p);

/* Returns 0, or -1 with "guidance.<field>: message" in err (may be NULL); checks the
 * worst-case load factor of the limits against n_max. */
int msn_guidance_params_check(const msn_guidance_params *p, char *err, size_t errlen);

/* Worst-case load factor (g) the limits of p allow (docs/mission.md section 4). */
double msn_guidance_load_bound(const msn_guidance_params *p);

/* Initial guidance states from the aircraft's initial state (pos, vel in N, bank phi): the
 * virtual aircraft starts where the aircraft is, with its velocity (the speed at least
 * speed_min), rates zero. k and gs must not be NULL. */
void msn_guidance_init(const msn_guidance_params *p, const msn_kin *k, double gs[MSN_GS_COUNT]);

/* The memory for entering phase at t from the guidance states gs and the target point (tg may
 * be NULL in SEARCH and ORBIT). Call at t = 0 and after every phase change. */
void msn_guidance_enter(const msn_guidance_params *p, msn_phase phase, double t,
                        const double gs[MSN_GS_COUNT], const msn_point *tg,
                        msn_guidance_memory *mem);

/* The guidance at t: the state derivatives into gs_dot (may be NULL) and the flight demand into
 * fd (may be NULL). tg is the target point at t (may be NULL in SEARCH and ORBIT). A smooth
 * function of (t, gs, target) inside a phase; allocation-free. */
void msn_guidance_eval(const msn_guidance_params *p, const msn_guidance_memory *mem, double t,
                       const double gs[MSN_GS_COUNT], const msn_point *tg,
                       double gs_dot[MSN_GS_COUNT], msn_flight_demand *fd);

#endif
