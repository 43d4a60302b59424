/* The scene schema tables (see schema.h) and their lookup by dotted key. */
#include "schema.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"

#define NUM(T, f, flags, unit, doc) {#f, SCENE_K_NUMBER, offsetof(T, f), flags, unit, doc, NULL, 0, 0, NULL}
#define NUMK(T, key, f, flags, unit, doc) {key, SCENE_K_NUMBER, offsetof(T, f), flags, unit, doc, NULL, 0, 0, NULL}
#define VEC(T, f, flags, unit, doc) {#f, SCENE_K_VEC3, offsetof(T, f), flags, unit, doc, NULL, 0, 0, NULL}
#define BOOL(T, f, doc) {#f, SCENE_K_BOOL, offsetof(T, f), 0, "", doc, NULL, 0, 0, NULL}
#define ENUM(T, f, names, doc) {#f, SCENE_K_ENUM, offsetof(T, f), 0, "", doc, names, 0, 0, NULL}
#define STR(T, f, flags, doc) {#f, SCENE_K_STRING, offsetof(T, f), flags, "", doc, NULL, sizeof(((T *)0)->f), 0, NULL}
#define SEC(T, f, table, doc) {#f, SCENE_K_SECTION, offsetof(T, f), 0, "", doc, NULL, 0, 0, table}
#define END {NULL, 0, 0, 0, NULL, NULL, NULL, 0, 0, NULL}

/* The mass properties of a body, at the top of its section. B is a plant_body member `body`
 * of the aircraft section, or the section itself for gimbal and antenna. */
#define BODY_KEYS(T, B)                                                                        \
    NUMK(T, "mass", B mass, SCENE_F_POS, "kg", "mass"),                                        \
    {"cg", SCENE_K_VEC3, offsetof(T, B cg), 0, "m", "centre of gravity in the body frame",     \
     NULL, 0, 0, NULL},                                                                        \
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

static const scene_key servo_keys[] = {
    SEC(scene_servo, azimuth, servo_axis_keys, "azimuth axis"),
    SEC(scene_servo, elevation, servo_axis_keys, "elevation axis"),
    END};

static const char *const axis_demand_types[] = {"fixed", "steps", "scan", NULL};
static const scene_key axis_demand_keys[] = {
    ENUM(msn_axis_demand, type, axis_demand_types, "fixed angle, steps, or sinusoidal scan"),
    NUM(msn_axis_demand, angle, SCENE_F_ANGLE, "rad", "fixed angle, or the angle before the first step"),
    {"steps", SCENE_K_STEPS, offsetof(msn_axis_demand, nsteps), 0, "s, rad",
     "list of {t, angle}: the demand steps to angle at t", NULL, MSN_MAX_STEPS,
     offsetof(msn_axis_demand, steps), NULL},
    NUM(msn_axis_demand, center, SCENE_F_ANGLE, "rad", "scan centre"),
    NUM(msn_axis_demand, amplitude, SCENE_F_ANGLE, "rad", "scan amplitude"),
    NUM(msn_axis_demand, frequency, SCENE_F_NONNEG, "Hz", "scan frequency"),
    NUM(msn_axis_demand, phase, SCENE_F_ANGLE, "rad", "scan phase"),
    END};

static const char *const demand_modes[] = {"axes", "hold_inertial", NULL};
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
static const scene_key solver_keys[] = {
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

static const scene_key output_keys[] = {
    STR(scene_output, dir, 0, "output directory (default out/<scene>)"),
    NUM(scene_output, rate, SCENE_F_POS, "Hz", "output samples per second"),
    BOOL(scene_output, timeseries, "write timeseries.csv"),
    BOOL(scene_output, events, "write events.csv"),
    BOOL(scene_output, summary, "write summary.json"),
    BOOL(scene_output, plots, "write the PNG plots"),
    BOOL(scene_output, frames, "render PNG frames"),
    END};

static const char *const engines[] = {"simbody", NULL};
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
    SEC(scn_scene, solver, solver_keys, "integrator settings"),
    SEC(scn_scene, output, output_keys, "what a run writes"),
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
        *in_deg = deg;
        *value = base + hit->offset;
        if (*p == '\0') return hit;
        /* an index: a vector component, or a step "steps[i].t" / "steps[i].angle[_deg]" */
        char *end;
        long i = strtol(p + 1, &end, 10);
        if (*p != '[' || end == p + 1 || *end != ']' || i < 0) return NULL;
        p = end + 1;
        if (hit->kind == SCENE_K_VEC3) {
            if (*p || i > 2 || deg) return NULL;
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
    }
    return 0;
}

int scene_schema_walk(void *s, scene_key_visit visit, void *ud)
{
    return walk(scene_schema, s, "", visit, ud);
}
