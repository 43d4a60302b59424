/* One servo axis on a rigid load inertia, integrated with CVODE BDF and root finding for the
 * mode switches. The maths is in srv_rig.h. */
#include "servo/rig/srv_rig.h"
#include "numerics/num_lu.h"
#include "numerics/num_nvector.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The states from SRV_RIG_PSI on are integrals that the right-hand side never reads. */
enum { RIG_NCOUPLED = SRV_RIG_PSI };

typedef struct rig_ctx {
    const srv_rig_config *cfg;
    srv_mode mode;
    int stopped; /* a callback asked to stop */
    void *mem;   /* CVODE's memory (the Jacobian's increments need its weights and step) */
    double jac[RIG_NCOUPLED][SRV_RIG_NSTATE]; /* last Jacobian: column j = df/dy_j */
    long n_rhs_jac;                           /* right-hand sides spent on Jacobians */
} rig_ctx;

/* Axis inputs and the external torque at (t, y). Returns 0 or < 0 if the demand stopped. */
static int rig_inputs(const srv_rig_config *cfg, double t, const double *y, srv_inputs *in,
                      double *r, double *tau_ext)
{
    double th_d = cfg->theta0, rate_d = 0.0, u_ext = 0.0;
    if (cfg->demand && cfg->demand(t, &th_d, &rate_d, &u_ext, cfg->user) < 0) return -1;
    double rr = cfg->base_rate ? cfg->base_rate(t, cfg->user) : 0.0;
    in->theta_L = y[SRV_RIG_THETA_L];
    in->omega_L = y[SRV_RIG_OMEGA_IN] - rr;
    in->theta_d = th_d;
    in->rate_d = rate_d;
    in->g = rr;
    in->u_ext = u_ext;
    *r = rr;
    *tau_ext = cfg->load ? cfg->load(t, y[SRV_RIG_THETA_L], y[SRV_RIG_OMEGA_IN], cfg->user) : 0.0;
    return 0;
}

/* The rig's right-hand side on plain arrays; out may be NULL. Returns 0 or < 0. */
static int rig_deriv(const srv_rig_config *cfg, srv_mode mode, double t, const double *y,
                     double *yd, srv_inputs *in, srv_outputs *out, double *tau_ext)
{
    double r, te;
    srv_outputs o;
    if (rig_inputs(cfg, t, y, in, &r, &te) < 0) return -1;
    if (srv_axis_deriv(cfg->p, mode, y, in, yd, &o) < 0) return -2;
    yd[SRV_RIG_THETA_L] = y[SRV_RIG_OMEGA_IN] - r;
    yd[SRV_RIG_OMEGA_IN] = (o.tau_L + te) / cfg->J_L;
    yd[SRV_RIG_PSI] = r;
    yd[SRV_RIG_E_IN] = o.P_in;
    yd[SRV_RIG_E_DISS] = o.P_diss;
    yd[SRV_RIG_W_LOAD] = o.P_load;
    yd[SRV_RIG_W_EXT] = te * y[SRV_RIG_OMEGA_IN];
    if (out) *out = o;
    if (tau_ext) *tau_ext = te;
    return 0;
}

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
    rig_ctx *c = ud;
    srv_inputs in;
    int rc = rig_deriv(c->cfg, c->mode, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), &in,
                       NULL, NULL);
    if (rc == -1) c->stopped = 1;
    return rc < 0 ? -1 : 0;
}

/* CVODE's linear system A = I - gamma J (CVodeSetLinSysFn). J is re-formed when CVODE asks
 * (jok false) by forward differences of rig_deriv with CVODE's own increments
 * (cvLsDenseDQJac: max(sqrt(uround) |y_j|, min_inc / ewt_j)), over the coupled columns only: the
 * integrals' columns are exactly zero (nothing reads them), so theirs are the identity's. On
 * plain arrays in this library's code, without CVODE's vector calls. */
