/* Built without MPI (the package was missing at configure time): the MPI entry points say so. */
#include "study/std_run.h"
#include "study/std_tune.h"

#include <stdio.h>
#include <string.h>

int std_mpi_available(void) { return 0; }

int std_mpi_start(int *rank, int *size)
{
    *rank = 0;
    *size = 1;
    return 0;
}

void std_mpi_stop(void) {}

int std_sweep_run_mpi(const std_sweep *sw, const std_run_options *opt, std_run_report *report,
                      char *err, size_t errlen)
{
    (void)sw;
    (void)opt;
    (void)report;
    snprintf(err, errlen, "scansim was built without MPI (install libopenmpi-dev and reconfigure)");
    return -1;
}

int std_tune_run_mpi(const std_tune *t, const std_tune_options *opt, std_tune_result *res, char *err,
                     size_t errlen)
{
    (void)t;
    (void)opt;
    memset(res, 0, sizeof *res);
    snprintf(err, errlen, "scansim was built without MPI (install libopenmpi-dev and reconfigure)");
    return -1;
}
