/* The expression language: a recursive-descent parser to a stack program, evaluated over
 * dual numbers (value, d/dt) so that derivative causality is exact. See expr.h. */
#include "scansim/units.h"
#include "bondgraph/src/expr.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OP_CONST,
    OP_T,
    OP_REF,
    OP_NEG,
    OP_ADD,
    OP_SUB,
    OP_MUL,
    OP_DIV,
    OP_POW,
    OP_SIN,
    OP_COS,
    OP_TAN,
    OP_EXP,
    OP_LOG,
    OP_SQRT,
    OP_ABS,
    OP_TANH,
    OP_ASIN,
    OP_ACOS,
    OP_ATAN,
    OP_SINH,
    OP_COSH,
    OP_ATAN2,
    OP_MIN,
    OP_MAX,
    OP_LT, /* comparisons: 1 or 0, derivative 0 */
    OP_LE,
    OP_GT,
    OP_GE,
    OP_EQ,
    OP_NE,
    OP_STEP, /* step(x): 1 for x >= 0, else 0; derivative 0 */
    OP_IF    /* if(c, a, b): a where c != 0, else b (value and derivative of that branch) */
};

typedef struct op {
    int code;
    int arg;      /* OP_REF: reference index */
    double value; /* OP_CONST */
} op;

typedef struct ref {
    int kind;
    char name[64];
    int comp; /* component of a multibond, 0-based (written 1-based: e(x)[1]) */
    int slot;
} ref;

struct bg_expr {
    char *text;
    op *ops;
    int nops, capops;
    ref *refs;
    int nrefs, caprefs;
    int uses_t;
    int depth, maxdepth;
};

typedef struct parser {
    const char *s;
    size_t pos;
    bg_expr *x;
    bg_param_lookup lookup;
    void *ctx;
    char *err;
    size_t errlen;
    int failed;
    int depth; /* current recursion depth of parse_unary (every cycle of the descent passes it) */
} parser;

/* Deepest nesting accepted (parentheses, unary signs, powers, function arguments): bounds the
 * recursion of the parser, so a hostile input fails cleanly instead of overflowing the stack. */
#define EXPR_MAX_NESTING 256

static void fail(parser *p, const char *msg, const char *what)
{
    if (p->failed) return;
    p->failed = 1;
    if (p->err && p->errlen)
        snprintf(p->err, p->errlen, "column %zu: %s%s%s", p->pos + 1, msg, what ? " " : "",
                 what ? what : "");
}

static void emit(parser *p, int code, int arg, double value, int dstack)
{
    bg_expr *x = p->x;
    if (x->nops == x->capops) {
        int cap = x->capops ? 2 * x->capops : 16;
        op *n = realloc(x->ops, (size_t)cap * sizeof *n);
        if (!n) {
            fail(p, "out of memory", NULL);
            return;
        }
        x->ops = n;
        x->capops = cap;
    }
    x->ops[x->nops++] = (op){code, arg, value};
    x->depth += dstack;
    if (x->depth > x->maxdepth) x->maxdepth = x->depth;
}

static void skip(parser *p)
{
    while (isspace((unsigned char)p->s[p->pos]))
        p->pos++;
}

static void parse_expr(parser *p);

static int read_ident(parser *p, char *buf, size_t n)
{
    size_t k = 0;
    while (isalnum((unsigned char)p->s[p->pos]) || p->s[p->pos] == '_') {
        if (k + 1 < n) buf[k++] = p->s[p->pos];
        p->pos++;
    }
    buf[k] = 0;
    return (int)k;
}

static const struct {
    const char *name;
    int code, nargs;
} funcs[] = {{"sin", OP_SIN, 1},   {"cos", OP_COS, 1},     {"tan", OP_TAN, 1},
             {"exp", OP_EXP, 1},   {"log", OP_LOG, 1},     {"sqrt", OP_SQRT, 1},
             {"abs", OP_ABS, 1},   {"tanh", OP_TANH, 1},   {"asin", OP_ASIN, 1},
             {"acos", OP_ACOS, 1}, {"atan", OP_ATAN, 1},   {"sinh", OP_SINH, 1},
             {"cosh", OP_COSH, 1}, {"atan2", OP_ATAN2, 2}, {"min", OP_MIN, 2},
             {"max", OP_MAX, 2},   {"pow", OP_POW, 2},     {"step", OP_STEP, 1},
             {"if", OP_IF, 3}};

