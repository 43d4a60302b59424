/* Replaying a saved run: a hand-written timeseries.csv (bare column names, or names with unit
 * suffixes and degrees) gives the same frames as the live writer fed the same samples; phase
 * names come from events.csv and r_S from scene.resolved.yaml; a truncated or malformed file
 * gives an error naming the file and line and writes nothing. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render/replay.h"
#include "render/table.h"
#include "render_test_util.h"

#define NROWS 26
#define DEG (3.14159265358979323846 / 180.0)

/* Row i of the hand-made run: a level aircraft turning, the scanner sweeping, a target. */
typedef struct row {
    double t, x, y, z, psi, theta, phi, alpha, epsilon, alpha_d, epsilon_d, mode_az, mode_el, pe;
    double tx, ty, tz;
} row;

static row make_row(int i)
{
    double t = 0.04 * i;
    row r = {t,        240.0 * t,
             20.0 * t, -4000.0,
             0.2 * t,  0.02,
             0.3 * t,  0.5 * sin(2.0 * t),
             0.05,     0.5 * sin(2.0 * t) + 0.01,
             0.05,     i < 10 ? 0 : 1,
             0,        0.001 * i,
             9000.0,   3000.0,
             -4200.0};
    return r;
}

static void write_run(const char *dir, int units, const double r_S[3], int cut_last_line)
{
    mkdir(dir, 0777);
    char p[256];
    snprintf(p, sizeof p, "%s/timeseries.csv", dir);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    if (units)
        fprintf(
            f, "t_s,x_m,y_m,z_m,psi_deg,theta_deg,phi_deg,alpha_deg,epsilon_rad,alpha_dot_rad_s,"
               "alpha_d_rad,epsilon_d_rad,mode_az,mode_el,pointing_error_rad,target_x_m,target_y_m,"
               "target_z_m\n");
    else
        fprintf(f,
                "t,x,y,z,psi,theta,phi,alpha,epsilon,alpha_dot,alpha_d,epsilon_d,mode_az,mode_el,"
                "pointing_error,target_x,target_y,target_z\n");
    double k = units ? 1.0 / DEG : 1.0;
    for (int i = 0; i < NROWS; i++) {
        row r = make_row(i);
        fprintf(f,
                "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%g,%g,%."
                "17g,%.17g,%.17g,",
                r.t, r.x, r.y, r.z, r.psi * k, r.theta * k, r.phi * k, r.alpha * k, r.epsilon,
                123.0, r.alpha_d, r.epsilon_d, r.mode_az, r.mode_el, r.pe, r.tx, r.ty);
        if (cut_last_line && i == NROWS - 1) break; /* the file ends in the middle of a row */
        fprintf(f, "%.17g\n", r.tz);
    }
    fclose(f);
    snprintf(p, sizeof p, "%s/events.csv", dir);
    f = fopen(p, "w");
    /* as the mission writes them: the phase left and the phase entered, then why */
    fprintf(f, "t,kind,detail\n0.5,step,\"not a phase\"\n"
               "0.6,phase,\"SEARCH -> TRACK: detected at 41914 m, \"\"locked\"\"\"\n");
    fclose(f);
    if (r_S) {
        snprintf(p, sizeof p, "%s/scene.resolved.yaml", dir);
        f = fopen(p, "w");
        fprintf(f,
                "# Resolved scene\nscene: \"handmade\"\nscanner:\n  r_S: [%.17g, %.17g, %.17g]    "
                "# m, in B\n",
                r_S[0], r_S[1], r_S[2]);
        fclose(f);
    }
}

static rnd_frame_options small_options(rnd_camera cam)
{
    rnd_frame_options o = rnd_frame_options_default();
    o.width = 320;
    o.height = 180;
    o.camera = cam;
    return o;
}

