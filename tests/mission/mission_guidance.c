/* Guidance: the virtual aircraft integrated by RK4 over a sampled envelope (every phase,
 * targets all round, speeds, banks and headings at the start, phase switches at random
 * instants) stays inside its bounds at every step: |bank| <= bank_max, |bank rate| <=
 * roll_rate_max, |gamma| <= gamma_max, |gamma rate| <= gamma_rate_max, load factor of the
 * acceleration demand <= n_max; the demand is self-consistent (v_d, a_d, eta_d', eta_d'' are
 * central differences of x_d, v_d, eta_d, eta_d' along the integrated trajectory), has zero
 * sideslip (the nose R_NB(eta_d) e_x is along v_d), is continuous through phase switches; ORBIT
 * flies a level circle of the set radius; TRACK turns the velocity onto the target's bearing. */
#include <stdio.h>

#include "mission/msn_guidance.h"
#include "mission/msn_target.h"
#include "guidance_rk4.h"
#include "mission_test_util.h"

#define DT 0.01

static void rk4(const msn_guidance_params *p, const msn_guidance_memory *m, double t, double *gs,
                const msn_target *tg)
{
    guidance_rk4(p, m, t, gs, tg, DT);
}

static void demand_at(const msn_guidance_params *p, const msn_guidance_memory *m, double t,
                      const double *gs, const msn_target *tg, msn_flight_demand *fd)
{
    msn_point pt;
    msn_target_eval(tg, t, &pt);
    msn_guidance_eval(p, m, t, gs, &pt, NULL, fd);
}

