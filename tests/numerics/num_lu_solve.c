/* The block LU Newton solver (numerics/num_lu.h) against known solutions: b = A x is formed
 * from a chosen x and the solve must give x back; a random full matrix is also solved by
 * SUNDIALS' own SUNLinSol_Dense (an independent LU); an exactly singular block gives
 * SUNLinSol_Dense's flags (a positive, recoverable setup failure naming the column). */
#include "numerics/num_lu.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct fixture {
    SUNContext ctx;
} fixture;

static int setup(void **state)
{
    fixture *f = calloc(1, sizeof *f);
    if (!f || SUNContext_Create(NULL, &f->ctx)) return -1;
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    SUNContext_Free(&f->ctx);
    free(f);
    return 0;
}

/* A deterministic pseudo-random number in [-1, 1). */
static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (double)((*s >> 8) & 0xffffu) / 32768.0 - 1.0;
}

/* b = A x for the column-major n x n a, in long double (the reference). */
static void mul(const double *a, int n, const double *x, double *b)
{
    for (int i = 0; i < n; i++) {
        long double s = 0.0L;
        for (int j = 0; j < n; j++) s += (long double)a[j * n + i] * x[j];
        b[i] = (double)s;
    }
}

/* Factorises A (the column-major n x n a) and solves A y = A x, in place (y and b one vector)
 * when in_place; returns max |y - x| / max |x|. */
static double solve_error(SUNContext ctx, const double *a, int n, const double *x, int in_place)
{
    SUNMatrix A = SUNDenseMatrix(n, n, ctx);
    N_Vector b = N_VNew_Serial(n, ctx), y = N_VNew_Serial(n, ctx);
    SUNLinearSolver S = num_lu_linsol(n, NULL, ctx);
    assert_non_null(A);
    assert_non_null(b);
    assert_non_null(y);
    assert_non_null(S);
    double *ad = SUNDenseMatrix_Data(A);
    for (int k = 0; k < n * n; k++) ad[k] = a[k];
    mul(a, n, x, N_VGetArrayPointer(b));
    assert_int_equal(SUNLinSolInitialize(S), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolSetup(S, A), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolLastFlag(S), 0);
    for (int k = 0; k < n * n; k++) assert_true(ad[k] == a[k]); /* A is left as it was */
    N_Vector out = in_place ? b : y;
    assert_int_equal(SUNLinSolSolve(S, A, out, b, 0.0), SUNLS_SUCCESS);
    double err = 0.0, xmax = 0.0;
    for (int i = 0; i < n; i++) {
        err = fmax(err, fabs(N_VGetArrayPointer(out)[i] - x[i]));
        xmax = fmax(xmax, fabs(x[i]));
    }
    SUNLinSolFree(S);
    N_VDestroy(y);
    N_VDestroy(b);
    SUNMatDestroy(A);
    return err / xmax;
}

/* Block lower triangular: columns 1, 4 and 6 exactly e_j (of them row 4 of A_pr all zero), the
 * others diagonally dominant but pivoted (a small (0,0)); the solution from b = A x. */
static void test_block_triangular(void **state)
{
    fixture *f = *state;
    enum { N = 7 };
    double a[N * N], x[N];
    unsigned s = 7;
    for (int j = 0; j < N; j++) {
        x[j] = 1.0 + j * 0.37 - (j % 2) * 2.5;
        for (int i = 0; i < N; i++) a[j * N + i] = rnd(&s) + (i == j ? 4.0 : 0.0);
    }
    a[0] = 1e-3;
    const int unit[] = {1, 4, 6};
    for (int u = 0; u < 3; u++) {
        const int j = unit[u];
        for (int i = 0; i < N; i++) a[j * N + i] = i == j ? 1.0 : 0.0; /* column j = e_j */
    }
    for (int j = 0; j < N; j++)
        if (j != 4) a[j * N + 4] = 0.0; /* row 4: no unknown reaches it */
    const double e1 = solve_error(f->ctx, a, N, x, 0), e2 = solve_error(f->ctx, a, N, x, 1);
    print_message("  block triangular: relative error %.2e, in place %.2e\n", e1, e2);
    assert_true(e1 < 1e-14 && e2 < 1e-14);
}

/* Every column unit (the identity): no block to factorise, x = b. */
static void test_identity(void **state)
{
    fixture *f = *state;
    enum { N = 4 };
    double a[N * N] = {0}, x[N] = {3.0, -1.5, 0.25, 8.0};
    for (int i = 0; i < N; i++) a[i * N + i] = 1.0;
    assert_true(solve_error(f->ctx, a, N, x, 0) == 0.0);
}

/* A full 30 x 30 random matrix (no unit column): against the known x and against SUNDIALS'
 * SUNLinSol_Dense on the same matrix and right-hand side. */
