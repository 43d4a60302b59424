/* From a causal bond graph to sorted equations: one equation per variable, a dependency
 * graph, algebraic loops found as strongly connected components and opened with a minimum
 * set of break variables (exhaustive search on small loops, greedy on large ones), then a
 * topological evaluation order. */
#include "bondgraph/src/bg_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct builder {
    bg_model *m;
    bg_eq *eqs;
    int neqs, cap;
    int failed;
} builder;

static int add_src(bg_model *m, int slot, double sign, bg_expr *coef)
{
    if (m->nsrcs == m->capsrcs) {
        int c = m->capsrcs ? 2 * m->capsrcs : 32;
        int *s = realloc(m->srcs, sizeof(int) * (size_t)c);
        if (!s) return -1;
        m->srcs = s;
        double *g = realloc(m->signs, sizeof(double) * (size_t)c);
        if (!g) return -1;
        m->signs = g;
        bg_expr **x = realloc(m->coefs, sizeof(bg_expr *) * (size_t)c);
        if (!x) return -1;
        m->coefs = x;
        m->capsrcs = c;
    }
    m->srcs[m->nsrcs] = slot;
    m->signs[m->nsrcs] = sign;
    m->coefs[m->nsrcs] = coef;
    return m->nsrcs++;
}

static bg_eq *add_eq(builder *B, int kind, int elem, int target, bg_expr *par)
{
    if (B->neqs == B->cap) {
        int c = B->cap ? 2 * B->cap : 32;
        bg_eq *n = realloc(B->eqs, sizeof *n * (size_t)c);
        if (!n) {
            B->failed = 1;
            return NULL;
        }
        B->eqs = n;
        B->cap = c;
    }
    bg_eq *q = &B->eqs[B->neqs++];
    *q = (bg_eq){kind, elem, target, target, B->m->nsrcs, 0, par};
    return q;
}

static void eq_src(builder *B, bg_eq *q, int slot, double sign)
{
    if (!q) return;
    if (add_src(B->m, slot, sign, NULL) < 0) B->failed = 1;
    q->nsrc++;
}

static void eq_coef(builder *B, bg_eq *q, int slot, bg_expr *coef)
{
    if (!q) return;
    if (add_src(B->m, slot, 1, coef) < 0) B->failed = 1;
    q->nsrc++;
}

/* Keep a constant expression made by the analysis (freed with it). */
static bg_expr *own(builder *B, double v)
{
    bg_model *m = B->m;
    bg_expr *x = bg_expr_const(v);
    bg_expr **n = realloc(m->owned, sizeof *n * (size_t)(m->nowned + 1));
    if (!x || !n) {
        bg_expr_free(x);
        if (n) m->owned = n;
        B->failed = 1;
        return NULL;
    }
    m->owned = n;
    m->owned[m->nowned++] = x;
    return x;
}

/* Entry (i, j) of an element's matrix: its matrix, or the scalar par on the diagonal (NULL
 * where it is structurally zero). */
static bg_expr *entry(const bg_elem *el, int i, int j)
{
    if (el->mat) return el->mat[i * el->cols + j];
    return i == j ? el->par : NULL;
}

/* Gauss-Jordan inverse of the n x n matrix M (row-major) with partial pivoting. Returns 0,
 * or -1 when singular. */
static int invert_dense(const double *M, int n, double *inv)
{
    double a[BG_MAXDIM][2 * BG_MAXDIM];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 2 * n; j++)
            a[i][j] = j < n ? M[i * n + j] : (j - n == i);
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
        if (!(fabs(a[p][c]) > 0)) return -1;
        for (int j = 0; j < 2 * n; j++) {
            double t = a[c][j];
            a[c][j] = a[p][j];
            a[p][j] = t;
        }
        double d = a[c][c];
        for (int j = 0; j < 2 * n; j++)
            a[c][j] /= d;
        for (int r = 0; r < n; r++)
            if (r != c && a[r][c] != 0) {
                double f = a[r][c];
                for (int j = 0; j < 2 * n; j++)
                    a[r][j] -= f * a[c][j];
            }
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            inv[i * n + j] = a[i][n + j];
    return 0;
}

/* Inverse of an element's constant n x n matrix. Returns 0, or -1 when singular. */
static int invert(const bg_elem *el, int n, double *inv)
{
    double M[BG_MAXDIM * BG_MAXDIM] = {0};
    if (n < 1 || n > BG_MAXDIM) return -1;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const bg_expr *x = entry(el, i, j);
            M[i * n + j] = x ? bg_expr_const_value(x) : 0;
        }
    return invert_dense(M, n, inv);
}

/* Nonzero when every entry of the element's matrix is constant. */
static int const_matrix(const bg_elem *el)
{
    if (!el->mat) return bg_expr_is_const(el->par);
    for (int k = 0; k < el->rows * el->cols; k++)
        if (!bg_expr_is_const(el->mat[k])) return 0;
    return 1;
}

enum { MV_M, MV_MT, MV_INV, MV_INVT };

/* tgt[i] = sum_j A(i, j) src[j] with A = M, M^T, M^-1 or M^-T of element e (nt x ns). */
static void matvec(builder *B, int e, int tgt, int nt, int src, int ns, int mode)
{
    const bg_elem *el = &B->m->elems[e];
    double inv[BG_MAXDIM * BG_MAXDIM];
    if ((mode == MV_INV || mode == MV_INVT) && invert(el, nt, inv)) {
        B->failed = 2;
        return;
    }
    for (int i = 0; i < nt; i++) {
        bg_eq *q = add_eq(B, EQ_LIN, e, tgt + i, NULL);
        for (int j = 0; j < ns; j++) {
            bg_expr *c = NULL;
            switch (mode) {
            case MV_M:
                c = entry(el, i, j);
                break;
            case MV_MT:
                c = entry(el, j, i);
                break;
            case MV_INV:
                c = inv[i * nt + j] != 0 ? own(B, inv[i * nt + j]) : NULL;
                break;
            default:
                c = inv[j * nt + i] != 0 ? own(B, inv[j * nt + i]) : NULL;
                break;
            }
            if (c && !(bg_expr_is_const(c) && bg_expr_const_value(c) == 0))
                eq_coef(B, q, src + j, c); /* structural zeros are left out */
        }
    }
}

/* tgt[i] = src[i] / par (scalar ratio, may be modulated). */
static void divide(builder *B, int e, int tgt, int src, int n)
{
    const bg_expr *par = B->m->elems[e].par;
    if (bg_expr_is_const(par) && bg_expr_const_value(par) == 0) {
        B->failed = 4; /* this causality divides by a parameter that is 0 */
        return;
    }
    for (int i = 0; i < n; i++) {
        bg_eq *q = add_eq(B, EQ_DIV, e, tgt + i, B->m->elems[e].par);
        eq_src(B, q, src + i, 1);
    }
}

