/* The block LU Newton solver (why and how: numerics/num_lu.h): LAPACK's dgetf2 on the coupled
 * block; the substitutions with its factors are dgetrs's, written out. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "numerics/num_lu.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

/* LAPACK's unblocked LU with partial pivoting (dgetf2: for a few tens of rows the blocked,
 * recursive dgetrf only adds calls). Fortran interface, column-major; info > 0: U(info, info)
 * is exactly zero (the factorisation is completed all the same). */
extern void dgetf2_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);

typedef struct num_lu {
    sunindextype n;   /* size of A */
    sunindextype nr;  /* size of the coupled block */
    sunindextype *r;  /* [n] indices of the coupled block, ascending */
    sunindextype *p;  /* [n] indices of the unit columns, ascending */
    int *piv;         /* [n] pivots of the block's LU (LAPACK's, 1-based) */
    double *lu;       /* [n * n] the block's LU, column-major, nr x nr used */
    double *xr;       /* [n] the block's right-hand side and solution */
    sunindextype npr; /* rows of A_pr that are not all zero ... */
    sunindextype *pr; /* [n] ... their indices among p ... */
    double *apr;      /* [n * n] ... and those rows of A_pr, row-major, npr x nr used */
    double *seconds;  /* the profile's time (s), or NULL */
    sunindextype last_flag;
} num_lu;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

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
    ((num_lu *)S->content)->last_flag = SUNLS_SUCCESS;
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

/* The split, the block's copy, the nonzero rows of A_pr and the block's LU of the column-major
 * n x n a; returns dgetf2's info. */
static int lu_factor(num_lu *c, const double *a)
{
    const sunindextype n = c->n;
    sunindextype nr = 0, np = 0;
    for (sunindextype j = 0; j < n; j++) {
        if (unit_column(a, n, j))
            c->p[np++] = j;
        else
            c->r[nr++] = j;
    }
    c->nr = nr;
    c->npr = 0;
    int m = (int)nr, info = 0;
    if (nr == n) { /* no unit column (IDA's matrices): the whole matrix, without the gathers */
        memcpy(c->lu, a, (size_t)n * (size_t)n * sizeof *c->lu);
        dgetf2_(&m, &m, c->lu, &m, c->piv, &info);
        return info;
    }
    for (sunindextype k = 0; k < nr; k++) {
        double *dst = c->lu + k * nr;
        const double *src = a + c->r[k] * n;
        for (sunindextype i = 0; i < nr; i++)
            dst[i] = src[c->r[i]];
    }
    /* only the rows of A_pr that the solves need (a fixed aircraft's twelve are zero: nothing
     * moves it), kept contiguous */
    for (sunindextype k_p = 0; k_p < np; k_p++) {
        const sunindextype i = c->p[k_p];
        double *row = c->apr + c->npr * nr;
        int any = 0;
        for (sunindextype k = 0; k < nr; k++) {
            row[k] = a[c->r[k] * n + i];
            any |= row[k] != 0.0;
        }
        if (any) c->pr[c->npr++] = k_p;
    }
    if (m) dgetf2_(&m, &m, c->lu, &m, c->piv, &info);
    return info;
}

