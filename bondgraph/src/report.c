/* Reports of an analysed bond graph: text or JSON analysis, sorted equations, Graphviz DOT. */
#include "bondgraph/src/bg_internal.h"

#include <stdio.h>
#include <string.h>

static const char *zcp_class_name(bg_zcp_class c)
{
    switch (c) {
    case BG_ZCP_INT_DER:
        return "storage(integral)-storage(derivative)";
    case BG_ZCP_R_R:
        return "resistor-resistor";
    case BG_ZCP_DER_R:
        return "storage(derivative)-resistor";
    case BG_ZCP_DER_DER:
        return "storage(derivative)-storage(derivative)";
    default:
        return "?";
    }
}

static const char *elem_causality(const bg_model *m, int e)
{
    const bg_elem *el = &m->elems[e];
    if (el->unused) return "unconnected";
    switch (el->type) {
    case BG_C:
    case BG_I:
        return el->mixed ? "mixed" : el->derivative ? "derivative" : "integral";
    case BG_R:
        return bg_elem_sets_effort(m, e, el->bonds[0]) ? "resistance" : "conductance";
    default:
        return "";
    }
}

static const char *effort_by(const bg_model *m, int b)
{
    const bg_bond *bd = &m->bonds[b];
    return m->elems[bd->eset == BG_END_FROM ? bd->from : bd->to].name;
}

/* The model name as a JSON string body (names of elements and bonds are identifiers). */
static void json_text(FILE *out, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c < 0x20)
            fprintf(out, "\\u%04x", c);
        else
            fputc(c, out);
    }
}

