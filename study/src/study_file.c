/* Study files over the shared YAML reader (study_file.h). */
#define _POSIX_C_SOURCE 200809L
#include "study_file.h"

#include <stdio.h>
#include <string.h>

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
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        h = std_fnv1a(h, buf, n);
    fclose(f);
    return h;
}

/* The reader's sink: "file:line: key: message" into the std_file's buffer; without a line the
 * key is left out. Always -1, the study's failure. The precisions keep the file name and the
 * message to the 511 bytes the study's messages have always had. */
static int to_buffer(void *ctx, const ydoc_error *e)
{
    const std_file *f = ctx;
    if (!f->err || f->errlen == 0) return -1;
    if (e->line > 0 && e->key && *e->key)
        snprintf(f->err, f->errlen, "%.511s:%d: %s: %.511s", e->file, e->line, e->key, e->message);
    else if (e->line > 0)
        snprintf(f->err, f->errlen, "%.511s:%d: %.511s", e->file, e->line, e->message);
    else
        snprintf(f->err, f->errlen, "%.511s: %.511s", e->file, e->message);
    return -1;
}

int std_file_load(std_file *f, const char *path, char *err, size_t errlen)
{
    f->err = err;
    f->errlen = errlen;
    f->hash = STD_FNV_START;
    if (ydoc_load_file(&f->d, path, (ydoc_sink){to_buffer, f})) return -1;
    f->hash = std_hash_file(STD_FNV_START, path);
    return 0;
}

yaml_node_t *std_yroot(ydoc *d)
{
    yaml_node_t *r = ydoc_root(d);
    if (!r || r->type != YAML_MAPPING_NODE) {
        ydoc_fail_line(d, r ? ydoc_line(r) : 1, YDOC_ERR_INPUT, NULL,
                       "the file must be a mapping of keys");
        return NULL;
    }
    return r;
}

int std_ystr(ydoc *d, const yaml_node_t *n, const char *key, char *out, size_t len)
{
    const char *t = ydoc_text(n);
    if (!t) return ydoc_fail(d, n, YDOC_ERR_INPUT, key, "expected a text value");
    if (strlen(t) >= len)
        return ydoc_fail(d, n, YDOC_ERR_INPUT, key, "longer than %zu characters", len - 1);
    snprintf(out, len, "%s", t);
    return 0;
}

void std_yresolve(const ydoc *d, const char *rel, char *out, size_t len)
{
    /* the folder is the file's up to its last '/'; a bare name, or "./name", is in "." */
    const char *slash = strrchr(d->file, '/');
    size_t dir = slash ? (size_t)(slash - d->file) : 0;
    int here = !slash || (dir == 1 && d->file[0] == '.');
    if (rel[0] == '/' || here)
        snprintf(out, len, "%s", rel);
    else
        snprintf(out, len, "%.*s/%s", (int)dir, d->file, rel);
}
