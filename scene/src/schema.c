/* The scene schema tables (see schema.h) and their lookup by dotted key. */
#include "schema.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"

/* Designated initializers: every field a kind does not use stays 0. */
#define NUM(T, f, fl, u, d) {.name = #f, .kind = SCENE_K_NUMBER, .offset = offsetof(T, f), .flags = fl, .unit = u, .doc = d}
#define NUMK(T, key, f, fl, u, d) {.name = key, .kind = SCENE_K_NUMBER, .offset = offsetof(T, f), .flags = fl, .unit = u, .doc = d}
#define VEC(T, f, fl, u, d) {.name = #f, .kind = SCENE_K_VEC3, .offset = offsetof(T, f), .flags = fl, .unit = u, .doc = d}
#define VECK(T, key, f, fl, u, d) {.name = key, .kind = SCENE_K_VEC3, .offset = offsetof(T, f), .flags = fl, .unit = u, .doc = d}
#define BOOL(T, f, d) {.name = #f, .kind = SCENE_K_BOOL, .offset = offsetof(T, f), .unit = "", .doc = d}
#define ENUM(T, f, nm, d) {.name = #f, .kind = SCENE_K_ENUM, .offset = offsetof(T, f), .unit = "", .doc = d, .names = nm}
#define STR(T, f, fl, d) {.name = #f, .kind = SCENE_K_STRING, .offset = offsetof(T, f), .flags = fl, .unit = "", .doc = d, .size = sizeof(((T *)0)->f)}
#define SEC(T, f, table, d) {.name = #f, .kind = SCENE_K_SECTION, .offset = offsetof(T, f), .unit = "", .doc = d, .keys = table}
#define SECK(T, key, f, table, d) {.name = key, .kind = SCENE_K_SECTION, .offset = offsetof(T, f), .unit = "", .doc = d, .keys = table}
#define END {.name = NULL}


/* The mass properties of a body, at the top of its section. B is a plant_body member `body`
 * of the aircraft section, or the section itself for gimbal and antenna. */
#define BODY_KEYS(T, B)                                                                        \
    NUMK(T, "mass", B mass, SCENE_F_POS, "kg", "mass"),                                        \
    VECK(T, "cg", B cg, 0, "m", "centre of gravity in the body frame"),                       \
    NUMK(T, "Ixx", B Ixx, 0, "kg m^2", "central inertia, xx"),                                 \
    NUMK(T, "Iyy", B Iyy, 0, "kg m^2", "central inertia, yy"),                                 \
    NUMK(T, "Izz", B Izz, 0, "kg m^2", "central inertia, zz"),                                 \
    NUMK(T, "Ixy", B Ixy, 0, "kg m^2", "inertia tensor entry xy"),                             \
    NUMK(T, "Ixz", B Ixz, 0, "kg m^2", "inertia tensor entry xz (the aircraft's is -Jxz)"),    \
    NUMK(T, "Iyz", B Iyz, 0, "kg m^2", "inertia tensor entry yz")

static const scene_key body_keys[] = {BODY_KEYS(plant_body, ), END};

static const scene_key initial_keys[] = {
    VEC(scene_aircraft_initial, position, 0, "m", "CG position in N (north, east, down)"),
    VEC(scene_aircraft_initial, velocity, 0, "m/s", "CG velocity in N"),
    NUM(scene_aircraft_initial, psi, SCENE_F_ANGLE, "rad", "heading"),
    NUM(scene_aircraft_initial, theta, SCENE_F_ANGLE, "rad", "elevation (|theta| <= 80 deg)"),
    NUM(scene_aircraft_initial, phi, SCENE_F_ANGLE, "rad", "bank"),
    VEC(scene_aircraft_initial, pqr, SCENE_F_ANGLE, "rad/s", "body rates p, q, r in B"),
    END};

