/* Fuzz harness: scene loading from memory (scn_scene_load_string: YAML, the schema table, the
 * checks), the resolved-scene writer and the parameters by key.
 * Properties checked on every input:
 *  - a refused scene comes with a status < 0 and a message (never a crash, leak or hang);
 *  - a loaded scene's resolved form (scn_scene_write) loads back, and written again gives the
 *    same bytes (docs/c-api.md: "YAML that loads back to the same scene");
 *  - for one key picked by the input, get_text then set_text of that text succeeds and leaves
 *    the key's text unchanged (scansim.h: get_text gives what set_text takes back). */
#include "fuzz_util.h"

#include "scansim/scansim.h"

/* The resolved file without its first two comment lines (the second names the source). */
static const char *body(const char *text)
{
    for (int k = 0; k < 2 && text; k++) {
        text = strchr(text, '\n');
        if (text) text++;
    }
    return text ? text : "";
}

static void check_key_round_trip(scn_scene *s, const uint8_t *data, size_t size)
{
    unsigned h = 2166136261u; /* FNV-1a of the input picks the key */
    for (size_t i = 0; i < size; i++) h = (h ^ data[i]) * 16777619u;
    scn_key_info info;
    if (scn_scene_key_info((int)(h % (unsigned)scn_scene_key_count()), &info)) return;
    if (strstr(info.key, "[i].")) return; /* a list element's key reads the element default:
                                            * one element is set as target.segments[0].kind */
    char before[16384], after[16384];
    scn_error err;
    if (scn_scene_get_text(s, info.key, before, sizeof before, &err)) return; /* a section */
    char msg[2048];
    int rc = scn_scene_set_text(s, info.key, before, &err);
    FUZZ_CHECK(rc == 0, "set_text(%s, get_text's '%s') failed: %s", info.key, before,
               scn_error_format(&err, msg, sizeof msg));
    FUZZ_CHECK(!scn_scene_get_text(s, info.key, after, sizeof after, &err) && !strcmp(before, after),
               "%s: '%s' set back reads '%s'", info.key, before, after);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    scn_error err;
    char msg[2048];
    scn_scene *s = scn_scene_load_string((const char *)data, size, "fuzz", &err);
    if (!s) {
        FUZZ_CHECK(err.status < 0 && err.message[0], "refused without a status and message");
        scn_error_format(&err, msg, sizeof msg);
        return 0;
    }
    char p1[512], p2[512];
    fuzz_scratch(p1, sizeof p1, "a.yaml");
    fuzz_scratch(p2, sizeof p2, "b.yaml");
    FUZZ_CHECK(scn_scene_write(s, p1, &err) == 0, "write: %s", scn_error_format(&err, msg, sizeof msg));
    scn_scene *back = scn_scene_load(p1, &err);
    FUZZ_CHECK(back, "the resolved scene does not load back: %s", scn_error_format(&err, msg, sizeof msg));
    FUZZ_CHECK(scn_scene_write(back, p2, &err) == 0, "write: %s", scn_error_format(&err, msg, sizeof msg));
    char *a = fuzz_read_file(p1, NULL), *b = fuzz_read_file(p2, NULL);
    FUZZ_CHECK(a && b && !strcmp(body(a), body(b)), "the resolved scene changes when loaded back");
    free(a);
    free(b);
    check_key_round_trip(back, data, size);
    scn_scene_free(back);
    scn_scene_free(s);
    unlink(p1);
    unlink(p2);
    return 0;
}
