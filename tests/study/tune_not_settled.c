/* A step judge whose response never settles (tests/study/data/tune_not_settled.yaml: the
 * azimuth loop limit-cycling at K_p = 5000) gives settling_s = NaN, not the end of its record,
 * and a constraint on it counts as failed: every point violates it (by the failed-figure
 * violation, 1e3), the tuning ends with no feasible point (std_tune_run returns 1), and
 * results.csv leaves the figure empty. */
#define _POSIX_C_SOURCE 200809L
#include "scene/scene.h"
#include "study/std_tune.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

static void test_not_settled_fails_the_constraint(void **state)
{
    (void)state;
    char err[2048];
    std_tune *t = std_tune_load(SCANSIM_SOURCE_DIR "/tests/study/data/tune_not_settled.yaml", err, sizeof err);
    if (!t) print_message("%s\n", err);
    assert_non_null(t);
    /* the judge itself: settling_s NaN (figure 1 of a step judge), the rest finite */
    double x[1] = {t->params[0].base}, fig[STD_JUDGE_FIGURES_MAX];
    char msg[512];
    assert_int_equal(std_judge_eval(t, &t->judges[0], x, "tune_not_settled_scratch", fig, NULL, NULL, 0, NULL, msg,
                                    sizeof msg), 0);
    print_message("overshoot %g %%, settling %g s, rise %g s, iae %g deg s\n", fig[0], fig[1], fig[2], fig[4]);
    assert_true(isnan(fig[1]));
    assert_true(fig[0] > 30 && isfinite(fig[4]));

    std_tune_options o = {.out_dir = "tune_not_settled", .jobs = 1, .quiet = 1};
    std_tune_result r;
    int rc = std_tune_run(t, &o, &r, err, sizeof err);
    print_message("rc %d, feasible %d, violation %g, %ld evaluations\n", rc, r.feasible, r.violation_best,
                  r.evaluations);
    assert_int_equal(rc, 1);
    assert_int_equal(r.feasible, 0);
    assert_true(r.violation_best >= 1e3);
    assert_true(isnan(r.fig_best[1]));
    std_tune_result_free(&r);
    std_tune_free(t);

    /* results.csv: the settling figure empty in every row */
    FILE *f = fopen("tune_not_settled/results.csv", "r");
    assert_non_null(f);
    char line[4096];
    assert_non_null(fgets(line, sizeof line, f));
    int col = -1, mcol = -1, k = 0;
    for (char *p = strtok(line, ",\n"); p; p = strtok(NULL, ",\n"), k++) {
        if (!strcmp(p, "s.settling_s")) col = k;
        if (!strcmp(p, "message")) mcol = k;
    }
    assert_true(col > mcol && mcol >= 0);
    int rows = 0;
    while (fgets(line, sizeof line, f)) {
        /* the message is quoted and may hold commas: split what follows it; fields[0] is the
         * rest of the message's own column (empty) */
        char *q = strrchr(line, '"'), *fields[64];
        assert_non_null(q);
        int nf = 0;
        for (char *p = q + 1; nf < 64;) {
            fields[nf++] = p;
            char *comma = strpbrk(p, ",\n");
            if (!comma) break;
            *comma = '\0';
            p = comma + 1;
        }
        assert_true(col - mcol < nf);
        assert_string_equal(fields[col - mcol], "");
        assert_true(strtod(fields[2], NULL) >= 1e3); /* violation, after cost */
        rows++;
    }
    fclose(f);
    assert_true(rows >= 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_not_settled_fails_the_constraint)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