static const struct {
    const char *name;
    int kind;
} accessors[] = {{"e", BG_REF_E}, {"f", BG_REF_F}, {"q", BG_REF_Q},
                 {"p", BG_REF_P}, {"s", BG_REF_S}, {"cb", BG_REF_CB},
                 {"d", BG_REF_D}};

static void add_ref(parser *p, int kind, const char *name, int comp)
{
    bg_expr *x = p->x;
    for (int k = 0; k < x->nrefs; k++)
        if (x->refs[k].kind == kind && x->refs[k].comp == comp && !strcmp(x->refs[k].name, name)) {
            emit(p, OP_REF, k, 0, 1);
            return;
        }
    if (x->nrefs == x->caprefs) {
        int cap = x->caprefs ? 2 * x->caprefs : 4;
        ref *n = realloc(x->refs, (size_t)cap * sizeof *n);
        if (!n) {
            fail(p, "out of memory", NULL);
            return;
        }
        x->refs = n;
        x->caprefs = cap;
    }
    ref *r = &x->refs[x->nrefs];
    r->kind = kind;
    r->comp = comp;
    snprintf(r->name, sizeof r->name, "%s", name);
    r->slot = -1;
    emit(p, OP_REF, x->nrefs, 0, 1);
    x->nrefs++;
}

static void parse_primary(parser *p)
{
    skip(p);
    char c = p->s[p->pos];
    if (isdigit((unsigned char)c) || c == '.') {
        char *end;
        double v = strtod(p->s + p->pos, &end);
        if (end == p->s + p->pos) {
            fail(p, "bad number", NULL);
            return;
        }
        p->pos = (size_t)(end - p->s);
        emit(p, OP_CONST, 0, v, 1);
        return;
    }
    if (c == '(') {
        p->pos++;
        parse_expr(p);
        skip(p);
        if (p->s[p->pos] != ')') {
            fail(p, "expected ')'", NULL);
            return;
        }
        p->pos++;
        return;
    }
    if (isalpha((unsigned char)c) || c == '_') {
        char name[64];
        size_t at = p->pos;
        read_ident(p, name, sizeof name);
        skip(p);
        if (p->s[p->pos] == '(') {
            for (size_t k = 0; k < sizeof accessors / sizeof accessors[0]; k++)
                if (!strcmp(name, accessors[k].name)) {
                    p->pos++;
                    skip(p);
                    char arg[64];
                    if (!read_ident(p, arg, sizeof arg)) {
                        fail(p, "expected an element or bond name after", name);
                        return;
                    }
                    skip(p);
                    if (p->s[p->pos] != ')') {
                        fail(p, "expected ')' after the name in", name);
                        return;
                    }
                    p->pos++;
                    int comp = 0;
                    skip(p);
                    if (p->s[p->pos] == '[') { /* component of a multibond, 1-based */
                        p->pos++;
                        char *end;
                        long c = strtol(p->s + p->pos, &end, 10);
                        if (end == p->s + p->pos || c < 1 || c > 64) {
                            fail(p, "expected a component number 1..64 in [ ] after", name);
                            return;
                        }
                        p->pos = (size_t)(end - p->s);
                        skip(p);
                        if (p->s[p->pos] != ']') {
                            fail(p, "expected ']' after the component of", name);
                            return;
                        }
                        p->pos++;
                        comp = (int)c - 1;
                    }
                    add_ref(p, accessors[k].kind, arg, comp);
                    return;
                }
            for (size_t k = 0; k < sizeof funcs / sizeof funcs[0]; k++)
                if (!strcmp(name, funcs[k].name)) {
                    p->pos++;
                    for (int a = 0; a < funcs[k].nargs; a++) {
                        if (a > 0) {
                            skip(p);
                            if (p->s[p->pos] != ',') {
                                fail(p, "expected ',' in the arguments of", name);
                                return;
                            }
                            p->pos++;
                        }
                        parse_expr(p);
                        if (p->failed) return;
                    }
                    skip(p);
                    if (p->s[p->pos] != ')') {
                        fail(p, "expected ')' closing", name);
                        return;
                    }
                    p->pos++;
                    emit(p, funcs[k].code, 0, 0, 1 - funcs[k].nargs);
                    return;
                }
            p->pos = at;
            fail(p, "unknown function", name);
            return;
        }
        if (!strcmp(name, "t")) {
            p->x->uses_t = 1;
            emit(p, OP_T, 0, 0, 1);
            return;
        }
        if (!strcmp(name, "pi")) {
            emit(p, OP_CONST, 0, SCN_PI, 1);
            return;
        }
        double v;
        if (p->lookup && p->lookup(p->ctx, name, &v)) {
            emit(p, OP_CONST, 0, v, 1);
            return;
        }
        p->pos = at;
        fail(p, "unknown name (not t, pi or a parameter):", name);
        return;
    }
    if (!c)
        fail(p, "unexpected end of expression", NULL);
    else
        fail(p, "unexpected character", NULL);
}

