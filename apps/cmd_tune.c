/* scansim tune TUNE.yaml [--out DIR] (placeholder while the tuner is written) */
#include "commands.h"

#include <stdio.h>

int cmd_tune(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "scansim tune: not built yet\n");
    return 2;
}
