/* The integrators' state vector: a SUNDIALS serial vector whose hot operations are this
 * project's own loops. Internal: compiled into each module that drives SUNDIALS (the servo
 * rig, sim/'s CVODE, the bond-graph engine's IDA) and made local there by the prelink.
 *
 * Why: Debian's SUNDIALS 6.4.1 (libsundials-dev, static and shared) is compiled without
 * optimisation: N_VLinearSum_Serial on the servo rig's 13 states costs about 300 instructions
 * (every operand reloaded from the stack), the same loop compiled with the project's flags
 * about 40. CVODE and IDA spend most of a step in these operations (the predictor's q(q+1)/2 sums, the
 * error weights' norms, the interpolation), so they are taken over here through SUNDIALS' own
 * extension point, the vector's operation table: same data layout (NV_DATA_S), same
 * arithmetic (docs/solver-speed.md, "The servo rig" and "The CVODE and IDA vectors"). Drop this once the package is built
 * with optimisation.
 */
#ifndef SCANSIM_NUMERICS_NUM_NVECTOR_H
#define SCANSIM_NUMERICS_NUM_NVECTOR_H

#include <nvector/nvector_serial.h>

/* Replace v's linear sum, constant, product, quotient, scale, absolute value, inverse, add
 * constant, weighted RMS norm, linear combination and scale-add-multi operations by this
 * library's loops (the other operations stay the library's). v must be a serial vector not
 * yet cloned: clones copy the table. Returns 0, or -1 if v or its table is NULL. */
int num_nvector_use_fast_ops(N_Vector v);

#endif
