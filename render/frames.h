/* PNG frame sequences of a run through OSMesa (rnd_ prefix): the aircraft, gimbal box and
 * antenna at their simulated poses, the radar beam, the target, tracks, ground and sky, and a
 * heads-up overlay drawn with cairo.
 *
 * Use: rnd_frames_open(dir, &options) once, rnd_frames_add(state) at every output sample of the
 * simulation (in time order), rnd_frames_close() at the end. The writer decides which samples
 * become frames: frame k stands for simulated time k / fps and is drawn, as soon as a sample at
 * or after that time arrives, from whichever of the two samples bracketing k / fps is nearer
 * (no interpolation: the poses are the simulation's own). When samples come more often than
 * fps, the samples between frame times are not drawn; when they come less often, one sample is
 * drawn for every frame time it is nearest to, so frames repeat but none is skipped: frame k is
 * always at k / fps and the video keeps its speed. The trails get one point per frame.
 *
 * Frames are drawn on the calling thread (OpenGL through OSMesa, llvmpipe here) and then the
 * overlay and the PNG encoding run in worker threads, so drawing and encoding overlap. One
 * writer uses one OSMesa context: use it from one thread; several writers may exist.
 */
#ifndef SCANSIM_RENDER_FRAMES_H
#define SCANSIM_RENDER_FRAMES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Servo mode values in rnd_frame_state.mode_az / mode_el. */
enum { RND_MODE_POSITION = 0, RND_MODE_VELOCITY = 1, RND_MODE_EXTERNAL = 2 };

/* Everything one frame shows, in SI units and radians, frames as in docs/model.md section 1
 * (N north-east-down; B x forward, y right, z down; boresight +X_A). Rotation matrices are
 * row-major 3x3 and map body coordinates to N (v_N = R v_body). */
typedef struct rnd_frame_state {
    double t;              /* simulated time, s */
    double R_NB[9];        /* aircraft attitude */
    double p_B[3];         /* aircraft CG in N, m */
    double R_NG[9];        /* gimbal box attitude */
    double R_NA[9];        /* antenna attitude */
    double p_S[3];         /* scanner origin in N (gimbal and antenna origin), m */
    double r_S[3];         /* scanner origin in B, m (places the scanner in the aircraft model) */
    double alpha, epsilon; /* measured azimuth and elevation, rad */
    double alpha_d, epsilon_d; /* demanded azimuth and elevation, rad */
    int mode_az, mode_el;      /* RND_MODE_*; other values are shown as "?" */
    int has_target;            /* nonzero: target_N holds the target position (a non-finite
                                  position is taken as no target) */
    double target_N[3];        /* target position in N, m */
    double range;              /* range to the target, m; NaN when unknown */
    const char *phase;         /* phase name; may be NULL. Copied by rnd_frames_add */
    double pointing_error;     /* rad; NaN when undefined (shown as "-") */
    double beam_half_angle;    /* rad; <= 0 draws no beam */
} rnd_frame_state;

/* Fills the poses of s from the aircraft's Cardan angles psi, theta, phi (rad), CG position
 * pos_N (m, in N), azimuth alpha and elevation epsilon (rad) and scanner origin r_S in B (m):
 * R_NB = Rz(psi) Ry(theta) Rx(phi), R_NG = R_NB Rz(alpha), R_NA = R_NG Ry(epsilon),
 * p_S = pos_N + R_NB r_S; also sets s->alpha, s->epsilon and s->r_S. Other fields untouched. */
void rnd_frame_state_set_poses(rnd_frame_state *s, double psi, double theta, double phi,
                               const double pos_N[3], double alpha, double epsilon,
                               const double r_S[3]);

/* A state with no target, no phase, NaN range and pointing error, 2 deg beam, identity poses. */
rnd_frame_state rnd_frame_state_default(void);

/* Camera of a frame. */
typedef enum rnd_camera {
    RND_CAMERA_CHASE = 0, /* behind and above the aircraft, smoothed heading */
    RND_CAMERA_CLOSEUP,   /* the scanner in the opened radome, from ahead and to the right */
    RND_CAMERA_TACTICAL,  /* top-down map, north up (the paper's figure 13, live) */
    RND_CAMERA_SPLIT,     /* chase on the left, tactical on the right */
    RND_CAMERA_COUNT
} rnd_camera;

