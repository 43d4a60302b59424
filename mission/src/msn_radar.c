/* Radar geometry: the line of sight in the scanner frames and the root functions. */
#include <math.h>

#include "mission/msn_radar.h"
#include "msn_vec.h"

void msn_radar_params_default(msn_radar_params *p)
{
    const double deg = SCN_PI / 180.0;
    p->beam_half_angle = 2.0 * deg;
    p->range_max = 60e3;
    p->az_travel = p->el_travel = p->dead_elevation = 60.0 * deg;
    p->dwell = 0.0;
    /* a scanner sweeping at 94 deg/s that stops on a detection overshoots by v^2 / (2 a), about
     * 4 deg at 20 rad/s^2: twice the beam half-angle, so a track must coast a moment */
    p->loss_time = 0.5;
    p->shoot_range = 1500.0;
}

int msn_radar_params_check(const msn_radar_params *p, char *err, size_t len)
{
    const double right = SCN_PI / 2;
    if (!p) return msn_fail(err, len, "radar", "no parameters");
    if (!(p->beam_half_angle > 0 && p->beam_half_angle < right))
        return msn_fail(err, len, "radar.beam_half_angle", "must be in (0, 90) deg");
    if (!(isfinite(p->range_max) && p->range_max > 0))
        return msn_fail(err, len, "radar.range_max", "must be > 0 m");
    if (!(p->az_travel > 0 && p->az_travel < right))
        return msn_fail(err, len, "radar.az_travel", "must be in (0, 90) deg");
    if (!(p->el_travel > 0 && p->el_travel < right))
        return msn_fail(err, len, "radar.el_travel", "must be in (0, 90) deg");
    if (!(p->dead_elevation >= p->el_travel && p->dead_elevation < right))
        return msn_fail(err, len, "radar.dead_elevation",
                        "must be at least the elevation travel and below 90 deg");
    if (!(isfinite(p->dwell) && p->dwell >= 0))
        return msn_fail(err, len, "radar.dwell", "must be >= 0 s");
    if (!(isfinite(p->loss_time) && p->loss_time >= 0))
        return msn_fail(err, len, "radar.loss_time", "must be >= 0 s");
    if (!(p->shoot_range > 0 && p->shoot_range < p->range_max))
        return msn_fail(err, len, "radar.shoot_range", "must be > 0 m and below range_max");
    return 0;
}

void msn_los_eval(const msn_kin *k, const msn_point *tg, msn_los *o)
{
    double R[9], rS_N[3], dN[3], dv_N[3], dv[3], w_x[3];
    msn_cardan(k->psi, k->theta, k->phi, R);
    msn_mul(R, k->r_S, rS_N);
    for (int i = 0; i < 3; i++) {
        dN[i] = tg->pos[i] - k->pos[i] - rS_N[i];
        dv_N[i] = tg->vel[i] - k->vel[i];
    }
    msn_mul_t(R, dN, o->d);
    msn_mul_t(R, dv_N, dv);
    /* d' (seen from S) = R^T (v_T - v_B) - omega x (d + r_S): the scanner origin moves with
     * omega x r_S and the frame turns with omega */
    double arm[3] = {o->d[0] + k->r_S[0], o->d[1] + k->r_S[1], o->d[2] + k->r_S[2]};
    msn_cross(k->pqr, arm, w_x);
    for (int i = 0; i < 3; i++)
        o->d_dot[i] = dv[i] - w_x[i];

    const double *d = o->d, *dd = o->d_dot;
    const double h2 = d[0] * d[0] + d[1] * d[1], h = sqrt(h2);
    o->range = msn_norm(d);
    o->range_rate = o->range > 0 ? msn_dot(d, dd) / o->range : 0.0;
    o->azimuth = h2 > 0 ? atan2(d[1], d[0]) : 0.0;
    o->azimuth_rate = h2 > 0 ? (d[0] * dd[1] - d[1] * dd[0]) / h2 : 0.0;
    o->elevation = o->range > 0 ? atan2(-d[2], h) : 0.0;
    const double h_dot = h > 0 ? (d[0] * dd[0] + d[1] * dd[1]) / h : 0.0;
    o->elevation_rate = o->range > 0 ? (h * -dd[2] + d[2] * h_dot) / (o->range * o->range) : 0.0;

    const double ca = cos(k->alpha), sa = sin(k->alpha), ce = cos(k->epsilon), se = sin(k->epsilon);
    o->boresight[0] = ca * ce;
    o->boresight[1] = sa * ce;
    o->boresight[2] = -se;
    double c[3];
    msn_cross(o->boresight, d, c);
    o->off_boresight = atan2(msn_norm(c), msn_dot(o->boresight, d));
    /* cos(off) = b.d / r, all in S: b turns with the joint rates only, d' is seen from S */
    const double b_dot[3] = {-sa * ce * k->alpha_dot - ca * se * k->epsilon_dot,
                             ca * ce * k->alpha_dot - sa * se * k->epsilon_dot,
                             -ce * k->epsilon_dot};
    o->beam_closing = o->range > 0 ? (msn_dot(b_dot, d) + msn_dot(o->boresight, dd)) / o->range -
                                         msn_dot(o->boresight, d) * o->range_rate /
                                             (o->range * o->range)
                                   : 0.0;
}

void msn_radar_roots(const msn_radar_params *p, const msn_los *los, double g[MSN_ROOT_COUNT])
{
    const double *d = los->d, r = los->range > 0 ? los->range : 1.0;
    const double h = hypot(d[0], d[1]), az_dz = fabs(d[2]);
    /* sin(|el| - dead) = (|d_z| cos dead - h sin dead) / r, no atan2 and no wrap */
    g[MSN_ROOT_DEAD_ANGLE] = (az_dz * cos(p->dead_elevation) - h * sin(p->dead_elevation)) / r;
    /* cos el sin(az_travel - |az|) = (d_x sin az_travel - |d_y| cos az_travel) / r: > 0 only
     * in front (d_x > 0) within the azimuth travel; zero on the vertical, where the elevation
     * term is negative, so the minimum has no spurious root there */
    double g_az = (d[0] * sin(p->az_travel) - fabs(d[1]) * cos(p->az_travel)) / r;
    double g_el = (h * sin(p->el_travel) - az_dz * cos(p->el_travel)) / r;
    g[MSN_ROOT_FIELD] = g_az < g_el ? g_az : g_el;
    g[MSN_ROOT_RANGE] = (p->range_max - los->range) / p->range_max;
    g[MSN_ROOT_BEAM] = msn_dot(los->boresight, d) / r - cos(p->beam_half_angle);
    g[MSN_ROOT_SHOOT] = (p->shoot_range - los->range) / p->shoot_range;
    g[MSN_ROOT_APPROACH] = los->beam_closing;
}

unsigned msn_radar_flags(const msn_radar_params *p, const msn_los *los)
{
    double g[MSN_ROOT_COUNT];
    msn_radar_roots(p, los, g);
    unsigned f = 0;
    for (int i = 0; i < MSN_ROOT_COUNT; i++)
        if (g[i] > 0) f |= 1u << i;
    return f;
}

int msn_radar_detectable(unsigned f)
{
    return (f & MSN_IN_BEAM) && (f & MSN_IN_RANGE) && (f & MSN_IN_FIELD) && !(f & MSN_IN_DEAD);
}
