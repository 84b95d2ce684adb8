/* Quadrotor: variable tables rendered by codegen from model/ (do not edit).
 * Included by fmu.c only. */
#ifndef MRPQUAD_TABLES_H
#define MRPQUAD_TABLES_H

/* Real variables by value reference */
static const VarInfo REAL_VARS[FMU_MAX1(N_REAL_VARS)] = {
    {"p_x", KIND_STATE, 0}, /* vr 0 */
    {"p_y", KIND_STATE, 1}, /* vr 1 */
    {"p_z", KIND_STATE, 2}, /* vr 2 */
    {"v_x", KIND_STATE, 3}, /* vr 3 */
    {"v_y", KIND_STATE, 4}, /* vr 4 */
    {"v_z", KIND_STATE, 5}, /* vr 5 */
    {"sigma_1", KIND_STATE, 6}, /* vr 6 */
    {"sigma_2", KIND_STATE, 7}, /* vr 7 */
    {"sigma_3", KIND_STATE, 8}, /* vr 8 */
    {"omega_1", KIND_STATE, 9}, /* vr 9 */
    {"omega_2", KIND_STATE, 10}, /* vr 10 */
    {"omega_3", KIND_STATE, 11}, /* vr 11 */
    {"F_act_1", KIND_STATE, 12}, /* vr 12 */
    {"F_act_2", KIND_STATE, 13}, /* vr 13 */
    {"F_act_3", KIND_STATE, 14}, /* vr 14 */
    {"F_act_4", KIND_STATE, 15}, /* vr 15 */
    {"p_d_x", KIND_INPUT, 0}, /* vr 16 */
    {"p_d_y", KIND_INPUT, 1}, /* vr 17 */
    {"p_d_z", KIND_INPUT, 2}, /* vr 18 */
    {"v_d_x", KIND_INPUT, 3}, /* vr 19 */
    {"v_d_y", KIND_INPUT, 4}, /* vr 20 */
    {"v_d_z", KIND_INPUT, 5}, /* vr 21 */
    {"a_d_x", KIND_INPUT, 6}, /* vr 22 */
    {"a_d_y", KIND_INPUT, 7}, /* vr 23 */
    {"a_d_z", KIND_INPUT, 8}, /* vr 24 */
    {"j_d_x", KIND_INPUT, 9}, /* vr 25 */
    {"j_d_y", KIND_INPUT, 10}, /* vr 26 */
    {"j_d_z", KIND_INPUT, 11}, /* vr 27 */
    {"s_d_x", KIND_INPUT, 12}, /* vr 28 */
    {"s_d_y", KIND_INPUT, 13}, /* vr 29 */
    {"s_d_z", KIND_INPUT, 14}, /* vr 30 */
    {"sigma_hat_1", KIND_INPUT, 15}, /* vr 31 */
    {"sigma_hat_2", KIND_INPUT, 16}, /* vr 32 */
    {"sigma_hat_3", KIND_INPUT, 17}, /* vr 33 */
    {"omega_hat_1", KIND_INPUT, 18}, /* vr 34 */
    {"omega_hat_2", KIND_INPUT, 19}, /* vr 35 */
    {"omega_hat_3", KIND_INPUT, 20}, /* vr 36 */
    {"d_x", KIND_INPUT, 21}, /* vr 37 */
    {"d_y", KIND_INPUT, 22}, /* vr 38 */
    {"d_z", KIND_INPUT, 23}, /* vr 39 */
    {"tau_d_1", KIND_INPUT, 24}, /* vr 40 */
    {"tau_d_2", KIND_INPUT, 25}, /* vr 41 */
    {"tau_d_3", KIND_INPUT, 26}, /* vr 42 */
    {"F_1", KIND_OUTPUT, 0}, /* vr 43 */
    {"F_2", KIND_OUTPUT, 1}, /* vr 44 */
    {"F_3", KIND_OUTPUT, 2}, /* vr 45 */
    {"F_4", KIND_OUTPUT, 3}, /* vr 46 */
    {"f_B", KIND_OUTPUT, 4}, /* vr 47 */
    {"tau_1", KIND_OUTPUT, 5}, /* vr 48 */
    {"tau_2", KIND_OUTPUT, 6}, /* vr 49 */
    {"tau_3", KIND_OUTPUT, 7}, /* vr 50 */
    {"d_hat_x", KIND_OUTPUT, 8}, /* vr 51 */
    {"d_hat_y", KIND_OUTPUT, 9}, /* vr 52 */
    {"d_hat_z", KIND_OUTPUT, 10}, /* vr 53 */
    {"tau_d_hat_1", KIND_OUTPUT, 11}, /* vr 54 */
    {"tau_d_hat_2", KIND_OUTPUT, 12}, /* vr 55 */
    {"tau_d_hat_3", KIND_OUTPUT, 13}, /* vr 56 */
    {"sigma_c_1", KIND_OUTPUT, 14}, /* vr 57 */
    {"sigma_c_2", KIND_OUTPUT, 15}, /* vr 58 */
    {"sigma_c_3", KIND_OUTPUT, 16}, /* vr 59 */
    {"phi", KIND_OUTPUT, 17}, /* vr 60 */
    {"recovery", KIND_OUTPUT, 18}, /* vr 61 */
    {"tau_act_1", KIND_OUTPUT, 19}, /* vr 62 */
    {"tau_act_2", KIND_OUTPUT, 20}, /* vr 63 */
    {"tau_act_3", KIND_OUTPUT, 21}, /* vr 64 */
    {"m", KIND_PARAM, 0}, /* vr 65 */
    {"d", KIND_PARAM, 1}, /* vr 66 */
    {"c", KIND_PARAM, 2}, /* vr 67 */
    {"r", KIND_PARAM, 3}, /* vr 68 */
    {"J_1", KIND_PARAM, 4}, /* vr 69 */
    {"J_2", KIND_PARAM, 5}, /* vr 70 */
    {"J_3", KIND_PARAM, 6}, /* vr 71 */
    {"g", KIND_PARAM, 7}, /* vr 72 */
    {"tau_motor", KIND_PARAM, 9}, /* vr 73 */
    {"drag_xy", KIND_PARAM, 10}, /* vr 74 */
    {"drag_z", KIND_PARAM, 11}, /* vr 75 */
    {"mass_error", KIND_PARAM, 12}, /* vr 76 */
    {"inertia_error", KIND_PARAM, 13}, /* vr 77 */
    {"L", KIND_PARAM, 15}, /* vr 78 */
    {"L_r", KIND_PARAM, 16}, /* vr 79 */
    {"K_p", KIND_PARAM, 17}, /* vr 80 */
    {"K_d", KIND_PARAM, 18}, /* vr 81 */
    {"lambda_1", KIND_PARAM, 19}, /* vr 82 */
    {"lambda_2", KIND_PARAM, 20}, /* vr 83 */
    {"zeta", KIND_PARAM, 21}, /* vr 84 */
    {"omega_n", KIND_PARAM, 22}, /* vr 85 */
    {"K_r", KIND_PARAM, 23}, /* vr 86 */
    {"Q_r", KIND_PARAM, 24}, /* vr 87 */
    {"K_I", KIND_PARAM, 25}, /* vr 88 */
    {"alpha", KIND_PARAM, 27}, /* vr 89 */
    {"cone_angle", KIND_PARAM, 28}, /* vr 90 */
    {"att_bandwidth", KIND_PARAM, 45}, /* vr 91 */
    {"att_damping", KIND_PARAM, 46}, /* vr 92 */
    {"flip_braking", KIND_PARAM, 47}, /* vr 93 */
    {"flip_tilt_gain", KIND_PARAM, 48}, /* vr 94 */
    {"flip_rate_gain", KIND_PARAM, 49}, /* vr 95 */
    {"flip_lead_time", KIND_PARAM, 50}, /* vr 96 */
    {"flip_thrust_gain", KIND_PARAM, 51}, /* vr 97 */
    {"lag_response_time", KIND_PARAM, 52}, /* vr 98 */
    {"flip_lag_lead", KIND_PARAM, 53}, /* vr 99 */
    {"handover_tilt", KIND_PARAM, 54}, /* vr 100 */
    {"handover_rate", KIND_PARAM, 55}, /* vr 101 */
    {"handover_vz", KIND_PARAM, 56}, /* vr 102 */
    {"baseline_heading", KIND_PARAM, 59}, /* vr 103 */
    {"lee_k_x", KIND_PARAM, 60}, /* vr 104 */
    {"lee_k_v", KIND_PARAM, 61}, /* vr 105 */
    {"lee_k_R", KIND_PARAM, 62}, /* vr 106 */
    {"lee_k_Omega", KIND_PARAM, 63}, /* vr 107 */
    {"px4_pos_p_xy", KIND_PARAM, 64}, /* vr 108 */
    {"px4_pos_p_z", KIND_PARAM, 65}, /* vr 109 */
    {"px4_vel_p_xy", KIND_PARAM, 66}, /* vr 110 */
    {"px4_vel_i_xy", KIND_PARAM, 67}, /* vr 111 */
    {"px4_vel_d_xy", KIND_PARAM, 68}, /* vr 112 */
    {"px4_vel_p_z", KIND_PARAM, 69}, /* vr 113 */
    {"px4_vel_i_z", KIND_PARAM, 70}, /* vr 114 */
    {"px4_vel_d_z", KIND_PARAM, 71}, /* vr 115 */
    {"px4_vel_max_xy", KIND_PARAM, 72}, /* vr 116 */
    {"px4_vel_max_up", KIND_PARAM, 73}, /* vr 117 */
    {"px4_vel_max_down", KIND_PARAM, 74}, /* vr 118 */
    {"px4_veld_cutoff", KIND_PARAM, 75}, /* vr 119 */
    {"px4_tilt_max", KIND_PARAM, 76}, /* vr 120 */
    {"px4_thr_min", KIND_PARAM, 77}, /* vr 121 */
    {"px4_thr_max", KIND_PARAM, 78}, /* vr 122 */
    {"px4_att_p_rp", KIND_PARAM, 79}, /* vr 123 */
    {"px4_att_p_yaw", KIND_PARAM, 80}, /* vr 124 */
    {"px4_yaw_weight", KIND_PARAM, 81}, /* vr 125 */
    {"px4_rate_max_rp", KIND_PARAM, 82}, /* vr 126 */
    {"px4_rate_max_yaw", KIND_PARAM, 83}, /* vr 127 */
    {"px4_rate_p_rp", KIND_PARAM, 84}, /* vr 128 */
    {"px4_rate_i_rp", KIND_PARAM, 85}, /* vr 129 */
    {"px4_rate_d_rp", KIND_PARAM, 86}, /* vr 130 */
    {"px4_rate_ff_rp", KIND_PARAM, 87}, /* vr 131 */
    {"px4_rate_int_lim_rp", KIND_PARAM, 88}, /* vr 132 */
    {"px4_rate_p_yaw", KIND_PARAM, 89}, /* vr 133 */
    {"px4_rate_i_yaw", KIND_PARAM, 90}, /* vr 134 */
    {"px4_rate_d_yaw", KIND_PARAM, 91}, /* vr 135 */
    {"px4_rate_ff_yaw", KIND_PARAM, 92}, /* vr 136 */
    {"px4_rate_int_lim_yaw", KIND_PARAM, 93}, /* vr 137 */
    {"px4_dgyro_cutoff", KIND_PARAM, 94}, /* vr 138 */
};
/* Integer variables by value reference */
static const VarInfo INT_VARS[FMU_MAX1(N_INT_VARS)] = {
    {"use_motor_limits", KIND_PARAM, 8}, /* vr 0 */
    {"n_substeps", KIND_PARAM, 14}, /* vr 1 */
    {"use_exact_feedforward", KIND_PARAM, 26}, /* vr 2 */
    {"use_recovery", KIND_PARAM, 29}, /* vr 3 */
    {"attitude_source", KIND_PARAM, 30}, /* vr 4 */
    {"controller_variant", KIND_PARAM, 44}, /* vr 5 */
    {"baseline_allocation", KIND_PARAM, 57}, /* vr 6 */
    {"baseline_ndo", KIND_PARAM, 58}, /* vr 7 */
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
static const double U_START[FMU_MAX1(MODEL_NU)] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const double Z_START[FMU_MAX1(MODEL_NZ)] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
static const char *const STATE_NAMES[MODEL_NX] = {"p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3", "omega_1", "omega_2", "omega_3", "F_act_1", "F_act_2", "F_act_3", "F_act_4"};
static const char *const DERIVATIVE_NAMES[MODEL_NX] = {"der(p_x)", "der(p_y)", "der(p_z)", "der(v_x)", "der(v_y)", "der(v_z)", "der(sigma_1)", "der(sigma_2)", "der(sigma_3)", "der(omega_1)", "der(omega_2)", "der(omega_3)", "der(F_act_1)", "der(F_act_2)", "der(F_act_3)", "der(F_act_4)"};
static const char *const OUTPUT_NAMES[FMU_MAX1(MODEL_NY)] = {"F_1", "F_2", "F_3", "F_4", "f_B", "tau_1", "tau_2", "tau_3", "d_hat_x", "d_hat_y", "d_hat_z", "tau_d_hat_1", "tau_d_hat_2", "tau_d_hat_3", "sigma_c_1", "sigma_c_2", "sigma_c_3", "phi", "recovery", "tau_act_1", "tau_act_2", "tau_act_3"};
static const char *const Z_NAMES[FMU_MAX1(MODEL_NZ)] = {"z_d_x", "z_d_y", "z_d_z", "z_tau_1", "z_tau_2", "z_tau_3", "sigma_c_1", "sigma_c_2", "sigma_c_3", "sigma_c_dot_1", "sigma_c_dot_2", "sigma_c_dot_3", "int_sigma_e_1", "int_sigma_e_2", "int_sigma_e_3", "delta_omega_0_1", "delta_omega_0_2", "delta_omega_0_3", "F_hat_1", "F_hat_2", "F_hat_3", "F_hat_4", "heading", "recovery_latch", "initialised", "px4_vel_int_x", "px4_vel_int_y", "px4_vel_int_z", "px4_rate_int_1", "px4_rate_int_2", "px4_rate_int_3", "px4_omega_lp_1", "px4_omega_lp_2", "px4_omega_lp_3", "px4_v_lp_x", "px4_v_lp_y", "px4_v_lp_z"};
static const char *const LOG_CATEGORY_NAMES[N_LOG_CATEGORIES] = {"logStatusError", "logStatusWarning", "logStatusDiscard"};
/* the status a message of each category carries */
static const FmuStatus LOG_CATEGORY_STATUS[N_LOG_CATEGORIES] = {FMU_ERROR, FMU_WARNING, FMU_DISCARD};
/* 1: a continuous state the FMU reinitialises at events (reinit = true) */
static const unsigned char X_REINIT[MODEL_NX] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

#endif
