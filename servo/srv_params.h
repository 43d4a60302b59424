/* Parameters of one servo axis (srv_ prefix): docs/model.md section 4 and 5, SI units.
 *
 * A plain struct: fill it with srv_params_default_azimuth() or _elevation(), override
 * any field (the scene loader does), then check it with srv_params_check(). Element
 * names in brackets are the paper's (TF_1, GY_2, R_6, C_1, TF_4).
 */
#ifndef SCANSIM_SERVO_SRV_PARAMS_H
#define SCANSIM_SERVO_SRV_PARAMS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct srv_params {
    /* current amplifier */
    double K_ea;  /* error amplifier proportional gain (V/V) */
    double T_ea;  /* error amplifier integral time (s) */
    double aw_ea; /* error amplifier back-calculation anti-windup gain on the V_bus clamp
                     (1/1: x_ea' = e + aw_ea (v_m - A_p v_e)); 0 disables it */
    double A_p;   /* power stage [TF_1] ratio (V/V) */
    double V_bus; /* power stage output limit (V): hard clamp v_m = clamp(A_p v_e, +-V_bus) */
    double R_dc;  /* motor winding resistance (ohm) */
    double L_a;   /* motor winding inductance (H) */
    double R_cs;  /* current sense resistor [R_cs] (ohm), in series with the winding */
    double G_cs;  /* current sensor differential amplifier gain (V/V): v_cs = G_cs R_cs i */
    /* motor, rotor, gearbox, gearing */
    double K_t;  /* motor [GY_2] torque constant (N m/A) = back-e.m.f. constant (V s/rad) */
    double J_m;  /* rotor [I] inertia (kg m^2) */
    double R_vm; /* rotor viscous friction [R_6] (N m s/rad) */
    double k_s;  /* gearbox stiffness [C_1], motor side (N m/rad) */
    double c_s;  /* gearbox damping, motor side (N m s/rad) */
    double N_2;  /* gearing [TF_4] ratio (motor rad per load rad), > 0 */
    /* travel and rate limit */
    double travel;    /* travel limit (rad), |theta| <= travel; the position demand is clamped */
    double rate_max;  /* maximum velocity theta_limit away from the travel ends (rad/s) */
    double rate_ramp; /* width of the zone before each end where the limit ramps to 0 (rad) */
    /* command */
    double u_max; /* command voltage limit (V): u = clamp(u_raw, +-u_max), hard clamp */
    /* position control (figure 6) */
    double K_p;      /* proportional gain on position error (V/rad) */
    double K_v;      /* proportional gain on rate error (V s/rad) */
    double K_i;      /* integral gain (V/(rad s)): u_i' = K_i w(dth) dth (see e_int, slew_max) */
    double u_i_max;  /* integrator clamp (V): |u_i| <= u_i_max */
    double T_aw;     /* integrator back-calculation time constant on the u_max clamp (s), acting
                        only while u_i pushes into the clamp (it unwinds u_i to 0, not past);
                        0 disables it (the clamp u_i_max still holds) */
    double slew_max; /* virtual rate limit of the position loop (rad/s): the proportional term
                        is clamped to |K_p dth| <= K_v slew_max, so a large move slews at about
                        slew_max; the integrator is frozen while the clamp is active (faded in
                        over the half of the band nearer to it); 0 disables both */
    double e_int;    /* integrator error band (rad): u_i' = K_i dth exactly for |dth| <= e_int,
                        saturating smoothly (C1) towards 2 K_i e_int beyond; 0 disables */
    double K_gp;     /* disturbance feedforward gain in position mode (V s/rad): u_p2 = K_gp g */
    /* velocity control (figure 4) */
    double K_vv; /* proportional gain on rate error (V s/rad) */
    double K_fv; /* rate demand feedforward gain (V s/rad) */
    double K_gv; /* disturbance feedforward gain in velocity mode (V s/rad) */
    /* mode switch */
    double hyst;   /* hysteresis of the mode switch on the rate demand (rad/s), >= 0 */
    double T_bump; /* decay time of the bumpless-transfer state after a switch (s), > 0 */
} srv_params;

/* Fill p with the azimuth defaults of docs/model.md and the project's tuned gains (docs/servo.md).
 * p must not be NULL. */
void srv_params_default_azimuth(srv_params *p);

/* Fill p with the elevation defaults of docs/model.md and the project's tuned gains. p not NULL. */
void srv_params_default_elevation(srv_params *p);

/* Check p for impossible values. Returns 0 if valid; otherwise < 0 and writes
 * "field: message" (e.g. "L_a: must be > 0 (H)") into err (err may be NULL). */
int srv_params_check(const srv_params *p, char *err, size_t errlen);

/* Load inertia of the scanner about each axis from docs/model.md section 2 (kg m^2):
 * azimuth = gimbal box + antenna about Z_S at epsilon = 0, with their CG offsets. */
double srv_load_inertia_azimuth(void);

/* Elevation load inertia: the antenna about Y_G with its CG offset (kg m^2). */
double srv_load_inertia_elevation(void);

#ifdef __cplusplus
}
#endif
#endif