static const scene_key control_keys[] = {
    NUM(scene_aircraft_control, attitude_wn, SCENE_F_POS, "rad/s", "attitude loop natural frequency"),
    NUM(scene_aircraft_control, attitude_zeta, SCENE_F_POS, "1", "attitude loop damping"),
    NUM(scene_aircraft_control, translation_wn, SCENE_F_NONNEG, "rad/s", "translation loop natural frequency"),
    NUM(scene_aircraft_control, translation_zeta, SCENE_F_NONNEG, "1", "translation loop damping"),
    NUM(scene_aircraft_control, n_max, SCENE_F_POS, "g", "control force limit"),
    END};

static const char *const flight_types[] = {"straight", "turn", NULL};
static const char *const directions[] = {"left", "right", NULL};
static const scene_key flight_keys[] = {
    ENUM(scene_flight, type, flight_types, "straight, or a level turn"),
    ENUM(scene_flight, direction, directions, "side of the turn"),
    NUM(scene_flight, turn_start, SCENE_F_NONNEG, "s", "time the roll-in starts"),
    NUM(scene_flight, turn_end, SCENE_F_NONNEG, "s", "time the roll-out starts (0 = never)"),
    NUM(scene_flight, load_factor, SCENE_F_POS, "g", "load factor of the level turn (>= 1)"),
    NUM(scene_flight, roll_rate_max, SCENE_F_NONNEG | SCENE_F_ANGLE, "rad/s",
        "peak roll rate of the bank ramps (0 = a bank step)"),
    END};

static const scene_key aircraft_keys[] = {
    BODY_KEYS(scene_aircraft, body.),
    BOOL(scene_aircraft, fixed, "held fixed in space (servo tests)"),
    NUM(scene_aircraft, drag, SCENE_F_NONNEG, "N s/m", "aerodynamic resistance [R_13]"),
    SEC(scene_aircraft, initial, initial_keys, "initial state"),
    SEC(scene_aircraft, control, control_keys, "attitude and translation controls"),
    SEC(scene_aircraft, flight, flight_keys, "the flight plan"),
    END};

static const scene_key scanner_keys[] = {
    VEC(scene_scanner, r_S, 0, "m", "scanner origin in B"),
    NUM(scene_scanner, alpha, SCENE_F_ANGLE, "rad", "initial azimuth joint angle"),
    NUM(scene_scanner, epsilon, SCENE_F_ANGLE, "rad", "initial elevation joint angle"),
    NUM(scene_scanner, alpha_dot, SCENE_F_ANGLE, "rad/s", "initial azimuth joint rate"),
    NUM(scene_scanner, epsilon_dot, SCENE_F_ANGLE, "rad/s", "initial elevation joint rate"),
    END};

