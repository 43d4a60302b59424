/* A canvas whose pages were prepared on its thread (render/figure.h, rnd_canvas_prepare; issue
 * 15) gives the same pixels as figures drawn each on an image of its own, whichever thread comes
 * to a page first: the preparation done before the figure takes the page, the figure taking the
 * page before the preparation came to it, and the figure waiting while the page is made. Each
 * order is forced through the canvas's test hook (render_test/canvas_hook.h; this test links the
 * drawing code itself to reach it) and checked in the log of the points each thread passed. The
 * pages are prepared of the exact size, of a larger size (a smaller figure on them) and too
 * small (the figure gets new memory), and the first is drawn on twice (cleared again). A canvas
 * prepared again gives the same pixels again; one prepared and destroyed without a figure joins
 * its thread. `make test-tsan` runs it under ThreadSanitizer (label tsan). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "figure_test_util.h"
#include "render/plot.h"
#include "render_test/canvas_hook.h"

enum { N = 500 };
static double x[N], a[N], b[N];

/* the sizes drawn, and the sizes the pages are prepared for: exact, larger, smaller; figure k
 * goes on page k % 3 of a new canvas */
static const int w[4] = {640, 500, 700, 640}, h[4] = {480, 300, 520, 480};
static const int pw[3] = {640, 800, 300}, ph[3] = {480, 600, 200};

static void draw(rnd_canvas *canvas, int k, const char *path)
{
    draw_test_figure(x, a, b, N, canvas, k, w[k], h[k], path);
}

/* ---- the hook: a log of the points passed, and the order forced */

enum order {
    FREE,          /* nothing held */
    TAKEN_FIRST,   /* the preparing thread held at a page until a figure has taken it */
    WAIT_FOR_BUSY  /* the preparing thread held with a page marked busy until a figure waits */
};
static pthread_mutex_t log_mu = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t log_cv = PTHREAD_COND_INITIALIZER;
static struct { enum rnd_canvas_point point; int page; } events[64];
static int nevents;
static enum order order;

/* Under log_mu: the index of the first event of point on page, or -1. */
static int first(enum rnd_canvas_point point, int page)
{
    for (int i = 0; i < nevents; i++)
        if (events[i].point == point && events[i].page == page) return i;
    return -1;
}

/* The first claim of page (a figure taking it), or -1. */
static int first_claim(int page)
{
    for (int i = 0; i < nevents; i++)
        if (events[i].page == page && events[i].point >= RND_CLAIM_TAKEN) return i;
    return -1;
}

static void on_point(enum rnd_canvas_point point, int page)
{
    pthread_mutex_lock(&log_mu);
    if (nevents < (int)(sizeof events / sizeof events[0]))
        events[nevents].point = point, events[nevents].page = page, nevents++;
    pthread_cond_broadcast(&log_cv);
    if (point == RND_PREP_BEGIN && order == TAKEN_FIRST)
        while (first(RND_CLAIM_TAKEN, page) < 0) pthread_cond_wait(&log_cv, &log_mu);
    if (point == RND_PREP_BUSY && order == WAIT_FOR_BUSY)
        while (first(RND_CLAIM_WAIT, page) < 0) pthread_cond_wait(&log_cv, &log_mu);
    pthread_mutex_unlock(&log_mu);
}

static void wait_for(enum rnd_canvas_point point, int page)
{
    pthread_mutex_lock(&log_mu);
    while (first(point, page) < 0) pthread_cond_wait(&log_cv, &log_mu);
    pthread_mutex_unlock(&log_mu);
}

/* Four figures on a canvas prepared for three, in the order o, as prefix<k>.png, each with the
 * pixels of alone<k>.png. The log is left for the caller to check (the threads are joined). */
