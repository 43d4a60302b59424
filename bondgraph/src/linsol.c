/* IDA's dense linear solver for bg_sim, compiled here: SUNDIALS' SUNLinSol_Dense does its LU
 * with partial pivoting and its substitutions in SUNDlsMat_denseGETRF and denseGETRS, and
 * Debian's SUNDIALS 6 packages are compiled without optimisation (every variable goes through
 * the stack; sim/src/sb_linsol.c found the same for CVODE): on the scanner graph those two
 * were 11 % of a run's instructions. These are the same loops, the same operations on each
 * entry in the same order, so the factors and the solutions are the same to the bit; only the
 * compiler's work differs. Like SUNLinSol_Dense, the setup factors the matrix in place. */
#include "bondgraph/src/linsol.h"

#include <math.h>
#include <stdlib.h>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct bg_lu {
    sunindextype n;
    sunindextype *piv; /* pivot row of each elimination step (0-based) */
    sunindextype last_flag;
} bg_lu;

static SUNLinearSolver_Type lu_gettype(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID lu_getid(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_CUSTOM;
}

static int lu_initialize(SUNLinearSolver S)
{
    ((bg_lu *)S->content)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

/* SUNDlsMat_denseGETRF on the column-major n x n a: 0, or k + 1 when pivot k is exactly 0. */
static sunindextype lu_factor(double *a, sunindextype n, sunindextype *p)
{
    for (sunindextype k = 0; k < n; k++) {
        double *col_k = a + k * n;
        sunindextype l = k;
        for (sunindextype i = k + 1; i < n; i++)
            if (fabs(col_k[i]) > fabs(col_k[l])) l = i;
        p[k] = l;
        if (col_k[l] == 0.0) return k + 1;
        if (l != k)
            for (sunindextype i = 0; i < n; i++) {
                double *c = a + i * n;
                const double t = c[l];
                c[l] = c[k];
                c[k] = t;
            }
        const double mult = 1.0 / col_k[k];
        for (sunindextype i = k + 1; i < n; i++) col_k[i] *= mult;
        for (sunindextype j = k + 1; j < n; j++) {
            double *col_j = a + j * n;
            const double a_kj = col_j[k];
            if (a_kj != 0.0)
                for (sunindextype i = k + 1; i < n; i++) col_j[i] -= a_kj * col_k[i];
        }
    }
    return 0;
}

/* SUNDlsMat_denseGETRS: b = A^-1 b from lu_factor's factors. */
static void lu_substitute(const double *a, sunindextype n, const sunindextype *p, double *b)
{
    for (sunindextype k = 0; k < n; k++) {
        const sunindextype pk = p[k];
        if (pk != k) {
            const double t = b[k];
            b[k] = b[pk];
            b[pk] = t;
        }
    }
    for (sunindextype k = 0; k < n - 1; k++) {
        const double *col_k = a + k * n;
        for (sunindextype i = k + 1; i < n; i++) b[i] -= col_k[i] * b[k];
    }
    for (sunindextype k = n - 1; k > 0; k--) {
        const double *col_k = a + k * n;
        b[k] /= col_k[k];
        for (sunindextype i = 0; i < k; i++) b[i] -= col_k[i] * b[k];
    }
    b[0] /= a[0];
}

static int lu_setup(SUNLinearSolver S, SUNMatrix A)
{
    bg_lu *c = S->content;
    c->last_flag = lu_factor(SUNDenseMatrix_Data(A), c->n, c->piv);
    return c->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int lu_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    bg_lu *c = S->content;
    (void)tol;
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    if (x != b)
        for (sunindextype i = 0; i < c->n; i++) x[i] = b[i];
    lu_substitute(SUNDenseMatrix_Data(A), c->n, c->piv, x);
    c->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static sunindextype lu_lastflag(SUNLinearSolver S)
{
    return ((bg_lu *)S->content)->last_flag;
}

static int lu_free(SUNLinearSolver S)
{
    if (!S) return 0;
    bg_lu *c = S->content;
    if (c) free(c->piv);
    free(c);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver bg_linsol_dense(int n, SUNContext ctx)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    bg_lu *c = calloc(1, sizeof *c);
    if (c) c->piv = malloc(sizeof *c->piv * ((size_t)n + 1));
    if (!S || !c || !c->piv) {
        if (c) free(c->piv);
        free(c);
        if (S) SUNLinSolFreeEmpty(S);
        return NULL;
    }
    c->n = n;
    S->content = c;
    S->ops->gettype = lu_gettype;
    S->ops->getid = lu_getid;
    S->ops->initialize = lu_initialize;
    S->ops->setup = lu_setup;
    S->ops->solve = lu_solve;
    S->ops->lastflag = lu_lastflag;
    S->ops->free = lu_free;
    return S;
}
