/* Names of the Simbody engine's state components (the layout of engine_simbody.c and of
 * docs/c-api.md, "the state vector"), so that a solver failure can say which signal failed. */
#include "state_names.h"

#include <stdio.h>

#include "mission/msn_flight.h"
#include "plant_simbody/plant.h"
#include "servo/srv_axis.h"

static const char *const plant_names[PLANT_NY] = {
    "aircraft position north (m)", "aircraft position east (m)", "aircraft position down (m)",
    "aircraft heading psi (rad)", "aircraft elevation theta (rad)", "aircraft bank phi (rad)",
    "azimuth joint angle alpha (rad)", "elevation joint angle epsilon (rad)",
    "aircraft velocity north (m/s)", "aircraft velocity east (m/s)", "aircraft velocity down (m/s)",
    "aircraft body rate p (rad/s)", "aircraft body rate q (rad/s)", "aircraft body rate r (rad/s)",
    "azimuth joint rate alpha' (rad/s)", "elevation joint rate epsilon' (rad/s)"};

static const char *const servo_names[SRV_NSTATE] = {
    "error-amplifier integrator (V s)", "winding current (A)", "motor rate (rad/s)",
    "gearbox twist (rad)", "position integrator (V)", "bumpless-transfer state (V)"};

static const char *const plan_names[MSN_NPLAN] = {
    "flight plan: planned north (m)", "flight plan: planned east (m)", "flight plan: track heading (rad)"};

static const char *const energy_names[6] = {
    "energy: electrical input (J)", "energy: control work (J)", "energy: drag work (J)",
    "energy: disturbance work (J)", "energy: servo dissipation (J)", "energy: servo work on the bodies (J)"};

const char *sim_state_name(int i, int y_e, char *buf, size_t len)
{
    const int az = PLANT_NY, el = az + SRV_NSTATE, c = el + SRV_NSTATE;
    if (i >= 0 && i < az) snprintf(buf, len, "%s", plant_names[i]);
    else if (i >= az && i < c)
        snprintf(buf, len, "%s servo: %s", i < el ? "azimuth" : "elevation", servo_names[(i - az) % SRV_NSTATE]);
    else if (i >= c && i < c + MSN_NPLAN && i < y_e) snprintf(buf, len, "%s", plan_names[i - c]);
    else if (i >= c && i < y_e) snprintf(buf, len, "mission guidance state %d", i - c - MSN_NPLAN);
    else if (i >= y_e && i < y_e + 6) snprintf(buf, len, "%s", energy_names[i - y_e]);
    else snprintf(buf, len, "state %d", i);
    return buf;
}
