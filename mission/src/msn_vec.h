/* Private small-vector helpers of the mission module (3-vectors, row-major 3x3 matrices). */
#ifndef SCANSIM_MISSION_SRC_MSN_VEC_H
#define SCANSIM_MISSION_SRC_MSN_VEC_H

#include "scansim/units.h"
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#define MSN_G0 9.80665 /* standard gravity (m/s^2) */

static inline double msn_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double msn_norm(const double a[3])
{
    return sqrt(msn_dot(a, a));
}

static inline void msn_cross(const double a[3], const double b[3], double c[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
           z = a[0] * b[1] - a[1] * b[0];
    c[0] = x, c[1] = y, c[2] = z;
}

/* R_NB = Rz(psi) Ry(theta) Rx(phi), row-major: v_N = R v_B. */
static inline void msn_cardan(double psi, double theta, double phi, double R[9])
{
    double cps = cos(psi), sps = sin(psi), cth = cos(theta), sth = sin(theta), cph = cos(phi),
           sph = sin(phi);
    R[0] = cps * cth, R[1] = cps * sth * sph - sps * cph, R[2] = cps * sth * cph + sps * sph;
    R[3] = sps * cth, R[4] = sps * sth * sph + cps * cph, R[5] = sps * sth * cph - cps * sph;
    R[6] = -sth, R[7] = cth * sph, R[8] = cth * cph;
}

/* b = R^T a (N to B when R = R_NB). */
static inline void msn_mul_t(const double R[9], const double a[3], double b[3])
{
    double x = R[0] * a[0] + R[3] * a[1] + R[6] * a[2], y = R[1] * a[0] + R[4] * a[1] + R[7] * a[2],
           z = R[2] * a[0] + R[5] * a[1] + R[8] * a[2];
    b[0] = x, b[1] = y, b[2] = z;
}

/* b = R a. */
static inline void msn_mul(const double R[9], const double a[3], double b[3])
{
    double x = R[0] * a[0] + R[1] * a[1] + R[2] * a[2], y = R[3] * a[0] + R[4] * a[1] + R[5] * a[2],
           z = R[6] * a[0] + R[7] * a[1] + R[8] * a[2];
    b[0] = x, b[1] = y, b[2] = z;
}

static inline double msn_wrap_pi(double a)
{
    a = fmod(a + SCN_PI, 2.0 * SCN_PI);
    if (a < 0) a += 2.0 * SCN_PI;
    return a - SCN_PI;
}

static inline double msn_clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* Writes "field: message" into err (may be NULL) and returns -1. */
static inline int msn_fail(char *err, size_t len, const char *field, const char *fmt, ...)
{
    if (err && len) {
        int n = snprintf(err, len, "%s: ", field);
        if (n >= 0 && (size_t)n < len) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(err + n, len - (size_t)n, fmt, ap);
            va_end(ap);
        }
    }
    return -1;
}

#endif
