/* Loading and checking a sweep file (std_sweep.h, docs/sweeps.md). */
#define _POSIX_C_SOURCE 200809L
#include "parse_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void std_sweep_free(std_sweep *sw)
{
    if (!sw) return;
    for (int i = 0; i < sw->nparams; i++) free(sw->params[i].values);
    free(sw->params);
    free(sw->figures);
    scn_scene_free(sw->base);
    free(sw);
}

/* The distribution of one parameter entry (everything but its key). */
static int parse_dist(ydoc *d, yaml_node_t *n, const char *path, std_param *p)
{
    static const char *const dists[] = {"values", "uniform", "normal", "tolerance"};
    yaml_node_t *v = NULL;
    int which = -1;
    char k[200];
    for (int i = 0; i < 4; i++) {
        yaml_node_t *x = ydoc_get(d, n, dists[i]);
        if (!x) continue;
        if (which >= 0)
            return ydoc_fail(d, x, YDOC_ERR_INPUT, path, "give one of values, uniform, normal, tolerance (found %s and %s)",
                            dists[which], dists[i]);
        which = i;
        v = x;
    }
    if (which < 0) return ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, path, "missing its variation: values, uniform, normal or tolerance");
    snprintf(k, sizeof k, "%s.%s", path, dists[which]);
    p->dist = (std_dist)which;
    if (which == STD_DIST_TOLERANCE) {
        const char *t = ydoc_text(v);
        char *end;
        double tol = t ? strtod(t, &end) : NAN;
        if (t && end != t && *end == '%' && end[1] == '\0') tol /= 100.0;
        else if (ydoc_number(d, v, k, &tol)) return -1;
        if (!(tol > 0 && tol < 1))
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "a relative tolerance in (0, 1), e.g. 0.1 or \"10%%\"; got %s", t);
        if (p->base == 0)
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is 0 in the base scene: a relative tolerance would not vary it "
                            "(use uniform: [lo, hi])", p->key);
        p->tol = tol;
        p->lo = p->base * (1 - tol);
        p->hi = p->base * (1 + tol);
        if (p->lo > p->hi) {
            double s = p->lo;
            p->lo = p->hi;
            p->hi = s;
        }
        return 0;
    }
    int len = ydoc_seq_len(v);
    if (which == STD_DIST_VALUES) {
        if (len < 1) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be a non-empty list of numbers");
        if (!(p->values = calloc((size_t)len, sizeof *p->values))) return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, k, "out of memory");
        p->nvalues = len;
        for (int i = 0; i < len; i++) {
            char ki[220];
            snprintf(ki, sizeof ki, "%s[%d]", k, i);
            if (ydoc_number(d, ydoc_seq_item(d, v, i), ki, &p->values[i])) return -1;
        }
        return 0;
    }
    double a, b;
    if (len != 2) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, which == STD_DIST_UNIFORM ? "must be [lo, hi]" : "must be [mean, sd]");
    if (ydoc_number(d, ydoc_seq_item(d, v, 0), k, &a) || ydoc_number(d, ydoc_seq_item(d, v, 1), k, &b)) return -1;
    if (which == STD_DIST_UNIFORM) {
        if (!(b > a)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "hi (%g) must be above lo (%g)", b, a);
        p->lo = a;
        p->hi = b;
    } else {
        if (!(b > 0)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "sd must be > 0, got %g", b);
        p->mean = a;
        p->sd = b;
    }
    return 0;
}