/* tgt = A^-1 src (transposed: A^-T) for the element's matrix: a scalar ratio divides, an
 * orthogonal matrix transposes, a constant matrix is inverted; a modulated general matrix
 * cannot be (B->failed = 3). */
static void inverse(builder *B, int e, int tgt, int nt, int src, int ns, int transposed)
{
    const bg_elem *el = &B->m->elems[e];
    if (!el->mat)
        divide(B, e, tgt, src, nt);
    else if (el->orthogonal)
        matvec(B, e, tgt, nt, src, ns, transposed ? MV_M : MV_MT);
    else if (nt == ns && const_matrix(el))
        matvec(B, e, tgt, nt, src, ns, transposed ? MV_INVT : MV_INV);
    else
        B->failed = 3;
}

/* Resolve the references of x (owned by element owner, or an output when owner < 0). */
static int resolve(bg_model *m, bg_expr *x, int owner, int oline, char *err, size_t errlen)
{
    for (int k = 0; k < bg_expr_nrefs(x); k++) {
        const char *nm;
        int kind = bg_expr_ref(x, k, &nm);
        if (kind == BG_REF_CB) { /* callbacks may be registered after loading a file */
            bg_expr_set_slot(x, k, bg_find_callback(m, nm));
            continue;
        }
        int line = owner >= 0 ? m->elems[owner].line : oline;
        const char *who = owner >= 0 ? m->elems[owner].name : "outputs";
        if (kind == BG_REF_D) {
            int d = bg_find_discrete(m, nm);
            if (d < 0)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who,
                               "d(%s): no discrete variable of that name (declare it under "
                               "discrete:)",
                               nm);
            bg_expr_set_slot(x, k, m->discs[d].slot);
            continue;
        }
        int e = bg_find_elem(m, nm), slot = -1, comp = bg_expr_ref_comp(x, k);
        static const char kc[] = "efqps";
        if (kind == BG_REF_E || kind == BG_REF_F) {
            int b = -1;
            if (e >= 0) {
                const bg_elem *el = &m->elems[e];
                if (el->nbonds == 1 || (el->type == BG_ZERO && kind == BG_REF_E) ||
                    (el->type == BG_ONE && kind == BG_REF_F))
                    b = el->nbonds ? el->bonds[0] : -1;
                else
                    return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who,
                                   "%c(%s) is ambiguous (%s has %d bonds): name a bond", kc[kind],
                                   nm, bg_type_name(el->type), el->nbonds);
            } else {
                b = bg_find_bond(m, nm);
            }
            if (b < 0)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who,
                               "%c(%s): no element or bond of that name", kc[kind], nm);
            if (comp >= m->bonds[b].dim)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who,
                               "%c(%s)[%d]: the bond has %d component%s", kc[kind], nm, comp + 1,
                               m->bonds[b].dim, m->bonds[b].dim == 1 ? "" : "s");
            slot = (kind == BG_REF_E ? m->bonds[b].e_var : m->bonds[b].f_var) + comp;
        } else {
            bg_type want = kind == BG_REF_Q ? BG_C : kind == BG_REF_P ? BG_I : BG_INT;
            if (e >= 0 &&
                (m->elems[e].type == want || (kind == BG_REF_S && m->elems[e].type == BG_FUN))) {
                if (comp >= m->elems[e].dim)
                    return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who,
                                   "%c(%s)[%d]: %s has %d component%s", kc[kind], nm, comp + 1, nm,
                                   m->elems[e].dim, m->elems[e].dim == 1 ? "" : "s");
                slot = m->elems[e].energy_var + comp;
            }
            if (slot < 0)
                return bg_fail(err, errlen, BG_ERR_INPUT, m, line, who, "%c(%s): %s is not %s",
                               kc[kind], nm, nm,
                               kind == BG_REF_Q   ? "a C element"
                               : kind == BG_REF_P ? "an I element"
                                                  : "a signal block");
        }
        bg_expr_set_slot(x, k, slot);
    }
    return 0;
}

/* Slots of component c of a field's ports (in bond order): co-energy variable (e of a C,
 * f of an I), rate variable (f of a C, e of an I); returns whether its port is in derivative
 * causality. */
static int field_comp(const bg_model *m, int e, int c, int *co, int *rate)
{
    const bg_elem *el = &m->elems[e];
    for (int k = 0; k < el->nbonds; k++) {
        const bg_bond *b = &m->bonds[el->bonds[k]];
        if (c < b->dim) {
            *co = (el->type == BG_C ? b->e_var : b->f_var) + c;
            *rate = (el->type == BG_C ? b->f_var : b->e_var) + c;
            return bg_port_is_derivative(m, e, el->bonds[k]);
        }
        c -= b->dim;
    }
    return -1;
}

/* A C (I) field with several ports, possibly in mixed causality: x = K y with x = q (p), y = e
 * (f), K the field's matrix. Ports in integral causality (a) hold the states x_a and compute
 * y_a = K_aa^-1 (x_a - K_ad y_d); ports in derivative causality (d) receive y_d and compute
 * x_d = K_da y_a + K_dd y_d and their rate d x_d / dt. K_aa^-1 needs constant entries. */
