/* The mission in the whole simulation (Simbody plant, both servos, the guidance and the
 * autopilot), on the shipped scenes: the phase sequences of the pursuit and the evasive
 * target, the orbit holding its altitude, the dead-angle loss of a ground point, detection
 * exactly on the beam's edge, the pointing error while tracking, the figures, and the errors
 * of bad mission input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scansim/scansim.h"

#define DEG (3.14159265358979323846 / 180.0)

typedef struct watch {
    scn_sim *sim;
    char phases[64][24]; /* "SEARCH -> TRACK" ... in order */
    int nphases;
    double t_detect[8], det_offset[8]; /* detection times and the geometric off-boresight angle */
    int ndetect;
    double loss_elevation;             /* line-of-sight elevation at the first loss */
    char loss_reason[160];
    /* samples */
    double alt_min, alt_max, psi_first, psi_unwrapped, psi_last;
    long tracking, within_beam, n;
} watch;

/* The angle between the boresight and the line of sight to the target, from the sensors. */
static double off_boresight(const scn_sensors *s)
{
    double R[9];
    double cps = cos(s->psi), sps = sin(s->psi), cth = cos(s->theta), sth = sin(s->theta),
           cph = cos(s->phi), sph = sin(s->phi);
    R[0] = cps * cth, R[1] = cps * sth * sph - sps * cph, R[2] = cps * sth * cph + sps * sph;
    R[3] = sps * cth, R[4] = sps * sth * sph + cps * cph, R[5] = sps * sth * cph - cps * sph;
    R[6] = -sth, R[7] = cth * sph, R[8] = cth * cph;
    const double r_S[3] = {5.8, 0.0, 0.4}; /* the scanner's place in B (the default) */
    double d[3], n2 = 0, dot = 0;
    for (int i = 0; i < 3; i++) {
        double o = s->pos[i] + R[3 * i] * r_S[0] + R[3 * i + 1] * r_S[1] + R[3 * i + 2] * r_S[2];
        d[i] = s->target[i] - o;
        n2 += d[i] * d[i];
        dot += d[i] * s->boresight[i];
    }
    return acos(fmin(1.0, dot / sqrt(n2)));
}

static int on_event(double t, const char *kind, const char *detail, void *ud)
{
    watch *w = ud;
    scn_sensors s;
    if (!strcmp(kind, "phase") && w->nphases < 64) {
        const char *colon = strchr(detail, ':');
        snprintf(w->phases[w->nphases++], sizeof w->phases[0], "%.*s", (int)(colon ? colon - detail : 20), detail);
    }
    if (!strcmp(kind, "detection") && w->ndetect < 8 && scn_sim_sensors(w->sim, &s) == 0) {
        w->t_detect[w->ndetect] = t;
        w->det_offset[w->ndetect++] = off_boresight(&s);
    }
    if (!strcmp(kind, "loss") && !w->loss_reason[0] && scn_sim_sensors(w->sim, &s) == 0) {
        w->loss_elevation = s.los_elevation;
        snprintf(w->loss_reason, sizeof w->loss_reason, "%s", detail);
    }
    return 0;
}

static int on_sample(const scn_sensors *s, void *ud)
{
    watch *w = ud;
    double alt = -s->pos[2];
    if (w->n == 0) {
        w->alt_min = w->alt_max = alt;
        w->psi_first = w->psi_last = w->psi_unwrapped = s->psi;
    }
    w->alt_min = fmin(w->alt_min, alt);
    w->alt_max = fmax(w->alt_max, alt);
    double dpsi = remainder(s->psi - w->psi_last, 2.0 * 3.14159265358979323846);
    w->psi_unwrapped += dpsi;
    w->psi_last = s->psi;
    if (!isnan(s->pointing_error)) {
        w->tracking++;
        w->within_beam += s->pointing_error <= 2.0 * DEG;
    }
    w->n++;
    return 0;
}

