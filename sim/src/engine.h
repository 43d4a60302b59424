/* The engine seam: what the simulation object (sim.c) needs of an engine. An engine owns the
 * continuous state and its integrator; the simulation owns everything discrete (the event
 * schedule, the servo modes, the demands, user controllers, observers) and the controls that
 * both engines share (controls.h). docs/architecture.md draws the data path.
 *
 * Calling sequence: create, then any number of { restart after a discrete change; step with
 * root finding towards a stop time; sample inside the step just taken }, then destroy.
 * Internal to sim/. */
#ifndef SCANSIM_SIM_ENGINE_H
#define SCANSIM_SIM_ENGINE_H

#include "scansim/scansim.h"
#include "servo/srv_axis.h"

struct scn_sim;

/* Root functions every engine reports, in this order, followed by those of the shared
 * controls (controls.h: the mission's radar roots), at most SIM_MAX_ROOTS in all. */
enum { SIM_ROOT_MODE_AZ = 0, SIM_ROOT_MODE_EL = 1, SIM_NROOTS = 2, SIM_MAX_ROOTS = SIM_NROOTS + 8 };

/* Results of one engine step. */
enum { SIM_STEP_OK = 0, SIM_STEP_ROOT = 1 };

typedef struct sim_engine_ops {
    const char *name;       /* as the scene's `engine:` names it */
    const char *integrator; /* for summary.json, e.g. "CVODE BDF, dense" */
    /* Build the engine for sim->scene and set its state to the scene's initial state at
     * t = 0 (servos at rest holding the static loads). Returns 0 or < 0 with err filled. */
    int (*create)(struct scn_sim *sim, void **self, scn_error *err);
    void (*destroy)(void *self);
    /* Back to the scene's initial state at t = 0 (the discrete state is the caller's). */
    int (*reset)(void *self, scn_error *err);
    /* Restart the integrator from the present state at time t after a discrete change. */
    int (*restart)(void *self, double t);
    /* One step towards t_stop (never beyond it). *t_reached is where the step ended; on
     * SIM_STEP_ROOT, roots[SIM_MAX_ROOTS] says which root functions crossed (+1 rising, -1
     * falling, 0 none). Returns SIM_STEP_OK, SIM_STEP_ROOT, or < 0 (message in sim). */
    int (*step)(void *self, double t_stop, double *t_reached, int roots[SIM_MAX_ROOTS]);
    /* The physical state now (phys[PLANT_NY], plant.h's flat layout) and the controls' states
     * (xc[sim_controls_nstates]). */
    void (*physical)(void *self, double *phys, double *xc);
    /* The sensors at t: inside the step just taken (dense output), or at the present time. */
    int (*sample)(void *self, double t, scn_sensors *out);
    /* Move the state back to t inside the step just taken (an observer stopped there). */
    int (*rewind)(void *self, double t);
    int (*energy)(void *self, scn_energy *out);
    /* Add the integrator's counters since the last call to *acc. */
    void (*harvest)(void *self, scn_stats *acc);
    /* The mode the axis' switch logic wants at the present state (srv_axis_wanted_mode). */
    srv_mode (*wanted_mode)(void *self, int axis);
    /* Switch the axis to want without a jump in its command (srv_axis_switch); 1 if it
     * switched, 0 if it was already there. */
    int (*switch_mode)(void *self, int axis, srv_mode want);
    /* A user controller takes (on) or leaves (off) the axis: reset what must start at 0. */
    void (*set_external)(void *self, int axis, int on);
    /* The state vector: size, copy out, replace (then restart). */
    int (*state_size)(void *self);
    void (*get_state)(void *self, double *y);
    int (*set_state)(void *self, const double *y);
} sim_engine_ops;

/* The engines this build has. */
extern const sim_engine_ops sim_engine_simbody;
/* The Simbody engine's integrator with solver.method: esdirk (its .integrator is CVODE's). */
#define SIM_SIMBODY_ESDIRK_NAME "ARKODE ESDIRK547L2SA, dense"
extern const sim_engine_ops sim_engine_bondgraph; /* engine_bondgraph.c */

#endif
