/* libyaml document reader with errors handed to the caller's sink (yaml/ydoc.h). */
#define _POSIX_C_SOURCE 200809L /* fileno, fstat */
#include "yaml/ydoc.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* Longer than any caller's record holds: each sink truncates to its own size, as before. */
enum { MESSAGE_MAX = 4096 };

static int report(ydoc *d, int line, ydoc_kind kind, const char *key, const char *fmt, va_list ap)
{
    if (!d->sink.report) return -1;
    char msg[MESSAGE_MAX];
    vsnprintf(msg, sizeof msg, fmt, ap);
    ydoc_error e = {kind, d->file ? d->file : "", line, key, msg};
    return d->sink.report(d->sink.ctx, &e);
}

int ydoc_fail_line(ydoc *d, int line, ydoc_kind kind, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = report(d, line, kind, key, fmt, ap);
    va_end(ap);
    return rc;
}

int ydoc_fail(ydoc *d, const yaml_node_t *node, ydoc_kind kind, const char *key, const char *fmt,
              ...)
{
    va_list ap;
    va_start(ap, fmt);
    int rc = report(d, ydoc_line(node), kind, key, fmt, ap);
    va_end(ap);
    return rc;
}

static void start(ydoc *d, const char *name, ydoc_sink sink)
{
    memset(d, 0, sizeof *d);
    d->file = name;
    d->sink = sink;
}

/* The 1-based line holding byte offset of the input: the open file f, whose input began at
 * start (read again from there, and left where it was), or text of len bytes. 0 when the
 * file cannot be read again (a pipe): the message still gives the offset. */
static int line_of_offset(FILE *f, long start, const char *text, size_t len, size_t offset)
{
    int line = 1;
    if (f) {
        long was = ftell(f);
        if (start < 0 || was < 0 || fseek(f, start, SEEK_SET) != 0) return 0;
        for (size_t k = 0; k < offset; k++) {
            int c = fgetc(f);
            if (c == EOF) break;
            line += c == '\n';
        }
        fseek(f, was, SEEK_SET);
        return line;
    }
    for (size_t k = 0; k < offset && k < len; k++) line += text[k] == '\n';
    return line;
}

/* The check for repeated keys: a walk from the root that knows each node's dotted path. */
typedef struct dup_walk {
    ydoc *d;
    unsigned char *seen; /* one flag per node id: an alias shares its node, so visit it once */
    size_t nodes;
} dup_walk;

static int check_unique_keys(dup_walk *w, yaml_node_t *n, const char *path)
{
    size_t id = n ? (size_t)(n - w->d->doc.nodes.start) : w->nodes;
    if (id >= w->nodes || w->seen[id]) return 0;
    w->seen[id] = 1;
    char sub[512];
    if (n->type == YAML_SEQUENCE_NODE) {
        for (int i = 0; i < ydoc_seq_len(n); i++) {
            snprintf(sub, sizeof sub, "%s[%d]", path, i);
            int rc = check_unique_keys(w, ydoc_seq_item(w->d, n, i), sub);
            if (rc) return rc;
        }
        return 0;
    }
    if (n->type != YAML_MAPPING_NODE) return 0;
    for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
        yaml_node_t *kn = ydoc_node(w->d, p->key);
        const char *k = ydoc_text(kn);
        snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", k ? k : "?");
        /* YAML requires unique keys; the loaders read the first or the last: refuse both */
        for (yaml_node_pair_t *q = n->data.mapping.pairs.start; k && q < p; q++) {
            yaml_node_t *qn = ydoc_node(w->d, q->key);
            if (ydoc_text(qn) && !strcmp(ydoc_text(qn), k))
                return ydoc_fail(w->d, kn, YDOC_ERR_INPUT, sub,
                                 "key given twice (first at line %d): keep one", ydoc_line(qn));
        }
        int rc = check_unique_keys(w, ydoc_node(w->d, p->value), sub);
        if (rc) return rc;
    }
    return 0;
}

