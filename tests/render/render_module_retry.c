/* A failed loading of a render/ module is kept only when it lasts (render/src/module_open.h,
 * render/draw.h): the drawing module refused with too many open files (RLIMIT_NOFILE at 0, so
 * that dlopen cannot open it), directly and on the preload thread, says why and where, and loads
 * once files can be opened again, by a preload started again; the loader tells lasting failures
 * (no such module, no entry, not this build) from one that may pass. ThreadSanitizer runs it
 * (label tsan): the preload thread and this one load in turn. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

#include "render/draw.h"
#include "render/figure.h"
#include "render_test/module_open.h"

static struct rlimit saved;

static void no_files(void)
{
    assert_int_equal(getrlimit(RLIMIT_NOFILE, &saved), 0);
    struct rlimit none = saved;
    none.rlim_cur = 0;
    assert_int_equal(setrlimit(RLIMIT_NOFILE, &none), 0);
}

static void files_again(void)
{
    assert_int_equal(setrlimit(RLIMIT_NOFILE, &saved), 0);
}

/* err says the drawing module could not be opened, where it is, and why (too many files). */
static void assert_too_many_files(const char *err)
{
    assert_non_null(strstr(err, "the drawing module libscansim_render_draw.so: "));
    assert_non_null(strstr(err, "/lib/scansim/libscansim_render_draw.so")); /* the path tried */
    assert_non_null(strstr(err, strerror(EMFILE)));
}

/* Runs first: the drawing module is not loaded yet in this process. */
static void draw_module_retried(void **st)
{
    (void)st;
    char err[2300] = "";
    no_files();
    int rc = rnd_draw_available(err, sizeof err); /* loaded on this thread */
    files_again();
    assert_int_equal(rc, -1);
    assert_too_many_files(err);

    no_files();
    rnd_draw_preload(); /* a preload after the failure: started again, fails again */
    rnd_draw_preload_wait();
    err[0] = '\0';
    rc = rnd_draw_available(err, sizeof err);
    files_again();
    assert_int_equal(rc, -1);
    assert_too_many_files(err);

    rnd_draw_preload(); /* started again: loads it */
    rnd_canvas *canvas = rnd_canvas_create(); /* waits for the preload's loading */
    assert_non_null(canvas);
    rnd_canvas_destroy(canvas);
    rnd_draw_preload_wait();
    assert_int_equal(rnd_draw_available(err, sizeof err), 0);
}

static int accept_any(const void *table)
{
    (void)table;
    return 1;
}

static int accept_none(const void *table)
{
    (void)table;
    return 0;
}

/* The loader's verdicts on failures, and their messages. */
static void failures_told_apart(void **st)
{
    (void)st;
    const char *const rel[] = {"/lib"};
    char why[1600];
    int lasting = -1;
    /* absent: lasting, every path named */
    assert_null(rnd_module_open(SCANSIM_BINARY_DIR, rel, 1, "libnone.so", "entry", accept_any, "thing",
                                why, sizeof why, &lasting));
    assert_int_equal(lasting, 1);
    assert_non_null(strstr(why, "not found; looked for " SCANSIM_BINARY_DIR "/lib/scansim/libnone.so"));
    /* no such entry, or a table refused (another build's): lasting */
    lasting = -1;
    assert_null(rnd_module_open(SCANSIM_BINARY_DIR, rel, 1, "libscansim_render_draw.so", "no_entry",
                                accept_any, "thing", why, sizeof why, &lasting));
    assert_int_equal(lasting, 1);
    assert_non_null(strstr(why, "libscansim_render_draw.so: not the thing of this build"));
    lasting = -1;
    assert_null(rnd_module_open(SCANSIM_BINARY_DIR, rel, 1, "libscansim_render_draw.so",
                                "scansim_render_draw_entry", accept_none, "thing", why, sizeof why,
                                &lasting));
    assert_int_equal(lasting, 1);
    /* a module not loaded yet, no files to open it with: may pass */
    lasting = -1;
    no_files();
    const void *t = rnd_module_open(SCANSIM_BINARY_DIR, rel, 1, "libscansim_render_gl.so",
                                    "rnd_gl_module_api", accept_any, "thing", why, sizeof why,
                                    &lasting);
    files_again();
    assert_null(t);
    assert_int_equal(lasting, 0);
    assert_non_null(strstr(why, SCANSIM_BINARY_DIR "/lib/scansim/libscansim_render_gl.so"));
    assert_non_null(strstr(why, strerror(EMFILE)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(draw_module_retried),
        cmocka_unit_test(failures_told_apart),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