static void field_equations(builder *B, int e)
{
    bg_model *m = B->m;
    const bg_elem *el = &m->elems[e];
    int n = el->dim, A[BG_MAXDIM], D[BG_MAXDIM], na = 0, nd = 0, co[BG_MAXDIM], rate[BG_MAXDIM];
    for (int c = 0; c < n; c++) {
        if (field_comp(m, e, c, &co[c], &rate[c]))
            D[nd++] = c;
        else
            A[na++] = c;
    }
    if (na) {
        double Kaa[BG_MAXDIM * BG_MAXDIM] = {0}, inv[BG_MAXDIM * BG_MAXDIM] = {0};
        for (int i = 0; i < na; i++)
            for (int j = 0; j < na; j++) {
                const bg_expr *x = entry(el, A[i], A[j]);
                if (x && !bg_expr_is_const(x)) {
                    B->failed = 3;
                    return;
                }
                Kaa[i * na + j] = x ? bg_expr_const_value(x) : 0;
            }
        for (int i = 0; i < na; i++)
            for (int k = 0; k < nd; k++) {
                const bg_expr *x = entry(el, A[i], D[k]);
                if (x && !bg_expr_is_const(x)) {
                    B->failed = 3;
                    return;
                }
            }
        if (invert_dense(Kaa, na, inv)) {
            B->failed = 2;
            return;
        }
        for (int i = 0; i < na; i++) { /* y_a = Kaa^-1 x_a - (Kaa^-1 K_ad) y_d */
            bg_eq *q = add_eq(B, EQ_LIN, e, co[A[i]], NULL);
            for (int j = 0; j < na; j++)
                if (inv[i * na + j] != 0)
                    eq_coef(B, q, el->energy_var + A[j], own(B, inv[i * na + j]));
            for (int k = 0; k < nd; k++) {
                double g = 0;
                for (int j = 0; j < na; j++) {
                    const bg_expr *x = entry(el, A[j], D[k]);
                    g += inv[i * na + j] * (x ? bg_expr_const_value(x) : 0);
                }
                if (g != 0) eq_coef(B, q, co[D[k]], own(B, -g));
            }
        }
    }
    for (int i = 0; i < nd; i++) { /* x_d = K_da y_a + K_dd y_d, rate = d x_d / dt */
        bg_eq *q = add_eq(B, EQ_LIN, e, el->energy_var + D[i], NULL);
        for (int c = 0; c < n; c++) {
            bg_expr *x = entry(el, D[i], c);
            if (x && !(bg_expr_is_const(x) && bg_expr_const_value(x) == 0)) eq_coef(B, q, co[c], x);
        }
        q = add_eq(B, EQ_DERIV, e, rate[D[i]], NULL);
        eq_src(B, q, el->energy_var + D[i], 1);
    }
}

/* Generate the equations of element e from its causality (every multibond component). */
static void element_equations(builder *B, int e)
{
    bg_model *m = B->m;
    bg_elem *el = &m->elems[e];
    int b = el->nbonds ? el->bonds[0] : -1, n = el->dim;
    bg_eq *q;
    if (el->unused) return;
    switch (el->type) {
    case BG_SE:
    case BG_MSE:
    case BG_SF:
    case BG_MSF: {
        int base =
            (el->type == BG_SE || el->type == BG_MSE) ? m->bonds[b].e_var : m->bonds[b].f_var;
        for (int i = 0; i < n; i++)
            add_eq(B, EQ_EXPR, e, base + i, el->mat ? el->mat[i] : el->par);
        break;
    }
    case BG_C:
    case BG_I: {
        if (el->nbonds > 1) {
            field_equations(B, e);
            break;
        }
        int effort_out = el->type == BG_C; /* integral causality output is e for C, f for I */
        int out = effort_out ? m->bonds[b].e_var : m->bonds[b].f_var;
        int in = effort_out ? m->bonds[b].f_var : m->bonds[b].e_var;
        if (!el->derivative) { /* e = C^-1 q (f = I^-1 p), state q (p), rate f (e) */
            inverse(B, e, out, n, el->energy_var, n, 0);
        } else { /* q = C e (p = I f), f = dq/dt (e = dp/dt) */
            matvec(B, e, el->energy_var, n, out, n, MV_M);
            for (int i = 0; i < n; i++) {
                q = add_eq(B, EQ_DERIV, e, in + i, NULL);
                eq_src(B, q, el->energy_var + i, 1);
            }
        }
        break;
    }
    case BG_R:
        if (bg_elem_sets_effort(m, e, b)) /* e = R f */
            matvec(B, e, m->bonds[b].e_var, n, m->bonds[b].f_var, n, MV_M);
        else /* f = R^-1 e */
            inverse(B, e, m->bonds[b].f_var, n, m->bonds[b].e_var, n, 0);
        break;
    case BG_TF:
    case BG_MTF:
    case BG_GY:
    case BG_MGY: {
        const bg_bond *b1 = &m->bonds[el->bonds[0]], *b2 = &m->bonds[el->bonds[1]];
        int n1 = b1->dim, n2 = b2->dim;
        int gy = el->type == BG_GY || el->type == BG_MGY;
        if (bg_elem_sets_effort(m, e, el->bonds[0])) {
            /* TF: e1 = M^T e2, f2 = M f1;  GY: e1 = R^T f2, e2 = R f1 */
            matvec(B, e, b1->e_var, n1, gy ? b2->f_var : b2->e_var, n2, MV_MT);
            matvec(B, e, gy ? b2->e_var : b2->f_var, n2, b1->f_var, n1, MV_M);
        } else {
            /* TF: e2 = M^-T e1, f1 = M^-1 f2;  GY: f2 = R^-T e1, f1 = R^-1 e2 */
            inverse(B, e, gy ? b2->f_var : b2->e_var, n2, b1->e_var, n1, 1);
            inverse(B, e, b1->f_var, n1, gy ? b2->e_var : b2->f_var, n2, 0);
        }
        break;
    }
    case BG_SPLIT: { /* component o + c of the multibond is component c of part k */
        const bg_bond *big = &m->bonds[el->bonds[0]];
        int parts_set = !bg_elem_sets_effort(m, e, el->bonds[0]);
        for (int k = 1, o = 0; k < el->nbonds; o += m->bonds[el->bonds[k]].dim, k++) {
            const bg_bond *pb = &m->bonds[el->bonds[k]];
            for (int c = 0; c < pb->dim; c++) {
                int eb = big->e_var + o + c, fb = big->f_var + o + c;
                int ep = pb->e_var + c, fp = pb->f_var + c;
                q = add_eq(B, EQ_COPY, e, parts_set ? ep : eb, NULL);
                eq_src(B, q, parts_set ? eb : ep, 1);
                q = add_eq(B, EQ_COPY, e, parts_set ? fb : fp, NULL);
                eq_src(B, q, parts_set ? fp : fb, 1);
            }
        }
        break;
    }
    case BG_ZERO:
    case BG_ONE: {
        int zero = el->type == BG_ZERO, s = -1;
        for (int k = 0; k < el->nbonds; k++) /* the strong bond */
            if (bg_elem_sets_effort(m, e, el->bonds[k]) != zero) s = el->bonds[k];
        int ss = bg_bond_sign(m, s, e);
        for (int c = 0; c < n; c++) {
            int common = (zero ? m->bonds[s].e_var : m->bonds[s].f_var) + c;
            for (int k = 0; k < el->nbonds; k++) {
                int o = el->bonds[k];
                if (o == s) continue;
                q = add_eq(B, EQ_COPY, e, (zero ? m->bonds[o].e_var : m->bonds[o].f_var) + c, NULL);
                eq_src(B, q, common, 1);
            }
            q = add_eq(B, EQ_SUM, e, (zero ? m->bonds[s].f_var : m->bonds[s].e_var) + c, NULL);
            for (int k = 0; k < el->nbonds; k++) {
                int o = el->bonds[k];
                if (o == s) continue;
                eq_src(B, q, (zero ? m->bonds[o].f_var : m->bonds[o].e_var) + c,
                       -(double)(bg_bond_sign(m, o, e) * ss));
            }
        }
        break;
    }
    case BG_FUN:
        for (int i = 0; i < n; i++)
            add_eq(B, EQ_EXPR, e, el->energy_var + i, el->mat ? el->mat[i] : el->par);
        break;
    case BG_INT:
        break; /* its rate equation is added with the states */
    default:
        break;
    }
}