/* The live run's writer, fed the same samples as rows (values in SI units). */
static void write_live(const char *dir, rnd_camera cam, const double r_S[3])
{
    rnd_frame_options o = small_options(cam);
    char err[512];
    rnd_frames *fw = rnd_frames_open(dir, &o, err, sizeof err);
    assert_non_null(fw);
    for (int i = 0; i < NROWS; i++) {
        row r = make_row(i);
        rnd_frame_state s = rnd_frame_state_default();
        s.t = r.t;
        double pos[3] = {r.x, r.y, r.z};
        rnd_frame_state_set_poses(&s, r.psi, r.theta, r.phi, pos, r.alpha, r.epsilon, r_S);
        s.alpha_d = r.alpha_d;
        s.epsilon_d = r.epsilon_d;
        s.mode_az = (int)r.mode_az;
        s.mode_el = (int)r.mode_el;
        s.pointing_error = r.pe;
        s.has_target = 1;
        s.target_N[0] = r.tx;
        s.target_N[1] = r.ty;
        s.target_N[2] = r.tz;
        double d[3] = {r.tx - s.p_S[0], r.ty - s.p_S[1], r.tz - s.p_S[2]};
        s.range = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        s.phase = r.t < 0.6 - 1e-12 ? "SEARCH" : "TRACK";
        assert_int_equal(rnd_frames_add(fw, &s), 0);
    }
    assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
}

static void assert_same_frames(const char *a, const char *b, int n)
{
    char pa[256], pb[256];
    assert_int_equal(count_frames(a), n);
    assert_int_equal(count_frames(b), n);
    for (int k = 0; k < n; k++) {
        snprintf(pa, sizeof pa, "%s/frames/frame_%06d.png", a, k);
        snprintf(pb, sizeof pb, "%s/frames/frame_%06d.png", b, k);
        if (!same_bytes(pa, pb)) fail_msg("%s and %s differ", pa, pb);
    }
}

/* Replay equals live, byte for byte, for each camera (the CSV holds %.17g, which reads back
 * bit for bit). The run with unit-suffixed columns in degrees goes through a degree round trip
 * that may differ from the radian value in the last bit; the geometry reaches OpenGL as float
 * (7 digits), so such a difference could only flip a pixel lying exactly on an edge: with these
 * rows it does not, and any real error in the conversion (a wrong factor, a column taken for
 * another) changes many pixels. */
static void replay_equals_live(void **st)
{
    (void)st;
    static const double r_S[3] = {5.8, 0.0, 0.4};
    write_run("run_bare", 0, r_S, 0);
    write_run("run_units", 1, r_S, 0);
    for (int c = 0; c < RND_CAMERA_COUNT; c++) {
        rnd_frame_options o = small_options((rnd_camera)c);
        char err[512], live[64], bare[64], units[64];
        snprintf(live, sizeof live, "live_%d", c);
        snprintf(bare, sizeof bare, "replay_bare_%d", c);
        snprintf(units, sizeof units, "replay_units_%d", c);
        write_live(live, (rnd_camera)c, r_S);
        rnd_frame_stats stats;
        if (rnd_replay("run_bare", bare, &o, NULL, NULL, &stats, err, sizeof err) < 0)
            fail_msg("%s", err);
        assert_int_equal(stats.frames, NROWS);
        assert_same_frames(live, bare, NROWS);
        if (rnd_replay("run_units", units, &o, NULL, NULL, NULL, err, sizeof err) < 0)
            fail_msg("%s", err);
        assert_same_frames(live, units, NROWS);
    }
}

