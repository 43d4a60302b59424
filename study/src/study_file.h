/* A sweep or tune file, read with the shared YAML reader (yaml/ydoc.h): its errors go to the
 * caller's message buffer as "file:line: key: message", and the few reads where the study
 * files' rules differ from the scene files' (a number may be quoted, 1 and 0 are true and
 * false, a text is copied into a fixed buffer) are here. Internal to study/. */
#ifndef SCANSIM_STUDY_FILE_H
#define SCANSIM_STUDY_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "yaml/ydoc.h"

/* A loaded study file. Do not move it while d is in use: d's sink points back at it. */
typedef struct std_file {
    ydoc d;    /* what the readers take */
    char *err; /* where errors go (may be NULL) */
    size_t errlen;
    uint64_t hash; /* FNV-1a of the file's bytes */
} std_file;

/* FNV-1a over len bytes, continuing from h (start with STD_FNV_START). */
#define STD_FNV_START 1469598103934665603ull
uint64_t std_fnv1a(uint64_t h, const void *data, size_t len);

/* Hash of a whole file's bytes continuing from h; h unchanged if it cannot be read. */
uint64_t std_hash_file(uint64_t h, const char *path);

/* Load path into f (errors into err, which may be NULL). Returns 0, or -1 with err filled.
 * path must outlive f. Free with ydoc_free(&f->d), also after a failure. */
int std_file_load(std_file *f, const char *path, char *err, size_t errlen);

/* The root node (a mapping), or NULL with the error reported. */
yaml_node_t *std_yroot(ydoc *d);

/* Read a scalar as a text of at most len - 1 bytes; key names it in errors. Returns 0 or -1.
 * (A study file's numbers and booleans are ydoc_number's and ydoc_bool's, the scene's rules:
 * a plain scalar, a quoted "5" is a string.) */
int std_ystr(ydoc *d, const yaml_node_t *n, const char *key, char *out, size_t len);

/* Resolve a path against the file's folder (absolute paths are kept). */
void std_yresolve(const ydoc *d, const char *rel, char *out, size_t len);

#endif
