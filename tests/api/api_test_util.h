/* Small helpers the api_* tests share: whole-file reads and comparisons, and a scene from the
 * source tree. Only the public header is used. Include after <cmocka.h>. */
#ifndef SCANSIM_TESTS_API_TEST_UTIL_H
#define SCANSIM_TESTS_API_TEST_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scansim/scansim.h"

/* The whole of a file, NUL-terminated (free it); fails the test if it cannot be read. */
static inline char *read_whole(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) fail_msg("cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
    buf[n] = '\0';
    fclose(f);
    if (len) *len = (size_t)n;
    return buf;
}

/* 1 if the two files have the same bytes. */
static inline int files_equal(const char *a, const char *b)
{
    size_t na, nb;
    char *x = read_whole(a, &na), *y = read_whole(b, &nb);
    int same = na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

/* Load scenes/<name>.yaml from the source tree; fails the test with the message if it cannot. */
static inline scn_scene *load_shipped(const char *name)
{
    char path[512], buf[1024];
    snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, name);
    scn_error err;
    scn_scene *s = scn_scene_load(path, &err);
    if (!s) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    return s;
}

/* Write the resolved scene to path; fails the test if it cannot. */
static inline void write_resolved(const scn_scene *s, const char *path)
{
    scn_error err;
    char buf[1024];
    if (scn_scene_write(s, path, &err)) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
}

#endif
