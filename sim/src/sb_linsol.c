/* A linear solver that times another: the Simbody engine's dense LU, with the wall time of
 * its factorisations and solves added to the engine's profile (bench/ prints the split).
 * Everything else is passed through; the wrapper owns nothing but itself. */
#include <stdlib.h>

#include "sb_internal.h"

typedef struct sb_timed {
    SUNLinearSolver inner;
    double *linear_s;
} sb_timed;

static SUNLinearSolver inner_of(SUNLinearSolver S) { return ((sb_timed *)S->content)->inner; }

static SUNLinearSolver_Type timed_gettype(SUNLinearSolver S) { return SUNLinSolGetType(inner_of(S)); }

static SUNLinearSolver_ID timed_getid(SUNLinearSolver S) { return SUNLinSolGetID(inner_of(S)); }

static int timed_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(inner_of(S)); }

static int timed_setup(SUNLinearSolver S, SUNMatrix A)
{
    sb_timed *c = S->content;
    double t0 = sb_now();
    int rc = SUNLinSolSetup(c->inner, A);
    *c->linear_s += sb_now() - t0;
    return rc;
}

static int timed_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
    sb_timed *c = S->content;
    double t0 = sb_now();
    int rc = SUNLinSolSolve(c->inner, A, x, b, tol);
    *c->linear_s += sb_now() - t0;
    return rc;
}

static sunindextype timed_lastflag(SUNLinearSolver S) { return SUNLinSolLastFlag(inner_of(S)); }

static int timed_free(SUNLinearSolver S)
{
    if (!S) return 0;
    free(S->content);
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver sb_timed_linsol(SUNLinearSolver inner, double *linear_s, SUNContext ctx)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    sb_timed *c = S ? malloc(sizeof *c) : NULL;
    if (!c) {
        if (S) SUNLinSolFreeEmpty(S);
        return NULL;
    }
    c->inner = inner;
    c->linear_s = linear_s;
    S->content = c;
    S->ops->gettype = timed_gettype;
    S->ops->getid = timed_getid;
    S->ops->initialize = timed_initialize;
    S->ops->setup = timed_setup;
    S->ops->solve = timed_solve;
    S->ops->lastflag = timed_lastflag;
    S->ops->free = timed_free;
    return S;
}
