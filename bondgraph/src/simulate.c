/* The DAE F(t, y, y') = 0 on SUNDIALS IDA (6.x, SUNContext): y = [states; break variables],
 * F = [y'_state - rate(t, y, y'); z - z_computed(t, y, y')]. Consistent initial values from
 * IDACalcIC (IDA_YA_YDP_INIT: algebraic y and differential y' from the given states). A
 * model with no unknown at all (only sources and storage in derivative causality) is
 * evaluated directly at the requested times.
 *
 * bg_sim is the stepping object (create, advance, outputs, reset, destroy); bg_simulate() is a
 * loop over it with an observer. */
#include "bondgraph/src/bg_internal.h"

#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "numerics/num_lu.h"
#include "numerics/num_nvector.h"

struct bg_sim {
    bg_model *m;
    int n;         /* unknowns */
    double t;      /* current time, s */
    double t_stop; /* opt->t_end (IDA does not step beyond it); 0: none */
    SUNContext ctx;
    void *mem;
    N_Vector y, yp, id;
    SUNMatrix A;
    SUNLinearSolver LS;
    bg_jac *jac;      /* grouped difference quotients (NULL: IDA's dense DQ) */
    bg_kept *kept;    /* BG_JAC_KEPT's parts (NULL: not that method) */
    long kept_max_age; /* steps before they are formed again */
    long jac_reused;  /* IDA's matrix requests answered from the kept parts */
    char *when_eqs;   /* the equations the events' conditions read (NULL: every one) */
    char *sel_cols;   /* bg_sim_select_outputs: the selected output columns (NULL: none) */
    char *sel_eqs;    /* the equations they read (NULL: every one) */
    N_Vector ewt;     /* work: IDA's error weights for the Jacobian increments */
    int nroots;       /* the user's root functions (bg_sim_set_roots) */
    bg_root_fn root_fn;
    void *root_user;
    int *user_dir;    /* their directions */
    int roots_unknowns; /* bg_sim_roots_read_unknowns: they read the unknowns, not outputs */
    char *no_eqs;     /* no equation (the roots' need without events), for roots_unknowns */
    int *roots_found; /* model events then the user's functions, after a root */
    long events;      /* model events applied */
    double *outbuf;   /* output columns for the root functions (no allocation in a step) */
    bg_sim_counts before; /* IDA's counters before the last reset (IDAReInit zeroes them) */
    long jac_res;      /* residual evaluations made by the grouped or kept Jacobian */
    int stop_events;   /* bg_sim_stop_at_events */
};

/* IDA's error handler: stay quiet (bg_sim reports failures with its own message). */
static void quiet(int code, const char *module, const char *function, char *msg, void *user)
{
    (void)code;
    (void)module;
    (void)function;
    (void)msg;
    (void)user;
}

static int residual_arrays(void *user, double t, const double *y, const double *dy, double *r)
{
    bg_model *m = ((bg_sim *)user)->m;
    int rc = bg_eval(m, t, y, dy);
    bg_residual_from_vals(m, dy, y, r);
    int nm = m->nstates + m->nbreaks, n = nm + m->next;
    if (!rc && m->next) { /* the external states: y'_ext - f(t, y) */
        rc = m->ext_fn(m->ext_user, t, y, r + nm);
        for (int k = nm; k < n; k++)
            r[k] = dy[k] - r[k];
    }
    if (rc) return rc > 0 ? 1 : -1;
    for (int i = 0; i < n; i++)
        if (!isfinite(r[i])) return 1; /* recoverable: IDA retries with a smaller step */
    return 0;
}

static int residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void *user)
{
    return residual_arrays(user, t, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp),
                           N_VGetArrayPointer(rr));
}

/* IDA's Jacobian with BG_JAC_KEPT: recombined from the kept parts for a new cj, formed afresh
 * when bg_kept_fresh says so (jac_kept.c). */
