/* The long flight (issue 14, item 5): scenes/long-orbit.yaml for its whole hour, results and
 * plots written (the plots keep at most 16384 points a column, so their memory is bounded),
 * in 12 segments of 5 minutes. Prints per segment the real-time factor (wall and CPU), the
 * resident size, the energy residuals against the throughput, the steps and mode switches;
 * then the verdicts with the bounds of tests/sim/sim_long_flight.c. Usage:
 * long_flight_bench [SCENE [OUT_DIR]] */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, before any system header */
#include <stdlib.h>

#include "long_flight_run.h"

#define NSEG 12

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : SCANSIM_SOURCE_DIR "/scenes/long-orbit.yaml";
    const char *dir = argc > 2 ? argv[2] : "out/long-orbit";
    char msg[1024];
    scn_error err;
    double rss_start = lf_rss_mb();
    scn_scene *scene = scn_scene_load(path, &err);
    scn_results *res = scene ? scn_results_open(scene, dir, &err) : NULL;
    scn_sim *sim = res ? scn_sim_create(scene, &err) : NULL;
    if (!sim) {
        fprintf(stderr, "long_flight_bench: %s\n", scn_error_format(&err, msg, sizeof msg));
        return 1;
    }
    scn_sim_set_results(sim, res);
    double rss_created = lf_rss_mb(), w0 = lf_clock(CLOCK_MONOTONIC);
    lf_checkpoint cp[NSEG];
    int rc = lf_run(sim, scn_scene_until(scene), NSEG, cp, &err);
    double wall = lf_clock(CLOCK_MONOTONIC) - w0;
    if (rc) fprintf(stderr, "long_flight_bench: %s\n", scn_error_format(&err, msg, sizeof msg));
    int n = rc ? 0 : NSEG;
    lf_print(stdout, cp, n);
    if (scn_results_close(res, sim, rc, rc ? err.message : "", wall, &err))
        fprintf(stderr, "long_flight_bench: %s\n", scn_error_format(&err, msg, sizeof msg));
    if (!n) return 1;
    double lo = cp[0].rtf_cpu, hi = cp[0].rtf_cpu, worst = 0, worst_servo = 0;
    for (int k = 0; k < n; k++) {
        lo = fmin(lo, cp[k].rtf_cpu);
        hi = fmax(hi, cp[k].rtf_cpu);
        worst = fmax(worst, fabs(cp[k].residual) / cp[k].throughput);
        worst_servo = fmax(worst_servo, fabs(cp[k].servo_residual) / cp[k].servo_throughput);
    }
    printf("simulated %.0f s in %.1f s wall (%.1fx real time), %ld steps, %ld mode switches\n",
           cp[n - 1].t, wall, cp[n - 1].t / wall, cp[n - 1].steps, cp[n - 1].mode_switches);
    printf("resident size: %.2f MiB at start, %.2f after create, %.2f after the first segment, "
           "%.2f at the end\n", rss_start, rss_created, cp[0].rss_mb, cp[n - 1].rss_mb);
    printf("CPU real-time factor per segment: %.1f ... %.1f (last/first %.2f)\n", lo, hi,
           cp[n - 1].rtf_cpu / cp[0].rtf_cpu);
    printf("energy residual / throughput: whole system <= %.3g (bound 1e-9), servo side <= %.3g "
           "(bound 1e-5)\n", worst, worst_servo);
    int ok = worst <= 1e-9 && worst_servo <= 1e-5 && cp[n - 1].rtf_cpu >= cp[0].rtf_cpu / 1.5 &&
             cp[n - 1].rss_mb - cp[0].rss_mb <= 16.0;
    printf("verdict: %s\n", ok ? "ok" : "OUT OF BOUNDS");
    scn_sim_destroy(sim);
    scn_scene_free(scene);
    return ok ? 0 : 1;
}
