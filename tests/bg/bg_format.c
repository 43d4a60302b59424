/* The YAML format and the C API: errors name the file, the line and the element; the
 * expression language evaluates over dual numbers (checked against hand derivatives). */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_test_util.h"

static const char *write_tmp(const char *name, const char *text)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/tests/%s.yaml", SCANSIM_BINARY_DIR, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

/* Load (and analyze when the load works); the message must contain every string of want. */
static void expect_error(const char *name, const char *text, const char *const *want, int nwant)
{
    const char *path = write_tmp(name, text);
    char err[512] = "";
    bg_model *m = bg_model_load(path, err, sizeof err);
    if (m) {
        int rc = bg_model_analyze(m, err, sizeof err);
        bg_model_destroy(m);
        assert_true(rc < 0);
    }
    printf("%s -> %s\n", name, err);
    for (int k = 0; k < nwant; k++) {
        if (!strstr(err, want[k])) fprintf(stderr, "missing \"%s\" in: %s\n", want[k], err);
        assert_non_null(strstr(err, want[k]));
    }
}

static const char head[] = "bondgraph: bad\n"                  /* line 1 */
                           "parameters: {R: 1.0, C: 1.0e-3}\n" /* 2 */
                           "elements:\n"                       /* 3 */
                           "  U:  {type: Se, e: 10}\n"         /* 4 */
                           "  J:  {type: \"1\"}\n"             /* 5 */
                           "  R1: {type: R, r: R}\n"           /* 6 */
                           "  C1: {type: C, c: C}\n";          /* 7 */

static void bond_to_nothing(void **state)
{
    (void)state;
    char text[2048];
    snprintf(text, sizeof text, "%sbonds:\n  - [U, J]\n  - [J, R2]\n  - [J, C1]\n", head);
    const char *want[] = {"bond_to_nothing.yaml:10:", "R2", "unknown element"};
    expect_error("bond_to_nothing", text, want, 3);
}

static void tf_with_three_bonds(void **state)
{
    (void)state;
    char text[2048];
    snprintf(text, sizeof text,
             "%s  T:  {type: TF, m: 60}\n  K:  {type: \"0\"}\n"
             "bonds:\n  - [U, J]\n  - [J, R1]\n  - [J, C1]\n  - [J, T]\n  - [T, K]\n  - [T, K]\n",
             head);
    const char *want[] = {"tf_with_three_bonds.yaml:8:", "T:", "3"};
    expect_error("tf_with_three_bonds", text, want, 3);
}

