/* scansim: the public C API.
 *
 * Conventions (see docs/CONTRIBUTING.md and docs/c-api.md):
 *  - Every public name starts with scn_ (functions, types) or SCN_ (macros, enum values).
 *  - Objects are opaque typed handles made by scn_*_create / scn_*_load and freed by
 *    scn_*_destroy / scn_*_free; every destroy function is safe on NULL.
 *  - Functions that can fail return an scn_status: 0 is success, > 0 is information,
 *    < 0 is failure. scn_status_name() names a code. Functions that read input also
 *    fill an scn_error record that names the file, line and field at fault.
 *  - User callbacks take a void *user_data and return 0 for ok, > 0 for a recoverable
 *    problem (the integrator retries with a smaller step), < 0 to stop the run.
 *  - The library keeps no global state of its objects (the drawing module, once loaded for
 *    plots or frames, stays loaded for the process) and never calls exit().
 *  - Threads: distinct objects (scenes, simulations, results) may be used from distinct
 *    threads at the same time, and runs in parallel threads give the same bits as one by one
 *    (tests/api/api_threads.c, run under ThreadSanitizer by `make test-tsan`). One object must
 *    not be used from two threads at once; scn_sim_request_stop may also be called from a
 *    signal handler while the simulation runs. Reading a scene (scn_scene_copy, scn_sim_create,
 *    the getters) from several threads at once is safe while no thread changes it. The plots
 *    (scn_results_close with output.plots) go through PLplot, which is not thread-safe: close
 *    results with plots from one thread at a time (or turn plots off in parallel runs).
 *  - Callbacks: from inside a callback of a simulation (controller, observer, event listener)
 *    its queries, scn_sim_set_observer, scn_sim_set_event_listener and
 *    scn_sim_request_stop may be called; the calls that change it (run_until, advance,
 *    reset, set_state, set_demand, set_controller, set_results) return SCN_ERR_STATE, and
 *    scn_sim_destroy does nothing (destroy it after the run returns).
 * This header is C11 and also valid C++.
 */
#ifndef SCANSIM_SCANSIM_H
#define SCANSIM_SCANSIM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Symbols exported from libscansim; everything else stays hidden. */
#if defined(SCANSIM_BUILDING_LIBRARY)
#define SCN_API __attribute__((visibility("default")))
#else
#define SCN_API
#endif

/* ---- version ------------------------------------------------------------------ */
#define SCN_VERSION_MAJOR 0
#define SCN_VERSION_MINOR 1
#define SCN_VERSION_PATCH 0
/* One integer that grows with each release: major*10000 + minor*100 + patch. */
#define SCN_VERSION_NUMBER (SCN_VERSION_MAJOR * 10000 + SCN_VERSION_MINOR * 100 + SCN_VERSION_PATCH)

/* The version of the linked library as "major.minor.patch" (static storage, never NULL).
 * Compare with SCN_VERSION_* to detect a header/library mismatch. */
SCN_API const char *scn_version(void);

/* The version of the linked library as SCN_VERSION_NUMBER would give it. */
SCN_API int scn_version_number(void);

/* ---- status codes ----------------------------------------------------------------- */
typedef enum scn_status {
    SCN_OK = 0,               /* success */
    SCN_ERR_ARGUMENT = -1,    /* a NULL handle, an out-of-range index or a bad option */
    SCN_ERR_NOMEM = -2,       /* an allocation failed */
    SCN_ERR_IO = -3,          /* a file could not be opened, read or written */
    SCN_ERR_PARSE = -4,       /* an input file is not well-formed (YAML syntax) */
    SCN_ERR_INPUT = -5,       /* an input file is well-formed but a field is wrong */
    SCN_ERR_PARAMETER = -6,   /* a physically impossible parameter (negative mass, ...) */
    SCN_ERR_SOLVER = -7,      /* the integrator failed (step size too small, no convergence) */
    SCN_ERR_CALLBACK = -8,    /* a user callback asked to stop (returned < 0) */
    SCN_ERR_PLANT = -9,       /* the multibody plant failed (Simbody error) */
    SCN_ERR_STATE = -10,      /* the call is not valid in the object's current state */
    SCN_ERR_INTERRUPTED = -11, /* the run stopped because scn_sim_request_stop asked it to */
    SCN_ERR_INTERNAL = -99    /* a bug: please report it with the message */
} scn_status;

