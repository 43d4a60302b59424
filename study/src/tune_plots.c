/* Plots of a tuning run (tune_internal.h) through render/plot.h. */
#define _POSIX_C_SOURCE 200809L
#include "render/plot.h"
#include "tune_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int std_tune_plot_convergence(const char *dir, const char *name, const double *cost, const double *violation,
                              long n, char *err, size_t len)
{
    if (n < 2) return 0;
    double *x = malloc((size_t)n * sizeof *x), *best = malloc((size_t)n * sizeof *best),
           *viol = malloc((size_t)n * sizeof *viol);
    int rc = -1;
    if (!x || !best || !viol) {
        snprintf(err, len, "out of memory");
        goto out;
    }
    double b = NAN;
    for (long i = 0; i < n; i++) {
        x[i] = (double)i;
        if (isfinite(cost[i]) && violation[i] <= 0 && !(cost[i] >= b)) b = cost[i];
        best[i] = b;
        viol[i] = violation[i] > 0 ? violation[i] : 0.0;
    }
    rnd_series s1[] = {{"each", cost}, {"best met", best}};
    rnd_series s2[] = {{"worst", viol}};
    rnd_panel panels[] = {{"cost", s1, 2}, {"constraint violation", s2, 1}};
    char title[300], png[1300];
    snprintf(title, sizeof title, "%s: convergence", name);
    snprintf(png, sizeof png, "%s/convergence.png", dir);
    rnd_figure fig = {.title = title, .xlabel = "evaluation", .height = 720};
    rc = rnd_plot_panels(png, &fig, x, (size_t)n, panels, 2, err, len);
out:
    free(x);
    free(best);
    free(viol);
    return rc;
}

int std_tune_plot_judge(const std_tune *t, int judge, const double *x_start, const double *x_best,
                        const char *dir, char *err, size_t len)
{
    const std_judge *j = &t->judges[judge];
    if (j->kind != STD_JUDGE_STEP && j->kind != STD_JUDGE_BODE) return 0;
    enum { CAP = 20000 };
    double *x0 = malloc(CAP * sizeof(double)), *y0 = malloc(CAP * sizeof(double)),
           *x1 = malloc(CAP * sizeof(double)), *y1 = malloc(CAP * sizeof(double));
    double fig[STD_JUDGE_FIGURES_MAX];
    size_t n0 = 0, n1 = 0;
    char msg[600], png[1300], title[300];
    int rc = -1;
    if (!x0 || !y0 || !x1 || !y1) {
        snprintf(err, len, "out of memory");
        goto out;
    }
    if (std_judge_eval(t, j, x_start, NULL, fig, x0, y0, CAP, &n0, msg, sizeof msg) ||
        std_judge_eval(t, j, x_best, NULL, fig, x1, y1, CAP, &n1, msg, sizeof msg)) {
        snprintf(err, len, "judge %s: %s", j->name, msg);
        goto out;
    }
    size_t n = n0 < n1 ? n0 : n1; /* the same sample times (rig output grid / sweep points) */
    int step = j->kind == STD_JUDGE_STEP;
    rnd_series s[] = {{"start", y0}, {"tuned", y1}};
    rnd_panel panel = {step ? "angle (deg)" : "|T| / |T(0)| (dB)", s, 2};
    snprintf(title, sizeof title, "%s: %s %s", t->name, j->name, step ? "step response" : "closed loop");
    snprintf(png, sizeof png, "%s/%s_%s.png", dir, step ? "step" : "bode", j->name);
    /* render/plot.h keeps 5 % of the height for the title: 720 px leave it room */
    rnd_figure f = {.title = title, .xlabel = step ? "time (s)" : "frequency (Hz)", .log_x = !step, .height = 720};
    rc = rnd_plot_panels(png, &f, x0, n, &panel, 1, err, len);
out:
    free(x0);
    free(y0);
    free(x1);
    free(y1);
    return rc;
}
