/* Loading the drawing code ahead of its use (rnd_ prefix). The plots and frames (render/plot.h,
 * figure.h, png.h, frames.h) are in a module loaded at their first use; a program that knows
 * it will draw (scansim run with plots) starts that loading, and the first figure's set-up
 * (PLplot's cairo driver, pango, fontconfig), on a thread of their own at its start, so that it
 * overlaps the simulation on another core. */
#ifndef SCANSIM_RENDER_DRAW_H
#define SCANSIM_RENDER_DRAW_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif

/* Start loading the drawing module on a thread (once per process; later calls, and calls
 * once it is loaded, do nothing, unless the loading failed for a reason that may pass, such
 * as too many open files: then it starts again). The first drawing function called waits for
 * it. PLplot is used by that thread until it ends: call this before any plot, not while one is
 * drawn. */
void rnd_draw_preload(void);

/* Wait for a preload started by rnd_draw_preload (nothing if none is under way): for a
 * program that ends without drawing, so that no thread is left inside the loader at exit. */
void rnd_draw_preload_wait(void);

/* Load the drawing module if it is not loaded yet (waiting for a preload under way). Returns 0,
 * or -1 with the reason in err (may be NULL): where it was looked for, or why the one found
 * could not be used. For a caller that must tell a missing module from another failure. A
 * failure is kept for the process only when it lasts (no module, another build's, a library
 * or symbol it needs absent); any other is tried again at the next call or drawing function. */
int rnd_draw_available(char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
