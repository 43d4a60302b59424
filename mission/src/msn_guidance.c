/* Aircraft guidance: the virtual aircraft's commands per phase and its bounded dynamics. */
#include <math.h>
#include <string.h>

#include "mission/msn_guidance.h"
#include "msn_vec.h"

void msn_guidance_params_default(msn_guidance_params *p)
{
    const double deg = SCN_PI / 180.0;
    memset(p, 0, sizeof *p);
    p->speed_cruise = 250.0;
    p->speed_pursuit = 320.0;
    p->speed_break = 300.0;
    p->speed_min = 80.0;
    p->accel_max = 8.0;
    p->speed_tau = 1.0;
    p->bank_max = 75.0 * deg;
    p->roll_rate_max = 30.0 * deg;
    p->roll_tau = 0.25;
    p->gamma_max = 20.0 * deg;
    p->gamma_rate_max = 4.0 * deg;
    p->gamma_tau = 0.5;
    p->heading_gain = 0.15;
    p->altitude_gain = 0.1;
    p->altitude_min = 300.0;
    p->orbit_radius = 6000.0;
    p->orbit_right = 1;
    p->break_offset = 50.0 * deg;
    p->n_max = 9.0;
}

/* The lowest speed command: speed_min plus the follower's overshoot bound accel_max tau. */
static double speed_floor(const msn_guidance_params *p)
{
    return p->speed_min + p->accel_max * p->speed_tau;
}

static double speed_top(const msn_guidance_params *p)
{
    double v = fmax(p->speed_cruise, fmax(p->speed_pursuit, p->speed_break));
    return fmax(v, speed_floor(p)) + p->accel_max * p->speed_tau;
}

double msn_guidance_load_bound(const msn_guidance_params *p)
{
    const double g = MSN_G0;
    const double t = p->accel_max + g * sin(p->gamma_max);
    const double h = g * tan(p->bank_max);
    const double v = speed_top(p) * p->gamma_rate_max + g;
    return sqrt(t * t + h * h + v * v) / g;
}

