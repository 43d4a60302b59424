/* Private to render/: the display lists of the low-polygon models (models_gl.c). */
#ifndef SCANSIM_RENDER_MODELS_GL_H
#define SCANSIM_RENDER_MODELS_GL_H

#include <GL/gl.h>

/* Offsets from the base list returned by rnd_models_compile. */
enum {
    RND_MODEL_FIGHTER = 0, /* B frame, without the radome */
    RND_MODEL_RADOME,      /* B frame, solid */
    RND_MODEL_RADOME_WIRE, /* B frame, lines only (the radome opened) */
    RND_MODEL_GIMBAL,      /* G frame */
    RND_MODEL_DISH,        /* A frame */
    RND_MODEL_SKY,         /* unit dome in N about the eye (colours per vertex, unlit) */
    RND_MODEL_COUNT
};

/* Compiles the models into RND_MODEL_COUNT consecutive display lists of the current context;
 * returns the first list, or 0 on failure. */
GLuint rnd_models_compile(void);

#endif
