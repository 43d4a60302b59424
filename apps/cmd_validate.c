/* scansim validate [SCENE ...] [--rtol R] [--until T] [--out DIR]
 * Runs each scene on both engines (simbody, bondgraph) and compares them: one row per signal
 * group (its column nearest the tolerance: the difference, when, the tolerance; position,
 * velocity and energy as changes from t = 0), the events' sequence and times (within 1 ms); DIR/validate.csv, DIR/<scene>/<engine>/ (each run's files, energy.csv) and
 * DIR/<scene>/<group>.png. Exit 0 when every group is within its tolerance, 1 when one is
 * over (or a run failed), 2 on bad usage. Tolerances: docs/validation.md. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cmd_compare_core.h"
#include "commands.h"
#include "render/csv.h"
#include "render/files.h"
#include "scansim/scansim.h"

static const char *const default_scenes[] = {"scenes/servo-step.yaml", "scenes/maneuver-hold.yaml",
                                             "scenes/search-orbit.yaml", "scenes/ground-target.yaml",
                                             "scenes/evasive.yaml", "scenes/pursuit.yaml"};
static const char *const engines[2] = {"simbody", "bondgraph"};

/* Points of the energy record: the energy is the engine's present state, so the run stops at
 * each of them (a stop time only bounds a step; it restarts nothing). */
enum { ENERGY_POINTS = 200 };

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim validate [SCENE ...] [--rtol R] [--until T] [--out DIR]\n"
                "  runs each scene (default: every shipped scene) on both engines and compares them:\n"
                "  per signal group the column nearest its tolerance 1000 (rtol scale + atol): its\n"
                "  difference, when, the tolerance (position, velocity, energy: changes from t = 0;\n"
                "  docs/validation.md); the events in the same order within 1 ms\n"
                "  --rtol R   both engines at rtol R and atol R/100 (default: the scene's)\n"
                "  --until T  simulate T s of each scene (default: the scene's until)\n"
                "  --out DIR  DIR/validate.csv, DIR/<scene>/<group>.png, DIR/<scene>/<engine>/\n"
                "             (default out/validate)\n"
                "  exit 0 all within tolerance, 1 a group over its tolerance or a run failed\n");
}

/* mkdir -p dir; a failure is reported by the first file written there. */
static void mkdirs(const char *dir)
{
    rnd_mkdir_p(dir, NULL, 0);
}

static int set_key(scn_scene *sc, const char *key, const char *text, const char *path)
{
    scn_error err;
    char msg[1024];
    if (!scn_scene_set_text(sc, key, text, &err)) return 0;
    fprintf(stderr, "scansim validate: %s: %s: %s\n", path, key, scn_error_format(&err, msg, sizeof msg));
    return 2;
}