static void parse_unary(parser *p);

static void parse_power(parser *p)
{
    parse_primary(p);
    skip(p);
    if (!p->failed && p->s[p->pos] == '^') {
        p->pos++;
        parse_unary(p); /* right associative: a^b^c = a^(b^c) */
        emit(p, OP_POW, 0, 0, -1);
    }
}

static void parse_unary(parser *p)
{
    if (p->failed) return;
    if (++p->depth > EXPR_MAX_NESTING) {
        fail(p,
             "expression nested too deeply (more than 256 levels of parentheses, signs or powers)",
             NULL);
        p->depth--;
        return;
    }
    skip(p);
    if (p->s[p->pos] == '-') {
        p->pos++;
        parse_unary(p);
        emit(p, OP_NEG, 0, 0, 0);
    } else if (p->s[p->pos] == '+') {
        p->pos++;
        parse_unary(p);
    } else {
        parse_power(p);
    }
    p->depth--;
}

static void parse_term(parser *p)
{
    parse_unary(p);
    for (;;) {
        if (p->failed) return;
        skip(p);
        char c = p->s[p->pos];
        if (c != '*' && c != '/') return;
        p->pos++;
        parse_unary(p);
        emit(p, c == '*' ? OP_MUL : OP_DIV, 0, 0, -1);
    }
}

static void parse_sum(parser *p)
{
    parse_term(p);
    for (;;) {
        if (p->failed) return;
        skip(p);
        char c = p->s[p->pos];
        if (c != '+' && c != '-') return;
        p->pos++;
        parse_term(p);
        emit(p, c == '+' ? OP_ADD : OP_SUB, 0, 0, -1);
    }
}

/* Comparisons bind more loosely than + and -: "V0*(t > 0.1)", "a + b >= c". */
static void parse_expr(parser *p)
{
    parse_sum(p);
    for (;;) {
        if (p->failed) return;
        skip(p);
        const char *c = p->s + p->pos;
        int code = -1, len = 2;
        if (c[0] == '<' && c[1] == '=') code = OP_LE;
        else if (c[0] == '>' && c[1] == '=') code = OP_GE;
        else if (c[0] == '=' && c[1] == '=') code = OP_EQ;
        else if (c[0] == '!' && c[1] == '=') code = OP_NE;
        else if (c[0] == '<') code = OP_LT, len = 1;
        else if (c[0] == '>') code = OP_GT, len = 1;
        if (code < 0) return;
        p->pos += (size_t)len;
        parse_sum(p);
        emit(p, code, 0, 0, -1);
    }
}

