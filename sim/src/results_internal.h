/* The results writer as the simulation feeds it (results.c). Internal to sim/. */
#ifndef SCANSIM_SIM_RESULTS_INTERNAL_H
#define SCANSIM_SIM_RESULTS_INTERNAL_H

#include "render/figure.h"
#include "scansim/scansim.h"

/* One output sample: a timeseries row and the kept plot columns. Returns 0 or < 0 when the
 * file cannot be written (sim_results_error says which and why). */
int sim_results_sample(scn_results *res, const scn_sensors *s);

/* One event row. Returns 0 or < 0 as above. */
int sim_results_event(scn_results *res, double t, const char *kind, const char *detail);

/* A detection, a loss or the shot of the mission at t (range in m): the summary's mission
 * figures and the markers of figure 13. what is a sim_mission_news. res may be NULL. */
void sim_results_mission_news(scn_results *res, double t, int what, double range);

/* The simulation that feeds res (scn_sim_set_results), or NULL; sim NULL detaches. The
 * results remember it so that scn_results_close detaches whatever sim it is given. */
void sim_results_attach(scn_results *res, scn_sim *sim);
scn_sim *sim_results_fed_by(const scn_results *res);

/* Why the last write failed, naming the file ("" before any failure). */
const char *sim_results_error(const scn_results *res);

/* The plots of a run from its kept columns (results_plots.c): scanner.png, aircraft.png,
 * track.png in dir, drawn on canvas (NULL: one of their own; the canvas is finished, its
 * PNGs complete, on return). col holds n values of each sample-table column. Returns 0 or < 0
 * with a message naming the file in err. */
int sim_results_plots(rnd_canvas *canvas, const char *dir, const char *title, double *const *col,
                      size_t n, char *err, size_t errlen);

/* Have canvas's pages made ready for the plots of sim_results_plots on a thread of its own
 * (rnd_canvas_prepare), while the run goes on. */
void sim_results_plots_prepare(rnd_canvas *canvas);

#endif
