<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Quadrotor"
  guid="{8fa26089-9149-5ebd-9cbd-125c3de81f95}"
  description="MRP quadrotor with the paper's controller (observers, bounded outer loop, command filter, nonlinear PID inner loop, up-down recovery, mixer and motor limits); the outputs at a communication point are the controller's sample there, held over the next step while the plant is integrated by fixed-step RK4"
  generationTool="mrpquad codegen (CasADi 3.8.2)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Quadrotor" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" canHandleVariableCommunicationStepSize="true" providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="fmi2Functions.c"/>
      <File name="fmu.c"/>
      <File name="quadrotor_model.c"/>
    </SourceFiles>
  </CoSimulation>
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
    <Category name="logStatusError" description="Rejected calls and values, illegal call sequences, non-finite results (on unless switched off with fmi2SetDebugLogging)"/>
    <Category name="logStatusWarning" description="Questionable but accepted settings (on unless switched off with fmi2SetDebugLogging)"/>
    <Category name="logStatusDiscard" description="Status information the FMU cannot give (fmi2GetXXXStatus); on unless switched off with fmi2SetDebugLogging"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="p_x" valueReference="0" causality="output" variability="continuous" initial="exact" description="position in the inertial frame, x component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="p_y" valueReference="1" causality="output" variability="continuous" initial="exact" description="position in the inertial frame, y component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="p_z" valueReference="2" causality="output" variability="continuous" initial="exact" description="position in the inertial frame, z component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="v_x" valueReference="3" causality="output" variability="continuous" initial="exact" description="velocity in the inertial frame, x component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="v_y" valueReference="4" causality="output" variability="continuous" initial="exact" description="velocity in the inertial frame, y component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="v_z" valueReference="5" causality="output" variability="continuous" initial="exact" description="velocity in the inertial frame, z component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="sigma_1" valueReference="6" causality="output" variability="continuous" initial="exact" description="MRP of the body frame relative to the inertial frame, 1 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="sigma_2" valueReference="7" causality="output" variability="continuous" initial="exact" description="MRP of the body frame relative to the inertial frame, 2 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="sigma_3" valueReference="8" causality="output" variability="continuous" initial="exact" description="MRP of the body frame relative to the inertial frame, 3 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="omega_1" valueReference="9" causality="output" variability="continuous" initial="exact" description="body angular velocity in the body frame, 1 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="omega_2" valueReference="10" causality="output" variability="continuous" initial="exact" description="body angular velocity in the body frame, 2 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="omega_3" valueReference="11" causality="output" variability="continuous" initial="exact" description="body angular velocity in the body frame, 3 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="F_act_1" valueReference="12" causality="output" variability="continuous" initial="exact" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 1 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="F_act_2" valueReference="13" causality="output" variability="continuous" initial="exact" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 2 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="F_act_3" valueReference="14" causality="output" variability="continuous" initial="exact" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 3 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="F_act_4" valueReference="15" causality="output" variability="continuous" initial="exact" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 4 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="p_d_x" valueReference="16" causality="input" variability="continuous" description="desired position, inertial frame, x component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="p_d_y" valueReference="17" causality="input" variability="continuous" description="desired position, inertial frame, y component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="p_d_z" valueReference="18" causality="input" variability="continuous" description="desired position, inertial frame, z component">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="v_d_x" valueReference="19" causality="input" variability="continuous" description="desired velocity, inertial frame, x component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="v_d_y" valueReference="20" causality="input" variability="continuous" description="desired velocity, inertial frame, y component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="v_d_z" valueReference="21" causality="input" variability="continuous" description="desired velocity, inertial frame, z component">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="a_d_x" valueReference="22" causality="input" variability="continuous" description="desired acceleration (feed-forward of Eq 38), inertial frame, x component">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="a_d_y" valueReference="23" causality="input" variability="continuous" description="desired acceleration (feed-forward of Eq 38), inertial frame, y component">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="a_d_z" valueReference="24" causality="input" variability="continuous" description="desired acceleration (feed-forward of Eq 38), inertial frame, z component">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="j_d_x" valueReference="25" causality="input" variability="continuous" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, x component">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="j_d_y" valueReference="26" causality="input" variability="continuous" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, y component">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="j_d_z" valueReference="27" causality="input" variability="continuous" description="desired jerk (a_d_dot; used by the geometric baseline's exact desired rate), inertial frame, z component">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="s_d_x" valueReference="28" causality="input" variability="continuous" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, x component">
      <Real unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="s_d_y" valueReference="29" causality="input" variability="continuous" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, y component">
      <Real unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="s_d_z" valueReference="30" causality="input" variability="continuous" description="desired snap (j_d_dot; used by the geometric baseline's exact desired angular acceleration), inertial frame, z component">
      <Real unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="sigma_hat_1" valueReference="31" causality="input" variability="continuous" description="estimated MRP (used when attitude_source = 1), 1 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="sigma_hat_2" valueReference="32" causality="input" variability="continuous" description="estimated MRP (used when attitude_source = 1), 2 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="sigma_hat_3" valueReference="33" causality="input" variability="continuous" description="estimated MRP (used when attitude_source = 1), 3 component">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="omega_hat_1" valueReference="34" causality="input" variability="continuous" description="estimated body rate (used when attitude_source = 1), 1 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="omega_hat_2" valueReference="35" causality="input" variability="continuous" description="estimated body rate (used when attitude_source = 1), 2 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="omega_hat_3" valueReference="36" causality="input" variability="continuous" description="estimated body rate (used when attitude_source = 1), 3 component">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="d_x" valueReference="37" causality="input" variability="continuous" description="force disturbance in the inertial frame, x component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="d_y" valueReference="38" causality="input" variability="continuous" description="force disturbance in the inertial frame, y component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="d_z" valueReference="39" causality="input" variability="continuous" description="force disturbance in the inertial frame, z component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="tau_d_1" valueReference="40" causality="input" variability="continuous" description="torque disturbance in the body frame, 1 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="tau_d_2" valueReference="41" causality="input" variability="continuous" description="torque disturbance in the body frame, 2 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="tau_d_3" valueReference="42" causality="input" variability="continuous" description="torque disturbance in the body frame, 3 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="F_1" valueReference="43" causality="output" variability="continuous" description="motor thrust along body z, 1 component, applied (after limits) from this communication point on, held over the next step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="F_2" valueReference="44" causality="output" variability="continuous" description="motor thrust along body z, 2 component, applied (after limits) from this communication point on, held over the next step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="F_3" valueReference="45" causality="output" variability="continuous" description="motor thrust along body z, 3 component, applied (after limits) from this communication point on, held over the next step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="F_4" valueReference="46" causality="output" variability="continuous" description="motor thrust along body z, 4 component, applied (after limits) from this communication point on, held over the next step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="f_B" valueReference="47" causality="output" variability="continuous" description="applied total thrust along body z (Eq 10, after limits): the command; with motor lag the motors reach it only after tau_motor">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="tau_1" valueReference="48" causality="output" variability="continuous" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 1 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="tau_2" valueReference="49" causality="output" variability="continuous" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 2 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="tau_3" valueReference="50" causality="output" variability="continuous" description="applied control torque in the body frame (after limits): the command; with motor lag see tau_act, 3 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="d_hat_x" valueReference="51" causality="output" variability="continuous" description="estimated force disturbance in the inertial frame (Eq 28), x component">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="d_hat_y" valueReference="52" causality="output" variability="continuous" description="estimated force disturbance in the inertial frame (Eq 28), y component">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="d_hat_z" valueReference="53" causality="output" variability="continuous" description="estimated force disturbance in the inertial frame (Eq 28), z component">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="tau_d_hat_1" valueReference="54" causality="output" variability="continuous" description="estimated torque disturbance in the body frame (Eq 32), 1 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="tau_d_hat_2" valueReference="55" causality="output" variability="continuous" description="estimated torque disturbance in the body frame (Eq 32), 2 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="tau_d_hat_3" valueReference="56" causality="output" variability="continuous" description="estimated torque disturbance in the body frame (Eq 32), 3 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="sigma_c_1" valueReference="57" causality="output" variability="continuous" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 1 component">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="sigma_c_2" valueReference="58" causality="output" variability="continuous" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 2 component">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="sigma_c_3" valueReference="59" causality="output" variability="continuous" description="commanded attitude used in this step (Eq 51); with controller_variant 2 or 3 the baseline's desired attitude, 3 component">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="phi" valueReference="60" causality="output" variability="continuous" description="tilt of the body z axis from the inertial z axis (Eq 65)">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="recovery" valueReference="61" causality="output" variability="continuous" description="1 while the up-down recovery of Section VI is active">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="tau_act_1" valueReference="62" causality="output" variability="continuous" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 1 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="tau_act_2" valueReference="63" causality="output" variability="continuous" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 2 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="tau_act_3" valueReference="64" causality="output" variability="continuous" description="control torque the motors give from this point on by the controller's motor model F_hat (tau itself without motor lag); what the EKF's rate equation is driven with, 3 component">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="m" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="vehicle mass (0 &lt; m; Fig 4)">
      <Real unit="kg" start="0.429"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="d" valueReference="66" causality="parameter" variability="fixed" initial="exact" description="arm offset: motor i sits at (+-d, +-d, 0) in the body frame (Eq 10, Eq 66) (0 &lt; d; Fig 4)">
      <Real unit="m" start="0.1785"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="c" valueReference="67" causality="parameter" variability="fixed" initial="exact" description="yaw moment per unit thrust (moment-force coefficient, Eq 10) (0 &lt;= c; Fig 4)">
      <Real unit="m" min="0.0" start="0.03"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="r" valueReference="68" causality="parameter" variability="fixed" initial="exact" description="thrust-to-weight ratio; each motor gives at most r m g / 4 (0 &lt; r; Fig 4)">
      <Real unit="1" start="3.82"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="J_1" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body x (0 &lt; J_1; Fig 4)">
      <Real unit="kg.m2" start="0.004238"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="J_2" valueReference="70" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body y (0 &lt; J_2; Fig 4)">
      <Real unit="kg.m2" start="0.004986"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="J_3" valueReference="71" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body z (0 &lt; J_3; Fig 4)">
      <Real unit="kg.m2" start="0.008804"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="g" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="gravitational acceleration along -z of the inertial frame (0 &lt;= g; not given in the paper; standard value)">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="use_motor_limits" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="1: each motor thrust F_i is held in [0, r m g / 4]; 0: thrusts are unlimited (0 &lt;= use_motor_limits &lt;= 1; motor bound from r of Fig 4)">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="tau_motor" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="time constant of the first-order motor lag dF_act/dt = (F_i - F_act_i)/tau_motor (F_i after the limits); 0: no lag, the thrust is the command (0 &lt;= tau_motor &lt;= 1; project choice (issue 11): 0 = the paper's ideal motors)">
      <Real unit="s" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="drag_xy" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="linear drag coefficient in the body x-y plane (the rotor plane) (0 &lt;= drag_xy; project choice (issue 11): 0 = the paper's drag-free vehicle)">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="drag_z" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="linear drag coefficient along the body z axis (the thrust axis) (0 &lt;= drag_z; project choice (issue 11): 0 = the paper's drag-free vehicle)">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="mass_error" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="relative error of the believed mass: the true mass is m (1 + mass_error) (-1 &lt; mass_error &lt;= 1; project choice (issue 11): 0 = the model is exact)">
      <Real unit="1" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="inertia_error" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="relative error of the believed inertia: the true inertia is J_i (1 + inertia_error), i = 1, 2, 3 (-1 &lt; inertia_error &lt;= 1; project choice (issue 11): 0 = the model is exact)">
      <Real unit="1" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="n_substeps" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="RK4 substeps per communication step of the co-simulation solver (1 &lt;= n_substeps &lt;= 10000; project choice)">
      <Integer min="1" max="10000" start="1"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="L" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="force disturbance observer gain; the estimate d_hat converges as exp(-L t) (Eq 24-28) (0 &lt; L; not given in the paper; project choice (model/params.py))">
      <Real unit="1/s" start="10.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="L_r" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="torque disturbance observer gain; tau_d_hat converges as exp(-L_r t) (Eq 32) (0 &lt; L_r; not given in the paper; project choice (model/params.py))">
      <Real unit="1/s" start="10.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="K_p" valueReference="80" causality="parameter" variability="fixed" initial="exact" description="outer-loop position gain inside tanh (Eq 38) (0 &lt; K_p; Section VII)">
      <Real unit="1/m" start="4.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="K_d" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="outer-loop velocity gain inside tanh (Eq 38) (0 &lt; K_d; Section VII)">
      <Real unit="s/m" start="3.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="lambda_1" valueReference="82" causality="parameter" variability="fixed" initial="exact" description="bound of the position term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 &lt; g (0 &lt; lambda_1; Section VII)">
      <Real unit="m/s2" start="2.5"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="lambda_2" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="bound of the velocity term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 &lt; g (0 &lt; lambda_2; Section VII)">
      <Real unit="m/s2" start="2.5"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="zeta" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="damping ratio of the command filter (Eq 51) (0 &lt; zeta; not given in the paper; project choice (model/params.py))">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="omega_n" valueReference="85" causality="parameter" variability="fixed" initial="exact" description="natural frequency of the command filter (Eq 51) (0 &lt; omega_n; not given in the paper; project choice (model/params.py))">
      <Real unit="rad/s" start="10.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="K_r" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="attitude gain K_r (times identity) of the inner loop (Eq 56, 63) (0 &lt; K_r; Section VII)">
      <Real unit="N.m" start="5.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="Q_r" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="rate gain, the paper's Q-acute (times identity) of the inner loop (Eq 61, 63) (0 &lt; Q_r; Section VII)">
      <Real unit="N.m.s" start="2.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="K_I" valueReference="88" causality="parameter" variability="fixed" initial="exact" description="integral gain K_I (times identity) of the inner loop (Eq 56-63) (0 &lt; K_I; Section VII)">
      <Real unit="1/(kg.m2)" start="0.003"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="use_exact_feedforward" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="1: feed-forward J (R_e omega_c_dot - S(omega) R_e omega_c) (exact, docs/errata.md); 0: the paper's printed J (omega_c_dot - S(omega) omega_c) (Eq 63) (0 &lt;= use_exact_feedforward &lt;= 1; docs/errata.md erratum of Eq 62/63)">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="alpha" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="recovery thrust fraction: F_i = alpha T_m/4 + (1 - alpha) T_m/4 phi/180 (Eq 67) (0 &lt; alpha &lt; 1; not given in the paper; project choice (model/params.py))">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="cone_angle" valueReference="90" causality="parameter" variability="fixed" initial="exact" description="tilt below which the recovery of Section VI ends for good (Eq 65-67) (0 &lt; cone_angle &lt; 180; Section VI)">
      <Real unit="deg" start="30.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="use_recovery" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="1: Section VI's up-down recovery from the start of the flight until the tilt first drops to cone_angle; 0: off (0 &lt;= use_recovery &lt;= 1; Section VI)">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="attitude_source" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="0: the controller uses the true attitude and rate; 1: the estimate inputs sigma_hat, omega_hat (position and velocity are always the true ones) (0 &lt;= attitude_source &lt;= 1; project choice)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="controller_variant" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="0: the paper's laws as printed; 1: the limits-aware variant (priority allocation, flip-and-brake recovery, retuned attitude gains; model/variant.py); 2: the geometric tracking controller on SE(3) of Lee, Leok and McClamroch (CDC 2010; model/baseline_lee.py); 3: a PX4-style cascade (model/baseline_px4.py) (0 &lt;= controller_variant &lt;= 3; project choice (issues 5 and 13))">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="att_bandwidth" valueReference="91" causality="parameter" variability="fixed" initial="exact" description="variant: natural frequency of the linearised attitude loop on the slower tilt axis; K_r = 4 att_bandwidth^2 max(J_1, J_2) (0 &lt; att_bandwidth; project choice (issue 5): see model/params.py)">
      <Real unit="rad/s" start="20.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="att_damping" valueReference="92" causality="parameter" variability="fixed" initial="exact" description="variant: damping ratio of the linearised attitude loop on every axis; Q_i = att_damping sqrt(K_r J_i) (0 &lt; att_damping; project choice (issue 5): see model/params.py)">
      <Real unit="1" start="0.9"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="flip_braking" valueReference="93" causality="parameter" variability="fixed" initial="exact" description="variant: share of the largest angular acceleration used by the square-root braking curve of the flip (0 &lt; flip_braking &lt;= 1; project choice (issue 5): see model/params.py)">
      <Real unit="1" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="flip_tilt_gain" valueReference="94" causality="parameter" variability="fixed" initial="exact" description="variant: slope of the flip's desired tilt rate near upright (linear part of the braking curve) (0 &lt; flip_tilt_gain; project choice (issue 5): see model/params.py)">
      <Real unit="1/s" start="40.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="flip_rate_gain" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="variant: gain of the flip's rate loop, angular acceleration per rate error (0 &lt; flip_rate_gain; project choice (issue 5): see model/params.py)">
      <Real unit="1/s" start="160.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="flip_lead_time" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="variant: look-ahead of the up direction (body frame) for the choice of the flip's tilt axis while inverted (0 &lt;= flip_lead_time &lt;= 1; project choice (issue 5): see model/params.py)">
      <Real unit="s" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="flip_thrust_gain" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="variant: vertical-speed gain of the flip's thrust request (0 &lt;= flip_thrust_gain; project choice (issue 5): see model/params.py)">
      <Real unit="1/s" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="lag_response_time" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="variant: horizon of the lag-aware allocation: the thrusts the motors can reach within it bound the nominal law's allocation, and the commands bring the predicted thrust to the allocated one in that time; no effect without motor lag (0 &lt; lag_response_time &lt;= 1; project choice (issue 11): see model/params.py)">
      <Real unit="s" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="flip_lag_lead" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="variant: the flip's rate loop acts on the state flip_lag_lead tau_motor ahead (the motors' lag), and its thrust on the tilt that far ahead; 0: no lead (0 &lt;= flip_lag_lead &lt;= 10; project choice (issue 11): see model/params.py)">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="handover_tilt" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="variant: the flip hands over to the nominal law only when the tilt is below this (and the rate and fall are small) (0 &lt; handover_tilt &lt;= 45; project choice (issue 5): see model/params.py)">
      <Real unit="deg" max="45.0" start="5.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="handover_rate" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="variant: the flip hands over to the nominal law only when the roll/pitch rate |(omega_1, omega_2)| is below this (and the tilt and fall are small) (0 &lt; handover_rate &lt;= 10; project choice (issue 5): see model/params.py)">
      <Real unit="rad/s" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="handover_vz" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="variant: the flip hands over to the nominal law only when the vertical speed v_z is above minus this, i.e. the fall is arrested (and tilt and rate are small) (0 &lt;= handover_vz &lt;= 5; project choice (issue 5): see model/params.py)">
      <Real unit="m/s" min="0.0" max="5.0" start="0.2"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="baseline_allocation" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="baselines (controller_variant 2, 3): 1: the priority allocation of the limits-aware variant (model/variant.py); 0: M^-1 and the per-motor clip, as the paper's law (0 &lt;= baseline_allocation &lt;= 1; project choice (issue 13))">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="baseline_ndo" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="baselines: 1: the disturbance observers' estimates d_hat, tau_d_hat are fed forward (force into the thrust vector, torque into the torque); 0: not used (0 &lt;= baseline_ndo &lt;= 1; project choice (issue 13))">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="baseline_heading" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="baselines: desired heading psi_d, the body x axis pointed at (cos psi_d, sin psi_d, 0) (Lee's b1d; PX4's yaw setpoint) (-180 &lt;= baseline_heading &lt;= 180; project choice (issue 13): Lee's examples use b1d = e1)">
      <Real unit="deg" min="-180.0" max="180.0" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="lee_k_x" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Lee: position gain k_x of f = (-k_x e_x - k_v e_v + m g e3 + m a_d) . R e3 (0 &lt; lee_k_x; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))">
      <Real unit="N/m" start="4.29"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="lee_k_v" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Lee: velocity gain k_v of the thrust law (0 &lt; lee_k_v; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))">
      <Real unit="N.s/m" start="3.2175000000000002"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="lee_k_R" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Lee: attitude gain k_R of M = -k_R e_R - k_Omega e_Omega + ... (0 &lt; lee_k_R; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))">
      <Real unit="N.m" start="1.9944"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="lee_k_Omega" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Lee: angular-velocity gain k_Omega of the torque law (0 &lt; lee_k_Omega; Lee et al. 2010, tuned here: see model/params.py (_baseline_rows))">
      <Real unit="N.m.s" start="0.179496"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="px4_pos_p_xy" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="PX4: horizontal position gain (MPC_XY_P), velocity per position error (0 &lt; px4_pos_p_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="0.95"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="px4_pos_p_z" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="PX4: vertical position gain (MPC_Z_P) (0 &lt; px4_pos_p_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="px4_vel_p_xy" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="PX4: horizontal velocity gain (MPC_XY_VEL_P_ACC), acceleration per velocity error (0 &lt; px4_vel_p_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="1.8"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="px4_vel_i_xy" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="PX4: horizontal velocity integral gain (MPC_XY_VEL_I_ACC) (0 &lt;= px4_vel_i_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s2" min="0.0" start="0.4"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="px4_vel_d_xy" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="PX4: horizontal velocity derivative gain (MPC_XY_VEL_D_ACC), acceleration per measured acceleration (0 &lt;= px4_vel_d_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="px4_vel_p_z" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="PX4: vertical velocity gain (MPC_Z_VEL_P_ACC) (0 &lt; px4_vel_p_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="4.0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="px4_vel_i_z" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="PX4: vertical velocity integral gain (MPC_Z_VEL_I_ACC) (0 &lt;= px4_vel_i_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="px4_vel_d_z" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="PX4: vertical velocity derivative gain (MPC_Z_VEL_D_ACC) (0 &lt;= px4_vel_d_z; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="px4_vel_max_xy" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="PX4: largest horizontal velocity setpoint (MPC_XY_VEL_MAX) (0 &lt; px4_vel_max_xy; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="m/s" start="12.0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="px4_vel_max_up" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="PX4: largest climb rate setpoint (MPC_Z_VEL_MAX_UP) (0 &lt; px4_vel_max_up; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="m/s" start="3.0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="px4_vel_max_down" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="PX4: largest descent rate setpoint (MPC_Z_VEL_MAX_DN) (0 &lt; px4_vel_max_down; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="m/s" start="1.5"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="px4_veld_cutoff" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="PX4: cut-off of the first-order low-pass whose derivative is the velocity derivative of the D term (MPC_VELD_LP) (0 &lt; px4_veld_cutoff; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="Hz" start="5.0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="px4_tilt_max" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="PX4: largest tilt of the thrust setpoint (MPC_TILTMAX_AIR) (0 &lt; px4_tilt_max &lt;= 89; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="deg" max="89.0" start="45.0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="px4_thr_min" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="PX4: least vertical component of the normalised thrust setpoint (MPC_THR_MIN; 1 is r m g) (0 &lt; px4_thr_min &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" max="1.0" start="0.12"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="px4_thr_max" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="PX4: largest normalised thrust (MPC_THR_MAX) (0 &lt; px4_thr_max &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="px4_att_p_rp" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch attitude gain (MC_ROLL_P, MC_PITCH_P), rate per attitude error (0 &lt; px4_att_p_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="6.5"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="px4_att_p_yaw" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw attitude gain (MC_YAW_P) (0 &lt; px4_att_p_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/s" start="2.8"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="px4_yaw_weight" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="PX4: share of the yaw error kept after the reduced attitude (MC_YAW_WEIGHT; Brescianini et al. 2013) (0 &lt; px4_yaw_weight &lt;= 1; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" max="1.0" start="0.4"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="px4_rate_max_rp" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="PX4: largest roll and pitch rate setpoint (MC_ROLLRATE_MAX, MC_PITCHRATE_MAX) (0 &lt; px4_rate_max_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="deg/s" start="220.0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="px4_rate_max_yaw" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="PX4: largest yaw rate setpoint (MC_YAWRATE_MAX) (0 &lt; px4_rate_max_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="deg/s" start="200.0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="px4_rate_p_rp" valueReference="128" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch rate gain (MC_ROLLRATE_P), normalised torque per rate error (0 &lt; px4_rate_p_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s/rad" start="0.15"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="px4_rate_i_rp" valueReference="129" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch rate integral gain (MC_ROLLRATE_I) (0 &lt;= px4_rate_i_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/rad" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="px4_rate_d_rp" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch rate derivative gain (MC_ROLLRATE_D), on the measured angular acceleration (0 &lt;= px4_rate_d_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s2/rad" min="0.0" start="0.003"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="px4_rate_ff_rp" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch rate feed-forward (MC_ROLLRATE_FF), normalised torque per rate setpoint (0 &lt;= px4_rate_ff_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="px4_rate_int_lim_rp" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="PX4: roll and pitch rate integrator limit (MC_RR_INT_LIM), normalised torque (0 &lt;= px4_rate_int_lim_rp; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" min="0.0" start="0.3"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="px4_rate_p_yaw" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw rate gain (MC_YAWRATE_P) (0 &lt; px4_rate_p_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="px4_rate_i_yaw" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw rate integral gain (MC_YAWRATE_I) (0 &lt;= px4_rate_i_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1/rad" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="px4_rate_d_yaw" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw rate derivative gain (MC_YAWRATE_D) (0 &lt;= px4_rate_d_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s2/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="px4_rate_ff_yaw" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw rate feed-forward (MC_YAWRATE_FF) (0 &lt;= px4_rate_ff_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="px4_rate_int_lim_yaw" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="PX4: yaw rate integrator limit (MC_YR_INT_LIM) (0 &lt;= px4_rate_int_lim_yaw; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="1" min="0.0" start="0.3"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="px4_dgyro_cutoff" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="PX4: cut-off of the first-order low-pass whose derivative is the angular acceleration of the D term (IMU_DGYRO_CUTOFF) (0 &lt; px4_dgyro_cutoff; PX4 default (v1.14 series): see model/params.py (_baseline_rows))">
      <Real unit="Hz" start="30.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="44" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="45" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="46" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="47" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="48" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="49" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="50" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="51" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="35"/>
      <Unknown index="56" dependencies="36"/>
      <Unknown index="57" dependencies="37"/>
      <Unknown index="58" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
      <Unknown index="59" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
      <Unknown index="60" dependencies="17 18 19 20 21 22 23 24 25 32 33 34 35 36 37"/>
      <Unknown index="61" dependencies="32 33 34"/>
      <Unknown index="62" dependencies="32 33 34 35 36 37"/>
      <Unknown index="63" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="64" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="65" dependencies="17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
