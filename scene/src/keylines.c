/* Key lines of a loaded scene (see keylines.h). */
#include "keylines.h"

#include <stdio.h>
#include <string.h>

void scene_keylines_add(scene_keylines *kl, const char *path, int line, int in_deg)
{
    if (!kl || kl->n >= (int)(sizeof kl->at / sizeof kl->at[0])) return;
    snprintf(kl->at[kl->n].path, sizeof kl->at[kl->n].path, "%s", path);
    kl->at[kl->n].line = line;
    kl->at[kl->n].in_deg = in_deg;
    kl->n++;
}

int scene_keylines_find(const scene_keylines *kl, const char *path)
{
    if (!kl) return 0;
    /* the key itself, else the nearest enclosing section that was recorded
     * ("gimbal.inertia", reported by the plant check, falls back to "gimbal") */
    char want[160];
    snprintf(want, sizeof want, "%s", path);
    for (;;) {
        for (int i = 0; i < kl->n; i++)
            if (!strcmp(kl->at[i].path, want)) return kl->at[i].line;
        char *cut = strrchr(want, '.'), *bracket = strrchr(want, '[');
        if (bracket && (!cut || bracket > cut)) cut = bracket; /* "cg[1]" -> "cg" */
        if (!cut) return 0;
        *cut = '\0';
    }
}

int scene_keylines_in_deg(const scene_keylines *kl, const char *path)
{
    if (!kl) return 0;
    char want[160];
    snprintf(want, sizeof want, "%s", path);
    char *bracket = strchr(want, '['); /* a vector's component: the vector's key */
    for (int pass = 0; pass < 2; pass++) {
        for (int i = 0; i < kl->n; i++)
            if (!strcmp(kl->at[i].path, want)) return kl->at[i].in_deg;
        if (!bracket) break;
        *bracket = '\0';
    }
    return 0;
}
