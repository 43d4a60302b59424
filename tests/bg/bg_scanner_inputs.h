/* The C callbacks of bondgraph/models/scanner.yaml (its inputs), shared by the tests and
 * bench/bg_bench.c: the demands of both servo axes, the flight demand, the disturbance. */
#ifndef SCANSIM_TESTS_BG_SCANNER_INPUTS_H
#define SCANSIM_TESTS_BG_SCANNER_INPUTS_H

static const char *const bgt_scanner_inputs[] = {
    "a_d_x",         "a_d_y",          "a_d_z",          "az_g",          "az_rate_d",
    "az_theta_d",    "dist_x",         "dist_y",         "dist_z",        "el_g",
    "el_rate_d",     "el_theta_d",     "eta_d_ddot_phi", "eta_d_ddot_psi", "eta_d_ddot_theta",
    "eta_d_dot_phi", "eta_d_dot_psi",  "eta_d_dot_theta", "eta_d_phi",    "eta_d_psi",
    "eta_d_theta",   "v_d_x",          "v_d_y",          "v_d_z",         "x_d_x",
    "x_d_y",         "x_d_z"};
#define BGT_SCANNER_NINPUTS (sizeof bgt_scanner_inputs / sizeof bgt_scanner_inputs[0])

#endif
