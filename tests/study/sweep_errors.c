/* Bad sweep files give "file:line: key: message" errors naming the right line and key. */
#include "study/std_sweep.h"
#include "study_test_util.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

static const char *const good_tail = "figures: [{name: s, summary: solver.steps}]\n";

/* body: lines 3.. of the file (lines 1-2 are sweep: and scene:). want: the expected
 * "design.yaml:LINE: KEY" start of the message and a word of the message. */
static void expect(const char *body, const char *want, const char *word)
{
    char err[2048] = "";
    assert_int_equal(write_sweep("errors.yaml", body), 0);
    std_sweep *sw = std_sweep_load("errors.yaml", err, sizeof err);
    print_message("%s\n", err);
    assert_null(sw);
    assert_non_null(strstr(err, want));
    assert_non_null(strstr(err, word));
}

static void test_errors(void **state)
{
    (void)state;
    char b[1024];
    snprintf(b, sizeof b, "design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_q, values: [1]}\n%s", good_tail);
    expect(b, "errors.yaml:5: parameters[0].key", "K_q");
    snprintf(b, sizeof b, "design: {type: cube}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n%s", good_tail);
    expect(b, "errors.yaml:3: design.type", "cube");
    snprintf(b, sizeof b, "design: {type: lhs, samples: 4}\nparameters:\n  - key: servo.azimuth.K_p\n"
                          "    tolerance: 1.5\n%s", good_tail);
    expect(b, "errors.yaml:6: parameters[0].tolerance", "(0, 1)");
    snprintf(b, sizeof b, "design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, normal: [1, 2]}\n%s", good_tail);
    expect(b, "errors.yaml:5: parameters[0]", "grid");
    snprintf(b, sizeof b, "design: {type: lhs}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n%s", good_tail);
    expect(b, "errors.yaml:3: design.samples", "missing");
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n"
           "figures:\n  - {name: e, column: nonsense, reduce: max}\n",
           "errors.yaml:7: figures[0].column", "nonsense");
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: median}\n",
           "errors.yaml:7: figures[0].reduce", "median");
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1, x]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: max}\n",
           "errors.yaml:5: parameters[0].values[1]", "expected a finite number, got 'x'");
    /* a quoted number is a string, as in a scene file */
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1, \"2\"]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: max}\n",
           "errors.yaml:5: parameters[0].values[1]", "expected a number");
    expect("design: {type: grid}\nset:\n  servo.azimuth.L_a: 0\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: max}\n",
           "errors.yaml:5: set.servo.azimuth.L_a", "L_a");
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: max}\nplot: {}\n",
           "errors.yaml:8: plot", "unknown key");
    expect("design: {type: grid}\nparameters:\n  - {key: servo.azimuth.K_p, values: [1]}\n"
           "figures:\n  - {name: e, column: alpha, reduce: max}\nplots: {histogram: f}\n",
           "errors.yaml:8: plots.histogram", "'f'");
    expect("design: {type: grid\n", "errors.yaml:", "YAML");
}

/* keep_runs takes the scene's booleans (YAML 1.2 core: true/True/TRUE, false/False/FALSE,
 * written plain); YAML 1.1's yes/no and 1/0, other cases and a quoted "true" are refused with
 * the scene's message, so that every file of the project reads one boolean the same way. */
static void test_keep_runs_booleans(void **state)
{
    (void)state;
    static const char *const head = "design: {type: grid}\nparameters:\n"
                                    "  - {key: servo.azimuth.K_p, values: [1]}\n";
    static const struct {
        const char *word;
        int value;
    } good[] = {{"true", 1}, {"True", 1}, {"TRUE", 1}, {"false", 0}, {"FALSE", 0}};
    char b[1024], err[2048];
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        snprintf(b, sizeof b, "%s%skeep_runs: %s\n", head, good_tail, good[i].word);
        assert_int_equal(write_sweep("errors.yaml", b), 0);
        err[0] = 0;
        std_sweep *sw = std_sweep_load("errors.yaml", err, sizeof err);
        if (!sw) print_message("%s: %s\n", good[i].word, err);
        assert_non_null(sw);
        assert_int_equal(sw->keep_runs, good[i].value);
        std_sweep_free(sw);
    }
    static const char *const bad[] = {"yes", "no", "1", "0", "on", "tRUE", "\"true\""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(b, sizeof b, "%s%skeep_runs: %s\n", head, good_tail, bad[i]);
        expect(b, "errors.yaml:7: keep_runs", "expected true or false");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_errors),
                                       cmocka_unit_test(test_keep_runs_booleans)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
