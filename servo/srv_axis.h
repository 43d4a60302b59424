/* One servo axis (azimuth or elevation) as a pure function of
 * (params, discrete mode, continuous state, inputs): no hidden state, no allocation.
 *
 * Bond-graph structure (paper figure 8; docs/model.md section 4):
 *   SE_3 (command u) -> current amplifier [error amplifier PI, power stage TF_1 (A_p,
 *   clamp +-V_bus), winding R_dc + L_a, current sensor R_cs + diff. amp G_cs]
 *   -> motor GY_2 (K_t) -> 1-junction rotor I (J_m) with R_6 (R_vm)
 *   -> 0-junction gearbox spring C_1 (k_s, c_s, motor side) -> TF_4 (N_2) -> bond 19/119.
 * Coupling to the plant is causal: the plant gives the load angle theta_L and the load
 * rate omega_L (flow on bond 19/119: the relative joint rate), the axis gives the load
 * torque tau_L (effort on bond 19/119) through its spring, so no algebraic loop crosses.
 *
 * Controls (paper figures 4 and 6; docs/model.md section 5):
 *   position mode: u_mp = clamp(K_p dth, +-K_v slew_max) + K_v dth' + u_i + K_gp g,
 *                  u_i' = K_i w(dth) dth (clamped; w = 1 near the target, 0 while slewing:
 *                  srv_position_integrator_gain)
 *   velocity mode: u_vm = K_vv (w_d - theta_m') + K_fv w_d + K_gv g, w_d = rate demand
 *                  limited to the maximum velocity permitted at theta_m
 *   external mode: u = u_ext (a user controller)
 *   u = clamp(u_mode + x_b, +-u_max), x_b the bumpless-transfer state (below).
 * Measurements: theta_m = theta_L (resolver), theta_m' = omega_m / N_2 (tachometer).
 *
 * Mode switch (position <-> velocity) with hysteresis: srv_axis_switch_functions() gives a
 * value that crosses zero where the mode must change (for CVODE root finding) and
 * srv_axis_switch() applies it. Bumpless transfer: at a switch the state x_b is set to
 * u(before, clamped) - u_law(after), so u is continuous; x_b then decays with time constant
 * T_bump; the integrator u_i is reset to 0 on entering position mode and frozen outside it.
 */
#ifndef SCANSIM_SERVO_SRV_AXIS_H
#define SCANSIM_SERVO_SRV_AXIS_H

#include "servo/srv_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Indices of the continuous state of one axis. */
enum {
    SRV_X_EA = 0,    /* error amplifier integrator state (V s) */
    SRV_I = 1,       /* winding current i (A) [L_a] */
    SRV_OMEGA_M = 2, /* motor rate omega_m (rad/s) relative to the stator [J_m] */
    SRV_DELTA = 3,   /* gearbox twist delta, motor side (rad) [C_1] */
    SRV_U_I = 4,     /* position-control integrator u_i (V) */
    SRV_X_B = 5,     /* bumpless-transfer state x_b (V) */
    SRV_NSTATE = 6   /* number of continuous states */
};

/* Number of root functions of srv_axis_switch_functions(). */
#define SRV_NROOT 1

/* Control mode of an axis. */
typedef enum srv_mode {
    SRV_MODE_POSITION = 0, /* position control, figure 6 (the normal mode) */
    SRV_MODE_VELOCITY = 1, /* velocity control, figure 4 (rate demand above the limit) */
    SRV_MODE_EXTERNAL = 2  /* u = u_ext from outside (a user controller); no auto switch */
} srv_mode;

/* Returns "position", "velocity", "external" or "unknown"; never NULL. */
const char *srv_mode_name(srv_mode m);

/* Inputs of one axis at one instant. */
typedef struct srv_inputs {
    double theta_L; /* load angle (joint angle alpha or epsilon) (rad) */
    double omega_L; /* load rate, flow on bond 19/119 (joint rate) (rad/s) */
    double theta_d; /* position demand (rad); clamped to +-travel */
    double rate_d;  /* rate demand (rad/s): in the default gains, the demanded boresight rate in
                       inertial space about the axis; the joint rate demand is rate_d - g
                       (see docs/servo.md "rate demand and disturbance feedforward") */
    double g;       /* disturbance estimate: aircraft inertial rate about the axis (rad/s) */
    double u_ext;   /* command voltage in external mode (V); ignored in other modes */
} srv_inputs;