static void bad_expression(void **state)
{
    (void)state;
    const char text[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: \"10*sin(2*pi*50*t\"}\n"
                        "  R1: {type: R, r: 1}\nbonds:\n  - [U, R1]\n";
    const char *want[] = {"bad_expression.yaml:3:", "U:", "bad expression", "column"};
    expect_error("bad_expression", text, want, 4);
}

static void unknown_parameter_in_expression(void **state)
{
    (void)state;
    const char text[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\n"
                        "  R1: {type: R,\n      r: \"Rx*2\"}\nbonds:\n  - [U, R1]\n";
    const char *want[] = {"unknown_parameter_in_expression.yaml:5:", "R1:", "Rx"};
    expect_error("unknown_parameter_in_expression", text, want, 3);
}

static void unknown_type_and_field(void **state)
{
    (void)state;
    const char t1[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\n  X: {type: Q}\n"
                      "bonds:\n  - [U, X]\n";
    const char *w1[] = {"unknown_type.yaml:4:", "X:", "unknown type 'Q'"};
    expect_error("unknown_type", t1, w1, 3);
    const char t2[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\n  R1: {type: R, c: 2}\n"
                      "bonds:\n  - [U, R1]\n";
    const char *w2[] = {"unknown_field.yaml:4:", "R1:", "field 'c'"};
    expect_error("unknown_field", t2, w2, 3);
    /* the message lists every field the element takes, closed (it was cut off after p0) */
    const char t3[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\n"
                      "  M: {type: I, inertia: 2}\nbonds:\n  - [U, M]\n";
    const char *w3[] = {"wrong_field.yaml:4:", "M:",
                        "field 'inertia' does not belong to element type I (it takes i, p0, "
                        "causality)"};
    expect_error("wrong_field", t3, w3, 3);
    /* an unquoted junction type (YAML 1.1 reads 0 as a number) is refused with its line */
    const char t4[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10}\n  J: {type: 0}\n"
                      "  R1: {type: R, r: 1}\nbonds:\n  - [U, J]\n  - [J, R1]\n";
    const char *w4[] = {"unquoted_type.yaml:4:", "J:", "type: 0 without quotes",
                        "type: \"0\""};
    expect_error("unquoted_type", t4, w4, 4);
}

static void issue_example_with_unconnected_elements(void **state)
{
    (void)state;
    /* the issue's scalar-core example declares T and G without bonds: they are ignored and
     * reported (summary.unconnected, "unconnected" in the analysis); the circuit runs */
    const char text[] =
        "bondgraph: rlc\n"
        "parameters: {R: 1.0, L: 2.0e-3, C: 1.0e-3}\n"
        "elements:\n"
        "  U:  {type: Se, e: \"10*sin(2*pi*50*t)\"}\n"
        "  J:  {type: \"1\"}\n"
        "  R1: {type: R, r: R}\n"
        "  L1: {type: I, i: L, p0: 0}\n"
        "  C1: {type: C, c: C, q0: 0}\n"
        "  T:  {type: TF, m: 60}\n"
        "  G:  {type: GY, r: 0.12}\n"
        "bonds:\n  - [U, J]\n  - [J, R1]\n  - {from: J, to: L1, name: bL}\n  - [J, C1]\n"
        "outputs: [e(R1), f(L1), q(C1), p(L1)]\n";
    const char *path = write_tmp("issue_example", text);
    char err[512] = "";
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_summary s;
    assert_int_equal(bg_model_summary(m, &s), 0);
    assert_int_equal(s.unconnected, 2);
    assert_int_equal(s.states, 2);
    assert_int_equal(s.zcps, 0);
    assert_int_equal(bg_model_output_count(m), 6);
    assert_string_equal(bg_model_output_name(m, 0), "e(R1)");
    assert_string_equal(bg_model_output_name(m, 3), "p(L1)");
    assert_string_equal(bg_model_output_text(m, 3), "p(L1)");
    assert_null(bg_model_output_text(m, 4)); /* E_stored and P_dissipated have no expression */
    assert_null(bg_model_output_text(m, 5));
    assert_null(bg_model_output_text(m, 6));
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 0.02, 1e-4, 0, 0), 0);
    for (size_t i = 0; i < r.n; i++) /* f(L1) = p(L1) / L exactly */
        assert_true(fabs(bgt_at(&r, i, 1) - bgt_at(&r, i, 3) / 2.0e-3) <=
                    1e-12 * fmax(1, fabs(bgt_at(&r, i, 1))));
    bgt_free(&r);
    bg_model_destroy(m);
}

static void yaml_syntax_and_causal_conflict(void **state)
{
    (void)state;
    const char t1[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 10\n";
    const char *w1[] = {"yaml_syntax.yaml:", "YAML syntax"};
    expect_error("yaml_syntax", t1, w1, 2);
    const char t2[] = "bondgraph: bad\nelements:\n  U1: {type: Se, e: 10}\n  U2: {type: Se, e: 5}\n"
                      "  N: {type: \"0\"}\nbonds:\n  - [U1, N]\n  - [U2, N]\n";
    const char *w2[] = {"causal_conflict.yaml:", "causal conflict"};
    expect_error("causal_conflict", t2, w2, 2);
}

static void unknown_callback_and_zero_parameter(void **state)
{
    (void)state;
    const char t1[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 1}\n  R1: {type: R, r: 1}\n"
                      "bonds:\n  - [U, R1]\noutputs: [\"cb(zz)\"]\n";
    /* analysis needs no callback (a file is loaded before they are registered); the run
     * names the missing one */
    const char *path = write_tmp("unknown_callback", t1);
    char err[512];
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {1, 0, 0, 0, 0, BG_JAC_COLORED};
    assert_null(bg_sim_create(m, &o, err, sizeof err));
    printf("unknown_callback -> %s\n", err);
    assert_non_null(strstr(err, "unknown_callback.yaml:7: outputs: cb(zz): no C callback"));
    bg_model_destroy(m);
    const char t2[] = "bondgraph: bad\nelements:\n  U: {type: Se, e: 1}\n  J: {type: \"1\"}\n"
                      "  C1: {type: C, c: 0}\n  R1: {type: R, r: 1}\n"
                      "bonds:\n  - [U, J]\n  - [J, C1]\n  - [J, R1]\n";
    const char *w2[] = {"zero_parameter.yaml:5:", "C1:", "is 0"};
    expect_error("zero_parameter", t2, w2, 3);
}

/* A capacitor in derivative causality on a source e(t): its current is c e'(t), computed by
 * the dual-number evaluator. Compared with hand derivatives of each function; the only error
 * is rounding (tolerance 1e-12 relative). */
static void dual_numbers_give_exact_derivatives(void **state)
{
    (void)state;
    const char *exprs[] = {"3*sin(2*t) + cos(t)^2",
                           "exp(-t)*tan(t/2)",
                           "log(1+t) * sqrt(2+t)",
                           "atan2(t, 1+t) + abs(t-0.3)",
                           "pow(t+1, 2.5) / (1+t^2)",
                           "min(t, 0.5) + max(t*t, 0.1)",
                           "tanh(t) - 2^t"};
    for (size_t k = 0; k < sizeof exprs / sizeof exprs[0]; k++) {
        bg_model *m = bg_model_create("dual");
        char err[256];
        assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
        assert_true(bg_model_add_element(m, "C1", BG_C, err, sizeof err) >= 0);
        assert_int_equal(bg_model_set_field(m, "U", "e", exprs[k], err, sizeof err), 0);
        assert_int_equal(bg_model_set_field(m, "C1", "c", "1", err, sizeof err), 0);
        assert_true(bg_model_add_bond(m, "U", "C1", NULL, err, sizeof err) >= 0);
        assert_true(bg_model_add_output(m, "f(C1)", err, sizeof err) >= 0);
        assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
        assert_true(bg_model_is_derivative(m, "C1"));
        bgt_run r;
        assert_int_equal(bgt_simulate(m, &r, 1.0, 0.125, 0, 0), 0);
        double worst = 0;
        for (size_t i = 0; i < r.n; i++) {
            double t = r.t[i], d;
            switch (k) {
            case 0:
                d = 6 * cos(2 * t) - 2 * cos(t) * sin(t);
                break;
            case 1:
                d = -exp(-t) * tan(t / 2) + exp(-t) * 0.5 / (cos(t / 2) * cos(t / 2));
                break;
            case 2:
                d = sqrt(2 + t) / (1 + t) + log(1 + t) / (2 * sqrt(2 + t));
                break;
            case 3:
                d = 1 / ((1 + t) * (1 + t) + t * t) + (t > 0.3 ? 1 : -1);
                break;
            case 4:
                d = 2.5 * pow(t + 1, 1.5) / (1 + t * t) -
                    pow(t + 1, 2.5) * 2 * t / ((1 + t * t) * (1 + t * t));
                break;
            case 5:
                d = (t <= 0.5 ? 1 : 0) /* a tie takes the first argument */ +
                    (t * t >= 0.1 ? 2 * t : 0);
                break;
            default:
                d = 1 - tanh(t) * tanh(t) - log(2) * pow(2, t);
                break;
            }
            double e = fabs(bgt_at(&r, i, 0) - d) / fmax(1, fabs(d));
            if (e > worst) worst = e;
        }
        printf("d/dt %-28s max error %.2e\n", exprs[k], worst);
        assert_true(worst < 1e-12);
        bgt_free(&r);
        bg_model_destroy(m);
    }
}

/* Comparisons (1/0), step() and if(): values against the same rules written in C, and their
 * time derivatives (through a capacitor in derivative causality: f = e'(t)): a comparison or
 * a step has derivative 0, if() the derivative of the branch it takes. Exact (1e-12). */
static void comparisons_step_and_if(void **state)
{
    (void)state;
    const char *expr = "(t<0.2) + 2*(t<=0.25) + 4*(t>0.7) + 8*(t>=0.75) + 16*(t==0.5) + "
                       "32*(t!=0.5) + 64*step(t-0.625) + if(t < 0.3, t, 3*t) + 2*(t+1 > 1.5)";
    bg_model *m = bg_model_create("cmp");
    char err[256];
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "C1", BG_C, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", expr, err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "C1", "c", "1", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "C1", NULL, err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "e(C1)", err, sizeof err) >= 0);
    assert_true(bg_model_add_output(m, "f(C1)", err, sizeof err) >= 0);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 1.0, 0.125, 0, 0), 0); /* samples hit 0.25, 0.5, 0.75 */
    assert_int_equal(r.n, 9);
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i];
        double v = (t < 0.2) + 2 * (t <= 0.25) + 4 * (t > 0.7) + 8 * (t >= 0.75) +
                   16 * (t == 0.5) + 32 * (t != 0.5) + 64 * (t - 0.625 >= 0) +
                   (t < 0.3 ? t : 3 * t) + 2 * (t + 1 > 1.5);
        double d = t < 0.3 ? 1 : 3;
        assert_true(fabs(bgt_at(&r, i, 0) - v) < 1e-12);
        assert_true(fabs(bgt_at(&r, i, 1) - d) < 1e-12);
    }
    bgt_free(&r);
    bg_model_destroy(m);
    /* a comparison without its right-hand side is refused with the column */
    m = bg_model_create("cmp_bad");
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    assert_true(bg_model_set_field(m, "U", "e", "t >", err, sizeof err) < 0);
    printf("%s\n", err);
    assert_non_null(strstr(err, "column 4"));
    bg_model_destroy(m);
}

