/* Helpers shared by the bond-graph tests: load a model from bondgraph/models, run it and keep
 * every output sample in memory. */
#ifndef SCANSIM_TESTS_BG_UTIL_H
#define SCANSIM_TESTS_BG_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bondgraph/bg.h"

typedef struct bgt_run {
    int ncols;              /* output columns (outputs, E_stored, P_dissipated) */
    size_t n, cap;          /* samples */
    double *t;              /* n times */
    double *y;              /* n x ncols */
    bg_model *m;
    long steps;
} bgt_run;

/* Load bondgraph/models/<name>.yaml and analyze it; NULL (and a printed message) on failure. */
static inline bg_model *bgt_load(const char *name)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s.yaml", SCANSIM_SOURCE_DIR, name);
    bg_model *m = bg_model_load(path, err, sizeof err);
    if (!m) {
        fprintf(stderr, "%s\n", err);
        return NULL;
    }
    if (bg_model_analyze(m, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        bg_model_destroy(m);
        return NULL;
    }
    return m;
}

/* Write bondgraph/models/<name>.yaml with the first occurrence of from replaced by to (a variant
 * with other parameters) into the build tree; its path in out. Returns 0 or < 0. */
static inline int bgt_write_variant(const char *name, const char *from, const char *to, char *out,
                                    size_t outlen)
{
    char path[1024], text[16384];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s.yaml", SCANSIM_SOURCE_DIR, name);
    FILE *f = fopen(path, "r");
    if (!f) return BG_ERR_IO;
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = 0;
    char *at = strstr(text, from);
    if (!at) return BG_ERR_ARGUMENT;
    snprintf(out, outlen, "%s/tests/%s_variant.yaml", SCANSIM_BINARY_DIR, name);
    f = fopen(out, "w");
    if (!f) return BG_ERR_IO;
    fwrite(text, 1, (size_t)(at - text), f);
    fputs(to, f);
    fputs(at + strlen(from), f);
    fclose(f);
    return 0;
}

/* The variant above loaded and analysed; NULL (and a printed message) on failure. */
static inline bg_model *bgt_load_variant(const char *name, const char *from, const char *to)
{
    char out[1024], err[512] = "";
    if (bgt_write_variant(name, from, to, out, sizeof out)) return NULL;
    bg_model *m = bg_model_load(out, err, sizeof err);
    if (m && bg_model_analyze(m, err, sizeof err)) {
        bg_model_destroy(m);
        m = NULL;
    }
    if (!m) fprintf(stderr, "%s\n", err);
    return m;
}

/* The message of loading and analysing the variant into err: returns the failing status (0 if
 * the variant loads and analyses). */
static inline int bgt_variant_error(const char *name, const char *from, const char *to, char *err,
                                    size_t errlen)
{
    char out[1024];
    int rc = bgt_write_variant(name, from, to, out, sizeof out);
    if (rc) return rc;
    bg_model *m = bg_model_load(out, err, errlen);
    rc = m ? bg_model_analyze(m, err, errlen) : BG_ERR_INPUT;
    bg_model_destroy(m);
    return rc;
}

static inline int bgt_observe(void *user, double t, const double *out, int n)
{
    bgt_run *r = user;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 1024;
        r->t = realloc(r->t, sizeof(double) * r->cap);
        r->y = realloc(r->y, sizeof(double) * r->cap * (size_t)n);
        if (!r->t || !r->y) return -1;
    }
    r->t[r->n] = t;
    memcpy(r->y + r->n * (size_t)n, out, sizeof(double) * (size_t)n);
    r->n++;
    return 0;
}

/* Run model m to t_end with output step dt and tolerances; returns the bg_simulate status. */
static inline int bgt_simulate(bg_model *m, bgt_run *r, double t_end, double dt, double rtol,
                               double atol)
{
    memset(r, 0, sizeof *r);
    r->m = m;
    r->ncols = bg_model_output_count(m);
    bg_sim_options o = {t_end, dt, rtol, atol, 0, BG_JAC_COLORED};
    char err[512];
    int rc = bg_simulate(m, &o, bgt_observe, r, &r->steps, err, sizeof err);
    if (rc) fprintf(stderr, "bg_simulate: %s\n", err);
    return rc;
}

/* Sample i of column k. */
static inline double bgt_at(const bgt_run *r, size_t i, int k)
{
    return r->y[i * (size_t)r->ncols + k];
}

static inline void bgt_free(bgt_run *r)
{
    free(r->t);
    free(r->y);
}

#endif
