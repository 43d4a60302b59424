/* Frame renderer benchmark: a synthetic pursuit (the aircraft turning and banking, the scanner
 * sweeping, a target crossing) drawn at 960x540.
 * 1. end to end, each camera, default options: frames per second from open to close, and the
 *    medians of the stages (draw = OpenGL until glFinish, read-back = copy to the encoder's
 *    buffer, overlay = cairo, encode = PNG + file, the last two in the worker threads);
 * 2. the chase camera with 1, 2 and 3 encoder threads;
 * 3. PNG encoding of the frames just drawn for zlib levels and filters: median CPU ms of the
 *    encoding thread (CPU time, not wall time, so that other work on the machine does not
 *    blur the comparison) and mean size. */
#define _XOPEN_SOURCE 700 /* nftw */
#include <ftw.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench_clock.h"
#include "render/frames.h"
#include "render/png.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static rnd_frame_state pursuit_state(int i, double fps)
{
    static const double r_S[3] = {5.8, 0.0, 0.4};
    double t = i / fps, psi = 0.3 + 0.12 * t;
    double pos[3] = {2000.0 * sin(0.12 * t) / 0.12 * 0.125,
                     2000.0 * (1 - cos(0.12 * t)) / 0.12 * 0.125, -5000.0};
    rnd_frame_state s = rnd_frame_state_default();
    s.t = t;
    rnd_frame_state_set_poses(&s, psi, 0.05, 0.6 * sin(0.3 * t), pos,
                              0.9 * sin(2 * M_PI * 0.25 * t), 0.15 * sin(2 * M_PI * 0.5 * t), r_S);
    s.alpha_d = 0.9 * sin(2 * M_PI * 0.25 * t);
    s.epsilon_d = 0.15 * sin(2 * M_PI * 0.5 * t);
    s.mode_az = s.mode_el = RND_MODE_POSITION;
    s.has_target = 1;
    s.target_N[0] = 9000.0 + 200.0 * t;
    s.target_N[1] = 3000.0 - 150.0 * t;
    s.target_N[2] = -5400.0;
    double d[3] = {s.target_N[0] - s.p_S[0], s.target_N[1] - s.p_S[1], s.target_N[2] - s.p_S[2]};
    s.range = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    s.pointing_error = 0.001 * (1 + sin(t));
    s.phase = "SEARCH";
    return s;
}

/* CPU time of the process (all threads, llvmpipe's included), s. */
static double cpu_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
           1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

static double last_cpu_ms; /* CPU per frame of the last run */

static int run(const char *dir, rnd_camera cam, int threads, int frames, rnd_frame_stats *st)
{
    double c0 = cpu_s();
    rnd_frame_options o = rnd_frame_options_default();
    o.camera = cam;
    o.threads = threads;
    char err[512];
    rnd_frames *w = rnd_frames_open(dir, &o, err, sizeof err);
    if (!w) {
        fprintf(stderr, "render_bench_frames: %s\n", err);
        return -1;
    }
    for (int i = 0; i < frames; i++) {
        rnd_frame_state s = pursuit_state(i, o.fps);
        if (rnd_frames_add(w, &s) < 0) break;
    }
    if (rnd_frames_close(w, st, err, sizeof err) < 0) {
        fprintf(stderr, "render_bench_frames: %s\n", err);
        return -1;
    }
    last_cpu_ms = 1e3 * (cpu_s() - c0) / frames;
    return 0;
}

static void print_row(const char *name, const rnd_frame_stats *st)
{
    printf("  %-10s %6.1f fps  draw %5.2f  read-back %4.2f  overlay %4.2f  encode %5.2f ms;"
           "  CPU %5.2f ms/frame\n",
           name, st->frames / st->wall_s, st->draw_ms, st->readback_ms, st->overlay_ms,
           st->encode_ms, last_cpu_ms);
}