#define POSITIVE(f, unit)                                                                          \
    do {                                                                                           \
        if (!(isfinite(p->f) && p->f > 0))                                                         \
            return msn_fail(err, len, "guidance." #f, "must be > 0 (" unit ")");                   \
    } while (0)

int msn_guidance_params_check(const msn_guidance_params *p, char *err, size_t len)
{
    const double deg = SCN_PI / 180.0;
    if (!p) return msn_fail(err, len, "guidance", "no parameters");
    POSITIVE(speed_min, "m/s");
    POSITIVE(accel_max, "m/s^2");
    POSITIVE(speed_tau, "s");
    POSITIVE(roll_rate_max, "rad/s");
    POSITIVE(roll_tau, "s");
    POSITIVE(gamma_rate_max, "rad/s");
    POSITIVE(gamma_tau, "s");
    POSITIVE(heading_gain, "1/s");
    POSITIVE(altitude_gain, "1/s");
    POSITIVE(orbit_radius, "m");
    POSITIVE(n_max, "g");
    if (!(isfinite(p->altitude_min)))
        return msn_fail(err, len, "guidance.altitude_min", "must be finite (m)");
    const double floor = speed_floor(p);
    if (!(p->speed_cruise >= floor))
        return msn_fail(err, len, "guidance.speed_cruise",
                        "must be at least speed_min + accel_max "
                        "speed_tau = %.1f m/s",
                        floor);
    if (!(p->speed_pursuit >= floor))
        return msn_fail(err, len, "guidance.speed_pursuit", "must be at least %.1f m/s", floor);
    if (!(p->speed_break >= floor))
        return msn_fail(err, len, "guidance.speed_break", "must be at least %.1f m/s", floor);
    if (!(p->bank_max > p->roll_rate_max * p->roll_tau && p->bank_max < 85 * deg))
        return msn_fail(err, len, "guidance.bank_max",
                        "must be in (roll_rate_max roll_tau, 85 deg)");
    if (!(p->gamma_max > p->gamma_rate_max * p->gamma_tau && p->gamma_max <= 80 * deg))
        return msn_fail(err, len, "guidance.gamma_max",
                        "must be in (gamma_rate_max gamma_tau, 80 deg] (the Cardan limit)");
    if (!(p->break_offset > 0 && p->break_offset < SCN_PI / 2))
        return msn_fail(err, len, "guidance.break_offset", "must be in (0, 90) deg");
    if (!(p->n_max <= 9.0)) return msn_fail(err, len, "guidance.n_max", "must be <= 9 g");
    const double n = msn_guidance_load_bound(p);
    if (n > p->n_max)
        return msn_fail(err, len, "guidance.bank_max",
                        "the limits allow %.2f g, above n_max = "
                        "%.2f g (lower bank_max, gamma_rate_max or accel_max)",
                        n, p->n_max);
    return 0;
}

void msn_guidance_init(const msn_guidance_params *p, const msn_kin *k, double gs[MSN_GS_COUNT])
{
    memset(gs, 0, sizeof(double) * MSN_GS_COUNT);
    const double vh = hypot(k->vel[0], k->vel[1]), V = msn_norm(k->vel);
    for (int i = 0; i < 3; i++)
        gs[MSN_GS_N + i] = k->pos[i];
    gs[MSN_GS_V] = fmax(V, p->speed_min);
    gs[MSN_GS_CHI] = vh > 0 ? atan2(k->vel[1], k->vel[0]) : k->psi;
    gs[MSN_GS_GAMMA] = V > 0 ? msn_clamp(atan2(-k->vel[2], vh), -p->gamma_max, p->gamma_max) : 0.0;
    gs[MSN_GS_PHI] = msn_clamp(k->phi, -p->bank_max, p->bank_max);
}

/* Bearing (rad) from the virtual aircraft to the target in the horizontal plane. */
static double bearing(const double gs[MSN_GS_COUNT], const msn_point *tg)
{
    return atan2(tg->pos[1] - gs[MSN_GS_E], tg->pos[0] - gs[MSN_GS_N]);
}

void msn_guidance_enter(const msn_guidance_params *p, msn_phase phase, double t,
                        const double gs[MSN_GS_COUNT], const msn_point *tg,
                        msn_guidance_memory *mem)
{
    (void)p;
    mem->phase = phase;
    mem->t_enter = t;
    mem->h_ref = -gs[MSN_GS_D];
    mem->side = 1;
    if (tg) mem->side = msn_wrap_pi(bearing(gs, tg) - gs[MSN_GS_CHI]) >= 0 ? 1 : -1;
}

/* The bounded second-order follower's acceleration x'' (see the header). */
static double follower(double c, double x, double x_dot, double r_max, double tau)
{
    const double k = 1.0 / (4.0 * tau);
    return (r_max * tanh(k * (c - x) / r_max) - x_dot) / tau;
}

/* Bank command turning the heading towards aim: for small errors chi' = heading_gain e
 * (tan phi = k V e / g). The error shaping f(e) = e up to 90 deg, (pi/2) sin e beyond, is
 * continuous through +-180 deg (f = 0 there), so the command stays continuous when the aim
 * passes behind. */
static double bank_to_heading(const msn_guidance_params *p, double aim, double chi, double V,
                              double bank_cmd_max)
{
    const double e = msn_wrap_pi(aim - chi);
    const double f = fabs(e) <= SCN_PI / 2 ? e : (SCN_PI / 2) * sin(e);
    return msn_clamp(atan(p->heading_gain * V * f / MSN_G0), -bank_cmd_max, bank_cmd_max);
}

void msn_guidance_eval(const msn_guidance_params *p, const msn_guidance_memory *mem, double t,
                       const double gs[MSN_GS_COUNT], const msn_point *tg,
                       double gs_dot[MSN_GS_COUNT], msn_flight_demand *fd)
{
    (void)t;
    const double g = MSN_G0;
    const double V = gs[MSN_GS_V], V_dot = gs[MSN_GS_V_DOT], chi = gs[MSN_GS_CHI];
    const double gam = gs[MSN_GS_GAMMA], gam_dot = gs[MSN_GS_GAMMA_DOT];
    const double phi = gs[MSN_GS_PHI], phi_dot = gs[MSN_GS_PHI_DOT];
    const double Vt = fmax(V, p->speed_min); /* the turn relation's speed, never below the floor */
    const double bank_c_max = p->bank_max - p->roll_rate_max * p->roll_tau;
    const double gam_c_max = p->gamma_max - p->gamma_rate_max * p->gamma_tau;

    /* the commands of the phase */
    double phi_c = 0.0, V_c = p->speed_cruise, h_c = mem->h_ref;
    const msn_phase ph = mem->phase;
    if (ph == MSN_PHASE_ORBIT) {
        const double bank = atan(Vt * Vt / (g * p->orbit_radius)); /* circle of radius R */
        phi_c = (p->orbit_right ? 1.0 : -1.0) * fmin(bank, bank_c_max);
    } else if (tg && msn_phase_is_tracking(ph)) {
        double aim = bearing(gs, tg);
        if (ph == MSN_PHASE_BREAK_AWAY) {
            aim -= mem->side * p->break_offset;
            V_c = p->speed_break;
        } else if (ph == MSN_PHASE_PURSUIT || ph == MSN_PHASE_SHOOT) {
            V_c = p->speed_pursuit;
            h_c = fmax(-tg->pos[2], p->altitude_min);
        }
        phi_c = bank_to_heading(p, aim, chi, Vt, bank_c_max);
    }
    V_c = fmax(V_c, speed_floor(p));
    const double gam_c =
        gam_c_max * tanh(p->altitude_gain * (h_c + gs[MSN_GS_D]) / (Vt * gam_c_max));

    const double chi_dot = g * tan(phi) / Vt;
    const double V_ddot = follower(V_c, V, V_dot, p->accel_max, p->speed_tau);
    const double gam_ddot = follower(gam_c, gam, gam_dot, p->gamma_rate_max, p->gamma_tau);
    const double phi_ddot = follower(phi_c, phi, phi_dot, p->roll_rate_max, p->roll_tau);

    const double cg = cos(gam), sg = sin(gam), cc = cos(chi), sc = sin(chi);
    const double T[3] = {cg * cc, cg * sc, -sg};    /* unit velocity */
    const double nh[3] = {-sc, cc, 0.0};            /* horizontal normal, to the right */
    const double nv[3] = {-sg * cc, -sg * sc, -cg}; /* dT/dgamma, upwards */
    if (gs_dot) {
        for (int i = 0; i < 3; i++)
            gs_dot[MSN_GS_N + i] = V * T[i];
        gs_dot[MSN_GS_V] = V_dot;
        gs_dot[MSN_GS_V_DOT] = V_ddot;
        gs_dot[MSN_GS_CHI] = chi_dot;
        gs_dot[MSN_GS_GAMMA] = gam_dot;
        gs_dot[MSN_GS_GAMMA_DOT] = gam_ddot;
        gs_dot[MSN_GS_PHI] = phi_dot;
        gs_dot[MSN_GS_PHI_DOT] = phi_ddot;
    }
    if (!fd) return;
    for (int i = 0; i < 3; i++) {
        fd->x_d[i] = gs[MSN_GS_N + i];
        fd->v_d[i] = V * T[i];
        fd->a_d[i] = V_dot * T[i] + V * (chi_dot * cg * nh[i] + gam_dot * nv[i]);
    }
    /* nose on the velocity: psi_d = chi, theta_d = gamma; chi'' from chi' = g tan(phi) / Vt */
    const double cp = cos(phi);
    const double Vt_dot = V > p->speed_min ? V_dot : 0.0;
    fd->eta_d[0] = phi, fd->eta_d[1] = gam, fd->eta_d[2] = chi;
    fd->eta_d_dot[0] = phi_dot, fd->eta_d_dot[1] = gam_dot, fd->eta_d_dot[2] = chi_dot;
    fd->eta_d_ddot[0] = phi_ddot, fd->eta_d_ddot[1] = gam_ddot;
    fd->eta_d_ddot[2] = g * phi_dot / (Vt * cp * cp) - g * tan(phi) * Vt_dot / (Vt * Vt);
}
