/* The rig's block Newton solver (why and how: srv_rig_linsol.h). */
#include "srv_rig_linsol.h" /* internal to the rig */

#include <nvector/nvector_serial.h>
#include <sundials/sundials_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdlib.h>

typedef struct rig_linsol {
    int nc, n;          /* coupled states, all states */
    sunrealtype *lu;    /* M11, then its LU factors, column-major nc x nc */
    sunrealtype **cols; /* column pointers into lu (SUNDlsMat's layout) */
    sunindextype *piv;  /* row pivots of the LU */
    sunrealtype *m21;   /* M21, row-major (n - nc) x nc */
    sunindextype last_flag;
} rig_linsol;

#define CONTENT(S) ((rig_linsol *)(S)->content)

static SUNLinearSolver_Type ls_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID ls_id(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int ls_initialize(SUNLinearSolver S)
{
    CONTENT(S)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    rig_linsol *c = CONTENT(S);
    if (!A || SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != c->n || SM_COLUMNS_D(A) != c->n)
        return c->last_flag = SUNLS_ILL_INPUT;
    /* the integrals' columns must be the identity's: nothing may depend on an integral */
    for (int j = c->nc; j < c->n; j++)
        for (int i = 0; i < c->n; i++)
            if (SM_ELEMENT_D(A, i, j) != (i == j ? 1.0 : 0.0))
                return c->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
    for (int j = 0; j < c->nc; j++) {
        for (int i = 0; i < c->nc; i++)
            c->cols[j][i] = SM_ELEMENT_D(A, i, j);
        for (int r = 0; r < c->n - c->nc; r++)
            c->m21[r * c->nc + j] = SM_ELEMENT_D(A, c->nc + r, j);
    }
    sunindextype zero_pivot = SUNDlsMat_denseGETRF(c->cols, c->nc, c->nc, c->piv);
    /* > 0: singular, recoverable (CVODE retries with a smaller step) */
    c->last_flag = zero_pivot > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
    return (int)c->last_flag;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    (void)A;
    (void)tol;
    rig_linsol *c = CONTENT(S);
    sunrealtype *xd = N_VGetArrayPointer(x);
    const sunrealtype *bd = N_VGetArrayPointer(b);
    if (!xd || !bd) return c->last_flag = SUNLS_MEM_NULL;
    for (int i = 0; i < c->n; i++)
        xd[i] = bd[i];
    SUNDlsMat_denseGETRS(c->cols, c->nc, c->piv, xd);
    for (int r = 0; r < c->n - c->nc; r++) {
        const sunrealtype *row = c->m21 + r * c->nc;
        sunrealtype s = 0.0;
        for (int j = 0; j < c->nc; j++)
            s += row[j] * xd[j];
        xd[c->nc + r] -= s;
    }
    return c->last_flag = SUNLS_SUCCESS;
}

static sunindextype ls_last_flag(SUNLinearSolver S)
{
    return CONTENT(S)->last_flag;
}

static int ls_free(SUNLinearSolver S)
{
    if (!S) return SUNLS_SUCCESS;
    rig_linsol *c = S->content;
    if (c) {
        free(c->lu);
        free(c->cols);
        free(c->piv);
        free(c->m21);
        free(c);
        S->content = NULL;
    }
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver srv_rig_linsol_new(SUNContext ctx, int n_coupled, int n_total)
{
    if (!ctx || n_coupled < 1 || n_total < n_coupled) return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) return NULL;
    S->ops->gettype = ls_type;
    S->ops->getid = ls_id;
    S->ops->initialize = ls_initialize;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->lastflag = ls_last_flag;
    S->ops->free = ls_free;
    rig_linsol *c = calloc(1, sizeof *c);
    S->content = c;
    if (!c) {
        ls_free(S);
        return NULL;
    }
    c->nc = n_coupled;
    c->n = n_total;
    c->lu = calloc((size_t)n_coupled * (size_t)n_coupled, sizeof *c->lu);
    c->cols = calloc((size_t)n_coupled, sizeof *c->cols);
    c->piv = calloc((size_t)n_coupled, sizeof *c->piv);
    c->m21 = calloc((size_t)(n_total - n_coupled) * (size_t)n_coupled + 1, sizeof *c->m21);
    if (!c->lu || !c->cols || !c->piv || !c->m21) {
        ls_free(S);
        return NULL;
    }
    for (int j = 0; j < n_coupled; j++)
        c->cols[j] = c->lu + (size_t)j * (size_t)n_coupled;
    return S;
}
