/* IDA's dense linear solver for bg_sim, compiled with the engine (linsol.c): SUNLinSol_Dense's
 * LU and substitutions, the same operations in the same order. Private to bondgraph/. */
#ifndef SCANSIM_BONDGRAPH_LINSOL_H
#define SCANSIM_BONDGRAPH_LINSOL_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

/* A direct solver for n x n dense matrices (SUNDenseMatrix): the setup factors the matrix in
 * place, as SUNLinSol_Dense does. NULL when out of memory. */
SUNLinearSolver bg_linsol_dense(int n, SUNContext ctx);

#endif
