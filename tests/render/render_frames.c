/* The frame writer's pictures: the antenna boresight meets the target's pixel when the scanner
 * points at it (angles computed here from the geometry, independently of the renderer), frames
 * are byte for byte deterministic, a frame has the requested size and sky, ground and aircraft
 * where a level chase view puts them, and bad options or directories fail cleanly. */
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
#include <unistd.h>

#include "render/frames.h"
#include "render_test_util.h"

#define DEG (3.14159265358979323846 / 180.0)

/* R = Rz(psi) Ry(theta) Rx(phi), row-major, written out here rather than taken from render/. */
static void cardan(double psi, double theta, double phi, double R[9])
{
    double cps = cos(psi), sps = sin(psi), ct = cos(theta), st = sin(theta), cf = cos(phi),
           sf = sin(phi);
    double m[9] = {cps * ct,
                   cps * st * sf - sps * cf,
                   cps * st * cf + sps * sf,
                   sps * ct,
                   sps * st * sf + cps * cf,
                   sps * st * cf - cps * sf,
                   -st,
                   ct * sf,
                   ct * cf};
    memcpy(R, m, sizeof m);
}

/* The poses from Cardan angles against the test's own matrix and the boresight written out:
 * x_A in B = (cos a cos e, sin a cos e, -sin e) (docs/model.md: alpha > 0 to starboard,
 * epsilon > 0 up), z_G = z_B. 1e-14: a few roundings of products of sines and cosines. */
static void poses_from_cardan_angles(void **st)
{
    (void)st;
    static const double pos[3] = {100.0, -250.0, -3000.0}, r_S[3] = {5.8, 0.1, 0.4};
    double psi = 2.5, theta = -0.4, phi = 1.1, a = 0.7, e = -0.3, R[9];
    cardan(psi, theta, phi, R);
    rnd_frame_state s = rnd_frame_state_default();
    rnd_frame_state_set_poses(&s, psi, theta, phi, pos, a, e, r_S);
    double xa[3] = {cos(a) * cos(e), sin(a) * cos(e), -sin(e)};
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            assert_true(fabs(s.R_NB[3 * i + j] - R[3 * i + j]) < 1e-14);
        double bore = R[3 * i] * xa[0] + R[3 * i + 1] * xa[1] + R[3 * i + 2] * xa[2];
        assert_true(fabs(s.R_NA[3 * i] - bore) < 1e-14);             /* first column: x_A */
        assert_true(fabs(s.R_NG[3 * i + 2] - R[3 * i + 2]) < 1e-14); /* z_G = z_B */
        double pS = pos[i] + R[3 * i] * r_S[0] + R[3 * i + 1] * r_S[1] + R[3 * i + 2] * r_S[2];
        assert_true(fabs(s.p_S[i] - pS) < 1e-9);
        assert_true(s.p_B[i] == pos[i] && s.r_S[i] == r_S[i]);
    }
    /* the elevation axis y_A = y_G (the antenna turns about Y_G) */
    for (int i = 0; i < 3; i++)
        assert_true(fabs(s.R_NA[3 * i + 1] - s.R_NG[3 * i + 1]) < 1e-14);
    assert_true(s.alpha == a && s.epsilon == e);
}

/* Draws one frame of s into dir with the given camera and layers; returns 0 on success. */
static int draw_one(const char *dir, const rnd_frame_state *s, rnd_camera cam, unsigned layers,
                    int w, int h)
{
    rnd_frame_options o = rnd_frame_options_default();
    o.camera = cam;
    o.layers = layers;
    o.width = w;
    o.height = h;
    char err[512];
    rnd_frames *fw = rnd_frames_open(dir, &o, err, sizeof err);
    if (!fw) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    int rc = rnd_frames_add(fw, s);
    if (rnd_frames_close(fw, NULL, err, sizeof err) < 0) {
        fprintf(stderr, "%s\n", err);
        rc = -1;
    }
    return rc;
}

/* The aircraft banked, climbing and heading north-east, the target 2.2 km away ahead, right and
 * above; alpha, epsilon are the line-of-sight angles in S (the scanner points at the target)
 * plus the given azimuth offset. */
