/* The YAML bond-graph format (docs/bondgraph-format.md), read with libyaml's document API so
 * that every error names the file, the line and the element. */
#include "bondgraph/src/bg_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "yaml/ydoc.h"

typedef struct loader {
    bg_model *m;
    ydoc *doc;
    char *err;
    size_t errlen;
    const char *const *names; /* parameter overrides (may be NULL) */
    const double *values;
    int n;
    int *used; /* which overrides matched a parameter of the file */
    /* inside an include: its own parameter values by the included file's names */
    const char *const *inc_names;
    const double *inc_values;
    int inc_n;
    int *inc_used;
    int is_include, include_outputs;
    int nbond; /* bonds read so far in this file (names of unnamed bonds in an include) */
    int phase; /* of an include: 1 its parameters, discrete variables and elements, 2 its bonds
                * and outputs (0: a whole file) */
} loader;

static int fail(loader *L, const yaml_node_t *n, const char *who, const char *fmt, const char *a)
{
    return bg_fail(L->err, L->errlen, BG_ERR_INPUT, L->m, ydoc_line(n), who, fmt, a ? a : "");
}

/* The YAML reader's sink (ctx: the loader): its errors in loading a file go to the loader's
 * message buffer as bg_fail writes them, naming the model's current file (the include's while
 * an include is read). */
static int to_bg_error(void *ctx, const ydoc_error *e)
{
    static const int code[] = {[YDOC_ERR_INPUT] = BG_ERR_INPUT, [YDOC_ERR_RANGE] = BG_ERR_PARAMETER,
                               [YDOC_ERR_PARSE] = BG_ERR_PARSE, [YDOC_ERR_IO] = BG_ERR_IO,
                               [YDOC_ERR_NOMEM] = BG_ERR_NOMEM};
    const loader *L = ctx;
    return bg_fail(L->err, L->errlen, code[e->kind], L->m, e->line, e->key, "%s", e->message);
}

static const struct {
    const char *name;
    bg_type type;
} types[] = {{"Se", BG_SE},        {"Sf", BG_SF},
             {"MSe", BG_MSE},      {"MSf", BG_MSF},
             {"R", BG_R},          {"C", BG_C},
             {"I", BG_I},          {"TF", BG_TF},
             {"GY", BG_GY},        {"MTF", BG_MTF},
             {"split", BG_SPLIT},
             {"MGY", BG_MGY},      {"0", BG_ZERO},
             {"1", BG_ONE},        {"integrator", BG_INT},
             {"function", BG_FUN}, {"gain", BG_FUN},
             {"sum", BG_FUN},      {"product", BG_FUN}};

static int load_parameters(loader *L, yaml_node_t *n)
{
    if (n->type != YAML_MAPPING_NODE)
        return fail(L, n, "parameters", "must be a mapping {name: value}%s", NULL);
    for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
        yaml_node_t *k = ydoc_node(L->doc, p->key), *v = ydoc_node(L->doc, p->value);
        const char *name = ydoc_text(k), *text = ydoc_text(v);
        if (!name || !text)
            return fail(L, k, "parameters", "each parameter is name: number%s", NULL);
        if (!strcmp(name, "t") || !strcmp(name, "pi"))
            return bg_fail(L->err, L->errlen, BG_ERR_INPUT, L->m, ydoc_line(k), "parameters",
                           "'%s' is reserved (%s) and cannot name a parameter; rename it", name,
                           name[0] == 't' ? "the time t, s" : "the constant pi");
        char msg[200];
        bg_expr *x = bg_expr_parse(text, bg_param_lookup_model, L->m, msg, sizeof msg);
        if (!x || !bg_expr_is_const(x)) {
            int rc =
                bg_fail(L->err, L->errlen, BG_ERR_INPUT, L->m, ydoc_line(v), "parameters",
                        "%s: \"%s\" is not a number or an expression of earlier parameters%s%s",
                        name, text, x ? "" : ": ", x ? "" : msg);
            bg_expr_free(x);
            return rc;
        }
        double val = bg_expr_const_value(x);
        bg_expr_free(x);
        for (int o = 0; o < L->inc_n; o++) /* the include's value replaces the file's */
            if (!strcmp(L->inc_names[o], name)) {
                val = L->inc_values[o];
                L->inc_used[o] = 1;
            }
        char buf[2 * BG_NAME];
        const char *full = bg_scoped_name(L->m, name, buf, sizeof buf);
        if (!full) return fail(L, k, "parameters", "'%s' is replaced by the include", name);
        for (int o = 0; o < L->n; o++) /* an override replaces the file's value */
            if (!strcmp(L->names[o], full)) {
                val = L->values[o];
                L->used[o] = 1;
            }
        if (bg_model_set_parameter(L->m, full, val))
            return fail(L, k, "parameters", "bad parameter name '%s'", full);
    }
    return 0;
}

