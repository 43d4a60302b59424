/* The rig's Newton linear solver: dense LU of the coupled states only (internal to
 * scansim_servo_rig; srv_ prefix).
 *
 * The rig's state ends with integrals that nothing reads (the base angle psi and the energy
 * integrals, srv_rig.h): their Jacobian columns are exactly zero, so CVODE's Newton matrix
 * M = I - gamma J is block lower triangular, [M11 0; M21 I], with M11 the coupled states
 * (the axis, theta_L, Omega_L). This solver factorises M11 alone (SUNDIALS' dense LU) and gets
 * the integrals' rows by substitution: x1 = M11^-1 b1, x2 = b2 - M21 x1. The same solution as
 * the dense LU of all of M, with (8/13)^2 of its solve and (8/13)^3 of its factorisation
 * (docs/solver-speed.md, "The servo rig").
 */
#ifndef SCANSIM_SERVO_RIG_SRV_RIG_LINSOL_H
#define SCANSIM_SERVO_RIG_SRV_RIG_LINSOL_H

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

/* A direct linear solver for CVODE (CVodeSetLinearSolver with a dense n_total x n_total
 * SUNMatrix) whose states n_coupled .. n_total-1 are integrals: their columns of M must be
 * those of the identity, which setup checks (it fails unrecoverably otherwise).
 * 0 < n_coupled <= n_total. Returns NULL on a bad size or when out of memory; free with
 * SUNLinSolFree. */
SUNLinearSolver srv_rig_linsol_new(SUNContext ctx, int n_coupled, int n_total);

#endif
