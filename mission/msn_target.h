/* Target tracks (msn_target): a point that moves on a sequence of flight segments, continuous in
 * position and velocity at every join, with position, velocity and acceleration at any time.
 *
 * Fill an msn_target_params (msn_target_params_default() gives a fixed point at the origin),
 * then msn_target_init() checks it (errors name the field: "target.segments[2].load_factor:
 * ...") and compiles it into an msn_target; msn_target_eval() is then a pure function of t.
 * Before the first segment and after the last the target flies straight at its velocity.
 * Horizontal segments (turn, weave, evasive) keep the vertical velocity (a climbing turn is a
 * helix); STRAIGHT keeps the whole velocity vector.
 *
 * Limits by class (what such a target can fly; load factor n = |a - g| / g0, 1 in level flight):
 *   GROUND   speed <= 40 m/s (a fast road vehicle), no vertical velocity, lateral acceleration
 *            <= 0.8 g (tyre grip), i.e. n <= 1.28;
 *   AIRCRAFT speed <= 750 m/s (Mach 2.5 at altitude), n <= 9 (a fighter's structural limit);
 *   MISSILE  speed <= 1500 m/s (Mach 4.5), n <= 40 (an agile air-to-air missile).
 * Waypoint paths are sampled (200 points per leg) against the same limits and, for aircraft and
 * missiles, against slowing below half the entry speed (how a spline "turns" too tight a
 * corner). */
#ifndef SCANSIM_MISSION_MSN_TARGET_H
#define SCANSIM_MISSION_MSN_TARGET_H

#include <stddef.h>

#include "mission/msn_kin.h"

#define MSN_TARGET_MAX_SEGMENTS 16
#define MSN_TARGET_MAX_WAYPOINTS 16

typedef enum msn_target_class {
    MSN_TARGET_GROUND = 0,
    MSN_TARGET_AIRCRAFT = 1,
    MSN_TARGET_MISSILE = 2
} msn_target_class;

typedef enum msn_segment_kind {
    MSN_SEG_STRAIGHT = 0,  /* constant velocity for duration */
    MSN_SEG_TURN = 1,      /* constant horizontal turn rate for duration */
    MSN_SEG_WEAVE = 2,     /* heading chi0 + A sin(2 pi s / period), constant speed, duration */
    MSN_SEG_WAYPOINTS = 3, /* C2 cubic spline through the waypoints at a mean speed */
    MSN_SEG_EVASIVE = 4    /* a sharp break turn at load_factor through heading_change */
} msn_segment_kind;

typedef struct msn_segment {
    msn_segment_kind kind;
    double start_time;      /* (s) < 0: right after the previous segment (the default); >= 0: the
                               target flies straight from the previous end until start_time (an
                               evasive "at a given time") */
    double duration;        /* (s) > 0 for STRAIGHT, TURN, WEAVE; derived for the others */
    double turn_rate;       /* TURN (rad/s): > 0 turns right (clockwise seen from above) */
    double load_factor;     /* EVASIVE (g, > 1): the break turn's load factor */
    double heading_change;  /* EVASIVE (rad): signed, > 0 to the right, 0 < |.| <= 2 pi */
    double weave_amplitude; /* WEAVE (rad): heading amplitude, 0 < A <= pi/2 */
    double weave_period;    /* WEAVE (s) > 0 */
    int n_waypoints;        /* WAYPOINTS: 2 .. MSN_TARGET_MAX_WAYPOINTS points after the entry */
    double waypoints[MSN_TARGET_MAX_WAYPOINTS][3]; /* WAYPOINTS: positions in N (m) */
    double speed; /* WAYPOINTS (m/s): mean speed along the path; 0 = the entry speed */
} msn_segment;

typedef struct msn_target_params {
    msn_target_class cls;
    double pos0[3]; /* position at t = 0 in N (m) */
    double vel0[3]; /* velocity at t = 0 in N (m/s) */
    int n_segments; /* 0 .. MSN_TARGET_MAX_SEGMENTS */
    msn_segment segments[MSN_TARGET_MAX_SEGMENTS];
} msn_target_params;

/* One compiled piece of the track (a segment, or the straight gap before a timed one). */
typedef struct msn_target_piece {
    msn_segment_kind kind;
    int segment;           /* index in params.segments, -1 for a gap */
    double t0, t1;         /* start and end time (s) */
    double p0[3], v0[3];   /* entry position and velocity */
    double omega;          /* TURN, EVASIVE: turn rate (rad/s) */
    double chi0, vh, A, w; /* WEAVE: entry heading, horizontal speed, amplitude, 2 pi / period */
    double bessel[24];     /* WEAVE: J_k(A), k = 0..23 */
    int n_knots;           /* WAYPOINTS: entry + waypoints */
    double knot_t[MSN_TARGET_MAX_WAYPOINTS + 1];
    double knot_p[MSN_TARGET_MAX_WAYPOINTS + 1][3];
    double knot_m[MSN_TARGET_MAX_WAYPOINTS + 1][3]; /* velocity at each knot */
} msn_target_piece;

/* A compiled track: read-only after msn_target_init(). */
typedef struct msn_target {
    msn_target_class cls;
    int n_pieces;
    double p_start[3], v_start[3]; /* at t = 0 */
    msn_target_piece pieces[2 * MSN_TARGET_MAX_SEGMENTS];
} msn_target;

/* A fixed ground point at the origin, no segments. p must not be NULL. */
void msn_target_params_default(msn_target_params *p);

/* Checks p and compiles it into tg. Returns 0, or -1 with "target.<field>: message" in err
 * (err may be NULL). tg and p must not be NULL. */
int msn_target_init(msn_target *tg, const msn_target_params *p, char *err, size_t errlen);

/* Position, velocity and acceleration of the target at t (s), any t (before 0 the initial
 * velocity is extrapolated). The acceleration is one-sided (the later piece) at a join. */
void msn_target_eval(const msn_target *tg, double t, msn_point *out);

/* Number of joins (piece starts after t = 0), where the acceleration may jump; the simulation
 * may stop there. */
int msn_target_n_joins(const msn_target *tg);

/* Time (s) of join i (0 <= i < msn_target_n_joins()), in increasing order. */
double msn_target_join_time(const msn_target *tg, int i);

/* Load factor n = |a - g| / g0 of an acceleration in N (g along +Z_N). a must not be NULL. */
double msn_load_factor(const double a[3]);

/* Parses a target class name ("ground", "aircraft", "missile", case-insensitive). Returns 0,
 * or -1 with "<field>: unknown target class 'x' (one of ...)" in err (may be NULL). */
int msn_target_class_parse(const char *name, const char *field, msn_target_class *out, char *err,
                           size_t errlen);

/* Parses a segment kind name ("straight", "turn", "weave", "waypoints", "evasive"). Returns 0,
 * or -1 with "<field>: unknown segment kind 'x' (one of ...)" in err (may be NULL). */
int msn_segment_kind_parse(const char *name, const char *field, msn_segment_kind *out, char *err,
                           size_t errlen);

/* The class's speed limit (m/s) and load factor limit (g). */
double msn_target_speed_limit(msn_target_class cls);
double msn_target_load_limit(msn_target_class cls);

#endif
