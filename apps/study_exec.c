/* scansim sweep|tune: run by the study program, scansim-study (apps/study_main.c), which this
 * process becomes (execv, as git runs its subcommands). The study commands need Open MPI, GSL
 * and NLopt; linked into scansim they cost every command their loading and start-up (the
 * libraries' mapping, page faults and constructors: ~10 ms of a `scansim run`). The process
 * stays the same (pid, environment, open files), so mpirun's ranks and signals are unchanged.
 * scansim-study is in libexec/scansim/ beside bin/: the build tree's <build>/libexec/scansim/,
 * an install's <libexecdir>/scansim/. */
#define _DEFAULT_SOURCE /* readlink */
#include "commands.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef SCANSIM_BIN_TO_LIBEXEC /* the installed bin/ to libexec/, relative */
#define SCANSIM_BIN_TO_LIBEXEC "../libexec"
#endif
#define STUDY_PROGRAM "scansim-study"

int cmd_study(int argc, char **argv)
{
    char dir[1024];
    ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 1);
    if (n <= 0 || (size_t)n >= sizeof dir - 1) {
        fprintf(stderr, "scansim %s: cannot find this program's directory (/proc/self/exe)\n", argv[0]);
        return 1;
    }
    dir[n] = '\0';
    char *slash = strrchr(dir, '/');
    if (slash) *slash = '\0';
    /* an installed program's bin/ to libexec/; a built program's bin/ beside libexec/ */
    static const char bin_to_libexec[] = "/" SCANSIM_BIN_TO_LIBEXEC;
    const char *const rel[] = {bin_to_libexec, "/../libexec"};
    char path[1200];
    char **args = malloc(sizeof *args * ((size_t)argc + 2));
    if (!args) {
        fprintf(stderr, "scansim %s: out of memory\n", argv[0]);
        return 1;
    }
    args[0] = STUDY_PROGRAM;
    for (int i = 0; i < argc; i++) args[i + 1] = argv[i];
    args[argc + 1] = NULL;
    int why = ENOENT;
    char tried[2600] = "";
    for (size_t k = 0; k < sizeof rel / sizeof rel[0]; k++) {
        if (k > 0 && !strcmp(rel[k], rel[0])) continue; /* the same layout twice */
        snprintf(path, sizeof path, "%s%s/scansim/" STUDY_PROGRAM, dir, rel[k]);
        fflush(NULL);
        execv(path, args); /* returns only on failure */
        if (errno != ENOENT || why == ENOENT) why = errno;
        size_t used = strlen(tried);
        snprintf(tried + used, sizeof tried - used, "%s%.1200s", used ? ", " : "", path);
    }
    fprintf(stderr, "scansim %s: cannot run %s (tried %s): %s\n", argv[0], STUDY_PROGRAM, tried,
            strerror(why));
    free(args);
    return 1;
}
