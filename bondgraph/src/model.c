/* Building a bond-graph model: parameters, elements, fields, bonds, outputs, callbacks. */
#include "bondgraph/src/bg_internal.h"
#include "bondgraph/src/vexpr.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const type_names[BG_NTYPES] = {"Se",  "Sf", "MSe", "MSf",        "R",
                                                  "C",   "I",  "TF",  "GY",         "MTF",
                                                  "MGY", "0",  "1",   "split",      "integrator",
                                                  "function"};

const char *bg_type_name(bg_type t)
{
    return (t >= 0 && t < BG_NTYPES) ? type_names[t] : "?";
}

const char *bg_status_name(int s)
{
    switch (s) {
    case BG_OK:
        return "BG_OK";
    case BG_ERR_ARGUMENT:
        return "BG_ERR_ARGUMENT";
    case BG_ERR_NOMEM:
        return "BG_ERR_NOMEM";
    case BG_ERR_IO:
        return "BG_ERR_IO";
    case BG_ERR_PARSE:
        return "BG_ERR_PARSE";
    case BG_ERR_INPUT:
        return "BG_ERR_INPUT";
    case BG_ERR_PARAMETER:
        return "BG_ERR_PARAMETER";
    case BG_ERR_SOLVER:
        return "BG_ERR_SOLVER";
    case BG_ERR_CALLBACK:
        return "BG_ERR_CALLBACK";
    case BG_ERR_STATE:
        return "BG_ERR_STATE";
    case BG_ERR_CAUSALITY:
        return "BG_ERR_CAUSALITY";
    default:
        return "BG_UNKNOWN";
    }
}

int bg_fail(char *err, size_t errlen, int code, const bg_model *m, int line, const char *element,
            const char *fmt, ...)
{
    if (!err || !errlen) return code;
    size_t n = 0;
    int w;
    if (m && m->file[0]) {
        w = line > 0 ? snprintf(err, errlen, "%s:%d: ", m->file, line)
                     : snprintf(err, errlen, "%s: ", m->file);
        n = (w > 0 && (size_t)w < errlen) ? (size_t)w : errlen - 1;
    }
    if (element && element[0] && n < errlen - 1) {
        w = snprintf(err + n, errlen - n, "%s: ", element);
        n += (w > 0 && (size_t)w < errlen - n) ? (size_t)w : errlen - 1 - n;
    }
    if (n < errlen - 1) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err + n, errlen - n, fmt, ap);
        va_end(ap);
    }
    return code;
}

static void free_mat(bg_expr **v, int n);

static int grow(void **p, int *cap, int need, size_t size)
{
    if (need <= *cap) return 0;
    int c = *cap ? *cap : 8;
    while (c < need)
        c *= 2;
    void *n = realloc(*p, (size_t)c * size);
    if (!n) return -1;
    *p = n;
    *cap = c;
    return 0;
}

bg_model *bg_model_create(const char *name)
{
    bg_model *m = calloc(1, sizeof *m);
    if (m && name) snprintf(m->name, sizeof m->name, "%s", name);
    return m;
}

void bg_model_destroy(bg_model *m)
{
    if (!m) return;
    bg_clear_analysis(m);
    free(m->ext_y0);
    for (int i = 0; i < m->nelems; i++) {
        bg_expr_free(m->elems[i].par);
        bg_expr_free(m->elems[i].init);
        free_mat(m->elems[i].mat, m->elems[i].rows * m->elems[i].cols);
        free_mat(m->elems[i].initv, m->elems[i].ninit);
        free(m->elems[i].bonds);
    }
    for (int i = 0; i < m->noutputs; i++)
        bg_expr_free(m->outputs[i].x);
    free(m->elems);
    free(m->bonds);
    free(m->outputs);
    free(m->params);
    free(m->cbs);
    free(m->discs);
    for (int k = 0; k < m->nevents; k++) {
        bg_expr_free(m->events[k].when);
        for (int a = 0; a < m->events[k].nact; a++)
            bg_expr_free(m->events[k].value[a]);
    }
    free(m->events);
    free(m);
}

/* A name of the file of scope s in the model's terms: replaced (a name of the including file)
 * or prefixed, then through the including file's own scope; NULL when left out. */