static int jacobian_kept(realtype t, realtype cj, N_Vector yy, N_Vector yp, N_Vector rr,
                         SUNMatrix J, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t1;
    (void)t2;
    (void)t3;
    bg_sim *s = user;
    long nst = 0, nnf = 0;
    IDAGetNumSteps(s->mem, &nst);
    IDAGetNumNonlinSolvConvFails(s->mem, &nnf);
    if (!bg_kept_fresh(s->kept, cj, nst, nnf, s->kept_max_age)) {
        bg_kept_combine(s->kept, cj, SUNDenseMatrix_Data(J));
        s->jac_reused++;
        return 0;
    }
    double h = 0;
    IDAGetCurrentStep(s->mem, &h);
    IDAGetErrWeights(s->mem, s->ewt);
    s->jac_res += bg_kept_columns(s->kept);
    int rc = bg_kept_form(s->kept, residual_arrays, s, t, cj, h, N_VGetArrayPointer(yy),
                          N_VGetArrayPointer(yp), N_VGetArrayPointer(rr),
                          N_VGetArrayPointer(s->ewt), nst, nnf);
    if (rc) return rc > 0 ? 1 : -1;
    bg_kept_combine(s->kept, cj, SUNDenseMatrix_Data(J));
    return 0;
}

/* IDA's Jacobian: grouped difference quotients over the pattern of the sorted equations. */
static int jacobian(realtype t, realtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J,
                    void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t1;
    (void)t2;
    (void)t3;
    bg_sim *s = user;
    double h = 0;
    s->jac_res += bg_jac_groups(s->jac);
    IDAGetCurrentStep(s->mem, &h);
    IDAGetErrWeights(s->mem, s->ewt);
    int rc = bg_jac_fill(s->jac, s->m, t, cj, h, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp),
                         N_VGetArrayPointer(rr), N_VGetArrayPointer(s->ewt),
                         SUNDenseMatrix_Data(J));
    return rc ? (rc > 0 ? 1 : -1) : 0;
}

/* IDA's root functions: the model's events (their `when`), then the user's functions of the
 * output columns, at (t, y, y'). */
static int roots(realtype t, N_Vector yy, N_Vector yp, realtype *g, void *user)
{
    bg_sim *s = user;
    bg_model *m = s->m;
    /* IDA evaluates these at every step: without user functions of the outputs (which read
     * every output column) only the equations the conditions need */
    const int outs = s->nroots && !s->roots_unknowns;
    const char *need = outs ? NULL : m->nevents ? s->when_eqs : s->no_eqs;
    if (bg_eval_needed(m, t, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), need) < 0)
        return -1;
    for (int k = 0; k < m->nevents; k++)
        g[k] = bg_eval_expr(m, m->events[k].when, t);
    if (!s->nroots) return 0;
    if (!outs) return s->root_fn(s->root_user, t, NULL, 0, g + m->nevents) < 0 ? -1 : 0;
    bg_outputs_from_vals(m, t, s->outbuf);
    return s->root_fn(s->root_user, t, s->outbuf, m->noutputs + 2, g + m->nevents) < 0 ? -1 : 0;
}

/* (Re)initialise IDA's root finding for the model's events and the user's functions. */
static int init_roots(bg_sim *s)
{
    int ne = s->m->nevents, n = ne + s->nroots;
    int *found = n ? calloc((size_t)n, sizeof(int)) : NULL, *dir = calloc((size_t)n + 1, sizeof(int));
    if ((n && !found) || !dir) {
        free(found);
        free(dir);
        return BG_ERR_NOMEM;
    }
    for (int k = 0; k < ne; k++)
        dir[k] = s->m->events[k].direction;
    for (int k = 0; k < s->nroots; k++)
        dir[ne + k] = s->user_dir ? s->user_dir[k] : 0;
    int rc = IDARootInit(s->mem, n, n ? roots : NULL) || (n && IDASetRootDirection(s->mem, dir));
    free(dir);
    free(s->roots_found);
    s->roots_found = found;
    return rc ? BG_ERR_SOLVER : 0;
}

/* Apply the model's events fired[k] != 0 at the current time: every value first, from the
 * state before the event, then the assignments; the caller restarts the integration. */
