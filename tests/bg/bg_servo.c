/* The servo axis as a bond graph (bondgraph/models/servo_axis.yaml, on IDA) against the servo
 * modules on their rig (servo/rig, the C laws of servo/src on CVODE): an independent
 * implementation of the same equations (docs/model.md section 4, docs/servo.md). Compared at
 * every millisecond: load angle, motor current, command, motor voltage.
 *   - 5 deg position step, azimuth (the spec step of docs/servo.md: 0.72 % overshoot);
 *   - 5 deg position step, elevation: the same file with the elevation parameters by name;
 *   - velocity mode, a 30 deg/s rate demand, azimuth.
 * Both solvers run at rtol 1e-10; the clamps (V_bus at the start of a step, the slew limit)
 * are kinks that each integrator resolves within its own step-size control, so the runs agree
 * to a small multiple of the tolerances (bounds and measured values below). */
#define _DEFAULT_SOURCE
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_rig.h"
#include "bg_test_util.h"

#define DEG (M_PI / 180.0)
#define T_END 0.5
#define NS 501

typedef struct demand {
    double theta_d, rate_d;
} demand;

static int rig_demand(double t, double *theta_d, double *rate_d, double *u_ext, void *user)
{
    (void)t;
    const demand *d = user;
    *theta_d = d->theta_d;
    *rate_d = d->rate_d;
    *u_ext = 0;
    return 0;
}

typedef struct rig_trace {
    double th[NS], i[NS], u[NS], vm[NS];
    int n;
} rig_trace;

static int rig_observe(const srv_rig_sample *s, void *user)
{
    rig_trace *r = user;
    if (s->event || r->n >= NS) return 0;
    r->th[r->n] = s->x[SRV_RIG_THETA_L];
    r->i[r->n] = s->out->i;
    r->u[r->n] = s->out->u;
    r->vm[r->n] = s->out->v_m;
    r->n++;
    return 0;
}

static int cb_theta_d(void *user, double t, bg_dual *out)
{
    (void)t;
    *out = (bg_dual){((const demand *)user)->theta_d, 0};
    return 0;
}
static int cb_rate_d(void *user, double t, bg_dual *out)
{
    (void)t;
    *out = (bg_dual){((const demand *)user)->rate_d, 0};
    return 0;
}
static int cb_zero(void *user, double t, bg_dual *out)
{
    (void)user;
    (void)t;
    *out = (bg_dual){0, 0};
    return 0;
}

