/* Small 3x3 rotation helpers the tests use for their own kinematics (independent of the
 * engines): elementary rotations, products, matrix times vector. */
#ifndef SCANSIM_TESTS_TEST_ROTATIONS_H
#define SCANSIM_TESTS_TEST_ROTATIONS_H

#include <math.h>
#include <string.h>

/* R = the rotation by a about axis (0 x, 1 y, 2 z). */
static inline void rot(int axis, double a, double R[3][3])
{
    double c = cos(a), s = sin(a);
    memset(R, 0, 9 * sizeof(double));
    int p = (axis + 1) % 3, q = (axis + 2) % 3;
    R[axis][axis] = 1;
    R[p][p] = R[q][q] = c;
    R[p][q] = -s;
    R[q][p] = s;
}

/* C = A B (C may be A or B). */
static inline void mm(double A[3][3], double B[3][3], double C[3][3])
{
    double T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    memcpy(C, T, sizeof T);
}

/* o = A v (o may be v). */
static inline void mv(double A[3][3], const double *v, double *o)
{
    double t[3];
    for (int i = 0; i < 3; i++)
        t[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
    memcpy(o, t, sizeof t);
}

#endif
