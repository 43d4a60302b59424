/* Scene parameters by dotted key from C (scn_scene_set/get and friends): the same schema and
 * the same checks as a scene file, on a copy that replaces the scene only if it passes. */
#include "scansim/units.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "keylines.h"
#include "scene/scene.h"
#include "scene_io.h"
#include "schema.h"


static int unknown(scn_error *err, const char *key)
{
    return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "unknown key (scansim scene keys lists them)");
}

/* Replace *s by c if c passes scene_validate. key was set in its key_deg form if in_deg: the
 * checks are told (one key line, at line 0), so that a refusal names key_deg and does not
 * suggest radians. */
static int commit(scn_scene *s, const scn_scene *c, const char *key, int in_deg, scn_error *err)
{
    scene_keylines *kl = NULL;
    if (in_deg && (kl = calloc(1, sizeof *kl))) {
        char canon[160]; /* "a.pqr_deg[1]" -> "a.pqr[1]", "a.theta_deg" -> "a.theta" */
        const char *bracket = strchr(key, '[');
        size_t n = bracket ? (size_t)(bracket - key) : strlen(key);
        if (n >= 4 && !strncmp(key + n - 4, "_deg", 4)) n -= 4;
        snprintf(canon, sizeof canon, "%.*s%s", (int)n, key, bracket ? bracket : "");
        scene_keylines_add(kl, canon, 0, 1);
    }
    int rc = scene_validate(c, kl, err);
    free(kl);
    if (rc == 0) *s = *c;
    return rc;
}

int scn_scene_set(scn_scene *s, const char *key, double value, scn_error *err)
{
    scn_error_clear(err);
    if (!s || !key) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, key, "NULL argument");
    scn_scene *c = scn_scene_copy(s);
    if (!c) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, key, "out of memory");
    void *v;
    int in_deg, comp, rc = SCN_OK;
    const scene_key *k = scene_schema_find(key, c, &v, &in_deg, &comp);
    if (!k) rc = unknown(err, key);
    else if (!isfinite(value)) rc = scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "must be finite");
    else if (k->kind == SCENE_K_VEC3 && comp < 0)
        rc = scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "is a vector: set %s[0], [1] or [2]", key);
    else if (k->kind == SCENE_K_BOOL) {
        if (value != 0 && value != 1) rc = scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "must be 0 or 1");
        else *(int *)v = (int)value;
    } else if (k->kind == SCENE_K_NUMBER || k->kind == SCENE_K_VEC3 || k->kind == SCENE_K_STEPS) {
        double x = in_deg ? value * SCN_DEG : value;
        if ((k->flags & SCENE_F_POS) && !(x > 0))
            rc = scn_error_set(err, SCN_ERR_PARAMETER, NULL, 0, key, "must be > 0 (%s)", k->unit);
        else if ((k->flags & SCENE_F_NONNEG) && !(x >= 0))
            rc = scn_error_set(err, SCN_ERR_PARAMETER, NULL, 0, key, "must be >= 0 (%s)", k->unit);
        else if (k->kind == SCENE_K_STEPS) *(double *)v = x;
        else ((double *)v)[comp < 0 ? 0 : comp] = x;
    } else
        rc = scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "takes a name or text: use scn_scene_set_text");
    if (rc == 0) {
        scene_mark_explicit(c, key);
        scene_normalize(c);
        rc = commit(s, c, key, in_deg, err);
    }
    free(c);
    return rc;
}

int scn_scene_get(const scn_scene *s, const char *key, double *value, scn_error *err)
{
    scn_error_clear(err);
    if (!s || !key || !value) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, key, "NULL argument");
    void *v;
    int in_deg, comp;
    const scene_key *k = scene_schema_find(key, (void *)s, &v, &in_deg, &comp);
    if (!k) return unknown(err, key);
    double x;
    switch (k->kind) {
    case SCENE_K_NUMBER: x = *(double *)v; break;
    case SCENE_K_VEC3:
        if (comp < 0) return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "is a vector: get %s[i]", key);
        x = ((double *)v)[comp];
        break;
    case SCENE_K_STEPS:
        if (comp < 0) return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "a list: get %s[i].t or .angle", key);
        x = *(double *)v;
        break;
    case SCENE_K_BOOL:
    case SCENE_K_ENUM: x = *(int *)v; break;
    default: return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "is text: use scn_scene_get_text");
    }
    *value = in_deg ? x / SCN_DEG : x;
    return SCN_OK;
}

