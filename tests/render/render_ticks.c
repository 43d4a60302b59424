/* The numbers of a figure's linear axes (render_test/figure_ticks.h): PLplot's tick interval,
 * the power of ten chosen with it (none for numbers of up to four digits, a multiple of three
 * beyond), the labels written with it, and the multiplier put into the axis label. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <string.h>

#include "render_test/figure_text.h"
#include "render_test/figure_ticks.h"

static void label_at(const fig_ticks *t, double v, const char *want)
{
    char got[64];
    fig_tick_text(t, v, got, sizeof got);
    assert_string_equal(got, want);
}

static void intervals_and_powers(void **st)
{
    (void)st;
    /* a track of 2.7 km in metres (the window padded as figure.c pads it): plain numbers */
    fig_ticks t = fig_ticks_for(-135.0, 2835.0);
    assert_true(t.step == 500.0);
    assert_int_equal(t.exponent, 0);
    label_at(&t, 2500.0, "2500");
    label_at(&t, -0.0, "0");
    /* 27 km in metres: thousands, named in the label */
    t = fig_ticks_for(-1350.0, 28350.0);
    assert_true(t.step == 5000.0);
    assert_int_equal(t.exponent, 3);
    label_at(&t, 25000.0, "25");
    /* halves: one decimal in every label */
    t = fig_ticks_for(-0.1, 2.3);
    assert_true(t.step == 0.5);
    assert_int_equal(t.decimals, 1);
    label_at(&t, 2.0, "2.0");
    label_at(&t, -1e-17, "0.0"); /* a zero computed a hair below */
    /* small values: millionths, four-digit values still plain */
    t = fig_ticks_for(0.0, 5e-4);
    assert_int_equal(t.exponent, -6);
    label_at(&t, 4e-4, "400");
    assert_int_equal(fig_ticks_for(-9000.0, 9000.0).exponent, 0);
    assert_int_equal(fig_ticks_for(0.0, 0.02).exponent, 0);
    assert_int_equal(fig_ticks_for(0.0, 0.005).exponent, -3);
}

static void multiplier_in_the_label(void **st)
{
    (void)st;
    char out[128];
    fig_label_scaled("north (m)", 3, out, sizeof out);
    assert_string_equal(out, "north (×10#u3#d m)");
    fig_label_scaled("mh - mh2 (deg)", -3, out, sizeof out);
    assert_string_equal(out, "mh - mh2 (×10#u-3#d deg)");
    fig_label_scaled("E_stored", 6, out, sizeof out);
    assert_string_equal(out, "E_stored (×10#u6#d)");
    fig_label_scaled("p(L1)", -3, out, sizeof out); /* a bond graph's output: no unit in it */
    assert_string_equal(out, "p(L1) (×10#u-3#d)");
    fig_label_scaled("(m)", 3, out, sizeof out);
    assert_string_equal(out, "(×10#u3#d m)");
    fig_label_scaled(NULL, 3, out, sizeof out);
    assert_string_equal(out, "(×10#u3#d)");
    fig_label_scaled("north (m)", 0, out, sizeof out);
    assert_string_equal(out, "north (m)");
}

/* A label shortened to fit is cut before an escape it would split and before a superscript
 * whose end it would lose: the ellipsis is plain text, never "#[0x20…" or a raised "…". */
static void shortened_labels_keep_their_escapes_whole(void **st)
{
    (void)st;
    fig_meter m;
    assert_int_equal(fig_meter_open(&m, 4.0), 0);
    const char *scaled = "north distance (×10#u3#d m)", *glyph = "marker #[0x2022] at the top";
    char out[128];
    const double full_s = fig_meter_width(&m, 0.8, scaled), full_g = fig_meter_width(&m, 0.8, glyph);
    assert_true(full_s > 0 && full_g > 0);
    int cuts = 0;
    for (double f = 0.05; f < 1.0; f += 0.01) {
        fig_meter_fit(&m, 0.8, scaled, f * full_s, out, sizeof out);
        const char *up = strstr(out, "#u");
        if (up) assert_non_null(strstr(up, "#d")); /* a superscript is closed before the cut */
        fig_meter_fit(&m, 0.8, glyph, f * full_g, out, sizeof out);
        const char *esc = strstr(out, "#[");
        if (esc) assert_non_null(strchr(esc, ']'));
        size_t n = strlen(out);
        assert_false(n >= 4 && out[n - 4] == '#'); /* no lone '#' before the "…" (3 bytes) */
        cuts += strstr(out, "…") != NULL;
    }
    assert_true(cuts > 50); /* most widths did cut */
    fig_meter_close(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(intervals_and_powers),
                                       cmocka_unit_test(multiplier_in_the_label),
                                       cmocka_unit_test(shortened_labels_keep_their_escapes_whole)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
