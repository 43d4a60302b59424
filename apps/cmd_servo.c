/* scansim servo: tools of a servo engineer for one axis on its rigid load inertia.
 *   scansim servo step --axis az|el --deg D [--mode position|velocity] [--t-end T] [--out DIR]
 *   scansim servo bode --axis az|el --loop current|velocity|position [--out DIR]
 * step: position mode steps the position demand by D deg (rate demand 0); velocity mode steps
 * the rate demand by D deg/s. Writes DIR/step.csv and DIR/step.png and prints the metrics.
 * bode: the linearised open- and closed-loop responses, DIR/bode.csv and DIR/bode.png, and
 * the margins. Default DIR: out/servo-<cmd>-<axis>. */
#define _POSIX_C_SOURCE 200809L
#include "scansim/units.h"
#include "commands.h"
#include "render/csv.h"
#include "render/files.h"
#include "render/plot.h"
#include "scansim/scansim.h"
#include "scene/scene.h"
#include "servo/rig/srv_bode.h"
#include "servo/rig/srv_metrics.h"
#include "servo/rig/srv_rig.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>


static void usage(FILE *to)
{
    fprintf(to,
            "usage: scansim servo step --axis az|el --deg D [--mode position|velocity]\n"
            "                          [--t-end T] [--scene FILE] [--set KEY=VALUE ...] [--out DIR]\n"
            "       scansim servo bode --axis az|el --loop current|velocity|position\n"
            "                          [--scene FILE] [--set KEY=VALUE ...] [--out DIR]\n"
            "One servo axis on the rigid load of the scanner's bodies (docs/servo.md).\n"
            "step: position mode steps the position demand by D deg; velocity mode steps the\n"
            "      rate demand by D deg/s. T is the simulated time in s (default 1). Writes\n"
            "      DIR/step.csv (units in step.units.csv) and DIR/step.png, prints overshoot, rise\n"
            "      and settling.\n"
            "bode: the linearised loop: DIR/bode.csv (units in bode.units.csv) and DIR/bode.png\n"
            "      (the margins marked), prints the margins, crossover, bandwidth and closed-loop\n"
            "      peak.\n"
            "--scene FILE takes the axis' parameters (servo.<axis>.*) and the load inertia (the\n"
            "      gimbal's and antenna's mass properties) from a scene; --set KEY=VALUE changes\n"
            "      any scene key first, with the scene file's checks (servo.azimuth.K_p=120).\n"
            "Default DIR: out/servo-<step|bode>-<axis>.\n");
}


typedef struct step_data {
    int velocity;  /* 1: rate step */
    double target; /* rad or rad/s */
    size_t n, cap;
    double *cols[18]; /* column buffers */
    rnd_csv *csv;
    int csv_failed;
} step_data;

/* step.csv's columns; their units go to step.units.csv (render/csv.h) */
static const rnd_csv_column step_columns[18] = {
    {"t", "s", "time from the step"},
    {"mode", "1", "servo mode (0 position, 1 velocity)"},
    {"theta_d", "deg", "angle demand"},
    {"theta_L", "deg", "load (joint) angle"},
    {"rate_d", "deg/s", "rate demand"},
    {"rate_m", "deg/s", "measured load rate (tachometer over N_2)"},
    {"u", "V", "controller command"},
    {"i", "A", "motor current"},
    {"v_m", "V", "motor voltage"},
    {"tau_L", "N m", "torque on the load"},
    {"omega_m", "rad/s", "motor rate"},
    {"delta", "rad", "gearbox twist (motor side)"},
    {"u_i", "V", "position loop integrator"},
    {"x_b", "V", "velocity loop integrator"},
    {"P_in", "W", "electrical power in"},
    {"P_diss", "W", "power dissipated"},
    {"P_load", "W", "power into the load"},
    {"E_stored", "J", "energy stored in the axis"}};

