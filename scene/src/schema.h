/* The scene schema: one table entry per key of the scene file (docs/scene-format.md).
 * Loading, writing the resolved scene, scn_scene_set/get and the key listing all walk these
 * tables, so a key is described exactly once. Internal to scene/. */
#ifndef SCANSIM_SCENE_SCHEMA_H
#define SCANSIM_SCENE_SCHEMA_H

#include <stddef.h>

typedef enum scene_kind {
    SCENE_K_NUMBER,  /* a double */
    SCENE_K_VEC3,    /* double[3], written [x, y, z] */
    SCENE_K_BOOL,    /* int 0/1, written true/false */
    SCENE_K_ENUM,    /* int index into names */
    SCENE_K_STRING,  /* char[size] */
    SCENE_K_SECTION, /* a mapping: children */
    SCENE_K_STEPS,   /* the list of demand steps: int count at offset, msn_step[] at aux */
    SCENE_K_DERIVED, /* the list of derived values that follow their base (unsigned mask) */
    SCENE_K_LIST,    /* a list of sections: int count at offset, elements of elem bytes at aux,
                        at most size of them, each read with the table keys */
    SCENE_K_POINTS   /* a list of [x, y, z]: int count at offset, double[][3] at aux, at most size */
} scene_kind;

enum {
    SCENE_F_POS = 1,    /* > 0 */
    SCENE_F_NONNEG = 2, /* >= 0 */
    SCENE_F_ANGLE = 4   /* radians; the file may give key_deg in degrees (deg/s) instead */
};

typedef struct scene_key {
    const char *name;              /* YAML key (angles without _deg); NULL ends a table */
    scene_kind kind;
    size_t offset;                 /* of the value in the enclosing section's struct */
    unsigned flags;                /* SCENE_F_* */
    const char *unit;              /* SI unit, "1" for none, "" for non-numbers */
    const char *doc;               /* one line: what it means */
    const char *const *names;      /* SCENE_K_ENUM: the value names, NULL-terminated */
    const int *values;             /* SCENE_K_ENUM: the int each name stores (NULL: its index) */
    size_t size;                   /* SCENE_K_STRING: capacity; SCENE_K_STEPS: max count */
    size_t aux;                    /* SCENE_K_STEPS: offset of the msn_step array */
    const struct scene_key *keys;  /* SCENE_K_SECTION, SCENE_K_LIST: the children */
    size_t elem;                   /* SCENE_K_LIST: size of one element */
} scene_key;

/* The top-level table (the whole file). */
extern const scene_key scene_schema[];

/* Find the entry of a dotted key ("servo.azimuth.K_p", "scanner.alpha_deg",
 * "aircraft.initial.position[2]", "demand.azimuth.steps[0].angle_deg",
 * "target.segments[1].duration") and the address of its
 * value in s. *in_deg is set when the key is the _deg form of an angle; *component to the
 * [i] index of a vector (-1 for the whole value). Returns NULL if no such key. */
const scene_key *scene_schema_find(const char *key, void *s, void **value, int *in_deg,
                                   int *component);

/* Callback of scene_schema_walk: path is the dotted key, value its address in the struct. */
typedef int (*scene_key_visit)(const char *path, const scene_key *k, void *value, void *ud);

/* Visit every non-section key in table order (steps are visited as one entry; a list of
 * sections as one entry, then the keys of its elements as "target.segments[i].kind", value
 * the first element's). Stops and returns the first nonzero result of visit. */
int scene_schema_walk(void *s, scene_key_visit visit, void *ud);

#endif
