/* Figures and the base scene, as the sweep and tune files give them (parse_internal.h). */
#define _POSIX_C_SOURCE 200809L
#include "parse_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    const char *name;
    std_reduce r;
} reductions[] = {{"max", STD_RED_MAX},   {"min", STD_RED_MIN},     {"max_abs", STD_RED_MAX_ABS},
                  {"mean", STD_RED_MEAN}, {"rms", STD_RED_RMS},     {"final", STD_RED_FINAL},
                  {"time_above", STD_RED_TIME_ABOVE}};

int std_parse_figure(ydoc *d, yaml_node_t *n, const char *path, std_figure *f)
{
    static const char *const keys[] = {"name", "summary", "column", "reduce", "from", "to",
                                       "bound", "scale", NULL};
    if (ydoc_check_keys(d, n, path, keys)) return -1;
    char k[256];
    memset(f, 0, sizeof *f);
    f->line = ydoc_line(n);
    f->t_to = INFINITY;
    f->scale = 1.0;
    yaml_node_t *v;
    snprintf(k, sizeof k, "%s.name", path);
    if (!(v = ydoc_get(d, n, "name"))) return ydoc_fail_line(d, f->line, YDOC_ERR_INPUT, k, "missing (the column name)");
    if (std_ystr(d, v, k, f->name, sizeof f->name)) return -1;
    yaml_node_t *sum = ydoc_get(d, n, "summary"), *col = ydoc_get(d, n, "column");
    if (!sum == !col)
        return ydoc_fail_line(d, f->line, YDOC_ERR_INPUT, path, "give either summary: (a summary.json figure) or column: (a timeseries column)");
    if (sum) {
        snprintf(k, sizeof k, "%s.summary", path);
        f->from_summary = 1;
        if (std_ystr(d, sum, k, f->summary, sizeof f->summary)) return -1;
        if (ydoc_get(d, n, "reduce") || ydoc_get(d, n, "from") || ydoc_get(d, n, "to"))
            return ydoc_fail_line(d, f->line, YDOC_ERR_INPUT, path, "reduce/from/to apply to a column, not to a summary figure");
    } else {
        snprintf(k, sizeof k, "%s.column", path);
        const char *c = ydoc_text(col);
        f->column = c ? scn_sensor_index(c) : -1;
        if (f->column < 0)
            return ydoc_fail(d, col, YDOC_ERR_INPUT, k, "'%s' is not a timeseries column (see docs/scene-format.md)",
                            c ? c : "?");
        snprintf(k, sizeof k, "%s.reduce", path);
        if (!(v = ydoc_get(d, n, "reduce")))
            return ydoc_fail_line(d, f->line, YDOC_ERR_INPUT, k, "missing (max, min, max_abs, mean, rms, final, time_above)");
        const char *r = ydoc_text(v);
        size_t i;
        for (i = 0; i < sizeof reductions / sizeof reductions[0]; i++)
            if (r && !strcmp(r, reductions[i].name)) break;
        if (i == sizeof reductions / sizeof reductions[0])
            return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "'%s' is not one of max, min, max_abs, mean, rms, final, time_above",
                            r ? r : "?");
        f->reduce = reductions[i].r;
        snprintf(k, sizeof k, "%s.from", path);
        if ((v = ydoc_get(d, n, "from")) && ydoc_number(d, v, k, &f->t_from)) return -1;
        snprintf(k, sizeof k, "%s.to", path);
        if ((v = ydoc_get(d, n, "to")) && ydoc_number(d, v, k, &f->t_to)) return -1;
        if (!(f->t_to > f->t_from)) return ydoc_fail(d, v, YDOC_ERR_INPUT, k, "must be after from (%g s)", f->t_from);
        snprintf(k, sizeof k, "%s.bound", path);
        v = ydoc_get(d, n, "bound");
        if (f->reduce == STD_RED_TIME_ABOVE && !v) return ydoc_fail_line(d, f->line, YDOC_ERR_INPUT, k, "time_above needs a bound");
        if (v && ydoc_number(d, v, k, &f->bound)) return -1;
    }
    snprintf(k, sizeof k, "%s.scale", path);
    if ((v = ydoc_get(d, n, "scale")) && ydoc_number(d, v, k, &f->scale)) return -1;
    return 0;
}