static int apply_events(bg_sim *s, const int *fired)
{
    bg_model *m = s->m;
    double *Y = N_VGetArrayPointer(s->y);
    if (bg_eval(m, s->t, Y, N_VGetArrayPointer(s->yp)) < 0) return BG_ERR_CALLBACK;
    double v[64][BG_EVENT_MAXACT];
    int nev = m->nevents < 64 ? m->nevents : 64;
    for (int k = 0; k < nev; k++)
        for (int a = 0; fired[k] && a < m->events[k].nact; a++)
            v[k][a] = bg_eval_expr(m, m->events[k].value[a], s->t);
    for (int k = 0; k < nev; k++) {
        if (!fired[k]) continue;
        const bg_event *ev = &m->events[k];
        for (int a = 0; a < ev->nact; a++) {
            if (!ev->is_state[a]) {
                m->discs[bg_find_discrete(m, ev->target[a])].value = v[k][a];
                continue;
            }
            int e = bg_find_elem(m, ev->target[a]);
            int i = e >= 0 ? m->elems[e].state + ev->comp[a] : -1;
            if (e < 0 || m->elems[e].state < 0 || i >= m->nstates || m->state_elem[i] != e)
                return BG_ERR_INPUT;
            Y[i] = v[k][a];
        }
        s->events++;
    }
    return 0;
}

static void add_ida_counts(const bg_sim *s, bg_sim_counts *c);

/* Restart after events: IDAReInit and consistent values at the current time. */
static int restart(bg_sim *s, char *err, size_t errlen);

void bg_sim_destroy(bg_sim *s)
{
    if (!s) return;
    IDAFree(&s->mem);
    bg_jac_free(s->jac);
    bg_kept_free(s->kept);
    free(s->when_eqs);
    free(s->no_eqs);
    free(s->sel_cols);
    free(s->sel_eqs);
    N_VDestroy(s->ewt);
    free(s->roots_found);
    free(s->user_dir);
    free(s->outbuf);
    SUNLinSolFree(s->LS);
    SUNMatDestroy(s->A);
    N_VDestroy(s->y);
    N_VDestroy(s->yp);
    N_VDestroy(s->id);
    SUNContext_Free(&s->ctx);
    free(s);
}

/* Consistent initial values at the current time (after create or reset). */
static int calc_ic(bg_sim *s, double dt_hint, char *err, size_t errlen)
{
    int flag = IDACalcIC(s->mem, IDA_YA_YDP_INIT, s->t + dt_hint);
    if (flag < 0) {
        char *name = IDAGetReturnFlagName(flag); /* malloc'ed by SUNDIALS */
        int rc = bg_fail(err, errlen, BG_ERR_SOLVER, s->m, 0, NULL,
                         "IDACalcIC found no consistent initial values at t = %g s (%s)", s->t,
                         name ? name : "?");
        free(name);
        return rc;
    }
    IDAGetConsistentIC(s->mem, s->y, s->yp);
    return 0;
}

/* The model's events at t = 0: root finding for them, and those marked initially fired when
 * their condition is already past the crossing. */
static int start_events(bg_sim *s, char *err, size_t errlen)
{
    bg_model *m = s->m;
    if (init_roots(s)) return bg_fail(err, errlen, BG_ERR_SOLVER, m, 0, NULL, "IDARootInit failed");
    int fired[64] = {0}, any = 0;
    if (bg_eval(m, s->t, N_VGetArrayPointer(s->y), N_VGetArrayPointer(s->yp)) < 0)
        return bg_fail(err, errlen, BG_ERR_CALLBACK, m, 0, NULL, "a callback failed at t = 0");
    for (int k = 0; k < m->nevents && k < 64; k++) {
        const bg_event *ev = &m->events[k];
        double g = bg_eval_expr(m, ev->when, s->t);
        fired[k] = ev->initially && ((ev->direction >= 0 && g > 0) || (ev->direction <= 0 && g < 0));
        any |= fired[k];
    }
    if (!any) return 0;
    int rc = apply_events(s, fired);
    return rc ? bg_fail(err, errlen, rc, m, 0, NULL, "an event could not be applied at t = 0")
              : restart(s, err, errlen);
}

