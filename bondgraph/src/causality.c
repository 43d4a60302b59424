/* Causality assignment: the Sequential Causality Assignment Procedure (SCAP, Karnopp and
 * Rosenberg): fixed causalities (sources, user-fixed), then storage elements in preferred
 * integral causality, then resistors, then any bond still free, propagating the junction
 * constraints after each choice. A choice that leads to a conflict is undone and the other
 * causality is taken; storage elements forced away from integral causality end up in
 * derivative causality and are reported, never silently changed. */
#include "bondgraph/src/bg_internal.h"

#include <stdlib.h>
#include <string.h>

static int end_of(const bg_model *m, int b, int e)
{
    return m->bonds[b].from == e ? BG_END_FROM : BG_END_TO;
}

/* Set bond b so that element e computes its effort (sets = 1) or its flow (sets = 0). */
static void assign(bg_model *m, int b, int e, int sets)
{
    int end = end_of(m, b, e);
    m->bonds[b].eset = sets ? end : 1 - end;
}

/* Count, over e's bonds, S (e computes effort), R (e receives effort), U (unknown). */
static void counts(const bg_model *m, int e, int *S, int *R, int *U)
{
    *S = *R = *U = 0;
    const bg_elem *el = &m->elems[e];
    for (int k = 0; k < el->nbonds; k++) {
        int b = el->bonds[k];
        if (m->bonds[b].eset == BG_END_NONE)
            (*U)++;
        else if (bg_elem_sets_effort(m, e, b))
            (*S)++;
        else
            (*R)++;
    }
}

/* Assign every unknown bond of e with sets. */
static void assign_unknown(bg_model *m, int e, int sets, int *changed)
{
    const bg_elem *el = &m->elems[e];
    for (int k = 0; k < el->nbonds; k++) {
        int b = el->bonds[k];
        if (m->bonds[b].eset == BG_END_NONE) {
            assign(m, b, e, sets);
            *changed = 1;
        }
    }
}

/* Required effort-setting of a one-port with a fixed or forced causality: 1 sets effort,
 * 0 receives it, -1 free. */
static int oneport_rule(const bg_elem *el)
{
    switch (el->type) {
    case BG_SE:
    case BG_MSE:
        return 1;
    case BG_SF:
    case BG_MSF:
        return 0;
    case BG_C:
        return el->fixed == BG_CAUS_INTEGRAL ? 1 : el->fixed == BG_CAUS_DERIVATIVE ? 0 : -1;
    case BG_I:
        return el->fixed == BG_CAUS_INTEGRAL ? 0 : el->fixed == BG_CAUS_DERIVATIVE ? 1 : -1;
    case BG_R:
        return el->fixed == BG_CAUS_RESISTANCE ? 1 : el->fixed == BG_CAUS_CONDUCTANCE ? 0 : -1;
    default:
        return -1;
    }
}

/* A split: the split sets the effort of its multibond (bonds[0]) exactly when it receives the
 * efforts of all its part bonds. Returns -1 on conflict. */
static int propagate_split(bg_model *m, int e, int *changed)
{
    const bg_elem *el = &m->elems[e];
    int big = el->bonds[0], parts_set = -1; /* 1: the split sets the parts' efforts */
    if (m->bonds[big].eset != BG_END_NONE) parts_set = !bg_elem_sets_effort(m, e, big);
    for (int k = 1; k < el->nbonds; k++) {
        int b = el->bonds[k];
        if (m->bonds[b].eset == BG_END_NONE) continue;
        int s = bg_elem_sets_effort(m, e, b);
        if (parts_set >= 0 && s != parts_set) return -1;
        parts_set = s;
    }
    if (parts_set < 0) return 0;
    for (int k = 0; k < el->nbonds; k++) {
        int b = el->bonds[k];
        if (m->bonds[b].eset != BG_END_NONE) continue;
        assign(m, b, e, k == 0 ? !parts_set : parts_set);
        *changed = 1;
    }
    return 0;
}