/* r_S comes from scene.resolved.yaml: another r_S moves the scanner, so the close-up differs. */
static void r_S_is_read_from_the_scene(void **st)
{
    (void)st;
    static const double r_S[3] = {5.3, 0.0, 0.5};
    write_run("run_rs", 0, r_S, 0);
    rnd_run_info info;
    char err[512];
    assert_int_equal(rnd_run_info_read("run_rs", &info, err, sizeof err), 0);
    assert_string_equal(info.scene, "handmade");
    assert_true(info.r_S_from_file);
    for (int i = 0; i < 3; i++)
        assert_true(info.r_S[i] == r_S[i]);
    rnd_frame_options o = small_options(RND_CAMERA_CLOSEUP);
    assert_int_equal(rnd_replay("run_rs", "replay_rs", &o, NULL, NULL, NULL, err, sizeof err), 0);
    write_live("live_rs", RND_CAMERA_CLOSEUP, r_S);
    assert_same_frames("live_rs", "replay_rs", NROWS);
    /* a broken r_S names the file, line and key */
    FILE *f = fopen("run_rs/scene.resolved.yaml", "w");
    fprintf(f, "scene: x\nscanner:\n  r_S: [1, two, 3]\n");
    fclose(f);
    assert_int_equal(rnd_run_info_read("run_rs", &info, err, sizeof err), -1);
    assert_non_null(strstr(err, "run_rs/scene.resolved.yaml:3: scanner.r_S"));
    /* an infinite component is no position either (strtod would read "inf") */
    f = fopen("run_rs/scene.resolved.yaml", "w");
    fprintf(f, "scene: x\nscanner:\n  r_S: [1, inf, 3]\n");
    fclose(f);
    assert_int_equal(rnd_run_info_read("run_rs", &info, err, sizeof err), -1);
    assert_non_null(strstr(err, "run_rs/scene.resolved.yaml:3: scanner.r_S"));
    /* the beam half-angle, when the scene has a radar; 2 deg without */
    f = fopen("run_rs/scene.resolved.yaml", "w");
    fprintf(f, "scene: x\nradar:\n  beam_half_angle: 0.05    # rad\n");
    fclose(f);
    assert_int_equal(rnd_run_info_read("run_rs", &info, err, sizeof err), 0);
    assert_true(info.beam_half_angle == 0.05);
    assert_false(info.r_S_from_file);
    f = fopen("run_rs/scene.resolved.yaml", "w");
    fprintf(f, "scene: x\nradar:\n  beam_half_angle: 2\n");
    fclose(f);
    assert_int_equal(rnd_run_info_read("run_rs", &info, err, sizeof err), -1);
    assert_non_null(strstr(err, "run_rs/scene.resolved.yaml:3: radar.beam_half_angle"));
    write_run("run_plain", 0, r_S, 0);
    assert_int_equal(rnd_run_info_read("run_plain", &info, err, sizeof err), 0);
    assert_true(fabs(info.beam_half_angle - 2.0 * DEG) < 1e-15);
}

/* A truncated timeseries.csv: the error names the file and the last line, no frames appear. */
static void truncated_csv_is_refused(void **st)
{
    (void)st;
    write_run("run_cut", 0, NULL, 1);
    char err[512];
    rnd_frame_options o = small_options(RND_CAMERA_CHASE);
    assert_int_equal(rnd_replay("run_cut", "replay_cut", &o, NULL, NULL, NULL, err, sizeof err),
                     -1);
    char want[64];
    snprintf(want, sizeof want, "run_cut/timeseries.csv:%d:", NROWS + 1);
    if (!strstr(err, want)) fail_msg("'%s' does not name %s", err, want);
    assert_false(file_exists("replay_cut"));
}

/* Malformed rows and missing columns name the file, the line and the column. */
static void malformed_csv_names_line_and_column(void **st)
{
    (void)st;
    mkdir("run_bad", 0777);
    static const struct {
        const char *text, *want;
    } cases[] = {
        {"t,x,y,z,psi,theta,phi,alpha,epsilon\n0,0,0,0,0,0,0,0,0\n0.04,0,0,zz,0,0,0,0,0\n",
         "run_bad/timeseries.csv:3: z: not a number: 'zz"},
        {"t,x,y,z,psi,theta,phi,alpha,epsilon\n0,0,0,0,0,0,0\n",
         "run_bad/timeseries.csv:2: 7 fields where the header has 9 (alpha missing)"},
        {"t,x,y,z,psi,theta,phi,alpha\n0,0,0,0,0,0,0,0\n",
         "run_bad/timeseries.csv:1: no column 'epsilon'"},
        {"t,x,y,z,psi,theta,phi,alpha,epsilon\n", "run_bad/timeseries.csv:2: no rows"},
        {"", "run_bad/timeseries.csv:1: empty file"},
        {"t,x,y,z,psi,theta,phi,alpha,epsilon\n1,0,0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0,0,0\n",
         "run_bad/timeseries.csv:3: t: time goes back"},
    };
    char err[512];
    rnd_frame_options o = small_options(RND_CAMERA_CHASE);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        FILE *f = fopen("run_bad/timeseries.csv", "w");
        fputs(cases[i].text, f);
        fclose(f);
        assert_int_equal(rnd_replay("run_bad", "replay_bad", &o, NULL, NULL, NULL, err, sizeof err),
                         -1);
        if (!strstr(err, cases[i].want))
            fail_msg("case %zu: '%s' lacks '%s'", i, err, cases[i].want);
        assert_false(file_exists("replay_bad"));
    }
    assert_int_equal(rnd_replay("no_such_run", "replay_bad", &o, NULL, NULL, NULL, err, sizeof err),
                     -1);
    assert_non_null(strstr(err, "no_such_run/timeseries.csv"));
}

