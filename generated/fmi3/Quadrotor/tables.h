/* Quadrotor: variable tables rendered by codegen from model/ (do not edit).
 * Included by fmu.c only. */
#ifndef MRPQUAD_TABLES_H
#define MRPQUAD_TABLES_H

/* Float64 variables by value reference */
static const VarInfo REAL_VARS[FMU_MAX1(N_REAL_VARS)] = {
    {"time", KIND_TIME, 0}, /* vr 0 */
    {"p_x", KIND_STATE, 0}, /* vr 1 */
    {"p_y", KIND_STATE, 1}, /* vr 2 */
    {"p_z", KIND_STATE, 2}, /* vr 3 */
    {"v_x", KIND_STATE, 3}, /* vr 4 */
    {"v_y", KIND_STATE, 4}, /* vr 5 */
    {"v_z", KIND_STATE, 5}, /* vr 6 */
    {"sigma_1", KIND_STATE, 6}, /* vr 7 */
    {"sigma_2", KIND_STATE, 7}, /* vr 8 */
    {"sigma_3", KIND_STATE, 8}, /* vr 9 */
    {"omega_1", KIND_STATE, 9}, /* vr 10 */
    {"omega_2", KIND_STATE, 10}, /* vr 11 */
    {"omega_3", KIND_STATE, 11}, /* vr 12 */
    {"F_act_1", KIND_STATE, 12}, /* vr 13 */
    {"F_act_2", KIND_STATE, 13}, /* vr 14 */
    {"F_act_3", KIND_STATE, 14}, /* vr 15 */
    {"F_act_4", KIND_STATE, 15}, /* vr 16 */
    {"p_d_x", KIND_INPUT, 0}, /* vr 17 */
    {"p_d_y", KIND_INPUT, 1}, /* vr 18 */
    {"p_d_z", KIND_INPUT, 2}, /* vr 19 */
    {"v_d_x", KIND_INPUT, 3}, /* vr 20 */
    {"v_d_y", KIND_INPUT, 4}, /* vr 21 */
    {"v_d_z", KIND_INPUT, 5}, /* vr 22 */
    {"a_d_x", KIND_INPUT, 6}, /* vr 23 */
    {"a_d_y", KIND_INPUT, 7}, /* vr 24 */
    {"a_d_z", KIND_INPUT, 8}, /* vr 25 */
    {"sigma_hat_1", KIND_INPUT, 9}, /* vr 26 */
    {"sigma_hat_2", KIND_INPUT, 10}, /* vr 27 */
    {"sigma_hat_3", KIND_INPUT, 11}, /* vr 28 */
    {"omega_hat_1", KIND_INPUT, 12}, /* vr 29 */
    {"omega_hat_2", KIND_INPUT, 13}, /* vr 30 */
    {"omega_hat_3", KIND_INPUT, 14}, /* vr 31 */
    {"d_x", KIND_INPUT, 15}, /* vr 32 */
    {"d_y", KIND_INPUT, 16}, /* vr 33 */
    {"d_z", KIND_INPUT, 17}, /* vr 34 */
    {"tau_d_1", KIND_INPUT, 18}, /* vr 35 */
    {"tau_d_2", KIND_INPUT, 19}, /* vr 36 */
    {"tau_d_3", KIND_INPUT, 20}, /* vr 37 */
    {"F_1", KIND_OUTPUT, 0}, /* vr 38 */
    {"F_2", KIND_OUTPUT, 1}, /* vr 39 */
    {"F_3", KIND_OUTPUT, 2}, /* vr 40 */
    {"F_4", KIND_OUTPUT, 3}, /* vr 41 */
    {"f_B", KIND_OUTPUT, 4}, /* vr 42 */
    {"tau_1", KIND_OUTPUT, 5}, /* vr 43 */
    {"tau_2", KIND_OUTPUT, 6}, /* vr 44 */
    {"tau_3", KIND_OUTPUT, 7}, /* vr 45 */
    {"d_hat_x", KIND_OUTPUT, 8}, /* vr 46 */
    {"d_hat_y", KIND_OUTPUT, 9}, /* vr 47 */
    {"d_hat_z", KIND_OUTPUT, 10}, /* vr 48 */
    {"tau_d_hat_1", KIND_OUTPUT, 11}, /* vr 49 */
    {"tau_d_hat_2", KIND_OUTPUT, 12}, /* vr 50 */
    {"tau_d_hat_3", KIND_OUTPUT, 13}, /* vr 51 */
    {"sigma_c_1", KIND_OUTPUT, 14}, /* vr 52 */
    {"sigma_c_2", KIND_OUTPUT, 15}, /* vr 53 */
    {"sigma_c_3", KIND_OUTPUT, 16}, /* vr 54 */
    {"phi", KIND_OUTPUT, 17}, /* vr 55 */
    {"recovery", KIND_OUTPUT, 18}, /* vr 56 */
    {"tau_act_1", KIND_OUTPUT, 19}, /* vr 57 */
    {"tau_act_2", KIND_OUTPUT, 20}, /* vr 58 */
    {"tau_act_3", KIND_OUTPUT, 21}, /* vr 59 */
    {"m", KIND_PARAM, 0}, /* vr 60 */
    {"d", KIND_PARAM, 1}, /* vr 61 */
    {"c", KIND_PARAM, 2}, /* vr 62 */
    {"r", KIND_PARAM, 3}, /* vr 63 */
    {"J_1", KIND_PARAM, 4}, /* vr 64 */
    {"J_2", KIND_PARAM, 5}, /* vr 65 */
    {"J_3", KIND_PARAM, 6}, /* vr 66 */
    {"g", KIND_PARAM, 7}, /* vr 67 */
    {NULL, KIND_PARAM, 0}, /* vr 68: use_motor_limits (Int32) */
    {"tau_motor", KIND_PARAM, 9}, /* vr 69 */
    {"drag_xy", KIND_PARAM, 10}, /* vr 70 */
    {"drag_z", KIND_PARAM, 11}, /* vr 71 */
    {"mass_error", KIND_PARAM, 12}, /* vr 72 */
    {"inertia_error", KIND_PARAM, 13}, /* vr 73 */
    {NULL, KIND_PARAM, 0}, /* vr 74: n_substeps (Int32) */
    {"L", KIND_PARAM, 15}, /* vr 75 */
    {"L_r", KIND_PARAM, 16}, /* vr 76 */
    {"K_p", KIND_PARAM, 17}, /* vr 77 */
    {"K_d", KIND_PARAM, 18}, /* vr 78 */
    {"lambda_1", KIND_PARAM, 19}, /* vr 79 */
    {"lambda_2", KIND_PARAM, 20}, /* vr 80 */
    {"zeta", KIND_PARAM, 21}, /* vr 81 */
    {"omega_n", KIND_PARAM, 22}, /* vr 82 */
    {"K_r", KIND_PARAM, 23}, /* vr 83 */
    {"Q_r", KIND_PARAM, 24}, /* vr 84 */
    {"K_I", KIND_PARAM, 25}, /* vr 85 */
    {NULL, KIND_PARAM, 0}, /* vr 86: use_exact_feedforward (Int32) */
    {"alpha", KIND_PARAM, 27}, /* vr 87 */
    {"cone_angle", KIND_PARAM, 28}, /* vr 88 */
    {NULL, KIND_PARAM, 0}, /* vr 89: use_recovery (Int32) */
    {NULL, KIND_PARAM, 0}, /* vr 90: attitude_source (Int32) */
    {NULL, KIND_PARAM, 0}, /* vr 91: controller_variant (Int32) */
    {"att_bandwidth", KIND_PARAM, 45}, /* vr 92 */
    {"att_damping", KIND_PARAM, 46}, /* vr 93 */
    {"flip_braking", KIND_PARAM, 47}, /* vr 94 */
    {"flip_tilt_gain", KIND_PARAM, 48}, /* vr 95 */
    {"flip_rate_gain", KIND_PARAM, 49}, /* vr 96 */
    {"flip_lead_time", KIND_PARAM, 50}, /* vr 97 */
    {"flip_thrust_gain", KIND_PARAM, 51}, /* vr 98 */
    {"lag_response_time", KIND_PARAM, 52}, /* vr 99 */
    {"flip_lag_lead", KIND_PARAM, 53}, /* vr 100 */
    {"handover_tilt", KIND_PARAM, 54}, /* vr 101 */
    {"handover_rate", KIND_PARAM, 55}, /* vr 102 */
    {"handover_vz", KIND_PARAM, 56}, /* vr 103 */
};
/* Int32 variables by value reference */
static const VarInfo INT_VARS[FMU_MAX1(N_INT_VARS)] = {
    {NULL, KIND_PARAM, 0}, /* vr 0: time (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 1: p_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 2: p_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 3: p_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 4: v_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 5: v_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 6: v_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 7: sigma_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 8: sigma_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 9: sigma_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 10: omega_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 11: omega_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 12: omega_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 13: F_act_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 14: F_act_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 15: F_act_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 16: F_act_4 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 17: p_d_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 18: p_d_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 19: p_d_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 20: v_d_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 21: v_d_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 22: v_d_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 23: a_d_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 24: a_d_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 25: a_d_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 26: sigma_hat_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 27: sigma_hat_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 28: sigma_hat_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 29: omega_hat_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 30: omega_hat_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 31: omega_hat_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 32: d_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 33: d_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 34: d_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 35: tau_d_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 36: tau_d_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 37: tau_d_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 38: F_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 39: F_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 40: F_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 41: F_4 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 42: f_B (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 43: tau_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 44: tau_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 45: tau_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 46: d_hat_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 47: d_hat_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 48: d_hat_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 49: tau_d_hat_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 50: tau_d_hat_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 51: tau_d_hat_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 52: sigma_c_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 53: sigma_c_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 54: sigma_c_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 55: phi (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 56: recovery (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 57: tau_act_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 58: tau_act_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 59: tau_act_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 60: m (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 61: d (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 62: c (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 63: r (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 64: J_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 65: J_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 66: J_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 67: g (Float64) */
    {"use_motor_limits", KIND_PARAM, 8}, /* vr 68 */
    {NULL, KIND_PARAM, 0}, /* vr 69: tau_motor (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 70: drag_xy (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 71: drag_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 72: mass_error (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 73: inertia_error (Float64) */
    {"n_substeps", KIND_PARAM, 14}, /* vr 74 */
    {NULL, KIND_PARAM, 0}, /* vr 75: L (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 76: L_r (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 77: K_p (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 78: K_d (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 79: lambda_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 80: lambda_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 81: zeta (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 82: omega_n (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 83: K_r (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 84: Q_r (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 85: K_I (Float64) */
    {"use_exact_feedforward", KIND_PARAM, 26}, /* vr 86 */
    {NULL, KIND_PARAM, 0}, /* vr 87: alpha (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 88: cone_angle (Float64) */
    {"use_recovery", KIND_PARAM, 29}, /* vr 89 */
    {"attitude_source", KIND_PARAM, 30}, /* vr 90 */
    {"controller_variant", KIND_PARAM, 44}, /* vr 91 */
    {NULL, KIND_PARAM, 0}, /* vr 92: att_bandwidth (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 93: att_damping (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 94: flip_braking (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 95: flip_tilt_gain (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 96: flip_rate_gain (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 97: flip_lead_time (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 98: flip_thrust_gain (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 99: lag_response_time (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 100: flip_lag_lead (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 101: handover_tilt (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 102: handover_rate (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 103: handover_vz (Float64) */
};
static const char *const P_NAMES[MODEL_NP] = {"m", "d", "c", "r", "J_1", "J_2", "J_3", "g", "use_motor_limits", "tau_motor", "drag_xy", "drag_z", "mass_error", "inertia_error", "n_substeps", "L", "L_r", "K_p", "K_d", "lambda_1", "lambda_2", "zeta", "omega_n", "K_r", "Q_r", "K_I", "use_exact_feedforward", "alpha", "cone_angle", "use_recovery", "attitude_source", "sensor_attitude_std", "sensor_attitude_rate", "sensor_gyro_std", "sensor_shadow_threshold", "sensor_shadow_probability", "ekf_omega_dot_std", "ekf_P0_sigma_std", "ekf_P0_omega_std", "gyro_bias", "attitude_latency", "ekf_gyro_bias", "ekf_latency_compensation", "ekf_P0_bias_std", "controller_variant", "att_bandwidth", "att_damping", "flip_braking", "flip_tilt_gain", "flip_rate_gain", "flip_lead_time", "flip_thrust_gain", "lag_response_time", "flip_lag_lead", "handover_tilt", "handover_rate", "handover_vz"};
static const double P_DEFAULT[MODEL_NP] = {0.429, 0.1785, 0.03, 3.82, 0.004238, 0.004986, 0.008804, 9.81, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 10.0, 10.0, 4.0, 3.0, 2.5, 2.5, 1.0, 10.0, 5.0, 2.0, 0.003, 1.0, 0.1, 30.0, 1.0, 0.0, 0.017453292519943295, 100.0, 0.01, 0.9, 0.5, 5.0, 0.01, 0.02, 0.0, 0.0, 0.0, 1.0, 0.02, 0.0, 20.0, 0.9, 0.7, 40.0, 160.0, 0.1, 50.0, 0.005, 1.0, 5.0, 1.0, 0.2};
static const Bound P_BOUNDS[MODEL_NP] = {
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < m */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < d */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= c */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < r */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < J_1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < J_2 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < J_3 */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= g */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= use_motor_limits <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= tau_motor <= 1 */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= drag_xy */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= drag_z */
    {1, 1, 1, 0, -1.0, 1.0}, /* -1 < mass_error <= 1 */
    {1, 1, 1, 0, -1.0, 1.0}, /* -1 < inertia_error <= 1 */
    {1, 0, 1, 0, 1.0, 10000.0}, /* 1 <= n_substeps <= 10000 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < L */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < L_r */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < K_p */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < K_d */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lambda_1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lambda_2 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < zeta */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < omega_n */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < K_r */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < Q_r */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < K_I */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= use_exact_feedforward <= 1 */
    {1, 1, 1, 1, 0.0, 1.0}, /* 0 < alpha < 1 */
    {1, 1, 1, 1, 0.0, 180.0}, /* 0 < cone_angle < 180 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= use_recovery <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= attitude_source <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < sensor_attitude_std */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < sensor_attitude_rate */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < sensor_gyro_std */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= sensor_shadow_threshold <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= sensor_shadow_probability <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < ekf_omega_dot_std */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < ekf_P0_sigma_std */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < ekf_P0_omega_std */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= gyro_bias */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= attitude_latency <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= ekf_gyro_bias <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= ekf_latency_compensation <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < ekf_P0_bias_std */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= controller_variant <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < att_bandwidth */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < att_damping */
    {1, 1, 1, 0, 0.0, 1.0}, /* 0 < flip_braking <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < flip_tilt_gain */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < flip_rate_gain */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= flip_lead_time <= 1 */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= flip_thrust_gain */
    {1, 1, 1, 0, 0.0, 1.0}, /* 0 < lag_response_time <= 1 */
    {1, 0, 1, 0, 0.0, 10.0}, /* 0 <= flip_lag_lead <= 10 */
    {1, 1, 1, 0, 0.0, 45.0}, /* 0 < handover_tilt <= 45 */
    {1, 1, 1, 0, 0.0, 10.0}, /* 0 < handover_rate <= 10 */
    {1, 0, 1, 0, 0.0, 5.0}, /* 0 <= handover_vz <= 5 */
};
static const double X_START[MODEL_NX] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const double U_START[FMU_MAX1(MODEL_NU)] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const double Z_START[FMU_MAX1(MODEL_NZ)] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
static const char *const STATE_NAMES[MODEL_NX] = {"p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3", "omega_1", "omega_2", "omega_3", "F_act_1", "F_act_2", "F_act_3", "F_act_4"};
static const char *const DERIVATIVE_NAMES[MODEL_NX] = {"der(p_x)", "der(p_y)", "der(p_z)", "der(v_x)", "der(v_y)", "der(v_z)", "der(sigma_1)", "der(sigma_2)", "der(sigma_3)", "der(omega_1)", "der(omega_2)", "der(omega_3)", "der(F_act_1)", "der(F_act_2)", "der(F_act_3)", "der(F_act_4)"};
static const char *const OUTPUT_NAMES[FMU_MAX1(MODEL_NY)] = {"F_1", "F_2", "F_3", "F_4", "f_B", "tau_1", "tau_2", "tau_3", "d_hat_x", "d_hat_y", "d_hat_z", "tau_d_hat_1", "tau_d_hat_2", "tau_d_hat_3", "sigma_c_1", "sigma_c_2", "sigma_c_3", "phi", "recovery", "tau_act_1", "tau_act_2", "tau_act_3"};
static const char *const Z_NAMES[FMU_MAX1(MODEL_NZ)] = {"z_d_x", "z_d_y", "z_d_z", "z_tau_1", "z_tau_2", "z_tau_3", "sigma_c_1", "sigma_c_2", "sigma_c_3", "sigma_c_dot_1", "sigma_c_dot_2", "sigma_c_dot_3", "int_sigma_e_1", "int_sigma_e_2", "int_sigma_e_3", "delta_omega_0_1", "delta_omega_0_2", "delta_omega_0_3", "F_hat_1", "F_hat_2", "F_hat_3", "F_hat_4", "heading", "recovery_latch", "initialised"};
static const char *const LOG_CATEGORY_NAMES[N_LOG_CATEGORIES] = {"logStatusError", "logStatusWarning"};
/* the status a message of each category carries */
static const FmuStatus LOG_CATEGORY_STATUS[N_LOG_CATEGORIES] = {FMU_ERROR, FMU_WARNING};
/* 1: a continuous state the FMU reinitialises at events (reinit = true) */
static const unsigned char X_REINIT[MODEL_NX] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

#endif
