/* A long run in segments, measured at the end of each (tests/sim/sim_long_flight.c runs a
 * stretch of scenes/long-orbit.yaml, bench/long_flight.c the whole hour): the wall time and
 * real-time factor of the segment, the resident set size of the process, the energy balance
 * and the throughput it is judged against. Only the public API and /proc/self/statm.
 * Include it before any system header (it needs _POSIX_C_SOURCE). */
#ifndef SCANSIM_TESTS_SIM_LONG_FLIGHT_RUN_H
#define SCANSIM_TESTS_SIM_LONG_FLIGHT_RUN_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* clock_gettime, sysconf */
#endif
#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#include "scansim/scansim.h"

typedef struct lf_checkpoint {
    double t;             /* simulated time at the end of the segment (s) */
    double wall;          /* wall time of the segment (s) */
    double rtf;           /* simulated / wall time of the segment */
    double rtf_cpu;       /* simulated / CPU time of the segment: what the code costs, less
                             sensitive than wall time to other work on the machine */
    double rss_mb;        /* resident set size of the process (MiB) */
    double residual;      /* whole-system energy balance: inputs - dissipated - change (J) */
    double throughput;    /* |electrical in| + |control work| + |drag work| + |disturbance
                             work| + dissipated: the energy that flowed (J) */
    double servo_residual;   /* servo side: electrical in - change of servo stored -
                                dissipated - servo work (J) */
    double servo_throughput; /* electrical in + dissipated + |servo work| (J) */
    long steps, mode_switches;
} lf_checkpoint;

static inline double lf_clock(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Resident set size of this process (MiB), or NaN. */
static inline double lf_rss_mb(void)
{
    long pages_total = 0, pages_resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return NAN;
    int ok = fscanf(f, "%ld %ld", &pages_total, &pages_resident) == 2;
    fclose(f);
    return ok ? (double)pages_resident * (double)sysconf(_SC_PAGESIZE) / (1024.0 * 1024.0) : NAN;
}

/* Counts the servo mode switches ("mode" events). */
static inline int lf_count_modes(double t, const char *kind, const char *detail, void *ud)
{
    (void)t;
    (void)detail;
    if (kind[0] == 'm' && kind[1] == 'o') ++*(long *)ud;
    return 0;
}

/* Run sim from its present time to t_end in n segments, filling cp[0..n-1]. The event
 * listener is taken for counting mode switches. Returns 0 or the failing status (err). */
static inline int lf_run(scn_sim *sim, double t_end, int n, lf_checkpoint *cp, scn_error *err)
{
    scn_energy e0;
    if (scn_sim_energy(sim, &e0)) return SCN_ERR_STATE;
    long modes = 0;
    scn_sim_set_event_listener(sim, lf_count_modes, &modes);
    double t0 = scn_sim_time(sim);
    for (int k = 0; k < n; k++) {
        double t = t0 + (t_end - t0) * (k + 1) / n;
        double w0 = lf_clock(CLOCK_MONOTONIC), c0 = lf_clock(CLOCK_PROCESS_CPUTIME_ID);
        int rc = scn_sim_run_until(sim, t, err);
        if (rc) return rc;
        lf_checkpoint *c = &cp[k];
        c->wall = lf_clock(CLOCK_MONOTONIC) - w0;
        double cpu = lf_clock(CLOCK_PROCESS_CPUTIME_ID) - c0, dt = t - (k ? cp[k - 1].t : t0);
        c->t = t;
        c->rtf = c->wall > 0 ? dt / c->wall : 0.0;
        c->rtf_cpu = cpu > 0 ? dt / cpu : 0.0;
        c->rss_mb = lf_rss_mb();
        scn_energy e;
        scn_sim_energy(sim, &e);
        double in = e.electrical_in + e.control_work + e.drag_work + e.disturbance_work;
        c->residual = in - e.dissipated - (e.kinetic + e.potential + e.servo_stored - e.initial_total);
        c->throughput = fabs(e.electrical_in) + fabs(e.control_work) + fabs(e.drag_work) +
                        fabs(e.disturbance_work) + e.dissipated;
        c->servo_residual = e.electrical_in - (e.servo_stored - e0.servo_stored) - e.dissipated - e.servo_work;
        c->servo_throughput = fabs(e.electrical_in) + e.dissipated + fabs(e.servo_work);
        scn_stats st;
        scn_sim_stats(sim, &st);
        c->steps = st.steps;
        c->mode_switches = modes;
    }
    scn_sim_set_event_listener(sim, NULL, NULL);
    return SCN_OK;
}

/* One line per checkpoint. */
static inline void lf_print(FILE *to, const lf_checkpoint *cp, int n)
{
    fprintf(to, "%9s %8s %8s %8s %9s %12s %12s %10s %12s %12s %10s %9s %8s\n", "t_s", "wall_s", "rtf",
            "rtf_cpu", "rss_MiB", "residual_J", "through_J", "ratio", "servo_res_J", "servo_thr_J", "ratio",
            "steps", "switches");
    for (int k = 0; k < n; k++) {
        const lf_checkpoint *c = &cp[k];
        fprintf(to, "%9.1f %8.3f %8.1f %8.1f %9.2f %12.4g %12.4g %10.3g %12.4g %12.4g %10.3g %9ld %8ld\n",
                c->t, c->wall, c->rtf, c->rtf_cpu, c->rss_mb, c->residual, c->throughput,
                fabs(c->residual) / c->throughput, c->servo_residual, c->servo_throughput,
                fabs(c->servo_residual) / c->servo_throughput, c->steps, c->mode_switches);
    }
}

#endif
