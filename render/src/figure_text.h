/* Text measured as PLplot's cairo driver draws it, for a figure's layout (figure.c): the
 * legend's column as wide as its longest entry, the left margin as wide as the tick labels, and
 * labels that cannot fit shortened with an ellipsis, instead of a guess of so many pixels a
 * character (which ran text off the image). PLplot keeps its own string length function
 * private, so a meter is a second PLplot stream of the figure's size drawing into cairo
 * recordings, whose ink extents are the text's. Private to render/. */
#ifndef SCANSIM_RENDER_FIGURE_TEXT_H
#define SCANSIM_RENDER_FIGURE_TEXT_H

#include <cairo.h>
#include <plplot.h>
#include <stddef.h>

typedef struct fig_meter {
    PLINT stream;       /* the meter's PLplot stream */
    cairo_surface_t *surface;
    cairo_t *cr;
    double def;         /* the figure's default character height, mm (plgchr) */
    double scale;       /* the character scale set (plschr) */
} fig_meter;

/* A meter for a figure whose default character height is chr_def_mm (plgchr's p_def in the
 * figure's stream: PLplot scales it with the page). The current PLplot stream stays current.
 * Returns 0, or -1 (no memory: the widths measured are then 0). Needs the extcairo device
 * (rnd_plplot_has_extcairo). Text up to 4000 pixels wide is measured. */
int fig_meter_open(fig_meter *m, double chr_def_mm);

/* The width in pixels of s (PLplot text, escapes included) at character scale `scale` (as
 * plschr(0, scale)); 0 for NULL or "". The current stream stays current. */
double fig_meter_width(fig_meter *m, double scale, const char *s);

/* s into out (len bytes), shortened to its longest prefix that with "…" measures at most
 * max_px when s itself is wider. */
void fig_meter_fit(fig_meter *m, double scale, const char *s, double max_px, char *out, size_t len);

/* End the meter's stream (the current stream stays current); safe on a closed meter. */
void fig_meter_close(fig_meter *m);

#endif
