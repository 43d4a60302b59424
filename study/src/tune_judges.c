/* The judges of a tuning (std_tune.h): a step or a scan of one servo axis on its rigid load
 * (servo/rig: the axis model the coupled simulation uses, on the load inertia of
 * docs/servo.md), a Bode analysis of one loop (srv_bode_sweep), or a scene with sweep
 * figures (std_run_one). */
#define _POSIX_C_SOURCE 200809L
#include "scansim/units.h"
#include "scene/scene.h"
#include "servo/rig/srv_metrics.h"
#include "servo/rig/srv_rig.h"
#include "study/std_run.h"
#include "study/std_tune.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define T_RATE 0.1           /* time of a rate judge's aircraft-rate step (s) */
#define MARGIN_CAP_DB 100.0 /* an infinite margin is reported as this (NLopt needs finite numbers) */

scn_scene *std_tune_scene(const std_tune *t, const scn_scene *base, const double *x, char *msg, size_t len)
{
    scn_scene *sc = scn_scene_copy(base);
    scn_error e;
    char m[1200];
    if (!sc) {
        snprintf(msg, len, "out of memory");
        return NULL;
    }
    for (int i = 0; i < t->nparams; i++)
        if (scn_scene_set(sc, t->params[i].key, x[i], &e)) goto refused;
    for (int i = 0; i < t->nfollows; i++) {
        const std_follow *f = &t->follows[i];
        if (scn_scene_set(sc, f->key, f->factor * x[f->from] + f->offset, &e)) goto refused;
    }
    return sc;
refused:
    snprintf(msg, len, "%s", scn_error_format(&e, m, sizeof m));
    scn_scene_free(sc);
    return NULL;
}

/* A rig run's samples and its running integrals. */
typedef struct rig_run {
    const std_judge *j;
    double target;       /* step: the demand (rad) */
    double t_after;      /* step: error_after from here (s) */
    size_t n, cap;
    double *t, *y, *i;   /* samples for the step metrics */
    double iae, ise, err_after, err_max, err_sq, err_n, prev_t, prev_e, i_peak;
    double e_in;         /* electrical energy drawn from the bus so far (J) */
    double *cx, *cy;     /* curve for plots (may be NULL) */
    size_t ccap, cn;
} rig_run;

static int demand(double t, double *th, double *rd, double *ue, void *user)
{
    const rig_run *r = user;
    *ue = 0;
    if (r->j->kind == STD_JUDGE_STEP) {
        *th = r->target;
        *rd = 0;
    } else if (r->j->kind == STD_JUDGE_RATE) { /* hold the inertial direction 0: theta_d = -psi */
        *th = t > T_RATE ? -r->target * (t - T_RATE) : 0.0;
        *rd = 0;
    } else {
        double w = 2 * SCN_PI * r->j->hz, a = r->j->deg * SCN_DEG;
        *th = a * sin(w * t);
        *rd = a * w * cos(w * t);
    }
    return 0;
}

static double base_rate(double t, void *user)
{
    const rig_run *r = user;
    return r->j->kind == STD_JUDGE_RATE && t >= T_RATE ? r->target : 0.0;
}

static int observe(const srv_rig_sample *s, void *user)
{
    rig_run *r = user;
    if (s->event == 1) return 0; /* the sample just before a switch repeats the time */
    double th = s->x[SRV_RIG_THETA_L], e = s->out->theta_d - th;
    if (r->j->kind == STD_JUDGE_STEP) e = r->target - th;
    if (r->j->kind == STD_JUDGE_RATE) { /* pointing error: boresight psi + theta_L against 0 */
        e = s->x[SRV_RIG_PSI] + th;
        r->err_max = fmax(r->err_max, fabs(e));
    }
    if (r->n > 0) { /* trapezoids */
        double dt = s->t - r->prev_t;
        r->iae += 0.5 * dt * (fabs(e) + fabs(r->prev_e));
        r->ise += 0.5 * dt * (e * e + r->prev_e * r->prev_e);
    }
    r->prev_t = s->t;
    r->prev_e = e;
    r->i_peak = fmax(r->i_peak, fabs(s->out->i));
    r->e_in = s->x[SRV_RIG_E_IN];
    if (r->j->kind == STD_JUDGE_STEP && s->t >= r->t_after) r->err_after = fmax(r->err_after, fabs(e));
    if (r->j->kind == STD_JUDGE_SCAN && s->t >= 1.0 / r->j->hz) {
        r->err_max = fmax(r->err_max, fabs(e));
        r->err_sq += e * e;
        r->err_n++;
    }
    if (r->n < r->cap) {
        r->t[r->n] = s->t;
        r->y[r->n] = th;
        r->i[r->n] = s->out->i;
    }
    r->n++;
    if (r->cx && r->cn < r->ccap) {
        r->cx[r->cn] = s->t;
        r->cy[r->cn] = th / SCN_DEG;
        r->cn++;
    }
    return 0;
}

