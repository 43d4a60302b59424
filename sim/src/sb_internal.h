/* The Simbody engine's private parts, shared by its files (engine_simbody.c: the engine and
 * its CVODE set-up; sb_jacobian.c: the structured Newton Jacobian; the timed linear solver on
 * the coupled block is numerics/num_lu.h's). Internal to sim/.
 *
 * The CVODE state y (e->ny doubles) is
 *   [0, PLANT_NY)                   the plant (plant_simbody/plant.h layout)
 *   [SB_Y_AZ, SB_Y_AZ + SRV_NSTATE) the azimuth servo axis (servo/srv_axis.h layout)
 *   [SB_Y_EL, SB_Y_EL + SRV_NSTATE) the elevation servo axis
 *   [SB_Y_C, e->y_e)                the controls' states (controls.h): the flight plan's
 *                                   (north, east, heading), then the mission guidance's
 *   [e->y_e, e->ny)                 energy integrals (electrical input, control work, drag
 *                                   work, disturbance work, servo dissipation, work of the
 *                                   servo torques on the bodies)
 * (With the full dense LU the order mattered: energy integrals last, 2089 steps of
 * maneuver-hold; before the plan's states, 2201, the pivoting in another order. The block LU
 * (numerics/num_lu.h) splits the energy columns, exactly unit vectors, off before factorising,
 * so their place no longer enters the pivoting; the order of the coupled states still does.) */
#ifndef SCANSIM_SIM_SB_INTERNAL_H
#define SCANSIM_SIM_SB_INTERNAL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "controls.h"

enum {
    SB_Y_AZ = PLANT_NY,
    SB_Y_EL = PLANT_NY + SRV_NSTATE,
    SB_Y_C = PLANT_NY + 2 * SRV_NSTATE,
    SB_E_ELECTRICAL = 0, SB_E_CONTROL = 1, SB_E_DRAG = 2, SB_E_DISTURBANCE = 3,
    SB_E_DISSIPATED = 4, SB_E_LOAD = 5, SB_NE = 6,
    SB_MAX_NY = SB_Y_C + SIM_MAX_CSTATES + SB_NE /* the largest e->ny */
};

/* Wall time (s) spent in the parts of the engine, and how often the plant was evaluated. */
typedef struct sb_profile {
    long plant_evals;   /* plant_deriv and plant_joint_torque_response calls */
    double plant;       /* in those calls */
    double controls;    /* in the shared controls and both servo axes (sb_eval_controls) */
    double linear;      /* in the linear solver's factorisations and solves */
    double jacobian;    /* in the Jacobian function, without its plant and controls parts */
    long jac_reused;    /* Jacobian calls answered with the kept matrix (sb_kept_jacobian) */
} sb_profile;

/* The integrator's callbacks (CVODE's and ARKODE's have the same signatures). */
typedef int (*sb_rhs_fn)(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data);
typedef int (*sb_root_fn)(sunrealtype t, N_Vector y, sunrealtype *gout, void *user_data);
typedef void (*sb_err_fn)(int code, const char *module, const char *function, char *msg, void *data);
typedef int (*sb_jac_fn)(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user_data,
                         N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);

/* sbi_step's results besides the integrator's negative failure flags; SB_NCOUNTERS counters
 * (sbi_counters). */
enum { SB_STEP_DONE = 0, SB_STEP_ROOT = 1, SB_NCOUNTERS = 7 };

/* The last structured Jacobian, kept across a restart at a user controller's sample: the
 * held command is an input, not a state, so df/dy does not jump with it (only the clamps
 * depend on it). CVODE is told the kept matrix is not current (sb_integrator.c), so a Newton
 * failure with it brings a fresh one rather than a smaller step; ARKODE, through its Jacobian
 * function, takes it as current. */
typedef struct sb_kept_jacobian {
    SUNMatrix J;              /* NULL if not allocated */
    int valid;                /* J holds a Jacobian that may be reused */
    int after_restart;        /* the next Jacobian call is the first since a restart */
    long step;                /* the total step count when it was formed */
    sim_discrete disc;        /* the discrete state then, u_ext zeroed */
} sb_kept_jacobian;

