/* Target tracks: continuity of position and velocity at every join; velocity and acceleration
 * against central differences of position and velocity; each kind against an independent
 * property (a full-circle turn returns to its start, a break turn ends on the commanded
 * heading at the commanded load factor, a weave's position is the quadrature of its velocity,
 * a waypoint spline passes through its points with continuous acceleration); and bad
 * parameters rejected with the field named. */
#include "mission/msn_target.h"
#include "mission_test_util.h"

static msn_target tg; /* large: keep it off the stack */

static double dist(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

/* An aircraft at 4 km altitude, 250 m/s north-east-ish, flying every segment kind in turn. */
static void mixed_track(msn_target_params *p)
{
    msn_target_params_default(p);
    p->cls = MSN_TARGET_AIRCRAFT;
    p->pos0[0] = 30000, p->pos0[1] = 2000, p->pos0[2] = -4000;
    p->vel0[0] = 200, p->vel0[1] = 150, p->vel0[2] = -5;
    msn_segment *s = p->segments;
    s[0].kind = MSN_SEG_STRAIGHT, s[0].duration = 10;
    s[1].kind = MSN_SEG_TURN, s[1].duration = 20, s[1].turn_rate = 3 * DEG;
    s[2].kind = MSN_SEG_WEAVE, s[2].duration = 35, s[2].weave_amplitude = 25 * DEG,
    s[2].weave_period = 20;
    s[3].kind = MSN_SEG_WAYPOINTS, s[3].n_waypoints = 3;
    /* waypoints relative to where segment 3 starts are unknown here: place them far ahead */
    double w[3][3] = {{45000, 20000, -4200}, {52000, 22000, -4500}, {58000, 18000, -4300}};
    memcpy(s[3].waypoints, w, sizeof w);
    s[3].speed = 260;
    s[4].kind = MSN_SEG_EVASIVE, s[4].start_time = 200, s[4].load_factor = 7,
    s[4].heading_change = -120 * DEG;
    s[5].kind = MSN_SEG_TURN, s[5].duration = 15, s[5].turn_rate = -2 * DEG;
    p->n_segments = 6;
}

static void test_joins_continuous(void **state)
{
    (void)state;
    msn_target_params p;
    char err[200] = "";
    mixed_track(&p);
    int rc = msn_target_init(&tg, &p, err, sizeof err);
    if (rc) print_message("  %s\n", err);
    assert_int_equal(rc, 0);
    const int nj = msn_target_n_joins(&tg);
    print_message("  %d pieces, %d joins\n", tg.n_pieces, nj);
    assert_int_equal(tg.n_pieces, 7); /* six segments and the straight gap before t = 200 */
    for (int j = 0; j < nj; j++) {
        const double t = msn_target_join_time(&tg, j), d = 1e-6;
        msn_point L, R;
        msn_target_eval(&tg, t - d, &L);
        msn_target_eval(&tg, t + d, &R);
        /* extrapolated over 2 us with the left velocity the position misses by |a| (2d)^2 / 2
         * < 1e-9 m (|a| < 100 m/s^2) plus rounding (1e-16 x 6e4 m): 1e-6 m holds only if the
         * position is continuous; the velocity moves by |a| 2d < 2e-4 m/s */
        double ext[3];
        for (int k = 0; k < 3; k++)
            ext[k] = L.pos[k] + 2 * d * L.vel[k];
        print_message("  join %d at %.4f s: dpos %.2e m, dvel %.2e m/s\n", j, t, dist(ext, R.pos),
                      dist(L.vel, R.vel));
        assert_true(dist(ext, R.pos) < 1e-6);
        assert_true(dist(L.vel, R.vel) < 2e-4);
    }
    assert_true(fabs(msn_target_join_time(&tg, 5) - 200.0) < 1e-12); /* the timed evasive */
}

/* Central differences with h = 1e-3 s, away from joins: error h^2/6 |x'''|, with jerk below
 * 50 m/s^3 on these tracks, < 1e-5; rounding 1e-16 |x| / h ~ 1e-8 m/s for |x| ~ 6e4 m. */
static void test_derivatives(void **state)
{
    (void)state;
    msn_target_params p;
    mixed_track(&p);
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    const double h = 1e-3;
    int n = 0;
    for (double t = -5; t < 300; t += 0.37) {
        int near = 0;
        for (int j = 0; j < msn_target_n_joins(&tg); j++)
            if (fabs(t - msn_target_join_time(&tg, j)) < 2 * h) near = 1;
        if (near) continue;
        msn_point a, b, c;
        msn_target_eval(&tg, t - h, &a);
        msn_target_eval(&tg, t, &b);
        msn_target_eval(&tg, t + h, &c);
        for (int k = 0; k < 3; k++) {
            assert_true(fabs((c.pos[k] - a.pos[k]) / (2 * h) - b.vel[k]) < 1e-5);
            assert_true(fabs((c.vel[k] - a.vel[k]) / (2 * h) - b.acc[k]) < 1e-5);
        }
        assert_true(msn_load_factor(b.acc) <= 9.0 + 1e-9);
        n++;
    }
    print_message("  %d instants checked\n", n);
}

static void one_segment(msn_target_params *p, msn_segment_kind kind)
{
    msn_target_params_default(p);
    p->cls = MSN_TARGET_AIRCRAFT;
    p->pos0[2] = -3000;
    p->vel0[0] = 240;
    p->n_segments = 1;
    p->segments[0].kind = kind;
}

static void test_kinds_independent(void **state)
{
    (void)state;
    msn_target_params p;
    msn_point o;
    /* a turn through 360 deg at 6 deg/s returns to its start with its start velocity */
    one_segment(&p, MSN_SEG_TURN);
    p.segments[0].turn_rate = 6 * DEG, p.segments[0].duration = 60;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    msn_target_eval(&tg, 60, &o);
    assert_true(dist(o.pos, p.pos0) < 1e-6 && dist(o.vel, p.vel0) < 1e-9);
    msn_target_eval(&tg, 15, &o); /* a quarter: radius V / w to the right (east) */
    const double R = 240 / (6 * DEG);
    assert_true(fabs(o.pos[0] - R) < 1e-6 && fabs(o.pos[1] - R) < 1e-6);
    /* a 7 g break to the left through 120 deg: ends heading 120 deg left, n = 7 on the way */
    one_segment(&p, MSN_SEG_EVASIVE);
    p.segments[0].load_factor = 7, p.segments[0].heading_change = -120 * DEG;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    const double T = 120 * DEG / (9.80665 * sqrt(48.0) / 240);
    assert_true(fabs(tg.pieces[0].t1 - T) < 1e-12);
    msn_target_eval(&tg, T / 2, &o);
    assert_true(fabs(msn_load_factor(o.acc) - 7.0) < 1e-12);
    msn_target_eval(&tg, T + 5, &o);
    assert_true(fabs(atan2(o.vel[1], o.vel[0]) + 120 * DEG) < 1e-12);
    /* a weave: heading chi0 + A sin(2 pi t / P); position = Simpson quadrature of velocity
     * (2000 intervals over 50 s: error ~ (h^4/180) |x^(5)| ~ 1e-8 m) */
    one_segment(&p, MSN_SEG_WEAVE);
    p.segments[0].weave_amplitude = 40 * DEG, p.segments[0].weave_period = 16;
    p.segments[0].duration = 50;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    double q[3] = {0, 0, 0};
    const int N = 2000;
    for (int i = 0; i <= N; i++) {
        msn_target_eval(&tg, 50.0 * i / N, &o);
        double w = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
        for (int k = 0; k < 3; k++)
            q[k] += w * o.vel[k] * (50.0 / N) / 3;
        double chi = 40 * DEG * sin(2 * 3.14159265358979 * (50.0 * i / N) / 16);
        assert_true(fabs(atan2(o.vel[1], o.vel[0]) - chi) < 1e-12);
    }
    msn_target_eval(&tg, 50, &o);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(p.pos0[k] + q[k] - o.pos[k]) < 1e-6);
    /* waypoints: through every point, acceleration continuous at the interior knots */
    one_segment(&p, MSN_SEG_WAYPOINTS);
    double w[4][3] = {
        {5000, 1000, -3000}, {9000, 4000, -3200}, {12000, 3000, -3100}, {15000, 6000, -3000}};
    memcpy(p.segments[0].waypoints, w, sizeof w);
    p.segments[0].n_waypoints = 4;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    const msn_target_piece *pc = &tg.pieces[0];
    for (int i = 1; i < pc->n_knots; i++) {
        msn_target_eval(&tg, pc->knot_t[i], &o);
        assert_true(dist(o.pos, w[i - 1]) < 1e-6);
        if (i < pc->n_knots - 1) {
            msn_point L, Rr;
            msn_target_eval(&tg, pc->knot_t[i] - 1e-7, &L);
            msn_target_eval(&tg, pc->knot_t[i] + 1e-7, &Rr);
            /* jerk is piecewise constant, < 10 m/s^3: a C2 join moves a by < 1e-5 m/s^2 */
            assert_true(dist(L.acc, Rr.acc) < 1e-5);
        }
    }
    /* a fixed ground point stays put */
    msn_target_params_default(&p);
    p.pos0[0] = 12000;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0);
    msn_target_eval(&tg, 1234.5, &o);
    assert_true(o.pos[0] == 12000 && o.vel[0] == 0 && o.acc[2] == 0);
}

