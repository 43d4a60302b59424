/* The tuning run (std_tune.h): NLopt on the parameters scaled to [0, 1], a global method on
 * the box and then a local derivative-free one from the best point; every evaluation runs the
 * judges in parallel (threads here, MPI ranks in tune_mpi.c) and is one row of
 * DIR/results.csv. NLopt asks for one point at a time, so the parallelism is over the judges
 * of that point; the point's row is a function of the judges' own results alone, so it does
 * not depend on how many threads or ranks ran them, or in which order they finished. */
#define _POSIX_C_SOURCE 200809L
#include "journal.h"
#include "render/files.h"
#include "runner_internal.h"
#include "study/std_run.h"
#include "study/std_tune.h"
#include "tune_internal.h"
#include "units_internal.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FAILED_COST 1e9      /* the cost of a point whose judges failed */
#define FAILED_VIOLATION 1e3 /* and its constraint violation (normalised) */

typedef struct tuner {
    const std_tune *t;
    const std_tune_options *opt;
    const std_judge_runner *jr;
    int nfig, *off;
    /* per judge at the point being evaluated: status, message, time; and the order to start them */
    int *jstatus, *order;
    char (*jmsg)[STD_JUDGE_MSG];
    double *jsec;
    FILE *csv;
    long evals;
    const char *phase;
    /* the last evaluation (NLopt asks for the cost and the constraints at the same point) */
    double *last_u, *last_fig, *last_g, last_cost;
    int have_last;
    double *best_x, *best_fig, best_cost, best_viol;
    double *hist_cost, *hist_viol;
    long hist_cap;
    int io_failed;
} tuner;

static double to_x(const std_param *p, double u) { return p->lo + (p->hi - p->lo) * u; }

/* The next point's order of the judges: the slowest at the last point first (ties in file
 * order), so that the longest judge does not start last and keep the others waiting. */
static void order_by_time(tuner *tn)
{
    int n = tn->t->njudges, *o = tn->order;
    for (int k = 0; k < n; k++) o[k] = k;
    for (int k = 1; k < n; k++) /* insertion sort: stable, a handful of judges */
        for (int i = k; i > 0 && tn->jsec[o[i]] > tn->jsec[o[i - 1]]; i--) {
            int s = o[i];
            o[i] = o[i - 1];
            o[i - 1] = s;
        }
}

/* Figures, cost and normalised constraint values g (<= 0 met) at x. Returns the status: that
 * of the first judge in file order that failed, whatever ran it and whenever it finished. */
static int evaluate_point(tuner *tn, const double *x, double *fig, double *cost, double *g, double *viol,
                          char *msg, size_t len)
{
    const std_tune *t = tn->t;
    std_point_judges pj = {.x = x, .off = tn->off, .order = tn->order, .fig = fig, .status = tn->jstatus,
                           .msg = tn->jmsg, .seconds = tn->jsec};
    for (int j = 0; j < t->njudges; j++) { /* until its runner says otherwise */
        tn->jstatus[j] = SCN_ERR_INTERNAL;
        snprintf(tn->jmsg[j], STD_JUDGE_MSG, "not run");
    }
    for (int k = 0; k < tn->nfig; k++) fig[k] = NAN; /* no figure is left from the last point */
    tn->jr->run(tn->jr->user, t, &pj);
    order_by_time(tn);
    int status = 0;
    msg[0] = '\0';
    for (int j = 0; j < t->njudges && !status; j++)
        if (tn->jstatus[j]) {
            status = tn->jstatus[j];
            snprintf(msg, len, "%s: %s", t->judges[j].name, tn->jmsg[j]);
        }
    *cost = 0;
    for (int c = 0; c < t->ncost; c++) *cost += t->cost[c].weight * fig[tn->off[t->cost[c].judge] + t->cost[c].figure];
    *viol = -HUGE_VAL;
    for (int c = 0; c < t->nconstraints; c++) {
        const std_figref *r = &t->constraints[c];
        double f = fig[tn->off[r->judge] + r->figure], scale = fmax(fabs(r->bound), 1e-3);
        g[c] = r->upper ? (f - r->bound) / scale : (r->bound - f) / scale;
        if (!isfinite(g[c])) g[c] = FAILED_VIOLATION;
        *viol = fmax(*viol, g[c]);
    }
    if (t->nconstraints == 0) *viol = 0;
    if (status || !isfinite(*cost)) {
        *cost = FAILED_COST;
        for (int c = 0; c < t->nconstraints; c++) g[c] = FAILED_VIOLATION;
        *viol = FAILED_VIOLATION;
        if (!status) { /* name the figure: a step that did not settle has settling_s NaN */
            const char *bad = "";
            for (int c = 0; c < t->ncost && !bad[0]; c++)
                if (!isfinite(fig[tn->off[t->cost[c].judge] + t->cost[c].figure])) bad = t->cost[c].text;
            snprintf(msg, len, "the cost is not a finite number%s%s%s", bad[0] ? " (" : "", bad,
                     bad[0] ? " is not a number: not settled, not reached or not computed)" : "");
        }
        return status ? status : SCN_ERR_INTERNAL;
    }
    return 0;
}

