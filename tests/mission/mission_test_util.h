/* Shared helpers of the mission tests: cmocka, a deterministic random generator, rotations
 * written out independently of the library (plain matrix products). */
#ifndef SCANSIM_TESTS_MISSION_TEST_UTIL_H
#define SCANSIM_TESTS_MISSION_TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "mission/msn_kin.h"

#define DEG (3.14159265358979323846 / 180.0)

/* Uniform in [lo, hi) from a 64-bit LCG (Knuth's MMIX constants). */
static inline double rnd(uint64_t *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* C = A B for 3x3 row-major. */
static inline void mat_mul(const double A[9], const double B[9], double C[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/* Elementary rotations: Rx, Ry, Rz (active, right-handed). */
static inline void rot(int axis, double a, double R[9])
{
    double c = cos(a), s = sin(a);
    memset(R, 0, 9 * sizeof(double));
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    R[4 * axis] = 1.0;
    R[3 * i + i] = c, R[3 * i + j] = -s, R[3 * j + i] = s, R[3 * j + j] = c;
}

/* R_NB = Rz(psi) Ry(theta) Rx(phi) from the elementary rotations. */
static inline void r_nb(double psi, double theta, double phi, double R[9])
{
    double Z[9], Y[9], X[9], T[9];
    rot(2, psi, Z), rot(1, theta, Y), rot(0, phi, X);
    mat_mul(Z, Y, T);
    mat_mul(T, X, R);
}

static inline void mat_vec(const double R[9], const double v[3], double o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

/* A level aircraft at the origin heading north, at rest, scanner at docs/model.md's r_S. */
static inline msn_kin kin_level(void)
{
    msn_kin k;
    memset(&k, 0, sizeof k);
    k.r_S[0] = 5.8, k.r_S[2] = 0.4;
    return k;
}

/* Asserts that err names field: it starts with "field:". */
static inline void assert_field(const char *err, const char *field)
{
    print_message("  rejected: %s\n", err);
    size_t n = strlen(field);
    assert_true(strncmp(err, field, n) == 0 && err[n] == ':');
}

#endif