/* The enum name of a status code ("SCN_ERR_INPUT"); "SCN_UNKNOWN" for other values. */
SCN_API const char *scn_status_name(int status);

/* ---- error record ----------------------------------------------------------------- */
/* Filled by functions that can fail on user input. All strings are NUL-terminated and
 * empty when they do not apply; line is 0 when no line applies. */
typedef struct scn_error {
    int status;          /* the scn_status that was returned */
    char file[512];      /* the input file at fault, or "" */
    int line;            /* 1-based line in that file, or 0 */
    char field[128];     /* the key or element at fault (e.g. "servo.azimuth.L_a"), or "" */
    char message[512];   /* what is wrong, in one sentence */
} scn_error;

/* Clear an error record to "no error". Safe on NULL. */
SCN_API void scn_error_clear(scn_error *err);

/* Format err as "file:line: field: message" (parts that do not apply are left out)
 * into buf of size len; returns buf. Never fails; truncates to fit. */
SCN_API char *scn_error_format(const scn_error *err, char *buf, size_t len);

/* ---- opaque handles --------------------------------------------------------------- */
/* A loaded and validated scene (parameters, demands, solver and output settings). */
typedef struct scn_scene scn_scene;
/* One simulation: plant, two servo axes, controls, integrator and observers. */
typedef struct scn_sim scn_sim;

/* ---- scenes ------------------------------------------------------------------------ */
/* Load and validate a scene file (YAML, docs/scene-format.md). Missing keys take the model's
 * defaults (docs/model.md). Returns NULL on failure with err (may be NULL) naming the file,
 * line and key. */
SCN_API scn_scene *scn_scene_load(const char *path, scn_error *err);

/* The same from len bytes of YAML text; name (may be NULL: "(memory)") stands for the text
 * in errors. */
SCN_API scn_scene *scn_scene_load_string(const char *text, size_t len, const char *name,
                                         scn_error *err);

/* A scene with every value at its default (docs/model.md). NULL only if out of memory. */
SCN_API scn_scene *scn_scene_create_default(void);

/* A copy of scene; NULL for NULL or when out of memory. Free it with scn_scene_free. */
SCN_API scn_scene *scn_scene_copy(const scn_scene *scene);

/* Free a scene; safe on NULL. A simulation keeps its own copy, so this may follow create. */
SCN_API void scn_scene_free(scn_scene *scene);

/* The scene's name (the `scene:` key); "" for NULL. */
SCN_API const char *scn_scene_name(const scn_scene *scene);

/* The scene's end time `until` (s); 0 for NULL. */
SCN_API double scn_scene_until(const scn_scene *scene);

/* What a run of the scene writes (the scene's `output` section). */
typedef struct scn_outputs {
    char dir[512];      /* output directory (default "out/<scene name>") */
    double rate;        /* output samples per second (Hz) */
    int timeseries;     /* write timeseries.csv */
    int events;         /* write events.csv */
    int summary;        /* write summary.json */
    int plots;          /* write PNG plots of the run */
    int frames;         /* render PNG frames (needs the renderer; not available yet) */
} scn_outputs;

/* Fill out with the scene's output settings. Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_scene_outputs(const scn_scene *scene, scn_outputs *out);

/* Write the resolved scene (every value used, SI units, radians) as YAML that loads back
 * to the same values. Returns 0 or < 0 with err filled. */
SCN_API int scn_scene_write(const scn_scene *scene, const char *path, scn_error *err);

/* ---- scene parameters by dotted key --------------------------------------------------
 * Every key of a scene file is reachable by its dotted path: "servo.azimuth.K_p",
 * "aircraft.initial.position[2]" (one component of a vector), "scanner.alpha_deg" (an angle
 * in degrees: the value is converted), "demand.azimuth.steps[0].t" (a step the demand has).
 * A set goes through the same checks as the file (the key's range, then the whole scene as
 * scn_scene_load checks it); a value that fails leaves the scene unchanged and fills err with
 * the key and the reason. `scansim scene keys` lists every key with unit, default and
 * meaning. */

