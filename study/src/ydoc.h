/* A small layer over libyaml's document API for the study files: nodes with their lines,
 * typed reads that write "file:line: key: message" errors. Internal to study/. */
#ifndef SCANSIM_STUDY_YDOC_H
#define SCANSIM_STUDY_YDOC_H

#include <stddef.h>
#include <stdint.h>
#include <yaml.h>

/* A loaded YAML file. */
typedef struct std_ydoc {
    yaml_document_t doc;
    char file[512];
    char dir[512];   /* the file's folder ("." when none), for relative paths */
    uint64_t hash;   /* FNV-1a of the file's bytes */
    char *err;       /* where errors go */
    size_t errlen;
} std_ydoc;

/* FNV-1a over len bytes, continuing from h (start with STD_FNV_START). */
#define STD_FNV_START 1469598103934665603ull
uint64_t std_fnv1a(uint64_t h, const void *data, size_t len);

/* Hash of a whole file's bytes continuing from h; h unchanged if it cannot be read. */
uint64_t std_hash_file(uint64_t h, const char *path);

/* Load path into d (errors into err). Returns 0, or < 0 with err filled. */
int std_ydoc_load(std_ydoc *d, const char *path, char *err, size_t errlen);
void std_ydoc_free(std_ydoc *d);

/* The root node (a mapping), or NULL with err filled. */
yaml_node_t *std_yroot(std_ydoc *d);

/* Write "file:line: key: message" into d->err; returns -1. */
int std_yerr(std_ydoc *d, int line, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* 1-based line of a node. */
int std_yline(const yaml_node_t *n);

/* The value of key in mapping m, or NULL. */
yaml_node_t *std_yget(std_ydoc *d, yaml_node_t *m, const char *key);

/* Fail (naming each) when m has a key outside the NULL-terminated list allowed. */
int std_ycheck_keys(std_ydoc *d, yaml_node_t *m, const char *path, const char *const *allowed);

/* The text of a scalar node, or NULL when n is not a scalar. */
const char *std_ytext(const yaml_node_t *n);

/* Read a scalar as a number / a string / a bool; key names it in errors. Return 0 or -1. */
int std_ynum(std_ydoc *d, yaml_node_t *n, const char *key, double *out);
int std_ystr(std_ydoc *d, yaml_node_t *n, const char *key, char *out, size_t len);
int std_ybool(std_ydoc *d, yaml_node_t *n, const char *key, int *out);

/* Item i of a sequence, the number of items (-1 when n is not a sequence). */
int std_ylen(const yaml_node_t *n);
yaml_node_t *std_yitem(std_ydoc *d, yaml_node_t *n, int i);

/* Resolve a path against the file's folder (absolute paths are kept). */
void std_yresolve(const std_ydoc *d, const char *rel, char *out, size_t len);

#endif
