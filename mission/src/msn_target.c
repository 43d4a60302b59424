/* Target tracks: compiling the segments into pieces with their entry states, and evaluating a
 * piece in closed form (straight, circular turn, Bessel series of the weave, Hermite spline). */
#define _DEFAULT_SOURCE /* jn() (POSIX) */
#include <math.h>
#include <string.h>
#include <strings.h> /* strcasecmp (POSIX) */

#include "mission/msn_target.h"
#include "msn_vec.h"

#define WEAVE_TERMS 24

/* "target.segments[i].key: message" into err (may be NULL); returns -1. */
static int seg_fail(char *err, size_t len, const char *seg, const char *key, const char *fmt, ...)
{
    if (err && len) {
        va_list ap;
        va_start(ap, fmt);
        char field[96], msg[200];
        int n = snprintf(field, sizeof field, "%s.", seg);
        snprintf(field + n, sizeof field - (size_t)n, "%s", key);
        vsnprintf(msg, sizeof msg, fmt, ap);
        va_end(ap);
        snprintf(err, len, "%s: %s", field, msg);
    }
    return -1;
}

double msn_load_factor(const double a[3])
{
    double f[3] = {a[0], a[1], a[2] - MSN_G0};
    return msn_norm(f) / MSN_G0;
}

double msn_target_speed_limit(msn_target_class cls)
{
    return cls == MSN_TARGET_GROUND ? 40.0 : (cls == MSN_TARGET_MISSILE ? 1500.0 : 750.0);
}

double msn_target_load_limit(msn_target_class cls)
{
    return cls == MSN_TARGET_GROUND ? sqrt(1.0 + 0.8 * 0.8)
                                    : (cls == MSN_TARGET_MISSILE ? 40.0 : 9.0);
}

/* Index of name in names (case-insensitive), -1 if absent. */
static int find_name(const char *name, const char *const *names, int n)
{
    for (int i = 0; name && i < n; i++)
        if (strcasecmp(name, names[i]) == 0) return i;
    return -1;
}

int msn_target_class_parse(const char *name, const char *field, msn_target_class *out, char *err,
                           size_t len)
{
    static const char *const names[] = {"ground", "aircraft", "missile"};
    int i = find_name(name, names, 3);
    if (i < 0)
        return msn_fail(err, len, field ? field : "target.class",
                        "unknown target class '%s' (one of ground, aircraft, missile)",
                        name ? name : "");
    if (out) *out = (msn_target_class)i;
    return 0;
}

int msn_segment_kind_parse(const char *name, const char *field, msn_segment_kind *out, char *err,
                           size_t len)
{
    static const char *const names[] = {"straight", "turn", "weave", "waypoints", "evasive"};
    int i = find_name(name, names, 5);
    if (i < 0)
        return msn_fail(err, len, field ? field : "target.segments[].kind",
                        "unknown segment kind '%s' (one of straight, turn, weave, waypoints, "
                        "evasive)",
                        name ? name : "");
    if (out) *out = (msn_segment_kind)i;
    return 0;
}

void msn_target_params_default(msn_target_params *p)
{
    memset(p, 0, sizeof *p);
    p->cls = MSN_TARGET_GROUND;
    for (int i = 0; i < MSN_TARGET_MAX_SEGMENTS; i++)
        p->segments[i].start_time = -1.0;
}

/* sin(w s) / w and (1 - cos(w s)) / w, exact as w -> 0 (Taylor below |w s| = 1e-4). */
static void turn_integrals(double w, double s, double *si, double *co)
{
    double x = w * s;
    if (fabs(x) < 1e-4) {
        *si = s * (1.0 - x * x / 6.0);
        *co = s * (x / 2.0 - x * x * x / 24.0);
    } else {
        *si = sin(x) / w;
        *co = (1.0 - cos(x)) / w;
    }
}

/* Horizontal turn at rate w (about +Z_N, > 0 to the right) from (p0, v0), s after entry. */
static void eval_turn(const msn_target_piece *pc, double s, msn_point *o)
{
    double a = pc->v0[0], b = pc->v0[1], si, co, c = cos(pc->omega * s), sn = sin(pc->omega * s);
    turn_integrals(pc->omega, s, &si, &co);
    o->pos[0] = pc->p0[0] + a * si - b * co;
    o->pos[1] = pc->p0[1] + a * co + b * si;
    o->pos[2] = pc->p0[2] + pc->v0[2] * s;
    o->vel[0] = a * c - b * sn;
    o->vel[1] = a * sn + b * c;
    o->vel[2] = pc->v0[2];
    o->acc[0] = -pc->omega * o->vel[1];
    o->acc[1] = pc->omega * o->vel[0];
    o->acc[2] = 0.0;
}