/* The issue's "V0*(t>0.1)": an RC circuit switched on at 0.1 s. The discontinuity is put at
 * a stop (advance to 0.1 s, reset, go on), as docs/bondgraph-format.md asks; then
 * e_C = V0 (1 - exp(-(t - 0.1)/(R C))) for t > 0.1 and 0 before. Tolerance 1e-6 V = 100 rtol
 * V0 (measured in the output). */
static void switched_source_at_a_stop(void **state)
{
    (void)state;
    const char *text = "bondgraph: rc_switch\n"
                       "parameters: {V0: 10, R: 100, C: 1.0e-3}\n"
                       "elements:\n"
                       "  U: {type: Se, e: \"V0*(t>0.1)\"}\n"
                       "  J: {type: \"1\"}\n"
                       "  R1: {type: R, r: R}\n"
                       "  C1: {type: C, c: C, q0: 0}\n"
                       "bonds: [[U, J], [J, R1], [J, C1]]\n"
                       "outputs: [e(C1)]\n";
    const char *path = write_tmp("rc_switch", text);
    char err[512];
    bg_model *m = bg_model_load(path, err, sizeof err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bg_sim_options o = {0.5, 0.01, 1e-8, 1e-10, 0, BG_JAC_COLORED};
    bg_sim *s = bg_sim_create(m, &o, err, sizeof err);
    assert_non_null(s);
    double worst = 0, out[3];
    for (int k = 1; k <= 50; k++) {
        double t = 0.01 * k;
        assert_int_equal(bg_sim_advance(s, t, err, sizeof err), 0);
        if (k == 10) assert_int_equal(bg_sim_reset(s, err, sizeof err), 0); /* at the switch */
        assert_int_equal(bg_sim_outputs(s, out), 0);
        double want = t > 0.1 + 1e-12 ? 10 * (1 - exp(-(t - 0.1) / 0.1)) : 0;
        worst = fmax(worst, fabs(out[0] - want));
    }
    printf("V0*(t>0.1) into RC, reset at the switch: max error %.2e V\n", worst);
    assert_true(worst < 1e-6);
    bg_sim_destroy(s);
    bg_model_destroy(m);
}

/* include: the same cell twice under two prefixes, with its own parameter values, its source
 * left out and its junction bonded by the including file: two RC charges from one 10 V source,
 * e_C = V0 (1 - exp(-t/(R C))) with R = 100 and 300 ohm, C = 1 mF (rtol 1e-10: 1e-7 V). Errors
 * name the right file and line. */
static void include_twice_with_prefixes(void **state)
{
    (void)state;
    write_tmp("rc_cell", "bondgraph: rc_cell\n"
                         "parameters: {V0: 10, R: 100, C: 1.0e-3}\n"
                         "elements:\n"
                         "  U: {type: Se, e: V0}\n"
                         "  J: {type: \"1\"}\n"
                         "  R1: {type: R, r: R}\n"
                         "  C1: {type: C, c: C, q0: 0}\n"
                         "bonds: [[U, J], [J, R1], [J, C1]]\n"
                         "outputs: [e(C1)]\n");
    const char *path = write_tmp("two_cells", "bondgraph: two_cells\n"
                                              "parameters: {V: 10}\n"
                                              "elements:\n"
                                              "  S: {type: Se, e: V}\n"
                                              "  N: {type: \"0\"}\n"
                                              "include:\n"
                                              "  - {file: rc_cell.yaml, prefix: a_, replace: {U: ~}}\n"
                                              "  - {file: rc_cell.yaml, prefix: b_, replace: {U: ~},\n"
                                              "     parameters: {R: 3*100}, outputs: true}\n"
                                              "bonds: [[S, N], [N, a_J], [N, b_J]]\n"
                                              "outputs: [e(a_C1)]\n");
    char err[512];
    bg_model *m = bg_model_load(path, err, sizeof err);
    if (!m) fprintf(stderr, "%s\n", err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    assert_string_equal(bg_model_output_name(m, 0), "b_e(C1)"); /* b_'s own, under its prefix */
    assert_string_equal(bg_model_output_text(m, 0), "e(C1)");     /* as written in rc_cell.yaml */
    assert_string_equal(bg_model_output_name(m, 1), "e(a_C1)");
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 1.0, 0.01, 1e-10, 1e-12), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i];
        worst = fmax(worst, fabs(bgt_at(&r, i, 1) - 10 * (1 - exp(-t / 0.1))));
        worst = fmax(worst, fabs(bgt_at(&r, i, 0) - 10 * (1 - exp(-t / 0.3))));
    }
    printf("two included RC cells: max error %.2e V\n", worst);
    assert_true(worst < 1e-7);
    bgt_free(&r);
    bg_model_destroy(m);
    /* errors: a missing file (the including file's line), a parameter the file lacks, a bad
     * expression inside the included file (its own file and line) */
    const char *w1[] = {"inc_missing.yaml:5: include: cannot open", "nothing.yaml"};
    expect_error("inc_missing", "bondgraph: x\nelements:\n  S: {type: Se, e: 1}\ninclude:\n"
                                "  - {file: nothing.yaml, prefix: a_}\nbonds: [[S, S]]\n",
                 w1, 2);
    const char *w2[] = {"inc_param.yaml:5: include: parameters: Q is not a parameter"};
    expect_error("inc_param", "bondgraph: x\nelements:\n  S: {type: Se, e: 1}\ninclude:\n"
                              "  - {file: rc_cell.yaml, prefix: a_, parameters: {Q: 1}}\n"
                              "bonds: [[S, a_J]]\n",
                 w2, 1);
    write_tmp("bad_cell", "bondgraph: bad_cell\nelements:\n  J: {type: \"1\"}\n"
                          "  R1: {type: R, r: \"2*zz\"}\nbonds: [[J, R1]]\n");
    const char *w3[] = {"bad_cell.yaml:4: a_R1: r: bad expression", "zz"};
    expect_error("inc_bad", "bondgraph: x\nelements:\n  S: {type: Se, e: 1}\ninclude:\n"
                            "  - {file: bad_cell.yaml, prefix: a_}\nbonds: [[S, a_J]]\n",
                 w3, 2);
}