static void csv_row(tuner *tn, const double *x, int status, const char *msg, double cost, double viol, const double *fig)
{
    const std_tune *t = tn->t;
    int bad = fprintf(tn->csv, "%ld,%s", tn->evals, tn->phase) < 0;
    for (int i = 0; i < t->nparams; i++) bad |= fprintf(tn->csv, ",%.17g", x[i]) < 0;
    fprintf(tn->csv, ",%s,\"", status ? scn_status_name(status) : "ok");
    for (const char *p = msg; *p; p++) fputs(*p == '"' ? "\"\"" : *p == '\n' ? " " : (char[2]){*p, 0}, tn->csv);
    fprintf(tn->csv, "\",%.17g,%.17g", cost, viol);
    for (int k = 0; k < tn->nfig; k++) bad |= (isfinite(fig[k]) ? fprintf(tn->csv, ",%.17g", fig[k]) : fprintf(tn->csv, ",")) < 0;
    bad |= fputc('\n', tn->csv) == EOF || fflush(tn->csv) != 0;
    if (bad) tn->io_failed = 1;
}

/* Evaluate at u (scaled), unless it is the point just evaluated. */
static void at(tuner *tn, const double *u)
{
    const std_tune *t = tn->t;
    if (tn->have_last && !memcmp(u, tn->last_u, (size_t)t->nparams * sizeof *u)) return;
    double x[64];
    for (int i = 0; i < t->nparams; i++) x[i] = to_x(&t->params[i], u[i]);
    memcpy(tn->last_u, u, (size_t)t->nparams * sizeof *u);
    tn->have_last = 1;
    char msg[800];
    double viol;
    int st = evaluate_point(tn, x, tn->last_fig, &tn->last_cost, tn->last_g, &viol, msg, sizeof msg);
    csv_row(tn, x, st, msg, tn->last_cost, viol, tn->last_fig);
    if (tn->evals < tn->hist_cap) {
        tn->hist_cost[tn->evals] = st ? NAN : tn->last_cost;
        tn->hist_viol[tn->evals] = viol;
    }
    /* the best: feasible with the lowest cost, else the least violation */
    int better = tn->evals == 0 || (viol <= 0 && (tn->best_viol > 0 || tn->last_cost < tn->best_cost)) ||
                 (viol > 0 && tn->best_viol > 0 && viol < tn->best_viol);
    if (better) {
        memcpy(tn->best_x, x, (size_t)t->nparams * sizeof *x);
        memcpy(tn->best_fig, tn->last_fig, (size_t)tn->nfig * sizeof *x);
        tn->best_cost = tn->last_cost;
        tn->best_viol = viol;
    }
    if (!tn->opt->quiet)
        fprintf(stderr, "scansim tune: %4ld %-6s cost %-12.6g violation %-10.3g best %.6g%s\n", tn->evals, tn->phase,
                tn->last_cost, viol, tn->best_cost, tn->best_viol <= 0 ? "" : " (infeasible)");
    tn->evals++;
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad;
    tuner *tn = data;
    at(tn, u);
    return tn->last_cost;
}

static void constraints(unsigned m, double *result, unsigned n, const double *u, double *grad, void *data)
{
    (void)n;
    (void)grad;
    tuner *tn = data;
    at(tn, u);
    memcpy(result, tn->last_g, m * sizeof *result);
}