static rnd_frame_state pointing_state(double az_offset)
{
    static const double pos[3] = {1000.0, 2000.0, -5000.0}, r_S[3] = {5.8, 0.0, 0.4};
    double psi = 30 * DEG, theta = 5 * DEG, phi = 20 * DEG, R[9];
    cardan(psi, theta, phi, R);
    double pS[3], tgt[3], d[3], dS[3];
    for (int i = 0; i < 3; i++)
        pS[i] = pos[i] + R[3 * i] * r_S[0] + R[3 * i + 1] * r_S[1] + R[3 * i + 2] * r_S[2];
    /* the target: 2.2 km along a direction 20 deg right and 6 deg up of the nose, in B */
    double b[3] = {cos(6 * DEG) * cos(20 * DEG), cos(6 * DEG) * sin(20 * DEG), -sin(6 * DEG)};
    for (int i = 0; i < 3; i++)
        tgt[i] = pS[i] + 2200.0 * (R[3 * i] * b[0] + R[3 * i + 1] * b[1] + R[3 * i + 2] * b[2]);
    for (int i = 0; i < 3; i++)
        d[i] = tgt[i] - pS[i];
    for (int i = 0; i < 3; i++)
        dS[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2]; /* R^T d */
    double alpha = atan2(dS[1], dS[0]), eps = atan2(-dS[2], hypot(dS[0], dS[1]));
    rnd_frame_state s = rnd_frame_state_default();
    rnd_frame_state_set_poses(&s, psi, theta, phi, pos, alpha + az_offset, eps, r_S);
    s.has_target = 1;
    memcpy(s.target_N, tgt, sizeof tgt);
    s.range = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return s;
}

static int is_target(const unsigned char *p)
{
    return p[0] > 180 && p[1] < 80 && p[2] < 80;
}
static int is_axis(const unsigned char *p)
{
    return p[0] > 200 && p[1] > 150 && p[2] < 100;
}

typedef struct line_check {
    double cx, cy;    /* target centroid, px */
    double nearest;   /* distance from it to the nearest axis pixel, px */
    double overshoot; /* how far the axis runs past the target, px (along the axis) */
    int ntarget, naxis;
} line_check;

static line_check check_line(double az_offset, const char *tag)
{
    rnd_frame_state s = pointing_state(az_offset);
    char dt[64], db[64], p[128];
    snprintf(dt, sizeof dt, "bore_%s_target", tag);
    snprintf(db, sizeof db, "bore_%s_beam", tag);
    assert_int_equal(draw_one(dt, &s, RND_CAMERA_CHASE, RND_LAYER_TARGET, 960, 540), 0);
    assert_int_equal(draw_one(db, &s, RND_CAMERA_CHASE, RND_LAYER_BEAM, 960, 540), 0);
    rgb_image ti, bi;
    snprintf(p, sizeof p, "%s/frames/frame_000000.png", dt);
    assert_int_equal(read_png_rgb(p, &ti), 0);
    snprintf(p, sizeof p, "%s/frames/frame_000000.png", db);
    assert_int_equal(read_png_rgb(p, &bi), 0);
    line_check c = {0, 0, 1e9, -1e9, 0, 0};
    for (int y = 0; y < ti.h; y++)
        for (int x = 0; x < ti.w; x++)
            if (is_target(pixel(&ti, x, y))) {
                c.cx += x;
                c.cy += y;
                c.ntarget++;
            }
    assert_true(c.ntarget > 0);
    c.cx /= c.ntarget;
    c.cy /= c.ntarget;
    /* the axis pixel farthest from the target is the scanner's end of the line */
    double fx = 0, fy = 0, far = -1;
    for (int y = 0; y < bi.h; y++)
        for (int x = 0; x < bi.w; x++)
            if (is_axis(pixel(&bi, x, y))) {
                c.naxis++;
                double d = hypot(x - c.cx, y - c.cy);
                if (d < c.nearest) c.nearest = d;
                if (d > far) {
                    far = d;
                    fx = x;
                    fy = y;
                }
            }
    assert_true(c.naxis > 20);
    double ux = (c.cx - fx) / far, uy = (c.cy - fy) / far;
    for (int y = 0; y < bi.h; y++)
        for (int x = 0; x < bi.w; x++)
            if (is_axis(pixel(&bi, x, y))) {
                double along = (x - fx) * ux + (y - fy) * uy - far;
                if (along > c.overshoot) c.overshoot = along;
            }
    free(ti.px);
    free(bi.px);
    return c;
}

/* The beam axis is drawn out to the range, so pointing at the target its far end must be on
 * the target's pixels. 1.5 px: the line is one pixel wide and rasterised by the diamond-exit
 * rule, the centroid of the marker is within half a pixel of the projected centre. The
 * negative control turns the azimuth by 2 deg: at 2.2 km that is 77 m, tens of pixels. */
