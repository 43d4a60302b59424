/* The Simbody engine's linear solver: a dense LU (LAPACK's dgetf2; the substitutions are
 * dgetrs's, written out) of only the coupled block of the Newton matrix A = I - gamma J, with
 * the wall time of its factorisations and solves added to the engine's profile (bench/ prints the split).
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
 * block may differ from a full LU's.
 *
 * LAPACK rather than SUNDIALS' SUNDlsMat_denseGETRF/GETRS: Debian's SUNDIALS 6 packages are
 * compiled without optimisation (every variable goes through the stack), and those loops cost
 * ~28 k instructions per solve of a 34 x 34; LAPACK (Debian's reference build, optimised)
 * does the same partial-pivoting LU (docs/solver-speed.md). Its solve with one right-hand
 * side, dlaswp and two dtrsv, is written out below: the reference BLAS's calls cost more than
 * the arithmetic at this size. */
#include <stdlib.h>
#include <string.h>

#include <sunmatrix/sunmatrix_dense.h>

#include "sb_internal.h"

/* LAPACK's unblocked LU with partial pivoting (dgetf2: for a few tens of rows the blocked,
 * recursive dgetrf only adds calls). Fortran interface, column-major. The solves with its
 * factors are the loops below (lu_substitute). */
extern void dgetf2_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);

typedef struct sb_lu {
    sunindextype n;    /* size of A */
    sunindextype nr;   /* size of the coupled block */
    sunindextype *r;   /* [nr] indices of the coupled block, ascending */
    sunindextype *p;   /* [n - nr] indices of the unit columns, ascending */
    int *piv;          /* [n] pivots of the block's LU (LAPACK's, 1-based) */
    double *lu;        /* [n * n] the block's LU, column-major, nr x nr used */
    double *xr;        /* [n] the block's right-hand side and solution */
    sunindextype npr;  /* rows of A_pr that are not all zero ... */
    sunindextype *pr;  /* [n - nr] ... their indices among p ... */
    double *apr;       /* [n * n] ... and those rows of A_pr, row-major, npr x nr used */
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
        double *dst = c->lu + k * nr;
        const double *src = a + c->r[k] * n;
        for (sunindextype i = 0; i < nr; i++) dst[i] = src[c->r[i]];
    }
    /* the rows of A_pr that the solves need: with a fixed aircraft its twelve rows are zero
     * (nothing moves it), so only the energy integrals' rows are kept, contiguous */
    c->npr = 0;
    for (sunindextype m = 0; m < np; m++) {
        const sunindextype i = c->p[m];
        double *row = c->apr + c->npr * nr;
        int any = 0;
        for (sunindextype k = 0; k < nr; k++) {
            row[k] = a[c->r[k] * n + i];
            any |= row[k] != 0.0;
        }
        if (any) c->pr[c->npr++] = m;
    }
    int m = (int)nr, info = 0;
    if (m) dgetf2_(&m, &m, c->lu, &m, c->piv, &info);
    c->last_flag = info; /* > 0: U(info, info) is exactly 0 */
    *c->linear_s += sb_now() - t0;
    return c->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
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
        for (sunindextype i = j + 1; i < n; i++) x[i] -= t * col[i];
    }
    for (sunindextype j = n - 1; j >= 0; j--) { /* U */
        if (x[j] == 0.0) continue;
        const double *col = lu + j * n;
        x[j] /= col[j];
        const double t = x[j];
        for (sunindextype i = 0; i < j; i++) x[i] -= t * col[i];
    }
}

static int lu_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    sb_lu *c = S->content;
    (void)A; /* the matrix of the last setup, whose A_pr rows are kept in c->apr */
    (void)tol;
    const double t0 = sb_now();
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv);
    const sunindextype nr = c->nr, np = c->n - nr;
    for (sunindextype k = 0; k < nr; k++) c->xr[k] = b[c->r[k]];
    lu_substitute(c->lu, c->piv, nr, c->xr);
    /* x_p = b_p - A_pr x_r, before x is written (x and b may be one vector); a zero row of
     * A_pr leaves x_i = b_i */
    for (sunindextype m = 0, q = 0; m < np; m++) {
        const sunindextype i = c->p[m];
        double sum = b[i];
        if (q < c->npr && c->pr[q] == m) {
            const double *row = c->apr + q * nr;
            for (sunindextype k = 0; k < nr; k++) sum -= row[k] * c->xr[k];
            q++;
        }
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
    free(c->xr);
    free(c->pr);
    free(c->apr);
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
