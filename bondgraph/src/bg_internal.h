/* Private data structures of the bond-graph engine (bondgraph/ only). */
#ifndef SCANSIM_BONDGRAPH_INTERNAL_H
#define SCANSIM_BONDGRAPH_INTERNAL_H

#include "bondgraph/bg.h"
#include "bondgraph/src/expr.h"

#define BG_NAME 64

/* Bond end: which end of a bond computes its effort. */
enum { BG_END_NONE = -1, BG_END_FROM = 0, BG_END_TO = 1 };

typedef struct bg_elem {
    char name[BG_NAME];
    bg_type type;
    int line;      /* source line (1-based), 0 if built through the API */
    bg_expr *par;  /* e, f, r, c, i, m or y (function), u (integrator input) */
    bg_expr *init; /* q0, p0, y0; NULL means 0 */
    bg_expr **mat; /* matrix (rows x cols, row-major) or vector (cols 1) parameter; NULL:
                    * the scalar par times the identity */
    int rows, cols;
    bg_expr **initv; /* vector initial value (ninit entries); NULL: init for every entry */
    int ninit;
    int orthogonal; /* MTF/MGY matrix declared orthogonal: inverse = transpose */
    bg_fixed fixed;
    int dim;    /* port size: the dimension of its bonds (analysis) */
    int *bonds; /* incident bonds */
    int nbonds, capbonds;
    /* analysis */
    int unused;     /* declared without any bond: ignored by the analysis (reported) */
    int derivative; /* storage with a port (or all its ports) in derivative causality */
    int mixed;      /* a field with ports in both causalities */
    int arbitrary;  /* R (or junction) given an arbitrary causality */
    int energy_var; /* q or p (storage), y (signals): variable slot, -1 none */
    int state;      /* index in y for integral storage and integrators, -1 none */
} bg_elem;

typedef struct bg_bond {
    char name[BG_NAME];
    int from, to; /* element indices */
    int line;
    int dim;
    int eset;         /* BG_END_*: the end that computes the effort */
    int e_var, f_var; /* variable slots */
    int in_zcp;       /* lies on a ZCP (for DOT highlighting) */
} bg_bond;

/* Equation kinds: each computes one variable slot (target). */
enum {
    EQ_EXPR,  /* target = par(t, vars) */
    EQ_MUL,   /* target = par * src0 */
    EQ_DIV,   /* target = src0 / par */
    EQ_COPY,  /* target = src0 */
    EQ_SUM,   /* target = sum_k sign_k src_k */
    EQ_DERIV, /* target = (d src0 / dt, unknown) : storage in derivative causality */
    EQ_LIN    /* target = sum_k coef_k src_k (matrix rows of fields, TF, GY) */
};

typedef struct bg_eq {
    int kind;
    int elem;   /* element that owns the relation */
    int target; /* slot written */
    int var;    /* the model variable it defines (== target unless it is a break) */
    int src0;   /* index into model->srcs */
    int nsrc;
    bg_expr *par; /* borrowed from the element (may be NULL) */
} bg_eq;

typedef struct bg_zcp {
    bg_zcp_class cls;
    int end1, end2; /* element indices */
    int *bonds;
    int nbonds;
} bg_zcp;

typedef struct bg_output {
    bg_expr *x;
    char name[BG_NAME]; /* column name; empty: the expression's text */
    int line; /* source line, 0 through the C API */
} bg_output;

typedef struct bg_cbent {
    char name[BG_NAME];
    bg_callback fn;
    void *user;
} bg_cbent;

typedef struct bg_param {
    char name[BG_NAME];
    double value;
} bg_param;

/* An event of the model (section events of the format): when `when` crosses zero in its
 * direction, the discrete variables and states listed take the values of their expressions
 * (all evaluated before any is assigned) and the integration restarts. */
