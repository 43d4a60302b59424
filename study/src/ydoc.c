/* libyaml document helpers for the study files (ydoc.h). */
#define _POSIX_C_SOURCE 200809L
#include "ydoc.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

uint64_t std_fnv1a(uint64_t h, const void *data, size_t len)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < len; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

uint64_t std_hash_file(uint64_t h, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return h;
    char buf[8192];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) h = std_fnv1a(h, buf, n);
    fclose(f);
    return h;
}

int std_yerr(std_ydoc *d, int line, const char *key, const char *fmt, ...)
{
    if (!d->err || d->errlen == 0) return -1;
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line > 0 && key && *key) snprintf(d->err, d->errlen, "%s:%d: %s: %s", d->file, line, key, msg);
    else if (line > 0) snprintf(d->err, d->errlen, "%s:%d: %s", d->file, line, msg);
    else snprintf(d->err, d->errlen, "%s: %s", d->file, msg);
    return -1;
}

int std_ydoc_load(std_ydoc *d, const char *path, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    d->err = err;
    d->errlen = errlen;
    snprintf(d->file, sizeof d->file, "%s", path);
    const char *slash = strrchr(path, '/');
    if (slash) snprintf(d->dir, sizeof d->dir, "%.*s", (int)(slash - path), path);
    else snprintf(d->dir, sizeof d->dir, ".");
    FILE *f = fopen(path, "rb");
    if (!f) return std_yerr(d, 0, NULL, "cannot open: %s", strerror(errno));
    d->hash = std_hash_file(STD_FNV_START, path);
    yaml_parser_t p;
    yaml_parser_initialize(&p);
    yaml_parser_set_input_file(&p, f);
    int ok = yaml_parser_load(&p, &d->doc);
    if (!ok) {
        std_yerr(d, (int)p.problem_mark.line + 1, NULL, "YAML: %s", p.problem ? p.problem : "syntax error");
        yaml_parser_delete(&p);
        fclose(f);
        memset(&d->doc, 0, sizeof d->doc);
        return -1;
    }
    yaml_parser_delete(&p);
    fclose(f);
    return 0;
}

void std_ydoc_free(std_ydoc *d)
{
    if (d && d->doc.nodes.start) yaml_document_delete(&d->doc);
}

yaml_node_t *std_yroot(std_ydoc *d)
{
    yaml_node_t *r = yaml_document_get_root_node(&d->doc);
    if (!r || r->type != YAML_MAPPING_NODE) {
        std_yerr(d, r ? std_yline(r) : 1, NULL, "the file must be a mapping of keys");
        return NULL;
    }
    return r;
}

int std_yline(const yaml_node_t *n) { return n ? (int)n->start_mark.line + 1 : 0; }

const char *std_ytext(const yaml_node_t *n)
{
    return n && n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

yaml_node_t *std_yget(std_ydoc *d, yaml_node_t *m, const char *key)
{
    if (!m || m->type != YAML_MAPPING_NODE) return NULL;
    for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
        const char *k = std_ytext(yaml_document_get_node(&d->doc, p->key));
        if (k && !strcmp(k, key)) return yaml_document_get_node(&d->doc, p->value);
    }
    return NULL;
}

int std_ycheck_keys(std_ydoc *d, yaml_node_t *m, const char *path, const char *const *allowed)
{
    if (!m || m->type != YAML_MAPPING_NODE)
        return std_yerr(d, std_yline(m), path, "must be a mapping of keys");
    for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
        yaml_node_t *kn = yaml_document_get_node(&d->doc, p->key);
        const char *k = std_ytext(kn);
        int found = 0;
        for (int i = 0; k && allowed[i]; i++) found |= !strcmp(k, allowed[i]);
        if (!found) {
            char full[256];
            snprintf(full, sizeof full, "%s%s%s", path, *path ? "." : "", k ? k : "?");
            char list[512] = "";
            for (int i = 0; allowed[i]; i++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", allowed[i]);
            return std_yerr(d, std_yline(kn), full, "unknown key (expected one of: %s)", list);
        }
    }
    return 0;
}

int std_ynum(std_ydoc *d, yaml_node_t *n, const char *key, double *out)
{
    const char *t = std_ytext(n);
    if (!t) return std_yerr(d, std_yline(n), key, "expected a number");
    char *end;
    errno = 0;
    double v = strtod(t, &end);
    while (*end == ' ') end++;
    if (end == t || *end || errno == ERANGE || !isfinite(v))
        return std_yerr(d, std_yline(n), key, "'%s' is not a finite number", t);
    *out = v;
    return 0;
}

int std_ystr(std_ydoc *d, yaml_node_t *n, const char *key, char *out, size_t len)
{
    const char *t = std_ytext(n);
    if (!t) return std_yerr(d, std_yline(n), key, "expected a text value");
    if (strlen(t) >= len) return std_yerr(d, std_yline(n), key, "longer than %zu characters", len - 1);
    snprintf(out, len, "%s", t);
    return 0;
}

int std_ybool(std_ydoc *d, yaml_node_t *n, const char *key, int *out)
{
    const char *t = std_ytext(n);
    if (t && (!strcasecmp(t, "true") || !strcasecmp(t, "yes") || !strcmp(t, "1"))) *out = 1;
    else if (t && (!strcasecmp(t, "false") || !strcasecmp(t, "no") || !strcmp(t, "0"))) *out = 0;
    else return std_yerr(d, std_yline(n), key, "expected true or false");
    return 0;
}

int std_ylen(const yaml_node_t *n)
{
    if (!n || n->type != YAML_SEQUENCE_NODE) return -1;
    return (int)(n->data.sequence.items.top - n->data.sequence.items.start);
}

yaml_node_t *std_yitem(std_ydoc *d, yaml_node_t *n, int i)
{
    return yaml_document_get_node(&d->doc, n->data.sequence.items.start[i]);
}

void std_yresolve(const std_ydoc *d, const char *rel, char *out, size_t len)
{
    if (rel[0] == '/' || !strcmp(d->dir, ".")) snprintf(out, len, "%s", rel);
    else snprintf(out, len, "%s/%s", d->dir, rel);
}
