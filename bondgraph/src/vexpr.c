/* Vector and matrix functions in expressions: a field written as "cross(a, b)", "skew(r)",
 * "Rzyx(psi, theta, phi)", "mul(T(R), f(w))", ... is expanded here, symbolically, into one
 * scalar expression per entry, which the ordinary parser then compiles (so every entry is
 * evaluated over dual numbers like any other expression, and constant entries fold). Whole
 * 3-vector references (e(x), f(x), p(x), q(x), s(x) without [k]) inside a vector argument are
 * expanded component-wise: "p(I)/2" as a vector is (p(I)[1]/2, p(I)[2]/2, p(I)[3]/2).
 * Entries that are the literal 0 or 1 are simplified away in products and sums, so that a
 * rotation matrix product stays readable in `scansim bg equations`. */
#include "bondgraph/src/vexpr.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VMAX 16 /* rows and columns */

typedef struct vval {
    int rows, cols;
    char *e[VMAX * VMAX]; /* row-major, malloc'ed */
} vval;

typedef struct vctx {
    char *err;
    size_t errlen;
    int failed;
} vctx;

static void vfail(vctx *c, const char *fmt, ...)
{
    if (c->failed) return;
    c->failed = 1;
    if (!c->err || !c->errlen) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err, c->errlen, fmt, ap);
    va_end(ap);
}

static char *dup_range(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = 0;
    }
    return d;
}

static char *fmt(const char *f, ...)
{
    va_list ap;
    va_start(ap, f);
    int n = vsnprintf(NULL, 0, f, ap);
    va_end(ap);
    char *s = malloc((size_t)n + 1);
    if (!s) return NULL;
    va_start(ap, f);
    vsnprintf(s, (size_t)n + 1, f, ap);
    va_end(ap);
    return s;
}

static void vfree(vval *v)
{
    for (int k = 0; k < v->rows * v->cols; k++)
        free(v->e[k]);
    v->rows = v->cols = 0;
}

static int is_num(const char *s, const char *n)
{
    return !strcmp(s, n);
}

/* a*b, a+b, a-b with 0 and 1 simplified. */
static char *smul(const char *a, const char *b)
{
    if (is_num(a, "0") || is_num(b, "0")) return fmt("0");
    if (is_num(a, "1")) return fmt("%s", b);
    if (is_num(b, "1")) return fmt("%s", a);
    return fmt("(%s)*(%s)", a, b);
}
static char *sadd(const char *a, const char *b, int minus)
{
    if (is_num(b, "0")) return fmt("%s", a);
    if (is_num(a, "0")) return minus ? fmt("-(%s)", b) : fmt("%s", b);
    return minus ? fmt("%s - (%s)", a, b) : fmt("%s + %s", a, b);
}

/* Trimmed [s, s+n). */
static void trim(const char **s, size_t *n)
{
    while (*n && isspace((unsigned char)**s))
        (*s)++, (*n)--;
    while (*n && isspace((unsigned char)(*s)[*n - 1]))
        (*n)--;
}

/* Split [s, s+n) at top-level commas into at most max pieces. Returns the count or -1. */
static int split_args(const char *s, size_t n, const char **at, size_t *len, int max)
{
    int k = 0, depth = 0;
    size_t start = 0;
    for (size_t i = 0; i <= n; i++) {
        char c = i < n ? s[i] : ',';
        if (c == '(' || c == '[') depth++;
        if (c == ')' || c == ']') depth--;
        if (depth < 0) return -1;
        if (c == ',' && depth == 0) {
            if (k == max) return -1;
            at[k] = s + start;
            len[k] = i - start;
            trim(&at[k], &len[k]);
            k++;
            start = i + 1;
        }
    }
    return depth ? -1 : k;
}

static const char *const vfuncs[] = {"cross", "skew", "Rx",  "Ry",  "Rz",           "Rzyx",
                                      "T",     "mul",  "dot", "add", "sub", "cardan_rates",
                                      "mat3"};