/* Inputs (slots) of equation q: its sources and its parameter's references. */
static int eq_inputs(const bg_model *m, const bg_eq *q, int *in, int max)
{
    int n = 0;
    for (int k = 0; k < q->nsrc && n < max; k++)
        in[n++] = m->srcs[q->src0 + k];
    for (int k = 0; k < bg_expr_nrefs(q->par) && n < max; k++)
        if (bg_expr_ref(q->par, k, NULL) != BG_REF_CB) in[n++] = bg_expr_slot(q->par, k);
    for (int j = 0; j < q->nsrc; j++) {
        const bg_expr *c = m->coefs[q->src0 + j];
        for (int k = 0; k < bg_expr_nrefs(c) && n < max; k++)
            if (bg_expr_ref(c, k, NULL) != BG_REF_CB) in[n++] = bg_expr_slot(c, k);
    }
    return n;
}

#define MAXIN 256

typedef struct graph {
    int n;
    int *start, *adj; /* consumers of each equation (CSR) */
} graph;

static int build_graph(const bg_model *m, const bg_eq *eqs, int neqs, const int *var_eq, graph *g)
{
    g->n = neqs;
    g->start = calloc((size_t)neqs + 1, sizeof(int));
    int total = 0, in[MAXIN];
    for (int i = 0; i < neqs; i++)
        total += eq_inputs(m, &eqs[i], in, MAXIN);
    g->adj = malloc(sizeof(int) * (size_t)(total ? total : 1));
    if (!g->start || !g->adj) return -1;
    int *cnt = calloc((size_t)neqs + 1, sizeof(int));
    if (!cnt) return -1;
    for (int i = 0; i < neqs; i++) {
        int n = eq_inputs(m, &eqs[i], in, MAXIN);
        for (int k = 0; k < n; k++)
            if (in[k] >= 0 && var_eq[in[k]] >= 0) cnt[var_eq[in[k]]]++;
    }
    for (int i = 0; i < neqs; i++)
        g->start[i + 1] = g->start[i] + cnt[i];
    memset(cnt, 0, sizeof(int) * (size_t)neqs);
    for (int i = 0; i < neqs; i++) {
        int n = eq_inputs(m, &eqs[i], in, MAXIN);
        for (int k = 0; k < n; k++)
            if (in[k] >= 0 && var_eq[in[k]] >= 0) {
                int p = var_eq[in[k]];
                g->adj[g->start[p] + cnt[p]++] = i;
            }
    }
    free(cnt);
    return 0;
}

/* Tarjan's strongly connected components (recursive; graphs here are small), optionally
 * restricted to the nodes with in[v] set and cut[v] clear (in, cut NULL: the whole graph).
 * Writes comp[v] for the nodes it visits. */
typedef struct tarjan {
    const graph *g;
    const char *in, *cut;
    int *index, *low, *onstack, *stack, *comp;
    int sp, counter, ncomp;
} tarjan;

static void strongconnect(tarjan *T, int v)
{
    T->index[v] = T->low[v] = T->counter++;
    T->stack[T->sp++] = v;
    T->onstack[v] = 1;
    for (int k = T->g->start[v]; k < T->g->start[v + 1]; k++) {
        int w = T->g->adj[k];
        if ((T->in && !T->in[w]) || (T->cut && T->cut[w])) continue;
        if (T->index[w] < 0) {
            strongconnect(T, w);
            if (T->low[w] < T->low[v]) T->low[v] = T->low[w];
        } else if (T->onstack[w] && T->index[w] < T->low[v]) {
            T->low[v] = T->index[w];
        }
    }
    if (T->low[v] == T->index[v]) {
        int w;
        do {
            w = T->stack[--T->sp];
            T->onstack[w] = 0;
            T->comp[w] = T->ncomp;
        } while (w != v);
        T->ncomp++;
    }
}

/* Is the subgraph of nodes in comp c acyclic once the out-edges of cut nodes are removed? */
static int acyclic(const graph *g, const int *comp, int c, const char *cut, int *color,
                   const int *nodes, int nn, int *stack, int *iter)
{
    for (int i = 0; i < nn; i++)
        color[nodes[i]] = 0;
    for (int i = 0; i < nn; i++) {
        int s = nodes[i];
        if (color[s]) continue;
        int sp = 0;
        stack[sp] = s;
        iter[sp] = g->start[s];
        color[s] = 1;
        sp++;
        while (sp) {
            int v = stack[sp - 1];
            if (cut[v] || iter[sp - 1] >= g->start[v + 1]) {
                color[v] = 2;
                sp--;
                continue;
            }
            int w = g->adj[iter[sp - 1]++];
            if (comp[w] != c) continue;
            if (color[w] == 1) return 0;
            if (color[w] == 0) {
                color[w] = 1;
                stack[sp] = w;
                iter[sp] = g->start[w];
                sp++;
            }
        }
    }
    return 1;
}

/* Exhaustive search for a minimum cut of at most 3 nodes in component c (nodes[0..nn-1]),
 * when there are at most 2e5 candidate sets. Returns the number cut, or 0 if none found. */
static int exhaustive(const graph *g, const int *comp, int c, const int *nodes, int nn, char *cut,
                      int *work)
{
    int *color = work, *stack = work + g->n, *iter = work + 2 * g->n;
    int idx[8];
    for (int k = 1; k <= 3 && k <= nn; k++) {
        double combos = 1;
        for (int j = 0; j < k; j++)
            combos = combos * (nn - j) / (j + 1);
        if (combos > 2e5) break;
        for (int j = 0; j < k; j++)
            idx[j] = j;
        for (;;) {
            for (int j = 0; j < k; j++)
                cut[nodes[idx[j]]] = 1;
            if (acyclic(g, comp, c, cut, color, nodes, nn, stack, iter)) return k;
            for (int j = 0; j < k; j++)
                cut[nodes[idx[j]]] = 0;
            int j = k - 1;
            while (j >= 0 && idx[j] == nn - k + j)
                j--;
            if (j < 0) break;
            idx[j]++;
            for (int l = j + 1; l < k; l++)
                idx[l] = idx[l - 1] + 1;
        }
    }
    return 0;
}

