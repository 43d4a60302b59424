/* rnd_canvas (render/figure.h): the pages figures are drawn on, reused from figure to figure,
 * and their PNG encoding on a thread per page, so that one figure is written while PLplot
 * draws the next (PLplot itself keeps global state and draws on one thread only). A figure
 * PLplot drew into a cairo recording is replayed onto its page on that thread too: cairo's
 * rasterising, most of a figure's drawing, then runs beside PLplot's next figure. */
#define _DEFAULT_SOURCE /* madvise, MAP_ANONYMOUS */
#include "canvas_internal.h"
#include "canvas_hook.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "render/png.h"

/* The PNG's zlib level and filter (render/png.h), measured on the plots of maneuver-hold
 * (docs/solver-speed.md, "Output"): level 1 without a filter encodes scanner.png in about a
 * third of the time of zlib's default level with adaptive filters, 10 % larger. */
enum { PLOT_PNG_LEVEL = 1, PLOT_PNG_FILTER = 0 };

/* Pages in flight: a figure is drawn on one while those before it are encoded. Three, one per
 * figure of a run: with two, the third figure waited for the first one's encoding (~9 ms for
 * scanner.png) before PLplot could draw it; each fresh page costs its first-touch page
 * faults, ~0.5 ms in huge pages. */
enum { CANVAS_PAGES = 3 };

struct rnd_canvas_page {
    unsigned char *pixels;
    size_t size;            /* bytes allocated */
    int clean;              /* all of it white, never drawn on (rnd_canvas_prepare) */
    int width, height, stride;
    int index;              /* its place in the canvas */
    int claim;              /* its encoding thread claims and reserves it (a recording's page) */
    struct rnd_canvas *owner;   /* with claim: the canvas it is claimed from */
    int encoding;           /* a thread is writing it */
    cairo_surface_t *recording; /* the figure to replay onto the pixels first, or NULL */
    struct rnd_canvas *canvas;  /* while its thread runs: the canvas that counts it */
    pthread_t thread;
    char path[1100];
    int rc;
    char err[1300];
};

struct rnd_canvas {
    rnd_canvas_page pages[CANVAS_PAGES];
    int next;
    int preparing;          /* a thread is preparing the pages (rnd_canvas_prepare) */
    pthread_t prep_thread;
    size_t prep_need[CANVAS_PAGES]; /* bytes each page is prepared for */
    int prep_order[CANVAS_PAGES];   /* the pages in the order they will be handed out */
    pthread_mutex_t prep_mu;
    pthread_cond_t prep_done;
    int prep_state[CANVAS_PAGES];   /* under prep_mu: a prep_state */
    pthread_mutex_t enc_mu;
    pthread_cond_t enc_done;
    int enc_running;                /* under enc_mu: pages being replayed and encoded */
    int enc_max;                    /* at most this many at once: the cores */
    int rc;                 /* the first failure of a finished encoding */
    char err[1300];
};

rnd_canvas *rnd_canvas_create(void)
{
    rnd_canvas *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    if (pthread_mutex_init(&c->enc_mu, NULL) != 0) {
        free(c);
        return NULL;
    }
    if (pthread_cond_init(&c->enc_done, NULL) != 0) {
        pthread_mutex_destroy(&c->enc_mu);
        free(c);
        return NULL;
    }
    /* as many pages replayed and encoded at once as there are cores: with more, the first
     * and largest figure shared its core with the smaller ones and finished last, a core idle
     * (~0.7 ms a run of maneuver-hold's three plots on 2 cores, docs/solver-speed.md) */
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    c->enc_max = cores < 1 ? 1 : cores > CANVAS_PAGES ? CANVAS_PAGES : (int)cores;
    return c;
}

static int page_reserve(rnd_canvas_page *p, size_t need);
static void pixels_free(rnd_canvas_page *p);
static void page_wait(rnd_canvas *c, rnd_canvas_page *p);

void (*rnd_canvas_hook)(enum rnd_canvas_point point, int page); /* tests only */

static void hook(enum rnd_canvas_point point, int page)
{
    if (rnd_canvas_hook) rnd_canvas_hook(point, page);
}

/* A page's preparation: wanted and not started, being made, made, or taken back by the
 * drawing thread before the preparing thread came to it (it is then made when drawn). */
