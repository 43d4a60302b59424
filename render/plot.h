/* Line plots to PNG through PLplot's cairo driver (rnd_ prefix).
 *
 * One figure is a column of panels that share the x axis (time, or frequency for a
 * Bode plot); each panel holds one or more named curves and has its own y label. Drawn by
 * rnd_plot_axes (render/figure.h), which has the general form.
 * PLplot keeps a global stream table, so plot from one thread at a time.
 */
#ifndef SCANSIM_RENDER_PLOT_H
#define SCANSIM_RENDER_PLOT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#include "render/figure.h"

/* One curve: a legend name and n y values (n given by the figure). */
typedef struct rnd_series {
    const char *name;
    const double *y;
    int dashed;          /* nonzero: a dashed line (a demand over its measurement) */
} rnd_series;

/* One panel: a y-axis label and its curves, with optional horizontal reference lines. */
typedef struct rnd_panel {
    const char *ylabel;
    const rnd_series *series;
    int nseries;
    const rnd_hline *hlines;
    int nhlines;
} rnd_panel;

/* Options of a figure; zero-initialise and set what you need. */
typedef struct rnd_figure {
    const char *title;   /* shown above the first panel; may be NULL */
    const char *xlabel;  /* shown below the last panel; may be NULL */
    int log_x;           /* nonzero: logarithmic x axis (x values must be > 0) */
    int width, height;   /* pixels; 0 takes 1000 x (260 per panel + 80) */
    const rnd_vline *vlines; /* vertical markers drawn on every panel (crossovers) */
    int nvlines;
    rnd_canvas *canvas;  /* pixels shared with other figures (render/figure.h); NULL: none */
} rnd_figure;

/* The size in pixels of a figure of npanels panels: fig's width and height, or where they are
 * 0 the default 1000 x (260 per panel + 80); for rnd_canvas_prepare. */
void rnd_plot_panels_size(const rnd_figure *fig, int npanels, int *width, int *height);

/* Write png_path with the panels over x[0..n-1]. Returns 0 on success; on failure
 * returns < 0 and writes a message naming the file into err (may be NULL). NaN values
 * are skipped, so a curve may have gaps. */
int rnd_plot_panels(const char *png_path, const rnd_figure *fig, const double *x, size_t n,
                    const rnd_panel *panels, int npanels, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