#define SRV(f, flags, unit, doc) NUM(srv_params, f, flags, unit, doc)
static const scene_key servo_axis_keys[] = {
    SRV(K_ea, 0, "V/V", "error amplifier gain"),
    SRV(T_ea, 0, "s", "error amplifier integral time"),
    SRV(aw_ea, 0, "1", "error amplifier anti-windup gain"),
    SRV(A_p, 0, "V/V", "power stage ratio [TF_1]"),
    SRV(V_bus, 0, "V", "power stage output limit"),
    SRV(R_dc, 0, "ohm", "winding resistance"),
    SRV(L_a, 0, "H", "winding inductance"),
    SRV(R_cs, 0, "ohm", "current sense resistor"),
    SRV(G_cs, 0, "V/V", "current sensor amplifier gain"),
    SRV(K_t, 0, "N m/A", "torque constant [GY_2]"),
    SRV(J_m, 0, "kg m^2", "rotor inertia"),
    SRV(R_vm, 0, "N m s/rad", "rotor viscous friction [R_6]"),
    SRV(k_s, 0, "N m/rad", "gearbox stiffness [C_1], motor side"),
    SRV(c_s, 0, "N m s/rad", "gearbox damping, motor side"),
    SRV(N_2, 0, "1", "gearing ratio [TF_4]"),
    SRV(travel, SCENE_F_ANGLE, "rad", "travel limit"),
    SRV(rate_max, SCENE_F_ANGLE, "rad/s", "maximum velocity theta_limit"),
    SRV(rate_ramp, SCENE_F_ANGLE, "rad", "zone before each travel end where the rate limit ramps to 0"),
    SRV(u_max, 0, "V", "command voltage limit"),
    SRV(K_p, 0, "V/rad", "position loop proportional gain"),
    SRV(K_v, 0, "V s/rad", "position loop rate gain"),
    SRV(K_i, 0, "V/(rad s)", "position loop integral gain"),
    SRV(u_i_max, 0, "V", "integrator clamp"),
    SRV(T_aw, 0, "s", "integrator back-calculation time (0 = off)"),
    SRV(slew_max, SCENE_F_ANGLE, "rad/s", "virtual rate limit of the position loop (0 = off)"),
    SRV(e_int, SCENE_F_ANGLE, "rad", "integrator error band (0 = off)"),
    SRV(K_gp, 0, "V s/rad", "disturbance feedforward gain, position mode"),
    SRV(K_vv, 0, "V s/rad", "velocity loop proportional gain"),
    SRV(K_fv, 0, "V s/rad", "rate demand feedforward gain, velocity mode"),
    SRV(K_gv, 0, "V s/rad", "disturbance feedforward gain, velocity mode"),
    SRV(hyst, SCENE_F_ANGLE, "rad/s", "mode switch hysteresis on the rate demand"),
    SRV(T_bump, 0, "s", "decay time of the bumpless-transfer state"),
    END};

static const char *const servo_starts[] = {"rest", "trimmed", NULL};
static const scene_key servo_keys[] = {
    SEC(scene_servo, azimuth, servo_axis_keys, "azimuth axis"),
    SEC(scene_servo, elevation, servo_axis_keys, "elevation axis"),
    ENUM(scene_servo, start, servo_starts,
         "servo states at t = 0: rest (i = 0, integrators 0) or trimmed (current and integrators "
         "holding the initial static load)"),
    END};

static const char *const axis_demand_types[] = {"fixed", "steps", "scan", NULL};
static const scene_key axis_demand_keys[] = {
    ENUM(msn_axis_demand, type, axis_demand_types, "fixed angle, steps, or sinusoidal scan"),
    NUM(msn_axis_demand, angle, SCENE_F_ANGLE, "rad", "fixed angle, or the angle before the first step"),
    {.name = "steps", .kind = SCENE_K_STEPS, .offset = offsetof(msn_axis_demand, nsteps), .unit = "s, rad",
     .doc = "list of {t, angle}: the demand steps to angle at t", .size = MSN_MAX_STEPS,
     .aux = offsetof(msn_axis_demand, steps)},
    NUM(msn_axis_demand, center, SCENE_F_ANGLE, "rad", "scan centre"),
    NUM(msn_axis_demand, amplitude, SCENE_F_ANGLE, "rad", "scan amplitude"),
    NUM(msn_axis_demand, frequency, SCENE_F_NONNEG, "Hz", "scan frequency"),
    NUM(msn_axis_demand, phase, SCENE_F_ANGLE, "rad", "scan phase"),
    NUM(msn_axis_demand, ramp, SCENE_F_NONNEG, "s", "scan amplitude ramp-in time from t = 0 (0 = none)"),
    END};

static const char *const demand_modes[] = {"axes", "hold_inertial", "mission", NULL};
static const scene_key demand_keys[] = {
    ENUM(scene_demand, mode, demand_modes, "per-axis demands, or hold a fixed direction in N"),
    BOOL(scene_demand, feedforward, "disturbance feedforward K_g g on both axes"),
    VEC(scene_demand, direction, 0, "1", "direction held in N (normalised)"),
    SEC(scene_demand, azimuth, axis_demand_keys, "azimuth demand"),
    SEC(scene_demand, elevation, axis_demand_keys, "elevation demand"),
    END};

