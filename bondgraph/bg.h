/* scansim's general bond-graph engine (bg_ prefix).
 *
 * A bond graph is built from a YAML file (bg_model_load, format in docs/bondgraph-format.md)
 * or through bg_model_create / bg_model_add_*. bg_model_analyze() assigns causality (SCAP),
 * finds the zero-order causal paths (ZCPs), sorts the causal equations and chooses break
 * variables; bg_simulate() solves the resulting DAE F(t, y, y') = 0 with SUNDIALS IDA.
 * Method: docs/bondgraph-method.md.
 *
 * Conventions: functions that can fail return 0 on success and a negative BG_ERR_* code on
 * failure, with a message "file:line: element: message" written into the caller's buffer
 * (err, errlen; err may be NULL). Destroy functions are safe on NULL. No global state.
 */
#ifndef SCANSIM_BONDGRAPH_BG_H
#define SCANSIM_BONDGRAPH_BG_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes (same values as scn_status in the public API). */
enum {
    BG_OK = 0,
    BG_ERR_ARGUMENT = -1,  /* NULL handle, bad index, bad option */
    BG_ERR_NOMEM = -2,     /* allocation failed */
    BG_ERR_IO = -3,        /* file could not be read or written */
    BG_ERR_PARSE = -4,     /* YAML syntax error */
    BG_ERR_INPUT = -5,     /* a field is wrong (unknown element, bad expression, ...) */
    BG_ERR_PARAMETER = -6, /* a physically impossible parameter */
    BG_ERR_SOLVER = -7,    /* IDA failed */
    BG_ERR_CALLBACK = -8,  /* an observer or a C callback asked to stop */
    BG_ERR_STATE = -10,    /* call not valid now (e.g. simulate before a successful analyze) */
    BG_ERR_CAUSALITY = -11 /* no valid causality exists (causal conflict) */
};

/* A dual number: a value and its time derivative. */
typedef struct bg_dual {
    double v; /* value */
    double d; /* d value / dt; NaN where the engine cannot know it */
} bg_dual;

/* Element types. Signal blocks (BG_INT, BG_FUN) carry signals, not power. */
typedef enum bg_type {
    BG_SE,
    BG_SF,
    BG_MSE,
    BG_MSF,
    BG_R,
    BG_C,
    BG_I,
    BG_TF,
    BG_GY,
    BG_MTF,
    BG_MGY,
    BG_ZERO,
    BG_ONE,
    BG_SPLIT, /* one multibond and the bonds of its components (their causalities may differ) */
    BG_INT,   /* signal integrator: y' = u, state y */
    BG_FUN, /* signal function: y = expression (gain, sum, product are written as one) */
    BG_NTYPES
} bg_type;

/* Causality a user may fix on an element (BG_CAUS_FREE: let SCAP choose). */
typedef enum bg_fixed {
    BG_CAUS_FREE = 0,
    BG_CAUS_INTEGRAL,   /* C or I */
    BG_CAUS_DERIVATIVE, /* C or I */
    BG_CAUS_RESISTANCE, /* R: flow in, effort out (e = r f) */
    BG_CAUS_CONDUCTANCE /* R: effort in, flow out (f = e / r) */
} bg_fixed;

/* ZCP classes, named by the two ends (numbering of Van Dijk and Breedveld 1991 where it
 * exists, see docs/bondgraph-method.md). */
typedef enum bg_zcp_class {
    BG_ZCP_INT_DER = 1, /* storage in integral to storage in derivative causality (class 1) */
    BG_ZCP_R_R = 2,     /* resistor to resistor: algebraic loop (class 2) */
    BG_ZCP_DER_R = 3,   /* storage in derivative causality to resistor (class 3) */
    BG_ZCP_DER_DER = 4  /* storage in derivative to storage in derivative causality (class 4) */
} bg_zcp_class;

typedef struct bg_model bg_model;

/* Returns a short name of a status code (static storage, never NULL). */
const char *bg_status_name(int status);

/* Returns the name of a type as written in files ("Se", "1", "integrator"; never NULL). */
const char *bg_type_name(bg_type t);

/* ---- building ---------------------------------------------------------------------- */

/* A new empty model named name (may be NULL). Returns NULL only when out of memory. */
bg_model *bg_model_create(const char *name);

