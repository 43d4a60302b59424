/* Internal helpers of c_api/: not part of the public API. */
#ifndef SCANSIM_ERROR_INTERNAL_H
#define SCANSIM_ERROR_INTERNAL_H

#include "scansim/scansim.h"

/* Fill err (may be NULL) and return status, so callers can write
 * `return scn_error_set(err, SCN_ERR_INPUT, file, line, "key", "must be > 0");`. */
int scn_error_set(scn_error *err, int status, const char *file, int line, const char *field,
                  const char *fmt, ...) __attribute__((format(printf, 6, 7)));

#endif
