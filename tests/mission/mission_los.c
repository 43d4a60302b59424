/* Line of sight: the angles against hand-worked geometry (ahead, abeam, above, behind, and
 * with the aircraft pitched and banked), the antenna's own transform chain R_NB Rz(alpha)
 * Ry(epsilon) e_x built from elementary rotations, and the rates against central differences
 * of the angles along a moving, rotating geometry. */
#include "mission/msn_radar.h"
#include "mission_test_util.h"

#define MSN_PI_T 3.14159265358979323846

/* A target at scanner-relative offset rel (in N) from a level aircraft at the origin. */
static msn_los los_of(const msn_kin *k, const double rel_from_scanner_N[3])
{
    double R[9], rS[3];
    r_nb(k->psi, k->theta, k->phi, R);
    mat_vec(R, k->r_S, rS);
    msn_point tg = {{0}, {0}, {0}};
    for (int i = 0; i < 3; i++)
        tg.pos[i] = k->pos[i] + rS[i] + rel_from_scanner_N[i];
    msn_los l;
    msn_los_eval(k, &tg, &l);
    return l;
}

/* Exact values: atan2 of exact components; 1e-12 rad covers the rounding of R_NB. */
static void expect(msn_los l, double az_deg, double el_deg, double range)
{
    print_message("  az %.9f el %.9f range %.6f\n", l.azimuth / DEG, l.elevation / DEG, l.range);
    /* on the vertical the azimuth is undefined (rounding decides it): not checked there */
    if (fabs(el_deg) != 90 && fabs(az_deg) == 180)
        assert_true(fabs(fabs(l.azimuth) - MSN_PI_T) < 1e-12);
    else if (fabs(el_deg) != 90)
        assert_true(fabs(l.azimuth - az_deg * DEG) < 1e-12);
    assert_true(fabs(l.elevation - el_deg * DEG) < 1e-12);
    assert_true(fabs(l.range - range) < 1e-9 * range);
}

static void test_level_cardinal(void **state)
{
    (void)state;
    msn_kin k = kin_level();
    expect(los_of(&k, (double[3]){10000, 0, 0}), 0, 0, 10000);  /* straight ahead */
    expect(los_of(&k, (double[3]){0, 3000, 0}), 90, 0, 3000);   /* abeam right */
    expect(los_of(&k, (double[3]){0, -3000, 0}), -90, 0, 3000); /* abeam left */
    expect(los_of(&k, (double[3]){-1000, 0, 0}), 180, 0, 1000); /* behind */
    expect(los_of(&k, (double[3]){0, 0, -2000}), 0, 90, 2000);  /* straight above */
    expect(los_of(&k, (double[3]){0, 0, 2000}), 0, -90, 2000);  /* straight below */
    expect(los_of(&k, (double[3]){1000, 1000, 0}), 45, 0, 1000 * sqrt(2.0));
    /* 30 deg up at 45 deg right: horizontal 1000, height 1000 tan 30 */
    expect(los_of(&k, (double[3]){1000 / sqrt(2.0), 1000 / sqrt(2.0), -1000 * tan(30 * DEG)}), 45,
           30, 1000 / cos(30 * DEG));
}

static void test_attitude_by_hand(void **state)
{
    (void)state;
    msn_kin k = kin_level();
    /* heading east: a target due north is 90 deg to the left */
    k.psi = 90 * DEG;
    expect(los_of(&k, (double[3]){5000, 0, 0}), -90, 0, 5000);
    /* pitched up 30 deg: a target on the horizon ahead is 30 deg below the nose */
    k = kin_level();
    k.theta = 30 * DEG;
    expect(los_of(&k, (double[3]){5000, 0, 0}), 0, -30, 5000);
    /* banked 90 deg right: the right wing points down, the floor to the west; a target above
     * the aircraft is off the left wing (-Y_B), a target to the west is below (+Z_B) */
    k = kin_level();
    k.phi = 90 * DEG;
    expect(los_of(&k, (double[3]){0, 0, -4000}), -90, 0, 4000);
    expect(los_of(&k, (double[3]){0, -4000, 0}), 0, -90, 4000);
    /* the scanner offset matters: a target on the aircraft's CG axis 100 m ahead of the CG
     * is at (94.2, 0, -0.4) from the scanner, elevation atan(0.4 / 94.2) up */
    k = kin_level();
    msn_point tg = {{100, 0, 0}, {0}, {0}};
    msn_los l;
    msn_los_eval(&k, &tg, &l);
    assert_true(fabs(l.elevation - atan2(0.4, 94.2)) < 1e-14);
    assert_true(fabs(l.range - hypot(94.2, 0.4)) < 1e-12);
}