static const char *scope_name(const bg_scope *s, const char *name, char *buf, size_t n)
{
    if (!s || !s->active || !name) return name;
    const char *mid = NULL;
    char tmp[2 * BG_NAME];
    int replaced = 0;
    for (int k = 0; k < s->n && !replaced; k++)
        if (!strcmp(s->from[k], name)) {
            mid = s->to[k];
            replaced = 1;
        }
    if (!replaced) {
        snprintf(tmp, sizeof tmp, "%.63s%.63s", s->prefix, name);
        mid = tmp;
    }
    if (!mid) return NULL;
    if (!s->parent) {
        if (mid != buf) snprintf(buf, n, "%s", mid);
        return buf;
    }
    char up[2 * BG_NAME];
    snprintf(up, sizeof up, "%s", mid);
    return scope_name(s->parent, up, buf, n);
}

const char *bg_scoped_name(const bg_model *m, const char *name, char *buf, size_t n)
{
    return m->scope.active ? scope_name(&m->scope, name, buf, n) : name;
}

/* Nonzero when the file of scope s, or one including it, replaces name. */
static int scope_replaced(const bg_scope *s, const char *name)
{
    if (!s || !s->active) return 0;
    for (int k = 0; k < s->n; k++)
        if (!strcmp(s->from[k], name)) return 1;
    char mid[2 * BG_NAME];
    snprintf(mid, sizeof mid, "%.63s%.63s", s->prefix, name);
    return scope_replaced(s->parent, mid);
}

int bg_scope_replaced(const bg_model *m, const char *name)
{
    return scope_replaced(&m->scope, name);
}

/* Inside an include, the references of x are renamed to the model's names. Returns 0 or
 * BG_ERR_INPUT (a reference to an element the include leaves out). */
static int scope_expr(bg_model *m, bg_expr *x, const char *who, char *err, size_t errlen)
{
    if (!m->scope.active) return 0;
    for (int k = 0; k < bg_expr_nrefs(x); k++) {
        const char *nm;
        bg_expr_ref(x, k, &nm);
        char buf[2 * BG_NAME];
        const char *to = bg_scoped_name(m, nm, buf, sizeof buf);
        if (!to)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, who,
                           "refers to %s, which the include leaves out", nm);
        if (strlen(to) >= BG_NAME)
            return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, who,
                           "%s: name too long with the include's prefix", nm);
        bg_expr_rename_ref(x, k, to);
    }
    return 0;
}

int bg_param_lookup_model(void *ctx, const char *name, double *value)
{
    const bg_model *m = ctx;
    char buf[2 * BG_NAME];
    if (m->scope.active) name = bg_scoped_name(m, name, buf, sizeof buf); /* its own only */
    if (!name) return 0;
    for (int i = 0; i < m->nparams; i++)
        if (!strcmp(m->params[i].name, name)) {
            *value = m->params[i].value;
            return 1;
        }
    return 0;
}

int bg_model_set_parameter(bg_model *m, const char *name, double value)
{
    if (!m || !name || !name[0] || strlen(name) >= BG_NAME) return BG_ERR_ARGUMENT;
    if (!strcmp(name, "t") || !strcmp(name, "pi")) return BG_ERR_INPUT; /* would be shadowed */
    for (int i = 0; i < m->nparams; i++)
        if (!strcmp(m->params[i].name, name)) {
            m->params[i].value = value;
            return 0;
        }
    if (grow((void **)&m->params, &m->capparams, m->nparams + 1, sizeof *m->params))
        return BG_ERR_NOMEM;
    bg_param *p = &m->params[m->nparams++];
    snprintf(p->name, sizeof p->name, "%s", name);
    p->value = value;
    return 0;
}

int bg_find_elem(const bg_model *m, const char *name)
{
    for (int i = 0; i < m->nelems; i++)
        if (!strcmp(m->elems[i].name, name)) return i;
    return -1;
}

int bg_find_bond(const bg_model *m, const char *name)
{
    for (int i = 0; i < m->nbonds; i++)
        if (!strcmp(m->bonds[i].name, name)) return i;
    return -1;
}

int bg_model_find_element(const bg_model *m, const char *name)
{
    return (m && name) ? bg_find_elem(m, name) : -1;
}

static int valid_name(const char *s)
{
    if (!s || !s[0] || strlen(s) >= BG_NAME) return 0;
    for (const char *c = s; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || *c == '_' ||
              (*c >= '0' && *c <= '9')))
            return 0;
    return 1;
}

