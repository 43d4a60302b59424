/* The heads-up overlay with cairo's toy text API (DejaVu Sans Mono through fontconfig): time,
 * phase, azimuth and elevation measured and demanded, servo modes, range, pointing error, a
 * small azimuth-time strip (the paper's figure 14), view titles and the grid's distance marks. */
#include "scansim/units.h"
#include "render_internal.h"

#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <string.h>


static const char *mode_name(int m)
{
    return m == RND_MODE_POSITION   ? "POS"
           : m == RND_MODE_VELOCITY ? "VEL"
           : m == RND_MODE_EXTERNAL ? "EXT"
                                    : "?";
}

/* A dark panel behind text so it reads on sky and ground alike: translucent enough to keep the
 * scene's place, opaque enough that a bright line of the scene (the line of sight to the
 * target, its trail) crossing the readout does not strike through its text (at 0.55 it did,
 * at 0.8 it still showed). */
static void panel(cairo_t *cr, double x, double y, double w, double h)
{
    cairo_set_source_rgba(cr, 0.02, 0.05, 0.08, 0.9);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
}

static void text_at(cairo_t *cr, double x, double y, const char *s)
{
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, s);
}

static void fmt_angle(char *buf, size_t n, double rad)
{
    /* rounded first so that a tiny negative value does not show as -0.00 */
    if (isfinite(rad))
        snprintf(buf, n, "%+7.2f\xc2\xb0", round(rad * SCN_R2D * 100.0) / 100.0 + 0.0);
    else
        snprintf(buf, n, "%8s", "-");
}

/* Screen boxes the overlay covers (the readout and the strip), so marks avoid them. */
typedef struct boxes {
    double x[2], y[2], w[2], h[2];
} boxes;

static int covered(const boxes *b, double x, double y, double tw, double fs)
{
    for (int i = 0; i < 2; i++)
        if (x + tw > b->x[i] && x < b->x[i] + b->w[i] && y > b->y[i] && y - fs < b->y[i] + b->h[i])
            return 1;
    return 0;
}

static void readout(cairo_t *cr, const rnd_hud_data *d, double fs, boxes *bx)
{
    const rnd_frame_state *s = &d->s;
    char line[5][96], a[16], b[16];
    snprintf(line[0], sizeof line[0], "T %8.2f s   %s", s->t, s->phase ? s->phase : "");
    fmt_angle(a, sizeof a, s->alpha);
    fmt_angle(b, sizeof b, s->alpha_d);
    snprintf(line[1], sizeof line[1], "AZ %s  DEM %s  %s", a, b, mode_name(s->mode_az));
    fmt_angle(a, sizeof a, s->epsilon);
    fmt_angle(b, sizeof b, s->epsilon_d);
    snprintf(line[2], sizeof line[2], "EL %s  DEM %s  %s", a, b, mode_name(s->mode_el));
    if (isfinite(s->range))
        snprintf(a, sizeof a, "%7.2f km", s->range / 1000.0);
    else
        snprintf(a, sizeof a, "%10s", "-");
    snprintf(line[3], sizeof line[3], "RANGE %s", a);
    if (isfinite(s->pointing_error))
        snprintf(line[4], sizeof line[4], "POINTING ERROR %6.3f\xc2\xb0",
                 s->pointing_error * SCN_R2D);
    else
        snprintf(line[4], sizeof line[4], "POINTING ERROR      -");
    double lh = 1.3 * fs, w = 0;
    for (int i = 0; i < 5; i++) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, line[i], &e);
        if (e.x_advance > w) w = e.x_advance;
    }
    panel(cr, 6, 6, w + 16, 5 * lh + 10);
    bx->x[0] = 6;
    bx->y[0] = 6;
    bx->w[0] = w + 16;
    bx->h[0] = 5 * lh + 10;
    cairo_set_source_rgb(cr, 0.55, 1.0, 0.62);
    for (int i = 0; i < 5; i++)
        text_at(cr, 14, 8 + fs + i * lh + 2, line[i]);
}

/* Azimuth against time over the last 10 s: measured (green) and demand (white, thin); the
 * vertical scale is the travel, +-60 deg. */
