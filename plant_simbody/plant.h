/* The scanner plant: aircraft (free body), gimbal box (azimuth pin) and antenna (elevation
 * pin) in Simbody, behind a C interface (plant_ prefix). docs/model.md sections 1 to 3 and 7.
 *
 * The state is a flat array y of PLANT_NY doubles, y = [q..., u...], laid out by the
 * PLANT_Y_* indices below, with physical meaning and no Simbody convention in it:
 *   q: aircraft CG position in N (m), Cardan angles psi theta phi (rad), alpha, epsilon (rad)
 *   u: aircraft CG velocity in N (m/s), body rates p q r in B (rad/s), alpha', epsilon' (rad/s)
 * so a caller reads any of them from y directly, without a realize. plant_deriv() returns
 * ydot in the same layout. See docs/plant.md for frames, the mobilizers and the mapping.
 *
 * Status codes: 0 ok, > 0 recoverable (a CVODE right-hand side may retry a smaller step),
 * < 0 failure; the values are those of scn_status (ARGUMENT -1, PARAMETER -6, PLANT -9).
 * No C++ type or exception crosses this header. One plant object is not thread-safe;
 * separate objects are independent. The shim allocates nothing in plant_deriv() (Simbody's
 * forward-dynamics operator makes small allocations per call of its own: see docs/plant.md).
 */
#ifndef SCANSIM_PLANT_SIMBODY_PLANT_H
#define SCANSIM_PLANT_SIMBODY_PLANT_H

#include "scansim/units.h"
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes (same values as scn_status). */
#define PLANT_OK 0
#define PLANT_RECOVERABLE 1      /* non-finite value in y: retry with a smaller step */
#define PLANT_ERR_ARGUMENT (-1)  /* NULL pointer or bad argument */
#define PLANT_ERR_PARAMETER (-6) /* physically impossible parameter */
#define PLANT_ERR_PLANT (-9)     /* Simbody failure or Cardan singularity (|theta| > 89 deg) */

/* Indices into the state y (and its derivative ydot). */
enum plant_y_index {
    PLANT_Y_X = 0,            /* aircraft CG position in N, north (m) */
    PLANT_Y_Y = 1,            /* east (m) */
    PLANT_Y_Z = 2,            /* down (m) */
    PLANT_Y_PSI = 3,          /* heading psi (rad); R_NB = Rz(psi) Ry(theta) Rx(phi) */
    PLANT_Y_THETA = 4,        /* elevation theta (rad), |theta| <= 89 deg */
    PLANT_Y_PHI = 5,          /* bank phi (rad) */
    PLANT_Y_ALPHA = 6,        /* azimuth joint angle alpha about Z_S (rad) */
    PLANT_Y_EPSILON = 7,      /* elevation joint angle epsilon about Y_G (rad) */
    PLANT_Y_VX = 8,           /* aircraft CG velocity in N (m/s), x */
    PLANT_Y_VY = 9,           /* y */
    PLANT_Y_VZ = 10,          /* z */
    PLANT_Y_P = 11,           /* body rate p about X_B (rad/s) */
    PLANT_Y_Q = 12,           /* body rate q about Y_B (rad/s) */
    PLANT_Y_R = 13,           /* body rate r about Z_B (rad/s) */
    PLANT_Y_ALPHA_DOT = 14,   /* alpha' (rad/s) */
    PLANT_Y_EPSILON_DOT = 15, /* epsilon' (rad/s) */
    PLANT_NQ = 8,             /* number of q entries (the first PLANT_NQ of y) */
    PLANT_NY = 16             /* size of y */
};

/* Largest |theta| (rad) the plant accepts: 89 deg (docs/model.md section 7). */
#define PLANT_THETA_MAX (89.0 * SCN_PI / 180.0)

/* Mass properties of one body: mass (kg), CG in the body frame (m), central inertia in the
 * body frame (kg m^2), as tensor entries (the xz entry of the aircraft is -Jxz). */
typedef struct plant_body {
    double mass;
    double cg[3];
    double Ixx, Iyy, Izz, Ixy, Ixz, Iyz;
} plant_body;