int bg_model_add_element(bg_model *m, const char *name, bg_type type, char *err, size_t errlen)
{
    if (!m || type < 0 || type >= BG_NTYPES) return BG_ERR_ARGUMENT;
    if (!valid_name(name))
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, name,
                       "an element name is letters, digits and '_' (at most %d)", BG_NAME - 1);
    if (bg_find_elem(m, name) >= 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, name, "element defined twice");
    if (grow((void **)&m->elems, &m->capelems, m->nelems + 1, sizeof *m->elems))
        return BG_ERR_NOMEM;
    bg_elem *e = &m->elems[m->nelems];
    memset(e, 0, sizeof *e);
    snprintf(e->name, sizeof e->name, "%s", name);
    e->type = type;
    e->line = m->cur_line;
    e->dim = 1;
    e->energy_var = -1;
    e->state = -1;
    m->analyzed = 0;
    return m->nelems++;
}

/* Which field names the element's parameter (par) and its initial value (init). */
static const char *par_field(bg_type t)
{
    switch (t) {
    case BG_SE:
    case BG_MSE:
        return "e";
    case BG_SF:
    case BG_MSF:
        return "f";
    case BG_R:
    case BG_GY:
    case BG_MGY:
        return "r";
    case BG_C:
        return "c";
    case BG_I:
        return "i";
    case BG_TF:
    case BG_MTF:
        return "m";
    case BG_INT:
        return "u";
    case BG_FUN:
        return "y";
    default:
        return NULL;
    }
}

static const char *init_field(bg_type t)
{
    switch (t) {
    case BG_C:
        return "q0";
    case BG_I:
        return "p0";
    case BG_INT:
        return "y0";
    default:
        return NULL;
    }
}

/* Parse one entry of field (scalar or matrix) of element i; checks what the type allows. */
/* References to the model's variables, not counting discrete variables d(name) (constant
 * between events, like a parameter: an Se or Sf may use them). */
static int model_refs(const bg_expr *x)
{
    int n = 0;
    for (int k = 0; k < bg_expr_nrefs(x); k++)
        n += bg_expr_ref(x, k, NULL) != BG_REF_D;
    return n;
}

static int parse_entry(bg_model *m, int i, const char *field, const char *text, int is_init,
                       bg_expr **out, char *err, size_t errlen)
{
    bg_elem *e = &m->elems[i];
    const char *element = e->name;
    int line = m->cur_line ? m->cur_line : e->line;
    char msg[200];
    bg_expr *x = bg_expr_parse(text, bg_param_lookup_model, m, msg, sizeof msg);
    if (!x)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, line, element,
                       "%s: bad expression \"%.60s%s\": %s", field, text,
                       strlen(text) > 60 ? "..." : "", msg);
    int src = scope_expr(m, x, element, err, errlen);
    if (src) {
        bg_expr_free(x);
        return src;
    }
    const char *why = NULL;
    if (is_init && !bg_expr_is_const(x))
        why = "an initial value must be a number or an expression of parameters";
    else if (!is_init && (e->type == BG_TF || e->type == BG_GY) && !bg_expr_is_const(x))
        why = "a TF or GY ratio is constant (use MTF or MGY for a modulated one)";
    else if (!is_init && (e->type == BG_SE || e->type == BG_SF) && model_refs(x) > 0)
        why =
            "an Se or Sf depends on t and parameters only (use MSe or MSf for a modulated source)";
    if (why) {
        bg_expr_free(x);
        return bg_fail(err, errlen, BG_ERR_INPUT, m, line, element, "%s: %s", field, why);
    }
    *out = x;
    return 0;
}

/* Which of the element's fields: 0 parameter, 1 initial value, -1 neither (message set). */
static int field_kind(bg_model *m, int i, const char *field, char *err, size_t errlen)
{
    bg_elem *e = &m->elems[i];
    const char *pf = par_field(e->type), *inf = init_field(e->type);
    if (inf && !strcmp(field, inf)) return 1;
    if (pf && !strcmp(field, pf)) return 0;
    /* every field the element takes, the loader's own (causality, orthogonal) included */
    char takes[96] = "";
    const char *all[] = {pf, inf,
                         (e->type == BG_R || e->type == BG_C || e->type == BG_I) ? "causality"
                                                                                 : NULL,
                         (e->type == BG_MTF || e->type == BG_MGY) ? "orthogonal" : NULL};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++)
        if (all[k]) {
            if (takes[0]) strncat(takes, ", ", sizeof takes - strlen(takes) - 1);
            strncat(takes, all[k], sizeof takes - strlen(takes) - 1);
        }
    bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line ? m->cur_line : e->line, e->name,
            "field '%s' does not belong to element type %s (%s%s)", field,
            bg_type_name(e->type), takes[0] ? "it takes " : "it takes no fields", takes);
    return -1;
}

