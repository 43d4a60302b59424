/* The scene's flight plan (see msn_flight.h). */
#include "scansim/units.h"
#include "mission/msn_flight.h"

#include <math.h>
#include <string.h>


void msn_flight_plan_make(msn_flight_plan *plan, double x0[MSN_NPLAN], const double pos[3],
                          const double vel[3], double psi0, int turn, double turn_start,
                          double turn_end, int turn_right, double load_factor,
                          double roll_rate_max, double g)
{
    memset(plan, 0, sizeof *plan);
    plan->turn = turn && load_factor >= 1.0;
    plan->turn_start = turn_start;
    plan->turn_end = turn_end;
    plan->turn_sign = turn_right ? 1.0 : -1.0;
    plan->bank_final = load_factor >= 1.0 ? acos(1.0 / load_factor) : 0.0;
    plan->roll_rate_max = roll_rate_max;
    plan->speed = hypot(vel[0], vel[1]);
    plan->climb = vel[2];
    plan->z0 = pos[2];
    plan->g = g > 0 ? g : 9.80665;
    x0[MSN_PLAN_N] = pos[0];
    x0[MSN_PLAN_E] = pos[1];
    /* the plan flies along the initial horizontal velocity (the nose, when hovering) */
    x0[MSN_PLAN_HEADING] = plan->speed > 0 ? atan2(vel[1], vel[0]) : psi0;
}

double msn_flight_ramp_time(const msn_flight_plan *plan)
{
    double rr = plan->roll_rate_max;
    return rr > 0 ? SCN_PI * plan->bank_final / (2.0 * rr) : 0.0;
}

double msn_flight_next_event(const msn_flight_plan *plan, const msn_flight_phase *ph)
{
    double next = HUGE_VAL;
    if (!plan->turn) return next;
    if (ph->turning == 0) next = plan->turn_start;
    else if (!ph->bank_ramp_done) next = ph->ramp_start + msn_flight_ramp_time(plan);
    if (ph->turning == 1 && plan->turn_end > 0) next = fmin(next, plan->turn_end);
    return next;
}

int msn_flight_apply_event(const msn_flight_plan *plan, msn_flight_phase *ph, double t)
{
    const double eps = 1e-12 * fmax(1.0, fabs(t));
    const double T = msn_flight_ramp_time(plan);
    if (!plan->turn) return 0;
    if (ph->turning == 1 && plan->turn_end > 0 && plan->turn_end <= t + eps) {
        ph->turning = 2;
        ph->ramp_start = plan->turn_end;
        ph->bank_ramp_done = !(T > 0);
        return 2;
    }
    if (ph->turning == 0 && plan->turn_start <= t + eps) {
        ph->turning = 1;
        ph->ramp_start = plan->turn_start;
        ph->bank_ramp_done = !(T > 0);
        return 1;
    }
    if (ph->turning && !ph->bank_ramp_done && ph->ramp_start + T <= t + eps) {
        ph->bank_ramp_done = 1;
        return 3;
    }
    return 0;
}

void msn_flight_bank(const msn_flight_plan *plan, const msn_flight_phase *ph, double t,
                     double *phi, double *phi_dot, double *phi_ddot)
{
    const double sg = plan->turn_sign, pf = plan->bank_final;
    *phi = *phi_dot = *phi_ddot = 0.0;
    if (ph->turning == 0 || (ph->turning == 2 && ph->bank_ramp_done)) return;
    if (ph->bank_ramp_done) { /* holding the turn */
        *phi = sg * pf;
        return;
    }
    const double w = SCN_PI / msn_flight_ramp_time(plan);
    const double tau = t - ph->ramp_start;
    /* rolling in: pf (1 - cos w tau) / 2; rolling out: pf (1 + cos w tau) / 2 */
    const double dir = ph->turning == 1 ? 1.0 : -1.0;
    *phi = sg * pf * 0.5 * (1.0 - dir * cos(w * tau));
    *phi_dot = sg * pf * 0.5 * dir * w * sin(w * tau);
    *phi_ddot = sg * pf * 0.5 * dir * w * w * cos(w * tau);
}

void msn_flight_demand_at(const msn_flight_plan *plan, const msn_flight_phase *ph, double t,
                          const double x[MSN_NPLAN], msn_flight_demand *o,
                          double xdot[MSN_NPLAN])
{
    const double V = plan->speed, chi = x[MSN_PLAN_HEADING];
    double phi, phi_dot, phi_ddot;
    msn_flight_bank(plan, ph, t, &phi, &phi_dot, &phi_ddot);
    const double a_c = plan->g * tan(phi); /* centripetal, to the right for phi > 0 */
    const double chi_dot = V > 0 ? a_c / V : 0.0;
    const double c = cos(chi), sn = sin(chi);
    memset(o, 0, sizeof *o);
    o->x_d[0] = x[MSN_PLAN_N];
    o->x_d[1] = x[MSN_PLAN_E];
    o->x_d[2] = plan->z0 + plan->climb * t;
    o->v_d[0] = V * c;
    o->v_d[1] = V * sn;
    o->v_d[2] = plan->climb;
    o->a_d[0] = -a_c * sn;
    o->a_d[1] = a_c * c;
    o->eta_d[0] = phi;
    o->eta_d_dot[0] = phi_dot;
    o->eta_d_ddot[0] = phi_ddot;
    o->eta_d[2] = chi;
    o->eta_d_dot[2] = chi_dot;
    o->eta_d_ddot[2] = V > 0 ? plan->g * phi_dot / (V * cos(phi) * cos(phi)) : 0.0; /* chi'' */
    xdot[MSN_PLAN_N] = o->v_d[0];
    xdot[MSN_PLAN_E] = o->v_d[1];
    xdot[MSN_PLAN_HEADING] = chi_dot;
}
