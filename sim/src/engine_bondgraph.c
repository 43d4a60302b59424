/* The bond-graph engine: the whole scanner as one multibond graph (bondgraph/models/scanner.yaml,
 * or scanner_fixed.yaml when the aircraft is held; docs/bondgraph-scanner.md) on IDA, behind
 * the same seam as the Simbody engine (engine.h).
 *
 * - Parameters: the scene's values are given to bg_model_load_with by the graph's parameter
 *   names (bge_params.c), so nothing is entered twice.
 * - Inputs: the graph's callbacks (az_theta_d, ..., eta_d_*, dist_*) are answered from the
 *   shared controls (controls.c) evaluated at IDA's trial point: the callbacks read the
 *   unknowns under evaluation (bg_model_current_unknowns), turn them into the plant's flat
 *   physical state (bge_physical) and call sim_controls_eval once per (t, y) (cached).
 * - The controls' own states (the flight plan's, the mission guidance's) are external
 *   differential states of the IDA problem (bg_model_set_external_states), after the graph's.
 * - Servo modes: the graph switches its own modes by its events (servo_axis.yaml);
 *   bg_sim_stop_at_events makes each switch end a step, reported to the simulation as the
 *   mode root of that axis, so sim->disc.mode follows the graph. switch_mode forces the graph's
 *   az_mode/el_mode (with the bumpless offset xb, the switch time and the integral reset, as
 *   the graph's own events do) when the simulation decides a switch itself.
 * - Steps end at the next output sample (IDA interpolates there, no stop time), so sample() is
 *   always at the present time.
 * - The Cardan limit: a root function stops the run where |theta| passes 89 deg, with the
 *   Simbody engine's status (SCN_ERR_PLANT) and words (docs/model.md, section 7).
 * Not supported yet: user controllers (the graph has no external servo mode: a run with one
 * stops with SCN_ERR_STATE and a message) and the energy integrals (electrical input, control,
 * drag and disturbance work, dissipation, the servos' work), which the graph does not carry:
 * scn_sim_energy gives them as NaN (summary.json: null, and no balance residual). */
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bge_internal.h"
#include "error_internal.h"

/* ---- the physical state from the graph's unknowns ----------------------------------- */

void bge_physical(const bge_engine *e, const double *y, double *phys)
{
    const scn_scene *s = &e->sim->scene;
    memset(phys, 0, PLANT_NY * sizeof *phys);
    for (int k = 0; k < 3; k++) phys[PLANT_Y_X + k] = y[e->i_pos + k];
    phys[PLANT_Y_PHI] = y[e->i_eta];
    phys[PLANT_Y_THETA] = y[e->i_eta + 1];
    phys[PLANT_Y_PSI] = y[e->i_eta + 2];
    phys[PLANT_Y_ALPHA] = y[e->i_alpha];
    phys[PLANT_Y_EPSILON] = y[e->i_epsilon];
    double w[3] = {0, 0, 0};
    if (!s->aircraft.fixed) {
        const double *h = y + e->i_IB;
        for (int r = 0; r < 3; r++) {
            w[r] = e->JB_inv[3 * r] * h[0] + e->JB_inv[3 * r + 1] * h[1] + e->JB_inv[3 * r + 2] * h[2];
            phys[PLANT_Y_VX + r] = y[e->i_I9 + r] / e->m_B;
            phys[PLANT_Y_P + r] = w[r];
        }
    }
    /* omega_Gz = r + alpha', omega_Ay = omega_Gy + epsilon' (the fields are diagonal) */
    const double al = phys[PLANT_Y_ALPHA];
    phys[PLANT_Y_ALPHA_DOT] = y[e->i_IGz] / e->JGzz - w[2];
    phys[PLANT_Y_EPSILON_DOT] = y[e->i_IAy] / e->JAyy - (-sin(al) * w[0] + cos(al) * w[1]);
}

/* The shared controls at (t, y): evaluated once per trial point. */
const sim_controls *bge_controls_at(bge_engine *e, double t, const double *y)
{
    if (e->c_valid && t == e->c_t && !memcmp(y, e->c_y, (size_t)e->n * sizeof *y)) return &e->c;
    double phys[PLANT_NY];
    bge_physical(e, y, phys);
    sim_controls_eval(e->sim, t, phys, y + e->n_model, &e->c);
    memcpy(e->c_y, y, (size_t)e->n * sizeof *y);
    e->c_t = t;
    e->c_valid = 1;
    return &e->c;
}

