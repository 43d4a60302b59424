/* 3x3 rotation matrices (row-major, body to parent) and vectors for the renderer. */
#include "render_internal.h"

#include <math.h>
#include <stdlib.h>

void rnd_rot_x(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double m[9] = {1, 0, 0, 0, c, -s, 0, s, c};
    for (int i = 0; i < 9; i++)
        R[i] = m[i];
}

void rnd_rot_y(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double m[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
    for (int i = 0; i < 9; i++)
        R[i] = m[i];
}

void rnd_rot_z(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double m[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    for (int i = 0; i < 9; i++)
        R[i] = m[i];
}

void rnd_mat_mul(const double A[9], const double B[9], double C[9])
{
    double t[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    for (int i = 0; i < 9; i++)
        C[i] = t[i];
}

void rnd_mat_vec(const double A[9], const double v[3], double out[3])
{
    double t[3];
    for (int i = 0; i < 3; i++)
        t[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
    for (int i = 0; i < 3; i++)
        out[i] = t[i];
}

double rnd_norm3(const double v[3])
{
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

int rnd_trail_push(rnd_trail *t, const double p[3])
{
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        void *q = realloc(t->p, cap * sizeof t->p[0]);
        if (!q) return -1;
        t->p = q;
        t->cap = cap;
    }
    for (int i = 0; i < 3; i++)
        t->p[t->n][i] = p[i];
    t->n++;
    return 0;
}

void rnd_trail_free(rnd_trail *t)
{
    free(t->p);
    t->p = NULL;
    t->n = t->cap = 0;
}