static void test_full(void **state)
{
    fixture *f = *state;
    enum { N = 30 };
    double a[N * N], x[N];
    unsigned s = 12345;
    for (int k = 0; k < N * N; k++) a[k] = rnd(&s);
    for (int j = 0; j < N; j++) x[j] = rnd(&s) * 10.0;
    const double e = solve_error(f->ctx, a, N, x, 0);
    print_message("  full 30 x 30: relative error %.2e\n", e);
    assert_true(e < 1e-11);

    SUNMatrix A = SUNDenseMatrix(N, N, f->ctx), A2 = SUNDenseMatrix(N, N, f->ctx);
    N_Vector b = N_VNew_Serial(N, f->ctx), y = N_VNew_Serial(N, f->ctx);
    N_Vector y2 = N_VNew_Serial(N, f->ctx);
    SUNLinearSolver S = num_lu_linsol(N, NULL, f->ctx), D = SUNLinSol_Dense(b, A2, f->ctx);
    for (int k = 0; k < N * N; k++) SUNDenseMatrix_Data(A)[k] = SUNDenseMatrix_Data(A2)[k] = a[k];
    mul(a, N, x, N_VGetArrayPointer(b));
    assert_int_equal(SUNLinSolSetup(S, A), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolSetup(D, A2), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolSolve(S, A, y, b, 0.0), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolSolve(D, A2, y2, b, 0.0), SUNLS_SUCCESS);
    double d = 0.0;
    for (int i = 0; i < N; i++)
        d = fmax(d, fabs(N_VGetArrayPointer(y)[i] - N_VGetArrayPointer(y2)[i]));
    print_message("  against SUNLinSol_Dense: largest difference %.2e\n", d);
    assert_true(d < 1e-11);
    SUNLinSolFree(D);
    SUNLinSolFree(S);
    N_VDestroy(y2);
    N_VDestroy(y);
    N_VDestroy(b);
    SUNMatDestroy(A2);
    SUNMatDestroy(A);
}

/* Exactly singular blocks: a zero column (column 3, after a unit column 0) and a 2 x 2 block of
 * rank 1 ([1 2; 2 4]: pivoting on the 2, U(2,2) = 2 - 0.5 * 4 is exactly 0). The setup
 * fails recoverably (positive SUNLS_LUFACT_FAIL) and the last flag names the column of A
 * (1-based), as SUNLinSol_Dense's does; the same solver then factorises a regular matrix. */
static void test_singular(void **state)
{
    fixture *f = *state;
    enum { N = 5 };
    SUNMatrix A = SUNDenseMatrix(N, N, f->ctx);
    SUNLinearSolver S = num_lu_linsol(N, NULL, f->ctx);
    double *a = SUNDenseMatrix_Data(A);
    unsigned s = 99;
    for (int k = 0; k < N * N; k++) a[k] = rnd(&s) + (k % (N + 1) == 0 ? 3.0 : 0.0);
    for (int i = 0; i < N; i++) a[0 * N + i] = i == 0 ? 1.0 : 0.0; /* column 0 = e_0 */
    for (int i = 0; i < N; i++) a[3 * N + i] = 0.0;                  /* column 3 = 0 */
    assert_true(SUNLS_LUFACT_FAIL > 0);
    assert_int_equal(SUNLinSolSetup(S, A), SUNLS_LUFACT_FAIL);
    assert_int_equal(SUNLinSolLastFlag(S), 4);

    SUNMatZero(A);
    for (int i = 0; i < N; i++) a[i * N + i] = 1.0;
    a[1 * N + 1] = 1.0, a[1 * N + 2] = 2.0; /* columns 1 and 2: [1 2; 2 4] in rows 1, 2 */
    a[2 * N + 1] = 2.0, a[2 * N + 2] = 4.0;
    assert_int_equal(SUNLinSolSetup(S, A), SUNLS_LUFACT_FAIL);
    assert_int_equal(SUNLinSolLastFlag(S), 3);

    a[2 * N + 2] = 5.0; /* regular now: det 1 */
    assert_int_equal(SUNLinSolSetup(S, A), SUNLS_SUCCESS);
    assert_int_equal(SUNLinSolLastFlag(S), 0);
    SUNLinSolFree(S);
    SUNMatDestroy(A);
}

/* SUNLinSol_Dense's input flags, the sizes refused, and the profile's time. */
static void test_inputs_and_timer(void **state)
{
    fixture *f = *state;
    assert_null(num_lu_linsol(0, NULL, f->ctx));
    assert_null(num_lu_linsol(3, NULL, NULL));
    double seconds = 0.0;
    SUNLinearSolver S = num_lu_linsol(3, &seconds, f->ctx);
    SUNMatrix wrong = SUNDenseMatrix(4, 4, f->ctx), A = SUNDenseMatrix(3, 3, f->ctx);
    N_Vector b = N_VNew_Serial(3, f->ctx);
    assert_int_equal(SUNLinSolGetType(S), SUNLINEARSOLVER_DIRECT);
    assert_int_equal(SUNLinSolSetup(S, NULL), SUNLS_MEM_NULL);
    assert_int_equal(SUNLinSolSetup(S, wrong), SUNLS_ILL_INPUT);
    assert_int_equal(SUNLinSolLastFlag(S), SUNLS_ILL_INPUT);
    double *a = SUNDenseMatrix_Data(A);
    a[0] = 2.0, a[4] = 3.0, a[8] = 4.0, a[1] = 1.0;
    N_VConst(1.0, b);
    for (int k = 0; k < 2000; k++) {
        assert_int_equal(SUNLinSolSetup(S, A), SUNLS_SUCCESS);
        assert_int_equal(SUNLinSolSolve(S, A, b, b, 0.0), SUNLS_SUCCESS);
    }
    print_message("  2000 setups and solves of a 3 x 3: %.3g s\n", seconds);
    assert_true(seconds > 0.0 && seconds < 1.0);
    SUNLinSolFree(S);
    N_VDestroy(b);
    SUNMatDestroy(A);
    SUNMatDestroy(wrong);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_block_triangular), cmocka_unit_test(test_identity),
        cmocka_unit_test(test_full),             cmocka_unit_test(test_singular),
        cmocka_unit_test(test_inputs_and_timer),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