/* discrete: {name: initial value, ...}: values read as d(name), changed between steps. */
static int load_discrete(loader *L, yaml_node_t *n)
{
    if (n->type != YAML_MAPPING_NODE)
        return fail(L, n, "discrete", "must be a mapping {name: initial value}%s", NULL);
    for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
        yaml_node_t *k = ydoc_node(L->doc, p->key), *v = ydoc_node(L->doc, p->value);
        const char *name = ydoc_text(k), *text = ydoc_text(v);
        if (!name || !text) return fail(L, k, "discrete", "each entry is name: number%s", NULL);
        char msg[200];
        bg_expr *x = bg_expr_parse(text, bg_param_lookup_model, L->m, msg, sizeof msg);
        if (!x || !bg_expr_is_const(x)) {
            bg_expr_free(x);
            return bg_fail(L->err, L->errlen, BG_ERR_INPUT, L->m, ydoc_line(v), "discrete",
                           "%s: \"%s\" is not a number or an expression of parameters", name,
                           text);
        }
        double val = bg_expr_const_value(x);
        bg_expr_free(x);
        L->m->cur_line = ydoc_line(k);
        char buf[2 * BG_NAME];
        if (bg_scope_replaced(L->m, name)) continue; /* the including file's stands in */
        const char *full = bg_scoped_name(L->m, name, buf, sizeof buf);
        int rc = bg_model_add_discrete(L->m, full, val, L->err, L->errlen);
        if (rc < 0) return rc;
    }
    return 0;
}

/* Text of a signal block written as gain/sum/product. */
static int sugar(loader *L, yaml_node_t *map, const char *name, const char *kind, char *out,
                 size_t n)
{
    yaml_node_t *u = NULL, *k = NULL, *signs = NULL;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        const char *key = ydoc_text(ydoc_node(L->doc, p->key));
        if (!key) continue;
        if (!strcmp(key, "u")) u = ydoc_node(L->doc, p->value);
        if (!strcmp(key, "k")) k = ydoc_node(L->doc, p->value);
        if (!strcmp(key, "signs")) signs = ydoc_node(L->doc, p->value);
    }
    if (!u) return fail(L, map, name, "a %s block needs u", kind);
    if (!strcmp(kind, "gain")) {
        if (!k || !ydoc_text(k) || !ydoc_text(u))
            return fail(L, map, name, "a gain needs k and u (scalars)%s", NULL);
        snprintf(out, n, "(%s)*(%s)", ydoc_text(k), ydoc_text(u));
        return 0;
    }
    if (u->type != YAML_SEQUENCE_NODE) return fail(L, u, name, "u of a %s is a list", kind);
    const char *sg = signs ? ydoc_text(signs) : NULL;
    size_t len = 0;
    int i = 0;
    out[0] = 0;
    for (yaml_node_item_t *it = u->data.sequence.items.start; it < u->data.sequence.items.top;
         it++, i++) {
        const char *term = ydoc_text(ydoc_node(L->doc, *it));
        if (!term) return fail(L, u, name, "u entries are expressions%s", NULL);
        char op = !strcmp(kind, "product") ? '*' : (sg && (int)strlen(sg) > i ? sg[i] : '+');
        if (op != '+' && op != '-' && op != '*')
            return fail(L, signs, name, "signs is a string of + and -%s", NULL);
        int w = snprintf(out + len, n - len, "%s(%s)",
                         (i == 0 && op != '-') ? "" : (op == '-' ? "-" : (op == '*' ? "*" : "+")),
                         term);
        if (w < 0 || (size_t)w >= n - len) return fail(L, u, name, "expression too long%s", NULL);
        len += (size_t)w;
    }
    if (!i) return fail(L, u, name, "u is empty%s", NULL);
    return 0;
}

