/* bg_model_analyze and the queries on its results. */
#include "bondgraph/src/bg_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *dupstr(const char *s)
{
    char *d = malloc(strlen(s) + 1);
    if (d) strcpy(d, s);
    return d;
}

int bg_model_analyze(bg_model *m, char *err, size_t errlen)
{
    if (!m) return BG_ERR_ARGUMENT;
    bg_clear_analysis(m);
    if (m->nbonds == 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, 0, NULL, "the bond graph has no bonds");
    for (int e = 0; e < m->nelems; e++) /* declared, never bonded: ignored and reported */
        m->elems[e].unused = m->elems[e].type < BG_INT && m->elems[e].nbonds == 0;
    int rc = bg_assign_causality(m, err, errlen);
    if (!rc) rc = bg_build_equations(m, err, errlen);
    if (!rc) rc = bg_find_zcps(m, err, errlen);
    if (!rc) {
        m->vals = calloc((size_t)m->nvars + 1, sizeof(bg_dual));
        m->colnames = calloc((size_t)m->noutputs + 2, sizeof(char *));
        if (!m->vals || !m->colnames) rc = BG_ERR_NOMEM;
        else m->ncolnames = m->noutputs + 2;
        for (int o = 0; o < m->noutputs && !rc; o++)
            if (!(m->colnames[o] = dupstr(m->outputs[o].name[0] ? m->outputs[o].name
                                                                : bg_expr_text(m->outputs[o].x))))
                rc = BG_ERR_NOMEM;
        if (!rc && (!(m->colnames[m->noutputs] = dupstr("E_stored")) ||
                    !(m->colnames[m->noutputs + 1] = dupstr("P_dissipated"))))
            rc = BG_ERR_NOMEM;
    }
    if (rc) {
        if (rc == BG_ERR_NOMEM) bg_fail(err, errlen, rc, m, 0, NULL, "out of memory");
        bg_clear_analysis(m);
        return rc;
    }
    m->analyzed = 1;
    return 0;
}

int bg_model_summary(const bg_model *m, bg_summary *s)
{
    if (!m || !s) return BG_ERR_ARGUMENT;
    memset(s, 0, sizeof *s);
    if (!m->analyzed) return BG_ERR_STATE;
    s->elements = m->nelems;
    s->bonds = m->nbonds;
    s->states = m->nstates;
    s->derivative_causality = m->nderiv;
    s->zcps = m->nzcps;
    s->zcps_truncated = m->zcp_truncated;
    s->break_variables = m->nbreaks;
    s->differential = m->nstates;
    for (int k = 0; k < m->nbreaks; k++)
        s->differential += m->break_diff[k];
    s->algebraic = m->nstates + m->nbreaks - s->differential;
    s->arbitrary = m->narbitrary;
    for (int e = 0; e < m->nelems; e++)
        s->unconnected += m->elems[e].unused;
    for (int b = 0; b < m->nbonds; b++)
        s->outward += bg_bond_outward(m, b);
    return 0;
}

int bg_model_zcp(const bg_model *m, int k, bg_zcp_class *cls, const char **end1, const char **end2,
                 int *nbonds)
{
    if (!m || !m->analyzed || k < 0 || k >= m->nzcps) return BG_ERR_ARGUMENT;
    const bg_zcp *z = &m->zcps[k];
    if (cls) *cls = z->cls;
    if (end1) *end1 = m->elems[z->end1].name;
    if (end2) *end2 = m->elems[z->end2].name;
    if (nbonds) *nbonds = z->nbonds;
    return 0;
}

int bg_model_is_derivative(const bg_model *m, const char *element)
{
    int e = bg_model_find_element(m, element);
    return (e >= 0 && m->analyzed) ? m->elems[e].derivative : 0;
}

int bg_model_output_count(const bg_model *m)
{
    return m ? m->noutputs + 2 : 0;
}

const char *bg_model_output_name(const bg_model *m, int k)
{
    if (!m || !m->colnames || k < 0 || k >= m->ncolnames) return NULL;
    return m->colnames[k];
}

const char *bg_model_output_text(const bg_model *m, int k)
{
    if (!m || k < 0 || k >= m->noutputs) return NULL;
    return bg_expr_text(m->outputs[k].x);
}

int bg_model_residual(bg_model *m, double t, const double *y, const double *yp, double *res)
{
    if (!m || !m->analyzed || (!y && m->nstates + m->nbreaks) || !res) return BG_ERR_ARGUMENT;
    int rc = bg_eval(m, t, y, yp);
    bg_residual_from_vals(m, yp, y, res);
    return rc;
}
