/* Mission phases (msn_phase) and their pure transition function.
 *
 * SEARCH -> TRACK on a detection (in beam, range and field, not in the dead angle; after a
 * dwell if radar.dwell > 0); TRACK -> PURSUIT after track_time; PURSUIT -> SHOOT when the range
 * falls to radar.shoot_range (the shot, an event); SHOOT -> BREAK_AWAY after shot_time; any of
 * TRACK, PURSUIT, SHOOT, BREAK_AWAY -> ORBIT on a loss (dead angle, field of regard, range, or
 * outside the beam for radar.loss_time); ORBIT -> TRACK on a detection. The table is in
 * docs/mission.md section 3. */
#ifndef SCANSIM_MISSION_MSN_PHASE_H
#define SCANSIM_MISSION_MSN_PHASE_H

#include <stddef.h>

#include "mission/msn_radar.h"

typedef enum msn_phase {
    MSN_PHASE_SEARCH = 0,
    MSN_PHASE_TRACK = 1,
    MSN_PHASE_PURSUIT = 2,
    MSN_PHASE_SHOOT = 3,
    MSN_PHASE_BREAK_AWAY = 4,
    MSN_PHASE_ORBIT = 5,
    MSN_PHASE_COUNT = 6
} msn_phase;

/* The timers the simulation schedules for the mission (one of each at most). */
typedef enum msn_timer {
    MSN_TIMER_DWELL = 0, /* in the beam long enough: the detection counts */
    MSN_TIMER_LOSS = 1,  /* outside the beam too long: the track is lost */
    MSN_TIMER_TRACK = 2, /* tracked long enough: pursue */
    MSN_TIMER_SHOT = 3,  /* the missile is away: break away */
    MSN_TIMER_COUNT = 4
} msn_timer;

typedef enum msn_timer_action {
    MSN_TIMER_KEEP = 0,  /* leave the timer as it is (armed or not) */
    MSN_TIMER_START = 1, /* (re)arm it to fire at t_event + delay */
    MSN_TIMER_CANCEL = 2 /* disarm it (no-op when not armed) */
} msn_timer_action;

typedef struct msn_phase_params {
    double track_time; /* time in TRACK before PURSUIT (s) > 0; default 4 s */
    double shot_time;  /* time in SHOOT (the missile's release, nose held) (s) > 0; default 1 s */
    msn_phase start;   /* the phase a run starts in: SEARCH (default) or ORBIT (circle and scan
                          from the start) */
} msn_phase_params;

/* What happened: a root function crossed zero or a timer fired. */
typedef struct msn_phase_event {
    int is_timer;     /* 0: root MSN_ROOT_* number id crossed; 1: timer MSN_TIMER_* id fired */
    int id;           /* msn_root or msn_timer */
    int direction;    /* roots: +1 it rose through 0 (the condition begins), -1 it fell */
    double range;     /* range at the event (m), for the reason text */
    double elevation; /* line-of-sight elevation at the event (rad), for the reason text */
    int dwell_armed;  /* 1 while a dwell timer runs (a detection already began) */
} msn_phase_event;

typedef struct msn_phase_result {
    msn_phase phase; /* the phase after the event (may be the old one) */
    int changed;     /* 1 when phase differs from the old one */
    int shot;        /* 1 when this event is the shot */
    msn_timer_action timer[MSN_TIMER_COUNT];
    double timer_delay[MSN_TIMER_COUNT]; /* for MSN_TIMER_START: fire after this (s) */
    char reason[128];                    /* why, for events.csv; "" when nothing happened */
} msn_phase_result;

/* Defaults above. p must not be NULL. */
void msn_phase_params_default(msn_phase_params *p);

/* Returns 0, or -1 with "mission.<field>: message" in err (may be NULL). */
int msn_phase_params_check(const msn_phase_params *p, char *err, size_t errlen);

/* The transition on one event. flags are the condition bits (msn_radar_flags) evaluated at the
 * event; for a root event the crossed root's bit is taken from ev->direction instead, since its
 * function is zero there. Pure: the same arguments give the same result. Returns 0, -1 on a
 * bad argument (NULL, unknown phase or id). */
int msn_phase_transition(msn_phase phase, const msn_phase_event *ev, unsigned flags,
                         const msn_radar_params *radar, const msn_phase_params *pp,
                         msn_phase_result *out);

/* The start of a run in SEARCH: a target already detectable at t0 is detected (or its dwell
 * starts) here, since no root crosses. range is for the text. Returns 0, -1 on NULL. */
int msn_phase_start(unsigned flags, double range, const msn_radar_params *radar,
                    const msn_phase_params *pp, msn_phase_result *out);

/* "SEARCH", "TRACK", "PURSUIT", "SHOOT", "BREAK_AWAY", "ORBIT"; "?" for anything else. */
const char *msn_phase_name(msn_phase phase);

/* Parses a phase name (case-insensitive; "BREAK AWAY" and "break-away" accepted). Returns 0,
 * or -1 with "<field>: unknown phase name 'x' (one of ...)" in err (may be NULL). */
int msn_phase_parse(const char *name, const char *field, msn_phase *out, char *err, size_t errlen);

/* 1 for the phases that follow a target (TRACK, PURSUIT, SHOOT, BREAK_AWAY). */
int msn_phase_is_tracking(msn_phase phase);

#endif
