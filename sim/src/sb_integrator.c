/* The Simbody engine's integrator: CVODE BDF (solver.method: bdf) or ARKODE's ARKStep with an
 * L-stable, stiffly accurate ESDIRK table (solver.method: esdirk), behind one set of calls so
 * that engine_simbody.c and sb_jacobian.c do not care which. Both take the same right-hand
 * side, root functions, per-state tolerances, dense linear solver and Jacobian function
 * (ARKODE's Newton matrix is I - gamma J like CVODE's). docs/solver-speed.md, "User
 * controllers", has the comparison on a sampled input. */
#include <cvode/cvode.h>
#include <arkode/arkode_arkstep.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sb_internal.h"

/* The ESDIRK table: 7 stages, order 5 with an embedded order 4, L-stable and stiffly
 * accurate (Kennedy and Carpenter 2016). */
#define SB_ESDIRK_TABLE ARKODE_ESDIRK547L2SA_7_4_5

int sbi_create(sb_engine *e, int esdirk, sb_rhs_fn rhs, sb_root_fn roots, sb_err_fn on_error,
               void *err_data, double rtol, int max_steps, double max_step)
{
    int rc;
    e->rhs = rhs;
    if (esdirk) {
        e->arkode = ARKStepCreate(NULL, rhs, 0.0, e->y, e->ctx);
        if (!e->arkode) return -1;
        rc = ARKStepSetTableNum(e->arkode, SB_ESDIRK_TABLE, ARKODE_ERK_NONE);
        /* the stages' Newton starts from the interpolant of the last step (the maximum-order
         * predictor): the trivial one (the last stage) failed to converge once in every two
         * samples of the 2 kHz PID run (1198 failures), this one 17 times */
        rc |= ARKStepSetPredictorMethod(e->arkode, 1);
        rc |= ARKStepSetUserData(e->arkode, e);
        rc |= ARKStepSetErrHandlerFn(e->arkode, on_error, err_data);
        rc |= ARKStepSVtolerances(e->arkode, rtol, e->atol);
        rc |= ARKStepSetLinearSolver(e->arkode, e->LS, e->A);
        rc |= ARKStepRootInit(e->arkode, e->nroots, roots);
        rc |= ARKStepSetMaxNumSteps(e->arkode, max_steps);
        /* the stage values are not polynomial in t across a step of a stiff problem:
         * ARKODE recommends the Lagrange interpolant there, and it needs no extra f calls */
        rc |= ARKStepSetInterpolantType(e->arkode, ARK_INTERP_LAGRANGE);
        /* ARKODE may deduce each stage's f from its Newton iterate instead of evaluating it
         * (ARKStepSetDeduceImplicitRhs), saving one f per stage; that f carries the Newton
         * iteration's error (its test is 0.1 of the tolerance) into the solution: on the 2 kHz
         * PID run the error against the reference grew from 7e-9 to 1.4e-4 rad. So not. */
        if (max_step > 0) rc |= ARKStepSetMaxStep(e->arkode, max_step);
        rc |= ARKStepSetNoInactiveRootWarn(e->arkode);
        return rc ? -1 : 0;
    }
    e->cvode = CVodeCreate(CV_BDF, e->ctx);
    if (!e->cvode) return -1;
    rc = CVodeInit(e->cvode, rhs, 0.0, e->y);
    rc |= CVodeSetUserData(e->cvode, e);
    rc |= CVodeSetErrHandlerFn(e->cvode, on_error, err_data);
    rc |= CVodeSVtolerances(e->cvode, rtol, e->atol);
    rc |= CVodeSetLinearSolver(e->cvode, e->LS, e->A);
    rc |= CVodeRootInit(e->cvode, e->nroots, roots);
    rc |= CVodeSetMaxNumSteps(e->cvode, max_steps);
    /* BDF of order 3 to 5 is not stable near the imaginary axis, and the gearbox modes are
     * lightly damped (k_s with J_m at 340 to 370 rad/s, zeta ~ 0.003 from c_s alone): once the
     * servo states' tolerances are in physical units, it is stability and not accuracy that
     * limits the step there (maneuver-hold took 3219 steps, limited by the motor rate and the
     * twist at a constant h and order 4). CVODE's stability limit detection lowers the order
     * instead (1698 steps), docs/solver-speed.md. */
    rc |= CVodeSetStabLimDet(e->cvode, SUNTRUE);
    if (max_step > 0) rc |= CVodeSetMaxStep(e->cvode, max_step);
    /* a zero of a switch function at the start of an interval is not a new root */
    rc |= CVodeSetNoInactiveRootWarn(e->cvode);
    return rc ? -1 : 0;
}