static int cv_linsys(sunrealtype t, N_Vector yv, N_Vector fyv, SUNMatrix A, sunbooleantype jok,
                     sunbooleantype *jcur, sunrealtype gamma, void *ud, N_Vector tmp1,
                     N_Vector tmp2, N_Vector tmp3)
{
    (void)tmp2;
    (void)tmp3;
    rig_ctx *c = ud;
    const int n = SRV_RIG_NSTATE;
    if (!jok) {
        const double *y0 = N_VGetArrayPointer(yv), *f0 = N_VGetArrayPointer(fyv);
        double h = 0.0;
        if (CVodeGetErrWeights(c->mem, tmp1) != CV_SUCCESS) return -1;
        CVodeGetCurrentStep(c->mem, &h);
        const double *ewt = N_VGetArrayPointer(tmp1);
        const double uround = SUN_UNIT_ROUNDOFF, srur = sqrt(uround);
        double fnorm = 0.0;
        for (int i = 0; i < n; i++)
            fnorm += (f0[i] * ewt[i]) * (f0[i] * ewt[i]);
        fnorm = sqrt(fnorm / n);
        const double min_inc = fnorm != 0.0 ? 1000.0 * fabs(h) * uround * n * fnorm : 1.0;
        double y[SRV_RIG_NSTATE], f[SRV_RIG_NSTATE];
        memcpy(y, y0, sizeof y);
        for (int j = 0; j < RIG_NCOUPLED; j++) {
            double inc = fmax(srur * fabs(y0[j]), min_inc / ewt[j]);
            y[j] = y0[j] + inc;
            srv_inputs in;
            int rc = rig_deriv(c->cfg, c->mode, t, y, f, &in, NULL, NULL);
            c->n_rhs_jac++;
            y[j] = y0[j];
            if (rc == -1) c->stopped = 1;
            if (rc < 0) return -1;
            for (int i = 0; i < n; i++)
                c->jac[j][i] = (f[i] - f0[i]) / inc;
        }
        *jcur = SUNTRUE;
    } else {
        *jcur = SUNFALSE;
    }
    double *a = SM_DATA_D(A); /* column-major n x n */
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            a[j * n + i] = (j < RIG_NCOUPLED ? -gamma * c->jac[j][i] : 0.0) + (i == j ? 1.0 : 0.0);
    return 0;
}

static int cv_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
    rig_ctx *c = ud;
    srv_inputs in;
    double r, te;
    const double *yy = N_VGetArrayPointer(y);
    if (rig_inputs(c->cfg, t, yy, &in, &r, &te) < 0) {
        c->stopped = 1;
        return -1;
    }
    srv_axis_switch_functions(c->cfg->p, c->mode, yy, &in, g);
    return 0;
}

/* Undamped rate of the gearbox mode on the rigid load, sqrt(k_s (1/J_m + N_2^2/J_L)) (rad/s):
 * the motor inertia against the load's reflected through the gearing (servo_resonance). */
static double gear_mode_rate(const srv_params *p, double J_L)
{
    return sqrt(p->k_s * (1.0 / p->J_m + p->N_2 * p->N_2 / J_L));
}

/* Whether CVODE's stability limit detection is wanted after a step h (s), with omega_gear the
 * gearbox mode's rate (rad/s) and on its present state. On a mode of damping ratio zeta, BDF
 * of order 3, 4, 5 is unstable from h omega = 0.23, 0.40, 0.74 at zeta = 0.003 (the default
 * gearbox: 0.0028), 0.16 for BDF3 at zeta = 0.001, 0.11 at 0.0003 (where the boundary locus
 * rho/sigma(e^i theta) passes left of the eigenvalue's ray). Below that the detection only
 * costs (about 15 % of a step: its norms and cvSLdet every step at order >= 3); an error it
 * would have prevented is still caught by the error test. On from h omega_gear > 0.1, off again
 * below 0.05, so that it does not flicker. */
static int stab_lim_det_wanted(double h, double omega_gear, int on)
{
    double x = fabs(h) * omega_gear;
    return on ? x > 0.05 : x > 0.1;
}