/* Every parameter of docs/model.md sections 2 and 3. */
typedef struct plant_params {
    plant_body aircraft; /* B; its cg must be (0,0,0): B's origin is the aircraft CG */
    plant_body gimbal;   /* G, frame origin at the axes crossing (S origin) */
    plant_body antenna;  /* A, frame origin at the axes crossing (S origin) */
    double r_S[3];       /* scanner origin in B (m) */
    double c_d;          /* aerodynamic resistance [R_13] (N s/m), >= 0 */
    double g;            /* gravity along +Z_N (m/s^2), >= 0 (0 for space tests) */
    int fixed_aircraft;  /* nonzero: the aircraft is held fixed at the pose in y (servo tests) */
} plant_params;

/* The docs/model.md defaults (F-16 class aircraft, 0.7 m antenna). */
plant_params plant_params_default(void);

/* Check p: returns 0, or PLANT_ERR_PARAMETER with "field: message" in err (may be NULL)
 * naming the bad field (e.g. "antenna.mass: must be > 0", "gimbal.inertia: ..."). */
int plant_params_check(const plant_params *p, char *err, size_t errlen);

/* Inputs of one derivative evaluation. Zero-initialise for "no load". */
typedef struct plant_inputs {
    double tau_az;   /* azimuth servo torque on the gimbal about Z_S (N m); -tau_az on B */
    double tau_el;   /* elevation servo torque on the antenna about Y_G (N m); -tau_el on G */
    double F_c[3];   /* aircraft control force at the CG, in N (N) */
    double tau_c[3]; /* aircraft control torque, in B (N m) */
    double d[3];     /* disturbance force [SE_7] at the aircraft CG, in N (N) */
} plant_inputs;

/* Initial conditions in physical terms (for plant_set_initial). */
typedef struct plant_initial {
    double pos[3];                 /* aircraft CG position in N (m) */
    double psi, theta, phi;        /* Cardan angles (rad) */
    double vel[3];                 /* aircraft CG velocity in N (m/s) */
    double pqr[3];                 /* body rates in B (rad/s) */
    double alpha, epsilon;         /* joint angles (rad) */
    double alpha_dot, epsilon_dot; /* joint rates (rad/s) */
} plant_initial;

typedef struct plant plant;

/* Build the Simbody model. Returns NULL on failure (bad parameters, Simbody error) with a
 * message in err (may be NULL). One trial evaluation checks that this Simbody accepts the
 * default path (below); if it throws there, the plant is built on the reference path. */
plant *plant_create(const plant_params *p, char *err, size_t errlen);

/* The same plant on the original path, as a reference for tests: Simbody's force subsystem
 * (Force::UniformGravity and a Force::Custom with the loads), realize(Stage::Acceleration),
 * and with fixed_aircraft the Free mobilizer locked (8 dof). plant_create's default path
 * realizes no stage per plant_deriv: it applies gravity and the loads itself and takes udot
 * from Simbody's lazy kinematics and its inverse-dynamics and mass-matrix operators, and with
 * fixed_aircraft the aircraft is Simbody's Ground (2 dof); every function of this header
 * gives the same values on both, to rounding (tests/plant/plant_fast_path.c). Returns NULL
 * as plant_create does. */
plant *plant_create_reference(const plant_params *p, char *err, size_t errlen);

/* Free the plant; safe on NULL. */
void plant_destroy(plant *pl);

/* The parameters the plant was built with (never NULL for a valid pl). */
const plant_params *plant_get_params(const plant *pl);

/* The size of y: PLANT_NY. */
int plant_state_size(void);

/* Fill y[PLANT_NY] from ic. With fixed_aircraft the aircraft velocity and rates are set to
 * zero. Returns 0, or < 0 (|theta| > 89 deg, NULL argument) with the message in err. */
int plant_set_initial(const plant *pl, const plant_initial *ic, double *y, char *err,
                      size_t errlen);

