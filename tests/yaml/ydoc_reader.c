/* The shared YAML reader (yaml/ydoc.h): every error reaches the caller's sink with its kind,
 * file, line and key, the call returns the sink's status, and the typed reads follow the rules
 * the header states. The expected lines are counted by hand in the texts below. */
#define _POSIX_C_SOURCE 200809L /* mkstemp, fdopen */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "yaml/ydoc.h"

/* A sink that keeps the last error and returns a status no code of the reader uses. */
enum { SINK_STATUS = -42 };
typedef struct last_error {
    int calls;
    ydoc_kind kind;
    char file[256], key[256], message[512];
    int line, key_null;
} last_error;

static int keep(void *ctx, const ydoc_error *e)
{
    last_error *l = ctx;
    l->calls++;
    l->kind = e->kind;
    l->line = e->line;
    l->key_null = e->key == NULL;
    snprintf(l->file, sizeof l->file, "%s", e->file);
    snprintf(l->key, sizeof l->key, "%s", e->key ? e->key : "");
    snprintf(l->message, sizeof l->message, "%s", e->message);
    return SINK_STATUS;
}

static int load(ydoc *d, const char *text, last_error *l)
{
    memset(l, 0, sizeof *l);
    return ydoc_load_buffer(d, "t.yaml", text, strlen(text), (ydoc_sink){keep, l});
}

static void syntax_error_reaches_the_sink_with_its_line(void **st)
{
    (void)st;
    ydoc d;
    last_error l;
    /* line 2 holds a second ':' in a plain scalar's place */
    assert_int_equal(load(&d, "a: 1\nb: c: d\n", &l), SINK_STATUS);
    assert_int_equal(l.calls, 1);
    assert_int_equal(l.kind, YDOC_ERR_PARSE);
    assert_string_equal(l.file, "t.yaml");
    assert_int_equal(l.line, 2);
    assert_true(l.key_null);
    assert_string_equal(l.message, "YAML syntax: mapping values are not allowed in this context");
    assert_null(ydoc_root(&d));
    ydoc_free(&d);
    ydoc_free(&d); /* twice, and on NULL: both safe */
    ydoc_free(NULL);
}

static void files_that_cannot_be_read(void **st)
{
    (void)st;
    ydoc d;
    last_error l = {0};
    assert_int_equal(ydoc_load_file(&d, "no/such/file.yaml", (ydoc_sink){keep, &l}), SINK_STATUS);
    assert_int_equal(l.kind, YDOC_ERR_IO);
    assert_int_equal(l.line, 0);
    assert_string_equal(l.message, "cannot open: No such file or directory");
    ydoc_free(&d);
    memset(&l, 0, sizeof l);
    assert_int_equal(ydoc_load_file(&d, ".", (ydoc_sink){keep, &l}), SINK_STATUS);
    assert_int_equal(l.kind, YDOC_ERR_IO);
    assert_string_equal(l.message, "cannot read: is a directory");
    ydoc_free(&d);
    /* without a sink the error is dropped and the call still fails */
    assert_int_equal(ydoc_load_file(&d, "no/such/file.yaml", (ydoc_sink){NULL, NULL}), -1);
    ydoc_free(&d);
}

static void an_empty_document_loads_without_a_root(void **st)
{
    (void)st;
    ydoc d;
    last_error l;
    assert_int_equal(load(&d, "", &l), 0);
    assert_int_equal(l.calls, 0);
    assert_null(ydoc_root(&d));
    ydoc_free(&d);
}

static const char *const text = "x: 1.5\n"       /* line 1 */
                                "y: '2'\n"       /* line 2 */
                                "z: [1, 2, 3]\n" /* line 3 */
                                "flag: true\n"   /* line 4 */
                                "name: abc\n"    /* line 5 */
                                "w: [1, two]\n"  /* line 6 */
                                "x2: 7\n"        /* line 7 */
                                "big: 1e999\n";  /* line 8 */

/* The document of text with its sink, loaded before each test that reads it. */
typedef struct loaded {
    ydoc d;
    last_error l;
} loaded;

