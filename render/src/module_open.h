/* Finding and opening a module of render/ (the drawing module, draw_module.h; the OpenGL
 * drawer, render_internal.h): what both loaders share. Private to render/; compiled into the
 * library and into the drawing module, each of which loads one. */
#ifndef SCANSIM_RENDER_MODULE_OPEN_H
#define SCANSIM_RENDER_MODULE_OPEN_H

#include <stddef.h>

/* The directory of the file (library, module or program) that holds the object at addr, with
 * symbolic links resolved: dladdr's link map names a library or module by its path; a program
 * by its argv[0], which has no directory when it was found through PATH, so a program's is
 * /proc/self/exe's. Returns 0, or -1 when it cannot be told (dir is then ""): the loaders then
 * say so rather than look in the working directory. */
int rnd_module_own_dir(const void *addr, char *dir, size_t len);

/* Open name in dir + rel[k] + "/scansim/" for k = 0, 1, ... until one opens whose function
 * entry returns a table that accept() takes (the module of this build). Returns the table, or
 * NULL with the reason in why: for the first candidate that exists, why it could not be used
 * (the loader's message, e.g. a library the module needs is missing, or "not the <what> of
 * this build"); when none exists, "not found; looked for" and every path tried. *lasting (lasting
 * may be NULL) says whether the answer stands for the life of the process unless files change:
 * 1 when every candidate is absent, lacks the entry, is of another build, or needs a file or
 * symbol that is absent; 0 when one failed for a reason that may pass (too many open files, out
 * of memory), so that the caller tries again at the next use. A module
 * opened is never unloaded (RTLD_NODELETE): PLplot, pango, fontconfig and Mesa behind the
 * modules keep state for the life of the process. */
const void *rnd_module_open(const char *dir, const char *const *rel, size_t nrel, const char *name,
                            const char *entry, int (*accept)(const void *table), const char *what,
                            char *why, size_t whylen, int *lasting);

#endif