/* With alpha, epsilon at the line-of-sight angles, the boresight R_NB Rz(alpha) Ry(epsilon)
 * e_x (elementary rotations, written independently) is the unit line of sight in N; offset
 * by known angles, the off-boresight angle is the hand-worked one. 1e-12 covers rounding. */
static void test_transform_chain(void **state)
{
    (void)state;
    uint64_t s = 7;
    for (int n = 0; n < 500; n++) {
        msn_kin k = kin_level();
        k.psi = rnd(&s, -MSN_PI_T, MSN_PI_T);
        k.theta = rnd(&s, -80 * DEG, 80 * DEG);
        k.phi = rnd(&s, -MSN_PI_T, MSN_PI_T);
        for (int i = 0; i < 3; i++)
            k.pos[i] = rnd(&s, -5e3, 5e3);
        msn_point tg = {{rnd(&s, -2e4, 2e4), rnd(&s, -2e4, 2e4), rnd(&s, -1e4, 1e4)}, {0}, {0}};
        msn_los l;
        msn_los_eval(&k, &tg, &l);
        double R[9], Z[9], Y[9], T[9], RA[9];
        r_nb(k.psi, k.theta, k.phi, R);
        rot(2, l.azimuth, Z), rot(1, l.elevation, Y);
        mat_mul(R, Z, T);
        mat_mul(T, Y, RA);
        double bN[3] = {RA[0], RA[3], RA[6]}, rS[3], dN[3];
        mat_vec(R, k.r_S, rS);
        for (int i = 0; i < 3; i++)
            dN[i] = tg.pos[i] - k.pos[i] - rS[i];
        double r = sqrt(dN[0] * dN[0] + dN[1] * dN[1] + dN[2] * dN[2]);
        for (int i = 0; i < 3; i++)
            assert_true(fabs(bN[i] - dN[i] / r) < 1e-12);
        k.alpha = l.azimuth, k.epsilon = l.elevation;
        msn_los_eval(&k, &tg, &l);
        assert_true(l.off_boresight < 1e-7); /* atan2(|b x d|, b.d): |b x d| / r ~ 1e-16 */
    }
    /* target straight ahead, boresight 3 deg right and 4 deg up: cos angle = cos 3 cos 4 */
    msn_kin k = kin_level();
    k.alpha = 3 * DEG, k.epsilon = 4 * DEG;
    msn_los l = los_of(&k, (double[3]){8000, 0, 0});
    assert_true(fabs(l.off_boresight - acos(cos(3 * DEG) * cos(4 * DEG))) < 1e-12);
}

/* The rates are derivatives along the motion: positions linear in t, Cardan angles along
 * eta' = W(eta) omega. A central difference with h = 1e-4 s has truncation error h^2/6 f'''
 * ~ 1e-9 rad/s here; 1e-7 leaves room for rounding (1e-16 / h ~ 1e-12). */
