/* The servo rig (servo/rig) as the bond-graph tests run it: one axis with its default
 * parameters on the rigid load of docs/servo.md, CVODE at rtol 1e-10, samples every ms. */
#ifndef SCANSIM_TESTS_BG_RIG_H
#define SCANSIM_TESTS_BG_RIG_H

#include <string.h>

#include "servo/rig/srv_rig.h"
#include "servo/srv_params.h"

/* A rig set-up for the azimuth (elevation = 0) or elevation axis with parameters p (filled
 * here), from rest, to t_end, driven by demand(user). */
static inline srv_rig_config bgt_rig_config(srv_params *p, int elevation, double t_end,
                                            srv_rig_demand_fn demand, void *user)
{
    if (elevation)
        srv_params_default_elevation(p);
    else
        srv_params_default_azimuth(p);
    srv_rig_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.p = p;
    cfg.J_L = elevation ? srv_load_inertia_elevation() : srv_load_inertia_azimuth();
    cfg.t_end = t_end;
    cfg.dt_out = 1e-3;
    cfg.rtol = 1e-10;
    cfg.atol = 1e-12;
    cfg.demand = demand;
    cfg.user = user;
    return cfg;
}

#endif
