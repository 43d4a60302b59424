/* Conservation on both engines: tests/validate/tumble.yaml (a free aircraft tumbling while the
 * scanner scans, no gravity, drag or aircraft control). Nothing outside acts on the three bodies,
 * so
 *   - their total angular momentum about N's origin, sum of m r x v + R J omega, is constant;
 *   - their centre of mass moves uniformly, and their kinetic energy about it, Ec = the kinetic
 *     energy less 1/2 M v_cm^2, changes only by the work of the servo torques, the internal
 *     joint torques acting on the joint rates: dEc/dt = tau_az alpha' + tau_el epsilon'.
 * Both are computed here from the sensors with this test's own kinematics (docs/model.md
 * section 2: r_S, the CG offsets, the tensors read from the scene), not from either engine.
 *
 * Tolerances (docs/validation.md): a quantity computed from the states carries their error,
 * at most 1000 (rtol |value| + atol) after docs/validation.md's derivation; the scene runs at
 * rtol 1e-9, so the angular momentum must hold to 1000 * 1e-9 of its largest component's size.
 * The energy check is on Ec (4.7e3 J), not on the whole kinetic energy (1.9e8 J at 200 m/s,
 * whose 1000 rtol, 190 J, would be 90 times the servo work of 2.1 J and hide it). |Ec - Ec0 - W|
 * must stay within the sum of
 *   - the trapezoid rule's error over the 1 ms samples, h^2/12 integral |P''| dt (P'' from the
 *     samples' second differences; the sum of each interval's h^3/12 |P''|), 1.4e-2 J;
 *   - W's error from the torques' and the rates' (1000 rtol each): 2000 rtol integral |P| dt;
 *   - Ec's: quadratic in the rates, so twice their relative error, 2000 rtol max Ec, and their
 *     absolute error 1000 atol times the conjugate momenta (the angular momenta, <= |H|).
 * That is 2.4e-2 J, 1.1 % of W: W with its sign flipped (8.0 J off), left out (4.0 J) or 2 %
 * too small (8.0e-2 J) fails. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tests/test_rotations.h"
#include "scansim/scansim.h"
#include "scansim/units.h"

typedef struct bodies {
    double mB, mG, mA, rS[3], cG[3], cA[3], JB[3][3], JG[3], JA[3];
} bodies;

static double key(const scn_scene *sc, const char *k)
{
    double v = NAN;
    scn_error err;
    assert_int_equal(scn_scene_get(sc, k, &v, &err), 0);
    return v;
}

static void read_bodies(const scn_scene *sc, bodies *b)
{
    char k[64];
    b->mB = key(sc, "aircraft.mass");
    b->mG = key(sc, "gimbal.mass");
    b->mA = key(sc, "antenna.mass");
    const char *ax[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; i++) {
        snprintf(k, sizeof k, "scanner.r_S[%d]", i);
        b->rS[i] = key(sc, k);
        snprintf(k, sizeof k, "gimbal.cg[%d]", i);
        b->cG[i] = key(sc, k);
        snprintf(k, sizeof k, "antenna.cg[%d]", i);
        b->cA[i] = key(sc, k);
        snprintf(k, sizeof k, "gimbal.I%s%s", ax[i], ax[i]);
        b->JG[i] = key(sc, k);
        snprintf(k, sizeof k, "antenna.I%s%s", ax[i], ax[i]);
        b->JA[i] = key(sc, k);
    }
    memset(b->JB, 0, sizeof b->JB);
    b->JB[0][0] = key(sc, "aircraft.Ixx");
    b->JB[1][1] = key(sc, "aircraft.Iyy");
    b->JB[2][2] = key(sc, "aircraft.Izz");
    b->JB[0][2] = b->JB[2][0] = key(sc, "aircraft.Ixz");
}

static void mtv(double A[3][3], const double *v, double *o)
{
    double t[3];
    for (int i = 0; i < 3; i++) t[i] = A[0][i] * v[0] + A[1][i] * v[1] + A[2][i] * v[2];
    memcpy(o, t, sizeof t);
}

static void cross(const double *a, const double *b, double *o)
{
    double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    memcpy(o, t, sizeof t);
}

/* Angular momentum H about N's origin and kinetic energy Ec of the three bodies about their
 * common centre of mass (Koenig: the kinetic energy less 1/2 M v_cm^2, v_cm the centre of
 * mass' velocity, which no outside force changes here) from s. */
