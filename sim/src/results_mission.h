/* The mission's part of the results (results_mission.c): its figures in summary.json and the
 * paper's figures 13 and 14. Internal to sim/. */
#ifndef SCANSIM_SIM_RESULTS_MISSION_H
#define SCANSIM_SIM_RESULTS_MISSION_H

#include <stdio.h>

#include "scansim/scansim.h"

typedef enum sim_mission_news { SIM_NEWS_DETECTION, SIM_NEWS_LOSS, SIM_NEWS_SHOT } sim_mission_news;

/* Pointing errors while tracking as a histogram (median and 95th percentile at constant
 * memory), the detections, losses and the shot. */
#define SIM_PE_BINS 20000            /* 1 mdeg bins up to 20 deg, then one overflow bin */
typedef struct sim_mission_stats {
    int active;
    double beam_half_angle;          /* rad */
    long pe_hist[SIM_PE_BINS + 1];
    long pe_n, pe_in_beam;
    double t_detect, t_shot, shot_range;
    int detections, losses, shots;
    struct { double t; sim_mission_news what; } news[64];
    int nnews;
} sim_mission_stats;

/* Record a tracking sample's pointing error (NaN: not tracking, ignored). */
void sim_mission_stats_sample(sim_mission_stats *m, double pointing_error);

/* Record a detection, a loss or the shot at t (range in m). */
void sim_mission_stats_news(sim_mission_stats *m, double t, sim_mission_news what, double range);

/* The "mission" object of summary.json. */
void sim_mission_stats_json(FILE *f, const sim_mission_stats *m);

/* fig13_xy.png, fig14_azimuth.png, fig_elevation.png, fig_pointing_error.png in dir from the
 * kept sample columns (col: one array per sample-table column, n rows). Returns 0 or < 0 with
 * the file named in err. */
int sim_mission_figures(const char *dir, const char *title, double *const *col, size_t n,
                        const sim_mission_stats *m, char *err, size_t errlen);

#endif