/* Set a numeric key (numbers, vector components, steps; booleans as 0 or 1). Returns 0,
 * SCN_ERR_INPUT (unknown key, wrong kind: a NaN or an infinity is not a number of the
 * format), SCN_ERR_PARAMETER (value refused), SCN_ERR_ARGUMENT (scene or key NULL). */
SCN_API int scn_scene_set(scn_scene *scene, const char *key, double value, scn_error *err);

/* Read a numeric key (an angle's _deg form gives degrees; booleans and names as their index).
 * Returns 0 or < 0 with err filled. */
SCN_API int scn_scene_get(const scn_scene *scene, const char *key, double *value, scn_error *err);

/* Set any key from its text as a scene file would give it: "scan", "true", "[1, 0, 0]",
 * "120", "0.5". Returns as scn_scene_set, or SCN_ERR_PARSE when text is not YAML. */
SCN_API int scn_scene_set_text(scn_scene *scene, const char *key, const char *text,
                               scn_error *err);

/* The value of any key as text (numbers in their shortest exact form) into buf of size len.
 * Returns 0, SCN_ERR_INPUT (unknown key), or SCN_ERR_ARGUMENT (a NULL argument, or len too
 * short for the whole value: nothing is cut to fit), with err filled. */
SCN_API int scn_scene_get_text(const scn_scene *scene, const char *key, char *buf, size_t len,
                               scn_error *err);

/* One key of the scene format, as `scansim scene keys` lists it. */
typedef struct scn_key_info {
    char key[160];       /* dotted path, e.g. "servo.azimuth.K_p" (angles without _deg) */
    const char *kind;    /* "number", "vector", "bool", "name", "text" or "steps" */
    const char *unit;    /* SI unit; "1" dimensionless; "" for names, text and booleans */
    const char *doc;     /* what it means, one line */
    int angle;           /* nonzero: an angle, which files may give as key_deg in degrees */
    char values[256];    /* for "name" keys the values it takes, "a, b, c"; else "" */
} scn_key_info;

/* Number of keys of the scene format. */
SCN_API int scn_scene_key_count(void);

/* Describe key i (0 <= i < scn_scene_key_count()). Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_scene_key_info(int i, scn_key_info *out);

/* ---- simulation ---------------------------------------------------------------------- */
/* The two servo axes. */
typedef enum scn_axis { SCN_AXIS_AZIMUTH = 0, SCN_AXIS_ELEVATION = 1 } scn_axis;

/* What the sensors of the scanner and the aircraft read at one instant (SI, radians). */
typedef struct scn_sensors {
    double t;                    /* simulated time (s) */
    double alpha, epsilon;       /* resolver angles = joint angles (rad) */
    double alpha_tach, epsilon_tach; /* tachometer rates omega_m / N_2 (rad/s) */
    double alpha_dot, epsilon_dot;   /* true joint rates (rad/s) */
    double alpha_d, epsilon_d;       /* position demands (rad) */
    double alpha_error, epsilon_error; /* tracking errors: demand minus resolver angle (rad) */
    double alpha_rate_d, epsilon_rate_d; /* rate demands, inertial about the axis (rad/s) */
    double i_az, i_el;           /* winding currents (A) */
    double u_az, u_el;           /* command voltages to the current amplifiers (V) */
    double v_m_az, v_m_el;       /* power stage outputs (V) */
    double tau_az, tau_el;       /* load torques on bonds 19 and 119 (N m) */
    int mode_az, mode_el;        /* 0 position, 1 velocity, 2 external (user controller) */
    double g_az, g_el;           /* disturbance estimates: aircraft rate about each axis (rad/s) */
    double pos[3];               /* aircraft CG position in N (m) */
    double vel[3];               /* aircraft CG velocity in N (m/s) */
    double psi, theta, phi;      /* aircraft Cardan angles (rad) */
    double pqr[3];               /* aircraft body rates (rad/s) */
    double boresight[3];         /* antenna boresight +X_A as a unit vector in N */
    double pointing_error;       /* angle between boresight and the held direction, or in a
                                    mission the line of sight while tracking (rad); NaN where
                                    undefined */
    /* the mission (demand.mode: mission); NaN (phase -1) in other scenes */
    int phase;                   /* 0 SEARCH, 1 TRACK, 2 PURSUIT, 3 SHOOT, 4 BREAK_AWAY, 5 ORBIT */
    double target[3];            /* target position in N (m) */
    double range;                /* scanner origin to target (m) */
    double los_azimuth, los_elevation; /* line-of-sight angles in the scanner frame S (rad) */
    double sideslip;             /* aircraft sideslip (rad), > 0 with the air from the right */
} scn_sensors;

