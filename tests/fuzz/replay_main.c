/* Replay of fuzz inputs in the normal suite (any compiler): feeds LLVMFuzzerTestOneInput every
 * file of each directory given (sorted by name, so a failure is reproducible), and fails on
 * the first input a harness stops at (FUZZ_CHECK aborts, naming the property). A missing
 * directory is an error: the corpora are part of the source tree. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* Feed every regular file of dir. Returns the number fed, or -1. */
static int replay_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "replay: cannot open %s\n", dir);
        return -1;
    }
    char **names = NULL;
    size_t n = 0, cap = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        if (n == cap && !(names = realloc(names, (cap = cap ? 2 * cap : 64) * sizeof *names))) return -1;
        names[n++] = strdup(e->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof *names, by_name);
    int fed = 0;
    for (size_t i = 0; i < n; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        FILE *f = fopen(path, "rb");
        if (!f) continue;
        fseek(f, 0, SEEK_END);
        long len = ftell(f);
        fseek(f, 0, SEEK_SET);
        uint8_t *buf = malloc(len > 0 ? (size_t)len : 1);
        size_t got = buf && len > 0 ? fread(buf, 1, (size_t)len, f) : 0;
        fclose(f);
        fprintf(stderr, "replay: %s\n", path); /* the last line printed names a failing input */
        LLVMFuzzerTestOneInput(buf, got);
        free(buf);
        free(names[i]);
        fed++;
    }
    free(names);
    return fed;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DIR...\n", argv[0]);
        return 2;
    }
    clock_t c0 = clock();
    int total = 0;
    for (int i = 1; i < argc; i++) {
        int n = replay_dir(argv[i]);
        if (n < 0) return 1;
        total += n;
    }
    printf("replayed %d inputs in %.2f s cpu\n", total, (double)(clock() - c0) / CLOCKS_PER_SEC);
    return total > 0 ? 0 : 1;
}