/* ---- callbacks and external states --------------------------------------------------- */

static int bge_callback(void *user, double t, bg_dual *out)
{
    const bge_cbref *r = user;
    bge_engine *e = r->e;
    const double *y = NULL;
    bg_model_current_unknowns(e->m, &y, NULL);
    if (!y) return -1;
    const sim_controls *c = bge_controls_at(e, t, y);
    const msn_flight_demand *f = &c->flight;
    const int k = r->comp;
    out->d = NAN; /* not known unless given below */
    switch (r->what) {
    case BGE_CB_THETA_D: out->v = c->in[k].theta_d; break;
    case BGE_CB_RATE_D: out->v = c->in[k].rate_d; break;
    case BGE_CB_G: out->v = c->in[k].g; break;
    case BGE_CB_X_D: out->v = f->x_d[k]; out->d = f->v_d[k]; break;
    case BGE_CB_V_D: out->v = f->v_d[k]; out->d = f->a_d[k]; break;
    case BGE_CB_A_D: out->v = f->a_d[k]; break;
    case BGE_CB_ETA_D: out->v = f->eta_d[k]; out->d = f->eta_d_dot[k]; break;
    case BGE_CB_ETA_D_DOT: out->v = f->eta_d_dot[k]; out->d = f->eta_d_ddot[k]; break;
    case BGE_CB_ETA_D_DDOT: out->v = f->eta_d_ddot[k]; break;
    case BGE_CB_DIST: out->v = c->d[k]; out->d = 0.0; break;
    default: return -1;
    }
    if (isfinite(out->v)) return 0;
    if (!e->starting) return 1; /* recoverable: IDA tries a smaller step */
    /* before the mission starts (sim_mission_start, at the first run) its guidance and
     * pointing have no memory yet; the solver's first consistent values are computed again
     * at the restart that precedes the first step, so a placeholder does no harm here */
    out->v = 0.0;
    return 0;
}

static int bge_external(void *user, double t, const double *y, double *ydot)
{
    bge_engine *e = user;
    const sim_controls *c = bge_controls_at(e, t, y);
    for (int k = 0; k < e->nxc; k++) {
        ydot[k] = c->xc_dot[k];
        if (!isfinite(ydot[k])) {
            if (!e->starting) return 1;
            ydot[k] = 0.0; /* as in bge_callback, before the mission starts */
        }
    }
    return 0;
}

/* The controls' root functions (the mission's radar), then the Cardan limit of the free
 * aircraft (PLANT_THETA_MAX - |theta|, falling), at IDA's trial point. */
static int bge_roots(void *user, double t, const double *outputs, int n, double *g)
{
    (void)outputs;
    (void)n;
    bge_engine *e = user;
    const double *y = NULL;
    bg_model_current_unknowns(e->m, &y, NULL);
    if (!y) return -1;
    if (e->nroots > SIM_NROOTS) sim_controls_roots(e->sim, bge_controls_at(e, t, y), g);
    if (e->theta_root >= 0) g[e->theta_root] = PLANT_THETA_MAX - fabs(y[e->i_eta + 1]);
    return 0;
}

/* The Cardan limit, as the Simbody engine's plant refuses a state beyond it (plant.cpp,
 * load_state): W(eta) has 1/cos(theta), singular at +-90 deg (docs/model.md). The message has
 * the plant's words, so that both engines' failures read alike. */
static int bge_theta_limit(bge_engine *e, double theta, double t)
{
    snprintf(e->sim->message, sizeof e->sim->message,
             "bond-graph engine, the Cardan limit reached at t = %.9g s: aircraft elevation "
             "theta = %.3f deg beyond +-89 deg: Cardan angles are singular at +-90 deg "
             "(docs/model.md section 7)",
             t, theta * 180.0 / SCN_PI);
    return SCN_ERR_PLANT;
}