/* events: a bad target or direction is refused with file:line: events */
static void event_errors(void **state)
{
    (void)state;
    static const char head2[] = "bondgraph: ev\ndiscrete: {k: 1}\nelements:\n"
                                "  U: {type: Se, e: \"d(k)\"}\n  J: {type: \"1\"}\n"
                                "  C1: {type: C, c: 1}\n  R1: {type: R, r: 1}\n"
                                "bonds: [[U, J], [J, C1], [J, R1]]\n";
    char text[1024];
    snprintf(text, sizeof text, "%sevents:\n  - {when: \"e(C1) - 0.5\", direction: up,\n"
                                "     set: {zz: 0}}\n", head2);
    const char *w1[] = {"event_target.yaml:11: events: zz: neither a discrete variable nor an "
                        "element"};
    expect_error("event_target", text, w1, 1);
    snprintf(text, sizeof text, "%sevents:\n  - {when: \"e(C1) - 0.5\", direction: sideways}\n",
             head2);
    const char *w2[] = {"event_direction.yaml:10: events: direction: up, down or both"};
    expect_error("event_direction", text, w2, 1);
}

/* A key given twice in one mapping is refused at its second line, naming the first (YAML
 * requires unique keys; the loader kept one of them silently), and booleans are true/false
 * only: "yes" was read as false for initially and outputs. */
