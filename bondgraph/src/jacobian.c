/* The Jacobian dF/dy + cj dF/dy' of the residual for IDA's Newton iteration, by difference
 * quotients over groups of columns (Curtis, Powell and Reid 1974): the sparsity pattern comes
 * from the sorted equations (which residual rows each unknown reaches, bg_reach), and columns
 * whose rows do not overlap are perturbed together, so one residual evaluation gives a whole
 * group. IDA's own dense difference quotient needs one evaluation per unknown; on a chain of
 * RLC sections the groups stay a handful however long the chain. The increments are IDA's
 * (idaLsDenseDQJac): sqrt(unit roundoff) max(|y_j|, |h y'_j|, 1/ewt_j), signed like h y'_j. */
#include "bondgraph/src/bg_internal.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct bg_jac {
    int n;
    int *colstart, *rows; /* CSC pattern: rows of column j in rows[colstart[j]..colstart[j+1]) */
    int ngroups;
    int *group;           /* group of each column */
    double *inc;          /* increment of each column (work) */
    double *ysave, *ypsave, *rp; /* work: saved y, y', perturbed residual */
};

void bg_jac_free(bg_jac *J)
{
    if (!J) return;
    free(J->colstart);
    free(J->rows);
    free(J->group);
    free(J->inc);
    free(J->ysave);
    free(J->ypsave);
    free(J->rp);
    free(J);
}

int bg_jac_groups(const bg_jac *J)
{
    return J ? J->ngroups : 0;
}

/* The variable slot seeded by unknown j, and the slot whose value row i subtracts. */
static int seed_slot(const bg_model *m, int j)
{
    return j < m->nstates ? m->state_var[j] : m->break_var[j - m->nstates];
}
static int row_slot(const bg_model *m, int i)
{
    return i < m->nstates ? m->rate_var[i] : m->break_tmp[i - m->nstates];
}

/* Greedy colouring: column j joins the first group none of whose columns shares a row. */
static int colour(bg_jac *J)
{
    int n = J->n;
    int *owner = malloc(sizeof(int) * (size_t)n * (size_t)(n ? n : 1)); /* owner[g*n+row] */
    if (!owner) return -1;
    int G = 0;
    for (int j = 0; j < n; j++) {
        int g = 0;
        for (; g < G; g++) {
            int clash = 0;
            for (int k = J->colstart[j]; k < J->colstart[j + 1] && !clash; k++)
                clash = owner[(size_t)g * (size_t)n + (size_t)J->rows[k]];
            if (!clash) break;
        }
        if (g == G) {
            memset(owner + (size_t)G * (size_t)n, 0, sizeof(int) * (size_t)n);
            G++;
        }
        for (int k = J->colstart[j]; k < J->colstart[j + 1]; k++)
            owner[(size_t)g * (size_t)n + (size_t)J->rows[k]] = 1;
        J->group[j] = g;
    }
    free(owner);
    J->ngroups = G;
    return 0;
}

bg_jac *bg_jac_create(const bg_model *m)
{
    int n = m->nstates + m->nbreaks;
    bg_jac *J = calloc(1, sizeof *J);
    char *reach = malloc((size_t)m->nvars + 1);
    if (!J || !reach) goto fail;
    J->n = n;
    J->colstart = calloc((size_t)n + 1, sizeof(int));
    J->rows = malloc(sizeof(int) * (size_t)(n * n + 1));
    J->group = malloc(sizeof(int) * (size_t)(n + 1));
    J->inc = malloc(sizeof(double) * (size_t)(n + 1));
    J->ysave = malloc(sizeof(double) * (size_t)(n + 1));
    J->ypsave = malloc(sizeof(double) * (size_t)(n + 1));
    J->rp = malloc(sizeof(double) * (size_t)(n + 1));
    if (!J->colstart || !J->rows || !J->group || !J->inc || !J->ysave || !J->ypsave || !J->rp)
        goto fail;
    int nz = 0;
    for (int j = 0; j < n; j++) {
        bg_reach(m, seed_slot(m, j), reach);
        for (int i = 0; i < n; i++) /* row i reads y_j or y'_j directly on the diagonal */
            if (i == j || reach[row_slot(m, i)]) J->rows[nz++] = i;
        J->colstart[j + 1] = nz;
    }
    free(reach);
    reach = NULL;
    if (colour(J)) goto fail;
    return J;
fail:
    free(reach);
    bg_jac_free(J);
    return NULL;
}

int bg_jac_fill(bg_jac *J, bg_model *m, double t, double cj, double h, double *y, double *yp,
                const double *r, const double *ewt, double *A)
{
    int n = J->n;
    const double srur = sqrt(DBL_EPSILON);
    memcpy(J->ysave, y, sizeof(double) * (size_t)n);
    memcpy(J->ypsave, yp, sizeof(double) * (size_t)n);
    memset(A, 0, sizeof(double) * (size_t)n * (size_t)n);
    int rc = 0;
    for (int g = 0; g < J->ngroups && !rc; g++) {
        for (int j = 0; j < n; j++) {
            if (J->group[j] != g) continue;
            double inc = fmax(srur * fmax(fabs(y[j]), fabs(h * yp[j])), 1.0 / ewt[j]);
            if (h * yp[j] < 0) inc = -inc;
            inc = (y[j] + inc) - y[j]; /* the increment actually representable */
            J->inc[j] = inc;
            y[j] += inc;
            yp[j] += cj * inc;
        }
        rc = bg_eval(m, t, y, yp);
        bg_residual_from_vals(m, yp, y, J->rp);
        for (int j = 0; j < n; j++) {
            if (J->group[j] != g) continue;
            for (int k = J->colstart[j]; k < J->colstart[j + 1]; k++) {
                int i = J->rows[k];
                A[(size_t)j * (size_t)n + (size_t)i] = (J->rp[i] - r[i]) / J->inc[j];
            }
            y[j] = J->ysave[j];
            yp[j] = J->ypsave[j];
        }
    }
    return rc;
}
