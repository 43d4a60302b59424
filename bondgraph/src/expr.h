/* The bond-graph expression language: parse once, evaluate over dual numbers.
 *
 * An expression is compiled to a small stack program (RPN). Names of parameters are
 * folded to constants at parse time; references to the model's variables (e(x), f(x),
 * q(x), p(x), s(x)) are kept symbolic until bg_expr_resolve() maps them to slots of the
 * variable array. Evaluation works on bg_dual (value, time derivative) and allocates
 * nothing. Private to bondgraph/.
 */
#ifndef SCANSIM_BONDGRAPH_EXPR_H
#define SCANSIM_BONDGRAPH_EXPR_H

#include <stddef.h>

#include "bondgraph/bg.h"

/* Kinds of model references an expression may hold. */
enum { BG_REF_E = 0, BG_REF_F, BG_REF_Q, BG_REF_P, BG_REF_S, BG_REF_CB, BG_REF_D };

typedef struct bg_expr bg_expr;

/* Looks a parameter up: returns 1 and sets *value when name is a parameter, else 0. */
typedef int (*bg_param_lookup)(void *ctx, const char *name, double *value);

/* Compile text. Returns NULL on error and writes "column N: message" into err (may be NULL). */
bg_expr *bg_expr_parse(const char *text, bg_param_lookup lookup, void *ctx, char *err,
                       size_t errlen);

/* A constant expression of value v (never NULL unless out of memory). */
bg_expr *bg_expr_const(double v);

/* Free; safe on NULL. */
void bg_expr_free(bg_expr *x);

/* The source text ("" for a constant made by bg_expr_const; never NULL). */
const char *bg_expr_text(const bg_expr *x);

/* Nonzero when the expression depends on nothing (no t, no model reference). */
int bg_expr_is_const(const bg_expr *x);

/* Nonzero when the expression uses t. */
int bg_expr_uses_t(const bg_expr *x);

/* Number of model references; bg_expr_ref() gives kind and name of reference k. */
int bg_expr_nrefs(const bg_expr *x);
/* Kind (BG_REF_*) of reference k and its name through *name (never NULL). */
int bg_expr_ref(const bg_expr *x, int k, const char **name);
/* Component (0-based) of reference k: e(x)[2] gives 1; 0 without brackets. */
int bg_expr_ref_comp(const bg_expr *x, int k);
/* Set the variable slot that reference k reads (for BG_REF_CB: the callback index). */
void bg_expr_set_slot(bg_expr *x, int k, int slot);
/* Rename reference k (an include's names become the model's). */
void bg_expr_rename_ref(bg_expr *x, int k, const char *name);
/* The slot of reference k (-1 until set). */
int bg_expr_slot(const bg_expr *x, int k);

/* Evaluate at time t (a dual: value, dt/dt = 1) reading vars[slot]. cb may be NULL when
 * the expression has no callback reference. Returns the value; NaN on a domain error
 * propagates as NaN. */
typedef bg_dual (*bg_expr_cb_eval)(void *ctx, int index, double t);
bg_dual bg_expr_eval(const bg_expr *x, double t, const bg_dual *vars, bg_expr_cb_eval cb,
                     void *cbctx);

/* Value of a constant expression (NaN if not constant). */
double bg_expr_const_value(const bg_expr *x);

/* Write the expression's text with references as "name" for the equations listing. */
const char *bg_expr_source(const bg_expr *x);

#endif
