/* Quadrotor: configuration rendered by codegen from model/ (do not edit).
 *
 * Read by every translation unit of the FMU: the capability flags say which
 * model hooks exist (codegen/c/fmu.h), the sizes and indices where each
 * variable lives in the instance. */
#ifndef MRPQUAD_CONFIG_H
#define MRPQUAD_CONFIG_H

#define FMI_VERSION 2
#define MODEL_IDENTIFIER Quadrotor
#define MODEL_IDENTIFIER_STRING "Quadrotor"
#define MODEL_GUID "{8fa26089-9149-5ebd-9cbd-125c3de81f95}"

/* capabilities: 1 when the model implements the hooks (codegen/c/fmu.h) */
#define HAS_MODEL_EXCHANGE 0 /* Model Exchange: model_derivatives */
#define HAS_DIRECTIONAL_DERIVATIVES 0 /* exact directional derivatives of x_dot: model_jvp */
#define HAS_ADJOINT_DERIVATIVES 0 /* exact adjoint derivatives of x_dot (FMI 3.0): model_vjp */
#define HAS_PARAMETER_DERIVATIVES 0 /* derivatives of x_dot with respect to the parameters (FMI 3.0): model_jvp_p */
#define HAS_STEP_EVENTS 0 /* step events: model_event_update */
#define HAS_SAMPLED_PART 1 /* a discrete-time part sampled at each communication point: model_sample */
#define HAS_INITIALIZE_HOOK 1 /* checks at the end of initialisation (fmi2/fmi3ExitInitializationMode): model_initialize */

/* sizes of the instance's arrays */
#define MODEL_NX 16
#define MODEL_NU 27
#define MODEL_NP 95
#define MODEL_NY 22
#define MODEL_NZ 37
#define MODEL_NHOLD 10
/* entries of the tables by value reference (tables.h) */
#define N_REAL_VARS 139
#define N_INT_VARS 8
/* communication step assumed for outputs read before the first fmi2DoStep */
#define DEFAULT_STEP 0.001

/* log categories (modelDescription.xml, LogCategories) */
typedef enum {
    LOG_STATUS_ERROR, /* logStatusError */
    LOG_STATUS_WARNING, /* logStatusWarning */
    LOG_STATUS_DISCARD, /* logStatusDiscard */
    N_LOG_CATEGORIES
} LogCategory;

