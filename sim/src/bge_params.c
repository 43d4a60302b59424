/* The bond-graph engine's parameters and initial state (see bge_internal.h): the scene's
 * values by the graph's parameter names (docs/bondgraph-scanner.md lists them), so that
 * nothing is entered twice. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bge_internal.h"
#include "error_internal.h"

enum { BGE_MAX_PARAMS = 160 };

typedef struct bge_plist {
    const char *names[BGE_MAX_PARAMS];
    double values[BGE_MAX_PARAMS];
    char store[BGE_MAX_PARAMS][24]; /* names made from a prefix */
    int n;
} bge_plist;

static void put(bge_plist *l, const char *name, double v)
{
    if (l->n >= BGE_MAX_PARAMS) return; /* bge_load checks the count */
    l->names[l->n] = name;
    l->values[l->n++] = v;
}

static void put_axis(bge_plist *l, const char *prefix, const char *name, double v)
{
    if (l->n >= BGE_MAX_PARAMS) return;
    snprintf(l->store[l->n], sizeof l->store[l->n], "%s_%s", prefix, name);
    put(l, l->store[l->n], v);
}

static void servo_params(bge_plist *l, const char *px, const srv_params *p)
{
#define AX(f) put_axis(l, px, #f, p->f)
    AX(K_t); AX(R_dc); AX(L_a); AX(R_cs); AX(G_cs); AX(K_ea); AX(T_ea); AX(A_p); AX(V_bus);
    AX(aw_ea); AX(J_m); AX(R_vm); AX(k_s); AX(c_s); AX(N_2); AX(K_p); AX(K_v); AX(K_i);
    AX(u_i_max); AX(T_aw); AX(u_max); AX(travel); AX(rate_max); AX(rate_ramp); AX(slew_max);
    AX(e_int); AX(K_gp); AX(K_vv); AX(K_fv); AX(K_gv); AX(T_bump); AX(hyst);
#undef AX
}

void bge_initial_physical(const scn_sim *sim, double *phys)
{
    const scn_scene *s = &sim->scene;
    const scene_aircraft_initial *ic = &s->aircraft.initial;
    memset(phys, 0, PLANT_NY * sizeof *phys);
    for (int k = 0; k < 3; k++) {
        phys[PLANT_Y_X + k] = ic->position[k];
        phys[PLANT_Y_VX + k] = s->aircraft.fixed ? 0.0 : ic->velocity[k];
        phys[PLANT_Y_P + k] = s->aircraft.fixed ? 0.0 : ic->pqr[k];
    }
    phys[PLANT_Y_PSI] = ic->psi;
    phys[PLANT_Y_THETA] = ic->theta;
    phys[PLANT_Y_PHI] = ic->phi;
    phys[PLANT_Y_ALPHA] = s->scanner.alpha;
    phys[PLANT_Y_EPSILON] = s->scanner.epsilon;
    phys[PLANT_Y_ALPHA_DOT] = s->scanner.alpha_dot;
    phys[PLANT_Y_EPSILON_DOT] = s->scanner.epsilon_dot;
}

/* The graph's bodies have diagonal scanner inertias in their own frames (scanner.yaml). */
static int check_diagonal(const bge_engine *e, const plant_body *b, const char *key, scn_error *err)
{
    if (b->Ixy == 0 && b->Ixz == 0 && b->Iyz == 0) return SCN_OK;
    return scn_error_set(err, SCN_ERR_PARAMETER, e->sim->scene.file, 0, key,
                         "the bond-graph engine takes diagonal inertia tensors for the gimbal and "
                         "the antenna (Ixy, Ixz, Iyz = 0)");
}

