/* The scansim command-line program: dispatches to one subcommand. */
#include "commands.h"
#include "scansim/scansim.h"

#include <stdio.h>
#include <string.h>

typedef struct command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} command;

static const command commands[] = {
    {"run", cmd_run, "run a scene file (--set KEY=VALUE changes a key): timeseries.csv, events.csv, summary.json, plots"},
    {"scene", cmd_scene, "the scene format: list every key (keys), print the default scene (default)"},
    {"servo", cmd_servo, "servo tools: step response and Bode plots of one axis"},
    {"render", cmd_render, "draw a saved run's frames again (PNG, optionally a video)"},
    {"bg", cmd_bg, "bond-graph engine: analyze, equations, dot, simulate a .yaml bond graph"},
    {"sweep", cmd_study, "run a sweep of scenes (grid, Latin hypercube, Monte Carlo): results.csv"},
    {"validate", cmd_validate, "run scenes on both engines and compare them: table, validate.csv, overlay plots"},
    {"compare", cmd_compare, "compare two saved runs' timeseries.csv: largest differences, overlay plots"},
    {"tune", cmd_study, "tune gains against step, margin and scene constraints (NLopt)"},
};

static void usage(FILE *to)
{
    fprintf(to, "usage: scansim COMMAND [ARGS...]\n\ncommands:\n");
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(to, "  %-8s %s\n", commands[i].name, commands[i].summary);
    fprintf(to, "  %-8s %s\n  %-8s %s\n\n'scansim COMMAND --help' shows a command's options.\n",
            "version", "print the library version", "help", "show this text");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *name = argv[1];
    if (!strcmp(name, "help") || !strcmp(name, "--help") || !strcmp(name, "-h")) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(name, "version") || !strcmp(name, "--version")) {
        printf("scansim %s\n", scn_version());
        return 0;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(name, commands[i].name)) return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "scansim: unknown command '%s'\n\n", name);
    usage(stderr);
    return 2;
}