/* Choose cut nodes in component c (nodes[0..nn-1]); marks cut[]. Exhaustive search for the
 * minimum when cheap; else a greedy reduction: split the uncut nodes into strongly connected
 * pieces again, cut in each cyclic piece the node with the largest in-degree x out-degree
 * inside it (a node on a self-loop first), and repeat, giving small pieces the exhaustive
 * search. Returns the number cut. */
static int choose_breaks(const graph *g, const int *comp, int c, const int *nodes, int nn,
                         char *cut, int *work)
{
    int k = exhaustive(g, comp, c, nodes, nn, cut, work);
    if (k) return k;
    int n = g->n, ncut = 0;
    char *in = calloc((size_t)n + 1, 1);
    int *buf = malloc(sizeof(int) * 6 * (size_t)(n + 1));
    if (!in || !buf) {
        free(in);
        free(buf);
        for (int i = 0; i < nn; i++)
            cut[nodes[i]] = 1; /* out of memory: cut all (still valid) */
        return nn;
    }
    for (int i = 0; i < nn; i++)
        in[nodes[i]] = 1;
    tarjan T = {g, in, cut, buf, buf + n, buf + 2 * n, buf + 3 * n, buf + 4 * n, 0, 0, 0};
    int *piece = buf + 5 * n;
    for (int v = 0; v < n; v++)
        T.comp[v] = -1; /* nodes outside the component are read as "no piece" */
    for (;;) {
        for (int i = 0; i < nn; i++) {
            T.index[nodes[i]] = -1;
            T.onstack[nodes[i]] = 0;
            T.comp[nodes[i]] = -1;
        }
        T.sp = T.counter = T.ncomp = 0;
        for (int i = 0; i < nn; i++)
            if (!cut[nodes[i]] && T.index[nodes[i]] < 0) strongconnect(&T, nodes[i]);
        int cyclic = 0;
        for (int p = 0; p < T.ncomp; p++) {
            int np = 0, self = -1;
            for (int i = 0; i < nn; i++)
                if (!cut[nodes[i]] && T.comp[nodes[i]] == p) piece[np++] = nodes[i];
            for (int i = 0; i < np && self < 0; i++)
                for (int e = g->start[piece[i]]; e < g->start[piece[i] + 1]; e++)
                    if (g->adj[e] == piece[i]) self = piece[i];
            if (np < 2 && self < 0) continue;
            cyclic = 1;
            if (self < 0 && np <= 64) {
                int got = exhaustive(g, T.comp, p, piece, np, cut, work);
                if (got) {
                    ncut += got;
                    continue;
                }
            }
            int best = self, bestscore = -1; /* else the largest in x out degree in the piece */
            if (best < 0)
                for (int i = 0; i < np; i++) {
                    int v = piece[i], outd = 0, ind = 0;
                    for (int e = g->start[v]; e < g->start[v + 1]; e++)
                        outd += in[g->adj[e]] && T.comp[g->adj[e]] == p && !cut[g->adj[e]];
                    for (int j = 0; j < np; j++)
                        for (int e = g->start[piece[j]]; e < g->start[piece[j] + 1]; e++)
                            ind += g->adj[e] == v;
                    if (ind * outd > bestscore) {
                        bestscore = ind * outd;
                        best = v;
                    }
                }
            cut[best] = 1;
            ncut++;
        }
        if (!cyclic) break;
    }
    free(in);
    free(buf);
    return ncut;
}

static int alloc_names(bg_model *m, int nvars)
{
    m->varname = calloc((size_t)nvars, sizeof *m->varname);
    m->var_eq = malloc(sizeof(int) * (size_t)nvars);
    if (!m->varname || !m->var_eq) return -1;
    for (int i = 0; i < nvars; i++)
        m->var_eq[i] = -1;
    return 0;
}

/* Work shared by the steps of bg_build_equations (one per analysis, freed at its end). */
typedef struct eqbuild {
    bg_model *m;
    builder B;     /* the unsorted equations */
    int nbondvars; /* slots 0..nbondvars-1 are bond efforts and flows */
    int rate0;     /* first integrator-input slot */
    int nv;        /* all slots, including one break temporary per equation */
    int neqs;
    graph g;       /* consumers of each equation */
    tarjan T;      /* strongly connected components of g */
    char *cut;     /* equations whose variable is a break variable */
    int *work, *nodes;
} eqbuild;

/* Step 1a: variable slots: bond e and f, energy variables and signals, integrator inputs
 * (the break temporaries are added once the equations are counted). */
static void assign_slots(eqbuild *E)
{
    bg_model *m = E->m;
    int nv = 0;
    for (int b = 0; b < m->nbonds; b++) {
        m->bonds[b].e_var = nv;
        nv += m->bonds[b].dim;
        m->bonds[b].f_var = nv;
        nv += m->bonds[b].dim;
    }
    int nint = 0;
    E->nbondvars = nv;
    for (int e = 0; e < m->nelems; e++) {
        bg_elem *el = &m->elems[e];
        el->energy_var = -1;
        el->state = -1;
        if (el->type == BG_C || el->type == BG_I || el->type == BG_INT || el->type == BG_FUN) {
            el->energy_var = nv;
            nv += el->dim;
        }
        if (el->type == BG_INT) nint += el->dim;
    }
    E->rate0 = nv;
    nv += nint;
    for (int k = 0; k < m->ndiscs; k++) /* discrete variables: seeds, derivative 0 */
        m->discs[k].slot = nv++;
    E->nv = nv;
}

/* Step 1b: resolve the references of every expression now that the slots exist. */
static int resolve_references(bg_model *m, char *err, size_t errlen)
{
    int rc;
    for (int e = 0; e < m->nelems; e++) {
        if ((rc = resolve(m, m->elems[e].par, e, 0, err, errlen))) return rc;
        for (int k = 0; k < m->elems[e].rows * m->elems[e].cols; k++)
            if ((rc = resolve(m, m->elems[e].mat[k], e, 0, err, errlen))) return rc;
    }
    for (int o = 0; o < m->noutputs; o++)
        if ((rc = resolve(m, m->outputs[o].x, -1, m->outputs[o].line, err, errlen))) return rc;
    for (int k = 0; k < m->nevents; k++) {
        const bg_event *ev = &m->events[k];
        if ((rc = resolve(m, ev->when, -1, ev->line, err, errlen))) return rc;
        for (int a = 0; a < ev->nact; a++)
            if ((rc = resolve(m, ev->value[a], -1, ev->line, err, errlen))) return rc;
    }
    return 0;
}