/* ydot[PLANT_NY] = f(t, y, in). in may be NULL (no loads); t (s) is not used (the model is
 * autonomous: every time-varying load comes in through in). Returns 0, > 0 if y holds a
 * non-finite value, < 0 on failure (|theta| > 89 deg, Simbody error): the message is then in
 * plant_last_error(). With fixed_aircraft the aircraft entries of ydot are 0 and the aircraft
 * velocity entries of y are ignored (taken as 0). All exceptions caught. The shim allocates
 * nothing; Simbody 3.7's operator itself makes 7 small heap allocations (docs/plant.md). */
int plant_deriv(plant *pl, double t, const double *y, const plant_inputs *in, double *ydot);

/* Pose of one body frame in N: origin (m) and R_N<body>, row-major (R[3*i+j]). */
typedef struct plant_pose {
    double p[3];
    double R[9];
} plant_pose;

/* Everything plant_query() reports; angles from Simbody's body rotations, not copied from y. */
typedef struct plant_outputs {
    plant_pose aircraft; /* B: origin at the aircraft CG */
    plant_pose gimbal;   /* G: origin at the axes crossing */
    plant_pose antenna;  /* A: origin at the axes crossing, boresight +X_A */
    double alpha, epsilon, alpha_dot, epsilon_dot;       /* joints (rad, rad/s) */
    double psi, theta, phi, psi_dot, theta_dot, phi_dot; /* Cardan angles (rad) and rates */
    double pqr[3];                                       /* aircraft body rates in B (rad/s) */
    double v_cg[3];                                      /* aircraft CG velocity in N (m/s) */
    double sys_cg[3];                                    /* CG of the whole system in N (m) */
    double sys_v_cg[3];                                  /* velocity of the system CG in N (m/s) */
    double kinetic;   /* kinetic energy of the three bodies (J) */
    double potential; /* gravitational energy -sum m g z_cg, zero at z = 0 (J) */
    double H[3];      /* total angular momentum about the N origin, in N (kg m^2/s) */
    double P[3];      /* total linear momentum in N (kg m/s) */
} plant_outputs;

/* Fill out from y at time t (no loads needed). Returns 0 or < 0 with plant_last_error(). */
int plant_query(plant *pl, double t, const double *y, plant_outputs *out);

/* The servo torques (N m) that hold the joints at rest against gravity in the pose of y:
 * tau[0] on the gimbal about Z_S, tau[1] on the antenna about Y_G (minus the gravity moments
 * of the bodies outboard of each joint). Exact static loads when the aircraft is held fixed
 * or flies unaccelerated (its weight carried by F_c); in free fall no torque is needed.
 * Returns 0 or < 0 with plant_last_error(). */
int plant_static_joint_torques(plant *pl, const double *y, double tau[2]);

/* The loads of plant_inputs as the columns of plant_load_response(). */
enum plant_load_index {
    PLANT_LOAD_TAU_AZ = 0, /* tau_az (N m) */
    PLANT_LOAD_TAU_EL = 1, /* tau_el (N m) */
    PLANT_LOAD_F = 2,      /* F_c + d, x, y, z in N (N): 2, 3, 4 */
    PLANT_LOAD_TAU_C = 5,  /* tau_c, x, y, z in B (N m): 5, 6, 7 */
    PLANT_NLOAD = 8
};

/* The response of the accelerations to unit loads in the pose of y, for a Newton Jacobian:
 * dydot[k][i] = d ydot[i] / d load_k (PLANT_LOAD_* order), the mass matrix's inverse (Simbody's
 * M from calcM, factorised) applied to the generalised force of a unit load, in the flat
 * layout of ydot: only the velocity rows (PLANT_NQ and up) are nonzero; with fixed_aircraft
 * only the joint rows, and the aircraft loads' rows are 0. It depends on the positions only
 * (M(q)). Returns 0 or < 0 with plant_last_error(). */
int plant_load_response(plant *pl, const double *y, double dydot[PLANT_NLOAD][PLANT_NY]);

/* The message of the last failure of pl ("" if none; never NULL for a valid pl). */
const char *plant_last_error(const plant *pl);

#ifdef __cplusplus
}
#endif
#endif