typedef struct sb_engine {
    scn_sim *sim;
    plant *pl;
    SUNContext ctx;
    void *cvode;              /* CVODE's memory (solver.method: bdf), or NULL */
    void *arkode;             /* ARKStep's memory (solver.method: esdirk), or NULL */
    sb_rhs_fn rhs;            /* the right-hand side (ARKStepReInit asks for it again) */
    SUNMatrix A;
    SUNMatrix J;              /* CVODE with a Jacobian function: the last Jacobian, from which
                                 sbi's linear-system function forms A (NULL otherwise) */
    sb_jac_fn jac;            /* that Jacobian function */
    SUNLinearSolver LS;     /* the block LU of numerics/num_lu.h */
    N_Vector y, atol, scratch;
    N_Vector ewt;             /* error weights, for naming the state at fault on a failure */
    long tiny_steps;          /* steps in a row shorter than SB_MIN_STEP */
    int y_e;                  /* SB_Y_C + the controls' states: where the energy integrals start */
    int ny;                   /* y_e + SB_NE */
    int nroots;               /* SIM_NROOTS + the controls' root functions */
    long cv_seen[SB_NCOUNTERS]; /* the integrator's counters already harvested (since the last ReInit) */
    double work[SRV_NSTATE];  /* derivative scratch when only outputs are wanted */
    sb_profile prof, prof_seen;
    sb_kept_jacobian kept;    /* the last structured Jacobian, for the restarts at samples */
} sb_engine;

/* Everything one model evaluation computes. */
typedef struct sb_eval {
    sim_controls c;
    srv_outputs out[2];
    plant_inputs loads;
    double power[SB_NE];
} sb_eval;

/* Monotonic wall time (s). */
double sb_now(void);

/* The model at (t, y) without the plant: the shared controls, both servo axes, the plant's
 * inputs (ev->loads), the energy integrands; if ydot is not NULL, the rows of ydot from
 * SB_Y_AZ on (servo, flight plan, energy). Returns 0, or > 0 (a servo state is not finite:
 * message in the simulation; CVODE may retry a smaller step). */
int sb_eval_controls(sb_engine *e, double t, const double *y, sb_eval *ev, double *ydot);

/* CVODE's Jacobian function for the structured Jacobian (sb_jacobian.c). */
int sb_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user_data,
                N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);

/* The integrator (sb_integrator.c): CVODE BDF, or ARKStep's ESDIRK if esdirk, on e->y,
 * e->atol, e->LS and e->A (created before), with e as the callbacks' user data. Each returns
 * 0 or -1 unless it says otherwise. */
int sbi_create(sb_engine *e, int esdirk, sb_rhs_fn rhs, sb_root_fn roots, sb_err_fn on_error,
               void *err_data, double rtol, int max_steps, double max_step);
int sbi_set_jacobian(sb_engine *e, sb_jac_fn jac);
/* Which crossings of each of the e->nroots root functions stop the integrator: dir[k] -1 only
 * falling, +1 only rising, 0 both (kept across restarts). */
int sbi_set_root_directions(sb_engine *e, int *dir);
void sbi_free(sb_engine *e); /* safe on an engine without one */
/* Restart from e->y at t (the counters start again from 0). */
int sbi_reinit(sb_engine *e, double t);
/* One step towards t_stop (a stop time) into e->y; *t_reached in: the present time, out: where
 * it ended. Returns SB_STEP_DONE, SB_STEP_ROOT, or the integrator's negative flag. */
int sbi_step(sb_engine *e, double t_stop, double *t_reached);
/* 1 if flag (< 0) is a failure of the right-hand side. */
int sbi_rhs_failed(const sb_engine *e, int flag);
/* The flag's name, allocated (free it); may be NULL. */
char *sbi_flag_name(const sb_engine *e, int flag);
int sbi_root_info(sb_engine *e, int *roots);
/* The interpolated state at t inside the last step into out. */
int sbi_dky(sb_engine *e, double t, N_Vector out);
int sbi_err_weights(sb_engine *e, N_Vector out);
int sbi_local_errors(sb_engine *e, N_Vector out);
double sbi_last_step(sb_engine *e);    /* s; 0 before the first step */
double sbi_current_time(sb_engine *e); /* s */
/* steps, rhs, Jacobians, linear solver set-ups, error-test failures, convergence failures,
 * the linear solver's rhs calls (difference quotients), since the last reinit. */
void sbi_counters(sb_engine *e, long v[SB_NCOUNTERS]);

#endif