int bge_load(bge_engine *e, scn_error *err)
{
    const scn_sim *sim = e->sim;
    const scn_scene *s = &sim->scene;
    const plant_params pp = scene_plant_params(s);
    const plant_body *B = &pp.aircraft, *G = &pp.gimbal, *A = &pp.antenna;
    int rc = check_diagonal(e, G, "gimbal", err);
    if (!rc) rc = check_diagonal(e, A, "antenna", err);
    if (!rc && (B->Ixy != 0 || B->Iyz != 0))
        rc = scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, "aircraft",
                           "the bond-graph engine takes an aircraft tensor with Ixy = Iyz = 0");
    if (rc) return rc;
    bge_plist *lp = calloc(1, sizeof *lp);
    if (!lp) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    put(lp, "m_B", B->mass); put(lp, "Ixx", B->Ixx); put(lp, "Iyy", B->Iyy); put(lp, "Izz", B->Izz);
    put(lp, "Jxz", -B->Ixz); put(lp, "c_d", s->aircraft.drag);
    put(lp, "m_G", G->mass); put(lp, "cGx", G->cg[0]); put(lp, "cGy", G->cg[1]); put(lp, "cGz", G->cg[2]);
    put(lp, "JGxx", G->Ixx); put(lp, "JGyy", G->Iyy); put(lp, "JGzz", G->Izz);
    put(lp, "m_A", A->mass); put(lp, "cAx", A->cg[0]); put(lp, "cAy", A->cg[1]); put(lp, "cAz", A->cg[2]);
    put(lp, "JAxx", A->Ixx); put(lp, "JAyy", A->Iyy); put(lp, "JAzz", A->Izz);
    put(lp, "rSx", pp.r_S[0]); put(lp, "rSy", pp.r_S[1]); put(lp, "rSz", pp.r_S[2]);
    put(lp, "g", pp.g);
    const scene_aircraft_control *ac = &s->aircraft.control;
    put(lp, "attitude_wn", ac->attitude_wn); put(lp, "attitude_zeta", ac->attitude_zeta);
    put(lp, "translation_wn", ac->translation_wn); put(lp, "translation_zeta", ac->translation_zeta);
    put(lp, "n_max", ac->n_max);
    double phys[PLANT_NY];
    bge_initial_physical(sim, phys);
    put(lp, "x0", phys[PLANT_Y_X]); put(lp, "y0", phys[PLANT_Y_Y]); put(lp, "z0", phys[PLANT_Y_Z]);
    put(lp, "vx0", phys[PLANT_Y_VX]); put(lp, "vy0", phys[PLANT_Y_VY]); put(lp, "vz0", phys[PLANT_Y_VZ]);
    put(lp, "phi0", phys[PLANT_Y_PHI]); put(lp, "theta0", phys[PLANT_Y_THETA]); put(lp, "psi0", phys[PLANT_Y_PSI]);
    put(lp, "p0", phys[PLANT_Y_P]); put(lp, "q0", phys[PLANT_Y_Q]); put(lp, "r0", phys[PLANT_Y_R]);
    put(lp, "alpha0", phys[PLANT_Y_ALPHA]); put(lp, "epsilon0", phys[PLANT_Y_EPSILON]);
    servo_params(lp, "az", &s->servo.azimuth);
    servo_params(lp, "el", &s->servo.elevation);
    char msg[1024];
    if (lp->n >= BGE_MAX_PARAMS) {
        free(lp);
        return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "bond-graph engine: too many parameters");
    }
    e->m = bg_model_load_with(e->model_path, lp->names, lp->values, lp->n, msg, sizeof msg);
    free(lp);
    if (!e->m) return scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, NULL, "%s", msg);
    /* omega_B = J_B^-1 h with J_B = [[Ixx, 0, -Jxz], [0, Iyy, 0], [-Jxz, 0, Izz]] */
    const double Jxz = -B->Ixz, det = B->Ixx * B->Izz - Jxz * Jxz;
    const double inv[9] = {B->Izz / det, 0, Jxz / det, 0, 1.0 / B->Iyy, 0, Jxz / det, 0, B->Ixx / det};
    memcpy(e->JB_inv, inv, sizeof inv);
    e->m_B = B->mass;
    e->JGzz = G->Izz;
    e->JAyy = A->Iyy;
    char pmsg[512];
    e->pl = plant_create(&pp, pmsg, sizeof pmsg);
    if (!e->pl) return scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, NULL, "%s", pmsg);
    return SCN_OK;
}

