/* Simulations in threads (issue 14, item 6; scansim.h "Threads"): N simulations of different
 * scenes run in N threads at once give the same bits as the same runs one by one: every output
 * sample (hashed over its bytes), the final state vector, the solver statistics and the
 * timeseries.csv each writes. Plots are off (PLplot is not thread-safe). `make test-tsan` runs
 * this test under ThreadSanitizer, which must report nothing.
 *
 * Bit-identical is the right tolerance: the library keeps no global mutable state, so a run
 * depends only on its inputs; any difference means shared state. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_test_util.h"
#include "scansim/scansim.h"

#define NJOBS 4

typedef struct job {
    const char *scene;   /* scenes/<scene>.yaml */
    double until;        /* s */
    int controller;      /* a user controller on the azimuth axis at 2 kHz */
} job;

/* the Simbody engine with its mode switches, the flight plan's turn, the mission, a user
 * controller: different code paths running at the same time */
static const job jobs[NJOBS] = {
    {"servo-step", 0.4, 0},
    {"maneuver-hold", 2.5, 0},
    {"search-orbit", 4.0, 0},
    {"servo-step", 0.2, 1},
};

typedef struct outcome {
    uint64_t hash;       /* FNV-1a over the bytes of every value of every output sample */
    long samples;
    double y[128];
    int n;
    scn_stats stats;
    int rc;
    char error[1024];
} outcome;

typedef struct task {
    const job *job;
    char dir[256];
    outcome out;
} task;

static int hash_sample(const scn_sensors *s, void *ud)
{
    outcome *o = ud;
    /* through the sample table, not the struct's bytes: its padding is not part of a sample */
    for (int c = 0; c < scn_sensor_count(); c++) {
        double v = scn_sensor_value(s, c);
        const unsigned char *p = (const unsigned char *)&v;
        for (size_t i = 0; i < sizeof v; i++) o->hash = (o->hash ^ p[i]) * 1099511628211ull;
    }
    o->samples++;
    return 0;
}

static int pd(const scn_sensors *s, double *u, void *ud)
{
    (void)ud;
    *u = 60.0 * (s->alpha_d - s->alpha) - 4.0 * s->alpha_tach;
    return 0;
}

/* One whole run, as a thread body: no cmocka calls here (they are not thread-safe); failures
 * are recorded and asserted by the main thread. */
static void *run_task(void *arg)
{
    task *t = arg;
    outcome *o = &t->out;
    o->hash = 14695981039346656037ull;
    char path[512];
    scn_error err;
    snprintf(path, sizeof path, "%s/scenes/%s.yaml", SCANSIM_SOURCE_DIR, t->job->scene);
    scn_scene *scene = scn_scene_load(path, &err);
    scn_sim *sim = NULL;
    scn_results *res = NULL;
    o->rc = -1;
    if (!scene || scn_scene_set_text(scene, "output.plots", "false", &err)) goto done;
    if (!(res = scn_results_open(scene, t->dir, &err))) goto done;
    if (!(sim = scn_sim_create(scene, &err))) goto done;
    scn_sim_set_results(sim, res);
    scn_sim_set_observer(sim, hash_sample, o);
    if (t->job->controller && scn_sim_set_controller(sim, SCN_AXIS_AZIMUTH, pd, 2000.0, NULL)) goto done;
    o->rc = scn_sim_run_until(sim, t->job->until, &err);
    o->n = scn_sim_state_size(sim);
    scn_sim_get_state(sim, o->y, (int)(sizeof o->y / sizeof o->y[0]));
    scn_sim_stats(sim, &o->stats);
    if (scn_results_close(res, sim, o->rc, "", 0.0, &err) && !o->rc) o->rc = err.status;
    res = NULL;
done:
    if (o->rc) scn_error_format(&err, o->error, sizeof o->error);
    scn_results_close(res, sim, -1, "", 0.0, NULL);
    scn_sim_destroy(sim);
    scn_scene_free(scene);
    return NULL;
}

static void parallel_runs_equal_sequential_runs(void **st)
{
    (void)st;
    task *seq = calloc(NJOBS, sizeof *seq), *par = calloc(NJOBS, sizeof *par);
    assert_non_null(seq);
    assert_non_null(par);
    for (int k = 0; k < NJOBS; k++) {
        seq[k].job = par[k].job = &jobs[k];
        snprintf(seq[k].dir, sizeof seq[k].dir, "api_threads_out/seq%d", k);
        snprintf(par[k].dir, sizeof par[k].dir, "api_threads_out/par%d", k);
        run_task(&seq[k]);
        if (seq[k].out.rc) fail_msg("%s: %s", jobs[k].scene, seq[k].out.error);
    }
    pthread_t th[NJOBS];
    for (int k = 0; k < NJOBS; k++) assert_int_equal(pthread_create(&th[k], NULL, run_task, &par[k]), 0);
    for (int k = 0; k < NJOBS; k++) assert_int_equal(pthread_join(th[k], NULL), 0);
    for (int k = 0; k < NJOBS; k++) {
        const outcome *a = &seq[k].out, *b = &par[k].out;
        if (b->rc) fail_msg("%s in a thread: %s", jobs[k].scene, b->error);
        print_message("%-14s %s %ld samples, %ld steps, hash %016llx\n", jobs[k].scene,
                      jobs[k].controller ? "+ctrl" : "     ", a->samples, a->stats.steps,
                      (unsigned long long)a->hash);
        assert_true(a->samples > 50);
        assert_int_equal(a->samples, b->samples);
        assert_true(a->hash == b->hash);
        assert_int_equal(a->n, b->n);
        assert_memory_equal(a->y, b->y, (size_t)a->n * sizeof a->y[0]);
        /* the counters, not the wall-time profile fields (time_plant ...), which vary */
        assert_memory_equal(&a->stats, &b->stats, offsetof(scn_stats, time_plant));
        char pa[512], pb[512];
        snprintf(pa, sizeof pa, "%s/timeseries.csv", seq[k].dir);
        snprintf(pb, sizeof pb, "%s/timeseries.csv", par[k].dir);
        assert_true(files_equal(pa, pb));
    }
    /* the two servo-step runs differ (one has a user controller): the hash sees the runs */
    assert_true(seq[0].out.hash != seq[3].out.hash);
    free(seq);
    free(par);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(parallel_runs_equal_sequential_runs)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