/* If [s, s+n) is "name(args)" with a vector function name, its index and the args range. */
static int vcall(const char *s, size_t n, const char **args, size_t *alen)
{
    size_t i = 0;
    while (i < n && (isalnum((unsigned char)s[i]) || s[i] == '_'))
        i++;
    if (!i || i >= n || s[i] != '(' || s[n - 1] != ')') return -1;
    int depth = 0; /* the '(' after the name must close at the very end */
    for (size_t j = i; j < n; j++) {
        depth += s[j] == '(' ? 1 : s[j] == ')' ? -1 : 0;
        if (depth == 0 && j != n - 1) return -1;
    }
    for (size_t f = 0; f < sizeof vfuncs / sizeof vfuncs[0]; f++)
        if (strlen(vfuncs[f]) == i && !strncmp(s, vfuncs[f], i)) {
            *args = s + i + 1;
            *alen = n - i - 2;
            return (int)f;
        }
    return -1;
}

/* Component k (0-based) of scalar text [s, s+n) read as a 3-vector: every whole reference
 * X(name) of X in e f p q s not followed by [ gets [k+1]. *whole counts them. */
static char *component(const char *s, size_t n, int k, int *whole)
{
    size_t cap = 4 * n + 16, o = 0;
    char *d = malloc(cap);
    if (!d) return NULL;
    *whole = 0;
    for (size_t i = 0; i < n;) {
        int starts = (i == 0 || !(isalnum((unsigned char)s[i - 1]) || s[i - 1] == '_')) &&
                     strchr("efpqs", s[i]) && i + 1 < n && s[i + 1] == '(';
        if (starts) {
            size_t j = i + 2;
            while (j < n && s[j] != ')')
                j++;
            if (j < n) {
                size_t after = j + 1;
                while (after < n && isspace((unsigned char)s[after]))
                    after++;
                memcpy(d + o, s + i, j + 1 - i);
                o += j + 1 - i;
                if (after >= n || s[after] != '[') {
                    o += (size_t)sprintf(d + o, "[%d]", k + 1);
                    (*whole)++;
                }
                i = j + 1;
                continue;
            }
        }
        d[o++] = s[i++];
    }
    d[o] = 0;
    return d;
}

static void eval_range(vctx *c, const char *s, size_t n, int want_vector, vval *out);

/* A scalar argument: the text itself, in parentheses. */
static char *scalar_arg(vctx *c, const char *s, size_t n)
{
    vval v = {0};
    eval_range(c, s, n, 0, &v);
    if (c->failed) return NULL;
    if (v.rows != 1 || v.cols != 1) {
        vfree(&v);
        vfail(c, "expected a scalar, got a %d x %d value", v.rows, v.cols);
        return NULL;
    }
    char *r = fmt("(%s)", v.e[0]);
    vfree(&v);
    return r;
}

static void set(vval *v, int i, int j, char *x)
{
    v->e[i * v->cols + j] = x;
}
static const char *get(const vval *v, int i, int j)
{
    return v->e[i * v->cols + j];
}

static void matmul(const vval *a, const vval *b, vval *out, vctx *c)
{
    if (a->cols != b->rows) {
        vfail(c, "mul: a %d x %d times a %d x %d", a->rows, a->cols, b->rows, b->cols);
        return;
    }
    out->rows = a->rows;
    out->cols = b->cols;
    for (int i = 0; i < a->rows; i++)
        for (int j = 0; j < b->cols; j++) {
            char *acc = fmt("0");
            for (int k = 0; k < a->cols; k++) {
                char *p = smul(get(a, i, k), get(b, k, j));
                char *n = sadd(acc, p, 0);
                free(acc);
                free(p);
                acc = n;
            }
            set(out, i, j, acc);
        }
}

/* Rotation about axis (0 x, 1 y, 2 z) by the scalar text a. */
static void rotation(int axis, const char *a, vval *out)
{
    out->rows = out->cols = 3;
    int p = (axis + 1) % 3, q = (axis + 2) % 3; /* the plane turned: p -> q */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            set(out, i, j, i != j ? fmt("0") : i == axis ? fmt("1") : fmt("cos%s", a));
    free(out->e[p * 3 + q]);
    out->e[p * 3 + q] = fmt("-sin%s", a);
    free(out->e[q * 3 + p]);
    out->e[q * 3 + p] = fmt("sin%s", a);
}

