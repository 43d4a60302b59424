/* scansim render RUN_DIR [--camera NAME] [--size WxH] [--fps F] [--out DIR] [--video]
 * Draws a saved run's frames again from RUN_DIR/timeseries.csv and events.csv into
 * DIR/frames/frame_000000.png ... (DIR defaults to RUN_DIR); --video assembles DIR/<scene>.mp4
 * with ffmpeg (exit 1 after the frames are written when ffmpeg is missing or fails). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "commands.h"
#include "render/replay.h"

extern char **environ;

/* The frame sizes rnd_frame_options_check accepts (pixels, each of width and height). */
enum { FRAME_MIN = 16, FRAME_MAX = 8192 };

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim render RUN_DIR [--camera NAME] [--size WxH] [--fps F] [--out DIR] "
                "[--video]\n"
                "  draws the frames of a saved run (RUN_DIR/timeseries.csv, events.csv) again\n"
                "  --camera NAME  chase (default), closeup, tactical or split\n"
                "  --size WxH     frame size in pixels, 16 to 8192 each (default 960x540)\n"
                "  --fps F        frames per simulated second (default 25)\n"
                "  --out DIR      write DIR/frames/ (default RUN_DIR)\n"
                "  --video        also assemble DIR/<scene>.mp4 with ffmpeg (exit 1, the frames kept,\n"
                "                 when ffmpeg is not installed or fails)\n");
}

/* Parses "WxH" (two whole numbers, nothing else). Returns 0, -1 when it is not of that form,
 * or -2 when a number is not in FRAME_MIN..FRAME_MAX. */
static int parse_size(const char *s, int *w, int *h)
{
    char *end;
    errno = 0;
    long a = strtol(s, &end, 10);
    if (end == s || (*end != 'x' && *end != 'X') || errno) return -1;
    const char *p = end + 1;
    long b = strtol(p, &end, 10);
    if (end == p || *end || errno) return -1;
    if (a < FRAME_MIN || b < FRAME_MIN || a > FRAME_MAX || b > FRAME_MAX) return -2;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

typedef struct progress_bar {
    int last;
} progress_bar;

static void on_progress(size_t done, size_t total, void *ud)
{
    progress_bar *b = ud;
    int pct = total ? (int)(100.0 * (double)done / (double)total) : 100;
    if (pct == b->last) return;
    b->last = pct;
    fprintf(stderr, "\r[%-25.*s] %3d%%", pct / 4, "#########################", pct);
    if (done == total) fputc('\n', stderr);
}

/* Whether an executable named name is on PATH. */
static int on_path(const char *name)
{
    const char *path = getenv("PATH");
    char buf[4096];
    while (path && *path) {
        size_t n = strcspn(path, ":");
        snprintf(buf, sizeof buf, "%.*s/%s", (int)n, path, name);
        if (n && access(buf, X_OK) == 0) return 1;
        path += n + (path[n] == ':');
    }
    return 0;
}

static int make_video(const char *dir, const char *scene, double fps)
{
    if (!on_path("ffmpeg")) { /* the video asked for is not made: a failure, the frames kept */
        fprintf(stderr,
                "scansim render: --video: no video made: ffmpeg is not installed (not on PATH); the "
                "frames are in %s/frames/ (install ffmpeg, e.g. apt-get install ffmpeg, and run again)\n",
                dir);
        return 1;
    }
    char rate[32], input[4200], output[4200];
    snprintf(rate, sizeof rate, "%g", fps);
    snprintf(input, sizeof input, "%s/frames/frame_%%06d.png", dir);
    char name[128];
    snprintf(name, sizeof name, "%s", scene);
    for (char *c = name; *c; c++) /* a scene name is a file name here */
        if (*c == '/' || *c == '\\') *c = '_';
    snprintf(output, sizeof output, "%s/%s.mp4", dir, name);
    char *argv[] = {"ffmpeg", "-loglevel", "error",   "-y",       "-framerate", rate,   "-i",
                    input,    "-c:v",      "libx264", "-pix_fmt", "yuv420p",    output, NULL};
    pid_t pid;
    if (posix_spawnp(&pid, "ffmpeg", NULL, NULL, argv, environ) != 0) {
        fprintf(stderr, "scansim render: --video: cannot start ffmpeg: %s\n", strerror(errno));
        return 1;
    }
    int status;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fprintf(stderr, "scansim render: --video: ffmpeg failed; the frames are in %s/frames/\n",
                dir);
        return 1;
    }
    printf("video: %s\n", output);
    return 0;
}

