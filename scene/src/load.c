/* Loading a scene file against the schema (schema.h): unknown keys, wrong types and values out
 * of a key's range are errors naming file, line and dotted key; then scene_validate() runs the
 * checks of the modules that own the parameters. */
#include "scansim/units.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "keylines.h"
#include "scene/scene.h"
#include "scene_io.h"
#include "schema.h"
#include "yaml/ydoc.h"

typedef struct loader {
    ydoc d;
    scene_keylines kl;
    scn_scene *s;      /* the scene being filled */
    unsigned derived;  /* the derived values the `derived:` list names */
} loader;

static int scene_load_map(loader *L, yaml_node_t *map, const char *path, const scene_key *table,
                          char *base);

/* The reader's sink: its errors into the scn_error (ctx, may be NULL) with file, line and key. */
static int to_scn_error(void *ctx, const ydoc_error *e)
{
    static const int status[] = {
        [YDOC_ERR_INPUT] = SCN_ERR_INPUT, [YDOC_ERR_RANGE] = SCN_ERR_PARAMETER,
        [YDOC_ERR_PARSE] = SCN_ERR_PARSE, [YDOC_ERR_IO] = SCN_ERR_IO,
        [YDOC_ERR_NOMEM] = SCN_ERR_NOMEM};
    return scn_error_set(ctx, status[e->kind], e->file, e->line, e->key, "%s", e->message);
}

/* Parse a file (text NULL) or len bytes of text named name into d; a document must be there. */
static int open_doc(ydoc *d, const char *name, const char *text, size_t len, scn_error *err)
{
    ydoc_sink sink = {to_scn_error, err};
    int rc = text ? ydoc_load_buffer(d, name, text, len, sink) : ydoc_load_file(d, name, sink);
    if (rc == 0 && !ydoc_root(d))
        rc = ydoc_fail_line(d, 0, YDOC_ERR_PARSE, NULL, "the file holds no YAML document");
    return rc;
}

static const char *key_of(ydoc *d, yaml_node_pair_t *p, yaml_node_t **kn)
{
    *kn = ydoc_node(d, p->key);
    return (*kn)->type == YAML_SCALAR_NODE ? (const char *)(*kn)->data.scalar.value : "?";
}

static const scene_key *find_key(const scene_key *table, const char *key, int *in_deg)
{
    for (const scene_key *k = table; k->name; k++) {
        size_t n = strlen(k->name);
        if (!strcmp(k->name, key)) {
            *in_deg = 0;
            return k;
        }
        if ((k->flags & SCENE_F_ANGLE) && !strncmp(k->name, key, n) && !strcmp(key + n, "_deg")) {
            *in_deg = 1;
            return k;
        }
    }
    return NULL;
}

static int check_range(ydoc *d, yaml_node_t *n, const char *path, const scene_key *k, double v)
{
    if ((k->flags & SCENE_F_POS) && !(v > 0))
        return ydoc_fail(d, n, YDOC_ERR_RANGE, path, "must be > 0 (%s)", k->unit);
    if ((k->flags & SCENE_F_NONNEG) && !(v >= 0))
        return ydoc_fail(d, n, YDOC_ERR_RANGE, path, "must be >= 0 (%s)", k->unit);
    return SCN_OK;
}

static int load_steps(loader *L, yaml_node_t *seq, const char *path, const scene_key *k,
                      char *base)
{
    int n = ydoc_seq_len(seq);
    if (n < 0) return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "expected a list of {t, angle_deg}");
    if ((size_t)n > k->size)
        return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "at most %zu steps", k->size);
    static const scene_key step_keys[] = {
        {.name = "t", .kind = SCENE_K_NUMBER, .offset = offsetof(msn_step, t), .flags = SCENE_F_NONNEG, .unit = "s"},
        {.name = "angle", .kind = SCENE_K_NUMBER, .offset = offsetof(msn_step, angle), .flags = SCENE_F_ANGLE, .unit = "rad"},
        {.name = NULL}};
    msn_step *steps = (msn_step *)(base + k->aux);
    for (int i = 0; i < n; i++) {
        char ipath[200];
        snprintf(ipath, sizeof ipath, "%.180s[%d]", path, i);
        yaml_node_t *item = ydoc_seq_item(&L->d, seq, i);
        msn_step st = {NAN, NAN};
        int rc = scene_load_map(L, item, ipath, step_keys, (char *)&st);
        if (rc) return rc;
        if (isnan(st.t) || isnan(st.angle))
            return ydoc_fail(&L->d, item, YDOC_ERR_INPUT, ipath, "a step needs t and angle_deg (or angle)");
        if (i > 0 && !(st.t > steps[i - 1].t))
            return ydoc_fail(&L->d, item, YDOC_ERR_INPUT, ipath, "step times must increase");
        steps[i] = st;
    }
    *(int *)(base + k->offset) = n;
    return SCN_OK;
}

