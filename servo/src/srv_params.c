/* Default parameters of the azimuth and elevation servos and their validation. */
#include "scansim/units.h"
#include "servo/srv_params.h"

#include <math.h>
#include <stdio.h>


/* Gains shared by both axes' defaults before the per-axis values (docs/servo.md). */
static void common_defaults(srv_params *p)
{
    p->R_cs = 0.05;
    p->G_cs = 20.0;
    p->K_ea = 5.0;
    p->T_ea = 5e-4;
    p->A_p = 10.0;
    p->aw_ea = 1.0 / (p->A_p * p->K_ea);
    p->V_bus = 48.0;
    p->R_vm = 2.0e-5;
    p->c_s = 1.0e-4;
    p->travel = 60.0 * SCN_DEG;
    p->rate_max = 120.0 * SCN_DEG;
    p->rate_ramp = 10.0 * SCN_DEG;
    p->u_max = 10.0;
    p->hyst = 3.0 * SCN_DEG;
    p->T_bump = 0.02;
}

/* The per-axis plant values of docs/model.md section 4 and the tuned gains (docs/servo.md);
 * K_vv = K_v; K_fv cancels the rotor's viscous friction at a steady load rate; K_gp, K_gv turn
 * the inertial rate demand into a joint rate demand. */
static void axis_defaults(srv_params *p, double K_t, double R_dc, double L_a, double J_m,
                          double k_s, double N_2, double K_p, double K_v, double K_i,
                          double u_i_max)
{
    common_defaults(p);
    p->K_t = K_t;
    p->R_dc = R_dc;
    p->L_a = L_a;
    p->J_m = J_m;
    p->k_s = k_s;
    p->N_2 = N_2;
    p->K_p = K_p;
    p->K_v = K_v;
    p->K_i = K_i;
    p->u_i_max = u_i_max;
    p->T_aw = 0.05;
    p->slew_max = p->rate_max; /* large moves slew at the rated maximum velocity */
    p->e_int = 0.5 * SCN_DEG;      /* the scan spec's error bound: beyond it, a move */
    p->K_gp = -K_v;
    p->K_vv = K_v;
    p->K_fv = N_2 * p->R_vm * p->G_cs * p->R_cs / K_t;
    p->K_gv = -(p->K_vv + p->K_fv);
}

void srv_params_default_azimuth(srv_params *p)
{
    axis_defaults(p, 0.12, 1.2, 2.0e-3, 6.0e-5, 7.0, 60.0, 110.0, 8.0, 30.0, 3.0);
}

void srv_params_default_elevation(srv_params *p)
{
    /* stiff elevation loop for the antenna's unbalance under manoeuvre loads: velocity loop
     * b K_v = 257 rad/s (0.6 of the gearbox mode), position pole near K_p / K_v = 29 rad/s,
     * static stiffness K_p N_2 K_t / (G_cs R_cs) = 3500 N m/rad; u_i_max 8 V holds 6 g */
    axis_defaults(p, 0.10, 1.4, 1.8e-3, 4.5e-5, 6.0, 50.0, 700.0, 24.0, 300.0, 8.0);
}

/* docs/model.md section 2: gimbal box m 12 kg, CG (-0.05, 0, 0.04) m, Izz 0.35; antenna m 9 kg,
 * CG (0.06, 0, 0.01) m, Iyy = Izz = 0.32. Parallel-axis theorem about the axis through the
 * origin: J = I_c + m (distance of the CG from the axis)^2. */
double srv_load_inertia_azimuth(void)
{
    double gimbal = 0.35 + 12.0 * (0.05 * 0.05 + 0.0 * 0.0);
    double antenna = 0.32 + 9.0 * (0.06 * 0.06 + 0.0 * 0.0); /* about Z_S at epsilon = 0 */
    return gimbal + antenna;
}

double srv_load_inertia_elevation(void)
{
    return 0.32 + 9.0 * (0.06 * 0.06 + 0.01 * 0.01); /* about Y_G: x and z offsets count */
}

static int bad(char *err, size_t len, const char *field, const char *msg)
{
    if (err && len) snprintf(err, len, "%s: %s", field, msg);
    return -1;
}

#define POS(f, unit)                                                                               \
    do {                                                                                           \
        if (!(isfinite(p->f) && p->f > 0)) return bad(err, len, #f, "must be > 0 (" unit ")");     \
    } while (0)
#define NONNEG(f, unit)                                                                            \
    do {                                                                                           \
        if (!(isfinite(p->f) && p->f >= 0)) return bad(err, len, #f, "must be >= 0 (" unit ")");   \
    } while (0)
#define FINITE(f)                                                                                  \
    do {                                                                                           \
        if (!isfinite(p->f)) return bad(err, len, #f, "must be a finite number");                  \
    } while (0)

int srv_params_check(const srv_params *p, char *err, size_t len)
{
    if (!p) return bad(err, len, "params", "is NULL");
    POS(K_ea, "V/V");
    POS(T_ea, "s");
    NONNEG(aw_ea, "1");
    POS(A_p, "V/V");
    POS(V_bus, "V");
    POS(R_dc, "ohm");
    POS(L_a, "H");
    NONNEG(R_cs, "ohm");
    POS(G_cs, "V/V");
    if (!(p->G_cs * p->R_cs > 0))
        return bad(err, len, "R_cs", "G_cs R_cs must be > 0 (no current feedback)");
    POS(K_t, "N m/A");
    POS(J_m, "kg m^2");
    NONNEG(R_vm, "N m s/rad");
    POS(k_s, "N m/rad");
    NONNEG(c_s, "N m s/rad");
    POS(N_2, "1");
    POS(travel, "rad");
    POS(rate_max, "rad/s");
    NONNEG(rate_ramp, "rad");
    if (p->rate_ramp > p->travel) return bad(err, len, "rate_ramp", "must be <= travel");
    POS(u_max, "V");
    FINITE(K_p);
    FINITE(K_v);
    NONNEG(K_i, "V/(rad s)");
    NONNEG(u_i_max, "V");
    NONNEG(T_aw, "s");
    NONNEG(slew_max, "rad/s");
    NONNEG(e_int, "rad");
    FINITE(K_gp);
    FINITE(K_vv);
    FINITE(K_fv);
    FINITE(K_gv);
    NONNEG(hyst, "rad/s");
    POS(T_bump, "s");
    return 0;
}