/* The error of a failed element_equations: re-run each element alone to name it. */
static int name_failed_element(bg_model *m, char *err, size_t errlen)
{
    for (int e = 0; e < m->nelems; e++) {
        builder T = {m, NULL, 0, 0, 0};
        element_equations(&T, e);
        free(T.eqs);
        if (T.failed > 1)
            return bg_fail(err, errlen, T.failed == 4 ? BG_ERR_PARAMETER : BG_ERR_CAUSALITY, m,
                           m->elems[e].line, m->elems[e].name, "%s",
                           T.failed == 2 ? "its matrix is singular and this causality needs "
                                           "its inverse"
                           : T.failed == 4 ? "its parameter is 0 and this causality divides by it"
                                           : "this causality needs the inverse of a modulated "
                                             "matrix (declare it orthogonal if it is one)");
    }
    return BG_ERR_NOMEM;
}

/* Step 1c: the equations of every element, then the states (integral storage components,
 * then integrators, whose rate equations are added here). */
static int collect_equations(eqbuild *E, char *err, size_t errlen)
{
    bg_model *m = E->m;
    builder *B = &E->B;
    for (int e = 0; e < m->nelems; e++)
        element_equations(B, e);
    int nst = 0;
    for (int e = 0; e < m->nelems; e++) {
        bg_elem *el = &m->elems[e];
        if ((el->type == BG_C || el->type == BG_I) && !el->unused) {
            for (int c = 0; c < el->dim; c++) {
                int co, rate;
                nst += !field_comp(m, e, c, &co, &rate);
            }
        }
        nst += el->type == BG_INT ? el->dim : 0;
    }
    m->state_var = malloc(sizeof(int) * (size_t)(nst + 1));
    m->rate_var = malloc(sizeof(int) * (size_t)(nst + 1));
    m->state_elem = malloc(sizeof(int) * (size_t)(nst + 1));
    if (!m->state_var || !m->rate_var || !m->state_elem) B->failed = 1;
    for (int e = 0; e < m->nelems && !B->failed; e++) {
        bg_elem *el = &m->elems[e];
        if ((el->type == BG_C || el->type == BG_I) && !el->unused) {
            el->state = m->nstates;
            for (int c = 0; c < el->dim; c++) { /* the components of ports in integral causality */
                int co, rate;
                if (field_comp(m, e, c, &co, &rate)) continue;
                m->state_var[m->nstates] = el->energy_var + c;
                m->rate_var[m->nstates] = rate;
                m->state_elem[m->nstates++] = e;
            }
            if (el->state == m->nstates) el->state = -1;
        }
    }
    int ii = 0;
    for (int e = 0; e < m->nelems && !B->failed; e++) {
        bg_elem *el = &m->elems[e];
        if (el->type != BG_INT) continue;
        el->state = m->nstates;
        for (int c = 0; c < el->dim; c++) {
            int slot = E->rate0 + ii++;
            add_eq(B, EQ_EXPR, e, slot, el->mat ? el->mat[c] : el->par);
            m->state_var[m->nstates] = el->energy_var + c;
            m->rate_var[m->nstates] = slot;
            m->state_elem[m->nstates++] = e;
        }
    }
    if (B->failed) return B->failed == 1 ? BG_ERR_NOMEM : name_failed_element(m, err, errlen);
    E->neqs = B->neqs;
    E->nv += E->neqs; /* room for break temporaries */
    m->nvars = E->nv;
    return 0;
}

/* "q_C1", "p_I[2]", "y_th": the name of an energy variable or signal component. */
static void name_energy_var(bg_model *m, const bg_elem *el, int c)
{
    const char *k = el->type == BG_C ? "q" : el->type == BG_I ? "p" : "y";
    if (el->dim == 1)
        snprintf(m->varname[el->energy_var], sizeof m->varname[0], "%s_%s", k, el->name);
    else
        snprintf(m->varname[el->energy_var + c], sizeof m->varname[0], "%s_%.63s[%d]", k,
                 el->name, c + 1);
}

/* Step 1d: names of the variable slots (for reports and errors) and the bond of each. */
static int name_variables(eqbuild *E)
{
    bg_model *m = E->m;
    int nv = E->nv;
    if (alloc_names(m, nv)) return BG_ERR_NOMEM;
    m->var_bond = malloc(sizeof(int) * (size_t)nv);
    if (!m->var_bond) return BG_ERR_NOMEM;
    for (int v = 0; v < nv; v++)
        m->var_bond[v] = -1;
    for (int b = 0; b < m->nbonds; b++) {
        const bg_bond *bd = &m->bonds[b];
        for (int c = 0; c < bd->dim; c++) {
            m->var_bond[bd->e_var + c] = m->var_bond[bd->f_var + c] = b;
            if (bd->dim == 1) {
                snprintf(m->varname[bd->e_var], sizeof m->varname[0], "e_%s", bd->name);
                snprintf(m->varname[bd->f_var], sizeof m->varname[0], "f_%s", bd->name);
            } else {
                snprintf(m->varname[bd->e_var + c], sizeof m->varname[0], "e_%.63s[%d]", bd->name,
                         c + 1);
                snprintf(m->varname[bd->f_var + c], sizeof m->varname[0], "f_%.63s[%d]", bd->name,
                         c + 1);
            }
        }
    }
    for (int k = 0; k < m->ndiscs; k++)
        snprintf(m->varname[m->discs[k].slot], sizeof m->varname[0], "d_%s", m->discs[k].name);
    int ii = 0;
    for (int e = 0; e < m->nelems; e++) {
        const bg_elem *el = &m->elems[e];
        if (el->energy_var < 0) continue;
        for (int c = 0; c < el->dim; c++) {
            name_energy_var(m, el, c);
            if (el->type == BG_INT && el->dim == 1)
                snprintf(m->varname[E->rate0 + ii++], sizeof m->varname[0], "u_%s", el->name);
            else if (el->type == BG_INT)
                snprintf(m->varname[E->rate0 + ii++], sizeof m->varname[0], "u_%.63s[%d]",
                         el->name, c + 1);
        }
    }
    return 0;
}

/* Step 1e: the defining equation of each variable; every bond variable must have exactly one
 * (either error is a bug in the causality rules, named by element and line). */
