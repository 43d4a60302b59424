/* scansim scene keys [PREFIX] | default
 * keys:    every key (or those starting with PREFIX) of the scene format with its unit, its value in the default scene and
 *          what it means, made from the schema (scn_scene_key_info) so it cannot drift.
 * default: the default scene as a YAML scene file on stdout (it loads back). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "scansim/scansim.h"

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim scene keys [PREFIX]  list every scene key (or those starting with\n"
                "                                 PREFIX, e.g. servo.azimuth): unit, default, meaning\n"
                "       scansim scene default         print the default scene as YAML (it loads back)\n"
                "  keys are dotted paths as `scansim run SCENE --set KEY=VALUE` takes them;\n"
                "  an angle may also be given in degrees as KEY_deg; a vector's component as KEY[i];\n"
                "  a step of a steps demand as demand.AXIS.steps[i].t or .angle_deg.\n"
                "  Both print to stdout and write no file.\n");
}

/* "rad" -> "deg", "rad/s" -> "deg/s": the unit of an angle's _deg form. */
static void degree_unit(const char *unit, char *out, size_t len)
{
    if (!strncmp(unit, "rad", 3)) snprintf(out, len, "deg%s", unit + 3);
    else snprintf(out, len, "%s", unit);
}

static int list_keys(const char *prefix)
{
    scn_scene *d = scn_scene_create_default();
    if (!d) {
        fprintf(stderr, "scansim scene: out of memory\n");
        return 1;
    }
    int n = scn_scene_key_count();
    const size_t np = prefix ? strlen(prefix) : 0;
    int wkey = 3, wunit = 4, listed = 0;
    for (int i = 0; i < n; i++) {
        scn_key_info k;
        scn_scene_key_info(i, &k);
        if (strncmp(k.key, prefix ? prefix : "", np)) continue;
        int lk = (int)strlen(k.key), lu = (int)strlen(k.unit);
        if (lk > wkey) wkey = lk;
        if (lu > wunit) wunit = lu;
    }
    printf("%-*s  %-*s  %-22s  %s\n", wkey, "KEY", wunit, "UNIT", "DEFAULT", "MEANING");
    for (int i = 0; i < n; i++) {
        scn_key_info k;
        char value[1024], extra[600] = "";
        scn_error err;
        scn_scene_key_info(i, &k);
        if (strncmp(k.key, prefix ? prefix : "", np)) continue;
        listed++;
        if (scn_scene_get_text(d, k.key, value, sizeof value, &err)) snprintf(value, sizeof value, "?");
        if (!value[0]) snprintf(value, sizeof value, "\"\"");
        if (k.angle) {
            char du[32];
            degree_unit(k.unit, du, sizeof du);
            snprintf(extra, sizeof extra, " (or %s_deg in %s)", k.key, du);
        } else if (k.values[0])
            snprintf(extra, sizeof extra, " (one of: %s)", k.values);
        else if (!strcmp(k.kind, "steps"))
            snprintf(extra, sizeof extra, " (or one step: %s[i].t, %s[i].angle_deg)", k.key, k.key);
        printf("%-*s  %-*s  %-22s  %s%s\n", wkey, k.key, wunit, k.unit[0] ? k.unit : "-", value,
               k.doc, extra);
    }
    scn_scene_free(d);
    if (!listed) {
        fprintf(stderr, "scansim scene keys: no key starts with '%s'\n", prefix);
        return 2;
    }
    return 0;
}

/* The record of an allocation that failed here. */
static int nomem(scn_error *err)
{
    scn_error_clear(err);
    err->status = SCN_ERR_NOMEM;
    snprintf(err->message, sizeof err->message, "out of memory");
    return SCN_ERR_NOMEM;
}

/* scn_scene_write writes a file: write one in the temporary directory and copy it out. */
static int print_default(void)
{
    const char *tmp = getenv("TMPDIR");
    char path[1024];
    snprintf(path, sizeof path, "%s/scansim-default-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    int fd = mkstemp(path);
    if (fd < 0) {
        perror("scansim scene: cannot make a temporary file");
        return 1;
    }
    close(fd);
    scn_scene *d = scn_scene_create_default();
    scn_error err;
    char msg[1024];
    int rc = d ? scn_scene_write(d, path, &err) : nomem(&err);
    scn_scene_free(d);
    if (rc) {
        fprintf(stderr, "scansim scene: %s\n", scn_error_format(&err, msg, sizeof msg));
        remove(path);
        return 1;
    }
    FILE *f = fopen(path, "r");
    char buf[4096];
    size_t got;
    while (f && (got = fread(buf, 1, sizeof buf, f)) > 0) fwrite(buf, 1, got, stdout);
    if (f) fclose(f);
    remove(path);
    return f && fflush(stdout) == 0 ? 0 : 1;
}

int cmd_scene(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *what = argv[1];
    if (!strcmp(what, "--help") || !strcmp(what, "-h") || !strcmp(what, "help")) {
        usage(stdout);
        return 0;
    }
    const char *prefix = NULL;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        }
        if (!strcmp(what, "keys") && !prefix && argv[i][0] != '-') {
            prefix = argv[i];
            continue;
        }
        fprintf(stderr, "scansim scene %s: unexpected argument '%s'\n", what, argv[i]);
        return 2;
    }
    if (!strcmp(what, "keys")) return list_keys(prefix);
    if (!strcmp(what, "default")) return print_default();
    fprintf(stderr, "scansim scene: unknown subcommand '%s'\n", what);
    usage(stderr);
    return 2;
}
