/* The Simbody engine: the plant (plant_simbody/) and both servo axes (servo/) coupled through
 * their power ports as joint torques, with the flight plan and the energy bookkeeping, on
 * CVODE BDF (or ARKODE's ESDIRK, solver.method; both behind sb_integrator.c) with a dense
 * direct solver (the coupled Jacobian is full). The Newton Jacobian is the structured one of
 * sb_jacobian.c (the scene's solver.jacobian: structured) or the integrator's difference
 * quotients of the whole model (solver.jacobian: difference). Mode switches are found by root
 * finding; outputs come from the integrator's dense output, never by shortening steps. The
 * state layout is in sb_internal.h. */
#define _POSIX_C_SOURCE 200809L
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sunmatrix/sunmatrix_dense.h>

#include "numerics/num_lu.h"
#include "numerics/num_nvector.h"

#include "error_internal.h"
#include "sb_internal.h"

double sb_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#include "state_names.h"

/* CVODE in one-step mode has no work limit: a model too stiff or chattering for it (a huge
 * loop gain against the voltage limits) would creep on at steps of 1e-10 s for hours. This
 * many steps in a row shorter than SB_MIN_STEP end the run instead (a restart's first steps or
 * a step cut by a stop time are a few, not thousands), naming the signal at fault. */
#define SB_MIN_STEP 1e-9
#define SB_MAX_TINY_STEPS 2000

static const int sb_base[2] = {SB_Y_AZ, SB_Y_EL};

static const srv_params *axis_params(const sb_engine *e, int a)
{
    return a == 0 ? &e->sim->scene.servo.azimuth : &e->sim->scene.servo.elevation;
}

int sb_eval_controls(sb_engine *e, double t, const double *y, sb_eval *ev, double *ydot)
{
    scn_sim *sim = e->sim;
    const scn_scene *s = &sim->scene;
    double t0 = sb_now();
    sim_controls_eval(sim, t, y, y + SB_Y_C, &ev->c);
    for (int a = 0; a < 2; a++) {
        int rc = srv_axis_deriv(axis_params(e, a), sim->disc.mode[a], y + sb_base[a], &ev->c.in[a],
                                ydot ? ydot + sb_base[a] : e->work, &ev->out[a]);
        if (rc < 0) {
            snprintf(sim->message, sizeof sim->message, "servo %s: non-finite state at t = %.9g s",
                     a ? "elevation" : "azimuth", t);
            e->prof.controls += sb_now() - t0;
            return 1; /* recoverable: CVODE retries with a smaller step */
        }
    }
    memset(&ev->loads, 0, sizeof ev->loads);
    ev->loads.tau_az = ev->out[0].tau_L;
    ev->loads.tau_el = ev->out[1].tau_L;
    for (int k = 0; k < 3; k++) {
        ev->loads.F_c[k] = ev->c.F_c[k];
        ev->loads.tau_c[k] = ev->c.tau_c[k];
        ev->loads.d[k] = ev->c.d[k];
    }
    /* integrands of the energy bookkeeping */
    const double *v = y + PLANT_Y_VX, *w = y + PLANT_Y_P;
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    ev->power[SB_E_ELECTRICAL] = ev->out[0].P_in + ev->out[1].P_in;
    ev->power[SB_E_CONTROL] = ev->loads.F_c[0] * v[0] + ev->loads.F_c[1] * v[1] +
                              ev->loads.F_c[2] * v[2] + ev->loads.tau_c[0] * w[0] +
                              ev->loads.tau_c[1] * w[1] + ev->loads.tau_c[2] * w[2];
    ev->power[SB_E_DRAG] = s->aircraft.fixed ? 0.0 : -s->aircraft.drag * v2;
    ev->power[SB_E_DISTURBANCE] = ev->loads.d[0] * v[0] + ev->loads.d[1] * v[1] + ev->loads.d[2] * v[2];
    ev->power[SB_E_DISSIPATED] = ev->out[0].P_diss + ev->out[1].P_diss;
    ev->power[SB_E_LOAD] = ev->out[0].P_load + ev->out[1].P_load; /* tau_L omega_L, bonds 19/119 */
    if (ydot) {
        for (int k = SB_Y_C; k < e->y_e; k++) ydot[k] = ev->c.xc_dot[k - SB_Y_C];
        for (int k = 0; k < SB_NE; k++) ydot[e->y_e + k] = ev->power[k];
    }
    e->prof.controls += sb_now() - t0;
    return 0;
}