bg_sim *bg_sim_create(bg_model *m, const bg_sim_options *opt, char *err, size_t errlen)
{
    if (!m || !opt) {
        bg_fail(err, errlen, BG_ERR_ARGUMENT, m, 0, NULL, "bg_sim_create: NULL argument");
        return NULL;
    }
    if (!m->analyzed) {
        bg_fail(err, errlen, BG_ERR_STATE, m, 0, NULL, "simulate needs a successful analyze");
        return NULL;
    }
    if (bg_check_callbacks(m, err, errlen)) return NULL;
    bg_sim *s = calloc(1, sizeof *s);
    if (!s) {
        bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "out of memory");
        return NULL;
    }
    s->m = m;
    s->n = m->nstates + m->nbreaks + m->next;
    for (int k = 0; k < m->ndiscs; k++) /* every run starts from the declared values */
        m->discs[k].value = m->discs[k].initial;
    s->outbuf = malloc(sizeof(double) * (size_t)(m->noutputs + 2));
    if (!s->outbuf) {
        bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "out of memory");
        free(s);
        return NULL;
    }
    s->t_stop = opt->t_end > 0 ? opt->t_end : 0;
    double rtol = opt->rtol > 0 ? opt->rtol : 1e-8, atol = opt->atol > 0 ? opt->atol : 1e-10;
    bg_ic *ic = bg_ic_create(m);
    if (!ic) {
        bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "out of memory");
        free(s->outbuf);
        free(s);
        return NULL;
    }
    if (s->n == 0 && m->nevents) {
        bg_fail(err, errlen, BG_ERR_INPUT, m, m->events[0].line, "events",
                "events need a model with unknowns (this one is evaluated directly)");
        bg_ic_free(ic);
        free(s->outbuf);
        free(s);
        return NULL;
    }
    if (s->n == 0) { /* no unknown: every q0/p0 of derivative storage must hold as it is */
        int rc = bg_ic_check(m, ic, NULL, NULL, atol, err, errlen);
        bg_ic_free(ic);
        if (rc) {
            free(s->outbuf);
            free(s);
            return NULL;
        }
        return s;
    }
    if (m->nevents && m->neqs) { /* out of memory here only costs speed: every equation */
        bg_expr **when = malloc(sizeof *when * (size_t)m->nevents);
        s->when_eqs = when ? malloc((size_t)m->neqs) : NULL;
        for (int k = 0; when && k < m->nevents; k++) when[k] = m->events[k].when;
        if (s->when_eqs && bg_needed_equations(m, when, m->nevents, s->when_eqs)) {
            free(s->when_eqs);
            s->when_eqs = NULL;
        }
        free(when);
    }
    int n = s->n;
    if (SUNContext_Create(NULL, &s->ctx)) {
        bg_fail(err, errlen, BG_ERR_SOLVER, m, 0, NULL, "SUNContext_Create failed");
        free(s->when_eqs);
        free(s->outbuf);
        free(s);
        return NULL;
    }
    s->y = N_VNew_Serial(n, s->ctx);
    /* before any clone (IDA's work vectors copy the table): the library's vector loops are
     * compiled without optimisation (numerics/num_nvector.h) */
    if (s->y) num_nvector_use_fast_ops(s->y);
    s->yp = s->y ? N_VClone(s->y) : NULL;
    s->id = s->y ? N_VClone(s->y) : NULL;
    s->ewt = s->y ? N_VClone(s->y) : NULL;
    s->A = SUNDenseMatrix(n, n, s->ctx);
    s->mem = IDACreate(s->ctx);
    /* grouped difference quotients unless asked for IDA's own, or when nothing is gained (as
     * many groups as unknowns); out of memory for the pattern also falls back to IDA's */
    if (opt->jacobian == BG_JAC_COLORED && !m->next) {
        s->jac = bg_jac_create(m);
        if (s->jac && bg_jac_groups(s->jac) >= n) {
            bg_jac_free(s->jac);
            s->jac = NULL;
        }
    }
    if (opt->jacobian == BG_JAC_KEPT) {
        s->kept = bg_kept_create(m);
        s->kept_max_age = opt->kept_max_age > 0 ? opt->kept_max_age : BG_KEPT_MAX_AGE;
    }
    if (!s->y || !s->yp || !s->id || !s->ewt || !s->A || !s->mem ||
        (opt->jacobian == BG_JAC_KEPT && !s->kept)) {
        bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "cannot allocate the IDA solver");
        bg_ic_free(ic);
        bg_sim_destroy(s);
        return NULL;
    }
    double *Y = N_VGetArrayPointer(s->y), *YP = N_VGetArrayPointer(s->yp);
    double *ID = N_VGetArrayPointer(s->id);
    for (int i = 0; i < n; i++) {
        Y[i] = YP[i] = 0;
        ID[i] = 1;
    }
    for (int i = 0; i < m->nstates; i++) {
        const bg_elem *el = &m->elems[m->state_elem[i]];
        int c = m->state_var[i] - el->energy_var; /* component of a field */
        Y[i] = el->initv  ? bg_expr_const_value(el->initv[c])
               : el->init ? bg_expr_const_value(el->init)
                          : 0;
    }
    for (int k = 0; k < m->nbreaks; k++) {
        ID[m->nstates + k] = m->break_diff[k] ? 1 : 0;
        for (int e = 0; e < m->nelems; e++) { /* a storage's energy variable starts at q0/p0 */
            const bg_elem *el = &m->elems[e];
            int c = m->break_var[k] - el->energy_var;
            if (el->derivative && el->energy_var >= 0 && c >= 0 && c < el->dim)
                Y[m->nstates + k] = el->initv  ? bg_expr_const_value(el->initv[c])
                                    : el->init ? bg_expr_const_value(el->init)
                                               : 0;
        }
    }
    for (int k = 0; k < m->next; k++)
        Y[m->nstates + m->nbreaks + k] = m->ext_y0[k];
    /* differential break variables that are not an energy variable themselves start where
     * the derivative storage they drive has its q0/p0 */
    if (bg_ic_solve(m, ic, Y, YP)) {
        bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "out of memory");
        bg_ic_free(ic);
        bg_sim_destroy(s);
        return NULL;
    }
    s->LS = num_lu_linsol(n, NULL, s->ctx); /* LAPACK's LU (numerics/num_lu.h) */
    if (!s->LS || IDAInit(s->mem, residual, 0.0, s->y, s->yp) ||
        IDASStolerances(s->mem, rtol, atol) || IDASetUserData(s->mem, s) ||
        IDASetLinearSolver(s->mem, s->LS, s->A) || (s->jac && IDASetJacFn(s->mem, jacobian)) ||
        (s->kept && IDASetJacFn(s->mem, jacobian_kept)) ||
        IDASetId(s->mem, s->id) ||
        IDASetMaxNumSteps(s->mem, 100000) || IDASetErrHandlerFn(s->mem, quiet, NULL) ||
        (opt->max_step > 0 && IDASetMaxStep(s->mem, opt->max_step)) ||
        (s->t_stop > 0 && IDASetStopTime(s->mem, s->t_stop))) {
        bg_fail(err, errlen, BG_ERR_SOLVER, m, 0, NULL, "IDA set-up failed");
        bg_ic_free(ic);
        bg_sim_destroy(s);
        return NULL;
    }
    double hint = opt->dt_out > 0 ? opt->dt_out : (s->t_stop > 0 ? s->t_stop / 1000 : 1e-3);
    int rc = calc_ic(s, hint, err, errlen);
    /* IDACalcIC moved the algebraic unknowns (which the energy variables may also read): solve
     * again from its consistent values until the q0/p0 hold, then check them */
    for (int pass = 0; pass < 4 && !rc && bg_ic_unknowns(ic) > 0; pass++) {
        Y = N_VGetArrayPointer(s->y);
        YP = N_VGetArrayPointer(s->yp);
        if (!bg_ic_check(m, ic, Y, YP, atol, NULL, 0)) break;
        if ((rc = bg_ic_solve(m, ic, Y, YP))) break;
        /* as restart() does: the counters so far kept, the kept Jacobian's parts dropped (the
         * unknowns jumped) */
        add_ida_counts(s, &s->before);
        bg_kept_invalidate(s->kept);
        if (IDAReInit(s->mem, s->t, s->y, s->yp))
            rc = bg_fail(err, errlen, BG_ERR_SOLVER, m, 0, NULL, "IDAReInit failed");
        else
            rc = calc_ic(s, hint, err, errlen);
    }
    if (!rc)
        rc = bg_ic_check(m, ic, N_VGetArrayPointer(s->y), N_VGetArrayPointer(s->yp), atol, err,
                         errlen);
    bg_ic_free(ic);
    if (!rc && m->nevents) rc = start_events(s, err, errlen);
    if (rc) {
        bg_sim_destroy(s);
        return NULL;
    }
    return s;
}