static void apply(vctx *c, int f, const char *args, size_t alen, vval *out)
{
    const char *at[4];
    size_t len[4];
    static const int nargs[] = {2, 1, 1, 1, 1, 3, 1, 2, 2, 2, 2, 2, 1};
    int n = split_args(args, alen, at, len, 4);
    if (n != nargs[f]) {
        vfail(c, "%s takes %d argument%s", vfuncs[f], nargs[f], nargs[f] == 1 ? "" : "s");
        return;
    }
    vval a = {0}, b = {0};
    switch (f) {
    case 0: /* cross */
    case 8: /* dot */
        eval_range(c, at[0], len[0], 1, &a);
        eval_range(c, at[1], len[1], 1, &b);
        if (c->failed) break;
        if (a.rows != 3 || b.rows != 3 || a.cols != 1 || b.cols != 1) {
            vfail(c, "%s takes two 3-vectors", vfuncs[f]);
            break;
        }
        if (f == 0) {
            out->rows = 3;
            out->cols = 1;
            for (int i = 0; i < 3; i++) {
                char *p = smul(a.e[(i + 1) % 3], b.e[(i + 2) % 3]);
                char *q = smul(a.e[(i + 2) % 3], b.e[(i + 1) % 3]);
                out->e[i] = sadd(p, q, 1);
                free(p);
                free(q);
            }
        } else {
            vval at_ = {1, 3, {a.e[0], a.e[1], a.e[2]}};
            matmul(&at_, &b, out, c);
        }
        break;
    case 1: /* skew: [r x] */
        eval_range(c, at[0], len[0], 1, &a);
        if (c->failed) break;
        if (a.rows != 3 || a.cols != 1) {
            vfail(c, "skew takes a 3-vector");
            break;
        }
        out->rows = out->cols = 3;
        for (int i = 0; i < 3; i++)
            set(out, i, i, fmt("0"));
        set(out, 0, 1, fmt("-(%s)", a.e[2]));
        set(out, 0, 2, fmt("%s", a.e[1]));
        set(out, 1, 0, fmt("%s", a.e[2]));
        set(out, 1, 2, fmt("-(%s)", a.e[0]));
        set(out, 2, 0, fmt("-(%s)", a.e[1]));
        set(out, 2, 1, fmt("%s", a.e[0]));
        break;
    case 2:
    case 3:
    case 4: { /* Rx, Ry, Rz */
        char *x = scalar_arg(c, at[0], len[0]);
        if (x) rotation(f - 2, x, out);
        free(x);
        break;
    }
    case 5: { /* Rzyx(psi, theta, phi) = Rz(psi) Ry(theta) Rx(phi) */
        char *x[3];
        for (int k = 0; k < 3; k++)
            x[k] = scalar_arg(c, at[k], len[k]);
        if (!c->failed) {
            vval z = {0}, y = {0}, xx = {0}, zy = {0};
            rotation(2, x[0], &z);
            rotation(1, x[1], &y);
            rotation(0, x[2], &xx);
            matmul(&z, &y, &zy, c);
            matmul(&zy, &xx, out, c);
            vfree(&z);
            vfree(&y);
            vfree(&xx);
            vfree(&zy);
        }
        for (int k = 0; k < 3; k++)
            free(x[k]);
        break;
    }
    case 6: /* T: transpose */
        eval_range(c, at[0], len[0], 1, &a);
        if (c->failed) break;
        out->rows = a.cols;
        out->cols = a.rows;
        for (int i = 0; i < a.rows; i++)
            for (int j = 0; j < a.cols; j++) {
                out->e[j * a.rows + i] = a.e[i * a.cols + j];
                a.e[i * a.cols + j] = NULL;
            }
        break;
    case 7: /* mul */
        eval_range(c, at[0], len[0], 1, &a);
        eval_range(c, at[1], len[1], 1, &b);
        if (!c->failed) matmul(&a, &b, out, c);
        break;
    case 9:
    case 10: /* add, sub */
        eval_range(c, at[0], len[0], 1, &a);
        eval_range(c, at[1], len[1], 1, &b);
        if (c->failed) break;
        if (a.rows != b.rows || a.cols != b.cols) {
            vfail(c, "%s: a %d x %d and a %d x %d", vfuncs[f], a.rows, a.cols, b.rows, b.cols);
            break;
        }
        out->rows = a.rows;
        out->cols = a.cols;
        for (int k = 0; k < a.rows * a.cols; k++)
            out->e[k] = sadd(a.e[k], b.e[k], f == 10);
        break;
    case 11: { /* cardan_rates(phi, theta): (phi', theta', psi') = W (p, q, r) */
        char *ph = scalar_arg(c, at[0], len[0]), *th = scalar_arg(c, at[1], len[1]);
        if (!c->failed) {
            out->rows = out->cols = 3;
            set(out, 0, 0, fmt("1"));
            set(out, 0, 1, fmt("sin%s*tan%s", ph, th));
            set(out, 0, 2, fmt("cos%s*tan%s", ph, th));
            set(out, 1, 0, fmt("0"));
            set(out, 1, 1, fmt("cos%s", ph));
            set(out, 1, 2, fmt("-sin%s", ph));
            set(out, 2, 0, fmt("0"));
            set(out, 2, 1, fmt("sin%s/cos%s", ph, th));
            set(out, 2, 2, fmt("cos%s/cos%s", ph, th));
        }
        free(ph);
        free(th);
        break;
    }
    case 12: { /* mat3(v): a 9-component signal read as a 3 x 3 matrix, row-major */
        int whole = 0;
        out->rows = out->cols = 3;
        for (int k = 0; k < 9; k++)
            out->e[k] = component(at[0], len[0], k, &whole);
        if (!whole) vfail(c, "mat3 takes a whole 9-component variable, as mat3(s(R))");
        break;
    }
    default:
        break;
    }
    vfree(&a);
    vfree(&b);
}

