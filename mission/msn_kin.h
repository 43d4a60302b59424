/* The kinematic state the mission reads: the aircraft and the scanner as the sensors give them,
 * and a point target. No plant or servo type: the simulation fills these from its own state.
 * Frames (docs/model.md section 1): N north-east-down; B the aircraft, R_NB = Rz(psi) Ry(theta)
 * Rx(phi); S the scanner, B's orientation with its origin at r_S in B; G = S Rz(alpha);
 * A = G Ry(epsilon); the boresight is +X_A. SI units, radians. */
#ifndef SCANSIM_MISSION_MSN_KIN_H
#define SCANSIM_MISSION_MSN_KIN_H

typedef struct msn_kin {
    double pos[3];                 /* aircraft CG position in N (m) */
    double vel[3];                 /* aircraft CG velocity in N (m/s) */
    double psi, theta, phi;        /* Cardan angles heading, elevation, bank (rad) */
    double pqr[3];                 /* body rates omega_B = (p, q, r) in B (rad/s) */
    double alpha, epsilon;         /* gimbal azimuth about Z_S, antenna elevation about Y_G (rad) */
    double alpha_dot, epsilon_dot; /* their joint rates (rad/s) */
    double r_S[3];                 /* scanner origin in B (m); docs/model.md: (5.8, 0, 0.4) */
} msn_kin;

typedef struct msn_point {
    double pos[3]; /* position in N (m) */
    double vel[3]; /* velocity in N (m/s) */
    double acc[3]; /* acceleration in N (m/s^2) */
} msn_point;

/* The aircraft's flow angles from its velocity and attitude (no wind): sideslip beta =
 * asin(v_B,y / |v|) (> 0 with the air from the right), angle of attack atan2(v_B,z, v_B,x).
 * The guidance demands both zero; the simulation may record them to show that the velocity
 * follows the nose. Either output may be NULL; both are 0 at rest. k must not be NULL. */
void msn_kin_flow_angles(const msn_kin *k, double *sideslip, double *angle_of_attack);

#endif
