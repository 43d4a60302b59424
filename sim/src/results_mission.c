/* The mission's part of the results (see results_mission.h). */
#include "scansim/units.h"
#include "results_mission.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mission/msn_phase.h"
#include "render/figure.h"


void sim_mission_stats_sample(sim_mission_stats *m, double pe)
{
    if (!isfinite(pe)) return;
    long bin = (long)(pe * SCN_R2D * 1000.0);
    if (bin < 0) bin = 0;
    if (bin > SIM_PE_BINS) bin = SIM_PE_BINS;
    m->pe_hist[bin]++;
    m->pe_n++;
    m->pe_in_beam += pe <= m->beam_half_angle;
}

void sim_mission_stats_news(sim_mission_stats *m, double t, sim_mission_news what, double range)
{
    if (what == SIM_NEWS_DETECTION && m->detections++ == 0) m->t_detect = t;
    if (what == SIM_NEWS_LOSS) m->losses++;
    if (what == SIM_NEWS_SHOT && m->shots++ == 0) {
        m->t_shot = t;
        m->shot_range = range;
    }
    if (m->nnews < (int)(sizeof m->news / sizeof m->news[0])) {
        m->news[m->nnews].t = t;
        m->news[m->nnews].what = what;
        m->nnews++;
    }
}

/* The pointing error (deg) below which a fraction q of the tracking samples lie. */
static double percentile_deg(const sim_mission_stats *m, double q)
{
    long want = (long)ceil(q * (double)m->pe_n), seen = 0;
    for (long b = 0; b <= SIM_PE_BINS; b++) {
        seen += m->pe_hist[b];
        if (seen >= want && seen > 0) return (b + 0.5) / 1000.0;
    }
    return NAN;
}

static void number(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.6g", v);
    else fputs("null", f);
}

void sim_mission_stats_json(FILE *f, const sim_mission_stats *m)
{
    fprintf(f, ",\n  \"mission\": {\"detection_time_s\": ");
    number(f, m->detections ? m->t_detect : NAN);
    fprintf(f, ", \"time_to_shot_s\": ");
    number(f, m->shots && m->detections ? m->t_shot - m->t_detect : NAN);
    fprintf(f, ", \"shot_range_m\": ");
    number(f, m->shots ? m->shot_range : NAN);
    fprintf(f, ", \"detections\": %d, \"losses\": %d, \"reacquisitions\": %d,\n", m->detections,
            m->losses, m->detections > 0 ? m->detections - 1 : 0);
    fprintf(f, "    \"pointing_error_tracking_deg\": {\"samples\": %ld, \"median\": ", m->pe_n);
    number(f, m->pe_n ? percentile_deg(m, 0.5) : NAN);
    fprintf(f, ", \"p95\": ");
    number(f, m->pe_n ? percentile_deg(m, 0.95) : NAN);
    fprintf(f, ", \"within_beam_fraction\": ");
    number(f, m->pe_n ? (double)m->pe_in_beam / (double)m->pe_n : NAN);
    fprintf(f, ", \"beam_half_angle_deg\": %.6g}}", m->beam_half_angle * SCN_R2D);
}

/* Colour of each phase in the figures (palette of render/figure.h). */
static const int phase_colour[MSN_PHASE_COUNT] = {6, 0, 1, 3, 4, 2};

static const double *col_of(double *const *col, const char *name)
{
    int i = scn_sensor_index(name);
    return i >= 0 ? col[i] : NULL;
}

/* The value of column c at time t (nearest kept sample). */
static double at_time(const double *tc, const double *c, size_t n, double t)
{
    size_t best = 0;
    for (size_t i = 1; i < n; i++)
        if (fabs(tc[i] - t) < fabs(tc[best] - t)) best = i;
    return c[best];
}

/* The phases as shaded bands over time. Returns the number of bands written. */
static int phase_bands(const double *tc, const double *ph, size_t n, rnd_band *bands, int max)
{
    int nb = 0;
    size_t start = 0;
    for (size_t i = 1; i <= n && nb < max; i++) {
        if (i < n && ph[i] == ph[start]) continue;
        int p = (int)ph[start];
        if (p >= 0 && p < MSN_PHASE_COUNT) {
            bands[nb].x0 = tc[start];
            bands[nb].x1 = i < n ? tc[i] : tc[n - 1];
            bands[nb].colour = phase_colour[p];
            bands[nb].label = msn_phase_name((msn_phase)p);
            nb++;
        }
        start = i;
    }
    return nb;
}