#define BG_EVENT_MAXACT 8
typedef struct bg_event {
    bg_expr *when;
    int direction; /* +1 rising, -1 falling, 0 both */
    int initially; /* also fire at t = 0 when already past the crossing */
    int line;
    int nact;
    int is_state[BG_EVENT_MAXACT];        /* 0: a discrete variable, 1: a state component */
    char target[BG_EVENT_MAXACT][BG_NAME]; /* its name */
    int comp[BG_EVENT_MAXACT];            /* component of a state */
    bg_expr *value[BG_EVENT_MAXACT];
} bg_event;

/* A discrete variable: read as d(name), constant between events, changed by bg_sim. */
typedef struct bg_discrete {
    char name[BG_NAME];
    double initial; /* value at bg_sim_create */
    double value;   /* current value */
    int slot;       /* its variable slot (analysis) */
} bg_discrete;

/* While an included file is read: its names get a prefix, or are replaced by names of the
 * including file (to[k] NULL: the element is left out, with its bonds). */
typedef struct bg_scope {
    int active;
    char prefix[BG_NAME];      /* of this file */
    char full_prefix[BG_NAME]; /* of this file and those including it, outermost first */
    const char *const *from, *const *to;
    int n;
    int depth;                     /* 1 for a file included by the one loaded */
    const struct bg_scope *parent; /* the including file's scope, when it is included too */
} bg_scope;

struct bg_model {
    char name[BG_NAME];
    bg_scope scope;
    char file[256];
    int cur_line; /* line of the item being loaded (0 through the C API) */
    bg_param *params;
    int nparams, capparams;
    bg_elem *elems;
    int nelems, capelems;
    bg_bond *bonds;
    int nbonds, capbonds;
    bg_output *outputs;
    int noutputs, capoutputs;
    bg_cbent *cbs;
    int ncbs, capcbs;
    bg_discrete *discs;
    int ndiscs, capdiscs;
    struct bg_event *events;
    int nevents;
    char **colnames; /* outputs + energy + dissipation */
    int ncolnames;   /* entries of colnames (outputs may be added after an analysis) */

    /* analysis results */
    int analyzed;
    int nvars; /* variable slots (bond e,f; energy vars; signals; break temporaries) */
    char (*varname)[BG_NAME + 24];
    int *var_eq; /* defining equation of each variable (-1 for seeds) */
    bg_eq *eqs;  /* in evaluation order */
    int neqs;
    int *srcs; /* sources of equations */
    double *signs;
    bg_expr **coefs; /* EQ_LIN coefficient of each source (borrowed or owned) */
    bg_expr **owned; /* constants made by the analysis (inverse matrices) */
    int nowned;
    int *var_bond; /* bond of each variable slot, -1 for others */
    int nsrcs, capsrcs;
    int nstates;
    int *state_var; /* variable slot seeded by y[i] */
    int *rate_var;  /* slot whose value is y'[i] */
    int *state_elem;
    int nbreaks;
    int *break_var;  /* variable seeded by y[nstates + k] */
    int *break_tmp;  /* slot computed by its equation */
    int *break_diff; /* its derivative is used (differential unknown) */
    bg_zcp *zcps;
    int nzcps;
    int zcp_truncated; /* the enumeration hit a bound: the list is incomplete */
    int narbitrary;
    int nderiv;
    /* workspace for evaluation (allocated by analyze) */
    bg_dual *vals;
    int cb_failed;
    double t_now;
    /* the unknowns of the evaluation under way (bg_model_current_unknowns), NULL outside one */
    const double *y_now, *yp_now;
    /* external differential states (bg_model_set_external_states): after the model's
     * unknowns; y0 their initial values */
    int next;
    double *ext_y0;
    bg_external_fn ext_fn;
    void *ext_user;
    double last_imbalance;
};

/* Sets a "file:line: element: message" message and returns code. */
int bg_fail(char *err, size_t errlen, int code, const bg_model *m, int line, const char *element,
            const char *fmt, ...) __attribute__((format(printf, 7, 8)));

