/* scansim bg: the bond-graph engine's commands (analyze, equations, dot, simulate). */
#include "commands.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "bondgraph/bg.h"
#include "render/csv.h"
#include "render/files.h"
#include "render/plot.h"

static void usage(FILE *to)
{
    fprintf(to,
            "usage: scansim bg analyze FILE [--json]\n"
            "       scansim bg equations FILE\n"
            "       scansim bg dot FILE [--power]  (render with: dot -Tpng -o bg.png)\n"
            "       scansim bg simulate FILE --until T [--rtol R] [--atol A] [--dt D] [--out DIR]\n"
            "simulate writes DIR/bg.csv (t, the outputs, E_stored, P_dissipated; units in\n"
            "bg.units.csv) and DIR/bg.png;\n"
            "DIR defaults to out/bg. Every command takes --set NAME=VALUE (repeatable) to\n"
            "override a parameter of the file. scansim bg SUBCOMMAND --help says what each does.\n");
}

/* What each subcommand does and writes (scansim bg SUB --help). */
static const struct {
    const char *name, *help;
} subcommand_help[] = {
    {"analyze",
     "usage: scansim bg analyze FILE [--json] [--set NAME=VALUE ...]\n"
     "Assigns causality (SCAP) to the bond graph in FILE, finds its zero-order causal paths and\n"
     "chooses break variables. Writes to stdout: elements and bonds, the storage elements in\n"
     "derivative causality, the ZCPs by class with their ends and bonds, the break variables\n"
     "and the size of the DAE (differential and algebraic unknowns); with --json one JSON\n"
     "object with the same content. Warnings (bonds pointing out of an R, C or I) go to\n"
     "stderr. Exit status 0, or 2 with file:line: element: message on bad input.\n"},
    {"equations",
     "usage: scansim bg equations FILE [--set NAME=VALUE ...]\n"
     "Writes to stdout the sorted causal equations of FILE, one per line with the element that\n"
     "owns each, then the differential equations d/dt x = rate and the algebraic constraints\n"
     "0 = z - z* of the break variables.\n"},
    {"dot",
     "usage: scansim bg dot FILE [--power] [--set NAME=VALUE ...]\n"
     "Writes to stdout a Graphviz drawing of FILE: elements, bonds as half-arrows with their\n"
     "causal strokes, bonds on zero-order causal paths highlighted, signal blocks and\n"
     "modulations dashed (--power: without them). Render it with\n"
     "  scansim bg dot FILE | dot -Tpng -o graph.png\n"},
    {"simulate",
     "usage: scansim bg simulate FILE --until T [--rtol R] [--atol A] [--dt D] [--out DIR]\n"
     "                           [--set NAME=VALUE ...] [--input NAME=VALUE ...]\n"
     "Solves the bond graph's DAE with SUNDIALS IDA from t = 0 to T seconds (consistent initial\n"
     "values by IDACalcIC). Writes DIR/bg.csv (column t, one column per output named as in the\n"
     "file, E_stored in J and P_dissipated in W, one row every D seconds, default T/1000) and\n"
     "DIR/bg.png (the outputs over time). DIR defaults to out/bg; R and A default to 1e-8 and\n"
     "1e-10 (R in [1e-13, 1), A > 0, D in (0, T]). --input holds the C callback cb(NAME) of\n"
     "the file at VALUE (a model's inputs, e.g. --input theta_d=0.0873 for servo_axis.yaml).\n"},
};

/* Prints the help of subcommand sub to stdout and returns 1, or returns 0 if there is none. */
static int subcommand_usage(const char *sub)
{
    for (size_t k = 0; k < sizeof subcommand_help / sizeof subcommand_help[0]; k++)
        if (!strcmp(sub, subcommand_help[k].name)) {
            fputs(subcommand_help[k].help, stdout);
            return 1;
        }
    return 0;
}

static int wants_help(int argc, char **argv)
{
    for (int i = 0; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) return 1;
    return 0;
}

#define MAXSET 64

/* The smallest --rtol: some 500 times double's rounding unit (2.2e-16); IDA's error test
 * cannot be met below that. */
#define BG_CLI_RTOL_MIN 1e-13

/* Parameter overrides from --set NAME=VALUE options. */
typedef struct overrides {
    const char *names[MAXSET];
    double values[MAXSET];
    char buf[MAXSET][64];
    int n;
} overrides;

