/* Vector and matrix functions in expressions (bondgraph/src/vexpr.c), each against the same
 * operation written independently in C: rotation matrices from Cardan angles (R_NB =
 * Rz(psi) Ry(theta) Rx(phi), docs/model.md section 1), cross products and skew matrices, the
 * Cardan rate matrix, orthogonality (R^T R v = v), dot products; then the rigid body's Euler
 * junction written as r: "skew(p(I)/2)" runs exactly like the entry-by-entry matrix; errors
 * name file, line, element and field. Tolerances: rounding only (1e-12). */
#define _DEFAULT_SOURCE
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>

#include "bg_test_util.h"

static void rz(double a, double R[3][3])
{
    double c = cos(a), s = sin(a), M[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    memcpy(R, M, sizeof M);
}
static void ry(double a, double R[3][3])
{
    double c = cos(a), s = sin(a), M[3][3] = {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
    memcpy(R, M, sizeof M);
}
static void rx(double a, double R[3][3])
{
    double c = cos(a), s = sin(a), M[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
    memcpy(R, M, sizeof M);
}
static void mm(double A[3][3], double B[3][3], double C[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            C[i][j] = 0;
            for (int k = 0; k < 3; k++)
                C[i][j] += A[i][k] * B[k][j];
        }
}

static void functions_against_c(void **state)
{
    (void)state;
    char err[512];
    bg_model *m = bg_model_create("vec");
    assert_true(bg_model_add_element(m, "U", BG_SE, err, sizeof err) >= 0);
    assert_true(bg_model_add_element(m, "R1", BG_R, err, sizeof err) >= 0);
    assert_int_equal(bg_model_set_field(m, "U", "e", "1", err, sizeof err), 0);
    assert_int_equal(bg_model_set_field(m, "R1", "r", "1", err, sizeof err), 0);
    assert_true(bg_model_add_bond(m, "U", "R1", NULL, err, sizeof err) >= 0);
    const char *blocks[][2] = {
        {"A", "mul(Rzyx(0.3 + t, -0.2, 0.5), [1, 2, 3])"},
        {"B", "cross(s(A), [0.5, -1, 2])"},
        {"K", "mul(skew(s(A)), [0.5, -1, 2])"},
        {"W", "mul(cardan_rates(0.4, 0.3*t), [0.1, 0.2, 0.3])"},
        {"O", "mul(T(Rx(t)), mul(Rx(t), [1, 2, 3]))"},
        {"D", "dot(s(A), s(A))"},
        {"S", "sub(add(s(A), [1, 1, 1]), s(A))"},
    };
    for (size_t k = 0; k < sizeof blocks / sizeof blocks[0]; k++) {
        assert_true(bg_model_add_element(m, blocks[k][0], BG_FUN, err, sizeof err) >= 0);
        if (bg_model_set_field(m, blocks[k][0], "y", blocks[k][1], err, sizeof err))
            fprintf(stderr, "%s\n", err);
        assert_int_equal(bg_model_set_field(m, blocks[k][0], "y", blocks[k][1], err, sizeof err),
                         0);
        int n = !strcmp(blocks[k][0], "D") ? 1 : 3;
        for (int c = 0; c < n; c++) {
            char text[32];
            snprintf(text, sizeof text, n == 1 ? "s(%s)" : "s(%s)[%d]", blocks[k][0], c + 1);
            assert_true(bg_model_add_output(m, text, err, sizeof err) >= 0);
        }
    }
    if (bg_model_analyze(m, err, sizeof err)) fprintf(stderr, "%s\n", err);
    assert_int_equal(bg_model_analyze(m, err, sizeof err), 0);
    bgt_run r;
    assert_int_equal(bgt_simulate(m, &r, 2.0, 0.25, 0, 0), 0);
    double worst = 0;
    for (size_t i = 0; i < r.n; i++) {
        double t = r.t[i], Z[3][3], Y[3][3], X[3][3], ZY[3][3], R[3][3], v[3] = {1, 2, 3};
        rz(0.3 + t, Z);
        ry(-0.2, Y);
        rx(0.5, X);
        mm(Z, Y, ZY);
        mm(ZY, X, R);
        double a[3], b[3] = {0.5, -1, 2}, cr[3], w[3];
        for (int k = 0; k < 3; k++)
            a[k] = R[k][0] * v[0] + R[k][1] * v[1] + R[k][2] * v[2];
        cr[0] = a[1] * b[2] - a[2] * b[1];
        cr[1] = a[2] * b[0] - a[0] * b[2];
        cr[2] = a[0] * b[1] - a[1] * b[0];
        double ph = 0.4, th = 0.3 * t, p = 0.1, q = 0.2, rr = 0.3; /* docs/model.md section 1 */
        w[0] = p + (q * sin(ph) + rr * cos(ph)) * tan(th);
        w[1] = q * cos(ph) - rr * sin(ph);
        w[2] = (q * sin(ph) + rr * cos(ph)) / cos(th);
        const double want[] = {a[0],  a[1], a[2], cr[0], cr[1], cr[2], cr[0], cr[1], cr[2], w[0],
                               w[1],  w[2], 1,    2,     3,     14,    1,     1,     1};
        for (int k = 0; k < 19; k++)
            worst = fmax(worst, fabs(bgt_at(&r, i, k) - want[k]));
    }
    printf("vector functions: max error against C over %zu samples: %.2e\n", r.n, worst);
    assert_true(worst < 1e-12);
    bgt_free(&r);
    bg_model_destroy(m);
}

/* rigid_body_mb.yaml's MGY [p x]/2 written entry by entry, and as skew(p(I)/2). */
static void euler_junction_as_skew(void **state)
{
    (void)state;
    bg_model *a = bgt_load("rigid_body_mb");
    bg_model *b = bgt_load_variant("rigid_body_mb", "r: [[\"0\", \"-p(I)[3]/2\", \"p(I)[2]/2\"],\n"
                                                    "                     [\"p(I)[3]/2\", \"0\", "
                                                    "\"-p(I)[1]/2\"],\n"
                                                    "                     [\"-p(I)[2]/2\", "
                                                    "\"p(I)[1]/2\", \"0\"]]",
                                   "r: \"skew(p(I)/2)\"");
    assert_non_null(a);
    assert_non_null(b);
    bgt_run ra, rb;
    assert_int_equal(bgt_simulate(a, &ra, 20, 0.1, 1e-10, 1e-12), 0);
    assert_int_equal(bgt_simulate(b, &rb, 20, 0.1, 1e-10, 1e-12), 0);
    double worst = 0;
    for (size_t i = 0; i < ra.n; i++)
        for (int k = 0; k < ra.ncols; k++)
            worst = fmax(worst, fabs(bgt_at(&ra, i, k) - bgt_at(&rb, i, k)));
    printf("skew(p(I)/2) against the written matrix: max difference %.2e\n", worst);
    /* the same equations up to the order of the operations in one entry: rounding only,
     * carried through 20 s at rtol 1e-10 (1e-9 absolute on rates of order 1) */
    assert_true(worst < 1e-9);
    bgt_free(&ra);
    bgt_free(&rb);
    bg_model_destroy(a);
    bg_model_destroy(b);
}

static void vector_errors(void **state)
{
    (void)state;
    char err[512];
    const char *bad[][2] = {{"cross([1, 2], [1, 2, 3])", "cross takes two 3-vectors"},
                            {"Rzyx(1, 2)", "Rzyx takes 3 arguments"},
                            {"mul(Rx(1), [1, 2])", "mul: a 3 x 3 times a 2 x 1"},
                            {"skew(1)", "skew takes a 3-vector"}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        bg_model *m = bg_model_create("bad");
        assert_true(bg_model_add_element(m, "F", BG_FUN, err, sizeof err) >= 0);
        assert_true(bg_model_set_field(m, "F", "y", bad[k][0], err, sizeof err) < 0);
        printf("%s\n", err);
        assert_non_null(strstr(err, "F: y: bad vector expression"));
        assert_non_null(strstr(err, bad[k][1]));
        bg_model_destroy(m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(functions_against_c),
        cmocka_unit_test(euler_junction_as_skew),
        cmocka_unit_test(vector_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
