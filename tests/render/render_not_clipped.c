/* Every kind of plot the project draws keeps its text and curves inside the image: a label,
 * legend entry or tick number cut off at an edge leaves dark pixels in the image's outer
 * margin, so the test renders each kind with long labels and asserts that a band of 4 pixels
 * along all four edges is background only (an image with ink at its edge shows that the check
 * can fail). A y label longer than its panel stays beside its panel; the legend of a long
 * bond-graph output (bg.png's) stays in the image; and an axis whose numbers need a power of
 * ten shows it where it can be read: the figure of a track 27 km long in metres is, pixel for
 * pixel, the figure of the same track in thousands of metres labelled "(x10^3 m)" by hand
 * (PLplot's own "(x10^4)" went over the title, under the next panel or off the page). */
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
#include "render_test_util.h"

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

/* Write a grey image (w x h, one byte a pixel) as path. */
static void write_grey(const char *path, const unsigned char *px, int w, int h)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = (png_uint_32)w;
    img.height = (png_uint_32)h;
    img.format = PNG_FORMAT_GRAY;
    assert_true(png_image_write_to_file(&img, path, 0, px, 0, NULL));
}

/* The number of pixels that differ between two RGB PNGs of one size. */
static long differing_pixels(const char *p, const char *q)
{
    rgb_image u, v;
    assert_int_equal(read_png_rgb(p, &u), 0);
    assert_int_equal(read_png_rgb(q, &v), 0);
    assert_int_equal(u.w, v.w);
    assert_int_equal(u.h, v.h);
    long n = 0;
    for (int y = 0; y < u.h; y++)
        for (int x = 0; x < u.w; x++) n += memcmp(pixel(&u, x, y), pixel(&v, x, y), 3) != 0;
    free(u.px);
    free(v.px);
    return n;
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
    /* a figure far too narrow for its title and labels: they are shortened */
    rnd_figure tight = {.title = "a title much too long for a figure two hundred pixels wide", .width = 200, .height = 300};
    assert_int_equal(rnd_plot_panels("tight.png", &tight, t, N, p, 1, NULL, 0), 0);
    /* bg.png's form: a panel per output named by its expression, a long one among them */
    const char *expr = "0.5*J*f(Im)^2 + 0.5*La*f(La)^2 + 0.5*(Jm+Jl)*f(Jr)^2";
    rnd_series o1[] = {{"f(La)", a}}, o2[] = {{expr, a}}, o3[] = {{"P_dissipated", a}};
    rnd_panel op[] = {{"f(La)", o1, 1}, {expr, o2, 1}, {"P_dissipated", o3, 1}};
    rnd_figure of = {.title = "dc_motor.yaml", .xlabel = "t (s)"};
    assert_int_equal(rnd_plot_panels("outputs.png", &of, t, N, op, 3, NULL, 0), 0);
    /* six panels, as bg.png of rlc.yaml: PLplot's characters grow with the page (21 px at
     * 1640 px), so fixed margins put the title and the x label over the edges */
    rnd_panel six[6];
    for (int i = 0; i < 6; i++) six[i] = (rnd_panel){"f(La)", o1, 1};
    rnd_figure tall = {.title = "bondgraph/models/rlc.yaml", .xlabel = "t (s)"};
    assert_int_equal(rnd_plot_panels("six.png", &tall, t, N, six, 6, NULL, 0), 0);
    const char *files[] = {"panels.png", "bode.png", "map.png", "bands.png", "tight.png", "outputs.png", "six.png"};
    enum { NFILES = sizeof files / sizeof files[0] };
    long ink[NFILES];
    for (int i = 0; i < NFILES; i++) { /* each reported before any fails */
        ink[i] = edge_ink(files[i], 4);
        printf("  %s: %ld dark pixels in the 4 px border\n", files[i], ink[i]);
    }
    for (int i = 0; i < NFILES; i++) assert_int_equal(ink[i], 0);
    /* the check can fail: an image with ink at its edge */
    unsigned char grey[40 * 30];
    memset(grey, 255, sizeof grey);
    grey[15 * 40 + 1] = 0;
    write_grey("inked.png", grey, 40, 30);
    assert_true(edge_ink("inked.png", 4) > 0);
}

/* The y label of a panel, longer than the panel is high, stays beside its own panel: in the
 * y labels' column (left of the tick numbers) of a bg.png-like figure whose other panels have
 * no y label, there is ink beside the middle panel and nowhere else. */
static void long_y_label_stays_beside_its_panel(void **st)
{
    (void)st;
    fill();
    const char *expr = "0.5*J*f(Im)^2 + 0.5*La*f(La)^2 + 0.5*(Jm+Jl)*f(Jr)^2";
    rnd_series s1[] = {{"x", a}}, s2[] = {{"y", a}}, s3[] = {{"z", a}};
    rnd_panel p[] = {{"", s1, 1}, {expr, s2, 1}, {"", s3, 1}};
    rnd_figure fig = {.title = "outputs", .xlabel = "t (s)"};
    assert_int_equal(rnd_plot_panels("ylabel.png", &fig, t, N, p, 3, NULL, 0), 0);
    int w, h;
    rnd_plot_panels_size(&fig, 3, &w, &h);
    /* the panels' rows as figure.c lays them out: 50 px above, 75 below, 22 between */
    const double ph = (h - 50.0 - 75.0 - 2 * 22.0) / 3;
    const int mid0 = (int)(50.0 + ph + 22.0 - 11.0), mid1 = (int)(50.0 + 2 * ph + 22.0 + 11.0);
    rgb_image img;
    assert_int_equal(read_png_rgb("ylabel.png", &img), 0);
    long inside = 0, outside = 0;
    for (int y = 0; y < img.h; y++)
        for (int x = 0; x < 45; x++) { /* the y labels' column: the numbers end 50 px further */
            const unsigned char *q = pixel(&img, x, y);
            int dark = q[0] < 200 && q[1] < 200 && q[2] < 200;
            if (y >= mid0 && y <= mid1) inside += dark;
            else outside += dark;
        }
    free(img.px);
    printf("  ylabel.png: %ld dark pixels beside the middle panel, %ld beside the others\n", inside, outside);
    assert_true(inside > 100);
    assert_int_equal(outside, 0);
}

