/* scn_sim_reset and the state vector (scn_sim_state_size/get_state/set_state): a reset run
 * repeats the first bit for bit; the state's errors; a state written is what the sensors read;
 * and a state saved at t1 and set into a second simulation continues the first run. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_test_util.h"
#include "scansim/scansim.h"

#define DEG (3.14159265358979323846 / 180.0)
/* The first entries of the state vector are the plant's (docs/c-api.md, "the state vector"). */
enum { Y_THETA = 4, Y_ALPHA = 6, Y_EPSILON = 7, Y_ALPHA_DOT = 14 };

#define MAX_SAMPLES 1024
typedef struct recording {
    int n;
    scn_sensors s[MAX_SAMPLES];
} recording;

static int record(const scn_sensors *s, void *ud)
{
    recording *r = ud;
    if (r->n < MAX_SAMPLES) r->s[r->n] = *s;
    r->n++;
    return 0;
}

static scn_sim *create(const scn_scene *s)
{
    scn_error err;
    char buf[1024];
    scn_sim *sim = scn_sim_create(s, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    return sim;
}

static void run(scn_sim *sim, double t_end)
{
    scn_error err;
    char buf[1024];
    if (scn_sim_run_until(sim, t_end, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
}

static void reset_repeats_the_run_bit_for_bit(void **st)
{
    (void)st;
    /* maneuver-hold over 3 s: the roll-in starts at 2 s, so the flight plan's events, mode
     * switches and the hold all happen in both runs */
    scn_scene *scene = load_shipped("maneuver-hold");
    scn_sim *sim = create(scene);
    recording *a = calloc(1, sizeof *a), *b = calloc(1, sizeof *b);
    assert_non_null(a);
    assert_non_null(b);
    scn_sim_set_observer(sim, record, a);
    run(sim, 1.0);
    run(sim, 3.0); /* two calls: their stop time must not matter to the second run's match */
    scn_stats s1;
    scn_sim_stats(sim, &s1);
    scn_error err;
    assert_int_equal(scn_sim_reset(sim, &err), 0);
    assert_true(scn_sim_time(sim) == 0.0);
    scn_stats s0;
    scn_sim_stats(sim, &s0);
    assert_int_equal(s0.steps, 0);
    scn_sim_set_observer(sim, record, b); /* the observer stays attached; here a new buffer */
    run(sim, 1.0);
    run(sim, 3.0);
    scn_stats s2;
    scn_sim_stats(sim, &s2);
    assert_int_equal(a->n, 301); /* 100 Hz, t = 0 .. 3 s */
    assert_int_equal(b->n, a->n);
    for (int k = 0; k < a->n; k++)
        for (int i = 0; i < scn_sensor_count(); i++) {
            double x = scn_sensor_value(&a->s[k], i), y = scn_sensor_value(&b->s[k], i);
            if (memcmp(&x, &y, sizeof x)) {
                scn_sensor_info info;
                scn_sensor_info_get(i, &info);
                fail_msg("sample %d (t = %g s), %s: %.17g then %.17g", k, a->s[k].t, info.name, x, y);
            }
        }
    assert_int_equal(s2.steps, s1.steps);
    assert_int_equal(s2.root_events, s1.root_events);
    /* the run did move: the aircraft is rolling at 3 s */
    assert_true(fabs(a->s[a->n - 1].phi) > 5.0 * DEG);
    printf("maneuver-hold 0-3 s: %d samples x %d values identical after reset, %ld steps each\n",
           a->n, scn_sensor_count(), s1.steps);
    free(a);
    free(b);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
    assert_int_equal(scn_sim_reset(NULL, &err), SCN_ERR_ARGUMENT);
}

static void state_errors(void **st)
{
    (void)st;
    scn_scene *scene = load_shipped("servo-step");
    scn_sim *sim = create(scene);
    int n = scn_sim_state_size(sim);
    /* the plant (16), two servo axes, the flight plan (3) and the energy integrals (6) */
    assert_int_equal(n, 16 + 2 * 6 + 3 + 6); /* the layout docs/c-api.md gives */
    assert_int_equal(scn_sim_state_size(NULL), 0);
    double *y = calloc((size_t)n + 1, sizeof *y), *before = calloc((size_t)n, sizeof *y);
    assert_int_equal(scn_sim_get_state(sim, before, n), 0);
    assert_int_equal(scn_sim_get_state(NULL, y, n), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_get_state(sim, NULL, n), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_get_state(sim, y, n - 1), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_get_state(sim, y, n + 1), 0); /* room to spare is fine */
    assert_int_equal(scn_sim_set_state(NULL, y, n), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_set_state(sim, NULL, n), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_set_state(sim, y, n - 1), SCN_ERR_ARGUMENT);
    assert_int_equal(scn_sim_set_state(sim, y, n + 1), SCN_ERR_ARGUMENT);
    y[n - 1] = NAN;
    assert_int_equal(scn_sim_set_state(sim, y, n), SCN_ERR_ARGUMENT);
    y[n - 1] = before[n - 1];
    y[Y_ALPHA] = INFINITY;
    assert_int_equal(scn_sim_set_state(sim, y, n), SCN_ERR_ARGUMENT);
    y[Y_ALPHA] = before[Y_ALPHA];
    y[Y_THETA] = 89.5 * DEG; /* beyond the Cardan limit */
    assert_int_equal(scn_sim_set_state(sim, y, n), SCN_ERR_PLANT);
    y[Y_THETA] = -89.5 * DEG;
    assert_int_equal(scn_sim_set_state(sim, y, n), SCN_ERR_PLANT);
    /* every refusal left the state as it was */
    double *now = calloc((size_t)n, sizeof *now);
    assert_int_equal(scn_sim_get_state(sim, now, n), 0);
    assert_memory_equal(now, before, (size_t)n * sizeof *now);
    y[Y_THETA] = 88.0 * DEG; /* inside the limit: accepted */
    assert_int_equal(scn_sim_set_state(sim, y, n), 0);
    free(y);
    free(before);
    free(now);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

static void state_written_is_what_the_sensors_read(void **st)
{
    (void)st;
    scn_scene *scene = load_shipped("servo-step");
    scn_sim *sim = create(scene);
    run(sim, 0.1);
    int n = scn_sim_state_size(sim);
    double *y = calloc((size_t)n, sizeof *y);
    scn_sim_get_state(sim, y, n);
    scn_sensors s;
    scn_sim_sensors(sim, &s);
    /* get_state is the state the sensors read from */
    assert_true(y[Y_ALPHA] == s.alpha && y[Y_EPSILON] == s.epsilon && y[Y_ALPHA_DOT] == s.alpha_dot);
    y[Y_ALPHA] = 0.3;
    y[Y_EPSILON] = -0.2;
    assert_int_equal(scn_sim_set_state(sim, y, n), 0);
    scn_sim_sensors(sim, &s);
    assert_true(s.alpha == 0.3);
    assert_true(s.epsilon == -0.2);
    assert_true(scn_sim_time(sim) == 0.1); /* the time stays */
    /* and the run goes on from there: the servo pulls alpha back towards its 5 deg demand */
    run(sim, 0.6);
    scn_sim_sensors(sim, &s);
    assert_true(fabs(s.alpha - 5.0 * DEG) < 0.1 * 5.0 * DEG);
    free(y);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

static void saved_state_continues_the_run(void **st)
{
    (void)st;
    /* servo-step: a 5 deg azimuth step at 0.05 s; t1 = 0.1 s is inside the transient */
    const double t1 = 0.1, t2 = 0.4;
    scn_scene *scene = load_shipped("servo-step");
    double rtol;
    scn_error err;
    assert_int_equal(scn_scene_get(scene, "solver.rtol", &rtol, &err), 0);
    scn_sim *a = create(scene), *b = create(scene);
    int n = scn_sim_state_size(a);
    double *y1 = calloc((size_t)n, sizeof *y1), *yb = calloc((size_t)n, sizeof *yb);
    run(a, t1);
    scn_sim_get_state(a, y1, n);
    run(a, t2);
    scn_sensors sa, sb, sc;
    scn_sim_sensors(a, &sa);
    /* b starts 1 deg off in azimuth, so at t1 it is elsewhere; then it gets a's state */
    scn_sim_get_state(b, yb, n);
    yb[Y_ALPHA] += 1.0 * DEG;
    assert_int_equal(scn_sim_set_state(b, yb, n), 0);
    run(b, t1);
    scn_sim_get_state(b, yb, n);
    double off_at_t1 = fabs(yb[Y_ALPHA] - y1[Y_ALPHA]);
    assert_int_equal(scn_sim_set_state(b, y1, n), 0);
    run(b, t2);
    scn_sim_sensors(b, &sb);
    /* a third simulation, the same 1 deg off, not given a's state: how far apart it ends */
    scn_sim *c = create(scene);
    scn_sim_get_state(c, yb, n);
    yb[Y_ALPHA] += 1.0 * DEG;
    scn_sim_set_state(c, yb, n);
    run(c, t2);
    scn_sim_sensors(c, &sc);
    /* The tolerance. From t1 the two integrations solve the same problem from the same state
     * with the same rtol; they differ only in their step sequences (b restarts at first order,
     * a goes on with its history), so each is within CVODE's global error of the exact
     * solution, and so is their difference. For this well-damped loop the global error stays
     * a small multiple of the local tolerance rtol |y| + atol summed over the steps that
     * matter (tens, settling in ~0.1 s); 100 rtol on the step size (5 deg) bounds it with room,
     * and is over three orders of magnitude below what a wrong state (c) gives. */
    const double step = 5.0 * DEG, tol = 100.0 * rtol * step;
    double d_alpha = fabs(sa.alpha - sb.alpha), d_rate = fabs(sa.alpha_dot - sb.alpha_dot);
    double d_wrong = fabs(sa.alpha - sc.alpha);
    printf("t1 = %g s, t2 = %g s, rtol %g: |d alpha| = %.3g rad (b off by %.3g rad at t1, c off by "
           "%.3g rad at t2), |d alpha_dot| = %.3g rad/s; tolerance %.3g rad\n",
           t1, t2, rtol, d_alpha, off_at_t1, d_wrong, d_rate, tol);
    assert_true(off_at_t1 > 1e-3);
    assert_true(d_alpha <= tol);
    assert_true(fabs(sa.epsilon - sb.epsilon) <= tol);
    /* the rate: the same bound per the loop's time scale (~0.05 s) */
    assert_true(d_rate <= tol / 0.05);
    assert_true(d_wrong > 100.0 * tol);
    free(y1);
    free(yb);
    scn_sim_destroy(a);
    scn_sim_destroy(b);
    scn_sim_destroy(c);
    scn_scene_free(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reset_repeats_the_run_bit_for_bit),
        cmocka_unit_test(state_errors),
        cmocka_unit_test(state_written_is_what_the_sensors_read),
        cmocka_unit_test(saved_state_continues_the_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