static void boresight_meets_target(void **st)
{
    (void)st;
    line_check on = check_line(0.0, "on");
    assert_true(on.nearest <= 1.5);
    assert_true(on.overshoot <= 2.0);
    line_check off = check_line(2.0 * DEG, "off");
    assert_true(off.nearest > 8.0);
    /* the target did not move between the two: only the beam did */
    assert_true(fabs(on.cx - off.cx) < 0.01 && fabs(on.cy - off.cy) < 0.01);
}

/* A level aircraft at 5 km heading north, scanner ahead. */
static rnd_frame_state level_state(double t)
{
    static const double r_S[3] = {5.8, 0.0, 0.4};
    double pos[3] = {250.0 * t, 0.0, -5000.0};
    rnd_frame_state s = rnd_frame_state_default();
    s.t = t;
    rnd_frame_state_set_poses(&s, 0.0, 0.0, 0.0, pos, 0.3 * sin(t), 0.05, r_S);
    s.alpha_d = 0.3 * sin(t);
    s.epsilon_d = 0.05;
    s.phase = "SEARCH";
    return s;
}

static void write_sequence(const char *dir, rnd_camera cam, int n, double shift)
{
    rnd_frame_options o = rnd_frame_options_default();
    o.camera = cam;
    o.width = 320;
    o.height = 180;
    char err[512];
    rnd_frames *fw = rnd_frames_open(dir, &o, err, sizeof err);
    assert_non_null(fw);
    for (int i = 0; i < n; i++) {
        rnd_frame_state s = level_state(i * 0.04);
        s.alpha += shift;
        assert_int_equal(rnd_frames_add(fw, &s), 0);
    }
    assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
}

/* Same input and size, same bytes, for every camera (encoders in two threads); a changed
 * azimuth changes the bytes (the comparison can fail). */
static void frames_are_deterministic(void **st)
{
    (void)st;
    for (int c = 0; c < RND_CAMERA_COUNT; c++) {
        char a[64], b[64], d[64], pa[128], pb[128], pd[128];
        snprintf(a, sizeof a, "det_a_%d", c);
        snprintf(b, sizeof b, "det_b_%d", c);
        snprintf(d, sizeof d, "det_d_%d", c);
        write_sequence(a, (rnd_camera)c, 6, 0.0);
        write_sequence(b, (rnd_camera)c, 6, 0.0);
        write_sequence(d, (rnd_camera)c, 6, 0.2);
        assert_int_equal(count_frames(a), 6);
        for (int k = 0; k < 6; k++) {
            snprintf(pa, sizeof pa, "%s/frames/frame_%06d.png", a, k);
            snprintf(pb, sizeof pb, "%s/frames/frame_%06d.png", b, k);
            snprintf(pd, sizeof pd, "%s/frames/frame_%06d.png", d, k);
            assert_true(same_bytes(pa, pb));
            assert_false(same_bytes(pa, pd));
        }
    }
}

static int count_colours(const rgb_image *img)
{
    /* distinct colours among a 64-bucket-per-channel reduction, enough to tell a picture */
    static unsigned char seen[64 * 64 * 64];
    memset(seen, 0, sizeof seen);
    int n = 0;
    for (int i = 0; i < img->w * img->h; i++) {
        const unsigned char *p = img->px + 3 * i;
        int k = (p[0] >> 2) * 4096 + (p[1] >> 2) * 64 + (p[2] >> 2);
        if (!seen[k]) {
            seen[k] = 1;
            n++;
        }
    }
    return n;
}

/* A level chase frame: sky blue above, ground green below, the grey aircraft in the centre. */
static void frame_has_sky_ground_aircraft(void **st)
{
    (void)st;
    rnd_frame_state s = level_state(0.0);
    unsigned scene = RND_LAYER_ALL & ~RND_LAYER_HUD;
    assert_int_equal(draw_one("colours", &s, RND_CAMERA_CHASE, scene, 960, 540), 0);
    assert_int_equal(
        draw_one("colours_noac", &s, RND_CAMERA_CHASE, scene & ~RND_LAYER_AIRCRAFT, 960, 540), 0);
    rgb_image img, bare;
    assert_int_equal(read_png_rgb("colours/frames/frame_000000.png", &img), 0);
    assert_int_equal(read_png_rgb("colours_noac/frames/frame_000000.png", &bare), 0);
    assert_int_equal(img.w, 960);
    assert_int_equal(img.h, 540);
    assert_true(count_colours(&img) > 100);
    /* sky: the top rows, blue above red */
    for (int x = 10; x < 960; x += 100) {
        const unsigned char *p = pixel(&img, x, 4);
        assert_true(p[2] > 150 && p[2] > p[0] + 30);
    }
    /* ground: the bottom rows (away from the grid lines: most pixels), green above red, blue */
    int green = 0, total = 0;
    for (int x = 0; x < 960; x += 7) {
        const unsigned char *p = pixel(&img, x, 530);
        total++;
        green += p[1] > p[0] && p[1] > p[2];
    }
    assert_true(green > total * 3 / 4);
    /* the aircraft: grey at the centre (the camera looks at its CG), and not there without it */
    const unsigned char *c = pixel(&img, 480, 270), *b = pixel(&bare, 480, 270);
    assert_true(abs(c[0] - c[1]) < 30 && abs(c[1] - c[2]) < 30);
    assert_true(abs(c[0] - b[0]) + abs(c[1] - b[1]) + abs(c[2] - b[2]) > 30);
    free(img.px);
    free(bare.px);
}