/* Weave: chi = chi0 + A sin(w s). With the Jacobi-Anger expansions
 * cos(A sin x) = J0 + 2 sum J_2k cos(2k x), sin(A sin x) = 2 sum J_2k+1 sin((2k+1) x),
 * the position integrals are closed-form series (J_k(A) falls like (A/2)^k / k!). */
static void eval_weave(const msn_target_piece *pc, double s, msn_point *o)
{
    const double w = pc->w, x = w * s;
    double C = pc->bessel[0] * s, S = 0.0;
    for (int k = 1; k < WEAVE_TERMS; k++) {
        if (k % 2 == 0)
            C += 2.0 * pc->bessel[k] * sin(k * x) / (k * w);
        else
            S += 2.0 * pc->bessel[k] * (1.0 - cos(k * x)) / (k * w);
    }
    const double c0 = cos(pc->chi0), s0 = sin(pc->chi0), V = pc->vh;
    const double chi = pc->chi0 + pc->A * sin(x), chi_dot = pc->A * w * cos(x);
    o->pos[0] = pc->p0[0] + V * (c0 * C - s0 * S);
    o->pos[1] = pc->p0[1] + V * (s0 * C + c0 * S);
    o->pos[2] = pc->p0[2] + pc->v0[2] * s;
    o->vel[0] = V * cos(chi);
    o->vel[1] = V * sin(chi);
    o->vel[2] = pc->v0[2];
    o->acc[0] = -V * sin(chi) * chi_dot;
    o->acc[1] = V * cos(chi) * chi_dot;
    o->acc[2] = 0.0;
}

/* Cubic Hermite spline through the knots with knot velocities m (C2 by construction). */
static void eval_spline(const msn_target_piece *pc, double t, msn_point *o)
{
    int i = 0;
    while (i < pc->n_knots - 2 && t > pc->knot_t[i + 1])
        i++;
    const double h = pc->knot_t[i + 1] - pc->knot_t[i], u = (t - pc->knot_t[i]) / h;
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
                 h11 = u3 - u2;
    const double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -d00, d11 = 3 * u2 - 2 * u;
    const double e00 = 12 * u - 6, e10 = 6 * u - 4, e01 = -e00, e11 = 6 * u - 2;
    for (int k = 0; k < 3; k++) {
        const double p0 = pc->knot_p[i][k], p1 = pc->knot_p[i + 1][k], m0 = pc->knot_m[i][k] * h,
                     m1 = pc->knot_m[i + 1][k] * h;
        o->pos[k] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
        o->vel[k] = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h;
        o->acc[k] = (e00 * p0 + e10 * m0 + e01 * p1 + e11 * m1) / (h * h);
    }
}

static void eval_piece(const msn_target_piece *pc, double t, msn_point *o)
{
    const double s = t - pc->t0;
    switch (pc->kind) {
    case MSN_SEG_TURN:
    case MSN_SEG_EVASIVE:
        eval_turn(pc, s, o);
        return;
    case MSN_SEG_WEAVE:
        eval_weave(pc, s, o);
        return;
    case MSN_SEG_WAYPOINTS:
        eval_spline(pc, t, o);
        return;
    case MSN_SEG_STRAIGHT:
        break;
    }
    for (int k = 0; k < 3; k++) {
        o->pos[k] = pc->p0[k] + pc->v0[k] * s;
        o->vel[k] = pc->v0[k];
        o->acc[k] = 0.0;
    }
}

static void eval_straight(const double p[3], const double v[3], double s, msn_point *o)
{
    for (int k = 0; k < 3; k++) {
        o->pos[k] = p[k] + v[k] * s;
        o->vel[k] = v[k];
        o->acc[k] = 0.0;
    }
}

void msn_target_eval(const msn_target *tg, double t, msn_point *o)
{
    if (tg->n_pieces == 0 || t < tg->pieces[0].t0) {
        eval_straight(tg->p_start, tg->v_start, t, o);
        return;
    }
    int i = 0;
    while (i < tg->n_pieces - 1 && t >= tg->pieces[i + 1].t0)
        i++;
    const msn_target_piece *pc = &tg->pieces[i];
    if (t <= pc->t1) {
        eval_piece(pc, t, o);
        return;
    }
    msn_point end;
    eval_piece(pc, pc->t1, &end);
    eval_straight(end.pos, end.vel, t - pc->t1, o);
}

