/* The drawing module's entry (draw_module.h): its table of functions, and the warm-up. */
#define _POSIX_C_SOURCE 200809L /* access */
#include "draw_module.h"
#include "plplot_device.h"
#include "render/png.h"

#include <cairo.h>
#include <plplot.h>

/* One tiny figure drawn as figure.c draws (extcairo on an image surface, a box, tick labels
 * and a title) and thrown away: PLplot loads its driver list and its cairo driver (and through
 * it pango, harfbuzz, glib), fontconfig reads its configuration and font cache and the first
 * font is opened. All of it is kept for the process, so the first real figure does not pay it. */
static void warm_up(void)
{
    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 100, 100);
    cairo_t *cr = cairo_create(surface);
    if (cairo_status(cr) == CAIRO_STATUS_SUCCESS && rnd_plplot_has_extcairo()) {
        PLINT stream;
        plmkstrm(&stream);
        plsdev("extcairo");
        plsetopt("geometry", "100x100");
        plinit();
        pl_cmd(PLESC_DEVINIT, cr);
        pladv(0);
        plvpor(0.2, 0.9, 0.2, 0.9);
        plwind(0.0, 1.0, 0.0, 1.0);
        plbox("bcnst", 0, 0, "bcnstv", 0, 0);
        pllab("x", "y", "warm-up");
        plend1();
    }
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
}

static const rnd_draw_api table = {
    .version = RND_DRAW_API_VERSION,
    .size = sizeof(rnd_draw_api),
    .warm_up = warm_up,
    .plot_panels = rnd_plot_panels,
    .canvas_create = rnd_canvas_create,
    .canvas_finish = rnd_canvas_finish,
    .canvas_destroy = rnd_canvas_destroy,
    .canvas_prepare = rnd_canvas_prepare,
    .plot_panels_size = rnd_plot_panels_size,
    .plot_axes = rnd_plot_axes,
    .plot_axes_on = rnd_plot_axes_on,
    .png_write_bgrx = rnd_png_write_bgrx,
    .frames_open = rnd_frames_open,
    .frames_add = rnd_frames_add,
    .frames_close = rnd_frames_close,
    .frames_count = rnd_frames_count,
    .frames_error = rnd_frames_error,
};

const rnd_draw_api *scansim_render_draw_entry(void);

__attribute__((visibility("default"))) const rnd_draw_api *scansim_render_draw_entry(void)
{
    return &table;
}
