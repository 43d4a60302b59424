/* The journal of a sweep: DIR/journal.csv, complete rows in completion order, and
 * DIR/results.csv made from it sorted by index (journal.c). Internal to study/. */
#ifndef SCANSIM_STUDY_JOURNAL_H
#define SCANSIM_STUDY_JOURNAL_H

#include "study/std_sweep.h"

#include <stdio.h>

typedef struct std_journal {
    FILE *f;
    char path[1100];
    char dir[1024];
    long rows;             /* rows of the design */
    unsigned char *done;   /* done[i]: row i is in the journal */
    long ndone;
} std_journal;

/* Open (or create) the journal of sw in dir, creating dir. An existing journal must be this
 * sweep's (same file and scene text); its complete rows are marked done and a half-written
 * last line is cut off. Returns 0 or -1 with err filled. */
int std_journal_open(const std_sweep *sw, const char *dir, std_journal *j, char *err, size_t len);

/* Append one complete row line (ending in '\n') for index and flush it. Returns 0 or -1. */
int std_journal_append(std_journal *j, long index, const char *line);

/* Write DIR/results.csv (header and every journal row, sorted by index) through a temporary
 * file and a rename, and count the failed rows. Returns 0 or -1 with err filled. */
int std_journal_results(const std_sweep *sw, std_journal *j, long *failed, char *err, size_t len);

/* Close the journal (safe on a zeroed one). */
void std_journal_close(std_journal *j);


#endif
