/* scansim-study: the study commands, sweep and tune, that `scansim sweep|tune` becomes
 * (apps/study_exec.c). A program of its own so that only it links Open MPI, GSL and NLopt;
 * mpirun's ranks run `scansim sweep ...` as before and each becomes this program. */
#include "commands.h"

#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "sweep")) return cmd_sweep(argc - 1, argv + 1);
    if (argc >= 2 && !strcmp(argv[1], "tune")) return cmd_tune(argc - 1, argv + 1);
    fprintf(stderr, "usage: scansim-study sweep|tune ARGS... (run by 'scansim sweep' and 'scansim tune')\n");
    return 2;
}