static int step_demand(double t, double *th, double *rd, double *ue, void *user)
{
    const step_data *d = user;
    (void)t;
    *ue = 0.0;
    if (d->velocity) {
        *th = 0.0;
        *rd = d->target;
    } else {
        *th = d->target;
        *rd = 0.0;
    }
    return 0;
}

static int step_observer(const srv_rig_sample *s, void *user)
{
    step_data *d = user;
    if (s->event == 1) return 0; /* keep the state after a switch only */
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 2048;
        for (int c = 0; c < 18; c++) {
            double *p = realloc(d->cols[c], cap * sizeof(double));
            if (!p) return -1;
            d->cols[c] = p;
        }
        d->cap = cap;
    }
    const srv_outputs *o = s->out;
    double row[18] = {s->t,
                      (double)s->mode,
                      s->in->theta_d / SCN_DEG,
                      s->x[SRV_RIG_THETA_L] / SCN_DEG,
                      s->in->rate_d / SCN_DEG,
                      o->theta_m_dot / SCN_DEG,
                      o->u,
                      o->i,
                      o->v_m,
                      o->tau_L,
                      o->omega_m,
                      s->x[SRV_DELTA],
                      s->x[SRV_U_I],
                      s->x[SRV_X_B],
                      o->P_in,
                      o->P_diss,
                      o->P_load,
                      o->E_stored};
    for (int c = 0; c < 18; c++)
        d->cols[c][d->n] = row[c];
    d->n++;
    if (d->csv && rnd_csv_row(d->csv, row) < 0) d->csv_failed = 1;
    return 0;
}

/* Options of both subcommands; a NULL string or NAN number means not given. */
typedef struct servo_opts {
    const char *axis, *mode, *loop, *out, *scene;
    const char *sets[64];
    int nsets;
    double deg, t_end;
    srv_params p; /* the axis defaults */
    double J_L;   /* the axis load inertia (kg m^2) */
    char dir[1024];
} servo_opts;

/* The load inertia of an axis from the bodies' mass properties (parallel-axis theorem about
 * the axis through the scanner origin): azimuth, the gimbal box and the antenna about Z_S at
 * epsilon = 0; elevation, the antenna about Y_G. */
static double load_inertia(const scn_scene *s, int azimuth)
{
    const plant_body *g = &s->gimbal, *a = &s->antenna;
    if (azimuth)
        return g->Izz + g->mass * (g->cg[0] * g->cg[0] + g->cg[1] * g->cg[1]) + a->Izz +
               a->mass * (a->cg[0] * a->cg[0] + a->cg[1] * a->cg[1]);
    return a->Iyy + a->mass * (a->cg[0] * a->cg[0] + a->cg[2] * a->cg[2]);
}

/* --scene FILE (default: the default scene) and --set KEY=VALUE: the axis' parameters and
 * load from the scene. Returns 0 or -1 after a message naming the file, line and key. */
static int axis_from_scene(const char *cmd, servo_opts *o)
{
    scn_error err;
    char msg[1024];
    scn_scene *s = o->scene ? scn_scene_load(o->scene, &err) : scn_scene_create_default();
    if (!s) {
        fprintf(stderr, "scansim servo %s: %s\n", cmd, scn_error_format(&err, msg, sizeof msg));
        return -1;
    }
    for (int i = 0; i < o->nsets; i++) {
        char key[256];
        const char *eq = strchr(o->sets[i], '=');
        if (!eq || eq == o->sets[i] || (size_t)(eq - o->sets[i]) >= sizeof key) {
            fprintf(stderr, "scansim servo %s: --set takes KEY=VALUE, got '%s'\n", cmd, o->sets[i]);
            scn_scene_free(s);
            return -1;
        }
        snprintf(key, sizeof key, "%.*s", (int)(eq - o->sets[i]), o->sets[i]);
        if (scn_scene_set_text(s, key, eq + 1, &err)) {
            fprintf(stderr, "scansim servo %s: --set %s: %s\n", cmd, o->sets[i], scn_error_format(&err, msg, sizeof msg));
            scn_scene_free(s);
            return -1;
        }
    }
    int az = !strcmp(o->axis, "az");
    o->p = az ? s->servo.azimuth : s->servo.elevation;
    o->J_L = load_inertia(s, az);
    scn_scene_free(s);
    return 0;
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return (end == s || *end || errno || !isfinite(*v)) ? -1 : 0;
}