/* Parse "NAME=VALUE" (of option opt) into o. Returns 0 or -1 (message printed). */
static int add_pair(overrides *o, const char *opt, const char *arg)
{
    const char *eq = strchr(arg, '=');
    char *end;
    if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof o->buf[0] || o->n >= MAXSET) {
        fprintf(stderr, "scansim bg: %s NAME=VALUE (got '%s')\n", opt, arg);
        return -1;
    }
    double v = strtod(eq + 1, &end);
    if (end == eq + 1 || *end) {
        fprintf(stderr, "scansim bg: %s %s: not a number\n", opt, arg);
        return -1;
    }
    memcpy(o->buf[o->n], arg, (size_t)(eq - arg));
    o->buf[o->n][eq - arg] = 0;
    o->names[o->n] = o->buf[o->n];
    o->values[o->n++] = v;
    return 0;
}

static int add_override(overrides *o, const char *arg)
{
    return add_pair(o, "--set", arg);
}

/* A model input held constant (--input): value, derivative 0. */
static int constant_input(void *user, double t, bg_dual *out)
{
    (void)t;
    *out = (bg_dual){*(const double *)user, 0};
    return 0;
}

static bg_model *load(const char *path, const overrides *o, const overrides *inputs)
{
    char err[512];
    bg_model *m = bg_model_load_with(path, o->names, o->values, o->n, err, sizeof err);
    if (!m) {
        fprintf(stderr, "scansim bg: %s\n", err);
        return NULL;
    }
    for (int k = 0; inputs && k < inputs->n; k++)
        if (bg_model_set_callback(m, inputs->names[k], constant_input,
                                  (void *)&inputs->values[k])) {
            fprintf(stderr, "scansim bg: --input %s: not a name\n", inputs->names[k]);
            bg_model_destroy(m);
            return NULL;
        }
    if (bg_model_analyze(m, err, sizeof err)) {
        fprintf(stderr, "scansim bg: %s\n", err);
        bg_model_destroy(m);
        return NULL;
    }
    bg_summary s;
    if (!bg_model_summary(m, &s) && s.outward) bg_model_write_warnings(m, stderr);
    if (!bg_model_summary(m, &s) && s.unconnected)
        fprintf(stderr,
                "scansim bg: warning: %s: %d element%s declared without a bond (ignored; "
                "see 'scansim bg analyze')\n",
                path, s.unconnected, s.unconnected == 1 ? "" : "s");
    return m;
}

typedef struct rows {
    rnd_csv *csv;
    double *data; /* n x (1 + ncols) */
    size_t n, cap;
    int ncols;
} rows;

static int observe(void *user, double t, const double *out, int n)
{
    rows *r = user;
    if (r->n == r->cap) {
        size_t c = r->cap ? 2 * r->cap : 1024;
        double *d = realloc(r->data, sizeof(double) * c * (size_t)(n + 1));
        if (!d) return -1;
        r->data = d;
        r->cap = c;
    }
    double *row = r->data + r->n * (size_t)(n + 1);
    row[0] = t;
    memcpy(row + 1, out, sizeof(double) * (size_t)n);
    r->n++;
    return rnd_csv_row(r->csv, row) < 0 ? -1 : 0;
}


/* The unit of output column c (0 is t; then bg_model_output_count's numbering shifted by one)
 * as bg.units.csv and bg.png give it. A bond graph has no physical domains, so an output's
 * unit is the SI unit of what it refers to in the bond's domain (an effort is V, N or N m ...),
 * named by its kind; an expression's is that of the expression. The kind is read from the
 * output's expression, so that a named output ({i: "f(J_e)"}) has its reference's. */
static rnd_csv_column column_unit(const bg_model *m, const char *const *names, int c)
{
    static const struct { char prefix[3]; const char *unit, *what; } kinds[] = {
        {"e(", "SI effort", "effort (V, N, N m, Pa by the bond's domain)"},
        {"f(", "SI flow", "flow (A, m/s, rad/s, m^3/s by the bond's domain)"},
        {"q(", "SI displacement", "displacement of a C element (C, m, rad, m^3)"},
        {"p(", "SI momentum", "momentum of an I element (V s, N s, N m s, Pa s)"},
        {"s(", "SI", "output of a signal block, in the unit of its expression"}};
    const char *nm = names[c];
    if (c == 0) return (rnd_csv_column){nm, "s", "time"};
    if (!strcmp(nm, "E_stored")) return (rnd_csv_column){nm, "J", "energy stored in the C and I elements"};
    if (!strcmp(nm, "P_dissipated")) return (rnd_csv_column){nm, "W", "power dissipated in the R elements"};
    rnd_csv_column col = {nm, "SI", "an output expression, in the SI unit of what it computes"};
    const char *x = bg_model_output_text(m, c - 1);
    if (!x) x = nm;
    /* k(NAME) alone: the name between the parentheses holds no operator or parenthesis
     * (e(R1) is an effort; e(R1)*f(R1) is an expression) */
    size_t len = strlen(x), inner = len > 3 ? len - 3 : 0;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        if (len > 3 && !strncmp(x, kinds[k].prefix, 2) && x[len - 1] == ')' &&
            strcspn(x + 2, "()+-*/^ ") >= inner)
            col.unit = kinds[k].unit, col.description = kinds[k].what;
    return col;
}