static void run_scene(const char *name, double until, watch *w)
{
    char path[512], buf[1024];
    snprintf(path, sizeof path, SCANSIM_SOURCE_DIR "/scenes/%s.yaml", name);
    scn_error err;
    scn_scene *scene = scn_scene_load(path, &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    memset(w, 0, sizeof *w);
    w->sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!w->sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim_set_event_listener(w->sim, on_event, w);
    scn_sim_set_observer(w->sim, on_sample, w);
    if (scn_sim_run_until(w->sim, until, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    printf("%s:", name);
    for (int i = 0; i < w->nphases; i++) printf(" [%s]", w->phases[i]);
    printf("\n");
    scn_sim_destroy(w->sim);
}

static int index_of(const watch *w, const char *phase_change, int from)
{
    for (int i = from; i < w->nphases; i++)
        if (!strcmp(w->phases[i], phase_change)) return i;
    return -1;
}

/* Detection is an event of a continuous root function: it happens exactly when the line of
 * sight crosses the beam's edge, 2 deg off the boresight. CVODE locates a root to about
 * 100 uround (|t| + |h|) ~ 1e-12 s, in which the angle moves by < 1e-9 deg at the scan's
 * ~100 deg/s; a detection sampled at the 50 Hz output rate would be off by up to 2 deg. */
static void detections_on_the_beam_edge(const watch *w)
{
    assert_true(w->ndetect >= 1);
    for (int i = 0; i < w->ndetect; i++) {
        printf("  detection at %.6f s, %.12f deg off the boresight\n", w->t_detect[i], w->det_offset[i] / DEG);
        assert_true(fabs(w->det_offset[i] - 2.0 * DEG) < 1e-6 * DEG);
    }
}

static void pursuit_runs_its_phases_in_order(void **st)
{
    (void)st;
    watch w;
    run_scene("pursuit", 110, &w);
    int a = index_of(&w, "SEARCH -> TRACK", 0), b = index_of(&w, "TRACK -> PURSUIT", a + 1),
        c = index_of(&w, "PURSUIT -> SHOOT", b + 1), d = index_of(&w, "SHOOT -> BREAK_AWAY", c + 1);
    assert_true(a >= 0 && b > a && c > b && d > c);
    detections_on_the_beam_edge(&w);
    /* the pointing error while tracking stays inside the beam 95 % of the time */
    printf("  tracking samples %ld, within the beam %.4f\n", w.tracking, (double)w.within_beam / (double)w.tracking);
    assert_true(w.tracking > 1000);
    assert_true((double)w.within_beam >= 0.95 * (double)w.tracking);
}

static void evasive_orbits_and_tracks_again(void **st)
{
    (void)st;
    watch w;
    run_scene("evasive", 200, &w);
    int a = index_of(&w, "SEARCH -> TRACK", 0);
    int lost = -1;
    for (int i = a + 1; i < w.nphases && lost < 0; i++)
        if (strstr(w.phases[i], "-> ORBIT")) lost = i;
    int again = index_of(&w, "ORBIT -> TRACK", lost + 1);
    assert_true(a >= 0 && lost > a && again > lost);
    detections_on_the_beam_edge(&w);
    assert_int_equal(w.ndetect, 2);
}

/* Nothing in range: a whole circle and more at constant altitude. The guidance holds the
 * altitude to the translation loop's error: 50 m is the bound. */
static void search_orbit_holds_altitude_and_circles(void **st)
{
    (void)st;
    watch w;
    run_scene("search-orbit", 170, &w);
    assert_int_equal(w.nphases, 0);
    assert_int_equal(w.ndetect, 0);
    printf("  altitude %.2f .. %.2f m, heading turned %.1f deg\n", w.alt_min, w.alt_max,
           (w.psi_unwrapped - w.psi_first) / DEG);
    assert_true(w.alt_max - 5000 < 50 && 5000 - w.alt_min < 50);
    assert_true(fabs(w.psi_unwrapped - w.psi_first) > 360.0 * DEG);
}

/* The loss happens when the line of sight crosses the dead angle's edge, -60 deg. */
static void ground_target_is_lost_in_the_dead_angle(void **st)
{
    (void)st;
    watch w;
    run_scene("ground-target", 160, &w);
    assert_true(index_of(&w, "SEARCH -> TRACK", 0) >= 0);
    printf("  loss: %s; line of sight at %.9f deg\n", w.loss_reason, w.loss_elevation / DEG);
    assert_non_null(strstr(w.loss_reason, "dead angle below"));
    assert_true(fabs(w.loss_elevation + 60.0 * DEG) < 1e-6 * DEG);
}

/* Width, height and the number of distinct colours of a PNG. */
static void png_facts(const char *path, unsigned *w, unsigned *h, int *colours)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) fail_msg("%s: not a PNG", path);
    img.format = PNG_FORMAT_RGB;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(img));
    assert_non_null(px);
    assert_true(png_image_finish_read(&img, NULL, px, 0, NULL));
    *w = img.width;
    *h = img.height;
    /* distinct colours among a sample of pixels (a blank image has 1) */
    unsigned seen[64];
    int n = 0;
    for (size_t i = 0; i < (size_t)img.width * img.height && n < 64; i += 97) {
        unsigned c = (unsigned)px[3 * i] << 16 | (unsigned)px[3 * i + 1] << 8 | px[3 * i + 2];
        int known = 0;
        for (int k = 0; k < n; k++) known |= seen[k] == c;
        if (!known) seen[n++] = c;
    }
    *colours = n;
    free(px);
}