/* Free the model; safe on NULL. */
void bg_model_destroy(bg_model *m);

/* Load a YAML bond graph. Returns NULL on failure with "file:line: element: message" in err
 * (may be NULL). */
bg_model *bg_model_load(const char *path, char *err, size_t errlen);

/* Load a YAML bond graph with n parameters overridden: names[k] takes values[k]
 * instead of the file's value (later parameters and expressions use the new value). A name
 * the file does not define is an error. Returns NULL on failure with a message in err. */
bg_model *bg_model_load_with(const char *path, const char *const *names, const double *values,
                             int n, char *err, size_t errlen);

/* Define (or redefine) a parameter. Returns 0 or < 0 (BG_ERR_INPUT for the reserved names t
 * and pi). Parameters must be set before the expressions that use them are added. */
int bg_model_set_parameter(bg_model *m, const char *name, double value);

/* Add an element. Returns its index (>= 0) or < 0 (duplicate name, bad type). */
int bg_model_add_element(bg_model *m, const char *name, bg_type type, char *err, size_t errlen);

/* Set an element's field from expression text: "e", "f", "r", "c", "i", "m" (the element's
 * parameter), "q0", "p0", "y0" (initial state), "u" (integrator input), "y" (function).
 * Returns 0 or < 0 with a message. */
int bg_model_set_field(bg_model *m, const char *element, const char *field, const char *text,
                       char *err, size_t errlen);

/* Largest multibond dimension. */
#define BG_MAXDIM 16

/* Set a matrix (rows x cols, row-major texts) or vector (cols = 1) field: a C, I or R field's
 * matrix, a TF/MTF ratio M (n2 x n1: f2 = M f1, e1 = M^T e2), a GY/MGY ratio R (n2 x n1:
 * e2 = R f1, e1 = R^T f2), a vector source (n x 1), or an initial vector q0/p0 (n x 1).
 * Returns 0 or < 0 with a message. */
int bg_model_set_matrix(bg_model *m, const char *element, const char *field, int rows, int cols,
                        const char *const *texts, char *err, size_t errlen);

/* Declare an MTF/MGY matrix orthogonal (its inverse is its transpose), which allows either
 * causality. Returns 0 or < 0. */
int bg_model_set_orthogonal(bg_model *m, const char *element, int yes);

/* Make bond a multibond of dimension dim (1..BG_MAXDIM). Returns 0 or < 0. */
int bg_model_set_bond_dim(bg_model *m, int bond, int dim);

/* Fix an element's causality. Returns 0 or < 0 (unknown element, causality not valid for it). */
int bg_model_fix_causality(bg_model *m, const char *element, bg_fixed c, char *err, size_t errlen);

/* Add a bond from -> to (the half-arrow points to "to"); name may be NULL (it is then
 * "b<k>", k counting bonds from 1). Returns the bond index or < 0. */
int bg_model_add_bond(bg_model *m, const char *from, const char *to, const char *name, char *err,
                      size_t errlen);

/* Add an output expression (its text names its CSV column); an earlier analysis is discarded
 * (analyse again). Returns its index or < 0. */
int bg_model_add_output(bg_model *m, const char *text, char *err, size_t errlen);

/* Add an output column called name (letters, digits, _) with the value of expression text.
 * Returns its index or < 0 with a message. */
int bg_model_add_named_output(bg_model *m, const char *name, const char *text, char *err,
                              size_t errlen);

/* A C callback usable in expressions as cb(name): returns the value and its time derivative
 * at time t through *out. Returns 0 ok, > 0 recoverable, < 0 stop. It is called at IDA's
 * trial times (several per step, not in increasing order): it must be a function of t and of
 * what the caller set between steps, with no state of its own that assumes time moves on. */
typedef int (*bg_callback)(void *user, double t, bg_dual *out);

/* Register callback fn under name, for cb(name) in expressions: before bg_model_analyze (a
 * file may be loaded first; analysis works without callbacks, a simulation needs every one
 * and names the missing one). Returns 0 or < 0. */
int bg_model_set_callback(bg_model *m, const char *name, bg_callback fn, void *user);

/* Declare a discrete variable name with its initial value: expressions read it as d(name)
 * (value, derivative 0); it is constant during integration and changed between steps with
 * bg_sim_set_discrete() (a mode, a sampled controller output, a switch). Declare it before
 * the expressions that use it are analysed. Returns its index (>= 0) or < 0 (bad or duplicate
 * name) with a message. */