/* bg.units.csv beside csvpath: column_unit of each of the ncols columns. */
static int write_output_units(const char *csvpath, const bg_model *m, const char *const *names,
                              int ncols, char *err, size_t errlen)
{
    rnd_csv_column *cols = malloc(sizeof *cols * (size_t)ncols);
    if (!cols) {
        snprintf(err, errlen, "%s: out of memory", csvpath);
        return -1;
    }
    for (int c = 0; c < ncols; c++)
        cols[c] = column_unit(m, names, c);
    int rc = rnd_csv_write_units(csvpath, cols, ncols, err, errlen);
    free(cols);
    return rc;
}

static int simulate(const char *path, int argc, char **argv)
{
    bg_sim_options opt = {0};
    overrides set = {0}, inputs = {0};
    const char *dir = "out/bg";
    int given_rtol = 0, given_atol = 0, given_dt = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (i + 1 >= argc) {
            fprintf(stderr, "scansim bg simulate: %s needs a value\n", a);
            return 2;
        }
        char *end;
        double v = 0;
        if (!strcmp(a, "--set") || !strcmp(a, "--input")) {
            if (add_pair(a[2] == 's' ? &set : &inputs, a, argv[i + 1])) return 2;
            i++;
            continue;
        }
        if (strcmp(a, "--out")) {
            v = strtod(argv[i + 1], &end);
            if (*end || end == argv[i + 1]) {
                fprintf(stderr, "scansim bg simulate: %s: not a number: %s\n", a, argv[i + 1]);
                return 2;
            }
        }
        if (!strcmp(a, "--until"))
            opt.t_end = v;
        else if (!strcmp(a, "--rtol"))
            opt.rtol = v, given_rtol = 1;
        else if (!strcmp(a, "--atol"))
            opt.atol = v, given_atol = 1;
        else if (!strcmp(a, "--dt"))
            opt.dt_out = v, given_dt = 1;
        else if (!strcmp(a, "--out"))
            dir = argv[i + 1];
        else {
            fprintf(stderr, "scansim bg simulate: unknown option %s\n", a);
            return 2;
        }
        i++;
    }
    if (!(opt.t_end > 0 && opt.t_end <= 1e9)) {
        fprintf(stderr, "scansim bg simulate: --until T (s, 0 < T <= 1e9) is required\n");
        return 2;
    }
    /* what IDA can honour (0 in bg_sim_options means the default: never pass it on) */
    if (given_rtol && !(opt.rtol >= BG_CLI_RTOL_MIN && opt.rtol < 1)) {
        fprintf(stderr, "scansim bg simulate: --rtol %g: must be in [%g, 1) (default 1e-8; below %g it is "
                        "under the arithmetic's rounding)\n", opt.rtol, BG_CLI_RTOL_MIN, BG_CLI_RTOL_MIN);
        return 2;
    }
    if (given_atol && !(opt.atol > 0 && opt.atol < 1e300)) {
        fprintf(stderr, "scansim bg simulate: --atol %g: must be > 0 (default 1e-10)\n", opt.atol);
        return 2;
    }
    if (given_dt && !(opt.dt_out > 0 && opt.dt_out <= opt.t_end)) {
        fprintf(stderr, "scansim bg simulate: --dt %g: must be in (0, T] with T = --until %g (default T/1000)\n",
                opt.dt_out, opt.t_end);
        return 2;
    }
    bg_model *m = load(path, &set, &inputs);
    if (!m) return 2;
    int n = bg_model_output_count(m);
    const char **names = malloc(sizeof(char *) * (size_t)(n + 1));
    char csvpath[1100], pngpath[1100], err[1300];
    snprintf(csvpath, sizeof csvpath, "%s/bg.csv", dir);
    snprintf(pngpath, sizeof pngpath, "%s/bg.png", dir);
    rows r = {0};
    r.ncols = n;
    int rc = 0;
    if (!names || rnd_mkdir_p(dir, NULL, 0)) {
        fprintf(stderr, "scansim bg simulate: cannot create %s\n", dir);
        rc = 1;
        goto done;
    }
    names[0] = "t";
    for (int k = 0; k < n; k++)
        names[k + 1] = bg_model_output_name(m, k);
    if (!(r.csv = rnd_csv_open(csvpath, names, n + 1, err, sizeof err)) ||
        write_output_units(csvpath, m, names, n + 1, err, sizeof err)) {
        fprintf(stderr, "scansim bg simulate: %s\n", err);
        rc = 1;
        goto done;
    }
    long steps = 0;
    if (bg_simulate(m, &opt, observe, &r, &steps, err, sizeof err)) {
        fprintf(stderr, "scansim bg simulate: %s\n", err);
        rc = 1; /* the CSV keeps the rows up to the failure */
    }
    if (rnd_csv_close(r.csv) < 0) rc = 1;
    r.csv = NULL;
    if (r.n > 1) {
        double *t = malloc(sizeof(double) * r.n), *cols = malloc(sizeof(double) * r.n * (size_t)n);
        rnd_series *ser = malloc(sizeof(rnd_series) * (size_t)n);
        rnd_panel *pan = malloc(sizeof(rnd_panel) * (size_t)n);
        char(*ylabel)[160] = malloc(sizeof *ylabel * (size_t)n);
        if (t && cols && ser && pan && ylabel) {
            for (size_t i = 0; i < r.n; i++) {
                t[i] = r.data[i * (size_t)(n + 1)];
                for (int k = 0; k < n; k++)
                    cols[(size_t)k * r.n + i] = r.data[i * (size_t)(n + 1) + 1 + k];
            }
            for (int k = 0; k < n; k++) {
                /* The y label is the column and its unit as "t (s)" below: J, W, or "SI"
                 * for bg.units.csv's "SI effort", "SI flow" ... (the file has no domains, so
                 * the unit is the SI one of the bond's; "(SI displacement)" would not fit a
                 * panel). The kind is in the reference, e(R1); a named output's curve is
                 * called by its expression, so that i (SI) shows f(J_e) in the legend. */
                const char *unit = column_unit(m, names, k + 1).unit;
                const char *text = bg_model_output_text(m, k);
                snprintf(ylabel[k], sizeof ylabel[k], "%s (%s)", names[k + 1],
                         strncmp(unit, "SI", 2) ? unit : "SI");
                ser[k] = (rnd_series){text ? text : names[k + 1], cols + (size_t)k * r.n};
                pan[k] = (rnd_panel){ylabel[k], &ser[k], 1};
            }
            rnd_figure fig = {0};
            fig.title = path;
            fig.xlabel = "t (s)";
            if (rnd_plot_panels(pngpath, &fig, t, r.n, pan, n, err, sizeof err)) {
                fprintf(stderr, "scansim bg simulate: %s\n", err);
                rc = 1;
            }
        }
        free(t);
        free(cols);
        free(ser);
        free(pan);
        free(ylabel);
    }
    if (!rc)
        printf("%s: %zu samples, %ld IDA steps -> %s, %s\n", path, r.n, steps, csvpath, pngpath);