static void test_envelope_bounds(void **state)
{
    (void)state;
    msn_guidance_params p;
    msn_guidance_params_default(&p);
    char err[200] = "";
    assert_int_equal(msn_guidance_params_check(&p, err, sizeof err), 0);
    uint64_t s = 3;
    double n_peak = 0, phi_peak = 0, p_peak = 0, fd_err = 0;
    static msn_target tg;
    for (int run = 0; run < 40; run++) {
        msn_target_params tp;
        msn_target_params_default(&tp);
        tp.cls = MSN_TARGET_AIRCRAFT;
        double b = rnd(&s, -3.14159, 3.14159), r = rnd(&s, 2e3, 3e4);
        tp.pos0[0] = r * cos(b), tp.pos0[1] = r * sin(b), tp.pos0[2] = rnd(&s, -9000, -200);
        tp.vel0[0] = rnd(&s, -250, 250), tp.vel0[1] = rnd(&s, -250, 250);
        tp.n_segments = 1;
        tp.segments[0].kind = MSN_SEG_TURN, tp.segments[0].duration = 200;
        tp.segments[0].turn_rate = rnd(&s, -4, 4) * DEG;
        assert_int_equal(msn_target_init(&tg, &tp, err, sizeof err), 0);
        msn_kin k = kin_level();
        k.pos[2] = rnd(&s, -8000, -1000);
        double V = rnd(&s, 120, 350), chi = rnd(&s, -3.14, 3.14);
        k.vel[0] = V * cos(chi), k.vel[1] = V * sin(chi);
        k.phi = rnd(&s, -60, 60) * DEG;
        double gs[MSN_GS_COUNT];
        msn_guidance_init(&p, &k, gs);
        msn_guidance_memory m;
        msn_point pt;
        msn_target_eval(&tg, 0, &pt);
        msn_guidance_enter(&p, (msn_phase)(run % MSN_PHASE_COUNT), 0, gs, &pt, &m);
        msn_flight_demand cur;
        for (int step = 0; step < 6000; step++) {
            const double t = step * DT;
            if (step > 0 && step % 1500 == 0) { /* a phase switch: bumpless in the demand */
                msn_flight_demand before, after;
                demand_at(&p, &m, t, gs, &tg, &before);
                msn_target_eval(&tg, t, &pt);
                msn_guidance_enter(&p, (msn_phase)((int)rnd(&s, 0, 5.999)), t, gs, &pt, &m);
                demand_at(&p, &m, t, gs, &tg, &after);
                for (int i = 0; i < 3; i++) {
                    assert_true(before.x_d[i] == after.x_d[i] && before.v_d[i] == after.v_d[i]);
                    assert_true(before.a_d[i] == after.a_d[i]);
                    assert_true(before.eta_d[i] == after.eta_d[i]);
                    assert_true(before.eta_d_dot[i] == after.eta_d_dot[i]);
                }
            }
            demand_at(&p, &m, t, gs, &tg, &cur);
            const double n = msn_load_factor(cur.a_d);
            n_peak = fmax(n_peak, n);
            phi_peak = fmax(phi_peak, fabs(gs[MSN_GS_PHI]));
            p_peak = fmax(p_peak, fabs(gs[MSN_GS_PHI_DOT]));
            assert_true(n <= p.n_max);
            assert_true(n <= msn_guidance_load_bound(&p) + 1e-12);
            assert_true(fabs(gs[MSN_GS_PHI]) <= p.bank_max);
            assert_true(fabs(gs[MSN_GS_PHI_DOT]) <= p.roll_rate_max * (1 + 1e-12));
            assert_true(fabs(gs[MSN_GS_GAMMA]) <= p.gamma_max);
            assert_true(fabs(gs[MSN_GS_GAMMA_DOT]) <= p.gamma_rate_max * (1 + 1e-12));
            assert_true(gs[MSN_GS_V] >= p.speed_min);
            /* body roll rate p = phi' - psi' sin(theta): within roll_rate_max plus the largest
             * heading rate g0 tan(bank_max) / speed_min times sin(gamma_max) */
            const double p_body = cur.eta_d_dot[0] - cur.eta_d_dot[2] * sin(cur.eta_d[1]);
            assert_true(fabs(p_body) <= p.roll_rate_max + 9.80665 * tan(p.bank_max) / p.speed_min *
                                                              sin(p.gamma_max));
            /* zero sideslip and angle of attack: the demanded nose is along v_d (1e-12) */
            double R[9], Vd = sqrt(cur.v_d[0] * cur.v_d[0] + cur.v_d[1] * cur.v_d[1] +
                                   cur.v_d[2] * cur.v_d[2]);
            r_nb(cur.eta_d[2], cur.eta_d[1], cur.eta_d[0], R);
            for (int i = 0; i < 3; i++)
                assert_true(fabs(R[3 * i] - cur.v_d[i] / Vd) < 1e-12);
            /* central differences with h = 1e-4 s (one RK4 step each way, local error ~h^5):
             * truncation h^2/6 (third derivative) with jerks below 300 m/s^3 and attitude jerks
             * below 100 rad/s^3 is < 5e-7; rounding 1e-16 |x| / h < 1e-7. */
            if (step % 10 == 5) {
                const double h = 1e-4;
                double gp[MSN_GS_COUNT], gm[MSN_GS_COUNT];
                memcpy(gp, gs, sizeof gp), memcpy(gm, gs, sizeof gm);
                guidance_rk4(&p, &m, t, gp, &tg, h);
                guidance_rk4(&p, &m, t, gm, &tg, -h);
                msn_flight_demand fp, fm;
                demand_at(&p, &m, t + h, gp, &tg, &fp);
                demand_at(&p, &m, t - h, gm, &tg, &fm);
                for (int i = 0; i < 3; i++) {
                    double e1 = fabs((fp.x_d[i] - fm.x_d[i]) / (2 * h) - cur.v_d[i]);
                    double e2 = fabs((fp.v_d[i] - fm.v_d[i]) / (2 * h) - cur.a_d[i]);
                    double e3 = fabs((fp.eta_d[i] - fm.eta_d[i]) / (2 * h) - cur.eta_d_dot[i]);
                    double e4 =
                        fabs((fp.eta_d_dot[i] - fm.eta_d_dot[i]) / (2 * h) - cur.eta_d_ddot[i]);
                    fd_err = fmax(fd_err, fmax(fmax(e1, e2), fmax(e3, e4)));
                }
            }
            rk4(&p, &m, t, gs, &tg);
        }
    }
    print_message("  peak load factor %.3f g (bound %.3f), bank %.2f deg, roll rate %.2f deg/s, "
                  "worst difference %.2e\n",
                  n_peak, msn_guidance_load_bound(&p), phi_peak / DEG, p_peak / DEG, fd_err);
    assert_true(fd_err < 1e-5);
    assert_true(phi_peak > 0.8 * p.bank_max); /* the envelope did reach the limits */
    assert_true(p_peak > 0.95 * p.roll_rate_max);
}

static void run_phase(const msn_guidance_params *p, msn_phase ph, const msn_target *tg, double T,
                      double *gs, double *chi_dot_out)
{
    msn_kin k = kin_level();
    k.pos[2] = -5000, k.vel[0] = p->speed_cruise;
    msn_guidance_init(p, &k, gs);
    msn_guidance_memory m;
    msn_point pt;
    msn_target_eval(tg, 0, &pt);
    msn_guidance_enter(p, ph, 0, gs, &pt, &m);
    for (double t = 0; t < T; t += DT)
        rk4(p, &m, t, gs, tg);
    double d[MSN_GS_COUNT];
    msn_target_eval(tg, T, &pt);
    msn_guidance_eval(p, &m, T, gs, &pt, d, NULL);
    *chi_dot_out = d[MSN_GS_CHI];
}

