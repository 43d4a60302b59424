/* One servo axis: the element groups of srv_elements.h composed as in the paper's figure 8,
 * the control laws, the bumpless-transfer state and the mode switch. */
#include "servo/srv_axis.h"
#include "servo/srv_elements.h"

#include <math.h>

const char *srv_mode_name(srv_mode m)
{
    switch (m) {
    case SRV_MODE_POSITION:
        return "position";
    case SRV_MODE_VELOCITY:
        return "velocity";
    case SRV_MODE_EXTERNAL:
        return "external";
    }
    return "unknown";
}

static double clampd(double v, double lim)
{
    return v > lim ? lim : (v < -lim ? -lim : v);
}

/* The active mode's control law (V), without x_b; pos/vel receive the terms if not NULL. */
static double control_law(const srv_params *p, srv_mode mode, const double *x, const srv_inputs *in,
                          srv_position_out *pos, srv_velocity_out *vel)
{
    double theta_m_dot = x[SRV_OMEGA_M] / p->N_2;
    double u_mp = srv_position_control(p, x[SRV_U_I], in->theta_d, in->rate_d, in->theta_L,
                                       theta_m_dot, in->g, pos);
    double u_vm = srv_velocity_control(p, in->rate_d, in->theta_L, theta_m_dot, in->g, vel);
    switch (mode) {
    case SRV_MODE_POSITION:
        return u_mp;
    case SRV_MODE_VELOCITY:
        return u_vm;
    case SRV_MODE_EXTERNAL:
        return in->u_ext;
    }
    return 0.0;
}

double srv_axis_command(const srv_params *p, srv_mode mode, const double *x, const srv_inputs *in,
                        double *u_raw)
{
    double raw = control_law(p, mode, x, in, NULL, NULL) + x[SRV_X_B];
    if (u_raw) *u_raw = raw;
    return clampd(raw, p->u_max);
}

int srv_axis_deriv(const srv_params *p, srv_mode mode, const double *x, const srv_inputs *in,
                   double *xdot, srv_outputs *out)
{
    int ok = isfinite(in->theta_L) && isfinite(in->omega_L) && isfinite(in->theta_d) &&
             isfinite(in->rate_d) && isfinite(in->g) &&
             (mode != SRV_MODE_EXTERNAL || isfinite(in->u_ext));
    for (int k = 0; k < SRV_NSTATE; k++)
        ok = ok && isfinite(x[k]);
    if (!ok) {
        for (int k = 0; k < SRV_NSTATE; k++)
            xdot[k] = NAN;
        return -1;
    }
    /* gearbox spring C_1 and gearing TF_4: efforts from the flows */
    double tau_s, tau_L;
    double ddot = srv_gearbox(p, x[SRV_DELTA], x[SRV_OMEGA_M], in->omega_L, &tau_s, &tau_L);
    /* command: control law + bumpless state, clamped */
    srv_position_out pos;
    srv_velocity_out vel;
    double law = control_law(p, mode, x, in, &pos, &vel);
    double u_raw = law + x[SRV_X_B];
    double u = clampd(u_raw, p->u_max);
    /* current amplifier */
    srv_current_amp_out ca;
    srv_current_amp(p, x[SRV_X_EA], x[SRV_I], u, x[SRV_OMEGA_M], &xdot[SRV_X_EA], &xdot[SRV_I],
                    &ca);
    /* motor GY_2 and rotor */
    double tau_m;
    xdot[SRV_OMEGA_M] = srv_motor_rotor(p, x[SRV_OMEGA_M], x[SRV_I], tau_s, &tau_m);
    xdot[SRV_DELTA] = ddot;
    xdot[SRV_U_I] = mode == SRV_MODE_POSITION
                        ? srv_position_integrator_rate(p, x[SRV_U_I], pos.dth, u, u_raw)
                        : 0.0;
    xdot[SRV_X_B] = -x[SRV_X_B] / p->T_bump;
    if (!out) return 0;

    double i = x[SRV_I], w = x[SRV_OMEGA_M];
    out->tau_L = tau_L;
    out->omega_L = in->omega_L;
    out->theta_d = pos.theta_d;
    out->rate_lim = vel.rate_lim;
    out->rate_d_lim = vel.rate_d_lim;
    out->theta_m = in->theta_L;
    out->theta_m_dot = w / p->N_2;
    out->u_p1 = pos.u_p1;
    out->u_i = x[SRV_U_I];
    out->u_p2 = pos.u_p2;
    out->u_mp = pos.u_mp;
    out->u_v1 = vel.u_v1;
    out->u_v2 = vel.u_v2;
    out->u_vm = vel.u_vm;
    out->u_law = law;
    out->u_raw = u_raw;
    out->u = u;
    out->e = ca.e;
    out->v_e = ca.v_e;
    out->v_m_demand = ca.v_m_demand;
    out->v_m = ca.v_m;
    out->v_cs = ca.v_cs;
    out->v_Rdc = p->R_dc * i;
    out->v_Rcs = p->R_cs * i;
    out->v_La = ca.v_La;
    out->e_b = ca.e_b;
    out->i = i;
    out->tau_m = tau_m;
    out->tau_Rvm = p->R_vm * w;
    out->tau_Jm = p->J_m * xdot[SRV_OMEGA_M];
    out->omega_m = w;
    out->tau_s = tau_s;
    out->delta_dot = ddot;
    out->P_in = ca.v_m * i;
    out->P_Rdc = p->R_dc * i * i;
    out->P_Rcs = p->R_cs * i * i;
    out->P_La = ca.v_La * i;
    out->P_GY = ca.e_b * i;
    out->P_Rvm = p->R_vm * w * w;
    out->P_Jm = out->tau_Jm * w;
    out->P_ks = p->k_s * x[SRV_DELTA] * ddot;
    out->P_cs = p->c_s * ddot * ddot;
    out->P_load = tau_L * in->omega_L;
    out->P_diss = out->P_Rdc + out->P_Rcs + out->P_Rvm + out->P_cs;
    out->E_stored = srv_axis_energy(p, x);
    out->v_bus_clamped = ca.clamped;
    out->u_clamped = fabs(u_raw) > p->u_max;
    return 0;
}