/* 0, or the sink's status for the first key repeated in a mapping (at its second line). */
static int unique_keys(ydoc *d)
{
    yaml_node_t *root = ydoc_root(d);
    if (!root) return 0;
    dup_walk w = {d, NULL, (size_t)(d->doc.nodes.top - d->doc.nodes.start)};
    w.seen = calloc(w.nodes ? w.nodes : 1, 1);
    if (!w.seen) return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, NULL, "out of memory");
    int rc = check_unique_keys(&w, root, "");
    free(w.seen);
    return rc;
}

/* Parse from an open file (f) or from memory (text, len) into d, set up by start(). */
static int parse(ydoc *d, FILE *f, const char *text, size_t len)
{
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser))
        return ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, NULL, "cannot initialise the YAML parser");
    long start = f ? ftell(f) : 0; /* a stream need not begin at the file's start */
    if (f)
        yaml_parser_set_input_file(&parser, f);
    else
        yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int rc = 0;
    if (yaml_parser_load(&parser, &d->doc))
        d->loaded = 1;
    else if (parser.error == YAML_MEMORY_ERROR)
        rc = ydoc_fail_line(d, 0, YDOC_ERR_NOMEM, NULL, "out of memory while reading the YAML");
    else if (parser.error == YAML_READER_ERROR)
        /* the reader (encoding) stage knows only a byte offset, not a line: count it */
        rc = ydoc_fail_line(d, line_of_offset(f, start, text, len, parser.problem_offset), YDOC_ERR_PARSE,
                            NULL, "YAML input: %s (byte offset %zu, value %d)",
                            parser.problem ? parser.problem : "cannot decode",
                            parser.problem_offset, parser.problem_value);
    else
        rc = ydoc_fail_line(d, (int)parser.problem_mark.line + 1, YDOC_ERR_PARSE, NULL,
                            "YAML syntax: %s%s%s", parser.problem ? parser.problem : "error",
                            parser.context ? " " : "", parser.context ? parser.context : "");
    yaml_parser_delete(&parser);
    if (rc == 0 && (rc = unique_keys(d)) != 0) ydoc_free(d); /* a failed load holds nothing */
    return rc;
}

int ydoc_load_file(ydoc *d, const char *path, ydoc_sink sink)
{
    start(d, path, sink);
    FILE *f = fopen(path, "rb");
    if (!f) return ydoc_fail_line(d, 0, YDOC_ERR_IO, NULL, "cannot open: %s", strerror(errno));
    struct stat st; /* a directory opens, but reading it fails: say so, not "YAML syntax" */
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        return ydoc_fail_line(d, 0, YDOC_ERR_IO, NULL, "cannot read: is a directory");
    }
    int rc = parse(d, f, NULL, 0);
    fclose(f);
    return rc;
}

int ydoc_load_stream(ydoc *d, const char *name, FILE *f, ydoc_sink sink)
{
    start(d, name, sink);
    return parse(d, f, NULL, 0);
}

int ydoc_load_buffer(ydoc *d, const char *name, const char *text, size_t len, ydoc_sink sink)
{
    start(d, name, sink);
    return parse(d, NULL, text, len);
}

void ydoc_free(ydoc *d)
{
    if (d && d->loaded) yaml_document_delete(&d->doc);
    if (d) d->loaded = 0;
}

yaml_node_t *ydoc_root(ydoc *d)
{
    return d->loaded ? yaml_document_get_root_node(&d->doc) : NULL;
}

int ydoc_line(const yaml_node_t *n)
{
    return n ? (int)n->start_mark.line + 1 : 0;
}

const char *ydoc_text(const yaml_node_t *n)
{
    return n && n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

yaml_node_t *ydoc_node(ydoc *d, yaml_node_item_t item)
{
    return yaml_document_get_node(&d->doc, item);
}

yaml_node_t *ydoc_get(ydoc *d, const yaml_node_t *map, const char *key)
{
    if (!map || map->type != YAML_MAPPING_NODE) return NULL;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        const char *k = ydoc_text(ydoc_node(d, p->key));
        if (k && !strcmp(k, key)) return ydoc_node(d, p->value);
    }
    return NULL;
}