/* The camera named name ("chase", "closeup", "tactical", "split"); returns 0 and sets *out,
 * or -1 for an unknown name. */
int rnd_camera_from_name(const char *name, rnd_camera *out);

/* Name of a camera ("chase", ...); "?" for an out-of-range value. */
const char *rnd_camera_name(rnd_camera c);

/* Layers, for rnd_frame_options.layers (tests hide some to look at the others). */
enum {
    RND_LAYER_SKY = 1 << 0,
    RND_LAYER_GROUND = 1 << 1,
    RND_LAYER_AIRCRAFT = 1 << 2, /* fuselage, wings, tail */
    RND_LAYER_SCANNER = 1 << 3,  /* gimbal box and antenna dish */
    RND_LAYER_BEAM = 1 << 4,     /* translucent cone and its axis */
    RND_LAYER_TARGET = 1 << 5,
    RND_LAYER_TRAILS = 1 << 6,
    RND_LAYER_HUD = 1 << 7,
    RND_LAYER_ALL = 0xff
};

/* Options of a frame writer; start from rnd_frame_options_default(). */
typedef struct rnd_frame_options {
    int width, height; /* pixels, 16..8192 each; default 960 x 540 */
    double fps;        /* frames per simulated second, (0, 1000]; default 25 */
    rnd_camera camera; /* default RND_CAMERA_CHASE */
    unsigned layers;   /* RND_LAYER_* mask; default RND_LAYER_ALL */
    int threads;       /* encoder threads, 1..16; default 2 */
    int png_level;     /* zlib level 0..9; default 1 (see docs/render.md for why) */
    int png_filter;    /* 0 none, 1 sub, 2 up, 3 avg, 4 paeth; default 0 (none) */
} rnd_frame_options;

/* The defaults listed above. */
rnd_frame_options rnd_frame_options_default(void);

/* Checks o; returns 0, or -1 with a message naming the option (e.g. "size: 10x10 ...") in err
 * (may be NULL). */
int rnd_frame_options_check(const rnd_frame_options *o, char *err, size_t errlen);

typedef struct rnd_frames rnd_frames;

/* Creates dir and dir/frames (as mkdir -p), removes frame_*.png left there by an earlier run,
 * checks that a file can be written there, creates the OSMesa context and starts the encoder
 * threads. o may be NULL (defaults). Returns NULL on failure with a message naming the path or
 * option in err (may be NULL); nothing is left in dir/frames then. */
rnd_frames *rnd_frames_open(const char *dir, const rnd_frame_options *o, char *err, size_t errlen);

/* One output sample (s->t must not decrease). Draws every frame that falls due and queues it for
 * encoding (blocks while all frame buffers are being encoded). Returns 0, or < 0 after a failure
 * (an earlier frame's file could not be written, a decreasing or non-finite time, a pose that is
 * not finite, or a NULL state); the message is then in rnd_frames_error(), and every later call
 * returns < 0 at once. */
int rnd_frames_add(rnd_frames *w, const rnd_frame_state *s);

/* Medians over the frames of one writer, ms, and totals (filled by rnd_frames_close). */
typedef struct rnd_frame_stats {
    long frames;        /* frames written */
    double draw_ms;     /* OpenGL calls until glFinish (llvmpipe rasterises at the finish) */
    double readback_ms; /* copy of the finished frame into an encoder buffer */
    double overlay_ms;  /* cairo heads-up overlay (worker thread) */
    double encode_ms;   /* PNG encoding and file write (worker thread) */
    double wall_s;      /* from open to the end of close */
} rnd_frame_stats;

/* Waits for the encoders and frees everything. Returns 0 when every frame was written, < 0
 * otherwise, with the first error in err (may be NULL). stats (may be NULL) receives the
 * timings. Safe on NULL (returns 0). */
int rnd_frames_close(rnd_frames *w, rnd_frame_stats *stats, char *err, size_t errlen);

/* Number of frames drawn so far (queued or written). Returns 0 for NULL. */
long rnd_frames_count(const rnd_frames *w);

/* The first error message, or "" when there was none. Never NULL (also for w NULL). */
const char *rnd_frames_error(const rnd_frames *w);

#ifdef __cplusplus
}
#endif
#endif
