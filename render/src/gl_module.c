/* Loading the OpenGL drawer module (render_internal.h, rnd_gl_module_load). */
#include "render_internal.h"
#include "module_open.h"

#include <stdio.h>

#ifndef SCANSIM_GL_MODULE_NAME
#define SCANSIM_GL_MODULE_NAME "libscansim_render_gl.so"
#endif
#ifndef SCANSIM_BIN_TO_LIB /* the installed bin/ to lib/, relative */
#define SCANSIM_BIN_TO_LIB "../lib"
#endif

/* Its address tells rnd_module_own_dir which file (program or library) holds this code. */
static const char where_am_i = 0;

static int is_this_build(const void *table)
{
    return ((const rnd_gl_api *)table)->version == RND_GL_API_VERSION;
}

const rnd_gl_api *rnd_gl_module_load(char *err, size_t errlen)
{
    char dir[4096], why[1600];
    if (rnd_module_own_dir(&where_am_i, dir, sizeof dir)) {
        if (err) snprintf(err, errlen, "the frame drawer %s: cannot tell where the drawing module is installed",
                          SCANSIM_GL_MODULE_NAME);
        return NULL;
    }
    /* beside the drawing module (draw_module.h) in lib/scansim/, which holds this code; beside
     * a library in lib/; an installed program's bin/ to lib/; a built program's bin/ or tests/
     * beside lib/ */
    static const char bin_to_lib[] = "/" SCANSIM_BIN_TO_LIB; /* one literal, joined on purpose */
    const char *const rel[] = {"/..", "", bin_to_lib, "/../lib"};
    const rnd_gl_api *api = rnd_module_open(dir, rel, sizeof rel / sizeof rel[0], SCANSIM_GL_MODULE_NAME,
                                            RND_GL_MODULE_ENTRY, is_this_build, "drawer", why, sizeof why,
                                            NULL); /* nothing kept: tried at each frame writer's opening */
    if (!api && err) snprintf(err, errlen, "the frame drawer %s: %s", SCANSIM_GL_MODULE_NAME, why);
    return api;
}
