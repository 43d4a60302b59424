/* An RLC ladder built through the C API, shared by the tests and bench/bg_bench.c. */
#ifndef SCANSIM_TESTS_BG_LADDER_H
#define SCANSIM_TESTS_BG_LADDER_H

#include <stdio.h>

#include "bondgraph/bg.h"

/* An RLC ladder of n sections built through the C API (series R and L, shunt C), for the cost
 * per bond on a larger graph: 4 n + 1 bonds, 2 n states. */
static inline bg_model *bgt_ladder(int n)
{
    char err[256], a[32], b[32];
    bg_model *m = bg_model_create("rlc_ladder");
    bg_model_add_element(m, "U", BG_SE, err, sizeof err);
    bg_model_set_field(m, "U", "e", "sin(100*t)", err, sizeof err);
    for (int i = 0; i < n; i++) {
        const char *kinds[5] = {"S", "R", "L", "N", "C"};
        const bg_type types[5] = {BG_ONE, BG_R, BG_I, BG_ZERO, BG_C};
        const char *fields[5] = {NULL, "r", "i", NULL, "c"},
                   *values[5] = {NULL, "0.1", "1e-3", NULL, "1e-3"};
        for (int k = 0; k < 5; k++) {
            snprintf(a, sizeof a, "%s%d", kinds[k], i);
            bg_model_add_element(m, a, types[k], err, sizeof err);
            if (fields[k]) bg_model_set_field(m, a, fields[k], values[k], err, sizeof err);
        }
        snprintf(a, sizeof a, "S%d", i);
        if (i == 0)
            bg_model_add_bond(m, "U", a, NULL, err, sizeof err);
        else {
            snprintf(b, sizeof b, "N%d", i - 1);
            bg_model_add_bond(m, b, a, NULL, err, sizeof err);
        }
        snprintf(b, sizeof b, "R%d", i);
        bg_model_add_bond(m, a, b, NULL, err, sizeof err);
        snprintf(b, sizeof b, "L%d", i);
        bg_model_add_bond(m, a, b, NULL, err, sizeof err);
        snprintf(b, sizeof b, "N%d", i);
        bg_model_add_bond(m, a, b, NULL, err, sizeof err);
        snprintf(a, sizeof a, "C%d", i);
        bg_model_add_bond(m, b, a, NULL, err, sizeof err);
    }
    if (bg_model_analyze(m, err, sizeof err)) {
        fprintf(stderr, "ladder: %s\n", err);
        bg_model_destroy(m);
        return NULL;
    }
    return m;
}

#endif