static const scene_key environment_keys[] = {
    NUM(scene_environment, g, SCENE_F_NONNEG, "m/s^2", "gravity along +Z_N"),
    VEC(scene_environment, disturbance, 0, "N", "constant disturbance force [SE_7] in N"),
    END};

static const char *const linear_solvers[] = {"dense", NULL};
static const char *const jacobians[] = {"structured", "difference", NULL};
static const char *const methods[] = {"bdf", "esdirk", NULL};
static const scene_key solver_keys[] = {
    ENUM(scene_solver, method, methods,
         "Simbody engine's integrator: bdf (CVODE) or esdirk (ARKODE's ESDIRK547L2SA, a "
         "one-step method; docs/solver-speed.md)"),
    ENUM(scene_solver, linear_solver, linear_solvers, "CVODE's linear solver"),
    ENUM(scene_solver, jacobian, jacobians,
         "Newton Jacobian: structured (servo, coupling and kinematics; slow plant terms left "
         "out) or difference quotients of the whole model"),
    NUM(scene_solver, rtol, SCENE_F_POS, "1", "relative tolerance"),
    NUM(scene_solver, atol, SCENE_F_POS, "state units",
        "absolute tolerance; the servo's internal states get theirs from it in their own units "
        "(docs/solver-speed.md)"),
    NUM(scene_solver, max_step, SCENE_F_NONNEG, "s", "largest step (0 = no limit)"),
    END};

/* in render/frames.h's rnd_camera order */
static const char *const frame_cameras[] = {"chase", "closeup", "tactical", "split", NULL};
static const scene_key output_keys[] = {
    STR(scene_output, dir, 0, "output directory (default out/<scene>)"),
    NUM(scene_output, rate, SCENE_F_POS, "Hz", "output samples per second"),
    BOOL(scene_output, timeseries, "write timeseries.csv"),
    BOOL(scene_output, events, "write events.csv"),
    BOOL(scene_output, summary, "write summary.json"),
    BOOL(scene_output, plots, "write the PNG plots"),
    BOOL(scene_output, frames, "render PNG frames into DIR/frames/ (docs/render.md)"),
    ENUM(scene_output, frames_camera, frame_cameras, "the frames' camera"),
    NUM(scene_output, frames_width, SCENE_F_POS, "px", "frame width"),
    NUM(scene_output, frames_height, SCENE_F_POS, "px", "frame height"),
    NUM(scene_output, frames_fps, SCENE_F_POS, "1/s", "frames per simulated second"),
    END};

/* ---- the mission (docs/mission.md) */
static const char *const segment_kinds[] = {"straight", "turn", "weave", "waypoints", "evasive", NULL};
static const scene_key segment_keys[] = {
    ENUM(msn_segment, kind, segment_kinds, "straight, turn, weave, waypoints or evasive"),
    NUM(msn_segment, start_time, 0, "s", "< 0: right after the previous segment; >= 0: straight until then"),
    NUM(msn_segment, duration, 0, "s", "straight, turn, weave: how long"),
    NUM(msn_segment, turn_rate, SCENE_F_ANGLE, "rad/s", "turn: horizontal turn rate, > 0 right"),
    NUM(msn_segment, load_factor, 0, "g", "evasive: load factor of the break turn"),
    NUM(msn_segment, heading_change, SCENE_F_ANGLE, "rad", "evasive: heading change, > 0 right"),
    NUM(msn_segment, weave_amplitude, SCENE_F_ANGLE, "rad", "weave: heading amplitude"),
    NUM(msn_segment, weave_period, 0, "s", "weave: period"),
    {.name = "waypoints", .kind = SCENE_K_POINTS, .offset = offsetof(msn_segment, n_waypoints), .unit = "m",
     .doc = "waypoints: the points in N the spline passes", .size = MSN_TARGET_MAX_WAYPOINTS,
     .aux = offsetof(msn_segment, waypoints)},
    NUM(msn_segment, speed, SCENE_F_NONNEG, "m/s", "waypoints: mean speed (0 = the entry speed)"),
    END};

