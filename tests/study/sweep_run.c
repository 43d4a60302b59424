/* Running sweeps on threads (study/std_run.h): the same results.csv for 1 and 2 threads;
 * impossible rows recorded with status and message while the rest complete; the figures
 * against a direct run of the same scene through the public API; resume after a stop with a
 * half-written row left in the journal. */
#define _POSIX_C_SOURCE 200809L
#include "study/std_plots.h"
#include "study/std_run.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#define GRID SCANSIM_SOURCE_DIR "/tests/study/data/grid_fail.yaml"

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = calloc((size_t)n + 1, 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) b[0] = '\0';
    fclose(f);
    return b;
}

static std_sweep *load(void)
{
    char err[2048];
    std_sweep *sw = std_sweep_load(GRID, err, sizeof err);
    if (!sw) print_message("%s\n", err);
    assert_non_null(sw);
    return sw;
}

static void run(const std_sweep *sw, const char *dir, int jobs, long stop_after, int want_rc,
                std_run_report *rep)
{
    char err[2048], cmd[1200];
    std_run_options o = {.out_dir = dir, .jobs = jobs, .stop_after = stop_after};
    int rc = std_sweep_run(sw, &o, rep, err, sizeof err);
    if (rc < 0) print_message("%s\n", err);
    assert_int_equal(rc, want_rc);
    (void)cmd;
}

static void fresh(const char *dir)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

static void test_threads_and_failures(void **state)
{
    (void)state;
    std_sweep *sw = load();
    std_run_report r1, r2;
    fresh("run_j1");
    fresh("run_j2");
    run(sw, "run_j1", 1, 0, 0, &r1);
    run(sw, "run_j2", 2, 0, 0, &r2);
    char *a = slurp("run_j1/results.csv"), *b = slurp("run_j2/results.csv");
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    assert_int_equal(r1.rows, 6);
    assert_int_equal(r1.ran, 6);
    assert_int_equal(r2.workers, 2);
    assert_int_equal(r1.failed, 2); /* the two rows with L_a = 0 */
    /* rows 2 and 3 are L_a = 0: failed with the scene's own check, naming the key */
    char *line = a;
    for (int row = -1; row < 6; row++) {
        char *nl = strchr(line, '\n');
        assert_non_null(nl);
        *nl = '\0';
        if (row >= 0) {
            int bad = row == 2 || row == 3;
            print_message("%s\n", line);
            assert_true((strstr(line, ",SCN_ERR_PARAMETER,") != NULL) == bad);
            assert_true((strstr(line, "servo.azimuth.L_a") != NULL) == bad);
            assert_true((strstr(line, ",ok,\"\",") != NULL) == !bad);
        }
        line = nl + 1;
    }
    free(a);
    free(b);
    std_sweep_free(sw);
}

/* Row 0 (L_a = 2 mH, K_v = 7) run directly: the reductions recomputed here from every output
 * sample must equal the sweep's. Same samples and the same arithmetic order, so equal to a
 * few ulps (1e-12 relative); the solver steps equal scn_sim_stats' count exactly. */
typedef struct direct {
    double fin, mx, mn, umax, isum, isq, above, prev_t, prev_a;
    long n_i, n;
} direct;

static int observe(const scn_sensors *s, void *user)
{
    direct *d = user;
    d->fin = s->alpha;
    d->mx = fmax(d->mx, s->alpha);
    if (s->t >= 0.1 - 1e-12) d->mn = fmin(d->mn, s->alpha);
    d->umax = fmax(d->umax, fabs(s->u_az));
    if (s->t >= 0.05 - 1e-12 && s->t <= 0.2 + 1e-12) {
        d->isum += s->i_az;
        d->isq += s->i_az * s->i_az;
        d->n_i++;
    }
    if (d->n > 0 && d->prev_a > 0.05) d->above += s->t - d->prev_t;
    d->prev_t = s->t;
    d->prev_a = s->alpha;
    d->n++;
    return 0;
}

static void near(double got, double want, const char *what)
{
    print_message("%s: sweep %.17g, direct %.17g\n", what, got, want);
    assert_true(fabs(got - want) <= 1e-12 * fmax(1.0, fabs(want)));
}