/* Frame k of dir as BGRX (what the encoder gets). */
static uint8_t *load_bgrx(const char *dir, int k, int *w, int *h)
{
    char p[700];
    snprintf(p, sizeof p, "%s/frames/frame_%06d.png", dir, k);
    png_image im;
    memset(&im, 0, sizeof im);
    im.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&im, p)) return NULL;
    im.format = PNG_FORMAT_BGRA;
    uint8_t *px = malloc(PNG_IMAGE_SIZE(im));
    if (!px || !png_image_finish_read(&im, NULL, px, 0, NULL)) {
        free(px);
        png_image_free(&im);
        return NULL;
    }
    *w = (int)im.width;
    *h = (int)im.height;
    return px;
}

/* CPU time of the calling thread, s. */
static double thread_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long file_size(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

int main(int argc, char **argv)
{
    int frames = 250, keep = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--keep"))
            keep = 1;
        else
            frames = atoi(argv[i]);
    }
    if (frames < 10) frames = 10;
    char dir[] = "/tmp/scansim_render_bench_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("render_bench_frames: mkdtemp");
        return 1;
    }
    printf("render_bench_frames: %d frames of 960x540 per run, default options (2 encoder threads, "
           "zlib level 1, no filter), into %s\n",
           frames, dir);
    printf("1. end to end (open to close), stage medians\n");
    rnd_frame_stats st;
    char sub[600];
    for (int c = 0; c < RND_CAMERA_COUNT; c++) {
        snprintf(sub, sizeof sub, "%s/%s", dir, rnd_camera_name((rnd_camera)c));
        if (run(sub, (rnd_camera)c, 2, frames, &st) < 0) return 1;
        print_row(rnd_camera_name((rnd_camera)c), &st);
    }
    printf("2. chase camera, encoder threads\n");
    for (int th = 1; th <= 3; th++) {
        snprintf(sub, sizeof sub, "%s/threads", dir);
        if (run(sub, RND_CAMERA_CHASE, th, frames, &st) < 0) return 1;
        char name[16];
        snprintf(name, sizeof name, "%d thread%s", th, th > 1 ? "s" : "");
        print_row(name, &st);
    }
    printf("3. PNG encoding of 8 chase and 8 tactical frames (one thread): median CPU ms, mean KiB\n");
    printf("  level \\ filter    none         sub          up           paeth\n");
    static const int levels[] = {0, 1, 2, 3, 6, 9}, filters[] = {0, 1, 2, 4};
    uint8_t *img[16];
    int w = 0, h = 0, n = 0;
    for (int c = 0; c < 2; c++) {
        snprintf(sub, sizeof sub, "%s/%s", dir, c ? "tactical" : "chase");
        for (int k = 0; k < 8; k++)
            img[n++] = load_bgrx(sub, k * (frames / 8), &w, &h);
    }
    for (int i = 0; i < n; i++)
        if (!img[i]) {
            fprintf(stderr, "render_bench_frames: cannot read a frame back\n");
            return 1;
        }
    char out[700], err[256];
    snprintf(out, sizeof out, "%s/probe.png", dir);
    for (size_t li = 0; li < sizeof levels / sizeof levels[0]; li++) {
        printf("  %5d         ", levels[li]);
        for (size_t fi = 0; fi < sizeof filters / sizeof filters[0]; fi++) {
            double ms[16], kib = 0;
            for (int i = 0; i < n; i++) {
                double t0 = thread_cpu_s();
                if (rnd_png_write_bgrx(out, img[i], w, h, (size_t)w * 4, levels[li], filters[fi],
                                       err, sizeof err) < 0) {
                    fprintf(stderr, "render_bench_frames: %s\n", err);
                    return 1;
                }
                ms[i] = 1e3 * (thread_cpu_s() - t0);
                kib += file_size(out) / 1024.0 / n;
            }
            printf(" %5.1f %5.0fK", bench_median(ms, (size_t)n), kib);
        }
        printf("\n");
    }
    for (int i = 0; i < n; i++)
        free(img[i]);
    if (keep)
        printf("(frames kept in %s)\n", dir);
    else
        nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    return 0;
}
