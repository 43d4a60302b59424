/* The mission inside the simulation (mission_run.c). Internal to sim/. */
#ifndef SCANSIM_SIM_MISSION_RUN_H
#define SCANSIM_SIM_MISSION_RUN_H

#include "sim_internal.h"

/* Make sim->mission when the scene runs the mission (else leave it NULL). Returns 0 or < 0. */
int sim_mission_create(scn_sim *sim, scn_error *err);

/* Start in SEARCH at the present state (after the engine is created or reset); a target
 * already detectable is detected now. Returns 0 or < 0 (a callback stopped the run). */
int sim_mission_start(scn_sim *sim);

/* The next armed phase timer (HUGE_VAL if none). */
double sim_mission_next_timer(const scn_sim *sim);

/* Fire the timers due at t; the roots of the radar that crossed (roots[MSN_ROOT_COUNT], +-1).
 * Each returns 0 or < 0 (a callback stopped the run). */
int sim_mission_timers(scn_sim *sim, double t);
int sim_mission_roots(scn_sim *sim, const int *roots);

#endif