/* A list of sections: every element back at its default, then the file's elements. */
static int load_list(loader *L, yaml_node_t *seq, const char *path, const scene_key *k, char *base)
{
    int n = ydoc_seq_len(seq);
    if (n < 0) return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "expected a list");
    if ((size_t)n > k->size)
        return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "at most %zu entries", k->size);
    /* the defaults sit at the same place in a default scene */
    scn_scene *def = malloc(sizeof *def);
    if (!def) return ydoc_fail(&L->d, seq, YDOC_ERR_NOMEM, path, "out of memory");
    scene_defaults(def);
    size_t at = (size_t)(base - (char *)L->s);
    memcpy(base + k->aux, (char *)def + at + k->aux, k->size * k->elem);
    free(def);
    for (int i = 0; i < n; i++) {
        char ipath[200];
        snprintf(ipath, sizeof ipath, "%.180s[%d]", path, i);
        yaml_node_t *item = ydoc_seq_item(&L->d, seq, i);
        scene_keylines_add(&L->kl, ipath, ydoc_line(item), 0);
        int rc = scene_load_map(L, item, ipath, k->keys, base + k->aux + (size_t)i * k->elem);
        if (rc) return rc;
    }
    *(int *)(base + k->offset) = n;
    return SCN_OK;
}

/* A list of points [x, y, z]. */
static int load_points(loader *L, yaml_node_t *seq, const char *path, const scene_key *k, char *base)
{
    int n = ydoc_seq_len(seq);
    if (n < 0) return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "expected a list of [x, y, z]");
    if ((size_t)n > k->size)
        return ydoc_fail(&L->d, seq, YDOC_ERR_INPUT, path, "at most %zu points", k->size);
    double (*pts)[3] = (double (*)[3])(base + k->aux);
    for (int i = 0; i < n; i++) {
        char ipath[200];
        snprintf(ipath, sizeof ipath, "%.180s[%d]", path, i);
        int rc = ydoc_vector(&L->d, ydoc_seq_item(&L->d, seq, i), ipath, pts[i], 3);
        if (rc) return rc;
    }
    *(int *)(base + k->offset) = n;
    return SCN_OK;
}

static int load_value(loader *L, yaml_node_t *vn, const char *path, const scene_key *k,
                      int in_deg, char *base)
{
    ydoc *d = &L->d;
    void *dst = base + k->offset;
    int rc = SCN_OK;
    switch (k->kind) {
    case SCENE_K_NUMBER:
    case SCENE_K_VEC3: {
        int n = k->kind == SCENE_K_VEC3 ? 3 : 1;
        double v[3];
        rc = n == 3 ? ydoc_vector(d, vn, path, v, 3) : ydoc_number(d, vn, path, v);
        for (int i = 0; !rc && i < n; i++) {
            if (in_deg) v[i] *= SCN_DEG;
            rc = check_range(d, vn, path, k, v[i]);
            ((double *)dst)[i] = v[i];
        }
        break;
    }
    case SCENE_K_BOOL: rc = ydoc_bool(d, vn, path, (int *)dst); break;
    case SCENE_K_ENUM: {
        const char *v = ydoc_string(d, vn, path);
        if (!v) return SCN_ERR_INPUT;
        if (vn->data.scalar.style == YAML_PLAIN_SCALAR_STYLE && strspn(v, "0123456789") == strlen(v))
            return ydoc_fail(d, vn, YDOC_ERR_INPUT, path, "expected a name, got the number '%s'", v);
        int idx = scene_enum_index(k, v);
        if (idx < 0) {
            char list[256];
            scene_enum_list(k, list, sizeof list);
            return ydoc_fail(d, vn, YDOC_ERR_INPUT, path, "unknown value '%s' (expected one of: %s)", v, list);
        }
        *(int *)dst = idx;
        break;
    }
    case SCENE_K_STRING: {
        const char *v = ydoc_string(d, vn, path);
        if (!v) return SCN_ERR_INPUT;
        if (strlen(v) >= k->size)
            return ydoc_fail(d, vn, YDOC_ERR_INPUT, path, "longer than %zu characters", k->size - 1);
        snprintf(dst, k->size, "%s", v);
        break;
    }
    case SCENE_K_STEPS: rc = load_steps(L, vn, path, k, base); break;
    case SCENE_K_LIST: rc = load_list(L, vn, path, k, base); break;
    case SCENE_K_POINTS: rc = load_points(L, vn, path, k, base); break;
    case SCENE_K_DERIVED: {
        int n = ydoc_seq_len(vn);
        if (n < 0) return ydoc_fail(d, vn, YDOC_ERR_INPUT, path, "expected a list of keys");
        for (int i = 0; i < n; i++) {
            char ipath[200];
            snprintf(ipath, sizeof ipath, "%.180s[%d]", path, i);
            yaml_node_t *item = ydoc_seq_item(d, vn, i);
            const char *key = ydoc_string(d, item, ipath);
            if (!key) return SCN_ERR_INPUT;
            int bit = scene_derived_bit(key);
            if (bit < 0) return ydoc_fail(d, item, YDOC_ERR_INPUT, ipath, "'%s' is not a derived value", key);
            L->derived |= 1u << bit;
        }
        break;
    }
    case SCENE_K_SECTION: rc = scene_load_map(L, vn, path, k->keys, (char *)dst); break;
    }
    return rc;
}