static void repeated_keys_and_booleans(void **state)
{
    (void)state;
    const char *w1[] = {"dup_parameter.yaml:2: parameters.V: key given twice (first at line 2)"};
    expect_error("dup_parameter", "bondgraph: d\nparameters: {V: 24, V: 12}\nelements:\n"
                 "  U: {type: Se, e: V}\n  R1: {type: R, r: 1}\nbonds: [[U, R1]]\n", w1, 1);
    const char *w2[] = {"dup_field.yaml:6: elements.U1.e: key given twice (first at line 5)"};
    expect_error("dup_field", "bondgraph: d\nelements:\n  U1:\n    type: Se\n    e: 1\n    e: 5\n"
                 "  R1: {type: R, r: 1}\nbonds: [[U1, R1]]\n", w2, 1);
    /* the same keys once each load */
    char err[512] = "";
    bg_model *m = bg_model_load(write_tmp("dup_none", "bondgraph: d\nparameters: {V: 24}\n"
                                          "elements:\n  U1: {type: Se, e: V}\n  R1: {type: R, r: 1}\n"
                                          "bonds: [[U1, R1]]\n"), err, sizeof err);
    if (!m) fail_msg("%s", err);
    bg_model_destroy(m);
    const char *w3[] = {"event_initially.yaml:10: events.initially: expected true or false"};
    expect_error("event_initially", "bondgraph: ev\ndiscrete: {k: 1}\nelements:\n"
                 "  U: {type: Se, e: \"d(k)\"}\n  J: {type: \"1\"}\n  C1: {type: C, c: 1}\n"
                 "  R1: {type: R, r: 1}\nbonds: [[U, J], [J, C1], [J, R1]]\nevents:\n"
                 "  - {when: \"e(C1) - 0.5\", direction: up, initially: yes, set: {k: 0}}\n", w3, 1);
}