static int fail(char *err, size_t len, const char *msg, double t, int code)
{
    if (err && len) {
        if (code)
            snprintf(err, len, "srv_rig_run: %s at t = %.9g s (CVODE %s)", msg, t,
                     CVodeGetReturnFlagName(code));
        else
            snprintf(err, len, "srv_rig_run: %s", msg);
    }
    return -1;
}

/* Hand one sample to the observer. Returns the observer's code (0 continue, < 0 stop). */
static int observe(const srv_rig_config *cfg, srv_mode mode, double t, const double *y, int event,
                   srv_rig_observer_fn obs, void *obs_user)
{
    if (!obs) return 0;
    double yd[SRV_RIG_NSTATE];
    srv_inputs in;
    srv_outputs out;
    double te = 0;
    if (rig_deriv(cfg, mode, t, y, yd, &in, &out, &te) < 0) return -1;
    srv_rig_sample s = {t, mode, y, &in, &out, te, event};
    return obs(&s, obs_user);
}

/* Add CVODE's counters since the last (re)initialisation to res: CVodeReInit zeroes them. */
static void add_counters(void *mem, srv_rig_result *res)
{
    long v = 0;
    if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) res->n_steps += v;
    if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) res->n_rhs += v;
    if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) res->n_jac += v;
    if (CVodeGetNumLinSolvSetups(mem, &v) == CV_SUCCESS) res->n_lin_setups += v;
    if (CVodeGetNumNonlinSolvIters(mem, &v) == CV_SUCCESS) res->n_newton_iters += v;
    if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) res->n_err_fails += v;
    if (CVodeGetNumNonlinSolvConvFails(mem, &v) == CV_SUCCESS) res->n_conv_fails += v;
}

static int check_config(const srv_rig_config *cfg, char *err, size_t len)
{
    char msg[160];
    if (!cfg || !cfg->p) return fail(err, len, "config or config.p is NULL", 0, 0);
    if (srv_params_check(cfg->p, msg, sizeof msg) < 0) {
        char m2[200];
        snprintf(m2, sizeof m2, "params.%s", msg);
        return fail(err, len, m2, 0, 0);
    }
    if (!(cfg->J_L > 0 && isfinite(cfg->J_L)))
        return fail(err, len, "J_L: must be > 0 (kg m^2)", 0, 0);
    if (!(cfg->t_end > 0 && isfinite(cfg->t_end)))
        return fail(err, len, "t_end: must be > 0 (s)", 0, 0);
    if (cfg->dt_out < 0) return fail(err, len, "dt_out: must be >= 0 (s)", 0, 0);
    if (cfg->rtol < 0 || cfg->atol < 0) return fail(err, len, "rtol/atol: must be >= 0", 0, 0);
    if (cfg->n_breaks < 0 || (cfg->n_breaks > 0 && !cfg->t_breaks))
        return fail(err, len, "t_breaks: n_breaks > 0 but t_breaks is NULL", 0, 0);
    for (int k = 1; k < cfg->n_breaks; k++)
        if (cfg->t_breaks[k] < cfg->t_breaks[k - 1])
            return fail(err, len, "t_breaks: must be sorted ascending", 0, 0);
    if (cfg->mode0 != SRV_MODE_POSITION && cfg->mode0 != SRV_MODE_VELOCITY &&
        cfg->mode0 != SRV_MODE_EXTERNAL)
        return fail(err, len, "mode0: unknown mode", 0, 0);
    return 0;
}