static int load_element(loader *L, yaml_node_t *k, yaml_node_t *v)
{
    const char *name = ydoc_text(k);
    if (!name) return fail(L, k, NULL, "an element name must be a scalar%s", NULL);
    char buf[2 * BG_NAME];
    if (bg_scope_replaced(L->m, name)) return 0; /* left out, or the including file's stands in */
    name = bg_scoped_name(L->m, name, buf, sizeof buf);
    L->m->cur_line = ydoc_line(k);
    if (v->type != YAML_MAPPING_NODE)
        return fail(L, v, name, "an element is a mapping {type: ..., ...}%s", NULL);
    const char *type = NULL;
    for (yaml_node_pair_t *p = v->data.mapping.pairs.start; p < v->data.mapping.pairs.top; p++) {
        const char *key = ydoc_text(ydoc_node(L->doc, p->key));
        if (!key || strcmp(key, "type")) continue;
        yaml_node_t *tn = ydoc_node(L->doc, p->value);
        type = ydoc_text(tn);
        /* YAML 1.1 reads an unquoted 0 or 1 as a number; libyaml hands us the text, but the
         * same file read by any other YAML tool would say "type: 0 (int)": refuse it */
        if (type && tn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
            (!strcmp(type, "0") || !strcmp(type, "1")))
            return fail(L, tn, name,
                        "type: %s without quotes is a number in YAML: write the junction type "
                        "in quotes (type: \"0\" or type: \"1\")",
                        type);
    }
    if (!type) return fail(L, v, name, "missing type%s", NULL);
    int ti = -1;
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (!strcmp(types[i].name, type)) ti = (int)i;
    if (ti < 0)
        return fail(L, v, name,
                    "unknown type '%s' (Se Sf MSe MSf R C I TF GY MTF MGY 0 1 split integrator function "
                    "gain sum product)",
                    type);
    int rc = bg_model_add_element(L->m, name, types[ti].type, L->err, L->errlen);
    if (rc < 0) return rc;
    int is_sugar = !strcmp(type, "gain") || !strcmp(type, "sum") || !strcmp(type, "product");
    if (is_sugar) {
        char text[1024];
        if ((rc = sugar(L, v, name, type, text, sizeof text))) return rc;
        if ((rc = bg_model_set_field(L->m, name, "y", text, L->err, L->errlen))) return rc;
    }
    for (yaml_node_pair_t *p = v->data.mapping.pairs.start; p < v->data.mapping.pairs.top; p++) {
        yaml_node_t *kn = ydoc_node(L->doc, p->key), *vn = ydoc_node(L->doc, p->value);
        const char *key = ydoc_text(kn);
        if (!key) return fail(L, kn, name, "keys are scalars%s", NULL);
        if (!strcmp(key, "type")) continue;
        if (is_sugar && (!strcmp(key, "u") || !strcmp(key, "k") || !strcmp(key, "signs"))) continue;
        L->m->cur_line = ydoc_line(vn);
        const char *text = ydoc_text(vn);
        if (!strcmp(key, "causality")) {
            static const char *const cn[] = {"free", "integral", "derivative", "resistance",
                                             "conductance"};
            int c = -1;
            for (int i = 0; i < 5 && text; i++)
                if (!strcmp(text, cn[i])) c = i;
            if (c < 0)
                return fail(L, vn, name,
                            "causality: integral, derivative, resistance or conductance%s", NULL);
            if ((rc = bg_model_fix_causality(L->m, name, (bg_fixed)c, L->err, L->errlen)))
                return rc;
            continue;
        }
        if (!strcmp(key, "orthogonal")) {
            char okey[BG_NAME + 16];
            int orth;
            snprintf(okey, sizeof okey, "%s.orthogonal", name);
            if ((rc = ydoc_bool(L->doc, vn, okey, &orth))) return rc; /* the scene's booleans */
            bg_model_set_orthogonal(L->m, name, orth);
            continue;
        }
        if (vn->type == YAML_SEQUENCE_NODE) { /* a vector, or a matrix as a list of rows */
            const char *texts[BG_MAXDIM * BG_MAXDIM];
            int rows = 0, cols = -1, nt = 0;
            for (yaml_node_item_t *it = vn->data.sequence.items.start;
                 it < vn->data.sequence.items.top; it++, rows++) {
                yaml_node_t *row = ydoc_node(L->doc, *it);
                if (rows >= BG_MAXDIM) return fail(L, vn, name, "%s: too many rows", key);
                if (row->type == YAML_SEQUENCE_NODE) {
                    int c = 0;
                    for (yaml_node_item_t *jt = row->data.sequence.items.start;
                         jt < row->data.sequence.items.top; jt++, c++) {
                        const char *x = ydoc_text(ydoc_node(L->doc, *jt));
                        if (!x || c >= BG_MAXDIM)
                            return fail(L, row, name,
                                        "%s: matrix entries are numbers or expressions", key);
                        texts[nt++] = x;
                    }
                    if (cols >= 0 && c != cols)
                        return fail(L, row, name, "%s: rows of a matrix have one length", key);
                    if (cols == 0 || c == 0) return fail(L, row, name, "%s: empty row", key);
                    cols = c;
                } else {
                    const char *x = ydoc_text(row);
                    if (!x || cols > 1)
                        return fail(L, row, name, "%s: a list of numbers or of rows", key);
                    texts[nt++] = x;
                    cols = 1;
                }
            }
            if (!rows) return fail(L, vn, name, "%s: empty list", key);
            if ((rc = bg_model_set_matrix(L->m, name, key, rows, cols, texts, L->err, L->errlen)))
                return rc;
            continue;
        }
        if (!text) return fail(L, vn, name, "%s: a number or an expression in quotes", key);
        if ((rc = bg_model_set_field(L->m, name, key, text, L->err, L->errlen))) return rc;
    }
    return 0;
}

