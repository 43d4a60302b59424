/* What the fuzz harnesses share: a scratch file of this process, and the finding macro. A
 * harness is one LLVMFuzzerTestOneInput; clang's libFuzzer drives it (`make fuzz`), and
 * tests/fuzz/replay_main.c feeds it every file of the corpora and the regression inputs in
 * the normal suite (gcc). */
#ifndef SCANSIM_FUZZ_UTIL_H
#define SCANSIM_FUZZ_UTIL_H

#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A property the code promises does not hold: stop here, so the fuzzer keeps the input (and
 * the replay fails with the message). */
#define FUZZ_CHECK(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "fuzz finding: %s:%d: ", __FILE__, __LINE__);                          \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

/* A path for scratch file `what` of this process (under TMPDIR or /tmp), in buf. */
static inline const char *fuzz_scratch(char *buf, size_t len, const char *what)
{
    const char *dir = getenv("TMPDIR");
    snprintf(buf, len, "%s/scansim-fuzz-%ld-%s", dir && *dir ? dir : "/tmp", (long)getpid(), what);
    return buf;
}

/* Write data to path. Returns 0 or -1. */
static inline int fuzz_write_file(const char *path, const uint8_t *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f) return -1;
    size_t n = size ? fwrite(data, 1, size, f) : 0;
    return fclose(f) == 0 && n == size ? 0 : -1;
}

/* The whole of path, NUL-terminated, or NULL (free it). */
static inline char *fuzz_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0;) {
        n += got;
        if (n + 1 == cap) {
            char *bigger = realloc(buf, cap *= 2);
            if (!bigger) free(buf);
            buf = bigger;
        }
    }
    fclose(f);
    if (buf) buf[n] = '\0';
    if (len) *len = n;
    return buf;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
