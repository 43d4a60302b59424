/* Pieces of the sweep and tune files that both use (parse_common.c). Internal to study/. */
#ifndef SCANSIM_STUDY_PARSE_INTERNAL_H
#define SCANSIM_STUDY_PARSE_INTERNAL_H

#include "study/std_sweep.h"
#include "study_file.h"

/* Parse one figure mapping at path (e.g. "figures[2]") into f. Returns 0 or -1. */
int std_parse_figure(ydoc *d, yaml_node_t *n, const char *path, std_figure *f);

/* Parse the `figures:` sequence (may be absent when optional) into a new array. */
int std_parse_figures(ydoc *d, yaml_node_t *seq, const char *path, std_figure **out, int *n);

/* Load the scene named by `scene:` (resolved against the file's folder) into *scene and its
 * path into path; then apply the `set:` mapping (dotted key: value, scene file syntax).
 * Returns 0 or -1 with d->err naming the line and key. */
int std_parse_scene(ydoc *d, yaml_node_t *root, scn_scene **scene, char *path, size_t len);

/* The head of a study file: its name under key (e.g. "sweep"; what says what it names, for the
 * error) into name, then the scene and `set:` as std_parse_scene. Returns 0 or -1. */
int std_parse_head(ydoc *d, yaml_node_t *root, const char *key, const char *what, char *name,
                   size_t nlen, scn_scene **scene, char *path, size_t plen);

/* Read the base value of key from scene; fails naming the line when the key is unknown. */
int std_scene_key_value(ydoc *d, const scn_scene *scene, const char *key, int line,
                        const char *path, double *value);

#endif