enum prep_state { PREP_NONE, PREP_PENDING, PREP_BUSY, PREP_DONE, PREP_TAKEN };

/* Wait for the preparing thread to end, if any: from then on the pages are this thread's. */
static void prepared_wait(rnd_canvas *c)
{
    if (!c->preparing) return;
    pthread_join(c->prep_thread, NULL);
    pthread_cond_destroy(&c->prep_done);
    pthread_mutex_destroy(&c->prep_mu);
    c->preparing = 0;
}

/* Page i for drawing: waits while the preparing thread makes it, takes it back if that has
 * not begun (a starved thread, for example on a loaded machine, does not hold up a figure). */
static void page_claim(rnd_canvas *c, int i)
{
    if (!c->preparing) return;
    pthread_mutex_lock(&c->prep_mu);
    int s = c->prep_state[i];
    if (s == PREP_PENDING) c->prep_state[i] = PREP_TAKEN;
    hook(s == PREP_PENDING ? RND_CLAIM_TAKEN : s == PREP_BUSY ? RND_CLAIM_WAIT : RND_CLAIM_READY, i);
    while (c->prep_state[i] == PREP_BUSY) pthread_cond_wait(&c->prep_done, &c->prep_mu);
    pthread_mutex_unlock(&c->prep_mu);
}

/* The preparing thread: each page wanted reserved and cleared to white, in the order the
 * pages are handed out. A page it could not get stays empty, to be made when drawn on. */
static void *prepare_main(void *arg)
{
    rnd_canvas *c = arg;
    for (int n = 0; n < CANVAS_PAGES; n++) {
        int i = c->prep_order[n];
        hook(RND_PREP_BEGIN, i);
        pthread_mutex_lock(&c->prep_mu);
        int s = c->prep_state[i];
        if (s == PREP_PENDING) c->prep_state[i] = PREP_BUSY;
        pthread_mutex_unlock(&c->prep_mu);
        if (s != PREP_PENDING) {
            if (s == PREP_TAKEN) hook(RND_PREP_SKIPPED, i);
            continue;
        }
        hook(RND_PREP_BUSY, i);
        rnd_canvas_page *p = &c->pages[i];
        if (page_reserve(p, c->prep_need[i]) == 0) {
            memset(p->pixels, 0xff, p->size);
            p->clean = 1;
        }
        pthread_mutex_lock(&c->prep_mu);
        c->prep_state[i] = PREP_DONE;
        pthread_cond_broadcast(&c->prep_done);
        pthread_mutex_unlock(&c->prep_mu);
        hook(RND_PREP_DONE, i);
    }
    return NULL;
}

int rnd_canvas_prepare(rnd_canvas *canvas, const int *widths, const int *heights, int n)
{
    if (!canvas || !widths || !heights || n < 1) return -1;
    /* the encodings first: one may still be claiming its page from the preparation */
    for (int i = 0; i < CANVAS_PAGES; i++) page_wait(canvas, &canvas->pages[i]);
    prepared_wait(canvas); /* an earlier preparation, finished or not */
    for (int i = 0; i < CANVAS_PAGES; i++) {
        int k = (canvas->next + i) % CANVAS_PAGES; /* the order the pages are handed out */
        int stride = i < n ? cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, widths[i]) : 0;
        canvas->prep_order[i] = k;
        canvas->prep_need[k] = stride > 0 && heights[i] > 0 ? (size_t)stride * (size_t)heights[i] : 0;
        canvas->prep_state[k] = canvas->prep_need[k] ? PREP_PENDING : PREP_NONE;
    }
    if (pthread_mutex_init(&canvas->prep_mu, NULL) != 0) return -1;
    if (pthread_cond_init(&canvas->prep_done, NULL) != 0) {
        pthread_mutex_destroy(&canvas->prep_mu);
        return -1;
    }
    if (pthread_create(&canvas->prep_thread, NULL, prepare_main, canvas) != 0) {
        pthread_cond_destroy(&canvas->prep_done);
        pthread_mutex_destroy(&canvas->prep_mu);
        return -1;
    }
    canvas->preparing = 1;
    return 0;
}

