/* scansim run SCENE [--set KEY=VALUE ...] [--out DIR] [--until T] [--engine simbody|bondgraph]
 * Runs a scene, with any key changed by --set (the checks of the file, scn_scene_set_text), and
 * writes DIR/timeseries.csv, DIR/events.csv, DIR/summary.json and
 * DIR/scene.resolved.yaml. Rows are written whole and flushed as they come, so a run that
 * fails leaves valid files up to the failure, and the summary says it failed and when.
 * SIGINT and SIGTERM stop the run at the next integrator step (scn_sim_request_stop): what
 * was computed is written, the summary says "interrupted" with the time reached, and the
 * exit code is 128 + the signal (130, 143). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "commands.h"
#include "run_args.h"
#include "render/draw.h"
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

/* The signal handler's view of the run: the program runs one simulation at a time. Set before
 * the handlers are installed and cleared after they are removed. */
static scn_sim *volatile running_sim;
static volatile sig_atomic_t caught_signal;

static void on_stop_signal(int sig)
{
    caught_signal = sig;
    scn_sim *sim = running_sim;
    if (sim) scn_sim_request_stop(sim); /* async-signal-safe: sets one flag */
}

/* Install (on) or restore (off) the SIGINT/SIGTERM handlers around a run. */
static void stop_signals(int on, struct sigaction old[2])
{
    static const int sigs[2] = {SIGINT, SIGTERM};
    for (int k = 0; k < 2; k++) {
        if (on) {
            struct sigaction sa;
            memset(&sa, 0, sizeof sa);
            sa.sa_handler = on_stop_signal;
            sigemptyset(&sa.sa_mask);
            sigaction(sigs[k], &sa, &old[k]);
        } else {
            sigaction(sigs[k], &old[k], NULL);
        }
    }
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
                "  scanner.png, aircraft.png, track.png (each can be turned off in the scene's output);\n"
                "  each table's units beside it: timeseries.units.csv, events.units.csv\n"
                "  --set KEY=VALUE  change one scene key before the run, with the file's checks; repeat\n"
                "                   for more. KEY is dotted: servo.azimuth.K_p=120, scanner.alpha_deg=10,\n"
                "                   aircraft.initial.position[2]=-3000, demand.azimuth.steps[0].t=0.1,\n"
                "                   demand.azimuth.type=scan ('scansim scene keys' lists every key)\n"
                "  --frames         also draw PNG frames into DIR/frames/ (docs/render.md); with\n"
                "  --fps F, --size WxH, --camera chase|closeup|tactical|split (output.frames_*)\n"
                "  --out DIR        default: the scene's output.dir\n"
                "  --until T        simulated end time (s); default: the scene's until\n"
                "  --engine NAME    simbody (the multibody plant) or bondgraph (the same model as one\n"
                "                   bond graph, solved by IDA; docs/validation.md); the scene's key\n"
                "                   engine, default simbody\n");
}

static int run_scene(int argc, char **argv)
{
    run_args args;
    int rc_args = run_args_parse(argc, argv, &args);
    if (!rc_args && args.help) {
        usage(stdout);
        run_args_free(&args);
        return 0;
    }
    if (rc_args == 2) usage(stderr);
    scn_error err;
    char msg[1024];
    const char *scene_path = args.scene_path, *out = args.out;
    double until = args.until;
    scn_scene *scene = rc_args ? NULL : scn_scene_load(scene_path, &err);
    if (!rc_args && !scene) {
        fprintf(stderr, "scansim run: %s\n", scn_error_format(&err, msg, sizeof msg));
        rc_args = 2;
    }
    if (!rc_args) rc_args = run_args_apply_sets(&args, scene);
    run_args_free(&args);
    if (rc_args) {
        scn_scene_free(scene);
        return rc_args;
    }
    if (until <= 0) until = scn_scene_until(scene);
    scn_outputs outs;
    scn_scene_outputs(scene, &outs);
    /* The drawing module and PLplot's first-time set-up (its cairo driver, pango, fontconfig)
     * load on a thread, on the other core, while the scene runs (render/draw.h). */
    if (outs.plots || outs.frames) rnd_draw_preload();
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

    struct sigaction old[2];
    caught_signal = 0;
    running_sim = sim;
    stop_signals(1, old);
    double w0 = now_s();
    int rc = scn_sim_run_until(sim, until, &err);
    double wall = now_s() - w0;
    running_sim = NULL; /* a signal from here on is only noted: the files are being finished */
    if (ctx.progress) fputc('\n', stderr);
    if (rc == SCN_ERR_INTERRUPTED)
        snprintf(msg, sizeof msg, "interrupted by %s at t = %.9g s",
                 caught_signal == SIGTERM ? "SIGTERM" : "SIGINT", scn_sim_time(sim));
    else if (rc) scn_error_format(&err, msg, sizeof msg);
    else msg[0] = '\0';
    long rows = scn_results_rows(res);
    scn_error cerr;
    char cmsg[1024];
    int crc = scn_results_close(res, sim, rc, msg, wall, &cerr);
    stop_signals(0, old);
    if (crc) fprintf(stderr, "scansim run: %s\n", scn_error_format(&cerr, cmsg, sizeof cmsg));
    if (rc == SCN_ERR_INTERRUPTED) {
        fprintf(stderr, "scansim run: %s (results so far are in %s/)\n", msg, dir);
        scn_sim_destroy(sim);
        return 128 + (caught_signal ? (int)caught_signal : SIGINT);
    }
    if (rc) fprintf(stderr, "scansim run: failed at t = %.6g s: %s (results so far are in %s/)\n",
                    scn_sim_time(sim), msg, dir);
    else if (!crc)
        printf("scansim run: %s: %.3f s simulated in %.3f s wall (%.1fx real time), %ld samples -> %s/\n",
               scene_path, scn_sim_time(sim), wall, wall > 0 ? scn_sim_time(sim) / wall : 0.0,
               rows, dir);
    scn_sim_destroy(sim);
    return rc || crc ? 1 : 0;
}

int cmd_run(int argc, char **argv)
{
    int rc = run_scene(argc, argv);
    rnd_draw_preload_wait(); /* a run that ended before its plots leaves no thread loading */
    return rc;
}
