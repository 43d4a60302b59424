/* Loading the OpenGL drawer module (render_internal.h, rnd_gl_module_load). */
#define _GNU_SOURCE /* dladdr, RTLD_NODELETE */
#include "render_internal.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#ifndef SCANSIM_GL_MODULE_NAME
#define SCANSIM_GL_MODULE_NAME "libscansim_render_gl.so"
#endif
#ifndef SCANSIM_BIN_TO_LIB /* the installed bin/ to lib/, relative */
#define SCANSIM_BIN_TO_LIB "../lib"
#endif

/* Its address tells dladdr which file (program or library) holds this code. */
static const char where_am_i = 0;

const rnd_gl_api *rnd_gl_module_load(char *err, size_t errlen)
{
    Dl_info info;
    char dir[1024] = ".";
    if (dladdr(&where_am_i, &info) && info.dli_fname) {
        snprintf(dir, sizeof dir, "%s", info.dli_fname);
        char *slash = strrchr(dir, '/');
        if (slash) *slash = '\0';
        else snprintf(dir, sizeof dir, ".");
    }
    /* beside the drawing module (draw_module.h) in lib/scansim/, which holds this code; beside
     * a library in lib/; an installed program's bin/ to lib/; a built program's bin/ or tests/
     * beside lib/ */
    static const char bin_to_lib[] = "/" SCANSIM_BIN_TO_LIB; /* one literal, joined on purpose */
    const char *const rel[] = {"/..", "", bin_to_lib, "/../lib"};
    char path[1200], why[600] = "";
    for (size_t k = 0; k < sizeof rel / sizeof rel[0]; k++) {
        snprintf(path, sizeof path, "%s%s/scansim/%s", dir, rel[k], SCANSIM_GL_MODULE_NAME);
        void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE); /* Mesa must stay */
        if (!h) {
            const char *e = dlerror();
            if (!why[0] || (e && !strstr(e, "No such file"))) snprintf(why, sizeof why, "%s", e ? e : "");
            continue;
        }
        const rnd_gl_api *(*entry)(void) = NULL;
        void *sym = dlsym(h, RND_GL_MODULE_ENTRY);
        memcpy(&entry, &sym, sizeof entry); /* POSIX: a data pointer that is a function's */
        const rnd_gl_api *api = entry ? entry() : NULL;
        if (api && api->version == RND_GL_API_VERSION) return api;
        snprintf(why, sizeof why, "%.500s: not the drawer of this version", path);
        dlclose(h);
    }
    if (err)
        snprintf(err, errlen, "the frame drawer %s was not found in %s/scansim/ (or %s%s/scansim/): %s",
                 SCANSIM_GL_MODULE_NAME, dir, dir, "/" SCANSIM_BIN_TO_LIB, why);
    return NULL;
}