static void momentum(const bodies *b, const scn_sensors *s, double *H, double *Ec)
{
    double Rz[3][3], Ry[3][3], Rx[3][3], RNB[3][3], Ra[3][3], Re[3][3], RNG[3][3], RNA[3][3];
    rot(2, s->psi, Rz);
    rot(1, s->theta, Ry);
    rot(0, s->phi, Rx);
    mm(Rz, Ry, RNB);
    mm(RNB, Rx, RNB);
    rot(2, s->alpha, Ra);
    rot(1, s->epsilon, Re);
    mm(RNB, Ra, RNG);
    mm(RNG, Re, RNA);
    /* body rates in their frames: omega_G = Rz^T omega_B + alpha' z, omega_A = Ry^T omega_G + eps' y */
    double wB[3] = {s->pqr[0], s->pqr[1], s->pqr[2]}, wG[3], wA[3];
    mtv(Ra, wB, wG);
    wG[2] += s->alpha_dot;
    mtv(Re, wG, wA);
    wA[1] += s->epsilon_dot;
    /* CG positions and velocities in N */
    double t[3], u[3], rS[3], vS[3], rG[3], vG[3], rA[3], vA[3];
    mv(RNB, b->rS, t);
    cross(wB, b->rS, u);
    mv(RNB, u, u);
    for (int k = 0; k < 3; k++) {
        rS[k] = s->pos[k] + t[k];
        vS[k] = s->vel[k] + u[k];
    }
    mv(RNG, b->cG, t);
    cross(wG, b->cG, u);
    mv(RNG, u, u);
    for (int k = 0; k < 3; k++) {
        rG[k] = rS[k] + t[k];
        vG[k] = vS[k] + u[k];
    }
    mv(RNA, b->cA, t);
    cross(wA, b->cA, u);
    mv(RNA, u, u);
    for (int k = 0; k < 3; k++) {
        rA[k] = rS[k] + t[k];
        vA[k] = vS[k] + u[k];
    }
    double hB[3], hG[3] = {b->JG[0] * wG[0], b->JG[1] * wG[1], b->JG[2] * wG[2]},
                  hA[3] = {b->JA[0] * wA[0], b->JA[1] * wA[1], b->JA[2] * wA[2]};
    mv((double(*)[3])b->JB, wB, hB);
    /* rotation about each body's CG, then each CG's motion relative to the centre of mass:
     * the terms that change (1/2 M v_cm^2, 1.9e8 J at 200 m/s, would swamp them) */
    *Ec = 0.5 * (wB[0] * hB[0] + wB[1] * hB[1] + wB[2] * hB[2] + wG[0] * hG[0] + wG[1] * hG[1] +
                 wG[2] * hG[2] + wA[0] * hA[0] + wA[1] * hA[1] + wA[2] * hA[2]);
    const double M = b->mB + b->mG + b->mA;
    for (int k = 0; k < 3; k++) {
        const double vcm = (b->mB * s->vel[k] + b->mG * vG[k] + b->mA * vA[k]) / M;
        const double uB = s->vel[k] - vcm, uG = vG[k] - vcm, uA = vA[k] - vcm;
        *Ec += 0.5 * (b->mB * uB * uB + b->mG * uG * uG + b->mA * uA * uA);
    }
    mv(RNB, hB, hB);
    mv(RNG, hG, hG);
    mv(RNA, hA, hA);
    double c[3];
    for (int k = 0; k < 3; k++) H[k] = hB[k] + hG[k] + hA[k];
    cross(s->pos, s->vel, c);
    for (int k = 0; k < 3; k++) H[k] += b->mB * c[k];
    cross(rG, vG, c);
    for (int k = 0; k < 3; k++) H[k] += b->mG * c[k];
    cross(rA, vA, c);
    for (int k = 0; k < 3; k++) H[k] += b->mA * c[k];
}

