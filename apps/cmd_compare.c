/* scansim compare RUN_A RUN_B [--columns c1,c2,...] [--rtol R [--atol A]] [--out DIR]
 * Compares two saved runs (their timeseries.csv, RUN_B interpolated onto RUN_A's times) over
 * the time span both cover: per signal group (or per column of --columns) the largest
 * absolute difference and when; with --rtol a relative tolerance R S + floor per column (S its
 * largest |value| in either run; the floor per group, stated in the output, or A); the span
 * compared and a shorter run are said in the output and compare.csv. DIR/compare.csv and
 * DIR/<group>.png (both runs and their difference); the events' sequence when both have
 * events.csv. Exit 0, or 1 when --rtol is given and a group is over it (or has no common
 * time); 2 on bad usage or unreadable runs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd_compare_core.h"
#include "commands.h"
#include "render/files.h"

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim compare RUN_A RUN_B [--columns c1,c2,...] [--rtol R [--atol A]] [--out DIR]\n"
                "  compares two saved runs' timeseries.csv (RUN_B interpolated onto RUN_A's times) over\n"
                "  the time span both cover (a shorter run is compared as far as it goes, and the output\n"
                "  says so)\n"
                "  --columns  one row and plot per column, in its unit from timeseries.units.csv\n"
                "             (default: position, velocity, attitude, body rates, joint angles and\n"
                "             rates, motor currents)\n"
                "  --rtol R   relative tolerance, 0 < R < 1: a column passes when its largest |A - B|\n"
                "             <= R S + floor, S its largest |value| in either run; the floor, for\n"
                "             signals that stay near 0, per group (m 1e-3, rad 1e-6, rad/s 1e-5,\n"
                "             A 1e-4, J 1e-3; printed); exit 1 when a group is over\n"
                "  --atol A   one floor (>= 0, in each column's unit) instead of the group's\n"
                "  --out DIR  DIR/compare.csv and DIR/<group>.png (default RUN_B/compare)\n"
                "  (validate's --rtol is a solver tolerance instead; docs/validation.md)\n");
}

/* First and last time of a table's t column; NaN when it has none. */
static void span_of(const rnd_table *t, double *t0, double *t1)
{
    int c = rnd_table_column(t, "t", NULL);
    *t0 = c >= 0 && t->nrows ? rnd_table_at(t, 0, c) : NAN;
    *t1 = c >= 0 && t->nrows ? rnd_table_at(t, t->nrows - 1, c) : NAN;
}

/* Short label of a run directory for legends: its last component. */
static const char *label_of(const char *dir, char *buf, size_t n)
{
    snprintf(buf, n, "%s", dir);
    size_t len = strlen(buf);
    while (len > 1 && buf[len - 1] == '/') buf[--len] = '\0';
    const char *b = strrchr(buf, '/');
    return b ? b + 1 : buf;
}

