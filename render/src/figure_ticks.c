/* Tick intervals and labels of a figure's linear axes (figure_ticks.h). */
#include "figure_ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

fig_ticks fig_ticks_for(double lo, double hi)
{
    fig_ticks t = {1.0, 5, 0, 0};
    double span = fabs(hi - lo);
    if (!(span > 0) || !isfinite(span)) return t;
    /* PLplot's pldtik, so that the axes look as they did when PLplot chose */
    double l = log10(span), np = floor(l), frac = l - np, t2;
    if (frac > 0.7781512503) t2 = 2.0, t.nsub = 4;
    else if (frac > 0.4771212549) t2 = 1.0, t.nsub = 5;
    else if (frac > 0.1760912591) t2 = 5.0, t.nsub = 5, np -= 1;
    else t2 = 2.0, t.nsub = 4, np -= 1;
    t.step = t2 * pow(10.0, np);
    double m = fmax(fabs(lo), fabs(hi));
    if (m >= 1e4 || m < 1e-2) t.exponent = 3 * (int)floor(log10(m) / 3.0);
    double s = t.step / pow(10.0, t.exponent);
    t.decimals = (int)fmax(0.0, -floor(log10(s) + 1e-9));
    return t;
}

void fig_tick_text(const fig_ticks *t, double v, char *out, size_t len)
{
    if (!len) return;
    double x = v / pow(10.0, t->exponent);
    /* a tick at zero computed as -1e-17 */
    if (fabs(x) < 1e-9 * t->step / pow(10.0, t->exponent)) x = 0.0;
    snprintf(out, len, "%.*f", t->decimals, x);
    if (out[0] == '-' && strspn(out + 1, "0.") == strlen(out + 1)) memmove(out, out + 1, strlen(out));
}

void fig_label_scaled(const char *label, int e, char *out, size_t len)
{
    if (!len) return;
    if (!label) label = "";
    if (e == 0) {
        snprintf(out, len, "%s", label);
        return;
    }
    char mult[32];
    snprintf(mult, sizeof mult, "×10#u%d#d", e); /* PLplot's superscript escapes */
    size_t n = strlen(label);
    const char *open = n && label[n - 1] == ')' ? strrchr(label, '(') : NULL;
    /* a unit stands apart from the name ("north (m)"); "p(L1)" is a name with an argument */
    if (open && open != label && open[-1] != ' ') open = NULL;
    if (open) /* "(unit)" -> "(x10^e unit)" */
        snprintf(out, len, "%.*s%s %s", (int)(open - label + 1), label, mult, open + 1);
    else if (n)
        snprintf(out, len, "%s (%s)", label, mult);
    else
        snprintf(out, len, "(%s)", mult);
}
