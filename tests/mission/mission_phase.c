/* Phase transitions: the table of docs/mission.md section 3, row by row (phase, event,
 * conditions, dwell and loss time -> new phase, timers, shot, reason), and the phase-name
 * parser. The expected rows are written from the mission's rules, not from the code. */
#include <stdio.h>

#include "mission/msn_phase.h"
#include "mission_test_util.h"

enum { K = MSN_TIMER_KEEP, S = MSN_TIMER_START, C = MSN_TIMER_CANCEL };
#define ROOT(id, dir) 0, id, dir
#define TIMER(id) 1, id, 0
#define SEEN (MSN_IN_BEAM | MSN_IN_RANGE | MSN_IN_FIELD)

typedef struct row {
    msn_phase from;
    int is_timer, id, direction;
    unsigned flags; /* after the event (the crossed root's bit is overridden anyway) */
    double dwell, loss_time;
    msn_phase to;
    int shot;
    int timer[MSN_TIMER_COUNT]; /* DWELL, LOSS, TRACK, SHOT */
    const char *reason;         /* a substring of the reason; "" for none */
} row;

/* clang-format off */
static const row table[] = {
    /* SEARCH: the beam sweeps onto a target in range and field: detected, TRACK starts */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_BEAM, +1), SEEN, 0, 0, MSN_PHASE_TRACK, 0, {C, C, S, C}, "detected"},
    /* ... with a dwell: only the dwell timer starts */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_BEAM, +1), SEEN, 0.5, 0, MSN_PHASE_SEARCH, 0, {S, K, K, K}, "dwell"},
    /* the beam leaves before the dwell is over: the dwell is cancelled */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_BEAM, -1), MSN_IN_RANGE | MSN_IN_FIELD, 0.5, 0, MSN_PHASE_SEARCH, 0, {C, K, K, K}, "dwell"},
    /* the dwell timer fires with the target still seen: TRACK */
    {MSN_PHASE_SEARCH, TIMER(MSN_TIMER_DWELL), SEEN, 0.5, 0, MSN_PHASE_TRACK, 0, {C, C, S, C}, "after the dwell"},
    /* in the beam but beyond range: nothing; then the range is crossed: detected */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_BEAM, +1), MSN_IN_BEAM | MSN_IN_FIELD, 0, 0, MSN_PHASE_SEARCH, 0, {K, K, K, K}, ""},
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_RANGE, +1), MSN_IN_BEAM | MSN_IN_FIELD, 0, 0, MSN_PHASE_TRACK, 0, {C, C, S, C}, "detected"},
    /* in the beam, in range, but in the dead angle: not detected */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_BEAM, +1), SEEN | MSN_IN_DEAD, 0, 0, MSN_PHASE_SEARCH, 0, {K, K, K, K}, ""},
    /* ORBIT: a detection is a re-acquisition */
    {MSN_PHASE_ORBIT, ROOT(MSN_ROOT_BEAM, +1), SEEN, 0, 0, MSN_PHASE_TRACK, 0, {C, C, S, C}, "re-acquired"},
    /* SEARCH ignores losses and the shooting range */
    {MSN_PHASE_SEARCH, ROOT(MSN_ROOT_SHOOT, +1), MSN_IN_RANGE, 0, 0, MSN_PHASE_SEARCH, 0, {K, K, K, K}, ""},
    /* TRACK: tracked long enough: PURSUIT; already inside the shooting range: SHOOT */
    {MSN_PHASE_TRACK, TIMER(MSN_TIMER_TRACK), SEEN, 0, 0, MSN_PHASE_PURSUIT, 0, {K, K, K, K}, "pursue"},
    {MSN_PHASE_TRACK, TIMER(MSN_TIMER_TRACK), SEEN | MSN_IN_SHOOT, 0, 0, MSN_PHASE_SHOOT, 1, {K, K, K, S}, "shot"},
    /* TRACK ignores the shooting range; PURSUIT fires on it */
    {MSN_PHASE_TRACK, ROOT(MSN_ROOT_SHOOT, +1), SEEN, 0, 0, MSN_PHASE_TRACK, 0, {K, K, K, K}, ""},
    {MSN_PHASE_PURSUIT, ROOT(MSN_ROOT_SHOOT, +1), SEEN, 0, 0, MSN_PHASE_SHOOT, 1, {K, K, K, S}, "shot at"},
    {MSN_PHASE_PURSUIT, ROOT(MSN_ROOT_SHOOT, -1), SEEN, 0, 0, MSN_PHASE_PURSUIT, 0, {K, K, K, K}, ""},
    {MSN_PHASE_SHOOT, TIMER(MSN_TIMER_SHOT), SEEN, 0, 0, MSN_PHASE_BREAK_AWAY, 0, {K, K, K, K}, "break away"},
    /* losses in every tracking phase: ORBIT with every timer cancelled */
    {MSN_PHASE_TRACK, ROOT(MSN_ROOT_DEAD_ANGLE, +1), SEEN, 0, 0, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "dead angle below"},
    {MSN_PHASE_PURSUIT, ROOT(MSN_ROOT_FIELD, -1), SEEN, 0, 0, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "field of regard"},
    {MSN_PHASE_BREAK_AWAY, ROOT(MSN_ROOT_FIELD, -1), SEEN, 0, 0, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "lost in BREAK_AWAY"},
    {MSN_PHASE_SHOOT, ROOT(MSN_ROOT_RANGE, -1), SEEN, 0, 0, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "detection range"},
    {MSN_PHASE_TRACK, ROOT(MSN_ROOT_BEAM, -1), SEEN, 0, 0, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "outside the beam"},
    /* with a loss time, leaving the beam starts it, coming back cancels it, expiry loses */
    {MSN_PHASE_PURSUIT, ROOT(MSN_ROOT_BEAM, -1), SEEN, 0, 1.5, MSN_PHASE_PURSUIT, 0, {K, S, K, K}, "loss in 1.5 s"},
    {MSN_PHASE_PURSUIT, ROOT(MSN_ROOT_BEAM, +1), SEEN, 0, 1.5, MSN_PHASE_PURSUIT, 0, {K, C, K, K}, "back in the beam"},
    {MSN_PHASE_PURSUIT, TIMER(MSN_TIMER_LOSS), SEEN, 0, 1.5, MSN_PHASE_ORBIT, 0, {C, C, C, C}, "outside the beam for 1.5 s"},
    /* the field of regard re-entered while tracking changes nothing */
    {MSN_PHASE_TRACK, ROOT(MSN_ROOT_FIELD, +1), SEEN, 0, 0, MSN_PHASE_TRACK, 0, {K, K, K, K}, ""},
    /* ORBIT ignores a stale shot timer */
    {MSN_PHASE_ORBIT, TIMER(MSN_TIMER_SHOT), 0, 0, 0, MSN_PHASE_ORBIT, 0, {K, K, K, K}, ""},
};
/* clang-format on */

