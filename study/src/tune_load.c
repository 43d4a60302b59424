/* Loading and checking a tune file (std_tune.h, docs/sweeps.md). */
#define _POSIX_C_SOURCE 200809L
#include "parse_internal.h"
#include "study/std_tune.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const step_figs[] = {"overshoot_pct", "settling_s", "rise_s", "peak_current_A",
                                        "iae_deg_s", "ise_rad2_s", "error_after_deg", "energy_J"};
static const char *const scan_figs[] = {"error_max_deg", "error_rms_deg", "peak_current_A", "energy_J"};
static const char *const rate_figs[] = {"error_ff_deg", "error_noff_deg", "ff_ratio"};
static const char *const bode_figs[] = {"phase_margin_deg", "gain_margin_db", "gain_margin_low_db",
                                        "crossover_hz", "bandwidth_hz", "resonance_db"};

int std_judge_figure_names(const std_judge *j, const char **names)
{
    const char *const *src = j->kind == STD_JUDGE_STEP ? step_figs : j->kind == STD_JUDGE_SCAN ? scan_figs
                           : j->kind == STD_JUDGE_RATE ? rate_figs : bode_figs;
    int n = j->kind == STD_JUDGE_STEP ? 8 : j->kind == STD_JUDGE_SCAN ? 4 : j->kind == STD_JUDGE_RATE ? 3
          : j->kind == STD_JUDGE_BODE ? 6 : j->nfigures;
    for (int i = 0; i < n; i++) names[i] = j->kind == STD_JUDGE_SCENE ? j->figures[i].name : src[i];
    return n;
}

int std_tune_figure_offsets(const std_tune *t, int *offset)
{
    int k = 0;
    const char *names[STD_JUDGE_FIGURES_MAX];
    for (int j = 0; j < t->njudges; j++) {
        if (offset) offset[j] = k;
        k += std_judge_figure_names(&t->judges[j], names);
    }
    return k;
}

void std_tune_free(std_tune *t)
{
    if (!t) return;
    for (int j = 0; j < t->njudges; j++) {
        scn_scene_free(t->judges[j].scene);
        free(t->judges[j].figures);
    }
    free(t->judges);
    free(t->params);
    free(t->follows);
    free(t->cost);
    free(t->constraints);
    scn_scene_free(t->base);
    free(t);
}

static int parse_param(ydoc *d, yaml_node_t *n, int i, std_tune *t)
{
    static const char *const keys[] = {"key", "name", "min", "max", "start", NULL};
    char path[64], k[96];
    snprintf(path, sizeof path, "parameters[%d]", i);
    if (ydoc_check_keys(d, n, path, keys)) return -1;
    std_param *p = &t->params[i];
    memset(p, 0, sizeof *p);
    p->dist = STD_DIST_UNIFORM;
    p->line = ydoc_line(n);
    yaml_node_t *v;
    snprintf(k, sizeof k, "%s.key", path);
    if (!(v = ydoc_get(d, n, "key"))) return ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, k, "missing (a dotted scene key)");
    if (std_ystr(d, v, k, p->key, sizeof p->key)) return -1;
    if (std_scene_key_value(d, t->base, p->key, ydoc_line(v), k, &p->base)) return -1;
    snprintf(p->name, sizeof p->name, "%s", p->key);
    if ((v = ydoc_get(d, n, "name")) && std_ystr(d, v, "name", p->name, sizeof p->name)) return -1;
    snprintf(k, sizeof k, "%s.min", path);
    if (!(v = ydoc_get(d, n, "min")) || ydoc_number(d, v, k, &p->lo))
        return v ? -1 : ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, k, "missing (the lower bound)");
    snprintf(k, sizeof k, "%s.max", path);
    if (!(v = ydoc_get(d, n, "max")) || ydoc_number(d, v, k, &p->hi))
        return v ? -1 : ydoc_fail_line(d, p->line, YDOC_ERR_INPUT, k, "missing (the upper bound)");
    if (!(p->hi > p->lo)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be above min (%g)", p->lo);
    snprintf(k, sizeof k, "%s.start", path);
    if ((v = ydoc_get(d, n, "start")) && ydoc_number(d, v, k, &p->base)) return -1;
    if (p->base < p->lo || p->base > p->hi)
        return ydoc_fail_line(d, v ? ydoc_line(v) : p->line, YDOC_ERR_INPUT, k, "the start value %g is outside [%g, %g]", p->base, p->lo, p->hi);
    return 0;
}