int sbi_set_root_directions(sb_engine *e, int *dir)
{
    if (e->nroots == 0) return 0;
    int rc = e->arkode ? ARKStepSetRootDirection(e->arkode, dir) : CVodeSetRootDirection(e->cvode, dir);
    return rc ? -1 : 0;
}

/* CVODE's linear-system function: A = I - gamma J from the kept J, and J anew only when CVODE
 * says it is stale (!jok). CVODE's own path does the same with SUNMatCopy and SUNMatScaleAddI,
 * which Debian's unoptimised SUNDIALS runs at ~5 % of maneuver-hold's instructions; here it is
 * one compiled loop over the matrix. */
static int linear_system(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, sunbooleantype jok,
                         sunbooleantype *jcur, sunrealtype gamma, void *user_data, N_Vector tmp1,
                         N_Vector tmp2, N_Vector tmp3)
{
    sb_engine *e = user_data;
    int kept = 0;
    if (!jok) {
        const long kept_before = e->prof.jac_reused;
        int rc = e->jac(t, y, fy, e->J, user_data, tmp1, tmp2, tmp3);
        if (rc) return rc;
        kept = e->prof.jac_reused != kept_before;
    }
    /* a matrix kept from before a restart (sb_jacobian.c) is not current: should Newton fail
     * with it, CVODE asks for a fresh one instead of cutting the step, and it neither counts it
     * as a Jacobian nor restarts its age */
    *jcur = !jok && !kept;
    const sunindextype n = SUNDenseMatrix_Rows(A);
    const double *j = SUNDenseMatrix_Data(e->J);
    double *a = SUNDenseMatrix_Data(A);
    for (sunindextype k = 0; k < n * n; k++) a[k] = -gamma * j[k];
    for (sunindextype i = 0; i < n; i++) a[i * n + i] += 1.0;
    return 0;
}

int sbi_set_jacobian(sb_engine *e, sb_jac_fn jac)
{
    if (e->arkode) return ARKStepSetJacFn(e->arkode, jac);
    if (!e->J) e->J = SUNDenseMatrix(e->ny, e->ny, e->ctx);
    if (!e->J) return -1;
    e->jac = jac;
    return CVodeSetLinSysFn(e->cvode, linear_system);
}

void sbi_free(sb_engine *e)
{
    if (e->arkode) ARKStepFree(&e->arkode);
    if (e->cvode) CVodeFree(&e->cvode);
}

int sbi_reinit(sb_engine *e, double t)
{
    if (e->arkode) return ARKStepReInit(e->arkode, NULL, e->rhs, t, e->y) == ARK_SUCCESS ? 0 : -1;
    return CVodeReInit(e->cvode, t, e->y) == CV_SUCCESS ? 0 : -1;
}

int sbi_step(sb_engine *e, double t_stop, double *t_reached)
{
    sunrealtype tret = *t_reached;
    int flag;
    if (e->arkode) {
        ARKStepSetStopTime(e->arkode, t_stop);
        flag = ARKStepEvolve(e->arkode, t_stop, e->y, &tret, ARK_ONE_STEP);
        if (flag == ARK_ROOT_RETURN) flag = SB_STEP_ROOT;
        else if (flag >= 0) flag = SB_STEP_DONE;
    } else {
        CVodeSetStopTime(e->cvode, t_stop);
        flag = CVode(e->cvode, t_stop, e->y, &tret, CV_ONE_STEP);
        if (flag == CV_ROOT_RETURN) flag = SB_STEP_ROOT;
        else if (flag >= 0) flag = SB_STEP_DONE;
    }
    *t_reached = tret;
    return flag;
}

