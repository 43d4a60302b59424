/* The numbers on a figure's linear axes, formatted by render/ rather than by PLplot
 * (figure.c): PLplot divides the tick labels of a wide or a small range by a power of ten and
 * writes its "(x10^n)" where the layout may hide it (over the title, under the next panel, off
 * the page), so a track of 2700 m read "0 1 2 3 (m)". Here the multiplier is chosen with the
 * ticks and written into the axis label, where it shows. Pure functions. Private to render/. */
#ifndef SCANSIM_RENDER_FIGURE_TICKS_H
#define SCANSIM_RENDER_FIGURE_TICKS_H

#include <stddef.h>

typedef struct fig_ticks {
    double step;  /* the interval between numbered ticks */
    int nsub;     /* minor intervals per step */
    int exponent; /* the labels show value / 10^exponent (a multiple of 3, 0 for most axes) */
    int decimals; /* digits after the point in every label */
} fig_ticks;

/* The ticks of an axis over [lo, hi] (lo < hi): PLplot's own interval (its pldtik: 1, 2 or 5
 * times a power of ten, three to seven ticks), and an exponent of 0 while the largest |value|
 * is in [0.01, 10000) (labels of at most four digits before the point), else the multiple of
 * three that brings it to [1, 1000). */
fig_ticks fig_ticks_for(double lo, double hi);

/* The label of the tick at v, in len bytes ("-0" written "0"). */
void fig_tick_text(const fig_ticks *t, double v, char *out, size_t len);

/* label with the multiplier of exponent e (PLplot text): inside its last parentheses when it
 * ends with a unit in them after a space ("north (m)" -> "north (×10^3 m)"), else appended
 * ("count (×10^3)", "p(L1) (×10^-3)": a name's own parentheses are not a unit); the label
 * itself for e == 0. */
void fig_label_scaled(const char *label, int e, char *out, size_t len);

#endif