static int parse_follow(ydoc *d, yaml_node_t *n, int i, std_tune *t)
{
    static const char *const keys[] = {"key", "from", "factor", "offset", NULL};
    char path[64], k[96], from[160];
    snprintf(path, sizeof path, "follow[%d]", i);
    if (ydoc_check_keys(d, n, path, keys)) return -1;
    std_follow *f = &t->follows[i];
    f->factor = 1;
    yaml_node_t *v;
    double dummy;
    snprintf(k, sizeof k, "%s.key", path);
    if (!(v = ydoc_get(d, n, "key"))) return ydoc_fail(d, n, YDOC_ERR_INPUT, k, "missing");
    if (std_ystr(d, v, k, f->key, sizeof f->key) || std_scene_key_value(d, t->base, f->key, ydoc_line(v), k, &dummy))
        return -1;
    snprintf(k, sizeof k, "%s.from", path);
    if (!(v = ydoc_get(d, n, "from"))) return ydoc_fail(d, n, YDOC_ERR_INPUT, k, "missing (a tuned parameter's key or name)");
    if (std_ystr(d, v, k, from, sizeof from)) return -1;
    f->from = -1;
    for (int p = 0; p < t->nparams; p++)
        if (!strcmp(t->params[p].key, from) || !strcmp(t->params[p].name, from)) f->from = p;
    if (f->from < 0) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is not one of the tuned parameters", from);
    snprintf(k, sizeof k, "%s.factor", path);
    if ((v = ydoc_get(d, n, "factor")) && ydoc_number(d, v, k, &f->factor)) return -1;
    snprintf(k, sizeof k, "%s.offset", path);
    if ((v = ydoc_get(d, n, "offset")) && ydoc_number(d, v, k, &f->offset)) return -1;
    return 0;
}

