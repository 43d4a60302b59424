/* scansim tune on a problem with a closed-form answer (tests/study/data/tune_zeta.yaml): the
 * azimuth axis on its rigid load as a second-order position loop,
 *   theta / theta_d = b K_p / (s^2 + b (K_v + K_fv) s + b K_p),
 *   b = N_2 K_t / (G_cs R_cs J_tot), J_tot = J_L + N_2^2 J_m (docs/servo.md),
 * whose integral squared step error (step a) is a^2 (1 + 4 zeta^2) / (4 zeta omega_n):
 * smallest at zeta = 1/2, i.e. K_v* = sqrt(K_p / b) - K_fv, with ISE* = a^2 / omega_n.
 * Tolerance 0.5 % on both: the model departs from the ideal pair only through the current
 * loop (crossover 4 kHz, a lag of 40 us, ~0.1 % of 1/omega_n = 35 ms), the gearbox (made 100
 * times stiffer: mode at 3900 rad/s, 135 omega_n) and the 1 ms trapezoidal integral
 * ((omega_n dt)^2 / 12 = 7e-5); the optimiser's own tolerance (1e-7 of the box) is far
 * smaller. Bad tune files give file:line:key errors. */
#define _POSIX_C_SOURCE 200809L
#include "scene/scene.h"
#include "study/std_tune.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

static void test_damping_half(void **state)
{
    (void)state;
    char err[2048];
    std_tune *t = std_tune_load(SCANSIM_SOURCE_DIR "/tests/study/data/tune_zeta.yaml", err, sizeof err);
    if (!t) print_message("%s\n", err);
    assert_non_null(t);
    const srv_params *p = &t->base->servo.azimuth;
    assert_true(p->K_i == 0 && p->k_s == 700); /* the file's set: took effect */
    double J_tot = srv_load_inertia_azimuth() + p->N_2 * p->N_2 * p->J_m;
    double b = p->N_2 * p->K_t / (p->G_cs * p->R_cs * J_tot);
    double kv_star = sqrt(p->K_p / b) - p->K_fv, wn = sqrt(b * p->K_p);
    double a = 0.5 * 3.14159265358979323846 / 180.0, ise_star = a * a / wn;
    std_tune_options o = {.out_dir = "tune_zeta", .jobs = 1, .quiet = 1};
    std_tune_result r;
    assert_int_equal(std_tune_run(t, &o, &r, err, sizeof err), 0);
    double ise = r.cost_best / t->cost[0].weight, ise0 = r.cost_start / t->cost[0].weight;
    print_message("K_v: tuned %.6f, closed form %.6f (b = %.4f 1/s^2 per V, omega_n = %.3f rad/s); "
                  "ISE %.6e vs %.6e; start (K_v = %.1f) %.6e; %ld evaluations\n",
                  r.x_best[0], kv_star, b, wn, ise, ise_star, t->params[0].base, ise0, r.evaluations);
    assert_true(fabs(r.x_best[0] - kv_star) < 0.005 * kv_star);
    assert_true(fabs(ise - ise_star) < 0.005 * ise_star);
    assert_true(ise0 > 1.2 * ise_star); /* the start (zeta = 1.05) was well away from it */
    std_tune_result_free(&r);
    std_tune_free(t);
}

static void expect(const char *body, const char *want, const char *word)
{
    FILE *f = fopen("bad_tune.yaml", "w");
    assert_non_null(f);
    fprintf(f, "tune: bad\nscene: %s/scenes/servo-step.yaml\n%s", SCANSIM_SOURCE_DIR, body);
    fclose(f);
    char err[2048] = "";
    std_tune *t = std_tune_load("bad_tune.yaml", err, sizeof err);
    print_message("%s\n", err);
    assert_null(t);
    assert_non_null(strstr(err, want));
    assert_non_null(strstr(err, word));
}

static void test_errors(void **state)
{
    (void)state;
    const char *p = "parameters:\n  - {key: servo.azimuth.K_v, min: 1, max: 20}\n";
    const char *j = "judges:\n  - {name: s, type: step, axis: azimuth, deg: 0.5}\n";
    char b[2048];
    expect("parameters:\n  - {key: servo.azimuth.K_v, min: 30, max: 20}\n", "bad_tune.yaml:4: parameters[0].max", "above min");
    snprintf(b, sizeof b, "%s%scost:\n  - {figure: s.overshot_pct}\n", p, j);
    expect(b, "bad_tune.yaml:8: cost[0].figure", "overshoot_pct");
    snprintf(b, sizeof b, "%s%scost:\n  - {figure: q.iae_deg_s}\n", p, j);
    expect(b, "bad_tune.yaml:8: cost[0].figure", "no judge");
    snprintf(b, sizeof b, "%sjudges:\n  - {name: s, type: bode, axis: azimuth, loop: speed}\ncost: [{figure: s.bandwidth_hz}]\n", p);
    expect(b, "bad_tune.yaml:6: judges[0].loop", "position");
    snprintf(b, sizeof b, "%s%scost: [{figure: s.iae_deg_s}]\nconstraints:\n  - {figure: s.rise_s}\n", p, j);
    expect(b, "bad_tune.yaml:9: constraints[0]", "max: or min:");
    snprintf(b, sizeof b, "%s%scost: [{figure: s.iae_deg_s}]\nmethod: {local: GN_ISRES}\n", p, j);
    expect(b, "bad_tune.yaml:8: method.local", "derivative-free");
    snprintf(b, sizeof b, "%sfollow:\n  - {key: servo.azimuth.K_vv, from: K_w}\n%scost: [{figure: s.iae_deg_s}]\n", p, j);
    expect(b, "bad_tune.yaml:6: follow[0].from", "K_w");
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_damping_half), cmocka_unit_test(test_errors)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
