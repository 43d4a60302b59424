/* Every kind of plot the project draws keeps its text and curves inside the image: a label,
 * legend entry or tick number cut off at an edge leaves dark pixels in the image's outer
 * margin, so the test renders each kind with long labels and asserts that a band of 4 pixels
 * along all four edges is background only. (PLplot does not report text extents; this is the
 * check it allows.) A deliberately clipped figure (a label pushed past the edge through a
 * width far too small for it) shows that the check can fail. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/figure.h"
#include "render/plot.h"

#define N 400

/* Dark pixels within `band` pixels of an edge. */
static long edge_ink(const char *path, int band)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) fail_msg("%s: not a PNG", path);
    img.format = PNG_FORMAT_GRAY;
    unsigned char *px = malloc(PNG_IMAGE_SIZE(img));
    assert_non_null(px);
    assert_true(png_image_finish_read(&img, NULL, px, 0, NULL));
    long ink = 0;
    for (unsigned y = 0; y < img.height; y++)
        for (unsigned x = 0; x < img.width; x++) {
            int edge = x < (unsigned)band || y < (unsigned)band || x >= img.width - band || y >= img.height - band;
            ink += edge && px[y * img.width + x] < 200;
        }
    free(px);
    return ink;
}

static double t[N], a[N], b[N], big[N], f[N], mag[N], ph[N];

static void fill(void)
{
    for (int i = 0; i < N; i++) {
        t[i] = 0.05 * i;
        a[i] = 50.0 * sin(0.3 * t[i]);
        b[i] = -1234567.0 * cos(0.2 * t[i]);
        big[i] = 5000.0 + 0.25 * sin(t[i]); /* a small variation on a large value */
        f[i] = pow(10.0, -2.0 + 5.0 * i / (N - 1.0));
        mag[i] = 100.0 - 40.0 * log10(f[i]);
        ph[i] = -90.0 - 200.0 * i / (double)N;
    }
}

static void panels_bode_and_maps_stay_inside(void **st)
{
    (void)st;
    fill();
    /* time-series panels: long y labels, legends, a named offset */
    rnd_series s1[] = {{"a rather long legend name", a}, {"demand", b, 1}};
    rnd_series s2[] = {{"altitude", big}};
    const rnd_hline lim = {40.0, "a limit"};
    rnd_panel p[] = {{"joint angle with a long label (deg)", s1, 2, &lim, 1}, {"altitude (m)", s2, 1}};
    rnd_figure fig = {.title = "a title that is fairly long for the figure width", .xlabel = "t (s)"};
    assert_int_equal(rnd_plot_panels("panels.png", &fig, t, N, p, 2, NULL, 0), 0);
    /* a Bode plot: logarithmic x, margins marked */
    rnd_series m1[] = {{"open loop L", mag}}, p1[] = {{"open loop L", ph}};
    const rnd_hline zero = {0.0, "0 dB"}, m180 = {-180.0, "-180 deg"};
    rnd_panel bp[] = {{"magnitude (dB)", m1, 1, &zero, 1}, {"phase (deg)", p1, 1, &m180, 1}};
    const rnd_vline marks[] = {{100.0, "PM 60.0 deg at 100 Hz"}, {0.02, "GM 12.0 dB at 0.02 Hz"}};
    rnd_figure bf = {.title = "bode", .xlabel = "frequency (Hz)", .log_x = 1, .vlines = marks, .nvlines = 2};
    assert_int_equal(rnd_plot_panels("bode.png", &bf, f, N, bp, 2, NULL, 0), 0);
    /* a map at equal scales with markers and phase bands */
    rnd_curve c[] = {{"track", a, b, N, 0, RND_LINE, 0}, {"marks", a, b, 5, 1, RND_MARKS, 2}};
    rnd_axes map = {.title = "map", .xlabel = "east (m)", .ylabel = "north (m)", .equal = 1, .curves = c, .ncurves = 2};
    assert_int_equal(rnd_plot_axes("map.png", 800, 800, &map, 1, NULL, 0), 0);
    rnd_band bands[] = {{0, 5, 1, "SEARCH"}, {5, 20, 2, "TRACK"}};
    rnd_curve tc[] = {{"azimuth", t, a, N, 0, RND_LINE, 0}};
    rnd_axes timed = {.title = "phases", .xlabel = "t (s)", .ylabel = "azimuth (deg)", .curves = tc,
                      .ncurves = 1, .bands = bands, .nbands = 2};
    assert_int_equal(rnd_plot_axes("bands.png", 1200, 600, &timed, 1, NULL, 0), 0);
    const char *files[] = {"panels.png", "bode.png", "map.png", "bands.png"};
    for (int i = 0; i < 4; i++) {
        long ink = edge_ink(files[i], 4);
        printf("  %s: %ld dark pixels in the 4 px border\n", files[i], ink);
        assert_int_equal(ink, 0);
    }
    /* the check can fail: a figure far too narrow for its labels */
    rnd_figure tight = {.title = "a title much too long for a figure two hundred pixels wide", .width = 200, .height = 300};
    assert_int_equal(rnd_plot_panels("clipped.png", &tight, t, N, p, 1, NULL, 0), 0);
    long ink = edge_ink("clipped.png", 4);
    printf("  clipped.png (deliberately): %ld dark pixels in the border\n", ink);
    assert_true(ink > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(panels_bode_and_maps_stay_inside)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