static const struct { const char *name; int what, comp; } bge_inputs[BGE_NCB] = {
    {"az_theta_d", BGE_CB_THETA_D, 0}, {"az_rate_d", BGE_CB_RATE_D, 0}, {"az_g", BGE_CB_G, 0},
    {"el_theta_d", BGE_CB_THETA_D, 1}, {"el_rate_d", BGE_CB_RATE_D, 1}, {"el_g", BGE_CB_G, 1},
    {"x_d_x", BGE_CB_X_D, 0}, {"x_d_y", BGE_CB_X_D, 1}, {"x_d_z", BGE_CB_X_D, 2},
    {"v_d_x", BGE_CB_V_D, 0}, {"v_d_y", BGE_CB_V_D, 1}, {"v_d_z", BGE_CB_V_D, 2},
    {"a_d_x", BGE_CB_A_D, 0}, {"a_d_y", BGE_CB_A_D, 1}, {"a_d_z", BGE_CB_A_D, 2},
    {"eta_d_phi", BGE_CB_ETA_D, 0}, {"eta_d_theta", BGE_CB_ETA_D, 1}, {"eta_d_psi", BGE_CB_ETA_D, 2},
    {"eta_d_dot_phi", BGE_CB_ETA_D_DOT, 0}, {"eta_d_dot_theta", BGE_CB_ETA_D_DOT, 1},
    {"eta_d_dot_psi", BGE_CB_ETA_D_DOT, 2}, {"eta_d_ddot_phi", BGE_CB_ETA_D_DDOT, 0},
    {"eta_d_ddot_theta", BGE_CB_ETA_D_DDOT, 1}, {"eta_d_ddot_psi", BGE_CB_ETA_D_DDOT, 2},
    {"dist_x", BGE_CB_DIST, 0}, {"dist_y", BGE_CB_DIST, 1}, {"dist_z", BGE_CB_DIST, 2},
};

/* ---- building ------------------------------------------------------------------------ */

static int state_index(bge_engine *e, const char *element, int comp, scn_error *err)
{
    int k = bg_model_state_index(e->m, element, comp);
    if (k < 0)
        scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, element,
                      "the scanner graph has no state %s[%d] (the engine's interface changed?)",
                      element, comp);
    return k;
}

static int output_column(bge_engine *e, const char *name, scn_error *err)
{
    int n = bg_model_output_count(e->m);
    for (int k = 0; k < n; k++)
        if (!strcmp(bg_model_output_name(e->m, k), name)) return k;
    scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, name, "the scanner graph has no output column %s", name);
    return -1;
}

/* Where the engine reads the graph: state indices and output columns. */
static int bge_locate(bge_engine *e, scn_error *err)
{
    const int fixed = e->sim->scene.aircraft.fixed;
    e->i_eta = state_index(e, "eta", 0, err);
    e->i_pos = state_index(e, "pos", 0, err);
    e->i_alpha = state_index(e, "alpha", 0, err);
    e->i_epsilon = state_index(e, "epsilon", 0, err);
    e->i_IGz = state_index(e, "I_G", 0, err);
    e->i_IAy = state_index(e, "I_A", 0, err);
    e->i_IB = fixed ? 0 : state_index(e, "I_B", 0, err);
    e->i_I9 = fixed ? 0 : state_index(e, "I_9", 0, err);
    if (e->i_eta < 0 || e->i_pos < 0 || e->i_alpha < 0 || e->i_epsilon < 0 || e->i_IGz < 0 ||
        e->i_IAy < 0 || e->i_IB < 0 || e->i_I9 < 0)
        return SCN_ERR_INPUT;
    static const char *const cols[BGE_NCOL] = {
        "alpha_tach", "epsilon_tach", "i_az", "i_el", "u_az", "u_el", "v_m_az", "v_m_el",
        "tau_az", "tau_el", "alpha_rate_d", "epsilon_rate_d", "az_rate_lim", "el_rate_lim",
        "az_u_mp", "el_u_mp", "az_u_vm", "el_u_vm", "az_u_i", "el_u_i", "omega_m_az",
        "omega_m_el", "E_stored", "P_dissipated"};
    for (int k = 0; k < BGE_NCOL; k++)
        if ((e->col[k] = output_column(e, cols[k], err)) < 0) return SCN_ERR_INPUT;
    for (int a = 0; a < 2; a++) {
        char nm[32];
        snprintf(nm, sizeof nm, "%s_C_1", a ? "el" : "az");
        if ((e->i_twist[a] = state_index(e, nm, 0, err)) < 0) return SCN_ERR_INPUT;
    }
    return SCN_OK;
}

static void bge_free_solver(bge_engine *e)
{
    bg_sim_destroy(e->s);
    e->s = NULL;
}