/* Evaluate the coupled model at (t, y): fills ev and, if ydot is not NULL, the derivatives.
 * Returns 0, > 0 recoverable, < 0 failure (message in the simulation). */
static int sb_eval_model(sb_engine *e, double t, const double *y, sb_eval *ev, double *ydot)
{
    int rc = sb_eval_controls(e, t, y, ev, ydot);
    if (rc || !ydot) return rc;
    double t0 = sb_now();
    rc = plant_deriv(e->pl, t, y, &ev->loads, ydot);
    e->prof.plant += sb_now() - t0;
    e->prof.plant_evals++;
    if (rc != 0) {
        snprintf(e->sim->message, sizeof e->sim->message, "%s", plant_last_error(e->pl));
        return rc;
    }
    return 0;
}

static int sb_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data)
{
    sb_eval ev;
    return sb_eval_model(user_data, t, N_VGetArrayPointer(y), &ev, N_VGetArrayPointer(ydot));
}

/* One root function per axis: the servo mode switch with hysteresis, and the shared controls'
 * roots. Both read the controls' outputs only (the axes' inputs, the line of sight), so the
 * servo axes' derivatives are not formed (CVODE calls this once a step). */
static int sb_roots(sunrealtype t, N_Vector y, sunrealtype *gout, void *user_data)
{
    sb_engine *e = user_data;
    sim_controls c;
    const double *yy = N_VGetArrayPointer(y);
    const double t0 = sb_now();
    sim_controls_eval(e->sim, t, yy, yy + SB_Y_C, &c);
    for (int a = 0; a < 2; a++)
        srv_axis_switch_functions(axis_params(e, a), e->sim->disc.mode[a], yy + sb_base[a],
                                  &c.in[a], &gout[SIM_ROOT_MODE_AZ + a]);
    sim_controls_roots(e->sim, &c, gout + SIM_NROOTS);
    e->prof.controls += sb_now() - t0;
    return 0;
}

/* CVODE's messages go into the simulation's message, not to stderr: a library stays quiet
 * and the caller decides what to print. */
static void sb_error_handler(int code, const char *module, const char *function, char *msg,
                             void *user_data)
{
    scn_sim *sim = user_data;
    (void)code;
    if (!sim->message[0]) snprintf(sim->message, sizeof sim->message, "%s %s: %s", module, function, msg);
}

static void sb_destroy(void *self)
{
    sb_engine *e = self;
    if (!e) return;
    sbi_free(e);
    if (e->LS) SUNLinSolFree(e->LS);
    if (e->A) SUNMatDestroy(e->A);
    if (e->J) SUNMatDestroy(e->J);
    if (e->kept.J) SUNMatDestroy(e->kept.J);
    if (e->y) N_VDestroy(e->y);
    if (e->atol) N_VDestroy(e->atol);
    if (e->scratch) N_VDestroy(e->scratch);
    if (e->ewt) N_VDestroy(e->ewt);
    if (e->ctx) SUNContext_Free(&e->ctx);
    plant_destroy(e->pl);
    free(e);
}