/* ---- the sample table ----------------------------------------------------------------
 * Every value of scn_sensors has a name, a unit and a description in one table; the columns
 * of timeseries.csv, the plots and these functions are all made from it. Mode values are
 * given as numbers (0 position, 1 velocity, 2 external). */

/* One entry of the sample table. */
typedef struct scn_sensor_info {
    const char *name;        /* column name, e.g. "alpha" */
    const char *unit;        /* SI unit, e.g. "rad"; "1" for modes */
    const char *description; /* one line */
} scn_sensor_info;

/* Number of entries (columns) of the sample table. */
SCN_API int scn_sensor_count(void);

/* Describe entry i. Returns 0 or SCN_ERR_ARGUMENT for i out of range. */
SCN_API int scn_sensor_info_get(int i, scn_sensor_info *out);

/* Index of the entry called name ("alpha"), or -1 if there is none (or name is NULL). */
SCN_API int scn_sensor_index(const char *name);

/* Value of entry i in a sample; NaN for i out of range or s NULL. */
SCN_API double scn_sensor_value(const scn_sensors *s, int i);

/* Energy bookkeeping of the whole system since t = 0 (J); see docs/scene-format.md. An
 * integral the engine does not carry is NaN, not 0: the bond-graph engine gives the stored
 * energies and initial_total only (docs/c-api.md). */
typedef struct scn_energy {
    double kinetic, potential;   /* now, of the three bodies */
    double servo_stored;         /* now, in both axes (inductance, rotor, gearbox spring) */
    double electrical_in;        /* integral of v_m i, both axes */
    double control_work;         /* integral of F_c . v + tau_c . omega_B (aircraft controls) */
    double drag_work;            /* integral of the drag power (<= 0) */
    double disturbance_work;     /* integral of d . v */
    double dissipated;           /* integral of the servo dissipation, both axes (>= 0) */
    double servo_work;           /* integral of tau_L omega_L, both axes: the work the servos
                                    do on the bodies (servo side: electrical_in = change of
                                    servo_stored + dissipated + servo_work) */
    double initial_total;        /* kinetic + potential + servo_stored at t = 0 */
} scn_energy;

/* Solver statistics (CVODE). */
typedef struct scn_stats {
    long steps, rhs_evals, jac_evals, lin_setups;
    long err_test_fails, nonlin_conv_fails;
    long root_events;            /* mode switches found by root finding */
    long time_events;            /* scene events and controller samples (stop times) */
    double last_step;            /* s */
    long plant_evals;            /* evaluations of the plant (Simbody): right-hand sides and
                                    the structured Jacobian's mass-matrix solves */
    double time_plant;           /* wall time in those evaluations (s) */
    double time_controls;        /* wall time in the shared controls and the servo axes (s) */
    double time_linear;          /* wall time in the linear solver: LU and solves (s) */
    double time_jacobian;        /* wall time forming Jacobians, without their plant and
                                    controls evaluations (counted above) (s) */
} scn_stats;

/* A user servo controller: called every 1/rate seconds with the sensors; writes the command
 * voltage (V) to *u, which is held until the next sample. Returns 0 ok, < 0 stops the run
 * with SCN_ERR_CALLBACK. */
typedef int (*scn_controller_fn)(const scn_sensors *sensors, double *u, void *user_data);

/* An observer: called at every output sample (the scene's output rate). 0 ok, < 0 stops. */
typedef int (*scn_observer_fn)(const scn_sensors *sensors, void *user_data);

/* An event listener: servo mode switches ("mode"), demand steps ("step"), turn start and
 * roll-out ("turn"), bank ramps done ("bank"), controllers installed or removed
 * ("controller"), demands set through the API ("demand"). detail is a sentence.
 * Returns 0 ok, < 0 stops the run. */
typedef int (*scn_event_fn)(double t, const char *kind, const char *detail, void *user_data);