static void expect_bad(const msn_target_params *p, const char *field)
{
    char err[200] = "";
    assert_true(msn_target_init(&tg, p, err, sizeof err) < 0);
    assert_field(err, field);
}

static void test_bad_parameters(void **state)
{
    (void)state;
    msn_target_params p;
    one_segment(&p, MSN_SEG_WAYPOINTS);
    p.segments[0].n_waypoints = 1; /* a waypoint list of one point */
    p.segments[0].waypoints[0][0] = 5000;
    expect_bad(&p, "target.segments[0].n_waypoints");
    one_segment(&p, MSN_SEG_EVASIVE);
    p.segments[0].load_factor = 12, p.segments[0].heading_change = 90 * DEG;
    expect_bad(&p, "target.segments[0].load_factor"); /* 12 g: beyond an aircraft */
    p.cls = MSN_TARGET_MISSILE;
    assert_int_equal(msn_target_init(&tg, &p, NULL, 0), 0); /* a missile can */
    one_segment(&p, MSN_SEG_TURN);
    p.segments[0].turn_rate = 30 * DEG,
    p.segments[0].duration = 5; /* 240 m/s at 30 deg/s: 12.6 g */
    expect_bad(&p, "target.segments[0].turn_rate");
    one_segment(&p, MSN_SEG_STRAIGHT);
    p.segments[0].duration = -3;
    expect_bad(&p, "target.segments[0].duration");
    one_segment(&p, MSN_SEG_WEAVE);
    p.segments[0].duration = 10, p.segments[0].weave_period = 10,
    p.segments[0].weave_amplitude = 100 * DEG;
    expect_bad(&p, "target.segments[0].weave_amplitude");
    mixed_track(&p);
    p.segments[4].start_time = 50; /* before the end of the waypoints */
    expect_bad(&p, "target.segments[4].start_time");
    msn_target_params_default(&p);
    p.vel0[0] = 60; /* a ground vehicle at 216 km/h */
    expect_bad(&p, "target.velocity");
    one_segment(&p, MSN_SEG_WAYPOINTS);
    p.segments[0].n_waypoints = 2; /* a hairpin at 240 m/s: 3 km out, back past the start */
    double w[2][3] = {{3000, 0, -3000}, {-2000, 200, -3000}};
    memcpy(p.segments[0].waypoints, w, sizeof w);
    expect_bad(&p, "target.segments[0].waypoints");
    /* the name parsers for the scene loader */
    char err[200] = "";
    msn_segment_kind kind;
    msn_target_class cls;
    assert_int_equal(msn_segment_kind_parse("Evasive", "k", &kind, err, sizeof err), 0);
    assert_int_equal(kind, MSN_SEG_EVASIVE);
    assert_int_equal(msn_target_class_parse("missile", "c", &cls, err, sizeof err), 0);
    assert_int_equal(cls, MSN_TARGET_MISSILE);
    assert_true(msn_segment_kind_parse("loop", "target.segments[3].kind", &kind, err, sizeof err) <
                0);
    assert_field(err, "target.segments[3].kind");
    assert_true(msn_target_class_parse("ship", "target.class", &cls, err, sizeof err) < 0);
    assert_field(err, "target.class");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_joins_continuous),
        cmocka_unit_test(test_derivatives),
        cmocka_unit_test(test_kinds_independent),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
