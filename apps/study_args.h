/* What `scansim sweep` and `scansim tune` parse and start alike (apps/study_args.c): the -j
 * thread count and the MPI start when mpirun launched the program. */
#ifndef SCANSIM_APPS_STUDY_ARGS_H
#define SCANSIM_APPS_STUDY_ARGS_H

/* Parse text as a thread count in 1..max into *jobs. Returns 0, or 2 with a message on stderr
 * naming cmd ("scansim sweep"). */
int study_parse_jobs(const char *cmd, const char *text, int max, int *jobs);

/* Start MPI if mpirun launched this process: *mpi 1 then, with this process's *rank and the
 * world's *size (else 0, 0 and 1). Returns 0, 2 (launched by mpirun but built without MPI) or
 * 1 (MPI_Init failed), with a message on stderr naming cmd. */
int study_start_mpi(const char *cmd, int *mpi, int *rank, int *size);

#endif
