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

/* The closest-approach root: a scanner sweeping in azimuth at 90 deg/s past a target fixed
 * 8 km ahead and 300 m to its right. Its value is d/dt cos(off_boresight): a central difference
 * of cos(off) over +-1e-6 s, with a slow elevation nod so that both joint rates count, agrees
 * to 1e-6 relative (the difference's truncation error is ~h^2 times the third derivative,
 * ~1e-12 of the value here; a wrong sign or a missing term is off by order 1). Without the nod,
 * the nearest point is where alpha equals the target's azimuth from the scanner origin,
 * atan(300 / 8000) (r_S lies along the line to the target's x), and bisection of the root
 * must land on it to 1e-9 s. */
#define SWEEP_RATE (90.0 * 3.14159265358979323846 / 180.0)
static double nod_rate;
static void sweep_past(double t, msn_kin *k, msn_point *tg)
{
    *k = kin_level();
    k->alpha = -0.5 + SWEEP_RATE * t;
    k->alpha_dot = SWEEP_RATE;
    k->epsilon = nod_rate * t, k->epsilon_dot = nod_rate;
    memset(tg, 0, sizeof *tg);
    tg->pos[0] = 5.8 + X_AHEAD, tg->pos[1] = 300.0, tg->pos[2] = 0.4;
}

static void test_closest_approach(void **state)
{
    (void)state;
    msn_radar_params p;
    msn_radar_params_default(&p);
    nod_rate = 0.01;
    for (double t = 0.1; t < 1.0; t += 0.15) {
        msn_kin k;
        msn_point tg;
        msn_los l, lm, lp;
        const double h = 1e-6;
        sweep_past(t, &k, &tg), msn_los_eval(&k, &tg, &l);
        sweep_past(t - h, &k, &tg), msn_los_eval(&k, &tg, &lm);
        sweep_past(t + h, &k, &tg), msn_los_eval(&k, &tg, &lp);
        const double fd = (cos(lp.off_boresight) - cos(lm.off_boresight)) / (2 * h);
        print_message("  t %.2f: beam_closing %.9e, difference %.9e\n", t, l.beam_closing, fd);
        assert_true(fabs(l.beam_closing - fd) <= 1e-6 * fabs(fd) + 1e-12);
    }
    nod_rate = 0.0;
    const double t_c = (atan(300.0 / X_AHEAD) + 0.5) / SWEEP_RATE;
    assert_true(root_at(&p, sweep_past, MSN_ROOT_APPROACH, 0.2) > 0); /* closing */
    const double b = bisect(&p, sweep_past, MSN_ROOT_APPROACH, 0.2, 0.8);
    print_message("  closest approach at %.12f s (analytic %.12f)\n", b, t_c);
    assert_true(fabs(b - t_c) < 1e-9);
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
        cmocka_unit_test(test_closest_approach),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
