/* Parameters: the defaults are those of docs/model.md section 4 and pass the check; impossible
 * values are rejected with a message naming the field; the load inertias match the
 * parallel-axis sums worked out by hand in docs/servo.md. */
#include "servo/srv_params.h"
#include "servo_test_util.h"

#include <string.h>

static void test_defaults(void **state)
{
    (void)state;
    srv_params az, el;
    char err[128] = "";
    srv_params_default_azimuth(&az);
    srv_params_default_elevation(&el);
    assert_int_equal(srv_params_check(&az, err, sizeof err), 0);
    assert_int_equal(srv_params_check(&el, err, sizeof err), 0);
    /* docs/model.md section 4 table */
    assert_true(az.K_t == 0.12 && el.K_t == 0.10);
    assert_true(az.R_dc == 1.2 && el.R_dc == 1.4);
    assert_true(az.L_a == 2.0e-3 && el.L_a == 1.8e-3);
    assert_true(az.R_cs == 0.05 && az.G_cs == 20 && el.R_cs == 0.05 && el.G_cs == 20);
    assert_true(az.K_ea == 5 && az.T_ea == 5e-4 && el.K_ea == 5 && el.T_ea == 5e-4);
    assert_true(az.A_p == 10 && az.V_bus == 48 && el.A_p == 10 && el.V_bus == 48);
    assert_true(az.J_m == 6.0e-5 && el.J_m == 4.5e-5);
    assert_true(az.R_vm == 2.0e-5 && el.R_vm == 2.0e-5);
    assert_true(az.k_s == 7.0 && az.c_s == 1.0e-4 && el.k_s == 6.0 && el.c_s == 1.0e-4);
    assert_true(az.N_2 == 60 && el.N_2 == 50);
    assert_true(fabs(az.travel - 60 * SRV_TEST_DEG) < 1e-15);
    assert_true(fabs(az.rate_max - 120 * SRV_TEST_DEG) < 1e-15);
    assert_true(fabs(az.rate_ramp - 10 * SRV_TEST_DEG) < 1e-15);
    assert_true(az.u_max == 10 && el.u_max == 10);
}

static void expect_bad(srv_params p, const char *field)
{
    char err[128] = "";
    assert_true(srv_params_check(&p, err, sizeof err) < 0);
    print_message("  rejected: %s\n", err);
    assert_true(strncmp(err, field, strlen(field)) == 0 && err[strlen(field)] == ':');
}

static void test_bad_values(void **state)
{
    (void)state;
    srv_params p;
    srv_params_default_azimuth(&p);
    srv_params q;
    q = p;
    q.L_a = 0;
    expect_bad(q, "L_a");
    q = p;
    q.L_a = -1e-3;
    expect_bad(q, "L_a");
    q = p;
    q.J_m = NAN;
    expect_bad(q, "J_m");
    q = p;
    q.N_2 = 0;
    expect_bad(q, "N_2");
    q = p;
    q.k_s = -7;
    expect_bad(q, "k_s");
    q = p;
    q.T_ea = 0;
    expect_bad(q, "T_ea");
    q = p;
    q.V_bus = 0;
    expect_bad(q, "V_bus");
    q = p;
    q.c_s = -1;
    expect_bad(q, "c_s");
    q = p;
    q.R_cs = 0;
    expect_bad(q, "R_cs");
    q = p;
    q.rate_ramp = 2 * p.travel;
    expect_bad(q, "rate_ramp");
    q = p;
    q.T_bump = 0;
    expect_bad(q, "T_bump");
    q = p;
    q.K_p = INFINITY;
    expect_bad(q, "K_p");
    q = p;
    q.hyst = -0.1;
    expect_bad(q, "hyst");
    assert_true(srv_params_check(NULL, NULL, 0) < 0); /* err may be NULL */
}

static void test_load_inertia(void **state)
{
    (void)state;
    /* docs/servo.md: azimuth 0.35 + 12 (0.05^2) + 0.32 + 9 (0.06^2) = 0.7324 kg m^2;
     * elevation 0.32 + 9 (0.06^2 + 0.01^2) = 0.3533 kg m^2 */
    assert_true(fabs(srv_load_inertia_azimuth() - 0.7324) < 1e-12);
    assert_true(fabs(srv_load_inertia_elevation() - 0.3533) < 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_bad_values),
        cmocka_unit_test(test_load_inertia),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
