/* The scene: every parameter and setting of a run, as a scene file gives it after defaults
 * were applied and values checked (scene/ module; the public door is scansim/scansim.h, which
 * sees scn_scene as an opaque handle).
 *
 * The struct mirrors the file: each section of the file is a member of the same name, each
 * key a field of the same name (docs/scene-format.md). One schema table (scene_schema.h)
 * describes every key once; the loader, the writer of the resolved scene, scn_scene_set/get
 * and `scansim scene keys` are all driven by it, so they cannot disagree.
 * Angles are in radians here (files may give *_deg keys). */
#ifndef SCANSIM_SCENE_SCENE_H
#define SCANSIM_SCENE_SCENE_H

#include "mission/msn_demand.h"
#include "mission/msn_guidance.h"
#include "mission/msn_phase.h"
#include "mission/msn_pointing.h"
#include "mission/msn_radar.h"
#include "mission/msn_target.h"
#include "plant_simbody/plant.h"
#include "scansim/scansim.h"
#include "servo/srv_params.h"

/* demand.mode: what the scanner is asked to do. */
typedef enum scene_demand_mode {
    SCENE_DEMAND_AXES = 0,        /* each axis follows its own msn_axis_demand */
    SCENE_DEMAND_HOLD_INERTIAL = 1, /* point the boresight at a fixed direction in N */
    SCENE_DEMAND_MISSION = 2       /* the mission (target, radar, phases) drives the scanner
                                      and the aircraft's guidance (docs/mission.md) */
} scene_demand_mode;

typedef struct scene_demand {
    scene_demand_mode mode;
    int feedforward;              /* nonzero: disturbance feedforward K_g g is on (both axes) */
    double direction[3];          /* unit vector in N for hold_inertial */
    msn_axis_demand azimuth, elevation; /* type, angle, steps, scan */
} scene_demand;

/* aircraft.flight.type */
typedef enum scene_flight_type {
    SCENE_FLIGHT_STRAIGHT = 0, /* constant velocity, level attitude at the initial heading */
    SCENE_FLIGHT_TURN = 1      /* straight until turn_start, then a level turn at load factor n */
} scene_flight_type;

typedef struct scene_flight {
    scene_flight_type type;
    int direction;            /* 1 right (starboard), 0 left */
    double turn_start;        /* s */
    double turn_end;          /* s; 0 = the turn never ends */
    double load_factor;       /* n of the level turn (>= 1) */
    double roll_rate_max;     /* peak roll rate of the bank ramps (rad/s); 0 = step */
} scene_flight;

typedef struct scene_aircraft_control {
    double attitude_wn, attitude_zeta;       /* rad/s, 1 */
    double translation_wn, translation_zeta; /* rad/s, 1 */
    double n_max;                            /* control force limit (g) */
} scene_aircraft_control;

typedef struct scene_aircraft_initial {
    double position[3];       /* CG in N (m) */
    double velocity[3];       /* CG velocity in N (m/s) */
    double psi, theta, phi;   /* Cardan angles (rad) */
    double pqr[3];            /* body rates in B (rad/s) */
} scene_aircraft_initial;

/* The aircraft section: the body's mass properties at the section's top level (mass, cg,
 * Ixx, ...), then the keys below. */
typedef struct scene_aircraft {
    plant_body body;
    int fixed;                /* held fixed in space (servo tests) */
    double drag;              /* aerodynamic resistance [R_13] (N s/m) */
    scene_aircraft_initial initial;
    scene_aircraft_control control;
    scene_flight flight;
} scene_aircraft;

/* The scanner section: where it sits and how it starts. */
typedef struct scene_scanner {
    double r_S[3];                  /* scanner origin in B (m) */
    double alpha, epsilon;          /* initial joint angles (rad) */
    double alpha_dot, epsilon_dot;  /* initial joint rates (rad/s) */
} scene_scanner;