static int parse_judge(ydoc *d, yaml_node_t *n, int i, std_tune *t)
{
    static const char *const keys[] = {"name", "type", "axis", "deg", "hz", "until", "loop", "scene",
                                       "figures", NULL};
    char path[64], k[96];
    snprintf(path, sizeof path, "judges[%d]", i);
    if (ydoc_check_keys(d, n, path, keys)) return -1;
    std_judge *j = &t->judges[i];
    j->line = ydoc_line(n);
    yaml_node_t *v;
    snprintf(k, sizeof k, "%s.name", path);
    if (!(v = ydoc_get(d, n, "name"))) return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing");
    if (std_ystr(d, v, k, j->name, sizeof j->name)) return -1;
    if (strchr(j->name, '.')) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "a judge name cannot contain '.'");
    for (int q = 0; q < i; q++)
        if (!strcmp(t->judges[q].name, j->name)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is used twice", j->name);
    snprintf(k, sizeof k, "%s.type", path);
    const char *ty = ydoc_text(ydoc_get(d, n, "type"));
    if (!ty) return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing (step, scan, rate, bode or scene)");
    if (!strcmp(ty, "step")) j->kind = STD_JUDGE_STEP;
    else if (!strcmp(ty, "scan")) j->kind = STD_JUDGE_SCAN;
    else if (!strcmp(ty, "bode")) j->kind = STD_JUDGE_BODE;
    else if (!strcmp(ty, "scene")) j->kind = STD_JUDGE_SCENE;
    else if (!strcmp(ty, "rate")) j->kind = STD_JUDGE_RATE;
    else return ydoc_fail_line(d, ydoc_line(ydoc_get(d, n, "type")), YDOC_ERR_INPUT, k, "'%s' is not step, scan, rate, bode or scene", ty);
    if (j->kind == STD_JUDGE_SCENE) {
        yaml_node_t *sc = ydoc_get(d, n, "scene");
        if (sc) {
            char rel[512], full[1024];
            scn_error e;
            snprintf(k, sizeof k, "%s.scene", path);
            if (std_ystr(d, sc, k, rel, sizeof rel)) return -1;
            std_yresolve(d, rel, full, sizeof full);
            if (!(j->scene = scn_scene_load(full, &e))) {
                char m[1200];
                return ydoc_fail(d, sc, YDOC_ERR_INPUT, k, "%s", scn_error_format(&e, m, sizeof m));
            }
        } else if (!(j->scene = scn_scene_copy(t->base)))
            return ydoc_fail_line(d, j->line, YDOC_ERR_NOMEM, path, "out of memory");
        j->until = scn_scene_until(j->scene);
        snprintf(k, sizeof k, "%s.figures", path);
        yaml_node_t *fs = ydoc_get(d, n, "figures");
        if (!fs) return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing (a scene judge records figures)");
        if (std_parse_figures(d, fs, k, &j->figures, &j->nfigures)) return -1;
        if (j->nfigures > STD_JUDGE_FIGURES_MAX) return ydoc_fail(d, fs, YDOC_ERR_INPUT, k, "at most %d figures", STD_JUDGE_FIGURES_MAX);
    } else {
        snprintf(k, sizeof k, "%s.axis", path);
        const char *ax = ydoc_text(ydoc_get(d, n, "axis"));
        if (ax && (!strcmp(ax, "azimuth") || !strcmp(ax, "az"))) j->axis = 0;
        else if (ax && (!strcmp(ax, "elevation") || !strcmp(ax, "el"))) j->axis = 1;
        else return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing or not azimuth/elevation");
        if (ydoc_get(d, n, "scene") || ydoc_get(d, n, "figures"))
            return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, path, "scene: and figures: belong to a scene judge");
    }
    if (j->kind == STD_JUDGE_BODE) {
        snprintf(k, sizeof k, "%s.loop", path);
        const char *l = ydoc_text(ydoc_get(d, n, "loop"));
        if (l && !strcmp(l, "position")) j->loop = SRV_LOOP_POSITION;
        else if (l && !strcmp(l, "velocity")) j->loop = SRV_LOOP_VELOCITY;
        else if (l && !strcmp(l, "current")) j->loop = SRV_LOOP_CURRENT;
        else return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing or not position/velocity/current");
    }
    if (j->kind == STD_JUDGE_STEP || j->kind == STD_JUDGE_SCAN || j->kind == STD_JUDGE_RATE) {
        snprintf(k, sizeof k, "%s.deg", path);
        if (!(v = ydoc_get(d, n, "deg")) || ydoc_number(d, v, k, &j->deg))
            return v ? -1 : ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing (step size or scan amplitude, deg; aircraft rate, deg/s)");
        if (j->deg == 0) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must not be 0");
        j->until = j->kind == STD_JUDGE_STEP ? 1.0 : j->kind == STD_JUDGE_RATE ? 2.0 : 8.0;
    }
    if (j->kind == STD_JUDGE_SCAN) {
        snprintf(k, sizeof k, "%s.hz", path);
        if (!(v = ydoc_get(d, n, "hz")) || ydoc_number(d, v, k, &j->hz))
            return v ? -1 : ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "missing (scan frequency, Hz)");
        if (!(j->hz > 0)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be > 0");
    }
    snprintf(k, sizeof k, "%s.until", path);
    if ((v = ydoc_get(d, n, "until"))) {
        if (ydoc_number(d, v, k, &j->until)) return -1;
        if (!(j->until > 0)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be > 0 s");
    }
    if (j->kind == STD_JUDGE_SCAN && !(j->until > 1.0 / j->hz))
        return ydoc_fail_line(d, j->line, YDOC_ERR_INPUT, k, "a scan must run longer than one period (%g s)", 1.0 / j->hz);
    return 0;
}

/* "judge.figure" into r. */
static int parse_ref(ydoc *d, yaml_node_t *v, const char *k, std_tune *t, std_figref *r)
{
    if (std_ystr(d, v, k, r->text, sizeof r->text)) return -1;
    r->line = ydoc_line(v);
    const char *dot = strchr(r->text, '.');
    if (!dot) return ydoc_fail_line(d, r->line, YDOC_ERR_INPUT, k, "'%s' must be judge.figure", r->text);
    for (int j = 0; j < t->njudges; j++) {
        if (strlen(t->judges[j].name) != (size_t)(dot - r->text) || strncmp(t->judges[j].name, r->text, (size_t)(dot - r->text)))
            continue;
        const char *names[STD_JUDGE_FIGURES_MAX];
        int n = std_judge_figure_names(&t->judges[j], names);
        char list[600] = "";
        for (int f = 0; f < n; f++) {
            if (!strcmp(names[f], dot + 1)) {
                r->judge = j;
                r->figure = f;
                return 0;
            }
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", f ? ", " : "", names[f]);
        }
        return ydoc_fail_line(d, r->line, YDOC_ERR_INPUT, k, "judge '%s' has no figure '%s' (it has: %s)", t->judges[j].name, dot + 1, list);
    }
    return ydoc_fail_line(d, r->line, YDOC_ERR_INPUT, k, "no judge is called '%.*s'", (int)(dot - r->text), r->text);
}

