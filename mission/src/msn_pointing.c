/* Scanner pointing demand: scans, line-of-sight tracking, and the bumpless blend. */
#include <math.h>
#include <string.h>

#include "mission/msn_pointing.h"
#include "msn_vec.h"

/* Peak |b'| T and |b''| T^2 of the quintic smooth step (at u = 1/2 and u = 1/2 -+ sqrt(3)/6). */
#define STEP_RATE_PEAK 1.875
#define STEP_ACCEL_PEAK 5.773502691896258

void msn_pointing_params_default(msn_pointing_params *p)
{
    const double deg = SCN_PI / 180.0;
    memset(p, 0, sizeof *p);
    p->scan[0] = (msn_scan_axis){0.0, 55.0 * deg, 0.25, 0.0};
    /* elevation nods slowly (2.6 deg/s peak) so successive azimuth sweeps, 2 s apart, lie
     * about one beam width apart: a raster-like cover of +-55 x +-6 deg every 14 s */
    p->scan[1] = (msn_scan_axis){0.0, 6.0 * deg, 0.07, 0.0};
    p->travel[0] = p->travel[1] = 60.0 * deg;
    p->rate_max = 120.0 * deg;
    p->accel_max = 20.0;
    p->blend_min = 0.4;
    p->stabilised = 1;
}

int msn_pointing_params_check(const msn_pointing_params *p, char *err, size_t len)
{
    static const char *const axis[2] = {"azimuth", "elevation"};
    char f[64];
    /* fields are named by the scene keys they come from: the scans and blends are the
     * scene's `pointing` section, the travel and rate limit the servos' */
    if (!p) return msn_fail(err, len, "pointing", "no parameters");
    if (!(isfinite(p->rate_max) && p->rate_max > 0))
        return msn_fail(err, len, "servo.azimuth.rate_max", "must be > 0 (rad/s)");
    if (!(isfinite(p->accel_max) && p->accel_max > 0))
        return msn_fail(err, len, "pointing.accel_max", "must be > 0 (rad/s^2)");
    if (!(isfinite(p->blend_min) && p->blend_min > 0))
        return msn_fail(err, len, "pointing.blend_min", "must be > 0 s");
    for (int a = 0; a < 2; a++) {
        const msn_scan_axis *s = &p->scan[a];
        snprintf(f, sizeof f, "servo.%s.travel", axis[a]);
        if (!(p->travel[a] > 0 && p->travel[a] < SCN_PI / 2))
            return msn_fail(err, len, f, "must be in (0, 90) deg");
        snprintf(f, sizeof f, "pointing.%s.amplitude", axis[a]);
        if (!(isfinite(s->amplitude) && s->amplitude >= 0))
            return msn_fail(err, len, f, "must be >= 0");
        if (!(isfinite(s->center) && fabs(s->center) + s->amplitude <= p->travel[a]))
            return msn_fail(err, len, f,
                            "|center| + amplitude must stay within the %.1f deg travel",
                            p->travel[a] * 180 / SCN_PI);
        snprintf(f, sizeof f, "pointing.%s.frequency", axis[a]);
        if (!(isfinite(s->frequency) && s->frequency >= 0))
            return msn_fail(err, len, f, "must be >= 0 Hz");
        const double peak = s->amplitude * 2 * SCN_PI * s->frequency;
        if (peak > p->rate_max)
            return msn_fail(err, len, f, "peak scan rate %.1f deg/s above rate_max %.1f deg/s",
                            peak * 180 / SCN_PI, p->rate_max * 180 / SCN_PI);
        snprintf(f, sizeof f, "pointing.%s.phase", axis[a]);
        if (!isfinite(s->phase)) return msn_fail(err, len, f, "must be finite");
    }
    return 0;
}

static void scan_goal(const msn_scan_axis *s, double t, double *x, double *x_dot)
{
    const double w = 2 * SCN_PI * s->frequency;
    *x = s->center + s->amplitude * sin(w * t + s->phase);
    *x_dot = s->amplitude * w * cos(w * t + s->phase);
}

