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
 * rnd_canvas_page_write). NULL if out of memory. *surface receives a cairo surface on its
 * pixels, cleared to white; surface NULL: neither (the page gets a recording that covers every
 * pixel, rnd_canvas_page_write_recording). */
rnd_canvas_page *rnd_canvas_page_get(rnd_canvas *canvas, int width, int height,
                                     cairo_surface_t **surface);

/* Write the page as png_path and give it back (the surface must be destroyed first). On a
 * canvas the encoding runs on a thread of its own and the result comes with the canvas's
 * rnd_canvas_finish; without one it is written now. Returns 0, or < 0 with a message naming
 * the file in err (may be NULL). */
int rnd_canvas_page_write(rnd_canvas *canvas, rnd_canvas_page *page, const char *png_path,
                          char *err, size_t errlen);

/* rnd_canvas_page_write for a figure drawn into recording (a cairo recording surface of the
 * page's size, of colour content, whose first operation paints it white; taken over): it is
 * replayed onto the page's pixels on the encoding thread first, with the same pixels as if
 * drawn on them. */
int rnd_canvas_page_write_recording(rnd_canvas *canvas, rnd_canvas_page *page,
                                    cairo_surface_t *recording, const char *png_path, char *err,
                                    size_t errlen);

/* Give the page back without writing it (drawing failed; the surface destroyed first). */
void rnd_canvas_page_drop(rnd_canvas *canvas, rnd_canvas_page *page);

#endif