int bg_sim_advance(bg_sim *s, double t_out, char *err, size_t errlen)
{
    if (!s || !(t_out >= s->t)) return BG_ERR_ARGUMENT;
    if (s->n == 0 || t_out == s->t) {
        s->t = t_out;
        return 0;
    }
    double tret = s->t;
    int flag, ne = s->m->nevents, same_time = 0;
    for (;;) {
        flag = IDASolve(s->mem, t_out, &tret, s->y, s->yp, IDA_NORMAL);
        if (flag != IDA_ROOT_RETURN) break;
        IDAGetRootInfo(s->mem, s->roots_found);
        double t_prev = s->t;
        s->t = tret;
        int user = 0, model = 0;
        for (int k = 0; k < ne + s->nroots; k++) {
            if (k < ne)
                model |= s->roots_found[k] != 0;
            else
                user |= s->roots_found[k] != 0;
        }
        if (model) { /* the model's own events: apply, restart, go on */
            same_time = tret == t_prev ? same_time + 1 : 0;
            if (same_time > 100)
                return bg_fail(err, errlen, BG_ERR_SOLVER, s->m, 0, NULL,
                               "events keep firing at t = %g s without time advancing", tret);
            int rc = apply_events(s, s->roots_found);
            if (!rc) rc = restart(s, err, errlen);
            if (rc) return rc;
        }
        if (user) return BG_ROOT;
        if (model && s->stop_events) return BG_EVENT;
        if (tret >= t_out) return 0;
    }
    if (flag < 0) {
        IDAGetCurrentTime(s->mem, &tret);
        char *name = IDAGetReturnFlagName(flag); /* malloc'ed by SUNDIALS */
        int rc = bg_fail(err, errlen, flag == IDA_RES_FAIL ? BG_ERR_CALLBACK : BG_ERR_SOLVER, s->m,
                         0, NULL, "IDA failed at t = %g s: %s", tret, name ? name : "?");
        free(name);
        return rc;
    }
    s->t = tret;
    return 0;
}