/* Parse argv[1..] of subcommand cmd ("step" or "bode"), fill the axis defaults and create the
 * output directory. Returns 0, 1 (--help shown), or the exit code (> 1) after a message. */
static int parse_opts(const char *cmd, int argc, char **argv, servo_opts *o)
{
    int step = !strcmp(cmd, "step");
    for (int k = 1; k < argc; k++) {
        const char *a = argv[k], *v = k + 1 < argc ? argv[k + 1] : NULL;
        double *num = NULL;
        const char **str = NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 1;
        }
        if (!strcmp(a, "--set") && v && o->nsets < 64) {
            o->sets[o->nsets++] = v;
            k++;
            continue;
        }
        if (!strcmp(a, "--axis"))
            str = &o->axis;
        else if (!strcmp(a, "--scene"))
            str = &o->scene;
        else if (!strcmp(a, "--out"))
            str = &o->out;
        else if (step && !strcmp(a, "--mode"))
            str = &o->mode;
        else if (!step && !strcmp(a, "--loop"))
            str = &o->loop;
        else if (step && !strcmp(a, "--deg"))
            num = &o->deg;
        else if (step && !strcmp(a, "--t-end"))
            num = &o->t_end;
        if ((!str && !num) || !v) {
            fprintf(stderr, "scansim servo %s: unknown or incomplete option '%s'\n", cmd, a);
            usage(stderr);
            return 2;
        }
        if (str) *str = v;
        if (num && parse_double(v, num) < 0) {
            fprintf(stderr, "scansim servo %s: %s: '%s' is not a number\n", cmd, a, v);
            return 2;
        }
        k++;
    }
    if (o->axis && !strcmp(o->axis, "az")) {
        srv_params_default_azimuth(&o->p);
        o->J_L = srv_load_inertia_azimuth();
    } else if (o->axis && !strcmp(o->axis, "el")) {
        srv_params_default_elevation(&o->p);
        o->J_L = srv_load_inertia_elevation();
    } else {
        fprintf(stderr, "scansim servo %s: --axis must be az or el\n", cmd);
        return 2;
    }
    if ((o->scene || o->nsets) && axis_from_scene(cmd, o)) return 2;
    if (o->out)
        snprintf(o->dir, sizeof o->dir, "%s", o->out);
    else
        snprintf(o->dir, sizeof o->dir, "out/servo-%s-%s", cmd, o->axis);
    return 0;
}

/* Create the output directory; returns 0 or the exit code 1 after a message. */
static int make_dir(const char *cmd, const char *dir)
{
    if (rnd_mkdir_p(dir, NULL, 0) == 0) return 0;
    fprintf(stderr, "scansim servo %s: %s: cannot create directory: %s\n", cmd, dir,
            strerror(errno));
    return 1;
}