int msn_target_n_joins(const msn_target *tg)
{
    return tg->n_pieces > 0 ? tg->n_pieces + 1 : 0;
}

double msn_target_join_time(const msn_target *tg, int i)
{
    return i < tg->n_pieces ? tg->pieces[i].t0 : tg->pieces[tg->n_pieces - 1].t1;
}

/* Knot velocities of a C2 cubic spline with the end velocities given (clamped): for each
 * interior knot, m_{i-1}/h_{i-1} + 2 m_i (1/h_{i-1} + 1/h_i) + m_{i+1}/h_i
 * = 3 ((P_i - P_{i-1}) / h_{i-1}^2 + (P_{i+1} - P_i) / h_i^2), solved by the Thomas algorithm. */
static void spline_velocities(msn_target_piece *pc)
{
    const int n = pc->n_knots;
    double c[MSN_TARGET_MAX_WAYPOINTS + 1], d[MSN_TARGET_MAX_WAYPOINTS + 1][3];
    /* forward sweep over the interior unknowns 1..n-2; m_0 and m_{n-1} are known */
    for (int i = 1; i <= n - 2; i++) {
        const double hl = pc->knot_t[i] - pc->knot_t[i - 1], hr = pc->knot_t[i + 1] - pc->knot_t[i];
        const double a = 1.0 / hl, b = 2.0 * (1.0 / hl + 1.0 / hr), cc = 1.0 / hr;
        double rhs[3];
        for (int k = 0; k < 3; k++) {
            rhs[k] = 3.0 * ((pc->knot_p[i][k] - pc->knot_p[i - 1][k]) / (hl * hl) +
                            (pc->knot_p[i + 1][k] - pc->knot_p[i][k]) / (hr * hr));
            if (i == 1) rhs[k] -= a * pc->knot_m[0][k];
            if (i == n - 2) rhs[k] -= cc * pc->knot_m[n - 1][k];
        }
        const double den = i == 1 ? b : b - a * c[i - 1];
        c[i] = cc / den;
        for (int k = 0; k < 3; k++)
            d[i][k] = (rhs[k] - (i == 1 ? 0.0 : a * d[i - 1][k])) / den;
    }
    for (int i = n - 2; i >= 1; i--)
        for (int k = 0; k < 3; k++)
            pc->knot_m[i][k] = d[i][k] - (i == n - 2 ? 0.0 : c[i] * pc->knot_m[i + 1][k]);
}

/* Compiles a waypoint segment from the entry state in pc; returns 0 or -1 with err filled. */
static int compile_waypoints(msn_target_piece *pc, const msn_segment *sg, const char *f, char *err,
                             size_t len)
{
    const int n = sg->n_waypoints;
    if (n < 2 || n > MSN_TARGET_MAX_WAYPOINTS)
        return seg_fail(err, len, f, "n_waypoints", "%d points; a waypoint path needs 2 to %d", n,
                        MSN_TARGET_MAX_WAYPOINTS);
    const double v_in = msn_norm(pc->v0), V = sg->speed > 0 ? sg->speed : v_in;
    if (!(isfinite(sg->speed) && sg->speed >= 0))
        return seg_fail(err, len, f, "speed", "must be >= 0 m/s (0: the entry speed)");
    if (!(V > 0)) return seg_fail(err, len, f, "speed", "the entry speed is 0; give a speed (m/s)");
    pc->n_knots = n + 1;
    memcpy(pc->knot_p[0], pc->p0, sizeof pc->knot_p[0]);
    pc->knot_t[0] = pc->t0;
    for (int i = 0; i < n; i++) {
        char key[32];
        snprintf(key, sizeof key, "waypoints[%d]", i);
        for (int k = 0; k < 3; k++) {
            if (!isfinite(sg->waypoints[i][k]))
                return seg_fail(err, len, f, key, "must be finite (m)");
            pc->knot_p[i + 1][k] = sg->waypoints[i][k];
        }
        double ch[3] = {pc->knot_p[i + 1][0] - pc->knot_p[i][0],
                        pc->knot_p[i + 1][1] - pc->knot_p[i][1],
                        pc->knot_p[i + 1][2] - pc->knot_p[i][2]};
        double L = msn_norm(ch);
        if (!(L > 1.0)) return seg_fail(err, len, f, key, "within 1 m of the previous point");
        pc->knot_t[i + 1] = pc->knot_t[i] + L / V;
    }
    pc->t1 = pc->knot_t[n];
    /* clamped ends: the entry velocity, and the speed V along the last chord */
    memcpy(pc->knot_m[0], pc->v0, sizeof pc->knot_m[0]);
    double last[3], L;
    for (int k = 0; k < 3; k++)
        last[k] = pc->knot_p[n][k] - pc->knot_p[n - 1][k];
    L = msn_norm(last);
    for (int k = 0; k < 3; k++)
        pc->knot_m[n][k] = V * last[k] / L;
    spline_velocities(pc);
    return 0;
}