void msn_pointing_level_to_joint(const msn_kin *k, double az, double el, double az_dot,
                                 double el_dot, double angle[2], double rate[2])
{
    /* the direction in the heading frame H = Rz(psi) and its rate there */
    const double ca = cos(az), sa = sin(az), ce = cos(el), se = sin(el);
    const double uH[3] = {ce * ca, ce * sa, -se};
    const double uH_dot[3] = {-ce * sa * az_dot - se * ca * el_dot,
                              ce * ca * az_dot - se * sa * el_dot, -ce * el_dot};
    /* to N: u = Rz(psi) uH, u' = Rz(psi) uH' + psi' e_z x u */
    const double cp = cos(k->psi), sp = sin(k->psi);
    const double psi_dot = (k->pqr[1] * sin(k->phi) + k->pqr[2] * cos(k->phi)) / cos(k->theta);
    double u[3] = {cp * uH[0] - sp * uH[1], sp * uH[0] + cp * uH[1], uH[2]};
    double u_dot[3] = {cp * uH_dot[0] - sp * uH_dot[1] - psi_dot * u[1],
                       sp * uH_dot[0] + cp * uH_dot[1] + psi_dot * u[0], uH_dot[2]};
    /* a point L along u from the scanner, moving with it: its line of sight is exactly u, and
     * msn_los_eval() gives the angles and rates (d' = L R^T u' - omega x d) */
    const double L = 1e4;
    double R[9], rS_N[3], w_rS[3], w_rS_N[3];
    msn_cardan(k->psi, k->theta, k->phi, R);
    msn_mul(R, k->r_S, rS_N);
    msn_cross(k->pqr, k->r_S, w_rS);
    msn_mul(R, w_rS, w_rS_N);
    msn_point pt;
    for (int i = 0; i < 3; i++) {
        pt.pos[i] = k->pos[i] + rS_N[i] + L * u[i];
        pt.vel[i] = k->vel[i] + w_rS_N[i] + L * u_dot[i];
        pt.acc[i] = 0.0;
    }
    msn_los los;
    msn_los_eval(k, &pt, &los);
    angle[0] = los.azimuth, angle[1] = los.elevation;
    rate[0] = los.azimuth_rate, rate[1] = los.elevation_rate;
}

/* The scan goal of both axes at t, stabilised through k when asked and k is given. */
static void scan_goals(const msn_pointing_params *p, double t, const msn_kin *k, double g[2],
                       double g_dot[2])
{
    for (int a = 0; a < 2; a++)
        scan_goal(&p->scan[a], t, &g[a], &g_dot[a]);
    if (p->stabilised && k)
        msn_pointing_level_to_joint(k, g[0], g[1], g_dot[0], g_dot[1], g, g_dot);
}

void msn_pointing_enter(const msn_pointing_params *p, msn_phase phase, double t,
                        const double angle[2], const double rate[2], const msn_kin *k,
                        const msn_los *los, msn_pointing_memory *mem)
{
    /* from one tracking phase to another the goal stays the line of sight: nothing to blend,
     * and a new blend would extrapolate the old rate away from a fast line of sight */
    if (mem->tracking && msn_phase_is_tracking(phase) && los) return;
    mem->tracking = msn_phase_is_tracking(phase) && los;
    mem->t0 = t;
    double sg[2], sg_dot[2];
    scan_goals(p, t, k, sg, sg_dot);
    for (int a = 0; a < 2; a++) {
        mem->a0[a] = angle[a];
        mem->r0[a] = rate[a];
        mem->tau[a] = fmax(fabs(rate[a]) / p->accel_max, 1e-3);
        /* the distance the blend must cover: to the goal's farthest point, plus the carried
         * rate's drift r0 tau and (tracking) the line of sight's own drift over blend_min */
        double dist;
        if (mem->tracking) {
            const double g = a ? los->elevation : los->azimuth;
            const double gr = a ? los->elevation_rate : los->azimuth_rate;
            dist = fabs(g - angle[a]) + fabs(gr) * p->blend_min;
        } else if (p->stabilised && k) { /* to the goal now, plus its whole swing */
            dist = fabs(sg[a] - angle[a]) + 2 * p->scan[a].amplitude;
        } else { /* to the scan's farthest point */
            dist = fabs(p->scan[a].center - angle[a]) + p->scan[a].amplitude;
        }
        dist += fabs(rate[a]) * mem->tau[a];
        const double T_rate = STEP_RATE_PEAK * dist / (0.5 * p->rate_max);
        const double T_acc = sqrt(STEP_ACCEL_PEAK * dist / (0.5 * p->accel_max));
        mem->T[a] = fmax(p->blend_min, fmax(T_rate, T_acc));
    }
}

void msn_pointing_eval(const msn_pointing_params *p, const msn_pointing_memory *mem, double t,
                       const msn_kin *k, const msn_los *los, double angle[2], double rate[2])
{
    const double s = fmax(t - mem->t0, 0.0);
    double sg[2] = {0, 0}, sg_dot[2] = {0, 0};
    const int tracking = mem->tracking && los;
    if (!tracking) scan_goals(p, t, k, sg, sg_dot);
    for (int a = 0; a < 2; a++) {
        double goal = sg[a], goal_dot = sg_dot[a];
        if (tracking) {
            goal = a ? los->elevation : los->azimuth;
            goal_dot = a ? los->elevation_rate : los->azimuth_rate;
        }
        const double u = s / mem->T[a];
        if (u >= 1.0) {
            angle[a] = goal;
            rate[a] = goal_dot;
            continue;
        }
        const double e = exp(-s / mem->tau[a]);
        const double h = mem->a0[a] + mem->r0[a] * mem->tau[a] * (1.0 - e), h_dot = mem->r0[a] * e;
        const double b = u * u * u * (10 - 15 * u + 6 * u * u);
        const double b_dot = 30 * u * u * (1 - u) * (1 - u) / mem->T[a];
        angle[a] = (1 - b) * h + b * goal;
        rate[a] = (1 - b) * h_dot + b * goal_dot + b_dot * (goal - h);
    }
}
