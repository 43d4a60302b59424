/* Private to render/: small 3D maths, the camera views, the OpenGL scene drawer and the cairo
 * overlay shared by the frame writer's files. */
#ifndef SCANSIM_RENDER_INTERNAL_H
#define SCANSIM_RENDER_INTERNAL_H

#include "scansim/units.h"
#include "render/frames.h"

#include <stddef.h>
#include <stdint.h>

/* ---- 3x3 row-major rotations and vectors (math3.c) */
void rnd_rot_x(double a, double R[9]);
void rnd_rot_y(double a, double R[9]);
void rnd_rot_z(double a, double R[9]);
void rnd_mat_mul(const double A[9], const double B[9], double C[9]);   /* C = A B */
void rnd_mat_vec(const double A[9], const double v[3], double out[3]); /* out = A v */
double rnd_norm3(const double v[3]);

/* ---- one camera's view of the scene in a viewport (views.c) */
typedef struct rnd_view {
    int x, y, w, h;     /* viewport, pixels, (x, y) the top-left corner of the frame */
    double eye[3];      /* camera position in N, m */
    double rot[9];      /* world (N) to camera rotation, rows: right, up, backward */
    int ortho;          /* 0 perspective, 1 orthographic */
    double fovy;        /* perspective: vertical field of view, rad */
    double half_h;      /* orthographic: half the viewport height, m */
    double znear, zfar; /* m */
    double model_scale; /* aircraft drawn this many times its size (tactical map icon) */
    int cut_radome;     /* draw the radome as an open wire frame */
    const char *title;  /* viewport title in a layout, or NULL */
} rnd_view;

/* Smoothed camera state carried from frame to frame. */
typedef struct rnd_camera_memory {
    int started;
    double heading;  /* chase: smoothed heading, rad (unwrapped) */
    double map_half; /* tactical: half height of the map, m (grows only) */
} rnd_camera_memory;

/* A trail of points in N (the aircraft's or the target's track). */
typedef struct rnd_trail {
    double (*p)[3];
    size_t n, cap;
} rnd_trail;

/* Appends p to t; returns 0 or -1 when out of memory. */
int rnd_trail_push(rnd_trail *t, const double p[3]);
void rnd_trail_free(rnd_trail *t);

/* The views of camera c for state s in a w x h frame (1 or 2 views; returns the number), with
 * mem updated for smoothing (dt the time since the previous frame, s). */
int rnd_views_make(rnd_camera c, const rnd_frame_state *s, const rnd_trail *aircraft,
                   const rnd_trail *target, int w, int h, double dt, rnd_camera_memory *mem,
                   rnd_view views[2]);

/* Projects p (in N) through view v: pixel coordinates in the frame (top-left origin). Returns 0,
 * or -1 when p is behind the camera. */
int rnd_view_project(const rnd_view *v, const double p[3], double *px, double *py);

/* Font size of the overlay, px, for a frame h pixels high (14 px at 540 rows); distance marks
 * use 0.8 of it. Shared by the drawer (which places marks) and the overlay (which draws them). */
static inline double rnd_font_px(int h)
{
    double fs = h / 38.0;
    return fs < 8.0 ? 8.0 : fs > 30.0 ? 30.0 : fs;
}

/* ---- text labels placed by the drawer and drawn by the overlay */
#define RND_MAX_LABELS 48
typedef struct rnd_label {
    float x, y; /* pixels, top-left origin */
    char text[24];
} rnd_label;

/* ---- the OpenGL scene through OSMesa (scene_gl.c) */
typedef struct rnd_gl rnd_gl;

/* An OSMesa context drawing into a w x h BGRA buffer with row 0 at the top (cairo's ARGB32 on
 * a little-endian machine). Returns NULL with a message in err on failure. */
rnd_gl *rnd_gl_create(int w, int h, char *err, size_t errlen);
void rnd_gl_destroy(rnd_gl *g);

/* Draws the views (the given layers) and waits for the pixels (glFinish); labels for the grid
 * distance marks are appended to labels (*nlabels updated). Returns the pixel buffer (w*h*4
 * bytes, owned by g, valid until the next draw). */
const uint8_t *rnd_gl_draw(rnd_gl *g, const rnd_view *views, int nviews, const rnd_frame_state *s,
                           const rnd_trail *aircraft, const rnd_trail *target, unsigned layers,
                           rnd_label *labels, int *nlabels);

/* ---- the OpenGL drawer as a loadable module (gl_entry.c in it, gl_module.c loads it)
 * OSMesa brings LLVM (llvmpipe): linked into the program it cost every scansim command ~85 ms
 * of start-up, drawing frames or not. So scene_gl.c and models_gl.c are built into
 * libscansim_render_gl.so, which the frame writer loads when it opens. */
typedef struct rnd_gl_api {
    int version; /* RND_GL_API_VERSION of the module */
    rnd_gl *(*create)(int w, int h, char *err, size_t errlen);
    void (*destroy)(rnd_gl *g);
    const uint8_t *(*draw)(rnd_gl *g, const rnd_view *views, int nviews, const rnd_frame_state *s,
                           const rnd_trail *aircraft, const rnd_trail *target, unsigned layers,
                           rnd_label *labels, int *nlabels);
} rnd_gl_api;

#define RND_GL_API_VERSION 1
#define RND_GL_MODULE_ENTRY "rnd_gl_module_api" /* const rnd_gl_api *rnd_gl_module_api(void) */

/* The drawer's functions from the module: found in "scansim/" beside the library or program
 * that holds this code (lib/scansim/ for an installed or built program, whose bin/ or tests/
 * is beside lib/), loaded once and never unloaded. NULL with a message naming what was looked
 * for in err. */
const rnd_gl_api *rnd_gl_module_load(char *err, size_t errlen);

/* ---- the heads-up overlay through cairo (hud.c) */
#define RND_STRIP_POINTS 256
typedef struct rnd_hud_data {
    rnd_frame_state s; /* phase points into phase_buf */
    char phase_buf[64];
    rnd_camera camera;
    int nviews;
    rnd_view views[2];
    int nstrip; /* azimuth-time strip: the last frames' t, alpha, alpha_d */
    float strip_t[RND_STRIP_POINTS], strip_az[RND_STRIP_POINTS], strip_azd[RND_STRIP_POINTS];
    int nlabels;
    rnd_label labels[RND_MAX_LABELS];
} rnd_hud_data;

/* Draws the overlay onto a w x h ARGB32 image (stride w*4). Returns 0, or -1 with a message. */
int rnd_hud_draw(uint8_t *pixels, int w, int h, const rnd_hud_data *d, unsigned layers, char *err,
                 size_t errlen);

#endif
