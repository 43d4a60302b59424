/* Low-polygon models in their body frames, compiled into OpenGL display lists: the fighter in B
 * (x forward, y right, z down; about 16 m long, 9.4 m span), the radome, the gimbal box in G and
 * the antenna dish in A (boresight +X_A, 0.35 m radius), and a unit sky dome. */
#include "scansim/units.h"
#include "models_gl.h"
#include "render_internal.h"

#include <math.h>

typedef struct vec3 {
    double x, y, z;
} vec3;

static vec3 v3(double x, double y, double z)
{
    return (vec3){x, y, z};
}
static vec3 sub(vec3 a, vec3 b)
{
    return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}

/* One flat-shaded triangle whose normal is turned away from the point inside. */
static void tri(vec3 a, vec3 b, vec3 c, vec3 inside)
{
    vec3 u = sub(b, a), w = sub(c, a);
    vec3 n = v3(u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x);
    vec3 m = sub(v3((a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3), inside);
    double len = sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (len == 0.0) return;
    if (n.x * m.x + n.y * m.y + n.z * m.z < 0) len = -len;
    glNormal3d(n.x / len, n.y / len, n.z / len);
    glVertex3d(a.x, a.y, a.z);
    glVertex3d(b.x, b.y, b.z);
    glVertex3d(c.x, c.y, c.z);
}

static void quad(vec3 a, vec3 b, vec3 c, vec3 d, vec3 inside)
{
    tri(a, b, c, inside);
    tri(a, c, d, inside);
}

/* A cross-section of the fuselage: station x, half width wy, half height wz, centre height zc. */
typedef struct section {
    double x, wy, wz, zc;
} section;

#define RING 12

static vec3 ring_point(section s, int k)
{
    double a = 2.0 * SCN_PI * k / RING;
    /* a rounded-square superellipse: flatter sides than an ellipse, like a real fuselage */
    double c = cos(a), sn = sin(a);
    double cy = copysign(pow(fabs(c), 0.7), c), sz = copysign(pow(fabs(sn), 0.7), sn);
    return v3(s.x, s.wy * cy, s.zc + s.wz * sz);
}

/* The skin between consecutive sections; the caller sets the colour per band. */
static void loft(const section *sec, int n, const float (*colour)[3])
{
    for (int i = 0; i + 1 < n; i++) {
        glColor3fv(colour[i]);
        vec3 in = v3(0.5 * (sec[i].x + sec[i + 1].x), 0, 0.5 * (sec[i].zc + sec[i + 1].zc));
        for (int k = 0; k < RING; k++) {
            vec3 a = ring_point(sec[i], k), b = ring_point(sec[i], k + 1);
            vec3 c = ring_point(sec[i + 1], k + 1), d = ring_point(sec[i + 1], k);
            quad(a, b, c, d, in);
        }
    }
}

static void cap(section s, double inside_dx)
{
    vec3 centre = v3(s.x, 0, s.zc), in = v3(s.x + inside_dx, 0, s.zc);
    for (int k = 0; k < RING; k++)
        tri(centre, ring_point(s, k), ring_point(s, k + 1), in);
}

/* A flat plate of thickness th: outline p[0..n-1] in the plane spanned by axes (i, j) of B at
 * offset c along the third axis k. */
static vec3 plate_point(double u, double v, double w, int i, int j)
{
    double c[3] = {0, 0, 0};
    c[i] = u;
    c[j] = v;
    c[3 - i - j] = w;
    return v3(c[0], c[1], c[2]);
}

static void plate(const double (*p)[2], int n, int i, int j, double c, double th)
{
    double cu = 0, cv = 0;
    for (int k = 0; k < n; k++) {
        cu += p[k][0] / n;
        cv += p[k][1] / n;
    }
    vec3 in = plate_point(cu, cv, c, i, j);
    for (int k = 1; k + 1 < n; k++) {
        tri(plate_point(p[0][0], p[0][1], c - th / 2, i, j),
            plate_point(p[k][0], p[k][1], c - th / 2, i, j),
            plate_point(p[k + 1][0], p[k + 1][1], c - th / 2, i, j), in);
        tri(plate_point(p[0][0], p[0][1], c + th / 2, i, j),
            plate_point(p[k][0], p[k][1], c + th / 2, i, j),
            plate_point(p[k + 1][0], p[k + 1][1], c + th / 2, i, j), in);
    }
    for (int k = 0; k < n; k++) {
        int m = (k + 1) % n;
        quad(plate_point(p[k][0], p[k][1], c - th / 2, i, j),
             plate_point(p[m][0], p[m][1], c - th / 2, i, j),
             plate_point(p[m][0], p[m][1], c + th / 2, i, j),
             plate_point(p[k][0], p[k][1], c + th / 2, i, j), in);
    }
}

static void box(double x0, double x1, double y0, double y1, double z0, double z1)
{
    vec3 in = v3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1));
    vec3 p[8] = {v3(x0, y0, z0), v3(x1, y0, z0), v3(x1, y1, z0), v3(x0, y1, z0),
                 v3(x0, y0, z1), v3(x1, y0, z1), v3(x1, y1, z1), v3(x0, y1, z1)};
    quad(p[0], p[1], p[2], p[3], in);
    quad(p[4], p[5], p[6], p[7], in);
    quad(p[0], p[1], p[5], p[4], in);
    quad(p[1], p[2], p[6], p[5], in);
    quad(p[2], p[3], p[7], p[6], in);
    quad(p[3], p[0], p[4], p[7], in);
}