/* Index of the element or -1. */
int bg_find_elem(const bg_model *m, const char *name);
/* Index of the bond or -1. */
int bg_find_bond(const bg_model *m, const char *name);
/* The model's name for name read in an included file (replaced or prefixed; name itself outside
 * an include), written into buf; NULL when the include leaves that element out. */
const char *bg_scoped_name(const bg_model *m, const char *name, char *buf, size_t n);
/* Nonzero when an include's replace map names name (left out or stood in for). */
int bg_scope_replaced(const bg_model *m, const char *name);
/* Index of the callback registered as name, or -1. */
int bg_find_callback(const bg_model *m, const char *name);
/* 0 when every cb(name) of the model has a registered callback (after analysis); else
 * BG_ERR_INPUT with "file:line: element: cb(name): no C callback registered ...". */
int bg_check_callbacks(const bg_model *m, char *err, size_t errlen);
/* Index of discrete variable name or -1. */
int bg_find_discrete(const bg_model *m, const char *name);
/* Parameter lookup for bg_expr_parse (ctx is the model). */
int bg_param_lookup_model(void *ctx, const char *name, double *value);

/* Causality (SCAP): fills bond eset, element derivative/arbitrary. */
int bg_assign_causality(bg_model *m, char *err, size_t errlen);
/* Equations, sort, break variables, states (after causality). */
int bg_build_equations(bg_model *m, char *err, size_t errlen);
/* Marks in reach[0..nvars-1] every variable slot that depends on slot through the sorted
 * equations (slot itself included). Returns nonzero when the dependency passes through the
 * time derivative of a storage element in derivative causality (after equations). */
int bg_reach(const bg_model *m, int slot, char *reach);
/* Marks in need_eq[0..neqs-1] the equations that the values of the nx expressions x read,
 * directly or through other equations (after equations). Returns 0 or BG_ERR_NOMEM. */
int bg_needed_equations(const bg_model *m, bg_expr *const *x, int nx, char *need_eq);
/* ZCP enumeration (after equations). */
int bg_find_zcps(bg_model *m, char *err, size_t errlen);
/* Free analysis results. */
void bg_clear_analysis(bg_model *m);

/* Evaluate all equations at (t, y, yp); values in m->vals. Returns 0 or the first failing
 * callback's code. */
int bg_eval(bg_model *m, double t, const double *y, const double *yp);
/* bg_eval of only the equations with need_eq[i] != 0 (bg_needed_equations; NULL: all): the
 * slots those compute are as bg_eval leaves them, the others keep older values. */
int bg_eval_needed(bg_model *m, double t, const double *y, const double *yp, const char *need_eq);
/* Value of expression x over the last bg_eval (callbacks included). */
double bg_eval_expr(bg_model *m, const bg_expr *x, double t);
/* Residual after bg_eval. */
void bg_residual_from_vals(const bg_model *m, const double *yp, const double *y, double *res);
/* Output columns after bg_eval: noutputs + 2 values. */
void bg_outputs_from_vals(bg_model *m, double t, double *out);

/* Junction sign of bond b at element e: +1 if it points in, -1 if out. */
int bg_bond_sign(const bg_model *m, int b, int e);
/* Nonzero when bond b starts at an R, C or I (points out of it: the law applies as written,
 * power into the element counted negative). */
int bg_bond_outward(const bg_model *m, int b);
/* Nonzero when element e computes the effort of bond b. */
int bg_elem_sets_effort(const bg_model *m, int e, int b);
/* Nonzero when bond b is a port of storage element e in derivative causality. */
int bg_port_is_derivative(const bg_model *m, int e, int b);

/* Jacobian of the residual by difference quotients over groups of structurally independent
 * unknowns (jacobian.c). */
