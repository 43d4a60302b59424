/* The results writer (scn_results_*): a C program gets the files the command line writes
 * (servo-step through the API into one directory, `scansim run` into another: timeseries.csv,
 * events.csv and scene.resolved.yaml identical, summary.json with the same keys and status),
 * and a place that cannot be written is an SCN_ERR_IO naming the path. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "api_test_util.h"
#include "scansim/scansim.h"

#define SCENE SCANSIM_SOURCE_DIR "/scenes/servo-step.yaml"

/* The keys of a JSON text in order of appearance, one per line, into out. Strings are skipped
 * so that a message containing a colon is not read as a key. */
static void json_keys(const char *json, char *out, size_t len)
{
    size_t n = 0;
    out[0] = '\0';
    for (const char *p = json; *p; p++) {
        if (*p != '"') continue;
        const char *end = p + 1;
        while (*end && *end != '"') end += *end == '\\' && end[1] ? 2 : 1;
        const char *after = end + 1;
        while (*after == ' ') after++;
        if (*after == ':' && n + (size_t)(end - p) + 2 < len)
            n += (size_t)snprintf(out + n, len - n, "%.*s\n", (int)(end - p - 1), p + 1);
        p = end;
    }
}

static void same_files_as_the_command_line(void **st)
{
    (void)st;
    scn_error err;
    char buf[1024];
    scn_scene *scene = scn_scene_load(SCENE, &err);
    if (!scene) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_results *res = scn_results_open(scene, "from_c", &err);
    if (!res) fail_msg("%s", scn_error_format(&err, buf, sizeof buf));
    scn_sim *sim = scn_sim_create(scene, &err);
    assert_non_null(sim);
    assert_int_equal(scn_sim_set_results(sim, res), 0);
    int rc = scn_sim_run_until(sim, scn_scene_until(scene), &err);
    assert_int_equal(rc, 0);
    assert_int_equal(scn_results_rows(res), 1201); /* 1 kHz over 1.2 s */
    assert_int_equal(scn_results_close(res, sim, rc, "", 1.0, &err), 0);
    /* closing detached the results: the simulation runs on without writing into them */
    assert_int_equal(scn_sim_reset(sim, &err), 0);
    assert_int_equal(scn_sim_run_until(sim, 0.01, &err), 0);
    scn_sim_destroy(sim);
    scn_scene_free(scene);

    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s/bin/scansim' run '%s' --out from_cli > from_cli.log 2>&1",
             SCANSIM_BINARY_DIR, SCENE);
    assert_int_equal(system(cmd), 0);
    const char *same[] = {"timeseries.csv", "events.csv", "scene.resolved.yaml"};
    for (int i = 0; i < 3; i++) {
        char a[256], b[256];
        snprintf(a, sizeof a, "from_c/%s", same[i]);
        snprintf(b, sizeof b, "from_cli/%s", same[i]);
        if (!files_equal(a, b)) fail_msg("%s differs between the API and the command line", same[i]);
    }
    /* the events are there (the two steps), so the equality is not of two empty tables */
    char *ev = read_whole("from_c/events.csv", NULL);
    assert_non_null(strstr(ev, "step,\"azimuth demand steps to 5 deg\""));
    assert_non_null(strstr(ev, "step,\"elevation demand steps to 5 deg\""));
    free(ev);
    /* summary.json: the same keys in the same order and status ok (the wall time differs) */
    char *ja = read_whole("from_c/summary.json", NULL), *jb = read_whole("from_cli/summary.json", NULL);
    char ka[4096], kb[4096];
    json_keys(ja, ka, sizeof ka);
    json_keys(jb, kb, sizeof kb);
    assert_string_equal(ka, kb);
    assert_non_null(strstr(ka, "status\n"));
    assert_non_null(strstr(ka, "energy_J\n"));
    assert_non_null(strstr(ja, "\"status\": \"ok\""));
    assert_non_null(strstr(jb, "\"status\": \"ok\""));
    free(ja);
    free(jb);
    /* the plots were written by both */
    struct stat sa, sb;
    assert_int_equal(stat("from_c/scanner.png", &sa), 0);
    assert_int_equal(stat("from_cli/scanner.png", &sb), 0);
}

static void unwritable_place_is_an_io_error(void **st)
{
    (void)st;
    scn_scene *scene = scn_scene_create_default();
    scn_error err;
    /* a directory under a regular file cannot be made, not even by root */
    FILE *f = fopen("blocker", "w");
    assert_non_null(f);
    fclose(f);
    assert_null(scn_results_open(scene, "blocker/run", &err));
    assert_int_equal(err.status, SCN_ERR_IO);
    assert_string_equal(err.file, "blocker/run");
    char buf[1024];
    printf("%s\n", scn_error_format(&err, buf, sizeof buf));
    /* a file that cannot be opened inside a directory that exists: named by its path */
    mkdir("taken", 0777);
    mkdir("taken/timeseries.csv", 0777);
    assert_null(scn_results_open(scene, "taken", &err));
    assert_int_equal(err.status, SCN_ERR_IO);
    assert_string_equal(err.file, "taken/timeseries.csv");
    assert_null(strstr(err.message, "taken")); /* the path once, in its place */
    printf("%s\n", scn_error_format(&err, buf, sizeof buf));
    assert_null(scn_results_open(NULL, "x", &err));
    assert_int_equal(err.status, SCN_ERR_ARGUMENT);
    scn_scene_free(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(same_files_as_the_command_line),
        cmocka_unit_test(unwritable_place_is_an_io_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
