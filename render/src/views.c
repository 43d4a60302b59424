/* Camera views: chase (smoothed heading), scanner close-up, tactical map, and the split layout. */
#include "scansim/units.h"
#include "render_internal.h"

#include <math.h>
#include <string.h>


/* rot rows: right, up, backward of a camera at eye looking at target with up direction up. */
static void look_at(const double eye[3], const double target[3], const double up[3], double rot[9])
{
    double f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
    double n = rnd_norm3(f);
    for (int i = 0; i < 3; i++)
        f[i] /= n;
    double r[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2],
                   f[0] * up[1] - f[1] * up[0]};
    n = rnd_norm3(r);
    for (int i = 0; i < 3; i++)
        r[i] /= n;
    double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    for (int i = 0; i < 3; i++) {
        rot[i] = r[i];
        rot[3 + i] = u[i];
        rot[6 + i] = -f[i];
    }
}

static double wrap_pi(double a)
{
    return atan2(sin(a), cos(a));
}

/* Behind and above the aircraft; the heading follows the aircraft's with a 0.5 s lag so that a
 * turn is seen from outside, while bank and pitch show against the level horizon. */
static void chase_view(const rnd_frame_state *s, double dt, rnd_camera_memory *mem, rnd_view *v)
{
    double psi = atan2(s->R_NB[3], s->R_NB[0]);
    if (!mem->started)
        mem->heading = psi;
    else
        mem->heading += wrap_pi(psi - mem->heading) * (1.0 - exp(-dt / 0.5));
    double c = cos(mem->heading), sn = sin(mem->heading);
    double eye[3] = {s->p_B[0] - 34.0 * c, s->p_B[1] - 34.0 * sn, s->p_B[2] - 8.0};
    static const double up[3] = {0, 0, -1};
    memcpy(v->eye, eye, sizeof eye);
    look_at(eye, s->p_B, up, v->rot);
    v->fovy = 40.0 * SCN_DEG;
    v->znear = 1.0;
    v->zfar = 250e3;
}

/* Fixed to the aircraft, ahead of the nose, to the right and above, looking at the scanner. */
static void closeup_view(const rnd_frame_state *s, rnd_view *v)
{
    double eye_B[3] = {s->r_S[0] + 2.1, s->r_S[1] + 1.5, s->r_S[2] - 0.9};
    double tgt_B[3] = {s->r_S[0] - 0.1, s->r_S[1], s->r_S[2] + 0.05};
    double up_B[3] = {0, 0, -1}, eye[3], tgt[3], up[3];
    rnd_mat_vec(s->R_NB, eye_B, eye);
    rnd_mat_vec(s->R_NB, tgt_B, tgt);
    rnd_mat_vec(s->R_NB, up_B, up);
    for (int i = 0; i < 3; i++) {
        eye[i] += s->p_B[i];
        tgt[i] += s->p_B[i];
    }
    memcpy(v->eye, eye, sizeof eye);
    look_at(eye, tgt, up, v->rot);
    v->fovy = 38.0 * SCN_DEG;
    v->znear = 0.05;
    v->zfar = 250e3;
    v->cut_radome = 1;
}

static void bbox_add(double lo[2], double hi[2], const double p[3])
{
    for (int i = 0; i < 2; i++) {
        if (p[i] < lo[i]) lo[i] = p[i];
        if (p[i] > hi[i]) hi[i] = p[i];
    }
}

/* Top-down, north up, east right; the map holds both tracks and only ever zooms out. */
static void tactical_view(const rnd_frame_state *s, const rnd_trail *ac, const rnd_trail *tg,
                          rnd_camera_memory *mem, rnd_view *v)
{
    double lo[2] = {s->p_B[0], s->p_B[1]}, hi[2] = {s->p_B[0], s->p_B[1]};
    double zmin = fmin(s->p_B[2], 0.0);
    for (size_t i = 0; ac && i < ac->n; i++)
        bbox_add(lo, hi, ac->p[i]);
    for (size_t i = 0; tg && i < tg->n; i++)
        bbox_add(lo, hi, tg->p[i]);
    if (s->has_target) {
        bbox_add(lo, hi, s->target_N);
        zmin = fmin(zmin, s->target_N[2]);
    }
    /* centred half-way between the tracks' box and the aircraft, so the aircraft stays well
     * inside the map while it grows the box; everything within 85 % of the half-size */
    double aspect = (double)v->w / v->h;
    double c[2] = {0.5 * (0.5 * (lo[0] + hi[0]) + s->p_B[0]),
                   0.5 * (0.5 * (lo[1] + hi[1]) + s->p_B[1])};
    double dx = fmax(hi[0] - c[0], c[0] - lo[0]), dy = fmax(hi[1] - c[1], c[1] - lo[1]);
    double need = fmax(dx, dy / aspect) / 0.85;
    need = fmax(need, 1500.0);
    if (need > mem->map_half) mem->map_half = need;
    double eye[3] = {c[0], c[1], zmin - 1000.0};
    double tgt[3] = {eye[0], eye[1], 0.0};
    static const double north[3] = {1, 0, 0};
    memcpy(v->eye, eye, sizeof eye);
    look_at(eye, tgt, north, v->rot);
    v->ortho = 1;
    v->half_h = mem->map_half;
    v->znear = 1.0;
    v->zfar = -zmin + 3000.0;
    /* the aircraft is drawn about 56 px long (it is 16 m) so that it is seen on the map */
    double m_per_px = 2.0 * v->half_h / v->h;
    v->model_scale = fmax(1.0, 56.0 * m_per_px / 16.0);
}

int rnd_views_make(rnd_camera c, const rnd_frame_state *s, const rnd_trail *aircraft,
                   const rnd_trail *target, int w, int h, double dt, rnd_camera_memory *mem,
                   rnd_view views[2])
{
    memset(views, 0, 2 * sizeof views[0]);
    int n = 1;
    for (int i = 0; i < 2; i++) {
        views[i].model_scale = 1.0;
        views[i].w = w;
        views[i].h = h;
    }
    switch (c) {
    case RND_CAMERA_CLOSEUP:
        closeup_view(s, &views[0]);
        break;
    case RND_CAMERA_TACTICAL:
        tactical_view(s, aircraft, target, mem, &views[0]);
        break;
    case RND_CAMERA_SPLIT:
        n = 2;
        views[0].w = w / 2;
        views[1].x = w / 2;
        views[1].w = w - w / 2;
        chase_view(s, dt, mem, &views[0]);
        tactical_view(s, aircraft, target, mem, &views[1]);
        views[0].title = "CHASE";
        views[1].title = "TACTICAL";
        break;
    default:
        chase_view(s, dt, mem, &views[0]);
        break;
    }
    mem->started = 1;
    return n;
}

int rnd_view_project(const rnd_view *v, const double p[3], double *px, double *py)
{
    double d[3] = {p[0] - v->eye[0], p[1] - v->eye[1], p[2] - v->eye[2]}, c[3];
    rnd_mat_vec(v->rot, d, c);
    double aspect = (double)v->w / v->h, nx, ny;
    if (v->ortho) {
        nx = c[0] / (v->half_h * aspect);
        ny = c[1] / v->half_h;
    } else {
        if (c[2] > -v->znear) return -1;
        double f = 1.0 / tan(0.5 * v->fovy);
        nx = f / aspect * c[0] / -c[2];
        ny = f * c[1] / -c[2];
    }
    *px = v->x + 0.5 * (nx + 1.0) * v->w;
    *py = v->y + 0.5 * (1.0 - ny) * v->h;
    return 0;
}
