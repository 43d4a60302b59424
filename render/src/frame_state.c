/* The frame state's poses from Cardan angles, defaults, camera names and option checks. */
#include "scansim/units.h"
#include "render/frames.h"
#include "render_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void rnd_frame_state_set_poses(rnd_frame_state *s, double psi, double theta, double phi,
                               const double pos_N[3], double alpha, double epsilon,
                               const double r_S[3])
{
    double rz[9], ry[9], rx[9], tmp[9];
    rnd_rot_z(psi, rz);
    rnd_rot_y(theta, ry);
    rnd_rot_x(phi, rx);
    rnd_mat_mul(rz, ry, tmp);
    rnd_mat_mul(tmp, rx, s->R_NB);
    rnd_rot_z(alpha, rz);
    rnd_mat_mul(s->R_NB, rz, s->R_NG);
    rnd_rot_y(epsilon, ry);
    rnd_mat_mul(s->R_NG, ry, s->R_NA);
    double off[3];
    rnd_mat_vec(s->R_NB, r_S, off);
    for (int i = 0; i < 3; i++) {
        s->p_B[i] = pos_N[i];
        s->p_S[i] = pos_N[i] + off[i];
        s->r_S[i] = r_S[i];
    }
    s->alpha = alpha;
    s->epsilon = epsilon;
}

rnd_frame_state rnd_frame_state_default(void)
{
    rnd_frame_state s;
    memset(&s, 0, sizeof s);
    static const double zero[3] = {0, 0, 0}, r_S[3] = {5.8, 0.0, 0.4};
    rnd_frame_state_set_poses(&s, 0, 0, 0, zero, 0, 0, r_S);
    s.range = NAN;
    s.pointing_error = NAN;
    s.beam_half_angle = 2.0 * SCN_PI / 180.0;
    return s;
}

static const char *const camera_names[RND_CAMERA_COUNT] = {"chase", "closeup", "tactical", "split"};

int rnd_camera_from_name(const char *name, rnd_camera *out)
{
    for (int i = 0; name && i < RND_CAMERA_COUNT; i++)
        if (!strcmp(name, camera_names[i])) {
            *out = (rnd_camera)i;
            return 0;
        }
    return -1;
}

const char *rnd_camera_name(rnd_camera c)
{
    return (c >= 0 && c < RND_CAMERA_COUNT) ? camera_names[c] : "?";
}

rnd_frame_options rnd_frame_options_default(void)
{
    rnd_frame_options o = {.width = 960,
                           .height = 540,
                           .fps = 25.0,
                           .camera = RND_CAMERA_CHASE,
                           .layers = RND_LAYER_ALL,
                           .threads = 2,
                           .png_level = 1,
                           .png_filter = 0};
    return o;
}

int rnd_frame_options_check(const rnd_frame_options *o, char *err, size_t errlen)
{
    const char *what = NULL;
    char msg[160];
    if (!o)
        what = "options: NULL";
    else if (o->width < 16 || o->width > 8192 || o->height < 16 || o->height > 8192) {
        snprintf(msg, sizeof msg, "size: %dx%d is out of range (16..8192 each)", o->width,
                 o->height);
        what = msg;
    } else if (!(o->fps > 0.0 && o->fps <= 1000.0)) {
        snprintf(msg, sizeof msg, "fps: %g is out of range (0 < fps <= 1000)", o->fps);
        what = msg;
    } else if (o->camera < 0 || o->camera >= RND_CAMERA_COUNT)
        what = "camera: unknown";
    else if (o->threads < 1 || o->threads > 16)
        what = "threads: must be 1..16";
    else if (o->png_level < 0 || o->png_level > 9)
        what = "png_level: must be 0..9";
    else if (o->png_filter < 0 || o->png_filter > 4)
        what = "png_filter: must be 0..4";
    if (!what) return 0;
    if (err) snprintf(err, errlen, "%s", what);
    return -1;
}