/* The height of the title's ink (the first run of rows with dark pixels from the top). */
static int title_height(const char *path)
{
    rgb_image img;
    assert_int_equal(read_png_rgb(path, &img), 0);
    int first = -1, last = -1;
    for (int y = 0; y < img.h && (first < 0 || last == y - 1); y++) {
        int dark = 0;
        for (int x = 0; x < img.w && !dark; x++) {
            const unsigned char *q = pixel(&img, x, y);
            dark = q[0] < 200 && q[1] < 200 && q[2] < 200;
        }
        if (dark && first < 0) first = y;
        if (dark) last = y;
    }
    free(img.px);
    return first < 0 ? 0 : last - first + 1;
}

/* Text keeps its size whatever the number of panels: PLplot's characters grow with the page,
 * and a seven-panel bg.png (1900 px) had 22 px text that cut its y labels; they are held at
 * the size of a three-panel figure's. */
static void text_size_does_not_grow_with_the_panels(void **st)
{
    (void)st;
    fill();
    rnd_series s1[] = {{"P_dissipated", a}};
    rnd_panel p[7];
    for (int i = 0; i < 7; i++) p[i] = (rnd_panel){"P_dissipated (W)", s1, 1};
    rnd_figure fig = {.title = "Hdg title", .xlabel = "t (s)"};
    assert_int_equal(rnd_plot_panels("three.png", &fig, t, N, p, 3, NULL, 0), 0);
    assert_int_equal(rnd_plot_panels("seven.png", &fig, t, N, p, 7, NULL, 0), 0);
    int h3 = title_height("three.png"), h7 = title_height("seven.png");
    printf("  title ink: %d px high with three panels, %d px with seven\n", h3, h7);
    assert_true(h3 > 5);
    assert_true(abs(h7 - h3) <= 1);
}

/* An axis whose numbers PLplot would divide by a power of ten names it in its label: a track
 * 27 km north and 12 km east in metres draws the same pixels as the track in thousands of
 * metres whose labels say "x10^3" already, and a track of 2.7 km stays in plain metres (its
 * numbers are not the 2.7 km track's in thousands). */
static void scaled_axes_name_their_power_of_ten(void **st)
{
    (void)st;
    static double east[N], north[N], east_k[N], north_k[N];
    for (int i = 0; i < N; i++) {
        double s = i / (N - 1.0);
        east[i] = 12000.0 * s * s, north[i] = 27000.0 * sin(1.5 * s);
        east_k[i] = east[i] / 1000.0, north_k[i] = north[i] / 1000.0;
    }
    rnd_curve m[] = {{"aircraft", east, north, N, 0, RND_LINE, 0}};
    rnd_curve k[] = {{"aircraft", east_k, north_k, N, 0, RND_LINE, 0}};
    rnd_axes am = {.title = "track", .xlabel = "east (m)", .ylabel = "north (m)", .equal = 1, .curves = m, .ncurves = 1};
    rnd_axes ak = {.title = "track", .xlabel = "east (×10#u3#d m)", .ylabel = "north (×10#u3#d m)", .equal = 1,
                   .curves = k, .ncurves = 1};
    assert_int_equal(rnd_plot_axes("track_m.png", 800, 800, &am, 1, NULL, 0), 0);
    assert_int_equal(rnd_plot_axes("track_k.png", 800, 800, &ak, 1, NULL, 0), 0);
    long differ = differing_pixels("track_m.png", "track_k.png");
    printf("  track_m.png and track_k.png: %ld pixels differ\n", differ);
    assert_int_equal(differ, 0);
    assert_int_equal(edge_ink("track_m.png", 4), 0);
    /* 2.7 km: metres, not thousands (the same track a tenth the size in thousands differs) */
    for (int i = 0; i < N; i++) east[i] /= 10.0, north[i] /= 10.0, east_k[i] /= 10.0, north_k[i] /= 10.0;
    assert_int_equal(rnd_plot_axes("track_m.png", 800, 800, &am, 1, NULL, 0), 0);
    assert_int_equal(rnd_plot_axes("track_k.png", 800, 800, &ak, 1, NULL, 0), 0);
    assert_true(differing_pixels("track_m.png", "track_k.png") > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(panels_bode_and_maps_stay_inside),
                                       cmocka_unit_test(long_y_label_stays_beside_its_panel),
                                       cmocka_unit_test(text_size_does_not_grow_with_the_panels),
                                       cmocka_unit_test(scaled_axes_name_their_power_of_ten)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
