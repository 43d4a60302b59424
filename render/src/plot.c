/* rnd_plot_panels: a column of panels over one x, drawn by rnd_plot_axes (figure.c). */
#include "render/plot.h"

#include <stdio.h>
#include <stdlib.h>

void rnd_plot_panels_size(const rnd_figure *fig, int npanels, int *width, int *height)
{
    *width = fig && fig->width > 0 ? fig->width : 1000;
    *height = fig && fig->height > 0 ? fig->height : 260 * npanels + 80;
}

int rnd_plot_panels(const char *png_path, const rnd_figure *fig, const double *x, size_t n,
                    const rnd_panel *panels, int npanels, char *err, size_t errlen)
{
    if (!png_path || !fig || !x || n < 2 || !panels || npanels < 1) {
        if (err) snprintf(err, errlen, "%s: nothing to plot (need at least 2 points and 1 panel)",
                          png_path ? png_path : "(null)");
        return -1;
    }
    int ncurves = 0;
    for (int p = 0; p < npanels; p++) ncurves += panels[p].nseries;
    rnd_axes *axes = calloc((size_t)npanels, sizeof *axes);
    rnd_curve *curves = calloc((size_t)(ncurves ? ncurves : 1), sizeof *curves);
    if (!axes || !curves) {
        free(axes);
        free(curves);
        if (err) snprintf(err, errlen, "%s: out of memory", png_path);
        return -2;
    }
    rnd_curve *c = curves;
    for (int p = 0; p < npanels; p++) {
        const rnd_panel *pn = &panels[p];
        rnd_axes *a = &axes[p];
        a->title = p == 0 ? fig->title : NULL;
        a->xlabel = p == npanels - 1 ? fig->xlabel : NULL;
        a->ylabel = pn->ylabel;
        a->log_x = fig->log_x;
        a->shared_x = 1;
        a->curves = c;
        a->ncurves = pn->nseries;
        a->hlines = pn->hlines;
        a->nhlines = pn->nhlines;
        a->vlines = fig->vlines;
        a->nvlines = fig->nvlines;
        for (int s = 0; s < pn->nseries; s++, c++)
            *c = (rnd_curve){pn->series[s].name, x, pn->series[s].y, n, s, pn->series[s].dashed ? RND_DASHED : RND_LINE, 0};
    }
    int width, height;
    rnd_plot_panels_size(fig, npanels, &width, &height);
    int rc = rnd_plot_axes_on(fig->canvas, png_path, width, height, axes, npanels, err, errlen);
    free(axes);
    free(curves);
    return rc;
}
