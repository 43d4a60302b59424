/* The Simbody engine's linear solver: a dense LU (SUNDIALS' own denseGETRF/GETRS) of only the
 * coupled block of the Newton matrix A = I - gamma J, with the wall time of its factorisations
 * and solves added to the engine's profile (bench/ prints the split).
 *
 * Many columns of A are exactly a unit vector e_j: no right-hand side depends on state j (the
 * energy integrals; with the aircraft held fixed, its twelve states, whose derivatives are 0
 * and which nothing reads). With those columns p and the rest r, A is block lower triangular,
 * [A_rr 0; A_pr I] (A_rp = 0, A_pp = I), and A x = b is A_rr x_r = b_r, then
 * x_p = b_p - A_pr x_r: the LU is of the n_r x n_r block only (a 22 x 22 instead of 40 x 40 in
 * servo-step), which costs n_r^3 / 3 instead of n^3 / 3 multiplications, and every solve
 * n_r^2 + n_p n_r instead of n^2. The split is found anew at every setup, exactly (a column is
 * taken out only if it is exactly e_j, as I - gamma 0 is), so it is the same LU in exact
 * arithmetic for any Jacobian, difference quotients included; only the pivoting order of the
 * block may differ from a full LU's. */
#include <stdlib.h>
#include <string.h>

#include <sundials/sundials_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sb_internal.h"

typedef struct sb_lu {
    sunindextype n;    /* size of A */
    sunindextype nr;   /* size of the coupled block */
    sunindextype *r;   /* [nr] indices of the coupled block, ascending */
    sunindextype *p;   /* [n - nr] indices of the unit columns, ascending */
    sunindextype *piv; /* [n] pivots of the block's LU */
    double *lu;        /* [n * n] the block's LU, column-major, nr x nr used */
    double **col;      /* [n] column pointers into lu (SUNDIALS' dense routines take them) */
    double *xr;        /* [n] the block's right-hand side and solution */
    double *linear_s;  /* the profile's linear-algebra time (s) */
    sunindextype last_flag;
} sb_lu;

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
    ((sb_lu *)S->content)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

/* 1 if column j of the n x n column-major a is exactly e_j. */
static int unit_column(const double *a, sunindextype n, sunindextype j)
{
    const double *c = a + j * n;
    for (sunindextype i = 0; i < n; i++)
        if (c[i] != (i == j ? 1.0 : 0.0)) return 0;
    return 1;
}

static int lu_setup(SUNLinearSolver S, SUNMatrix A)
{
    sb_lu *c = S->content;
    const double t0 = sb_now();
    const double *a = SUNDenseMatrix_Data(A);
    const sunindextype n = c->n;
    sunindextype nr = 0, np = 0;
    for (sunindextype j = 0; j < n; j++) {
        if (unit_column(a, n, j))
            c->p[np++] = j;
        else
            c->r[nr++] = j;
    }
    c->nr = nr;
    for (sunindextype k = 0; k < nr; k++) {
        c->col[k] = c->lu + k * nr;
        const double *src = a + c->r[k] * n;
        for (sunindextype i = 0; i < nr; i++) c->col[k][i] = src[c->r[i]];
    }
    c->last_flag = nr ? SUNDlsMat_denseGETRF(c->col, nr, nr, c->piv) : 0;
    *c->linear_s += sb_now() - t0;
    return c->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int lu_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    sb_lu *c = S->content;
    (void)tol;
    const double t0 = sb_now();
    const double *a = SUNDenseMatrix_Data(A), *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    const sunindextype n = c->n, nr = c->nr, np = n - nr;
    for (sunindextype k = 0; k < nr; k++) c->xr[k] = b[c->r[k]];
    if (nr) SUNDlsMat_denseGETRS(c->col, nr, c->piv, c->xr);
    /* x_p = b_p - A_pr x_r, before x is written (x and b may be one vector) */
    for (sunindextype m = 0; m < np; m++) {
        const sunindextype i = c->p[m];
        double sum = b[i];
        for (sunindextype k = 0; k < nr; k++) sum -= a[c->r[k] * n + i] * c->xr[k];
        x[i] = sum;
    }
    for (sunindextype k = 0; k < nr; k++) x[c->r[k]] = c->xr[k];
    c->last_flag = SUNLS_SUCCESS;
    *c->linear_s += sb_now() - t0;
    return SUNLS_SUCCESS;
}

static sunindextype lu_lastflag(SUNLinearSolver S) { return ((sb_lu *)S->content)->last_flag; }

static void lu_content_free(sb_lu *c)
{
    if (!c) return;
    free(c->r);
    free(c->p);
    free(c->piv);
    free(c->lu);
    free(c->col);
    free(c->xr);
    free(c);
}

static int lu_free(SUNLinearSolver S)
{
    if (!S) return 0;
    lu_content_free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver sb_linsol_create(int n, double *linear_s, SUNContext ctx)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    sb_lu *c = S ? calloc(1, sizeof *c) : NULL;
    if (c) {
        const size_t un = (size_t)n;
        c->n = n;
        c->linear_s = linear_s;
        c->r = malloc(un * sizeof *c->r);
        c->p = malloc(un * sizeof *c->p);
        c->piv = malloc(un * sizeof *c->piv);
        c->lu = malloc(un * un * sizeof *c->lu);
        c->col = malloc(un * sizeof *c->col);
        c->xr = malloc(un * sizeof *c->xr);
    }
    if (!c || !c->r || !c->p || !c->piv || !c->lu || !c->col || !c->xr) {
        lu_content_free(c);
        if (S) SUNLinSolFreeEmpty(S);
        return NULL;
    }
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