static int load_bond(loader *L, yaml_node_t *b)
{
    const char *from = NULL, *to = NULL, *name = NULL, *dim = NULL;
    L->m->cur_line = ydoc_line(b);
    if (b->type == YAML_SEQUENCE_NODE) {
        yaml_node_item_t *it = b->data.sequence.items.start;
        if (b->data.sequence.items.top - it != 2)
            return fail(L, b, "bonds", "a bond is [from, to] or {from: , to: , name: }%s", NULL);
        from = ydoc_text(ydoc_node(L->doc, it[0]));
        to = ydoc_text(ydoc_node(L->doc, it[1]));
    } else if (b->type == YAML_MAPPING_NODE) {
        for (yaml_node_pair_t *p = b->data.mapping.pairs.start; p < b->data.mapping.pairs.top;
             p++) {
            const char *key = ydoc_text(ydoc_node(L->doc, p->key)), *val = ydoc_text(ydoc_node(L->doc, p->value));
            if (!key || !val) return fail(L, b, "bonds", "bond fields are scalars%s", NULL);
            if (!strcmp(key, "from"))
                from = val;
            else if (!strcmp(key, "to"))
                to = val;
            else if (!strcmp(key, "name"))
                name = val;
            else if (!strcmp(key, "dim"))
                dim = val;
            else
                return fail(L, b, "bonds", "unknown bond field '%s' (from, to, name, dim)", key);
        }
    }
    if (!from || !to) return fail(L, b, "bonds", "a bond needs from and to%s", NULL);
    char fb[2 * BG_NAME], tb[2 * BG_NAME], nb[2 * BG_NAME], auto_name[32];
    L->nbond++;
    if (L->m->scope.active) {
        from = bg_scoped_name(L->m, from, fb, sizeof fb);
        to = bg_scoped_name(L->m, to, tb, sizeof tb);
        if (!from || !to) return 0; /* to an element the include leaves out */
        if (!name) { /* the included file's own b<k>, prefixed */
            snprintf(auto_name, sizeof auto_name, "b%d", L->nbond);
            name = auto_name;
        }
        name = bg_scoped_name(L->m, name, nb, sizeof nb);
        if (!name) return fail(L, b, "bonds", "a bond cannot be left out by name%s", NULL);
    }
    int rc = bg_model_add_bond(L->m, from, to, name, L->err, L->errlen);
    if (rc < 0) return rc;
    if (dim) {
        char *end;
        long n = strtol(dim, &end, 10);
        if (*end || n < 1 || n > BG_MAXDIM || bg_model_set_bond_dim(L->m, rc, (int)n))
            return fail(L, b, "bonds", "dim is an integer from 1 to 16 (got %s)", dim);
    }
    return 0;
}

