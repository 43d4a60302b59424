/* The modules below the public API return their own status codes, with the values of
 * scn_status so that a code passes through unchanged. These assertions make a drift a compile
 * error instead of a wrong message. */
#include "plant_simbody/plant.h"
#include "scansim/scansim.h"

_Static_assert(PLANT_OK == SCN_OK, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_ARGUMENT == SCN_ERR_ARGUMENT, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_PARAMETER == SCN_ERR_PARAMETER, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_PLANT == SCN_ERR_PLANT, "plant status codes must equal scn_status");