int bg_model_add_discrete(bg_model *m, const char *name, double value, char *err, size_t errlen);

/* Add an event: when expression `when` (of t and the model's variables) crosses zero rising
 * (direction +1), falling (-1) or either way (0), the simulation stops there, applies the
 * event's assignments (bg_model_event_action) and restarts; initially != 0 also fires it at
 * t = 0 when `when` is already past the crossing (> 0 for +1, < 0 for -1). Returns its index
 * or < 0 with a message. */
int bg_model_add_event(bg_model *m, const char *when, int direction, int initially, char *err,
                       size_t errlen);

/* Assignment of event k: target, a discrete variable or an element with a state (component
 * comp: an integrator's output, a storage element's q or p in integral causality), takes the
 * value of expression text, evaluated with all of the event's values before any is assigned.
 * Returns 0 or < 0 with a message. */
int bg_model_event_action(bg_model *m, int event, const char *target, int comp, const char *text,
                          char *err, size_t errlen);

/* External differential states: n unknowns that the caller integrates with the model (the
 * states of controllers written in C that the callbacks read). fn fills ydot[0..n-1], their
 * derivatives, at time t from all unknowns y (the model's first, then the external ones, as
 * bg_sim_state orders them); the DAE gets the rows y'_ext - ydot = 0. y0 (n values, copied) are
 * their initial values. With external states IDA's dense difference-quotient Jacobian is used
 * (the grouped one knows only the graph's structure). n = 0 removes them. fn is called at
 * IDA's trial points, like a callback. Returns 0 or < 0 (BG_ERR_ARGUMENT, BG_ERR_NOMEM). */
typedef int (*bg_external_fn)(void *user, double t, const double *y, double *ydot);
int bg_model_set_external_states(bg_model *m, int n, const double *y0, bg_external_fn fn,
                                 void *user);

/* Inside a callback (or an external-state function): the unknowns y and y' of the evaluation
 * under way (the model's, then the external states), so that a callback may depend on the
 * state (a demand computed from the attitude). *y, *yp are NULL outside an evaluation. Either
 * pointer argument may be NULL. Returns the number of unknowns (0 before analysis). */
int bg_model_current_unknowns(const bg_model *m, const double **y, const double **yp);

/* Index in the unknowns of component comp (0-based, counting the element's components in
 * integral causality) of element's state: an integrator's output or a storage element's q or
 * p. Returns it, or -1 (no such element or state; before analysis). */
int bg_model_state_index(const bg_model *m, const char *element, int comp);

/* ---- analysis ---------------------------------------------------------------------- */

/* Assign causality, find ZCPs, sort equations, choose break variables. Returns 0, or < 0
 * with a message (causal conflict, unsupported structure). Call again after any change. */
int bg_model_analyze(bg_model *m, char *err, size_t errlen);

/* Summary numbers of a successful analysis (0 before). */
typedef struct bg_summary {
    int elements, bonds;
    int states;               /* differential unknowns from storage and integrators */
    int derivative_causality; /* storage elements in derivative causality */
    int zcps;                 /* zero-order causal paths found */
    int zcps_truncated;       /* nonzero: the enumeration stopped at a bound, more exist */
    int break_variables;      /* algebraic loops opened */
    int differential;         /* IDA unknowns flagged differential */
    int algebraic;            /* IDA unknowns flagged algebraic */
    int arbitrary;            /* resistors (or bonds) given an arbitrary causality */
    int unconnected;          /* elements declared without a bond: ignored */
    int outward;              /* R, C, I bonds pointing out of the element (warned) */
} bg_summary;

/* Fill *s. Returns 0, or BG_ERR_STATE before a successful analysis. */
int bg_model_summary(const bg_model *m, bg_summary *s);

/* ZCP k (0 <= k < zcps): class, end element names, number of bonds. Returns 0 or < 0.
 * Any of cls, end1, end2, nbonds may be NULL. */
int bg_model_zcp(const bg_model *m, int k, bg_zcp_class *cls, const char **end1, const char **end2,
                 int *nbonds);

/* Index of element name, or -1. */
int bg_model_find_element(const bg_model *m, const char *name);

