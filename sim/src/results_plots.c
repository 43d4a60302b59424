/* The plots of a run (scanner.png, aircraft.png, track.png) from the kept sample columns,
 * drawn with render/plot.h. Angles are shown in degrees. */
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/draw.h"
#include "render/figure.h"
#include "render/plot.h"
#include "results_internal.h"
#include "samples_internal.h"


/* A column by name, scaled into a new array (free with free). NULL if out of memory. */
static double *column(double *const *col, size_t n, const char *name, double scale)
{
    int i = scn_sensor_index(name);
    double *out = malloc((n ? n : 1) * sizeof *out);
    if (!out || i < 0) {
        free(out);
        return NULL;
    }
    for (size_t k = 0; k < n; k++) out[k] = col[i][k] * scale;
    return out;
}

enum { C_T, C_ALPHA, C_ALPHA_D, C_EPS, C_EPS_D, C_AERR, C_EERR, C_PE, C_IAZ, C_IEL, C_PSI, C_THETA,
       C_PHI, C_P, C_Q, C_R, C_NORTH, C_EAST, C_ALT, NCOLS };

static int any_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) return 1;
    return 0;
}

/* The spread of v (max - min over finite values). */
static double spread(const double *v, size_t n)
{
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) lo = fmin(lo, v[i]), hi = fmax(hi, v[i]);
    return hi > lo ? hi - lo : 0.0;
}

/* The largest |v| over finite values (0 for none). */
static double largest(const double *v, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) m = fmax(m, fabs(v[i]));
    return m;
}

/* scanner.png has 4 or 5 panels (with the pointing error where it is defined), aircraft.png 3,
 * track.png is 800 x 800. */
enum { SCANNER_PANELS_MAX = 5, AIRCRAFT_PANELS = 3, TRACK_SIZE = 800 };
/* track.png is drawn in km when a coordinate reaches this many metres */
#define TRACK_KM 1e4

void sim_results_plots_prepare(rnd_canvas *canvas)
{
    int w[3], h[3];
    rnd_plot_panels_size(NULL, SCANNER_PANELS_MAX, &w[0], &h[0]); /* at its largest */
    rnd_plot_panels_size(NULL, AIRCRAFT_PANELS, &w[1], &h[1]);
    w[2] = h[2] = TRACK_SIZE;
    (void)rnd_canvas_prepare(canvas, w, h, 3); /* without a thread the pages come when drawn */
}

/* The figures of a run, in the order they are drawn. */
static const char *const figure_names[3] = {"scanner.png", "aircraft.png", "track.png"};

