/* For tests only: the points at which a canvas's preparing thread (rnd_canvas_prepare) and the
 * thread that takes a page for a figure meet (canvas.c), reported to a function a test sets, so
 * that it can hold one thread at a point until the other has come to another and force each
 * ordering. Programs leave it NULL. Private to render/: hidden in the module, it is reached by a
 * test that links the drawing code itself (scansim_render_draw_code, render/CMakeLists.txt),
 * as "render_test/canvas_hook.h" (scansim_render_test_door). */
#ifndef SCANSIM_RENDER_CANVAS_HOOK_H
#define SCANSIM_RENDER_CANVAS_HOOK_H

enum rnd_canvas_point {
    RND_PREP_BEGIN,   /* the preparing thread is about to look at the page */
    RND_PREP_BUSY,    /* it has marked the page its own and is about to make it */
    RND_PREP_DONE,    /* it has made the page (a figure finds it ready from then on) */
    RND_PREP_SKIPPED, /* it found the page taken for a figure and left it */
    RND_CLAIM_TAKEN,  /* a figure took the page before its preparation began */
    RND_CLAIM_WAIT,   /* a figure found the page being made and waits for it */
    RND_CLAIM_READY   /* a figure found the page made (or taken earlier, or not wanted) */
};

/* Called at each point with the page's index in its canvas; the RND_CLAIM_ points with the
 * canvas's preparation lock held, so a hook may not wait there (it may at the others). Set
 * before the canvas is prepared and left until its preparation is joined (finish, destroy). */
extern void (*rnd_canvas_hook)(enum rnd_canvas_point point, int page);

#endif
