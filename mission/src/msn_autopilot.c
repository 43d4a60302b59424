/* The aircraft's controls (see msn_autopilot.h). */
#include "scansim/units.h"
#include "mission/msn_autopilot.h"

#include <math.h>


double msn_wrap_pi(double a)
{
    a = fmod(a + SCN_PI, 2.0 * SCN_PI);
    if (a < 0) a += 2.0 * SCN_PI;
    return a - SCN_PI;
}

void msn_autopilot_loads(const msn_autopilot *ap, const msn_aircraft_state *s,
                         const msn_flight_demand *d, double F_c[3], double tau_c[3])
{
    const double phi = s->phi, th = s->theta, psi = s->psi;
    const double p = s->pqr[0], q = s->pqr[1], r = s->pqr[2];
    const double sph = sin(phi), cph = cos(phi), tth = tan(th), cth = cos(th);
    /* eta' = W omega, eta = (phi, theta, psi) */
    const double W[3][3] = {{1, sph * tth, cph * tth}, {0, cph, -sph}, {0, sph / cth, cph / cth}};
    const double eta[3] = {phi, th, psi};
    double eta_dot[3];
    for (int i = 0; i < 3; i++) eta_dot[i] = W[i][0] * p + W[i][1] * q + W[i][2] * r;
    const double I[3] = {ap->Ixx, ap->Iyy, ap->Izz};
    const double wn = ap->att_wn, z = ap->att_zeta;
    double Q[3];
    for (int i = 0; i < 3; i++) {
        double e = d->eta_d[i] - eta[i];
        if (i == 2) e = msn_wrap_pi(e);
        /* PD with the demand's rate and acceleration fed forward */
        Q[i] = I[i] * (d->eta_d_ddot[i] + wn * wn * e + 2.0 * z * wn * (d->eta_d_dot[i] - eta_dot[i]));
    }
    for (int j = 0; j < 3; j++) tau_c[j] = W[0][j] * Q[0] + W[1][j] * Q[1] + W[2][j] * Q[2];

    const double m = ap->mass, g = ap->g;
    const double kp = ap->pos_wn * ap->pos_wn, kd = 2.0 * ap->pos_zeta * ap->pos_wn;
    double F[3], mag = 0;
    for (int k = 0; k < 3; k++) {
        F[k] = m * (d->a_d[k] + kp * (d->x_d[k] - s->pos[k]) + kd * (d->v_d[k] - s->vel[k]));
        if (k == 2) F[k] -= m * g; /* holds the weight, like lift */
        mag += F[k] * F[k];
    }
    mag = sqrt(mag);
    const double limit = ap->n_max * m * (g > 0 ? g : 9.80665);
    const double scale = mag > limit ? limit / mag : 1.0;
    for (int k = 0; k < 3; k++) F_c[k] = F[k] * scale;
}
