/* Vector and matrix functions in expressions, expanded into scalar entry texts (vexpr.c):
 * cross(a, b), dot(a, b), skew(a), Rx(x), Ry(x), Rz(x), Rzyx(psi, theta, phi), T(M),
 * mul(A, B), add(A, B), sub(A, B), cardan_rates(phi, theta), mat3(s(R)) (a 9-component
 * signal as a 3 x 3 matrix); lists [a, b, c], [[..], ..]. */
#ifndef SCANSIM_BONDGRAPH_VEXPR_H
#define SCANSIM_BONDGRAPH_VEXPR_H

#include <stddef.h>

/* Nonzero when text is a call of one of the vector functions above (so that a field should be
 * expanded instead of parsed as one scalar). */
int bg_vexpr_is_vector(const char *text);

/* Expand text into rows x cols scalar entry texts (row-major, malloc'ed, *entries freed with
 * bg_vexpr_free). Returns 0, or -1 with a message in err (may be NULL). */
int bg_vexpr_expand(const char *text, char ***entries, int *rows, int *cols, char *err,
                    size_t errlen);

/* Free n entries made by bg_vexpr_expand (entries may be NULL). */
void bg_vexpr_free(char **entries, int n);

#endif
