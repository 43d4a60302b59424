/* The frame writer: chooses the samples that become frames, draws them with OpenGL on the
 * caller's thread and hands each finished image to worker threads that add the overlay and
 * encode the PNG, so that drawing and encoding overlap. */
#define _POSIX_C_SOURCE 200809L
#include "render/files.h"
#include "render/frames.h"
#include "render/png.h"
#include "render_internal.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAX_THREADS 16
#define STRIP_RING 1024
#define STRIP_SECONDS 10.0

typedef struct slot {
    uint8_t *pixels;
    rnd_hud_data hud;
    long index;
} slot;

/* A growable list of per-frame timings, ms. */
typedef struct timings {
    double *v;
    size_t n, cap;
} timings;

struct rnd_frames {
    rnd_frame_options o;
    char *frames_dir;
    const rnd_gl_api *gl_api; /* the drawer module's functions */
    rnd_gl *gl;
    double t_open;

    pthread_mutex_t mu;
    pthread_cond_t work, freed;
    pthread_t threads[MAX_THREADS];
    int nthreads;
    slot *slots;
    int nslots;
    int *free_list, nfree;   /* slots ready to be drawn into */
    int *queue, qhead, qlen; /* slots waiting for an encoder */
    int stopping;
    int failed;
    char error[512];
    timings overlay_ms, encode_ms; /* under mu */

    /* caller's thread only */
    long next_frame, first_frame, drawn;
    int started;
    rnd_frame_state prev;
    char prev_phase[64];
    double last_frame_t;
    rnd_trail trail_ac, trail_tg;
    rnd_camera_memory cam;
    float strip_t[STRIP_RING], strip_az[STRIP_RING], strip_azd[STRIP_RING];
    long strip_n;
    timings draw_ms, readback_ms;
};

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void timings_add(timings *t, double v)
{
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        double *p = realloc(t->v, cap * sizeof *p);
        if (!p) return; /* a timing lost is not worth failing a frame */
        t->v = p;
        t->cap = cap;
    }
    t->v[t->n++] = v;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double timings_median(timings *t)
{
    if (!t->n) return NAN;
    qsort(t->v, t->n, sizeof t->v[0], cmp_double);
    return t->n % 2 ? t->v[t->n / 2] : 0.5 * (t->v[t->n / 2 - 1] + t->v[t->n / 2]);
}

/* Records the first error; the caller holds mu. */
static void fail(rnd_frames *w, const char *msg)
{
    if (!w->failed) snprintf(w->error, sizeof w->error, "%s", msg);
    w->failed = 1;
}

static void fail_locked(rnd_frames *w, const char *msg)
{
    pthread_mutex_lock(&w->mu);
    fail(w, msg);
    pthread_mutex_unlock(&w->mu);
}

static void *encoder_main(void *arg)
{
    rnd_frames *w = arg;
    char path[4096], err[512];
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (!w->qlen && !w->stopping)
            pthread_cond_wait(&w->work, &w->mu);
        if (!w->qlen) break;
        int k = w->queue[w->qhead];
        w->qhead = (w->qhead + 1) % w->nslots;
        w->qlen--;
        int skip = w->failed;
        pthread_mutex_unlock(&w->mu);

        slot *sl = &w->slots[k];
        int rc = 0;
        double t0 = now_s(), t1 = t0, t2 = t0;
        if (!skip) {
            err[0] = 0;
            rc = rnd_hud_draw(sl->pixels, w->o.width, w->o.height, &sl->hud, w->o.layers, err,
                              sizeof err);
            t1 = now_s();
            snprintf(path, sizeof path, "%s/frame_%06ld.png", w->frames_dir, sl->index);
            if (rc == 0)
                rc = rnd_png_write_bgrx(path, sl->pixels, w->o.width, w->o.height,
                                        (size_t)w->o.width * 4, w->o.png_level, w->o.png_filter,
                                        err, sizeof err);
            t2 = now_s();
        }
        pthread_mutex_lock(&w->mu);
        if (rc) fail(w, err);
        if (!skip) {
            timings_add(&w->overlay_ms, 1e3 * (t1 - t0));
            timings_add(&w->encode_ms, 1e3 * (t2 - t1));
        }
        w->free_list[w->nfree++] = k;
        pthread_cond_signal(&w->freed);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}