/* index of each parameter in p[] */
#define P_M 0
#define P_D 1
#define P_C 2
#define P_R 3
#define P_J_1 4
#define P_J_2 5
#define P_J_3 6
#define P_G 7
#define P_USE_MOTOR_LIMITS 8
#define P_TAU_MOTOR 9
#define P_DRAG_XY 10
#define P_DRAG_Z 11
#define P_MASS_ERROR 12
#define P_INERTIA_ERROR 13
#define P_N_SUBSTEPS 14
#define P_L 15
#define P_L_R 16
#define P_K_P 17
#define P_K_D 18
#define P_LAMBDA_1 19
#define P_LAMBDA_2 20
#define P_ZETA 21
#define P_OMEGA_N 22
#define P_K_R 23
#define P_Q_R 24
#define P_K_I 25
#define P_USE_EXACT_FEEDFORWARD 26
#define P_ALPHA 27
#define P_CONE_ANGLE 28
#define P_USE_RECOVERY 29
#define P_ATTITUDE_SOURCE 30
#define P_SENSOR_ATTITUDE_STD 31
#define P_SENSOR_ATTITUDE_RATE 32
#define P_SENSOR_GYRO_STD 33
#define P_SENSOR_SHADOW_THRESHOLD 34
#define P_SENSOR_SHADOW_PROBABILITY 35
#define P_EKF_OMEGA_DOT_STD 36
#define P_EKF_P0_SIGMA_STD 37
#define P_EKF_P0_OMEGA_STD 38
#define P_GYRO_BIAS 39
#define P_ATTITUDE_LATENCY 40
#define P_EKF_GYRO_BIAS 41
#define P_EKF_LATENCY_COMPENSATION 42
#define P_EKF_P0_BIAS_STD 43
#define P_CONTROLLER_VARIANT 44
#define P_ATT_BANDWIDTH 45
#define P_ATT_DAMPING 46
#define P_FLIP_BRAKING 47
#define P_FLIP_TILT_GAIN 48
#define P_FLIP_RATE_GAIN 49
#define P_FLIP_LEAD_TIME 50
#define P_FLIP_THRUST_GAIN 51
#define P_LAG_RESPONSE_TIME 52
#define P_FLIP_LAG_LEAD 53
#define P_HANDOVER_TILT 54
#define P_HANDOVER_RATE 55
#define P_HANDOVER_VZ 56
#define P_BASELINE_ALLOCATION 57
#define P_BASELINE_NDO 58
#define P_BASELINE_HEADING 59
#define P_LEE_K_X 60
#define P_LEE_K_V 61
#define P_LEE_K_R 62
#define P_LEE_K_OMEGA 63
#define P_PX4_POS_P_XY 64
#define P_PX4_POS_P_Z 65
#define P_PX4_VEL_P_XY 66
#define P_PX4_VEL_I_XY 67
#define P_PX4_VEL_D_XY 68
#define P_PX4_VEL_P_Z 69
#define P_PX4_VEL_I_Z 70
#define P_PX4_VEL_D_Z 71
#define P_PX4_VEL_MAX_XY 72
#define P_PX4_VEL_MAX_UP 73
#define P_PX4_VEL_MAX_DOWN 74
#define P_PX4_VELD_CUTOFF 75
#define P_PX4_TILT_MAX 76
#define P_PX4_THR_MIN 77
#define P_PX4_THR_MAX 78
#define P_PX4_ATT_P_RP 79
#define P_PX4_ATT_P_YAW 80
#define P_PX4_YAW_WEIGHT 81
#define P_PX4_RATE_MAX_RP 82
#define P_PX4_RATE_MAX_YAW 83
#define P_PX4_RATE_P_RP 84
#define P_PX4_RATE_I_RP 85
#define P_PX4_RATE_D_RP 86
#define P_PX4_RATE_FF_RP 87
#define P_PX4_RATE_INT_LIM_RP 88
#define P_PX4_RATE_P_YAW 89
#define P_PX4_RATE_I_YAW 90
#define P_PX4_RATE_D_YAW 91
#define P_PX4_RATE_FF_YAW 92
#define P_PX4_RATE_INT_LIM_YAW 93
#define P_PX4_DGYRO_CUTOFF 94
/* index of each state in x[] */
#define X_P_X 0
#define X_P_Y 1
#define X_P_Z 2
#define X_V_X 3
#define X_V_Y 4
#define X_V_Z 5
#define X_SIGMA_1 6
#define X_SIGMA_2 7
#define X_SIGMA_3 8
#define X_OMEGA_1 9
#define X_OMEGA_2 10
#define X_OMEGA_3 11
#define X_F_ACT_1 12
#define X_F_ACT_2 13
#define X_F_ACT_3 14
#define X_F_ACT_4 15
/* index of each input in u[] */
#define U_P_D_X 0
#define U_P_D_Y 1
#define U_P_D_Z 2
#define U_V_D_X 3
#define U_V_D_Y 4
#define U_V_D_Z 5
#define U_A_D_X 6
#define U_A_D_Y 7
#define U_A_D_Z 8
#define U_J_D_X 9
#define U_J_D_Y 10
#define U_J_D_Z 11
#define U_S_D_X 12
#define U_S_D_Y 13
#define U_S_D_Z 14
#define U_SIGMA_HAT_1 15
#define U_SIGMA_HAT_2 16
#define U_SIGMA_HAT_3 17
#define U_OMEGA_HAT_1 18
#define U_OMEGA_HAT_2 19
#define U_OMEGA_HAT_3 20
#define U_D_X 21
#define U_D_Y 22
#define U_D_Z 23
#define U_TAU_D_1 24
#define U_TAU_D_2 25
#define U_TAU_D_3 26
#define N_MOTORS 4
#define N_DISTURBANCES 6
#define N_PLANT_U 10

#endif
