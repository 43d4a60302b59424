/* scansim run SCENE [--set KEY=VALUE ...] [--out DIR] [--until T] [--engine simbody|bondgraph]
 * Runs a scene, with any key changed by --set (the checks of the file, scn_scene_set_text), and
 * writes DIR/timeseries.csv, DIR/events.csv, DIR/summary.json and
 * DIR/scene.resolved.yaml. Rows are written whole and flushed as they come, so a run that
 * fails leaves valid files up to the failure, and the summary says it failed and when. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "commands.h"
#include "scansim/scansim.h"

typedef struct run_ctx {
    double until;
    int progress;         /* draw a progress bar on stderr */
    int last_percent;
} run_ctx;

/* The progress bar (the results are written by the library: scn_sim_set_results). */
static int observe(const scn_sensors *s, void *ud)
{
    run_ctx *c = ud;
    int pct = (int)(100.0 * s->t / c->until);
    if (pct != c->last_percent) {
        c->last_percent = pct;
        fprintf(stderr, "\r[%-25.*s] %3d%%  t = %.3f s", pct / 4, "#########################", pct, s->t);
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim run SCENE [--set KEY=VALUE ...] [--frames [--fps F] [--size WxH] [--camera C]]\n"
                "                   [--out DIR] [--until T] [--engine simbody|bondgraph]\n"
                "  runs the scene file SCENE and writes into DIR: scene.resolved.yaml (every value used),\n"
                "  timeseries.csv (one row per output sample), events.csv, summary.json and the plots\n"
                "  scanner.png, aircraft.png, track.png (each can be turned off in the scene's output)\n"
                "  --set KEY=VALUE  change one scene key before the run, with the file's checks; repeat\n"
                "                   for more. KEY is dotted: servo.azimuth.K_p=120, scanner.alpha_deg=10,\n"
                "                   aircraft.initial.position[2]=-3000, demand.azimuth.steps[0].t=0.1,\n"
                "                   demand.azimuth.type=scan ('scansim scene keys' lists every key)\n"
                "  --frames         also draw PNG frames into DIR/frames/ (docs/render.md); with\n"
                "  --fps F, --size WxH, --camera chase|closeup|tactical|split (output.frames_*)\n"
                "  --out DIR        default: the scene's output.dir\n"
                "  --until T        simulated end time (s); default: the scene's until\n");
}

/* Apply one "KEY=VALUE" to scene. Returns 0, or 2 (bad usage or value) with a message. */
static int apply_set(scn_scene *scene, const char *arg)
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
        fprintf(stderr, "scansim run: --set %s: %s\n", arg, scn_error_format(&err, msg, sizeof msg));
        return 2;
    }
    return 0;
}