/* One entry of `parameters:`; `key:` may be a list, which adds one parameter per key. */
static int parse_param(ydoc *d, yaml_node_t *n, int idx, std_sweep *sw)
{
    static const char *const keys[] = {"key", "name", "values", "uniform", "normal", "tolerance",
                                       "levels", NULL};
    char path[64];
    snprintf(path, sizeof path, "parameters[%d]", idx);
    if (ydoc_check_keys(d, n, path, keys)) return -1;
    yaml_node_t *kn = ydoc_get(d, n, "key");
    if (!kn) return ydoc_fail(d, n, YDOC_ERR_INPUT, path, "missing key: (a dotted scene key)");
    int nkeys = kn->type == YAML_SEQUENCE_NODE ? ydoc_seq_len(kn) : 1;
    if (nkeys < 1) return ydoc_fail(d, kn, YDOC_ERR_INPUT, path, "key: is an empty list");
    if (nkeys > 1 && ydoc_get(d, n, "name"))
        return ydoc_fail(d, n, YDOC_ERR_INPUT, path, "name: is only for a single key (a list of keys uses the keys as names)");
    std_param *grown = realloc(sw->params, (size_t)(sw->nparams + nkeys) * sizeof *grown);
    if (!grown) return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, path, "out of memory");
    sw->params = grown;
    for (int j = 0; j < nkeys; j++) {
        std_param *p = &sw->params[sw->nparams];
        memset(p, 0, sizeof *p);
        yaml_node_t *kj = kn->type == YAML_SEQUENCE_NODE ? ydoc_seq_item(d, kn, j) : kn;
        char kpath[96];
        snprintf(kpath, sizeof kpath, "%s.key", path);
        if (std_ystr(d, kj, kpath, p->key, sizeof p->key)) return -1;
        p->line = ydoc_line(kj);
        if (std_scene_key_value(d, sw->base, p->key, p->line, kpath, &p->base)) return -1;
        snprintf(p->name, sizeof p->name, "%s", p->key);
        yaml_node_t *v;
        if ((v = ydoc_get(d, n, "name")) && std_ystr(d, v, "name", p->name, sizeof p->name)) return -1;
        p->levels = 0;
        if ((v = ydoc_get(d, n, "levels"))) {
            double lv;
            char lk[96];
            snprintf(lk, sizeof lk, "%s.levels", path);
            if (ydoc_number(d, v, lk, &lv)) return -1;
            if (!(lv >= 2 && lv <= 1e6 && lv == floor(lv))) return ydoc_fail(d, v, YDOC_ERR_INPUT, lk, "must be an integer >= 2");
            p->levels = (int)lv;
        }
        sw->nparams++; /* counted before parse_dist so std_sweep_free releases its values */
        if (parse_dist(d, n, path, p)) return -1;
        for (int i = 0; i < sw->nparams - 1; i++)
            if (!strcmp(sw->params[i].name, p->name))
                return ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, path, "parameter '%s' is given twice", p->name);
        if (sw->design == STD_DESIGN_GRID) {
            if (p->dist == STD_DIST_NORMAL)
                return ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, path, "a grid needs values, uniform or tolerance, not normal");
            if (p->dist != STD_DIST_VALUES && p->levels == 0)
                return ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, path, "a range on a grid needs levels: (how many values)");
        }
    }
    return 0;
}

static int parse_design(ydoc *d, yaml_node_t *root, std_sweep *sw)
{
    static const char *const keys[] = {"type", "samples", "seed", NULL};
    yaml_node_t *n = ydoc_get(d, root, "design");
    if (!n) return ydoc_fail_line(d, 1, YDOC_ERR_INPUT, "design", "missing (type: grid, lhs or monte_carlo)");
    if (ydoc_check_keys(d, n, "design", keys)) return -1;
    yaml_node_t *t = ydoc_get(d, n, "type");
    const char *ty = ydoc_text(t);
    if (!ty) return ydoc_fail(d, n, YDOC_ERR_INPUT, "design.type", "missing (grid, lhs or monte_carlo)");
    if (!strcmp(ty, "grid")) sw->design = STD_DESIGN_GRID;
    else if (!strcmp(ty, "lhs")) sw->design = STD_DESIGN_LHS;
    else if (!strcmp(ty, "monte_carlo")) sw->design = STD_DESIGN_MONTE_CARLO;
    else return ydoc_fail(d, t, YDOC_ERR_INPUT, "design.type", "'%s' is not grid, lhs or monte_carlo", ty);
    yaml_node_t *v;
    double x;
    if ((v = ydoc_get(d, n, "samples"))) {
        if (sw->design == STD_DESIGN_GRID) return ydoc_fail(d, v, YDOC_ERR_INPUT, "design.samples", "a grid's rows are its levels: no samples");
        if (ydoc_number(d, v, "design.samples", &x)) return -1;
        if (!(x >= 1 && x <= 1e8 && x == floor(x))) return ydoc_fail(d, v, YDOC_ERR_INPUT, "design.samples", "must be an integer >= 1");
        sw->samples = (long)x;
    } else if (sw->design != STD_DESIGN_GRID)
        return ydoc_fail(d, n, YDOC_ERR_INPUT, "design.samples", "missing (number of runs)");
    sw->seed = 1;
    if ((v = ydoc_get(d, n, "seed"))) {
        if (ydoc_number(d, v, "design.seed", &x)) return -1;
        if (!(x >= 0 && x <= 4294967295.0 && x == floor(x))) return ydoc_fail(d, v, YDOC_ERR_INPUT, "design.seed", "must be an integer in [0, 2^32)");
        sw->seed = (unsigned long)x;
    }
    return 0;
}