int bg_sim_outputs(bg_sim *s, double *out)
{
    if (!s || !out) return BG_ERR_ARGUMENT;
    const double *Y = s->n ? N_VGetArrayPointer(s->y) : NULL;
    const double *YP = s->n ? N_VGetArrayPointer(s->yp) : NULL;
    if (bg_eval(s->m, s->t, Y, YP) < 0) return BG_ERR_CALLBACK;
    bg_outputs_from_vals(s->m, s->t, out);
    return 0;
}

int bg_sim_select_outputs(bg_sim *s, const int *cols, int n)
{
    if (!s || n < 0 || (n > 0 && !cols)) return BG_ERR_ARGUMENT;
    const bg_model *m = s->m;
    const int ncol = m->noutputs + 2;
    char *sel = calloc((size_t)ncol, 1), *eqs = malloc((size_t)m->neqs + 1);
    bg_expr **x = malloc(sizeof *x * ((size_t)n + 1));
    int rc = sel && eqs && x ? 0 : BG_ERR_NOMEM, nx = 0, all = 0;
    for (int k = 0; k < n && !rc; k++) {
        const int c = cols[k];
        if (c < 0 || c >= ncol) {
            rc = BG_ERR_ARGUMENT;
        } else if (c >= m->noutputs) { /* energy, dissipation: every element's variables */
            sel[c] = 1;
            all = 1;
        } else if (!sel[c]) {
            sel[c] = 1;
            x[nx++] = m->outputs[c].x;
        }
    }
    if (!rc && !all) rc = bg_needed_equations(m, x, nx, eqs);
    free(x);
    if (rc) {
        free(sel);
        free(eqs);
        return rc;
    }
    if (all) {
        free(eqs);
        eqs = NULL;
    }
    free(s->sel_cols);
    free(s->sel_eqs);
    s->sel_cols = sel;
    s->sel_eqs = eqs;
    return 0;
}

int bg_sim_outputs_selected(bg_sim *s, double *out)
{
    if (!s || !out) return BG_ERR_ARGUMENT;
    if (!s->sel_cols || !s->sel_eqs) return bg_sim_outputs(s, out);
    bg_model *m = s->m;
    const double *Y = s->n ? N_VGetArrayPointer(s->y) : NULL;
    const double *YP = s->n ? N_VGetArrayPointer(s->yp) : NULL;
    if (bg_eval_needed(m, s->t, Y, YP, s->sel_eqs) < 0) return BG_ERR_CALLBACK;
    for (int o = 0; o < m->noutputs; o++)
        if (s->sel_cols[o]) out[o] = bg_eval_expr(m, m->outputs[o].x, s->t);
    return 0;
}

int bg_sim_reset(bg_sim *s, char *err, size_t errlen)
{
    if (!s) return BG_ERR_ARGUMENT;
    return restart(s, err, errlen);
}