static int load_doc(loader *L, yaml_node_t *root);

/* events: [{when: expr, direction: up|down|both, initially: true|false,
 *           set: {discrete: expr, ...}, reset: {element: expr, "element[k]": expr, ...}}] */
static int load_events(loader *L, yaml_node_t *n)
{
    if (n->type != YAML_SEQUENCE_NODE) return fail(L, n, "events", "events is a list%s", NULL);
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
         it++) {
        yaml_node_t *e = ydoc_node(L->doc, *it);
        L->m->cur_line = ydoc_line(e);
        if (e->type != YAML_MAPPING_NODE)
            return fail(L, e, "events", "an event is {when: , direction: , set: , reset: }%s",
                        NULL);
        const char *when = NULL;
        int dir = 0, initially = 0;
        yaml_node_t *acts[2] = {NULL, NULL}; /* set, reset */
        for (yaml_node_pair_t *p = e->data.mapping.pairs.start; p < e->data.mapping.pairs.top;
             p++) {
            const char *key = ydoc_text(ydoc_node(L->doc, p->key));
            yaml_node_t *v = ydoc_node(L->doc, p->value);
            const char *val = ydoc_text(v);
            if (!key) return fail(L, e, "events", "keys are scalars%s", NULL);
            if (!strcmp(key, "when")) {
                when = val;
            } else if (!strcmp(key, "direction")) {
                if (val && !strcmp(val, "up"))
                    dir = 1;
                else if (val && !strcmp(val, "down"))
                    dir = -1;
                else if (val && !strcmp(val, "both"))
                    dir = 0;
                else
                    return fail(L, v, "events", "direction: up, down or both%s", NULL);
            } else if (!strcmp(key, "initially")) {
                int rc = ydoc_bool(L->doc, v, "events.initially", &initially);
                if (rc) return rc;
            } else if (!strcmp(key, "set") || !strcmp(key, "reset")) {
                if (v->type != YAML_MAPPING_NODE)
                    return fail(L, v, "events", "%s: a mapping {name: expression}", key);
                acts[key[0] == 'r'] = v;
            } else {
                return fail(L, v, "events",
                            "unknown field '%s' (when, direction, initially, set, reset)", key);
            }
        }
        if (!when) return fail(L, e, "events", "an event needs when%s", NULL);
        int k = bg_model_add_event(L->m, when, dir, initially, L->err, L->errlen);
        if (k < 0) return k;
        for (int r = 0; r < 2; r++)
            for (yaml_node_pair_t *p = acts[r] ? acts[r]->data.mapping.pairs.start : NULL;
                 acts[r] && p < acts[r]->data.mapping.pairs.top; p++) {
                const char *target = ydoc_text(ydoc_node(L->doc, p->key)), *text = ydoc_text(ydoc_node(L->doc, p->value));
                if (!target || !text)
                    return fail(L, acts[r], "events", "name: expression%s", NULL);
                char name[BG_NAME];
                int comp = 0;
                const char *br = strchr(target, '[');
                snprintf(name, sizeof name, "%.*s", br ? (int)(br - target) : (int)strlen(target),
                         target);
                if (br) comp = atoi(br + 1) - 1;
                L->m->cur_line = ydoc_line(ydoc_node(L->doc, p->key));
                int rc = bg_model_event_action(L->m, k, name, comp, text, L->err, L->errlen);
                if (rc) return rc;
            }
    }
    return 0;
}

/* Null in YAML: ~, null or nothing. */
static int is_null(const yaml_node_t *n)
{
    const char *s = ydoc_text(n);
    return s && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
           (!s[0] || !strcmp(s, "~") || !strcmp(s, "null"));
}

#define MAXINC 64