static int sb_setup_cvode(sb_engine *e, scn_error *err)
{
    const scene_solver *so = &e->sim->scene.solver;
    if (SUNContext_Create(NULL, &e->ctx) != 0)
        return scn_error_set(err, SCN_ERR_SOLVER, NULL, 0, NULL, "SUNContext_Create failed");
    e->y = N_VNew_Serial(e->ny, e->ctx);
    /* before any clone (CVODE's work vectors copy the table): the library's vector loops are
     * compiled without optimisation (numerics/num_nvector.h) */
    if (e->y) num_nvector_use_fast_ops(e->y);
    e->atol = e->y ? N_VClone(e->y) : NULL;
    e->scratch = e->y ? N_VClone(e->y) : NULL;
    e->ewt = e->y ? N_VClone(e->y) : NULL;
    if (!e->y || !e->atol || !e->scratch || !e->ewt)
        return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "cannot allocate CVODE vectors");
    double *a = N_VGetArrayPointer(e->atol);
    for (int i = 0; i < e->ny; i++) a[i] = so->atol;
    /* the energy integrals are bookkeeping in joules: an absolute floor of 1 uJ, well below
     * the servo's energy flows (tens to hundreds of J in a manoeuvre) */
    for (int k = 0; k < SB_NE; k++) a[e->y_e + k] = fmax(so->atol, 1e-6);
    /* the servo states in physical units, referred to the load (srv_axis_tolerances) */
    for (int ax = 0; ax < 2; ax++) srv_axis_tolerances(axis_params(e, ax), so->atol, a + sb_base[ax]);
    memset(N_VGetArrayPointer(e->y), 0, e->ny * sizeof(double));
    e->A = SUNDenseMatrix(e->ny, e->ny, e->ctx);
    e->LS = num_lu_linsol(e->ny, &e->prof.linear, e->ctx); /* the block LU, timed */
    e->kept.J = SUNDenseMatrix(e->ny, e->ny, e->ctx);
    if (!e->A || !e->LS || !e->kept.J)
        return scn_error_set(err, SCN_ERR_SOLVER, NULL, 0, NULL, "cannot create the dense solver");
    int rc = sbi_create(e, so->method == SCENE_METHOD_ESDIRK, sb_rhs, sb_roots, sb_error_handler,
                        e->sim, so->rtol, 100000, so->max_step);
    if (!rc && so->jacobian == SCENE_JACOBIAN_STRUCTURED) rc = sbi_set_jacobian(e, sb_jacobian);
    int dir[SIM_MAX_ROOTS] = {0}; /* the mode roots both ways, then the controls' own */
    sim_controls_root_directions(e->sim, dir + SIM_NROOTS);
    if (!rc) rc = sbi_set_root_directions(e, dir);
    if (rc) return scn_error_set(err, SCN_ERR_SOLVER, NULL, 0, NULL, "integrator set-up failed");
    return SCN_OK;
}

/* The scene's initial state: plant, servos at rest with their gearbox springs holding the
 * static gravity loads, or trimmed (servo.start; docs/model.md, initial conditions), the plan's
 * initial states. */
static int sb_initial_state(sb_engine *e, scn_error *err)
{
    scn_sim *sim = e->sim;
    const scn_scene *s = &sim->scene;
    double *y = N_VGetArrayPointer(e->y);
    memset(y, 0, e->ny * sizeof *y);
    char msg[512];
    plant_initial ic = scene_plant_initial(s);
    if (plant_set_initial(e->pl, &ic, y, msg, sizeof msg))
        return scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, "aircraft.initial", "%s", msg);
    double tau_static[2] = {0.0, 0.0};
    if (plant_static_joint_torques(e->pl, y, tau_static) != 0)
        return scn_error_set(err, SCN_ERR_PLANT, s->file, 0, NULL, "%s", plant_last_error(e->pl));
    srv_axis_rest_state(&s->servo.azimuth, y[PLANT_Y_ALPHA], tau_static[0], y + SB_Y_AZ);
    srv_axis_rest_state(&s->servo.elevation, y[PLANT_Y_EPSILON], tau_static[1], y + SB_Y_EL);
    sim_controls_initial(sim, y, y + SB_Y_C);
    if (s->servo.start == SCENE_SERVO_START_TRIMMED) {
        /* the servos' inputs at t = 0 (demand, disturbance estimate) from the shared controls */
        sb_eval ev;
        if (sb_eval_controls(e, 0.0, y, &ev, NULL) != 0)
            return scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, "servo.start", "%s", sim->message);
        for (int a = 0; a < 2; a++) {
            int rc = sim_controls_trim_axis(sim, a, tau_static[a], &ev.c.in[a], y + sb_base[a], err);
            if (rc) return rc;
        }
    }
    memset(e->cv_seen, 0, sizeof e->cv_seen);
    e->prof_seen = e->prof; /* the simulation's counters start again from 0 */
    e->kept.valid = 0;
    if (sbi_reinit(e, 0.0))
        return scn_error_set(err, SCN_ERR_SOLVER, NULL, 0, NULL, "integrator initialisation failed");
    return SCN_OK;
}

