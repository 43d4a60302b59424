/* The drawing module preloaded on its thread (render/draw.h, rnd_draw_preload) while a canvas
 * is made and prepared, as scn_results_open does it (issue 15): the canvas waits only for the
 * module's loading, its preparation is left to the preload thread for after the warm-up
 * figure, and the figures drawn on it right away (joining the thread while it still works)
 * give the same pixels as figures drawn each on an image of its own after the preload. A
 * canvas prepared during the warm-up and destroyed without a figure joins the thread (a child
 * process, for a module not yet loaded). ThreadSanitizer runs it (label tsan). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "render/draw.h"
#include "figure_test_util.h"
#include "render/plot.h"

enum { N = 400 };
static double x[N], a[N], b[N];

static void draw(rnd_canvas *canvas, int k, int w, int h, const char *path)
{
    draw_test_figure(x, a, b, N, canvas, k, w, h, path);
}

static const int w[3] = {640, 500, 700}, h[3] = {480, 300, 520};

static void destroyed_during_warm_up(void **st)
{
    (void)st;
    fflush(NULL);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) { /* the module not loaded yet in the child (this test runs first) */
        rnd_draw_preload();
        rnd_canvas *canvas = rnd_canvas_create();
        int rc = canvas && rnd_canvas_prepare(canvas, w, h, 3) == 0 ? 0 : 1;
        rnd_canvas_destroy(canvas);
        rnd_draw_preload_wait();
        _exit(rc);
    }
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
}

static void preloaded_canvas_same_pixels(void **st)
{
    (void)st;
    for (int i = 0; i < N; i++) {
        x[i] = 0.025 * i;
        a[i] = sin(x[i]);
        b[i] = 0.5 * cos(2.0 * x[i]);
    }
    rnd_draw_preload();
    rnd_canvas *canvas = rnd_canvas_create(); /* waits for the loading, not the warm-up */
    assert_non_null(canvas);
    assert_int_equal(rnd_canvas_prepare(canvas, w, h, 3), 0);
    for (int k = 0; k < 3; k++) { /* the first joins the preload thread */
        char path[64];
        snprintf(path, sizeof path, "preloaded%d.png", k);
        draw(canvas, k, w[k], h[k], path);
    }
    char err[256] = "";
    assert_int_equal(rnd_canvas_finish(canvas, err, sizeof err), 0);
    rnd_canvas_destroy(canvas);
    for (int k = 0; k < 3; k++) {
        char p[64], q[64];
        snprintf(p, sizeof p, "alone%d.png", k);
        snprintf(q, sizeof q, "preloaded%d.png", k);
        draw(NULL, k, w[k], h[k], p);
        assert_same_pixels(p, q);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(destroyed_during_warm_up),
        cmocka_unit_test(preloaded_canvas_same_pixels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