static int rig_judge(const std_judge *j, const srv_params *p, double *fig, double *cx, double *cy,
                     size_t ccap, size_t *cn, char *msg, size_t len)
{
    /* 1 ms samples (the metrics' resolution); CVODE's steps are set by its tolerances, not
     * tied to the samples (the rig interpolates), which makes the judge 5-10 times cheaper */
    double dt = 1e-3;
    size_t cap = (size_t)(j->until / dt) + 8;
    rig_run r = {.j = j, .target = j->deg * SCN_DEG, .t_after = 0.25, .cap = cap, .cx = cx, .cy = cy, .ccap = ccap};
    r.t = malloc(cap * sizeof *r.t);
    r.y = malloc(cap * sizeof *r.y);
    r.i = malloc(cap * sizeof *r.i);
    int rc = 0;
    if (!r.t || !r.y || !r.i) {
        snprintf(msg, len, "out of memory");
        rc = SCN_ERR_NOMEM;
        goto out;
    }
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = p;
    c.J_L = j->axis == 0 ? srv_load_inertia_azimuth() : srv_load_inertia_elevation();
    c.t_end = j->until;
    c.dt_out = dt;
    c.h_max = 0.01;
    c.demand = demand;
    c.base_rate = base_rate;
    c.user = &r;
    c.auto_switch = 1;
    double breaks[1] = {T_RATE};
    if (j->kind == STD_JUDGE_RATE) {
        r.target = j->deg * SCN_DEG; /* deg/s -> rad/s */
        c.t_breaks = breaks;
        c.n_breaks = 1;
    }
    char err[512];
    if (srv_rig_run(&c, observe, &r, NULL, err, sizeof err)) {
        snprintf(msg, len, "%s rig: %s", j->axis ? "elevation" : "azimuth", err);
        rc = SCN_ERR_SOLVER;
        goto out;
    }
    if (j->kind == STD_JUDGE_STEP) {
        srv_step_metrics m;
        size_t n = r.n < cap ? r.n : cap;
        if (srv_step_metrics_compute(r.t, r.y, r.i, n, 0.0, 0.0, r.target, &m)) {
            snprintf(msg, len, "step metrics failed");
            rc = SCN_ERR_INTERNAL;
            goto out;
        }
        fig[0] = m.overshoot_pct;
        fig[1] = m.settling_s;
        fig[2] = isfinite(m.rise_s) ? m.rise_s : j->until; /* never reached 90 %: as slow as can be */
        fig[3] = m.peak_abs;
        fig[4] = r.iae / SCN_DEG;
        fig[5] = r.ise;
        fig[6] = r.err_after / SCN_DEG;
        fig[7] = r.e_in;
    } else if (j->kind == STD_JUDGE_RATE) {
        fig[0] = r.err_max / SCN_DEG; /* with feedforward; the caller fills the run without */
    } else {
        fig[0] = r.err_max / SCN_DEG;
        fig[1] = r.err_n > 0 ? sqrt(r.err_sq / r.err_n) / SCN_DEG : NAN;
        fig[2] = r.i_peak;
        fig[3] = r.e_in;
    }
    if (cn) *cn = r.cn;
out:
    free(r.t);
    free(r.y);
    free(r.i);
    return rc;
}

static int bode_judge(const std_judge *j, const srv_params *p, double *fig, double *cx, double *cy,
                      size_t ccap, size_t *cn, char *msg, size_t len)
{
    enum { NPTS = 2000 };
    double lo = j->loop == SRV_LOOP_CURRENT ? 1.0 : 0.01, hi = j->loop == SRV_LOOP_CURRENT ? 1e5 : 1e3;
    srv_bode_point *pts = malloc(NPTS * sizeof *pts);
    srv_margins m;
    double J_L = j->axis == 0 ? srv_load_inertia_azimuth() : srv_load_inertia_elevation();
    if (!pts || srv_bode_sweep(p, J_L, j->loop, lo, hi, NPTS, pts, &m)) {
        free(pts);
        snprintf(msg, len, "Bode sweep failed (invalid parameters)");
        return SCN_ERR_PARAMETER;
    }
    fig[0] = isfinite(m.phase_margin_deg) ? m.phase_margin_deg : 0.0; /* no crossover: no margin */
    fig[1] = fmin(m.gain_margin_db, MARGIN_CAP_DB);
    fig[2] = fmin(m.gain_margin_low_db, MARGIN_CAP_DB);
    fig[3] = m.f_crossover_hz;
    fig[4] = m.bandwidth_hz;
    fig[5] = m.T_peak_db;
    size_t k = 0;
    for (int i = 0; cx && i < NPTS && k < ccap; i++, k++) {
        cx[k] = pts[i].f_hz;
        cy[k] = pts[i].T_db - pts[0].T_db;
    }
    if (cn) *cn = k;
    free(pts);
    return 0;
}

int std_judge_eval(const std_tune *t, const std_judge *j, const double *x, const char *scratch,
                   double *fig, double *cx, double *cy, size_t cap, size_t *n, char *msg, size_t len)
{
    msg[0] = '\0';
    if (n) *n = 0;
    const char *names[STD_JUDGE_FIGURES_MAX];
    int nf = std_judge_figure_names(j, names);
    for (int k = 0; k < nf; k++) fig[k] = NAN;
    scn_scene *sc = std_tune_scene(t, j->kind == STD_JUDGE_SCENE ? j->scene : t->base, x, msg, len);
    if (!sc) return SCN_ERR_PARAMETER;
    int rc;
    if (j->kind == STD_JUDGE_SCENE) {
        std_sweep one = {.base = sc, .until = j->until, .figures = j->figures, .nfigures = j->nfigures};
        std_outcome o = {.figures = fig};
        rc = std_run_one(&one, NULL, 0, scratch, &o);
        if (rc) snprintf(msg, len, "%s", o.message);
    } else {
        const srv_params *p = j->axis == 0 ? &sc->servo.azimuth : &sc->servo.elevation;
        rc = j->kind == STD_JUDGE_BODE ? bode_judge(j, p, fig, cx, cy, cap, n, msg, len)
                                       : rig_judge(j, p, fig, cx, cy, cap, n, msg, len);
        if (!rc && j->kind == STD_JUDGE_RATE) { /* the same without the feedforward */
            srv_params q = *p;
            q.K_gp = 0;
            q.K_gv = 0;
            double without[3];
            rc = rig_judge(j, &q, without, NULL, NULL, 0, NULL, msg, len);
            fig[1] = without[0];
            fig[2] = fig[0] / fig[1];
        }
    }
    scn_scene_free(sc);
    return rc;
}
