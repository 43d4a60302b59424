/* One classical RK4 step of the guidance states against a target track: the integrator the
 * mission tests use in place of the simulation's. */
#ifndef SCANSIM_TESTS_MISSION_GUIDANCE_RK4_H
#define SCANSIM_TESTS_MISSION_GUIDANCE_RK4_H

#include "mission/msn_guidance.h"
#include "mission/msn_target.h"

/* Advances gs from t by dt (dt may be negative). */
static inline void guidance_rk4(const msn_guidance_params *p, const msn_guidance_memory *m,
                                double t, double *gs, const msn_target *tg, double dt)
{
    double k[4][MSN_GS_COUNT], y[MSN_GS_COUNT];
    const double c[4] = {0, 0.5, 0.5, 1};
    for (int s = 0; s < 4; s++) {
        for (int i = 0; i < MSN_GS_COUNT; i++)
            y[i] = gs[i] + (s ? c[s] * dt * k[s - 1][i] : 0.0);
        msn_point pt;
        msn_target_eval(tg, t + c[s] * dt, &pt);
        msn_guidance_eval(p, m, t + c[s] * dt, y, &pt, k[s], NULL);
    }
    for (int i = 0; i < MSN_GS_COUNT; i++)
        gs[i] += dt / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
}

#endif