int ydoc_seq_len(const yaml_node_t *seq)
{
    if (!seq || seq->type != YAML_SEQUENCE_NODE) return -1;
    return (int)(seq->data.sequence.items.top - seq->data.sequence.items.start);
}

yaml_node_t *ydoc_seq_item(ydoc *d, const yaml_node_t *seq, int i)
{
    if (i < 0 || i >= ydoc_seq_len(seq)) return NULL;
    return ydoc_node(d, seq->data.sequence.items.start[i]);
}

int ydoc_parse_number(const char *text, double *out)
{
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text) return -1; /* no number at all (also a text of spaces only) */
    while (*end == ' ')
        end++;
    if (*end || errno == ERANGE || !isfinite(v)) return -1;
    *out = v;
    return 0;
}

int ydoc_expect_map(ydoc *d, const yaml_node_t *node, const char *path)
{
    if (node && node->type == YAML_MAPPING_NODE) return 0;
    return ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected a mapping of keys");
}

int ydoc_check_keys(ydoc *d, const yaml_node_t *map, const char *path, const char *const *allowed)
{
    if (!map || map->type != YAML_MAPPING_NODE)
        return ydoc_fail(d, map, YDOC_ERR_INPUT, path, "must be a mapping of keys");
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *kn = ydoc_node(d, p->key);
        const char *k = ydoc_text(kn);
        int found = 0;
        for (int i = 0; k && allowed[i]; i++)
            found |= !strcmp(k, allowed[i]);
        if (found) continue;
        char full[256];
        snprintf(full, sizeof full, "%s%s%s", path, *path ? "." : "", k ? k : "?");
        char list[512] = "";
        for (int i = 0; allowed[i]; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "",
                     allowed[i]);
        return ydoc_fail(d, kn, YDOC_ERR_INPUT, full, "unknown key (expected one of: %s)", list);
    }
    return 0;
}

int ydoc_number(ydoc *d, const yaml_node_t *node, const char *path, double *out)
{
    const char *s = ydoc_text(node);
    if (!s) return ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected a number");
    if (node->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
        node->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE)
        return ydoc_fail(d, node, YDOC_ERR_INPUT, path,
                         "expected a number, got the quoted text '%s' (write a number without quotes)", s);
    if (ydoc_parse_number(s, out))
        return ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected a finite number, got '%s'", s);
    return 0;
}

int ydoc_bool(ydoc *d, const yaml_node_t *node, const char *path, int *out)
{
    /* exact spellings (strcmp): "tRUE" is not a core-schema boolean either */
    static const char *const words[2][4] = {{"false", "False", "FALSE", NULL},
                                            {"true", "True", "TRUE", NULL}};
    const char *s = ydoc_text(node);
    int plain = s && node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE; /* "true" is a string */
    for (int value = 0; plain && value < 2; value++)
        for (int i = 0; words[value][i]; i++)
            if (!strcmp(s, words[value][i])) {
                *out = value;
                return 0;
            }
    return ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected true or false");
}

const char *ydoc_string(ydoc *d, const yaml_node_t *node, const char *path)
{
    const char *s = ydoc_text(node);
    if (!s) ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected a string");
    return s;
}

int ydoc_vector(ydoc *d, const yaml_node_t *node, const char *path, double *out, int n)
{
    if (ydoc_seq_len(node) != n)
        return ydoc_fail(d, node, YDOC_ERR_INPUT, path, "expected a list of %d numbers", n);
    for (int i = 0; i < n; i++) {
        char p[160];
        snprintf(p, sizeof p, "%s[%d]", path, i);
        int rc = ydoc_number(d, ydoc_seq_item(d, node, i), p, &out[i]);
        if (rc) return rc;
    }
    return 0;
}
