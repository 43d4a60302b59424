/* Names of the Simbody engine's state components, for messages (state_names.c). Internal to
 * sim/. */
#ifndef SCANSIM_SIM_STATE_NAMES_H
#define SCANSIM_SIM_STATE_NAMES_H

#include <stddef.h>

/* Write into buf (size len) what state component i of the Simbody engine's CVODE state is
 * (engine_simbody.c: plant, azimuth servo, elevation servo, controls' states, then from y_e
 * the energy integrals), e.g. "azimuth servo: winding current (A)". Returns buf. */
const char *sim_state_name(int i, int y_e, char *buf, size_t len);

#endif
