#define _POSIX_C_SOURCE 200809L
/* The resolved scene: every value a run used, written from the schema (SI units, radians,
 * numbers in their shortest exact form) so that it loads back to the same scene. */
#include <stdio.h>
#include <string.h>

#include "error_internal.h"
#include "scene/scene.h"
#include "scene_io.h"
#include "schema.h"

/* A YAML double-quoted scalar: backslash and double quote escaped, control bytes as \xNN. */
static void write_quoted(FILE *f, const char *text)
{
    fputc('"', f);
    for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
        if (*c == '"' || *c == '\\') fprintf(f, "\\%c", *c);
        else if (*c < 0x20) fprintf(f, "\\x%02x", *c);
        else fputc(*c, f);
    }
    fputc('"', f);
}

/* The value of one key in YAML flow style, as a file would give it. */
static void write_flow(FILE *f, const scene_key *k, const char *base)
{
    char a[32], b[32], c[32];
    const void *v = base + k->offset;
    switch (k->kind) {
    case SCENE_K_NUMBER: fputs(scene_format_number(a, sizeof a, *(const double *)v), f); break;
    case SCENE_K_VEC3: {
        const double *x = v;
        fprintf(f, "[%s, %s, %s]", scene_format_number(a, sizeof a, x[0]), scene_format_number(b, sizeof b, x[1]),
                scene_format_number(c, sizeof c, x[2]));
        break;
    }
    case SCENE_K_BOOL: fputs(*(const int *)v ? "true" : "false", f); break;
    case SCENE_K_ENUM: fputs(scene_enum_name(k, *(const int *)v), f); break;
    case SCENE_K_STRING: write_quoted(f, v); break;
    case SCENE_K_STEPS: {
        const msn_step *st = (const msn_step *)(base + k->aux);
        fputc('[', f);
        for (int i = 0; i < *(const int *)v; i++)
            fprintf(f, "%s{t: %s, angle: %s}", i ? ", " : "", scene_format_number(a, sizeof a, st[i].t),
                    scene_format_number(b, sizeof b, st[i].angle));
        fputc(']', f);
        break;
    }
    case SCENE_K_POINTS: {
        const double (*pt)[3] = (const double (*)[3])(base + k->aux);
        fputc('[', f);
        for (int i = 0; i < *(const int *)v; i++)
            fprintf(f, "%s[%s, %s, %s]", i ? ", " : "", scene_format_number(a, sizeof a, pt[i][0]),
                    scene_format_number(b, sizeof b, pt[i][1]), scene_format_number(c, sizeof c, pt[i][2]));
        fputc(']', f);
        break;
    }
    case SCENE_K_SECTION:
        fputc('{', f);
        for (const scene_key *c2 = k->keys; c2->name; c2++) {
            fprintf(f, "%s%s: ", c2 == k->keys ? "" : ", ", c2->name);
            write_flow(f, c2, v);
        }
        fputc('}', f);
        break;
    case SCENE_K_LIST:
        fputc('[', f);
        for (int i = 0; i < *(const int *)v; i++) {
            const char *el = base + k->aux + (size_t)i * k->elem;
            fprintf(f, "%s{", i ? ", " : "");
            for (const scene_key *c2 = k->keys; c2->name; c2++) {
                fprintf(f, "%s%s: ", c2 == k->keys ? "" : ", ", c2->name);
                write_flow(f, c2, el);
            }
            fputc('}', f);
        }
        fputc(']', f);
        break;
    case SCENE_K_DERIVED: break; /* keys.c writes the list: it needs the whole scene */
    }
}

int scene_flow_text(const scene_key *k, const void *base, char *buf, size_t len)
{
    FILE *f = fmemopen(buf, len, "w");
    if (!f) return -1;
    write_flow(f, k, base);
    int bad = ferror(f);
    long n = ftell(f);
    fclose(f);
    return bad || n < 0 || (size_t)n >= len ? -1 : 0;
}