bg_expr *bg_expr_parse(const char *text, bg_param_lookup lookup, void *ctx, char *err,
                       size_t errlen)
{
    if (!text) text = "";
    bg_expr *x = calloc(1, sizeof *x);
    if (!x || !(x->text = malloc(strlen(text) + 1))) {
        free(x);
        if (err && errlen) snprintf(err, errlen, "out of memory");
        return NULL;
    }
    strcpy(x->text, text);
    parser p = {text, 0, x, lookup, ctx, err, errlen, 0, 0};
    parse_expr(&p);
    skip(&p);
    if (!p.failed && text[p.pos]) fail(&p, "unexpected text after the expression", NULL);
    if (p.failed) {
        bg_expr_free(x);
        return NULL;
    }
    if (x->maxdepth > 64) {
        if (err && errlen) snprintf(err, errlen, "expression nested too deeply");
        bg_expr_free(x);
        return NULL;
    }
    if (bg_expr_is_const(x) && x->nops > 1) { /* fold */
        double v = bg_expr_eval(x, 0, NULL, NULL, NULL).v;
        x->ops[0] = (op){OP_CONST, 0, v};
        x->nops = 1;
        x->maxdepth = 1;
    }
    return x;
}

bg_expr *bg_expr_const(double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.17g", v);
    return bg_expr_parse(buf, NULL, NULL, NULL, 0);
}

void bg_expr_free(bg_expr *x)
{
    if (!x) return;
    free(x->text);
    free(x->ops);
    free(x->refs);
    free(x);
}

const char *bg_expr_text(const bg_expr *x)
{
    return x ? x->text : "";
}
const char *bg_expr_source(const bg_expr *x)
{
    return bg_expr_text(x);
}
int bg_expr_is_const(const bg_expr *x)
{
    return x && !x->uses_t && x->nrefs == 0;
}
int bg_expr_uses_t(const bg_expr *x)
{
    return x && x->uses_t;
}
int bg_expr_nrefs(const bg_expr *x)
{
    return x ? x->nrefs : 0;
}

int bg_expr_ref(const bg_expr *x, int k, const char **name)
{
    if (!x || k < 0 || k >= x->nrefs) return -1;
    if (name) *name = x->refs[k].name;
    return x->refs[k].kind;
}

void bg_expr_rename_ref(bg_expr *x, int k, const char *name)
{
    if (x && k >= 0 && k < x->nrefs)
        snprintf(x->refs[k].name, sizeof x->refs[k].name, "%s", name);
}

void bg_expr_set_slot(bg_expr *x, int k, int slot)
{
    if (x && k >= 0 && k < x->nrefs) x->refs[k].slot = slot;
}

int bg_expr_ref_comp(const bg_expr *x, int k)
{
    return (x && k >= 0 && k < x->nrefs) ? x->refs[k].comp : 0;
}

int bg_expr_slot(const bg_expr *x, int k)
{
    return (x && k >= 0 && k < x->nrefs) ? x->refs[k].slot : -1;
}

double bg_expr_const_value(const bg_expr *x)
{
    if (!bg_expr_is_const(x)) return NAN;
    return bg_expr_eval(x, 0, NULL, NULL, NULL).v;
}

static bg_dual dmul(bg_dual a, bg_dual b)
{
    return (bg_dual){a.v * b.v, a.d * b.v + a.v * b.d};
}

static bg_dual ddiv(bg_dual a, bg_dual b)
{
    double v = a.v / b.v;
    return (bg_dual){v, (a.d - v * b.d) / b.v};
}

static bg_dual dpow(bg_dual a, bg_dual b)
{
    double v = pow(a.v, b.v);
    if (b.d == 0) { /* constant exponent: no log(a), so a <= 0 works for integer powers */
        double dv = (b.v == 0) ? 0 : b.v * pow(a.v, b.v - 1) * a.d;
        return (bg_dual){v, a.d == 0 ? 0 : dv};
    }
    return (bg_dual){v, v * (b.d * log(a.v) + b.v * a.d / a.v)};
}