/* |rate_d| - permitted maximum in the direction of rate_d (rad/s). */
static double rate_excess(const srv_params *p, const srv_inputs *in)
{
    double dir = in->rate_d > 0 ? 1.0 : (in->rate_d < 0 ? -1.0 : 0.0);
    return fabs(in->rate_d) - srv_rate_limit(p, in->theta_L, dir);
}

void srv_axis_switch_functions(const srv_params *p, srv_mode mode, const double *x,
                               const srv_inputs *in, double *g_out)
{
    (void)x;
    if (mode == SRV_MODE_POSITION)
        g_out[0] = rate_excess(p, in) - p->hyst;
    else if (mode == SRV_MODE_VELOCITY)
        g_out[0] = rate_excess(p, in) + p->hyst;
    else
        g_out[0] = 1.0;
}

srv_mode srv_axis_wanted_mode(const srv_params *p, srv_mode mode, const double *x,
                              const srv_inputs *in)
{
    double g;
    srv_axis_switch_functions(p, mode, x, in, &g);
    if (mode == SRV_MODE_POSITION && g > 0) return SRV_MODE_VELOCITY;
    if (mode == SRV_MODE_VELOCITY && g < 0) return SRV_MODE_POSITION;
    return mode;
}

int srv_axis_switch(const srv_params *p, srv_mode *mode, srv_mode new_mode, double *x,
                    const srv_inputs *in)
{
    if (new_mode == *mode) return 0;
    double u_before = srv_axis_command(p, *mode, x, in, NULL); /* clamped command */
    if (new_mode == SRV_MODE_POSITION) x[SRV_U_I] = 0.0;
    double law_after = control_law(p, new_mode, x, in, NULL, NULL);
    x[SRV_X_B] = u_before - law_after;
    *mode = new_mode;
    return 1;
}

void srv_axis_rest_state(const srv_params *p, double theta_L, double tau_L_static, double *x)
{
    (void)theta_L;
    for (int k = 0; k < SRV_NSTATE; k++)
        x[k] = 0.0;
    x[SRV_DELTA] = tau_L_static / (p->N_2 * p->k_s);
}

const char *srv_axis_trim_state(const srv_params *p, srv_mode mode, double tau_L_static,
                                const srv_inputs *in, double *x)
{
    srv_axis_rest_state(p, in->theta_L, tau_L_static, x);
    const double i = p->k_s * x[SRV_DELTA] / p->K_t;
    const double v_m = (p->R_dc + p->R_cs) * i, u = p->G_cs * p->R_cs * i;
    x[SRV_I] = i;
    x[SRV_X_EA] = p->T_ea * v_m / (p->A_p * p->K_ea);
    if (fabs(v_m) > p->V_bus) return "V_bus";
    if (fabs(u) > p->u_max) return "u_max";
    if (mode == SRV_MODE_POSITION) {
        const double u_i = u - control_law(p, mode, x, in, NULL, NULL);
        x[SRV_U_I] = clampd(u_i, p->u_i_max);
        if (fabs(u_i) > p->u_i_max) return "u_i_max";
    }
    return NULL;
}

double srv_axis_energy(const srv_params *p, const double *x)
{
    double i = x[SRV_I], w = x[SRV_OMEGA_M], d = x[SRV_DELTA];
    return 0.5 * p->L_a * i * i + 0.5 * p->J_m * w * w + 0.5 * p->k_s * d * d;
}

void srv_axis_tolerances(const srv_params *p, double atol, double *a)
{
    const double twist = p->N_2 * atol;            /* rad (motor side) and rad/s */
    const double current = p->k_s * twist / p->K_t; /* A */
    const double volt = p->G_cs * p->R_cs * current; /* V */
    a[SRV_DELTA] = twist;
    a[SRV_OMEGA_M] = twist;
    a[SRV_I] = current;
    a[SRV_U_I] = volt;
    a[SRV_X_B] = volt;
    a[SRV_X_EA] = p->T_ea * volt;
}