int sim_mission_figures(const char *dir, const char *title, double *const *col, size_t n,
                        const sim_mission_stats *m, char *err, size_t errlen)
{
    const double *tc = col_of(col, "t"), *x = col_of(col, "x"), *y = col_of(col, "y");
    const double *tx = col_of(col, "target_x"), *ty = col_of(col, "target_y"), *ph = col_of(col, "phase");
    const double *al = col_of(col, "alpha"), *ald = col_of(col, "alpha_d");
    const double *ep = col_of(col, "epsilon"), *epd = col_of(col, "epsilon_d");
    const double *pe = col_of(col, "pointing_error");
    /* per-phase copies of the aircraft's track (NaN outside the phase), angles in degrees */
    double *buf = malloc((size_t)(2 * MSN_PHASE_COUNT + 7) * n * sizeof *buf);
    if (!buf) {
        snprintf(err, errlen, "%s: out of memory for the mission figures", dir);
        return -1;
    }
    double *ex[MSN_PHASE_COUNT], *ny[MSN_PHASE_COUNT];
    double *a_deg = buf + 2 * MSN_PHASE_COUNT * n, *ad_deg = a_deg + n, *e_deg = ad_deg + n,
           *ed_deg = e_deg + n, *pe_deg = ed_deg + n, *ex_all = pe_deg + n, *tx_km = ex_all + n;
    for (int p = 0; p < MSN_PHASE_COUNT; p++) {
        ex[p] = buf + 2 * p * n;
        ny[p] = ex[p] + n;
    }
    for (size_t i = 0; i < n; i++) {
        for (int p = 0; p < MSN_PHASE_COUNT; p++) {
            /* a phase's piece includes the next sample so the track has no gaps */
            int in = (int)ph[i] == p || (i > 0 && (int)ph[i - 1] == p);
            ex[p][i] = in ? y[i] / 1000.0 : NAN; /* km: maps read better in km */
            ny[p][i] = in ? x[i] / 1000.0 : NAN;
        }
        a_deg[i] = al[i] * SCN_R2D, ad_deg[i] = ald[i] * SCN_R2D, e_deg[i] = ep[i] * SCN_R2D, ed_deg[i] = epd[i] * SCN_R2D;
        pe_deg[i] = pe[i] * SCN_R2D;
        ex_all[i] = ty[i] / 1000.0;
        tx_km[i] = tx[i] / 1000.0;
    }
    /* fig 13: the tracks in the north-east plane, coloured by phase, events marked */
    rnd_curve curves[MSN_PHASE_COUNT + 4];
    int nc = 0;
    for (int p = 0; p < MSN_PHASE_COUNT; p++) {
        int any = 0;
        for (size_t i = 0; i < n && !any; i++) any = (int)ph[i] == p;
        if (!any) continue;
        curves[nc++] = (rnd_curve){msn_phase_name((msn_phase)p), ex[p], ny[p], n, phase_colour[p], RND_LINE, 0};
    }
    curves[nc++] = (rnd_curve){"target", ex_all, tx_km, n, 7, RND_DASHED, 0};
    double mx[3][64], my[3][64];
    int nm[3] = {0, 0, 0};
    for (int k = 0; k < m->nnews; k++) {
        int w = (int)m->news[k].what;
        mx[w][nm[w]] = at_time(tc, y, n, m->news[k].t) / 1000.0;
        my[w][nm[w]] = at_time(tc, x, n, m->news[k].t) / 1000.0;
        nm[w]++;
    }
    static const char *const news_name[3] = {"detection", "loss", "shot"};
    static const int news_mark[3] = {1, 2, 3}, news_colour[3] = {2, 1, 3};
    for (int w = 0; w < 3; w++)
        if (nm[w]) curves[nc++] = (rnd_curve){news_name[w], mx[w], my[w], (size_t)nm[w], news_colour[w], RND_MARKS, news_mark[w]};
    char head[256], path[1200];
    snprintf(head, sizeof head, "%s: aircraft and target tracks (figure 13)", title);
    rnd_axes xy = {.title = head, .xlabel = "east (km)", .ylabel = "north (km)", .equal = 1,
                   .curves = curves, .ncurves = nc};
    snprintf(path, sizeof path, "%s/fig13_xy.png", dir);
    int rc = rnd_plot_axes(path, 1000, 900, &xy, 1, err, errlen);
    /* fig 14 and the elevation: angle and demand against time, phases shaded */
    rnd_band bands[256];
    int nb = phase_bands(tc, ph, n, bands, 256);
    /* the demand drawn last, dashed: where the servo follows it closely both stay visible */
    rnd_curve az[2] = {{"alpha (resolver)", tc, a_deg, n, 0, RND_LINE, 0}, {"alpha_d (demand)", tc, ad_deg, n, 1, RND_DASHED, 0}};
    snprintf(head, sizeof head, "%s: azimuth sweep of the scanner (figure 14)", title);
    rnd_axes a14 = {.title = head, .xlabel = "t (s)", .ylabel = "azimuth (deg)", .curves = az, .ncurves = 2,
                    .bands = bands, .nbands = nb};
    snprintf(path, sizeof path, "%s/fig14_azimuth.png", dir);
    if (!rc) rc = rnd_plot_axes(path, 1200, 600, &a14, 1, err, errlen);
    rnd_curve el[2] = {{"epsilon (resolver)", tc, e_deg, n, 0, RND_LINE, 0}, {"epsilon_d (demand)", tc, ed_deg, n, 1, RND_DASHED, 0}};
    snprintf(head, sizeof head, "%s: elevation of the antenna", title);
    rnd_axes ael = {.title = head, .xlabel = "t (s)", .ylabel = "elevation (deg)", .curves = el, .ncurves = 2,
                    .bands = bands, .nbands = nb};
    snprintf(path, sizeof path, "%s/fig_elevation.png", dir);
    if (!rc) rc = rnd_plot_axes(path, 1200, 600, &ael, 1, err, errlen);
    rnd_curve pc[1] = {{"pointing error", tc, pe_deg, n, 0, RND_LINE, 0}};
    rnd_hline beam = {m->beam_half_angle * SCN_R2D, "beam half-angle"};
    snprintf(head, sizeof head, "%s: pointing error while tracking", title);
    rnd_axes ape = {.title = head, .xlabel = "t (s)", .ylabel = "pointing error (deg)", .curves = pc, .ncurves = 1,
                    .bands = bands, .nbands = nb, .hlines = &beam, .nhlines = 1};
    snprintf(path, sizeof path, "%s/fig_pointing_error.png", dir);
    int any_pe = 0;
    for (size_t i = 0; i < n && !any_pe; i++) any_pe = isfinite(pe_deg[i]);
    if (!rc && any_pe) rc = rnd_plot_axes(path, 1200, 600, &ape, 1, err, errlen);
    free(buf);
    return rc;
}
