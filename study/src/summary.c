/* summary.json figures by dotted path (summary_internal.h). JSON is read with libyaml's
 * event parser (a JSON document is a YAML flow document), keeping the stack of keys. */
#define _POSIX_C_SOURCE 200809L
#include "summary_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

enum { DEPTH_MAX = 16 };

int std_summary_figures(const std_figure *figs, int n, const char *path, double *out, char *msg,
                        size_t len)
{
    msg[0] = '\0';
    int want = 0;
    for (int k = 0; k < n; k++) want += figs[k].from_summary;
    if (!want) return 0;
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(msg, len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    int *found = calloc((size_t)n, sizeof *found);
    yaml_parser_t p;
    yaml_parser_initialize(&p);
    yaml_parser_set_input_file(&p, f);
    char keys[DEPTH_MAX][128];
    int expect_key[DEPTH_MAX]; /* per open mapping: the next scalar is a key */
    int depth = 0, ok = found != NULL, done = 0;
    while (ok && !done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&p, &ev)) {
            snprintf(msg, len, "%s: not valid JSON: %s", path, p.problem ? p.problem : "?");
            ok = 0;
            break;
        }
        switch (ev.type) {
        case YAML_MAPPING_START_EVENT:
            if (depth < DEPTH_MAX) expect_key[depth] = 1;
            depth++;
            break;
        case YAML_MAPPING_END_EVENT:
            depth--;
            if (depth > 0 && depth <= DEPTH_MAX) expect_key[depth - 1] = 1;
            break;
        case YAML_SCALAR_EVENT: {
            if (depth < 1 || depth > DEPTH_MAX) break;
            const char *t = (const char *)ev.data.scalar.value;
            if (expect_key[depth - 1]) {
                snprintf(keys[depth - 1], sizeof keys[0], "%s", t);
                expect_key[depth - 1] = 0;
                break;
            }
            expect_key[depth - 1] = 1;
            char dotted[600] = "";
            for (int i = 0; i < depth; i++)
                snprintf(dotted + strlen(dotted), sizeof dotted - strlen(dotted), "%s%s", i ? "." : "", keys[i]);
            for (int k = 0; k < n; k++) {
                if (!figs[k].from_summary || strcmp(figs[k].summary, dotted)) continue;
                char *end;
                double v = strtod(t, &end);
                if (end != t && *end == '\0') {
                    out[k] = v * figs[k].scale;
                    found[k] = 1;
                } else
                    found[k] = -1;
            }
            break;
        }
        case YAML_SEQUENCE_START_EVENT: case YAML_SEQUENCE_END_EVENT:
            break; /* summary.json has no lists of figures */
        case YAML_STREAM_END_EVENT: done = 1; break;
        default: break;
        }
        if (ev.type == YAML_SEQUENCE_END_EVENT && depth >= 1 && depth <= DEPTH_MAX) expect_key[depth - 1] = 1;
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&p);
    fclose(f);
    for (int k = 0; ok && k < n; k++) {
        if (!figs[k].from_summary || found[k] == 1) continue;
        snprintf(msg, len, "summary.json has no number at '%s' (figure %s)", figs[k].summary, figs[k].name);
        ok = 0;
    }
    free(found);
    return ok ? 0 : -1;
}
