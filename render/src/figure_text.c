/* Text measured in a PLplot stream of its own (figure_text.h). */
#include "figure_text.h"

#include <stdio.h>
#include <string.h>

/* The meter's page: wide, as PLplot clips what runs off its page (the text's size is set in
 * mm, so the page's size does not change it). */
#define METER_PAGE "4000x400"

int fig_meter_open(fig_meter *m, double chr_def_mm)
{
    memset(m, 0, sizeof *m);
    m->stream = -1;
    m->surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
    m->cr = cairo_create(m->surface);
    if (cairo_status(m->cr) != CAIRO_STATUS_SUCCESS) {
        fig_meter_close(m);
        return -1;
    }
    PLINT current;
    plgstrm(&current);
    plmkstrm(&m->stream);
    plsdev("extcairo");
    plsetopt("geometry", METER_PAGE);
    plinit();
    pl_cmd(PLESC_DEVINIT, m->cr);
    pladv(0);
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    m->def = chr_def_mm;
    m->scale = -1;
    plsstrm(current);
    return 0;
}

double fig_meter_width(fig_meter *m, double scale, const char *s)
{
    if (!s || !s[0] || m->stream < 0) return 0.0;
    PLINT current;
    plgstrm(&current);
    plsstrm(m->stream);
    if (scale != m->scale) plschr(m->def, scale), m->scale = scale;
    /* drawn into a group (a recording of its own, as the target is one) and measured there */
    cairo_push_group(m->cr);
    plptex(0.0, 0.5, 1.0, 0.0, 0.0, s);
    cairo_pattern_t *p = cairo_pop_group(m->cr);
    cairo_surface_t *g = NULL;
    double x0 = 0, y0 = 0, w = 0, h = 0;
    if (cairo_pattern_get_surface(p, &g) == CAIRO_STATUS_SUCCESS &&
        cairo_surface_get_type(g) == CAIRO_SURFACE_TYPE_RECORDING)
        cairo_recording_surface_ink_extents(g, &x0, &y0, &w, &h);
    cairo_pattern_destroy(p);
    plsstrm(current);
    return w;
}

/* The length of s's longest prefix of at most n bytes that ends on a character (UTF-8), not
 * inside a PLplot text escape ("#[0x2022]", "#<...>", a lone '#') and not inside a super- or
 * subscript ("#u3#d": cut before the "#u" if its "#d" is not in the prefix), so that the
 * ellipsis after it is drawn as plain text. */
static size_t cut_at(const char *s, size_t n)
{
    while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80) n--;
    int level = 0;       /* superscript levels up (#u) minus down (#d) */
    size_t opened = 0;   /* where the level last left 0 */
    for (size_t i = 0; i < n;) {
        if (s[i] != '#') {
            i++;
            continue;
        }
        if (i + 1 >= n) { /* a '#' whose escape the cut would split */
            n = i;
            break;
        }
        const char c = s[i + 1];
        if (c == '[' || c == '<') { /* up to its closing bracket, which must be in the prefix */
            const char *close = memchr(s + i, c == '[' ? ']' : '>', n - i);
            if (!close) {
                n = i;
                break;
            }
            i = (size_t)(close - s) + 1;
            continue;
        }
        if ((c == 'u' || c == 'd') && level == 0) opened = i;
        if (c == 'u') level++;
        if (c == 'd') level--;
        i += 2;
    }
    if (level != 0) n = opened;
    while (n > 0 && s[n - 1] == ' ') n--;
    return n;
}

void fig_meter_fit(fig_meter *m, double scale, const char *s, double max_px, char *out, size_t len)
{
    if (!out || !len) return;
    snprintf(out, len, "%s", s ? s : "");
    if (!s || fig_meter_width(m, scale, out) <= max_px) return;
    /* the longest prefix that fits, by bisection over its length in bytes */
    size_t lo = 0, hi = strlen(s);
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2, k = cut_at(s, mid);
        snprintf(out, len, "%.*s…", (int)k, s);
        if (fig_meter_width(m, scale, out) <= max_px) lo = mid;
        else hi = mid;
    }
    size_t k = cut_at(s, lo);
    snprintf(out, len, k ? "%.*s…" : "…", (int)k, s);
}

void fig_meter_close(fig_meter *m)
{
    if (m->stream >= 0) {
        PLINT current;
        plgstrm(&current);
        plsstrm(m->stream);
        plend1();
        plsstrm(current);
        m->stream = -1;
    }
    if (m->cr) cairo_destroy(m->cr);
    if (m->surface) cairo_surface_destroy(m->surface);
    m->cr = NULL;
    m->surface = NULL;
}