done:
    rnd_csv_close(r.csv);
    free(r.data);
    free(names);
    bg_model_destroy(m);
    return rc;
}

int cmd_bg(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const char *sub = argv[1];
    if (wants_help(argc - 2, argv + 2)) {
        if (subcommand_usage(sub)) return 0;
        fprintf(stderr, "scansim bg: unknown subcommand '%s'\n", sub);
        usage(stderr);
        return 2;
    }
    if (argc < 3) {
        usage(stderr);
        return 2;
    }
    const char *path = argv[2];
    if (!strcmp(sub, "simulate")) return simulate(path, argc - 3, argv + 3);
    int json = 0, power_only = 0;
    overrides set = {0};
    for (int i = 3; i < argc; i++) {
        if (!strcmp(argv[i], "--json") && !strcmp(sub, "analyze")) {
            json = 1;
        } else if (!strcmp(argv[i], "--power") && !strcmp(sub, "dot")) {
            power_only = 1;
        } else if (!strcmp(argv[i], "--set") && i + 1 < argc) {
            if (add_override(&set, argv[++i])) return 2;
        } else {
            fprintf(stderr, "scansim bg %s: unknown option %s\n", sub, argv[i]);
            return 2;
        }
    }
    if (strcmp(sub, "analyze") && strcmp(sub, "equations") && strcmp(sub, "dot")) {
        fprintf(stderr, "scansim bg: unknown subcommand '%s'\n", sub);
        usage(stderr);
        return 2;
    }
    bg_model *m = load(path, &set, NULL);
    if (!m) return 2;
    int rc = !strcmp(sub, "analyze")     ? bg_model_write_analysis(m, stdout, json)
             : !strcmp(sub, "equations") ? bg_model_write_equations(m, stdout)
                                         : bg_model_write_dot_options(m, stdout,
                                                                     power_only ? BG_DOT_POWER_ONLY
                                                                                : 0);
    bg_model_destroy(m);
    return rc ? 1 : 0;
}
