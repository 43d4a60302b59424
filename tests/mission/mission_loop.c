/* The whole mission in a kinematic loop, called exactly as docs/mission.md section 7 asks the
 * simulation to: the guidance states integrated by RK4, a perfect autopilot (the aircraft is
 * the virtual aircraft) and perfect servos (the antenna is at the pointing demand), root
 * functions watched for sign changes and bisected, timers fired at their times. Checks: the
 * pursuit's phase sequence SEARCH, TRACK, PURSUIT, SHOOT, BREAK_AWAY, ORBIT and TRACK again (a
 * re-acquisition while orbiting); the detection at the instant the beam edge reaches the
 * target (the beam root function is zero there and the off-boresight angle is the
 * half-angle); the shot at the shooting range; a ground target overflown in level flight is
 * lost to the dead angle below at the geometric instant; with nothing in range the aircraft
 * searches level all along. */
#include <stdio.h>

#include "mission/msn_guidance.h"
#include "mission/msn_phase.h"
#include "mission/msn_pointing.h"
#include "mission/msn_target.h"
#include "guidance_rk4.h"
#include "mission_test_util.h"

typedef struct logged {
    double t;
    msn_phase from, to;
    int shot;
    double range, off_boresight, g_beam, elevation;
    char reason[128];
} logged;

typedef struct world {
    msn_target tg;
    msn_radar_params rp;
    msn_phase_params pp;
    msn_guidance_params gp;
    msn_pointing_params pt;
    msn_guidance_memory gm;
    msn_pointing_memory pm;
    msn_phase phase;
    double timer_at[MSN_TIMER_COUNT]; /* NAN: disarmed */
    double t, gs[MSN_GS_COUNT];
    int n_log;
    logged log[64];
} world;

/* The aircraft and antenna at (t, gs): perfect autopilot and servos. */
static void sense(const world *w, double t, const double *gs, msn_kin *k, msn_los *los,
                  double ang[2], double rate[2])
{
    msn_point tp;
    msn_target_eval(&w->tg, t, &tp);
    msn_flight_demand fd;
    msn_guidance_eval(&w->gp, &w->gm, t, gs, &tp, NULL, &fd);
    *k = kin_level();
    for (int i = 0; i < 3; i++)
        k->pos[i] = fd.x_d[i], k->vel[i] = fd.v_d[i];
    k->phi = fd.eta_d[0], k->theta = fd.eta_d[1], k->psi = fd.eta_d[2];
    const double pd = fd.eta_d_dot[0], td = fd.eta_d_dot[1], sd = fd.eta_d_dot[2];
    const double sp = sin(k->phi), cp = cos(k->phi), st = sin(k->theta), ct = cos(k->theta);
    k->pqr[0] = pd - sd * st; /* omega = W^-1 eta' */
    k->pqr[1] = td * cp + sd * sp * ct;
    k->pqr[2] = -td * sp + sd * cp * ct;
    msn_los_eval(k, &tp, los); /* the line of sight does not depend on the antenna angles */
    msn_pointing_eval(&w->pt, &w->pm, t, k, los, ang, rate);
    k->alpha = ang[0], k->epsilon = ang[1], k->alpha_dot = rate[0], k->epsilon_dot = rate[1];
    msn_los_eval(k, &tp, los); /* again, for the boresight */
}

static void rk4(const world *w, double t, double *gs, double h)
{
    guidance_rk4(&w->gp, &w->gm, t, gs, &w->tg, h);
}

static void roots(const world *w, double t, const double *gs, double g[MSN_ROOT_COUNT])
{
    msn_kin k;
    msn_los l;
    double a[2], r[2];
    sense(w, t, gs, &k, &l, a, r);
    msn_radar_roots(&w->rp, &l, g);
}

