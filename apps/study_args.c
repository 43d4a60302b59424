/* The arguments and start shared by `scansim sweep` and `scansim tune` (study_args.h). */
#include "study_args.h"

#include <stdio.h>
#include <stdlib.h>

#include "study/std_run.h"

int study_parse_jobs(const char *cmd, const char *text, int max, int *jobs)
{
    char *end;
    long j = strtol(text, &end, 10);
    if (*end || end == text || j < 1 || j > max) {
        fprintf(stderr, "%s: -j needs a number of threads in 1..%d, got '%s'\n", cmd, max, text);
        return 2;
    }
    *jobs = (int)j;
    return 0;
}

int study_start_mpi(const char *cmd, int *mpi, int *rank, int *size)
{
    *mpi = std_mpi_launched(), *rank = 0, *size = 1;
    if (*mpi && !std_mpi_available()) {
        fprintf(stderr, "%s: started by mpirun, but this scansim was built without MPI\n", cmd);
        return 2;
    }
    if (*mpi && std_mpi_start(rank, size)) {
        fprintf(stderr, "%s: MPI_Init failed\n", cmd);
        return 1;
    }
    return 0;
}
