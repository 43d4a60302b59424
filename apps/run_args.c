/* The arguments of `scansim run`: see run_args.h. */
#include "run_args.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Add made[nmade] as the next set, typed by the user as "opt value". */
static void made(run_args *a, const char *opt, const char *value)
{
    snprintf(a->said[a->nmade], sizeof a->said[0], "%s%s%.100s", opt, value ? " " : "", value ? value : "");
    a->typed[a->nsets] = a->said[a->nmade];
    a->sets[a->nsets++] = a->made[a->nmade++];
}

int run_args_parse(int argc, char **argv, run_args *a)
{
    memset(a, 0, sizeof *a);
    a->sets = calloc(argc > 0 ? (size_t)argc + 2 : 1, sizeof *a->sets); /* --size makes two */
    a->typed = calloc(argc > 0 ? (size_t)argc + 2 : 1, sizeof *a->typed);
    if (!a->sets || !a->typed) {
        run_args_free(a);
        return 1;
    }
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            a->help = 1;
            return 0;
        } else if (!strcmp(arg, "--set") && i + 1 < argc) a->sets[a->nsets++] = argv[++i];
        else if (!strncmp(arg, "--set=", 6)) a->sets[a->nsets++] = arg + 6;
        else if (!strcmp(arg, "--frames") && a->nmade < 16) {
            snprintf(a->made[a->nmade], sizeof a->made[0], "output.frames=true");
            made(a, "--frames", NULL);
        } else if ((!strcmp(arg, "--fps") || !strcmp(arg, "--camera")) && i + 1 < argc && a->nmade < 16) {
            snprintf(a->made[a->nmade], sizeof a->made[0], "output.frames_%s=%.60s", arg + 2, argv[i + 1]);
            made(a, arg, argv[i + 1]);
            i++;
        } else if (!strcmp(arg, "--size") && i + 1 < argc && a->nmade < 15) {
            unsigned w = 0, h = 0;
            char tail;
            if (sscanf(argv[++i], "%ux%u%c", &w, &h, &tail) != 2) {
                fprintf(stderr, "scansim run: --size takes WIDTHxHEIGHT in pixels, got '%s'\n", argv[i]);
                return 2;
            }
            snprintf(a->made[a->nmade], sizeof a->made[0], "output.frames_width=%u", w);
            made(a, arg, argv[i]);
            snprintf(a->made[a->nmade], sizeof a->made[0], "output.frames_height=%u", h);
            made(a, arg, argv[i]);
        }
        else if (!strcmp(arg, "--out") && i + 1 < argc) a->out = argv[++i];
        else if (!strcmp(arg, "--until") && i + 1 < argc) {
            char *end;
            a->until = strtod(argv[++i], &end);
            if (*end || end == argv[i] || !(a->until > 0) || a->until > 1e300) {
                fprintf(stderr, "scansim run: --until must be a time > 0 (s), got '%s'\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(arg, "--engine") && i + 1 < argc) a->engine = argv[++i];
        else if (arg[0] != '-' && !a->scene_path) a->scene_path = arg;
        else {
            fprintf(stderr, "scansim run: unexpected argument '%s'\n", arg);
            return 2;
        }
    }
    if (!a->scene_path) {
        fprintf(stderr, "scansim run: no scene file given\n");
        return 2;
    }
    if (a->engine && a->nmade < 16) { /* --engine NAME is the scene's key engine: NAME, set last */
        snprintf(a->made[a->nmade], sizeof a->made[0], "engine=%.80s", a->engine);
        made(a, "--engine", a->engine);
    }
    return 0;
}

void run_args_free(run_args *a)
{
    if (!a) return;
    free(a->sets);
    free(a->typed);
    a->sets = NULL;
    a->typed = NULL;
    a->nsets = 0;
}

/* Apply one "KEY=VALUE" to scene. Returns 0, or 2 (bad usage or value) with a message naming
 * typed (the option the user gave, e.g. "--engine bondgrph") or, when NULL, --set arg. */
static int apply_set(scn_scene *scene, const char *arg, const char *typed)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg) {
        fprintf(stderr, "scansim run: --set takes KEY=VALUE, got '%s'\n", arg);
        return 2;
    }
    char key[256];
    snprintf(key, sizeof key, "%.*s", (int)(eq - arg), arg);
    scn_error err;
    char msg[1024];
    if (scn_scene_set_text(scene, key, eq + 1, &err)) {
        if (typed) fprintf(stderr, "scansim run: %s: %s\n", typed, scn_error_format(&err, msg, sizeof msg));
        else fprintf(stderr, "scansim run: --set %s: %s\n", arg, scn_error_format(&err, msg, sizeof msg));
        return 2;
    }
    return 0;
}

int run_args_apply_sets(const run_args *a, scn_scene *scene)
{
    for (int i = 0; i < a->nsets; i++) {
        int rc = apply_set(scene, a->sets[i], a->typed ? a->typed[i] : NULL);
        if (rc) return rc;
    }
    return 0;
}
