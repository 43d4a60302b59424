/* The integrators' Newton linear solver: a dense LU with partial pivoting (LAPACK's dgetf2) of
 * only the coupled block of the Newton matrix. Internal: compiled into each module that drives
 * SUNDIALS (the servo rig's CVODE, the Simbody engine's CVODE, the bond-graph engine's IDA) and
 * made local there by the prelink, like num_nvector.h.
 *
 * Why: Debian's SUNDIALS 6 (libsundials-dev 6.4.1) is compiled without optimisation, and its
 * SUNLinSol_Dense (SUNDlsMat_denseGETRF/GETRS) cost ~28 k instructions per solve of a 34 x 34;
 * Debian's reference LAPACK is built with optimisation and does the same LU.
 *
 * The block split: many columns of a Newton matrix are exactly a unit vector e_j (no equation
 * depends on unknown j: the energy integrals, the rig's base angle, a fixed aircraft's states).
 * With those columns p and the rest r, A is block lower triangular, [A_rr 0; A_pr I], and
 * A x = b is A_rr x_r = b_r, then x_p = b_p - A_pr x_r. Only the n_r x n_r block is factorised
 * (n_r^3 / 3 multiplications instead of n^3 / 3; every solve n_r^2 + n_p n_r instead of n^2).
 * The split is found anew at every setup, exactly (a column is split off only if it is exactly
 * e_j, as I - gamma 0 is), so it is the same solution in exact arithmetic for any matrix; only
 * the block's pivoting order may differ from a full LU's. A matrix with no unit column is
 * factorised whole (the bond-graph engine's dF/dy + cj dF/dy' with the aircraft free).
 *
 * The matrix A is left as it is (SUNLinSol_Dense factorises in place; nothing in this project
 * reads A after a setup). docs/solver-speed.md, "The linear algebra", has the measurements. */
#ifndef SCANSIM_NUMERICS_NUM_LU_H
#define SCANSIM_NUMERICS_NUM_LU_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

/* A direct linear solver (SUNLINEARSOLVER_DIRECT) for n x n dense matrices (SUNDenseMatrix),
 * for CVodeSetLinearSolver or IDASetLinearSolver. Its flags are SUNLinSol_Dense's:
 *   setup  SUNLS_SUCCESS; SUNLS_LUFACT_FAIL (positive: recoverable, the integrator retries
 *          with a smaller step) when a pivot is exactly zero, SUNLinSolLastFlag then giving
 *          that column of A, 1-based; SUNLS_MEM_NULL without a matrix, SUNLS_ILL_INPUT for
 *          one that is not dense n x n;
 *   solve  SUNLS_SUCCESS (x = A^-1 b with the factors of the last setup; x may be b), or
 *          SUNLS_MEM_NULL without the vectors' data.
 * If seconds is not NULL, the wall time of every setup and solve is added to *seconds (a
 * profile; it must outlive the solver). n >= 1. Returns NULL on a bad n or when out of memory;
 * free with SUNLinSolFree. */
SUNLinearSolver num_lu_linsol(int n, double *seconds, SUNContext ctx);

#endif