static int lu_setup(SUNLinearSolver S, SUNMatrix A)
{
    num_lu *c = S->content;
    if (!A) return (int)(c->last_flag = SUNLS_MEM_NULL);
    /* the content's macros once it is known to be dense (SUNDIALS' accessors are calls into
     * the unoptimised library) */
    if (SUNMatGetID(A) != SUNMATRIX_DENSE || SM_ROWS_D(A) != c->n || SM_COLUMNS_D(A) != c->n ||
        !SM_DATA_D(A))
        return (int)(c->last_flag = SUNLS_ILL_INPUT);
    const double t0 = c->seconds ? now() : 0.0;
    const int info = lu_factor(c, SM_DATA_D(A));
    /* as SUNLinSol_Dense: the last flag is the (1-based) column of A with the zero pivot */
    c->last_flag = info > 0 ? c->r[info - 1] + 1 : SUNLS_SUCCESS;
    if (c->seconds) *c->seconds += now() - t0;
    return info > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

/* x = U^-1 L^-1 P x with dgetf2's factors (column-major lu, 1-based pivots), as LAPACK's
 * dgetrs with one right-hand side does it through dlaswp and BLAS's dtrsv: the same column
 * sweeps, the same operations on each entry in the same order (so the same rounding), without
 * the reference BLAS's per-call argument checks and strided indexing (~1.3 k instructions a
 * triangle at n = 22). */
static void lu_substitute(const double *lu, const int *piv, sunindextype n, double *x)
{
    for (sunindextype i = 0; i < n; i++) {
        const sunindextype j = piv[i] - 1;
        if (j != i) {
            const double t = x[i];
            x[i] = x[j];
            x[j] = t;
        }
    }
    for (sunindextype j = 0; j < n; j++) { /* L, unit diagonal */
        const double t = x[j];
        if (t == 0.0) continue;
        const double *col = lu + j * n;
        for (sunindextype i = j + 1; i < n; i++)
            x[i] -= t * col[i];
    }
    for (sunindextype j = n - 1; j >= 0; j--) { /* U */
        if (x[j] == 0.0) continue;
        const double *col = lu + j * n;
        x[j] /= col[j];
        const double t = x[j];
        for (sunindextype i = 0; i < j; i++)
            x[i] -= t * col[i];
    }
}

static int lu_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    num_lu *c = S->content;
    (void)A; /* the matrix of the last setup, whose A_pr rows are kept in c->apr */
    (void)tol;
    const double t0 = c->seconds ? now() : 0.0;
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    if (!x || !b) return (int)(c->last_flag = SUNLS_MEM_NULL);
    const sunindextype nr = c->nr, np = c->n - nr;
    if (np == 0) { /* the whole matrix was factorised */
        if (x != b) memcpy(x, b, (size_t)nr * sizeof *x);
        lu_substitute(c->lu, c->piv, nr, x);
        c->last_flag = SUNLS_SUCCESS;
        if (c->seconds) *c->seconds += now() - t0;
        return SUNLS_SUCCESS;
    }
    for (sunindextype k = 0; k < nr; k++)
        c->xr[k] = b[c->r[k]];
    lu_substitute(c->lu, c->piv, nr, c->xr);
    /* x_p = b_p - A_pr x_r, before x is written (x and b may be one vector); a zero row of
     * A_pr leaves x_i = b_i */
    for (sunindextype m = 0, q = 0; m < np; m++) {
        const sunindextype i = c->p[m];
        double sum = b[i];
        if (q < c->npr && c->pr[q] == m) {
            const double *row = c->apr + q * nr;
            for (sunindextype k = 0; k < nr; k++)
                sum -= row[k] * c->xr[k];
            q++;
        }
        x[i] = sum;
    }
    for (sunindextype k = 0; k < nr; k++)
        x[c->r[k]] = c->xr[k];
    c->last_flag = SUNLS_SUCCESS;
    if (c->seconds) *c->seconds += now() - t0;
    return SUNLS_SUCCESS;
}

static sunindextype lu_lastflag(SUNLinearSolver S)
{
    return ((num_lu *)S->content)->last_flag;
}

static void lu_content_free(num_lu *c)
{
    if (!c) return;
    free(c->r);
    free(c->p);
    free(c->piv);
    free(c->lu);
    free(c->xr);
    free(c->pr);
    free(c->apr);
    free(c);
}

static int lu_free(SUNLinearSolver S)
{
    if (!S) return SUNLS_SUCCESS;
    lu_content_free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver num_lu_linsol(int n, double *seconds, SUNContext ctx)
{
    if (n < 1 || !ctx) return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    num_lu *c = S ? calloc(1, sizeof *c) : NULL;
    if (c) {
        const size_t un = (size_t)n;
        c->n = n;
        c->seconds = seconds;
        c->r = malloc(un * sizeof *c->r);
        c->p = malloc(un * sizeof *c->p);
        c->piv = malloc(un * sizeof *c->piv);
        c->lu = malloc(un * un * sizeof *c->lu);
        c->xr = malloc(un * sizeof *c->xr);
        c->pr = malloc(un * sizeof *c->pr);
        c->apr = malloc(un * un * sizeof *c->apr);
    }
    if (!c || !c->r || !c->p || !c->piv || !c->lu || !c->xr || !c->pr || !c->apr) {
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