static int sb_create(scn_sim *sim, void **self, scn_error *err)
{
    sb_engine *e = calloc(1, sizeof *e);
    if (!e) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    e->sim = sim;
    e->y_e = SB_Y_C + sim_controls_nstates(sim);
    e->ny = e->y_e + SB_NE;
    e->nroots = SIM_NROOTS + sim_controls_nroots(sim);
    *self = e;
    char msg[512];
    plant_params pp = scene_plant_params(&sim->scene);
    e->pl = plant_create(&pp, msg, sizeof msg);
    if (!e->pl) return scn_error_set(err, SCN_ERR_PARAMETER, sim->scene.file, 0, NULL, "%s", msg);
    int rc = sb_setup_cvode(e, err);
    return rc ? rc : sb_initial_state(e, err);
}

/* CVODE's counters restart at every CVodeReInit: fold them into acc first. */
static void sb_harvest(void *self, scn_stats *acc)
{
    sb_engine *e = self;
    long v[SB_NCOUNTERS];
    sbi_counters(e, v);
    long *dst[SB_NCOUNTERS] = {&acc->steps, &acc->rhs_evals, &acc->jac_evals, &acc->lin_setups,
                    &acc->err_test_fails, &acc->nonlin_conv_fails, &acc->rhs_evals};
    for (int i = 0; i < SB_NCOUNTERS; i++) {
        *dst[i] += v[i] - e->cv_seen[i];
        e->cv_seen[i] = v[i];
    }
    const sb_profile *p = &e->prof, *seen = &e->prof_seen;
    acc->plant_evals += p->plant_evals - seen->plant_evals;
    /* ARKODE counts every call of its Jacobian function, kept matrices too; CVODE only those
     * its linear-system function reported current, which a kept one is not */
    if (e->arkode) acc->jac_evals -= p->jac_reused - seen->jac_reused;
    acc->time_plant += p->plant - seen->plant;
    acc->time_controls += p->controls - seen->controls;
    acc->time_linear += p->linear - seen->linear;
    acc->time_jacobian += p->jacobian - seen->jacobian;
    e->prof_seen = e->prof;
    double h = sbi_last_step(e);
    if (h > 0) acc->last_step = h;
}

static int sb_restart(void *self, double t)
{
    sb_engine *e = self;
    sb_harvest(e, &e->sim->stats);
    memset(e->cv_seen, 0, sizeof e->cv_seen);
    e->kept.after_restart = 1;
    if (sbi_reinit(e, t)) {
        snprintf(e->sim->message, sizeof e->sim->message, "the integrator's restart failed at t = %.9g s", t);
        return SCN_ERR_SOLVER;
    }
    return SCN_OK;
}

/* ", largest error in <the state whose weighted local error estimate is largest>" into buf:
 * the signal the integrator could not follow. */
static const char *sb_worst_state(sb_engine *e, char *buf, size_t len)
{
    buf[0] = '\0';
    if (sbi_local_errors(e, e->scratch) || sbi_err_weights(e, e->ewt)) return buf;
    const double *ele = N_VGetArrayPointer(e->scratch), *w = N_VGetArrayPointer(e->ewt);
    int worst = -1;
    double big = 0.0;
    for (int i = 0; i < e->ny; i++)
        if (fabs(ele[i] * w[i]) > big || (isnan(ele[i]) && worst < 0)) {
            big = isnan(ele[i]) ? HUGE_VAL : fabs(ele[i] * w[i]);
            worst = i;
        }
    char name[96];
    if (worst >= 0) snprintf(buf, len, ", largest error in %s", sim_state_name(worst, e->y_e, name, sizeof name));
    return buf;
}