static int parse_refs(ydoc *d, yaml_node_t *root, const char *what, std_tune *t, std_figref **out, int *count)
{
    yaml_node_t *s = ydoc_get(d, root, what);
    int n = s ? ydoc_seq_len(s) : 0;
    if (s && n < 0) return ydoc_fail(d, s, YDOC_ERR_INPUT, what, "must be a list");
    if (!strcmp(what, "cost") && n < 1) return ydoc_fail_line(d, s ? ydoc_line(s) : 1, YDOC_ERR_INPUT, what, "missing or empty (a list of {figure, weight})");
    *out = calloc((size_t)(n > 0 ? n : 1), sizeof **out);
    if (!*out) return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, what, "out of memory");
    *count = n;
    for (int i = 0; i < n; i++) {
        yaml_node_t *it = ydoc_seq_item(d, s, i), *v;
        char path[64], k[96];
        snprintf(path, sizeof path, "%s[%d]", what, i);
        std_figref *r = &(*out)[i];
        static const char *const ckeys[] = {"figure", "weight", NULL}, *const kkeys[] = {"figure", "max", "min", NULL};
        if (ydoc_check_keys(d, it, path, !strcmp(what, "cost") ? ckeys : kkeys)) return -1;
        snprintf(k, sizeof k, "%s.figure", path);
        if (!(v = ydoc_get(d, it, "figure"))) return ydoc_fail(d, it, YDOC_ERR_INPUT, k, "missing (judge.figure)");
        if (parse_ref(d, v, k, t, r)) return -1;
        if (!strcmp(what, "cost")) {
            r->weight = 1;
            snprintf(k, sizeof k, "%s.weight", path);
            if ((v = ydoc_get(d, it, "weight")) && ydoc_number(d, v, k, &r->weight)) return -1;
            continue;
        }
        yaml_node_t *mx = ydoc_get(d, it, "max"), *mn = ydoc_get(d, it, "min");
        if (!mx == !mn) return ydoc_fail(d, it, YDOC_ERR_INPUT, path, "give one of max: or min:");
        r->upper = mx != NULL;
        snprintf(k, sizeof k, "%s.%s", path, mx ? "max" : "min");
        if (ydoc_number(d, mx ? mx : mn, k, &r->bound)) return -1;
    }
    return 0;
}

static int parse_method(ydoc *d, yaml_node_t *root, std_tune *t)
{
    static const char *const keys[] = {"global", "local", "global_evaluations", "local_evaluations", "seed", NULL};
    snprintf(t->global, sizeof t->global, "GN_ISRES");
    snprintf(t->local, sizeof t->local, "LN_COBYLA");
    t->global_evals = 60;
    t->local_evals = 60;
    t->seed = 1;
    yaml_node_t *m = ydoc_get(d, root, "method"), *v;
    if (!m) return 0;
    if (ydoc_check_keys(d, m, "method", keys)) return -1;
    const char *names[2] = {"global", "local"};
    char *dst[2] = {t->global, t->local};
    for (int w = 0; w < 2; w++) {
        if (!(v = ydoc_get(d, m, names[w]))) continue;
        char k[32];
        snprintf(k, sizeof k, "method.%s", names[w]);
        if (std_ystr(d, v, k, dst[w], 32)) return -1;
        if ((int)nlopt_algorithm_from_string(dst[w]) < 0)
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is not an NLopt algorithm (e.g. GN_ISRES, LN_COBYLA)", dst[w]);
        int is_global = dst[w][0] == 'G', derivative_free = dst[w][1] == 'N';
        if (w == 0 && !is_global) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is not a global (GN_/GD_) method", dst[w]);
        if (w == 1 && (dst[w][0] != 'L' || !derivative_free))
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is not a local derivative-free (LN_) method", dst[w]);
    }
    const char *counts[2] = {"global_evaluations", "local_evaluations"};
    int *cdst[2] = {&t->global_evals, &t->local_evals};
    for (int w = 0; w < 2; w++) {
        double x;
        char k[48];
        snprintf(k, sizeof k, "method.%s", counts[w]);
        if (!(v = ydoc_get(d, m, counts[w]))) continue;
        if (ydoc_number(d, v, k, &x)) return -1;
        if (!(x >= 0 && x <= 1e6 && x == floor(x))) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be an integer >= 0");
        *cdst[w] = (int)x;
    }
    if ((v = ydoc_get(d, m, "seed"))) {
        double x;
        if (ydoc_number(d, v, "method.seed", &x)) return -1;
        if (!(x >= 0 && x == floor(x))) return ydoc_fail(d, v, YDOC_ERR_INPUT, "method.seed", "must be an integer >= 0");
        t->seed = (unsigned long)x;
    }
    return 0;
}

