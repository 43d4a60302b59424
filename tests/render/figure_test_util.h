/* Helpers shared by the tests that draw figures on canvases (render_canvas_prepare,
 * render_preload): two PNGs with the same pixels, and one test figure drawn. Needs cmocka,
 * included before it. */
#ifndef SCANSIM_TESTS_RENDER_FIGURE_TEST_UTIL_H
#define SCANSIM_TESTS_RENDER_FIGURE_TEST_UTIL_H

#include <stdio.h>
#include <stdlib.h>

#include "render/plot.h"
#include "render_test_util.h"

/* The files p and q hold images of one size with the same RGB pixels. */
static inline void assert_same_pixels(const char *p, const char *q)
{
    rgb_image u, v;
    assert_int_equal(read_png_rgb(p, &u), 0);
    assert_int_equal(read_png_rgb(q, &v), 0);
    assert_int_equal(u.w, v.w);
    assert_int_equal(u.h, v.h);
    assert_memory_equal(u.px, v.px, (size_t)u.w * u.h * 3);
    free(u.px);
    free(v.px);
}

/* Figure k of the test series (one panel of a and its dashed demand b for even k, a second
 * panel of b for odd k), w x h, on canvas (NULL: an image of its own) as path. */
static inline void draw_test_figure(const double *x, const double *a, const double *b, size_t n,
                                    rnd_canvas *canvas, int k, int w, int h, const char *path)
{
    rnd_series s1[] = {{"sin", a}, {"demand", b, 1}}, s2[] = {{"cos", b}};
    rnd_panel panels[] = {{"a (deg)", s1, 2}, {"b (m)", s2, 1}};
    char title[64];
    snprintf(title, sizeof title, "figure %d", k);
    rnd_figure fig = {.title = title, .xlabel = "t (s)", .width = w, .height = h, .canvas = canvas};
    char err[256] = "";
    assert_int_equal(rnd_plot_panels(path, &fig, x, n, panels, 1 + k % 2, err, sizeof err), 0);
}

#endif
