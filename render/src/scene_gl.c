/* The 3D scene through OSMesa's fixed-function OpenGL: sky, ground grid, the three bodies at
 * their poses, the target, trails and the translucent beam, for each view of a frame. */
#include "scansim/units.h"
#include "models_gl.h"
#include "render_internal.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct rnd_gl {
    OSMesaContext ctx;
    int w, h;
    uint8_t *pixels; /* w*h*4, BGRA, row 0 at the top */
    GLuint models;
};

/* Beam axis and target colours are pure and unlit so that tests can find them. */
static const float beam_axis_rgb[3] = {1.0f, 0.86f, 0.0f};
static const float target_rgb[3] = {0.95f, 0.08f, 0.08f};
static const float ground_rgb[3] = {0.30f, 0.40f, 0.24f};
static const float haze_rgb[4] = {0.74f, 0.82f, 0.90f, 1.0f};

rnd_gl *rnd_gl_create(int w, int h, char *err, size_t errlen)
{
    rnd_gl *g = calloc(1, sizeof *g);
    if (g) g->pixels = malloc((size_t)w * h * 4);
    if (!g || !g->pixels) {
        if (err) snprintf(err, errlen, "out of memory for a %dx%d frame", w, h);
        rnd_gl_destroy(g);
        return NULL;
    }
    g->w = w;
    g->h = h;
    g->ctx = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, NULL);
    if (!g->ctx || !OSMesaMakeCurrent(g->ctx, g->pixels, GL_UNSIGNED_BYTE, w, h)) {
        if (err) snprintf(err, errlen, "OSMesa: cannot create a %dx%d context", w, h);
        rnd_gl_destroy(g);
        return NULL;
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0); /* row 0 at the top, as cairo and PNG want it */
    g->models = rnd_models_compile();
    if (!g->models) {
        if (err) snprintf(err, errlen, "OpenGL: cannot compile the models");
        rnd_gl_destroy(g);
        return NULL;
    }
    return g;
}

void rnd_gl_destroy(rnd_gl *g)
{
    if (!g) return;
    if (g->ctx) OSMesaDestroyContext(g->ctx);
    free(g->pixels);
    free(g);
}

/* Column-major 4x4 of the camera rotation times [R | t] scaled by sc (t relative to the eye). */
static void load_model(const rnd_view *v, const double R[9], const double t[3], double sc)
{
    double m[16] = {0};
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += v->rot[3 * i + k] * R[3 * k + j];
            m[4 * j + i] = s * sc;
        }
        m[12 + i] = v->rot[3 * i] * t[0] + v->rot[3 * i + 1] * t[1] + v->rot[3 * i + 2] * t[2];
    }
    m[15] = 1.0;
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(m);
}

static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

/* World coordinates relative to the eye, so that large distances keep float precision. */
static void vertex_rel(const rnd_view *v, const double p[3])
{
    glVertex3d(p[0] - v->eye[0], p[1] - v->eye[1], p[2] - v->eye[2]);
}