/* Number of elements (0 for NULL). */
int bg_model_element_count(const bg_model *m);

/* Element k (0 <= k < count): its name and type (either may be NULL). Returns 0 or
 * BG_ERR_ARGUMENT. */
int bg_model_element(const bg_model *m, int k, const char **name, bg_type *type);

/* Number of bonds (0 for NULL). */
int bg_model_bond_count(const bg_model *m);

/* Bond k (0 <= k < count) as written in the model: its name, the element names it runs from
 * and to (the half-arrow points to "to") and its dimension; any pointer may be NULL. Returns 0
 * or BG_ERR_ARGUMENT. */
int bg_model_bond(const bg_model *m, int k, const char **name, const char **from, const char **to,
                  int *dim);

/* Nonzero when the element is a storage element put in derivative causality by analysis. */
int bg_model_is_derivative(const bg_model *m, const char *element);

/* Human-readable analysis (json = 0) or one JSON object (json != 0). Returns 0 or < 0. */
int bg_model_write_analysis(const bg_model *m, FILE *out, int json);

/* Writes one "file:line: element: warning: ..." line per suspicious construct (today: a bond of
 * an R, C or I pointing out of it, whose law is then applied as written). Returns the number of
 * warnings written, or < 0 (NULL argument, BG_ERR_STATE before a successful analysis). */
int bg_model_write_warnings(const bg_model *m, FILE *out);

/* The sorted causal equations, one per line. Returns 0 or < 0. */
int bg_model_write_equations(const bg_model *m, FILE *out);

/* Graphviz DOT of the graph: half-arrows, causal strokes, ZCP bonds highlighted. */
int bg_model_write_dot(const bg_model *m, FILE *out);

/* Options of bg_model_write_dot_options. */
enum {
    BG_DOT_POWER_ONLY = 1 /* leave out the signal blocks and the modulation edges */
};

/* bg_model_write_dot with flags (BG_DOT_*). Returns 0 or < 0. */
int bg_model_write_dot_options(const bg_model *m, FILE *out, int flags);

/* ---- simulation -------------------------------------------------------------------- */

/* Jacobian of the DAE for IDA's Newton iteration. */
enum {
    BG_JAC_COLORED = 0, /* difference quotients over groups of structurally independent
                         * unknowns (the pattern from the sorted equations): one residual per
                         * group instead of one per unknown */
    BG_JAC_DENSE_DQ = 1, /* IDA's own dense difference quotient (one residual per unknown) */
    BG_JAC_KEPT = 2      /* dense difference quotients of dF/dy and dF/dy' apart, kept and
                          * recombined for each new cj; formed again after BG_KEPT_MAX_AGE
                          * steps, a Newton failure or a restart (bondgraph/src/jac_kept.c) */
};

/* The age in IDA steps at which BG_JAC_KEPT forms its parts again. */
#define BG_KEPT_MAX_AGE 51

/* Options of bg_simulate(); zero fields take the defaults shown. */
typedef struct bg_sim_options {
    double t_end;    /* s, required > 0 */
    double dt_out;   /* s between output samples; 0: t_end / 1000 */
    double rtol;     /* 0: 1e-8 */
    double atol;     /* 0: 1e-10 */
    double max_step; /* 0: no limit */
    int jacobian;    /* BG_JAC_*: 0 (BG_JAC_COLORED) the default */
    int kept_max_age; /* BG_JAC_KEPT: steps before the parts are formed again; 0:
                       * BG_KEPT_MAX_AGE */
} bg_sim_options;

/* Number of output columns written per sample: outputs, then total stored energy (J) and
 * dissipated power (W). */
int bg_model_output_count(const bg_model *m);

/* Name of output column k ("e(R1)", ..., "E_stored", "P_dissipated"); NULL if out of range. */
const char *bg_model_output_name(const bg_model *m, int k);

/* The expression of output column k as written in the file ("f(J_e)" for {i: "f(J_e)"}, what
 * tells an output's kind when a name hides it); NULL for E_stored, P_dissipated and out of
 * range. */
const char *bg_model_output_text(const bg_model *m, int k);

/* Observer: called at t = 0 and every dt_out with all output columns. Returns 0 to go on,
 * < 0 to stop (bg_simulate then returns BG_ERR_CALLBACK). */