static int sb_step(void *self, double t_stop, double *t_reached, int roots[SIM_MAX_ROOTS])
{
    sb_engine *e = self;
    scn_sim *sim = e->sim;
    double tret = sim->t;
    int flag = sbi_step(e, t_stop, &tret);
    if (flag < 0) {
        int rc = sbi_rhs_failed(e, flag) && sim->message[0] ? SCN_ERR_PLANT : SCN_ERR_SOLVER;
        char why[400];
        snprintf(why, sizeof why, "%.399s", sim->message);
        char *name = sbi_flag_name(e, flag); /* allocated by SUNDIALS */
        char worst[160];
        snprintf(sim->message, sizeof sim->message, "%s %s at t = %.9g s%s%s%s",
                 e->arkode ? "ARKODE" : "CVODE", name ? name : "failure", sim->t,
                 sb_worst_state(e, worst, sizeof worst), why[0] ? ": " : "", why);
        free(name);
        return rc;
    }
    sim->message[0] = '\0'; /* a recoverable failure CVODE got past is no news */
    double h = sbi_last_step(e);
    e->tiny_steps = h < SB_MIN_STEP ? e->tiny_steps + 1 : 0;
    if (e->tiny_steps > SB_MAX_TINY_STEPS) {
        char worst[160];
        snprintf(sim->message, sizeof sim->message,
                 "the model is too stiff for the solver at t = %.9g s: %d steps in a row shorter "
                 "than %g s (last %.3g s)%s", tret, SB_MAX_TINY_STEPS, SB_MIN_STEP, h,
                 sb_worst_state(e, worst, sizeof worst));
        e->tiny_steps = 0;
        return SCN_ERR_SOLVER;
    }
    *t_reached = tret;
    if (flag != SB_STEP_ROOT) return SIM_STEP_OK;
    sbi_root_info(e, roots);
    return SIM_STEP_ROOT;
}

/* The physical state (plant layout) and the controls' states now, for the simulation's own
 * evaluations of the shared controls at events. */
static void sb_physical(void *self, double *phys, double *xc)
{
    sb_engine *e = self;
    const double *y = N_VGetArrayPointer(e->y);
    memcpy(phys, y, PLANT_NY * sizeof *phys);
    memcpy(xc, y + SB_Y_C, (size_t)(e->y_e - SB_Y_C) * sizeof *xc);
}

/* Sensors from (t, y). Returns 0, or != 0 if the model cannot be evaluated there. */
static int sb_sensors_at(sb_engine *e, double t, const double *y, scn_sensors *o)
{
    sb_eval ev;
    int rc = sb_eval_model(e, t, y, &ev, NULL);
    sim_controls_sensors(e->sim, t, y, &ev.c, o);
    o->alpha_tach = ev.out[0].theta_m_dot;
    o->epsilon_tach = ev.out[1].theta_m_dot;
    o->i_az = ev.out[0].i;
    o->i_el = ev.out[1].i;
    o->u_az = ev.out[0].u;
    o->u_el = ev.out[1].u;
    o->v_m_az = ev.out[0].v_m;
    o->v_m_el = ev.out[1].v_m;
    o->tau_az = ev.out[0].tau_L;
    o->tau_el = ev.out[1].tau_L;
    return rc;
}

/* The state at t: the present one, or CVODE's interpolant inside the last step. */
static const double *sb_state_at(sb_engine *e, double t)
{
    const double slack = 1e-12 * fmax(1.0, fabs(t));
    if (fabs(t - e->sim->t) <= slack) return N_VGetArrayPointer(e->y);
    if (fabs(t - sbi_current_time(e)) <= slack) return N_VGetArrayPointer(e->y);
    if (sbi_dky(e, t, e->scratch)) {
        snprintf(e->sim->message, sizeof e->sim->message, "the dense output failed at t = %.9g s", t);
        return NULL;
    }
    return N_VGetArrayPointer(e->scratch);
}

static int sb_sample(void *self, double t, scn_sensors *out)
{
    sb_engine *e = self;
    const double *y = sb_state_at(e, t);
    if (!y) return SCN_ERR_SOLVER;
    return sb_sensors_at(e, t, y, out) ? SCN_ERR_SOLVER : SCN_OK;
}