static int scene_load_map(loader *L, yaml_node_t *map, const char *path, const scene_key *table,
                          char *base)
{
    ydoc *d = &L->d;
    int rc = ydoc_expect_map(d, map, path[0] ? path : "(top level)");
    if (rc) return rc;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *kn;
        const char *key = key_of(d, p, &kn);
        yaml_node_t *vn = ydoc_node(d, p->value);
        char full[180];
        snprintf(full, sizeof full, "%s%s%s", path, path[0] ? "." : "", key);
        int in_deg = 0;
        const scene_key *k = find_key(table, key, &in_deg);
        if (!k) return ydoc_fail(d, kn, YDOC_ERR_INPUT, full, "unknown key");
        if (k->flags & SCENE_F_ANGLE) {
            /* an angle given twice, once in radians and once in degrees: which one was meant? */
            char other[80];
            snprintf(other, sizeof other, in_deg ? "%s" : "%s_deg", k->name);
            if (ydoc_get(d, map, other))
                return ydoc_fail(d, kn, YDOC_ERR_INPUT, full,
                                 "given both as %s (rad) and %s_deg (deg): keep one", k->name, k->name);
        }
        if ((rc = load_value(L, vn, full, k, in_deg, base))) return rc;
        char canon[180]; /* the checks of the modules name keys without _deg */
        snprintf(canon, sizeof canon, "%s%s%s", path, path[0] ? "." : "", k->name);
        /* a section is located at its first key, as the checks' messages read best there */
        scene_keylines_add(&L->kl, canon, ydoc_line(k->kind == SCENE_K_SECTION ? vn : kn), in_deg);
        scene_mark_explicit(L->s, canon);
    }
    return SCN_OK;
}

int scene_overlay_text(scn_scene *s, const char *name, const char *yaml, scn_error *err)
{
    loader *L = calloc(1, sizeof *L);
    if (!L) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
    L->s = s;
    int rc = open_doc(&L->d, name, yaml, strlen(yaml), err);
    if (rc == 0) rc = scene_load_map(L, ydoc_root(&L->d), "", scene_schema, (char *)s);
    s->derived_explicit &= ~L->derived;
    ydoc_free(&L->d);
    free(L);
    if (rc == 0) scene_normalize(s);
    return rc;
}

/* Load from a file (text NULL) or from memory (text, len; path names it in errors). */
static scn_scene *load(const char *path, const char *text, size_t len, scn_error *err)
{
    scn_error_clear(err);
    if (!path) {
        scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "scene path is NULL");
        return NULL;
    }
    loader *L = calloc(1, sizeof *L);
    scn_scene *s = calloc(1, sizeof *s);
    if (!L || !s) {
        free(L);
        free(s);
        scn_error_set(err, SCN_ERR_NOMEM, path, 0, NULL, "out of memory");
        return NULL;
    }
    scene_defaults(s);
    snprintf(s->file, sizeof s->file, "%s", path);
    L->s = s;
    int rc = open_doc(&L->d, path, text, len, err);
    if (rc == 0) rc = scene_load_map(L, ydoc_root(&L->d), "", scene_schema, (char *)s);
    if (rc == 0) {
        s->derived_explicit &= ~L->derived; /* listed values follow their base again */
        scene_normalize(s);
        rc = scene_validate(s, &L->kl, err);
        if (rc && err && !err->file[0]) snprintf(err->file, sizeof err->file, "%s", path);
    }
    ydoc_free(&L->d);
    free(L);
    if (rc) {
        free(s);
        return NULL;
    }
    return s;
}

scn_scene *scn_scene_load(const char *path, scn_error *err) { return load(path, NULL, 0, err); }

scn_scene *scn_scene_load_string(const char *text, size_t len, const char *name, scn_error *err)
{
    if (!text) {
        scn_error_clear(err);
        scn_error_set(err, SCN_ERR_ARGUMENT, name, 0, NULL, "scene text is NULL");
        return NULL;
    }
    return load(name ? name : "(memory)", text, len, err);
}