/* Every internal effort and flow and every element power of one axis at one instant. */
typedef struct srv_outputs {
    /* coupling (bond 19/119) */
    double tau_L;   /* load torque, effort on bond 19/119 (N m) */
    double omega_L; /* load rate, flow on bond 19/119 (rad/s) (copy of the input) */
    /* control */
    double theta_d;  /* position demand after the travel clamp (rad) */
    double rate_lim; /* maximum velocity permitted at theta_m in the direction of rate_d (rad/s) */
    double rate_d_lim;            /* rate demand limited to the permitted maximum (rad/s) */
    double theta_m;               /* position measurement (rad) */
    double theta_m_dot;           /* rate measurement omega_m / N_2 (rad/s) */
    double u_p1, u_i, u_p2, u_mp; /* position control terms (V) */
    double u_v1, u_v2, u_vm;      /* velocity control terms (V) */
    double u_law;                 /* the active mode's control law (u_mp, u_vm or u_ext) (V) */
    double u_raw;                 /* u_law + x_b before the command clamp (V) */
    double u;                     /* command voltage to the current amplifier [SE_3] (V) */
    /* current amplifier */
    double e;          /* error amplifier input u - v_cs (V) */
    double v_e;        /* error amplifier output (V) */
    double v_m_demand; /* A_p v_e before the bus clamp (V) */
    double v_m;        /* power stage output [TF_1] after the +-V_bus clamp (V) */
    double v_cs;       /* current sensor output G_cs R_cs i (V) */
    double v_Rdc;      /* voltage across R_dc (V) */
    double v_Rcs;      /* voltage across R_cs (V) */
    double v_La;       /* voltage across L_a = L_a i' (V) */
    double e_b;        /* back e.m.f. K_t omega_m (V) */
    double i;          /* winding current (A) */
    /* motor, rotor, gearbox */
    double tau_m;     /* motor torque K_t i [GY_2] (N m) */
    double tau_Rvm;   /* viscous friction torque R_vm omega_m [R_6] (N m) */
    double tau_Jm;    /* inertia torque J_m omega_m' [I] (N m) */
    double omega_m;   /* motor rate (rad/s) */
    double tau_s;     /* gearbox torque k_s delta + c_s delta' [C_1] (N m) */
    double delta_dot; /* twist rate omega_m - N_2 omega_L (rad/s) */
    /* powers (W), positive in the direction of energy flow from the bus to the load */
    double P_in;       /* electrical input from the bus, v_m i */
    double P_Rdc;      /* dissipated in R_dc */
    double P_Rcs;      /* dissipated in R_cs */
    double P_La;       /* into the winding inductance, d/dt(L_a i^2 / 2) */
    double P_GY;       /* through GY_2: e_b i = tau_m omega_m */
    double P_Rvm;      /* dissipated in R_6 */
    double P_Jm;       /* into the rotor inertia, d/dt(J_m omega_m^2 / 2) */
    double P_ks;       /* into the gearbox spring, d/dt(k_s delta^2 / 2) */
    double P_cs;       /* dissipated in the gearbox damping, c_s delta'^2 */
    double P_load;     /* delivered to the load, tau_L omega_L (through TF_4) */
    double P_diss;     /* P_Rdc + P_Rcs + P_Rvm + P_cs */
    double E_stored;   /* L_a i^2/2 + J_m omega_m^2/2 + k_s delta^2/2 (J) */
    int v_bus_clamped; /* 1 if the power stage is at +-V_bus */
    int u_clamped;     /* 1 if the command is at +-u_max */
} srv_outputs;

/* Derivatives of the axis state: xdot[SRV_NSTATE]. out may be NULL. All other pointers
 * must be valid. Returns 0, or < 0 if an input or state is not finite (xdot is then
 * filled with NaN). */
int srv_axis_deriv(const srv_params *p, srv_mode mode, const double *x, const srv_inputs *in,
                   double *xdot, srv_outputs *out);

/* The command voltage u (V) after the +-u_max clamp, without derivatives; u_raw (before the
 * clamp) is written to *u_raw if u_raw is not NULL. */