/* Nesting deeper than 256 levels fails with file:line: element (it crashed the recursive
 * descent with 200000 levels); 250 levels still parse and give the right value. */
static void deep_nesting(void **state)
{
    (void)state;
    size_t N = 200000, cap = 2 * N + 256;
    char *text = malloc(cap), *expr = malloc(2 * N + 8);
    assert_non_null(text);
    assert_non_null(expr);
    const size_t depths[] = {257, N};
    for (int k = 0; k < 2; k++) {
        size_t d = depths[k];
        memset(expr, '(', d);
        expr[d] = '1';
        memset(expr + d + 1, ')', d);
        expr[2 * d + 1] = 0;
        snprintf(text, cap,
                 "bondgraph: deep\nelements:\n  J: {type: \"0\"}\n  U: {type: Se, e: \"%s\"}\n"
                 "  R1: {type: R, r: 1}\nbonds:\n  - [U, J]\n  - [J, R1]\n",
                 expr);
        const char *want[] = {"deep_nesting.yaml:4: U: e:", "nested too deeply"};
        expect_error("deep_nesting", text, want, 2);
    }
    size_t d = 250; /* 251 levels with the top one: accepted */
    memset(expr, '(', d);
    memcpy(expr + d, "-2.5", 4);
    memset(expr + d + 4, ')', d);
    expr[2 * d + 4] = 0;
    snprintf(text, cap,
             "bondgraph: deep\nelements:\n  J: {type: \"0\"}\n  U: {type: Se, e: \"%s\"}\n"
             "  R1: {type: R, r: 2}\nbonds:\n  - [U, J]\n  - [J, R1]\noutputs: [f(R1)]\n",
             expr);
    char err[512] = "";
    bg_model *m = bg_model_load(write_tmp("deep_ok", text), err, sizeof err);
    if (!m) fprintf(stderr, "%s\n", err);
    assert_non_null(m);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 1, 0.5, 1e-8, 1e-10), 0);
    assert_true(fabs(bgt_at(&r, 0, 0) + 1.25) < 1e-15); /* f = e / R = -2.5 / 2, no unknowns */
    bgt_free(&r);
    bg_model_destroy(m);
    free(text);
    free(expr);
}

/* A bond pointing out of an R, C or I ([M, J]) keeps its meaning (the law on the bond's e and
 * f as written) but is counted (summary.outward) and warned about with file:line: element and
 * the bond; the usual direction gives no warning. */
