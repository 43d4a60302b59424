/* Fuzz harness: the bond-graph engine's loading and analysis (bondgraph/bg.h): the YAML format,
 * the expression parser, causality assignment, zero-order causal paths, equation sorting and
 * break variables, and the reports. bg_model_load reads a file, so the input is written to a
 * scratch file of this process first.
 * Properties: a refused model comes with a message; an analysed model's reports are written
 * without failing, its summary's sizes are consistent, and its residual can be evaluated at
 * y = y' = 0 (any value, NaN included, but no crash). Simulation is not fuzzed: a valid model
 * may legitimately take unbounded time. */
#include "fuzz_util.h"

#include "bondgraph/bg.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[512], err[1024];
    fuzz_scratch(path, sizeof path, "bg.yaml");
    if (fuzz_write_file(path, data, size)) return 0;
    bg_model *m = bg_model_load(path, err, sizeof err);
    unlink(path);
    if (!m) {
        FUZZ_CHECK(err[0], "load refused without a message");
        return 0;
    }
    if (bg_model_analyze(m, err, sizeof err) == 0) {
        FILE *null = fopen("/dev/null", "w");
        if (null) {
            FUZZ_CHECK(bg_model_write_analysis(m, null, 0) == 0, "write_analysis failed");
            FUZZ_CHECK(bg_model_write_analysis(m, null, 1) == 0, "write_analysis (json) failed");
            FUZZ_CHECK(bg_model_write_equations(m, null) == 0, "write_equations failed");
            FUZZ_CHECK(bg_model_write_dot(m, null) == 0, "write_dot failed");
            FUZZ_CHECK(bg_model_write_warnings(m, null) >= 0, "write_warnings failed");
            fclose(null);
        }
        bg_summary s;
        FUZZ_CHECK(bg_model_summary(m, &s) == 0, "no summary after a successful analysis");
        FUZZ_CHECK(s.differential >= 0 && s.algebraic >= 0 && s.zcps >= 0, "negative sizes");
        for (int k = 0; k < s.zcps; k++) {
            const char *a, *b;
            bg_zcp_class cls;
            int nb;
            FUZZ_CHECK(bg_model_zcp(m, k, &cls, &a, &b, &nb) == 0 && a && b, "zcp %d missing", k);
        }
        int n = s.differential + s.algebraic;
        if (n > 0 && n < 100000) {
            double *v = calloc(3 * (size_t)n, sizeof *v);
            if (v) bg_model_residual(m, 0.0, v, v + n, v + 2 * n);
            free(v);
        }
        for (int k = 0; k < bg_model_output_count(m); k++)
            FUZZ_CHECK(bg_model_output_name(m, k), "output %d has no name", k);
    } else {
        FUZZ_CHECK(err[0], "analysis refused without a message");
    }
    bg_model_destroy(m);
    return 0;
}
