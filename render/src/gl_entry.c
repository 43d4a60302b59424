/* The one symbol libscansim_render_gl.so exports: its drawer's functions (render_internal.h). */
#include "render_internal.h"

__attribute__((visibility("default"))) const rnd_gl_api *rnd_gl_module_api(void);

const rnd_gl_api *rnd_gl_module_api(void)
{
    static const rnd_gl_api api = {RND_GL_API_VERSION, rnd_gl_create, rnd_gl_destroy, rnd_gl_draw};
    return &api;
}
