/* The scanner's demand generators (msn_ prefix): per-axis fixed angles, steps and sinusoidal
 * scans, and the line of sight of a fixed inertial direction; the rotation and boresight
 * helpers they share. Pure functions, libm only. */
#ifndef SCANSIM_MISSION_MSN_DEMAND_H
#define SCANSIM_MISSION_MSN_DEMAND_H

#define MSN_MAX_STEPS 16

typedef enum msn_axis_demand_type {
    MSN_DEMAND_FIXED = 0, /* hold `angle` */
    MSN_DEMAND_STEPS = 1, /* `angle` until steps[0].t, then steps[0].angle, ... */
    MSN_DEMAND_SCAN = 2   /* center + amplitude sin(2 pi frequency t + phase) */
} msn_axis_demand_type;

typedef struct msn_step {
    double t;     /* s */
    double angle; /* rad */
} msn_step;

/* The demand of one servo axis (joint angle, rad). */
typedef struct msn_axis_demand {
    msn_axis_demand_type type;
    double angle;                 /* fixed angle, or the angle before the first step (rad) */
    int nsteps;
    msn_step steps[MSN_MAX_STEPS]; /* times increasing */
    double center, amplitude;     /* scan (rad) */
    double frequency, phase;      /* scan (Hz, rad) */
    double ramp;                  /* scan: the amplitude ramps in over this time from t = 0 as
                                     (1 - cos(pi t / ramp)) / 2, so the scan starts from rest (s);
                                     0 = full amplitude at once */
} msn_axis_demand;

/* The demand at t once `taken` steps have been taken: angle (rad) and joint rate (rad/s). */
void msn_axis_demand_at(const msn_axis_demand *d, int taken, double t, double *theta_d,
                        double *rate);

/* The time of the next step once `taken` steps have been taken (HUGE_VAL if none). */
double msn_axis_next_step(const msn_axis_demand *d, int taken);

/* R_NB = Rz(psi) Ry(theta) Rx(phi), row-major (body to N). */
void msn_cardan_matrix(double psi, double theta, double phi, double R[9]);

/* The boresight +X_A in N for attitude R_NB and joint angles alpha, epsilon:
 * R_NB Rz(alpha) Ry(epsilon) e_x. */
void msn_boresight(const double R_NB[9], double alpha, double epsilon, double b[3]);

/* Angle between two vectors (rad), accurate near 0 and pi. */
double msn_angle_between(const double a[3], const double b[3]);

/* Joint angles that point the boresight along the fixed direction dir (in N) from attitude
 * (psi, theta, phi), and their time derivatives under the body rates pqr (d_B' = -w x d_B). */
void msn_hold_demand(double psi, double theta, double phi, const double pqr[3],
                     const double dir[3], double th_d[2], double rate[2]);

#endif
