/* scansim run SCENE [--out DIR] [--until T] [--engine simbody]
 * Runs a scene and writes DIR/timeseries.csv, DIR/events.csv, DIR/summary.json and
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
    fprintf(to, "usage: scansim run SCENE [--out DIR] [--until T] [--engine simbody]\n"
                "  writes DIR/timeseries.csv, events.csv, summary.json, scene.resolved.yaml and\n"
                "  scanner.png, aircraft.png, track.png (each can be turned off in the scene's output)\n"
                "  DIR defaults to the scene's output.dir; T to the scene's until (s)\n");
}

int cmd_run(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL, *engine = "simbody";
    double until = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--until") && i + 1 < argc) {
            char *end;
            until = strtod(argv[++i], &end);
            if (*end || !(until > 0)) {
                fprintf(stderr, "scansim run: --until must be a time > 0 (s), got '%s'\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(argv[i], "--engine") && i + 1 < argc) engine = argv[++i];
        else if (argv[i][0] != '-' && !scene_path) scene_path = argv[i];
        else {
            fprintf(stderr, "scansim run: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (!scene_path) {
        usage(stderr);
        return 2;
    }
    if (strcmp(engine, "simbody")) {
        fprintf(stderr, "scansim run: engine '%s' is not available (only 'simbody' so far)\n", engine);
        return 2;
    }
    scn_error err;
    char msg[1024];
    scn_scene *scene = scn_scene_load(scene_path, &err);
    if (!scene) {
        fprintf(stderr, "scansim run: %s\n", scn_error_format(&err, msg, sizeof msg));
        return 2;
    }
    if (until <= 0) until = scn_scene_until(scene);
    scn_outputs outs;
    scn_scene_outputs(scene, &outs);
    if (outs.frames)
        fprintf(stderr, "scansim run: output.frames: PNG frames need the renderer, which is not "
                        "built yet; no frames are written\n");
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
