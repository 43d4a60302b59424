/* Helpers shared by the servo tests: cmocka includes, a fixed-step RK4 and the exact matrix
 * exponential of a 2x2 linear system (the independent reference of the element tests). */
#ifndef SCANSIM_TESTS_SERVO_TEST_UTIL_H
#define SCANSIM_TESTS_SERVO_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#define SRV_TEST_DEG (3.14159265358979323846 / 180.0)

/* z(t) = z_ss + expm(A t) (z0 - z_ss) for a 2x2 A (row-major), any eigenvalue type. */
static inline void srv_test_expm2_apply(const double A[4], double t, const double d0[2],
                                        double out[2])
{
    double m = 0.5 * (A[0] + A[3]);
    double det = A[0] * A[3] - A[1] * A[2];
    double disc = m * m - det;
    double c, s; /* expm(A t) = e^{m t} [c I + s (A - m I)] */
    if (disc > 0) {
        double q = sqrt(disc);
        c = cosh(q * t);
        s = sinh(q * t) / q;
    } else if (disc < 0) {
        double q = sqrt(-disc);
        c = cos(q * t);
        s = sin(q * t) / q;
    } else {
        c = 1.0;
        s = t;
    }
    double e = exp(m * t);
    double M00 = e * (c + s * (A[0] - m)), M01 = e * s * A[1];
    double M10 = e * s * A[2], M11 = e * (c + s * (A[3] - m));
    out[0] = M00 * d0[0] + M01 * d0[1];
    out[1] = M10 * d0[0] + M11 * d0[1];
}

/* One classical RK4 step of y' = f(y) (n <= 16). */
typedef void (*srv_test_rhs)(const double *y, double *yd, void *user);
static inline void srv_test_rk4(srv_test_rhs f, double *y, int n, double h, void *user)
{
    double k1[16], k2[16], k3[16], k4[16], tmp[16];
    f(y, k1, user);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + 0.5 * h * k1[i];
    f(tmp, k2, user);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + 0.5 * h * k2[i];
    f(tmp, k3, user);
    for (int i = 0; i < n; i++)
        tmp[i] = y[i] + h * k3[i];
    f(tmp, k4, user);
    for (int i = 0; i < n; i++)
        y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* The elevation antenna's static unbalance under 1 g as a rig load torque (N m) at elevation e
 * (rad), a srv_rig_load_fn: -m g (0.06 cos e + 0.01 sin e) with m = 9 kg, the CG's offsets from
 * the axis in m (about -5.3 N m at e = 10 deg). */
static inline double srv_test_gravity_elevation(double t, double e, double Om, void *user)
{
    (void)t;
    (void)Om;
    (void)user;
    return -9.0 * 9.80665 * (0.06 * cos(e) + 0.01 * sin(e));
}

#endif