/* A cylinder along z from z0 to z1 of radius r at (x, y), closed. */
static void cylinder_z(double x, double y, double r, double z0, double z1, int seg)
{
    vec3 in = v3(x, y, 0.5 * (z0 + z1));
    for (int k = 0; k < seg; k++) {
        double a0 = 2 * SCN_PI * k / seg, a1 = 2 * SCN_PI * (k + 1) / seg;
        vec3 p0 = v3(x + r * cos(a0), y + r * sin(a0), z0),
             p1 = v3(x + r * cos(a1), y + r * sin(a1), z0);
        vec3 q0 = v3(p0.x, p0.y, z1), q1 = v3(p1.x, p1.y, z1);
        quad(p0, p1, q1, q0, in);
        tri(v3(x, y, z0), p0, p1, in);
        tri(v3(x, y, z1), q0, q1, in);
    }
}

static const section fuselage[] = {{-7.7, 0.42, 0.42, -0.05}, {-7.0, 0.55, 0.55, -0.05},
                                   {-5.5, 0.75, 0.65, -0.05}, {-3.0, 0.95, 0.72, 0.0},
                                   {0.0, 1.0, 0.78, 0.05},    {2.5, 0.8, 0.72, 0.1},
                                   {4.0, 0.66, 0.62, 0.22},   {5.0, 0.56, 0.56, 0.3}};
static const section radome[] = {
    {5.0, 0.56, 0.56, 0.3}, {6.2, 0.5, 0.5, 0.33}, {7.3, 0.3, 0.3, 0.37}, {8.1, 0.03, 0.03, 0.4}};

static const float skin[3] = {0.62f, 0.64f, 0.68f};
static const float nozzle[3] = {0.22f, 0.22f, 0.24f};