static int sb_rewind(void *self, double t)
{
    sb_engine *e = self;
    const double *y = sb_state_at(e, t);
    if (!y) return SCN_ERR_SOLVER;
    if (y != N_VGetArrayPointer(e->y)) N_VScale(1.0, e->scratch, e->y);
    return SCN_OK;
}

static int sb_energy(void *self, scn_energy *out)
{
    sb_engine *e = self;
    const double *y = N_VGetArrayPointer(e->y);
    plant_outputs po;
    if (plant_query(e->pl, e->sim->t, y, &po) != 0) return SCN_ERR_PLANT;
    memset(out, 0, sizeof *out);
    out->kinetic = po.kinetic;
    out->potential = po.potential;
    out->servo_stored = srv_axis_energy(axis_params(e, 0), y + SB_Y_AZ) +
                        srv_axis_energy(axis_params(e, 1), y + SB_Y_EL);
    const double *en = y + e->y_e;
    out->electrical_in = en[SB_E_ELECTRICAL];
    out->control_work = en[SB_E_CONTROL];
    out->drag_work = en[SB_E_DRAG];
    out->disturbance_work = en[SB_E_DISTURBANCE];
    out->dissipated = en[SB_E_DISSIPATED];
    out->servo_work = en[SB_E_LOAD];
    out->initial_total = e->sim->energy0;
    return SCN_OK;
}

static srv_mode sb_wanted_mode(void *self, int a)
{
    sb_engine *e = self;
    double *y = N_VGetArrayPointer(e->y);
    sb_eval ev;
    sb_eval_model(e, e->sim->t, y, &ev, NULL);
    return srv_axis_wanted_mode(axis_params(e, a), e->sim->disc.mode[a], y + sb_base[a], &ev.c.in[a]);
}

static int sb_switch_mode(void *self, int a, srv_mode want)
{
    sb_engine *e = self;
    double *y = N_VGetArrayPointer(e->y);
    sb_eval ev;
    sb_eval_model(e, e->sim->t, y, &ev, NULL);
    int switched = srv_axis_switch(axis_params(e, a), &e->sim->disc.mode[a], want, y + sb_base[a],
                                   &ev.c.in[a]);
    if (switched) e->kept.valid = 0; /* the equations and the bumpless state change */
    return switched;
}

static void sb_set_external(void *self, int a, int on)
{
    sb_engine *e = self;
    double *x = N_VGetArrayPointer(e->y) + sb_base[a];
    e->kept.valid = 0;
    if (on) x[SRV_U_I] = x[SRV_X_B] = 0.0; /* the amplifier sees exactly the user's command */
}

static int sb_state_size(void *self) { return ((sb_engine *)self)->ny; }

static void sb_get_state(void *self, double *y)
{
    sb_engine *e = self;
    memcpy(y, N_VGetArrayPointer(e->y), e->ny * sizeof *y);
}

static int sb_set_state(void *self, const double *y)
{
    sb_engine *e = self;
    if (fabs(y[PLANT_Y_THETA]) > PLANT_THETA_MAX) {
        snprintf(e->sim->message, sizeof e->sim->message,
                 "theta = %.6g deg is beyond the Cardan limit of 89 deg", y[PLANT_Y_THETA] * 180.0 / SCN_PI);
        return SCN_ERR_PLANT;
    }
    memcpy(N_VGetArrayPointer(e->y), y, e->ny * sizeof *y);
    e->kept.valid = 0;
    return SCN_OK;
}

static int sb_reset(void *self, scn_error *err) { return sb_initial_state(self, err); }

const sim_engine_ops sim_engine_simbody = {
    .name = "simbody",
    .integrator = "CVODE BDF, dense",
    .create = sb_create,
    .destroy = sb_destroy,
    .reset = sb_reset,
    .restart = sb_restart,
    .step = sb_step,
    .sample = sb_sample,
    .rewind = sb_rewind,
    .energy = sb_energy,
    .harvest = sb_harvest,
    .wanted_mode = sb_wanted_mode,
    .switch_mode = sb_switch_mode,
    .set_external = sb_set_external,
    .physical = sb_physical,
    .state_size = sb_state_size,
    .get_state = sb_get_state,
    .set_state = sb_set_state,
};