static void outward_bond_warned(void **state)
{
    (void)state;
    const char *text = "bondgraph: msd_rev\n"                           /* 1 */
                       "parameters: {m: 2.0, k: 8.0, b: 0.5, F: 1.0}\n" /* 2 */
                       "elements:\n"                                    /* 3 */
                       "  F0: {type: Se, e: F}\n"                       /* 4 */
                       "  J:  {type: \"1\"}\n"                          /* 5 */
                       "  M:  {type: I, i: m, p0: 0}\n"                 /* 6 */
                       "  K:  {type: C, c: \"1/k\", q0: 0}\n"           /* 7 */
                       "  B:  {type: R, r: b}\n"                        /* 8 */
                       "bonds:\n"                                       /* 9 */
                       "  - [F0, J]\n"                                  /* 10 */
                       "  - [M, J]\n";                                  /* 11 */
    char full[1024], err[512] = "";
    for (int rev = 1; rev >= 0; rev--) {
        snprintf(full, sizeof full, "%s  - [J, K]\n  - [%s]\n", text, rev ? "B, J" : "J, B");
        bg_model *m = bg_model_load(write_tmp("msd_rev", full), err, sizeof err);
        assert_non_null(m);
        assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
        bg_summary s;
        assert_int_equal(bg_model_summary(m, &s), 0);
        assert_int_equal(s.outward, 1 + rev);
        char *buf = NULL;
        size_t len = 0;
        FILE *f = open_memstream(&buf, &len);
        assert_non_null(f);
        assert_int_equal(bg_model_write_warnings(m, f), 1 + rev);
        fclose(f);
        printf("%s", buf);
        assert_non_null(strstr(buf, "msd_rev.yaml:11: M: warning: bond b2 [M, J] points out of "
                                    "the I element"));
        if (rev)
            assert_non_null(strstr(buf, "msd_rev.yaml:13: B: warning: bond b4 [B, J]"));
        else
            assert_null(strstr(buf, "B: warning"));
        free(buf);
        bg_model_destroy(m);
    }
    bg_model *m = bgt_load("rlc");
    assert_non_null(m);
    assert_int_equal(bg_model_write_warnings(m, stderr), 0);
    bg_model_destroy(m);
}

/* A parameter named t or pi would be shadowed by the time and the constant: refused, in the
 * file (file:line: parameters:) and through the C API. */
static void reserved_parameter_names(void **state)
{
    (void)state;
    const char *want_t[] = {"reserved_t.yaml:2: parameters:", "'t' is reserved"};
    expect_error("reserved_t",
                 "bondgraph: bad\nparameters: {t: 3, R: 1}\nelements:\n  U: {type: Se, e: t}\n"
                 "  R1: {type: R, r: R}\nbonds:\n  - [U, R1]\n",
                 want_t, 2);
    const char *want_pi[] = {"reserved_pi.yaml:3: parameters:", "'pi' is reserved"};
    expect_error("reserved_pi",
                 "bondgraph: bad\nparameters:\n  pi: 3\nelements:\n  U: {type: Se, e: pi}\n"
                 "  R1: {type: R, r: 1}\nbonds:\n  - [U, R1]\n",
                 want_pi, 2);
    bg_model *m = bg_model_create("api");
    assert_non_null(m);
    assert_int_equal(bg_model_set_parameter(m, "t", 1), BG_ERR_INPUT);
    assert_int_equal(bg_model_set_parameter(m, "pi", 1), BG_ERR_INPUT);
    assert_int_equal(bg_model_set_parameter(m, "tau", 1), 0);
    bg_model_destroy(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bond_to_nothing),
        cmocka_unit_test(tf_with_three_bonds),
        cmocka_unit_test(bad_expression),
        cmocka_unit_test(unknown_parameter_in_expression),
        cmocka_unit_test(unknown_type_and_field),
        cmocka_unit_test(issue_example_with_unconnected_elements),
        cmocka_unit_test(yaml_syntax_and_causal_conflict),
        cmocka_unit_test(unknown_callback_and_zero_parameter),
        cmocka_unit_test(dual_numbers_give_exact_derivatives),
        cmocka_unit_test(comparisons_step_and_if),
        cmocka_unit_test(switched_source_at_a_stop),
        cmocka_unit_test(include_twice_with_prefixes),
        cmocka_unit_test(event_errors),
        cmocka_unit_test(repeated_keys_and_booleans),
        cmocka_unit_test(deep_nesting),
        cmocka_unit_test(outward_bond_warned),
        cmocka_unit_test(reserved_parameter_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
