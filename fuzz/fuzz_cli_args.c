/* Fuzz harness: the command line of `scansim run` (apps/run_args.c): the input is split at
 * newlines into arguments after "run"; a parse that succeeds has its --set KEY=VALUE applied
 * to a copy of the default scene (scn_scene_set_text: dotted keys, indices, _deg forms, YAML
 * values). Properties: the parser returns 0 or 2 and never points outside argv; a refused
 * --set leaves the scene as it was (the resolved text is unchanged). Messages go to stderr
 * (libFuzzer runs with -close_fd_mask=2). */
#include "fuzz_util.h"

#include "run_args.h"
#include "scansim/scansim.h"

#define MAX_ARGS 64

/* The resolved text of s (NULL on failure; free it). */
static char *resolved(const scn_scene *s)
{
    char path[512];
    fuzz_scratch(path, sizeof path, "cli.yaml");
    if (scn_scene_write(s, path, NULL)) return NULL;
    char *text = fuzz_read_file(path, NULL);
    unlink(path);
    return text;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char *argv[MAX_ARGS + 1] = {"run"};
    int argc = 1;
    for (char *p = text; argc < MAX_ARGS && p <= text + size;) {
        char *nl = memchr(p, '\n', (size_t)(text + size - p));
        if (nl) *nl = '\0';
        argv[argc++] = p;
        if (!nl) break;
        p = nl + 1;
    }
    argv[argc] = NULL;
    run_args a;
    int rc = run_args_parse(argc, argv, &a);
    FUZZ_CHECK(rc == 0 || rc == 2, "run_args_parse returned %d", rc);
    if (rc == 0 && !a.help) {
        FUZZ_CHECK(a.scene_path && a.nsets >= 0 && a.nsets < argc, "inconsistent parse");
        scn_scene *s = scn_scene_create_default();
        char *before = s ? resolved(s) : NULL;
        int set_rc = s ? run_args_apply_sets(&a, s) : 0;
        FUZZ_CHECK(set_rc == 0 || set_rc == 2, "apply_sets returned %d", set_rc);
        if (set_rc && a.nsets == 1 && before) { /* one refused set: nothing changed */
            char *after = resolved(s);
            FUZZ_CHECK(after && !strcmp(before, after), "a refused --set changed the scene");
            free(after);
        }
        free(before);
        scn_scene_free(s);
    }
    run_args_free(&a);
    free(text);
    return 0;
}