/* One NLopt phase from u0 (updated to the phase's best point). */
static void phase(tuner *tn, const char *name, const char *algo, int maxeval, double *u0)
{
    const std_tune *t = tn->t;
    if (maxeval <= 0) return;
    nlopt_opt o = nlopt_create(nlopt_algorithm_from_string(algo), (unsigned)t->nparams);
    if (!o) return;
    double lo[64], hi[64], tol[64];
    for (int i = 0; i < t->nparams; i++) lo[i] = 0, hi[i] = 1, tol[i] = 1e-7;
    nlopt_set_lower_bounds(o, lo);
    nlopt_set_upper_bounds(o, hi);
    nlopt_set_min_objective(o, objective, tn);
    double ctol[64];
    for (int c = 0; c < t->nconstraints && c < 64; c++) ctol[c] = 1e-9;
    if (t->nconstraints) nlopt_add_inequality_mconstraint(o, (unsigned)t->nconstraints, constraints, tn, ctol);
    nlopt_set_maxeval(o, maxeval);
    nlopt_set_xtol_abs(o, tol);
    if (algo[0] == 'L') nlopt_set_initial_step1(o, 0.05);
    tn->phase = name;
    double f;
    nlopt_optimize(o, u0, &f); /* the result is tracked by at(): NLopt's own best ignores failures */
    nlopt_destroy(o);
    for (int i = 0; i < t->nparams; i++)
        u0[i] = (tn->best_x[i] - t->params[i].lo) / (t->params[i].hi - t->params[i].lo);
}

void std_tune_result_free(std_tune_result *r)
{
    if (!r) return;
    free(r->x_best);
    free(r->fig_best);
    free(r->fig_start);
    memset(r, 0, sizeof *r);
}

static int write_header(tuner *tn)
{
    const std_tune *t = tn->t;
    fprintf(tn->csv, "evaluation,phase");
    for (int i = 0; i < t->nparams; i++) fprintf(tn->csv, ",%s", t->params[i].name);
    fprintf(tn->csv, ",status,message,cost,violation");
    for (int j = 0; j < t->njudges; j++) {
        const char *names[STD_JUDGE_FIGURES_MAX];
        int n = std_judge_figure_names(&t->judges[j], names);
        for (int k = 0; k < n; k++) fprintf(tn->csv, ",%s.%s", t->judges[j].name, names[k]);
    }
    return fputc('\n', tn->csv) == EOF ? -1 : 0;
}