static int load_text(void **st)
{
    loaded *t = calloc(1, sizeof *t);
    *st = t;
    return t && load(&t->d, text, &t->l) == 0 && ydoc_root(&t->d) ? 0 : -1;
}

static int free_text(void **st)
{
    loaded *t = *st;
    if (t) ydoc_free(&t->d);
    free(t);
    return 0;
}

static void nodes_and_their_lines(void **st)
{
    ydoc *d = &((loaded *)*st)->d;
    yaml_node_t *root = ydoc_root(d);
    assert_int_equal(ydoc_line(root), 1);
    assert_int_equal(ydoc_line(ydoc_get(d, root, "flag")), 4);
    assert_string_equal(ydoc_text(ydoc_get(d, root, "x")), "1.5");
    assert_null(ydoc_get(d, root, "missing"));
    assert_null(ydoc_get(d, ydoc_get(d, root, "x"), "x")); /* a scalar has no keys */
    yaml_node_t *z = ydoc_get(d, root, "z");
    assert_int_equal(ydoc_seq_len(z), 3);
    assert_string_equal(ydoc_text(ydoc_seq_item(d, z, 2)), "3");
    assert_null(ydoc_seq_item(d, z, 3));
    assert_null(ydoc_seq_item(d, z, -1));
    assert_int_equal(ydoc_seq_len(root), -1);
    assert_null(ydoc_text(z));
    assert_int_equal(ydoc_line(NULL), 0);
}

static void typed_reads_and_their_errors(void **st)
{
    ydoc *d = &((loaded *)*st)->d;
    const last_error *l = &((loaded *)*st)->l;
    yaml_node_t *root = ydoc_root(d);
    double v = 0, vec[3] = {0};
    int b = -1;
    assert_int_equal(ydoc_number(d, ydoc_get(d, root, "x"), "x", &v), 0);
    assert_true(v == 1.5);
    /* a quoted scalar is a string in YAML */
    assert_int_equal(ydoc_number(d, ydoc_get(d, root, "y"), "y", &v), SINK_STATUS);
    assert_int_equal(l->kind, YDOC_ERR_INPUT);
    assert_int_equal(l->line, 2);
    assert_string_equal(l->key, "y");
    assert_string_equal(l->message, "expected a number, got the quoted text '2' (write a number without quotes)");
    assert_int_equal(ydoc_number(d, ydoc_get(d, root, "big"), "big", &v), SINK_STATUS);
    assert_int_equal(l->line, 8);
    assert_string_equal(l->message, "expected a finite number, got '1e999'");
    assert_int_equal(ydoc_vector(d, ydoc_get(d, root, "z"), "z", vec, 3), 0);
    assert_true(vec[0] == 1 && vec[1] == 2 && vec[2] == 3);
    assert_int_equal(ydoc_vector(d, ydoc_get(d, root, "z"), "z", vec, 2), SINK_STATUS);
    assert_string_equal(l->message, "expected a list of 2 numbers");
    assert_int_equal(ydoc_vector(d, ydoc_get(d, root, "w"), "w", vec, 2), SINK_STATUS);
    assert_string_equal(l->key, "w[1]");
    assert_int_equal(l->line, 6);
    assert_int_equal(ydoc_bool(d, ydoc_get(d, root, "flag"), "flag", &b), 0);
    assert_int_equal(b, 1);
    assert_int_equal(ydoc_bool(d, ydoc_get(d, root, "name"), "name", &b), SINK_STATUS);
    assert_string_equal(l->message, "expected true or false");
    /* YAML 1.1's 1 is a number in the core schema, not a boolean */
    assert_int_equal(ydoc_bool(d, ydoc_seq_item(d, ydoc_get(d, root, "z"), 0), "z[0]", &b),
                     SINK_STATUS);
    assert_string_equal(l->key, "z[0]");
    assert_int_equal(l->line, 3);
    assert_string_equal(ydoc_string(d, ydoc_get(d, root, "name"), "name"), "abc");
    assert_null(ydoc_string(d, ydoc_get(d, root, "z"), "z"));
    assert_string_equal(l->message, "expected a string");
    assert_int_equal(l->line, 3);
}