static void bge_destroy(void *self)
{
    bge_engine *e = self;
    if (!e) return;
    bge_free_solver(e);
    bg_model_destroy(e->m);
    plant_destroy(e->pl);
    free(e->c_y);
    free(e->ybuf);
    free(e->outbuf);
    free(e);
}

/* A solver at t = 0 from the scene's initial state (servos at rest holding the static loads). */
static int bge_start(bge_engine *e, scn_error *err)
{
    scn_sim *sim = e->sim;
    const scene_solver *so = &sim->scene.solver;
    char msg[1024];
    bge_free_solver(e);
    e->c_valid = 0;
    e->starting = 1;
    bg_sim_options opt = {.t_end = 0, .dt_out = 1.0 / sim->scene.output.rate, .rtol = so->rtol,
                          .atol = so->atol, .max_step = so->max_step,
                          /* solver.jacobian: difference is IDA's own, formed at each request */
                          .jacobian = so->jacobian == SCENE_JACOBIAN_DIFFERENCE ? BG_JAC_DENSE_DQ
                                                                               : BG_JAC_KEPT};
    e->s = bg_sim_create(e->m, &opt, msg, sizeof msg);
    if (!e->s) return scn_error_set(err, SCN_ERR_SOLVER, e->model_path, 0, NULL, "%s", msg);
    bg_sim_stop_at_events(e->s, 1);
    /* the samples, the mode decisions and switches read these columns only: at each output
     * sample the graph's other equations are not evaluated (the energy takes them all) */
    int cols[BGE_NCOL], nc = 0;
    for (int k = 0; k < BGE_NCOL; k++)
        if (k != BGE_COL_E_STORED && k != BGE_COL_P_DISS) cols[nc++] = e->col[k];
    if (bg_sim_select_outputs(e->s, cols, nc))
        return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    int rc = bge_rest_servos(e, err);
    if (rc) return rc;
    e->starting = !!e->sim->mission; /* the restart before the first step is the real start */
    if (bg_sim_reset(e->s, msg, sizeof msg))
        return scn_error_set(err, SCN_ERR_SOLVER, e->model_path, 0, NULL, "%s", msg);
    int dir[SIM_MAX_ROOTS + 1];
    sim_controls_root_directions(e->sim, dir);
    const int nbg = e->nroots - SIM_NROOTS + (e->theta_root >= 0);
    if (e->theta_root >= 0) dir[e->theta_root] = -1; /* |theta| growing past the limit */
    /* bge_roots reads the unknowns only: the solver need not evaluate every output column
     * at each step for it (a third of a run's time) */
    if (nbg > 0 && (bg_sim_roots_read_unknowns(e->s, 1) ||
                    bg_sim_set_roots(e->s, nbg, dir, bge_roots, e, msg, sizeof msg)))
        return scn_error_set(err, SCN_ERR_SOLVER, e->model_path, 0, NULL, "%s", msg);
    for (int a = 0; a < 2; a++) e->graph_mode[a] = (int)lround(bg_sim_discrete(e->s, a ? "el_mode" : "az_mode"));
    memset(&e->seen, 0, sizeof e->seen);
    e->starting = 0;
    return SCN_OK;
}

static int bge_create(scn_sim *sim, void **self, scn_error *err)
{
    bge_engine *e = calloc(1, sizeof *e);
    if (!e) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    *self = e;
    e->sim = sim;
    const scn_scene *s = &sim->scene;
    snprintf(e->model_path, sizeof e->model_path, "%s/%s", SCANSIM_BG_MODEL_DIR,
             s->aircraft.fixed ? "scanner_fixed.yaml" : "scanner.yaml");
    int rc = bge_load(e, err);
    if (rc) return rc;
    for (int k = 0; k < BGE_NCB; k++) {
        e->cbs[k] = (bge_cbref){e, bge_inputs[k].what, bge_inputs[k].comp};
        if (bg_model_set_callback(e->m, bge_inputs[k].name, bge_callback, &e->cbs[k]))
            return scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, bge_inputs[k].name, "cannot register the callback");
    }
    /* the controls' states start where the shared controls say, from the initial state */
    double phys0[PLANT_NY] = {0}, xc0[SIM_MAX_CSTATES] = {0};
    bge_initial_physical(sim, phys0);
    e->nxc = sim_controls_nstates(sim);
    sim_controls_initial(sim, phys0, xc0);
    char msg[1024];
    if (bg_model_set_external_states(e->m, e->nxc, xc0, bge_external, e) ||
        bg_model_analyze(e->m, msg, sizeof msg))
        return scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, NULL, "%s", msg);
    e->n = bg_model_current_unknowns(e->m, NULL, NULL);
    e->n_model = e->n - e->nxc;
    e->nroots = SIM_NROOTS + sim_controls_nroots(sim);
    e->theta_root = s->aircraft.fixed ? -1 : e->nroots - SIM_NROOTS;
    e->nout = bg_model_output_count(e->m);
    e->c_y = calloc((size_t)e->n, sizeof *e->c_y);
    e->ybuf = calloc((size_t)e->n, sizeof *e->ybuf);
    e->outbuf = calloc((size_t)e->nout, sizeof *e->outbuf);
    if (!e->c_y || !e->ybuf || !e->outbuf) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    if ((rc = bge_locate(e, err))) return rc;
    return bge_start(e, err);
}

