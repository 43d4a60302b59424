/* Drawing a saved run's frames again (rnd_ prefix): RUN_DIR/timeseries.csv, events.csv (the
 * phase names) and scene.resolved.yaml (scene name, scanner.r_S) to OUT_DIR/frames/. */
#ifndef SCANSIM_RENDER_REPLAY_H
#define SCANSIM_RENDER_REPLAY_H

#include <stddef.h>

#include "render/frames.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a replay takes from RUN_DIR/scene.resolved.yaml. */
typedef struct rnd_run_info {
    char scene[128];        /* the scene's name; the run directory's base name when absent */
    double r_S[3];          /* scanner.r_S, m in B; (5.8, 0, 0.4) when absent */
    int r_S_from_file;      /* 1 when r_S was read from the file */
    double beam_half_angle; /* radar.beam_half_angle, rad; 2 deg when absent */
} rnd_run_info;

/* Reads run_dir/scene.resolved.yaml into info (defaults when the file is absent). Returns 0, or
 * -1 with "file:line: key: message" in err (may be NULL) when the file exists but is not valid
 * YAML, scanner.r_S is not three numbers or radar.beam_half_angle not a number in (0, pi/2). */
int rnd_run_info_read(const char *run_dir, rnd_run_info *info, char *err, size_t errlen);

/* Called after each sample with the samples done and their total; ud is the caller's. */
typedef void (*rnd_progress_fn)(size_t done, size_t total, void *ud);

/* Draws the run's frames into out_dir/frames with options o (NULL: defaults). timeseries.csv is
 * read and checked whole before anything is written, so a truncated or malformed file gives an
 * error naming the file, line and column and leaves out_dir untouched. progress may be NULL;
 * stats (may be NULL) gets the writer's timings. Returns 0, or -1 with a message in err. */
int rnd_replay(const char *run_dir, const char *out_dir, const rnd_frame_options *o,
               rnd_progress_fn progress, void *ud, rnd_frame_stats *stats, char *err,
               size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