static int cmd_step(int argc, char **argv)
{
    servo_opts o = {.mode = "position", .deg = NAN, .t_end = 1.0};
    int rc0 = parse_opts("step", argc, argv, &o);
    if (rc0) return rc0 == 1 ? 0 : rc0;
    srv_params p = o.p;
    double deg = o.deg, t_end = o.t_end, J_L = o.J_L;
    const char *axis = o.axis, *mode = o.mode;
    if (isnan(deg) || deg == 0.0) {
        fprintf(stderr, "scansim servo step: --deg D (nonzero) is required\n");
        return 2;
    }
    if (!(t_end > 0)) {
        fprintf(stderr, "scansim servo step: --t-end must be > 0 s\n");
        return 2;
    }
    int velocity;
    if (!strcmp(mode, "position"))
        velocity = 0;
    else if (!strcmp(mode, "velocity"))
        velocity = 1;
    else {
        fprintf(stderr, "scansim servo step: --mode must be position or velocity\n");
        return 2;
    }
    if (!velocity && fabs(deg * SCN_DEG) > p.travel) {
        fprintf(stderr, "scansim servo step: --deg %g is beyond the travel limit %g deg\n", deg,
                p.travel / SCN_DEG);
        return 2;
    }
    char path[1100], err[512];
    const char *dir = o.dir;
    if (make_dir("step", dir)) return 1;
    step_data d = {0};
    d.velocity = velocity;
    d.target = deg * SCN_DEG;
    snprintf(path, sizeof path, "%s/step.csv", dir);
    d.csv = rnd_csv_open_columns(path, step_columns, 18, err, sizeof err);
    if (!d.csv) {
        fprintf(stderr, "scansim servo step: %s\n", err);
        return 1;
    }
    srv_rig_config cfg = {0};
    cfg.p = &p;
    cfg.J_L = J_L;
    cfg.mode0 = velocity ? SRV_MODE_VELOCITY : SRV_MODE_POSITION;
    cfg.t_end = t_end;
    cfg.dt_out = 1e-3;
    cfg.demand = step_demand;
    cfg.user = &d;
    cfg.auto_switch = !velocity;
    srv_rig_result res;
    int rc = srv_rig_run(&cfg, step_observer, &d, &res, err, sizeof err);
    int code = 0;
    if (rnd_csv_close(d.csv) < 0 || d.csv_failed) {
        fprintf(stderr, "scansim servo step: %s: write failed\n", path);
        code = 1;
    }
    if (rc < 0) {
        fprintf(stderr, "scansim servo step: %s\n", err);
        code = 1;
    }
    if (code == 0) {
        const double *y = d.cols[velocity ? 5 : 3];
        srv_step_metrics m;
        srv_step_metrics_compute(d.cols[0], y, d.cols[7], d.n, 0.0, 0.0, deg, &m);
        printf("overshoot_pct=%.4f\n", m.overshoot_pct);
        /* NaN: the response never entered the band for good, or never reached 90 % */
        if (isnan(m.settling_s)) printf("settling_s=not settled (within 2 %% by t = %g s)\n", t_end);
        else printf("settling_s=%.4f\n", m.settling_s);
        if (isnan(m.rise_s)) printf("rise_s=not reached (90 %% by t = %g s)\n", t_end);
        else printf("rise_s=%.4f\n", m.rise_s);
        printf("peak_current_a=%.4f\n", m.peak_abs);
        rnd_series s_ang[2] = {{velocity ? "rate demand" : "demand", d.cols[velocity ? 4 : 2]},
                               {velocity ? "rate (tachometer)" : "load angle", y}};
        rnd_series s_u[1] = {{"u", d.cols[6]}};
        rnd_series s_i[1] = {{"i", d.cols[7]}};
        rnd_panel panels[3] = {{velocity ? "rate (deg/s)" : "angle (deg)", s_ang, 2},
                               {"command u (V)", s_u, 1},
                               {"current i (A)", s_i, 1}};
        char title[128];
        snprintf(title, sizeof title, "%s servo, %s step %g %s",
                 !strcmp(axis, "az") ? "azimuth" : "elevation", velocity ? "rate" : "position", deg,
                 velocity ? "deg/s" : "deg");
        rnd_figure fig = {title, "time (s)", 0, 0, 0};
        snprintf(path, sizeof path, "%s/step.png", dir);
        if (rnd_plot_panels(path, &fig, d.cols[0], d.n, panels, 3, err, sizeof err) < 0) {
            fprintf(stderr, "scansim servo step: %s\n", err);
            code = 1;
        }
    }
    for (int c = 0; c < 18; c++)
        free(d.cols[c]);
    return code;
}