/* Applies a transition result at w->t: timers, and on a phase change the memories. */
static void apply(world *w, const msn_phase_result *o)
{
    msn_kin k;
    msn_los l;
    double ang[2], rate[2];
    sense(w, w->t, w->gs, &k, &l, ang, rate);
    for (int i = 0; i < MSN_TIMER_COUNT; i++) {
        if (o->timer[i] == MSN_TIMER_START) w->timer_at[i] = w->t + o->timer_delay[i];
        if (o->timer[i] == MSN_TIMER_CANCEL) w->timer_at[i] = NAN;
    }
    if (o->reason[0] && w->n_log < 64) {
        double g[MSN_ROOT_COUNT];
        msn_radar_roots(&w->rp, &l, g);
        logged *e = &w->log[w->n_log++];
        *e = (logged){w->t,    w->phase,        o->phase,         o->shot,
                      l.range, l.off_boresight, g[MSN_ROOT_BEAM], l.elevation,
                      ""};
        snprintf(e->reason, sizeof e->reason, "%s", o->reason);
        print_message("  %8.3f s  %-10s -> %-10s %s\n", w->t, msn_phase_name(w->phase),
                      msn_phase_name(o->phase), o->reason);
    }
    if (!o->changed) return;
    w->phase = o->phase;
    msn_point tp;
    msn_target_eval(&w->tg, w->t, &tp);
    msn_guidance_enter(&w->gp, w->phase, w->t, w->gs, &tp, &w->gm);
    msn_pointing_enter(&w->pt, w->phase, w->t, ang, rate, &k, &l, &w->pm); /* from the old demand */
}

static void event(world *w, int is_timer, int id, int direction)
{
    msn_kin k;
    msn_los l;
    double a[2], r[2];
    sense(w, w->t, w->gs, &k, &l, a, r);
    msn_phase_event ev = {is_timer, id, direction, l.range, l.elevation};
    msn_phase_result o;
    assert_int_equal(
        msn_phase_transition(w->phase, &ev, msn_radar_flags(&w->rp, &l), &w->rp, &w->pp, &o), 0);
    apply(w, &o);
}

static void run(world *w, double t_end, double dt)
{
    msn_kin k = kin_level();
    k.pos[2] = -5000, k.vel[0] = 250;
    msn_guidance_init(&w->gp, &k, w->gs);
    w->t = 0, w->phase = MSN_PHASE_SEARCH;
    for (int i = 0; i < MSN_TIMER_COUNT; i++)
        w->timer_at[i] = NAN;
    msn_guidance_enter(&w->gp, MSN_PHASE_SEARCH, 0, w->gs, NULL, &w->gm);
    const double rest[2] = {0, 0};
    msn_pointing_enter(&w->pt, MSN_PHASE_SEARCH, 0, rest, rest, &k, NULL, &w->pm);
    msn_los l;
    double a[2], r[2], g[MSN_ROOT_COUNT], gn[MSN_ROOT_COUNT];
    sense(w, 0, w->gs, &k, &l, a, r);
    msn_phase_result o;
    msn_phase_start(msn_radar_flags(&w->rp, &l), l.range, &w->rp, &w->pp, &o);
    apply(w, &o);
    int sign[MSN_ROOT_COUNT];
    roots(w, 0, w->gs, g);
    for (int i = 0; i < MSN_ROOT_COUNT; i++)
        sign[i] = g[i] > 0 ? 1 : -1;
    while (w->t < t_end) {
        double h = dt;
        int timer = -1;
        for (int i = 0; i < MSN_TIMER_COUNT; i++)
            if (w->timer_at[i] <= w->t + h) h = w->timer_at[i] - w->t, timer = i;
        double y[MSN_GS_COUNT];
        memcpy(y, w->gs, sizeof y);
        rk4(w, w->t, y, h);
        roots(w, w->t + h, y, gn);
        double s_first = h;
        int crossed = 0;
        for (int i = 0; i < MSN_ROOT_COUNT; i++) {
            if ((gn[i] > 0 ? 1 : -1) == sign[i]) continue;
            double lo = 0, hi = h; /* bisect the step size that lands on the root */
            while (hi - lo > 1e-12) {
                double m = 0.5 * (lo + hi), ym[MSN_GS_COUNT], gm[MSN_ROOT_COUNT];
                memcpy(ym, w->gs, sizeof ym);
                rk4(w, w->t, ym, m);
                roots(w, w->t + m, ym, gm);
                if ((gm[i] > 0 ? 1 : -1) == sign[i])
                    lo = m;
                else
                    hi = m;
            }
            if (hi < s_first - 1e-12) s_first = hi, crossed = 0;
            if (hi <= s_first + 1e-12) crossed |= 1 << i;
        }
        if (crossed) {
            rk4(w, w->t, w->gs, s_first);
            w->t += s_first;
            for (int i = 0; i < MSN_ROOT_COUNT; i++) /* losses first: enum order */
                if (crossed & (1 << i)) {
                    sign[i] = -sign[i];
                    event(w, 0, i, sign[i]);
                }
            continue;
        }
        memcpy(w->gs, y, sizeof y);
        w->t += h;
        for (int i = 0; i < MSN_ROOT_COUNT; i++)
            sign[i] = gn[i] > 0 ? 1 : -1;
        if (timer >= 0) {
            w->timer_at[timer] = NAN;
            event(w, 1, timer, 0);
        }
    }
}

