/* Helpers shared by the scene's loader, writer and key access. Internal to scene/. */
#ifndef SCANSIM_SCENE_IO_H
#define SCANSIM_SCENE_IO_H

#include <stddef.h>

#include "scene/scene.h"
#include "schema.h"

/* The value an enum key stores for name (its index among the names, or k->values of it), or
 * -1 when name is not one of them. */
int scene_enum_index(const scene_key *k, const char *name);

/* The name of an enum key's stored value v; "?" when no name stores it. */
const char *scene_enum_name(const scene_key *k, int v);

/* "a, b, c": the names of an enum key, for messages. */
void scene_enum_list(const scene_key *k, char *buf, size_t len);

/* What loading derives after the keys are read: the held direction normalised, the output
 * directory out/<scene> when none was given. */
void scene_normalize(scn_scene *s);

/* Read the YAML text (a partial scene; name stands for it in errors) over s with the same
 * checks as a file, without scene_validate. Returns 0 or < 0 with err filled. */
int scene_overlay_text(scn_scene *s, const char *name, const char *yaml, scn_error *err);

/* Derived gains (derived.c): the bit of a key (-1 if not derived); mark a key as set by the
 * scene; recompute the gains the scene did not set; the base of a derived key still following
 * it (NULL when the key is not derived or was set explicitly). */
int scene_derived_bit(const char *key);
void scene_mark_explicit(scn_scene *s, const char *key);
void scene_apply_derived(scn_scene *s);
const char *scene_derived_from(const scn_scene *s, const char *key);
const char *scene_derived_key(int i); /* key of derived value i, NULL past the last */

/* The value of key k in the section at base as YAML flow text into buf (what a file or
 * scn_scene_set_text takes). Returns 0, or -1 when it does not fit. */
int scene_flow_text(const scene_key *k, const void *base, char *buf, size_t len);

/* v in its shortest form that reads back to the same double ("0.8", not
 * "0.80000000000000004"). Returns buf. */
char *scene_format_number(char *buf, size_t len, double v);

#endif