static int index_definitions(eqbuild *E, char *err, size_t errlen)
{
    bg_model *m = E->m;
    const bg_eq *eqs = E->B.eqs;
    for (int i = 0; i < E->neqs; i++) {
        int t = eqs[i].target;
        if (m->var_eq[t] >= 0)
            return bg_fail(err, errlen, BG_ERR_CAUSALITY, m, m->elems[eqs[i].elem].line,
                           m->elems[eqs[i].elem].name, "variable %s defined twice",
                           m->varname[t]);
        m->var_eq[t] = i;
    }
    for (int v = 0; v < E->nbondvars; v++)
        if (m->var_eq[v] < 0) {
            const bg_bond *bd = &m->bonds[m->var_bond[v]];
            const bg_elem *fe = &m->elems[bd->from];
            return bg_fail(err, errlen, BG_ERR_CAUSALITY, m, bd->line ? bd->line : fe->line,
                           fe->name, "variable %s of bond %s [%s, %s] has no equation",
                           m->varname[v], bd->name, fe->name, m->elems[bd->to].name);
        }
    return 0;
}

/* Nonzero when variable slot t is (a component of) the energy variable of a storage element
 * in derivative causality. */
static int is_derivative_energy_var(const bg_model *m, int t)
{
    for (int e = 0; e < m->nelems; e++)
        if (m->elems[e].derivative && m->elems[e].energy_var >= 0 &&
            t >= m->elems[e].energy_var && t < m->elems[e].energy_var + m->elems[e].dim)
            return 1;
    return 0;
}

/* Step 2: algebraic loops are the strongly connected components of the dependency graph;
 * choose the break variables of each (marks E->cut). */
static int open_loops(eqbuild *E)
{
    bg_model *m = E->m;
    int neqs = E->neqs;
    graph *g = &E->g;
    tarjan *T = &E->T;
    E->cut = calloc((size_t)neqs + 1, 1);
    if (build_graph(m, E->B.eqs, neqs, m->var_eq, g) || !E->cut) return BG_ERR_NOMEM;
    T->g = g;
    T->index = malloc(sizeof(int) * (size_t)(neqs + 1));
    T->low = malloc(sizeof(int) * (size_t)(neqs + 1));
    T->onstack = calloc((size_t)neqs + 1, sizeof(int));
    T->stack = malloc(sizeof(int) * (size_t)(neqs + 1));
    T->comp = malloc(sizeof(int) * (size_t)(neqs + 1));
    E->work = malloc(sizeof(int) * 3 * (size_t)(neqs + 1));
    E->nodes = malloc(sizeof(int) * (size_t)(neqs + 1));
    if (!T->index || !T->low || !T->onstack || !T->stack || !T->comp || !E->work || !E->nodes)
        return BG_ERR_NOMEM;
    int *nodes = E->nodes;
    for (int i = 0; i < neqs; i++)
        T->index[i] = -1;
    for (int i = 0; i < neqs; i++)
        if (T->index[i] < 0) strongconnect(T, i);
    for (int c = 0; c < T->ncomp; c++) {
        int nn = 0;
        for (int i = 0; i < neqs; i++)
            if (T->comp[i] == c) nodes[nn++] = i;
        int self = 0;
        if (nn == 1)
            for (int k = g->start[nodes[0]]; k < g->start[nodes[0] + 1]; k++)
                self |= g->adj[k] == nodes[0];
        if (nn == 1 && !self) continue;
        /* prefer the energy variable of a storage element in derivative causality: it becomes
         * a differential unknown whose initial value is the element's q0 or p0, so the loop
         * is opened where the physics gives a start value */
        int np = 0;
        for (int i = 0; i < nn; i++)
            if (is_derivative_energy_var(m, E->B.eqs[nodes[i]].var)) {
                int x = nodes[np];
                nodes[np++] = nodes[i];
                nodes[i] = x;
            }
        choose_breaks(g, T->comp, c, nodes, nn, E->cut, E->work);
    }
    return 0;
}

/* Step 3: each cut equation writes a temporary z* instead of its variable z, which becomes an
 * unknown of IDA with the residual z - z*. */
static int make_breaks(eqbuild *E)
{
    bg_model *m = E->m;
    int nbr = 0;
    for (int i = 0; i < E->neqs; i++)
        nbr += E->cut[i];
    m->break_var = malloc(sizeof(int) * (size_t)(nbr + 1));
    m->break_tmp = malloc(sizeof(int) * (size_t)(nbr + 1));
    m->break_diff = calloc((size_t)nbr + 1, sizeof(int));
    if (!m->break_var || !m->break_tmp || !m->break_diff) return BG_ERR_NOMEM;
    int tmp = E->nv - E->neqs;
    for (int i = 0; i < E->neqs; i++) {
        if (!E->cut[i]) continue;
        int v = E->B.eqs[i].var, k = m->nbreaks++;
        m->break_var[k] = v;
        m->break_tmp[k] = tmp;
        char nm[BG_NAME + 24];
        memcpy(nm, m->varname[v], sizeof nm);
        nm[BG_NAME + 20] = 0;
        size_t L = strlen(nm);
        nm[L] = '*';
        nm[L + 1] = 0;
        memcpy(m->varname[tmp], nm, L + 2);
        E->B.eqs[i].target = tmp++;
    }
    return 0;
}

/* Step 4: topological order (Kahn) with the edges out of break variables removed. */
static int sort_equations(eqbuild *E, char *err, size_t errlen)
{
    bg_model *m = E->m;
    const graph *g = &E->g;
    int neqs = E->neqs, *indeg = E->work, *nodes = E->nodes;
    m->eqs = malloc(sizeof(bg_eq) * (size_t)(neqs + 1));
    if (!m->eqs) return BG_ERR_NOMEM;
    for (int i = 0; i < neqs; i++)
        indeg[i] = 0;
    for (int i = 0; i < neqs; i++)
        if (!E->cut[i])
            for (int k = g->start[i]; k < g->start[i + 1]; k++)
                indeg[g->adj[k]]++;
    int head = 0, tail = 0;
    for (int i = 0; i < neqs; i++)
        if (!indeg[i]) nodes[tail++] = i;
    while (head < tail) {
        int v = nodes[head++];
        m->eqs[m->neqs++] = E->B.eqs[v];
        if (E->cut[v]) continue;
        for (int k = g->start[v]; k < g->start[v + 1]; k++)
            if (--indeg[g->adj[k]] == 0) nodes[tail++] = g->adj[k];
    }
    if (m->neqs != neqs) { /* name an element whose equation was never released */
        int left = 0;
        for (int i = 0; i < neqs; i++)
            if (indeg[i] > 0) {
                left = i;
                break;
            }
        const bg_elem *le = &m->elems[E->B.eqs[left].elem];
        return bg_fail(err, errlen, BG_ERR_CAUSALITY, m, le->line, le->name,
                       "internal: equations still cyclic after choosing break variables (at %s)",
                       m->varname[E->B.eqs[left].var]);
    }
    for (int v = 0; v < E->nv; v++)
        m->var_eq[v] = -1;
    for (int i = 0; i < m->neqs; i++)
        m->var_eq[m->eqs[i].target] = i;
    return 0;
}

