/* Finding and opening a module of render/ (module_open.h). */
#define _GNU_SOURCE /* dladdr1, RTLD_NODELETE, realpath */
#include "module_open.h"

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <link.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int rnd_module_own_dir(const void *addr, char *dir, size_t len)
{
    Dl_info info;
    struct link_map *map = NULL;
    char where[PATH_MAX];
    if (!len) return -1;
    dir[0] = '\0';
    if (!dladdr1(addr, &info, (void **)&map, RTLD_DL_LINKMAP)) return -1;
    if (map && map->l_name && map->l_name[0]) {
        snprintf(where, sizeof where, "%s", map->l_name);
    } else {
        ssize_t n = readlink("/proc/self/exe", where, sizeof where - 1);
        if (n <= 0 || (size_t)n >= sizeof where - 1) return -1;
        where[n] = '\0';
    }
    /* through symbolic links to the real file, so that lib/scansim/ is the one installed beside
     * it, not beside a link to it (and a relative LD_LIBRARY_PATH stays right after a chdir) */
    char real[PATH_MAX];
    if (!realpath(where, real)) return -1;
    char *slash = strrchr(real, '/');
    if (!slash) return -1;
    *slash = '\0';
    snprintf(dir, len, "%s", real[0] ? real : "/");
    return 0;
}

/* Whether dlopen's failure, its message e, stands as long as the files stay as they are. dlopen
 * tells why only in words: a file it needs that is absent ends the message in strerror(ENOENT),
 * in the locale dlerror writes in, and a symbol that no library has is glibc's "undefined
 * symbol", never translated (it holds the symbol's name); anything else may pass (too many open
 * files, out of memory) and is tried again, as is a message this does not recognise. */
static int dlopen_failure_lasts(const char *e)
{
    char buf[256];
    const char *absent = strerror_r(ENOENT, buf, sizeof buf); /* GNU's: returns the text */
    size_t ne = e ? strlen(e) : 0, na = strlen(absent);
    if (!e) return 0;
    return (ne >= na && !strcmp(e + ne - na, absent)) || strstr(e, "undefined symbol") != NULL;
}

const void *rnd_module_open(const char *dir, const char *const *rel, size_t nrel, const char *name,
                            const char *entry, int (*accept)(const void *table), const char *what,
                            char *why, size_t whylen, int *lasting)
{
    char path[PATH_MAX], tried[1024] = "";
    int found = 0; /* a candidate that exists but could not be used: its reason is the answer */
    int passing = 0; /* a candidate failed for a reason that may pass */
    if (whylen) why[0] = '\0';
    for (size_t k = 0; k < nrel; k++) {
        int again = 0; /* a layout's relative path may equal another's (bin/../lib) */
        for (size_t j = 0; j < k; j++) again |= !strcmp(rel[j], rel[k]);
        if (again) continue;
        snprintf(path, sizeof path, "%s%s/scansim/%s", dir, rel[k], name);
        if (access(path, F_OK) != 0) {
            passing |= errno != ENOENT && errno != ENOTDIR;
            size_t used = strlen(tried);
            snprintf(tried + used, sizeof tried - used, "%s%.300s", used ? ", " : "", path);
            continue;
        }
        void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
        if (!h) {
            const char *e = dlerror(); /* e.g. a library the module needs is missing */
            if (whylen && !found) snprintf(why, whylen, "%s", e ? e : path);
            passing |= !dlopen_failure_lasts(e);
            found = 1;
            continue;
        }
        const void *(*fn)(void) = NULL;
        void *sym = dlsym(h, entry);
        memcpy(&fn, &sym, sizeof fn); /* POSIX: a data pointer that is a function's */
        const void *table = fn ? fn() : NULL;
        if (table && accept(table)) return table;
        if (whylen && !found) snprintf(why, whylen, "%.500s: not the %s of this build", path, what);
        found = 1;
    }
    if (whylen && !found) snprintf(why, whylen, "not found; looked for %s", tried);
    if (lasting) *lasting = !passing;
    return NULL;
}