/* One include entry: {file: F, prefix: P, parameters: {name: value}, replace: {name: name or ~},
 * outputs: true|false}. The included file's parameters, discrete variables, elements and bonds
 * join the model with the prefix; replace maps its names to the including file's (~ leaves an
 * element out, with its bonds); parameters override its values (expressions of the including
 * file's parameters). */
static int load_include(loader *L, yaml_node_t *e, int phase)
{
    if (e->type != YAML_MAPPING_NODE)
        return fail(L, e, "include", "an include is {file: , prefix: , parameters: , replace: }%s",
                    NULL);
    const char *file = NULL, *prefix = "";
    yaml_node_t *pars = NULL, *repl = NULL;
    int outputs = 0;
    for (yaml_node_pair_t *p = e->data.mapping.pairs.start; p < e->data.mapping.pairs.top; p++) {
        const char *key = ydoc_text(ydoc_node(L->doc, p->key));
        yaml_node_t *v = ydoc_node(L->doc, p->value);
        if (!key) return fail(L, e, "include", "keys are scalars%s", NULL);
        if (!strcmp(key, "file"))
            file = ydoc_text(v);
        else if (!strcmp(key, "prefix"))
            prefix = ydoc_text(v) ? ydoc_text(v) : "";
        else if (!strcmp(key, "parameters"))
            pars = v;
        else if (!strcmp(key, "replace"))
            repl = v;
        else if (!strcmp(key, "outputs")) {
            int rc = ydoc_bool(L->doc, v, "include.outputs", &outputs);
            if (rc) return rc;
        }
        else
            return fail(L, v, "include",
                        "unknown field '%s' (file, prefix, parameters, replace, outputs)", key);
    }
    if (!file) return fail(L, e, "include", "an include needs its file%s", NULL);
    if (strlen(prefix) >= BG_NAME / 2) return fail(L, e, "include", "prefix too long%s", NULL);
    /* its parameter values, in the including file's terms */
    const char *inames[MAXINC], *from[MAXINC], *to[MAXINC];
    double ivalues[MAXINC];
    int ni = 0, nr = 0, iused[MAXINC] = {0};
    if (pars && pars->type == YAML_MAPPING_NODE)
        for (yaml_node_pair_t *p = pars->data.mapping.pairs.start;
             p < pars->data.mapping.pairs.top && ni < MAXINC; p++) {
            yaml_node_t *v = ydoc_node(L->doc, p->value);
            const char *name = ydoc_text(ydoc_node(L->doc, p->key)), *text = ydoc_text(v);
            char msg[200];
            bg_expr *x = text ? bg_expr_parse(text, bg_param_lookup_model, L->m, msg, sizeof msg)
                              : NULL;
            if (!name || !x || !bg_expr_is_const(x)) {
                bg_expr_free(x);
                return fail(L, v, "include", "parameters: %s is not a number or an expression of "
                            "parameters", name ? name : "?");
            }
            inames[ni] = name;
            ivalues[ni++] = bg_expr_const_value(x);
            bg_expr_free(x);
        }
    else if (pars)
        return fail(L, pars, "include", "parameters: a mapping {name: value}%s", NULL);
    if (repl && repl->type == YAML_MAPPING_NODE)
        for (yaml_node_pair_t *p = repl->data.mapping.pairs.start;
             p < repl->data.mapping.pairs.top && nr < MAXINC; p++) {
            yaml_node_t *v = ydoc_node(L->doc, p->value);
            from[nr] = ydoc_text(ydoc_node(L->doc, p->key));
            to[nr] = is_null(v) ? NULL : ydoc_text(v);
            if (!from[nr] || (!to[nr] && !is_null(v)))
                return fail(L, v, "include", "replace: name: name (or ~ to leave it out)%s", NULL);
            nr++;
        }
    else if (repl)
        return fail(L, repl, "include", "replace: a mapping {name: name or ~}%s", NULL);
    /* the file, next to the including one */
    char path[sizeof L->m->file];
    const char *slash = strrchr(L->m->file, '/');
    int w = (file[0] == '/' || !slash)
                ? snprintf(path, sizeof path, "%s", file)
                : snprintf(path, sizeof path, "%.*s/%s", (int)(slash - L->m->file), L->m->file,
                           file);
    if (w < 0 || (size_t)w >= sizeof path)
        return fail(L, e, "include", "the path of %s is too long", file);
    FILE *f = fopen(path, "rb");
    if (!f) return fail(L, e, "include", "cannot open %s", path);
    char outer_file[sizeof L->m->file];
    memcpy(outer_file, L->m->file, sizeof outer_file);
    memcpy(L->m->file, path, sizeof path); /* its errors, of syntax too, name its own file */
    ydoc doc;
    int rc = ydoc_load_stream(&doc, path, f, (ydoc_sink){to_bg_error, L});
    fclose(f);
    if (rc) {
        memcpy(L->m->file, outer_file, sizeof outer_file);
        ydoc_free(&doc);
        return rc;
    }
    loader I = *L;
    I.doc = &doc;
    I.inc_names = inames;
    I.inc_values = ivalues;
    I.inc_n = ni;
    I.inc_used = iused;
    I.is_include = 1;
    I.include_outputs = outputs;
    I.nbond = 0;
    I.phase = phase;
    bg_scope *sc = &L->m->scope, outer = *sc; /* an include inside an include: nested */
    sc->active = 1;
    snprintf(sc->prefix, sizeof sc->prefix, "%s", prefix);
    snprintf(sc->full_prefix, sizeof sc->full_prefix, "%.31s%.31s",
             outer.active ? outer.full_prefix : "", prefix);
    sc->from = from;
    sc->to = to;
    sc->n = nr;
    sc->depth = outer.depth + 1;
    sc->parent = outer.active ? &outer : NULL;
    rc = load_doc(&I, ydoc_root(&doc));
    *sc = outer;
    memcpy(L->m->file, outer_file, sizeof outer_file);
    ydoc_free(&doc);
    for (int o = 0; o < ni && !rc && phase == 1; o++)
        if (!iused[o])
            rc = fail(L, pars, "include", "parameters: %s is not a parameter of the included file",
                      inames[o]);
    return rc;
}