/* Removes frame_*.png (and leftover .tmp files) of an earlier run, so the directory holds only
 * this run's frames. */
static int clear_old_frames(const char *dir, char *err, size_t errlen)
{
    DIR *d = opendir(dir);
    if (!d) {
        if (err) snprintf(err, errlen, "%s: %s", dir, strerror(errno));
        return -1;
    }
    struct dirent *e;
    char path[4096];
    int rc = 0;
    while ((e = readdir(d))) {
        size_t n = strlen(e->d_name);
        int ours =
            !strncmp(e->d_name, "frame_", 6) && ((n > 4 && !strcmp(e->d_name + n - 4, ".png")) ||
                                                 (n > 8 && !strcmp(e->d_name + n - 8, ".png.tmp")));
        if (!ours) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (remove(path) != 0 && rc == 0) {
            if (err)
                snprintf(err, errlen, "%s: cannot remove an old frame: %s", path, strerror(errno));
            rc = -1;
        }
    }
    closedir(d);
    return rc;
}

static int check_writable(const char *dir, char *err, size_t errlen)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/frame_probe.png.tmp", dir);
    FILE *f = fopen(path, "wb");
    if (!f || fputc(0, f) == EOF || fclose(f) != 0) {
        if (err) snprintf(err, errlen, "%s: cannot write frames there: %s", dir, strerror(errno));
        if (f) remove(path);
        return -1;
    }
    remove(path);
    return 0;
}

static void destroy(rnd_frames *w)
{
    if (!w) return;
    if (w->gl) w->gl_api->destroy(w->gl);
    for (int i = 0; w->slots && i < w->nslots; i++)
        free(w->slots[i].pixels);
    free(w->slots);
    free(w->free_list);
    free(w->queue);
    free(w->frames_dir);
    rnd_trail_free(&w->trail_ac);
    rnd_trail_free(&w->trail_tg);
    free(w->draw_ms.v);
    free(w->readback_ms.v);
    free(w->overlay_ms.v);
    free(w->encode_ms.v);
    pthread_mutex_destroy(&w->mu);
    pthread_cond_destroy(&w->work);
    pthread_cond_destroy(&w->freed);
    free(w);
}

rnd_frames *rnd_frames_open(const char *dir, const rnd_frame_options *o, char *err, size_t errlen)
{
    rnd_frame_options opt = o ? *o : rnd_frame_options_default();
    if (rnd_frame_options_check(&opt, err, errlen) < 0) return NULL;
    if (!dir || !*dir) {
        if (err) snprintf(err, errlen, "output directory: empty path");
        return NULL;
    }
    rnd_frames *w = calloc(1, sizeof *w);
    if (!w) {
        if (err) snprintf(err, errlen, "out of memory");
        return NULL;
    }
    pthread_mutex_init(&w->mu, NULL);
    pthread_cond_init(&w->work, NULL);
    pthread_cond_init(&w->freed, NULL);
    w->o = opt;
    w->t_open = now_s();
    size_t n = strlen(dir) + 8;
    w->frames_dir = malloc(n);
    w->nslots = opt.threads + 2;
    w->slots = calloc((size_t)w->nslots, sizeof *w->slots);
    w->free_list = malloc((size_t)w->nslots * sizeof(int));
    w->queue = malloc((size_t)w->nslots * sizeof(int));
    int ok = w->frames_dir && w->slots && w->free_list && w->queue;
    for (int i = 0; ok && i < w->nslots; i++) {
        w->slots[i].pixels = malloc((size_t)opt.width * opt.height * 4);
        ok = w->slots[i].pixels != NULL;
        w->free_list[w->nfree++] = i;
    }
    if (!ok) {
        if (err)
            snprintf(err, errlen, "out of memory for %d frames of %dx%d", w->nslots, opt.width,
                     opt.height);
        destroy(w);
        return NULL;
    }
    snprintf(w->frames_dir, n, "%s/frames", dir);
    if (rnd_mkdir_p(w->frames_dir, err, errlen) < 0 ||
        clear_old_frames(w->frames_dir, err, errlen) < 0 ||
        check_writable(w->frames_dir, err, errlen) < 0 ||
        !(w->gl_api = rnd_gl_module_load(err, errlen)) ||
        !(w->gl = w->gl_api->create(opt.width, opt.height, err, errlen))) {
        destroy(w);
        return NULL;
    }
    for (int i = 0; i < opt.threads; i++) {
        if (pthread_create(&w->threads[i], NULL, encoder_main, w) != 0) {
            if (err) snprintf(err, errlen, "cannot start an encoder thread");
            rnd_frames_close(w, NULL, NULL, 0);
            return NULL;
        }
        w->nthreads++;
    }
    return w;
}