/* Run the scene on one engine into dir, with its energy terms in dir/energy.csv. */
static int run_one(const char *path, const char *engine, double rtol, double until, const char *dir,
                   double *wall, long *steps)
{
    scn_error err;
    char msg[1024];
    scn_scene *sc = scn_scene_load(path, &err);
    if (!sc) {
        fprintf(stderr, "scansim validate: %s\n", scn_error_format(&err, msg, sizeof msg));
        return 2;
    }
    int rc = set_key(sc, "engine", engine, path);
    if (!rc && rtol > 0) {
        char v[64];
        snprintf(v, sizeof v, "%.17g", rtol);
        rc = set_key(sc, "solver.rtol", v, path);
        snprintf(v, sizeof v, "%.17g", rtol / 100);
        if (!rc) rc = set_key(sc, "solver.atol", v, path);
    }
    if (rc) {
        scn_scene_free(sc);
        return rc;
    }
    if (!(until > 0)) until = scn_scene_until(sc);
    /* the whole mass, for the kinetic energy less 1/2 M v^2 (energy.csv's E_kinetic_rel) */
    double M = 0;
    static const char *const masses[3] = {"aircraft.mass", "gimbal.mass", "antenna.mass"};
    for (int k = 0; k < 3; k++) {
        double m = 0;
        if (scn_scene_get(sc, masses[k], &m, &err)) {
            fprintf(stderr, "scansim validate: %s: %s\n", path, scn_error_format(&err, msg, sizeof msg));
            scn_scene_free(sc);
            return 2;
        }
        M += m;
    }
    mkdirs(dir);
    scn_results *res = scn_results_open(sc, dir, &err);
    scn_sim *sim = res ? scn_sim_create(sc, &err) : NULL;
    scn_scene_free(sc);
    if (!sim) {
        fprintf(stderr, "scansim validate: %s (%s): %s\n", path, engine, scn_error_format(&err, msg, sizeof msg));
        scn_results_close(res, NULL, SCN_ERR_PARAMETER, "", 0.0, NULL);
        return 1;
    }
    scn_sim_set_results(sim, res);
    char epath[2048];
    snprintf(epath, sizeof epath, "%s/energy.csv", dir);
    FILE *ef = fopen(epath, "w");
    if (!ef) {
        fprintf(stderr, "scansim validate: %s: cannot write\n", epath);
        scn_results_close(res, sim, SCN_ERR_IO, "", 0.0, NULL);
        scn_sim_destroy(sim);
        return 1;
    }
    static const rnd_csv_column energy_cols[5] = {
        {"t", "s", "simulated time"},
        {"E_kinetic", "J", "kinetic energy of the aircraft, gimbal and antenna"},
        {"E_kinetic_rel", "J",
         "E_kinetic - 1/2 M |v|^2 (M all three masses, v the aircraft CG velocity): E_kinetic without "
         "the part the velocity group checks; it holds the rotations, the scanner's motion relative "
         "to the aircraft and the cross term v . (the gimbal's and antenna's momenta relative to it)"},
        {"E_potential", "J", "potential energy (gravity; the Simbody plant's function on either engine)"},
        {"E_servo", "J", "energy stored in both servo axes"}};
    char uerr[2200];
    fprintf(ef, "t,E_kinetic,E_kinetic_rel,E_potential,E_servo\n");
    if (rnd_csv_write_units(epath, energy_cols, 5, uerr, sizeof uerr)) {
        fprintf(stderr, "scansim validate: %s\n", uerr);
        fclose(ef);
        scn_results_close(res, sim, SCN_ERR_IO, "", 0.0, NULL);
        scn_sim_destroy(sim);
        return 1;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    rc = 0;
    for (int k = 0; k <= ENERGY_POINTS && !rc; k++) {
        double t = until * k / ENERGY_POINTS;
        if (k > 0) rc = scn_sim_run_until(sim, t, &err);
        scn_energy e;
        scn_sensors s;
        if (!rc && scn_sim_energy(sim, &e) == 0 && scn_sim_sensors(sim, &s) == 0) {
            const double v2 = s.vel[0] * s.vel[0] + s.vel[1] * s.vel[1] + s.vel[2] * s.vel[2];
            fprintf(ef, "%.17g,%.17g,%.17g,%.17g,%.17g\n", scn_sim_time(sim), e.kinetic,
                    e.kinetic - 0.5 * M * v2, e.potential, e.servo_stored);
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    *wall = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    fclose(ef);
    scn_stats st;
    *steps = scn_sim_stats(sim, &st) == 0 ? st.steps : 0;
    if (rc) scn_error_format(&err, msg, sizeof msg);
    else msg[0] = '\0';
    scn_results_close(res, sim, rc, msg, *wall, NULL);
    if (rc) fprintf(stderr, "scansim validate: %s (%s) failed at t = %.6g s: %s\n", path, engine, scn_sim_time(sim), msg);
    scn_sim_destroy(sim);
    return rc ? 1 : 0;
}

static int read_table(const char *dir, const char *file, rnd_table *t)
{
    char p[1100], err[1200];
    snprintf(p, sizeof p, "%s/%s", dir, file);
    if (!rnd_table_read(p, t, err, sizeof err)) return 0;
    fprintf(stderr, "scansim validate: %s\n", err);
    return 1;
}

/* Base name of a scene file without its extension. */
static void scene_name(const char *path, char *out, size_t n)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    snprintf(out, n, "%s", b);
    char *dot = strrchr(out, '.');
    if (dot) *dot = '\0';
}

static int validate_scene(const char *path, double rtol_opt, double until, const char *out, FILE *csv)
{
    char name[64], dir[2][700], sdir[600];
    scene_name(path, name, sizeof name);
    snprintf(sdir, sizeof sdir, "%s/%s", out, name);
    double wall[2] = {0, 0};
    long steps[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        snprintf(dir[k], sizeof dir[k], "%s/%s", sdir, engines[k]);
        int rc = run_one(path, engines[k], rtol_opt, until, dir[k], &wall[k], &steps[k]);
        if (rc) return rc;
    }
    /* the solver tolerances used: the scene's, or --rtol */
    double rtol = rtol_opt, atol = rtol_opt / 100;
    if (!(rtol_opt > 0)) {
        scn_error err;
        scn_scene *sc = scn_scene_load(path, &err);
        char v[64] = "";
        rtol = sc && !scn_scene_get_text(sc, "solver.rtol", v, sizeof v, &err) ? strtod(v, NULL) : 1e-6;
        atol = sc && !scn_scene_get_text(sc, "solver.atol", v, sizeof v, &err) ? strtod(v, NULL) : 1e-8;
        scn_scene_free(sc);
    }
    rnd_table ta = {0}, tb = {0}, ea = {0}, eb = {0};
    int rc = read_table(dir[0], "timeseries.csv", &ta) || read_table(dir[1], "timeseries.csv", &tb) ||
             read_table(dir[0], "energy.csv", &ea) || read_table(dir[1], "energy.csv", &eb);
    cmd_cmp_group groups[CMD_CMP_MAXGROUPS];
    cmd_cmp_row rows[CMD_CMP_MAXGROUPS];
    int ng = cmd_cmp_default_groups(groups), over = 0;
    char err[1024] = "";
    if (!rc) {
        cmd_cmp_tol tol = {CMD_CMP_TOL_SOLVER, rtol, atol, 1}; /* both engines must reach the end */
        over = cmd_cmp_run(&ta, &ea, &tb, &eb, groups, ng, &tol, sdir, engines[0], engines[1], rows, err,
                           sizeof err);
        if (over < 0) {
            fprintf(stderr, "scansim validate: %s\n", err);
            rc = 1;
        }
    }
    rnd_table_free(&ta);
    rnd_table_free(&tb);
    rnd_table_free(&ea);
    rnd_table_free(&eb);
    if (rc) return 1;
    printf("%s (rtol %.3g, atol %.3g; wall simbody %.3f s, %ld steps; bondgraph %.3f s, %ld steps)\n",
           name, rtol, atol, wall[0], steps[0], wall[1], steps[1]);
    cmd_cmp_print(stdout, NULL, rows, ng);
    cmd_cmp_csv_rows(csv, name, rows, ng);
    double largest = 0;
    int ev = cmd_cmp_events(dir[0], dir[1], 1e-3, stdout, &largest, err, sizeof err);
    if (ev < 0) fprintf(stderr, "scansim validate: %s\n", err);
    fprintf(csv, "%s,events,s,,%.17g,,,0.001,%d,,,\n", name, largest, ev == 0);
    return over > 0 || ev != 0 ? 1 : 0;
}

int cmd_validate(int argc, char **argv)
{
    const char *out = "out/validate";
    double rtol = 0, until = 0;
    const size_t ndefault = sizeof default_scenes / sizeof *default_scenes;
    const char **scenes = calloc((size_t)argc + ndefault + 1, sizeof *scenes);
    int ns = 0;
    if (!scenes) return 1;
    for (int i = 1; i < argc; i++) {
        char *end = NULL;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            free(scenes);
            return 0;
        } else if (!strcmp(argv[i], "--rtol") && i + 1 < argc) {
            rtol = strtod(argv[++i], &end);
            if (*end || !(rtol > 0 && rtol < 1)) {
                fprintf(stderr, "scansim validate: --rtol must be in (0, 1), got '%s'\n", argv[i]);
                free(scenes);
                return 2;
            }
        } else if (!strcmp(argv[i], "--until") && i + 1 < argc) {
            until = strtod(argv[++i], &end);
            if (*end || !(until > 0)) {
                fprintf(stderr, "scansim validate: --until must be a time > 0 (s), got '%s'\n", argv[i]);
                free(scenes);
                return 2;
            }
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            out = argv[++i];
        } else if (argv[i][0] != '-') {
            scenes[ns++] = argv[i];
        } else {
            fprintf(stderr, "scansim validate: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            free(scenes);
            return 2;
        }
    }
    if (!ns)
        for (size_t k = 0; k < ndefault; k++) scenes[ns++] = default_scenes[k];
    mkdirs(out);
    char cpath[1024];
    snprintf(cpath, sizeof cpath, "%s/validate.csv", out);
    FILE *csv = fopen(cpath, "w");
    if (!csv) {
        fprintf(stderr, "scansim validate: %s: cannot write\n", cpath);
        free(scenes);
        return 1;
    }
    char herr[1300];
    if (cmd_cmp_csv_header(csv, cpath, herr, sizeof herr)) {
        fprintf(stderr, "scansim validate: %s\n", herr);
        fclose(csv);
        free(scenes);
        return 1;
    }
    int worst = 0;
    for (int k = 0; k < ns; k++) {
        int rc = validate_scene(scenes[k], rtol, until, out, csv);
        if (rc > worst) worst = rc;
    }
    fclose(csv);
    printf("scansim validate: %s -> %s\n", worst ? "DIFFERENCES over tolerance (or a run failed)" : "all within tolerance", cpath);
    free(scenes);
    return worst;
}
