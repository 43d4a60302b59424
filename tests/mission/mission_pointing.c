/* Scanner pointing demand: the blend at a switch keeps angle and rate continuous (the new
 * memory at the switch gives exactly the old demand); the rate is the derivative of the angle
 * (central differences) through the blend; the scan ramp-in from rest stays within
 * 0.5 rate_max + the scan's own peak rate and within accel_max; a tracking goal is reached
 * (after the blend the demand is the line of sight); bad scans are rejected by field. */
#include "mission/msn_pointing.h"
#include "mission_test_util.h"

static void los_at(double t, msn_los *l)
{
    memset(l, 0, sizeof *l);
    /* a line of sight drifting smoothly: azimuth 20 deg + 3 deg/s, elevation -5 deg + sin */
    l->azimuth = 20 * DEG + 3 * DEG * t;
    l->azimuth_rate = 3 * DEG;
    l->elevation = -5 * DEG + 2 * DEG * sin(0.7 * t);
    l->elevation_rate = 2 * DEG * 0.7 * cos(0.7 * t);
}

static void eval_at(const msn_pointing_params *p, const msn_pointing_memory *m, double t,
                    double a[2], double r[2])
{
    msn_los l;
    los_at(t, &l);
    msn_pointing_eval(p, m, t, NULL, &l, a, r); /* no aircraft: the scan in S */
}

/* Central difference h = 1e-5 s: truncation h^2/6 |d'''| (< 1e3 rad/s^3 in a 0.4 s blend) is
 * < 2e-8; rounding 1e-16 / h = 1e-11. */
static double rate_error(const msn_pointing_params *p, const msn_pointing_memory *m, double t)
{
    const double h = 1e-5;
    double ap[2], am[2], a[2], r[2], rr[2];
    eval_at(p, m, t + h, ap, rr);
    eval_at(p, m, t - h, am, rr);
    eval_at(p, m, t, a, r);
    return fmax(fabs((ap[0] - am[0]) / (2 * h) - r[0]), fabs((ap[1] - am[1]) / (2 * h) - r[1]));
}

static void test_scan_ramp_in_and_switches(void **state)
{
    (void)state;
    msn_pointing_params p;
    msn_pointing_params_default(&p);
    char err[160] = "";
    assert_int_equal(msn_pointing_params_check(&p, err, sizeof err), 0);
    msn_pointing_memory m = {0};
    const double rest[2] = {0, 0}, zero[2] = {0, 0};
    msn_pointing_enter(&p, MSN_PHASE_SEARCH, 0, rest, zero, NULL, NULL, &m);
    print_message("  ramp-in blend %.3f s azimuth, %.3f s elevation\n", m.T[0], m.T[1]);
    double scan_peak[2], worst_fd = 0, worst_acc[2] = {0, 0}, worst_rate[2] = {0, 0};
    for (int a = 0; a < 2; a++)
        scan_peak[a] = p.scan[a].amplitude * 2 * 3.14159265358979 * p.scan[a].frequency;
    double a0[2], r0[2];
    eval_at(&p, &m, 0, a0, r0);
    assert_true(a0[0] == 0 && a0[1] == 0 && r0[0] == 0 && r0[1] == 0); /* starts at rest */
    const double dt = 1e-3;
    double r_prev[2] = {0, 0};
    for (double t = 0; t < 20; t += dt) {
        double a[2], r[2];
        eval_at(&p, &m, t, a, r);
        for (int k = 0; k < 2; k++) {
            worst_rate[k] = fmax(worst_rate[k], fabs(r[k]) - scan_peak[k]);
            if (t > 0) worst_acc[k] = fmax(worst_acc[k], fabs(r[k] - r_prev[k]) / dt);
            r_prev[k] = r[k];
        }
        worst_fd = fmax(worst_fd, rate_error(&p, &m, t));
    }
    /* the blend adds at most rate_max / 2 to the scan's own peak rate; the acceleration of
     * the blend is at most accel_max / 2, that of the scan A w^2 (2.4 and 1.7 rad/s^2) */
    print_message("  excess rate %.2f %.2f deg/s, peak acceleration %.2f %.2f rad/s^2, fd %.1e\n",
                  worst_rate[0] / DEG, worst_rate[1] / DEG, worst_acc[0], worst_acc[1], worst_fd);
    for (int k = 0; k < 2; k++) {
        assert_true(worst_rate[k] <= 0.5 * p.rate_max);
        double w = 2 * 3.14159265358979 * p.scan[k].frequency;
        assert_true(worst_acc[k] <= 0.5 * p.accel_max + p.scan[k].amplitude * w * w + 0.1);
    }
    assert_true(worst_fd < 1e-6);
    /* switch SEARCH -> TRACK at t = 7.3 s, TRACK -> ORBIT at 9.1 s: at each switch the new
     * memory reproduces the old demand exactly (the blend starts at b = 0, h = a0, h' = r0) */
    const double t_sw[2] = {7.3, 9.1};
    const msn_phase to[2] = {MSN_PHASE_TRACK, MSN_PHASE_ORBIT};
    for (int i = 0; i < 2; i++) {
        double a[2], r[2], a2[2], r2[2];
        eval_at(&p, &m, t_sw[i], a, r);
        msn_los l;
        los_at(t_sw[i], &l);
        msn_pointing_enter(&p, to[i], t_sw[i], a, r, NULL, &l, &m);
        eval_at(&p, &m, t_sw[i], a2, r2);
        for (int k = 0; k < 2; k++)
            assert_true(fabs(a2[k] - a[k]) < 1e-15 && fabs(r2[k] - r[k]) < 1e-15);
        for (double t = t_sw[i] + 2e-5; t < t_sw[i] + 1.8; t += 0.01)
            assert_true(rate_error(&p, &m, t) < 1e-6);
        if (i == 0) { /* TRACK -> PURSUIT keeps the memory: the goal is the same */
            msn_pointing_memory before = m;
            msn_pointing_enter(&p, MSN_PHASE_PURSUIT, t_sw[0] + 0.1, a, r, NULL, &l, &m);
            assert_memory_equal(&before, &m, sizeof m);
        }
        if (i == 0) { /* after the blend the demand is the line of sight itself */
            double tt = t_sw[0] + fmax(m.T[0], m.T[1]) + 0.01;
            eval_at(&p, &m, tt, a, r);
            los_at(tt, &l);
            assert_true(a[0] == l.azimuth && a[1] == l.elevation);
            assert_true(r[0] == l.azimuth_rate && r[1] == l.elevation_rate);
        }
    }
}

