/* Test helpers for the plant tests: model variants, RK4 over plant_deriv, small vector maths. */
#ifndef SCANSIM_TESTS_PLANT_TESTUTIL_H
#define SCANSIM_TESTS_PLANT_TESTUTIL_H

#include "plant_simbody/plant.h"

/* The docs/model.md defaults with gravity g (m/s^2), drag c_d (N s/m), and the gimbal's and the
 * antenna's masses and inertias multiplied by scanner_scale (1 keeps them). */
plant_params tu_params(double g, double c_d, double scanner_scale);

/* plant_create(p); on failure prints the message and returns NULL. */
plant *tu_create(const plant_params *p);

/* Advance y[PLANT_NY] from t over n steps of h with constant inputs in (may be NULL), by
 * classical fourth-order Runge-Kutta. Returns 0, or the first nonzero plant_deriv status. */
int rk4_run(plant *pl, double t, double h, int n, double *y, const plant_inputs *in);

/* Euclidean norm of a 3-vector. */
double norm3(const double v[3]);

/* |a - b| for 3-vectors. */
double dist3(const double a[3], const double b[3]);

#endif