/* Wait for the page's encoding, keeping the canvas's first failure. */
static void page_wait(rnd_canvas *c, rnd_canvas_page *p)
{
    if (!p->encoding) return;
    pthread_join(p->thread, NULL);
    p->encoding = 0;
    if (p->rc && !c->rc) {
        c->rc = p->rc;
        snprintf(c->err, sizeof c->err, "%s", p->err);
    }
}

int rnd_canvas_finish(rnd_canvas *canvas, char *err, size_t errlen)
{
    if (!canvas) return 0;
    /* the encodings first: one may still be claiming its page from the preparation */
    for (int i = 0; i < CANVAS_PAGES; i++) page_wait(canvas, &canvas->pages[i]);
    prepared_wait(canvas);
    int rc = canvas->rc;
    if (rc && err) snprintf(err, errlen, "%s", canvas->err);
    canvas->rc = 0;
    return rc;
}

void rnd_canvas_destroy(rnd_canvas *canvas)
{
    if (!canvas) return;
    rnd_canvas_finish(canvas, NULL, 0);
    for (int i = 0; i < CANVAS_PAGES; i++) pixels_free(&canvas->pages[i]);
    pthread_cond_destroy(&canvas->enc_done);
    pthread_mutex_destroy(&canvas->enc_mu);
    free(canvas);
}

/* Room for need bytes on p, in whole 2 MiB huge pages where the kernel gives them: a fresh
 * 5 MB image in 4 KiB pages takes 1 300 page faults, measured at 15 to 40 ms on a virtual
 * machine, against about 1 ms in three huge pages. Returns 0 or -1. */
static int page_reserve(rnd_canvas_page *p, size_t need)
{
    if (need <= p->size) return 0;
    pixels_free(p);
    const size_t huge = (size_t)2 << 20;
    size_t size = (need + huge - 1) / huge * huge;
    /* mapped here, 2 MiB aligned, not by posix_memalign: once glibc had given such a block
     * back, it served the next from its heap, where the pages came 4 KiB at a time again
     * (~27 ms for a run's 14 MB against ~1.5 ms, measured alternating on this machine) */
    unsigned char *map = mmap(NULL, size + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (map == MAP_FAILED) return -1;
    unsigned char *mem = (unsigned char *)(((uintptr_t)map + huge - 1) & ~(uintptr_t)(huge - 1));
    if (mem > map) munmap(map, (size_t)(mem - map));
    if (mem + size < map + size + huge) munmap(mem + size, (size_t)(map + size + huge - (mem + size)));
#ifdef MADV_HUGEPAGE
    (void)madvise(mem, size, MADV_HUGEPAGE); /* advice only: 4 KiB pages still work */
#endif
    p->pixels = mem;
    p->size = size;
    return 0;
}

static void pixels_free(rnd_canvas_page *p)
{
    if (p->pixels) munmap(p->pixels, p->size);
    p->pixels = NULL;
    p->size = 0;
    p->clean = 0;
}

rnd_canvas_page *rnd_canvas_page_get(rnd_canvas *canvas, int width, int height,
                                     cairo_surface_t **surface)
{
    if (surface) *surface = NULL;
    int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, width);
    if (stride <= 0) return NULL;
    rnd_canvas_page *p;
    if (canvas) {
        p = &canvas->pages[canvas->next];
        p->index = canvas->next;
        canvas->next = (canvas->next + 1) % CANVAS_PAGES;
        page_wait(canvas, p);
        if (!surface) {
            /* a recording: its pixels are first needed by the encoding thread, which claims
             * the page from the preparing thread and reserves it there. Claimed here, a page
             * whose preparation was under way held PLplot's thread back (the huge pages'
             * first-touch faults took from 0.5 to 12 ms per figure on a virtual machine) */
            p->width = width, p->height = height, p->stride = stride;
            p->claim = 1; /* pixels, size and clean are the preparation's until claimed */
            p->owner = canvas;
            return p;
        }
        page_claim(canvas, p->index);
    } else if (!(p = calloc(1, sizeof *p))) {
        return NULL;
    }
    size_t need = (size_t)stride * (size_t)height;
    if (page_reserve(p, need) < 0) {
        if (!canvas) free(p);
        return NULL;
    }
    p->width = width, p->height = height, p->stride = stride;
    if (!surface) { /* a recording will cover every pixel (rnd_canvas_page_write_recording) */
        p->clean = 0;
        return p;
    }
    if (!p->clean) memset(p->pixels, 0xff, need); /* the background, white */
    p->clean = 0;
    *surface = cairo_image_surface_create_for_data(p->pixels, CAIRO_FORMAT_RGB24, width, height, stride);
    if (cairo_surface_status(*surface) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(*surface);
        *surface = NULL;
        if (!canvas) pixels_free(p), free(p);
        return NULL;
    }
    return p;
}