/* Evaluate [s, s+n): a vector-function call, a list [a, b, ...] or [[..], [..]], or scalar
 * text (a 3-vector when want_vector and it holds whole vector references). */
static void eval_range(vctx *c, const char *s, size_t n, int want_vector, vval *out)
{
    if (c->failed) return;
    trim(&s, &n);
    out->rows = out->cols = 0;
    const char *args;
    size_t alen;
    int f = vcall(s, n, &args, &alen);
    if (f >= 0) {
        apply(c, f, args, alen, out);
        return;
    }
    if (n >= 2 && s[0] == '[' && s[n - 1] == ']') {
        const char *at[VMAX];
        size_t len[VMAX];
        int k = split_args(s + 1, n - 2, at, len, VMAX);
        if (k < 1) {
            vfail(c, "a list of at most %d entries", VMAX);
            return;
        }
        for (int i = 0; i < k && !c->failed; i++) {
            vval row = {0};
            eval_range(c, at[i], len[i], 0, &row);
            if (c->failed) break;
            if (row.rows > 1 && row.cols == 1) { /* a row given as [a, b, c] */
                row.cols = row.rows;
                row.rows = 1;
            }
            if (row.rows != 1 || (i && row.cols != out->cols)) {
                vfree(&row);
                vfail(c, "the rows of a matrix have one length");
                break;
            }
            out->cols = row.cols;
            for (int j = 0; j < row.cols; j++)
                out->e[i * row.cols + j] = row.e[j];
            out->rows = i + 1;
        }
        return; /* [a, b, c] is a column vector, [[a, b], [c, d]] a matrix */
    }
    int whole = 0;
    char *first = component(s, n, 0, &whole);
    if (!first) {
        vfail(c, "out of memory");
        return;
    }
    if (!want_vector || !whole) {
        free(first);
        out->rows = out->cols = 1;
        out->e[0] = dup_range(s, n);
        return;
    }
    out->rows = 3;
    out->cols = 1;
    out->e[0] = first;
    out->e[1] = component(s, n, 1, &whole);
    out->e[2] = component(s, n, 2, &whole);
}

int bg_vexpr_is_vector(const char *text)
{
    const char *args;
    size_t alen, n = strlen(text);
    const char *s = text;
    trim(&s, &n);
    return vcall(s, n, &args, &alen) >= 0;
}

int bg_vexpr_expand(const char *text, char ***entries, int *rows, int *cols, char *err,
                    size_t errlen)
{
    vctx c = {err, errlen, 0};
    vval v = {0};
    *entries = NULL;
    eval_range(&c, text, strlen(text), 1, &v);
    if (c.failed) {
        vfree(&v);
        return -1;
    }
    char **e = malloc(sizeof(char *) * (size_t)(v.rows * v.cols));
    if (!e) {
        vfree(&v);
        if (err && errlen) snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int k = 0; k < v.rows * v.cols; k++)
        e[k] = v.e[k];
    *entries = e;
    *rows = v.rows;
    *cols = v.cols;
    return 0;
}

void bg_vexpr_free(char **entries, int n)
{
    if (!entries) return;
    for (int k = 0; k < n; k++)
        free(entries[k]);
    free(entries);
}