/* A key given twice in one mapping fails the load at the second, naming the first's line and
 * the key's dotted path, at any depth; equal keys in different mappings, and one node reached
 * twice through an alias, are not repeats. */
static void repeated_keys_fail_the_load(void **st)
{
    (void)st;
    ydoc d;
    last_error l;
    assert_int_equal(load(&d, "until: 1.2\nuntil: 0.5\n", &l), SINK_STATUS);
    assert_int_equal(l.calls, 1);
    assert_int_equal(l.kind, YDOC_ERR_INPUT);
    assert_int_equal(l.line, 2);
    assert_string_equal(l.key, "until");
    assert_string_equal(l.message, "key given twice (first at line 1): keep one");
    assert_null(ydoc_root(&d)); /* a failed load holds no document */
    ydoc_free(&d);
    assert_int_equal(load(&d, "solver:\n  rtol: 1e-6\n  atol: 1e-8\n  rtol: 1e-3\n", &l), SINK_STATUS);
    assert_int_equal(l.line, 4);
    assert_string_equal(l.key, "solver.rtol");
    assert_non_null(strstr(l.message, "first at line 2"));
    ydoc_free(&d);
    assert_int_equal(load(&d, "d:\n  steps:\n    - {t: 0, angle_deg: 1}\n"
                              "    - {t: 0.05, angle_deg: 5, angle_deg: 7}\n", &l), SINK_STATUS);
    assert_int_equal(l.line, 4);
    assert_string_equal(l.key, "d.steps[1].angle_deg");
    ydoc_free(&d);
    /* not repeats: the same key in sibling mappings, an alias to one mapping used twice */
    assert_int_equal(load(&d, "a: {k: 1}\nb: {k: 2}\nc: &m {k: 3}\ne: [*m, *m]\n", &l), 0);
    assert_int_equal(l.calls, 0);
    ydoc_free(&d);
}

/* Booleans are YAML 1.2 core's: true/True/TRUE, false/False/FALSE, plain; YAML 1.1's yes/no/
 * on/off, numbers, other capitalisations and quoted text are not. */
static void booleans_are_the_core_schemas(void **st)
{
    (void)st;
    ydoc d;
    last_error l;
    assert_int_equal(load(&d, "[true, True, TRUE, false, False, FALSE, yes, On, no, 1, tRue, 'true']\n", &l), 0);
    yaml_node_t *seq = ydoc_root(&d);
    for (int i = 0; i < 12; i++) {
        int b = -1;
        int rc = ydoc_bool(&d, ydoc_seq_item(&d, seq, i), "b", &b);
        if (i < 6) {
            assert_int_equal(rc, 0);
            assert_int_equal(b, i < 3);
        } else {
            assert_int_equal(rc, SINK_STATUS);
            assert_int_equal(b, -1);
            assert_string_equal(l.message, "expected true or false");
        }
    }
    ydoc_free(&d);
}

static void plain_number_text(void **st)
{
    (void)st;
    double v = -1;
    assert_int_equal(ydoc_parse_number("2.5  ", &v), 0); /* trailing spaces */
    assert_true(v == 2.5);
    v = -1;
    assert_int_equal(ydoc_parse_number("2.5x", &v), -1);
    assert_int_equal(ydoc_parse_number("", &v), -1);
    assert_int_equal(ydoc_parse_number("   ", &v), -1); /* spaces only: no number, not 0 */
    assert_int_equal(ydoc_parse_number("inf", &v), -1);
    assert_int_equal(ydoc_parse_number("nan", &v), -1);
    assert_true(v == -1); /* unchanged by a failure */
}