static const char *const target_classes[] = {"ground", "aircraft", "missile", NULL};
static const scene_key target_keys[] = {
    {.name = "class", .kind = SCENE_K_ENUM, .offset = offsetof(msn_target_params, cls), .unit = "", .names = target_classes, .doc = "ground, aircraft or missile (sets the speed and load limits)"},
    VECK(msn_target_params, "position", pos0, 0, "m", "position at t = 0 in N"),
    VECK(msn_target_params, "velocity", vel0, 0, "m/s", "velocity at t = 0 in N"),
    {.name = "segments", .kind = SCENE_K_LIST, .offset = offsetof(msn_target_params, n_segments), .unit = "",
     .doc = "the track after t = 0, segment by segment (each with the keys segments[i].KEY)", .size = MSN_TARGET_MAX_SEGMENTS,
     .aux = offsetof(msn_target_params, segments), .keys = segment_keys, .elem = sizeof(msn_segment)},
    END};

static const scene_key radar_keys[] = {
    NUM(msn_radar_params, beam_half_angle, SCENE_F_POS | SCENE_F_ANGLE, "rad", "beam half-angle about the boresight"),
    NUM(msn_radar_params, range_max, SCENE_F_POS, "m", "detection range"),
    NUM(msn_radar_params, dead_elevation, SCENE_F_ANGLE, "rad", "line-of-sight elevation beyond which the target is in the dead angle"),
    NUM(msn_radar_params, dwell, SCENE_F_NONNEG, "s", "time in the beam before a detection counts"),
    NUM(msn_radar_params, loss_time, SCENE_F_NONNEG, "s", "time outside the beam before the track is lost"),
    NUM(msn_radar_params, shoot_range, SCENE_F_POS, "m", "range at which PURSUIT fires"),
    END};

/* the phases a run may start in (msn_phase_params_check), with their msn_phase values */
static const char *const start_phases[] = {"search", "orbit", NULL};
static const int start_phase_values[] = {MSN_PHASE_SEARCH, MSN_PHASE_ORBIT};
static const scene_key mission_keys[] = {
    {.name = "start", .kind = SCENE_K_ENUM, .offset = offsetof(msn_phase_params, start), .unit = "",
     .doc = "the phase a run starts in", .names = start_phases, .values = start_phase_values},
    NUM(msn_phase_params, track_time, SCENE_F_POS, "s", "time in TRACK before PURSUIT"),
    NUM(msn_phase_params, shot_time, SCENE_F_POS, "s", "time in SHOOT before BREAK_AWAY"),
    END};