static void test_orbit_and_track(void **state)
{
    (void)state;
    msn_guidance_params p;
    msn_guidance_params_default(&p);
    static msn_target tg;
    msn_target_params tp;
    msn_target_params_default(&tp);
    tp.pos0[0] = -20000, tp.pos0[1] = 15000; /* a ground point behind, to the right */
    assert_int_equal(msn_target_init(&tg, &tp, NULL, 0), 0);
    double gs[MSN_GS_COUNT], chi_dot;
    /* ORBIT: radius V / chi' = orbit_radius (the bank is set from the speed), altitude held:
     * after 120 s the transients (time constants <= 10 s) are gone; 0.1 % and 1 m */
    run_phase(&p, MSN_PHASE_ORBIT, &tg, 120, gs, &chi_dot);
    print_message("  orbit radius %.2f m, altitude %.3f m\n", gs[MSN_GS_V] / chi_dot,
                  -gs[MSN_GS_D]);
    assert_true(fabs(gs[MSN_GS_V] / chi_dot - p.orbit_radius) < 1e-3 * p.orbit_radius);
    assert_true(chi_dot > 0); /* to the right */
    assert_true(fabs(-gs[MSN_GS_D] - 5000) < 1.0);
    /* TRACK: after 120 s the velocity points at the target (within 1 deg), level, and the
     * heading law has settled (chi' small) */
    run_phase(&p, MSN_PHASE_TRACK, &tg, 120, gs, &chi_dot);
    double brg = atan2(tp.pos0[1] - gs[MSN_GS_E], tp.pos0[0] - gs[MSN_GS_N]);
    double e = remainder(brg - gs[MSN_GS_CHI], 2 * 3.14159265358979323846);
    print_message("  track heading error %.3f deg, altitude %.3f m\n", e / DEG, -gs[MSN_GS_D]);
    assert_true(fabs(e) < 1 * DEG);
    assert_true(fabs(-gs[MSN_GS_D] - 5000) < 1.0);
    /* PURSUIT of a target at 2000 m altitude: climbs or descends to it at the pursuit speed */
    tp.pos0[0] = 40000, tp.pos0[1] = 0, tp.pos0[2] = -2000, tp.cls = MSN_TARGET_AIRCRAFT;
    tp.vel0[0] = 200;
    assert_int_equal(msn_target_init(&tg, &tp, NULL, 0), 0);
    run_phase(&p, MSN_PHASE_PURSUIT, &tg, 150, gs, &chi_dot);
    print_message("  pursuit altitude %.2f m, speed %.2f m/s\n", -gs[MSN_GS_D], gs[MSN_GS_V]);
    assert_true(fabs(-gs[MSN_GS_D] - 2000) < 5.0 && fabs(gs[MSN_GS_V] - p.speed_pursuit) < 0.1);
}

static void expect_bad(msn_guidance_params p, const char *field)
{
    char err[200] = "";
    assert_true(msn_guidance_params_check(&p, err, sizeof err) < 0);
    assert_field(err, field);
}

/* The target passing behind the aircraft: the bank command, hence the bank acceleration,
 * is continuous through the bearing's wrap at +-180 deg (both sides within 1e-6 rad/s^2 of
 * each other and of the value exactly behind, where the shaping f(e) = (pi/2) sin e is 0). */
static void test_target_behind_continuous(void **state)
{
    (void)state;
    msn_guidance_params p;
    msn_guidance_params_default(&p);
    msn_kin k = kin_level();
    k.pos[2] = -5000, k.vel[0] = 250;
    double gs[MSN_GS_COUNT], d[3][MSN_GS_COUNT];
    msn_guidance_init(&p, &k, gs);
    msn_guidance_memory m;
    const double y[3] = {-1e-6, 0.0, 1e-6}; /* 10 km behind, just left, on, just right */
    for (int i = 0; i < 3; i++) {
        msn_point tp = {{-10000, y[i], -5000}, {0}, {0}};
        msn_guidance_enter(&p, MSN_PHASE_TRACK, 0, gs, &tp, &m);
        msn_guidance_eval(&p, &m, 0, gs, &tp, d[i], NULL);
    }
    assert_true(fabs(d[0][MSN_GS_PHI_DOT] - d[2][MSN_GS_PHI_DOT]) < 1e-6);
    assert_true(fabs(d[1][MSN_GS_PHI_DOT] - d[2][MSN_GS_PHI_DOT]) < 1e-6);
}

static void test_bad_parameters(void **state)
{
    (void)state;
    msn_guidance_params p, q;
    msn_guidance_params_default(&p);
    q = p, q.bank_max = 88 * DEG, expect_bad(q, "guidance.bank_max");
    q = p, q.bank_max = 84 * DEG, q.gamma_rate_max = 15 * DEG, q.gamma_max = 40 * DEG;
    expect_bad(q, "guidance.bank_max"); /* the worst case exceeds 9 g */
    q = p, q.orbit_radius = -5, expect_bad(q, "guidance.orbit_radius");
    q = p, q.speed_cruise = 50, expect_bad(q, "guidance.speed_cruise");
    q = p, q.n_max = 12, expect_bad(q, "guidance.n_max");
    q = p, q.gamma_max = 85 * DEG, expect_bad(q, "guidance.gamma_max");
    q = p, q.break_offset = 0, expect_bad(q, "guidance.break_offset");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_envelope_bounds),
        cmocka_unit_test(test_orbit_and_track),
        cmocka_unit_test(test_target_behind_continuous),
        cmocka_unit_test(test_bad_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