static void figures_exist_with_their_size_and_are_not_blank(void **st)
{
    (void)st;
    char buf[1024];
    scn_error err;
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/pursuit.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_set(scene, "until", 30, &err), 0); /* detection and pursuit */
    scn_results *res = scn_results_open(scene, "figures", &err);
    assert_non_null(res);
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    assert_non_null(sim);
    scn_sim_set_results(sim, res);
    int rc = scn_sim_run_until(sim, 30, &err);
    assert_int_equal(rc, 0);
    assert_int_equal(scn_results_close(res, sim, rc, "", 1.0, &err), 0);
    scn_sim_destroy(sim);
    static const struct { const char *file; unsigned w, h; } figs[] = {
        {"fig13_xy.png", 1000, 900}, {"fig14_azimuth.png", 1200, 600},
        {"fig_elevation.png", 1200, 600}, {"fig_pointing_error.png", 1200, 600}};
    for (size_t i = 0; i < sizeof figs / sizeof figs[0]; i++) {
        char path[256];
        snprintf(path, sizeof path, "figures/%s", figs[i].file);
        unsigned w, h;
        int colours;
        png_facts(path, &w, &h, &colours);
        printf("  %s: %ux%u, %d colours in the sample\n", figs[i].file, w, h, colours);
        assert_int_equal(w, figs[i].w);
        assert_int_equal(h, figs[i].h);
        assert_true(colours >= 4); /* background, axes, curves, shading */
    }
    FILE *f = fopen("figures/summary.json", "r");
    assert_non_null(f);
    char text[16384];
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    assert_non_null(strstr(text, "\"detection_time_s\": 8.1"));
}

static void expect_error(const char *name, const char *text, int line, const char *field)
{
    scn_error err;
    char buf[1024];
    scn_scene *s = scn_scene_load_string(text, strlen(text), name, &err);
    printf("  %-16s -> %s\n", name, scn_error_format(&err, buf, sizeof buf));
    assert_null(s);
    assert_int_equal(err.line, line);
    assert_string_equal(err.field, field);
}

static void bad_mission_input_names_file_line_and_key(void **st)
{
    (void)st;
    expect_error("one_waypoint.yaml",
                 "scene: x\ntarget:\n  class: aircraft\n  velocity: [200, 0, 0]\n  segments:\n"
                 "    - {kind: waypoints, waypoints: [[1000, 0, -5000]]}\n",
                 6, "target.segments[0].waypoints");
    expect_error("negative_range.yaml", "scene: x\nradar:\n  range_max: -5\n", 3, "radar.range_max");
    expect_error("unknown_phase.yaml", "scene: x\nmission:\n  start: hover\n", 3, "mission.start");
    expect_error("start_in_track.yaml", "scene: x\nmission:\n  start: track\n", 3, "mission.start");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(pursuit_runs_its_phases_in_order),
        cmocka_unit_test(evasive_orbits_and_tracks_again),
        cmocka_unit_test(search_orbit_holds_altitude_and_circles),
        cmocka_unit_test(ground_target_is_lost_in_the_dead_angle),
        cmocka_unit_test(figures_exist_with_their_size_and_are_not_blank),
        cmocka_unit_test(bad_mission_input_names_file_line_and_key),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