static int bge_reset(void *self, scn_error *err) { return bge_start(self, err); }

static int bge_restart(void *self, double t)
{
    bge_engine *e = self;
    char msg[512];
    (void)t;
    e->c_valid = 0;
    if (bg_sim_reset(e->s, msg, sizeof msg)) {
        snprintf(e->sim->message, sizeof e->sim->message, "%.500s", msg);
        return SCN_ERR_SOLVER;
    }
    return SCN_OK;
}

static int bge_step(void *self, double t_stop, double *t_reached, int roots[SIM_MAX_ROOTS])
{
    bge_engine *e = self;
    scn_sim *sim = e->sim;
    char msg[512];
    for (int a = 0; a < 2; a++)
        if (sim->disc.mode[a] == SRV_MODE_EXTERNAL) { /* a user controller: not in the graph */
            snprintf(sim->message, sizeof sim->message,
                     "the bond-graph engine has no user-controller mode (%s axis): run user "
                     "controllers on engine: simbody", a ? "elevation" : "azimuth");
            return SCN_ERR_STATE;
        }
    /* the next output sample or t_stop, whichever comes first: IDA interpolates there */
    double t_to = t_stop;
    if (sim->next_output > sim->t * (1 + 1e-15) && sim->next_output < t_to) t_to = sim->next_output;
    bg_sim_set_stop_time(e->s, t_stop);
    int rc = bg_sim_advance(e->s, t_to, msg, sizeof msg);
    if (rc < 0) {
        snprintf(sim->message, sizeof sim->message, "bond-graph engine: %.450s", msg);
        return rc == BG_ERR_CALLBACK ? SCN_ERR_CALLBACK : SCN_ERR_SOLVER;
    }
    *t_reached = bg_sim_time(e->s);
    e->c_valid = 0;
    if (rc == BG_ROOT) {
        int found[SIM_MAX_ROOTS + 1] = {0};
        bg_sim_roots_found(e->s, found);
        if (e->theta_root >= 0 && found[e->theta_root]) {
            bg_sim_state(e->s, e->ybuf, NULL);
            return bge_theta_limit(e, e->ybuf[e->i_eta + 1], *t_reached);
        }
        for (int k = SIM_NROOTS; k < e->nroots; k++) roots[k] = found[k - SIM_NROOTS];
    }
    int any = rc == BG_ROOT;
    for (int a = 0; a < 2; a++) { /* the graph's own mode switches, as the mode roots */
        int gm = (int)lround(bg_sim_discrete(e->s, a ? "el_mode" : "az_mode"));
        if (gm != e->graph_mode[a]) {
            roots[SIM_ROOT_MODE_AZ + a] = gm == SRV_MODE_VELOCITY ? 1 : -1;
            e->graph_mode[a] = gm;
            any = 1;
        }
    }
    return any ? SIM_STEP_ROOT : SIM_STEP_OK;
}

static void bge_physical_now(void *self, double *phys, double *xc)
{
    bge_engine *e = self;
    bg_sim_state(e->s, e->ybuf, NULL);
    bge_physical(e, e->ybuf, phys);
    memcpy(xc, e->ybuf + e->n_model, (size_t)e->nxc * sizeof *xc);
}