static void keys_outside_the_list_are_named(void **st)
{
    (void)st;
    ydoc d;
    last_error l;
    assert_int_equal(load(&d, "top:\n  a: 1\n  c: 2\n", &l), 0);
    yaml_node_t *top = ydoc_get(&d, ydoc_root(&d), "top");
    static const char *const ab[] = {"a", "b", NULL}, *const ac[] = {"a", "c", NULL};
    assert_int_equal(ydoc_check_keys(&d, top, "top", ac), 0);
    assert_int_equal(ydoc_check_keys(&d, top, "top", ab), SINK_STATUS);
    assert_int_equal(l.line, 3);
    assert_string_equal(l.key, "top.c");
    assert_string_equal(l.message, "unknown key (expected one of: a, b)");
    assert_int_equal(ydoc_check_keys(&d, ydoc_root(&d), "", ab), SINK_STATUS);
    assert_string_equal(l.key, "top"); /* no leading '.' at the top level */
    assert_int_equal(ydoc_check_keys(&d, ydoc_get(&d, top, "a"), "top.a", ab), SINK_STATUS);
    assert_string_equal(l.message, "must be a mapping of keys");
    assert_int_equal(ydoc_expect_map(&d, top, "top"), 0);
    assert_int_equal(ydoc_expect_map(&d, ydoc_get(&d, top, "a"), "top.a"), SINK_STATUS);
    assert_string_equal(l.message, "expected a mapping of keys");
    assert_int_equal(l.line, 2);
    /* a caller's own error, at a node or at a line, with the kind it chooses */
    assert_int_equal(ydoc_fail(&d, top, YDOC_ERR_RANGE, "top", "must be > %d", 0), SINK_STATUS);
    assert_int_equal(l.kind, YDOC_ERR_RANGE);
    assert_int_equal(l.line, 2); /* a block mapping starts at its first key */
    assert_string_equal(l.message, "must be > 0");
    assert_int_equal(ydoc_fail_line(&d, 0, YDOC_ERR_NOMEM, NULL, "out of memory"), SINK_STATUS);
    assert_int_equal(l.line, 0);
    assert_true(l.key_null);
    ydoc_free(&d);
}

/* An invalid UTF-8 byte is found by libyaml's reader, which knows only its byte offset: the
 * error still names its line, from a buffer and from a file (read again to count lines). */
static void encoding_error_names_its_line(void **st)
{
    (void)st;
    const char text[] = "a: 1\nb: 2\nc: \xff\n"; /* the 0xff is on line 3, 13 bytes from the start */
    ydoc d;
    last_error l;
    assert_int_equal(load(&d, text, &l), SINK_STATUS);
    assert_int_equal(l.kind, YDOC_ERR_PARSE);
    assert_int_equal(l.line, 3);
    assert_non_null(strstr(l.message, "YAML input: invalid leading UTF-8 octet (byte offset 13, value 255)"));
    ydoc_free(&d);

    char path[] = "/tmp/ydoc_encoding_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    memset(&l, 0, sizeof l);
    assert_int_equal(ydoc_load_file(&d, path, (ydoc_sink){keep, &l}), SINK_STATUS);
    assert_int_equal(l.line, 3);
    assert_string_equal(l.file, path);
    ydoc_free(&d);
    /* a stream that starts after a line of something else counts from where it starts */
    f = fopen(path, "w+b");
    assert_non_null(f);
    fputs("not yaml\n", f);
    fputs(text, f);
    fseek(f, 9, SEEK_SET);
    memset(&l, 0, sizeof l);
    assert_int_equal(ydoc_load_stream(&d, "stream", f, (ydoc_sink){keep, &l}), SINK_STATUS);
    assert_int_equal(l.line, 3);
    fclose(f);
    ydoc_free(&d);
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(syntax_error_reaches_the_sink_with_its_line),
        cmocka_unit_test(encoding_error_names_its_line),
        cmocka_unit_test(files_that_cannot_be_read),
        cmocka_unit_test(an_empty_document_loads_without_a_root),
        cmocka_unit_test_setup_teardown(nodes_and_their_lines, load_text, free_text),
        cmocka_unit_test_setup_teardown(typed_reads_and_their_errors, load_text, free_text),
        cmocka_unit_test(plain_number_text),
        cmocka_unit_test(keys_outside_the_list_are_named),
        cmocka_unit_test(repeated_keys_fail_the_load),
        cmocka_unit_test(booleans_are_the_core_schemas),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