#define GDN(f, flags, unit, doc) NUM(msn_guidance_params, f, flags, unit, doc)
static const scene_key guidance_keys[] = {
    GDN(speed_cruise, SCENE_F_POS, "m/s", "speed in SEARCH, TRACK, ORBIT"),
    GDN(speed_pursuit, SCENE_F_POS, "m/s", "speed in PURSUIT and SHOOT"),
    GDN(speed_break, SCENE_F_POS, "m/s", "speed in BREAK_AWAY"),
    GDN(speed_min, SCENE_F_POS, "m/s", "lowest speed"),
    GDN(accel_max, SCENE_F_POS, "m/s^2", "speed rate bound"),
    GDN(speed_tau, SCENE_F_POS, "s", "speed lag"),
    GDN(bank_max, SCENE_F_POS | SCENE_F_ANGLE, "rad", "bank bound"),
    GDN(roll_rate_max, SCENE_F_POS | SCENE_F_ANGLE, "rad/s", "roll rate bound"),
    GDN(roll_tau, SCENE_F_POS, "s", "roll-rate lag"),
    GDN(gamma_max, SCENE_F_POS | SCENE_F_ANGLE, "rad", "flight-path angle bound"),
    GDN(gamma_rate_max, SCENE_F_POS | SCENE_F_ANGLE, "rad/s", "flight-path angle rate bound"),
    GDN(gamma_tau, SCENE_F_POS, "s", "flight-path rate lag"),
    GDN(heading_gain, SCENE_F_POS, "1/s", "heading rate per heading error"),
    GDN(altitude_gain, SCENE_F_POS, "1/s", "climb rate per altitude error"),
    GDN(altitude_min, 0, "m", "PURSUIT never aims below this altitude (up)"),
    GDN(orbit_radius, SCENE_F_POS, "m", "ORBIT circle radius at cruise speed"),
    BOOL(msn_guidance_params, orbit_right, "ORBIT circles to the right"),
    GDN(break_offset, SCENE_F_ANGLE, "rad", "BREAK_AWAY keeps the target this far off the nose"),
    GDN(n_max, SCENE_F_POS, "g", "load factor bound of the guidance"),
    END};

static const scene_key scan_axis_keys[] = {
    NUM(msn_scan_axis, center, SCENE_F_ANGLE, "rad", "scan centre"),
    NUM(msn_scan_axis, amplitude, SCENE_F_NONNEG | SCENE_F_ANGLE, "rad", "scan amplitude"),
    NUM(msn_scan_axis, frequency, SCENE_F_NONNEG, "Hz", "scan frequency"),
    NUM(msn_scan_axis, phase, SCENE_F_ANGLE, "rad", "scan phase"),
    END};

static const scene_key pointing_keys[] = {
    SECK(msn_pointing_params, "azimuth", scan[0], scan_axis_keys, "the search scan in azimuth"),
    SECK(msn_pointing_params, "elevation", scan[1], scan_axis_keys, "the search scan in elevation"),
    NUM(msn_pointing_params, accel_max, SCENE_F_POS, "rad/s^2", "acceleration budget of a blend between demands"),
    NUM(msn_pointing_params, blend_min, SCENE_F_POS, "s", "shortest blend"),
    BOOL(msn_pointing_params, stabilised, "the search scan is roll and pitch stabilised"),
    END};

static const char *const engines[] = {"simbody", "bondgraph", NULL};
const scene_key scene_schema[] = {
    STR(scn_scene, scene, 0, "the scene's name"),
    STR(scn_scene, description, 0, "one line on what the scene shows"),
    ENUM(scn_scene, engine, engines, "the engine that runs the scene"),
    NUM(scn_scene, until, SCENE_F_POS, "s", "simulated end time"),
    SEC(scn_scene, aircraft, aircraft_keys, "the aircraft body, initial state, controls, flight plan"),
    SEC(scn_scene, gimbal, body_keys, "the gimbal box (frame G)"),
    SEC(scn_scene, antenna, body_keys, "the antenna (frame A)"),
    SEC(scn_scene, scanner, scanner_keys, "where the scanner sits and how it starts"),
    SEC(scn_scene, servo, servo_keys, "the two servo axes"),
    SEC(scn_scene, demand, demand_keys, "what the scanner is asked to do"),
    SEC(scn_scene, environment, environment_keys, "gravity and disturbance"),
    SEC(scn_scene, target, target_keys, "the target the mission pursues"),
    SEC(scn_scene, radar, radar_keys, "the radar: beam, range, dead angle, timings"),
    SEC(scn_scene, mission, mission_keys, "the mission's phase timings"),
    SEC(scn_scene, guidance, guidance_keys, "the aircraft's guidance in the mission"),
    SEC(scn_scene, pointing, pointing_keys, "the scanner's search scan and blends in the mission"),
    SEC(scn_scene, solver, solver_keys, "integrator settings"),
    SEC(scn_scene, output, output_keys, "what a run writes"),
    {.name = "derived", .kind = SCENE_K_DERIVED, .offset = offsetof(scn_scene, derived_explicit), .unit = "",
     .doc = "the derived values that follow their base (written by the resolved scene)"},
    END};

