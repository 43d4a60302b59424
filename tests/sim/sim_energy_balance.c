/* Energy balance of the whole coupled system over the maneuver-hold scene:
 *   electrical input + aircraft control work + drag work + disturbance work
 *     = change of (kinetic + potential + servo stored energy) + servo dissipation.
 * Every term is integrated by CVODE along with the state, so the balance closes to the
 * integration error, which scales with the tolerances: the test runs the scene at rtol 1e-9
 * (a copy of the file with only the solver tolerances changed), three decades below the
 * asserted 1e-6 of the gross energy throughput (~3e8 J of drag and control work). At the
 * scene's own rtol 1e-6 the residual is a few 1e-7 of it, i.e. the size of the integration
 * error, which is why the check is not made there.
 * summary.json's energy_J (summary_energy_* below): the balance residual it writes is
 * reproduced from its own terms and initial_total (the total at t = 0, as scn_sim_energy gave
 * it before the run); the bond-graph engine, which carries none of the integrals, writes them
 * and the residual as null, its stored energies as numbers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scansim/scansim.h"

static void maneuver_hold_balances(void **st)
{
    (void)st;
    scn_error err;
    char buf[1024];
    /* the scene with tighter tolerances: rewrite its two solver lines */
    FILE *in = fopen(SCANSIM_SOURCE_DIR "/scenes/maneuver-hold.yaml", "r");
    FILE *out = fopen("maneuver-hold-tight.yaml", "w");
    assert_non_null(in);
    assert_non_null(out);
    char line[512];
    int replaced = 0;
    while (fgets(line, sizeof line, in)) {
        if (strstr(line, "rtol:")) fputs("  rtol: 1.0e-9\n", out), replaced++;
        else if (strstr(line, "atol:")) fputs("  atol: 1.0e-11\n", out), replaced++;
        else fputs(line, out);
    }
    fclose(in);
    fclose(out);
    assert_int_equal(replaced, 2);
    scn_scene *scene = scn_scene_load("maneuver-hold-tight.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim *sim = scn_sim_create(scene, &err);
    scn_scene_free(scene);
    if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_energy e0;
    assert_int_equal(scn_sim_energy(sim, &e0), 0);
    const double servo0 = e0.servo_stored, mech0 = e0.kinetic + e0.potential;
    double worst = 0, gross = 0, worst_servo = 0, gross_servo = 0, worst_bodies = 0;
    for (int k = 1; k <= 20; k++) {
        if (scn_sim_run_until(sim, (double)k, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
        scn_energy e;
        assert_int_equal(scn_sim_energy(sim, &e), 0);
        double in = e.electrical_in + e.control_work + e.drag_work + e.disturbance_work;
        double change = e.kinetic + e.potential + e.servo_stored - e.initial_total;
        double residual = in - change - e.dissipated;
        gross = fmax(gross, fabs(e.electrical_in) + fabs(e.control_work) + fabs(e.drag_work) +
                                fabs(e.disturbance_work) + fabs(e.dissipated));
        worst = fmax(worst, fabs(residual));
        assert_true(e.dissipated >= 0 && e.drag_work <= 0);
        /* the two sides of bonds 19/119 separately: the servos (electrical input = stored +
         * dissipated + work on the bodies) and the bodies (work of the servo torques, the
         * controls, drag and disturbance = kinetic + potential) */
        double servo_res = e.electrical_in - (e.servo_stored - servo0) - e.dissipated - e.servo_work;
        double bodies_res = e.servo_work + e.control_work + e.drag_work + e.disturbance_work -
                            (e.kinetic + e.potential - mech0);
        gross_servo = fmax(gross_servo, fabs(e.electrical_in) + fabs(e.dissipated) + fabs(e.servo_work));
        worst_servo = fmax(worst_servo, fabs(servo_res));
        worst_bodies = fmax(worst_bodies, fabs(bodies_res));
    }
    printf("energy balance: worst residual %.3g J of %.3g J gross throughput (%.3g relative)\n",
           worst, gross, worst / gross);
    printf("servo side: worst residual %.3g J of %.3g J servo throughput (%.3g relative); "
           "bodies side: %.3g J (%.3g of the gross)\n",
           worst_servo, gross_servo, worst_servo / gross_servo, worst_bodies, worst_bodies / gross);
    assert_true(gross > 1e6);      /* the scene really moves energy around */
    assert_true(gross_servo > 10); /* and so do the servos (hundreds of J) */
    assert_true(worst <= 1e-6 * gross);
    assert_true(worst_servo <= 1e-6 * gross_servo);
    assert_true(worst_bodies <= 1e-6 * gross);
    scn_sim_destroy(sim);
}

/* The number after "key": in text, or NaN for null; fails if the key is missing. */
static double json_field(const char *text, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = strstr(text, pat);
    if (!p) fail_msg("summary.json has no %s", key);
    p += strlen(pat);
    if (!strncmp(p, "null", 4)) return NAN;
    char *end;
    double v = strtod(p, &end);
    if (end == p) fail_msg("summary.json's %s is not a number: %.20s", key, p);
    return v;
}

/* Run maneuver-hold on engine to 3 s (into the turn's roll-in) with its results; the energy
 * section of summary.json into text. e0: scn_sim_energy at t = 0. */
static void summary_of(const char *engine, char *text, size_t len, scn_energy *e0)
{
    scn_error err;
    char buf[1024], dir[256];
    scn_scene *scene = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/maneuver-hold.yaml", &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_scene_set_text(scene, "engine", engine, &err), 0);
    assert_int_equal(scn_scene_set(scene, "output.plots", 0, &err), 0);
    snprintf(dir, sizeof dir, "summary-energy-%s", engine);
    scn_sim *sim = scn_sim_create(scene, &err);
    if (!sim) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_results *res = scn_results_open(scene, dir, &err);
    scn_scene_free(scene);
    if (!res) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_sim_set_results(sim, res), 0);
    assert_int_equal(scn_sim_energy(sim, e0), 0);
    int rc = scn_sim_run_until(sim, 3.0, &err);
    if (rc) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    assert_int_equal(scn_results_close(res, sim, 0, "", 0.0, &err), 0);
    scn_sim_destroy(sim);
    snprintf(buf, sizeof buf, "%s/summary.json", dir);
    FILE *f = fopen(buf, "r");
    assert_non_null(f);
    size_t n = fread(text, 1, len - 1, f);
    fclose(f);
    text[n] = '\0';
    const char *en = strstr(text, "\"energy_J\"");
    if (!en) fail_msg("%s has no energy_J", buf);
    memmove(text, en, strlen(en) + 1);
    printf("%s: %.600s\n", engine, text);
}

static void summary_energy_reproducible(void **st)
{
    (void)st;
    static char text[65536];
    scn_energy e0;
    summary_of("simbody", text, sizeof text, &e0);
    const double total0 = e0.kinetic + e0.potential + e0.servo_stored;
    const double init = json_field(text, "initial_total");
    assert_true(fabs(init - total0) <= 1e-12 * fabs(total0));
    double kin = json_field(text, "kinetic"), pot = json_field(text, "potential");
    double stored = json_field(text, "servo_stored"), el = json_field(text, "electrical_in");
    double ctl = json_field(text, "control_work"), drag = json_field(text, "drag_work");
    double dist = json_field(text, "disturbance_work"), diss = json_field(text, "dissipated");
    double res = json_field(text, "balance_residual");
    double in = el + ctl + drag + dist;
    double again = in - diss - (kin + pot + stored - init);
    double gross = fabs(el) + fabs(ctl) + fabs(drag) + fabs(dist) + fabs(diss);
    printf("simbody: residual %.17g J written, %.17g J from the terms (gross %.3g J)\n", res, again, gross);
    assert_true(isfinite(res) && gross > 1e5);
    assert_true(fabs(again - res) <= 1e-14 * gross); /* the same doubles, the same sum */
}

static void summary_energy_bondgraph_nulls(void **st)
{
    (void)st;
    static char text[65536];
    scn_energy e0;
    summary_of("bondgraph", text, sizeof text, &e0);
    const double total0 = e0.kinetic + e0.potential + e0.servo_stored;
    assert_true(fabs(json_field(text, "initial_total") - total0) <= 1e-12 * fabs(total0));
    static const char *const stored[] = {"kinetic", "potential", "servo_stored"};
    for (int k = 0; k < 3; k++) assert_true(isfinite(json_field(text, stored[k])));
    static const char *const absent[] = {"electrical_in", "control_work", "drag_work",
                                         "disturbance_work", "dissipated", "servo_work",
                                         "balance_residual"};
    for (int k = 0; k < 7; k++)
        if (!isnan(json_field(text, absent[k]))) fail_msg("%s is not null", absent[k]);
    /* the API says the same: NaN, not 0 */
    assert_true(isnan(e0.electrical_in) && isnan(e0.dissipated) && isnan(e0.servo_work));
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(maneuver_hold_balances),
                                       cmocka_unit_test(summary_energy_reproducible),
                                       cmocka_unit_test(summary_energy_bondgraph_nulls)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