/* bode's note: a position loop with integral action is conditionally stable (docs/servo.md),
 * and a saturating element lowers its gain with the swing: for a signal limited at a swinging
 * by A >> a, by the describing function 4 a / (pi A), 20 dB at A = 12.7 a. The +-u_max command
 * and the virtual rate limit (K_p dth clamped at K_v slew_max) see such swings in a 1 deg step
 * once K_p is in the thousands: az K_p 4000, 5000, 8000, 20000 give lower margins 1.2, 3.2, 7.3,
 * 15.4 dB and all limit-cycle in `servo step --deg 1` (el 4000, 8000: 2.5, 8.5 dB, the same);
 * the shipped gains' 49.8 dB (az) and 58.1 dB (el) would need swings of 390 and 1020 times
 * the limit. Below this margin the linearised loop's phase and upper gain margins do not tell
 * that a step settles. */
#define BODE_LOW_GM_NOTE_DB 20.0

/* The note on stderr (stdout stays key=value) when m's lower gain margin is below the spec. */
static void note_low_gain_margin(const srv_margins *m, const char *axis)
{
    if (!(m->gain_margin_low_db < BODE_LOW_GM_NOTE_DB)) return; /* INFINITY: no such crossing */
    fprintf(stderr,
            "scansim servo bode: note: gain_margin_low_db=%.1f is below %.0f dB: the loop is "
            "conditionally stable (%.1f dB less gain puts it on the edge), and saturation (the "
            "+-u_max command, the virtual rate limit) lowers the gain of a large motion, so a step "
            "can limit-cycle although the linearised margins look good; check with "
            "scansim servo step --axis %s and the same --set (docs/servo.md)\n",
            m->gain_margin_low_db, BODE_LOW_GM_NOTE_DB, m->gain_margin_low_db, axis);
}