static int check_finite3(const double v[3], const char *field, char *err, size_t len)
{
    for (int k = 0; k < 3; k++)
        if (!isfinite(v[k])) return msn_fail(err, len, field, "must be finite");
    return 0;
}

/* Samples a compiled piece against the class limits (speed, load factor, ground: level). */
static int check_piece_limits(const msn_target *tg, const msn_target_piece *pc, const char *f,
                              char *err, size_t len)
{
    const double vmax = msn_target_speed_limit(tg->cls), nmax = msn_target_load_limit(tg->cls);
    const int N = pc->kind == MSN_SEG_WAYPOINTS ? 200 * (pc->n_knots - 1) : 64;
    for (int j = 0; j <= N; j++) {
        double t = pc->t0 + (pc->t1 - pc->t0) * j / N;
        msn_point o;
        eval_piece(pc, t, &o);
        double V = msn_norm(o.vel), n = msn_load_factor(o.acc);
        if (V > vmax * (1.0 + 1e-9))
            return seg_fail(err, len, f, "speed",
                            "reaches %.1f m/s at t = %.2f s, above the %.0f m/s "
                            "limit of this target class",
                            V, t, vmax);
        if (n > nmax * (1.0 + 1e-9)) {
            const char *key = pc->kind == MSN_SEG_TURN        ? "turn_rate"
                              : pc->kind == MSN_SEG_WEAVE     ? "weave_amplitude"
                              : pc->kind == MSN_SEG_WAYPOINTS ? "waypoints"
                                                              : "load_factor";
            return seg_fail(err, len, f, key,
                            "needs a load factor of %.2f g at t = %.2f s, above "
                            "the %.2f g limit of this target class",
                            n, t, nmax);
        }
        /* a spline through badly placed points slows down instead of turning too hard */
        const double vmin = tg->cls == MSN_TARGET_GROUND ? 0.0 : 0.5 * msn_norm(pc->knot_m[0]);
        if (pc->kind == MSN_SEG_WAYPOINTS && V < vmin)
            return seg_fail(err, len, f, "waypoints",
                            "the path slows to %.1f m/s at t = %.2f s, "
                            "below half its entry speed (an aircraft or missile cannot): space "
                            "the points more evenly",
                            V, t);
        if (tg->cls == MSN_TARGET_GROUND && fabs(o.vel[2]) > 1e-9)
            return seg_fail(err, len, f, "waypoints", "a ground target cannot climb or dive");
    }
    return 0;
}

/* Fills piece kinematics from the segment; the entry state is already in pc. */
static int compile_segment(msn_target_piece *pc, const msn_segment *sg, const char *f, char *err,
                           size_t len)
{
    const double vh = hypot(pc->v0[0], pc->v0[1]);
    pc->kind = sg->kind;
    switch (sg->kind) {
    case MSN_SEG_STRAIGHT:
    case MSN_SEG_TURN:
    case MSN_SEG_WEAVE:
        if (!(isfinite(sg->duration) && sg->duration > 0))
            return seg_fail(err, len, f, "duration", "must be > 0 s");
        pc->t1 = pc->t0 + sg->duration;
        break;
    case MSN_SEG_WAYPOINTS:
        return compile_waypoints(pc, sg, f, err, len);
    case MSN_SEG_EVASIVE:
        break;
    default:
        return seg_fail(err, len, f, "kind", "unknown segment kind %d", (int)sg->kind);
    }
    if (sg->kind == MSN_SEG_TURN) {
        if (!isfinite(sg->turn_rate))
            return seg_fail(err, len, f, "turn_rate", "must be finite (rad/s)");
        pc->omega = sg->turn_rate;
    } else if (sg->kind == MSN_SEG_WEAVE) {
        if (!(sg->weave_amplitude > 0 && sg->weave_amplitude <= SCN_PI / 2))
            return seg_fail(err, len, f, "weave_amplitude", "must be in (0, 90] deg");
        if (!(isfinite(sg->weave_period) && sg->weave_period > 0))
            return seg_fail(err, len, f, "weave_period", "must be > 0 s");
        if (!(vh > 0)) return seg_fail(err, len, f, "kind", "a weave needs a horizontal speed > 0");
        pc->chi0 = atan2(pc->v0[1], pc->v0[0]);
        pc->vh = vh;
        pc->A = sg->weave_amplitude;
        pc->w = 2.0 * SCN_PI / sg->weave_period;
        for (int k = 0; k < WEAVE_TERMS; k++)
            pc->bessel[k] = jn(k, pc->A);
    } else if (sg->kind == MSN_SEG_EVASIVE) {
        const double n = sg->load_factor, dchi = sg->heading_change;
        if (!(isfinite(n) && n > 1.0)) return seg_fail(err, len, f, "load_factor", "must be > 1 g");
        if (!(isfinite(dchi) && dchi != 0 && fabs(dchi) <= 2 * SCN_PI))
            return seg_fail(err, len, f, "heading_change", "must be nonzero, at most 360 deg");
        if (!(vh > 0))
            return seg_fail(err, len, f, "kind", "a break turn needs a horizontal speed > 0");
        /* a level turn at load factor n has lateral acceleration g sqrt(n^2 - 1) */
        pc->omega = copysign(MSN_G0 * sqrt(n * n - 1.0) / vh, dchi);
        pc->t1 = pc->t0 + dchi / pc->omega;
    }
    return 0;
}