/* Create a simulation of scene (copied: the scene may be freed after). Returns NULL with err
 * filled on failure (bad parameters, Simbody or solver set-up failure). */
SCN_API scn_sim *scn_sim_create(const scn_scene *scene, scn_error *err);

/* Free a simulation; safe on NULL. Called from one of the simulation's own callbacks it does
 * nothing (the run is still using it). Results it feeds are detached, not closed. */
SCN_API void scn_sim_destroy(scn_sim *sim);

/* Integrate up to time t_end (s). Observers run at every output sample on the way.
 * Returns 0, SCN_ERR_SOLVER (the state stays at the last good time), SCN_ERR_PLANT,
 * SCN_ERR_CALLBACK (a callback said stop: an observer's stop leaves the simulation at that
 * sample's time, and a later call goes on from there as if never stopped; a controller that
 * returns a non-finite command stops the run the same way, naming the axis and the time),
 * SCN_ERR_INTERRUPTED (scn_sim_request_stop: stopped between two steps at the time reached,
 * or at the output sample just delivered when one step spans many samples, every output up to
 * it delivered; a later call goes on), SCN_ERR_IO (a results file could
 * not be written), SCN_ERR_STATE (called from its own callback, or after a failure),
 * SCN_ERR_ARGUMENT (sim NULL, t_end not finite or before the present time);
 * err (may be NULL) says what and when. */
SCN_API int scn_sim_run_until(scn_sim *sim, double t_end, scn_error *err);

/* Ask a running (or the next) scn_sim_run_until to stop before its next integrator step, or
 * at its next output sample if that comes first (a smooth run's one step may cover millions of
 * samples); it returns SCN_ERR_INTERRUPTED and the request is used up. Async-signal-safe: it only sets a
 * volatile sig_atomic_t flag, so a SIGINT/SIGTERM handler may call it (apps/cmd_run.c does).
 * Returns 0 or SCN_ERR_ARGUMENT for NULL. */
SCN_API int scn_sim_request_stop(scn_sim *sim);

/* Advance by dt (s): scn_sim_run_until(sim, time + dt, err). */
SCN_API int scn_sim_advance(scn_sim *sim, double dt, scn_error *err);

/* Current simulated time (s); 0 for NULL. */
SCN_API double scn_sim_time(const scn_sim *sim);

/* The sensors now. Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_sim_sensors(scn_sim *sim, scn_sensors *out);

/* Energy bookkeeping now. Returns 0 or < 0. */
SCN_API int scn_sim_energy(scn_sim *sim, scn_energy *out);

/* Solver statistics so far. Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_sim_stats(const scn_sim *sim, scn_stats *out);

/* Replace the demand of one axis by a fixed angle (rad) from now on (the scene's demand for
 * that axis is dropped; inertial hold ends for both axes). The servo modes follow at the next
 * step. Returns 0, SCN_ERR_ARGUMENT, or SCN_ERR_CALLBACK if the event listener said stop. */
SCN_API int scn_sim_set_demand(scn_sim *sim, scn_axis axis, double angle);

/* The fastest user controller (Hz): 25 times the current loop's crossover (4 kHz, the model's
 * fastest dynamics); every sample is an integrator stop, so faster would only be restarts. */
#define SCN_CONTROLLER_RATE_MAX_HZ 1.0e5

/* Replace the built-in velocity/position control of one axis by fn, sampled at rate_hz
 * (0 < rate_hz <= SCN_CONTROLLER_RATE_MAX_HZ) from now on, first sample now; its output is held
 * between samples (zero-order hold) and reaches the current amplifier unchanged. fn NULL
 * restores the built-in control without a jump in the command (rate_hz is then ignored).
 * Returns 0, SCN_ERR_ARGUMENT (sim NULL, an unknown axis, rate_hz out of range:
 * scn_sim_last_refusal says which and the range), SCN_ERR_STATE (from a callback), or
 * SCN_ERR_CALLBACK if the event listener said stop. */
SCN_API int scn_sim_set_controller(scn_sim *sim, scn_axis axis, scn_controller_fn fn,
                                   double rate_hz, void *user_data);

/* Call fn at every output sample (fn NULL removes it). Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_sim_set_observer(scn_sim *sim, scn_observer_fn fn, void *user_data);

/* Call fn at every event (fn NULL removes it). Returns 0 or SCN_ERR_ARGUMENT. */
SCN_API int scn_sim_set_event_listener(scn_sim *sim, scn_event_fn fn, void *user_data);

