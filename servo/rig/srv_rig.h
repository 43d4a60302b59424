/* One servo axis on a rigid load inertia, integrated with CVODE (BDF, dense Newton) with root
 * finding for the mode switches (library scansim_servo_rig; srv_ prefix).
 *
 * The stator of the motor turns with the base (aircraft for azimuth) at the base rate r(t)
 * about the axis; the load is one rigid inertia J_L on the joint. State of the rig:
 *   x[0 .. SRV_NSTATE-1]  the axis (srv_axis.h)
 *   theta_L               joint angle (rad):           theta_L' = Omega_L - r(t)
 *   Omega_L               load inertial rate (rad/s):   J_L Omega_L' = tau_L + tau_ext
 *   psi                   base angle (rad):             psi' = r(t)
 *   E_in, E_diss, W_load, W_ext  energy integrals (J) of P_in, P_diss, P_load = tau_L omega_L
 *                         and the external torque's power tau_ext Omega_L.
 * The joint rate omega_L = Omega_L - r is the flow on bond 19/119.
 */
#ifndef SCANSIM_SERVO_RIG_SRV_RIG_H
#define SCANSIM_SERVO_RIG_SRV_RIG_H

#include "servo/srv_axis.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Indices of the rig's state after the axis states. */
enum {
    SRV_RIG_THETA_L = SRV_NSTATE, /* joint angle (rad) */
    SRV_RIG_OMEGA_IN,             /* load inertial rate Omega_L (rad/s) */
    SRV_RIG_PSI,                  /* base angle (rad) */
    SRV_RIG_E_IN,                 /* integral of P_in (J) */
    SRV_RIG_E_DISS,               /* integral of P_diss (J) */
    SRV_RIG_W_LOAD,               /* integral of P_load (J) */
    SRV_RIG_W_EXT,                /* integral of the external torque's power (J) */
    SRV_RIG_NSTATE                /* size of the rig state */
};

/* Demand at time t (s): writes the position demand (rad), the rate demand (rad/s) and the
 * external command u_ext (V, used in external mode only). Returns 0, or < 0 to stop. */
typedef int (*srv_rig_demand_fn)(double t, double *theta_d, double *rate_d, double *u_ext,
                                 void *user);
/* Base (aircraft) rate about the axis at time t (rad/s); it is also the disturbance
 * estimate g. Must be smooth between the rig's break times. */
typedef double (*srv_rig_rate_fn)(double t, void *user);
/* External torque on the load (N m) at time t, joint angle theta_L (rad) and load inertial
 * rate Omega_L (rad/s), e.g. gravity on an unbalanced antenna. */
typedef double (*srv_rig_load_fn)(double t, double theta_L, double Omega_L, void *user);

/* One sample handed to the observer. */
typedef struct srv_rig_sample {
    double t;               /* time (s) */
    srv_mode mode;          /* active mode */
    const double *x;        /* rig state [SRV_RIG_NSTATE] */
    const srv_inputs *in;   /* axis inputs at t */
    const srv_outputs *out; /* axis outputs at t */
    double tau_ext;         /* external torque on the load (N m) */
    int event;              /* 0 regular output, 1 just before a mode switch, 2 just after */
} srv_rig_sample;

/* Observer: called at t0, every dt_out, before and after each switch, and at t_end.
 * Returns 0 to continue, < 0 to stop the run. */
typedef int (*srv_rig_observer_fn)(const srv_rig_sample *s, void *user);

/* Set-up of one run; zero-initialise, then set p, J_L, t_end and what you need. */
typedef struct srv_rig_config {
    const srv_params *p;       /* axis parameters (not NULL) */
    double J_L;                /* load inertia about the axis (kg m^2), > 0 */
    srv_mode mode0;            /* initial mode */
    double theta0;             /* initial joint angle (rad); the axis starts at rest with the
                                  twist that balances the load torque at t = 0 (docs/model.md 7) */
    double t_end;              /* end time (s) */
    double dt_out;             /* observer interval (s); 0 gives 1e-3 */
    double rtol, atol;         /* CVODE tolerances; 0 gives 1e-8 and 1e-10; atol is that of the
                                  load's angle (rad) and rate (rad/s), the axis states get
                                  theirs from it (srv_axis_tolerances) */
    double h_max;              /* CVODE maximum step (s); 0: no limit (the observer's samples
                                  come from CVODE's interpolation, not from short steps) */
    srv_rig_demand_fn demand;  /* may be NULL: theta_d = theta0, rate_d = 0, u_ext = 0 */
    srv_rig_rate_fn base_rate; /* may be NULL: r = 0 */
    srv_rig_load_fn load;      /* may be NULL: tau_ext = 0 */
    void *user;                /* passed to demand, base_rate and load */
    const double *t_breaks;    /* times where an input is discontinuous (the run restarts
                                  CVODE there); may be NULL */
    int n_breaks;              /* number of t_breaks, sorted ascending */
    int auto_switch;           /* nonzero: position <-> velocity switching by root finding */
} srv_rig_config;

/* Totals of one run. */
typedef struct srv_rig_result {
    double x_end[SRV_RIG_NSTATE]; /* final rig state */
    srv_mode mode_end;            /* final mode */
    int n_switches;               /* mode switches applied */
    long n_steps, n_rhs;          /* CVODE steps and right-hand-side calls (the Newton
                                     iterations' and the error tests'), summed over the
                                     restarts of the run */
    long n_jac;                   /* Newton Jacobians formed */
    long n_rhs_jac;               /* right-hand sides spent on the Jacobians' difference
                                     quotients (not in n_rhs) */
    long n_lin_setups;            /* Newton matrix factorisations */
    long n_newton_iters;          /* Newton iterations */
    long n_err_fails;             /* error-test failures (rejected steps) */
    long n_conv_fails;            /* Newton convergence failures */
    double max_u_jump;            /* largest |u(after) - u(before)| over the switches (V) */
    double E_stored0;             /* axis stored energy + load kinetic energy at t0 (J) */
} srv_rig_result;

/* Run one rig simulation from rest. observer may be NULL; res may be NULL. Returns 0, or < 0
 * on failure with a message in err (may be NULL): bad configuration (names the field),
 * CVODE failure (names the CVODE return code and the time), or a callback's stop. */
int srv_rig_run(const srv_rig_config *cfg, srv_rig_observer_fn observer, void *obs_user,
                srv_rig_result *res, char *err, size_t errlen);

/* Linearisation about rest (theta_L = 0, all clamps inactive) in external mode, u_ext the
 * input: A[n*n] and B[n] (row-major) of the n = SRV_RIG_NLIN = 6 states
 * (x_ea, i, omega_m, delta, theta_L, omega_L) of the axis on a rigid load J_L with r = 0,
 * by central differences of srv_axis_deriv (exact to rounding: the model is linear there).
 * Returns 0 or < 0 if p is invalid. */
int srv_rig_linearize(const srv_params *p, double J_L, double *A, double *B);

/* Number of states of srv_rig_linearize(). */
#define SRV_RIG_NLIN 6

#ifdef __cplusplus
}
#endif
#endif