/* The YAML that sets key to text: "a:\n  b:\n    c: text\n". */
static int nest(const char *key, const char *text, char *out, size_t len)
{
    size_t n = 0;
    int depth = 0;
    const char *p = key;
    for (;;) {
        const char *dot = strchr(p, '.');
        size_t seg = dot ? (size_t)(dot - p) : strlen(p);
        n += (size_t)snprintf(out + n, n < len ? len - n : 0, "%*s%.*s:%s", 2 * depth, "", (int)seg, p,
                              dot ? "\n" : " ");
        if (!dot) break;
        p = dot + 1;
        depth++;
    }
    n += (size_t)snprintf(out + n, n < len ? len - n : 0, "%s\n", text);
    return n < len ? 0 : -1;
}

int scn_scene_set_text(scn_scene *s, const char *key, const char *text, scn_error *err)
{
    scn_error_clear(err);
    if (!s || !key || !text) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, key, "NULL argument");
    void *v;
    int in_deg, comp;
    const scene_key *k = scene_schema_find(key, s, &v, &in_deg, &comp);
    if (!k) return unknown(err, key);
    if (comp >= 0) { /* an indexed key is a number */
        char *end;
        errno = 0;
        double x = strtod(text, &end);
        if (end == text || *end || errno == ERANGE)
            return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "expected a number, got '%s'", text);
        return scn_scene_set(s, key, x, err);
    }
    if (k->kind == SCENE_K_STRING) { /* text is the value itself, not YAML to parse */
        if (strlen(text) >= k->size)
            return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "longer than %zu characters", k->size - 1);
        scn_scene *c = scn_scene_copy(s);
        if (!c) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, key, "out of memory");
        snprintf((char *)c + ((char *)v - (char *)s), k->size, "%s", text);
        scene_normalize(c);
        int rc = commit(s, c, key, 0, err);
        free(c);
        return rc;
    }
    if (strchr(text, '\n'))
        return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "a value on one line, please");
    char yaml[1024];
    if (nest(key, text, yaml, sizeof yaml))
        return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "value too long");
    scn_scene *c = scn_scene_copy(s);
    if (!c) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, key, "out of memory");
    int rc = scene_overlay_text(c, "", yaml, err);
    if (rc == 0) rc = commit(s, c, key, in_deg, err);
    if (rc && err) { /* the text was not a file: name the key, not a line of it */
        err->file[0] = '\0';
        err->line = 0;
    }
    free(c);
    return rc;
}

static int get_text(const scn_scene *s, const char *key, char *buf, size_t len, scn_error *err);

/* "target.segments[i].kind", a key of the list's elements as the key list names it: the value
 * an element takes when it omits the key (that of the default scene's first element). */
static int element_default_text(const char *key, const char *at, char *buf, size_t len,
                                scn_error *err)
{
    char list[160], first[200];
    snprintf(list, sizeof list, "%.*s", (int)(at - key), key);
    snprintf(first, sizeof first, "%s[0]%s", list, at + 3);
    scn_scene *def = malloc(sizeof *def);
    if (!def) return scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, key, "out of memory");
    scene_defaults(def); /* every element of a list holds the element defaults */
    void *v;
    int in_deg, comp, rc;
    const scene_key *k = scene_schema_find(list, def, &v, &in_deg, &comp);
    if (k && k->kind == SCENE_K_LIST) {
        *(int *)v = 1;
        rc = get_text(def, first, buf, len, err);
    } else
        rc = unknown(err, key);
    free(def);
    return rc;
}

