/* The plots of a run (scanner.png, aircraft.png, track.png) from the kept sample columns,
 * drawn with render/plot.h. Angles are shown in degrees. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/plot.h"
#include "results_internal.h"
#include "samples_internal.h"

#define R2D (180.0 / 3.14159265358979323846)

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

enum { C_T, C_ALPHA, C_ALPHA_D, C_EPS, C_EPS_D, C_PE, C_IAZ, C_IEL, C_UAZ, C_UEL, C_PSI, C_THETA,
       C_PHI, C_P, C_Q, C_R, C_NORTH, C_EAST, C_ALT, NCOLS };

int sim_results_plots(const char *dir, const char *title, double *const *col, size_t n, char *err,
                      size_t errlen)
{
    static const struct { const char *name; double scale; } want[NCOLS] = {
        {"t", 1}, {"alpha", R2D}, {"alpha_d", R2D}, {"epsilon", R2D}, {"epsilon_d", R2D},
        {"pointing_error", R2D}, {"i_az", 1}, {"i_el", 1}, {"u_az", 1}, {"u_el", 1},
        {"psi", R2D}, {"theta", R2D}, {"phi", R2D}, {"p", R2D}, {"q", R2D}, {"r", R2D},
        {"x", 1}, {"y", 1}, {"z", -1}};
    double *c[NCOLS] = {0};
    int rc = 0;
    for (int k = 0; k < NCOLS && !rc; k++)
        if (!(c[k] = column(col, n, want[k].name, want[k].scale))) rc = -1;
    if (rc) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    char path[1200], head[256];
    rnd_series angles[] = {{"alpha", c[C_ALPHA]}, {"alpha_d", c[C_ALPHA_D]},
                           {"epsilon", c[C_EPS]}, {"epsilon_d", c[C_EPS_D]}};
    rnd_series pointing[] = {{"error", c[C_PE]}};
    rnd_series currents[] = {{"i_az", c[C_IAZ]}, {"i_el", c[C_IEL]}};
    rnd_series commands[] = {{"u_az", c[C_UAZ]}, {"u_el", c[C_UEL]}};
    rnd_panel scanner[] = {{"joint angle (deg)", angles, 4}, {"pointing error (deg)", pointing, 1},
                           {"current (A)", currents, 2}, {"command (V)", commands, 2}};
    snprintf(head, sizeof head, "%s: scanner", title);
    rnd_figure fig = {.title = head, .xlabel = "t (s)"};
    snprintf(path, sizeof path, "%s/scanner.png", dir);
    if ((rc = rnd_plot_panels(path, &fig, c[C_T], n, scanner, 4, err, errlen))) goto done;

    rnd_series att[] = {{"psi", c[C_PSI]}, {"theta", c[C_THETA]}, {"phi", c[C_PHI]}};
    rnd_series rates[] = {{"p", c[C_P]}, {"q", c[C_Q]}, {"r", c[C_R]}};
    rnd_series alt[] = {{"altitude", c[C_ALT]}};
    rnd_panel aircraft[] = {{"attitude (deg)", att, 3}, {"body rate (deg/s)", rates, 3},
                            {"altitude (m)", alt, 1}};
    snprintf(head, sizeof head, "%s: aircraft", title);
    fig.title = head;
    snprintf(path, sizeof path, "%s/aircraft.png", dir);
    if ((rc = rnd_plot_panels(path, &fig, c[C_T], n, aircraft, 3, err, errlen))) goto done;

    rnd_series track[] = {{"north (m)", c[C_NORTH]}};
    rnd_panel tp[] = {{"north (m)", track, 1}};
    snprintf(head, sizeof head, "%s: X-Y track", title);
    rnd_figure tf = {.title = head, .xlabel = "east (m)", .width = 800, .height = 800};
    snprintf(path, sizeof path, "%s/track.png", dir);
    rc = rnd_plot_panels(path, &tf, c[C_EAST], n, tp, 1, err, errlen);
done:
    for (int k = 0; k < NCOLS; k++) free(c[k]);
    return rc;
}
