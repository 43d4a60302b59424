/* The sample table: every value of scn_sensors with its name, unit and description, once.
 * The CSV columns, the plots and the API's lookup by name are made from it. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "samples_internal.h"

#define D(name, member, unit, desc) {name, unit, desc, offsetof(scn_sensors, member), 0}
#define I(name, member, unit, desc) {name, unit, desc, offsetof(scn_sensors, member), 1}

const sim_sample_column sim_sample_table[] = {
    D("t", t, "s", "simulated time"),
    D("x", pos[0], "m", "aircraft CG north (N)"),
    D("y", pos[1], "m", "aircraft CG east (N)"),
    D("z", pos[2], "m", "aircraft CG down (N)"),
    D("vx", vel[0], "m/s", "aircraft CG velocity north"),
    D("vy", vel[1], "m/s", "aircraft CG velocity east"),
    D("vz", vel[2], "m/s", "aircraft CG velocity down"),
    D("psi", psi, "rad", "aircraft heading"),
    D("theta", theta, "rad", "aircraft elevation"),
    D("phi", phi, "rad", "aircraft bank"),
    D("p", pqr[0], "rad/s", "aircraft body rate about X_B"),
    D("q", pqr[1], "rad/s", "aircraft body rate about Y_B"),
    D("r", pqr[2], "rad/s", "aircraft body rate about Z_B"),
    D("alpha", alpha, "rad", "azimuth joint angle (resolver)"),
    D("epsilon", epsilon, "rad", "elevation joint angle (resolver)"),
    D("alpha_dot", alpha_dot, "rad/s", "azimuth joint rate (true)"),
    D("epsilon_dot", epsilon_dot, "rad/s", "elevation joint rate (true)"),
    D("alpha_tach", alpha_tach, "rad/s", "azimuth tachometer omega_m / N_2"),
    D("epsilon_tach", epsilon_tach, "rad/s", "elevation tachometer omega_m / N_2"),
    D("alpha_d", alpha_d, "rad", "azimuth position demand"),
    D("epsilon_d", epsilon_d, "rad", "elevation position demand"),
    D("alpha_error", alpha_error, "rad", "azimuth tracking error alpha_d - alpha"),
    D("epsilon_error", epsilon_error, "rad", "elevation tracking error epsilon_d - epsilon"),
    D("alpha_rate_d", alpha_rate_d, "rad/s", "azimuth rate demand (inertial about the axis)"),
    D("epsilon_rate_d", epsilon_rate_d, "rad/s", "elevation rate demand (inertial about the axis)"),
    D("i_az", i_az, "A", "azimuth winding current"),
    D("i_el", i_el, "A", "elevation winding current"),
    D("u_az", u_az, "V", "azimuth command to the current amplifier"),
    D("u_el", u_el, "V", "elevation command to the current amplifier"),
    D("v_m_az", v_m_az, "V", "azimuth power stage output"),
    D("v_m_el", v_m_el, "V", "elevation power stage output"),
    D("tau_az", tau_az, "N m", "azimuth load torque (bond 19)"),
    D("tau_el", tau_el, "N m", "elevation load torque (bond 119)"),
    I("mode_az", mode_az, "1", "azimuth servo mode (0 position, 1 velocity, 2 external)"),
    I("mode_el", mode_el, "1", "elevation servo mode (0 position, 1 velocity, 2 external)"),
    D("g_az", g_az, "rad/s", "azimuth disturbance estimate (aircraft rate about the axis)"),
    D("g_el", g_el, "rad/s", "elevation disturbance estimate (aircraft rate about the axis)"),
    D("pointing_error", pointing_error, "rad",
      "angle between boresight and the held direction or the line of sight (empty where undefined)"),
    I("phase", phase, "1", "mission phase (0 SEARCH, 1 TRACK, 2 PURSUIT, 3 SHOOT, 4 BREAK_AWAY, 5 ORBIT)"),
    D("target_x", target[0], "m", "target north (N)"),
    D("target_y", target[1], "m", "target east (N)"),
    D("target_z", target[2], "m", "target down (N)"),
    D("range", range, "m", "range from the scanner to the target"),
    D("los_azimuth", los_azimuth, "rad", "line-of-sight azimuth in S"),
    D("los_elevation", los_elevation, "rad", "line-of-sight elevation in S"),
    D("sideslip", sideslip, "rad", "aircraft sideslip"),
};

const int sim_sample_count = (int)(sizeof sim_sample_table / sizeof sim_sample_table[0]);

double sim_sample_value(const scn_sensors *s, int i)
{
    const sim_sample_column *c = &sim_sample_table[i];
    const char *p = (const char *)s + c->offset;
    if (!c->is_int) return *(const double *)p;
    int v = *(const int *)p;
    return v < 0 ? NAN : (double)v; /* -1: undefined (no mission) */
}

int scn_sensor_count(void) { return sim_sample_count; }

int scn_sensor_info_get(int i, scn_sensor_info *out)
{
    if (!out || i < 0 || i >= sim_sample_count) return SCN_ERR_ARGUMENT;
    out->name = sim_sample_table[i].name;
    out->unit = sim_sample_table[i].unit;
    out->description = sim_sample_table[i].description;
    return SCN_OK;
}

int scn_sensor_index(const char *name)
{
    for (int i = 0; name && i < sim_sample_count; i++)
        if (!strcmp(sim_sample_table[i].name, name)) return i;
    return -1;
}

double scn_sensor_value(const scn_sensors *s, int i)
{
    if (!s || i < 0 || i >= sim_sample_count) return NAN;
    return sim_sample_value(s, i);
}
