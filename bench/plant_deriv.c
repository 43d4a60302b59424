/* Benchmark: the cost of one plant_deriv (Simbody realize through the C shim), in
 * microseconds, median over many batches, on the default path and on the reference path
 * (plant_create_reference) in the same run. Reference (docs/architecture.md): one Simbody realize of
 * this model measured about 9.5 us; a hand-written articulated-body algorithm for 8 degrees
 * of freedom would be well under 1 us. Run: build-plant/bin/plant_bench_deriv [batches] */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "plant_simbody/plant.h"

static double now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median cost (us) of one plant_deriv over nb batches of 100 calls; < 0 on failure. */
static double run(plant *pl, int nb)
{
    plant_initial ic = {{10, 20, -3000},  0.3, 0.1,  -0.2, {220, 5, -3},
                        {0.1, 0.05, 0.2}, 0.4, -0.2, 1.0,  -0.5};
    double y[PLANT_NY], yd[PLANT_NY];
    char err[256];
    if (plant_set_initial(pl, &ic, y, err, sizeof err) != 0) return -1;
    plant_inputs in = {0.5, -0.3, {1e3, 0, -9e4}, {10, -20, 5}, {100, 50, 0}};
    double *batch = malloc(sizeof(double) * (size_t)nb);
    if (!batch) return -1;
    double sink = 0;
    for (int b = 0; b < nb; b++) {
        double t0 = now_us();
        for (int k = 0; k < 100; k++) {
            y[PLANT_Y_ALPHA] += 1e-7; /* a new state every call, as in an integrator */
            if (plant_deriv(pl, 1e-3 * k, y, &in, yd) != 0) {
                free(batch);
                return -1;
            }
            sink += yd[PLANT_Y_ALPHA_DOT];
        }
        batch[b] = (now_us() - t0) / 100.0;
    }
    qsort(batch, (size_t)nb, sizeof(double), cmp);
    double med = batch[nb / 2];
    printf("  (min batch %.3f us, 90th percentile %.3f us, checksum %.3g)\n", batch[0],
           batch[(nb * 9) / 10], sink);
    free(batch);
    return med;
}

int main(int argc, char **argv)
{
    int nb = argc > 1 ? atoi(argv[1]) : 2000;
    if (nb < 10) nb = 10;
    char err[256];
    for (int k = 0; k < 4; k++) {
        const int fixed = k / 2, reference = k % 2;
        plant_params par = plant_params_default();
        par.fixed_aircraft = fixed;
        plant *pl = reference ? plant_create_reference(&par, err, sizeof err)
                              : plant_create(&par, err, sizeof err);
        if (!pl) {
            fprintf(stderr, "plant_create: %s\n", err);
            return 1;
        }
        printf("plant_deriv, %s aircraft, %s, %d x 100 calls:\n", fixed ? "fixed" : "free",
               reference ? "reference path (force subsystem, realize(Acceleration))"
                         : "default path (lazy kinematics, Simbody's inverse-dynamics and M operators)",
               nb);
        double med = run(pl, nb);
        if (med < 0) {
            fprintf(stderr, "plant_deriv failed: %s\n", plant_last_error(pl));
            plant_destroy(pl);
            return 1;
        }
        printf("  median %.3f us per call (reference: one Simbody realize of this model ~9.5 us; "
               "hand-written ABA for 8 dof < 1 us)\n",
               med);
        plant_destroy(pl);
    }
    return 0;
}
