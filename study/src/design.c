/* The designs of a sweep (std_sweep.h): full grid, Latin hypercube, Monte Carlo.
 * Every random number comes from one Mersenne Twister (GSL's mt19937) seeded with the file's
 * seed and drawn in a fixed order on the rank that builds the design, so the rows depend only
 * on the file. LHS and Monte Carlo both map a uniform u in (0, 1) through the parameter's
 * quantile function; LHS takes u = (stratum + U) / n with the strata of each parameter in a
 * random permutation. */
#include "study/std_sweep.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

/* The number of grid levels of p. */
static long levels_of(const std_param *p)
{
    return p->dist == STD_DIST_VALUES ? p->nvalues : p->levels;
}

long std_sweep_rows(const std_sweep *sw)
{
    if (!sw) return 0;
    if (sw->design != STD_DESIGN_GRID) return sw->samples;
    long n = 1;
    for (int i = 0; i < sw->nparams; i++) {
        long l = levels_of(&sw->params[i]);
        if (l > 0 && n > 200000000L / l) return 200000000L; /* caught by the loader's limit */
        n *= l;
    }
    return n;
}

/* Level k of a grid parameter. */
static double grid_level(const std_param *p, long k)
{
    if (p->dist == STD_DIST_VALUES) return p->values[k];
    return p->lo + (p->hi - p->lo) * (double)k / (double)(p->levels - 1);
}

/* The quantile of p at u in (0, 1). */
static double quantile(const std_param *p, double u)
{
    switch (p->dist) {
    case STD_DIST_VALUES: {
        long k = (long)floor(u * p->nvalues);
        return p->values[k < p->nvalues ? k : p->nvalues - 1];
    }
    case STD_DIST_NORMAL: return p->mean + p->sd * gsl_cdf_ugaussian_Pinv(u);
    default: return p->lo + (p->hi - p->lo) * u;
    }
}

double *std_design_make(const std_sweep *sw)
{
    long rows = std_sweep_rows(sw);
    int np = sw->nparams;
    double *x = malloc((size_t)(rows > 0 ? rows : 1) * (size_t)np * sizeof *x);
    if (!x) return NULL;
    if (sw->design == STD_DESIGN_GRID) {
        for (long r = 0; r < rows; r++) {
            long rest = r;
            for (int j = np - 1; j >= 0; j--) { /* the last parameter varies fastest */
                long l = levels_of(&sw->params[j]);
                x[r * np + j] = grid_level(&sw->params[j], rest % l);
                rest /= l;
            }
        }
        return x;
    }
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    size_t *perm = sw->design == STD_DESIGN_LHS ? malloc((size_t)rows * sizeof *perm) : NULL;
    if (!rng || (sw->design == STD_DESIGN_LHS && !perm)) {
        gsl_rng_free(rng);
        free(perm);
        free(x);
        return NULL;
    }
    gsl_rng_set(rng, sw->seed);
    if (sw->design == STD_DESIGN_LHS) {
        for (int j = 0; j < np; j++) { /* parameter by parameter: a permutation, then offsets */
            for (long r = 0; r < rows; r++) perm[r] = (size_t)r;
            gsl_ran_shuffle(rng, perm, (size_t)rows, sizeof *perm);
            for (long r = 0; r < rows; r++) {
                double u = ((double)perm[r] + gsl_rng_uniform_pos(rng)) / (double)rows;
                x[r * np + j] = quantile(&sw->params[j], u);
            }
        }
    } else {
        for (long r = 0; r < rows; r++) /* row by row, so adding rows keeps the first ones */
            for (int j = 0; j < np; j++) x[r * np + j] = quantile(&sw->params[j], gsl_rng_uniform_pos(rng));
    }
    free(perm);
    gsl_rng_free(rng);
    return x;
}
