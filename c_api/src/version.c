/* Version and status-name functions of the public API. */
#include "scansim/scansim.h"

#define SCN_STR2(x) #x
#define SCN_STR(x) SCN_STR2(x)

const char *scn_version(void)
{
    return SCN_STR(SCN_VERSION_MAJOR) "." SCN_STR(SCN_VERSION_MINOR) "." SCN_STR(SCN_VERSION_PATCH);
}

int scn_version_number(void) { return SCN_VERSION_NUMBER; }

const char *scn_status_name(int status)
{
    switch (status) {
    case SCN_OK: return "SCN_OK";
    case SCN_ERR_ARGUMENT: return "SCN_ERR_ARGUMENT";
    case SCN_ERR_NOMEM: return "SCN_ERR_NOMEM";
    case SCN_ERR_IO: return "SCN_ERR_IO";
    case SCN_ERR_PARSE: return "SCN_ERR_PARSE";
    case SCN_ERR_INPUT: return "SCN_ERR_INPUT";
    case SCN_ERR_PARAMETER: return "SCN_ERR_PARAMETER";
    case SCN_ERR_SOLVER: return "SCN_ERR_SOLVER";
    case SCN_ERR_CALLBACK: return "SCN_ERR_CALLBACK";
    case SCN_ERR_PLANT: return "SCN_ERR_PLANT";
    case SCN_ERR_STATE: return "SCN_ERR_STATE";
    case SCN_ERR_INTERRUPTED: return "SCN_ERR_INTERRUPTED";
    case SCN_ERR_INTERNAL: return "SCN_ERR_INTERNAL";
    default: return "SCN_UNKNOWN";
    }
}