/* The requested size, for an odd one too. */
static void frame_has_requested_size(void **st)
{
    (void)st;
    rnd_frame_state s = level_state(0.0);
    assert_int_equal(draw_one("size", &s, RND_CAMERA_SPLIT, RND_LAYER_ALL, 333, 201), 0);
    rgb_image img;
    assert_int_equal(read_png_rgb("size/frames/frame_000000.png", &img), 0);
    assert_int_equal(img.w, 333);
    assert_int_equal(img.h, 201);
    free(img.px);
}

/* Samples at 100 Hz give one frame every 4th sample (25 fps); samples at 10 Hz give 25 frames
 * per second too, each sample held; a run of 1 s gives frames 0..25. */
static void frames_follow_simulated_time(void **st)
{
    (void)st;
    static const double rates[2] = {100.0, 10.0};
    for (int k = 0; k < 2; k++) {
        rnd_frame_options o = rnd_frame_options_default();
        o.width = 64;
        o.height = 36;
        char err[512], dir[32];
        snprintf(dir, sizeof dir, "rate_%d", k);
        rnd_frames *fw = rnd_frames_open(dir, &o, err, sizeof err);
        assert_non_null(fw);
        int n = (int)rates[k];
        for (int i = 0; i <= n; i++) {
            rnd_frame_state s = level_state(i / rates[k]);
            assert_int_equal(rnd_frames_add(fw, &s), 0);
        }
        assert_int_equal(rnd_frames_count(fw), 26);
        assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
        assert_int_equal(count_frames(dir), 26);
    }
}

/* Each frame is drawn from the nearer of the two samples around its time: with samples every
 * 0.1 s and frames every 0.04 s, frames 0 and 1 (0, 0.04 s) show the sample at 0, frames 2 and 3
 * (0.08, 0.12 s) the one at 0.1 s, frame 4 (0.16 s) the one at 0.2 s. The close-up without
 * overlay depends on the state alone (no trails, no smoothing), so equal bytes mean the same
 * sample; the azimuth changes between samples, so different samples give different bytes. A run
 * that starts at 0.5 s starts its frames at 0.52 s (the first frame time after it). */
static void frames_use_the_nearest_sample(void **st)
{
    (void)st;
    rnd_frame_options o = rnd_frame_options_default();
    o.width = 160;
    o.height = 90;
    o.camera = RND_CAMERA_CLOSEUP;
    o.layers = RND_LAYER_ALL & ~RND_LAYER_HUD;
    char err[512];
    rnd_frames *fw = rnd_frames_open("nearest", &o, err, sizeof err);
    assert_non_null(fw);
    for (int i = 0; i <= 2; i++) {
        rnd_frame_state s = level_state(0.1 * i);
        s.alpha = 0.2 * i; /* a visible turn of the dish between samples */
        rnd_frame_state_set_poses(&s, 0, 0, 0, s.p_B, s.alpha, 0.05, s.r_S);
        assert_int_equal(rnd_frames_add(fw, &s), 0);
    }
    assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
    assert_int_equal(count_frames("nearest"), 6); /* 0, 0.04, ..., 0.2 s */
    char p[6][64];
    for (int k = 0; k < 6; k++)
        snprintf(p[k], sizeof p[k], "nearest/frames/frame_%06d.png", k);
    assert_true(same_bytes(p[0], p[1]));
    assert_false(same_bytes(p[1], p[2]));
    assert_true(same_bytes(p[2], p[3]));
    assert_false(same_bytes(p[3], p[4]));
    assert_true(same_bytes(p[4], p[5]));

    fw = rnd_frames_open("late_start", &o, err, sizeof err);
    assert_non_null(fw);
    for (int i = 5; i <= 10; i++) {
        rnd_frame_state s = level_state(0.1 * i);
        assert_int_equal(rnd_frames_add(fw, &s), 0);
    }
    assert_int_equal(rnd_frames_close(fw, NULL, err, sizeof err), 0);
    assert_int_equal(count_frames("late_start"), 13); /* 0.52, 0.56, ..., 1.0 s */
}