typedef int (*bg_observer)(void *user, double t, const double *outputs, int n);

/* Junction power balance at the last evaluation: the largest |sum of signed e*f| over
 * junctions, TF and GY, divided by the largest |e*f| at that element (0 if all zero). */
double bg_model_last_power_imbalance(const bg_model *m);

/* Run from t = 0 to opt->t_end. Returns 0 or < 0 with a message. Needs a successful
 * bg_model_analyze(). Statistics through nsteps (IDA steps; may be NULL). */
int bg_simulate(bg_model *m, const bg_sim_options *opt, bg_observer obs, void *user, long *nsteps,
                char *err, size_t errlen);

/* ---- stepping (for coupling a bond graph to controllers and mission logic) ------------ */

typedef struct bg_sim bg_sim;

/* A solver for analysed model m from t = 0 with consistent initial values (IDACalcIC).
 * opt->t_end, if > 0, is a stop time IDA will not step beyond; dt_out is only a hint for the
 * initial step. m must outlive the solver and stay unchanged. Returns NULL on failure with a
 * message in err (may be NULL). */
bg_sim *bg_sim_create(bg_model *m, const bg_sim_options *opt, char *err, size_t errlen);

/* Integrate to t_out (>= the current time, s). Returns 0 or < 0 (BG_ERR_SOLVER,
 * BG_ERR_CALLBACK when a C callback returned < 0). */
int bg_sim_advance(bg_sim *s, double t_out, char *err, size_t errlen);

/* All output columns (bg_model_output_count of them) at the current time. Returns 0 or < 0. */
int bg_sim_outputs(bg_sim *s, double *out);

/* Select the output columns bg_sim_outputs_selected gives: cols[0..n-1] in
 * bg_model_output_count's numbering. It then evaluates only the equations those columns read
 * (every one if E_stored or P_dissipated is among them). Returns 0 or < 0 (BG_ERR_ARGUMENT: a
 * column out of range; BG_ERR_NOMEM). */
int bg_sim_select_outputs(bg_sim *s, const int *cols, int n);

/* The selected output columns at the current time into out (bg_model_output_count entries;
 * the others are left as they are, unless E_stored or P_dissipated is selected: then every
 * column, as without a selection, as bg_sim_outputs). Returns 0 or < 0. */
int bg_sim_outputs_selected(bg_sim *s, double *out);

/* Restart the integrator at the current time with new consistent initial values, after a
 * C callback changed discontinuously (a mode switch). Returns 0 or < 0. */
int bg_sim_reset(bg_sim *s, char *err, size_t errlen);

/* Current time (s); NaN for NULL. */
double bg_sim_time(const bg_sim *s);

/* Residual evaluations so far, over all resets: IDA's own, those of its difference-quotient
 * Jacobian, and those of the grouped Jacobian (0 for NULL). */
long bg_sim_residual_evals(const bg_sim *s);

/* Residual evaluations per Jacobian: the number of column groups with BG_JAC_COLORED, the
 * number of unknowns with IDA's dense difference quotient, that plus the columns whose dF/dy'
 * is not trivial with BG_JAC_KEPT (0 for NULL or no unknowns). */
int bg_sim_jacobian_groups(const bg_sim *s);

/* IDA's counters over all resets (bg_sim_counters). */
typedef struct bg_sim_counts {
    long steps;          /* integration steps */
    long residuals;      /* residual evaluations, as bg_sim_residual_evals */
    long jacobians;      /* Jacobians formed (each one residual per unknown or group) */
    long jac_reused;     /* Jacobian requests answered with the kept parts (BG_JAC_KEPT) */
    long lin_setups;     /* LU factorisations */
    long err_test_fails; /* local error test failures */
    long conv_fails;     /* Newton convergence failures */
    long restarts;       /* bg_sim_reset and restarts after the model's events */
} bg_sim_counts;

/* Fill *c with the counters so far. Returns 0 or BG_ERR_ARGUMENT. */
int bg_sim_counters(const bg_sim *s, bg_sim_counts *c);

/* IDA steps taken so far, over all resets (0 for a model without unknowns or NULL). */
long bg_sim_steps(const bg_sim *s);

/* Copy the unknowns y and y' (either may be NULL). Returns their number, or < 0. */
int bg_sim_state(const bg_sim *s, double *y, double *yp);

