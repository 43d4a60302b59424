/* The result writers of render/: CSV tables read back bit for bit, a figure is a PNG of the
 * requested size, and bad paths give errors that name the file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/csv.h"
#include "render/plot.h"

static void csv_round_trips(void **st)
{
    (void)st;
    const char *names[] = {"t", "x", "y"};
    char err[256];
    rnd_csv *c = rnd_csv_open("table.csv", names, 3, err, sizeof err);
    assert_non_null(c);
    double rows[3][3] = {{0.0, 1.0 / 3.0, -2.5e-300}, {0.1, 3.14159265358979323846, 6.02214076e23}, {0.2, NAN, -0.0}};
    for (int i = 0; i < 3; i++) assert_int_equal(rnd_csv_row(c, rows[i]), 0);
    assert_int_equal(rnd_csv_close(c), 0);
    FILE *f = fopen("table.csv", "r");
    char line[512];
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "t,x,y\n");
    for (int i = 0; i < 3; i++) {
        assert_non_null(fgets(line, sizeof line, f));
        double v[3];
        char *p = line;
        int empty[3];
        for (int k = 0; k < 3; k++) { /* an empty field is an undefined value */
            empty[k] = *p == ',' || *p == '\n';
            v[k] = empty[k] ? NAN : strtod(p, &p);
            if (*p == ',') p++;
        }
        for (int k = 0; k < 3; k++) {
            assert_int_equal(empty[k], isnan(rows[i][k]) != 0); /* NaN, and only NaN, left empty */
            if (isnan(rows[i][k])) assert_true(isnan(v[k]));
            else assert_memory_equal(&v[k], &rows[i][k], sizeof v[k]); /* %.17g is exact */
        }
    }
    assert_null(fgets(line, sizeof line, f));
    fclose(f);
    assert_null(rnd_csv_open("no/such/dir/table.csv", names, 3, err, sizeof err));
    assert_non_null(strstr(err, "no/such/dir/table.csv"));
    assert_int_equal(rnd_csv_close(NULL), 0);
}

/* Width and height of a PNG as its header (IHDR) gives them, read by libpng. */
static void png_size(const char *path, unsigned *w, unsigned *h)
{
    png_image img;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_file(&img, path));
    *w = img.width;
    *h = img.height;
    png_image_free(&img);
}

static void figure_is_a_png_of_the_asked_size(void **st)
{
    (void)st;
    enum { N = 400 };
    double x[N], a[N], b[N];
    for (int i = 0; i < N; i++) {
        x[i] = 0.01 * i;
        a[i] = sin(x[i]);
        b[i] = i == 200 ? NAN : 5000.0 + 1e-3 * cos(x[i]); /* a gap, and a tiny variation */
    }
    rnd_series s1[] = {{"sin", a}}, s2[] = {{"altitude", b}};
    rnd_panel panels[] = {{"a", s1, 1}, {"b", s2, 1}};
    rnd_figure fig = {.title = "test", .xlabel = "t (s)", .width = 640, .height = 480};
    char err[256] = "";
    assert_int_equal(rnd_plot_panels("figure.png", &fig, x, N, panels, 2, err, sizeof err), 0);
    unsigned w, h;
    png_size("figure.png", &w, &h);
    assert_int_equal(w, 640);
    assert_int_equal(h, 480);
    /* a curve that varies only at rounding level (a dissipated power of 41.76 W +- 7e-15) is
     * drawn flat. A review saw PLplot spin on such a window from `scansim bg simulate`; the
     * hang did not reproduce here, so this checks the figure is written, not the hang. */
    enum { M = 1001 };
    static double tx[M], flat[M];
    for (int i = 0; i < M; i++) {
        tx[i] = 1e-3 * i;
        flat[i] = 41.76470588235294 + 7e-15 * sin(50.0 * tx[i]);
    }
    static double zero[M], twenty[M];
    for (int i = 0; i < M; i++) twenty[i] = 20.0;
    rnd_series s3[] = {{"P", flat}}, s4[] = {{"E", zero}}, s5[] = {{"Q", twenty}};
    rnd_panel three[] = {{"P (W)", s3, 1}, {"E (J)", s4, 1}, {"Q (W)", s5, 1}};
    rnd_figure deflt = {.title = "flat", .xlabel = "t (s)"}; /* default size, as bg simulate */
    assert_int_equal(rnd_plot_panels("flat.png", &deflt, tx, M, three, 3, err, sizeof err), 0);
    /* the default size of render/plot.h: 1000 wide, 260 per panel + 80 high */
    png_size("flat.png", &w, &h);
    assert_int_equal(w, 1000);
    assert_int_equal(h, 3 * 260 + 80);
    assert_true(rnd_plot_panels("no/such/dir/f.png", &fig, x, N, panels, 2, err, sizeof err) < 0);
    assert_non_null(strstr(err, "no/such/dir/f.png"));
    assert_true(rnd_plot_panels("f.png", &fig, x, 1, panels, 2, err, sizeof err) < 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(csv_round_trips),
        cmocka_unit_test(figure_is_a_png_of_the_asked_size),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
