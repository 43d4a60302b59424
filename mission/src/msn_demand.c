/* The scanner's demand generators (see msn_demand.h). */
#include "scansim/units.h"
#include "mission/msn_demand.h"

#include <math.h>


void msn_axis_demand_at(const msn_axis_demand *d, int taken, double t, double *theta_d,
                        double *rate)
{
    *rate = 0.0;
    switch (d->type) {
    case MSN_DEMAND_FIXED: *theta_d = d->angle; break;
    case MSN_DEMAND_STEPS: *theta_d = taken == 0 ? d->angle : d->steps[taken - 1].angle; break;
    case MSN_DEMAND_SCAN: {
        double w = 2.0 * SCN_PI * d->frequency, env = 1.0, env_dot = 0.0;
        if (d->ramp > 0 && t < d->ramp) { /* half-cosine envelope: smooth in rate */
            env = 0.5 * (1.0 - cos(SCN_PI * t / d->ramp));
            env_dot = 0.5 * SCN_PI / d->ramp * sin(SCN_PI * t / d->ramp);
        }
        double sn = sin(w * t + d->phase), cs = cos(w * t + d->phase);
        *theta_d = d->center + env * d->amplitude * sn;
        *rate = d->amplitude * (env * w * cs + env_dot * sn);
        break;
    }
    }
}

double msn_axis_next_step(const msn_axis_demand *d, int taken)
{
    return d->type == MSN_DEMAND_STEPS && taken < d->nsteps ? d->steps[taken].t : HUGE_VAL;
}

void msn_cardan_matrix(double psi, double theta, double phi, double R[9])
{
    double cps = cos(psi), sps = sin(psi), cth = cos(theta), sth = sin(theta), cph = cos(phi),
           sph = sin(phi);
    R[0] = cps * cth; R[1] = cps * sth * sph - sps * cph; R[2] = cps * sth * cph + sps * sph;
    R[3] = sps * cth; R[4] = sps * sth * sph + cps * cph; R[5] = sps * sth * cph - cps * sph;
    R[6] = -sth;      R[7] = cth * sph;                   R[8] = cth * cph;
}

void msn_boresight(const double R[9], double alpha, double epsilon, double b[3])
{
    double ca = cos(alpha), sa = sin(alpha), ce = cos(epsilon), se = sin(epsilon);
    double bS[3] = {ca * ce, sa * ce, -se};
    for (int i = 0; i < 3; i++) b[i] = R[3 * i] * bS[0] + R[3 * i + 1] * bS[1] + R[3 * i + 2] * bS[2];
}

double msn_angle_between(const double a[3], const double b[3])
{
    double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    double cx[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return atan2(sqrt(cx[0] * cx[0] + cx[1] * cx[1] + cx[2] * cx[2]), c);
}

void msn_hold_demand(double psi, double theta, double phi, const double pqr[3],
                     const double dir[3], double th_d[2], double rate[2])
{
    double R[9];
    msn_cardan_matrix(psi, theta, phi, R);
    double d[3], dd[3];
    const double *w = pqr;
    for (int i = 0; i < 3; i++) d[i] = R[0 + i] * dir[0] + R[3 + i] * dir[1] + R[6 + i] * dir[2];
    dd[0] = -(w[1] * d[2] - w[2] * d[1]);
    dd[1] = -(w[2] * d[0] - w[0] * d[2]);
    dd[2] = -(w[0] * d[1] - w[1] * d[0]);
    double h2 = d[0] * d[0] + d[1] * d[1], h = sqrt(h2);
    th_d[0] = atan2(d[1], d[0]);
    rate[0] = h2 > 0 ? (d[0] * dd[1] - d[1] * dd[0]) / h2 : 0.0;
    double hdot = h > 0 ? (d[0] * dd[0] + d[1] * dd[1]) / h : 0.0;
    th_d[1] = atan2(-d[2], h);
    rate[1] = (h * -dd[2] - (-d[2]) * hdot) / (h2 + d[2] * d[2]);
}
