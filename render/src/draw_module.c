/* Loading the drawing module (draw_module.h) and the functions of render/plot.h, figure.h,
 * png.h and frames.h that forward to it; the preload of render/draw.h. */
#include "draw_module.h"
#include "module_open.h"
#include "render/draw.h"
#include "render/png.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#ifndef SCANSIM_DRAW_MODULE_NAME
#define SCANSIM_DRAW_MODULE_NAME "libscansim_render_draw.so"
#endif
#ifndef SCANSIM_BIN_TO_LIB /* the installed bin/ to lib/, relative */
#define SCANSIM_BIN_TO_LIB "../lib"
#endif
#ifndef SCANSIM_LIBEXEC_TO_LIB /* the installed libexec/scansim/ to lib/, relative */
#define SCANSIM_LIBEXEC_TO_LIB "../../lib"
#endif

/* Its address tells rnd_module_own_dir which file (program or library) holds this code. */
static const char where_am_i = 0;

/* The module's state: NOTHING, LOADING on the preload thread, or DONE (api set, or why_not).
 * While LOADING, loaded says that the preload thread has opened the module (api or why_not
 * set) and is warming PLplot up: what does not draw may use the module from then on. A failure
 * is kept (DONE) only if it lasts (rnd_module_open): one that may pass, such as too many open
 * files, is tried again at the next use, so that a long-lived process is not left without
 * plots by a moment's shortage. */
enum { NOTHING, LOADING, DONE };
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t loaded_cv = PTHREAD_COND_INITIALIZER; /* loaded or finished is set */
static int state = NOTHING;
static int loaded, finished; /* under lock: the preload thread's progress */
/* A canvas preparation asked for while the preload thread warms up (rnd_canvas_prepare), made
 * by that thread when the warm-up is done; warmed: it is done, nothing is deferred any more. */
enum { DEFER_PAGES = 4 };
static struct {
    rnd_canvas *canvas; /* NULL: none */
    int widths[DEFER_PAGES], heights[DEFER_PAGES], n;
} deferred;
static int warmed;
static pthread_t loader;
static const rnd_draw_api *api;
static char why_not[2200];
static int lasting; /* why_not stands; else the loading is tried again (load_again_locked) */

static int is_this_build(const void *table)
{
    const rnd_draw_api *a = table;
    return a->version == RND_DRAW_API_VERSION && a->size == sizeof *a;
}

/* Find and open the module in scansim/ beside the file that holds this code: lib/ for the
 * library; an installed program's bin/ to lib/; a built program's bin/ or tests/ beside lib/;
 * the study program's libexec/scansim/ to lib/ (installed, built). Sets api or why_not. */
static void load(void)
{
    char dir[4096], why[1600];
    if (rnd_module_own_dir(&where_am_i, dir, sizeof dir)) {
        snprintf(why_not, sizeof why_not, "the drawing module %s: cannot tell where this program or "
                 "library is installed (no /proc/self/exe?)", SCANSIM_DRAW_MODULE_NAME);
        lasting = 1;
        return;
    }
    static const char bin_to_lib[] = "/" SCANSIM_BIN_TO_LIB; /* one literal, joined on purpose */
    static const char libexec_to_lib[] = "/" SCANSIM_LIBEXEC_TO_LIB;
    const char *const rel[] = {"", bin_to_lib, "/../lib", libexec_to_lib, "/../../lib"};
    api = rnd_module_open(dir, rel, sizeof rel / sizeof rel[0], SCANSIM_DRAW_MODULE_NAME,
                          RND_DRAW_MODULE_ENTRY, is_this_build, "drawing module", why, sizeof why,
                          &lasting);
    if (!api) snprintf(why_not, sizeof why_not, "the drawing module %s: %s", SCANSIM_DRAW_MODULE_NAME, why);
}

