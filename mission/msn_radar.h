/* Radar geometry (msn_radar): the line of sight from the scanner to a target in the scanner
 * frames, the angles and rates that put the boresight on it, and the continuous root functions
 * whose sign changes mark detection and loss events.
 *
 * Geometry (docs/mission.md section 1): d_N = x_T - (x_B + R_NB r_S) from the scanner origin to
 * the target; d = R_NB^T d_N in S (= B's orientation). The boresight in S is
 * Rz(alpha) Ry(epsilon) e_x = (cos a cos e, sin a cos e, -sin e), so the line-of-sight angles are
 * azimuth = atan2(d_y, d_x) and elevation = atan2(-d_z, hypot(d_x, d_y)); their joint rates
 * follow from d' = R_NB^T (v_T - v_B) - omega_B x (d + r_S). */
#ifndef SCANSIM_MISSION_MSN_RADAR_H
#define SCANSIM_MISSION_MSN_RADAR_H

#include <stddef.h>

#include "mission/msn_kin.h"

typedef struct msn_radar_params {
    double beam_half_angle;      /* (rad) > 0, < 90 deg; default 2 deg */
    double range_max;            /* detection range (m) > 0; default 60 km */
    double az_travel, el_travel; /* field of regard = the travel limits (rad), (0, 90) deg;
                                    default 60 deg each */
    double dead_elevation;       /* |line-of-sight elevation| above this is the dead angle above
                                    and below the aircraft (rad), >= el_travel, < 90 deg;
                                    default 60 deg (= the elevation travel) */
    double dwell;                /* time in the beam before a detection counts (s) >= 0; 0 */
    double loss_time;            /* time outside the beam before a loss counts (s) >= 0; 0.5 s
                                    (the scanner overshoots the target when it stops a sweep) */
    double shoot_range;          /* PURSUIT fires when the range falls to this (m), > 0 and
                                    < range_max; default 1500 m */
} msn_radar_params;

/* The line of sight at one instant. */
typedef struct msn_los {
    double d[3];           /* scanner origin -> target, in S (m) */
    double d_dot[3];       /* its rate of change seen from S (m/s) */
    double range;          /* |d| (m) */
    double range_rate;     /* d|d|/dt (m/s), < 0 closing */
    double azimuth;        /* line-of-sight azimuth (rad, (-pi, pi]); 0 straight up or down */
    double elevation;      /* line-of-sight elevation (rad, [-pi/2, pi/2]), > 0 above */
    double azimuth_rate;   /* joint rate alpha' keeping the boresight on the target (rad/s);
                              0 on the vertical, where the azimuth is undefined */
    double elevation_rate; /* joint rate epsilon' keeping it there (rad/s) */
    double boresight[3];   /* the antenna's boresight at the measured alpha, epsilon, in S */
    double off_boresight;  /* angle between boresight and line of sight (rad), [0, pi] */
    double beam_closing;   /* d/dt cos(off_boresight) (1/s): > 0 while the boresight closes on
                              the line of sight; its fall through 0 is the closest approach */
} msn_los;

/* The root functions, in the order the simulation should process simultaneous crossings
 * (losses before detections). Each is > 0 when its condition holds, changes sign exactly on
 * the geometric boundary, and is continuous in the state wherever the range is > 0. */
typedef enum msn_root {
    MSN_ROOT_DEAD_ANGLE = 0, /* > 0 inside the dead angle: sin(|el| - dead_elevation) */
    MSN_ROOT_FIELD = 1,      /* > 0 inside the field of regard: min(cos el sin(az_travel - |az|),
                                sin(el_travel - |el|)) (written without atan2) */
    MSN_ROOT_RANGE = 2,      /* > 0 within detection range: (range_max - range) / range_max */
    MSN_ROOT_BEAM = 3,       /* > 0 inside the beam: cos(off_boresight) - cos(beam_half_angle) */
    MSN_ROOT_SHOOT = 4,      /* > 0 within shooting range: (shoot_range - range) / shoot_range */
    MSN_ROOT_APPROACH = 5,   /* > 0 while the boresight closes on the line of sight
                                (beam_closing); it falls through 0 at the closest approach, where
                                a pass that began and ended inside one integrator step, so that
                                MSN_ROOT_BEAM never changed sign at a step's end, is caught */
    MSN_ROOT_COUNT = 6
} msn_root;

/* Condition bits: bit k set when root function k is > 0. */
enum {
    MSN_IN_DEAD = 1u << MSN_ROOT_DEAD_ANGLE,
    MSN_IN_FIELD = 1u << MSN_ROOT_FIELD,
    MSN_IN_RANGE = 1u << MSN_ROOT_RANGE,
    MSN_IN_BEAM = 1u << MSN_ROOT_BEAM,
    MSN_IN_SHOOT = 1u << MSN_ROOT_SHOOT,
    MSN_CLOSING = 1u << MSN_ROOT_APPROACH
};

/* The defaults above (docs/model.md section 6). p must not be NULL. */
void msn_radar_params_default(msn_radar_params *p);

/* Returns 0, or -1 with "radar.<field>: message" in err (may be NULL). */
int msn_radar_params_check(const msn_radar_params *p, char *err, size_t errlen);

/* The line of sight from the scanner of k to the target point tg (only pos and vel are read).
 * k, tg and out must not be NULL. */
void msn_los_eval(const msn_kin *k, const msn_point *tg, msn_los *out);

/* The MSN_ROOT_COUNT root function values for this line of sight into g. */
void msn_radar_roots(const msn_radar_params *p, const msn_los *los, double g[MSN_ROOT_COUNT]);

/* The condition bits (MSN_IN_*) of this line of sight: root function > 0. */
unsigned msn_radar_flags(const msn_radar_params *p, const msn_los *los);

/* 1 when the flags make a detection: in the beam, in range, in the field, not in the dead
 * angle. */
int msn_radar_detectable(unsigned flags);

#endif