static void strip(cairo_t *cr, const rnd_hud_data *d, int W, int H, double fs, boxes *b)
{
    /* sized by the font (which follows the frame height), within a third of the frame */
    double sw = fmin(0.32 * W, 24.0 * fs), sh = fmin(0.3 * H, 10.5 * fs);
    double x0 = W - sw - 8, y0 = H - sh - 8;
    panel(cr, x0, y0, sw, sh);
    b->x[1] = x0;
    b->y[1] = y0;
    b->w[1] = sw;
    b->h[1] = sh;
    double px = x0 + 2.5 * fs, pw = sw - 2.5 * fs - 8, py = y0 + 1.6 * fs + 6, ph = sh - 2.6 * fs - 14;
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.9);
    text_at(cr, x0 + 6, y0 + fs + 1, "AZIMUTH, last 10 s");
    cairo_set_line_width(cr, 1.0);
    cairo_set_source_rgba(cr, 0.8, 0.85, 0.85, 0.5);
    for (int k = -1; k <= 1; k++) {
        double y = py + ph * (0.5 - k * 0.5);
        cairo_move_to(cr, px, y);
        cairo_line_to(cr, px + pw, y);
        char lab[8];
        snprintf(lab, sizeof lab, "%+d", 60 * k);
        cairo_stroke(cr);
        text_at(cr, x0 + 3, y + 0.35 * fs, k ? lab : "0");
    }
    cairo_set_source_rgb(cr, 0.85, 0.9, 0.9);
    text_at(cr, px, py + ph + fs + 2, "-10 s");
    text_at(cr, px + pw - 2.2 * fs, py + ph + fs + 2, "now");
    if (d->nstrip < 1) return;
    double tn = d->strip_t[d->nstrip - 1];
    const float *series[2] = {d->strip_azd, d->strip_az};
    for (int k = 0; k < 2; k++) {
        int pen = 0;
        cairo_save(cr);
        cairo_rectangle(cr, px, py - 1, pw, ph + 2);
        cairo_clip(cr);
        for (int i = 0; i < d->nstrip; i++) {
            double x = px + pw * (1.0 - (tn - d->strip_t[i]) / 10.0);
            double v = series[k][i];
            if (!isfinite(v)) {
                pen = 0;
                continue;
            }
            double y = py + ph * (0.5 - 0.5 * v / (60.0 / SCN_R2D));
            if (pen)
                cairo_line_to(cr, x, y);
            else
                cairo_move_to(cr, x, y);
            pen = 1;
        }
        if (k == 0) {
            cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
            cairo_set_line_width(cr, 1.0);
        } else {
            cairo_set_source_rgb(cr, 0.35, 1.0, 0.45);
            cairo_set_line_width(cr, 2.0);
        }
        cairo_stroke(cr);
        cairo_restore(cr);
    }
}

int rnd_hud_draw(uint8_t *pixels, int w, int h, const rnd_hud_data *d, unsigned layers, char *err,
                 size_t errlen)
{
    cairo_surface_t *sf =
        cairo_image_surface_create_for_data(pixels, CAIRO_FORMAT_ARGB32, w, h, w * 4);
    cairo_t *cr = cairo_create(sf);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        if (err) snprintf(err, errlen, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
        cairo_destroy(cr);
        cairo_surface_destroy(sf);
        return -1;
    }
    double fs = rnd_font_px(h);
    cairo_select_font_face(cr, "DejaVu Sans Mono", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    boxes b = {{-1, -1}, {-1, -1}, {0, 0}, {0, 0}};
    if (layers & RND_LAYER_HUD) {
        cairo_set_font_size(cr, fs);
        readout(cr, d, fs, &b);
        cairo_set_font_size(cr, 0.85 * fs);
        strip(cr, d, w, h, 0.85 * fs, &b);
        for (int i = 0; i < d->nviews; i++) {
            const rnd_view *v = &d->views[i];
            if (i > 0) { /* a divider between the two views of a layout */
                cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
                cairo_rectangle(cr, v->x - 1, 0, 2, h);
                cairo_fill(cr);
            }
            const char *title = v->title ? v->title : rnd_camera_name(d->camera);
            char up[24];
            size_t k = 0;
            for (; title[k] && k + 1 < sizeof up; k++)
                up[k] = (char)(title[k] >= 'a' && title[k] <= 'z' ? title[k] - 32 : title[k]);
            up[k] = 0;
            cairo_text_extents_t e;
            cairo_text_extents(cr, up, &e);
            double tx = v->x + v->w - e.x_advance - 12;
            panel(cr, tx - 6, 6, e.x_advance + 12, fs + 8);
            cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
            text_at(cr, tx, 6 + fs + 1, up);
        }
    }
    /* the grid's distance marks belong to the scene: drawn with the ground, not under a panel */
    if (layers & RND_LAYER_GROUND) {
        cairo_set_font_size(cr, 0.8 * fs);
        for (int i = 0; i < d->nlabels; i++) {
            cairo_text_extents_t e;
            cairo_text_extents(cr, d->labels[i].text, &e);
            if (covered(&b, d->labels[i].x, d->labels[i].y, e.x_advance, fs)) continue;
            cairo_set_source_rgba(cr, 0.05, 0.08, 0.04, 0.8);
            text_at(cr, d->labels[i].x + 1, d->labels[i].y + 1, d->labels[i].text);
            cairo_set_source_rgb(cr, 0.92, 0.95, 0.85);
            text_at(cr, d->labels[i].x, d->labels[i].y, d->labels[i].text);
        }
    }
    cairo_surface_flush(sf);
    int rc = cairo_status(cr) == CAIRO_STATUS_SUCCESS ? 0 : -1;
    if (rc && err) snprintf(err, errlen, "cairo: %s", cairo_status_to_string(cairo_status(cr)));
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return rc;
}
