/* The few keys a replay needs from a run's scene.resolved.yaml, read with libyaml's document
 * API: the scene name, scanner.r_S and radar.beam_half_angle. */
#include "scansim/units.h"
#include "render/replay.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

static yaml_node_t *map_get(yaml_document_t *doc, yaml_node_t *map, const char *key)
{
    if (!map || map->type != YAML_MAPPING_NODE) return NULL;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(doc, p->key);
        if (k && k->type == YAML_SCALAR_NODE && !strcmp((const char *)k->data.scalar.value, key))
            return yaml_document_get_node(doc, p->value);
    }
    return NULL;
}

static const char *base_name(const char *path)
{
    size_t n = strlen(path);
    while (n > 1 && path[n - 1] == '/')
        n--;
    size_t s = n;
    while (s > 0 && path[s - 1] != '/')
        s--;
    static const char dot[] = ".";
    return n > s ? path + s : dot;
}

int rnd_run_info_read(const char *run_dir, rnd_run_info *info, char *err, size_t errlen)
{
    memset(info, 0, sizeof *info);
    info->r_S[0] = 5.8;
    info->r_S[2] = 0.4;
    info->beam_half_angle = 2.0 * SCN_PI / 180.0;
    const char *b = base_name(run_dir);
    size_t bl = strcspn(b, "/");
    snprintf(info->scene, sizeof info->scene, "%.*s", (int)(bl < 127 ? bl : 127), b);
    char path[4096];
    snprintf(path, sizeof path, "%s/scene.resolved.yaml", run_dir);
    FILE *f = fopen(path, "rb");
    if (!f) return 0; /* a run without it: the defaults */
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    int rc = 0;
    if (!yaml_parser_load(&parser, &doc)) {
        if (err)
            snprintf(err, errlen, "%s:%zu: %s", path, parser.problem_mark.line + 1,
                     parser.problem ? parser.problem : "not valid YAML");
        yaml_parser_delete(&parser);
        fclose(f);
        return -1;
    }
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    yaml_node_t *scene = map_get(&doc, root, "scene");
    if (scene && scene->type == YAML_SCALAR_NODE && scene->data.scalar.length)
        snprintf(info->scene, sizeof info->scene, "%s", (const char *)scene->data.scalar.value);
    yaml_node_t *rs = map_get(&doc, map_get(&doc, root, "scanner"), "r_S");
    if (rs) {
        int n = rs->type == YAML_SEQUENCE_NODE
                    ? (int)(rs->data.sequence.items.top - rs->data.sequence.items.start)
                    : -1;
        for (int i = 0; i < n && i < 3 && rc == 0; i++) {
            yaml_node_t *it = yaml_document_get_node(&doc, rs->data.sequence.items.start[i]);
            char *end = NULL;
            double v = it && it->type == YAML_SCALAR_NODE
                           ? strtod((const char *)it->data.scalar.value, &end)
                           : 0;
            if (!end || end == (char *)it->data.scalar.value || *end)
                rc = -1;
            else
                info->r_S[i] = v;
        }
        if (n != 3) rc = -1;
        if (rc && err)
            snprintf(err, errlen, "%s:%zu: scanner.r_S: expected three numbers [x, y, z] in m",
                     path, rs->start_mark.line + 1);
        info->r_S_from_file = rc == 0;
    }
    yaml_node_t *bh = map_get(&doc, map_get(&doc, root, "radar"), "beam_half_angle");
    if (bh && rc == 0) {
        char *end = NULL;
        const char *txt = bh->type == YAML_SCALAR_NODE ? (const char *)bh->data.scalar.value : "";
        double v = strtod(txt, &end);
        if (end == txt || *end || !(v > 0.0 && v < 1.5707963267948966)) {
            if (err)
                snprintf(err, errlen,
                         "%s:%zu: radar.beam_half_angle: expected an angle in rad in (0, pi/2)",
                         path, bh->start_mark.line + 1);
            rc = -1;
        } else {
            info->beam_half_angle = v;
        }
    }
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    fclose(f);
    return rc;
}