int bg_model_write_analysis(const bg_model *m, FILE *out, int json)
{
    if (!m || !out) return BG_ERR_ARGUMENT;
    if (!m->analyzed) return BG_ERR_STATE;
    bg_summary s;
    bg_model_summary(m, &s);
    if (!json) {
        fprintf(out, "bond graph %s: %d elements, %d bonds\n\nelements:\n", m->name, m->nelems,
                m->nbonds);
        for (int e = 0; e < m->nelems; e++) {
            const bg_elem *el = &m->elems[e];
            fprintf(out, "  %-12s %-10s %s%s\n", el->name, bg_type_name(el->type),
                    elem_causality(m, e), el->arbitrary ? " (arbitrary)" : "");
        }
        fprintf(out, "\nbonds (effort computed by / causal stroke at):\n");
        for (int b = 0; b < m->nbonds; b++) {
            const bg_bond *bd = &m->bonds[b];
            const char *by = effort_by(m, b);
            fprintf(out, "  %-8s %s -> %s   effort by %s, stroke at %s%s\n", bd->name,
                    m->elems[bd->from].name, m->elems[bd->to].name, by,
                    m->elems[bd->eset == BG_END_FROM ? bd->to : bd->from].name,
                    bd->in_zcp ? "   [on a ZCP]" : "");
        }
        fprintf(out, "\nstates (%d):", m->nstates);
        for (int i = 0; i < m->nstates; i++)
            fprintf(out, " %s", m->varname[m->state_var[i]]);
        fprintf(out, "\nstorage in derivative causality (%d):", m->nderiv);
        for (int e = 0; e < m->nelems; e++)
            if (m->elems[e].derivative) fprintf(out, " %s", m->elems[e].name);
        int ngiven = 0;
        for (int e = 0; e < m->nelems; e++)
            if (m->elems[e].derivative && (m->elems[e].init || m->elems[e].initv)) {
                fprintf(out, "%s %s", ngiven ? "" : "\n  with q0/p0 given:", m->elems[e].name);
                ngiven++;
            }
        if (ngiven)
            fprintf(out, " (not free initial values: they set the start of the loop's break "
                         "variables, or must equal the value the model fixes at t = 0; checked "
                         "when the simulation starts)");
        fprintf(out, "\nzero-order causal paths (%d", m->nzcps);
        int by_class[5] = {0}, sep = 0;
        for (int k = 0; k < m->nzcps; k++)
            if (m->zcps[k].cls >= 1 && m->zcps[k].cls <= 4) by_class[m->zcps[k].cls]++;
        for (int c = 1; c <= 4; c++)
            if (by_class[c]) {
                fprintf(out, "%s class %d: %d", sep ? "," : ";", c, by_class[c]);
                sep = 1;
            }
        fprintf(out, "%s):\n",
                m->zcp_truncated ? ", enumeration stopped at a bound: more exist" : "");
        for (int k = 0; k < m->nzcps; k++) {
            const bg_zcp *z = &m->zcps[k];
            fprintf(out, "  ZCP %d: class %d (%s): %s (%s) .. %s (%s), bonds", k + 1, (int)z->cls,
                    zcp_class_name(z->cls), m->elems[z->end1].name, elem_causality(m, z->end1),
                    m->elems[z->end2].name, elem_causality(m, z->end2));
            for (int j = 0; j < z->nbonds; j++)
                fprintf(out, " %s", m->bonds[z->bonds[j]].name);
            fprintf(out, "\n");
        }
        fprintf(out, "break variables (%d):", m->nbreaks);
        for (int k = 0; k < m->nbreaks; k++)
            fprintf(out, " %s%s", m->varname[m->break_var[k]],
                    m->break_diff[k] ? " (differential)" : "");
        fprintf(out, "\nDAE: %d differential + %d algebraic unknowns\n", s.differential,
                s.algebraic);
        if (s.outward) {
            fprintf(out, "bonds pointing out of R, C or I (law applied as written; see the "
                         "warnings):");
            for (int b = 0; b < m->nbonds; b++)
                if (bg_bond_outward(m, b)) fprintf(out, " %s", m->bonds[b].name);
            fprintf(out, "\n");
        }
        if (s.unconnected) {
            fprintf(out, "unconnected elements (declared without a bond, ignored):");
            for (int e = 0; e < m->nelems; e++)
                if (m->elems[e].unused) fprintf(out, " %s", m->elems[e].name);
            fprintf(out, "\n");
        }
        return ferror(out) ? BG_ERR_IO : 0;
    }
    fprintf(out, "{\"bondgraph\": \"");
    json_text(out, m->name);
    fprintf(out, "\",\n \"elements\": [");
    for (int e = 0; e < m->nelems; e++)
        fprintf(out, "%s{\"name\": \"%s\", \"type\": \"%s\", \"causality\": \"%s\"}", e ? ", " : "",
                m->elems[e].name, bg_type_name(m->elems[e].type), elem_causality(m, e));
    fprintf(out, "],\n \"bonds\": [");
    for (int b = 0; b < m->nbonds; b++)
        fprintf(out,
                "%s{\"name\": \"%s\", \"from\": \"%s\", \"to\": \"%s\", \"effort_by\": \"%s\"}",
                b ? ", " : "", m->bonds[b].name, m->elems[m->bonds[b].from].name,
                m->elems[m->bonds[b].to].name, effort_by(m, b));
    fprintf(out, "],\n \"states\": [");
    for (int i = 0; i < m->nstates; i++)
        fprintf(out, "%s\"%s\"", i ? ", " : "", m->varname[m->state_var[i]]);
    fprintf(out, "],\n \"derivative_causality\": [");
    int first = 1;
    for (int e = 0; e < m->nelems; e++)
        if (m->elems[e].derivative) {
            fprintf(out, "%s\"%s\"", first ? "" : ", ", m->elems[e].name);
            first = 0;
        }
    fprintf(out, "],\n \"zcps\": [");
    for (int k = 0; k < m->nzcps; k++) {
        const bg_zcp *z = &m->zcps[k];
        fprintf(out,
                "%s\n  {\"class\": %d, \"class_name\": \"%s\", \"ends\": [\"%s\", \"%s\"], "
                "\"causality\": [\"%s\", \"%s\"], \"bonds\": [",
                k ? "," : "", (int)z->cls, zcp_class_name(z->cls), m->elems[z->end1].name,
                m->elems[z->end2].name, elem_causality(m, z->end1), elem_causality(m, z->end2));
        for (int j = 0; j < z->nbonds; j++)
            fprintf(out, "%s\"%s\"", j ? ", " : "", m->bonds[z->bonds[j]].name);
        fprintf(out, "]}");
    }
    fprintf(out, "],\n \"zcps_truncated\": %s,\n \"break_variables\": [",
            m->zcp_truncated ? "true" : "false");
    for (int k = 0; k < m->nbreaks; k++)
        fprintf(out, "%s\"%s\"", k ? ", " : "", m->varname[m->break_var[k]]);
    fprintf(out, "],\n \"unconnected\": [");
    first = 1;
    for (int e = 0; e < m->nelems; e++)
        if (m->elems[e].unused) {
            fprintf(out, "%s\"%s\"", first ? "" : ", ", m->elems[e].name);
            first = 0;
        }
    fprintf(out, "],\n \"outward_bonds\": [");
    first = 1;
    for (int b = 0; b < m->nbonds; b++)
        if (bg_bond_outward(m, b)) {
            fprintf(out, "%s\"%s\"", first ? "" : ", ", m->bonds[b].name);
            first = 0;
        }
    fprintf(out, "],\n \"dae\": {\"differential\": %d, \"algebraic\": %d}}\n", s.differential,
            s.algebraic);
    return ferror(out) ? BG_ERR_IO : 0;
}

