/* The modules below the public API return their own status codes, with the values of
 * scn_status so that a code passes through unchanged. These assertions make a drift a compile
 * error instead of a wrong message. */
#include "bondgraph/bg.h"
#include "plant_simbody/plant.h"
#include "scansim/scansim.h"

_Static_assert(PLANT_OK == SCN_OK, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_ARGUMENT == SCN_ERR_ARGUMENT, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_PARAMETER == SCN_ERR_PARAMETER, "plant status codes must equal scn_status");
_Static_assert(PLANT_ERR_PLANT == SCN_ERR_PLANT, "plant status codes must equal scn_status");
_Static_assert((int)BG_OK == (int)SCN_OK && (int)BG_ERR_ARGUMENT == (int)SCN_ERR_ARGUMENT && (int)BG_ERR_NOMEM == (int)SCN_ERR_NOMEM &&
                   (int)BG_ERR_IO == (int)SCN_ERR_IO && (int)BG_ERR_PARSE == (int)SCN_ERR_PARSE &&
                   (int)BG_ERR_INPUT == (int)SCN_ERR_INPUT && (int)BG_ERR_PARAMETER == (int)SCN_ERR_PARAMETER &&
                   (int)BG_ERR_SOLVER == (int)SCN_ERR_SOLVER && (int)BG_ERR_CALLBACK == (int)SCN_ERR_CALLBACK &&
                   (int)BG_ERR_STATE == (int)SCN_ERR_STATE,
               "bond-graph status codes must equal scn_status");