static void fighter_body(void)
{
    glBegin(GL_TRIANGLES);
    /* the nozzle band dark, the rest of the skin grey */
    static const float cols[7][3] = {
        {0.22f, 0.22f, 0.24f}, {0.62f, 0.64f, 0.68f}, {0.62f, 0.64f, 0.68f}, {0.62f, 0.64f, 0.68f},
        {0.62f, 0.64f, 0.68f}, {0.62f, 0.64f, 0.68f}, {0.62f, 0.64f, 0.68f}};
    loft(fuselage, 8, cols);
    glColor3fv(nozzle);
    cap(fuselage[0], 1.0);
    glColor3f(0.30f, 0.30f, 0.32f); /* the bulkhead behind the radome, seen in the close-up */
    cap(fuselage[7], -1.0);
    /* canopy: a half ellipsoid on top, dark tinted */
    glColor3f(0.14f, 0.17f, 0.24f);
    const int nu = 8, nv = 4;
    vec3 cc = v3(2.6, 0, -0.55);
    /* longitude a in 0..2 pi, latitude b in 0..pi/2 */
    for (int i = 0; i < 2 * nu; i++)
        for (int j = 0; j < nv; j++) {
            vec3 p[4];
            for (int q = 0; q < 4; q++) {
                int ii = i + (q == 1 || q == 2), jj = j + (q >= 2);
                double a = SCN_PI * ii / nu, b = 0.5 * SCN_PI * jj / nv;
                p[q] = v3(cc.x + 1.7 * cos(a) * cos(b), cc.y + 0.45 * sin(a) * cos(b),
                          cc.z - 0.55 * sin(b));
            }
            quad(p[0], p[1], p[2], p[3], cc);
        }
    glColor3fv(skin);
    static const double wing[4][2] = {{1.8, 0.9}, {-3.0, 4.7}, {-4.2, 4.7}, {-4.7, 0.9}};
    static const double wing_l[4][2] = {{1.8, -0.9}, {-3.0, -4.7}, {-4.2, -4.7}, {-4.7, -0.9}};
    plate(wing, 4, 0, 1, 0.1, 0.14);
    plate(wing_l, 4, 0, 1, 0.1, 0.14);
    static const double strake[3][2] = {{4.2, 0.62}, {1.8, 0.95}, {0.0, 0.95}};
    static const double strake_l[3][2] = {{4.2, -0.62}, {1.8, -0.95}, {0.0, -0.95}};
    plate(strake, 3, 0, 1, 0.1, 0.1);
    plate(strake_l, 3, 0, 1, 0.1, 0.1);
    static const double stab[4][2] = {{-5.6, 0.6}, {-7.3, 2.9}, {-8.0, 2.9}, {-7.9, 0.6}};
    static const double stab_l[4][2] = {{-5.6, -0.6}, {-7.3, -2.9}, {-8.0, -2.9}, {-7.9, -0.6}};
    plate(stab, 4, 0, 1, 0.0, 0.1);
    plate(stab_l, 4, 0, 1, 0.0, 0.1);
    static const double fin[4][2] = {{-4.2, -0.6}, {-6.9, -3.7}, {-7.8, -3.7}, {-7.9, -0.5}};
    plate(fin, 4, 0, 2, 0.0, 0.12);
    /* the intake under the fuselage */
    glColor3f(0.5f, 0.52f, 0.56f);
    box(0.2, 2.6, -0.55, 0.55, 0.6, 1.0);
    glColor3f(0.1f, 0.1f, 0.1f);
    box(2.6, 2.62, -0.45, 0.45, 0.65, 0.95);
    glEnd();
}

static void radome_solid(void)
{
    glBegin(GL_TRIANGLES);
    static const float cols[3][3] = {
        {0.55f, 0.56f, 0.58f}, {0.55f, 0.56f, 0.58f}, {0.55f, 0.56f, 0.58f}};
    loft(radome, 4, cols);
    glEnd();
}

/* The radome opened: only its frame lines remain, so the scanner inside is seen. */
static void radome_wire(void)
{
    for (int i = 0; i < 4; i++) {
        glBegin(GL_LINE_LOOP);
        for (int k = 0; k < RING; k++) {
            vec3 p = ring_point(radome[i], k);
            glVertex3d(p.x, p.y, p.z);
        }
        glEnd();
    }
    glBegin(GL_LINES);
    for (int k = 0; k < RING; k += 2)
        for (int i = 0; i + 1 < 4; i++) {
            vec3 a = ring_point(radome[i], k), b = ring_point(radome[i + 1], k);
            glVertex3d(a.x, a.y, a.z);
            glVertex3d(b.x, b.y, b.z);
        }
    glEnd();
}

/* The gimbal box (G frame, origin on the axes' crossing): a yoke whose arms carry the
 * elevation axis (Y_G) on either side of the dish, on a turntable about Z_G. */