/* Apply a switch at (t, y) if the logic wants one; records the jump of u in *jump. */
static int maybe_switch(rig_ctx *c, double t, double *y, srv_rig_observer_fn obs, void *ou,
                        srv_rig_result *res, int force_toggle)
{
    const srv_rig_config *cfg = c->cfg;
    srv_inputs in;
    double r, te;
    if (rig_inputs(cfg, t, y, &in, &r, &te) < 0) return -1;
    srv_mode want = srv_axis_wanted_mode(cfg->p, c->mode, y, &in);
    if (force_toggle && want == c->mode && c->mode != SRV_MODE_EXTERNAL)
        want = c->mode == SRV_MODE_POSITION ? SRV_MODE_VELOCITY : SRV_MODE_POSITION;
    if (want == c->mode) return 0;
    if (observe(cfg, c->mode, t, y, 1, obs, ou) < 0) return -1;
    double u0 = srv_axis_command(cfg->p, c->mode, y, &in, NULL);
    srv_axis_switch(cfg->p, &c->mode, want, y, &in);
    double u1 = srv_axis_command(cfg->p, c->mode, y, &in, NULL);
    if (fabs(u1 - u0) > res->max_u_jump) res->max_u_jump = fabs(u1 - u0);
    res->n_switches++;
    if (observe(cfg, c->mode, t, y, 2, obs, ou) < 0) return -1;
    return 1;
}

