/* Evaluation of the sorted causal equations over dual numbers, seeded with IDA's y and y':
 * states and break variables carry (y, y'), t carries (t, 1). A storage element in
 * derivative causality takes the time derivative part of its constitutive relation, so its
 * effort (or flow) is exact. No allocation here. */
#include "bondgraph/src/bg_internal.h"

#include <math.h>

static bg_dual cb_eval(void *ctx, int index, double t)
{
    bg_model *m = ctx;
    bg_dual out = {NAN, NAN};
    if (index < 0 || index >= m->ncbs) return out;
    int rc = m->cbs[index].fn(m->cbs[index].user, t, &out);
    if (rc && !m->cb_failed) m->cb_failed = rc;
    return out;
}

int bg_eval(bg_model *m, double t, const double *y, const double *yp)
{
    return bg_eval_needed(m, t, y, yp, NULL);
}

int bg_eval_needed(bg_model *m, double t, const double *y, const double *yp, const char *need_eq)
{
    bg_dual *v = m->vals;
    m->cb_failed = 0;
    m->t_now = t;
    m->y_now = y;
    m->yp_now = yp;
    for (int i = 0; i < m->nstates; i++)
        v[m->state_var[i]] = (bg_dual){y[i], yp[i]};
    for (int k = 0; k < m->nbreaks; k++)
        v[m->break_var[k]] = (bg_dual){y[m->nstates + k], yp[m->nstates + k]};
    for (int k = 0; k < m->ndiscs; k++)
        v[m->discs[k].slot] = (bg_dual){m->discs[k].value, 0};
    for (int i = 0; i < m->neqs; i++) {
        if (need_eq && !need_eq[i]) continue;
        const bg_eq *q = &m->eqs[i];
        const int *s = m->srcs + q->src0;
        bg_dual r;
        switch (q->kind) {
        case EQ_EXPR:
            r = bg_expr_eval(q->par, t, v, cb_eval, m);
            break;
        case EQ_MUL: {
            bg_dual a = bg_expr_eval(q->par, t, v, cb_eval, m), b = v[s[0]];
            r = (bg_dual){a.v * b.v, a.d * b.v + a.v * b.d};
            break;
        }
        case EQ_DIV: {
            bg_dual a = bg_expr_eval(q->par, t, v, cb_eval, m), b = v[s[0]];
            double x = b.v / a.v;
            r = (bg_dual){x, (b.d - x * a.d) / a.v};
            break;
        }
        case EQ_COPY:
            r = v[s[0]];
            break;
        case EQ_SUM: {
            const double *g = m->signs + q->src0;
            r = (bg_dual){0, 0};
            for (int k = 0; k < q->nsrc; k++) {
                r.v += g[k] * v[s[k]].v;
                r.d += g[k] * v[s[k]].d;
            }
            break;
        }
        case EQ_DERIV:
            r = (bg_dual){v[s[0]].d, NAN};
            break;
        case EQ_LIN: {
            bg_expr *const *c = m->coefs + q->src0;
            r = (bg_dual){0, 0};
            for (int k = 0; k < q->nsrc; k++) {
                bg_dual a = bg_expr_eval(c[k], t, v, cb_eval, m), b = v[s[k]];
                r.v += a.v * b.v;
                r.d += a.d * b.v + a.v * b.d;
            }
            break;
        }
        default:
            r = (bg_dual){NAN, NAN};
            break;
        }
        v[q->target] = r;
    }
    return m->cb_failed;
}

double bg_eval_expr(bg_model *m, const bg_expr *x, double t)
{
    return x ? bg_expr_eval(x, t, m->vals, cb_eval, m).v : NAN;
}

void bg_residual_from_vals(const bg_model *m, const double *yp, const double *y, double *res)
{
    const bg_dual *v = m->vals;
    for (int i = 0; i < m->nstates; i++)
        res[i] = yp[i] - v[m->rate_var[i]].v;
    for (int k = 0; k < m->nbreaks; k++)
        res[m->nstates + k] = y[m->nstates + k] - v[m->break_tmp[k]].v;
}

/* Energy stored in a linear storage element (or field, over its ports in order): q . e / 2
 * for C, p . f / 2 for I. */
static double stored(const bg_model *m, const bg_elem *el)
{
    double E = 0;
    int c = 0;
    for (int k = 0; k < el->nbonds; k++) {
        const bg_bond *b = &m->bonds[el->bonds[k]];
        int co = el->type == BG_C ? b->e_var : b->f_var;
        for (int j = 0; j < b->dim; j++, c++)
            E += 0.5 * m->vals[el->energy_var + c].v * m->vals[co + j].v;
    }
    return E;
}

void bg_outputs_from_vals(bg_model *m, double t, double *out)
{
    const bg_dual *v = m->vals;
    for (int o = 0; o < m->noutputs; o++)
        out[o] = bg_expr_eval(m->outputs[o].x, t, v, cb_eval, m).v;
    double E = 0, P = 0, worst = 0;
    for (int e = 0; e < m->nelems; e++) {
        const bg_elem *el = &m->elems[e];
        if (el->unused) continue;
        if (el->type == BG_C || el->type == BG_I) E += stored(m, el);
        if (el->type == BG_R) {
            const bg_bond *b = &m->bonds[el->bonds[0]];
            for (int c = 0; c < b->dim; c++)
                P += v[b->e_var + c].v * v[b->f_var + c].v * bg_bond_sign(m, el->bonds[0], e);
        }
        if (el->type == BG_ZERO || el->type == BG_ONE || el->type == BG_TF || el->type == BG_GY ||
            el->type == BG_MTF || el->type == BG_MGY || el->type == BG_SPLIT) {
            double sum = 0, big = 0;
            for (int k = 0; k < el->nbonds; k++) {
                const bg_bond *b = &m->bonds[el->bonds[k]];
                double p = 0, pa = 0;
                for (int c = 0; c < b->dim; c++) {
                    p += v[b->e_var + c].v * v[b->f_var + c].v;
                    pa += fabs(v[b->e_var + c].v * v[b->f_var + c].v);
                }
                sum += bg_bond_sign(m, el->bonds[k], e) * p;
                if (pa > big) big = pa;
            }
            if (big > 0 && fabs(sum) / big > worst) worst = fabs(sum) / big;
        }
    }
    out[m->noutputs] = E;
    out[m->noutputs + 1] = P;
    m->last_imbalance = worst;
}

double bg_model_last_power_imbalance(const bg_model *m)
{
    return m ? m->last_imbalance : NAN;
}