static void *preload_main(void *unused)
{
    (void)unused;
    load();
    pthread_mutex_lock(&lock);
    loaded = 1; /* api and why_not are written: the lock hands them to the waiting threads */
    pthread_cond_broadcast(&loaded_cv);
    pthread_mutex_unlock(&lock);
    if (api) api->warm_up();
    pthread_mutex_lock(&lock);
    warmed = 1;
    rnd_canvas *canvas = deferred.canvas;
    deferred.canvas = NULL;
    pthread_mutex_unlock(&lock);
    /* the canvas is this thread's until it is joined: its other functions join first */
    if (canvas) (void)api->canvas_prepare(canvas, deferred.widths, deferred.heights, deferred.n);
    pthread_mutex_lock(&lock);
    finished = 1;
    pthread_cond_broadcast(&loaded_cv);
    pthread_mutex_unlock(&lock);
    return NULL;
}

/* With lock held: a failure that may pass is forgotten, so that the module is loaded again.
 * Only when DONE, with the preload thread (if any) joined: its flags start again. */
static void load_again_locked(void)
{
    if (state != DONE || api || lasting) return;
    state = NOTHING;
    loaded = finished = warmed = 0;
}

void rnd_draw_preload(void)
{
    pthread_mutex_lock(&lock);
    load_again_locked();
    if (state == NOTHING && pthread_create(&loader, NULL, preload_main, NULL) == 0) state = LOADING;
    pthread_mutex_unlock(&lock);
}

/* With lock held: the preload thread's work is finished and seen (the join orders PLplot's
 * globals that it set before whatever this thread draws next). The lock is let go while the
 * thread works, since it takes the lock itself to say how far it is. */
static void join_locked(void)
{
    while (state == LOADING && !finished) pthread_cond_wait(&loaded_cv, &lock);
    if (state != LOADING) return; /* another thread joined it meanwhile */
    pthread_join(loader, NULL);
    state = DONE;
}

void rnd_draw_preload_wait(void)
{
    pthread_mutex_lock(&lock);
    join_locked();
    pthread_mutex_unlock(&lock);
}

/* The module's table, loading it if no preload did. whole: after the preload's warm-up figure
 * too, as anything drawing with PLplot must wait (rnd_draw_module); else only until a preload
 * has opened the module, for what does not draw with PLplot (the canvas's pages, the sizes of
 * figures, PNG encoding; module_loaded). scn_results_open creates the canvas right after the
 * preload starts, and waiting there for the warm-up (~20 ms on its own core, 40 when the core
 * is shared) held the whole run back by as much (docs/solver-speed.md, "Start-up, first use
 * and exit"). */
static const rnd_draw_api *module_table(int whole, char *err, size_t errlen)
{
    pthread_mutex_lock(&lock);
    if (whole)
        join_locked();
    else
        while (state == LOADING && !loaded) pthread_cond_wait(&loaded_cv, &lock);
    load_again_locked();
    if (state == NOTHING) {
        load();
        state = DONE;
    }
    const rnd_draw_api *a = api;
    if (!a && err) snprintf(err, errlen, "%s", why_not); /* under lock: a loading may rewrite it */
    pthread_mutex_unlock(&lock);
    return a;
}

static const rnd_draw_api *module_loaded(char *err, size_t errlen)
{
    return module_table(0, err, errlen);
}

const rnd_draw_api *rnd_draw_module(char *err, size_t errlen)
{
    return module_table(1, err, errlen);
}

int rnd_draw_available(char *err, size_t errlen)
{
    return rnd_draw_module(err, errlen) ? 0 : -1;
}

/* ---- the drawing functions, forwarded */

int rnd_plot_panels(const char *png_path, const rnd_figure *fig, const double *x, size_t n,
                    const rnd_panel *panels, int npanels, char *err, size_t errlen)
{
    const rnd_draw_api *a = rnd_draw_module(err, errlen);
    return a ? a->plot_panels(png_path, fig, x, n, panels, npanels, err, errlen) : -1;
}

rnd_canvas *rnd_canvas_create(void)
{
    const rnd_draw_api *a = module_loaded(NULL, 0);
    return a ? a->canvas_create() : NULL;
}

/* With lock held: the preload thread may prepare canvas (a deferred rnd_canvas_prepare):
 * join it before touching the canvas. */