int cmd_compare(int argc, char **argv)
{
    const char *run[2] = {NULL, NULL}, *columns = NULL, *out = NULL;
    double rtol = 0, atol = -1;
    for (int i = 1; i < argc; i++) {
        char *end = NULL;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--columns") && i + 1 < argc) {
            columns = argv[++i];
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            out = argv[++i];
        } else if (!strcmp(argv[i], "--rtol") && i + 1 < argc) {
            rtol = strtod(argv[++i], &end);
            if (*end || !(rtol > 0 && rtol < 1)) {
                fprintf(stderr, "scansim compare: --rtol must be in (0, 1), got '%s'\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(argv[i], "--atol") && i + 1 < argc) {
            atol = strtod(argv[++i], &end);
            if (*end || end == argv[i] || !(atol >= 0 && atol < 1e300)) {
                fprintf(stderr, "scansim compare: --atol must be a number >= 0 (in each column's unit), got '%s'\n",
                        argv[i]);
                return 2;
            }
        } else if (argv[i][0] != '-' && !run[1]) {
            run[run[0] ? 1 : 0] = argv[i];
        } else {
            fprintf(stderr, "scansim compare: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (!run[0] || !run[1]) {
        usage(stderr);
        return 2;
    }
    if (atol >= 0 && !(rtol > 0)) {
        fprintf(stderr, "scansim compare: --atol is the floor of --rtol's tolerance: give --rtol too\n");
        return 2;
    }
    cmd_cmp_group groups[CMD_CMP_MAXGROUPS];
    int ng = columns ? cmd_cmp_column_groups(columns, groups) : cmd_cmp_default_groups(groups) - 1;
    if (ng < 0) {
        fprintf(stderr, "scansim compare: --columns takes names separated by commas (at most %d), got '%s'\n",
                CMD_CMP_MAXGROUPS, columns);
        return 2;
    }
    rnd_table t[2] = {{0}, {0}};
    char err[1200], path[1200];
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/timeseries.csv", run[k]);
        if (rnd_table_read(path, &t[k], err, sizeof err)) {
            fprintf(stderr, "scansim compare: %s\n", err);
            rnd_table_free(&t[0]);
            return 2;
        }
    }
    for (int g = 0; columns && g < ng; g++) /* a column neither run has is a typing error */
        if (rnd_table_column(&t[0], groups[g].cols[0], NULL) < 0 && rnd_table_column(&t[1], groups[g].cols[0], NULL) < 0) {
            fprintf(stderr, "scansim compare: --columns: neither run has a column '%s'\n", groups[g].cols[0]);
            rnd_table_free(&t[0]);
            rnd_table_free(&t[1]);
            return 2;
        }
    /* --columns: each column's unit from the units sidecar (A's, else B's), and its floor */
    for (int g = 0; columns && g < ng; g++) {
        for (int k = 0; k < 2 && !groups[g].unit[0]; k++) {
            snprintf(path, sizeof path, "%s/timeseries.csv", run[k]);
            cmd_cmp_sidecar_unit(path, groups[g].cols[0], groups[g].unit, sizeof groups[g].unit);
        }
        groups[g].floor = cmd_cmp_floor_of_unit(groups[g].unit);
    }
    char odir[1100];
    snprintf(odir, sizeof odir, "%s", out ? out : run[1]);
    if (!out) strncat(odir, "/compare", sizeof odir - strlen(odir) - 1);
    rnd_mkdir_p(odir, NULL, 0); /* a failure is reported by compare.csv or a plot */
    char la[256], lb[256];
    const char *na = label_of(run[0], la, sizeof la), *nb = label_of(run[1], lb, sizeof lb);
    if (!strcmp(na, nb)) {
        na = "A";
        nb = "B";
    }
    cmd_cmp_row rows[CMD_CMP_MAXGROUPS];
    cmd_cmp_tol tol = {rtol > 0 ? CMD_CMP_TOL_RELATIVE : CMD_CMP_TOL_NONE, rtol, atol, 0};
    int over = cmd_cmp_run(&t[0], NULL, &t[1], NULL, groups, ng, &tol, odir, na, nb, rows, err, sizeof err);
    double a0, a1, b0, b1;
    span_of(&t[0], &a0, &a1);
    span_of(&t[1], &b0, &b1);
    /* the same end on another output grid (cmd_cmp_one_ends_first) */
    const int same_end = !cmd_cmp_one_ends_first(a1, t[0].nrows > 1 ? (a1 - a0) / (double)(t[0].nrows - 1) : 0.0,
                                                 b1, t[1].nrows > 1 ? (b1 - b0) / (double)(t[1].nrows - 1) : 0.0);
    rnd_table_free(&t[0]);
    rnd_table_free(&t[1]);
    if (over < 0) {
        fprintf(stderr, "scansim compare: %s\n", err);
        return 1;
    }
    printf("%s (A) against %s (B)\n", run[0], run[1]);
    /* the span compared: the times both runs cover */
    double c0 = fmax(a0, b0), c1 = fmin(a1, b1);
    if (!(c0 <= c1))
        printf("  no common time: A spans t = %g to %g s, B %g to %g s; nothing compared\n", a0, a1, b0, b1);
    else if (a0 == b0 && a1 == b1)
        printf("  compared over t = %g to %g s (both runs)\n", c0, c1);
    else if (a0 == b0 && same_end)
        printf("  compared over t = %g to %g s (both runs: they end within a sample interval, A at %g s, "
               "B at %g s)\n", c0, c1, a1, b1);
    else
        printf("  compared over t = %g to %g s, the span both runs cover: %s (A spans %g to %g s, B %g to %g s)\n",
               c0, c1, a1 < b1 ? "A is shorter" : b1 < a1 ? "B is shorter" : "one starts later", a0, a1, b0, b1);
    if (rtol > 0) {
        printf("  tolerance per column: %g S + floor, S its largest |value| in either run; floor ", rtol);
        if (atol >= 0) printf("%g (--atol) in each column's unit\n", atol);
        else
            for (int g = 0; g < ng; g++)
                printf("%s%s %g %s%s", g ? ", " : "", groups[g].name, groups[g].floor,
                       groups[g].unit[0] ? groups[g].unit : "(no unit)", g + 1 < ng ? "" : "\n");
    }
    cmd_cmp_print(stdout, NULL, rows, ng);
    snprintf(path, sizeof path, "%s/compare.csv", odir);
    FILE *csv = fopen(path, "w");
    if (!csv) {
        fprintf(stderr, "scansim compare: %s: cannot write\n", path);
        return 1;
    }
    if (cmd_cmp_csv_header(csv, path, err, sizeof err)) {
        fprintf(stderr, "scansim compare: %s\n", err);
        fclose(csv);
        return 1;
    }
    cmd_cmp_csv_rows(csv, NULL, rows, ng);
    fclose(csv);
    double largest = 0; /* runs without events.csv are compared without them */
    cmd_cmp_events(run[0], run[1], 1e-3, stdout, &largest, err, sizeof err);
    printf("scansim compare: -> %s/compare.csv and %s/<group>.png\n", odir, odir);
    return over > 0 ? 1 : 0;
}