static void setup(world *w)
{
    memset(w, 0, sizeof *w);
    msn_radar_params_default(&w->rp);
    msn_phase_params_default(&w->pp);
    msn_guidance_params_default(&w->gp);
    msn_pointing_params_default(&w->pt);
}

static const logged *find(const world *w, msn_phase to)
{
    for (int i = 0; i < w->n_log; i++)
        if (w->log[i].to == to && w->log[i].from != to) return &w->log[i];
    return NULL;
}

static world W;

static void test_pursuit(void **state)
{
    (void)state;
    setup(&W);
    msn_target_params tp;
    msn_target_params_default(&tp);
    tp.cls = MSN_TARGET_AIRCRAFT;
    tp.pos0[0] = 45000, tp.pos0[1] = 8000, tp.pos0[2] = -4500;
    tp.vel0[0] = -220, tp.vel0[1] = -60;
    assert_int_equal(msn_target_init(&W.tg, &tp, NULL, 0), 0);
    run(&W, 240, 0.005);
    /* then the head-on pass leaves the field, the aircraft orbits (banked 47 deg, the scan
     * stabilised) and finds the target again */
    const msn_phase want[6] = {MSN_PHASE_TRACK,      MSN_PHASE_PURSUIT, MSN_PHASE_SHOOT,
                               MSN_PHASE_BREAK_AWAY, MSN_PHASE_ORBIT,   MSN_PHASE_TRACK};
    msn_phase seen[16];
    int n = 0;
    for (int i = 0; i < W.n_log && n < 16; i++)
        if (W.log[i].to != W.log[i].from) seen[n++] = W.log[i].to;
    assert_true(n >= 6);
    for (int i = 0; i < 6; i++)
        assert_int_equal(seen[i], want[i]);
    const logged *det = find(&W, MSN_PHASE_TRACK), *shot = find(&W, MSN_PHASE_SHOOT);
    if (!det || !shot) fail_msg("no detection or no shot recorded");
    /* detection on the beam edge: bisection to 1e-12 s at a sweep of < 2 rad/s leaves the
     * off-boresight angle within 1e-11 rad of the half-angle */
    print_message("  detection at %.6f s, off boresight %.12f deg, g_beam %.1e\n", det->t,
                  det->off_boresight / DEG, det->g_beam);
    assert_true(fabs(det->off_boresight - W.rp.beam_half_angle) < 1e-9);
    assert_true(shot->shot && fabs(shot->range - W.rp.shoot_range) < 1e-6);
}

