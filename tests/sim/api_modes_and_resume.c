/* The servo modes follow the state whatever changes it, and a run stopped by an observer
 * resumes exactly. The scene: aircraft fixed, azimuth scanning +-50 deg at 0.6 Hz, so the
 * demanded rate (188 deg/s at t = 0) is above the 120 deg/s limit near the centre: velocity
 * control there, position control near the ends (docs/model.md section 5). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scansim/scansim.h"

#define DEG (3.14159265358979323846 / 180.0)

static const char *scene_file(void)
{
    const char *path = "fast-scan.yaml";
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    /* ramp: 0, the scan at full amplitude from t = 0: the rate demand starts above the limit */
    fputs("scene: fast-scan\nuntil: 2\naircraft: {fixed: true}\n"
          "demand:\n  mode: axes\n  azimuth: {type: scan, amplitude_deg: 50, frequency: 0.6, ramp: 0}\n"
          "output: {rate: 1000}\n", f);
    fclose(f);
    return path;
}

static scn_sim *make(void)
{
    scn_error err;
    char buf[1024];
    scn_scene *s = scn_scene_load(scene_file(), &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim *sim = scn_sim_create(s, &err);
    scn_scene_free(s);
    assert_non_null(sim);
    return sim;
}

typedef struct mode_log {
    int n;
    double t[64];
    char detail[64][128];
} mode_log;

static int on_event(double t, const char *kind, const char *detail, void *ud)
{
    mode_log *l = ud;
    if (strcmp(kind, "mode") || l->n >= 64) return 0;
    l->t[l->n] = t;
    snprintf(l->detail[l->n], sizeof l->detail[0], "%s", detail);
    l->n++;
    return 0;
}

/* The first switch happens at t = 0 (the demand starts above the limit), and every switch
 * goes the way the rate demand says: into velocity mode above 123 deg/s, out below 117. */
static void modes_follow_the_demand(void **st)
{
    (void)st;
    scn_sim *sim = make();
    mode_log l = {0};
    scn_sim_set_event_listener(sim, on_event, &l);
    assert_int_equal(scn_sim_run_until(sim, 2.0, NULL), 0);
    assert_true(l.n >= 6);
    assert_true(l.t[0] == 0.0);
    for (int i = 0; i < l.n; i++) {
        int into_velocity = strstr(l.detail[i], "position -> velocity") != NULL;
        double rate = 0;
        const char *p = strstr(l.detail[i], "rate demand ");
        assert_non_null(p);
        sscanf(p + strlen("rate demand "), "%lf", &rate);
        printf("t = %.4f s: %s\n", l.t[i], l.detail[i]);
        assert_int_equal(into_velocity, i % 2 == 0); /* alternating, starting into velocity */
        if (into_velocity) assert_true(fabs(rate) >= 123.0 - 1e-6);
        else assert_true(fabs(rate) <= 117.0 + 1e-6);
    }
    scn_sim_destroy(sim);
}

/* A demand set through the API while in velocity mode: the axis goes back to position
 * control at once and stays there, reaches the 2 % band of the 21 deg move within
 * T = move / slew_max + 0.25 s of the demand and stays inside it to t = 2 s, ending within
 * 0.1 deg of the demand. T: the axis is already moving towards the target at about the
 * 120 deg/s rate limit (velocity mode; checked below), the position loop slews on at that rate
 * (its virtual rate limit, docs/servo.md "Large moves"), and the last part of the move, from
 * inside the linear region, is the small-signal loop's response that docs/model.md's 5 deg step
 * spec bounds at 0.25 s (0.174 + 0.25 s here). 0.1 deg is the 2 % band of that spec step.
 * Before the mode was matched to the state after a demand jump, the axis stayed in velocity
 * mode and never reached the new demand; before the large-move remedy the integral, wound up
 * during the move, overshot to 30.43 deg (outside the 0.42 deg band) and decayed with a time
 * constant of about 3.5 s (30.30 deg at 2 s). */
static void set_demand_takes_the_axis_there(void **st)
{
    (void)st;
    const double slew_max = 120.0 * DEG; /* the azimuth default (servo/srv_params.c) */
    scn_sim *sim = make();
    assert_int_equal(scn_sim_run_until(sim, 0.1, NULL), 0);
    scn_sensors s;
    scn_sim_sensors(sim, &s);
    assert_int_equal(s.mode_az, 1);            /* velocity control near the centre of the scan */
    assert_true(s.alpha_dot > 0.9 * slew_max); /* moving towards 30 deg near the rate limit */
    const double t0 = s.t, move = 30.0 * DEG - s.alpha, band = 0.02 * fabs(move);
    const double T = fabs(move) / slew_max + 0.25;
    assert_int_equal(scn_sim_set_demand(sim, SCN_AXIS_AZIMUTH, 30.0 * DEG), 0);
    assert_int_equal(scn_sim_set_demand(sim, SCN_AXIS_AZIMUTH, NAN), SCN_ERR_ARGUMENT);
    double t_in = -1, worst_after = 0; /* first time inside the band; largest error after it */
    for (int k = 11; k <= 200; k++) {
        assert_int_equal(scn_sim_run_until(sim, 0.01 * k, NULL), 0);
        scn_sim_sensors(sim, &s);
        assert_int_equal(s.mode_az, 0);
        double e = fabs(s.alpha - 30.0 * DEG);
        if (t_in < 0 && e <= band) t_in = s.t;
        if (t_in >= 0 && e > worst_after) worst_after = e;
        if (k % 10 == 0)
            printf("  t = %.1f s: alpha = %.4f deg, mode %d\n", s.t, s.alpha / DEG, s.mode_az);
    }
    printf("after set_demand(30 deg), a move of %.3f deg: inside the %.3f deg band %.2f s after "
           "the demand (bound %.3f s), largest error after that %.4f deg, at 2 s %.4f deg\n",
           move / DEG, band / DEG, t_in - t0, T, worst_after / DEG, (s.alpha - 30.0 * DEG) / DEG);
    assert_true(t_in >= 0 && t_in - t0 <= T);
    assert_true(worst_after <= band);
    assert_true(fabs(s.alpha - 30.0 * DEG) <= 0.1 * DEG);
    scn_sim_destroy(sim);
}

typedef struct stopper {
    int n, stop_at;
} stopper;

static int stop_once(const scn_sensors *s, void *ud)
{
    (void)s;
    stopper *c = ud;
    return ++c->n == c->stop_at ? -1 : 0;
}

/* Stopped by its observer at the 229th sample (t = 0.228 s, between two mode switches) and
 * resumed, the run gives the same events and end state as an uninterrupted one, to within
 * the solver's tolerance (rtol 1e-6: the restart changes the steps taken). */
static void observer_stop_resumes_exactly(void **st)
{
    (void)st;
    scn_sim *a = make();
    mode_log la = {0};
    scn_sim_set_event_listener(a, on_event, &la);
    assert_int_equal(scn_sim_run_until(a, 1.0, NULL), 0);
    scn_sensors sa;
    scn_sim_sensors(a, &sa);

    scn_sim *b = make();
    mode_log lb = {0};
    stopper c = {0, 229};
    scn_sim_set_event_listener(b, on_event, &lb);
    scn_sim_set_observer(b, stop_once, &c);
    scn_error err;
    assert_int_equal(scn_sim_run_until(b, 1.0, &err), SCN_ERR_CALLBACK);
    assert_true(fabs(scn_sim_time(b) - 0.228) < 1e-12);
    assert_int_equal(scn_sim_run_until(b, 1.0, &err), 0);
    scn_sensors sb;
    scn_sim_sensors(b, &sb);
    printf("alpha(1 s): %.9f deg uninterrupted, %.9f deg stopped and resumed; %d / %d switches\n",
           sa.alpha / DEG, sb.alpha / DEG, la.n, lb.n);
    assert_int_equal(la.n, lb.n);
    for (int i = 0; i < la.n; i++) assert_true(fabs(la.t[i] - lb.t[i]) < 1e-5);
    assert_true(fabs(sa.alpha - sb.alpha) < 1e-5);
    assert_int_equal(c.n, 1001); /* every sample once: none lost, none replayed */
    scn_sim_destroy(a);
    scn_sim_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(modes_follow_the_demand),
        cmocka_unit_test(set_demand_takes_the_axis_there),
        cmocka_unit_test(observer_stop_resumes_exactly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