/* IDA's own counters since the last IDAReInit, added to c. */
static void add_ida_counts(const bg_sim *s, bg_sim_counts *c)
{
    long v[7] = {0};
    if (!s->mem) return;
    IDAGetNumSteps(s->mem, &v[0]);
    IDAGetNumResEvals(s->mem, &v[1]);
    IDAGetNumLinResEvals(s->mem, &v[2]);
    IDAGetNumJacEvals(s->mem, &v[3]);
    IDAGetNumLinSolvSetups(s->mem, &v[4]);
    IDAGetNumErrTestFails(s->mem, &v[5]);
    IDAGetNumNonlinSolvConvFails(s->mem, &v[6]);
    c->steps += v[0];
    c->residuals += v[1] + v[2];
    c->jacobians += v[3];
    c->lin_setups += v[4];
    c->err_test_fails += v[5];
    c->conv_fails += v[6];
}

int bg_sim_counters(const bg_sim *s, bg_sim_counts *c)
{
    if (!s || !c) return BG_ERR_ARGUMENT;
    *c = s->before;
    add_ida_counts(s, c);
    c->residuals += s->jac_res;
    c->jacobians -= s->jac_reused; /* IDA counts every matrix it asked for */
    c->jac_reused = s->jac_reused;
    return 0;
}

static int restart(bg_sim *s, char *err, size_t errlen)
{
    if (s->n == 0) return 0;
    add_ida_counts(s, &s->before);
    s->before.restarts++;
    bg_kept_invalidate(s->kept); /* the discrete variables or the unknowns jumped */
    if (IDAReInit(s->mem, s->t, s->y, s->yp))
        return bg_fail(err, errlen, BG_ERR_SOLVER, s->m, 0, NULL, "IDAReInit failed");
    return calc_ic(s, 1e-6 * fmax(1.0, fabs(s->t)), err, errlen);
}

int bg_sim_set_roots(bg_sim *s, int nroots, const int *direction, bg_root_fn fn, void *user,
                     char *err, size_t errlen)
{
    if (!s || nroots < 0 || (nroots > 0 && !fn)) return BG_ERR_ARGUMENT;
    if (s->n == 0 && nroots > 0)
        return bg_fail(err, errlen, BG_ERR_ARGUMENT, s->m, 0, NULL,
                       "root functions need a model with unknowns (this one is evaluated "
                       "directly)");
    int *dir = calloc((size_t)nroots + 1, sizeof(int));
    if (!dir) return bg_fail(err, errlen, BG_ERR_NOMEM, s->m, 0, NULL, "out of memory");
    for (int k = 0; k < nroots && direction; k++)
        dir[k] = direction[k];
    free(s->user_dir);
    s->user_dir = dir;
    s->nroots = nroots;
    s->root_fn = fn;
    s->root_user = user;
    if (s->n == 0) return 0;
    int rc = init_roots(s);
    return rc ? bg_fail(err, errlen, rc, s->m, 0, NULL, "IDARootInit failed") : 0;
}

int bg_sim_roots_read_unknowns(bg_sim *s, int on)
{
    if (!s) return BG_ERR_ARGUMENT;
    if (on && !s->no_eqs && s->m->neqs && !(s->no_eqs = calloc((size_t)s->m->neqs, 1)))
        return BG_ERR_NOMEM;
    s->roots_unknowns = !!on;
    return 0;
}

long bg_sim_event_count(const bg_sim *s)
{
    return s ? s->events : 0;
}

int bg_sim_roots_found(const bg_sim *s, int *found)
{
    if (!s || !found) return BG_ERR_ARGUMENT;
    for (int k = 0; k < s->nroots; k++)
        found[k] = s->roots_found ? s->roots_found[s->m->nevents + k] : 0;
    return 0;
}

int bg_sim_set_stop_time(bg_sim *s, double t_stop)
{
    if (!s || t_stop < 0) return BG_ERR_ARGUMENT;
    if (s->n == 0) return 0;
    if (t_stop == 0) /* SUNDIALS 6.4 has no IDAClearStopTime: a stop time out of reach */
        return IDASetStopTime(s->mem, s->t_stop > 0 ? s->t_stop : 1e300) ? BG_ERR_SOLVER : 0;
    if (t_stop < s->t) return BG_ERR_ARGUMENT;
    return IDASetStopTime(s->mem, t_stop) ? BG_ERR_SOLVER : 0;
}

