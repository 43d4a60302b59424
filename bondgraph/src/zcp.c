/* Zero-order causal paths. A causal path runs from the output variable of one element port
 * (R, C or I) through the junction structure (0, 1, TF, GY, MTF, MGY), following the causal
 * equations, to the input variable of another port; in the junction structure every such
 * path has a return path on the same bonds, so the pair forms a loop. It is of zero order
 * when the loop holds no net integration: between two resistors, between a storage element
 * in integral and one in derivative causality, between a storage element in derivative
 * causality and a resistor, or between two in derivative causality. Every simple path is
 * enumerated (bounded, see MAXZCP) and classified. */
#include "bondgraph/src/bg_internal.h"

#include <stdlib.h>
#include <string.h>

#define MAXZCP 1000
#define MAXPATHS_PER_PAIR 16
#define MAXVISITS 2000000L /* depth-first steps in all: bounds the time on large graphs */

typedef struct zctx {
    bg_model *m;
    int *start, *adj; /* junction-structure consumers of each variable: target slots */
    int *port_of_in;  /* element whose input variable is this slot, or -1 */
    int *bond_of_in;  /* and the port (bond) */
    int src_bond;     /* port the search starts from */
    char *onpath;
    int *path;
    int depth;
    int src;         /* element the search starts from */
    int *pair_count; /* paths found per end element from this source */
    long visits;
    int failed;
} zctx;

static int is_js(bg_type t)
{
    return t == BG_ZERO || t == BG_ONE || t == BG_TF || t == BG_GY || t == BG_MTF || t == BG_MGY ||
           t == BG_SPLIT;
}

/* Role of port b of element e: 0 storage in integral causality, 1 in derivative causality,
 * 2 resistor, -1 other (a field's ports may differ). */
static int role(const bg_model *m, int e, int b)
{
    const bg_elem *el = &m->elems[e];
    if (el->unused) return -1;
    if (el->type == BG_R) return 2;
    if (el->type == BG_C || el->type == BG_I) return bg_port_is_derivative(m, e, b);
    return -1;
}

static int classify(int a, int b)
{
    if (a > b) {
        int t = a;
        a = b;
        b = t;
    }
    if (a == 0 && b == 1) return BG_ZCP_INT_DER;
    if (a == 2 && b == 2) return BG_ZCP_R_R;
    if (a == 1 && b == 2) return BG_ZCP_DER_R;
    if (a == 1 && b == 1) return BG_ZCP_DER_DER;
    return 0;
}

static void record(zctx *Z, int end, int end_bond)
{
    bg_model *m = Z->m;
    int cls = classify(role(m, Z->src, Z->src_bond), role(m, end, end_bond));
    if (!cls) return;
    if (m->nzcps >= MAXZCP || Z->pair_count[end] >= MAXPATHS_PER_PAIR) {
        m->zcp_truncated = 1;
        return;
    }
    Z->pair_count[end]++;
    bg_zcp *n = realloc(m->zcps, sizeof *n * (size_t)(m->nzcps + 1));
    if (!n) {
        Z->failed = 1;
        return;
    }
    m->zcps = n;
    bg_zcp *z = &m->zcps[m->nzcps];
    z->cls = (bg_zcp_class)cls;
    z->end1 = Z->src;
    z->end2 = end;
    z->bonds = malloc(sizeof(int) * (size_t)(Z->depth + 1));
    if (!z->bonds) {
        Z->failed = 1;
        return;
    }
    z->nbonds = 0;
    for (int k = 0; k < Z->depth; k++) { /* bonds of the variables along the path */
        int b = m->var_bond[Z->path[k]];
        if (b < 0) continue;
        if (z->nbonds && z->bonds[z->nbonds - 1] == b) continue;
        z->bonds[z->nbonds++] = b;
    }
    /* a multibond path appears once per component: keep one */
    for (int k = 0; k < m->nzcps; k++) {
        const bg_zcp *o = &m->zcps[k];
        if (o->end1 == z->end1 && o->end2 == z->end2 && o->nbonds == z->nbonds &&
            !memcmp(o->bonds, z->bonds, sizeof(int) * (size_t)z->nbonds)) {
            free(z->bonds);
            Z->pair_count[end]--;
            return;
        }
    }
    for (int k = 0; k < z->nbonds; k++)
        m->bonds[z->bonds[k]].in_zcp = 1;
    m->nzcps++;
}