static void free_mat(bg_expr **v, int n)
{
    if (!v) return;
    for (int k = 0; k < n; k++)
        bg_expr_free(v[k]);
    free(v);
}

int bg_model_set_field(bg_model *m, const char *element, const char *field, const char *text,
                       char *err, size_t errlen)
{
    if (!m || !element || !field || !text) return BG_ERR_ARGUMENT;
    if (bg_vexpr_is_vector(text)) { /* cross(...), Rzyx(...): a vector or matrix field */
        char **entries, msg[200];
        int rows, cols;
        if (bg_vexpr_expand(text, &entries, &rows, &cols, msg, sizeof msg))
            return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, element,
                           "%s: bad vector expression \"%s\": %s", field, text, msg);
        int e = bg_find_elem(m, element);
        if (e >= 0 && (m->elems[e].type == BG_FUN || m->elems[e].type == BG_INT) && cols > 1) {
            rows *= cols; /* a signal block holds a matrix as its entries, row-major */
            cols = 1;
        }
        int rc = bg_model_set_matrix(m, element, field, rows, cols, (const char *const *)entries,
                                     err, errlen);
        bg_vexpr_free(entries, rows * cols);
        return rc;
    }
    int i = bg_find_elem(m, element);
    if (i < 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, element, "unknown element");
    int kind = field_kind(m, i, field, err, errlen);
    if (kind < 0) return BG_ERR_INPUT;
    bg_expr *x = NULL;
    int rc = parse_entry(m, i, field, text, kind, &x, err, errlen);
    if (rc) return rc;
    bg_elem *e = &m->elems[i];
    if (kind) {
        free_mat(e->initv, e->ninit);
        e->initv = NULL;
        e->ninit = 0;
    } else {
        free_mat(e->mat, e->rows * e->cols);
        e->mat = NULL;
        e->rows = e->cols = 0;
    }
    bg_expr **dst = kind ? &e->init : &e->par;
    bg_expr_free(*dst);
    *dst = x;
    m->analyzed = 0;
    return 0;
}

int bg_model_set_matrix(bg_model *m, const char *element, const char *field, int rows, int cols,
                        const char *const *texts, char *err, size_t errlen)
{
    if (!m || !element || !field || !texts || rows < 1 || cols < 1 || rows > BG_MAXDIM ||
        cols > BG_MAXDIM)
        return BG_ERR_ARGUMENT;
    int i = bg_find_elem(m, element);
    if (i < 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, element, "unknown element");
    int kind = field_kind(m, i, field, err, errlen);
    if (kind < 0) return BG_ERR_INPUT;
    if (kind && cols != 1)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, element,
                       "%s: an initial value is a list (one entry per component)", field);
    bg_expr **v = calloc((size_t)(rows * cols), sizeof *v);
    if (!v) return BG_ERR_NOMEM;
    for (int k = 0; k < rows * cols; k++) {
        int rc = parse_entry(m, i, field, texts[k], kind, &v[k], err, errlen);
        if (rc) {
            free_mat(v, rows * cols);
            return rc;
        }
    }
    bg_elem *e = &m->elems[i];
    if (kind) {
        free_mat(e->initv, e->ninit);
        bg_expr_free(e->init);
        e->init = NULL;
        e->initv = v;
        e->ninit = rows;
    } else {
        free_mat(e->mat, e->rows * e->cols);
        bg_expr_free(e->par);
        e->par = NULL;
        e->mat = v;
        e->rows = rows;
        e->cols = cols;
    }
    m->analyzed = 0;
    return 0;
}

int bg_model_set_orthogonal(bg_model *m, const char *element, int yes)
{
    int i = m && element ? bg_find_elem(m, element) : -1;
    if (i < 0) return BG_ERR_ARGUMENT;
    m->elems[i].orthogonal = yes != 0;
    m->analyzed = 0;
    return 0;
}

int bg_model_set_bond_dim(bg_model *m, int bond, int dim)
{
    if (!m || bond < 0 || bond >= m->nbonds || dim < 1 || dim > BG_MAXDIM) return BG_ERR_ARGUMENT;
    m->bonds[bond].dim = dim;
    m->analyzed = 0;
    return 0;
}