/* Apply e's constraint once. Returns -1 on conflict. */
static int propagate_elem(bg_model *m, int e, int *changed)
{
    const bg_elem *el = &m->elems[e];
    if (el->unused) return 0;
    int S, R, U;
    counts(m, e, &S, &R, &U);
    switch (el->type) {
    case BG_SE:
    case BG_MSE:
    case BG_SF:
    case BG_MSF:
    case BG_C:
    case BG_I:
    case BG_R: {
        int rule = oneport_rule(el);
        if (rule < 0) return 0;
        if ((rule == 1 && R) || (rule == 0 && S)) return -1;
        if (U) assign_unknown(m, e, rule, changed);
        return 0;
    }
    case BG_ZERO:  /* exactly one bond brings the effort in */
    case BG_ONE: { /* exactly one bond brings the flow in: the junction computes its effort */
        int one = el->type == BG_ZERO ? R : S, rest = el->type == BG_ZERO ? S : R;
        int one_sets = el->type == BG_ZERO ? 0 : 1;
        (void)rest;
        if (one > 1) return -1;
        if (one == 1) {
            if (U) assign_unknown(m, e, !one_sets, changed);
            return 0;
        }
        if (U == 0) return -1;
        if (U == 1) assign_unknown(m, e, one_sets, changed);
        return 0;
    }
    case BG_TF:
    case BG_MTF: /* effort passes through: one port in, one out */
        if (S > 1 || R > 1) return -1;
        if (U == 1 && S == 1) assign_unknown(m, e, 0, changed);
        if (U == 1 && R == 1) assign_unknown(m, e, 1, changed);
        return 0;
    case BG_GY:
    case BG_MGY: /* both ports the same */
        if (S && R) return -1;
        if (U == 1 && S) assign_unknown(m, e, 1, changed);
        if (U == 1 && R) assign_unknown(m, e, 0, changed);
        return 0;
    case BG_SPLIT: /* efforts pass through: the multibond (bonds[0]) one way, its parts the
                    * other; each part bond is scalar-like, so the components' causalities are
                    * those of the elements the parts lead to */
        return propagate_split(m, e, changed);
    default:
        return 0;
    }
}

/* Propagate to a fixed point. Returns the conflicting element or -1. */
static int propagate(bg_model *m)
{
    int changed = 1;
    while (changed) {
        changed = 0;
        for (int e = 0; e < m->nelems; e++)
            if (propagate_elem(m, e, &changed) < 0) return e;
    }
    return -1;
}

/* Try bond b with e setting effort = sets; on conflict restore. Returns 0 or -1. */
static int try_assign(bg_model *m, int *saved, int b, int e, int sets)
{
    for (int k = 0; k < m->nbonds; k++)
        saved[k] = m->bonds[k].eset;
    assign(m, b, e, sets);
    if (propagate(m) >= 0) {
        for (int k = 0; k < m->nbonds; k++)
            m->bonds[k].eset = saved[k];
        return -1;
    }
    return 0;
}

/* A split's multibond is its one bond pointing in (or its one bond pointing out), with the
 * dimension of all the others together; it is moved to bonds[0], the parts keep their file
 * order (components in that order). */
static int check_split(bg_model *m, int e, char *err, size_t errlen)
{
    bg_elem *el = &m->elems[e];
    int nin = 0, in = -1, out = -1;
    for (int k = 0; k < el->nbonds; k++) {
        if (m->bonds[el->bonds[k]].to == e) {
            nin++;
            in = k;
        } else {
            out = k;
        }
    }
    int nb = el->nbonds, big = nin == 1 ? in : nin == nb - 1 ? out : -1;
    if (nb == 2) /* one in, one out: the larger is the multibond */
        big = m->bonds[el->bonds[0]].dim >= m->bonds[el->bonds[1]].dim ? 0 : 1;
    if (nb < 2 || big < 0 || (nb == 2 && nin != 1))
        return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                       "a split has one multibond pointing in and its parts pointing out (or "
                       "the reverse), at least 2 bonds");
    int multibond = el->bonds[big];
    memmove(el->bonds + 1, el->bonds, sizeof(int) * (size_t)big);
    el->bonds[0] = multibond;
    int sum = 0;
    for (int k = 1; k < nb; k++)
        sum += m->bonds[el->bonds[k]].dim;
    el->dim = m->bonds[el->bonds[0]].dim;
    if (sum != el->dim)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                       "the parts of a split have %d components, its multibond %s has %d", sum,
                       m->bonds[el->bonds[0]].name, el->dim);
    return 0;
}