/* Bad options and directories fail at open, naming what is wrong, and leave nothing behind. */
static void bad_options_and_directories(void **st)
{
    (void)st;
    char err[512];
    rnd_frame_options o = rnd_frame_options_default();
    o.width = 10;
    o.height = 10;
    assert_null(rnd_frames_open("bad_size", &o, err, sizeof err));
    assert_non_null(strstr(err, "size: 10x10"));
    assert_false(file_exists("bad_size"));
    o = rnd_frame_options_default();
    o.fps = 0.0;
    assert_null(rnd_frames_open("bad_fps", &o, err, sizeof err));
    assert_non_null(strstr(err, "fps"));
    assert_false(file_exists("bad_fps"));
    o.fps = NAN;
    assert_null(rnd_frames_open("bad_fps", &o, err, sizeof err));
    /* a path through a regular file cannot be created */
    FILE *f = fopen("plainfile", "w");
    assert_non_null(f);
    fclose(f);
    assert_null(rnd_frames_open("plainfile/out", NULL, err, sizeof err));
    assert_non_null(strstr(err, "plainfile"));
    /* dir/frames taken by a file */
    mkdir("taken", 0777);
    f = fopen("taken/frames", "w");
    assert_non_null(f);
    fclose(f);
    assert_null(rnd_frames_open("taken", NULL, err, sizeof err));
    assert_non_null(strstr(err, "taken/frames"));
    /* a directory without write permission (binds users other than root only) */
    if (geteuid() != 0) {
        mkdir("readonly", 0555);
        chmod("readonly", 0555);
        assert_null(rnd_frames_open("readonly", NULL, err, sizeof err));
        assert_non_null(strstr(err, "readonly/frames"));
        chmod("readonly", 0755);
    }
    /* time going back is refused, and the frames before it stay complete */
    o = rnd_frame_options_default();
    o.width = 64;
    o.height = 36;
    rnd_frames *fw = rnd_frames_open("backwards", &o, err, sizeof err);
    assert_non_null(fw);
    rnd_frame_state s = level_state(0.5);
    assert_int_equal(rnd_frames_add(fw, &s), 0);
    s.t = 0.2;
    assert_true(rnd_frames_add(fw, &s) < 0);
    assert_non_null(strstr(rnd_frames_error(fw), "time goes back"));
    assert_true(rnd_frames_close(fw, NULL, err, sizeof err) < 0);
    assert_non_null(strstr(err, "time goes back"));
    assert_int_equal(rnd_frames_close(NULL, NULL, NULL, 0), 0);
    /* a pose that is not finite (a solver that blew up) is refused, naming the time */
    fw = rnd_frames_open("nonfinite", &o, err, sizeof err);
    assert_non_null(fw);
    s = level_state(0.0);
    s.R_NA[4] = NAN;
    assert_true(rnd_frames_add(fw, &s) < 0);
    assert_true(rnd_frames_close(fw, NULL, err, sizeof err) < 0);
    assert_non_null(strstr(err, "t = 0 s: a pose is not finite"));
    assert_int_equal(count_frames("nonfinite"), 0);
}

/* Frames left by an earlier, longer run are removed when a writer opens the directory. */
static void old_frames_are_removed(void **st)
{
    (void)st;
    write_sequence("reuse", RND_CAMERA_TACTICAL, 6, 0.0);
    assert_int_equal(count_frames("reuse"), 6);
    write_sequence("reuse", RND_CAMERA_TACTICAL, 2, 0.0);
    assert_int_equal(count_frames("reuse"), 2);
    assert_false(file_exists("reuse/frames/frame_000002.png"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(poses_from_cardan_angles),
        cmocka_unit_test(boresight_meets_target),
        cmocka_unit_test(frames_are_deterministic),
        cmocka_unit_test(frame_has_sky_ground_aircraft),
        cmocka_unit_test(frame_has_requested_size),
        cmocka_unit_test(frames_follow_simulated_time),
        cmocka_unit_test(frames_use_the_nearest_sample),
        cmocka_unit_test(bad_options_and_directories),
        cmocka_unit_test(old_frames_are_removed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