int bg_model_fix_causality(bg_model *m, const char *element, bg_fixed c, char *err, size_t errlen)
{
    if (!m || !element) return BG_ERR_ARGUMENT;
    int i = bg_find_elem(m, element);
    if (i < 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, element, "unknown element");
    bg_elem *e = &m->elems[i];
    int ok = c == BG_CAUS_FREE ||
             ((e->type == BG_C || e->type == BG_I) &&
              (c == BG_CAUS_INTEGRAL || c == BG_CAUS_DERIVATIVE)) ||
             (e->type == BG_R && (c == BG_CAUS_RESISTANCE || c == BG_CAUS_CONDUCTANCE));
    if (!ok)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line ? m->cur_line : e->line, element,
                       "causality: integral|derivative for C and I, resistance|conductance for R");
    e->fixed = c;
    m->analyzed = 0;
    return 0;
}

int bg_model_add_bond(bg_model *m, const char *from, const char *to, const char *name, char *err,
                      size_t errlen)
{
    if (!m || !from || !to) return BG_ERR_ARGUMENT;
    int a = bg_find_elem(m, from), b = bg_find_elem(m, to);
    if (a < 0 || b < 0)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, a < 0 ? from : to,
                       "bond %s -> %s: unknown element", from, to);
    if (a == b)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, from,
                       "bond from an element to itself");
    if (m->elems[a].type >= BG_INT || m->elems[b].type >= BG_INT)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line,
                       m->elems[a].type >= BG_INT ? from : to,
                       "a signal block has no power port (refer to signals in expressions)");
    char defname[BG_NAME];
    if (!name) {
        snprintf(defname, sizeof defname, "b%d", m->nbonds + 1);
        name = defname;
    } else if (!valid_name(name)) {
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, name,
                       "a bond name is letters, digits and '_'");
    }
    if (bg_find_bond(m, name) >= 0 || (name != defname && bg_find_elem(m, name) >= 0))
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, name, "bond name already used");
    if (grow((void **)&m->bonds, &m->capbonds, m->nbonds + 1, sizeof *m->bonds))
        return BG_ERR_NOMEM;
    int k = m->nbonds;
    bg_bond *bd = &m->bonds[k];
    memset(bd, 0, sizeof *bd);
    snprintf(bd->name, sizeof bd->name, "%s", name);
    bd->from = a;
    bd->to = b;
    bd->dim = 1;
    bd->line = m->cur_line;
    bd->eset = BG_END_NONE;
    bd->e_var = bd->f_var = -1;
    int ends[2] = {a, b};
    for (int s = 0; s < 2; s++) {
        bg_elem *e = &m->elems[ends[s]];
        if (grow((void **)&e->bonds, &e->capbonds, e->nbonds + 1, sizeof *e->bonds))
            return BG_ERR_NOMEM;
        e->bonds[e->nbonds++] = k;
    }
    m->nbonds++;
    m->analyzed = 0;
    return k;
}

int bg_model_add_output(bg_model *m, const char *text, char *err, size_t errlen)
{
    if (!m || !text) return BG_ERR_ARGUMENT;
    bg_clear_analysis(m); /* the columns change: analyse again */
    char msg[200];
    bg_expr *x = bg_expr_parse(text, bg_param_lookup_model, m, msg, sizeof msg);
    if (!x)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "outputs",
                       "bad expression \"%.60s%s\": %s", text, strlen(text) > 60 ? "..." : "", msg);
    if (scope_expr(m, x, "outputs", err, errlen)) {
        bg_expr_free(x);
        return BG_ERR_INPUT;
    }

    if (grow((void **)&m->outputs, &m->capoutputs, m->noutputs + 1, sizeof *m->outputs)) {
        bg_expr_free(x);
        return BG_ERR_NOMEM;
    }
    m->outputs[m->noutputs].x = x;
    m->outputs[m->noutputs].name[0] = 0;
    if (m->scope.active) /* an included file's column: its text under the prefix */
        snprintf(m->outputs[m->noutputs].name, sizeof m->outputs[0].name, "%.31s%.32s",
                 m->scope.full_prefix, text);
    m->outputs[m->noutputs].line = m->cur_line;
    m->analyzed = 0;
    return m->noutputs++;
}