static void test_table(void **state)
{
    (void)state;
    msn_phase_params pp;
    msn_phase_params_default(&pp);
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        const row *r = &table[i];
        msn_radar_params rp;
        msn_radar_params_default(&rp);
        rp.dwell = r->dwell, rp.loss_time = r->loss_time;
        msn_phase_event ev = {r->is_timer, r->id, r->direction, 2500.0, -0.3};
        msn_phase_result o;
        assert_int_equal(msn_phase_transition(r->from, &ev, r->flags, &rp, &pp, &o), 0);
        print_message("  %-10s -> %-10s %s\n", msn_phase_name(r->from), msn_phase_name(o.phase),
                      o.reason);
        assert_int_equal(o.phase, r->to);
        assert_int_equal(o.changed, r->to != r->from);
        assert_int_equal(o.shot, r->shot);
        for (int t = 0; t < MSN_TIMER_COUNT; t++) {
            assert_int_equal(o.timer[t], r->timer[t]);
            if (o.timer[t] == MSN_TIMER_START) {
                double want = t == MSN_TIMER_DWELL   ? r->dwell
                              : t == MSN_TIMER_LOSS  ? r->loss_time
                              : t == MSN_TIMER_TRACK ? pp.track_time
                                                     : pp.shot_time;
                assert_true(o.timer_delay[t] == want);
            }
        }
        if (r->reason[0])
            assert_non_null(strstr(o.reason, r->reason));
        else
            assert_string_equal(o.reason, "");
    }
}