int srv_rig_run(const srv_rig_config *cfg, srv_rig_observer_fn obs, void *obs_user,
                srv_rig_result *res_out, char *err, size_t len)
{
    if (check_config(cfg, err, len) < 0) return -1;
    srv_rig_result res;
    memset(&res, 0, sizeof res);
    rig_ctx c = {.cfg = cfg, .mode = cfg->mode0};
    double dt_out = cfg->dt_out > 0 ? cfg->dt_out : 1e-3;
    double rtol = cfg->rtol > 0 ? cfg->rtol : 1e-8, atol = cfg->atol > 0 ? cfg->atol : 1e-10;

    SUNContext ctx = NULL;
    N_Vector y = NULL, ys = NULL; /* the state; a sample between CVODE's returns */
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    int status = 0;
    if (SUNContext_Create(NULL, &ctx) != 0) return fail(err, len, "SUNContext_Create failed", 0, 0);
    y = N_VNew_Serial(SRV_RIG_NSTATE, ctx);
    /* before any clone: CVODE's work vectors copy the table (numerics/num_nvector.h) */
    if (y) num_nvector_use_fast_ops(y);
    A = y ? SUNDenseMatrix(SRV_RIG_NSTATE, SRV_RIG_NSTATE, ctx) : NULL;
    /* psi and the energy integrals (the states from SRV_RIG_PSI on) are read by nothing: their
     * columns of the Newton matrix are exactly unit (cv_linsys), so it is block triangular and
     * the LU is of the coupled states only (numerics/num_lu.h) */
    LS = A ? num_lu_linsol(SRV_RIG_NSTATE, NULL, ctx) : NULL;
    mem = LS ? CVodeCreate(CV_BDF, ctx) : NULL;
    c.mem = mem;
    ys = mem && obs ? N_VClone(y) : NULL;
    if (!mem || (obs && !ys)) {
        status = fail(err, len, "CVODE or dense solver creation failed", 0, 0);
        goto done;
    }
    double *yy = N_VGetArrayPointer(y);
    for (int k = 0; k < SRV_RIG_NSTATE; k++)
        yy[k] = 0.0;
    {
        double r0 = cfg->base_rate ? cfg->base_rate(0.0, cfg->user) : 0.0;
        /* docs/model.md section 7: i = 0, twist from the static load (tau_L balances tau_ext) */
        double tau0 = cfg->load ? cfg->load(0.0, cfg->theta0, r0, cfg->user) : 0.0;
        srv_axis_rest_state(cfg->p, cfg->theta0, -tau0, yy);
        yy[SRV_RIG_THETA_L] = cfg->theta0;
        yy[SRV_RIG_OMEGA_IN] = r0; /* at rest relative to the base */
        res.E_stored0 = srv_axis_energy(cfg->p, yy) + 0.5 * cfg->J_L * r0 * r0;
    }
    double t = 0.0;
    if (cfg->auto_switch && maybe_switch(&c, t, yy, obs, obs_user, &res, 0) < 0) {
        status = fail(err, len, "a callback stopped the run", t, 0);
        goto done;
    }
    int rc = CVodeInit(mem, cv_rhs, t, y);
    rc |= CVodeSetUserData(mem, &c);
    /* the axis states' tolerances in physical units (srv_axis_tolerances); the load's angle
     * and rate and the base angle at atol; the energy integrals (J) at a 1 uJ floor */
    N_Vector av = N_VClone(y);
    if (av) {
        double *a = N_VGetArrayPointer(av);
        srv_axis_tolerances(cfg->p, atol, a);
        a[SRV_RIG_THETA_L] = a[SRV_RIG_OMEGA_IN] = a[SRV_RIG_PSI] = atol;
        for (int k = SRV_RIG_E_IN; k < SRV_RIG_NSTATE; k++) a[k] = fmax(atol, 1e-6);
    }
    rc |= av ? CVodeSVtolerances(mem, rtol, av) : -1;
    N_VDestroy(av); /* CVODE keeps its own copy */
    /* the gearbox mode is lightly damped: let CVODE lower the BDF order where its stability,
     * not the accuracy, would limit the step (sim/src/engine_simbody.c); only where the step is
     * long enough for that to happen (stab_lim_det_wanted) */
    int stab_on = 0;
    const double omega_gear = gear_mode_rate(cfg->p, cfg->J_L);
    rc |= CVodeSetLinearSolver(mem, LS, A);
    rc |= CVodeSetLinSysFn(mem, cv_linsys);
    if (cfg->h_max > 0) rc |= CVodeSetMaxStep(mem, cfg->h_max);
    rc |= CVodeSetMaxNumSteps(mem, 200000);
    if (cfg->auto_switch) {
        rc |= CVodeRootInit(mem, SRV_NROOT, cv_root);
        rc |= CVodeSetNoInactiveRootWarn(mem);
    }
    if (rc != 0) {
        status = fail(err, len, "CVODE set-up failed", t, 0);
        goto done;
    }
    if (observe(cfg, c.mode, t, yy, 0, obs, obs_user) < 0) {
        status = fail(err, len, "the observer stopped the run", t, 0);
        goto done;
    }
    long k_out = 1;
    int ib = 0;
    while (ib < cfg->n_breaks && cfg->t_breaks[ib] <= t)
        ib++;
    /* CVODE steps on its own (CV_ONE_STEP, stopping only at the segment's end and at roots);
     * the samples between two returns come from the last step's interpolating polynomial
     * (CVodeGetDky: the same values CV_NORMAL would return at each output time, without a
     * return, a root check and an interpolation of its own per sample), and none are formed
     * when there is no observer */
    while (t < cfg->t_end) {
        double seg_end =
            ib < cfg->n_breaks && cfg->t_breaks[ib] < cfg->t_end ? cfg->t_breaks[ib] : cfg->t_end;
        CVodeSetStopTime(mem, seg_end);
        double tret = t;
        int flag = CVode(mem, seg_end, y, &tret, CV_ONE_STEP);
        double h_last = 0.0;
        CVodeGetLastStep(mem, &h_last);
        if (stab_lim_det_wanted(h_last, omega_gear, stab_on) != stab_on) {
            stab_on = !stab_on;
            CVodeSetStabLimDet(mem, stab_on ? SUNTRUE : SUNFALSE);
        }
        if (flag < 0) {
            status = fail(err, len, c.stopped ? "a callback stopped the run" : "CVODE failed", tret,
                          flag);
            goto done;
        }
        /* the output times this return passed, strictly before tret */
        double tout = fmin(k_out * dt_out, seg_end);
        while (tout < tret - 1e-12 * (1.0 + fabs(tret))) {
            if (obs && CVodeGetDky(mem, tout, 0, ys) != CV_SUCCESS) {
                status = fail(err, len, "CVodeGetDky failed", tout, 0);
                goto done;
            }
            if (obs && observe(cfg, c.mode, tout, N_VGetArrayPointer(ys), 0, obs, obs_user) < 0) {
                status = fail(err, len, "the observer stopped the run", tout, 0);
                goto done;
            }
            k_out++;
            tout = fmin(k_out * dt_out, seg_end);
        }
        t = tret;
        int restart = 0;
        if (flag == CV_ROOT_RETURN) {
            int dir[SRV_NROOT];
            CVodeGetRootInfo(mem, dir);
            int toggle = (c.mode == SRV_MODE_POSITION && dir[0] > 0) ||
                         (c.mode == SRV_MODE_VELOCITY && dir[0] < 0);
            if (toggle) {
                int s = maybe_switch(&c, t, yy, obs, obs_user, &res, 1);
                if (s < 0) {
                    status = fail(err, len, "a callback stopped the run", t, 0);
                    goto done;
                }
                restart = s > 0;
            }
        }
        /* an output time reached (also when a switch falls on it: the sample is then the state
         * after the switch) */
        if (fabs(t - tout) <= 1e-12 * (1.0 + fabs(tout))) {
            t = tout;
            if (tout >= k_out * dt_out - 1e-12) k_out++;
            if (observe(cfg, c.mode, t, yy, 0, obs, obs_user) < 0) {
                status = fail(err, len, "the observer stopped the run", t, 0);
                goto done;
            }
        }
        if (t >= seg_end - 1e-12 * (1.0 + fabs(seg_end)) && seg_end < cfg->t_end) {
            ib++;
            restart = 1;
            if (cfg->auto_switch && maybe_switch(&c, t, yy, obs, obs_user, &res, 0) < 0) {
                status = fail(err, len, "a callback stopped the run", t, 0);
                goto done;
            }
        }
        if (restart) add_counters(mem, &res);
        if (restart && CVodeReInit(mem, t, y) != 0) {
            status = fail(err, len, "CVodeReInit failed", t, 0);
            goto done;
        }
    }
    add_counters(mem, &res);
    res.n_rhs_jac = c.n_rhs_jac; /* CVODE counts only its own difference quotients' calls */
    memcpy(res.x_end, yy, sizeof res.x_end);
    res.mode_end = c.mode;
done:
    if (res_out) *res_out = res;
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(ys);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    return status;
}

