/* Servo torques are internal: an azimuth torque tau_az on the gimbal (reaction on the
 * aircraft) and an elevation torque on the antenna (reaction on the gimbal) leave the total
 * angular momentum (about the N origin, and about the system CG) and the linear momentum
 * unchanged (no gravity, no drag, aircraft free in space), and the aircraft turns the other
 * way.
 * Tolerance 1e-9 relative to the angular impulse each body receives (tau t), or to |H_cg0|
 * when the aircraft tumbles: RK4 keeps the invariants to ~1e-12 here (h = 2.5e-4 s while the
 * gimbal spins up to ~10 rad/s; at h = 1e-3 s the drift was 3e-10), while a torque applied
 * to one body only would change H by about the full tau t.
 * The tumbling aircraft flies at 200 m/s 2 km from the N origin, so its momentum about the
 * origin (|H_O| = 3.7e9 kg m^2/s) hides a missing reaction: applied to its child body only,
 * the elevation torque changed H_O by 6.6e-10 of it, inside a 1e-9 tolerance. The check
 * there takes H about the system CG, H_cg = H_O - r_cg x P (conserved as well, since the CG
 * moves with P / M), |H_cg0| = 4.4e4 kg m^2/s; RK4 and the rounding of the subtraction
 * (1e-16 |H_O| = 4e-7 kg m^2/s) keep it to 1.1e-11 of |H_cg0|. Without its reaction the
 * elevation torque changes H_cg by 5.7e-5 of |H_cg0|, the azimuth torque by 1.8e-4: more
 * than 5e4 times the tolerance.
 * "The other way": the heading falls while alpha rises. The instantaneous yaw rate r is not
 * a clean sign test: the spinning gimbal's offset CG (5 cm, 12 kg) puts an oscillating
 * centripetal yaw moment on the aircraft through the 5.8 m nose arm that is larger than the
 * 5 N m reaction, so r oscillates about its negative mean. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "plant_testutil.h"
#include "plant_simbody/plant.h"

static plant *make_space_plant(void)
{
    plant_params par = tu_params(0.0, 0.0, 1.0);
    plant *pl = tu_create(&par);
    assert_non_null(pl);
    return pl;
}

/* Aircraft at rest at the origin; tau_az = 5 N m for 2 s. */
static void test_azimuth_at_rest(void **state)
{
    (void)state;
    plant *pl = make_space_plant();
    plant_initial ic = {{0, 0, 0}, 0.2, 0.0, 0.0, {0, 0, 0}, {0, 0, 0}, 0, 0, 0, 0};
    double y[PLANT_NY];
    char err[256];
    assert_int_equal(plant_set_initial(pl, &ic, y, err, sizeof err), 0);
    plant_inputs in = {0};
    in.tau_az = 5.0;
    plant_outputs o;
    double worstH = 0, worstP = 0;
    for (int k = 1; k <= 20; k++) {
        assert_int_equal(rk4_run(pl, (k - 1) * 0.1, 2.5e-4, 400, y, &in), 0);
        assert_int_equal(plant_query(pl, k * 0.1, y, &o), 0);
        double imp = in.tau_az * 0.1 * k; /* angular impulse on each body (N m s) */
        worstH = fmax(worstH, norm3(o.H) / imp);
        worstP = fmax(worstP, norm3(o.P) / (imp / 5.8)); /* impulse / lever arm scale */
    }
    print_message("tau_az 5 N m, 2 s: alpha' %.4f rad/s, alpha %.3f rad, psi %.3g -> "
                  "%.6f; |H|/impulse %.3g, |P| rel %.3g\n",
                  y[PLANT_Y_ALPHA_DOT], y[PLANT_Y_ALPHA], ic.psi, y[PLANT_Y_PSI], worstH, worstP);
    assert_true(y[PLANT_Y_ALPHA_DOT] > 1.0); /* the gimbal spins up (~tau t / I) */
    assert_true(y[PLANT_Y_ALPHA] > 5.0);
    assert_true(y[PLANT_Y_PSI] < ic.psi - 5e-5); /* the aircraft yaws the other way */
    assert_true(worstH < 1e-9);
    assert_true(worstP < 1e-9);
    plant_destroy(pl);
}

/* Angular momentum about the system CG: H_O - r_cg x P (kg m^2/s, in N). */
static void momentum_about_cg(const plant_outputs *o, double H[3])
{
    const double *r = o->sys_cg, *P = o->P;
    H[0] = o->H[0] - (r[1] * P[2] - r[2] * P[1]);
    H[1] = o->H[1] - (r[2] * P[0] - r[0] * P[2]);
    H[2] = o->H[2] - (r[0] * P[1] - r[1] * P[0]);
}

/* Tumbling aircraft, both servo torques on: H about the system CG and P stay at their
 * initial values. */
static void test_both_tumbling(void **state)
{
    (void)state;
    plant *pl = make_space_plant();
    plant_initial ic = {{50, -20, -2000}, 0.3, 0.1, -0.2, {200, 0, 0},
                        {0.2, 0.1, 0.5},  0.1, 0.2, 0.5,  -0.3};
    double y[PLANT_NY];
    char err[256];
    assert_int_equal(plant_set_initial(pl, &ic, y, err, sizeof err), 0);
    plant_inputs in = {0};
    in.tau_az = -4.0;
    in.tau_el = 3.0;
    plant_outputs o0, o;
    assert_int_equal(plant_query(pl, 0, y, &o0), 0);
    assert_int_equal(rk4_run(pl, 0, 2.5e-4, 8000, y, &in), 0);
    assert_int_equal(plant_query(pl, 2.0, y, &o), 0);
    double H0[3], H[3];
    momentum_about_cg(&o0, H0);
    momentum_about_cg(&o, H);
    double eH = dist3(H, H0) / norm3(H0), eP = dist3(o.P, o0.P) / norm3(o0.P);
    print_message("tumbling with tau_az -4, tau_el 3 N m: alpha' %.3f, eps' %.3f rad/s; "
                  "|H_cg0| %.4g kg m^2/s (|H_O0| %.4g), rel dH_cg %.3g, dP %.3g\n",
                  y[PLANT_Y_ALPHA_DOT], y[PLANT_Y_EPSILON_DOT], norm3(H0), norm3(o0.H), eH, eP);
    assert_true(fabs(y[PLANT_Y_EPSILON_DOT] - ic.epsilon_dot) > 1.0); /* the torque acted */
    assert_true(eH < 1e-9);
    assert_true(eP < 1e-9);
    plant_destroy(pl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_azimuth_at_rest),
                                       cmocka_unit_test(test_both_tumbling)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
