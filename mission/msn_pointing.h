/* Scanner pointing demand per mission phase (msn_pointing): the azimuth and elevation joint
 * angle demands and their joint rates.
 *
 * SEARCH and ORBIT: a sinusoidal scan per axis, center + amplitude sin(2 pi f t + phase). With
 * `stabilised` (the default) the scan angles are azimuth and elevation in the local-level frame
 * of the aircraft's heading, Rz(psi) (roll and pitch taken out, as a fighter radar's search
 * does), turned into joint angles and exact joint rates through the aircraft's attitude and
 * rotation: a banked ORBIT still sweeps the horizon. In level flight the two coincide.
 * TRACK, PURSUIT, SHOOT, BREAK_AWAY: the line-of-sight angles and rates (msn_los_eval()).
 * At every phase switch (and at t = 0) the demand blends from where it was into the new goal:
 *     d = (1 - b) h + b goal,  d' = (1 - b) h' + b goal' + b' (goal - h),
 * with h(s) = a0 + r0 tau (1 - exp(-s / tau)) carrying the angle a0 and rate r0 of the demand at
 * the switch (tau = |r0| / accel_max: the carried rate decays at accel_max), and b the quintic
 * smooth step 10 u^3 - 15 u^4 + 6 u^5, u = s / T, s = t - t0. So the angle and rate demands are
 * continuous through the switch (bumpless for the servos); T is set at the switch from the distance
 * to cover so that the blend's own rate adds at most rate_max / 2 and its acceleration at most
 * accel_max / 2 (docs/mission.md section 5). The rates are joint rates (alpha', epsilon'); the
 * servo's inertial rate demand adds the aircraft rate about the axis (g_az, g_el), as the
 * simulation does today. */
#ifndef SCANSIM_MISSION_MSN_POINTING_H
#define SCANSIM_MISSION_MSN_POINTING_H

#include <stddef.h>

#include "mission/msn_phase.h"
#include "mission/msn_radar.h"

typedef struct msn_scan_axis {
    double center;    /* (rad) */
    double amplitude; /* (rad) >= 0; |center| + amplitude <= the travel */
    double frequency; /* (Hz) >= 0 */
    double phase;     /* (rad) */
} msn_scan_axis;

typedef struct msn_pointing_params {
    msn_scan_axis scan[2]; /* [0] azimuth, [1] elevation: SEARCH and ORBIT scan; default
                              azimuth +-55 deg at 0.25 Hz, elevation 0 +- 6 deg at 0.07 Hz */
    double travel[2];      /* travel limits (rad); default 60 deg each */
    double rate_max;       /* the servo's maximum velocity (rad/s); default 120 deg/s */
    double accel_max;      /* acceleration budget of a blend (rad/s^2); default 20 */
    double blend_min;      /* shortest blend (s) > 0; default 0.4 */
    int stabilised;        /* 1: the scan is roll and pitch stabilised (default); 0: in S */
} msn_pointing_params;

/* Discrete memory, set only at a phase switch by msn_pointing_enter(). */
typedef struct msn_pointing_memory {
    int tracking;  /* 1: the goal is the line of sight */
    double t0;     /* switch time (s) */
    double a0[2];  /* demand angle at the switch (rad) */
    double r0[2];  /* demand joint rate at the switch (rad/s) */
    double tau[2]; /* decay time of the carried rate per axis (s): |r0| / accel_max, so the
                      carried part decelerates at most at accel_max */
    double T[2];   /* blend time per axis (s) */
} msn_pointing_memory;

/* Defaults above. p must not be NULL. */
void msn_pointing_params_default(msn_pointing_params *p);

/* Returns 0, or -1 with "<scene key>: message" in err (may be NULL; pointing.* for the scans
 * and blends, servo.<axis>.travel and .rate_max for the limits): each scan within the
 * travel and its peak rate within rate_max. */
int msn_pointing_params_check(const msn_pointing_params *p, char *err, size_t errlen);

/* The memory for entering phase at t, from the demand (angle[2], rate[2]) in force just before
 * the switch (at t = 0: the measured angles and zero rates), the aircraft state k (read by a
 * stabilised scan; may be NULL otherwise) and, for the tracking phases, the line of sight at t
 * (los may be NULL otherwise). mem holds the memory of the phase being left (zero it before
 * the first call); between two tracking phases it is kept as it is (the goal does not change). */
void msn_pointing_enter(const msn_pointing_params *p, msn_phase phase, double t,
                        const double angle[2], const double rate[2], const msn_kin *k,
                        const msn_los *los, msn_pointing_memory *mem);

/* The demand at t: joint angles into angle[2] and joint rates into rate[2]. k is the aircraft
 * state at t (read by a stabilised scan; NULL gives the scan in S), los the line of sight at t
 * (read only in the tracking phases; may be NULL otherwise). Continuous in t and the state
 * inside a phase and through a switch. */
void msn_pointing_eval(const msn_pointing_params *p, const msn_pointing_memory *mem, double t,
                       const msn_kin *k, const msn_los *los, double angle[2], double rate[2]);

/* The joint angles and joint rates that point the boresight along the local-level direction
 * (azimuth az from the heading, elevation el above the horizon) and its rates, for the aircraft
 * state k. k, angle and rate must not be NULL. */
void msn_pointing_level_to_joint(const msn_kin *k, double az, double el, double az_dot,
                                 double el_dot, double angle[2], double rate[2]);

#endif