const scene_key *scene_schema_find(const char *key, void *s, void **value, int *in_deg,
                                   int *component)
{
    const scene_key *table = scene_schema;
    char *base = s;
    const char *p = key;
    *in_deg = 0;
    *component = -1;
    for (;;) {
        size_t n = strcspn(p, ".[");
        const scene_key *hit = NULL;
        int deg = 0;
        for (const scene_key *k = table; k->name; k++) {
            size_t kl = strlen(k->name);
            if (kl == n && !strncmp(p, k->name, n)) hit = k;
            else if ((k->flags & SCENE_F_ANGLE) && n == kl + 4 && !strncmp(p, k->name, kl) &&
                     !strncmp(p + kl, "_deg", 4)) {
                hit = k;
                deg = 1;
            }
            if (hit) break;
        }
        if (!hit) return NULL;
        p += n;
        if (hit->kind == SCENE_K_SECTION) {
            if (*p != '.') return NULL;
            base += hit->offset;
            table = hit->keys;
            p++;
            continue;
        }
        if (hit->kind == SCENE_K_LIST && *p == '[') { /* "segments[1].duration" */
            char *end;
            long i = strtol(p + 1, &end, 10);
            if (end == p + 1 || *end != ']' || end[1] != '.' || i < 0 || i >= *(int *)(base + hit->offset))
                return NULL;
            base += hit->aux + (size_t)i * hit->elem;
            table = hit->keys;
            p = end + 2;
            continue;
        }
        *in_deg = deg;
        *value = base + hit->offset;
        if (*p == '\0') return hit;
        /* an index: a vector component, or a step "steps[i].t" / "steps[i].angle[_deg]" */
        char *end;
        long i = strtol(p + 1, &end, 10);
        if (*p != '[' || end == p + 1 || *end != ']' || i < 0) return NULL;
        p = end + 1;
        if (hit->kind == SCENE_K_VEC3) {
            if (*p || i > 2) return NULL; /* pqr_deg[1]: one component in degrees */
            *component = (int)i;
            return hit;
        }
        if (hit->kind != SCENE_K_STEPS || i >= *(int *)(base + hit->offset) || *p != '.')
            return NULL; /* only the steps the demand has */
        msn_step *st = (msn_step *)(base + hit->aux) + i;
        p++;
        *component = (int)i;
        if (!strcmp(p, "t")) *value = &st->t;
        else if (!strcmp(p, "angle")) *value = &st->angle;
        else if (!strcmp(p, "angle_deg")) {
            *value = &st->angle;
            *in_deg = 1;
        } else return NULL;
        return hit;
    }
}

static int walk(const scene_key *table, char *base, const char *prefix, scene_key_visit visit,
                void *ud)
{
    for (const scene_key *k = table; k->name; k++) {
        char path[160];
        snprintf(path, sizeof path, "%s%s%s", prefix, prefix[0] ? "." : "", k->name);
        int rc = k->kind == SCENE_K_SECTION ? walk(k->keys, base + k->offset, path, visit, ud)
                                            : visit(path, k, base + k->offset, ud);
        if (rc) return rc;
        if (k->kind == SCENE_K_LIST) { /* then the keys of one element: "segments[i].kind" */
            snprintf(path, sizeof path, "%s%s%s[i]", prefix, prefix[0] ? "." : "", k->name);
            if ((rc = walk(k->keys, base + k->aux, path, visit, ud))) return rc;
        }
    }
    return 0;
}

int scene_schema_walk(void *s, scene_key_visit visit, void *ud)
{
    return walk(scene_schema, s, "", visit, ud);
}
