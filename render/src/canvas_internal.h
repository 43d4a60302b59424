/* The pixels figures are drawn on and their PNG encoding (canvas.c), used by figure.c.
 * Private to render/. */
#ifndef SCANSIM_RENDER_CANVAS_INTERNAL_H
#define SCANSIM_RENDER_CANVAS_INTERNAL_H

#include <cairo.h>
#include <stddef.h>

#include "render/figure.h"

/* One figure's pixels: cleared to white, a cairo surface on them (RGB24, BGRX bytes on this
 * little-endian target, what render/png.h takes). */
typedef struct rnd_canvas_page rnd_canvas_page;

/* A page of width x height on canvas, or on a page of its own when canvas is NULL (freed by
 * rnd_canvas_page_write). NULL if out of memory. *surface receives the cairo surface. */
rnd_canvas_page *rnd_canvas_page_get(rnd_canvas *canvas, int width, int height,
                                     cairo_surface_t **surface);

/* Write the page as png_path and give it back (the surface must be destroyed first). On a
 * canvas the encoding runs on a thread of its own and the result comes with the canvas's
 * rnd_canvas_finish; without one it is written now. Returns 0, or < 0 with a message naming
 * the file in err (may be NULL). */
int rnd_canvas_page_write(rnd_canvas *canvas, rnd_canvas_page *page, const char *png_path,
                          char *err, size_t errlen);

/* Give the page back without writing it (drawing failed; the surface destroyed first). */
void rnd_canvas_page_drop(rnd_canvas *canvas, rnd_canvas_page *page);

#endif