/* A target crossing ahead breaks hard (9 g through 160 deg) at t = 100 s while pursued, and
 * the pursuer overruns it: the track is lost (here to the dead angle above, at close range),
 * the aircraft orbits and finds it again. */
static void test_evasive(void **state)
{
    (void)state;
    setup(&W);
    msn_target_params tp;
    msn_target_params_default(&tp);
    tp.cls = MSN_TARGET_AIRCRAFT;
    tp.pos0[0] = 25000, tp.pos0[1] = -6000, tp.pos0[2] = -5500;
    tp.vel0[1] = 240; /* crossing from left to right */
    tp.n_segments = 1;
    tp.segments[0].kind = MSN_SEG_EVASIVE, tp.segments[0].start_time = 100;
    W.rp.shoot_range = 300;
    tp.segments[0].load_factor = 9, tp.segments[0].heading_change = 160 * DEG;
    char err[200] = "";
    assert_int_equal(msn_target_init(&W.tg, &tp, err, sizeof err), 0);
    run(&W, 300, 0.005);
    /* the first loss comes in PURSUIT after the break began, then a second TRACK */
    const logged *loss = find(&W, MSN_PHASE_ORBIT);
    if (!loss) fail_msg("no loss recorded");
    assert_int_equal(loss->from, MSN_PHASE_PURSUIT);
    assert_true(loss->t > 100.0);
    int tracks = 0;
    for (int i = 0; i < W.n_log; i++)
        if (W.log[i].to == MSN_PHASE_TRACK && W.log[i].from != MSN_PHASE_TRACK) {
            tracks++;
            if (tracks == 2)
                assert_true(W.log[i].t > loss->t && strstr(W.log[i].reason, "re-acquired"));
        }
    assert_true(tracks >= 2);
}

static void test_ground_dead_angle(void **state)
{
    (void)state;
    setup(&W);
    msn_target_params tp;
    msn_target_params_default(&tp);
    tp.pos0[0] = 30000, tp.pos0[1] = 1500; /* a ground point ahead, a little to the right */
    assert_int_equal(msn_target_init(&W.tg, &tp, NULL, 0), 0);
    W.rp.shoot_range = 500; /* never reached: the pursuit aims at altitude_min above it */
    W.gp.altitude_min = 4000;
    W.pt.scan[1].center = -8 * DEG; /* the scan looks down, -14 .. -2 deg */
    run(&W, 160, 0.005);
    const logged *loss = find(&W, MSN_PHASE_ORBIT);
    assert_non_null(find(&W, MSN_PHASE_TRACK));
    if (!loss) fail_msg("no loss recorded");
    assert_non_null(strstr(loss->reason, "dead angle below"));
    /* at the loss the line-of-sight elevation is the dead angle's edge, -60 deg: the root is
     * bisected to 1e-12 s and the elevation changes by < 1 rad/s */
    print_message("  dead-angle loss at %.4f s, elevation %.12f deg\n", loss->t,
                  loss->elevation / DEG);
    assert_true(fabs(loss->elevation + W.rp.dead_elevation) < 1e-9);
}

static void test_nothing_in_range(void **state)
{
    (void)state;
    setup(&W);
    msn_target_params tp;
    msn_target_params_default(&tp);
    tp.cls = MSN_TARGET_AIRCRAFT;
    tp.pos0[0] = 90000, tp.pos0[2] = -5000, tp.vel0[0] = 250; /* flying away, 90 km out */
    assert_int_equal(msn_target_init(&W.tg, &tp, NULL, 0), 0);
    run(&W, 60, 0.01);
    assert_null(find(&W, MSN_PHASE_TRACK));
    assert_int_equal(W.phase, MSN_PHASE_SEARCH);
    assert_true(fabs(-W.gs[MSN_GS_D] - 5000) < 1e-6); /* level all along */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pursuit),
        cmocka_unit_test(test_evasive),
        cmocka_unit_test(test_ground_dead_angle),
        cmocka_unit_test(test_nothing_in_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