int bg_sim_set_discrete(bg_sim *s, const char *name, double value)
{
    if (!s || !name) return BG_ERR_ARGUMENT;
    int k = bg_find_discrete(s->m, name);
    if (k < 0) return BG_ERR_ARGUMENT;
    s->m->discs[k].value = value;
    return 0;
}

int bg_sim_set_state(bg_sim *s, const char *element, int comp, double value)
{
    if (!s || !element || comp < 0 || s->n == 0) return BG_ERR_ARGUMENT;
    const bg_model *m = s->m;
    int e = bg_find_elem(m, element);
    if (e < 0 || m->elems[e].state < 0) return BG_ERR_ARGUMENT;
    int k = m->elems[e].state + comp;
    if (k >= m->nstates || m->state_elem[k] != e) return BG_ERR_ARGUMENT;
    N_VGetArrayPointer(s->y)[k] = value;
    return 0;
}

double bg_sim_discrete(const bg_sim *s, const char *name)
{
    if (!s || !name) return NAN;
    int k = bg_find_discrete(s->m, name);
    return k < 0 ? NAN : s->m->discs[k].value;
}

long bg_sim_residual_evals(const bg_sim *s)
{
    bg_sim_counts c;
    return bg_sim_counters(s, &c) ? 0 : c.residuals;
}

int bg_sim_jacobian_groups(const bg_sim *s)
{
    if (!s) return 0;
    return s->jac ? bg_jac_groups(s->jac) : s->kept ? bg_kept_columns(s->kept) : s->n;
}

double bg_sim_time(const bg_sim *s)
{
    return s ? s->t : NAN;
}

long bg_sim_steps(const bg_sim *s)
{
    bg_sim_counts c;
    return bg_sim_counters(s, &c) ? 0 : c.steps;
}

int bg_sim_state(const bg_sim *s, double *y, double *yp)
{
    if (!s) return BG_ERR_ARGUMENT;
    for (int i = 0; i < s->n; i++) {
        if (y) y[i] = N_VGetArrayPointer(s->y)[i];
        if (yp) yp[i] = N_VGetArrayPointer(s->yp)[i];
    }
    return s->n;
}

int bg_simulate(bg_model *m, const bg_sim_options *opt, bg_observer obs, void *user, long *nsteps,
                char *err, size_t errlen)
{
    if (!m || !opt) return BG_ERR_ARGUMENT;
    if (!(opt->t_end > 0))
        return bg_fail(err, errlen, BG_ERR_ARGUMENT, m, 0, NULL, "--until must be > 0");
    if (nsteps) *nsteps = 0;
    bg_sim *s = bg_sim_create(m, opt, err, errlen);
    if (!s) return m->analyzed ? BG_ERR_SOLVER : BG_ERR_STATE;
    double dt = opt->dt_out > 0 ? opt->dt_out : opt->t_end / 1000;
    long nout = (long)ceil(opt->t_end / dt - 1e-9);
    double *out = malloc(sizeof(double) * (size_t)(m->noutputs + 2));
    int rc = out ? 0 : BG_ERR_NOMEM;
    for (long k = 0; k <= nout && !rc; k++) {
        double t = k == nout ? opt->t_end : k * dt;
        if (k > 0 && (rc = bg_sim_advance(s, t, err, errlen))) break;
        if (bg_sim_outputs(s, out) || (obs && obs(user, s->t, out, m->noutputs + 2) < 0))
            rc = bg_fail(err, errlen, BG_ERR_CALLBACK, m, 0, NULL,
                         "stopped by a callback or observer at t = %g s", s->t);
    }
    if (nsteps) *nsteps = bg_sim_steps(s);
    free(out);
    bg_sim_destroy(s);
    return rc;
}

int bg_sim_stop_at_events(bg_sim *s, int on)
{
    if (!s) return BG_ERR_ARGUMENT;
    s->stop_events = on != 0;
    return 0;
}

int bg_sim_set_unknowns(bg_sim *s, const double *y, int n)
{
    if (!s || !y || n != s->n) return BG_ERR_ARGUMENT;
    for (int i = 0; i < n; i++)
        N_VGetArrayPointer(s->y)[i] = y[i];
    return 0;
}