/* With a numeric phase column, the name changes on the row where the column changes, even
 * when the event's time is a sample's time one row earlier (the simulation's phase at that
 * sample was still the old one); the live writer fed those names gives the same bytes. */
static void phase_names_follow_the_phase_column(void **st)
{
    (void)st;
    static const double r_S[3] = {5.8, 0.0, 0.4};
    mkdir("run_phase", 0777);
    FILE *f = fopen("run_phase/timeseries.csv", "w");
    fprintf(f, "t,x,y,z,psi,theta,phi,alpha,epsilon,phase\n");
    for (int i = 0; i < NROWS; i++)
        fprintf(f, "%.17g,%.17g,0,-4000,0,0,0,0.1,0,%d\n", 0.04 * i, 240.0 * 0.04 * i,
                i < 16 ? 0 : 1);
    fclose(f);
    f = fopen("run_phase/events.csv", "w");
    fprintf(f, "t,kind,detail\n%.17g,phase,\"SEARCH -> TRACK: detected\"\n", 0.04 * 15);
    fclose(f);
    rnd_frame_options o = small_options(RND_CAMERA_CHASE);
    char err[512];
    if (rnd_replay("run_phase", "replay_phase", &o, NULL, NULL, NULL, err, sizeof err) < 0)
        fail_msg("%s", err);
    rnd_frames *fw = rnd_frames_open("live_phase", &o, err, sizeof err);
    assert_non_null(fw);
    for (int i = 0; i < NROWS; i++) {
        rnd_frame_state s = rnd_frame_state_default();
        s.t = 0.04 * i;
        double pos[3] = {240.0 * 0.04 * i, 0, -4000};
        rnd_frame_state_set_poses(&s, 0, 0, 0, pos, 0.1, 0, r_S);
        s.phase = i < 16 ? "SEARCH" : "TRACK";
        s.alpha_d = s.epsilon_d = NAN; /* the run has no demand and mode columns */
        s.mode_az = s.mode_el = -1;
        assert_int_equal(rnd_frames_add(fw, &s), 0);
    }
    assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
    assert_same_frames("live_phase", "replay_phase", NROWS);
}

/* Column lookup: bare names, unit suffixes with their factors, and no false friends. */
static void columns_by_name_and_unit(void **st)
{
    (void)st;
    FILE *f = fopen("cols.csv", "w");
    fputs("t_s,alpha_dot,alpha_deg,range_km,epsilon[deg],psi (rad),theta_rad_extra\n"
          "0,1,2,3,4,5,6\n"
          "1,,2,3,nan,5,\n",
          f);
    fclose(f);
    rnd_table t;
    char err[256];
    assert_int_equal(rnd_table_read("cols.csv", &t, err, sizeof err), 0);
    double k;
    assert_int_equal(rnd_table_column(&t, "t", &k), 0);
    assert_true(k == 1.0);
    assert_int_equal(rnd_table_column(&t, "alpha", &k), 2); /* not alpha_dot */
    assert_true(fabs(k - DEG) < 1e-18);
    assert_int_equal(rnd_table_column(&t, "alpha_dot", &k), 1);
    assert_int_equal(rnd_table_column(&t, "range", &k), 3);
    assert_true(k == 1000.0);
    assert_int_equal(rnd_table_column(&t, "epsilon", &k), 4);
    assert_true(fabs(k - DEG) < 1e-18);
    assert_int_equal(rnd_table_column(&t, "psi", &k), 5);
    assert_int_equal(rnd_table_column(&t, "theta", NULL), -1);
    assert_int_equal(rnd_table_column(&t, "phi", NULL), -1);
    /* empty fields are undefined values (NaN), "nan" too */
    assert_int_equal(t.nrows, 2);
    assert_true(isnan(rnd_table_at(&t, 1, 1)) && isnan(rnd_table_at(&t, 1, 4)) &&
                isnan(rnd_table_at(&t, 1, 6)));
    assert_true(rnd_table_at(&t, 1, 2) == 2.0);
    rnd_table_free(&t);
    rnd_table_free(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(replay_equals_live),
        cmocka_unit_test(r_S_is_read_from_the_scene),
        cmocka_unit_test(truncated_csv_is_refused),
        cmocka_unit_test(malformed_csv_names_line_and_column),
        cmocka_unit_test(phase_names_follow_the_phase_column),
        cmocka_unit_test(columns_by_name_and_unit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