int bg_model_set_callback(bg_model *m, const char *name, bg_callback fn, void *user)
{
    if (!m || !valid_name(name) || !fn) return BG_ERR_ARGUMENT;
    for (int i = 0; i < m->ncbs; i++)
        if (!strcmp(m->cbs[i].name, name)) {
            m->cbs[i].fn = fn;
            m->cbs[i].user = user;
            return 0;
        }
    if (grow((void **)&m->cbs, &m->capcbs, m->ncbs + 1, sizeof *m->cbs)) return BG_ERR_NOMEM;
    bg_cbent *c = &m->cbs[m->ncbs++];
    snprintf(c->name, sizeof c->name, "%s", name);
    c->fn = fn;
    c->user = user;
    return 0;
}

int bg_bond_sign(const bg_model *m, int b, int e)
{
    return m->bonds[b].to == e ? 1 : -1;
}

int bg_port_is_derivative(const bg_model *m, int e, int b)
{
    const bg_elem *el = &m->elems[e];
    if (el->type != BG_C && el->type != BG_I) return 0;
    int sets = bg_elem_sets_effort(m, e, b);
    return el->type == BG_C ? !sets : sets;
}

int bg_elem_sets_effort(const bg_model *m, int e, int b)
{
    const bg_bond *bd = &m->bonds[b];
    if (bd->eset == BG_END_NONE) return 0;
    return (bd->eset == BG_END_FROM ? bd->from : bd->to) == e;
}

int bg_bond_outward(const bg_model *m, int b)
{
    const bg_bond *bd = &m->bonds[b];
    bg_type t = m->elems[bd->from].type;
    return (t == BG_R || t == BG_C || t == BG_I) && bd->from != bd->to;
}

int bg_model_element_count(const bg_model *m)
{
    return m ? m->nelems : 0;
}

int bg_model_element(const bg_model *m, int k, const char **name, bg_type *type)
{
    if (!m || k < 0 || k >= m->nelems) return BG_ERR_ARGUMENT;
    if (name) *name = m->elems[k].name;
    if (type) *type = m->elems[k].type;
    return 0;
}

int bg_model_bond_count(const bg_model *m)
{
    return m ? m->nbonds : 0;
}

int bg_model_bond(const bg_model *m, int k, const char **name, const char **from, const char **to,
                  int *dim)
{
    if (!m || k < 0 || k >= m->nbonds) return BG_ERR_ARGUMENT;
    const bg_bond *b = &m->bonds[k];
    if (name) *name = b->name;
    if (from) *from = m->elems[b->from].name;
    if (to) *to = m->elems[b->to].name;
    if (dim) *dim = b->dim;
    return 0;
}

int bg_model_add_discrete(bg_model *m, const char *name, double value, char *err, size_t errlen)
{
    if (!m || !name) return BG_ERR_ARGUMENT;
    if (!valid_name(name))
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "discrete",
                       "'%s' is not a name (letters, digits, _)", name);
    for (int k = 0; k < m->ndiscs; k++)
        if (!strcmp(m->discs[k].name, name))
            return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "discrete",
                           "'%s' is declared twice", name);
    if (m->ndiscs == m->capdiscs) {
        int c = m->capdiscs ? 2 * m->capdiscs : 8;
        bg_discrete *d = realloc(m->discs, sizeof *d * (size_t)c);
        if (!d) return BG_ERR_NOMEM;
        m->discs = d;
        m->capdiscs = c;
    }
    bg_discrete *d = &m->discs[m->ndiscs];
    memset(d, 0, sizeof *d);
    snprintf(d->name, sizeof d->name, "%s", name);
    d->initial = d->value = value;
    d->slot = -1;
    return m->ndiscs++;
}

int bg_find_discrete(const bg_model *m, const char *name)
{
    for (int k = 0; k < m->ndiscs; k++)
        if (!strcmp(m->discs[k].name, name)) return k;
    return -1;
}

int bg_find_callback(const bg_model *m, const char *name)
{
    for (int c = 0; c < m->ncbs; c++)
        if (!strcmp(m->cbs[c].name, name)) return c;
    return -1;
}

int bg_model_add_named_output(bg_model *m, const char *name, const char *text, char *err,
                              size_t errlen)
{
    if (!m || !name || !text) return BG_ERR_ARGUMENT;
    if (!valid_name(name))
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "outputs",
                       "'%s' is not a column name (letters, digits, _)", name);
    int o = bg_model_add_output(m, text, err, errlen);
    if (o >= 0)
        snprintf(m->outputs[o].name, sizeof m->outputs[o].name, "%s%s",
                 m->scope.active ? m->scope.full_prefix : "", name);
    return o;
}