static int check_structure(bg_model *m, char *err, size_t errlen)
{
    for (int e = 0; e < m->nelems; e++) {
        bg_elem *el = &m->elems[e];
        int need = -1;
        if (el->unused) continue;
        switch (el->type) {
        case BG_SE:
        case BG_SF:
        case BG_MSE:
        case BG_MSF:
        case BG_R:
            need = 1;
            break;
        case BG_C:
        case BG_I:
            need = el->nbonds > 1 ? el->nbonds : 1;
            break; /* a field: n ports */
        case BG_TF:
        case BG_GY:
        case BG_MTF:
        case BG_MGY:
            need = 2;
            break;
        case BG_INT:
        case BG_FUN:
            need = 0;
            break;
        case BG_SPLIT:
            if (check_split(m, e, err, errlen)) return BG_ERR_INPUT;
            continue;
        default:
            break;
        }
        if (need >= 0 && el->nbonds != need)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "a %s element has exactly %d bond%s, this one has %d",
                           bg_type_name(el->type), need, need == 1 ? "" : "s", el->nbonds);
        if (need < 0 && el->nbonds < 2)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "a junction needs at least 2 bonds, this one has %d", el->nbonds);
        if (need == 2 && el->type != BG_C && el->type != BG_I) {
            int in = 0;
            for (int k = 0; k < 2; k++)
                in += m->bonds[el->bonds[k]].to == e;
            if (in != 1)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                               "a %s needs one bond pointing in (port 1) and one out (port 2)",
                               bg_type_name(el->type));
            /* keep bonds[0] = port 1 (in), bonds[1] = port 2 (out) */
            if (m->bonds[el->bonds[0]].to != e) {
                int t = el->bonds[0];
                el->bonds[0] = el->bonds[1];
                el->bonds[1] = t;
            }
        }
        if (need > 0 && !el->par && !el->mat)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "a %s element needs its parameter", bg_type_name(el->type));
        /* dimensions of multibonds and the shapes of matrices */
        el->dim = el->nbonds ? m->bonds[el->bonds[0]].dim : 1;
        if ((el->type == BG_C || el->type == BG_I) && el->nbonds > 1) { /* ports in bond order */
            el->dim = 0;
            for (int k = 0; k < el->nbonds; k++)
                el->dim += m->bonds[el->bonds[k]].dim;
            if (!el->mat)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                               "a field with %d ports needs its %d x %d matrix", el->nbonds,
                               el->dim, el->dim);
            if (el->dim > BG_MAXDIM)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                               "a field has at most %d components", BG_MAXDIM);
        }
        if (need < 0)
            for (int k = 1; k < el->nbonds; k++)
                if (m->bonds[el->bonds[k]].dim != el->dim)
                    return bg_fail(
                        err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                        "the bonds of a junction have one dimension (%s has %d, %s has %d)",
                        m->bonds[el->bonds[0]].name, el->dim, m->bonds[el->bonds[k]].name,
                        m->bonds[el->bonds[k]].dim);
        int rows = el->dim, cols = el->dim;
        if (need == 2 && el->type != BG_C && el->type != BG_I) {
            rows = m->bonds[el->bonds[1]].dim; /* ports ordered just above: in, then out */
            cols = m->bonds[el->bonds[0]].dim;
        }
        if (el->type == BG_SE || el->type == BG_SF || el->type == BG_MSE || el->type == BG_MSF)
            cols = 1;
        if (need > 0 && el->mat && (el->rows != rows || el->cols != cols))
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "its %s is %d x %d, the bonds need %d x %d",
                           (need == 2 && el->type != BG_C && el->type != BG_I) ? "matrix"
                                                                               : "parameter",
                           el->rows, el->cols, rows, cols);
        if (need > 0 && !el->mat &&
            (rows != cols || (cols == 1 && rows > 1) ||
             (el->dim > 1 && (el->type == BG_SE || el->type == BG_SF || el->type == BG_MSE ||
                              el->type == BG_MSF))))
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "a scalar parameter on bonds of dimension %d x %d: give a %s", rows,
                           el->dim > 1 && cols == 1 ? el->dim : cols,
                           cols == 1 ? "list (one entry per component)" : "matrix");
        if (el->type == BG_INT || el->type == BG_FUN) { /* a vector signal: a list of entries */
            el->dim = el->mat ? el->rows : 1;
            if (el->mat && el->cols != 1)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                               "a signal block takes a list of expressions, not a matrix");
        }
        if (el->initv && el->ninit != el->dim)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "its initial value has %d entries, the signal or bond %d", el->ninit,
                           el->dim);
        if ((el->type == BG_INT || el->type == BG_FUN) && !el->par && !el->mat)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "a %s needs its %s expression", bg_type_name(el->type),
                           el->type == BG_INT ? "u" : "y");
    }
    return 0;
}

