/* Step-response metrics (srv_metrics.h). Samples should be dense enough for the settling and
 * rise times: they are read at the sample times, without interpolation. */
#include "servo/rig/srv_metrics.h"

#include <math.h>

int srv_step_metrics_compute(const double *t, const double *y, const double *aux, size_t n,
                             double t_step, double y0, double y_final, srv_step_metrics *m)
{
    if (!t || !y || !m || n < 2 || y_final == y0) return -1;
    double step = y_final - y0, sgn = step > 0 ? 1.0 : -1.0;
    double over = 0, settle = 0, peak = 0, t10 = NAN, t90 = NAN, t_last = NAN;
    int out_at_end = 0;
    for (size_t k = 0; k < n; k++) {
        if (aux && fabs(aux[k]) > peak) peak = fabs(aux[k]);
        if (t[k] < t_step) continue;
        double frac = (y[k] - y0) / step;
        double ex = sgn * (y[k] - y_final) / fabs(step) * 100.0;
        if (ex > over) over = ex;
        out_at_end = !(fabs(y[k] - y_final) <= 0.02 * fabs(step)); /* NaN: outside */
        if (out_at_end) settle = t[k] - t_step;
        t_last = t[k] - t_step;
        if (isnan(t10) && frac >= 0.1) t10 = t[k];
        if (isnan(t90) && frac >= 0.9) t90 = t[k];
    }
    m->overshoot_pct = over;
    /* the last sample outside the band is only a settling time if the response then stays
     * inside for a while: a record that ends outside, or just as a limit cycle crosses the
     * band, has not settled (isnan(t_last): no sample after the step) */
    int settled = !isnan(t_last) && !out_at_end && t_last - settle >= SRV_SETTLE_TAIL * t_last;
    m->settling_s = settled ? settle : NAN;
    m->rise_s = t90 - t10;
    m->peak_abs = peak;
    return 0;
}