std_tune *std_tune_load(const char *path, char *err, size_t errlen)
{
    static const char *const keys[] = {"tune", "description", "scene", "set", "parameters", "follow", "judges",
                                       "cost", "constraints", "method", NULL};
    std_file f;
    ydoc *d = &f.d;
    if (err && errlen) err[0] = '\0';
    if (std_file_load(&f, path, err, errlen)) return NULL;
    std_tune *t = calloc(1, sizeof *t);
    yaml_node_t *root = std_yroot(d);
    if (!t || !root || ydoc_check_keys(d, root, "", keys)) goto fail;
    snprintf(t->file, sizeof t->file, "%s", path);
    if (std_parse_head(d, root, "tune", "the tuning's name", t->name, sizeof t->name, &t->base, t->scene_file,
                       sizeof t->scene_file))
        goto fail;
    yaml_node_t *ps = ydoc_get(d, root, "parameters");
    t->nparams = ydoc_seq_len(ps);
    if (t->nparams < 1) {
        ydoc_fail_line(d, ps ? ydoc_line(ps) : 1, YDOC_ERR_INPUT, "parameters", "missing or empty (a list of {key, min, max})");
        goto fail;
    }
    if (!(t->params = calloc((size_t)t->nparams, sizeof *t->params))) goto fail;
    for (int i = 0; i < t->nparams; i++)
        if (parse_param(d, ydoc_seq_item(d, ps, i), i, t)) goto fail;
    yaml_node_t *fs = ydoc_get(d, root, "follow");
    int nf = fs ? ydoc_seq_len(fs) : 0;
    if (fs && nf < 0) {
        ydoc_fail(d, fs, YDOC_ERR_INPUT, "follow", "must be a list of {key, from, factor, offset}");
        goto fail;
    }
    t->follows = calloc((size_t)(nf > 0 ? nf : 1), sizeof *t->follows);
    t->nfollows = nf;
    for (int i = 0; t->follows && i < nf; i++)
        if (parse_follow(d, ydoc_seq_item(d, fs, i), i, t)) goto fail;
    yaml_node_t *js = ydoc_get(d, root, "judges");
    int nj = ydoc_seq_len(js);
    if (nj < 1) {
        ydoc_fail_line(d, js ? ydoc_line(js) : 1, YDOC_ERR_INPUT, "judges", "missing or empty (step, scan, bode or scene judges)");
        goto fail;
    }
    if (!(t->judges = calloc((size_t)nj, sizeof *t->judges))) goto fail;
    t->njudges = nj;
    for (int i = 0; i < nj; i++)
        if (parse_judge(d, ydoc_seq_item(d, js, i), i, t)) goto fail;
    if (parse_refs(d, root, "cost", t, &t->cost, &t->ncost)) goto fail;
    if (parse_refs(d, root, "constraints", t, &t->constraints, &t->nconstraints)) goto fail;
    if (parse_method(d, root, t)) goto fail;
    ydoc_free(d);
    return t;
fail:
    if (err && errlen && !err[0]) snprintf(err, errlen, "%s: out of memory", path);
    ydoc_free(d);
    std_tune_free(t);
    return NULL;
}
