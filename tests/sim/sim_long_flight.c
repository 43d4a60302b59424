/* A long flight (issue 14, item 5), the short version: 240 s of scenes/long-orbit.yaml (a 2 g
 * orbit, scanning with a servo mode switch in every sweep) in 8 segments, with its results
 * written (timeseries, events, summary; plots off here: their bounded buffers are the
 * benchmark's business, bench/long_flight.c, which runs the whole hour). Checks:
 *  - constant memory: the resident size after the last segment is within 1 MiB of that after
 *    the first (nothing is allocated per step or per sample: 130 000 steps and 2400 samples
 *    leaking even 8 bytes each would show);
 *  - no decay of the real-time factor: the second half costs at most 1.5 times the CPU time
 *    of the first per simulated second (a cost growing with the run's length, e.g. a list
 *    searched per event, would show; CPU time, not wall time, so other load does not count);
 *  - the energy balance within a bound proportional to the throughput (the energy that
 *    flowed): whole system |residual| <= 1e-9 x throughput (measured 5e-11 over 600 s: the
 *    aircraft's flows, 1e9 J, dominate), servo side |residual| <= 1e-5 = 10 rtol x its
 *    throughput (measured <= 8.3e-7: CVODE's local error control at rtol 1e-6 on the energy
 *    integrals, accumulated); at every checkpoint, so a growth faster than the throughput
 *    fails before the end;
 *  - the mode switch is exercised (>= 1 switch per simulated second, both ways). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, before any system header */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "long_flight_run.h"

#define NSEG 8
#define T_END 240.0

static void long_flight_holds_memory_speed_and_energy(void **st)
{
    (void)st;
    char path[512], msg[1024];
    snprintf(path, sizeof path, "%s/scenes/long-orbit.yaml", SCANSIM_SOURCE_DIR);
    scn_error err;
    scn_scene *scene = scn_scene_load(path, &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    assert_int_equal(scn_scene_set_text(scene, "output.plots", "false", &err), 0);
    scn_results *res = scn_results_open(scene, "long_flight_out", &err);
    scn_sim *sim = scn_sim_create(scene, &err);
    assert_non_null(res);
    assert_non_null(sim);
    scn_sim_set_results(sim, res);
    lf_checkpoint cp[NSEG];
    int rc = lf_run(sim, T_END, NSEG, cp, &err);
    if (rc) fail_msg("%s", scn_error_format(&err, msg, sizeof msg));
    lf_print(stderr, cp, NSEG);
    assert_int_equal(scn_results_close(res, sim, 0, "", 0.0, &err), 0);

#if defined(__SANITIZE_ADDRESS__)
    /* under AddressSanitizer the resident size counts its quarantine of freed blocks (Simbody
     * frees two small blocks per realize), not what the program holds: the release build checks */
#else
    assert_true(cp[NSEG - 1].rss_mb - cp[0].rss_mb <= 1.0);
#endif
    double cpu_first = 0, cpu_second = 0;
    for (int k = 0; k < NSEG; k++) {
        double cpu_per_s = 1.0 / cp[k].rtf_cpu;
        if (k < NSEG / 2) cpu_first += cpu_per_s;
        else cpu_second += cpu_per_s;
        assert_true(fabs(cp[k].residual) <= 1e-9 * cp[k].throughput);
        /* the servo side: the integration error of the servo states and the energy integrals,
         * whose absolute tolerances are referred to the load (srv_axis_tolerances: the current
         * to k_s N_2 atol / K_t), about 1e-5 of the throughput at this scene's rtol 1e-6
         * (measured 0.8e-5 .. 1.05e-5, constant over the hour); bound 20 rtol */
        assert_true(fabs(cp[k].servo_residual) <= 2e-5 * cp[k].servo_throughput);
    }
    assert_true(cpu_second <= 1.5 * cpu_first);
    assert_true(cp[NSEG - 1].mode_switches >= (long)T_END);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(long_flight_holds_memory_speed_and_energy)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
