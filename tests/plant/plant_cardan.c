/* The Cardan mapping of the plant state (y of plant.h) into Simbody and back.
 *
 * For a grid of (psi, theta, phi) the aircraft rotation Simbody computes (through the
 * permuted Euler-angle Free mobilizer) must equal Rz(psi) Ry(theta) Rx(phi) built here, and
 * the angles plant_query extracts from it must equal the inputs. Tolerance 1e-12: both sides
 * are a handful of sin/cos products of O(1) numbers, so they agree to a few ulp (~1e-15);
 * 1e-12 leaves margin but would catch any sign or ordering error (those are O(1)).
 * The same grid checks the body rates (Simbody's angular velocity back in B), the joint
 * angles and rates, the gimbal and antenna poses, and the kinematic rows of plant_deriv.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "plant_testutil.h"
#include "plant_simbody/plant.h"

#define DEG (3.14159265358979323846 / 180.0)

static void rz(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double M[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    memcpy(R, M, sizeof M);
}
static void ry(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double M[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
    memcpy(R, M, sizeof M);
}
static void rx(double a, double R[9])
{
    double c = cos(a), s = sin(a);
    double M[9] = {1, 0, 0, 0, c, -s, 0, s, c};
    memcpy(R, M, sizeof M);
}
static void mul(const double A[9], const double B[9], double C[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += A[3 * i + k] * B[3 * k + j];
            C[3 * i + j] = s;
        }
}
/* R_NB = Rz(psi) Ry(theta) Rx(phi), from the three elementary rotations. */
static void cardan(double psi, double th, double ph, double R[9])
{
    double A[9], B[9], C[9], T[9];
    rz(psi, A);
    ry(th, B);
    rx(ph, C);
    mul(A, B, T);
    mul(T, C, R);
}
static double maxdiff(const double *a, const double *b, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static void test_grid(void **state)
{
    (void)state;
    char err[256];
    plant_params par = plant_params_default();
    plant *pl = plant_create(&par, err, sizeof err);
    assert_non_null(pl);
    double worst_R = 0, worst_ang = 0, worst_w = 0, worst_kin = 0, worst_pose = 0;
    int n = 0;
    for (double psi = -175; psi <= 176; psi += 35)
        for (double th = -85; th <= 86; th += 17)
            for (double ph = -170; ph <= 171; ph += 34) {
                plant_initial ic = {
                    {120.0, -35.0, -3000.0}, psi * DEG, th * DEG, ph * DEG, {210.0, 12.0, -4.0},
                    {0.3, -0.2, 0.45},       0.4,       -0.3,     1.1,      -0.7};
                double y[PLANT_NY], yd[PLANT_NY];
                assert_int_equal(plant_set_initial(pl, &ic, y, err, sizeof err), 0);
                plant_outputs o;
                assert_int_equal(plant_query(pl, 0.0, y, &o), 0);
                double R[9];
                cardan(ic.psi, ic.theta, ic.phi, R);
                worst_R = fmax(worst_R, maxdiff(o.aircraft.R, R, 9));
                double ang[3] = {o.psi, o.theta, o.phi}, ang0[3] = {ic.psi, ic.theta, ic.phi};
                worst_ang = fmax(worst_ang, maxdiff(ang, ang0, 3));
                worst_w = fmax(worst_w, maxdiff(o.pqr, ic.pqr, 3));
                worst_w = fmax(worst_w, maxdiff(o.v_cg, ic.vel, 3) / 210.0);
                double j[4] = {o.alpha, o.epsilon, o.alpha_dot, o.epsilon_dot};
                double j0[4] = {ic.alpha, ic.epsilon, ic.alpha_dot, ic.epsilon_dot};
                worst_ang = fmax(worst_ang, maxdiff(j, j0, 4));
                /* poses: p_B = pos; p_G = p_A = pos + R r_S; R_NG = R Rz(alpha), R_NA = R_NG
                 * Ry(eps) */
                double pS[3], RG[9], RA[9], T[9];
                for (int i = 0; i < 3; i++)
                    pS[i] = ic.pos[i] + R[3 * i] * par.r_S[0] + R[3 * i + 1] * par.r_S[1] +
                            R[3 * i + 2] * par.r_S[2];
                rz(ic.alpha, T);
                mul(R, T, RG);
                ry(ic.epsilon, T);
                mul(RG, T, RA);
                worst_pose = fmax(worst_pose, maxdiff(o.aircraft.p, ic.pos, 3) / 3000.0);
                worst_pose = fmax(worst_pose, maxdiff(o.gimbal.p, pS, 3) / 3000.0);
                worst_pose = fmax(worst_pose, maxdiff(o.antenna.p, pS, 3) / 3000.0);
                worst_pose = fmax(worst_pose, maxdiff(o.gimbal.R, RG, 9));
                worst_pose = fmax(worst_pose, maxdiff(o.antenna.R, RA, 9));
                /* Kinematic rows: d/dt R(eta) = R [omega_B x]. Central difference with step
                 * h = 1e-6 along eta': truncation ~h^2 |eta'''| (< 1e-10 here, |eta'| < 6 near
                 * theta = 85 deg) plus rounding ~1e-16/h = 1e-10; tolerance 1e-7. */
                assert_int_equal(plant_deriv(pl, 0.0, y, NULL, yd), 0);
                double hh = 1e-6, Rp[9], Rm[9], W[9], RW[9], dR[9];
                cardan(ic.psi + hh * yd[PLANT_Y_PSI], ic.theta + hh * yd[PLANT_Y_THETA],
                       ic.phi + hh * yd[PLANT_Y_PHI], Rp);
                cardan(ic.psi - hh * yd[PLANT_Y_PSI], ic.theta - hh * yd[PLANT_Y_THETA],
                       ic.phi - hh * yd[PLANT_Y_PHI], Rm);
                const double *w = ic.pqr;
                double Wm[9] = {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0};
                memcpy(W, Wm, sizeof W);
                mul(R, W, RW);
                for (int i = 0; i < 9; i++)
                    dR[i] = (Rp[i] - Rm[i]) / (2 * hh);
                worst_kin = fmax(worst_kin, maxdiff(dR, RW, 9));
                /* position and joint rows copy the rates */
                assert_true(fabs(yd[PLANT_Y_X] - ic.vel[0]) == 0.0);
                assert_true(fabs(yd[PLANT_Y_ALPHA] - ic.alpha_dot) == 0.0);
                n++;
            }
    print_message("%d attitudes: max |R - RzRyRx| %.3g, angles %.3g rad, rates %.3g, poses %.3g, "
                  "kinematics %.3g\n",
                  n, worst_R, worst_ang, worst_w, worst_pose, worst_kin);
    assert_true(worst_R < 1e-12);
    assert_true(worst_ang < 1e-12);
    assert_true(worst_w < 1e-12);
    assert_true(worst_pose < 1e-12);
    assert_true(worst_kin < 1e-7);
    plant_destroy(pl);
}

/* |theta| > 89 deg is refused with a message that names theta (docs/model.md section 7). */
static void test_singularity(void **state)
{
    (void)state;
    char err[256];
    plant_params par = plant_params_default();
    plant *pl = plant_create(&par, err, sizeof err);
    assert_non_null(pl);
    plant_initial ic;
    memset(&ic, 0, sizeof ic);
    ic.theta = 89.5 * DEG;
    double y[PLANT_NY], yd[PLANT_NY];
    assert_true(plant_set_initial(pl, &ic, y, err, sizeof err) < 0);
    assert_non_null(strstr(err, "theta"));
    ic.theta = 88.0 * DEG;
    assert_int_equal(plant_set_initial(pl, &ic, y, err, sizeof err), 0);
    assert_int_equal(plant_deriv(pl, 0.0, y, NULL, yd), 0);
    y[PLANT_Y_THETA] = -89.2 * DEG;
    assert_true(plant_deriv(pl, 0.0, y, NULL, yd) < 0);
    assert_non_null(strstr(plant_last_error(pl), "theta"));
    y[PLANT_Y_THETA] = 0.0;
    y[PLANT_Y_VX] = NAN; /* a non-finite state is reported as recoverable (> 0) */
    assert_true(plant_deriv(pl, 0.0, y, NULL, yd) > 0);
    assert_non_null(strstr(plant_last_error(pl), "y[8]"));
    assert_int_equal(plant_deriv(NULL, 0.0, y, NULL, yd), PLANT_ERR_ARGUMENT);
    assert_int_equal(plant_deriv(pl, 0.0, NULL, NULL, yd), PLANT_ERR_ARGUMENT);
    plant_destroy(pl);
    plant_destroy(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_grid),
                                       cmocka_unit_test(test_singularity)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
