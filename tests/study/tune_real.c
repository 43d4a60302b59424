/* scansim tune on the real problem (scenes/sweeps/tune-elevation.yaml, with a smaller
 * evaluation budget to keep the test short): the gains it returns must meet every constraint,
 * checked here again without the tuner's judges: the best.yaml it wrote is loaded, its
 * elevation gains are run on the rig (5 and 20 deg steps, the 0.25 Hz +-60 deg scan) with
 * this file's own observer and srv_step_metrics, swept by srv_bode_sweep, and maneuver-hold
 * is run through the public API with them. Bounds are the file's (docs/model.md section 5,
 * resonance peak <= 3 dB, 6 g pointing error <= 0.5 deg), no tolerance added: a bound met
 * by the tuner on the same model must be met here to rounding (1e-9 relative). The same
 * checks hold for the rounded tuned gains that docs/sweeps.md gives as a --set overlay. */
#define _POSIX_C_SOURCE 200809L
#include "scene/scene.h"
#include "servo/rig/srv_bode.h"
#include "servo/rig/srv_metrics.h"
#include "servo/rig/srv_rig.h"
#include "study/std_tune.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#define DEG (3.14159265358979323846 / 180.0)
#define SLACK 1e-9

enum { NMAX = 20000 };
typedef struct run {
    int scan;
    double amp, t[NMAX], y[NMAX], i[NMAX], err_max;
    size_t n;
} run;

static int demand(double t, double *th, double *rd, double *ue, void *user)
{
    const run *r = user;
    double w = 2 * 3.14159265358979323846 * 0.25;
    *ue = 0;
    *th = r->scan ? r->amp * sin(w * t) : r->amp;
    *rd = r->scan ? r->amp * w * cos(w * t) : 0;
    return 0;
}

static int observe(const srv_rig_sample *s, void *user)
{
    run *r = user;
    if (s->event == 1) return 0;
    if (r->scan && s->t >= 4.0) r->err_max = fmax(r->err_max, fabs(s->out->theta_d - s->x[SRV_RIG_THETA_L]));
    if (r->n < NMAX) {
        r->t[r->n] = s->t;
        r->y[r->n] = s->x[SRV_RIG_THETA_L];
        r->i[r->n] = s->out->i;
        r->n++;
    }
    return 0;
}

static void rig(const srv_params *p, run *r, double t_end)
{
    srv_rig_config c;
    memset(&c, 0, sizeof c);
    c.p = p;
    c.J_L = srv_load_inertia_elevation();
    c.t_end = t_end;
    c.dt_out = 1e-3;
    c.demand = demand;
    c.user = r;
    c.auto_switch = 1;
    char err[256];
    assert_int_equal(srv_rig_run(&c, observe, r, NULL, err, sizeof err), 0);
}

static int hold_observer(const scn_sensors *s, void *user)
{
    double *mx = user;
    *mx = fmax(*mx, s->pointing_error);
    return 0;
}

/* Every bound of tune-elevation.yaml on elevation gains p, from this file's own runs. */
static void check_every_bound(const srv_params *p)
{
    scn_error e;
    run *w = calloc(1, sizeof *w);
    assert_non_null(w);
    double steps[2] = {5, 20};
    for (int k = 0; k < 2; k++) {
        memset(w, 0, sizeof *w);
        w->amp = steps[k] * DEG;
        rig(p, w, k == 0 ? 2.0 : 1.5);
        srv_step_metrics m;
        assert_int_equal(srv_step_metrics_compute(w->t, w->y, w->i, w->n, 0, 0, w->amp, &m), 0);
        print_message("%g deg step: overshoot %.3f %%, settling %.4f s, peak current %.3f A\n", steps[k],
                      m.overshoot_pct, m.settling_s, m.peak_abs);
        assert_true(m.overshoot_pct <= 10 + SLACK);
        if (k == 0) assert_true(m.settling_s <= 0.25 + SLACK);
        assert_true(m.peak_abs <= 10.5 + SLACK);
    }
    memset(w, 0, sizeof *w);
    w->scan = 1;
    w->amp = 60 * DEG;
    rig(p, w, 8.0);
    print_message("scan: peak error after the first period %.4f deg\n", w->err_max / DEG);
    assert_true(w->err_max / DEG <= 0.5 + SLACK);
    free(w);
    srv_margins m;
    assert_int_equal(srv_bode_sweep(p, srv_load_inertia_elevation(), SRV_LOOP_POSITION, 0.01, 1e3, 2000, NULL, &m), 0);
    print_message("position loop: PM %.2f deg, GM %.2f dB, lower GM %.2f dB, resonance peak %.5f dB\n",
                  m.phase_margin_deg, m.gain_margin_db, m.gain_margin_low_db, m.T_peak_db);
    assert_true(m.phase_margin_deg >= 45 - SLACK && m.gain_margin_db >= 6 - SLACK && m.gain_margin_low_db >= 6 - SLACK);
    assert_true(m.T_peak_db <= 3 + SLACK);

    scn_scene *hold = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/maneuver-hold.yaml", &e);
    assert_non_null(hold);
    const char *keys[] = {"servo.elevation.K_p", "servo.elevation.K_v", "servo.elevation.K_i", "servo.elevation.K_vv",
                          "servo.elevation.K_gp", "servo.elevation.K_gv"};
    double vals[] = {p->K_p, p->K_v, p->K_i, p->K_vv, p->K_gp, p->K_gv};
    for (int k = 0; k < 6; k++) assert_int_equal(scn_scene_set(hold, keys[k], vals[k], &e), 0);
    scn_sim *sim = scn_sim_create(hold, &e);
    assert_non_null(sim);
    double mx = 0;
    scn_sim_set_observer(sim, hold_observer, &mx);
    assert_int_equal(scn_sim_run_until(sim, 10.0, &e), 0);
    print_message("maneuver-hold to 10 s: peak pointing error %.4f deg\n", mx / DEG);
    assert_true(mx / DEG <= 0.5 + SLACK);
    scn_sim_destroy(sim);
    scn_scene_free(hold);
}