typedef struct bg_jac bg_jac;
/* Pattern and column groups of the analysed model's residual; NULL when out of memory. */
bg_jac *bg_jac_create(const bg_model *m);
/* Frees J (may be NULL). */
void bg_jac_free(bg_jac *J);
/* Number of column groups (residual evaluations per Jacobian). */
int bg_jac_groups(const bg_jac *J);
/* Fills the column-major n x n matrix A (leading dimension n) with dF/dy + cj dF/dy' at (t, y,
 * yp), whose residual is r; ewt are IDA's error weights, h its current step. Uses the work
 * arrays inside J; y and yp are restored. Returns 0 or the failing residual's status. */
int bg_jac_fill(bg_jac *J, bg_model *m, double t, double cj, double h, double *y, double *yp,
                const double *r, const double *ewt, double *A);

/* The kept Jacobian (jac_kept.c, BG_JAC_KEPT): dF/dy and dF/dy' formed apart by difference
 * quotients and recombined as dF/dy + cj dF/dy' for each new cj IDA asks for. */
typedef struct bg_kept bg_kept;
/* The residual at (t, y, y') into r (all n unknowns, external states included): 0, > 0
 * recoverable, < 0 not. */
typedef int (*bg_kept_res_fn)(void *user, double t, const double *y, const double *yp, double *r);
/* The parts' storage for the analysed model (its external states included); NULL when out of
 * memory. Starts without parts (bg_kept_fresh says 1). */
bg_kept *bg_kept_create(const bg_model *m);
/* Frees K (may be NULL). */
void bg_kept_free(bg_kept *K);
/* Forget the parts (a restart: the discrete variables or the unknowns jumped). */
void bg_kept_invalidate(bg_kept *K);
/* Residual evaluations per formation: one per unknown plus one per column whose dF/dy' is
 * not trivial. */
int bg_kept_columns(const bg_kept *K);
/* Nonzero when IDA's request for a matrix at cj must be answered with parts formed afresh:
 * none kept, they are max_age steps old or more (step: IDA's steps since its last restart),
 * Newton failed to converge since they were formed (conv_fails: IDA's count), or cj is within
 * IDA's own factor of the last matrix's, so the request is not for a new cj but IDA's first
 * after a restart or Newton's after a failure with the matrix it had. */
int bg_kept_fresh(const bg_kept *K, double cj, long step, long conv_fails, long max_age);
/* Form both parts at (t, y, y') with residual r there; h is IDA's step and ewt its error
 * weights (for the increments), step and conv_fails as for bg_kept_fresh. y and yp are
 * restored. Returns 0 or the failing residual's status (the parts are then not valid). */
int bg_kept_form(bg_kept *K, bg_kept_res_fn res, void *user, double t, double cj, double h,
                 double *y, double *yp, const double *r, const double *ewt, long step,
                 long conv_fails);
/* A = dF/dy + cj dF/dy' (column-major, leading dimension n) from the parts. */
void bg_kept_combine(bg_kept *K, double cj, double *A);

/* Initial conditions of storage in derivative causality (initial.c). */
typedef struct bg_ic bg_ic;
/* Constraint rows and unknowns of the model (after analyze); NULL when out of memory. */
bg_ic *bg_ic_create(const bg_model *m);
/* Frees ic (may be NULL). */
void bg_ic_free(bg_ic *ic);
/* Number of differential break variables the solve may move (0: nothing to solve). */
int bg_ic_unknowns(const bg_ic *ic);
/* Moves the differential break variables in y so that the energy variables of derivative
 * storage match q0/p0 (least squares); returns 0 or BG_ERR_NOMEM. */
int bg_ic_solve(bg_model *m, bg_ic *ic, double *y, const double *yp);
/* 0 if every q0/p0 given (or tied to the unknowns) holds at (y, yp); else BG_ERR_INPUT with a
 * message naming the element(s). atol: absolute tolerance of the run. */
int bg_ic_check(bg_model *m, const bg_ic *ic, const double *y, const double *yp, double atol,
                char *err, size_t errlen);

#endif
