/* The drawing module, libscansim_render_draw.so: everything of render/ that draws or encodes
 * pixels (PLplot, cairo, pango, fontconfig, libpng and the X11 libraries behind them), loaded
 * when first used or ahead of time on a thread (render/draw.h). Linked into every program,
 * those libraries cost each start ~1000 page faults and their constructors, plots or not, and
 * PLplot's first figure then loads its cairo driver through ltdl and parses fontconfig's
 * configuration (~10 to 20 ms). The module's only exported symbol is the entry function
 * (draw_entry.c); the functions of render/plot.h, figure.h, png.h and frames.h in the library
 * forward through its table (draw_module.c). Private to render/. */
#ifndef SCANSIM_RENDER_DRAW_MODULE_H
#define SCANSIM_RENDER_DRAW_MODULE_H

#include "render/figure.h"
#include "render/frames.h"
#include "render/plot.h"

#include <stddef.h>
#include <stdint.h>

#define RND_DRAW_API_VERSION 2
#define RND_DRAW_MODULE_ENTRY "scansim_render_draw_entry"

typedef struct rnd_draw_api {
    int version;        /* RND_DRAW_API_VERSION */
    size_t size;        /* sizeof(rnd_draw_api): a module of another build is refused */
    /* The first-time set-up of a figure (PLplot's driver, pango, fontconfig), on a tiny page
     * drawn and thrown away: what the preloading thread does once the module is loaded. */
    void (*warm_up)(void);
    int (*plot_panels)(const char *png_path, const rnd_figure *fig, const double *x, size_t n,
                       const rnd_panel *panels, int npanels, char *err, size_t errlen);
    rnd_canvas *(*canvas_create)(void);
    int (*canvas_finish)(rnd_canvas *canvas, char *err, size_t errlen);
    void (*canvas_destroy)(rnd_canvas *canvas);
    int (*canvas_prepare)(rnd_canvas *canvas, const int *widths, const int *heights, int n);
    void (*plot_panels_size)(const rnd_figure *fig, int npanels, int *width, int *height);
    int (*plot_axes)(const char *png_path, int width, int height, const rnd_axes *axes, int naxes,
                     char *err, size_t errlen);
    int (*plot_axes_on)(rnd_canvas *canvas, const char *png_path, int width, int height,
                        const rnd_axes *axes, int naxes, char *err, size_t errlen);
    int (*png_write_bgrx)(const char *path, const uint8_t *bgrx, int w, int h, size_t stride,
                          int level, int filter, char *err, size_t errlen);
    rnd_frames *(*frames_open)(const char *dir, const rnd_frame_options *o, char *err, size_t errlen);
    int (*frames_add)(rnd_frames *w, const rnd_frame_state *s);
    int (*frames_close)(rnd_frames *w, rnd_frame_stats *stats, char *err, size_t errlen);
    long (*frames_count)(const rnd_frames *w);
    const char *(*frames_error)(const rnd_frames *w);
} rnd_draw_api;

/* The module's table, loading it if need be (waiting for a preload under way). NULL when it
 * cannot be loaded, with the reason in err (may be NULL). Thread-safe. */
const rnd_draw_api *rnd_draw_module(char *err, size_t errlen);

#endif