static void test_real_tuning(void **state)
{
    (void)state;
    char err[2048];
    std_tune *t = std_tune_load(SCANSIM_SOURCE_DIR "/scenes/sweeps/tune-elevation.yaml", err, sizeof err);
    if (!t) print_message("%s\n", err);
    assert_non_null(t);
    t->global_evals = 24; /* the file asks for 80 + 80 (docs/sweeps.md); the test's budget */
    t->local_evals = 40;
    std_tune_options o = {.out_dir = "tune_real", .jobs = 2, .quiet = 1};
    std_tune_result r;
    int rc = std_tune_run(t, &o, &r, err, sizeof err);
    print_message("tuned K_p %.4g K_v %.4g K_i %.4g (start 700, 24, 300), %ld evaluations, cost %.4f -> %.4f\n",
                  r.x_best[0], r.x_best[1], r.x_best[2], r.evaluations, r.cost_start, r.cost_best);
    assert_int_equal(rc, 0);
    assert_true(r.feasible);
    assert_true(r.cost_best < r.cost_start);

    scn_error e;
    scn_scene *best = scn_scene_load("tune_real/best.yaml", &e);
    assert_non_null(best);
    const srv_params *p = &best->servo.elevation;
    assert_true(fabs(p->K_p - r.x_best[0]) <= 1e-12 * r.x_best[0]); /* best.yaml holds the gains */
    assert_true(p->K_vv == p->K_v && p->K_gp == -p->K_v); /* and the keys that follow K_v */
    check_every_bound(p);
    scn_scene_free(best);
    std_tune_result_free(&r);
    std_tune_free(t);
}

/* The overlay docs/sweeps.md gives for the tuned gains (four significant digits of a full
 * tuning's K_p 618.670, K_v 12.5079, K_i 800), applied as `scansim run --set` applies it: the
 * three keys alone, K_vv, K_gp and K_gv following K_v as derived values. The rounded gains
 * must still meet every bound (the resonance peak, at its bound in the tuning, is 2.99996 dB
 * with them), and today's defaults must fail the resonance bound (6.88 dB), which is what
 * the overlay is for. */
static void test_documented_overlay(void **state)
{
    (void)state;
    scn_error e;
    scn_scene *s = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &e);
    assert_non_null(s);
    srv_margins m;
    assert_int_equal(srv_bode_sweep(&s->servo.elevation, srv_load_inertia_elevation(), SRV_LOOP_POSITION, 0.01, 1e3,
                                    2000, NULL, &m), 0);
    print_message("today's gains: resonance peak %.3f dB\n", m.T_peak_db);
    assert_true(m.T_peak_db > 3);
    const char *keys[] = {"servo.elevation.K_p", "servo.elevation.K_v", "servo.elevation.K_i"};
    double vals[] = {618.7, 12.51, 800};
    for (int k = 0; k < 3; k++) assert_int_equal(scn_scene_set(s, keys[k], vals[k], &e), 0);
    const srv_params *p = &s->servo.elevation;
    assert_true(p->K_vv == 12.51 && p->K_gp == -12.51 && fabs(p->K_gv + 12.51 + p->K_fv) < 1e-12);
    check_every_bound(p);
    scn_scene_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_real_tuning), cmocka_unit_test(test_documented_overlay)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