int bg_reach(const bg_model *m, int slot, char *reach)
{
    int in[MAXIN], through_derivative = 0;
    memset(reach, 0, (size_t)m->nvars);
    reach[slot] = 1;
    for (int i = 0; i < m->neqs; i++) {
        const bg_eq *q = &m->eqs[i];
        int n = eq_inputs(m, q, in, MAXIN), r = 0;
        for (int j = 0; j < n; j++)
            r |= in[j] >= 0 && reach[in[j]];
        if (r && q->kind == EQ_DERIV) through_derivative = 1;
        reach[q->target] |= (char)r;
    }
    return through_derivative;
}

int bg_needed_equations(const bg_model *m, bg_expr *const *x, int nx, char *need_eq)
{
    int in[MAXIN];
    char *need = calloc((size_t)m->nvars + 1, 1);
    if (!need) return BG_ERR_NOMEM;
    for (int k = 0; k < nx; k++)
        for (int r = 0; r < bg_expr_nrefs(x[k]); r++)
            if (bg_expr_ref(x[k], r, NULL) != BG_REF_CB && bg_expr_slot(x[k], r) >= 0)
                need[bg_expr_slot(x[k], r)] = 1;
    for (int i = m->neqs - 1; i >= 0; i--) { /* sorted: an equation's inputs come before it */
        const bg_eq *q = &m->eqs[i];
        need_eq[i] = need[q->target];
        if (!need_eq[i]) continue;
        int n = eq_inputs(m, q, in, MAXIN);
        if (n >= MAXIN) { /* perhaps more inputs than listed: every equation, to be safe */
            memset(need_eq, 1, (size_t)m->neqs);
            break;
        }
        for (int j = 0; j < n; j++)
            if (in[j] >= 0) need[in[j]] = 1;
    }
    free(need);
    return 0;
}

/* Step 5: which slots have a known time derivative (a derivative-causality storage driven by
 * one without is a second derivative: refused), and which break variables are differential
 * (their derivative reaches an EQ_DERIV equation). */
static int mark_derivatives(eqbuild *E, char *err, size_t errlen)
{
    bg_model *m = E->m;
    int nv = E->nv, rc = 0, in[MAXIN];
    char *dvalid = calloc((size_t)nv + 1, 1), *reach = calloc((size_t)nv + 1, 1);
    if (!dvalid || !reach) rc = BG_ERR_NOMEM;
    if (!rc) {
        for (int s = 0; s < m->nstates; s++)
            dvalid[m->state_var[s]] = 1;
        for (int k = 0; k < m->nbreaks; k++)
            dvalid[m->break_var[k]] = 1;
        for (int k = 0; k < m->ndiscs; k++)
            dvalid[m->discs[k].slot] = 1;
    }
    for (int i = 0; i < m->neqs && !rc; i++) {
        const bg_eq *q = &m->eqs[i];
        int n = eq_inputs(m, q, in, MAXIN), ok = 1;
        for (int k = 0; k < n; k++)
            ok &= in[k] >= 0 && dvalid[in[k]];
        if (q->kind == EQ_DERIV) {
            if (!ok)
                rc = bg_fail(err, errlen, BG_ERR_CAUSALITY, m, m->elems[q->elem].line,
                             m->elems[q->elem].name,
                             "storage in derivative causality driven by another storage in "
                             "derivative causality (second derivative): not supported yet");
            ok = 0;
        }
        dvalid[q->target] = (char)ok;
    }
    for (int k = 0; k < m->nbreaks && !rc; k++)
        m->break_diff[k] = bg_reach(m, m->break_var[k], reach);
    free(dvalid);
    free(reach);
    return rc;
}

static void eqbuild_free(eqbuild *E)
{
    free(E->g.start);
    free(E->g.adj);
    free(E->T.index);
    free(E->T.low);
    free(E->T.onstack);
    free(E->T.stack);
    free(E->T.comp);
    free(E->work);
    free(E->nodes);
    free(E->cut);
    free(E->B.eqs);
}

int bg_build_equations(bg_model *m, char *err, size_t errlen)
{
    eqbuild E;
    memset(&E, 0, sizeof E);
    E.m = m;
    E.B.m = m;
    assign_slots(&E);
    int rc = resolve_references(m, err, errlen);
    if (!rc) rc = collect_equations(&E, err, errlen);
    if (!rc) rc = name_variables(&E);
    if (!rc) rc = index_definitions(&E, err, errlen);
    if (!rc) rc = open_loops(&E);
    if (!rc) rc = make_breaks(&E);
    if (!rc) rc = sort_equations(&E, err, errlen);
    if (!rc) rc = mark_derivatives(&E, err, errlen);
    eqbuild_free(&E);
    return rc;
}

/* The first cb(name) of x without a registered callback, or NULL. */
static const char *unbound_callback(const bg_expr *x)
{
    for (int k = 0; k < bg_expr_nrefs(x); k++) {
        const char *nm;
        if (bg_expr_ref(x, k, &nm) == BG_REF_CB && bg_expr_slot(x, k) < 0) return nm;
    }
    return NULL;
}

int bg_check_callbacks(const bg_model *m, char *err, size_t errlen)
{
    for (int e = 0; e < m->nelems; e++) {
        const bg_elem *el = &m->elems[e];
        const char *nm = unbound_callback(el->par);
        for (int k = 0; !nm && k < el->rows * el->cols; k++)
            nm = unbound_callback(el->mat[k]);
        if (nm)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, el->line, el->name,
                           "cb(%s): no C callback registered as '%s' (bg_model_set_callback "
                           "before bg_model_analyze)",
                           nm, nm);
    }
    for (int k = 0; k < m->nevents; k++) {
        const bg_event *ev = &m->events[k];
        const char *nm = unbound_callback(ev->when);
        for (int a = 0; !nm && a < ev->nact; a++)
            nm = unbound_callback(ev->value[a]);
        if (nm)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, ev->line, "events",
                           "cb(%s): no C callback registered as '%s' (bg_model_set_callback "
                           "before bg_model_analyze)",
                           nm, nm);
    }
    for (int o = 0; o < m->noutputs; o++) {
        const char *nm = unbound_callback(m->outputs[o].x);
        if (nm)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, m->outputs[o].line, "outputs",
                           "cb(%s): no C callback registered as '%s' (bg_model_set_callback "
                           "before bg_model_analyze)",
                           nm, nm);
    }
    return 0;
}