static void test_figures_against_direct_run(void **state)
{
    (void)state;
    scn_error e;
    scn_scene *sc = scn_scene_load(SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml", &e);
    assert_non_null(sc);
    assert_int_equal(scn_scene_set(sc, "output.rate", 500, &e), 0);
    assert_int_equal(scn_scene_set(sc, "servo.azimuth.L_a", 0.002, &e), 0);
    assert_int_equal(scn_scene_set(sc, "servo.azimuth.K_v", 7, &e), 0);
    scn_sim *sim = scn_sim_create(sc, &e);
    assert_non_null(sim);
    direct d = {.mx = -HUGE_VAL, .mn = HUGE_VAL};
    scn_sim_set_observer(sim, observe, &d);
    assert_int_equal(scn_sim_run_until(sim, 0.3, &e), 0);
    scn_stats st;
    scn_sim_stats(sim, &st);
    std_table t;
    char err[512];
    assert_int_equal(std_table_read("run_j1/results.csv", &t, err, sizeof err), 0);
    assert_int_equal(t.nrows, 6);
    const double *row = t.v; /* row 0 */
    near(row[std_table_col(&t, "steps")], (double)st.steps, "solver.steps");
    near(row[std_table_col(&t, "alpha_final")], d.fin, "alpha final");
    near(row[std_table_col(&t, "alpha_max")], d.mx, "alpha max");
    near(row[std_table_col(&t, "alpha_min")], d.mn, "alpha min from 0.1 s");
    near(row[std_table_col(&t, "u_max_abs")], d.umax, "|u_az| max");
    near(row[std_table_col(&t, "i_mean")], d.isum / d.n_i, "i_az mean 0.05..0.2 s");
    near(row[std_table_col(&t, "i_rms")], sqrt(d.isq / d.n_i), "i_az rms 0.05..0.2 s");
    near(row[std_table_col(&t, "t_above")], d.above, "time alpha > 0.05 rad");
    assert_true(d.above > 0.1 && d.n_i > 50); /* the reductions are not vacuous */
    assert_true(isnan(t.v[2 * t.ncols + std_table_col(&t, "alpha_max")])); /* failed row: empty */
    std_table_free(&t);
    scn_sim_destroy(sim);
    scn_scene_free(sc);
}

static void test_resume(void **state)
{
    (void)state;
    std_sweep *sw = load();
    std_run_report r;
    fresh("run_resume");
    run(sw, "run_resume", 1, 2, 1, &r); /* stopped after 2 rows, as a kill would */
    assert_int_equal(r.ran, 2);
    FILE *f = fopen("run_resume/journal.csv", "a");
    assert_non_null(f);
    fputs("4,0.0025,7,ok,\"\",12", f); /* a half-written row: no end of line */
    fclose(f);
    run(sw, "run_resume", 2, 0, 0, &r);
    assert_int_equal(r.resumed, 2);
    assert_int_equal(r.ran, 4); /* the two complete rows were not run again */
    char *a = slurp("run_j1/results.csv"), *b = slurp("run_resume/results.csv");
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    /* a third start has nothing to do and rewrites the same file */
    run(sw, "run_resume", 2, 0, 0, &r);
    assert_int_equal(r.ran, 0);
    assert_int_equal(r.resumed, 6);
    free(b);
    b = slurp("run_resume/results.csv");
    assert_string_equal(a, b);
    free(a);
    free(b);
    std_sweep_free(sw);
}

/* A directory holding another sweep's journal is refused, not mixed. */
static void test_other_sweep_refused(void **state)
{
    (void)state;
    char err[2048];
    std_sweep *other = std_sweep_load(SCANSIM_SOURCE_DIR "/tests/study/data/mc.yaml", err, sizeof err);
    assert_non_null(other);
    std_run_options o = {.out_dir = "run_j1", .jobs = 1};
    assert_true(std_sweep_run(other, &o, NULL, err, sizeof err) < 0);
    print_message("%s\n", err);
    assert_non_null(strstr(err, "another sweep"));
    std_sweep_free(other);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_threads_and_failures),
        cmocka_unit_test(test_figures_against_direct_run),
        cmocka_unit_test(test_resume),
        cmocka_unit_test(test_other_sweep_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
