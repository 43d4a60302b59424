/* scansim compare RUN_A RUN_B [--columns c1,c2,...] [--rtol R] [--out DIR]
 * Compares two saved runs (their timeseries.csv, RUN_B interpolated onto RUN_A's times): per
 * signal group (or per column of --columns) the largest absolute difference and when, with a
 * tolerance 1000 (R scale + R/100) when --rtol is given; DIR/compare.csv and DIR/<group>.png
 * (both runs and their difference); the events' sequence when both have events.csv. Exit 0,
 * or 1 when --rtol is given and a group is over it; 2 on bad usage or unreadable runs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd_compare_core.h"
#include "commands.h"
#include "render/files.h"

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim compare RUN_A RUN_B [--columns c1,c2,...] [--rtol R] [--out DIR]\n"
                "  compares two saved runs' timeseries.csv (RUN_B interpolated onto RUN_A's times)\n"
                "  --columns  one row and plot per column (default: position, attitude, joint angles\n"
                "             and rates, motor currents)\n"
                "  --rtol R   also a tolerance per group, 1000 (R scale + R/100); exit 1 when over\n"
                "  --out DIR  DIR/compare.csv and DIR/<group>.png (default RUN_B/compare)\n");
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
    double rtol = 0;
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
    int over = cmd_cmp_run(&t[0], NULL, &t[1], NULL, groups, ng, rtol, rtol / 100, odir, na, nb, rows, err, sizeof err);
    rnd_table_free(&t[0]);
    rnd_table_free(&t[1]);
    if (over < 0) {
        fprintf(stderr, "scansim compare: %s\n", err);
        return 1;
    }
    printf("%s (A) against %s (B)\n", run[0], run[1]);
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