int cmd_render(int argc, char **argv)
{
    const char *run_dir = NULL, *out = NULL;
    int video = 0;
    rnd_frame_options o = rnd_frame_options_default();
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_value = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--video")) {
            video = 1;
        } else if (!strcmp(a, "--camera") || !strcmp(a, "--size") || !strcmp(a, "--fps") ||
                   !strcmp(a, "--out")) {
            if (!has_value) {
                fprintf(stderr, "scansim render: %s needs a value\n", a);
                return 2;
            }
            const char *v = argv[++i];
            if (!strcmp(a, "--camera") && rnd_camera_from_name(v, &o.camera) < 0) {
                fprintf(stderr,
                        "scansim render: --camera: unknown camera '%s' (chase, closeup, tactical, "
                        "split)\n",
                        v);
                return 2;
            }
            int sz = !strcmp(a, "--size") ? parse_size(v, &o.width, &o.height) : 0;
            if (sz == -1) {
                fprintf(stderr, "scansim render: --size: '%s' is not WxH (e.g. 960x540)\n", v);
                return 2;
            }
            if (sz == -2) {
                fprintf(stderr,
                        "scansim render: --size %s: the width and height must be positive, from %d to %d "
                        "pixels each (e.g. 960x540)\n",
                        v, FRAME_MIN, FRAME_MAX);
                return 2;
            }
            if (!strcmp(a, "--fps")) {
                char *end;
                o.fps = strtod(v, &end);
                if (end == v || *end) {
                    fprintf(stderr, "scansim render: --fps: '%s' is not a number\n", v);
                    return 2;
                }
            }
            if (!strcmp(a, "--out")) out = v;
        } else if (a[0] == '-') {
            fprintf(stderr, "scansim render: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (!run_dir) {
            run_dir = a;
        } else {
            fprintf(stderr, "scansim render: one RUN_DIR only ('%s' and '%s')\n", run_dir, a);
            return 2;
        }
    }
    if (!run_dir) {
        usage(stderr);
        return 2;
    }
    char err[1024];
    if (rnd_frame_options_check(&o, err, sizeof err) < 0) {
        fprintf(stderr, "scansim render: --%s\n", err);
        return 2;
    }
    if (!out) out = run_dir;
    rnd_run_info info;
    if (rnd_run_info_read(run_dir, &info, err, sizeof err) < 0) {
        fprintf(stderr, "scansim render: %s\n", err);
        return 2;
    }
    progress_bar bar = {-1};
    rnd_frame_stats st;
    int tty = isatty(STDERR_FILENO);
    if (rnd_replay(run_dir, out, &o, tty ? on_progress : NULL, &bar, &st, err, sizeof err) < 0) {
        if (tty && bar.last >= 0) fputc('\n', stderr);
        fprintf(stderr, "scansim render: %s\n", err);
        return 1;
    }
    printf("%ld frames (%s, %dx%d, %g fps) in %s/frames/: %.1f frames/s\n", st.frames,
           rnd_camera_name(o.camera), o.width, o.height, o.fps, out,
           st.wall_s > 0 ? st.frames / st.wall_s : 0.0);
    fflush(stdout);
    return video ? make_video(out, info.scene, o.fps) : 0;
}
