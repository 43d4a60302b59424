/* The few keys a replay needs from a run's scene.resolved.yaml, read with the shared YAML reader
 * (yaml/ydoc.h): the scene name, scanner.r_S and radar.beam_half_angle. */
#include "scansim/units.h"
#include "render/replay.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "yaml/ydoc.h"

/* The caller's message buffer (err, errlen; err may be NULL). */
typedef struct err_buffer {
    char *err;
    size_t errlen;
} err_buffer;

/* The YAML reader's sink: "file:line: key: message" into the buffer; always -1. */
static int to_buffer(void *ctx, const ydoc_error *e)
{
    const err_buffer *b = ctx;
    if (!b->err || !b->errlen) return -1;
    char where[64] = "";
    if (e->line > 0) snprintf(where, sizeof where, ":%d", e->line);
    snprintf(b->err, b->errlen, "%s%s: %s%s%s", e->file, where, e->key ? e->key : "",
             e->key ? ": " : "", e->message);
    return -1;
}

/* 0 with *out when n is a scalar holding one finite number (ydoc_parse_number: an inf or a
 * NaN in a resolved scene is refused, as the scene loader refuses it). */
static int number_of(const yaml_node_t *n, double *out)
{
    const char *t = ydoc_text(n);
    return t ? ydoc_parse_number(t, out) : -1;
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
    err_buffer eb = {err, errlen};
    ydoc doc;
    int rc = ydoc_load_stream(&doc, path, f, (ydoc_sink){to_buffer, &eb});
    fclose(f);
    yaml_node_t *root = ydoc_root(&doc);
    const char *scene = ydoc_text(ydoc_get(&doc, root, "scene"));
    if (scene && scene[0]) snprintf(info->scene, sizeof info->scene, "%s", scene);
    yaml_node_t *rs = ydoc_get(&doc, ydoc_get(&doc, root, "scanner"), "r_S");
    if (rs) {
        int n = ydoc_seq_len(rs);
        for (int i = 0; i < n && i < 3 && rc == 0; i++)
            if (number_of(ydoc_seq_item(&doc, rs, i), &info->r_S[i])) rc = -1;
        if (n != 3 || rc)
            rc = ydoc_fail(&doc, rs, YDOC_ERR_INPUT, "scanner.r_S",
                           "expected three numbers [x, y, z] in m");
        info->r_S_from_file = rc == 0;
    }
    yaml_node_t *bh = ydoc_get(&doc, ydoc_get(&doc, root, "radar"), "beam_half_angle");
    double v;
    if (bh && rc == 0) {
        if (number_of(bh, &v) || !(v > 0.0 && v < 1.5707963267948966))
            rc = ydoc_fail(&doc, bh, YDOC_ERR_INPUT, "radar.beam_half_angle",
                           "expected an angle in rad in (0, pi/2)");
        else
            info->beam_half_angle = v;
    }
    ydoc_free(&doc);
    return rc;
}