bg_dual bg_expr_eval(const bg_expr *x, double t, const bg_dual *vars, bg_expr_cb_eval cb,
                     void *cbctx)
{
    bg_dual st[66];
    int sp = 0;
    for (int i = 0; i < x->nops; i++) {
        const op *o = &x->ops[i];
        bg_dual a, b;
        switch (o->code) {
        case OP_CONST:
            st[sp++] = (bg_dual){o->value, 0};
            break;
        case OP_T:
            st[sp++] = (bg_dual){t, 1};
            break;
        case OP_REF: {
            const ref *r = &x->refs[o->arg];
            if (r->kind == BG_REF_CB)
                st[sp++] = cb ? cb(cbctx, r->slot, t) : (bg_dual){NAN, NAN};
            else
                st[sp++] = (vars && r->slot >= 0) ? vars[r->slot] : (bg_dual){NAN, NAN};
            break;
        }
        case OP_NEG:
            st[sp - 1].v = -st[sp - 1].v;
            st[sp - 1].d = -st[sp - 1].d;
            break;
        case OP_ADD:
        case OP_SUB:
        case OP_MUL:
        case OP_DIV:
        case OP_POW:
        case OP_ATAN2:
        case OP_MIN:
        case OP_MAX:
        case OP_LT:
        case OP_LE:
        case OP_GT:
        case OP_GE:
        case OP_EQ:
        case OP_NE:
            b = st[--sp];
            a = st[sp - 1];
            switch (o->code) {
            case OP_ADD:
                a = (bg_dual){a.v + b.v, a.d + b.d};
                break;
            case OP_SUB:
                a = (bg_dual){a.v - b.v, a.d - b.d};
                break;
            case OP_MUL:
                a = dmul(a, b);
                break;
            case OP_DIV:
                a = ddiv(a, b);
                break;
            case OP_POW:
                a = dpow(a, b);
                break;
            case OP_ATAN2: { /* atan2(y = a, x = b) */
                double r2 = a.v * a.v + b.v * b.v;
                a = (bg_dual){atan2(a.v, b.v), (b.v * a.d - a.v * b.d) / r2};
                break;
            }
            case OP_MIN:
                a = (a.v <= b.v) ? a : b;
                break;
            case OP_LT:
                a = (bg_dual){a.v < b.v, 0};
                break;
            case OP_LE:
                a = (bg_dual){a.v <= b.v, 0};
                break;
            case OP_GT:
                a = (bg_dual){a.v > b.v, 0};
                break;
            case OP_GE:
                a = (bg_dual){a.v >= b.v, 0};
                break;
            case OP_EQ:
                a = (bg_dual){a.v == b.v, 0};
                break;
            case OP_NE:
                a = (bg_dual){a.v != b.v, 0};
                break;
            default:
                a = (a.v >= b.v) ? a : b;
                break;
            }
            st[sp - 1] = a;
            break;
        case OP_IF:
            b = st[--sp]; /* else */
            a = st[--sp]; /* then */
            st[sp - 1] = st[sp - 1].v != 0 ? a : b;
            break;
        default: {
            a = st[sp - 1];
            double v = a.v, d = a.d;
            switch (o->code) {
            case OP_SIN:
                a = (bg_dual){sin(v), cos(v) * d};
                break;
            case OP_COS:
                a = (bg_dual){cos(v), -sin(v) * d};
                break;
            case OP_TAN: {
                double c = cos(v);
                a = (bg_dual){tan(v), d / (c * c)};
                break;
            }
            case OP_EXP: {
                double e = exp(v);
                a = (bg_dual){e, e * d};
                break;
            }
            case OP_LOG:
                a = (bg_dual){log(v), d / v};
                break;
            case OP_SQRT: {
                double s = sqrt(v);
                a = (bg_dual){s, d / (2 * s)};
                break;
            }
            case OP_ABS:
                a = (bg_dual){fabs(v), v < 0 ? -d : d};
                break;
            case OP_TANH: {
                double th = tanh(v);
                a = (bg_dual){th, (1 - th * th) * d};
                break;
            }
            case OP_ASIN:
                a = (bg_dual){asin(v), d / sqrt(1 - v * v)};
                break;
            case OP_ACOS:
                a = (bg_dual){acos(v), -d / sqrt(1 - v * v)};
                break;
            case OP_ATAN:
                a = (bg_dual){atan(v), d / (1 + v * v)};
                break;
            case OP_SINH:
                a = (bg_dual){sinh(v), cosh(v) * d};
                break;
            case OP_COSH:
                a = (bg_dual){cosh(v), sinh(v) * d};
                break;
            case OP_STEP:
                a = (bg_dual){v >= 0, 0};
                break;
            default:
                a = (bg_dual){NAN, NAN};
                break;
            }
            st[sp - 1] = a;
        }
        }
    }
    return sp ? st[sp - 1] : (bg_dual){NAN, NAN};
}