/* Runs both and returns the largest differences (theta_L rad, i A, u V, v_m V). */
static void compare(int elevation, int velocity, demand d, double worst[4])
{
    srv_params p;
    srv_rig_config cfg = bgt_rig_config(&p, elevation, T_END, rig_demand, &d);
    cfg.mode0 = velocity ? SRV_MODE_VELOCITY : SRV_MODE_POSITION;
    double J_L = cfg.J_L;
    static rig_trace rig;
    memset(&rig, 0, sizeof rig);
    char err[512];
    assert_int_equal(srv_rig_run(&cfg, rig_observe, &rig, NULL, err, sizeof err), 0);
    assert_int_equal(rig.n, NS);

    /* the elevation axis: the same file, its parameters by name (servo/src/srv_params.c) */
    const char *names[] = {"K_t", "R_dc", "L_a", "J_m", "k_s", "N_2", "K_p", "K_v", "K_i",
                           "u_i_max", "J_L"};
    const double values[] = {p.K_t, p.R_dc, p.L_a, p.J_m, p.k_s, p.N_2, p.K_p, p.K_v, p.K_i,
                             p.u_i_max, J_L};
    char path[1024];
    snprintf(path, sizeof path, "%s/bondgraph/models/servo_axis.yaml", SCANSIM_SOURCE_DIR);
    bg_model *m = bg_model_load_with(path, names, values, 11, err, sizeof err);
    if (!m) fprintf(stderr, "%s\n", err);
    assert_non_null(m);
    assert_int_equal(bg_model_set_callback(m, "theta_d", cb_theta_d, &d), 0);
    assert_int_equal(bg_model_set_callback(m, "rate_d", cb_rate_d, &d), 0);
    assert_int_equal(bg_model_set_callback(m, "g", cb_zero, NULL), 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {T_END, 1e-3, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    if (!s) fprintf(stderr, "%s\n", err);
    assert_non_null(s);
    if (velocity) {
        assert_int_equal(bg_sim_set_discrete(s, "mode", 1), 0);
        assert_int_equal(bg_sim_reset(s, err, sizeof err), 0);
    }
    double out[16];
    for (int k = 0; k < 4; k++)
        worst[k] = 0;
    for (int k = 0; k < NS; k++) {
        if (k) assert_int_equal(bg_sim_advance(s, k * 1e-3, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        /* columns: theta_L rate_m u i v_m ... */
        worst[0] = fmax(worst[0], fabs(out[0] - rig.th[k]));
        worst[1] = fmax(worst[1], fabs(out[3] - rig.i[k]));
        worst[2] = fmax(worst[2], fabs(out[2] - rig.u[k]));
        worst[3] = fmax(worst[3], fabs(out[4] - rig.vm[k]));
    }
    printf("%s %s: max |bg - rig| theta_L %.2e deg, i %.2e A, u %.2e V, v_m %.2e V; final "
           "theta_L %.4f deg (%ld IDA steps)\n",
           elevation ? "elevation" : "azimuth", velocity ? "velocity 30 deg/s" : "5 deg step",
           worst[0] / DEG, worst[1], worst[2], worst[3], out[0] / DEG, bg_sim_steps(s));
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

/* measured (rtol 1e-10 on both): 1e-10 deg, 4e-9 A, 4e-9 V, 3e-8 V (azimuth), 8e-10 deg, 3e-8 A,
 * 3e-8 V, 7e-8 V (elevation). Bounds 1e-7 deg, 1e-6 A, 1e-6 V, 1e-5 V: over 100 times those,
 * and far below any modelling difference (a missing c_s, one clamp or one sign changes the
 * current by amperes and the angle by tenths of a degree) */
static void assert_agree(const double w[4])
{
    assert_true(w[0] < 1e-7 * DEG);
    assert_true(w[1] < 1e-6);
    assert_true(w[2] < 1e-6);
    assert_true(w[3] < 1e-5);
}

static void azimuth_step(void **state)
{
    (void)state;
    double w[4];
    compare(0, 0, (demand){5 * DEG, 0}, w);
    assert_agree(w);
}

static void elevation_step(void **state)
{
    (void)state;
    double w[4];
    compare(1, 0, (demand){5 * DEG, 0}, w);
    assert_agree(w);
}

static void azimuth_velocity_mode(void **state)
{
    (void)state;
    double w[4];
    compare(0, 1, (demand){0, 30 * DEG}, w);
    assert_agree(w);
}

/* The mode switch with hysteresis, the file's own events (servo_axis.yaml: root functions of
 * the model, discrete variables, the integral reset, the restart), against the rig's own
 * switching (auto_switch, CVODE root finding on srv_axis_switch_functions): a 40 deg, 1 Hz scan
 * asks for 251 deg/s, above the 120 deg/s limit, so the axis goes into velocity mode and back
 * twice a period. The switch times are compared, and the command must not jump. */
#define SCAN_A (40 * DEG)
#define SCAN_W (2 * M_PI)
static int scan_demand(double t, double *theta_d, double *rate_d, double *u_ext, void *user)
{
    (void)user;
    *theta_d = SCAN_A * sin(SCAN_W * t);
    *rate_d = SCAN_A * SCAN_W * cos(SCAN_W * t);
    *u_ext = 0;
    return 0;
}
static int cb_scan_theta(void *user, double t, bg_dual *out)
{
    (void)user;
    *out = (bg_dual){SCAN_A * sin(SCAN_W * t), SCAN_A * SCAN_W * cos(SCAN_W * t)};
    return 0;
}
static int cb_scan_rate(void *user, double t, bg_dual *out)
{
    (void)user;
    *out = (bg_dual){SCAN_A * SCAN_W * cos(SCAN_W * t), -SCAN_A * SCAN_W * SCAN_W * sin(SCAN_W * t)};
    return 0;
}

typedef struct switch_log {
    double t[32];
    int n;
} switch_log;

static int rig_switches(const srv_rig_sample *s, void *user)
{
    switch_log *l = user;
    if (s->event == 2 && l->n < 32) l->t[l->n++] = s->t;
    return 0;
}

static void mode_switch_against_the_rig(void **state)
{
    (void)state;
    srv_params p;
    srv_rig_config cfg = bgt_rig_config(&p, 0, 1.5, scan_demand, NULL);
    cfg.auto_switch = 1;
    static switch_log rig;
    memset(&rig, 0, sizeof rig);
    char err[512];
    assert_int_equal(srv_rig_run(&cfg, rig_switches, &rig, NULL, err, sizeof err), 0);

    char path[1024];
    snprintf(path, sizeof path, "%s/bondgraph/models/servo_axis.yaml", SCANSIM_SOURCE_DIR);
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bg_model_set_callback(m, "theta_d", cb_scan_theta, NULL), 0);
    assert_int_equal(bg_model_set_callback(m, "rate_d", cb_scan_rate, NULL), 0);
    assert_int_equal(bg_model_set_callback(m, "g", cb_zero, NULL), 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {1.5, 1e-3, 1e-10, 1e-12, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    if (!s) fprintf(stderr, "%s\n", err);
    assert_non_null(s);
    /* the file's own events switch the mode (checked at t = 0 too: the scan starts at full
     * rate); each switch is a discrete change of d(mode) seen as a step of the sampled mode */
    static switch_log bg;
    memset(&bg, 0, sizeof bg);
    double out[16], mode = bg_sim_discrete(s, "mode"), u_prev = 0;
    if (mode != 0) bg.t[bg.n++] = 0;
    int jumps = 0;
    for (int k = 1; k <= 15000; k++) {
        double t = 1e-4 * k;
        assert_int_equal(bg_sim_advance(s, t, err, sizeof err), 0);
        assert_int_equal(bg_sim_outputs(s, out), 0);
        if (bg_sim_discrete(s, "mode") != mode) {
            mode = bg_sim_discrete(s, "mode");
            /* the switch happened inside (t - 0.1 ms, t]: find it by the switch time t_sw */
            if (bg.n < 32) bg.t[bg.n++] = bg_sim_discrete(s, "t_sw");
        }
        jumps += k > 1 && fabs(out[2] - u_prev) > 0.5; /* bumpless: u moves by < 0.5 V per step */
        u_prev = out[2];
    }
    double worst = 0;
    printf("mode switches: rig %d, bond graph %d (events applied %ld):", rig.n, bg.n,
           bg_sim_event_count(s));
    for (int k = 0; k < bg.n && k < rig.n; k++) {
        printf(" %.6f/%.6f", rig.t[k], bg.t[k]);
        worst = fmax(worst, fabs(rig.t[k] - bg.t[k]));
    }
    printf(" s; largest difference %.2e s; %d jumps of u\n", worst, jumps);
    /* both locate a root of the same switch function at rtol 1e-10: the times agree far below
     * the 1 ms that issue 10 asks of scenes with events (bound 1e-6 s) */
    assert_true(rig.n >= 4);
    assert_int_equal(bg.n, rig.n);
    assert_int_equal(bg_sim_event_count(s), rig.n);
    assert_true(worst < 1e-6);
    assert_int_equal(jumps, 0);
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(azimuth_step),
        cmocka_unit_test(elevation_step),
        cmocka_unit_test(azimuth_velocity_mode),
        cmocka_unit_test(mode_switch_against_the_rig),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