static void strip_push(rnd_frames *w, const rnd_frame_state *s)
{
    long i = w->strip_n++ % STRIP_RING;
    w->strip_t[i] = (float)s->t;
    w->strip_az[i] = (float)s->alpha;
    w->strip_azd[i] = (float)s->alpha_d;
}

/* The last STRIP_SECONDS of the ring, at most RND_STRIP_POINTS of them (evenly thinned). */
static void strip_copy(const rnd_frames *w, double t, rnd_hud_data *d)
{
    long avail = w->strip_n < STRIP_RING ? w->strip_n : STRIP_RING, count = 0;
    while (count < avail) {
        long i = (w->strip_n - 1 - count) % STRIP_RING;
        if (t - w->strip_t[i] > STRIP_SECONDS) break;
        count++;
    }
    long step = (count + RND_STRIP_POINTS - 1) / RND_STRIP_POINTS;
    if (step < 1) step = 1;
    d->nstrip = 0;
    for (long c = (count - 1) - ((count - 1) % step); c >= 0; c -= step) {
        long i = (w->strip_n - 1 - c) % STRIP_RING;
        d->strip_t[d->nstrip] = w->strip_t[i];
        d->strip_az[d->nstrip] = w->strip_az[i];
        d->strip_azd[d->nstrip] = w->strip_azd[i];
        d->nstrip++;
    }
}

static int draw_frame(rnd_frames *w, const rnd_frame_state *in, double tk)
{
    rnd_frame_state copy = *in, *s = &copy;
    if (s->has_target &&
        !(isfinite(s->target_N[0]) && isfinite(s->target_N[1]) && isfinite(s->target_N[2])))
        s->has_target = 0; /* a target without a position is not drawn */
    double dt = w->drawn ? tk - w->last_frame_t : 0.0;
    w->last_frame_t = tk;
    if (rnd_trail_push(&w->trail_ac, s->p_B) < 0 ||
        (s->has_target && rnd_trail_push(&w->trail_tg, s->target_N) < 0)) {
        fail_locked(w, "out of memory for the trails");
        return -1;
    }
    strip_push(w, s);

    pthread_mutex_lock(&w->mu);
    while (!w->nfree && !w->failed)
        pthread_cond_wait(&w->freed, &w->mu);
    int failed = w->failed, k = failed ? -1 : w->free_list[--w->nfree];
    pthread_mutex_unlock(&w->mu);
    if (failed) return -1;

    slot *sl = &w->slots[k];
    rnd_hud_data *d = &sl->hud;
    d->nviews = rnd_views_make(w->o.camera, s, &w->trail_ac, &w->trail_tg, w->o.width, w->o.height,
                               dt, &w->cam, d->views);
    d->nlabels = 0;
    double t0 = now_s();
    const uint8_t *px = w->gl_api->draw(w->gl, d->views, d->nviews, s, &w->trail_ac, &w->trail_tg,
                                    w->o.layers, d->labels, &d->nlabels);
    double t1 = now_s();
    memcpy(sl->pixels, px, (size_t)w->o.width * w->o.height * 4);
    double t2 = now_s();
    timings_add(&w->draw_ms, 1e3 * (t1 - t0));
    timings_add(&w->readback_ms, 1e3 * (t2 - t1));

    d->s = *s;
    d->phase_buf[0] = 0;
    if (s->phase) snprintf(d->phase_buf, sizeof d->phase_buf, "%s", s->phase);
    d->s.phase = d->phase_buf;
    d->camera = w->o.camera;
    strip_copy(w, s->t, d);
    sl->index = w->drawn++;

    pthread_mutex_lock(&w->mu);
    w->queue[(w->qhead + w->qlen) % w->nslots] = k;
    w->qlen++;
    pthread_cond_signal(&w->work);
    pthread_mutex_unlock(&w->mu);
    return 0;
}