int cmd_run(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL, *engine = NULL;
    double until = 0;
    /* the --set arguments in order; --frames, --fps, --size and --camera become --set too */
    const char **sets = calloc((size_t)argc + 2, sizeof *sets);
    char made[16][96];
    int nsets = 0, nmade = 0;
    if (!sets) return 1;
    int rc_args = 0;
    for (int i = 1; i < argc && !rc_args; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            free(sets);
            return 0;
        } else if (!strcmp(argv[i], "--set") && i + 1 < argc) sets[nsets++] = argv[++i];
        else if (!strncmp(argv[i], "--set=", 6)) sets[nsets++] = argv[i] + 6;
        else if (!strcmp(argv[i], "--frames") && nmade < 16) {
            snprintf(made[nmade], sizeof made[0], "output.frames=true");
            sets[nsets++] = made[nmade++];
        } else if ((!strcmp(argv[i], "--fps") || !strcmp(argv[i], "--camera")) && i + 1 < argc && nmade < 16) {
            snprintf(made[nmade], sizeof made[0], "output.frames_%s=%.60s", argv[i] + 2, argv[i + 1]);
            sets[nsets++] = made[nmade++];
            i++;
        } else if (!strcmp(argv[i], "--size") && i + 1 < argc && nmade < 15) {
            unsigned w = 0, h = 0;
            char tail;
            if (sscanf(argv[++i], "%ux%u%c", &w, &h, &tail) != 2) {
                fprintf(stderr, "scansim run: --size takes WIDTHxHEIGHT in pixels, got '%s'\n", argv[i]);
                rc_args = 2;
            } else {
                snprintf(made[nmade], sizeof made[0], "output.frames_width=%u", w);
                sets[nsets++] = made[nmade++];
                snprintf(made[nmade], sizeof made[0], "output.frames_height=%u", h);
                sets[nsets++] = made[nmade++];
            }
        }
        else if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--until") && i + 1 < argc) {
            char *end;
            until = strtod(argv[++i], &end);
            if (*end || !(until > 0)) {
                fprintf(stderr, "scansim run: --until must be a time > 0 (s), got '%s'\n", argv[i]);
                rc_args = 2;
            }
        } else if (!strcmp(argv[i], "--engine") && i + 1 < argc) engine = argv[++i];
        else if (argv[i][0] != '-' && !scene_path) scene_path = argv[i];
        else {
            fprintf(stderr, "scansim run: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            rc_args = 2;
        }
    }
    if (!rc_args && !scene_path) {
        usage(stderr);
        rc_args = 2;
    }
    scn_error err;
    char msg[1024];
    scn_scene *scene = rc_args ? NULL : scn_scene_load(scene_path, &err);
    if (!rc_args && !scene) {
        fprintf(stderr, "scansim run: %s\n", scn_error_format(&err, msg, sizeof msg));
        rc_args = 2;
    }
    for (int i = 0; !rc_args && i < nsets; i++) rc_args = apply_set(scene, sets[i]);
    if (!rc_args && engine) { /* --engine NAME is the scene's key engine: NAME */
        char set[96];
        snprintf(set, sizeof set, "engine=%.80s", engine);
        rc_args = apply_set(scene, set);
    }
    free(sets);
    if (rc_args) {
        scn_scene_free(scene);
        return rc_args;
    }
    if (until <= 0) until = scn_scene_until(scene);
    scn_outputs outs;
    scn_scene_outputs(scene, &outs);
    scn_results *res = scn_results_open(scene, out, &err);
    if (!res) {
        fprintf(stderr, "scansim run: %s\n", scn_error_format(&err, msg, sizeof msg));
        scn_scene_free(scene);
        return 1;
    }
    char dir[512];
    snprintf(dir, sizeof dir, "%s", scn_results_dir(res));
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!sim) {
        fprintf(stderr, "scansim run: %s\n", scn_error_format(&err, msg, sizeof msg));
        scn_results_close(res, NULL, SCN_ERR_PARAMETER, msg, 0.0, NULL);
        return 2;
    }
    run_ctx ctx = {.until = until, .progress = isatty(STDERR_FILENO), .last_percent = -1};
    scn_sim_set_results(sim, res);
    if (ctx.progress) scn_sim_set_observer(sim, observe, &ctx);

    double w0 = now_s();
    int rc = scn_sim_run_until(sim, until, &err);
    double wall = now_s() - w0;
    if (ctx.progress) fputc('\n', stderr);
    if (rc) scn_error_format(&err, msg, sizeof msg);
    else msg[0] = '\0';
    long rows = scn_results_rows(res);
    scn_error cerr;
    char cmsg[1024];
    int crc = scn_results_close(res, sim, rc, msg, wall, &cerr);
    if (crc) fprintf(stderr, "scansim run: %s\n", scn_error_format(&cerr, cmsg, sizeof cmsg));
    if (rc) fprintf(stderr, "scansim run: failed at t = %.6g s: %s (results so far are in %s/)\n",
                    scn_sim_time(sim), msg, dir);
    else
        printf("scansim run: %s: %.3f s simulated in %.3f s wall (%.1fx real time), %ld samples -> %s/\n",
               scene_path, scn_sim_time(sim), wall, wall > 0 ? scn_sim_time(sim) / wall : 0.0,
               rows, dir);
    scn_sim_destroy(sim);
    return rc || crc ? 1 : 0;
}
