/* An independent power check for the bond-graph tests: every bond's effort and flow is added
 * as an output column, and the test computes, from those reported values and from the bond
 * orientations as written in the model (not from the engine's own sign tables), the power
 * balance of every junction-structure element (0, 1, TF, GY, MTF, MGY): the sum over its bonds
 * of +e.f for a bond pointing in and -e.f for one pointing out. */
#ifndef SCANSIM_TESTS_BG_POWER_CHECK_H
#define SCANSIM_TESTS_BG_POWER_CHECK_H

#include <math.h>

#include "bg_test_util.h"

#define BGT_MAXBONDS 256

typedef struct bgt_power {
    int nbonds;
    int col[BGT_MAXBONDS]; /* output column of e(b)[1]; f(b)[k] follows e(b)[k] */
    int dim[BGT_MAXBONDS];
    int from[BGT_MAXBONDS], to[BGT_MAXBONDS]; /* element indices */
    int flip_bond, flip_elem; /* a deliberately wrong sign (-1: none), to show the check fails */
} bgt_power;

static inline int bgt_elem_index(const bg_model *m, const char *name)
{
    return bg_model_find_element(m, name);
}

/* Add the outputs e(b)[k], f(b)[k] of every bond to model m (before bg_model_analyze).
 * Returns 0 or -1. */
static inline int bgt_power_setup(bg_model *m, bgt_power *p)
{
    char err[256], text[160];
    memset(p, 0, sizeof *p);
    p->flip_bond = p->flip_elem = -1;
    p->nbonds = bg_model_bond_count(m);
    if (p->nbonds > BGT_MAXBONDS) return -1;
    for (int b = 0; b < p->nbonds; b++) {
        const char *name, *from, *to;
        if (bg_model_bond(m, b, &name, &from, &to, &p->dim[b])) return -1;
        p->from[b] = bgt_elem_index(m, from);
        p->to[b] = bgt_elem_index(m, to);
        for (int k = 0; k < p->dim[b]; k++)
            for (int v = 0; v < 2; v++) {
                if (p->dim[b] == 1)
                    snprintf(text, sizeof text, "%c(%s)", v ? 'f' : 'e', name);
                else
                    snprintf(text, sizeof text, "%c(%s)[%d]", v ? 'f' : 'e', name, k + 1);
                int o = bg_model_add_output(m, text, err, sizeof err);
                if (o < 0) {
                    fprintf(stderr, "%s\n", err);
                    return -1;
                }
                if (k == 0 && v == 0) p->col[b] = o;
            }
    }
    return 0;
}

/* Power e.f carried by bond b at sample i (summed over its components). */
static inline double bgt_bond_power(const bgt_run *r, const bgt_power *p, size_t i, int b)
{
    double s = 0;
    for (int k = 0; k < p->dim[b]; k++)
        s += bgt_at(r, i, p->col[b] + 2 * k) * bgt_at(r, i, p->col[b] + 2 * k + 1);
    return s;
}

static inline int bgt_is_junction_structure(bg_type t)
{
    return t == BG_ZERO || t == BG_ONE || t == BG_TF || t == BG_GY || t == BG_MTF || t == BG_MGY ||
           t == BG_SPLIT;
}

/* Signed power sum of element e at sample i and its scale (the largest |e.f| of one bond):
 * component comp of every bond (0- and 1-junctions balance each component of a multibond on
 * its own, since they share that component's effort or flow), or all components together
 * (comp < 0: TF, GY and their modulated forms mix the components). */
static inline void bgt_element_power(const bgt_run *r, const bgt_power *p, size_t i, int e,
                                     int comp, double *sum, double *scale)
{
    *sum = *scale = 0;
    for (int b = 0; b < p->nbonds; b++) {
        if (p->from[b] != e && p->to[b] != e) continue;
        double sign = p->to[b] == e ? 1.0 : -1.0;
        if (b == p->flip_bond && e == p->flip_elem) sign = -sign;
        double pw = comp < 0 ? bgt_bond_power(r, p, i, b)
                             : bgt_at(r, i, p->col[b] + 2 * comp) *
                                   bgt_at(r, i, p->col[b] + 2 * comp + 1);
        *sum += sign * pw;
        *scale = fmax(*scale, fabs(pw));
    }
}

/* Largest |sum of signed e.f| over the junction-structure elements and samples, relative to
 * the largest |e.f| at that element; elements (or components) carrying less than floor W are
 * skipped, since the relative figure means nothing at zero power (the ports of the rigid
 * body's skew MGY carry exactly zero power). *checked (may be NULL) counts the element-samples
 * that were compared. */
static inline double bgt_worst_junction_imbalance(const bg_model *m, const bgt_run *r,
                                                  const bgt_power *p, double floor,
                                                  long *checked)
{
    double worst = 0;
    long n = 0;
    for (int e = 0; e < bg_model_element_count(m); e++) {
        bg_type t;
        bg_model_element(m, e, NULL, &t);
        if (!bgt_is_junction_structure(t)) continue;
        int dim = 1;
        for (int b = 0; b < p->nbonds; b++)
            if (p->from[b] == e || p->to[b] == e) dim = p->dim[b];
        int per_component = t == BG_ZERO || t == BG_ONE;
        for (size_t i = 0; i < r->n; i++)
            for (int c = per_component ? 0 : -1; c < (per_component ? dim : 0); c++) {
                double sum, scale;
                bgt_element_power(r, p, i, e, c, &sum, &scale);
                if (scale <= floor) continue;
                worst = fmax(worst, fabs(sum) / scale);
                n++;
            }
    }
    if (checked) *checked = n;
    return worst;
}

/* Load bondgraph/models/<name>.yaml with every bond's e and f added as outputs (after the
 * model's own), and analyze it; NULL (message printed) on failure. */
static inline bg_model *bgt_load_with_power(const char *name, bgt_power *p)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/bondgraph/models/%s.yaml", SCANSIM_SOURCE_DIR, name);
    bg_model *m = bg_model_load(path, err, sizeof err);
    if (m && bgt_power_setup(m, p)) {
        bg_model_destroy(m);
        return NULL;
    }
    if (m && bg_model_analyze(m, err, sizeof err)) {
        bg_model_destroy(m);
        m = NULL;
    }
    if (!m) fprintf(stderr, "%s\n", err);
    return m;
}

#endif
