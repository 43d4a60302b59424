/* The arguments of `scansim run` (apps/run_args.c), parsed apart from the run so that they can
 * be tested and fuzzed on their own (fuzz/fuzz_cli_args.c). */
#ifndef SCANSIM_APPS_RUN_ARGS_H
#define SCANSIM_APPS_RUN_ARGS_H

#include "scansim/scansim.h"

typedef struct run_args {
    const char *scene_path;  /* the scene file (points into argv) */
    const char *out;         /* --out DIR, or NULL: the scene's output.dir */
    const char *engine;      /* --engine NAME (simbody, bondgraph), or NULL: the scene's */
    double until;            /* --until T (s), or 0: the scene's until */
    const char **sets;       /* the --set KEY=VALUE arguments in order (point into argv, or
                                into made[] for --frames, --fps, --size and --camera) */
    const char **typed;      /* per set: the option the user typed when it is not --set
                                ("--engine bondgrph", into said[]), else NULL; messages name it */
    int nsets;
    char made[16][96];       /* the --set texts the frame options become */
    char said[16][128];      /* and the options they came from */
    int nmade;
    int help;                /* --help or -h was given */
} run_args;

/* Parse argv[1..argc-1] into a. Returns 0 (a->help may be set), 1 when out of memory, or 2 for
 * bad usage with a message on stderr (the caller prints the usage). Free with run_args_free. */
int run_args_parse(int argc, char **argv, run_args *a);

/* Free what run_args_parse allocated; safe on a zeroed or NULL a. */
void run_args_free(run_args *a);

/* Apply every --set to scene, in order, with the file's checks. Returns 0, or 2 with a
 * message on stderr naming the argument and the key. */
int run_args_apply_sets(const run_args *a, scn_scene *scene);

#endif