double srv_axis_command(const srv_params *p, srv_mode mode, const double *x, const srv_inputs *in,
                        double *u_raw);

/* Root functions of the mode switch: g_out[SRV_NROOT]. In position mode g_out[0] =
 * |rate_d| - rate_lim - hyst (crosses zero upwards where velocity mode must start); in
 * velocity mode g_out[0] = |rate_d| - rate_lim + hyst (crosses zero downwards where
 * position mode must resume); in external mode g_out[0] = 1 (never switches). */
void srv_axis_switch_functions(const srv_params *p, srv_mode mode, const double *x,
                               const srv_inputs *in, double *g_out);

/* The mode the switch logic wants now (position or velocity; external stays external). */
srv_mode srv_axis_wanted_mode(const srv_params *p, srv_mode mode, const double *x,
                              const srv_inputs *in);

/* Change *mode to new_mode and reset x for a bumpless transfer: x_b = u(before, after the
 * clamp) - u_law(after), and u_i = 0 when entering position mode, so u does not jump. Returns
 * 1 if the mode changed, 0 if new_mode equals *mode. */
int srv_axis_switch(const srv_params *p, srv_mode *mode, srv_mode new_mode, double *x,
                    const srv_inputs *in);

/* Rest state for initial conditions (docs/model.md section 7): i = 0, rotor at rest, twist from
 * the static load delta = tau_L_static / (N_2 k_s) (tau_L_static = the effort on bond 19/119
 * that holds the static load, N m), integrators and x_b = 0. x[SRV_NSTATE]; theta_L (rad)
 * is the load angle (not a state of the axis, kept for interface symmetry). */
void srv_axis_rest_state(const srv_params *p, double theta_L, double tau_L_static, double *x);

/* Trimmed state for initial conditions (docs/model.md section 7, `servo.start: trimmed`): the
 * rest state's twist delta = tau_L_static / (N_2 k_s), rotor at rest, and the current, the
 * error amplifier's integrator and the position integrator preset so that the axis holds that
 * load: i = k_s delta / K_t (the motor torque balances the spring; i' = 0 with
 * v_m = (R_dc + R_cs) i), x_ea = T_ea v_m / (A_p K_ea) (error amplifier input e = 0, x_ea' = 0),
 * and in position mode u_i = G_cs R_cs i - (the control law with u_i = 0) at the inputs in, so
 * that the command u equals the current sensor's voltage (clamped to +-u_i_max; in the other
 * modes u_i stays 0). With the inputs of a load at rest on its demand x_ea', i' and omega_m'
 * are then 0. x[SRV_NSTATE]; in may not be NULL.
 * Returns NULL when that state is an equilibrium, or the name of the limit that keeps the axis
 * from holding the load (x is then the trim with that limit's clamp, not an equilibrium):
 * "V_bus" (the power stage would have to exceed it), "u_max" (the command would), "u_i_max"
 * (the position integrator would). */
const char *srv_axis_trim_state(const srv_params *p, srv_mode mode, double tau_L_static,
                                const srv_inputs *in, double *x);

/* Absolute tolerances a[SRV_NSTATE] of the axis states for an integrator, in their physical
 * units, from atol read as the accuracy wanted of the load's angle (rad) and rate (rad/s).
 * Each state is held to what that accuracy means where it acts: the twist delta and the
 * motor rate omega_m are motor-side, N_2 times the load-side quantity (delta / N_2 and
 * omega_m / N_2 are what the load sees), so N_2 atol; the current to the torque that twist
 * tolerance makes in the spring, k_s N_2 atol / K_t (A); the command voltages u_i and x_b to
 * that current's voltage at the current sensor, G_cs R_cs (V/A); x_ea (V s) to the same
 * voltage over the error amplifier's time constant T_ea. A single atol for all would hold a
 * current of 0.01 A to 1e-8 A and a twist of 1e-4 rad to 1e-8 rad, far tighter than the angle
 * it serves. */
void srv_axis_tolerances(const srv_params *p, double atol, double *a);

/* Stored energy of the axis L_a i^2/2 + J_m omega_m^2/2 + k_s delta^2/2 (J). */
double srv_axis_energy(const srv_params *p, const double *x);

#ifdef __cplusplus
}
#endif
#endif