int bge_rest_servos(bge_engine *e, scn_error *err)
{
    const scn_scene *s = &e->sim->scene;
    double y[PLANT_NY], tau[2] = {0, 0};
    char msg[512];
    plant_initial ic = scene_plant_initial(s);
    if (plant_set_initial(e->pl, &ic, y, msg, sizeof msg))
        return scn_error_set(err, SCN_ERR_PARAMETER, s->file, 0, "aircraft.initial", "%s", msg);
    if (plant_static_joint_torques(e->pl, y, tau) != 0)
        return scn_error_set(err, SCN_ERR_PLANT, s->file, 0, NULL, "%s", plant_last_error(e->pl));
    /* the joint rates the scene starts with: the graph's joint-axis momenta start from the
     * aircraft's rates alone (scanner.yaml), so add alpha' and epsilon' to them */
    {
        const double al = y[PLANT_Y_ALPHA];
        const double wGy = -sin(al) * y[PLANT_Y_P] + cos(al) * y[PLANT_Y_Q];
        if (bg_sim_set_state(e->s, "I_G", 0, e->JGzz * (y[PLANT_Y_R] + y[PLANT_Y_ALPHA_DOT])) ||
            bg_sim_set_state(e->s, "I_A", 0, e->JAyy * (wGy + y[PLANT_Y_EPSILON_DOT])))
            return scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, "I_G",
                                 "cannot set the joints' initial rates in the graph");
    }
    const srv_params *p[2] = {&s->servo.azimuth, &s->servo.elevation};
    const double th[2] = {y[PLANT_Y_ALPHA], y[PLANT_Y_EPSILON]};
    /* a trimmed start needs the servos' inputs at t = 0: the shared controls there, as the
     * Simbody engine evaluates them */
    sim_controls c0;
    if (s->servo.start == SCENE_SERVO_START_TRIMMED) {
        double xc0[SIM_MAX_CSTATES] = {0};
        sim_controls_initial(e->sim, y, xc0);
        sim_controls_eval(e->sim, 0.0, y, xc0, &c0);
    }
    for (int a = 0; a < 2; a++) {
        double x[SRV_NSTATE];
        if (s->servo.start == SCENE_SERVO_START_TRIMMED) {
            int rc = sim_controls_trim_axis(e->sim, a, tau[a], &c0.in[a], x, err);
            if (rc) return rc;
        } else
            srv_axis_rest_state(p[a], th[a], tau[a], x);
        const char *ax = a ? "el" : "az";
        char nm[32];
        int rc = 0;
        snprintf(nm, sizeof nm, "%s_x_ea", ax);
        rc |= bg_sim_set_state(e->s, nm, 0, x[SRV_X_EA]);
        snprintf(nm, sizeof nm, "%s_L_a", ax);
        rc |= bg_sim_set_state(e->s, nm, 0, p[a]->L_a * x[SRV_I]);
        snprintf(nm, sizeof nm, "%s_J_m", ax);
        rc |= bg_sim_set_state(e->s, nm, 0, p[a]->J_m * x[SRV_OMEGA_M]);
        snprintf(nm, sizeof nm, "%s_C_1", ax);
        rc |= bg_sim_set_state(e->s, nm, 0, x[SRV_DELTA]);
        snprintf(nm, sizeof nm, "%s_u_i", ax);
        rc |= bg_sim_set_state(e->s, nm, 0, x[SRV_U_I]);
        if (rc)
            return scn_error_set(err, SCN_ERR_INPUT, e->model_path, 0, nm,
                                 "cannot set the servo's rest state in the graph");
    }
    return SCN_OK;
}

double bge_servo_stored(const bge_engine *e)
{
    const scn_scene *s = &e->sim->scene;
    const srv_params *p[2] = {&s->servo.azimuth, &s->servo.elevation};
    const int ci[2] = {BGE_COL_I_AZ, BGE_COL_I_EL}, cw[2] = {BGE_COL_OMEGA_M_AZ, BGE_COL_OMEGA_M_EL};
    double E = 0;
    for (int a = 0; a < 2; a++) {
        const double i = e->outbuf[e->col[ci[a]]], w = e->outbuf[e->col[cw[a]]];
        const double q = e->ybuf[e->i_twist[a]];
        E += 0.5 * p[a]->L_a * i * i + 0.5 * p[a]->J_m * w * w + 0.5 * p[a]->k_s * q * q;
    }
    return E;
}

double bge_potential(const bge_engine *e, const double *phys)
{
    plant_outputs po;
    return plant_query(e->pl, e->sim->t, phys, &po) == 0 ? po.potential : NAN;
}