/* Output sample interval (s) the scene asks for: 1 / output.rate. */
SCN_API double scn_sim_output_interval(const scn_sim *sim);

/* The name of the engine that runs the simulation ("simbody"); "" for NULL. */
SCN_API const char *scn_sim_engine(const scn_sim *sim);

/* Why the last of scn_sim_set_controller, scn_sim_set_demand and scn_sim_set_state (the
 * setters that take no error record) returned
 * SCN_ERR_ARGUMENT, in one sentence naming the argument and its range
 * ("scn_sim_set_controller: rate_hz 1e+09 is out of range: it must be in (0, 100000] Hz");
 * "" if that call was not refused, and for NULL. Each of those calls clears it first. */
SCN_API const char *scn_sim_last_refusal(const scn_sim *sim);

/* Back to the initial state of the scene at t = 0, as just after scn_sim_create: demands,
 * modes, events and statistics restart; user controllers are removed; observer, event
 * listener and results stay attached. Returns 0 or < 0 with err filled. */
SCN_API int scn_sim_reset(scn_sim *sim, scn_error *err);

/* Size of the engine's state vector (its layout: docs/c-api.md); 0 for NULL. */
SCN_API int scn_sim_state_size(const scn_sim *sim);

/* Copy the state vector into y (n entries, n >= scn_sim_state_size). Returns 0 or
 * SCN_ERR_ARGUMENT. */
SCN_API int scn_sim_get_state(const scn_sim *sim, double *y, int n);

/* Replace the state vector by y (n == scn_sim_state_size entries, all finite); the
 * integrator restarts from it at the current time and the servo modes follow. Returns 0,
 * SCN_ERR_ARGUMENT, or SCN_ERR_PLANT when the state is impossible (|theta| > 89 deg). */
SCN_API int scn_sim_set_state(scn_sim *sim, const double *y, int n);

/* ---- results files ---------------------------------------------------------------------
 * What `scansim run` writes, for any C program: DIR/scene.resolved.yaml at open;
 * timeseries.csv (one row per output sample, columns from the sample table, written whole and
 * flushed so a run that stops early leaves complete rows) and events.csv while the
 * simulation runs, each with its units in NAME.units.csv (column, unit, description), written
 * at open; summary.json and the plots at close. The scene's output section says which
 * files are written. */
typedef struct scn_results scn_results;

/* Create dir (and its parents) and open the results of scene there (dir NULL: the scene's
 * output.dir). Returns NULL with err filled (naming the file) on failure. */
SCN_API scn_results *scn_results_open(const scn_scene *scene, const char *dir, scn_error *err);

/* Let sim feed res at every output sample and event (res NULL detaches). The user's observer
 * and event listener are still called, after res. Returns 0, SCN_ERR_ARGUMENT (sim NULL), or
 * SCN_ERR_STATE (res is fed by another simulation, or called from a callback of sim). */
SCN_API int scn_sim_set_results(scn_sim *sim, scn_results *res);

/* The directory res writes into ("" for NULL). */
SCN_API const char *scn_results_dir(const scn_results *res);

/* Output rows taken so far; 0 for NULL. timeseries.csv is formatted and written on a thread of
 * the results' own, so up to ~2000 of these rows may still be on their way to the file until
 * scn_results_close, which writes them all; a process killed before it loses those (the file
 * then ends at a complete row). */
SCN_API long scn_results_rows(const scn_results *res);

/* Write summary.json (status "ok" when run_status is 0, "interrupted" for SCN_ERR_INTERRUPTED,
 * else "failed" with message) and the plots of what was computed, close every file and free
 * res (safe on NULL); the simulation that feeds res is detached (sim may be NULL: no
 * summary). A results file that fails to close makes the summary say "failed" with its name.
 * wall_s is the wall time of the run. Returns 0, or SCN_ERR_IO with err naming the file that
 * failed. */
SCN_API int scn_results_close(scn_results *res, scn_sim *sim, int run_status, const char *message,
                              double wall_s, scn_error *err);

#ifdef __cplusplus
}
#endif
#endif /* SCANSIM_SCANSIM_H */