/* servo.start: the servo states at t = 0 (docs/model.md section 7). */
typedef enum scene_servo_start { SCENE_SERVO_START_REST = 0, SCENE_SERVO_START_TRIMMED = 1 } scene_servo_start;

typedef struct scene_servo {
    srv_params azimuth, elevation;
    int start; /* scene_servo_start */
} scene_servo;

typedef struct scene_environment {
    double g;                 /* gravity along +Z_N (m/s^2) */
    double disturbance[3];    /* constant disturbance force d [SE_7] in N (N) */
} scene_environment;

/* solver.jacobian: the Newton Jacobian of the Simbody engine (sim/src/sb_jacobian.c). */
typedef enum scene_jacobian { SCENE_JACOBIAN_STRUCTURED = 0, SCENE_JACOBIAN_DIFFERENCE = 1 } scene_jacobian;

/* solver.method: the Simbody engine's integrator (docs/solver-speed.md, "User controllers"). */
typedef enum scene_method { SCENE_METHOD_BDF = 0, SCENE_METHOD_ESDIRK = 1 } scene_method;

typedef struct scene_solver {
    int method;               /* scene_method */
    int linear_solver;        /* 0 dense (the only one: docs/scene-format.md) */
    int jacobian;             /* scene_jacobian */
    double rtol, atol;
    double max_step;          /* s; 0 = no limit */
} scene_solver;

typedef struct scene_output {
    char dir[512];            /* output directory; "" = out/<scene name> */
    double rate;              /* output samples per second (Hz) */
    int timeseries, events, summary, plots, frames;
    int frames_camera;        /* chase, closeup, tactical, split (render/frames.h order) */
    double frames_width, frames_height; /* pixels */
    double frames_fps;        /* frames per simulated second */
} scene_output;

/* Number of derived values (scene/src/derived.c). */
#define SCENE_NDERIVED 11

/* engine: which engine runs the scene. */
typedef enum scene_engine { SCENE_ENGINE_SIMBODY = 0, SCENE_ENGINE_BONDGRAPH = 1 } scene_engine;

struct scn_scene {
    char file[512];           /* the scene file it came from ("" when built in code) */
    char scene[128];          /* the scene's name */
    char description[256];
    int engine;               /* scene_engine */
    double until;             /* simulated end time (s) */
    scene_aircraft aircraft;
    plant_body gimbal, antenna;
    scene_scanner scanner;
    scene_servo servo;
    scene_demand demand;
    scene_environment environment;
    msn_target_params target;     /* the target's track */
    msn_radar_params radar;       /* beam, range, dead angle, dwell, loss time, shoot range */
    msn_phase_params mission;     /* track_time, shot_time */
    msn_guidance_params guidance; /* the aircraft's guidance in the mission's phases */
    msn_pointing_params pointing; /* the search scan and the blends of the scanner demand */
    scene_solver solver;
    scene_output output;
    /* which derived values (bit k: entry k of scene/src/derived.c) the scene set itself; the
     * others follow their base values */
    unsigned derived_explicit;
};

/* Fill s with the model's defaults (a level, straight flight with the scanner at rest). */
void scene_defaults(scn_scene *s);

/* The plant's parameters and initial state as the scene sets them. */
plant_params scene_plant_params(const scn_scene *s);
plant_initial scene_plant_initial(const scn_scene *s);

/* The radar's and the pointing's parameters as the mission uses them: the scene's keys plus
 * the field of regard and rate limits taken from the servo axes (travel, rate_max). */
msn_radar_params scene_radar_params(const scn_scene *s);
msn_pointing_params scene_pointing_params(const scn_scene *s);

/* Check the whole scene as the modules that own the parameters do (plant, servo axes) plus
 * the scene's own rules. lines (may be NULL) gives the line of a key (see scene_schema.h);
 * the error names the dotted key and, through lines, the line. Returns 0 or < 0. */
struct scene_keylines;
int scene_validate(const scn_scene *s, const struct scene_keylines *lines, scn_error *err);

#endif