/* The text of key into buf (scn_scene_get_text without the length check). */
static int get_text(const scn_scene *s, const char *key, char *buf, size_t len, scn_error *err)
{
    const char *element = strstr(key, "[i].");
    if (element) return element_default_text(key, element, buf, len, err);
    void *v;
    int in_deg, comp;
    const scene_key *k = scene_schema_find(key, (void *)s, &v, &in_deg, &comp);
    if (!k) return unknown(err, key);
    char a[32], b[32], c[32];
    double x;
    switch (k->kind) {
    case SCENE_K_STRING: snprintf(buf, len, "%s", (const char *)v); return SCN_OK;
    case SCENE_K_ENUM: snprintf(buf, len, "%s", scene_enum_name(k, *(int *)v)); return SCN_OK;
    case SCENE_K_BOOL: snprintf(buf, len, "%s", *(int *)v ? "true" : "false"); return SCN_OK;
    case SCENE_K_VEC3:
        if (comp < 0) {
            const double *d = v, f = in_deg ? 1.0 / SCN_DEG : 1.0;
            snprintf(buf, len, "[%s, %s, %s]", scene_format_number(a, sizeof a, d[0] * f),
                     scene_format_number(b, sizeof b, d[1] * f), scene_format_number(c, sizeof c, d[2] * f));
            return SCN_OK;
        }
        break;
    case SCENE_K_STEPS:
    case SCENE_K_LIST:
    case SCENE_K_POINTS:
        if (comp < 0) {
            /* v is the count at k->offset inside its section */
            if (scene_flow_text(k, (const char *)v - k->offset, buf, len))
                return scn_error_set(err, SCN_ERR_INPUT, NULL, 0, key, "too long for the buffer");
            return SCN_OK;
        }
        break;
    case SCENE_K_DERIVED: {
        size_t n = (size_t)snprintf(buf, len, "[");
        const char *key_i;
        for (int i = 0, first = 1; (key_i = scene_derived_key(i)) && n < len; i++)
            if (scene_derived_from(s, key_i)) {
                n += (size_t)snprintf(buf + n, len - n, "%s%s", first ? "" : ", ", key_i);
                first = 0;
            }
        if (n < len) snprintf(buf + n, len - n, "]");
        return SCN_OK;
    }
    default: break;
    }
    int rc = scn_scene_get(s, key, &x, err);
    if (rc == 0) scene_format_number(buf, len, x);
    return rc;
}

int scn_scene_get_text(const scn_scene *s, const char *key, char *buf, size_t len, scn_error *err)
{
    scn_error_clear(err);
    if (!s || !key || !buf || !len) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, key, "NULL argument");
    /* formatted in full first: a value cut to fit would be a different value, said to be ok */
    char whole[16384];
    int rc = get_text(s, key, whole, sizeof whole, err);
    if (rc) return rc;
    size_t n = strlen(whole);
    if (n >= len)
        return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, key,
                             "a buffer of %zu bytes is too short: the value needs %zu", len, n + 1);
    memcpy(buf, whole, n + 1);
    return SCN_OK;
}

/* ---- the list of keys ---------------------------------------------------------------- */
typedef struct nth {
    int want, at;
    scn_key_info *out;
} nth;

static int visit_nth(const char *path, const scene_key *k, void *value, void *ud)
{
    (void)value;
    nth *n = ud;
    if (n->at++ != n->want) return 0;
    static const char *const kinds[] = {"number", "vector", "bool", "name", "text", "section", "steps",
                                        "list", "list", "points"};
    scn_key_info *o = n->out;
    memset(o, 0, sizeof *o);
    snprintf(o->key, sizeof o->key, "%s", path);
    o->kind = kinds[k->kind];
    o->unit = k->unit;
    o->doc = k->doc;
    o->angle = (k->flags & SCENE_F_ANGLE) != 0;
    if (k->kind == SCENE_K_ENUM) scene_enum_list(k, o->values, sizeof o->values);
    return 1;
}

/* The walk only computes addresses inside the struct and never reads them, so any scene
 * object serves as its base. */
int scn_scene_key_count(void)
{
    scn_scene s;
    nth n = {-1, 0, NULL};
    scene_schema_walk(&s, visit_nth, &n);
    return n.at;
}

int scn_scene_key_info(int i, scn_key_info *out)
{
    if (!out || i < 0) return SCN_ERR_ARGUMENT;
    scn_scene s;
    nth n = {i, 0, out};
    return scene_schema_walk(&s, visit_nth, &n) ? SCN_OK : SCN_ERR_ARGUMENT;
}
