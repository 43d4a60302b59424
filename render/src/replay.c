/* A saved run drawn again: every row of timeseries.csv is one sample for the frame writer, the
 * phase names come from events.csv, r_S from scene.resolved.yaml. */
#define _POSIX_C_SOURCE 200809L
#include "render/replay.h"
#include "render/table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Phase changes from events.csv: rows "t,kind,detail" with kind "phase". */
typedef struct phases {
    size_t n;
    double *t;
    char **name;      /* the phase entered at t[i] */
    char initial[64]; /* the phase left at the first change (shown before it) */
} phases;

/* The names in a phase event's detail: "SEARCH -> TRACK: detected at 41914 m" gives from
 * "SEARCH" and to "TRACK"; a detail without an arrow is the new phase's name (up to a colon)
 * and from is empty. */
static void phase_names(const char *detail, char *from, char *to, size_t n)
{
    const char *arrow = strstr(detail, "->"), *start = arrow ? arrow + 2 : detail;
    from[0] = 0;
    if (arrow) {
        size_t k = (size_t)(arrow - detail);
        while (k > 0 && detail[k - 1] == ' ')
            k--;
        snprintf(from, n, "%.*s", (int)k, detail);
    }
    while (*start == ' ')
        start++;
    size_t k = strcspn(start, ":");
    while (k > 0 && start[k - 1] == ' ')
        k--;
    snprintf(to, n, "%.*s", (int)k, start);
}

static void phases_free(phases *p)
{
    for (size_t i = 0; i < p->n; i++)
        free(p->name[i]);
    free(p->t);
    free(p->name);
    memset(p, 0, sizeof *p);
}

/* Reads one CSV field at *s (quoted with "" escapes, or bare) into out; advances *s. */
static void csv_field(const char **s, char *out, size_t n)
{
    const char *p = *s;
    size_t k = 0;
    if (*p == '"') {
        for (p++; *p && !(*p == '"' && p[1] != '"'); p++) {
            if (*p == '"') p++;
            if (k + 1 < n) out[k++] = *p;
        }
        if (*p == '"') p++;
    } else {
        for (; *p && *p != ','; p++)
            if (k + 1 < n) out[k++] = *p;
    }
    out[k] = 0;
    if (*p == ',') p++;
    *s = p;
}

static int phases_read(const char *run_dir, phases *ph, char *err, size_t errlen)
{
    memset(ph, 0, sizeof *ph);
    char path[4096], line[1024], field[3][256];
    snprintf(path, sizeof path, "%s/events.csv", run_dir);
    FILE *f = fopen(path, "r");
    if (!f) return 0; /* no events: no phase names */
    size_t lineno = 0;
    int rc = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        line[strcspn(line, "\r\n")] = 0;
        if (lineno == 1 || !line[0]) continue; /* header */
        const char *s = line;
        for (int i = 0; i < 3; i++)
            csv_field(&s, field[i], sizeof field[i]);
        if (strcmp(field[1], "phase")) continue;
        char *end;
        double t = strtod(field[0], &end);
        if (end == field[0] || *end) {
            if (err) snprintf(err, errlen, "%s:%zu: t: not a number: '%s'", path, lineno, field[0]);
            rc = -1;
            break;
        }
        double *nt = realloc(ph->t, (ph->n + 1) * sizeof *nt);
        if (nt) ph->t = nt;
        char **nn = realloc(ph->name, (ph->n + 1) * sizeof *nn);
        if (nn) ph->name = nn;
        char from[64], to[64];
        phase_names(field[2], from, to, sizeof to);
        if (ph->n == 0) snprintf(ph->initial, sizeof ph->initial, "%s", from);
        char *name = strdup(to);
        if (!nt || !nn || !name) {
            free(name);
            if (err) snprintf(err, errlen, "%s: out of memory", path);
            rc = -1;
            break;
        }
        ph->t[ph->n] = t;
        ph->name[ph->n++] = name;
    }
    fclose(f);
    if (rc) phases_free(ph);
    return rc;
}

