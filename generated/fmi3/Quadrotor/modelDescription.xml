<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Quadrotor"
  instantiationToken="{eebdc509-354d-5e11-81a1-71554b136b62}"
  description="MRP quadrotor with the paper's controller (observers, bounded outer loop, command filter, nonlinear PID inner loop, up-down recovery, mixer and motor limits); the outputs at a communication point are the controller's sample there, held over the next step while the plant is integrated by fixed-step RK4"
  generationTool="mrpquad codegen (CasADi 3.8.2)"
  variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Quadrotor" canGetAndSetFMUState="false" canSerializeFMUState="false" canHandleVariableCommunicationStepSize="true" hasEventMode="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/(kg.m2)"><BaseUnit kg="-1" m="-2"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="1/rad"><BaseUnit rad="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s"><BaseUnit kg="1" m="2" s="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.017453292519943295"/></Unit>
    <Unit name="deg/s"><BaseUnit rad="1" s="-1" factor="0.017453292519943295"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m/s3"><BaseUnit m="1" s="-3"/></Unit>
    <Unit name="m/s4"><BaseUnit m="1" s="-4"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="s/m"><BaseUnit s="1" m="-1"/></Unit>
    <Unit name="s/rad"><BaseUnit s="1" rad="-1"/></Unit>
    <Unit name="s2/rad"><BaseUnit s="2" rad="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Rejected calls and values, illegal call sequences, non-finite results (on unless switched off with fmi3SetDebugLogging)"/>
    <Category name="logStatusWarning" description="Questionable but accepted settings (on unless switched off with fmi3SetDebugLogging)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="p_x" valueReference="1" description="position in the inertial frame, x component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="p_y" valueReference="2" description="position in the inertial frame, y component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="p_z" valueReference="3" description="position in the inertial frame, z component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="v_x" valueReference="4" description="velocity in the inertial frame, x component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="v_y" valueReference="5" description="velocity in the inertial frame, y component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="v_z" valueReference="6" description="velocity in the inertial frame, z component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="sigma_1" valueReference="7" description="MRP of the body frame relative to the inertial frame, 1 component" causality="output" variability="continuous" unit="1" start="0.0" initial="exact"/>
    <Float64 name="sigma_2" valueReference="8" description="MRP of the body frame relative to the inertial frame, 2 component" causality="output" variability="continuous" unit="1" start="0.0" initial="exact"/>
    <Float64 name="sigma_3" valueReference="9" description="MRP of the body frame relative to the inertial frame, 3 component" causality="output" variability="continuous" unit="1" start="0.0" initial="exact"/>
    <Float64 name="omega_1" valueReference="10" description="body angular velocity in the body frame, 1 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="omega_2" valueReference="11" description="body angular velocity in the body frame, 2 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="omega_3" valueReference="12" description="body angular velocity in the body frame, 3 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="F_act_1" valueReference="13" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 1 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_2" valueReference="14" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 2 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_3" valueReference="15" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 3 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_4" valueReference="16" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 4 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="p_d_x" valueReference="17" description="desired position, inertial frame, x component" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="p_d_y" valueReference="18" description="desired position, inertial frame, y component" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="p_d_z" valueReference="19" description="desired position, inertial frame, z component" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="v_d_x" valueReference="20" description="desired velocity, inertial frame, x component" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="v_d_y" valueReference="21" description="desired velocity, inertial frame, y component" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="v_d_z" valueReference="22" description="desired velocity, inertial frame, z component" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="a_d_x" valueReference="23" description="desired acceleration (feed-forward of Eq 38), inertial frame, x component" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="a_d_y" valueReference="24" description="desired acceleration (feed-forward of Eq 38), inertial frame, y component" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="a_d_z" valueReference="25" description="desired acceleration (feed-forward of Eq 38), inertial frame, z component" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="j_d_x" valueReference="26" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, x component" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="j_d_y" valueReference="27" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, y component" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="j_d_z" valueReference="28" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, z component" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="s_d_x" valueReference="29" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, x component" causality="input" variability="continuous" unit="m/s4" start="0.0"/>
    <Float64 name="s_d_y" valueReference="30" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, y component" causality="input" variability="continuous" unit="m/s4" start="0.0"/>
    <Float64 name="s_d_z" valueReference="31" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, z component" causality="input" variability="continuous" unit="m/s4" start="0.0"/>
    <Float64 name="sigma_hat_1" valueReference="32" description="estimated MRP (used when attitude_source = 1), 1 component" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="sigma_hat_2" valueReference="33" description="estimated MRP (used when attitude_source = 1), 2 component" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="sigma_hat_3" valueReference="34" description="estimated MRP (used when attitude_source = 1), 3 component" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="omega_hat_1" valueReference="35" description="estimated body rate (used when attitude_source = 1), 1 component" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="omega_hat_2" valueReference="36" description="estimated body rate (used when attitude_source = 1), 2 component" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="omega_hat_3" valueReference="37" description="estimated body rate (used when attitude_source = 1), 3 component" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="d_x" valueReference="38" description="force disturbance in the inertial frame, x component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="d_y" valueReference="39" description="force disturbance in the inertial frame, y component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="d_z" valueReference="40" description="force disturbance in the inertial frame, z component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="tau_d_1" valueReference="41" description="torque disturbance in the body frame, 1 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="tau_d_2" valueReference="42" description="torque disturbance in the body frame, 2 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="tau_d_3" valueReference="43" description="torque disturbance in the body frame, 3 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="F_1" valueReference="44" description="motor thrust along body z, 1 component, applied (after limits) from this communication point on, held over the next step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="F_2" valueReference="45" description="motor thrust along body z, 2 component, applied (after limits) from this communication point on, held over the next step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="F_3" valueReference="46" description="motor thrust along body z, 3 component, applied (after limits) from this communication point on, held over the next step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="F_4" valueReference="47" description="motor thrust along body z, 4 component, applied (after limits) from this communication point on, held over the next step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="f_B" valueReference="48" description="applied total thrust along body z (Eq 10, after limits): the command; with motor lag the motors reach it only after tau_motor" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tau_1" valueReference="49" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 1 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_2" valueReference="50" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 2 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_3" valueReference="51" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 3 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="d_hat_x" valueReference="52" description="estimated force disturbance in the inertial frame (Eq 28), x component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="d_hat_y" valueReference="53" description="estimated force disturbance in the inertial frame (Eq 28), y component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="d_hat_z" valueReference="54" description="estimated force disturbance in the inertial frame (Eq 28), z component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tau_d_hat_1" valueReference="55" description="estimated torque disturbance in the body frame (Eq 32), 1 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_d_hat_2" valueReference="56" description="estimated torque disturbance in the body frame (Eq 32), 2 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_d_hat_3" valueReference="57" description="estimated torque disturbance in the body frame (Eq 32), 3 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="sigma_c_1" valueReference="58" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 1 component" causality="output" variability="continuous" unit="1"/>
    <Float64 name="sigma_c_2" valueReference="59" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 2 component" causality="output" variability="continuous" unit="1"/>
    <Float64 name="sigma_c_3" valueReference="60" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 3 component" causality="output" variability="continuous" unit="1"/>
    <Float64 name="phi" valueReference="61" description="tilt of the body z axis from the inertial z axis (Eq 65)" causality="output" variability="continuous" unit="deg"/>
    <Float64 name="recovery" valueReference="62" description="1 while the up-down recovery of Section VI is active" causality="output" variability="continuous" unit="1"/>
    <Float64 name="tau_act_1" valueReference="63" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 1 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_act_2" valueReference="64" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 2 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="tau_act_3" valueReference="65" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 3 component" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="m" valueReference="66" description="vehicle mass (0 &lt; m; Fig 4)" causality="parameter" variability="fixed" unit="kg" start="0.429" initial="exact"/>
    <Float64 name="d" valueReference="67" description="arm offset: motor i sits at (+-d, +-d, 0) in the body frame (Eq 10, Eq 66) (0 &lt; d; Fig 4)" causality="parameter" variability="fixed" unit="m" start="0.1785" initial="exact"/>
    <Float64 name="c" valueReference="68" description="yaw moment per unit thrust (moment-force coefficient, Eq 10) (0 &lt;= c; Fig 4)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.03" initial="exact"/>
    <Float64 name="r" valueReference="69" description="thrust-to-weight ratio; each motor gives at most r m g / 4 (0 &lt; r; Fig 4)" causality="parameter" variability="fixed" unit="1" start="3.82" initial="exact"/>
    <Float64 name="J_1" valueReference="70" description="principal moment of inertia about body x (0 &lt; J_1; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.004238" initial="exact"/>
    <Float64 name="J_2" valueReference="71" description="principal moment of inertia about body y (0 &lt; J_2; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.004986" initial="exact"/>
    <Float64 name="J_3" valueReference="72" description="principal moment of inertia about body z (0 &lt; J_3; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.008804" initial="exact"/>
    <Float64 name="g" valueReference="73" description="gravitational acceleration along -z of the inertial frame (0 &lt;= g; not given in the paper; standard value)" causality="parameter" variability="fixed" unit="m/s2" min="0.0" start="9.81" initial="exact"/>
    <Int32 name="use_motor_limits" valueReference="74" description="1: each motor thrust F_i is held in [0, r m g / 4]; 0: thrusts are unlimited (0 &lt;= use_motor_limits &lt;= 1; motor bound from r of Fig 4)" causality="parameter" variability="fixed" min="0" max="1" start="1" initial="exact"/>
    <Float64 name="tau_motor" valueReference="75" description="time constant of the first-order motor lag dF_act/dt = (F_i - F_act_i)/tau_motor (F_i after the limits); 0: no lag, the thrust is the command (0 &lt;= tau_motor &lt;= 1; project choice (issue 11): 0 = the paper's ideal motors)" causality="parameter" variability="fixed" unit="s" min="0.0" max="1.0" start="0.0" initial="exact"/>
    <Float64 name="drag_xy" valueReference="76" description="linear drag coefficient in the body x-y plane (the rotor plane) (0 &lt;= drag_xy; project choice (issue 11): 0 = the paper's drag-free vehicle)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="drag_z" valueReference="77" description="linear drag coefficient along the body z axis (the thrust axis) (0 &lt;= drag_z; project choice (issue 11): 0 = the paper's drag-free vehicle)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="mass_error" valueReference="78" description="relative error of the believed mass: the true mass is m (1 + mass_error) (-1 &lt; mass_error &lt;= 1; project choice (issue 11): 0 = the model is exact)" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.0" initial="exact"/>
    <Float64 name="inertia_error" valueReference="79" description="relative error of the believed inertia: the true inertia is J_i (1 + inertia_error), i = 1, 2, 3 (-1 &lt; inertia_error &lt;= 1; project choice (issue 11): 0 = the model is exact)" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.0" initial="exact"/>
    <Int32 name="n_substeps" valueReference="80" description="RK4 substeps per communication step of the co-simulation solver (1 &lt;= n_substeps &lt;= 10000; project choice)" causality="parameter" variability="fixed" min="1" max="10000" start="1" initial="exact"/>
    <Float64 name="L" valueReference="81" description="force disturbance observer gain; the estimate d_hat converges as exp(-L t) (Eq 24-28) (0 &lt; L; not given in the paper; project choice (model/params.py))" causality="parameter" variability="fixed" unit="1/s" start="10.0" initial="exact"/>
    <Float64 name="L_r" valueReference="82" description="torque disturbance observer gain; tau_d_hat converges as exp(-L_r t) (Eq 32) (0 &lt; L_r; not given in the paper; project choice (model/params.py))" causality="parameter" variability="fixed" unit="1/s" start="10.0" initial="exact"/>
    <Float64 name="K_p" valueReference="83" description="outer-loop position gain inside tanh (Eq 38) (0 &lt; K_p; Section VII)" causality="parameter" variability="fixed" unit="1/m" start="4.0" initial="exact"/>
    <Float64 name="K_d" valueReference="84" description="outer-loop velocity gain inside tanh (Eq 38) (0 &lt; K_d; Section VII)" causality="parameter" variability="fixed" unit="s/m" start="3.0" initial="exact"/>
    <Float64 name="lambda_1" valueReference="85" description="bound of the position term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 &lt; g (0 &lt; lambda_1; Section VII)" causality="parameter" variability="fixed" unit="m/s2" start="2.5" initial="exact"/>
    <Float64 name="lambda_2" valueReference="86" description="bound of the velocity term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 &lt; g (0 &lt; lambda_2; Section VII)" causality="parameter" variability="fixed" unit="m/s2" start="2.5" initial="exact"/>
    <Float64 name="zeta" valueReference="87" description="damping ratio of the command filter (Eq 51) (0 &lt; zeta; not given in the paper; project choice (model/params.py))" causality="parameter" variability="fixed" unit="1" start="1.0" initial="exact"/>
    <Float64 name="omega_n" valueReference="88" description="natural frequency of the command filter (Eq 51) (0 &lt; omega_n; not given in the paper; project choice (model/params.py))" causality="parameter" variability="fixed" unit="rad/s" start="10.0" initial="exact"/>
    <Float64 name="K_r" valueReference="89" description="attitude gain K_r (times identity) of the inner loop (Eq 56, 63) (0 &lt; K_r; Section VII)" causality="parameter" variability="fixed" unit="N.m" start="5.0" initial="exact"/>
    <Float64 name="Q_r" valueReference="90" description="rate gain, the paper's Q-acute (times identity) of the inner loop (Eq 61, 63) (0 &lt; Q_r; Section VII)" causality="parameter" variability="fixed" unit="N.m.s" start="2.0" initial="exact"/>
    <Float64 name="K_I" valueReference="91" description="integral gain K_I (times identity) of the inner loop (Eq 56-63) (0 &lt; K_I; Section VII)" causality="parameter" variability="fixed" unit="1/(kg.m2)" start="0.003" initial="exact"/>
    <Int32 name="use_exact_feedforward" valueReference="92" description="1: feed-forward J (R_e omega_c_dot - S(omega) R_e omega_c) (exact, docs/errata.md); 0: the paper's printed J (omega_c_dot - S(omega) omega_c) (Eq 63) (0 &lt;= use_exact_feedforward &lt;= 1; docs/errata.md erratum of Eq 62/63)" causality="parameter" variability="fixed" min="0" max="1" start="1" initial="exact"/>
    <Float64 name="alpha" valueReference="93" description="recovery thrust fraction: F_i = alpha T_m/4 + (1 - alpha) T_m/4 phi/180 (Eq 67) (0 &lt; alpha &lt; 1; not given in the paper; project choice (model/params.py))" causality="parameter" variability="fixed" unit="1" start="0.1" initial="exact"/>
    <Float64 name="cone_angle" valueReference="94" description="tilt below which the recovery of Section VI ends for good (Eq 65-67) (0 &lt; cone_angle &lt; 180; Section VI)" causality="parameter" variability="fixed" unit="deg" start="30.0" initial="exact"/>
    <Int32 name="use_recovery" valueReference="95" description="1: Section VI's up-down recovery from the start of the flight until the tilt first drops to cone_angle; 0: off (0 &lt;= use_recovery &lt;= 1; Section VI)" causality="parameter" variability="fixed" min="0" max="1" start="1" initial="exact"/>
    <Int32 name="attitude_source" valueReference="96" description="0: the controller uses the true attitude and rate; 1: the estimate inputs sigma_hat, omega_hat (position and velocity are always the true ones) (0 &lt;= attitude_source &lt;= 1; project choice)" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Int32 name="controller_variant" valueReference="97" description="0: the paper's laws as printed; 1: the limits-aware variant (priority allocation, flip-and-brake recovery, retuned attitude gains; model/variant.py); 2: the geometric tracking controller on SE(3) of Lee, Leok and McClamroch (CDC 2010; model/baseline_lee.py); 3: a PX4-style cascade (model/baseline_px4.py) (0 &lt;= controller_variant &lt;= 3; project choice (issues 5 and 13))" causality="parameter" variability="fixed" min="0" max="3" start="0" initial="exact"/>
    <Float64 name="att_bandwidth" valueReference="98" description="variant: natural frequency of the linearised attitude loop on the slower tilt axis; K_r = 4 att_bandwidth^2 max(J_1, J_2) (0 &lt; att_bandwidth; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="rad/s" start="20.0" initial="exact"/>
    <Float64 name="att_damping" valueReference="99" description="variant: damping ratio of the linearised attitude loop on every axis; Q_i = att_damping sqrt(K_r J_i) (0 &lt; att_damping; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="1" start="0.9" initial="exact"/>
    <Float64 name="flip_braking" valueReference="100" description="variant: share of the largest angular acceleration used by the square-root braking curve of the flip (0 &lt; flip_braking &lt;= 1; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.7" initial="exact"/>
    <Float64 name="flip_tilt_gain" valueReference="101" description="variant: slope of the flip's desired tilt rate near upright (linear part of the braking curve) (0 &lt; flip_tilt_gain; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="1/s" start="40.0" initial="exact"/>
    <Float64 name="flip_rate_gain" valueReference="102" description="variant: gain of the flip's rate loop, angular acceleration per rate error (0 &lt; flip_rate_gain; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="1/s" start="160.0" initial="exact"/>
    <Float64 name="flip_lead_time" valueReference="103" description="variant: look-ahead of the up direction (body frame) for the choice of the flip's tilt axis while inverted (0 &lt;= flip_lead_time &lt;= 1; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="s" min="0.0" max="1.0" start="0.1" initial="exact"/>
    <Float64 name="flip_thrust_gain" valueReference="104" description="variant: vertical-speed gain of the flip's thrust request (0 &lt;= flip_thrust_gain; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="1/s" min="0.0" start="50.0" initial="exact"/>
    <Float64 name="lag_response_time" valueReference="105" description="variant: horizon of the lag-aware allocation: the thrusts the motors can reach within it bound the nominal law's allocation, and the commands bring the predicted thrust to the allocated one in that time; no effect without motor lag (0 &lt; lag_response_time &lt;= 1; project choice (issue 11): see model/params.py)" causality="parameter" variability="fixed" unit="s" max="1.0" start="0.005" initial="exact"/>
    <Float64 name="flip_lag_lead" valueReference="106" description="variant: the flip's rate loop acts on the state flip_lag_lead tau_motor ahead (the motors' lag), and its thrust on the tilt that far ahead; 0: no lead (0 &lt;= flip_lag_lead &lt;= 10; project choice (issue 11): see model/params.py)" causality="parameter" variability="fixed" unit="1" min="0.0" max="10.0" start="1.0" initial="exact"/>
    <Float64 name="handover_tilt" valueReference="107" description="variant: the flip hands over to the nominal law only when the tilt is below this (and the rate and fall are small) (0 &lt; handover_tilt &lt;= 45; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="deg" max="45.0" start="5.0" initial="exact"/>
    <Float64 name="handover_rate" valueReference="108" description="variant: the flip hands over to the nominal law only when the roll/pitch rate |(omega_1, omega_2)| is below this (and the tilt and fall are small) (0 &lt; handover_rate &lt;= 10; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="rad/s" max="10.0" start="1.0" initial="exact"/>
    <Float64 name="handover_vz" valueReference="109" description="variant: the flip hands over to the nominal law only when the vertical speed v_z is above minus this, i.e. the fall is arrested (and tilt and rate are small) (0 &lt;= handover_vz &lt;= 5; project choice (issue 5): see model/params.py)" causality="parameter" variability="fixed" unit="m/s" min="0.0" max="5.0" start="0.2" initial="exact"/>
    <Int32 name="baseline_allocation" valueReference="110" description="baselines (controller_variant 2, 3): 1: the priority allocation of the limits-aware variant (model/variant.py); 0: M^-1 and the per-motor clip, as the paper's law (0 &lt;= baseline_allocation &lt;= 1; project choice (issue 13))" causality="parameter" variability="fixed" min="0" max="1" start="1" initial="exact"/>
    <Int32 name="baseline_ndo" valueReference="111" description="baselines: 1: the disturbance observers' estimates d_hat, tau_d_hat are fed forward (force into the thrust vector, torque into the torque); 0: not used (0 &lt;= baseline_ndo &lt;= 1; project choice (issue 13))" causality="parameter" variability="fixed" min="0" max="1" start="0" initial="exact"/>
    <Float64 name="baseline_heading" valueReference="112" description="baselines: desired heading psi_d, the body x axis pointed at (cos psi_d, sin psi_d, 0) (Lee's b1d; PX4's yaw setpoint) (-180 &lt;= baseline_heading &lt;= 180; project choice (issue 13): Lee's examples use b1d = e1)" causality="parameter" variability="fixed" unit="deg" min="-180.0" max="180.0" start="0.0" initial="exact"/>
    <Float64 name="lee_k_x" valueReference="113" description="Lee: position gain k_x of f = (-k_x e_x - k_v e_v + m g e3 + m a_d) . R e3 (0 &lt; lee_k_x; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="N/m" start="4.29" initial="exact"/>
    <Float64 name="lee_k_v" valueReference="114" description="Lee: velocity gain k_v of the thrust law (0 &lt; lee_k_v; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="N.s/m" start="3.2175000000000002" initial="exact"/>
    <Float64 name="lee_k_R" valueReference="115" description="Lee: attitude gain k_R of M = -k_R e_R - k_Omega e_Omega + ... (0 &lt; lee_k_R; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="N.m" start="1.9944" initial="exact"/>
    <Float64 name="lee_k_Omega" valueReference="116" description="Lee: angular-velocity gain k_Omega of the torque law (0 &lt; lee_k_Omega; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="N.m.s" start="0.179496" initial="exact"/>
    <Float64 name="px4_pos_p_xy" valueReference="117" description="PX4: horizontal position gain (MPC_XY_P), velocity per position error (0 &lt; px4_pos_p_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="0.95" initial="exact"/>
    <Float64 name="px4_pos_p_z" valueReference="118" description="PX4: vertical position gain (MPC_Z_P) (0 &lt; px4_pos_p_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="1.0" initial="exact"/>
    <Float64 name="px4_vel_p_xy" valueReference="119" description="PX4: horizontal velocity gain (MPC_XY_VEL_P_ACC), acceleration per velocity error (0 &lt; px4_vel_p_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="1.8" initial="exact"/>
    <Float64 name="px4_vel_i_xy" valueReference="120" description="PX4: horizontal velocity integral gain (MPC_XY_VEL_I_ACC) (0 &lt;= px4_vel_i_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s2" min="0.0" start="0.4" initial="exact"/>
    <Float64 name="px4_vel_d_xy" valueReference="121" description="PX4: horizontal velocity derivative gain (MPC_XY_VEL_D_ACC), acceleration per measured acceleration (0 &lt;= px4_vel_d_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.2" initial="exact"/>
    <Float64 name="px4_vel_p_z" valueReference="122" description="PX4: vertical velocity gain (MPC_Z_VEL_P_ACC) (0 &lt; px4_vel_p_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="4.0" initial="exact"/>
    <Float64 name="px4_vel_i_z" valueReference="123" description="PX4: vertical velocity integral gain (MPC_Z_VEL_I_ACC) (0 &lt;= px4_vel_i_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s2" min="0.0" start="2.0" initial="exact"/>
    <Float64 name="px4_vel_d_z" valueReference="124" description="PX4: vertical velocity derivative gain (MPC_Z_VEL_D_ACC) (0 &lt;= px4_vel_d_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="px4_vel_max_xy" valueReference="125" description="PX4: largest horizontal velocity setpoint (MPC_XY_VEL_MAX) (0 &lt; px4_vel_max_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="m/s" start="12.0" initial="exact"/>
    <Float64 name="px4_vel_max_up" valueReference="126" description="PX4: largest climb rate setpoint (MPC_Z_VEL_MAX_UP) (0 &lt; px4_vel_max_up; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="m/s" start="3.0" initial="exact"/>
    <Float64 name="px4_vel_max_down" valueReference="127" description="PX4: largest descent rate setpoint (MPC_Z_VEL_MAX_DN) (0 &lt; px4_vel_max_down; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="m/s" start="1.5" initial="exact"/>
    <Float64 name="px4_veld_cutoff" valueReference="128" description="PX4: cut-off of the first-order low-pass whose derivative is the velocity derivative of the D term (MPC_VELD_LP) (0 &lt; px4_veld_cutoff; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="Hz" start="5.0" initial="exact"/>
    <Float64 name="px4_tilt_max" valueReference="129" description="PX4: largest tilt of the thrust setpoint (MPC_TILTMAX_AIR) (0 &lt; px4_tilt_max &lt;= 89; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="deg" max="89.0" start="45.0" initial="exact"/>
    <Float64 name="px4_thr_min" valueReference="130" description="PX4: least vertical component of the normalised thrust setpoint (MPC_THR_MIN; 1 is r m g) (0 &lt; px4_thr_min &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.12" initial="exact"/>
    <Float64 name="px4_thr_max" valueReference="131" description="PX4: largest normalised thrust (MPC_THR_MAX) (0 &lt; px4_thr_max &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" max="1.0" start="1.0" initial="exact"/>
    <Float64 name="px4_att_p_rp" valueReference="132" description="PX4: roll and pitch attitude gain (MC_ROLL_P, MC_PITCH_P), rate per attitude error (0 &lt; px4_att_p_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="6.5" initial="exact"/>
    <Float64 name="px4_att_p_yaw" valueReference="133" description="PX4: yaw attitude gain (MC_YAW_P) (0 &lt; px4_att_p_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/s" start="2.8" initial="exact"/>
    <Float64 name="px4_yaw_weight" valueReference="134" description="PX4: share of the yaw error kept after the reduced attitude (MC_YAW_WEIGHT; Brescianini et al. 2013) (0 &lt; px4_yaw_weight &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.4" initial="exact"/>
    <Float64 name="px4_rate_max_rp" valueReference="135" description="PX4: largest roll and pitch rate setpoint (MC_ROLLRATE_MAX, MC_PITCHRATE_MAX) (0 &lt; px4_rate_max_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="deg/s" start="220.0" initial="exact"/>
    <Float64 name="px4_rate_max_yaw" valueReference="136" description="PX4: largest yaw rate setpoint (MC_YAWRATE_MAX) (0 &lt; px4_rate_max_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="deg/s" start="200.0" initial="exact"/>
    <Float64 name="px4_rate_p_rp" valueReference="137" description="PX4: roll and pitch rate gain (MC_ROLLRATE_P), normalised torque per rate error (0 &lt; px4_rate_p_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s/rad" start="0.15" initial="exact"/>
    <Float64 name="px4_rate_i_rp" valueReference="138" description="PX4: roll and pitch rate integral gain (MC_ROLLRATE_I) (0 &lt;= px4_rate_i_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/rad" min="0.0" start="0.2" initial="exact"/>
    <Float64 name="px4_rate_d_rp" valueReference="139" description="PX4: roll and pitch rate derivative gain (MC_ROLLRATE_D), on the measured angular acceleration (0 &lt;= px4_rate_d_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s2/rad" min="0.0" start="0.003" initial="exact"/>
    <Float64 name="px4_rate_ff_rp" valueReference="140" description="PX4: roll and pitch rate feed-forward (MC_ROLLRATE_FF), normalised torque per rate setpoint (0 &lt;= px4_rate_ff_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s/rad" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="px4_rate_int_lim_rp" valueReference="141" description="PX4: roll and pitch rate integrator limit (MC_RR_INT_LIM), normalised torque (0 &lt;= px4_rate_int_lim_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.3" initial="exact"/>
    <Float64 name="px4_rate_p_yaw" valueReference="142" description="PX4: yaw rate gain (MC_YAWRATE_P) (0 &lt; px4_rate_p_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s/rad" start="0.2" initial="exact"/>
    <Float64 name="px4_rate_i_yaw" valueReference="143" description="PX4: yaw rate integral gain (MC_YAWRATE_I) (0 &lt;= px4_rate_i_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1/rad" min="0.0" start="0.1" initial="exact"/>
    <Float64 name="px4_rate_d_yaw" valueReference="144" description="PX4: yaw rate derivative gain (MC_YAWRATE_D) (0 &lt;= px4_rate_d_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s2/rad" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="px4_rate_ff_yaw" valueReference="145" description="PX4: yaw rate feed-forward (MC_YAWRATE_FF) (0 &lt;= px4_rate_ff_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="s/rad" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="px4_rate_int_lim_yaw" valueReference="146" description="PX4: yaw rate integrator limit (MC_YR_INT_LIM) (0 &lt;= px4_rate_int_lim_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="1" min="0.0" start="0.3" initial="exact"/>
    <Float64 name="px4_dgyro_cutoff" valueReference="147" description="PX4: cut-off of the first-order low-pass whose derivative is the angular acceleration of the D term (IMU_DGYRO_CUTOFF) (0 &lt; px4_dgyro_cutoff; PX4 default (v1.14 series): see model/params.py (_baseline_rows))" causality="parameter" variability="fixed" unit="Hz" start="30.0" initial="exact"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="44" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="45" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="46" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="47" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="48" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="49" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="50" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="51" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies="35"/>
    <Output valueReference="56" dependencies="36"/>
    <Output valueReference="57" dependencies="37"/>
    <Output valueReference="58" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
    <Output valueReference="59" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
    <Output valueReference="60" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
    <Output valueReference="61" dependencies="32 33 34"/>
    <Output valueReference="62" dependencies="32 33 34 35 36 37"/>
    <Output valueReference="63" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="64" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <Output valueReference="65" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
  </ModelStructure>
</fmiModelDescription>