int srv_rig_linearize(const srv_params *p, double J_L, double *A, double *B)
{
    if (!p || srv_params_check(p, NULL, 0) < 0 || !(J_L > 0) || !A || !B) return -1;
    /* z = (x_ea, i, omega_m, delta, theta_L, omega_L), input u_ext */
    const int n = SRV_RIG_NLIN;
    double z0[SRV_RIG_NLIN + 1] = {0};
    for (int j = 0; j <= n; j++) {
        double h = 1e-6;
        double fp[SRV_RIG_NLIN], fm[SRV_RIG_NLIN];
        for (int sgn = 0; sgn < 2; sgn++) {
            double z[SRV_RIG_NLIN + 1];
            memcpy(z, z0, sizeof z);
            z[j] += sgn == 0 ? h : -h;
            double x[SRV_NSTATE] = {z[0], z[1], z[2], z[3], 0.0, 0.0}, xd[SRV_NSTATE];
            srv_inputs in = {z[4], z[5], 0.0, 0.0, 0.0, z[6]};
            srv_outputs o;
            srv_axis_deriv(p, SRV_MODE_EXTERNAL, x, &in, xd, &o);
            double *f = sgn == 0 ? fp : fm;
            f[0] = xd[SRV_X_EA];
            f[1] = xd[SRV_I];
            f[2] = xd[SRV_OMEGA_M];
            f[3] = xd[SRV_DELTA];
            f[4] = z[5];
            f[5] = o.tau_L / J_L;
        }
        for (int i = 0; i < n; i++) {
            double d = (fp[i] - fm[i]) / (2 * h);
            if (j < n)
                A[i * n + j] = d;
            else
                B[i] = d;
        }
    }
    return 0;
}