/* Column indices of the quantities a frame shows; -1 for an optional column that is absent. */
enum { C_T, C_X, C_Y, C_Z, C_PSI, C_THETA, C_PHI, C_ALPHA, C_EPSILON, NREQUIRED = C_EPSILON + 1 };
enum {
    O_ALPHA_D,
    O_EPSILON_D,
    O_MODE_AZ,
    O_MODE_EL,
    O_PE,
    O_TX,
    O_TY,
    O_TZ,
    O_RANGE,
    O_PHASE,
    NOPTIONAL
};
static const char *const required[NREQUIRED] = {"t",     "x",   "y",     "z",      "psi",
                                                "theta", "phi", "alpha", "epsilon"};
static const char *const optional[NOPTIONAL] = {
    "alpha_d",  "epsilon_d", "mode_az",  "mode_el", "pointing_error",
    "target_x", "target_y",  "target_z", "range",   "phase"};

typedef struct columns {
    int req[NREQUIRED], opt[NOPTIONAL];
    double req_si[NREQUIRED], opt_si[NOPTIONAL];
} columns;

static double opt_value(const rnd_table *t, const columns *c, size_t r, int k)
{
    return c->opt[k] < 0 ? NAN : rnd_table_at(t, r, c->opt[k]) * c->opt_si[k];
}

/* Where a replay is in the phase changes. */
typedef struct phase_cursor {
    size_t next_event; /* by time: the first event after the last row */
    size_t changes;    /* by the phase column: changes seen so far */
    double last;       /* the phase column's last value */
} phase_cursor;

/* The phase name of row r. With a numeric phase column, its k-th change is the k-th phase
 * event, so the name changes on exactly the row where the simulation's phase did (an event
 * time and a sample time may coincide); without one, the last event at or before the row's
 * time names it. Before the first change: the phase the first event leaves. A column without
 * events shows "phase N". Returns NULL when nothing names a phase. */
static const char *phase_at(const phases *ph, const rnd_table *tab, const columns *c, size_t r,
                            phase_cursor *pc, char *buf, size_t n)
{
    double t = rnd_table_at(tab, r, c->req[C_T]);
    double num = opt_value(tab, c, r, O_PHASE);
    while (pc->next_event < ph->n && ph->t[pc->next_event] <= t)
        pc->next_event++;
    size_t k = pc->next_event;
    if (c->opt[O_PHASE] >= 0 && ph->n) {
        if (r > 0 && isfinite(num) && isfinite(pc->last) && num != pc->last) pc->changes++;
        if (isfinite(num)) pc->last = num;
        k = pc->changes <= ph->n ? pc->changes : ph->n;
    }
    if (k > 0) return ph->name[k - 1];
    if (ph->initial[0]) return ph->initial;
    if (isfinite(num)) {
        snprintf(buf, n, "phase %g", num);
        return buf;
    }
    return NULL;
}

