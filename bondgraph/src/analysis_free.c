/* Freeing an analysis's results (kept apart from the stages that make them, so that model.c,
 * which frees a model, and the stages depend on this file and not on each other). */
#include "bondgraph/src/bg_internal.h"

#include <stdlib.h>

void bg_clear_analysis(bg_model *m)
{
    free(m->varname);
    free(m->var_eq);
    free(m->eqs);
    free(m->srcs);
    free(m->signs);
    free(m->coefs);
    free(m->var_bond);
    for (int k = 0; k < m->nowned; k++)
        bg_expr_free(m->owned[k]);
    free(m->owned);
    m->coefs = NULL;
    m->var_bond = NULL;
    m->owned = NULL;
    m->nowned = 0;
    free(m->state_var);
    free(m->rate_var);
    free(m->state_elem);
    free(m->break_var);
    free(m->break_tmp);
    free(m->break_diff);
    for (int k = 0; k < m->nzcps; k++)
        free(m->zcps[k].bonds);
    free(m->zcps);
    free(m->vals);
    if (m->colnames) {
        for (int k = 0; k < m->ncolnames; k++)
            free(m->colnames[k]);
        free(m->colnames);
    }
    m->varname = NULL;
    m->var_eq = NULL;
    m->eqs = NULL;
    m->srcs = NULL;
    m->signs = NULL;
    m->state_var = m->rate_var = m->state_elem = NULL;
    m->break_var = m->break_tmp = m->break_diff = NULL;
    m->zcps = NULL;
    m->vals = NULL;
    m->colnames = NULL;
    m->ncolnames = 0;
    m->neqs = m->nsrcs = m->capsrcs = m->nstates = m->nbreaks = m->nzcps = m->nvars = 0;
    m->analyzed = 0;
}