/* The same row twice gives the same answer (pure); bad arguments are refused. */
static void test_pure_and_arguments(void **state)
{
    (void)state;
    msn_phase_params pp;
    msn_radar_params rp;
    msn_phase_params_default(&pp);
    msn_radar_params_default(&rp);
    msn_phase_event ev = {0, MSN_ROOT_BEAM, +1, 1000, 0};
    msn_phase_result a, b;
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &a), 0);
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &b), 0);
    assert_memory_equal(&a, &b, sizeof a);
    ev.id = MSN_ROOT_COUNT;
    assert_true(msn_phase_transition(MSN_PHASE_SEARCH, &ev, 0, &rp, &pp, &a) < 0);
    ev.id = 0;
    assert_true(msn_phase_transition((msn_phase)17, &ev, 0, &rp, &pp, &a) < 0);
    assert_true(msn_phase_transition(MSN_PHASE_SEARCH, NULL, 0, &rp, &pp, &a) < 0);
    /* a run that starts with the target already in the beam is detected at t0 */
    assert_int_equal(msn_phase_start(SEEN, 3000, &rp, &pp, &a), 0);
    assert_int_equal(a.phase, MSN_PHASE_TRACK);
    assert_int_equal(msn_phase_start(MSN_IN_RANGE, 3000, &rp, &pp, &a), 0);
    assert_int_equal(a.phase, MSN_PHASE_SEARCH);
    assert_false(a.changed);
}

/* The closest-approach root: while searching, a target detectable at the nearest point of a
 * pass is detected there (the pass began inside one integrator step, so the beam root never
 * fired); not when the root rises, not with a dwell already begun by the beam root, not when
 * the target is outside the beam, and never while tracking. */
static void test_closest_approach(void **state)
{
    (void)state;
    msn_phase_params pp;
    msn_radar_params rp;
    msn_phase_params_default(&pp);
    msn_radar_params_default(&rp);
    msn_phase_result o;
    msn_phase_event ev = {0, MSN_ROOT_APPROACH, -1, 9000, 0, 0};
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &o), 0);
    assert_int_equal(o.phase, MSN_PHASE_TRACK);
    assert_non_null(strstr(o.reason, "detected"));
    assert_int_equal(msn_phase_transition(MSN_PHASE_ORBIT, &ev, SEEN, &rp, &pp, &o), 0);
    assert_int_equal(o.phase, MSN_PHASE_TRACK);
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN & ~MSN_IN_BEAM, &rp, &pp, &o), 0);
    assert_false(o.changed);
    ev.direction = +1;
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &o), 0);
    assert_false(o.changed);
    ev.direction = -1, ev.dwell_armed = 1, rp.dwell = 0.2;
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &o), 0);
    assert_false(o.changed);
    assert_string_equal(o.reason, "");
    ev.dwell_armed = 0; /* a pass missed inside one step starts the dwell at its nearest point */
    assert_int_equal(msn_phase_transition(MSN_PHASE_SEARCH, &ev, SEEN, &rp, &pp, &o), 0);
    assert_int_equal(o.phase, MSN_PHASE_SEARCH);
    assert_int_equal(o.timer[MSN_TIMER_DWELL], MSN_TIMER_START);
    rp.dwell = 0;
    assert_int_equal(msn_phase_transition(MSN_PHASE_PURSUIT, &ev, SEEN, &rp, &pp, &o), 0);
    assert_false(o.changed);
}

static void test_names(void **state)
{
    (void)state;
    msn_phase p;
    char err[160] = "";
    for (int i = 0; i < MSN_PHASE_COUNT; i++) {
        assert_int_equal(msn_phase_parse(msn_phase_name((msn_phase)i), "x", &p, err, sizeof err),
                         0);
        assert_int_equal(p, i);
    }
    assert_int_equal(msn_phase_parse("break away", "x", &p, err, sizeof err), 0);
    assert_int_equal(p, MSN_PHASE_BREAK_AWAY);
    assert_int_equal(msn_phase_parse("Orbit", "x", &p, err, sizeof err), 0);
    assert_int_equal(p, MSN_PHASE_ORBIT);
    assert_true(msn_phase_parse("LOITER", "mission.initial_phase", &p, err, sizeof err) < 0);
    assert_field(err, "mission.initial_phase");
    assert_non_null(strstr(err, "unknown phase name 'LOITER'"));
    assert_string_equal(msn_phase_name((msn_phase)9), "?");
    msn_phase_params pp;
    msn_phase_params_default(&pp);
    pp.track_time = 0;
    assert_true(msn_phase_params_check(&pp, err, sizeof err) < 0);
    assert_field(err, "mission.track_time");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_pure_and_arguments),
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_closest_approach),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