int rnd_replay(const char *run_dir, const char *out_dir, const rnd_frame_options *o,
               rnd_progress_fn progress, void *ud, rnd_frame_stats *stats, char *err, size_t errlen)
{
    rnd_frame_options opt = o ? *o : rnd_frame_options_default();
    if (rnd_frame_options_check(&opt, err, errlen) < 0) return -1;
    char path[4096];
    snprintf(path, sizeof path, "%s/timeseries.csv", run_dir);
    rnd_run_info info;
    if (rnd_run_info_read(run_dir, &info, err, errlen) < 0) return -1;
    rnd_table tab;
    if (rnd_table_read(path, &tab, err, errlen) < 0) return -1;
    columns c;
    for (int k = 0; k < NREQUIRED; k++) {
        c.req[k] = rnd_table_column(&tab, required[k], &c.req_si[k]);
        if (c.req[k] < 0) {
            if (err)
                snprintf(err, errlen, "%s:1: no column '%s' (nor %s_<unit>)", path, required[k],
                         required[k]);
            rnd_table_free(&tab);
            return -1;
        }
    }
    for (int k = 0; k < NOPTIONAL; k++)
        c.opt[k] = rnd_table_column(&tab, optional[k], &c.opt_si[k]);
    if (tab.nrows == 0) {
        if (err) snprintf(err, errlen, "%s:2: no rows after the header", path);
        rnd_table_free(&tab);
        return -1;
    }
    for (size_t r = 1; r < tab.nrows; r++)
        if (rnd_table_at(&tab, r, c.req[C_T]) < rnd_table_at(&tab, r - 1, c.req[C_T])) {
            if (err) snprintf(err, errlen, "%s:%zu: t: time goes back", path, r + 2);
            rnd_table_free(&tab);
            return -1;
        }
    phases ph;
    if (phases_read(run_dir, &ph, err, errlen) < 0) {
        rnd_table_free(&tab);
        return -1;
    }
    rnd_frames *w = rnd_frames_open(out_dir, &opt, err, errlen);
    if (!w) {
        rnd_table_free(&tab);
        phases_free(&ph);
        return -1;
    }
    int has_target = c.opt[O_TX] >= 0 && c.opt[O_TY] >= 0 && c.opt[O_TZ] >= 0;
    phase_cursor phase_state = {0, 0, NAN};
    char phase_num[32];
    int rc = 0;
    for (size_t r = 0; r < tab.nrows && rc == 0; r++) {
        double v[NREQUIRED];
        for (int k = 0; k < NREQUIRED; k++)
            v[k] = rnd_table_at(&tab, r, c.req[k]) * c.req_si[k];
        rnd_frame_state s = rnd_frame_state_default();
        s.t = v[C_T];
        s.beam_half_angle = info.beam_half_angle;
        double pos[3] = {v[C_X], v[C_Y], v[C_Z]};
        rnd_frame_state_set_poses(&s, v[C_PSI], v[C_THETA], v[C_PHI], pos, v[C_ALPHA], v[C_EPSILON],
                                  info.r_S);
        s.alpha_d = opt_value(&tab, &c, r, O_ALPHA_D);
        s.epsilon_d = opt_value(&tab, &c, r, O_EPSILON_D);
        double m_az = opt_value(&tab, &c, r, O_MODE_AZ), m_el = opt_value(&tab, &c, r, O_MODE_EL);
        s.mode_az = isfinite(m_az) ? (int)lround(m_az) : -1;
        s.mode_el = isfinite(m_el) ? (int)lround(m_el) : -1;
        s.pointing_error = opt_value(&tab, &c, r, O_PE);
        if (has_target) {
            for (int i = 0; i < 3; i++)
                s.target_N[i] = opt_value(&tab, &c, r, O_TX + i);
            s.has_target =
                isfinite(s.target_N[0]) && isfinite(s.target_N[1]) && isfinite(s.target_N[2]);
        }
        s.range = opt_value(&tab, &c, r, O_RANGE);
        if (!isfinite(s.range) && s.has_target) {
            double d[3] = {s.target_N[0] - s.p_S[0], s.target_N[1] - s.p_S[1],
                           s.target_N[2] - s.p_S[2]};
            s.range = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        }
        s.phase = phase_at(&ph, &tab, &c, r, &phase_state, phase_num, sizeof phase_num);
        rc = rnd_frames_add(w, &s);
        if (progress) progress(r + 1, tab.nrows, ud);
    }
    if (rc && err) snprintf(err, errlen, "%s", rnd_frames_error(w));
    char cerr[512];
    if (rnd_frames_close(w, stats, cerr, sizeof cerr) < 0 && rc == 0) {
        if (err) snprintf(err, errlen, "%s", cerr);
        rc = -1;
    }
    rnd_table_free(&tab);
    phases_free(&ph);
    return rc;
}