/* The output columns (every one with all, else those of bge_locate but the energy's) and the
 * controls at the present time. Called between steps only (samples, the mode logic, energy),
 * where the simulation may have changed the discrete state at the same (t, y) since the
 * controls were cached (the mission started at t = 0, a demand set, an event): the cache is
 * dropped, or the first sample of a mission scene showed the controls from before its start
 * (alpha_rate_d NaN, u_az at -10 V) and the modes were chosen from stale demands. */
static int bge_now(bge_engine *e, const sim_controls **c, double *phys, int all)
{
    e->c_valid = 0;
    if ((all ? bg_sim_outputs : bg_sim_outputs_selected)(e->s, e->outbuf)) return SCN_ERR_SOLVER;
    bg_sim_state(e->s, e->ybuf, NULL);
    *c = bge_controls_at(e, bg_sim_time(e->s), e->ybuf);
    bge_physical(e, e->ybuf, phys);
    return SCN_OK;
}

static int bge_sample(void *self, double t, scn_sensors *o)
{
    bge_engine *e = self;
    const double tn = bg_sim_time(e->s);
    if (fabs(t - tn) > 1e-9 * fmax(1.0, fabs(t))) {
        snprintf(e->sim->message, sizeof e->sim->message,
                 "bond-graph engine: a sample at t = %.9g s away from the present %.9g s", t, tn);
        return SCN_ERR_SOLVER;
    }
    const sim_controls *c;
    double phys[PLANT_NY];
    if (bge_now(e, &c, phys, 0)) return SCN_ERR_SOLVER;
    sim_controls_sensors(e->sim, t, phys, c, o);
    const double *v = e->outbuf;
    o->alpha_tach = v[e->col[BGE_COL_ALPHA_TACH]];
    o->epsilon_tach = v[e->col[BGE_COL_EPSILON_TACH]];
    o->i_az = v[e->col[BGE_COL_I_AZ]];
    o->i_el = v[e->col[BGE_COL_I_EL]];
    o->u_az = v[e->col[BGE_COL_U_AZ]];
    o->u_el = v[e->col[BGE_COL_U_EL]];
    o->v_m_az = v[e->col[BGE_COL_VM_AZ]];
    o->v_m_el = v[e->col[BGE_COL_VM_EL]];
    o->tau_az = v[e->col[BGE_COL_TAU_AZ]];
    o->tau_el = v[e->col[BGE_COL_TAU_EL]];
    return SCN_OK;
}

static int bge_rewind(void *self, double t)
{
    bge_engine *e = self; /* steps end at the output samples: the present is the only choice */
    return fabs(t - bg_sim_time(e->s)) <= 1e-9 * fmax(1.0, fabs(t)) ? SCN_OK : SCN_ERR_SOLVER;
}

static int bge_energy(void *self, scn_energy *out)
{
    bge_engine *e = self;
    const sim_controls *c;
    double phys[PLANT_NY];
    memset(out, 0, sizeof *out);
    if (bge_now(e, &c, phys, 1)) return SCN_ERR_SOLVER;
    out->servo_stored = bge_servo_stored(e);
    out->kinetic = e->outbuf[e->col[BGE_COL_E_STORED]] - out->servo_stored;
    out->potential = bge_potential(e, phys);
    out->initial_total = e->sim->energy0;
    /* the graph carries no integrals of the flows: not known, not 0 (scn_energy) */
    out->electrical_in = out->control_work = out->drag_work = NAN;
    out->disturbance_work = out->dissipated = out->servo_work = NAN;
    return SCN_OK;
}

static void bge_harvest(void *self, scn_stats *acc)
{
    bge_engine *e = self;
    bg_sim_counts c, *o = &e->seen;
    if (bg_sim_counters(e->s, &c)) return;
    acc->steps += c.steps - o->steps;
    acc->rhs_evals += c.residuals - o->residuals;
    acc->jac_evals += c.jacobians - o->jacobians;
    acc->lin_setups += c.lin_setups - o->lin_setups;
    acc->err_test_fails += c.err_test_fails - o->err_test_fails;
    acc->nonlin_conv_fails += c.conv_fails - o->conv_fails;
    *o = c;
}

