/* PLplot implementation of rnd_plot_axes (see render/figure.h). PLplot draws through its
 * extcairo driver onto a page of ours (canvas.c), which is then written with render/png.h at
 * a low zlib level, on a thread of its own when the figure is drawn on a canvas (there PLplot
 * draws into a cairo recording that the thread replays onto the page first): PLplot's
 * pngcairo driver wrote with cairo's PNG writer at zlib's default level and adaptive filters,
 * a third of a run's wall time for three plots. Each curve is thinned to its envelope per
 * pixel column (render/envelope.h) before cairo strokes it. */
#define _POSIX_C_SOURCE 200809L /* open, close, O_CLOEXEC */
#include "render/figure.h"

#include <cairo.h>
#include <fcntl.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "canvas_internal.h"
#include "figure_text.h"
#include "figure_ticks.h"
#include "plplot_device.h"
#include "render/envelope.h"

/* The scale of the figure's text (plschr), the legend text's start right of the axes (a
 * fraction of the width), and the room kept free at the image's edges (pixels). */
#define TEXT_SCALE 0.8
#define LEGEND_TEXT 0.05
#define EDGE_PX 8.0
#define CHAR_PX_MAX 15.0 /* the characters' height (px) at most: see rnd_plot_axes_on */

static const int palette[RND_PALETTE_SIZE][3] = {
    {31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
    {255, 127, 14}, {23, 190, 207}, {127, 127, 127}, {188, 189, 34}};

/* Colour map 0 entries: 0 background, 1 black, 2.. the palette, 10.. the palette lightened. */
static void set_colours(void)
{
    plscmap0n(10 + RND_PALETTE_SIZE); /* room for the light shades */
    plscolbg(255, 255, 255);
    plscol0(1, 0, 0, 0);
    for (int i = 0; i < RND_PALETTE_SIZE; i++) {
        const int *c = palette[i];
        plscol0(2 + i, c[0], c[1], c[2]);
        plscol0(10 + i, 255 - (255 - c[0]) / 5, 255 - (255 - c[1]) / 5, 255 - (255 - c[2]) / 5);
    }
}

static int colour_of(int i) { return ((i % RND_PALETTE_SIZE) + RND_PALETTE_SIZE) % RND_PALETTE_SIZE; }

/* x as drawn: log10 on a logarithmic axis (NaN where x <= 0). */
static double xmap(const rnd_axes *a, double x) { return a->log_x ? (x > 0 ? log10(x) : NAN) : x; }

static void extend(double v, double *lo, double *hi)
{
    if (!isfinite(v)) return;
    if (v < *lo) *lo = v;
    if (v > *hi) *hi = v;
}

/* The data window of one axes, padded; equal scales widen the narrower side to the aspect of
 * the viewport (vw x vh pixels). */
static void window_of(const rnd_axes *a, double vw, double vh, double w[4])
{
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    for (int c = 0; c < a->ncurves; c++)
        for (size_t i = 0; i < a->curves[c].n; i++)
            if (isfinite(xmap(a, a->curves[c].x[i])) && isfinite(a->curves[c].y[i])) {
                extend(xmap(a, a->curves[c].x[i]), &xlo, &xhi);
                extend(a->curves[c].y[i], &ylo, &yhi);
            }
    for (int h = 0; h < a->nhlines; h++) extend(a->hlines[h].y, &ylo, &yhi);
    for (int b = 0; b < a->nbands; b++) { /* the bands span the run: show all of it */
        extend(a->bands[b].x0, &xlo, &xhi);
        extend(a->bands[b].x1, &xlo, &xhi);
    }
    if (!(xhi >= xlo)) xlo = 0, xhi = 1;
    if (!(yhi >= ylo)) ylo = 0, yhi = 1;
    double dx = xhi - xlo, dy = yhi - ylo;
    if (dx <= 1e-12 * fmax(1.0, fabs(xlo))) dx = fmax(1.0, fabs(xlo) * 0.1), xlo -= dx / 2, xhi += dx / 2;
    if (dy <= 1e-12 * fmax(1.0, fabs(ylo))) dy = fmax(1.0, fabs(ylo) * 0.1), ylo -= dy / 2, yhi += dy / 2;
    dx = xhi - xlo;
    dy = yhi - ylo;
    if (a->equal) { /* metres per pixel the same both ways */
        double s = fmax(dx / vw, dy / vh);
        double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
        dx = s * vw;
        dy = s * vh;
        xlo = cx - dx / 2, xhi = cx + dx / 2, ylo = cy - dy / 2, yhi = cy + dy / 2;
    }
    w[0] = xlo - 0.03 * dx, w[1] = xhi + 0.03 * dx, w[2] = ylo - 0.05 * dy, w[3] = yhi + 0.05 * dy;
}

/* Nonzero if v[0..n-1] never decreases. */
static int non_decreasing(const double *v, size_t n)
{
    for (size_t i = 1; i < n; i++)
        if (v[i] < v[i - 1]) return 0;
    return 1;
}

/* Draw one curve in the window w (x0, x1, y0, y1) that spans `columns` pixels across; bx, by
 * have room for the curve's points. */
static void draw_curve(const rnd_axes *a, const rnd_curve *c, double offset, const double w[4],
                       int columns, PLFLT *bx, PLFLT *by)
{
    static const PLINT marks[] = {4, 7, 5, 3, 6}; /* Hershey symbols via plpoin codes */
    plcol0(2 + colour_of(c->colour));
    plwidth(c->style == RND_MARKS ? 1.5 : 1.8);
    if (c->style == RND_DASHED) {
        PLINT mark = 1200, space = 800;
        plstyl(1, &mark, &space);
    }
    size_t run = 0;
    for (size_t i = 0; i <= c->n; i++) {
        int ok = i < c->n && isfinite(xmap(a, c->x[i])) && isfinite(c->y[i]);
        if (ok) {
            bx[run] = xmap(a, c->x[i]);
            by[run] = c->y[i] - offset;
            run++;
        }
        if ((!ok || i == c->n) && run > 0) {
            if (c->style == RND_MARKS) {
                plssym(0.0, 1.6);
                plpoin((PLINT)run, bx, by, marks[c->mark % 5]);
            } else if (run > 1) {
                if (non_decreasing(bx, run)) /* a trace over time or frequency: its envelope */
                    run = rnd_envelope(bx, by, run, w[0], w[1], columns, bx, by);
                plline((PLINT)run, bx, by);
            }
            run = 0;
        }
    }
    plstyl(0, NULL, NULL);
    plwidth(1.0);
}

/* The legend, right of the axes: curves, then bands (one entry per label), then lines; one
 * entry every 26 pixels (height_px: the axes' height), each text shortened to text_px. */
static void draw_legend(fig_meter *meter, const rnd_axes *a, double top, double bottom,
                        double height_px, double right, double text_px)
{
    const double l0 = right + 0.015, l1 = right + 0.045, tx = right + LEGEND_TEXT;
    char text[400];
    plvpor(0.0, 1.0, bottom, top);
    plwind(0, 1, 0, 1);
    double dy = fmin(0.12, 26.0 / height_px), y = 1.0 - 0.6 * dy;
    for (int c = 0; c < a->ncurves; c++) {
        const rnd_curve *cv = &a->curves[c];
        if (!cv->name || !cv->name[0]) continue;
        plcol0(2 + colour_of(cv->colour));
        PLFLT lx[2] = {l0, l1}, ly[2] = {y, y};
        if (cv->style == RND_MARKS) {
            static const PLINT marks[] = {4, 7, 5, 3, 6};
            PLFLT mx = 0.5 * (l0 + l1), my = y;
            plssym(0.0, 1.6);
            plpoin(1, &mx, &my, marks[cv->mark % 5]);
        } else {
            if (cv->style == RND_DASHED) {
                PLINT mark = 1200, space = 800;
                plstyl(1, &mark, &space);
            }
            plwidth(1.8);
            plline(2, lx, ly);
            plstyl(0, NULL, NULL);
            plwidth(1.0);
        }
        plcol0(1);
        fig_meter_fit(meter, TEXT_SCALE, cv->name, text_px, text, sizeof text);
        plptex(tx, y, 1, 0, 0, text);
        y -= dy;
    }
    for (int b = 0; b < a->nbands; b++) {
        const char *label = a->bands[b].label;
        if (!label || !label[0]) continue;
        int seen = 0;
        for (int j = 0; j < b; j++) seen |= a->bands[j].label && !strcmp(a->bands[j].label, label);
        if (seen) continue;
        plcol0(10 + colour_of(a->bands[b].colour));
        PLFLT bx[4] = {l0, l1, l1, l0}, by[4] = {y - 0.025, y - 0.025, y + 0.025, y + 0.025};
        plfill(4, bx, by);
        plcol0(1);
        fig_meter_fit(meter, TEXT_SCALE, label, text_px, text, sizeof text);
        plptex(tx, y, 1, 0, 0, text);
        y -= dy;
    }
    for (int h = 0; h < a->nhlines; h++) {
        plcol0(1);
        plwidth(2.0);
        PLINT mark = 600, space = 400;
        plstyl(1, &mark, &space);
        PLFLT lx[2] = {l0, l1}, ly[2] = {y, y};
        plline(2, lx, ly);
        plstyl(0, NULL, NULL);
        plwidth(1.0);
        plcol0(1);
        fig_meter_fit(meter, TEXT_SCALE, a->hlines[h].label ? a->hlines[h].label : "", text_px, text, sizeof text);
        plptex(tx, y, 1, 0, 0, text);
        y -= dy;
    }
}

/* The window of axes i (x0, x1, y0, y1) with the axes between left and right (fractions of
 * the width) and vh pixels high, and the offset its y values are drawn about: a small
 * variation on a large value (an altitude of 5000 m changing by centimetres) would get
 * identical tick labels, so it is plotted about a round reference named in the label. */
static void axes_window(const rnd_axes *axes, int i, double left, double right, int width,
                        double vh, double w[4], double *offset)
{
    const rnd_axes *a = &axes[i];
    window_of(a, (right - left) * width, vh, w);
    if (a->shared_x && i > 0) { /* the first axes' x window */
        double w0[4];
        window_of(&axes[0], (right - left) * width, vh, w0);
        w[0] = w0[0], w[1] = w0[1];
    }
    *offset = 0.0;
    double mag = fmax(fabs(w[2]), fabs(w[3]));
    if (!a->equal && w[3] > w[2] && w[3] - w[2] < 1e-2 * mag) {
        double unit = pow(10.0, ceil(log10(w[3] - w[2])));
        *offset = unit * round(0.5 * (w[2] + w[3]) / unit);
        w[2] -= *offset;
        w[3] -= *offset;
    }
}

/* The numbered ticks of [lo, hi] with interval step, as PLplot places them: k from first. */
static void tick_range(double lo, double hi, double step, long *first, long *last)
{
    *first = (long)ceil(lo / step - 1e-9);
    *last = (long)floor(hi / step + 1e-9);
}

/* PLplot's label function for the linear axes (option "o"): the ticks of the current
 * window's axis, formatted as fig_ticks_for says (no multiplier of PLplot's own). */
static void tick_label(PLINT axis, PLFLT value, char *label, PLINT length, PLPointer data)
{
    (void)data;
    PLFLT x0, x1, y0, y1;
    plgvpw(&x0, &x1, &y0, &y1);
    fig_ticks t = axis == PL_X_AXIS ? fig_ticks_for(x0, x1) : fig_ticks_for(y0, y1);
    fig_tick_text(&t, value, label, (size_t)length);
}

/* The y label's distance from the axes in character heights (ch pixels): beyond the widest
 * y tick label of window w (drawn 0.5 character heights from the axes), 5 at least. */
static double ylabel_disp(fig_meter *meter, const double w[4], double ch)
{
    fig_ticks t = fig_ticks_for(w[2], w[3]);
    long k0, k1;
    tick_range(w[2], w[3], t.step, &k0, &k1);
    double widest = 0;
    char text[64];
    size_t longest = 0; /* only the longest labels are measured: the font's digits are alike */
    for (int pass = 0; pass < 2; pass++)
        for (long k = k0; k <= k1 && k - k0 < 100; k++) {
            fig_tick_text(&t, (double)k * t.step, text, sizeof text);
            if (pass == 0) longest = strlen(text) > longest ? strlen(text) : longest;
            else if (strlen(text) == longest) widest = fmax(widest, fig_meter_width(meter, TEXT_SCALE, text));
        }
    return fmax(5.0, 0.5 + widest / ch + 1.1);
}

int rnd_plot_axes(const char *png_path, int width, int height, const rnd_axes *axes, int naxes,
                  char *err, size_t errlen)
{
    return rnd_plot_axes_on(NULL, png_path, width, height, axes, naxes, err, errlen);
}

int rnd_plot_axes_on(rnd_canvas *canvas, const char *png_path, int width, int height,
                     const rnd_axes *axes, int naxes, char *err, size_t errlen)
{
    size_t nmax = 2;
    int points = 0;
    for (int a = 0; axes && a < naxes; a++)
        for (int c = 0; c < axes[a].ncurves; c++) {
            if (axes[a].curves[c].n > nmax) nmax = axes[a].curves[c].n;
            for (size_t i = 0; i < axes[a].curves[c].n && !points; i++)
                points = isfinite(axes[a].curves[c].x[i]) && isfinite(axes[a].curves[c].y[i]);
        }
    if (!png_path || !axes || naxes < 1 || !points || width < 100 || height < 100) {
        if (err) snprintf(err, errlen, "%s: nothing to plot", png_path ? png_path : "(null)");
        return -1;
    }
    if (!rnd_plplot_has_extcairo()) {
        if (err) snprintf(err, errlen, "%s: PLplot has no extcairo device (its cairo driver, "
                          "plplot-driver-cairo, is not installed or PLPLOT_DRV_DIR points elsewhere)", png_path);
        return -3;
    }
    /* fail before drawing, with the file's name. Not truncated: the PNG is written beside it
     * and renamed over it (render/png.h), which frees an old file's blocks on the encoding
     * thread; truncating one here cost the drawing thread 1 to 3 ms a figure on ext4. */
    int probe = open(png_path, O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (probe < 0) {
        if (err) snprintf(err, errlen, "%s: cannot open for writing", png_path);
        return -3;
    }
    close(probe);
    PLFLT *bx = malloc(nmax * sizeof *bx), *by = malloc(nmax * sizeof *by);
    /* On a canvas PLplot draws into a recording, which the page's encoding thread replays onto
     * the pixels (canvas_internal.h): the rasterising, most of the drawing, runs beside the
     * next figure. The recording starts white, as the page would. */
    cairo_surface_t *surface = NULL;
    rnd_canvas_page *page = rnd_canvas_page_get(canvas, width, height, canvas ? NULL : &surface);
    if (page && canvas) {
        cairo_rectangle_t extents = {0, 0, width, height};
        surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR, &extents);
    }
    cairo_t *cr = page && surface ? cairo_create(surface) : NULL;
    if (!bx || !by || !cr || cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
        free(bx);
        free(by);
        if (cr) cairo_destroy(cr);
        cairo_surface_destroy(surface);
        rnd_canvas_page_drop(canvas, page);
        if (err) snprintf(err, errlen, "%s: out of memory", png_path);
        return -2;
    }
    if (canvas) {
        cairo_save(cr);
        cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
        cairo_paint(cr);
        cairo_restore(cr);
    }
    char geometry[32];
    snprintf(geometry, sizeof geometry, "%dx%d", width, height);
    PLINT stream;
    plmkstrm(&stream); /* a fresh stream: no state leaks between figures */
    plsdev("extcairo");
    plsetopt("geometry", geometry);
    set_colours();
    plinit();
    pl_cmd(PLESC_DEVINIT, cr);
    pladv(0);
    plschr(0.0, TEXT_SCALE);
    PLFLT spa[4], chr_def, chr_mm;
    plgspa(&spa[0], &spa[1], &spa[2], &spa[3]);
    plgchr(&chr_def, &chr_mm);
    /* PLplot sizes its characters with the page: on a tall figure of many panels (bg.png of
     * seven outputs, 1900 px) they grew to 22 px while each panel stayed ~230 px high, and the
     * labels were cut to fit. Above CHAR_PX_MAX (the size on an 860 px figure) they are held
     * there, so a figure's text is the same size whatever its number of panels. */
    const double px_per_mm = width / (spa[1] - spa[0]);
    if (chr_mm * px_per_mm > CHAR_PX_MAX) {
        plschr(chr_def * CHAR_PX_MAX / (chr_mm * px_per_mm), TEXT_SCALE);
        plgchr(&chr_def, &chr_mm);
    }
    fig_meter meter;
    (void)fig_meter_open(&meter, chr_def); /* without memory, widths of 0: as before */
    const double ch = chr_mm * px_per_mm; /* the character height in pixels */
    /* margins in pixels: the title above, the x label below, tick labels between axes that
     * do not share x (axes that share it show the numbers on the last only) */
    int shared = naxes > 1 && axes[naxes - 1].shared_x;
    /* the legend's column is as wide as its longest entry as drawn, plus the line sample; an
     * entry too long for the column's widest (the axes keep 43% of the width) is shortened */
    double longest = 0;
    for (int i = 0; i < naxes; i++) {
        for (int c = 0; c < axes[i].ncurves; c++)
            longest = fmax(longest, fig_meter_width(&meter, TEXT_SCALE, axes[i].curves[c].name));
        for (int b = 0; b < axes[i].nbands; b++)
            longest = fmax(longest, fig_meter_width(&meter, TEXT_SCALE, axes[i].bands[b].label));
        for (int h = 0; h < axes[i].nhlines; h++)
            longest = fmax(longest, fig_meter_width(&meter, TEXT_SCALE, axes[i].hlines[h].label));
    }
    /* 2 px more: ink extents are whole pixels */
    const double right = fmin(0.80, fmax(0.55, 1.0 - (LEGEND_TEXT * width + longest + 2.0 + EDGE_PX) / width));
    const double legend_px = (1.0 - right - LEGEND_TEXT) * width - EDGE_PX; /* the text's room */
    /* PLplot sizes its characters with the page (ch is 15 px on an 860 px figure, 21 px on a
     * 1640 px one), and pllab puts the title 2 character heights above the axes and the x label
     * 3.2 below: the margins hold those distances and the text's own height */
    const double top = 1.0 - fmax(50.0, 3.0 * ch + EDGE_PX) / height;
    const double bottom = fmax(75.0, 4.2 * ch + EDGE_PX) / height;
    const double gap = (shared ? 22.0 : 80.0) / height;
    double h = (top - bottom - gap * (naxes - 1)) / naxes;
    /* the left margin holds the widest y tick label and the y label beside it */
    double left = 0.12;
    double *first = malloc((size_t)naxes * 5 * sizeof *first); /* each axes' window and label distance */
    for (int i = 0; i < naxes; i++) {
        double w[4], offset;
        axes_window(axes, i, 0.12, right, width, h * height, w, &offset);
        double disp = ylabel_disp(&meter, w, ch);
        if (first) memcpy(first + 5 * i, w, sizeof w), first[5 * i + 4] = disp;
        left = fmax(left, fmin(0.3, ((disp + 0.8) * ch + EDGE_PX) / width));
    }
    plslabelfunc(tick_label, NULL);
    for (int i = 0; i < naxes; i++) {
        const rnd_axes *a = &axes[i];
        double y1 = top - i * (h + gap), y0 = y1 - h;
        double w[4], offset;
        axes_window(axes, i, left, right, width, h * height, w, &offset);
        /* the y label: with its multiplier, about its offset, shortened to the panel */
        fig_ticks yt = fig_ticks_for(w[2], w[3]);
        char ylabel[400], text[400];
        fig_label_scaled(a->ylabel, yt.exponent, ylabel, sizeof ylabel);
        if (offset != 0.0) {
            size_t used = strlen(ylabel);
            snprintf(ylabel + used, sizeof ylabel - used, ", from %.10g", offset);
        }
        plvpor(left, right, y0, y1);
        plwind(w[0], w[1], w[2], w[3]);
        for (int b = 0; b < a->nbands; b++) { /* the bands under everything */
            double x0 = fmax(a->bands[b].x0, w[0]), x1 = fmin(a->bands[b].x1, w[1]);
            if (!(x1 > x0)) continue;
            plcol0(10 + colour_of(a->bands[b].colour));
            PLFLT fx[4] = {x0, x1, x1, x0}, fy[4] = {w[2], w[2], w[3], w[3]};
            plfill(4, fx, fy);
        }
        plcol0(1);
        int numbers = !(shared && i < naxes - 1);
        fig_ticks xt = fig_ticks_for(w[0], w[1]);
        if (a->log_x) /* PLplot's labels: powers of ten, never scaled */
            plbox(numbers ? "bcnstgl" : "bcstgl", 0, 0, "bcnstvgo", yt.step, yt.nsub);
        else
            plbox(numbers ? "bcnstgo" : "bcstg", xt.step, xt.nsub, "bcnstvgo", yt.step, yt.nsub);
        /* the x label names the x multiplier where the numbers are */
        char xlabel[400] = "";
        if (numbers && a->xlabel) fig_label_scaled(a->xlabel, a->log_x ? 0 : xt.exponent, xlabel, sizeof xlabel);
        else if (a->xlabel) snprintf(xlabel, sizeof xlabel, "%s", a->xlabel);
        /* the title and the x label are centred on the axes: each half fits its side */
        const double centre = 0.5 * (left + right) * width;
        const double across = 2.0 * fmin(centre, width - centre) - 2 * EDGE_PX;
        char title[400];
        fig_meter_fit(&meter, TEXT_SCALE, a->title ? a->title : "", across, title, sizeof title);
        fig_meter_fit(&meter, TEXT_SCALE, xlabel, across, text, sizeof text);
        pllab(text, "", title);
        fig_meter_fit(&meter, TEXT_SCALE, ylabel, h * height + 0.5 * gap * height, text, sizeof text);
        /* the distance measured for the first layout, unless the window moved with the margin
         * (an equal-scale map) */
        double disp = first && !memcmp(first + 5 * i, w, sizeof w) ? first[5 * i + 4] : ylabel_disp(&meter, w, ch);
        plmtex("l", fmin(disp, left * width / ch - 0.8), 0.5, 0.5, text);
        for (int hl = 0; hl < a->nhlines; hl++) { /* reference lines: black, dashed */
            plcol0(1);
            plwidth(2.0);
            PLINT mark = 600, space = 400;
            plstyl(1, &mark, &space);
            PLFLT lx[2] = {w[0], w[1]}, ly[2] = {a->hlines[hl].y - offset, a->hlines[hl].y - offset};
            plline(2, lx, ly);
            plstyl(0, NULL, NULL);
            plwidth(1.0);
            plcol0(1);
        }
        for (int v = 0; v < a->nvlines; v++) { /* markers: grey, dashed, labelled at the top */
            double xv = xmap(a, a->vlines[v].x);
            if (!(xv >= w[0] && xv <= w[1])) continue;
            plcol0(2 + 6);
            PLINT mark = 300, space = 300;
            plstyl(1, &mark, &space);
            PLFLT lx[2] = {xv, xv}, ly[2] = {w[2], w[3]};
            plline(2, lx, ly);
            plstyl(0, NULL, NULL);
            plcol0(1);
            plschr(0.0, 0.65); /* the label level, beside the line, one line lower per marker */
            double right_half = xv > 0.5 * (w[0] + w[1]);
            /* the label runs towards the far side of the axes, and stops there */
            double room = (right_half ? xv - w[0] : w[1] - xv) / (w[1] - w[0]) * (right - left) * width - EDGE_PX;
            fig_meter_fit(&meter, 0.65, a->vlines[v].label ? a->vlines[v].label : "", room, text, sizeof text);
            plptex(xv + (right_half ? -1 : 1) * 0.005 * (w[1] - w[0]), w[3] - 0.08 * (w[3] - w[2]) * (1 + v % 4),
                   1, 0, right_half ? 1.0 : 0.0, text);
            plschr(0.0, TEXT_SCALE);
        }
        const int columns = (int)ceil((right - left) * width);
        for (int c = 0; c < a->ncurves; c++) draw_curve(a, &a->curves[c], offset, w, columns, bx, by);
        draw_legend(&meter, a, y1, y0, h * height, right, legend_px);
    }
    plslabelfunc(NULL, NULL);
    fig_meter_close(&meter);
    free(first);
    plend1();
    free(bx);
    free(by);
    cairo_destroy(cr);
    if (canvas) return rnd_canvas_page_write_recording(canvas, page, surface, png_path, err, errlen);
    cairo_surface_flush(surface);
    cairo_surface_destroy(surface);
    return rnd_canvas_page_write(canvas, page, png_path, err, errlen);
}
