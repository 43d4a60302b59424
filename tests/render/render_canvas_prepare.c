/* A canvas whose pages were prepared on its thread (render/figure.h, rnd_canvas_prepare; issue
 * 15) gives the same pixels as figures drawn each on an image of its own: prepared pages of
 * the exact size, of a larger size (a smaller figure on them), too small (the figure gets new
 * memory), and a page drawn on twice (cleared again). A canvas prepared and destroyed without a
 * figure joins its thread. `make test-tsan` runs it under ThreadSanitizer (label tsan). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figure_test_util.h"
#include "render/plot.h"

enum { N = 500 };
static double x[N], a[N], b[N];

static void draw(rnd_canvas *canvas, int k, int w, int h, const char *path)
{
    draw_test_figure(x, a, b, N, canvas, k, w, h, path);
}

static void prepared_pages_same_pixels(void **st)
{
    (void)st;
    for (int i = 0; i < N; i++) {
        x[i] = 0.02 * i;
        a[i] = sin(x[i]);
        b[i] = 0.5 * cos(3.0 * x[i]);
    }
    /* the sizes drawn, and the sizes the pages are prepared for: exact, larger, smaller */
    static const int w[4] = {640, 500, 700, 640}, h[4] = {480, 300, 520, 480};
    static const int pw[3] = {640, 800, 300}, ph[3] = {480, 600, 200};
    for (int k = 0; k < 4; k++) {
        char path[64];
        snprintf(path, sizeof path, "alone%d.png", k);
        draw(NULL, k, w[k], h[k], path);
    }
    rnd_canvas *canvas = rnd_canvas_create();
    assert_non_null(canvas);
    assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
    for (int k = 0; k < 4; k++) { /* the fourth reuses the first page, drawn on before */
        char path[64];
        snprintf(path, sizeof path, "prepared%d.png", k);
        draw(canvas, k, w[k], h[k], path);
    }
    char err[256] = "";
    assert_int_equal(rnd_canvas_finish(canvas, err, sizeof err), 0);
    /* prepared again, once its figures are written: the same pixels again */
    assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
    draw(canvas, 0, w[0], h[0], "again0.png");
    assert_int_equal(rnd_canvas_finish(canvas, err, sizeof err), 0);
    rnd_canvas_destroy(canvas);
    for (int k = 0; k < 4; k++) {
        char p[64], q[64];
        snprintf(p, sizeof p, "alone%d.png", k);
        snprintf(q, sizeof q, "prepared%d.png", k);
        assert_same_pixels(p, q);
    }
    assert_same_pixels("alone0.png", "again0.png");

    /* prepared, then destroyed with no figure drawn: the thread is joined, nothing leaks */
    canvas = rnd_canvas_create();
    assert_non_null(canvas);
    assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
    rnd_canvas_destroy(canvas);
    assert_int_equal(rnd_canvas_prepare(NULL, pw, ph, 3), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(prepared_pages_same_pixels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