void rnd_canvas_page_drop(rnd_canvas *canvas, rnd_canvas_page *page)
{
    if (page && !canvas) pixels_free(page), free(page);
}

/* Replay the page's recording onto its pixels: the SOURCE operator and a recording that
 * paints the page white first give the same pixels as drawing on them directly. Returns 0, or
 * -2 with the message in the page. */
static int replay(rnd_canvas_page *p)
{
    cairo_surface_t *rec = p->recording;
    p->recording = NULL;
    cairo_surface_t *target = cairo_image_surface_create_for_data(p->pixels, CAIRO_FORMAT_RGB24,
                                                                  p->width, p->height, p->stride);
    cairo_t *cr = cairo_create(target);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_surface(cr, rec, 0, 0);
    cairo_paint(cr);
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(target);
    cairo_surface_destroy(target);
    cairo_surface_destroy(rec);
    if (st == CAIRO_STATUS_SUCCESS) return 0;
    snprintf(p->err, sizeof p->err, "%s: cairo: %s", p->path, cairo_status_to_string(st));
    return -2;
}

static void *encode_main(void *arg)
{
    rnd_canvas_page *p = arg;
    if (p->claim) { /* a recording's page (rnd_canvas_page_get) */
        p->claim = 0;
        page_claim(p->owner, p->index);
        p->clean = 0; /* the recording covers every pixel */
        if (page_reserve(p, (size_t)p->stride * (size_t)p->height) < 0) {
            cairo_surface_destroy(p->recording);
            p->recording = NULL;
            snprintf(p->err, sizeof p->err, "%s: out of memory", p->path);
            p->rc = -2;
        }
    }
    if (p->rc) {
        /* not reserved: nothing to write */
    } else if (!p->recording || (p->rc = replay(p)) == 0)
        p->rc = rnd_png_write_bgrx(p->path, p->pixels, p->width, p->height, (size_t)p->stride,
                                   PLOT_PNG_LEVEL, PLOT_PNG_FILTER, p->err, sizeof p->err) ? -3 : 0;
    if (p->rc) remove(p->path); /* not an earlier run's figure left looking current */
    rnd_canvas *c = p->canvas;
    if (c) { /* a thread's end: room for the next page */
        pthread_mutex_lock(&c->enc_mu);
        c->enc_running--;
        pthread_cond_signal(&c->enc_done);
        pthread_mutex_unlock(&c->enc_mu);
    }
    return NULL;
}

int rnd_canvas_page_write_recording(rnd_canvas *canvas, rnd_canvas_page *page,
                                    cairo_surface_t *recording, const char *png_path, char *err,
                                    size_t errlen)
{
    page->recording = recording;
    return rnd_canvas_page_write(canvas, page, png_path, err, errlen);
}

int rnd_canvas_page_write(rnd_canvas *canvas, rnd_canvas_page *page, const char *png_path,
                          char *err, size_t errlen)
{
    snprintf(page->path, sizeof page->path, "%s", png_path);
    page->rc = 0;
    page->err[0] = '\0';
    page->canvas = NULL;
    if (canvas) {
        pthread_mutex_lock(&canvas->enc_mu);
        while (canvas->enc_running >= canvas->enc_max) pthread_cond_wait(&canvas->enc_done, &canvas->enc_mu);
        canvas->enc_running++;
        pthread_mutex_unlock(&canvas->enc_mu);
        page->canvas = canvas;
        if (pthread_create(&page->thread, NULL, encode_main, page) == 0) {
            page->encoding = 1;
            return 0;
        }
        page->canvas = NULL;
        pthread_mutex_lock(&canvas->enc_mu);
        canvas->enc_running--;
        pthread_mutex_unlock(&canvas->enc_mu);
    }
    encode_main(page); /* no canvas, or no thread: now */
    int rc = page->rc;
    if (rc && err) snprintf(err, errlen, "%s", page->err);
    if (!canvas) pixels_free(page), free(page);
    return rc;
}
