/* Root functions: each changes sign exactly at the geometric event. Along a moving geometry
 * with a closed-form event time (a target crossing the beam edge, the azimuth and elevation
 * travel, the detection and shooting ranges, and an aircraft flying over a ground point into
 * the dead angle below it), bisection of the root function must land on the analytic time.
 * Bisection to 1e-12 s brackets the root; the analytic time carries rounding of ~1e-15 s
 * relative, so 1e-9 s is a bound a wrong boundary (even by 1e-6 rad) would break. */
#include "mission/msn_radar.h"
#include "mission_test_util.h"

typedef void (*geometry_fn)(double t, msn_kin *k, msn_point *tg);

static double root_at(const msn_radar_params *p, geometry_fn geo, int root, double t)
{
    msn_kin k;
    msn_point tg;
    geo(t, &k, &tg);
    msn_los l;
    msn_los_eval(&k, &tg, &l);
    double g[MSN_ROOT_COUNT];
    msn_radar_roots(p, &l, g);
    return g[root];
}

/* The zero of root function `root` in [a, b] (its sign must differ at the ends). */
static double bisect(const msn_radar_params *p, geometry_fn geo, int root, double a, double b)
{
    double ga = root_at(p, geo, root, a), gb = root_at(p, geo, root, b);
    assert_true(ga * gb < 0);
    while (b - a > 1e-12) {
        double m = 0.5 * (a + b), gm = root_at(p, geo, root, m);
        if ((gm > 0) == (ga > 0))
            a = m, ga = gm;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

/* Level aircraft at the origin heading north, scanner fixed at alpha = epsilon = 0; the target
 * crosses from left to right at 8 km ahead of the scanner, at its height, 200 m/s. */
#define X_AHEAD 8000.0
#define Y_START -6000.0
#define V_CROSS 200.0
static void crossing(double t, msn_kin *k, msn_point *tg)
{
    *k = kin_level();
    memset(tg, 0, sizeof *tg);
    tg->pos[0] = 5.8 + X_AHEAD, tg->pos[1] = Y_START + V_CROSS * t, tg->pos[2] = 0.4;
    tg->vel[1] = V_CROSS;
}

static void test_beam_and_azimuth_travel(void **state)
{
    (void)state;
    msn_radar_params p;
    msn_radar_params_default(&p);
    /* beam: the angle off the boresight is atan(|y| / X): edges at y = -+X tan(2 deg) */
    double t_in = (-X_AHEAD * tan(p.beam_half_angle) - Y_START) / V_CROSS;
    double t_out = (X_AHEAD * tan(p.beam_half_angle) - Y_START) / V_CROSS;
    double b_in = bisect(&p, crossing, MSN_ROOT_BEAM, 0, 30),
           b_out = bisect(&p, crossing, MSN_ROOT_BEAM, 30, 60);
    print_message("  beam: in %.12f (analytic %.12f), out %.12f (%.12f)\n", b_in, t_in, b_out,
                  t_out);
    assert_true(fabs(b_in - t_in) < 1e-9 && fabs(b_out - t_out) < 1e-9);
    assert_true(root_at(&p, crossing, MSN_ROOT_BEAM, 30) > 0); /* > 0 inside the beam */
    assert_true(root_at(&p, crossing, MSN_ROOT_BEAM, 0) < 0);
    /* field of regard in azimuth: its edge y = -X tan(60 deg) = -13856 m is passed at
     * t = -39.28 s (the crossing started before t = 0) */
    double t_f = (-X_AHEAD * tan(p.az_travel) - Y_START) / V_CROSS;
    double f = bisect(&p, crossing, MSN_ROOT_FIELD, t_f - 10, t_f + 10);
    print_message("  field: in %.12f (analytic %.12f)\n", f, t_f);
    assert_true(fabs(f - t_f) < 1e-9);
    assert_true(root_at(&p, crossing, MSN_ROOT_FIELD, 30) > 0); /* > 0 inside */
}

/* A target climbing vertically 5 km ahead of the scanner at 300 m/s from the scanner's
 * height: elevation atan(300 t / 5000) crosses the 60 deg travel at t = 5000 tan 60 / 300. */
static void climbing(double t, msn_kin *k, msn_point *tg)
{
    *k = kin_level();
    memset(tg, 0, sizeof *tg);
    tg->pos[0] = 5.8 + 5000, tg->pos[2] = 0.4 - 300 * t, tg->vel[2] = -300;
}

static void test_elevation_travel(void **state)
{
    (void)state;
    msn_radar_params p;
    msn_radar_params_default(&p);
    double t_el = 5000 * tan(p.el_travel) / 300;
    double f = bisect(&p, climbing, MSN_ROOT_FIELD, 1, 60);
    double d = bisect(&p, climbing, MSN_ROOT_DEAD_ANGLE, 1, 60);
    print_message("  elevation: field out %.12f, dead angle in %.12f (analytic %.12f)\n", f, d,
                  t_el);
    assert_true(fabs(f - t_el) < 1e-9 && fabs(d - t_el) < 1e-9);
    /* a dead angle wider than the travel is entered later, at its own elevation */
    p.dead_elevation = 70 * DEG;
    double d70 = bisect(&p, climbing, MSN_ROOT_DEAD_ANGLE, 1, 200);
    assert_true(fabs(d70 - 5000 * tan(70 * DEG) / 300) < 1e-9);
    assert_true(root_at(&p, climbing, MSN_ROOT_DEAD_ANGLE, 100) > 0); /* > 0 inside */
}

/* Level flight at 250 m/s, 3000 m up, over a ground point 20 km north: the scanner (0.4 m
 * below the CG, 5.8 m ahead) sees it below at atan(2999.6 / (X - x_S)); it enters the dead
 * angle (60 deg below) when the horizontal distance is 2999.6 / tan 60. */
static void overflight(double t, msn_kin *k, msn_point *tg)
{
    *k = kin_level();
    k->pos[0] = 250 * t, k->pos[2] = -3000, k->vel[0] = 250;
    memset(tg, 0, sizeof *tg);
    tg->pos[0] = 20000;
}

static void test_dead_angle_below(void **state)
{
    (void)state;
    msn_radar_params p;
    msn_radar_params_default(&p);
    double t_in = (20000 - 5.8 - 2999.6 / tan(p.dead_elevation)) / 250;
    double t_out = (20000 - 5.8 + 2999.6 / tan(p.dead_elevation)) / 250;
    double in = bisect(&p, overflight, MSN_ROOT_DEAD_ANGLE, 0, 80);
    double out = bisect(&p, overflight, MSN_ROOT_DEAD_ANGLE, 80, 120);
    print_message("  dead angle: in %.12f (%.12f), out %.12f (%.12f)\n", in, t_in, out, t_out);
    assert_true(fabs(in - t_in) < 1e-9 && fabs(out - t_out) < 1e-9);
    /* overhead the field of regard stays negative: no spurious re-entry (sampled 1 ms) */
    for (double t = t_in + 1e-3; t < t_out; t += 1e-3)
        assert_true(root_at(&p, overflight, MSN_ROOT_FIELD, t) < 0);
}

/* Head-on closure at 500 m/s from 70 km: range 70000 - 500 t. */
static void closing(double t, msn_kin *k, msn_point *tg)
{
    *k = kin_level();
    memset(tg, 0, sizeof *tg);
    tg->pos[0] = 5.8 + 70000 - 500 * t, tg->pos[2] = 0.4, tg->vel[0] = -500;
}

static void test_ranges(void **state)
{
    (void)state;
    msn_radar_params p;
    msn_radar_params_default(&p);
    double r = bisect(&p, closing, MSN_ROOT_RANGE, 0, 100);
    double s = bisect(&p, closing, MSN_ROOT_SHOOT, 0, 139);
    assert_true(fabs(r - (70000 - p.range_max) / 500) < 1e-9);
    assert_true(fabs(s - (70000 - p.shoot_range) / 500) < 1e-9);
    msn_kin k;
    msn_point tg;
    closing(30, &k, &tg); /* 55 km: in range, not in shooting range, in the beam, in field */
    msn_los l;
    msn_los_eval(&k, &tg, &l);
    unsigned f = msn_radar_flags(&p, &l);
    assert_int_equal(f, MSN_IN_RANGE | MSN_IN_BEAM | MSN_IN_FIELD);
    assert_true(msn_radar_detectable(f));
    assert_false(msn_radar_detectable(f | MSN_IN_DEAD));
    assert_false(msn_radar_detectable(f & ~MSN_IN_RANGE));
}

static void expect_bad(msn_radar_params p, const char *field)
{
    char err[160] = "";
    assert_true(msn_radar_params_check(&p, err, sizeof err) < 0);
    assert_field(err, field);
}

static void test_bad_parameters(void **state)
{
    (void)state;
    msn_radar_params p, q;
    msn_radar_params_default(&p);
    char err[160];
    assert_int_equal(msn_radar_params_check(&p, err, sizeof err), 0);
    q = p, q.range_max = -1000, expect_bad(q, "radar.range_max");
    q = p, q.beam_half_angle = 0, expect_bad(q, "radar.beam_half_angle");
    q = p, q.az_travel = 95 * DEG, expect_bad(q, "radar.az_travel");
    q = p, q.dead_elevation = 50 * DEG, expect_bad(q, "radar.dead_elevation");
    q = p, q.dwell = -1, expect_bad(q, "radar.dwell");
    q = p, q.loss_time = NAN, expect_bad(q, "radar.loss_time");
    q = p, q.shoot_range = 70e3, expect_bad(q, "radar.shoot_range");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_beam_and_azimuth_travel), cmocka_unit_test(test_elevation_travel),
        cmocka_unit_test(test_dead_angle_below),        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