static void draw_prepared(enum order o, const char *prefix)
{
    nevents = 0;
    order = o;
    rnd_canvas_hook = on_point;
    rnd_canvas *canvas = rnd_canvas_create();
    assert_non_null(canvas);
    assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
    if (o == FREE) /* the preparation done first */
        for (int p = 0; p < 3; p++) wait_for(RND_PREP_DONE, p);
    for (int k = 0; k < 4; k++) {
        /* the preparing thread held at the page: before making it, or while */
        if (o == TAKEN_FIRST && k < 3) wait_for(RND_PREP_BEGIN, k);
        if (o == WAIT_FOR_BUSY && k < 3) wait_for(RND_PREP_BUSY, k);
        char path[64];
        snprintf(path, sizeof path, "%s%d.png", prefix, k);
        draw(canvas, k, path);
    }
    char err[256] = "";
    assert_int_equal(rnd_canvas_finish(canvas, err, sizeof err), 0);
    rnd_canvas_destroy(canvas);
    rnd_canvas_hook = NULL;
    for (int k = 0; k < 4; k++) {
        char p[64], q[64];
        snprintf(p, sizeof p, "alone%d.png", k);
        snprintf(q, sizeof q, "%s%d.png", prefix, k);
        assert_same_pixels(p, q);
    }
}

static int setup(void **st)
{
    (void)st;
    for (int i = 0; i < N; i++) {
        x[i] = 0.02 * i;
        a[i] = sin(x[i]);
        b[i] = 0.5 * cos(3.0 * x[i]);
    }
    for (int k = 0; k < 4; k++) {
        char path[64];
        snprintf(path, sizeof path, "alone%d.png", k);
        draw(NULL, k, path);
    }
    return 0;
}

/* Each page made before its figure takes it: the figure finds it ready. */
static void prepared_before_drawn(void **st)
{
    (void)st;
    draw_prepared(FREE, "prepared");
    for (int p = 0; p < 3; p++) {
        int c = first_claim(p);
        assert_true(c >= 0);
        assert_int_equal(events[c].point, RND_CLAIM_READY);
        assert_true(first(RND_PREP_DONE, p) >= 0 && first(RND_PREP_DONE, p) < c);
    }
}

/* Each page taken by its figure while the preparing thread is held before it: the thread
 * leaves it, the figure makes it. */
static void taken_before_prepared(void **st)
{
    (void)st;
    draw_prepared(TAKEN_FIRST, "taken");
    for (int p = 0; p < 3; p++) {
        int c = first_claim(p);
        assert_true(c >= 0);
        assert_int_equal(events[c].point, RND_CLAIM_TAKEN);
        assert_true(first(RND_PREP_BEGIN, p) >= 0 && first(RND_PREP_BEGIN, p) < c);
        assert_true(first(RND_PREP_SKIPPED, p) > c);
        assert_int_equal(first(RND_PREP_BUSY, p), -1);
    }
}

/* Each page's figure comes while the page is being made: it waits until it is made. */
static void drawn_while_prepared(void **st)
{
    (void)st;
    draw_prepared(WAIT_FOR_BUSY, "waited");
    for (int p = 0; p < 3; p++) {
        int c = first_claim(p);
        assert_true(c >= 0);
        assert_int_equal(events[c].point, RND_CLAIM_WAIT);
        assert_true(first(RND_PREP_BUSY, p) >= 0 && first(RND_PREP_BUSY, p) < c);
        assert_true(first(RND_PREP_DONE, p) > c);
    }
}

/* Prepared again once its figures are written: the same pixels again; prepared and destroyed
 * with no figure drawn: the thread is joined, nothing leaks. */
static void prepared_again_and_unused(void **st)
{
    (void)st;
    rnd_canvas *canvas = rnd_canvas_create();
    assert_non_null(canvas);
    char err[256] = "";
    for (int round = 0; round < 2; round++) {
        assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
        draw(canvas, 0, round ? "again0.png" : "first0.png");
        assert_int_equal(rnd_canvas_finish(canvas, err, sizeof err), 0);
    }
    rnd_canvas_destroy(canvas);
    assert_same_pixels("alone0.png", "again0.png");

    canvas = rnd_canvas_create();
    assert_non_null(canvas);
    assert_int_equal(rnd_canvas_prepare(canvas, pw, ph, 3), 0);
    rnd_canvas_destroy(canvas);
    assert_int_equal(rnd_canvas_prepare(NULL, pw, ph, 3), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(prepared_before_drawn),
        cmocka_unit_test(taken_before_prepared),
        cmocka_unit_test(drawn_while_prepared),
        cmocka_unit_test(prepared_again_and_unused),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