/* Free; safe on NULL. */
void bg_sim_destroy(bg_sim *s);

/* Number of the model's events applied so far (its section events; 0 for NULL). */
long bg_sim_event_count(const bg_sim *s);

/* Status of bg_sim_advance when it stopped at a root of a root function (information, > 0). */
#define BG_ROOT 1

/* Root functions: fill g[0..nroots-1] at time t from the output columns (outputs[0..n-1], as
 * bg_sim_outputs gives them, at IDA's trial point). Return 0, or < 0 to stop the run. Called
 * at IDA's trial times, not in increasing order: a function of its arguments only. */
typedef int (*bg_root_fn)(void *user, double t, const double *outputs, int n, double *g);

/* Find roots of fn's nroots functions during bg_sim_advance: it then stops at the first root
 * and returns BG_ROOT. direction (may be NULL: both) gives per function +1 (only rising
 * zero-crossings), -1 (only falling) or 0 (both). nroots 0 removes the root functions.
 * Returns 0 or < 0 (BG_ERR_ARGUMENT; a model without unknowns cannot find roots). */
int bg_sim_set_roots(bg_sim *s, int nroots, const int *direction, bg_root_fn fn, void *user,
                     char *err, size_t errlen);

/* on != 0: the root functions of bg_sim_set_roots read the unknowns only
 * (bg_model_current_unknowns, set to IDA's trial point when they are called), not the output
 * columns: they get outputs NULL and n 0, and the solver evaluates at each step only the
 * equations the model's events need instead of every output column. off (the default) as
 * bg_root_fn says. Returns 0 or BG_ERR_ARGUMENT (BG_ERR_NOMEM). */
int bg_sim_roots_read_unknowns(bg_sim *s, int on);

/* After bg_sim_advance returned BG_ROOT: found[k] = +1 where function k crossed rising, -1
 * falling, 0 not (nroots entries). Returns 0 or < 0. */
int bg_sim_roots_found(const bg_sim *s, int *found);

/* A time IDA must not step beyond (s): the next scheduled discontinuity (an event, a
 * controller sample), so that bg_sim_advance(s, t_stop) ends exactly there without having
 * integrated through the change. 0 clears it (back to the options' t_end). Returns 0 or < 0. */
int bg_sim_set_stop_time(bg_sim *s, double t_stop);

/* Set discrete variable name to value from the current time on. The change is a
 * discontinuity: call bg_sim_reset() before advancing again. Returns 0 or < 0
 * (BG_ERR_ARGUMENT: no such discrete variable). */
int bg_sim_set_discrete(bg_sim *s, const char *name, double value);

/* Set component comp (0-based) of the state of element (an integrator's output, or the q/p of a
 * storage element in integral causality) to value, e.g. an integral reset at a mode switch; a
 * discontinuity: call bg_sim_reset() before advancing. Returns 0 or BG_ERR_ARGUMENT (no such
 * state). */
int bg_sim_set_state(bg_sim *s, const char *element, int comp, double value);

/* Status of bg_sim_advance when it stopped right after applying a model event (information,
 * > 0), with bg_sim_stop_at_events on. */
#define BG_EVENT 2

/* on != 0: bg_sim_advance returns BG_EVENT right after it applied a model event (and restarted),
 * so that the caller sees the time of each of them; off (the default) it goes on to t_out.
 * Returns 0 or BG_ERR_ARGUMENT. */
int bg_sim_stop_at_events(bg_sim *s, int on);

/* Replace all unknowns (bg_sim_state's order and count, n of them) by y: a discontinuity, call
 * bg_sim_reset before advancing. Returns 0 or BG_ERR_ARGUMENT (n is not the number of
 * unknowns). */
int bg_sim_set_unknowns(bg_sim *s, const double *y, int n);

/* Current value of discrete variable name (NaN if there is none). */
double bg_sim_discrete(const bg_sim *s, const char *name);

/* Evaluate the residual F(t, y, y') once (for benchmarks and tests): n unknowns in y, yp,
 * res (n from bg_model_summary: differential + algebraic). Returns 0 or < 0. */
int bg_model_residual(bg_model *m, double t, const double *y, const double *yp, double *res);

#ifdef __cplusplus
}
#endif
#endif
