/* The one reader of YAML documents that scansim's loaders share (scene files, bond-graph files,
 * sweep and tune files): libyaml's document API with the line of every node, key look-up,
 * typed reads and "file:line: key: message" errors. The reader has no error type of its own:
 * every error goes to the caller's sink as (kind, file, line, key, message), and the sink maps
 * it to the caller's record (scn_error, a bg message buffer, a study message buffer) and
 * returns the caller's status code, which the failing call returns in turn.
 * Internal: modules link scansim_yaml PRIVATE, so this door stops at them. */
#ifndef SCANSIM_YAML_YDOC_H
#define SCANSIM_YAML_YDOC_H

#include <stdio.h>
#include <yaml.h>

/* What went wrong, for the sink to map to its own status codes. */
typedef enum ydoc_kind {
    YDOC_ERR_INPUT = 1, /* well-formed YAML, but a key or value is wrong (type, unknown key) */
    YDOC_ERR_RANGE,     /* a value of the right type that is not allowed (e.g. must be > 0) */
    YDOC_ERR_PARSE,     /* not well-formed YAML */
    YDOC_ERR_IO,        /* the file cannot be opened or read */
    YDOC_ERR_NOMEM      /* an allocation failed */
} ydoc_kind;

/* One error as the reader hands it to a sink. The strings live only during the call. */
typedef struct ydoc_error {
    ydoc_kind kind;
    const char *file;    /* the name the document was loaded under (never NULL) */
    int line;            /* 1-based line of the node at fault; 0 when there is no node */
    const char *key;     /* dotted key path of the node at fault, e.g. "servo.azimuth.L_a";
                          * NULL when the error concerns the whole file */
    const char *message; /* what is wrong, without file, line or key */
} ydoc_error;

/* A sink: fills the caller's error record from e and returns the caller's status for it
 * (< 0). ctx is the sink's own pointer (may be NULL). */
typedef int (*ydoc_report_fn)(void *ctx, const ydoc_error *e);

typedef struct ydoc_sink {
    ydoc_report_fn report; /* NULL: errors are dropped and the calls return -1 */
    void *ctx;
} ydoc_sink;

/* A loaded document. */
typedef struct ydoc {
    yaml_document_t doc;
    const char *file; /* the name given to the load (not copied: must outlive the ydoc) */
    ydoc_sink sink;
    int loaded;
} ydoc;

/* Open and parse path into d; errors to sink. Returns 0, or the sink's status for
 * YDOC_ERR_IO ("cannot open: <reason>", "cannot read: is a directory"), YDOC_ERR_NOMEM or
 * YDOC_ERR_PARSE ("YAML syntax: <libyaml's problem and context>" at its line, or "YAML
 * input: <problem> (byte offset N, value V)" for bytes that are not UTF-8, at the line holding
 * them), or YDOC_ERR_INPUT "key given twice (first at line N): keep one" at the second of two
 * equal keys of one mapping, named by its dotted path ("solver.rtol", "steps[0].angle_deg"):
 * YAML requires unique keys, and a loader would otherwise keep one of them silently. After a
 * failed load d holds no document. An empty document loads (ydoc_root is then NULL). path must
 * outlive d. */
int ydoc_load_file(ydoc *d, const char *path, ydoc_sink sink);

/* Parse an open file f (not closed here) into d; name stands for it in errors. Returns as
 * ydoc_load_file (no YDOC_ERR_IO: opening is the caller's). */
int ydoc_load_stream(ydoc *d, const char *name, FILE *f, ydoc_sink sink);

/* Parse len bytes of text into d; name stands for the text in errors. Returns as
 * ydoc_load_stream. */
int ydoc_load_buffer(ydoc *d, const char *name, const char *text, size_t len, ydoc_sink sink);

/* Free the document; safe on NULL, on a zeroed ydoc and after a failed load. */
void ydoc_free(ydoc *d);

/* The root node, or NULL when the document is empty. */
yaml_node_t *ydoc_root(ydoc *d);

/* 1-based line of a node; 0 for NULL. */
int ydoc_line(const yaml_node_t *n);

/* The text of a scalar node, or NULL when n is NULL or not a scalar. */
const char *ydoc_text(const yaml_node_t *n);

/* The node a pair or sequence item refers to (NULL if out of range). */
yaml_node_t *ydoc_node(ydoc *d, yaml_node_item_t item);

/* The value of key in mapping map (a loaded document has each key once); NULL if absent or
 * when map is NULL or not a mapping. */
yaml_node_t *ydoc_get(ydoc *d, const yaml_node_t *map, const char *key);

/* Number of items of a sequence node; -1 when seq is NULL or not a sequence. */
int ydoc_seq_len(const yaml_node_t *seq);

/* The i-th item of a sequence node; NULL if seq is not a sequence or i is out of range. */
yaml_node_t *ydoc_seq_item(ydoc *d, const yaml_node_t *seq, int i);

/* Report an error at node (its line; 0 for NULL) with key path key (may be NULL). Returns the
 * sink's status. */
int ydoc_fail(ydoc *d, const yaml_node_t *node, ydoc_kind kind, const char *key, const char *fmt,
              ...) __attribute__((format(printf, 5, 6)));

/* Report an error at a line (0: the whole file) with key path key (may be NULL). Returns the
 * sink's status. */
int ydoc_fail_line(ydoc *d, int line, ydoc_kind kind, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* 0 when text is a whole finite number (strtod syntax; trailing spaces allowed), with its
 * value in *out; -1 otherwise (*out unchanged). */
int ydoc_parse_number(const char *text, double *out);

/* 0 when node is a mapping; else YDOC_ERR_INPUT "expected a mapping of keys" naming path. */
int ydoc_expect_map(ydoc *d, const yaml_node_t *node, const char *path);

/* 0 when every key of mapping map is in allowed (NULL-terminated); else YDOC_ERR_INPUT
 * "unknown key (expected one of: a, b, ...)" at the first other key, named path.key, or
 * "must be a mapping of keys" naming path when map is not a mapping. */
int ydoc_check_keys(ydoc *d, const yaml_node_t *map, const char *path, const char *const *allowed);

/* A number written as a plain scalar (a quoted one is a string in YAML): 0 with *out, or
 * YDOC_ERR_INPUT naming path ("expected a number", "expected a finite number, got '...'"). */
int ydoc_number(ydoc *d, const yaml_node_t *node, const char *path, double *out);

/* The booleans of YAML 1.2's core schema, true/True/TRUE (*out 1) or false/False/FALSE
 * (*out 0), written plain (a quoted "true" is a string): 0, or YDOC_ERR_INPUT "expected true or
 * false" naming path, also for YAML 1.1's yes/no/on/off and 1/0, so that every boolean of every
 * file (scene, bond graph, sweep) takes the same words. */
int ydoc_bool(ydoc *d, const yaml_node_t *node, const char *path, int *out);

/* The text of a scalar, or NULL after YDOC_ERR_INPUT "expected a string" naming path. */
const char *ydoc_string(ydoc *d, const yaml_node_t *node, const char *path);

/* Exactly n numbers written as a sequence [a, b, c]: 0 with out[0..n-1], or YDOC_ERR_INPUT
 * "expected a list of n numbers" naming path, or ydoc_number's error naming path[i]. */
int ydoc_vector(ydoc *d, const yaml_node_t *node, const char *path, double *out, int n);

#endif