/* The stabilised scan: in level flight (any heading, any yaw rate) it equals the scan in S;
 * banked and pitched, the boresight at its joint angles (R_NB Rz(alpha) Ry(epsilon) e_x from
 * elementary rotations) has the scan's elevation above the horizon and its azimuth from the
 * heading (1e-12: rounding); its joint rates are central differences (h = 1e-5 s, truncation
 * ~h^2 times the third derivative, < 1e-8) along a rotating aircraft (Cardan angles along
 * eta' = W omega). */
static void test_stabilised(void **state)
{
    (void)state;
    uint64_t s = 5;
    for (int n = 0; n < 300; n++) {
        msn_kin k = kin_level();
        k.psi = rnd(&s, -3, 3), k.pqr[2] = rnd(&s, -0.3, 0.3);
        const double az = rnd(&s, -55, 55) * DEG, el = rnd(&s, -10, 10) * DEG;
        const double azd = rnd(&s, -1.5, 1.5), eld = rnd(&s, -0.2, 0.2);
        double a[2], r[2];
        msn_pointing_level_to_joint(&k, az, el, azd, eld, a, r);
        assert_true(fabs(a[0] - az) < 1e-12 && fabs(a[1] - el) < 1e-12);
        assert_true(fabs(r[0] - azd) < 1e-9 && fabs(r[1] - eld) < 1e-9);
        k.theta = rnd(&s, -20, 20) * DEG, k.phi = rnd(&s, -70, 70) * DEG;
        for (int i = 0; i < 3; i++)
            k.pqr[i] = rnd(&s, -0.4, 0.4), k.vel[i] = rnd(&s, -300, 300);
        msn_pointing_level_to_joint(&k, az, el, azd, eld, a, r);
        double R[9], Z[9], Y[9], T[9], RA[9];
        r_nb(k.psi, k.theta, k.phi, R);
        rot(2, a[0], Z), rot(1, a[1], Y);
        mat_mul(R, Z, T);
        mat_mul(T, Y, RA);
        const double b[3] = {RA[0], RA[3], RA[6]};
        assert_true(fabs(-asin(b[2]) - el) < 1e-12);
        assert_true(fabs(remainder(atan2(b[1], b[0]) - k.psi - az, 2 * 3.14159265358979323846)) <
                    1e-12);
        const double sp = sin(k.phi), cp = cos(k.phi), tt = tan(k.theta), ct = cos(k.theta);
        const double p = k.pqr[0], q = k.pqr[1], rr = k.pqr[2];
        const double eta_dot[3] = {p + (q * sp + rr * cp) * tt, q * cp - rr * sp,
                                   (q * sp + rr * cp) / ct};
        const double h = 1e-5;
        double ap[2], am[2], dummy[2];
        for (int sg = -1; sg <= 1; sg += 2) {
            msn_kin kk = k;
            kk.phi += sg * h * eta_dot[0], kk.theta += sg * h * eta_dot[1],
                kk.psi += sg * h * eta_dot[2];
            msn_pointing_level_to_joint(&kk, az + sg * h * azd, el + sg * h * eld, azd, eld,
                                        sg > 0 ? ap : am, dummy);
        }
        for (int i = 0; i < 2; i++)
            assert_true(fabs((ap[i] - am[i]) / (2 * h) - r[i]) < 1e-6);
    }
}

static void expect_bad(msn_pointing_params p, const char *field)
{
    char err[160] = "";
    assert_true(msn_pointing_params_check(&p, err, sizeof err) < 0);
    assert_field(err, field);
}

static void test_bad_parameters(void **state)
{
    (void)state;
    msn_pointing_params p, q;
    msn_pointing_params_default(&p);
    q = p, q.scan[0].amplitude = 70 * DEG, expect_bad(q, "pointing.azimuth.amplitude");
    q = p, q.scan[1].center = 55 * DEG, expect_bad(q, "pointing.elevation.amplitude");
    q = p, q.scan[0].frequency = 0.5, expect_bad(q, "pointing.azimuth.frequency"); /* 173 deg/s */
    q = p, q.blend_min = 0, expect_bad(q, "pointing.blend_min");
    q = p, q.rate_max = -1, expect_bad(q, "servo.azimuth.rate_max");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scan_ramp_in_and_switches),
        cmocka_unit_test(test_stabilised),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