static int load_includes(loader *L, yaml_node_t *n, int phase)
{
    if (n->type != YAML_SEQUENCE_NODE) return fail(L, n, "include", "include is a list%s", NULL);
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top;
         it++) {
        int rc = load_include(L, ydoc_node(L->doc, *it), phase);
        if (rc) return rc;
    }
    return 0;
}

static int load_doc(loader *L, yaml_node_t *root)
{
    if (!root || root->type != YAML_MAPPING_NODE)
        return fail(L, root, NULL,
                    "a bond-graph file is a mapping with bondgraph, elements, bonds%s", NULL);
    static const char *const order[] = {"bondgraph", "parameters", "elements", "bonds",
                                        "outputs",   "discrete",   "include",  "events"};
    yaml_node_t *sect[8] = {0};
    for (yaml_node_pair_t *p = root->data.mapping.pairs.start; p < root->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = ydoc_node(L->doc, p->key);
        const char *key = ydoc_text(k);
        int found = -1;
        for (int i = 0; i < 8 && key; i++)
            if (!strcmp(key, order[i])) found = i;
        if (found < 0)
            return fail(L, k, NULL,
                        "unknown key '%s' (bondgraph, parameters, discrete, elements, include, "
                        "bonds, events, outputs)",
                        key ? key : "?");
        if (found == 6 && L->m->scope.depth >= 4)
            return fail(L, k, NULL, "includes nested more than 4 deep (a file including "
                                    "itself?)%s", NULL);
        sect[found] = ydoc_node(L->doc, p->value);
    }
    int rc;
    if (sect[0] && ydoc_text(sect[0]) && !L->is_include)
        snprintf(L->m->name, sizeof L->m->name, "%s", ydoc_text(sect[0]));
    if (L->phase != 2) {
        if (sect[1] && (rc = load_parameters(L, sect[1]))) return rc;
        if (sect[5] && (rc = load_discrete(L, sect[5]))) return rc;
        if (!sect[2] || sect[2]->type != YAML_MAPPING_NODE)
            return fail(L, sect[2] ? sect[2] : root, "elements", "elements must be a mapping%s",
                        NULL);
        for (yaml_node_pair_t *p = sect[2]->data.mapping.pairs.start;
             p < sect[2]->data.mapping.pairs.top; p++)
            if ((rc = load_element(L, ydoc_node(L->doc, p->key), ydoc_node(L->doc, p->value)))) return rc;
        /* the included elements exist before any bond is read, their bonds come after this
         * file's (so that its unnamed bonds keep their numbers b1, b2, ...) */
        if (sect[6] && (rc = load_includes(L, sect[6], 1))) return rc;
    }
    if (L->phase == 1) return 0;
    if (!sect[3] || sect[3]->type != YAML_SEQUENCE_NODE)
        return fail(L, sect[3] ? sect[3] : root, "bonds", "bonds must be a list%s", NULL);
    for (yaml_node_item_t *it = sect[3]->data.sequence.items.start;
         it < sect[3]->data.sequence.items.top; it++)
        if ((rc = load_bond(L, ydoc_node(L->doc, *it)))) return rc;
    if (sect[6] && (rc = load_includes(L, sect[6], 2))) return rc;
    if (sect[7] && (rc = load_events(L, sect[7]))) return rc;
    if (sect[4] && (!L->is_include || L->include_outputs)) {
        if (sect[4]->type != YAML_SEQUENCE_NODE)
            return fail(L, sect[4], "outputs", "outputs must be a list%s", NULL);
        for (yaml_node_item_t *it = sect[4]->data.sequence.items.start;
             it < sect[4]->data.sequence.items.top; it++) {
            yaml_node_t *o = ydoc_node(L->doc, *it);
            L->m->cur_line = ydoc_line(o);
            if (o->type == YAML_MAPPING_NODE) { /* {column: expression, ...} */
                for (yaml_node_pair_t *p = o->data.mapping.pairs.start;
                     p < o->data.mapping.pairs.top; p++) {
                    const char *name = ydoc_text(ydoc_node(L->doc, p->key)), *text = ydoc_text(ydoc_node(L->doc, p->value));
                    if (!name || !text)
                        return fail(L, o, "outputs", "a named output is column: expression%s",
                                    NULL);
                    if ((rc = bg_model_add_named_output(L->m, name, text, L->err, L->errlen)) < 0)
                        return rc;
                }
                continue;
            }
            if (!ydoc_text(o)) return fail(L, o, "outputs", "an output is an expression%s", NULL);
            if ((rc = bg_model_add_output(L->m, ydoc_text(o), L->err, L->errlen)) < 0) return rc;
        }
    }
    return 0;
}