static int conflict(bg_model *m, int e, char *err, size_t errlen, const char *when)
{
    return bg_fail(err, errlen, BG_ERR_CAUSALITY, m, m->elems[e].line, m->elems[e].name,
                   "causal conflict %s (for example two effort sources on one 0-junction)", when);
}

int bg_assign_causality(bg_model *m, char *err, size_t errlen)
{
    int rc = check_structure(m, err, errlen);
    if (rc) return rc;
    for (int b = 0; b < m->nbonds; b++)
        m->bonds[b].eset = BG_END_NONE;
    m->narbitrary = m->nderiv = 0;
    for (int e = 0; e < m->nelems; e++)
        m->elems[e].derivative = m->elems[e].arbitrary = m->elems[e].mixed = 0;
    int bad = propagate(m); /* 1. sources and fixed causalities */
    if (bad >= 0) return conflict(m, bad, err, errlen, "between sources or fixed causalities");
    int *saved = malloc(sizeof(int) * (size_t)(m->nbonds ? m->nbonds : 1));
    if (!saved) return BG_ERR_NOMEM;
    for (int pass = 0; pass < 2 && !rc; pass++) { /* 2. storage, 3. resistors */
        for (int e = 0; e < m->nelems && !rc; e++) {
            bg_elem *el = &m->elems[e];
            int storage = el->type == BG_C || el->type == BG_I;
            if ((pass == 0 && !storage) || (pass == 1 && el->type != BG_R) || el->unused) continue;
            /* each port (a field has several): preferred C sets effort, I sets flow, R
             * resistance (sets effort) */
            int pref = el->type == BG_I ? 0 : 1;
            for (int k = 0; k < el->nbonds && !rc; k++) {
                int b = el->bonds[k];
                if (m->bonds[b].eset != BG_END_NONE) continue;
                if (try_assign(m, saved, b, e, pref) < 0 && try_assign(m, saved, b, e, !pref) < 0)
                    rc = conflict(m, e, err, errlen, "for every causality of this element");
                if (pass == 1) {
                    el->arbitrary = 1;
                    m->narbitrary++;
                }
            }
        }
    }
    for (int b = 0; b < m->nbonds && !rc; b++) { /* 4. bonds inside the junction structure */
        if (m->bonds[b].eset != BG_END_NONE) continue;
        int e = m->bonds[b].from;
        if (try_assign(m, saved, b, e, 1) < 0 && try_assign(m, saved, b, e, 0) < 0)
            rc = conflict(m, e, err, errlen, "on a free bond of the junction structure");
        m->narbitrary++;
    }
    free(saved);
    if (rc) return rc;
    for (int e = 0; e < m->nelems; e++) { /* final check of every constraint */
        int changed = 0;
        if (propagate_elem(m, e, &changed) < 0 || changed)
            return conflict(m, e, err, errlen, "left after the assignment");
        bg_elem *el = &m->elems[e];
        if ((el->type == BG_C || el->type == BG_I) && !el->unused) {
            int nd = 0;
            for (int k = 0; k < el->nbonds; k++)
                nd += bg_port_is_derivative(m, e, el->bonds[k]);
            el->derivative = nd > 0;
            el->mixed = nd > 0 && nd < el->nbonds;
            m->nderiv += el->derivative;
        }
    }
    return 0;
}