static void conserves(const char *engine)
{
    scn_error err;
    char msg[1024];
    scn_scene *sc = scn_scene_load(SCANSIM_SOURCE_DIR "/tests/validate/tumble.yaml", &err);
    assert_non_null(sc);
    assert_int_equal(scn_scene_set_text(sc, "engine", engine, &err), 0);
    bodies b;
    read_bodies(sc, &b);
    const double rtol = key(sc, "solver.rtol"), atol = key(sc, "solver.atol");
    const double T = scn_scene_until(sc), h = 1e-3;
    scn_sim *sim = scn_sim_create(sc, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    scn_scene_free(sc);
    const int n = (int)lround(T / h);
    double H0[3], E0, Hmax = 0, dH = 0, W = 0, P_prev = 0, P_prev2 = 0, Pdd = 0, Pdd_int = 0, Emax = 0, dE = 0, Wabs = 0;
    double swing = 0; /* the joint angles must really move: the test would be empty otherwise */
    for (int k = 0; k <= n; k++) {
        if (k > 0) assert_int_equal(scn_sim_run_until(sim, k * h, &err), 0);
        scn_sensors s;
        assert_int_equal(scn_sim_sensors(sim, &s), 0);
        double H[3], E;
        momentum(&b, &s, H, &E);
        const double P = s.tau_az * s.alpha_dot + s.tau_el * s.epsilon_dot;
        if (k == 0) {
            memcpy(H0, H, sizeof H0);
            E0 = E;
        } else {
            W += 0.5 * h * (P + P_prev);
            Wabs += 0.5 * h * (fabs(P) + fabs(P_prev));
        }
        if (k >= 2) {
            const double pdd = fabs(P - 2 * P_prev + P_prev2) / (h * h);
            Pdd = fmax(Pdd, pdd);
            Pdd_int += h * pdd;
        }
        P_prev2 = P_prev;
        P_prev = P;
        for (int i = 0; i < 3; i++) {
            Hmax = fmax(Hmax, fabs(H[i]));
            dH = fmax(dH, fabs(H[i] - H0[i]));
        }
        Emax = fmax(Emax, E);
        dE = fmax(dE, fabs((E - E0) - W));
        swing = fmax(swing, fabs(s.alpha));
    }
    const double tolH = 1000 * (rtol * Hmax + atol);
    /* the trapezoid rule's error, the work's from the torques' and rates' errors (each at most
     * 1000 rtol of its size: 2000 rtol of |P| integrated), and Ec's: quadratic in the rates, so
     * twice their relative error 2000 rtol Ec, and their absolute part 1000 atol times the
     * conjugate momenta dEc/domega = h, at most |H| */
    const double tol_trap = h * h / 12 * Pdd_int, tol_W = 2000 * rtol * Wabs;
    const double tol_Ec = 2000 * rtol * Emax + 1000 * atol * Hmax;
    const double tolE = tol_trap + tol_W + tol_Ec;
    printf("%s: |H - H0| %.3e (tolerance %.3e, |H| %.3e); |dEc - W_servo| %.3e J (tolerance %.3e = "
           "trapezoid %.2e (T max|P''| %.2e) + work %.2e + Ec %.2e; Ec up to %.4g J, W_servo %.4g J); alpha swings to "
           "%.1f deg\n",
           engine, dH, tolH, Hmax, dE, tolE, tol_trap, T * h * h / 12 * Pdd, tol_W, tol_Ec, Emax, W, swing * SCN_R2D);
    assert_true(swing > 20 * SCN_DEG);
    assert_true(dH <= tolH);
    assert_true(dE <= tolE);
    scn_sim_destroy(sim);
}

static void simbody_conserves(void **st)
{
    (void)st;
    conserves("simbody");
}

static void bondgraph_conserves(void **st)
{
    (void)st;
    conserves("bondgraph");
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(simbody_conserves), cmocka_unit_test(bondgraph_conserves)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