int bg_model_write_warnings(const bg_model *m, FILE *out)
{
    if (!m || !out) return BG_ERR_ARGUMENT;
    if (!m->analyzed) return BG_ERR_STATE;
    int n = 0;
    for (int b = 0; b < m->nbonds; b++) {
        if (!bg_bond_outward(m, b)) continue;
        const bg_bond *bd = &m->bonds[b];
        const bg_elem *el = &m->elems[bd->from];
        char where[512];
        bg_fail(where, sizeof where, 0, m, bd->line ? bd->line : el->line, el->name, "%s", "");
        fprintf(out,
                "%swarning: bond %s [%s, %s] points out of the %s element; its law is applied "
                "to the bond's e and f as written (power into %s counted negative); write "
                "[%s, %s] for the usual convention\n",
                where, bd->name, el->name, m->elems[bd->to].name, bg_type_name(el->type), el->name,
                m->elems[bd->to].name, el->name);
        n++;
    }
    return ferror(out) ? BG_ERR_IO : n;
}

int bg_model_write_equations(const bg_model *m, FILE *out)
{
    if (!m || !out) return BG_ERR_ARGUMENT;
    if (!m->analyzed) return BG_ERR_STATE;
    fprintf(out, "# %s: sorted causal equations (evaluation order)\n", m->name);
    fprintf(out, "# known: t, states");
    for (int i = 0; i < m->nstates; i++)
        fprintf(out, " %s", m->varname[m->state_var[i]]);
    if (m->nbreaks) fprintf(out, ", break variables");
    for (int k = 0; k < m->nbreaks; k++)
        fprintf(out, " %s", m->varname[m->break_var[k]]);
    fprintf(out, "\n");
    for (int i = 0; i < m->neqs; i++) {
        const bg_eq *q = &m->eqs[i];
        const int *s = m->srcs + q->src0;
        const char *t = m->varname[q->target], *who = m->elems[q->elem].name;
        char line[1024];
        int n = 0;
        switch (q->kind) {
        case EQ_EXPR:
            n = snprintf(line, sizeof line, "%s = %s", t, bg_expr_text(q->par));
            break;
        case EQ_MUL:
            n = snprintf(line, sizeof line, "%s = (%s) * %s", t, bg_expr_text(q->par),
                         m->varname[s[0]]);
            break;
        case EQ_DIV:
            n = snprintf(line, sizeof line, "%s = %s / (%s)", t, m->varname[s[0]],
                         bg_expr_text(q->par));
            break;
        case EQ_COPY:
            n = snprintf(line, sizeof line, "%s = %s", t, m->varname[s[0]]);
            break;
        case EQ_SUM:
            n = snprintf(line, sizeof line, "%s =", t);
            for (int k = 0; k < q->nsrc && n > 0 && (size_t)n < sizeof line; k++)
                n += snprintf(line + n, sizeof line - (size_t)n, " %s %s",
                              m->signs[q->src0 + k] > 0 ? "+" : "-", m->varname[s[k]]);
            break;
        case EQ_DERIV:
            n = snprintf(line, sizeof line, "%s = d/dt %s", t, m->varname[s[0]]);
            break;
        case EQ_LIN:
            n = snprintf(line, sizeof line, "%s =", t);
            for (int k = 0; k < q->nsrc && n > 0 && (size_t)n < sizeof line; k++)
                n += snprintf(line + n, sizeof line - (size_t)n, "%s (%s) * %s", k ? " +" : "",
                              bg_expr_text(m->coefs[q->src0 + k]), m->varname[s[k]]);
            if (!q->nsrc) snprintf(line + n, sizeof line - (size_t)n, " 0");
            break;
        default:
            break;
        }
        (void)n;
        fprintf(out, "%-60s  [%s %s]\n", line, bg_type_name(m->elems[q->elem].type), who);
    }
    fprintf(out, "# differential equations\n");
    for (int i = 0; i < m->nstates; i++)
        fprintf(out, "d/dt %s = %s\n", m->varname[m->state_var[i]], m->varname[m->rate_var[i]]);
    if (m->nbreaks) fprintf(out, "# algebraic constraints (break variables)\n");
    for (int k = 0; k < m->nbreaks; k++)
        fprintf(out, "0 = %s - %s\n", m->varname[m->break_var[k]], m->varname[m->break_tmp[k]]);
    return ferror(out) ? BG_ERR_IO : 0;
}