static int parse_plots(ydoc *d, yaml_node_t *root, std_sweep *sw)
{
    static const char *const keys[] = {"histogram", "scatter", "heatmap", NULL};
    yaml_node_t *n = ydoc_get(d, root, "plots"), *v;
    if (!n) return 0;
    if (ydoc_check_keys(d, n, "plots", keys)) return -1;
    if ((v = ydoc_get(d, n, "histogram"))) {
        if (std_ystr(d, v, "plots.histogram", sw->hist, sizeof sw->hist)) return -1;
        if (std_sweep_figure_index(sw, sw->hist) < 0)
            return ydoc_fail(d, v, YDOC_ERR_INPUT, "plots.histogram", "'%s' is not one of the figures", sw->hist);
    }
    const char *names[2] = {"scatter", "heatmap"};
    for (int w = 0; w < 2; w++) {
        if (!(v = ydoc_get(d, n, names[w]))) continue;
        int want = w == 0 ? 2 : 3;
        char k[32];
        snprintf(k, sizeof k, "plots.%s", names[w]);
        if (ydoc_seq_len(v) != want)
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, w == 0 ? "must be [parameter, figure]" : "must be [parameter, parameter, figure]");
        for (int i = 0; i < want; i++) {
            char *dst = w == 0 ? sw->scatter[i] : sw->heatmap[i];
            yaml_node_t *it = ydoc_seq_item(d, v, i);
            if (std_ystr(d, it, k, dst, 64)) return -1;
            int ok = i == want - 1 ? std_sweep_figure_index(sw, dst) >= 0 : std_sweep_param_index(sw, dst) >= 0;
            if (!ok) return ydoc_fail(d, it, YDOC_ERR_INPUT, k, "'%s' is not one of the %s", dst, i == want - 1 ? "figures" : "parameters");
        }
    }
    return 0;
}

std_sweep *std_sweep_load(const char *path, char *err, size_t errlen)
{
    static const char *const keys[] = {"sweep", "description", "scene", "until", "set", "design",
                                       "parameters", "figures", "plots", "keep_runs", NULL};
    std_file f;
    ydoc *d = &f.d;
    if (err && errlen) err[0] = '\0';
    if (std_file_load(&f, path, err, errlen)) return NULL;
    std_sweep *sw = calloc(1, sizeof *sw);
    yaml_node_t *root = std_yroot(d), *v;
    if (!sw || !root || ydoc_check_keys(d, root, "", keys)) goto fail;
    snprintf(sw->file, sizeof sw->file, "%s", path);
    if (std_parse_head(d, root, "sweep", "the sweep's name", sw->name, sizeof sw->name, &sw->base, sw->scene_file,
                       sizeof sw->scene_file))
        goto fail;
    sw->until = scn_scene_until(sw->base);
    if ((v = ydoc_get(d, root, "until"))) {
        if (ydoc_number(d, v, "until", &sw->until)) goto fail;
        if (!(sw->until > 0)) {
            ydoc_fail(d, v, YDOC_ERR_INPUT, "until", "must be > 0 s");
            goto fail;
        }
    }
    if ((v = ydoc_get(d, root, "keep_runs")) && ydoc_bool(d, v, "keep_runs", &sw->keep_runs)) goto fail;
    if (parse_design(d, root, sw)) goto fail;
    yaml_node_t *ps = ydoc_get(d, root, "parameters");
    if (ydoc_seq_len(ps) < 1) {
        ydoc_fail_line(d, ps ? ydoc_line(ps) : 1, YDOC_ERR_INPUT, "parameters", "missing or empty (a list of {key, values|uniform|normal|tolerance})");
        goto fail;
    }
    for (int i = 0; i < ydoc_seq_len(ps); i++)
        if (parse_param(d, ydoc_seq_item(d, ps, i), i, sw)) goto fail;
    yaml_node_t *fs = ydoc_get(d, root, "figures");
    if (!fs) {
        ydoc_fail_line(d, 1, YDOC_ERR_INPUT, "figures", "missing (what to record per run)");
        goto fail;
    }
    if (std_parse_figures(d, fs, "figures", &sw->figures, &sw->nfigures)) goto fail;
    if (sw->nfigures > STD_FIGURES_MAX) {
        ydoc_fail(d, fs, YDOC_ERR_INPUT, "figures", "at most %d figures", STD_FIGURES_MAX);
        goto fail;
    }
    if (parse_plots(d, root, sw)) goto fail;
    if (std_sweep_rows(sw) > 100000000L) {
        ydoc_fail_line(d, 1, YDOC_ERR_INPUT, "parameters", "the grid has more than 1e8 rows");
        goto fail;
    }
    sw->hash = std_hash_file(f.hash, sw->scene_file);
    ydoc_free(d);
    return sw;
fail:
    if (err && errlen && !err[0]) snprintf(err, errlen, "%s: out of memory", path);
    ydoc_free(d);
    std_sweep_free(sw);
    return NULL;
}

int std_sweep_param_index(const std_sweep *sw, const char *name)
{
    for (int i = 0; i < sw->nparams; i++)
        if (!strcmp(sw->params[i].name, name)) return i;
    return -1;
}

int std_sweep_figure_index(const std_sweep *sw, const char *name)
{
    for (int i = 0; i < sw->nfigures; i++)
        if (!strcmp(sw->figures[i].name, name)) return i;
    return -1;
}
