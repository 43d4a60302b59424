/* The two engines side by side (issue 10, item 7): for each scene, the Simbody engine (CVODE)
 * and the bond-graph engine (IDA) at the scene's own tolerances, no output files: wall time
 * (median of 5 runs), integrator steps, model evaluations (CVODE right-hand sides and IDA
 * residuals, Jacobian ones included), Jacobians formed, real-time factor, and the ratio of the
 * wall times.
 * Usage: validate_bench_engines [SCENE.yaml ...] (default: maneuver-hold and servo-step). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>

#include "bench_clock.h"

#include "scansim/scansim.h"

#define RUNS 5

static int measure(const char *path, const char *engine, double *wall, scn_stats *st, double *until)
{
    double w[RUNS];
    for (int r = 0; r < RUNS; r++) {
        scn_error err;
        char msg[1024];
        scn_scene *sc = scn_scene_load(path, &err);
        if (!sc || scn_scene_set_text(sc, "engine", engine, &err)) {
            fprintf(stderr, "%s\n", scn_error_format(&err, msg, sizeof msg));
            scn_scene_free(sc);
            return 1;
        }
        *until = scn_scene_until(sc);
        double t0 = bench_now();
        scn_sim *sim = scn_sim_create(sc, &err);
        scn_scene_free(sc);
        if (!sim || scn_sim_run_until(sim, *until, &err)) {
            fprintf(stderr, "%s (%s): %s\n", path, engine, scn_error_format(&err, msg, sizeof msg));
            scn_sim_destroy(sim);
            return 1;
        }
        w[r] = bench_now() - t0;
        scn_sim_stats(sim, st);
        scn_sim_destroy(sim);
    }
    *wall = bench_median(w, RUNS);
    return 0;
}

int main(int argc, char **argv)
{
    const char *defaults[] = {SCANSIM_SOURCE_DIR "/scenes/maneuver-hold.yaml",
                              SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml"};
    const char **scenes = argc > 1 ? (const char **)argv + 1 : defaults;
    int n = argc > 1 ? argc - 1 : 2, rc = 0;
    printf("%-22s %-10s %10s %8s %8s %6s %10s %8s\n", "scene", "engine", "wall (s)", "steps",
           "evals", "jacs", "x realtime", "ratio");
    for (int i = 0; i < n; i++) {
        const char *name = strrchr(scenes[i], '/') ? strrchr(scenes[i], '/') + 1 : scenes[i];
        double wall[2] = {0, 0}, until = 0;
        scn_stats st[2];
        const char *eng[2] = {"simbody", "bondgraph"};
        for (int k = 0; k < 2; k++) {
            memset(&st[k], 0, sizeof st[k]);
            if (measure(scenes[i], eng[k], &wall[k], &st[k], &until)) {
                rc = 1;
                continue;
            }
            printf("%-22s %-10s %10.4f %8ld %8ld %6ld %10.1f", name, eng[k], wall[k], st[k].steps,
                   st[k].rhs_evals, st[k].jac_evals, wall[k] > 0 ? until / wall[k] : 0.0);
            if (k == 1 && wall[0] > 0) printf(" %7.2fx", wall[1] / wall[0]);
            printf("\n");
        }
    }
    return rc;
}
