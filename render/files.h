/* Files and directories of results (rnd_ prefix). */
#ifndef SCANSIM_RENDER_FILES_H
#define SCANSIM_RENDER_FILES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* mkdir -p: create path and its missing parents (mode 0777 less the umask). Returns 0, or -1
 * with errno set and, when err is not NULL, "<the directory at fault>: why" in err (a part of
 * the path that exists but is not a directory is ENOTDIR). */
int rnd_mkdir_p(const char *path, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