int sim_results_plots(rnd_canvas *shared, const char *dir, const char *title, double *const *col,
                      size_t n, char *err, size_t errlen)
{
    static const struct { const char *name; double scale; } want[NCOLS] = {
        {"t", 1}, {"alpha", SCN_R2D}, {"alpha_d", SCN_R2D}, {"epsilon", SCN_R2D}, {"epsilon_d", SCN_R2D},
        {"alpha_error", SCN_R2D}, {"epsilon_error", SCN_R2D}, {"pointing_error", SCN_R2D}, {"i_az", 1}, {"i_el", 1},
        {"psi", SCN_R2D}, {"theta", SCN_R2D}, {"phi", SCN_R2D}, {"p", SCN_R2D}, {"q", SCN_R2D}, {"r", SCN_R2D},
        {"x", 1}, {"y", 1}, {"z", -1}};
    double *c[NCOLS] = {0};
    int rc = 0, drawn = 0; /* drawn: figures handed to the canvas, as figure_names */
    for (int k = 0; k < NCOLS && !rc; k++)
        if (!(c[k] = column(col, n, want[k].name, want[k].scale))) rc = -1;
    /* the three figures share their pixels */
    rnd_canvas *canvas = shared ? shared : rnd_canvas_create();
    if (rc || !canvas) { /* no memory, unless the drawing module is missing (it says where) */
        if (rc || rnd_draw_available(err, errlen) == 0) snprintf(err, errlen, "out of memory");
        rc = -1;
        goto done;
    }
    char path[1200], head[256];
    /* scanner.png: each axis with its demand (dashed, drawn over it so both show), the
     * tracking errors, the pointing error where it is defined, the currents (the command is
     * the current demand at 1 A/V: not drawn twice) */
    rnd_series az[] = {{"alpha", c[C_ALPHA]}, {"alpha_d", c[C_ALPHA_D], 1}};
    rnd_series el[] = {{"epsilon", c[C_EPS]}, {"epsilon_d", c[C_EPS_D], 1}};
    rnd_series errs[] = {{"azimuth", c[C_AERR]}, {"elevation", c[C_EERR]}}; /* demand - resolver */
    rnd_series pointing[] = {{"error", c[C_PE]}};
    rnd_series currents[] = {{"i_az", c[C_IAZ]}, {"i_el", c[C_IEL]}};
    rnd_panel scanner[SCANNER_PANELS_MAX] = {{"azimuth (deg)", az, 2}, {"elevation (deg)", el, 2},
                            {"error (deg)", errs, 2}, {"current (A)", currents, 2}};
    int np = 4;
    if (any_finite(c[C_PE], n)) { /* before the currents */
        scanner[4] = scanner[3];
        scanner[3] = (rnd_panel){"pointing (deg)", pointing, 1};
        np = 5;
    }
    snprintf(head, sizeof head, "%s: scanner", title);
    rnd_figure fig = {.title = head, .xlabel = "t (s)", .canvas = canvas};
    snprintf(path, sizeof path, "%s/scanner.png", dir);
    if ((rc = rnd_plot_panels(path, &fig, c[C_T], n, scanner, np, err, errlen))) goto done;
    drawn = 1;

    rnd_series att[] = {{"psi", c[C_PSI]}, {"theta", c[C_THETA]}, {"phi", c[C_PHI]}};
    rnd_series rates[] = {{"p", c[C_P]}, {"q", c[C_Q]}, {"r", c[C_R]}};
    rnd_series alt[] = {{"altitude", c[C_ALT]}};
    rnd_panel aircraft[AIRCRAFT_PANELS] = {{"attitude (deg)", att, 3}, {"body rate (deg/s)", rates, 3},
                                           {"altitude (m)", alt, 1}};
    snprintf(head, sizeof head, "%s: aircraft", title);
    fig.title = head;
    snprintf(path, sizeof path, "%s/aircraft.png", dir);
    if ((rc = rnd_plot_panels(path, &fig, c[C_T], n, aircraft, AIRCRAFT_PANELS, err, errlen))) goto done;
    drawn = 2;

    /* track.png: the north-east track at equal scales; none when the aircraft stays put. Its
     * axes name their unit, m or km; the figure writes any other multiplier into the label */
    if (spread(c[C_NORTH], n) + spread(c[C_EAST], n) < 1.0) goto done;
    /* in km once metres would need five digits (as fig13_xy.png, which is always in km) */
    const int km = largest(c[C_NORTH], n) >= TRACK_KM || largest(c[C_EAST], n) >= TRACK_KM;
    for (size_t i = 0; km && i < n; i++) c[C_NORTH][i] /= 1000.0, c[C_EAST][i] /= 1000.0;
    rnd_curve track = {"aircraft", c[C_EAST], c[C_NORTH], n, 0, RND_LINE, 0};
    snprintf(head, sizeof head, "%s: X-Y track", title);
    rnd_axes map = {.title = head, .xlabel = km ? "east (km)" : "east (m)",
                    .ylabel = km ? "north (km)" : "north (m)", .equal = 1,
                    .curves = &track, .ncurves = 1};
    snprintf(path, sizeof path, "%s/track.png", dir);
    rc = rnd_plot_axes_on(canvas, path, TRACK_SIZE, TRACK_SIZE, &map, 1, err, errlen);
    if (!rc) drawn = 3;
done:
    if (rnd_canvas_finish(canvas, rc ? NULL : err, errlen) && !rc) rc = -3; /* the PNGs written */
    /* a figure not drawn this time (after a failure, or track.png for an aircraft that stays
     * put) must not be left from an earlier run in this directory, looking current; one whose
     * encoding failed was removed by the canvas */
    for (int k = drawn; k < 3; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, figure_names[k]);
        remove(path);
    }
    if (!shared) rnd_canvas_destroy(canvas);
    for (int k = 0; k < NCOLS; k++) free(c[k]);
    return rc;
}