static srv_mode bge_wanted_mode(void *self, int a)
{
    bge_engine *e = self;
    const srv_mode m = e->sim->disc.mode[a];
    const sim_controls *c;
    double phys[PLANT_NY];
    if (m == SRV_MODE_EXTERNAL || bge_now(e, &c, phys, 0)) return m;
    const srv_params *p = a ? &e->sim->scene.servo.elevation : &e->sim->scene.servo.azimuth;
    const double rd = fabs(e->outbuf[e->col[a ? BGE_COL_EL_RATE_D : BGE_COL_AZ_RATE_D]]);
    const double lim = e->outbuf[e->col[a ? BGE_COL_EL_LIM : BGE_COL_AZ_LIM]];
    if (m == SRV_MODE_POSITION && rd - lim - p->hyst > 0) return SRV_MODE_VELOCITY;
    if (m == SRV_MODE_VELOCITY && rd - lim + p->hyst < 0) return SRV_MODE_POSITION;
    return m;
}

static int bge_switch_mode(void *self, int a, srv_mode want)
{
    bge_engine *e = self;
    scn_sim *sim = e->sim;
    if (want == SRV_MODE_EXTERNAL) return 0; /* not in the graph (see the file comment) */
    if (e->graph_mode[a] != (int)want) { /* the graph's own event did not do it: do it here */
        const sim_controls *c;
        double phys[PLANT_NY];
        if (bge_now(e, &c, phys, 0)) return 0;
        const double *v = e->outbuf;
        const double u = v[e->col[a ? BGE_COL_U_EL : BGE_COL_U_AZ]];
        const char *ax = a ? "el" : "az";
        char nm[32];
        double xb;
        if (want == SRV_MODE_VELOCITY) {
            xb = u - v[e->col[a ? BGE_COL_EL_U_VM : BGE_COL_AZ_U_VM]];
        } else {
            xb = u - (v[e->col[a ? BGE_COL_EL_U_MP : BGE_COL_AZ_U_MP]] - v[e->col[a ? BGE_COL_EL_U_I : BGE_COL_AZ_U_I]]);
            snprintf(nm, sizeof nm, "%s_u_i", ax);
            bg_sim_set_state(e->s, nm, 0, 0.0);
        }
        snprintf(nm, sizeof nm, "%s_mode", ax);
        bg_sim_set_discrete(e->s, nm, (double)want);
        snprintf(nm, sizeof nm, "%s_xb", ax);
        bg_sim_set_discrete(e->s, nm, xb);
        snprintf(nm, sizeof nm, "%s_t_sw", ax);
        bg_sim_set_discrete(e->s, nm, bg_sim_time(e->s));
        e->graph_mode[a] = (int)want;
        e->c_valid = 0;
    }
    if (sim->disc.mode[a] == want) return 0;
    sim->disc.mode[a] = want;
    return 1;
}

static void bge_set_external(void *self, int a, int on)
{
    (void)self;
    (void)a;
    (void)on; /* user controllers are refused at the next step (bge_step, file comment) */
}

static int bge_state_size(void *self) { return ((bge_engine *)self)->n; }

static void bge_get_state(void *self, double *y)
{
    bge_engine *e = self;
    bg_sim_state(e->s, y, NULL);
}

static int bge_set_state(void *self, const double *y)
{
    bge_engine *e = self;
    if (fabs(y[e->i_eta + 1]) > PLANT_THETA_MAX) { /* as the Simbody engine's set_state */
        snprintf(e->sim->message, sizeof e->sim->message,
                 "theta = %.6g deg is beyond the Cardan limit of 89 deg", y[e->i_eta + 1] * 180.0 / SCN_PI);
        return SCN_ERR_PLANT;
    }
    e->c_valid = 0;
    return bg_sim_set_unknowns(e->s, y, e->n) ? SCN_ERR_ARGUMENT : SCN_OK;
}

const sim_engine_ops sim_engine_bondgraph = {
    .name = "bondgraph",
    .integrator = "IDA BDF, dense (bond graph)",
    .create = bge_create,
    .destroy = bge_destroy,
    .reset = bge_reset,
    .restart = bge_restart,
    .step = bge_step,
    .sample = bge_sample,
    .rewind = bge_rewind,
    .energy = bge_energy,
    .harvest = bge_harvest,
    .wanted_mode = bge_wanted_mode,
    .switch_mode = bge_switch_mode,
    .set_external = bge_set_external,
    .physical = bge_physical_now,
    .state_size = bge_state_size,
    .get_state = bge_get_state,
    .set_state = bge_set_state,
};