static int cmd_bode(int argc, char **argv)
{
    servo_opts o = {.deg = NAN, .t_end = NAN};
    int rc0 = parse_opts("bode", argc, argv, &o);
    if (rc0) return rc0 == 1 ? 0 : rc0;
    srv_params p = o.p;
    double J_L = o.J_L;
    const char *axis = o.axis, *loop_s = o.loop;
    srv_loop loop;
    if (loop_s && !strcmp(loop_s, "current"))
        loop = SRV_LOOP_CURRENT;
    else if (loop_s && !strcmp(loop_s, "velocity"))
        loop = SRV_LOOP_VELOCITY;
    else if (loop_s && !strcmp(loop_s, "position"))
        loop = SRV_LOOP_POSITION;
    else {
        fprintf(stderr, "scansim servo bode: --loop must be current, velocity or position\n");
        return 2;
    }
    char path[1100], err[512];
    const char *dir = o.dir;
    if (make_dir("bode", dir)) return 1;
    enum { N = 1200 };
    double f_lo = loop == SRV_LOOP_CURRENT ? 1.0 : 0.01;
    double f_hi = loop == SRV_LOOP_CURRENT ? 1e5 : 1e3;
    srv_bode_point *pts = malloc(N * sizeof *pts);
    double *cols = malloc(5 * N * sizeof(double));
    if (!pts || !cols) {
        free(pts);
        free(cols);
        fprintf(stderr, "scansim servo bode: out of memory\n");
        return 1;
    }
    srv_margins m;
    if (srv_bode_sweep(&p, J_L, loop, f_lo, f_hi, N, pts, &m) < 0) {
        fprintf(stderr, "scansim servo bode: sweep failed (invalid parameters)\n");
        free(pts);
        free(cols);
        return 1;
    }
    static const rnd_csv_column bode_columns[5] = {
        {"f", "Hz", "frequency"},
        {"L_mag", "dB", "open loop L: magnitude"},
        {"L_phase", "deg", "open loop L: phase, unwrapped"},
        {"T_mag", "dB", "closed loop T: magnitude"},
        {"T_phase", "deg", "closed loop T: phase, in (-180, 180]"}};
    snprintf(path, sizeof path, "%s/bode.csv", dir);
    rnd_csv *csv = rnd_csv_open_columns(path, bode_columns, 5, err, sizeof err);
    int code = 0;
    if (!csv) {
        fprintf(stderr, "scansim servo bode: %s\n", err);
        code = 1;
    }
    for (int k = 0; k < N; k++) {
        double row[5] = {pts[k].f_hz, pts[k].L_db, pts[k].L_phase_deg, pts[k].T_db,
                         pts[k].T_phase_deg};
        for (int c = 0; c < 5; c++)
            cols[c * N + k] = row[c];
        if (csv && rnd_csv_row(csv, row) < 0) code = 1;
    }
    if (csv && rnd_csv_close(csv) < 0) code = 1;
    if (code) fprintf(stderr, "scansim servo bode: %s: write failed\n", path);
    printf("phase_margin_deg=%.3f\ngain_margin_db=%.3f\nbandwidth_hz=%.4f\n", m.phase_margin_deg,
           m.gain_margin_db, m.bandwidth_hz);
    printf("crossover_hz=%.4f\ngain_margin_low_db=%.3f\nclosed_loop_peak_db=%.3f\n",
           m.f_crossover_hz, m.gain_margin_low_db, m.T_peak_db);
    note_low_gain_margin(&m, axis);
    /* both phases continuous, as L's already is (the sweep unwraps it): T's unwrapped too,
     * from its value in (-180, 180] at the lowest frequency */
    for (int k = 1; k < N; k++) {
        double *tp = &cols[4 * N + k], prev = cols[4 * N + k - 1];
        while (*tp - prev > 180.0) *tp -= 360.0;
        while (*tp - prev < -180.0) *tp += 360.0;
    }
    rnd_series mag[2] = {{"open loop L", cols + 1 * N}, {"closed loop T", cols + 3 * N}};
    rnd_series ph[2] = {{"open loop L", cols + 2 * N}, {"closed loop T", cols + 4 * N}};
    const rnd_hline zero_db = {0.0, "0 dB"}, minus_180 = {-180.0, "-180 deg"};
    rnd_panel panels[2] = {{"magnitude (dB)", mag, 2, &zero_db, 1}, {"phase (deg)", ph, 2, &minus_180, 1}};
    /* the margins, marked where they are read */
    char pm_text[96], gm_text[96];
    rnd_vline marks[2];
    int nmarks = 0;
    if (isfinite(m.phase_margin_deg)) {
        snprintf(pm_text, sizeof pm_text, "PM %.1f deg at %.3g Hz", m.phase_margin_deg, m.f_crossover_hz);
        marks[nmarks++] = (rnd_vline){m.f_crossover_hz, pm_text};
    }
    if (isfinite(m.gain_margin_db) && isfinite(m.f_gain_margin_hz)) {
        snprintf(gm_text, sizeof gm_text, "GM %.1f dB at %.3g Hz", m.gain_margin_db, m.f_gain_margin_hz);
        marks[nmarks++] = (rnd_vline){m.f_gain_margin_hz, gm_text};
    }
    char title[128];
    snprintf(title, sizeof title, "%s servo, %s loop",
             !strcmp(axis, "az") ? "azimuth" : "elevation", srv_loop_name(loop));
    rnd_figure fig = {title, "frequency (Hz)", 1, 0, 0, marks, nmarks};
    snprintf(path, sizeof path, "%s/bode.png", dir);
    if (rnd_plot_panels(path, &fig, cols, N, panels, 2, err, sizeof err) < 0) {
        fprintf(stderr, "scansim servo bode: %s\n", err);
        code = 1;
    }
    free(pts);
    free(cols);
    return code;
}

int cmd_servo(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") ||
        !strcmp(argv[1], "help")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (!strcmp(argv[1], "step")) return cmd_step(argc - 1, argv + 1);
    if (!strcmp(argv[1], "bode")) return cmd_bode(argc - 1, argv + 1);
    fprintf(stderr, "scansim servo: unknown subcommand '%s'\n", argv[1]);
    usage(stderr);
    return 2;
}
