/* Parameter validation: every impossible value is refused with a message naming its field. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "plant_simbody/plant.h"

/* Expect plant_params_check and plant_create to refuse p with field in the message. */
static void expect_bad(const plant_params *p, const char *field)
{
    char err[256] = "";
    assert_int_equal(plant_params_check(p, err, sizeof err), PLANT_ERR_PARAMETER);
    if (!strstr(err, field)) fail_msg("message '%s' does not name '%s'", err, field);
    err[0] = '\0';
    assert_null(plant_create(p, err, sizeof err));
    assert_non_null(strstr(err, field));
}

static void test_defaults_ok(void **state)
{
    (void)state;
    plant_params p = plant_params_default();
    char err[256] = "x";
    assert_int_equal(plant_params_check(&p, err, sizeof err), 0);
    assert_string_equal(err, "");
    /* the docs/model.md numbers */
    assert_true(p.aircraft.mass == 9295.0 && p.aircraft.Ixz == -1331.0);
    assert_true(p.gimbal.cg[0] == -0.05 && p.antenna.cg[0] == 0.06 && p.r_S[0] == 5.8);
    assert_true(p.c_d == 120.0 && p.g == 9.80665 && p.fixed_aircraft == 0);
    plant *pl = plant_create(&p, err, sizeof err);
    assert_non_null(pl);
    assert_int_equal(plant_state_size(), PLANT_NY);
    assert_true(plant_get_params(pl)->antenna.mass == 9.0);
    assert_string_equal(plant_last_error(pl), "");
    plant_destroy(pl);
}

static void test_bad_fields(void **state)
{
    (void)state;
    plant_params p = plant_params_default();
    p.antenna.mass = -9.0;
    expect_bad(&p, "antenna.mass");
    p = plant_params_default();
    p.gimbal.Izz = 0.6; /* 0.6 > 0.25 + 0.30: triangle inequality */
    expect_bad(&p, "gimbal.inertia");
    p = plant_params_default();
    p.aircraft.Ixz = -60000.0; /* product far larger than the moments allow */
    expect_bad(&p, "aircraft.inertia");
    p = plant_params_default();
    p.aircraft.Iyy = -1.0;
    expect_bad(&p, "aircraft.Iyy");
    p = plant_params_default();
    p.aircraft.cg[2] = 0.1;
    expect_bad(&p, "aircraft.cg[2]");
    p = plant_params_default();
    p.c_d = -1.0;
    expect_bad(&p, "c_d");
    p = plant_params_default();
    p.g = -9.8;
    expect_bad(&p, "g:");
    p = plant_params_default();
    p.r_S[1] = NAN;
    expect_bad(&p, "r_S[1]");
    assert_int_equal(plant_params_check(NULL, NULL, 0), PLANT_ERR_PARAMETER);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_defaults_ok),
                                       cmocka_unit_test(test_bad_fields)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