int std_tune_run_on(const std_tune *t, const std_tune_options *opt, const std_judge_runner *jr, std_tune_result *res,
                    char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    double t0 = std_now_s();
    if (t->nparams > 64 || t->nconstraints > 64) {
        snprintf(err, errlen, "at most 64 parameters and 64 constraints");
        return -1;
    }
    tuner tn = {.t = t, .opt = opt, .jr = jr};
    tn.nfig = std_tune_figure_offsets(t, NULL);
    size_t nj = (size_t)t->njudges + 1;
    tn.off = calloc(nj, sizeof *tn.off);
    tn.jstatus = calloc(nj, sizeof *tn.jstatus);
    tn.order = calloc(nj, sizeof *tn.order);
    tn.jmsg = calloc(nj, sizeof *tn.jmsg);
    tn.jsec = calloc(nj, sizeof *tn.jsec);
    if (tn.off) std_tune_figure_offsets(t, tn.off);
    for (int j = 0; tn.order && j < t->njudges; j++) tn.order[j] = j; /* file order until timed */
    tn.hist_cap = 1 + t->global_evals + t->local_evals + 16;
    tn.last_u = calloc((size_t)t->nparams, sizeof(double));
    tn.last_fig = calloc((size_t)tn.nfig + 1, sizeof(double));
    tn.last_g = calloc((size_t)t->nconstraints + 1, sizeof(double));
    tn.best_x = calloc((size_t)t->nparams, sizeof(double));
    tn.best_fig = calloc((size_t)tn.nfig + 1, sizeof(double));
    tn.hist_cost = calloc((size_t)tn.hist_cap, sizeof(double));
    tn.hist_viol = calloc((size_t)tn.hist_cap, sizeof(double));
    res->x_best = calloc((size_t)t->nparams, sizeof(double));
    res->fig_best = calloc((size_t)tn.nfig + 1, sizeof(double));
    res->fig_start = calloc((size_t)tn.nfig + 1, sizeof(double));
    int rc = -1;
    char path[1300];
    if (!tn.off || !tn.jstatus || !tn.order || !tn.jmsg || !tn.jsec || !tn.last_u || !tn.last_fig || !tn.last_g ||
        !tn.best_x || !tn.best_fig || !tn.hist_cost || !tn.hist_viol || !res->x_best || !res->fig_best ||
        !res->fig_start) {
        snprintf(err, errlen, "out of memory");
        goto out;
    }
    snprintf(path, sizeof path, "%s/results.csv", opt->out_dir);
    if (rnd_mkdir_p(opt->out_dir, NULL, 0) || !(tn.csv = fopen(path, "w")) || write_header(&tn)) {
        snprintf(err, errlen, "%s: cannot write", path);
        goto out;
    }
    if (std_tune_write_units(t, path, err, errlen)) goto out; /* results.units.csv */
    nlopt_srand(t->seed);
    double u[64];
    for (int i = 0; i < t->nparams; i++) u[i] = (t->params[i].base - t->params[i].lo) / (t->params[i].hi - t->params[i].lo);
    tn.phase = "start";
    at(&tn, u);
    memcpy(res->fig_start, tn.last_fig, (size_t)tn.nfig * sizeof(double));
    res->cost_start = tn.last_cost;
    phase(&tn, "global", t->global, t->global_evals, u);
    res->global_evaluations = tn.evals - 1;
    phase(&tn, "local", t->local, t->local_evals, u);
    if (tn.io_failed) {
        snprintf(err, errlen, "%s: write failed", path);
        goto out;
    }
    memcpy(res->x_best, tn.best_x, (size_t)t->nparams * sizeof(double));
    memcpy(res->fig_best, tn.best_fig, (size_t)tn.nfig * sizeof(double));
    res->cost_best = tn.best_cost;
    res->violation_best = tn.best_viol;
    res->feasible = tn.best_viol <= 0;
    res->evaluations = tn.evals;
    res->workers = jr->workers;
    /* the scene with the best values written in */
    char msg[600];
    scn_scene *best = std_tune_scene(t, t->base, tn.best_x, msg, sizeof msg);
    scn_error e;
    snprintf(path, sizeof path, "%s/best.yaml", opt->out_dir);
    if (!best || scn_scene_write(best, path, &e)) {
        snprintf(err, errlen, "%s: cannot write the best scene: %s", path, best ? e.message : msg);
        scn_scene_free(best);
        goto out;
    }
    scn_scene_free(best);
    if (opt->plots) {
        double x0[64];
        for (int i = 0; i < t->nparams; i++) x0[i] = t->params[i].base;
        long n = tn.evals < tn.hist_cap ? tn.evals : tn.hist_cap;
        if (std_tune_plot_convergence(opt->out_dir, t->name, tn.hist_cost, tn.hist_viol, n, err, errlen)) goto out;
        for (int j = 0; j < t->njudges; j++)
            if (std_tune_plot_judge(t, j, x0, tn.best_x, opt->out_dir, err, errlen)) goto out;
    }
    rc = res->feasible ? 0 : 1;
out:
    if (tn.csv) fclose(tn.csv);
    free(tn.off);
    free(tn.jstatus);
    free(tn.order);
    free(tn.jmsg);
    free(tn.jsec);
    free(tn.last_u);
    free(tn.last_fig);
    free(tn.last_g);
    free(tn.best_x);
    free(tn.best_fig);
    free(tn.hist_cost);
    free(tn.hist_viol);
    res->wall_s = std_now_s() - t0;
    return rc;
}

typedef struct thread_runner {
    const char *out_dir;
    int jobs;
} thread_runner;

static void run_on_threads(void *user, const std_tune *t, std_point_judges *p)
{
    const thread_runner *r = user;
    std_judges_on_threads(t, p, r->out_dir, r->jobs);
}

int std_tune_run(const std_tune *t, const std_tune_options *opt, std_tune_result *res, char *err, size_t errlen)
{
    thread_runner r = {opt->out_dir, opt->jobs > 0 ? opt->jobs : std_core_count()};
    std_judge_runner jr = {run_on_threads, &r, r.jobs < t->njudges ? r.jobs : t->njudges};
    return std_tune_run_on(t, opt, &jr, res, err, errlen);
}