/* An expression of the model's variables (an event's condition or value), renamed inside an
 * include; NULL with a message naming who. */
static bg_expr *model_expr(bg_model *m, const char *text, const char *who, char *err,
                           size_t errlen)
{
    char msg[200];
    bg_expr *x = bg_expr_parse(text, bg_param_lookup_model, m, msg, sizeof msg);
    if (!x) {
        bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, who, "bad expression \"%.60s%s\": %s",
                text, strlen(text) > 60 ? "..." : "", msg);
        return NULL;
    }
    if (scope_expr(m, x, who, err, errlen)) {
        bg_expr_free(x);
        return NULL;
    }
    return x;
}

int bg_model_add_event(bg_model *m, const char *when, int direction, int initially, char *err,
                       size_t errlen)
{
    if (!m || !when || direction < -1 || direction > 1) return BG_ERR_ARGUMENT;
    bg_expr *x = model_expr(m, when, "events", err, errlen);
    if (!x) return BG_ERR_INPUT;
    bg_event *n = realloc(m->events, sizeof *n * (size_t)(m->nevents + 1));
    if (!n) {
        bg_expr_free(x);
        return BG_ERR_NOMEM;
    }
    m->events = n;
    bg_event *e = &m->events[m->nevents];
    memset(e, 0, sizeof *e);
    e->when = x;
    e->direction = direction;
    e->initially = initially != 0;
    e->line = m->cur_line;
    bg_clear_analysis(m);
    return m->nevents++;
}

int bg_model_event_action(bg_model *m, int event, const char *target, int comp, const char *text,
                          char *err, size_t errlen)
{
    if (!m || event < 0 || event >= m->nevents || !target || !text || comp < 0)
        return BG_ERR_ARGUMENT;
    bg_event *e = &m->events[event];
    if (e->nact == BG_EVENT_MAXACT)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "events",
                       "at most %d assignments per event", BG_EVENT_MAXACT);
    char buf[2 * BG_NAME];
    const char *name = bg_scoped_name(m, target, buf, sizeof buf);
    if (!name || strlen(name) >= BG_NAME)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "events", "%s: not a name here",
                       target);
    int disc = bg_find_discrete(m, name) >= 0, elem = bg_find_elem(m, name) >= 0;
    if (!disc && !elem)
        return bg_fail(err, errlen, BG_ERR_INPUT, m, m->cur_line, "events",
                       "%s: neither a discrete variable nor an element", name);
    bg_expr *x = model_expr(m, text, "events", err, errlen);
    if (!x) return BG_ERR_INPUT;
    int a = e->nact++;
    e->is_state[a] = !disc;
    snprintf(e->target[a], sizeof e->target[a], "%s", name);
    e->comp[a] = comp;
    e->value[a] = x;
    bg_clear_analysis(m);
    return 0;
}

int bg_model_set_external_states(bg_model *m, int n, const double *y0, bg_external_fn fn,
                                 void *user)
{
    if (!m || n < 0 || (n > 0 && (!y0 || !fn))) return BG_ERR_ARGUMENT;
    double *c = n ? malloc(sizeof(double) * (size_t)n) : NULL;
    if (n && !c) return BG_ERR_NOMEM;
    for (int k = 0; k < n; k++)
        c[k] = y0[k];
    free(m->ext_y0);
    m->ext_y0 = c;
    m->next = n;
    m->ext_fn = n ? fn : NULL;
    m->ext_user = user;
    return 0;
}

int bg_model_current_unknowns(const bg_model *m, const double **y, const double **yp)
{
    if (y) *y = m ? m->y_now : NULL;
    if (yp) *yp = m ? m->yp_now : NULL;
    return m && m->analyzed ? m->nstates + m->nbreaks + m->next : 0;
}

int bg_model_state_index(const bg_model *m, const char *element, int comp)
{
    if (!m || !element || comp < 0 || !m->analyzed) return -1;
    int e = bg_find_elem(m, element);
    if (e < 0 || m->elems[e].state < 0) return -1;
    int k = m->elems[e].state + comp;
    return k < m->nstates && m->state_elem[k] == e ? k : -1;
}