int std_parse_figures(ydoc *d, yaml_node_t *seq, const char *path, std_figure **out, int *n)
{
    int len = ydoc_seq_len(seq);
    if (len < 0) return ydoc_fail(d, seq, YDOC_ERR_INPUT, path, "must be a list of figures");
    *out = calloc(len > 0 ? (size_t)len : 1, sizeof **out);
    if (!*out) return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, path, "out of memory");
    *n = len;
    for (int i = 0; i < len; i++) {
        char p[128];
        snprintf(p, sizeof p, "%s[%d]", path, i);
        if (std_parse_figure(d, ydoc_seq_item(d, seq, i), p, &(*out)[i])) return -1;
        for (int j = 0; j < i; j++)
            if (!strcmp((*out)[j].name, (*out)[i].name))
                return ydoc_fail_line(d, (*out)[i].line, YDOC_ERR_INPUT, p, "figure name '%s' is used twice", (*out)[i].name);
    }
    return 0;
}

int std_scene_key_value(ydoc *d, const scn_scene *scene, const char *key, int line,
                        const char *path, double *value)
{
    scn_error e;
    if (scn_scene_get(scene, key, value, &e) == 0) return 0;
    return ydoc_fail_line(d, line, YDOC_ERR_INPUT, path, "'%s': %s", key, e.message);
}

int std_parse_scene(ydoc *d, yaml_node_t *root, scn_scene **scene, char *path, size_t len)
{
    yaml_node_t *v = ydoc_get(d, root, "scene");
    char rel[512];
    if (!v) return ydoc_fail_line(d, 1, YDOC_ERR_INPUT, "scene", "missing (the base scene file)");
    if (std_ystr(d, v, "scene", rel, sizeof rel)) return -1;
    std_yresolve(d, rel, path, len);
    scn_error e;
    *scene = scn_scene_load(path, &e);
    if (!*scene) {
        char m[1024];
        return ydoc_fail(d, v, YDOC_ERR_INPUT, "scene", "%s", scn_error_format(&e, m, sizeof m));
    }
    yaml_node_t *set = ydoc_get(d, root, "set");
    if (!set) return 0;
    if (set->type != YAML_MAPPING_NODE)
        return ydoc_fail(d, set, YDOC_ERR_INPUT, "set", "must be a mapping of dotted scene keys to values");
    for (yaml_node_pair_t *p = set->data.mapping.pairs.start; p < set->data.mapping.pairs.top; p++) {
        yaml_node_t *kn = ydoc_node(d, p->key);
        yaml_node_t *vn = ydoc_node(d, p->value);
        const char *k = ydoc_text(kn), *t = ydoc_text(vn);
        char full[200];
        snprintf(full, sizeof full, "set.%s", k ? k : "?");
        if (!k || !t) return ydoc_fail(d, kn, YDOC_ERR_INPUT, full, "expected `dotted.key: value`");
        if (scn_scene_set_text(*scene, k, t, &e))
            return ydoc_fail(d, vn, YDOC_ERR_INPUT, full, "%s", e.message);
    }
    return 0;
}

int std_parse_head(ydoc *d, yaml_node_t *root, const char *key, const char *what, char *name,
                   size_t nlen, scn_scene **scene, char *path, size_t plen)
{
    yaml_node_t *v = ydoc_get(d, root, key);
    if (!v) return ydoc_fail_line(d, 1, YDOC_ERR_INPUT, key, "missing (%s)", what);
    if (std_ystr(d, v, key, name, nlen)) return -1;
    return std_parse_scene(d, root, scene, path, plen);
}