static void set_projection(const rnd_view *v, int frame_h)
{
    glViewport(v->x, frame_h - v->y - v->h, v->w, v->h);
    glScissor(v->x, frame_h - v->y - v->h, v->w, v->h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double aspect = (double)v->w / v->h;
    if (v->ortho) {
        glOrtho(-v->half_h * aspect, v->half_h * aspect, -v->half_h, v->half_h, v->znear, v->zfar);
    } else {
        double top = v->znear * tan(0.5 * v->fovy);
        glFrustum(-top * aspect, top * aspect, -top, top, v->znear, v->zfar);
    }
}

/* A "nice" grid step (1, 2 or 5 times a power of ten) about span/6. */
static double grid_step(double span)
{
    double raw = span / 6.0, p = pow(10.0, floor(log10(raw)));
    double m = raw / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

static void add_label(rnd_label *labels, int *n, double x, double y, const char *text, int frame_h)
{
    if (*n >= RND_MAX_LABELS) return;
    /* keep marks readable: none closer than about a mark's length (80 px at 540 rows) */
    double fs = rnd_font_px(frame_h);
    for (int i = 0; i < *n; i++)
        if (fabs(labels[i].x - x) < 5.6 * fs && fabs(labels[i].y - y) < 1.15 * fs) return;
    labels[*n].x = (float)x;
    labels[*n].y = (float)y;
    snprintf(labels[*n].text, sizeof labels[*n].text, "%s", text);
    (*n)++;
}

/* Ground plane and grid about the camera's ground point, drawn as background (no depth), with
 * km marks about the grid point the view centre looks at (perspective) or along the map's left
 * and top edges (map). */
static void draw_ground(const rnd_view *v, rnd_label *labels, int *nlabels)
{
    double c[2] = {v->eye[0], v->eye[1]}, half, step;
    if (v->ortho) {
        half = v->half_h * fmax(1.0, (double)v->w / v->h) * 1.05;
        step = grid_step(2.0 * v->half_h);
    } else {
        half = 150e3;
        step = 1000.0;
    }
    load_model(v, identity, (double[3]){0, 0, 0}, 1.0);
    /* tiles and short line pieces: fog uses |eye z| per vertex, which is not linear across a
     * primitive that reaches behind the camera, so nothing is drawn as one huge primitive */
    glColor3fv(ground_rgb);
    const int tiles = v->ortho ? 1 : 12;
    double tile = 2.0 * half / tiles;
    glBegin(GL_QUADS);
    for (int i = 0; i < tiles; i++)
        for (int j = 0; j < tiles; j++) {
            double x0 = c[0] - half + i * tile, y0 = c[1] - half + j * tile;
            double q[4][3] = {
                {x0, y0, 0}, {x0 + tile, y0, 0}, {x0 + tile, y0 + tile, 0}, {x0, y0 + tile, 0}};
            for (int k = 0; k < 4; k++)
                vertex_rel(v, q[k]);
        }
    glEnd();
    /* map: one grid; perspective: 1 km lines out to 12 km, 5 km lines out to 60 km */
    double steps[2] = {step, 5000.0}, extents[2] = {v->ortho ? half : 12e3, 60e3};
    long i0 = (long)floor((c[0] - half) / step), i1 = (long)ceil((c[0] + half) / step);
    long j0 = (long)floor((c[1] - half) / step), j1 = (long)ceil((c[1] + half) / step);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (int pass = 0; pass < (v->ortho ? 1 : 2); pass++) {
        double st = steps[pass], gh = extents[pass];
        for (int axis = 0; axis < 2; axis++) {
            long a0 = (long)floor((c[axis] - gh) / st), a1 = (long)ceil((c[axis] + gh) / st);
            for (long k = a0; k <= a1; k++) {
                double at = k * st;
                if (pass == 0 && !v->ortho && fmod(fabs(at), 5000.0) < 1.0) continue;
                int major = pass == 1 || (v->ortho && k % 5 == 0);
                glColor3f(major ? 0.60f : 0.45f, major ? 0.68f : 0.55f, major ? 0.50f : 0.38f);
                const int pieces = v->ortho ? 1 : 8;
                for (int m = 0; m < pieces; m++) {
                    double p0[3] = {0, 0, 0}, p1[3] = {0, 0, 0};
                    p0[axis] = p1[axis] = at;
                    p0[1 - axis] = c[1 - axis] - gh + 2.0 * gh * m / pieces;
                    p1[1 - axis] = c[1 - axis] - gh + 2.0 * gh * (m + 1) / pieces;
                    vertex_rel(v, p0);
                    vertex_rel(v, p1);
                }
            }
        }
    }
    glEnd();
    /* distance marks */
    char text[20];
    if (v->ortho) {
        for (long k = i0; k <= i1; k++) {
            double p[3] = {k * step, c[1] - half, 0}, px, py;
            rnd_view_project(v, p, &px, &py);
            if (py < v->y + 10 || py > v->y + v->h - 24) continue;
            snprintf(text, sizeof text, "%g km N", k * step / 1000.0);
            add_label(labels, nlabels, v->x + 4, py - 2, text, v->h);
        }
        for (long k = j0; k <= j1; k++) {
            double p[3] = {c[0], k * step, 0}, px, py;
            rnd_view_project(v, p, &px, &py);
            if (px < v->x + 70 || px > v->x + v->w - 50) continue;
            snprintf(text, sizeof text, "%g km E", k * step / 1000.0);
            /* below the title (the strip holds the bottom) */
            add_label(labels, nlabels, px + 2, v->y + 3.3 * rnd_font_px(v->h), text, v->h);
        }
        return;
    }
    /* perspective: marks on the grid crossings about the point the view centre looks at */
    const double *back = v->rot + 6;
    if (-back[2] < 0.02) return;       /* looking above the horizon: no ground in the middle */
    double dist = v->eye[2] / back[2]; /* along the view direction to z = 0 */
    if (dist > 60e3) dist = 60e3;
    double g[2] = {v->eye[0] - back[0] * dist, v->eye[1] - back[1] * dist};
    step = dist < 12e3 ? 1000.0 : 5000.0;
    double gx = round(g[0] / step) * step, gy = round(g[1] / step) * step;
    for (int d = -3; d <= 3; d++)
        for (int axis = 0; axis < 2; axis++) {
            double p[3] = {gx, gy, 0}, px, py;
            p[axis] += d * step;
            if (rnd_view_project(v, p, &px, &py) < 0) continue;
            if (px < v->x + 4 || px > v->x + v->w - 60 || py < v->y + 14 || py > v->y + v->h - 4)
                continue;
            snprintf(text, sizeof text, "%g km %s", p[axis] / 1000.0, axis ? "E" : "N");
            add_label(labels, nlabels, px + 3, py - 3, text, v->h);
        }
}

static void draw_trail(const rnd_view *v, const rnd_trail *t, const float rgb[3])
{
    if (!t || t->n < 2) return;
    glColor3fv(rgb);
    glBegin(GL_LINE_STRIP);
    for (size_t i = 0; i < t->n; i++)
        vertex_rel(v, t->p[i]);
    glEnd();
}

/* Where a body's point is drawn: scaled about the aircraft's CG on the map. */
static void placed(const rnd_view *v, const rnd_frame_state *s, const double p[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = s->p_B[i] + v->model_scale * (p[i] - s->p_B[i]) - v->eye[i];
}

/* Metres that make n pixels at point p in view v. */
static double metres_for_pixels(const rnd_view *v, const double p[3], double n)
{
    if (v->ortho) return n * 2.0 * v->half_h / v->h;
    double d[3] = {p[0] - v->eye[0], p[1] - v->eye[1], p[2] - v->eye[2]};
    return n * rnd_norm3(d) * 2.0 * tan(0.5 * v->fovy) / v->h;
}

static void draw_target(const rnd_view *v, const rnd_frame_state *s)
{
    double r = fmax(4.0, metres_for_pixels(v, s->target_N, 5.0)), t[3];
    for (int i = 0; i < 3; i++)
        t[i] = s->target_N[i] - v->eye[i];
    load_model(v, identity, t, r);
    glColor3fv(target_rgb);
    static const double o[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            glVertex3dv(o[f[i][k]]);
    glEnd();
}

/* The beam: a cone of the half-angle about +X_A from the scanner origin, out to the target's
 * range when it is known (else 3 km, or a quarter of the map), and its axis as a line. */
static void draw_beam(const rnd_view *v, const rnd_frame_state *s, int pass_axis)
{
    double L = (isfinite(s->range) && s->range > 0) ? s->range
               : v->ortho                           ? 0.5 * v->half_h
                                                    : 3000.0;
    double apex[3];
    placed(v, s, s->p_S, apex);
    load_model(v, s->R_NA, apex, 1.0);
    if (pass_axis) {
        glColor3fv(beam_axis_rgb);
        glBegin(GL_LINES);
        glVertex3d(0, 0, 0);
        glVertex3d(L, 0, 0);
        glEnd();
        return;
    }
    double r = L * tan(s->beam_half_angle);
    const int seg = 32;
    glColor4f(1.0f, 0.92f, 0.35f, 0.22f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(0, 0, 0);
    for (int k = 0; k <= seg; k++) {
        double a = 2 * SCN_PI * k / seg;
        glVertex3d(L, r * cos(a), r * sin(a));
    }
    glEnd();
}

static void draw_bodies(const rnd_gl *g, const rnd_view *v, const rnd_frame_state *s,
                        unsigned layers)
{
    double t[3];
    glEnable(GL_LIGHTING);
    if (layers & RND_LAYER_AIRCRAFT) {
        placed(v, s, s->p_B, t);
        load_model(v, s->R_NB, t, v->model_scale);
        glCallList(g->models + RND_MODEL_FIGHTER);
        if (!v->cut_radome) glCallList(g->models + RND_MODEL_RADOME);
    }
    if (layers & RND_LAYER_SCANNER) {
        placed(v, s, s->p_S, t);
        load_model(v, s->R_NG, t, v->model_scale);
        glCallList(g->models + RND_MODEL_GIMBAL);
        load_model(v, s->R_NA, t, v->model_scale);
        glCallList(g->models + RND_MODEL_DISH);
    }
    glDisable(GL_LIGHTING);
}

static void draw_view(const rnd_gl *g, const rnd_view *v, const rnd_frame_state *s,
                      const rnd_trail *aircraft, const rnd_trail *target, unsigned layers,
                      rnd_label *labels, int *nlabels)
{
    set_projection(v, g->h);
    if (v->ortho || (layers & RND_LAYER_SKY))
        glClearColor(haze_rgb[0], haze_rgb[1], haze_rgb[2], 1);
    else
        glClearColor(0, 0, 0, 1);
    glColorMask(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(1, 1, 1, 0); /* alpha stays 1: the overlay composes onto an opaque image */

    /* background: sky and ground without depth */
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    if (!v->ortho && (layers & RND_LAYER_SKY)) {
        load_model(v, identity, (double[3]){0, 0, 0}, 1.0);
        glCallList(g->models + RND_MODEL_SKY);
    }
    if (!v->ortho) {
        glFogi(GL_FOG_MODE, GL_EXP);
        glFogf(GL_FOG_DENSITY, 1.0f / 90e3f);
        glFogfv(GL_FOG_COLOR, haze_rgb);
        glEnable(GL_FOG);
    }
    int first_label = *nlabels;
    if (layers & RND_LAYER_GROUND) draw_ground(v, labels, nlabels);
    if (v->cut_radome) *nlabels = first_label; /* no marks in the close-up: they are km away */
    glDisable(GL_FOG);

    /* the bodies with depth and light, then lines, then the translucent beam */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const float sun[4] = {-0.35f, 0.30f, -0.89f, 0.0f};  /* towards the sun, in N */
    static const float headlight[4] = {0.0f, 0.3f, 1.0f, 0.0f}; /* from the camera, in eye space */
    glLoadIdentity();
    glLightfv(GL_LIGHT1, GL_POSITION, headlight);
    load_model(v, identity, (double[3]){0, 0, 0}, 1.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    draw_bodies(g, v, s, layers);
    if (layers & RND_LAYER_TARGET && s->has_target) draw_target(v, s);
    if (layers & RND_LAYER_TRAILS) {
        glLineWidth(2.0f);
        load_model(v, identity, (double[3]){0, 0, 0}, 1.0);
        draw_trail(v, aircraft, (const float[3]){0.92f, 0.96f, 1.0f});
        draw_trail(v, target, (const float[3]){1.0f, 0.48f, 0.2f});
        glLineWidth(1.0f);
    }
    if ((layers & RND_LAYER_AIRCRAFT) && v->cut_radome) {
        double t[3];
        placed(v, s, s->p_B, t);
        load_model(v, s->R_NB, t, v->model_scale);
        glEnable(GL_BLEND);
        glColor4f(0.80f, 0.82f, 0.86f, 0.35f);
        glCallList(g->models + RND_MODEL_RADOME_WIRE);
        glDisable(GL_BLEND);
    }
    if ((layers & RND_LAYER_BEAM) && s->beam_half_angle > 0) {
        draw_beam(v, s, 1);
        glEnable(GL_BLEND);
        glDepthMask(GL_FALSE);
        draw_beam(v, s, 0);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
}

/* In a perspective view a distance mark is dropped when a body or trail (which write depth;
 * the background leaves the cleared 1.0) lies under its text, a box of about 64 x 12 px at 540
 * rows. On the map the marks stay (a track crossing one does not hide it). */
static void drop_hidden_labels(const rnd_gl *g, rnd_label *labels, int *nlabels, int first)
{
    int kept = 0;
    float depth[32 * 160];
    double fs = rnd_font_px(g->h);
    for (int i = 0; i < *nlabels - first; i++) {
        int x0 = (int)labels[i].x - 3, y1 = (int)labels[i].y + 3;
        int bw = (int)(4.6 * fs), bh = (int)(0.86 * fs);
        if (x0 < 0) x0 = 0;
        if (x0 + bw > g->w) bw = g->w - x0;
        if (y1 >= g->h) y1 = g->h - 1;
        if (y1 - bh + 1 < 0) bh = y1 + 1;
        int clear = 1;
        if (bw > 0 && bh > 0) {
            glReadPixels(x0, g->h - 1 - y1, bw, bh, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
            for (int k = 0; k < bw * bh && clear; k++)
                clear = depth[k] >= 1.0f;
        }
        if (clear) labels[kept++] = labels[i];
    }
    *nlabels = first + kept;
}

const uint8_t *rnd_gl_draw(rnd_gl *g, const rnd_view *views, int nviews, const rnd_frame_state *s,
                           const rnd_trail *aircraft, const rnd_trail *target, unsigned layers,
                           rnd_label *labels, int *nlabels)
{
    /* another writer in this thread may have made its own context current since */
    if (OSMesaGetCurrentContext() != g->ctx)
        OSMesaMakeCurrent(g->ctx, g->pixels, GL_UNSIGNED_BYTE, g->w, g->h);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE); /* the map scales the models */
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    /* the sun, and a weak light from the camera so that faces turned from the sun keep their
     * shape (the dish facing north in a northbound pursuit, for one) */
    static const float ambient[4] = {0.30f, 0.30f, 0.32f, 1}, diffuse[4] = {0.72f, 0.71f, 0.67f, 1};
    static const float fill[4] = {0.32f, 0.32f, 0.32f, 1}, none[4] = {0, 0, 0, 1};
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glLightfv(GL_LIGHT1, GL_AMBIENT, none);
    glLightfv(GL_LIGHT1, GL_SPECULAR, none);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const float[4]){0, 0, 0, 1});
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    for (int i = 0; i < nviews; i++) {
        int first = *nlabels;
        draw_view(g, &views[i], s, aircraft, target, layers, labels, nlabels);
        if (!views[i].ortho) drop_hidden_labels(g, labels + first, nlabels, first);
    }
    glFinish();
    return g->pixels;
}