int sbi_rhs_failed(const sb_engine *e, int flag)
{
    if (e->arkode)
        return flag == ARK_RHSFUNC_FAIL || flag == ARK_FIRST_RHSFUNC_ERR || flag == ARK_UNREC_RHSFUNC_ERR;
    return flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR;
}

char *sbi_flag_name(const sb_engine *e, int flag)
{
    return e->arkode ? ARKStepGetReturnFlagName(flag) : CVodeGetReturnFlagName(flag);
}

int sbi_root_info(sb_engine *e, int *roots)
{
    return e->arkode ? ARKStepGetRootInfo(e->arkode, roots) : CVodeGetRootInfo(e->cvode, roots);
}

int sbi_dky(sb_engine *e, double t, N_Vector out)
{
    if (e->arkode) return ARKStepGetDky(e->arkode, t, 0, out) == ARK_SUCCESS ? 0 : -1;
    return CVodeGetDky(e->cvode, t, 0, out) == CV_SUCCESS ? 0 : -1;
}

int sbi_err_weights(sb_engine *e, N_Vector out)
{
    if (e->arkode) return ARKStepGetErrWeights(e->arkode, out) == ARK_SUCCESS ? 0 : -1;
    return CVodeGetErrWeights(e->cvode, out) == CV_SUCCESS ? 0 : -1;
}

int sbi_local_errors(sb_engine *e, N_Vector out)
{
    if (e->arkode) return ARKStepGetEstLocalErrors(e->arkode, out) == ARK_SUCCESS ? 0 : -1;
    return CVodeGetEstLocalErrors(e->cvode, out) == CV_SUCCESS ? 0 : -1;
}

double sbi_last_step(sb_engine *e)
{
    sunrealtype h = 0.0;
    if (e->arkode) ARKStepGetLastStep(e->arkode, &h);
    else CVodeGetLastStep(e->cvode, &h);
    return h;
}

double sbi_current_time(sb_engine *e)
{
    sunrealtype t = 0.0;
    if (e->arkode) ARKStepGetCurrentTime(e->arkode, &t);
    else CVodeGetCurrentTime(e->cvode, &t);
    return t;
}

void sbi_counters(sb_engine *e, long v[SB_NCOUNTERS])
{
    for (int i = 0; i < SB_NCOUNTERS; i++) v[i] = 0;
    if (e->arkode) {
        long nfe = 0;
        ARKStepGetNumSteps(e->arkode, &v[0]);
        ARKStepGetNumRhsEvals(e->arkode, &nfe, &v[1]);
        ARKStepGetNumJacEvals(e->arkode, &v[2]);
        ARKStepGetNumLinSolvSetups(e->arkode, &v[3]);
        ARKStepGetNumErrTestFails(e->arkode, &v[4]);
        ARKStepGetNumNonlinSolvConvFails(e->arkode, &v[5]);
        ARKStepGetNumLinRhsEvals(e->arkode, &v[6]);
        return;
    }
    CVodeGetNumSteps(e->cvode, &v[0]);
    CVodeGetNumRhsEvals(e->cvode, &v[1]);
    CVodeGetNumJacEvals(e->cvode, &v[2]); /* the current ones its linear-system function reported */
    CVodeGetNumLinSolvSetups(e->cvode, &v[3]);
    CVodeGetNumErrTestFails(e->cvode, &v[4]);
    CVodeGetNumNonlinSolvConvFails(e->cvode, &v[5]);
    CVodeGetNumLinRhsEvals(e->cvode, &v[6]);
}
