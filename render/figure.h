/* Figures with free x-y axes through PLplot's cairo driver (rnd_ prefix): curves with their own
 * x and y, line styles and markers, shaded x-intervals (the phases of a run), horizontal
 * reference lines, equal scales for maps. One figure is a column of axes. render/plot.h draws
 * the simpler time-series panels. PLplot keeps a global stream table: plot from one thread at
 * a time. */
#ifndef SCANSIM_RENDER_FIGURE_H
#define SCANSIM_RENDER_FIGURE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rnd_style {
    RND_LINE = 0,   /* a solid line (NaN breaks it) */
    RND_DASHED = 1, /* a dashed line */
    RND_MARKS = 2   /* a marker at each finite point */
} rnd_style;

/* One curve: n points (x[i], y[i]); NaN points are skipped. */
typedef struct rnd_curve {
    const char *name;       /* legend text; NULL or "" for none */
    const double *x, *y;
    size_t n;
    int colour;             /* palette index (rnd_palette) */
    rnd_style style;
    int mark;               /* RND_MARKS: 0 circle, 1 triangle, 2 cross, 3 star, 4 square */
} rnd_curve;

/* A shaded interval of x (for example a phase of the run). */
typedef struct rnd_band {
    double x0, x1;
    int colour;             /* palette index; drawn light */
    const char *label;      /* legend text (bands with the same label share one entry) */
} rnd_band;

/* A horizontal reference line at y (for example a limit), labelled in the legend. */
typedef struct rnd_hline {
    double y;
    const char *label;
} rnd_hline;

/* A vertical marker at x (for example a crossover frequency), its label written beside it. */
typedef struct rnd_vline {
    double x;
    const char *label;
} rnd_vline;

/* One axes. Its labels and legend entries are shortened with "…" where they cannot fit; the
 * numbers of a linear axis that need a power of ten (beyond four digits, below 0.01) are
 * divided by one, a multiple of 3, which is written into the axis label, inside its last
 * parentheses when it ends with a unit in them ("north (m)" shows "north (×10³ m)"). */
typedef struct rnd_axes {
    const char *title, *xlabel, *ylabel;
    int equal;              /* nonzero: the same scale on x and y (a map) */
    const rnd_curve *curves;
    int ncurves;
    const rnd_band *bands;
    int nbands;
    const rnd_hline *hlines;
    int nhlines;
    const rnd_vline *vlines;
    int nvlines;
    int log_x;              /* nonzero: logarithmic x (x values must be > 0) */
    int shared_x;           /* nonzero: this axes takes the x window of the first axes (a
                               column of panels over the same time or frequency) */
} rnd_axes;

/* The palette: 0 blue, 1 red, 2 green, 3 purple, 4 orange, 5 cyan, 6 grey, 7 olive. */
enum { RND_PALETTE_SIZE = 8 };

/* The pixels of figures drawn one after another: a series of figures drawn on one canvas
 * reuses its memory (a fresh 5 MB image costs more in page faults than in drawing), and each
 * figure's PNG is written on a thread of its own while the next is drawn. Draw on one canvas
 * from one thread at a time. */
typedef struct rnd_canvas rnd_canvas;

/* An empty canvas (its pages grow to the largest figure drawn on them). NULL if out of
 * memory. */
rnd_canvas *rnd_canvas_create(void);

/* Have the canvas's next n pages (at most three: the pages in flight) ready for figures of
 * widths[i] x heights[i] pixels, in the order they will be drawn: their memory reserved and
 * cleared to white on a thread of the canvas's own, for example while a simulation runs, so
 * that drawing finds its pixels touched already (a fresh 5 MB image costs its page faults,
 * ~1 ms in a warm process, 10 to 20 ms in a fresh one on a virtual machine). A figure larger
 * than its page gets new memory then; a figure whose page the thread has not begun yet takes
 * it back and makes it itself, and one whose page is being made waits for it. The thread is
 * joined by rnd_canvas_finish, by rnd_canvas_destroy and by the next rnd_canvas_prepare.
 * Returns 0, or -1 (no thread: the pages are made when drawn, as without this call). */
int rnd_canvas_prepare(rnd_canvas *canvas, const int *widths, const int *heights, int n);

/* Wait until every figure drawn on canvas is written. Returns 0, or < 0 with the first
 * failure's message (naming the file) in err (may be NULL). Safe on NULL. */
int rnd_canvas_finish(rnd_canvas *canvas, char *err, size_t errlen);

/* Wait for the figures (their failures unreported: call rnd_canvas_finish first to see
 * them) and free the canvas; safe on NULL. */
void rnd_canvas_destroy(rnd_canvas *canvas);

/* Write png_path (width x height pixels) with naxes axes stacked top to bottom. Returns 0, or
 * < 0 with a message naming the file in err (may be NULL): nothing to plot, cannot write. */
int rnd_plot_axes(const char *png_path, int width, int height, const rnd_axes *axes, int naxes,
                  char *err, size_t errlen);

/* rnd_plot_axes drawn on canvas (NULL: a fresh image for this figure only, as rnd_plot_axes).
 * On a canvas the file is written on a thread: it is complete, and a failure to write it is
 * reported, when rnd_canvas_finish returns (a file that cannot be opened is reported here). */
int rnd_plot_axes_on(rnd_canvas *canvas, const char *png_path, int width, int height,
                     const rnd_axes *axes, int naxes, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