int rnd_frames_add(rnd_frames *w, const rnd_frame_state *s)
{
    if (!w) return -1;
    pthread_mutex_lock(&w->mu);
    int failed = w->failed;
    pthread_mutex_unlock(&w->mu);
    if (failed) return -1;
    char msg[160];
    if (!s || !isfinite(s->t)) {
        snprintf(msg, sizeof msg, "frame state: %s", s ? "time is not finite" : "NULL");
        fail_locked(w, msg);
        return -1;
    }
    if (w->started && s->t < w->prev.t) {
        snprintf(msg, sizeof msg, "frame state: time goes back from %.9g s to %.9g s", w->prev.t,
                 s->t);
        fail_locked(w, msg);
        return -1;
    }
    for (int i = 0; i < 9; i++)
        if (!isfinite(s->R_NB[i]) || !isfinite(s->R_NG[i]) || !isfinite(s->R_NA[i]) ||
            (i < 3 && (!isfinite(s->p_B[i]) || !isfinite(s->p_S[i])))) {
            snprintf(msg, sizeof msg, "frame state at t = %.9g s: a pose is not finite", s->t);
            fail_locked(w, msg);
            return -1;
        }
    const double fps = w->o.fps;
    if (!w->started) {
        /* the first frame is the first frame time at or after the first sample */
        w->first_frame = (long)ceil(s->t * fps - 1e-6);
        w->next_frame = w->first_frame;
    }
    for (;;) {
        double tk = (double)w->next_frame / fps;
        if (tk > s->t + 1e-9 * fmax(1.0, fabs(s->t))) break;
        const rnd_frame_state *use = (w->started && tk - w->prev.t < s->t - tk) ? &w->prev : s;
        if (draw_frame(w, use, tk) < 0) return -1;
        w->next_frame++;
    }
    w->prev = *s;
    if (s->phase) {
        snprintf(w->prev_phase, sizeof w->prev_phase, "%s", s->phase);
        w->prev.phase = w->prev_phase;
    }
    w->started = 1;
    return 0;
}

int rnd_frames_close(rnd_frames *w, rnd_frame_stats *stats, char *err, size_t errlen)
{
    if (stats) memset(stats, 0, sizeof *stats);
    if (!w) return 0;
    pthread_mutex_lock(&w->mu);
    w->stopping = 1;
    pthread_cond_broadcast(&w->work);
    pthread_mutex_unlock(&w->mu);
    for (int i = 0; i < w->nthreads; i++)
        pthread_join(w->threads[i], NULL);
    int rc = w->failed ? -1 : 0;
    if (rc && err) snprintf(err, errlen, "%s", w->error);
    if (stats) {
        stats->frames = rc ? 0 : w->drawn;
        stats->draw_ms = timings_median(&w->draw_ms);
        stats->readback_ms = timings_median(&w->readback_ms);
        stats->overlay_ms = timings_median(&w->overlay_ms);
        stats->encode_ms = timings_median(&w->encode_ms);
        stats->wall_s = now_s() - w->t_open;
    }
    destroy(w);
    return rc;
}

long rnd_frames_count(const rnd_frames *w)
{
    return w ? w->drawn : 0;
}

const char *rnd_frames_error(const rnd_frames *w)
{
    return w ? w->error : "";
}
