/* QuadrotorPlant: variable tables rendered by codegen from model/ (do not edit).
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
    {"der(p_x)", KIND_DERIV, 0}, /* vr 17 */
    {"der(p_y)", KIND_DERIV, 1}, /* vr 18 */
    {"der(p_z)", KIND_DERIV, 2}, /* vr 19 */
    {"der(v_x)", KIND_DERIV, 3}, /* vr 20 */
    {"der(v_y)", KIND_DERIV, 4}, /* vr 21 */
    {"der(v_z)", KIND_DERIV, 5}, /* vr 22 */
    {"der(sigma_1)", KIND_DERIV, 6}, /* vr 23 */
    {"der(sigma_2)", KIND_DERIV, 7}, /* vr 24 */
    {"der(sigma_3)", KIND_DERIV, 8}, /* vr 25 */
    {"der(omega_1)", KIND_DERIV, 9}, /* vr 26 */
    {"der(omega_2)", KIND_DERIV, 10}, /* vr 27 */
    {"der(omega_3)", KIND_DERIV, 11}, /* vr 28 */
    {"der(F_act_1)", KIND_DERIV, 12}, /* vr 29 */
    {"der(F_act_2)", KIND_DERIV, 13}, /* vr 30 */
    {"der(F_act_3)", KIND_DERIV, 14}, /* vr 31 */
    {"der(F_act_4)", KIND_DERIV, 15}, /* vr 32 */
    {"F_1", KIND_INPUT, 0}, /* vr 33 */
    {"F_2", KIND_INPUT, 1}, /* vr 34 */
    {"F_3", KIND_INPUT, 2}, /* vr 35 */
    {"F_4", KIND_INPUT, 3}, /* vr 36 */
    {"d_x", KIND_INPUT, 4}, /* vr 37 */
    {"d_y", KIND_INPUT, 5}, /* vr 38 */
    {"d_z", KIND_INPUT, 6}, /* vr 39 */
    {"tau_d_1", KIND_INPUT, 7}, /* vr 40 */
    {"tau_d_2", KIND_INPUT, 8}, /* vr 41 */
    {"tau_d_3", KIND_INPUT, 9}, /* vr 42 */
    {"m", KIND_PARAM, 0}, /* vr 43 */
    {"d", KIND_PARAM, 1}, /* vr 44 */
    {"c", KIND_PARAM, 2}, /* vr 45 */
    {"r", KIND_PARAM, 3}, /* vr 46 */
    {"J_1", KIND_PARAM, 4}, /* vr 47 */
    {"J_2", KIND_PARAM, 5}, /* vr 48 */
    {"J_3", KIND_PARAM, 6}, /* vr 49 */
    {"g", KIND_PARAM, 7}, /* vr 50 */
    {NULL, KIND_PARAM, 0}, /* vr 51: use_motor_limits (Int32) */
    {"tau_motor", KIND_PARAM, 9}, /* vr 52 */
    {"drag_xy", KIND_PARAM, 10}, /* vr 53 */
    {"drag_z", KIND_PARAM, 11}, /* vr 54 */
    {"mass_error", KIND_PARAM, 12}, /* vr 55 */
    {"inertia_error", KIND_PARAM, 13}, /* vr 56 */
    {NULL, KIND_PARAM, 0}, /* vr 57: n_substeps (Int32) */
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
    {NULL, KIND_PARAM, 0}, /* vr 17: der(p_x) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 18: der(p_y) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 19: der(p_z) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 20: der(v_x) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 21: der(v_y) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 22: der(v_z) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 23: der(sigma_1) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 24: der(sigma_2) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 25: der(sigma_3) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 26: der(omega_1) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 27: der(omega_2) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 28: der(omega_3) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 29: der(F_act_1) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 30: der(F_act_2) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 31: der(F_act_3) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 32: der(F_act_4) (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 33: F_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 34: F_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 35: F_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 36: F_4 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 37: d_x (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 38: d_y (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 39: d_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 40: tau_d_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 41: tau_d_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 42: tau_d_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 43: m (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 44: d (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 45: c (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 46: r (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 47: J_1 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 48: J_2 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 49: J_3 (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 50: g (Float64) */
    {"use_motor_limits", KIND_PARAM, 8}, /* vr 51 */
    {NULL, KIND_PARAM, 0}, /* vr 52: tau_motor (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 53: drag_xy (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 54: drag_z (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 55: mass_error (Float64) */
    {NULL, KIND_PARAM, 0}, /* vr 56: inertia_error (Float64) */
    {"n_substeps", KIND_PARAM, 14}, /* vr 57 */
};
static const char *const P_NAMES[MODEL_NP] = {"m", "d", "c", "r", "J_1", "J_2", "J_3", "g", "use_motor_limits", "tau_motor", "drag_xy", "drag_z", "mass_error", "inertia_error", "n_substeps", "L", "L_r", "K_p", "K_d", "lambda_1", "lambda_2", "zeta", "omega_n", "K_r", "Q_r", "K_I", "use_exact_feedforward", "alpha", "cone_angle", "use_recovery", "attitude_source", "sensor_attitude_std", "sensor_attitude_rate", "sensor_gyro_std", "sensor_shadow_threshold", "sensor_shadow_probability", "ekf_omega_dot_std", "ekf_P0_sigma_std", "ekf_P0_omega_std", "gyro_bias", "attitude_latency", "ekf_gyro_bias", "ekf_latency_compensation", "ekf_P0_bias_std", "controller_variant", "att_bandwidth", "att_damping", "flip_braking", "flip_tilt_gain", "flip_rate_gain", "flip_lead_time", "flip_thrust_gain", "lag_response_time", "flip_lag_lead", "handover_tilt", "handover_rate", "handover_vz", "baseline_allocation", "baseline_ndo", "baseline_heading", "lee_k_x", "lee_k_v", "lee_k_R", "lee_k_Omega", "px4_pos_p_xy", "px4_pos_p_z", "px4_vel_p_xy", "px4_vel_i_xy", "px4_vel_d_xy", "px4_vel_p_z", "px4_vel_i_z", "px4_vel_d_z", "px4_vel_max_xy", "px4_vel_max_up", "px4_vel_max_down", "px4_veld_cutoff", "px4_tilt_max", "px4_thr_min", "px4_thr_max", "px4_att_p_rp", "px4_att_p_yaw", "px4_yaw_weight", "px4_rate_max_rp", "px4_rate_max_yaw", "px4_rate_p_rp", "px4_rate_i_rp", "px4_rate_d_rp", "px4_rate_ff_rp", "px4_rate_int_lim_rp", "px4_rate_p_yaw", "px4_rate_i_yaw", "px4_rate_d_yaw", "px4_rate_ff_yaw", "px4_rate_int_lim_yaw", "px4_dgyro_cutoff"};
static const double P_DEFAULT[MODEL_NP] = {0.429, 0.1785, 0.03, 3.82, 0.004238, 0.004986, 0.008804, 9.81, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 10.0, 10.0, 4.0, 3.0, 2.5, 2.5, 1.0, 10.0, 5.0, 2.0, 0.003, 1.0, 0.1, 30.0, 1.0, 0.0, 0.017453292519943295, 100.0, 0.01, 0.9, 0.5, 5.0, 0.01, 0.02, 0.0, 0.0, 0.0, 1.0, 0.02, 0.0, 20.0, 0.9, 0.7, 40.0, 160.0, 0.1, 50.0, 0.005, 1.0, 5.0, 1.0, 0.2, 1.0, 0.0, 0.0, 4.29, 3.2175000000000002, 1.9944, 0.179496, 0.95, 1.0, 1.8, 0.4, 0.2, 4.0, 2.0, 0.0, 12.0, 3.0, 1.5, 5.0, 45.0, 0.12, 1.0, 6.5, 2.8, 0.4, 220.0, 200.0, 0.15, 0.2, 0.003, 0.0, 0.3, 0.2, 0.1, 0.0, 0.0, 0.3, 30.0};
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
    {1, 0, 1, 0, 0.0, 3.0}, /* 0 <= controller_variant <= 3 */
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
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= baseline_allocation <= 1 */
    {1, 0, 1, 0, 0.0, 1.0}, /* 0 <= baseline_ndo <= 1 */
    {1, 0, 1, 0, -180.0, 180.0}, /* -180 <= baseline_heading <= 180 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lee_k_x */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lee_k_v */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lee_k_R */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < lee_k_Omega */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_pos_p_xy */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_pos_p_z */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_vel_p_xy */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_vel_i_xy */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_vel_d_xy */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_vel_p_z */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_vel_i_z */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_vel_d_z */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_vel_max_xy */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_vel_max_up */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_vel_max_down */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_veld_cutoff */
    {1, 1, 1, 0, 0.0, 89.0}, /* 0 < px4_tilt_max <= 89 */
    {1, 1, 1, 0, 0.0, 1.0}, /* 0 < px4_thr_min <= 1 */
    {1, 1, 1, 0, 0.0, 1.0}, /* 0 < px4_thr_max <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_att_p_rp */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_att_p_yaw */
    {1, 1, 1, 0, 0.0, 1.0}, /* 0 < px4_yaw_weight <= 1 */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_rate_max_rp */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_rate_max_yaw */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_rate_p_rp */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_i_rp */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_d_rp */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_ff_rp */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_int_lim_rp */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_rate_p_yaw */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_i_yaw */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_d_yaw */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_ff_yaw */
    {1, 0, 0, 0, 0.0, 0.0}, /* 0 <= px4_rate_int_lim_yaw */
    {1, 1, 0, 0, 0.0, 0.0}, /* 0 < px4_dgyro_cutoff */
};
static const double X_START[MODEL_NX] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const double U_START[FMU_MAX1(MODEL_NU)] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const double Z_START[FMU_MAX1(MODEL_NZ)] = {0.0};
static const char *const STATE_NAMES[MODEL_NX] = {"p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3", "omega_1", "omega_2", "omega_3", "F_act_1", "F_act_2", "F_act_3", "F_act_4"};
static const char *const DERIVATIVE_NAMES[MODEL_NX] = {"der(p_x)", "der(p_y)", "der(p_z)", "der(v_x)", "der(v_y)", "der(v_z)", "der(sigma_1)", "der(sigma_2)", "der(sigma_3)", "der(omega_1)", "der(omega_2)", "der(omega_3)", "der(F_act_1)", "der(F_act_2)", "der(F_act_3)", "der(F_act_4)"};
static const char *const OUTPUT_NAMES[FMU_MAX1(MODEL_NY)] = {""};
static const char *const Z_NAMES[FMU_MAX1(MODEL_NZ)] = {""};
static const char *const LOG_CATEGORY_NAMES[N_LOG_CATEGORIES] = {"logStatusError", "logStatusWarning", "logEvents"};
/* the status a message of each category carries */
static const FmuStatus LOG_CATEGORY_STATUS[N_LOG_CATEGORIES] = {FMU_ERROR, FMU_WARNING, FMU_OK};
/* 1: a continuous state the FMU reinitialises at events (reinit = true) */
static const unsigned char X_REINIT[MODEL_NX] = {0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0};

#endif