static void test_rates_finite_difference(void **state)
{
    (void)state;
    uint64_t s = 11;
    int checked = 0;
    for (int n = 0; n < 400; n++) {
        msn_kin k = kin_level();
        k.psi = rnd(&s, -MSN_PI_T, MSN_PI_T);
        k.theta = rnd(&s, -60 * DEG, 60 * DEG);
        k.phi = rnd(&s, -80 * DEG, 80 * DEG);
        for (int i = 0; i < 3; i++) {
            k.pos[i] = rnd(&s, -1e3, 1e3);
            k.vel[i] = rnd(&s, -300, 300);
            k.pqr[i] = rnd(&s, -0.5, 0.5);
        }
        msn_point tg = {{rnd(&s, -3e3, 3e3), rnd(&s, -3e3, 3e3), rnd(&s, -2e3, 2e3)},
                        {rnd(&s, -400, 400), rnd(&s, -400, 400), rnd(&s, -100, 100)},
                        {0}};
        msn_los l0;
        msn_los_eval(&k, &tg, &l0);
        if (fabs(l0.elevation) > 80 * DEG || l0.range < 200 ||
            fabs(fabs(l0.azimuth) - MSN_PI_T) < 0.1)
            continue; /* near the vertical or the azimuth wrap a difference quotient misleads */
        const double p = k.pqr[0], q = k.pqr[1], r = k.pqr[2], sp = sin(k.phi), cp = cos(k.phi),
                     tt = tan(k.theta), ct = cos(k.theta);
        const double eta_dot[3] = {p + (q * sp + r * cp) * tt, q * cp - r * sp,
                                   (q * sp + r * cp) / ct};
        const double h = 1e-4;
        msn_los lp, lm;
        for (int sign = -1; sign <= 1; sign += 2) {
            msn_kin kk = k;
            msn_point tt2 = tg;
            kk.phi += sign * h * eta_dot[0], kk.theta += sign * h * eta_dot[1],
                kk.psi += sign * h * eta_dot[2];
            for (int i = 0; i < 3; i++)
                kk.pos[i] += sign * h * k.vel[i], tt2.pos[i] += sign * h * tg.vel[i];
            msn_los_eval(&kk, &tt2, sign > 0 ? &lp : &lm);
        }
        double az_fd = (lp.azimuth - lm.azimuth) / (2 * h),
               el_fd = (lp.elevation - lm.elevation) / (2 * h);
        double r_fd = (lp.range - lm.range) / (2 * h);
        assert_true(fabs(az_fd - l0.azimuth_rate) < 1e-7 * (1 + fabs(az_fd)));
        assert_true(fabs(el_fd - l0.elevation_rate) < 1e-7 * (1 + fabs(el_fd)));
        assert_true(fabs(r_fd - l0.range_rate) < 1e-6 * (1 + fabs(r_fd)));
        checked++;
    }
    print_message("  %d geometries checked\n", checked);
    assert_true(checked > 200);
}

/* Flow angles by hand: a level aircraft heading north moving (250, 25, 0) has the air coming
 * from the right at asin(25 / |v|); pitched up 5 deg in level flight it has 5 deg of angle of
 * attack; a velocity along the nose has neither (1e-15: rounding). */
static void test_flow_angles(void **state)
{
    (void)state;
    msn_kin k = kin_level();
    double beta, aoa;
    k.vel[0] = 250, k.vel[1] = 25;
    msn_kin_flow_angles(&k, &beta, &aoa);
    assert_true(fabs(beta - asin(25 / hypot(250, 25))) < 1e-15 && fabs(aoa) < 1e-15);
    k = kin_level();
    k.vel[0] = 250, k.theta = 5 * DEG;
    msn_kin_flow_angles(&k, &beta, &aoa);
    assert_true(fabs(beta) < 1e-15 && fabs(aoa - 5 * DEG) < 1e-15);
    k = kin_level();
    k.psi = 40 * DEG, k.theta = 10 * DEG, k.phi = 70 * DEG;
    double R[9], ex[3] = {300, 0, 0};
    r_nb(k.psi, k.theta, k.phi, R);
    mat_vec(R, ex, k.vel);
    msn_kin_flow_angles(&k, &beta, &aoa);
    assert_true(fabs(beta) < 1e-15 && fabs(aoa) < 1e-15);
    msn_kin_flow_angles(&k, NULL, NULL); /* both outputs may be NULL */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_level_cardinal),  cmocka_unit_test(test_attitude_by_hand),
        cmocka_unit_test(test_transform_chain), cmocka_unit_test(test_rates_finite_difference),
        cmocka_unit_test(test_flow_angles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
