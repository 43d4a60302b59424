/* The simulation object, shared by every engine. Internal to sim/.
 *
 * The simulation owns the discrete state (servo modes, which demand step is active, the flight
 * plan's phase, overrides and user-controller commands), the event schedule, the observers and
 * the results writer; the engine (engine.h) owns the continuous state and its integrator. The
 * controls both engines share (demands, aircraft controls) are controls.h. */
#ifndef SCANSIM_SIM_INTERNAL_H
#define SCANSIM_SIM_INTERNAL_H

#include <signal.h>

#include "engine.h"
#include "mission/msn_flight.h"
#include "mission/msn_guidance.h"
#include "mission/msn_phase.h"
#include "mission/msn_pointing.h"
#include "mission/msn_radar.h"
#include "mission/msn_target.h"
#include "scene/scene.h"
#include "servo/srv_axis.h"

/* A user controller of one axis. */
typedef struct sim_controller {
    scn_controller_fn fn;
    void *user_data;
    double period;      /* s */
    double next_t;      /* next sample time (s) */
    double u_held;      /* command held since the last sample (V) */
} sim_controller;

/* The discrete part of the model: what the right-hand side needs besides t and y. */
typedef struct sim_discrete {
    srv_mode mode[2];         /* per axis */
    int step_index[2];        /* number of steps of the axis demand already taken */
    msn_flight_phase flight;  /* the flight plan's phase */
    double u_ext[2];          /* held user-controller commands (V) */
    int fixed_override[2];    /* scn_sim_set_demand: the axis holds override_angle */
    double override_angle[2];
} sim_discrete;

/* The mission's discrete state and bookkeeping (demand.mode: mission; docs/mission.md). */
typedef struct sim_mission {
    int active;
    msn_target target;
    msn_radar_params radar;
    msn_pointing_params pointing;
    msn_phase phase;
    msn_guidance_memory gmem;
    msn_pointing_memory pmem;
    int timer_armed[MSN_TIMER_COUNT];
    double timer_due[MSN_TIMER_COUNT];
} sim_mission;

struct scn_results;

struct scn_sim {
    scn_scene scene;
    msn_flight_plan plan;
    double plan0[MSN_NPLAN];  /* the plan's initial states */
    sim_discrete disc;
    sim_mission *mission;     /* NULL unless the scene runs the mission */
    sim_controller ctrl[2];
    scn_observer_fn observer;
    void *observer_data;
    scn_event_fn on_event;
    void *event_data;
    struct scn_results *results;
    const sim_engine_ops *ops;
    void *engine;
    int failed;               /* a solver failure: the object only answers queries now */
    int in_callback;          /* > 0 while a user callback runs: calls that change the
                                 simulation are refused (SCN_ERR_STATE) */
    volatile sig_atomic_t stop_requested; /* scn_sim_request_stop: set from a signal handler */
    double t;
    int need_restart;
    int mission_pending;      /* the mission starts at the next run_until */
    long output_index;
    double next_output;
    scn_stats stats;
    double energy0;           /* initial mechanical + servo stored energy */
    char message[512];
    char refusal[256];        /* why the last call without an error record was refused
                                 (scn_sim_last_refusal); "" if none */
};

/* Report an event to the results and the event listener (sim.c). Returns 0, SCN_ERR_IO or
 * SCN_ERR_CALLBACK with the message set. */
int sim_emit_event(scn_sim *sim, double t, const char *kind, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
