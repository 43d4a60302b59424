/* The bond-graph engine's private parts, shared by its files (engine_bondgraph.c: the seam's
 * operations, callbacks and external states; bge_params.c: the scene's parameters by the
 * graph's names, the initial servo rest state, the energy terms). Internal to sim/. */
#ifndef SCANSIM_SIM_BGE_INTERNAL_H
#define SCANSIM_SIM_BGE_INTERNAL_H

#include "bondgraph/bg.h"
#include "controls.h"

/* What a callback answers: the kind and the axis or component. */
enum {
    BGE_CB_THETA_D, BGE_CB_RATE_D, BGE_CB_G, BGE_CB_X_D, BGE_CB_V_D, BGE_CB_A_D, BGE_CB_ETA_D,
    BGE_CB_ETA_D_DOT, BGE_CB_ETA_D_DDOT, BGE_CB_DIST, BGE_NCB = 27
};

/* The output columns the engine reads (bge_locate's list, same order). */
enum {
    BGE_COL_ALPHA_TACH, BGE_COL_EPSILON_TACH, BGE_COL_I_AZ, BGE_COL_I_EL, BGE_COL_U_AZ,
    BGE_COL_U_EL, BGE_COL_VM_AZ, BGE_COL_VM_EL, BGE_COL_TAU_AZ, BGE_COL_TAU_EL,
    BGE_COL_AZ_RATE_D, BGE_COL_EL_RATE_D, BGE_COL_AZ_LIM, BGE_COL_EL_LIM, BGE_COL_AZ_U_MP,
    BGE_COL_EL_U_MP, BGE_COL_AZ_U_VM, BGE_COL_EL_U_VM, BGE_COL_AZ_U_I, BGE_COL_EL_U_I,
    BGE_COL_OMEGA_M_AZ, BGE_COL_OMEGA_M_EL, BGE_COL_E_STORED, BGE_COL_P_DISS, BGE_NCOL
};

struct bge_engine;
typedef struct bge_cbref {
    struct bge_engine *e;
    int what, comp;
} bge_cbref;

typedef struct bge_engine {
    scn_sim *sim;
    char model_path[600];
    bg_model *m;
    bg_sim *s;
    plant *pl;            /* Simbody's plant for the scene's static loads and the potential
                           * energy only (both engines start from the same rest state and
                           * count potential energy from the same zero); never integrated */
    int n, n_model, nxc;  /* unknowns: all, the graph's, the controls' (after the graph's) */
    int nroots;           /* SIM_NROOTS + the controls' */
    int theta_root;       /* index of the Cardan-limit root in the graph solver's root
                           * functions (after the controls'), -1 when the aircraft is held */
    int nout;             /* output columns */
    /* where the physical state sits in the unknowns */
    int i_eta, i_pos, i_alpha, i_epsilon, i_IGz, i_IAy, i_IB, i_I9, i_twist[2];
    int col[BGE_NCOL];
    double JB_inv[9], m_B, JGzz, JAyy;
    bge_cbref cbs[BGE_NCB];
    int starting;         /* the solver is being built before the mission has started */
    int graph_mode[2];    /* the graph's az_mode, el_mode after the last step */
    /* the shared controls at the last trial point (t, y) */
    int c_valid;
    double c_t, *c_y;
    sim_controls c;
    double *ybuf, *outbuf;
    bg_sim_counts seen; /* the solver's counters already harvested */
} bge_engine;

/* Load e->model_path with the scene's parameters by the graph's names; fills e->m and the
 * mass properties the engine needs. Returns 0 or < 0 with err naming the file. */
int bge_load(bge_engine *e, scn_error *err);

/* The scene's initial physical state phys[PLANT_NY] (plant.h layout). */
void bge_initial_physical(const scn_sim *sim, double *phys);

/* Put both servo axes of the fresh solver at rest holding the static loads (as the Simbody
 * engine starts them) and the joints at the scene's initial rates; the caller resets the
 * solver. Returns 0 or < 0 with err. */
int bge_rest_servos(bge_engine *e, scn_error *err);

/* Energy stored in both servo axes now (winding, rotor, gearbox spring) from the last
 * outputs (e->outbuf) and state (e->ybuf). */
double bge_servo_stored(const bge_engine *e);

/* Potential energy of the three bodies in gravity (J) at the physical state phys. */
double bge_potential(const bge_engine *e, const double *phys);

/* The plant's physical state from the unknowns y (of all e->n). */
void bge_physical(const bge_engine *e, const double *y, double *phys);

/* The shared controls at the trial point (t, y), evaluated once per point. */
const sim_controls *bge_controls_at(bge_engine *e, double t, const double *y);

#endif