static void canvas_own_locked(const rnd_canvas *canvas)
{
    if (state == LOADING && (deferred.canvas == canvas || (warmed && canvas))) join_locked();
}

int rnd_canvas_finish(rnd_canvas *canvas, char *err, size_t errlen)
{
    if (!canvas) return 0;
    pthread_mutex_lock(&lock);
    canvas_own_locked(canvas);
    pthread_mutex_unlock(&lock);
    return api->canvas_finish(canvas, err, errlen); /* a canvas: api is loaded */
}

void rnd_canvas_destroy(rnd_canvas *canvas)
{
    if (!canvas) return;
    pthread_mutex_lock(&lock);
    canvas_own_locked(canvas);
    pthread_mutex_unlock(&lock);
    api->canvas_destroy(canvas);
}

/* While the preload thread warms PLplot up, the preparation is left to it for afterwards:
 * started at once, its page faults (1 to 20 ms of kernel time for a run's 14 MB, as the
 * virtual machine backs the huge pages) made a third thread beside the run and the warm-up
 * (and the CSV writer) on two cores, and the run's own thread lost its core for as long. */
int rnd_canvas_prepare(rnd_canvas *canvas, const int *widths, const int *heights, int n)
{
    if (!canvas || !widths || !heights || n < 1) return -1;
    pthread_mutex_lock(&lock);
    canvas_own_locked(canvas);
    if (state == LOADING && !warmed && !deferred.canvas && n <= DEFER_PAGES) {
        for (int i = 0; i < n; i++) deferred.widths[i] = widths[i], deferred.heights[i] = heights[i];
        deferred.n = n;
        deferred.canvas = canvas;
        pthread_mutex_unlock(&lock);
        return 0;
    }
    pthread_mutex_unlock(&lock);
    return api->canvas_prepare(canvas, widths, heights, n); /* a canvas: api is loaded */
}

void rnd_plot_panels_size(const rnd_figure *fig, int npanels, int *width, int *height)
{
    const rnd_draw_api *a = module_loaded(NULL, 0);
    if (a) {
        a->plot_panels_size(fig, npanels, width, height);
        return;
    }
    *width = *height = 0; /* nothing can be drawn without the module either */
}

int rnd_plot_axes(const char *png_path, int width, int height, const rnd_axes *axes, int naxes,
                  char *err, size_t errlen)
{
    const rnd_draw_api *a = rnd_draw_module(err, errlen);
    return a ? a->plot_axes(png_path, width, height, axes, naxes, err, errlen) : -1;
}

int rnd_plot_axes_on(rnd_canvas *canvas, const char *png_path, int width, int height,
                     const rnd_axes *axes, int naxes, char *err, size_t errlen)
{
    const rnd_draw_api *a = rnd_draw_module(err, errlen);
    return a ? a->plot_axes_on(canvas, png_path, width, height, axes, naxes, err, errlen) : -1;
}

int rnd_png_write_bgrx(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                       int level, int filter, char *err, size_t errlen)
{
    const rnd_draw_api *a = module_loaded(err, errlen);
    return a ? a->png_write_bgrx(path, bgrx, w, h, stride, level, filter, err, errlen) : -1;
}

rnd_frames *rnd_frames_open(const char *dir, const rnd_frame_options *o, char *err, size_t errlen)
{
    const rnd_draw_api *a = rnd_draw_module(err, errlen);
    return a ? a->frames_open(dir, o, err, errlen) : NULL;
}

/* A writer exists only once the module is loaded, so api is set whenever w is not NULL. */
int rnd_frames_add(rnd_frames *w, const rnd_frame_state *s)
{
    return w ? api->frames_add(w, s) : -1;
}

int rnd_frames_close(rnd_frames *w, rnd_frame_stats *stats, char *err, size_t errlen)
{
    if (!w) {
        if (stats) memset(stats, 0, sizeof *stats);
        return 0;
    }
    return api->frames_close(w, stats, err, errlen);
}

long rnd_frames_count(const rnd_frames *w)
{
    return w ? api->frames_count(w) : 0;
}

const char *rnd_frames_error(const rnd_frames *w)
{
    return w ? api->frames_error(w) : "";
}
