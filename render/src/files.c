/* mkdir -p (see render/files.h). */
#define _POSIX_C_SOURCE 200809L
#include "render/files.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

int rnd_mkdir_p(const char *path, char *err, size_t errlen)
{
    char buf[4096];
    if (!path || !path[0] || snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) {
        errno = path && path[0] ? ENAMETOOLONG : ENOENT;
        if (err) snprintf(err, errlen, "%s: %s", path ? path : "(null)", strerror(errno));
        return -1;
    }
    for (char *p = buf + 1;; p++) {
        if (*p != '/' && *p) continue;
        char c = *p;
        *p = '\0';
        struct stat st;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
            int e = errno;
            if (err) snprintf(err, errlen, "%s: cannot create the directory: %s", buf, strerror(e));
            errno = e;
            return -1;
        }
        if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode)) {
            if (err) snprintf(err, errlen, "%s: exists and is not a directory", buf);
            errno = ENOTDIR;
            return -1;
        }
        *p = c;
        if (!c) return 0;
    }
}