int msn_target_init(msn_target *tg, const msn_target_params *p, char *err, size_t len)
{
    memset(tg, 0, sizeof *tg);
    if (!p) return msn_fail(err, len, "target", "no parameters");
    if (p->cls != MSN_TARGET_GROUND && p->cls != MSN_TARGET_AIRCRAFT &&
        p->cls != MSN_TARGET_MISSILE)
        return msn_fail(err, len, "target.class", "unknown target class %d", (int)p->cls);
    tg->cls = p->cls;
    if (check_finite3(p->pos0, "target.position", err, len)) return -1;
    if (check_finite3(p->vel0, "target.velocity", err, len)) return -1;
    if (msn_norm(p->vel0) > msn_target_speed_limit(p->cls))
        return msn_fail(err, len, "target.velocity",
                        "%.1f m/s is above the %.0f m/s limit of "
                        "this target class",
                        msn_norm(p->vel0), msn_target_speed_limit(p->cls));
    if (p->cls == MSN_TARGET_GROUND && p->vel0[2] != 0)
        return msn_fail(err, len, "target.velocity", "a ground target has no vertical velocity");
    if (p->n_segments < 0 || p->n_segments > MSN_TARGET_MAX_SEGMENTS)
        return msn_fail(err, len, "target.segments", "%d segments; at most %d", p->n_segments,
                        MSN_TARGET_MAX_SEGMENTS);
    memcpy(tg->p_start, p->pos0, sizeof tg->p_start);
    memcpy(tg->v_start, p->vel0, sizeof tg->v_start);
    double t = 0.0;
    msn_point at = {
        {p->pos0[0], p->pos0[1], p->pos0[2]}, {p->vel0[0], p->vel0[1], p->vel0[2]}, {0}};
    for (int i = 0; i < p->n_segments; i++) {
        const msn_segment *sg = &p->segments[i];
        char f[48];
        snprintf(f, sizeof f, "target.segments[%d]", i);
        if (isnan(sg->start_time))
            return seg_fail(err, len, f, "start_time",
                            "must be a number (< 0: after the previous)");
        if (sg->start_time >= 0) {
            if (sg->start_time < t - 1e-9)
                return seg_fail(err, len, f, "start_time",
                                "%.3f s is before the end of the previous "
                                "segment (%.3f s)",
                                sg->start_time, t);
            if (sg->start_time > t) { /* the straight gap up to the timed segment */
                msn_target_piece *gap = &tg->pieces[tg->n_pieces++];
                gap->kind = MSN_SEG_STRAIGHT;
                gap->segment = -1;
                gap->t0 = t;
                gap->t1 = sg->start_time;
                memcpy(gap->p0, at.pos, sizeof gap->p0);
                memcpy(gap->v0, at.vel, sizeof gap->v0);
                eval_piece(gap, gap->t1, &at);
                t = gap->t1;
            }
        }
        msn_target_piece *pc = &tg->pieces[tg->n_pieces];
        pc->segment = i;
        pc->t0 = t;
        memcpy(pc->p0, at.pos, sizeof pc->p0);
        memcpy(pc->v0, at.vel, sizeof pc->v0);
        if (compile_segment(pc, sg, f, err, len)) return -1;
        if (check_piece_limits(tg, pc, f, err, len)) return -1;
        tg->n_pieces++;
        eval_piece(pc, pc->t1, &at);
        t = pc->t1;
    }
    return 0;
}
