/* Where each key of a scene file stood, so that checks made after loading can name the line.
 * Internal to scene/. */
#ifndef SCANSIM_SCENE_KEYLINES_H
#define SCANSIM_SCENE_KEYLINES_H

typedef struct scene_keylines {
    int n;
    struct { char path[160]; int line, in_deg; } at[512];
} scene_keylines;

/* Remember that path (dotted key, without _deg) was read at line, in degrees (its key_deg
 * form) if in_deg. kl may be NULL. */
void scene_keylines_add(scene_keylines *kl, const char *path, int line, int in_deg);

/* The line of path, or of its longest recorded prefix; 0 if nothing matches or kl is NULL. */
int scene_keylines_find(const scene_keylines *kl, const char *path);

/* 1 if path (or, for "pqr[1]", its vector "pqr") was given in its key_deg form; 0 if not, if
 * it was not recorded or kl is NULL. */
int scene_keylines_in_deg(const scene_keylines *kl, const char *path);

#endif