/* dash: the first key is a list item's ("- key:" at indent - 2). */
static void write_table(FILE *f, int indent, const scene_key *table, const char *base,
                        const char *prefix, const scn_scene *s, int dash)
{
    char a[32], b[32], c[32], path[200];
    for (const scene_key *k = table; k->name; k++) {
        const void *v = base + k->offset;
        snprintf(path, sizeof path, "%.150s%s%s", prefix, prefix[0] ? "." : "", k->name);
        if (dash && k == table) fprintf(f, "%*s- %s:", indent - 2, "", k->name);
        else fprintf(f, "%*s%s:", indent, "", k->name);
        switch (k->kind) {
        case SCENE_K_NUMBER: {
            const char *from = scene_derived_from(s, path);
            fprintf(f, " %s    # %s%s%s\n", scene_format_number(a, sizeof a, *(const double *)v), k->unit,
                    from ? ", derived: " : "", from ? from : "");
            break;
        }
        case SCENE_K_VEC3: {
            const double *x = v;
            fprintf(f, " [%s, %s, %s]    # %s\n", scene_format_number(a, sizeof a, x[0]),
                    scene_format_number(b, sizeof b, x[1]), scene_format_number(c, sizeof c, x[2]),
                    k->unit);
            break;
        }
        case SCENE_K_BOOL: fprintf(f, " %s\n", *(const int *)v ? "true" : "false"); break;
        case SCENE_K_ENUM: fprintf(f, " %s\n", scene_enum_name(k, *(const int *)v)); break;
        case SCENE_K_STRING:
            fputc(' ', f);
            write_quoted(f, v);
            fputc('\n', f);
            break;
        case SCENE_K_STEPS: {
            int n = *(const int *)v;
            const msn_step *st = (const msn_step *)(base + k->aux);
            fprintf(f, n ? "\n" : " []\n");
            for (int i = 0; i < n; i++)
                fprintf(f, "%*s  - {t: %s, angle: %s}\n", indent, "",
                        scene_format_number(a, sizeof a, st[i].t),
                        scene_format_number(b, sizeof b, st[i].angle));
            break;
        }
        case SCENE_K_DERIVED: {
            const char *sep = " [";
            for (int i = 0; i < 64; i++) {
                const char *key = scene_derived_key(i);
                if (!key) break;
                if (scene_derived_from(s, key)) {
                    fprintf(f, "%s%s", sep, key);
                    sep = ", ";
                }
            }
            fprintf(f, "%s\n", sep[0] == ' ' ? " []" : "]");
            break;
        }
        case SCENE_K_SECTION:
            fputc('\n', f);
            write_table(f, indent + 2, k->keys, (const char *)v, path, s, 0);
            break;
        case SCENE_K_LIST: {
            int n = *(const int *)v;
            fprintf(f, n ? "\n" : " []\n");
            for (int i = 0; i < n; i++) {
                char ipath[220];
                snprintf(ipath, sizeof ipath, "%s[%d]", path, i);
                write_table(f, indent + 4, k->keys, base + k->aux + (size_t)i * k->elem, ipath, s, 1);
            }
            break;
        }
        case SCENE_K_POINTS: {
            int n = *(const int *)v;
            const double (*pt)[3] = (const double (*)[3])(base + k->aux);
            fprintf(f, " [");
            for (int i = 0; i < n; i++)
                fprintf(f, "%s[%s, %s, %s]", i ? ", " : "", scene_format_number(a, sizeof a, pt[i][0]),
                        scene_format_number(b, sizeof b, pt[i][1]), scene_format_number(c, sizeof c, pt[i][2]));
            fprintf(f, "]    # %s\n", k->unit);
            break;
        }
        }
    }
}

int scn_scene_write(const scn_scene *s, const char *path, scn_error *err)
{
    if (!s || !path) return scn_error_set(err, SCN_ERR_ARGUMENT, path, 0, NULL, "NULL argument");
    FILE *f = fopen(path, "w");
    if (!f) return scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "cannot open for writing");
    /* the same writer serves a run's scene.resolved.yaml and `scansim scene default` */
    fprintf(f, "# Resolved scene: every value of this scene, defaults included (SI units, "
               "radians).\n");
    fprintf(f, "# Loaded from: %s\n", s->file[0] ? s->file : "(no file: the defaults and the values set in code)");
    write_table(f, 0, scene_schema, (const char *)s, "", s, 0);
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) return scn_error_set(err, SCN_ERR_IO, path, 0, NULL, "write failed");
    return SCN_OK;
}
