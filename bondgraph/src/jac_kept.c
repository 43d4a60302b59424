/* The kept Jacobian (BG_JAC_KEPT): IDA's Newton matrix dF/dy + cj dF/dy' kept as its two
 * parts, so that a new cj (a new step size or order) costs a recombination of n^2 numbers
 * instead of n residual evaluations.
 *
 * IDA asks for a new matrix whenever cj has moved by more than its factor 0.6 .. 1/0.6 from
 * the cj of the last one (idaNls: each step size change of more than ~40 %), and its own
 * difference quotients then perturb every unknown again; on the scanner that is one Jacobian
 * in 9 to 13 steps, 64 % of the residual evaluations (docs/validation.md, "Cost"). Here:
 *   - dF/dy by difference quotients in y alone (one residual per unknown, IDA's increments,
 *     idaLsDenseDQJac: sqrt(unit roundoff) max(|y_j|, |h y'_j|, 1/ewt_j), signed like h y'_j);
 *   - dF/dy' exactly where the sorted equations say it is trivial: y'_j enters the residual
 *     only in row j of a state (F_j = y'_j - rate_j) or of an external state, unless the
 *     seed's derivative reaches a storage in derivative causality (bg_reach); those columns
 *     by difference quotients in y' alone (increment cj times the one in y).
 * When the parts are formed again is the caller's policy (bg_kept_fresh). */
#include "bondgraph/src/bg_internal.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct bg_kept {
    int n;        /* unknowns, external states included */
    int nmodel;   /* the model's states and break variables (before the external states) */
    int nstates;
    char *dcol;   /* column j needs dF/dy'_j by difference quotients */
    int ndcol;
    double *Jy, *Jyp; /* column-major n x n parts */
    double *ysave, *ypsave, *rp; /* work */
    int valid;
    double cj_last;   /* cj of the last matrix given to IDA (IDA's cjold) */
    long step_formed; /* the caller's step count when the parts were formed */
    long fails_formed; /* the caller's Newton convergence failures then */
};

void bg_kept_free(bg_kept *K)
{
    if (!K) return;
    free(K->dcol);
    free(K->Jy);
    free(K->Jyp);
    free(K->ysave);
    free(K->ypsave);
    free(K->rp);
    free(K);
}

bg_kept *bg_kept_create(const bg_model *m)
{
    const int nm = m->nstates + m->nbreaks, n = nm + m->next;
    const size_t nn = (size_t)n * (size_t)n + 1, n1 = (size_t)n + 1;
    bg_kept *K = calloc(1, sizeof *K);
    char *reach = malloc((size_t)m->nvars + 1);
    if (!K || !reach) goto fail;
    K->n = n;
    K->nmodel = nm;
    K->nstates = m->nstates;
    K->dcol = calloc(n1, 1);
    K->Jy = malloc(nn * sizeof(double));
    K->Jyp = malloc(nn * sizeof(double));
    K->ysave = malloc(n1 * sizeof(double));
    K->ypsave = malloc(n1 * sizeof(double));
    K->rp = malloc(n1 * sizeof(double));
    if (!K->dcol || !K->Jy || !K->Jyp || !K->ysave || !K->ypsave || !K->rp) goto fail;
    for (int j = 0; j < nm; j++) {
        const int slot = j < m->nstates ? m->state_var[j] : m->break_var[j - m->nstates];
        K->dcol[j] = (char)(bg_reach(m, slot, reach) != 0);
        K->ndcol += K->dcol[j];
    }
    free(reach);
    return K;
fail:
    free(reach);
    bg_kept_free(K);
    return NULL;
}

void bg_kept_invalidate(bg_kept *K)
{
    if (K) K->valid = 0;
}

int bg_kept_columns(const bg_kept *K)
{
    return K ? K->n + K->ndcol : 0;
}

/* IDA's factor: it asks for a new matrix because of cj only outside [DCJ_LO, 1 / DCJ_LO]
 * (idaNls, (1 - dcj) / (1 + dcj) with its default dcj = 0.25). */
#define DCJ_LO 0.6

int bg_kept_fresh(const bg_kept *K, double cj, long step, long conv_fails, long max_age)
{
    if (!K->valid || step - K->step_formed >= max_age || conv_fails != K->fails_formed) return 1;
    /* within IDA's factor the call is not for cj: the first call after a restart, or Newton
     * asking again after it failed to converge with the matrix it had */
    const double ratio = cj / K->cj_last, fuzz = 1e-9;
    return ratio >= DCJ_LO * (1 - fuzz) && ratio <= (1 + fuzz) / DCJ_LO;
}

int bg_kept_form(bg_kept *K, bg_kept_res_fn res, void *user, double t, double cj, double h,
                 double *y, double *yp, const double *r, const double *ewt, long step,
                 long conv_fails)
{
    const int n = K->n;
    const double srur = sqrt(DBL_EPSILON);
    memcpy(K->ysave, y, sizeof(double) * (size_t)n);
    memcpy(K->ypsave, yp, sizeof(double) * (size_t)n);
    memset(K->Jyp, 0, sizeof(double) * (size_t)n * (size_t)n);
    K->valid = 0;
    for (int j = 0; j < n; j++) {
        double inc = fmax(srur * fmax(fabs(y[j]), fabs(h * yp[j])), 1.0 / ewt[j]);
        if (h * yp[j] < 0) inc = -inc;
        inc = (y[j] + inc) - y[j]; /* the increment actually representable */
        y[j] += inc;
        int rc = res(user, t, y, yp, K->rp);
        y[j] = K->ysave[j];
        if (rc) return rc;
        double *col = K->Jy + (size_t)j * (size_t)n;
        for (int i = 0; i < n; i++) col[i] = (K->rp[i] - r[i]) / inc;
        col = K->Jyp + (size_t)j * (size_t)n;
        if (!K->dcol[j]) { /* F_j = y'_j - ... for states and external states */
            if (j < K->nstates || j >= K->nmodel) col[j] = 1.0;
            continue;
        }
        double incp = cj * inc;
        incp = (yp[j] + incp) - yp[j];
        yp[j] += incp;
        rc = res(user, t, y, yp, K->rp);
        yp[j] = K->ypsave[j];
        if (rc) return rc;
        for (int i = 0; i < n; i++) col[i] = (K->rp[i] - r[i]) / incp;
    }
    K->valid = 1;
    K->step_formed = step;
    K->fails_formed = conv_fails;
    return 0;
}

void bg_kept_combine(bg_kept *K, double cj, double *A)
{
    const size_t nn = (size_t)K->n * (size_t)K->n;
    for (size_t k = 0; k < nn; k++) A[k] = K->Jy[k] + cj * K->Jyp[k];
    K->cj_last = cj;
}