int bg_model_write_dot(const bg_model *m, FILE *out)
{
    return bg_model_write_dot_options(m, out, 0);
}

int bg_model_write_dot_options(const bg_model *m, FILE *out, int flags)
{
    if (!m || !out) return BG_ERR_ARGUMENT;
    if (!m->analyzed) return BG_ERR_STATE;
    fprintf(out,
            "digraph \"%s\" {\n  rankdir=LR;\n  node [shape=plaintext, fontname=\"Helvetica\"];\n"
            "  edge [fontname=\"Helvetica\", fontsize=9];\n",
            m->name);
    for (int e = 0; e < m->nelems; e++) {
        const bg_elem *el = &m->elems[e];
        if (el->type >= BG_INT) continue;
        const char *c = el->derivative ? ", fontcolor=red" : "";
        if (el->type == BG_ZERO || el->type == BG_ONE)
            fprintf(out, "  \"%s\" [label=\"%s:%s\"%s];\n", el->name, bg_type_name(el->type),
                    el->name, c);
        else
            fprintf(out, "  \"%s\" [label=\"%s:%s\"%s];\n", el->name, bg_type_name(el->type),
                    el->name, c);
    }
    for (int b = 0; b < m->nbonds; b++) {
        const bg_bond *bd = &m->bonds[b];
        int stroke_at_to = bd->eset == BG_END_FROM; /* the stroke is where effort arrives */
        fprintf(out,
                "  \"%s\" -> \"%s\" [label=\"%s%s\", dir=both, arrowhead=\"%s\", "
                "arrowtail=\"%s\"%s];\n",
                m->elems[bd->from].name, m->elems[bd->to].name, bd->name,
                bd->dim > 1 ? " (multibond)" : "", stroke_at_to ? "teelvee" : "lvee",
                stroke_at_to ? "none" : "tee",
                bd->in_zcp ? (bd->dim > 1 ? ", color=red, penwidth=3.5" : ", color=red, penwidth=2")
                : bd->dim > 1 ? ", penwidth=3" /* a multibond: a heavy line */
                              : "");
    }
    for (int e = 0; e < m->nelems && !(flags & BG_DOT_POWER_ONLY); e++) {
        /* signals: blocks and modulations, dashed */
        const bg_elem *el = &m->elems[e];
        if (el->type >= BG_INT)
            fprintf(out, "  \"%s\" [shape=box, label=\"%s:%s\"];\n", el->name,
                    bg_type_name(el->type), el->name);
        for (int k = 0; k < bg_expr_nrefs(el->par); k++) {
            const char *nm;
            int kind = bg_expr_ref(el->par, k, &nm);
            if (kind == BG_REF_CB) continue;
            int src = bg_find_elem(m, nm);
            if (src < 0 && bg_find_bond(m, nm) >= 0) src = m->bonds[bg_find_bond(m, nm)].to;
            if (src >= 0 && src != e)
                fprintf(out, "  \"%s\" -> \"%s\" [style=dashed, arrowhead=normal, color=gray40];\n",
                        m->elems[src].name, el->name);
        }
    }
    fprintf(out,
            "  label=\"%s: red bonds lie on zero-order causal paths; red names are in "
            "derivative causality\";\n}\n",
            m->name);
    return ferror(out) ? BG_ERR_IO : 0;
}