static void dfs(zctx *Z, int v)
{
    if (Z->failed) return;
    if (++Z->visits > MAXVISITS) {
        Z->m->zcp_truncated = 1;
        return;
    }
    Z->onpath[v] = 1;
    Z->path[Z->depth++] = v;
    int end = Z->port_of_in[v];
    /* each unordered pair of ports once (two ports of one field count as a pair) */
    if (end >= 0 && (end > Z->src || (end == Z->src && Z->bond_of_in[v] > Z->src_bond)))
        record(Z, end, Z->bond_of_in[v]);
    for (int k = Z->start[v]; k < Z->start[v + 1]; k++) {
        int w = Z->adj[k];
        if (!Z->onpath[w]) dfs(Z, w);
    }
    Z->depth--;
    Z->onpath[v] = 0;
}

int bg_find_zcps(bg_model *m, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    int nv = m->nvars, rc = 0;
    zctx Z = {0};
    Z.m = m;
    Z.start = calloc((size_t)nv + 1, sizeof(int));
    Z.port_of_in = malloc(sizeof(int) * (size_t)nv);
    Z.bond_of_in = malloc(sizeof(int) * (size_t)nv);
    Z.onpath = calloc((size_t)nv, 1);
    Z.path = malloc(sizeof(int) * (size_t)nv);
    Z.pair_count = calloc((size_t)m->nelems, sizeof(int));
    int nedges = 0;
    for (int i = 0; i < m->neqs; i++)
        if (is_js(m->elems[m->eqs[i].elem].type)) nedges += m->eqs[i].nsrc;
    Z.adj = malloc(sizeof(int) * (size_t)(nedges + 1));
    int *cnt = calloc((size_t)nv + 1, sizeof(int));
    if (!Z.start || !Z.port_of_in || !Z.bond_of_in || !Z.onpath || !Z.path || !Z.pair_count ||
        !Z.adj || !cnt) {
        rc = BG_ERR_NOMEM;
        goto done;
    }
    for (int b = 0; b < m->nbonds; b++)
        m->bonds[b].in_zcp = 0;
    m->zcp_truncated = 0;
    for (int i = 0; i < m->neqs; i++) {
        const bg_eq *q = &m->eqs[i];
        if (!is_js(m->elems[q->elem].type)) continue;
        for (int k = 0; k < q->nsrc; k++)
            cnt[m->srcs[q->src0 + k]]++;
    }
    for (int v = 0; v < nv; v++)
        Z.start[v + 1] = Z.start[v] + cnt[v];
    memset(cnt, 0, sizeof(int) * (size_t)nv);
    for (int i = 0; i < m->neqs; i++) {
        const bg_eq *q = &m->eqs[i];
        if (!is_js(m->elems[q->elem].type)) continue;
        for (int k = 0; k < q->nsrc; k++) {
            int s = m->srcs[q->src0 + k];
            Z.adj[Z.start[s] + cnt[s]++] = q->var;
        }
    }
    for (int v = 0; v < nv; v++)
        Z.port_of_in[v] = Z.bond_of_in[v] = -1;
    for (int e = 0; e < m->nelems; e++) {
        const bg_elem *el = &m->elems[e];
        for (int k = 0; k < el->nbonds; k++) {
            int b = el->bonds[k];
            if (role(m, e, b) < 0) continue;
            int sets = bg_elem_sets_effort(m, e, b);
            for (int c = 0; c < m->bonds[b].dim; c++) {
                int v = (sets ? m->bonds[b].f_var : m->bonds[b].e_var) + c;
                Z.port_of_in[v] = e;
                Z.bond_of_in[v] = b;
            }
        }
    }
    for (int e = 0; e < m->nelems && !Z.failed; e++) {
        const bg_elem *el = &m->elems[e];
        memset(Z.pair_count, 0, sizeof(int) * (size_t)m->nelems);
        for (int k = 0; k < el->nbonds; k++) {
            int b = el->bonds[k];
            if (role(m, e, b) < 0) continue;
            int out = bg_elem_sets_effort(m, e, b) ? m->bonds[b].e_var : m->bonds[b].f_var;
            Z.src = e;
            Z.src_bond = b;
            for (int c = 0; c < m->bonds[b].dim; c++)
                dfs(&Z, out + c);
        }
    }
    if (Z.failed) rc = BG_ERR_NOMEM;
done:
    free(Z.start);
    free(Z.adj);
    free(Z.port_of_in);
    free(Z.bond_of_in);
    free(Z.onpath);
    free(Z.path);
    free(Z.pair_count);
    free(cnt);
    return rc;
}
