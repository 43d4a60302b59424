/* A thin layer over libyaml's document API for reading scene files with precise errors.
 * Every accessor that fails fills the scn_error with the file, the line of the offending
 * node and the dotted key path (e.g. "servo.azimuth.L_a"), and returns < 0.
 * Internal to scene/. */
#ifndef SCANSIM_YAML_DOC_H
#define SCANSIM_YAML_DOC_H

#include <yaml.h>

#include "scansim/scansim.h"

typedef struct ydoc {
    yaml_document_t doc;
    const char *file; /* the path, as given by the caller (not copied) */
    scn_error *err;   /* may be NULL */
    int loaded;
} ydoc;

/* Parse path into d. Returns 0, SCN_ERR_IO if it cannot be read, SCN_ERR_PARSE with the
 * line for a YAML syntax error or an empty document. */
int ydoc_load(ydoc *d, const char *path, scn_error *err);

/* Parse len bytes of text into d; name stands for the text in errors. Returns as ydoc_load. */
int ydoc_load_buffer(ydoc *d, const char *name, const char *text, size_t len, scn_error *err);

/* Free the document; safe on a zeroed or failed ydoc. */
void ydoc_free(ydoc *d);

/* The root node (never NULL after a successful load). */
yaml_node_t *ydoc_root(ydoc *d);

/* 1-based line of a node. */
int ydoc_line(const yaml_node_t *n);

/* The value of key in mapping map, or NULL if absent (map may be NULL). */
yaml_node_t *ydoc_get(ydoc *d, yaml_node_t *map, const char *key);

/* Require node to be a mapping; path names it in the error. */
int ydoc_expect_map(ydoc *d, yaml_node_t *node, const char *path);

/* Fail on the first key of map that is not in allowed (NULL-terminated). */
int ydoc_check_keys(ydoc *d, yaml_node_t *map, const char *path, const char *const *allowed);

/* Scalars. Each fails with SCN_ERR_INPUT naming path when the node has the wrong type. */
int ydoc_number(ydoc *d, yaml_node_t *node, const char *path, double *out);
int ydoc_bool(ydoc *d, yaml_node_t *node, const char *path, int *out);
const char *ydoc_string(ydoc *d, yaml_node_t *node, const char *path); /* NULL on error */

/* Number of items of a sequence node and its i-th item (NULL if out of range). */
int ydoc_seq_len(const yaml_node_t *seq);
yaml_node_t *ydoc_seq_item(ydoc *d, yaml_node_t *seq, int i);

/* A vector of exactly n numbers written as a YAML sequence [a, b, c]. */
int ydoc_vector(ydoc *d, yaml_node_t *node, const char *path, double *out, int n);

/* Report an error at node (line taken from it); returns status. */
int ydoc_fail(ydoc *d, yaml_node_t *node, int status, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

#endif