static void gimbal(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(0.88f, 0.56f, 0.16f);
    box(-0.10, 0.0, 0.37, 0.44, -0.07, 0.42);   /* right arm */
    box(-0.10, 0.0, -0.44, -0.37, -0.07, 0.42); /* left arm */
    box(-0.12, 0.02, -0.44, 0.44, 0.38, 0.45);  /* cross bar under the dish */
    glColor3f(0.40f, 0.42f, 0.45f);
    cylinder_z(-0.05, 0, 0.17, 0.45, 0.52, 16); /* azimuth turntable */
    cylinder_z(-0.05, 0, 0.07, 0.52, 0.75, 8);  /* pedestal into the aircraft */
    glEnd();
}

/* The antenna (A frame): a shallow dish facing +X_A, its back box, trunnions and feed. */
static void dish(void)
{
    const int seg = 24, rings = 4;
    const double R = 0.35;
    glBegin(GL_TRIANGLES);
    vec3 behind = v3(-1.0, 0, 0), ahead = v3(1.0, 0, 0);
    for (int j = 0; j < rings; j++)
        for (int k = 0; k < seg; k++) {
            vec3 p[4];
            for (int q = 0; q < 4; q++) {
                int kk = k + (q == 1 || q == 2), jj = j + (q >= 2);
                double r = R * jj / rings, a = 2 * SCN_PI * kk / seg;
                p[q] = v3(-0.02 + 0.45 * r * r, r * cos(a), r * sin(a));
            }
            glColor3f(0.92f, 0.92f, 0.90f); /* the face: normals towards the boresight */
            quad(p[0], p[1], p[2], p[3], behind);
            glColor3f(0.45f, 0.46f, 0.50f); /* the back, a hair behind the face */
            for (int q = 0; q < 4; q++)
                p[q].x -= 0.015;
            quad(p[0], p[1], p[2], p[3], ahead);
        }
    glColor3f(0.25f, 0.26f, 0.28f);
    box(-0.16, -0.04, -0.13, 0.13, -0.11, 0.11); /* receiver box */
    box(-0.03, 0.03, 0.33, 0.40, -0.03, 0.03);   /* trunnions */
    box(-0.03, 0.03, -0.40, -0.33, -0.03, 0.03);
    box(0.0, 0.24, -0.012, 0.012, -0.012, 0.012); /* feed */
    box(0.2, 0.26, -0.03, 0.03, -0.03, 0.03);
    glEnd();
}

/* Unit sky dome about the eye: zenith blue to a pale horizon, haze below it. */
static void sky(void)
{
    const int seg = 24;
    static const double el[] = {-90, -5, 0, 8, 25, 50, 90};
    static const float col[][3] = {
        {0.55f, 0.62f, 0.62f}, {0.62f, 0.70f, 0.74f}, {0.74f, 0.82f, 0.90f}, {0.58f, 0.72f, 0.88f},
        {0.38f, 0.56f, 0.82f}, {0.24f, 0.42f, 0.74f}, {0.16f, 0.32f, 0.66f}};
    for (int j = 0; j + 1 < 7; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int k = 0; k <= seg; k++) {
            double a = 2 * SCN_PI * k / seg;
            for (int q = 1; q >= 0; q--) {
                double e = el[j + q] * SCN_PI / 180.0;
                glColor3fv(col[j + q]);
                glVertex3d(cos(e) * cos(a), cos(e) * sin(a), -sin(e)); /* N: z down */
            }
        }
        glEnd();
    }
}

GLuint rnd_models_compile(void)
{
    GLuint base = glGenLists(RND_MODEL_COUNT);
    if (!base) return 0;
    void (*build[RND_MODEL_COUNT])(void) = {fighter_body, radome_solid, radome_wire,
                                            gimbal,       dish,         sky};
    for (int i = 0; i < RND_MODEL_COUNT; i++) {
        glNewList(base + i, GL_COMPILE);
        build[i]();
        glEndList();
    }
    return base;
}