bg_model *bg_model_load(const char *path, char *err, size_t errlen)
{
    return bg_model_load_with(path, NULL, NULL, 0, err, errlen);
}

bg_model *bg_model_load_with(const char *path, const char *const *names, const double *values,
                             int n, char *err, size_t errlen)
{
    if (!path || n < 0 || (n > 0 && (!names || !values))) return NULL;
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err && errlen) snprintf(err, errlen, "%s: cannot open", path);
        return NULL;
    }
    bg_model *m = bg_model_create(NULL);
    if (!m) {
        fclose(f);
        return NULL;
    }
    snprintf(m->file, sizeof m->file, "%s", path);
    ydoc doc;
    loader L = {m, &doc, err, errlen, names, values, n, NULL, NULL, NULL, 0, NULL, 0, 0, 0, 0};
    int rc = ydoc_load_stream(&doc, m->file, f, (ydoc_sink){to_bg_error, &L});
    fclose(f);
    if (!rc) {
        int *used = calloc((size_t)n + 1, sizeof(int)); /* which overrides the file has */
        L.used = used;
        rc = used ? load_doc(&L, ydoc_root(&doc))
                  : bg_fail(err, errlen, BG_ERR_NOMEM, m, 0, NULL, "out of memory");
        for (int o = 0; o < n && !rc; o++)
            if (!used[o])
                rc = bg_fail(err, errlen, BG_ERR_INPUT, m, 0, "parameters",
                             "no parameter '%s' in the file to override", names[o]);
        free(used);
    }
    m->cur_line = 0;
    ydoc_free(&doc);
    if (rc) {
        bg_model_destroy(m);
        return NULL;
    }
    return m;
}
