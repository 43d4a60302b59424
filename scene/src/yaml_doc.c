/* libyaml document helpers with file:line:key errors (see yaml_doc.h). */
#define _POSIX_C_SOURCE 200809L /* fileno, fstat */
#include "yaml_doc.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "error_internal.h"

int ydoc_fail(ydoc *d, yaml_node_t *node, int status, const char *path, const char *fmt, ...)
{
    if (!d->err) return status;
    char msg[sizeof d->err->message];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return scn_error_set(d->err, status, d->file, node ? ydoc_line(node) : 0, path, "%s", msg);
}

/* Parse from an open file (f) or from memory (text, len). */
static int load(ydoc *d, const char *path, FILE *f, const char *text, size_t len, scn_error *err)
{
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser))
        return scn_error_set(err, SCN_ERR_NOMEM, path, 0, NULL, "cannot initialise the YAML parser");
    if (f) yaml_parser_set_input_file(&parser, f);
    else yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int ok = yaml_parser_load(&parser, &d->doc);
    int rc = SCN_OK;
    if (!ok) {
        rc = scn_error_set(err, SCN_ERR_PARSE, path, (int)parser.problem_mark.line + 1, NULL,
                           "YAML syntax: %s%s%s", parser.problem ? parser.problem : "error",
                           parser.context ? " " : "", parser.context ? parser.context : "");
    } else {
        d->loaded = 1;
        if (!yaml_document_get_root_node(&d->doc))
            rc = scn_error_set(err, SCN_ERR_PARSE, path, 0, NULL, "the file holds no YAML document");
    }
    yaml_parser_delete(&parser);
    return rc;
}

int ydoc_load(ydoc *d, const char *path, scn_error *err)
{
    memset(d, 0, sizeof *d);
    d->file = path;
    d->err = err;
    FILE *f = fopen(path, "rb");
    if (!f) return scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot open: %s", strerror(errno));
    struct stat st; /* a directory opens, but reading it fails: say so, not "YAML syntax" */
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        return scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot read: is a directory");
    }
    int rc = load(d, path, f, NULL, 0, err);
    fclose(f);
    return rc;
}

int ydoc_load_buffer(ydoc *d, const char *name, const char *text, size_t len, scn_error *err)
{
    memset(d, 0, sizeof *d);
    d->file = name;
    d->err = err;
    return load(d, name, NULL, text, len, err);
}

void ydoc_free(ydoc *d)
{
    if (d && d->loaded) yaml_document_delete(&d->doc);
    if (d) d->loaded = 0;
}

yaml_node_t *ydoc_root(ydoc *d) { return yaml_document_get_root_node(&d->doc); }

int ydoc_line(const yaml_node_t *n) { return n ? (int)n->start_mark.line + 1 : 0; }

static const char *scalar(const yaml_node_t *n)
{
    return n && n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

yaml_node_t *ydoc_get(ydoc *d, yaml_node_t *map, const char *key)
{
    if (!map || map->type != YAML_MAPPING_NODE) return NULL;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        const char *k = scalar(yaml_document_get_node(&d->doc, p->key));
        if (k && !strcmp(k, key)) return yaml_document_get_node(&d->doc, p->value);
    }
    return NULL;
}

int ydoc_expect_map(ydoc *d, yaml_node_t *node, const char *path)
{
    if (node && node->type == YAML_MAPPING_NODE) return SCN_OK;
    return ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected a mapping of keys");
}

int ydoc_check_keys(ydoc *d, yaml_node_t *map, const char *path, const char *const *allowed)
{
    if (!map || map->type != YAML_MAPPING_NODE) return SCN_OK;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *kn = yaml_document_get_node(&d->doc, p->key);
        const char *k = scalar(kn);
        int known = 0;
        for (const char *const *a = allowed; k && *a; a++)
            if (!strcmp(k, *a)) known = 1;
        if (!known) {
            char full[128];
            snprintf(full, sizeof full, "%s%s%s", path, path[0] ? "." : "", k ? k : "?");
            return ydoc_fail(d, kn, SCN_ERR_INPUT, full, "unknown key");
        }
    }
    return SCN_OK;
}

int ydoc_number(ydoc *d, yaml_node_t *node, const char *path, double *out)
{
    const char *s = scalar(node);
    if (!s || node->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
        node->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE)
        return ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected a number");
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v))
        return ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected a finite number, got '%s'", s);
    *out = v;
    return SCN_OK;
}

int ydoc_bool(ydoc *d, yaml_node_t *node, const char *path, int *out)
{
    const char *s = scalar(node);
    if (s && (!strcasecmp(s, "true") || !strcasecmp(s, "yes") || !strcasecmp(s, "on"))) *out = 1;
    else if (s && (!strcasecmp(s, "false") || !strcasecmp(s, "no") || !strcasecmp(s, "off"))) *out = 0;
    else return ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected true or false");
    return SCN_OK;
}

const char *ydoc_string(ydoc *d, yaml_node_t *node, const char *path)
{
    const char *s = scalar(node);
    if (!s) ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected a string");
    return s;
}

int ydoc_seq_len(const yaml_node_t *seq)
{
    if (!seq || seq->type != YAML_SEQUENCE_NODE) return -1;
    return (int)(seq->data.sequence.items.top - seq->data.sequence.items.start);
}

yaml_node_t *ydoc_seq_item(ydoc *d, yaml_node_t *seq, int i)
{
    if (i < 0 || i >= ydoc_seq_len(seq)) return NULL;
    return yaml_document_get_node(&d->doc, seq->data.sequence.items.start[i]);
}

int ydoc_vector(ydoc *d, yaml_node_t *node, const char *path, double *out, int n)
{
    if (ydoc_seq_len(node) != n)
        return ydoc_fail(d, node, SCN_ERR_INPUT, path, "expected a list of %d numbers", n);
    for (int i = 0; i < n; i++) {
        char p[160];
        snprintf(p, sizeof p, "%s[%d]", path, i);
        int rc = ydoc_number(d, ydoc_seq_item(d, node, i), p, &out[i]);
        if (rc) return rc;
    }
    return SCN_OK;
}
