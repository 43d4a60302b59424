/* Step-response metrics of a sampled response (srv_ prefix, library scansim_servo_rig). */
#ifndef SCANSIM_SERVO_RIG_SRV_METRICS_H
#define SCANSIM_SERVO_RIG_SRV_METRICS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Metrics of a step from y0 to y_final. */
typedef struct srv_step_metrics {
    double overshoot_pct; /* largest excursion beyond y_final, % of the step (>= 0) */
    double settling_s;    /* last time |y - y_final| > 2 % of the step, after the step (s);
                           * NAN when not settled: the record ends outside the band, or
                           * inside it for less than SRV_SETTLE_TAIL of the time after the
                           * step (a limit cycle crossing the band as the record ends) */
    double rise_s;        /* time from 10 % to 90 % of the step (s); NAN if 90 % never reached */
    double peak_abs;      /* largest |aux| (e.g. current) over the samples; 0 if aux NULL */
} srv_step_metrics;

/* The least part of the record after the step that the response must spend inside the 2 %
 * band at its end to count as settled. */
#define SRV_SETTLE_TAIL 0.1

/* Metrics of n samples (t[k], y[k]) of a step at t_step from y0 to y_final (y_final != y0);
 * aux[n] may be NULL. Returns 0, or < 0 for bad arguments. */
int srv_step_metrics_compute(const double *t, const double *y, const double *aux, size_t n,
                             double t_step, double y0, double y_final, srv_step_metrics *m);

#ifdef __cplusplus
}
#endif
#endif
