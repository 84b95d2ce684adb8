<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="QuadrotorPlant"
  instantiationToken="{0489a945-d5c1-55ff-b8fc-180ba48e37e5}"
  description="MRP quadrotor rigid-body plant (Eq 7-10) with motor limits; fixed-step RK4 Co-Simulation and Model Exchange"
  generationTool="mrpquad codegen (CasADi 3.8.2)"
  variableNamingConvention="flat">
  <ModelExchange modelIdentifier="QuadrotorPlant" canGetAndSetFMUState="false" canSerializeFMUState="false" needsCompletedIntegratorStep="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="QuadrotorPlant" canGetAndSetFMUState="false" canSerializeFMUState="false" canHandleVariableCommunicationStepSize="true" hasEventMode="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/s"><BaseUnit kg="1" m="1" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Rejected calls and values, illegal call sequences, non-finite results (on unless switched off with fmi3SetDebugLogging)"/>
    <Category name="logStatusWarning" description="Questionable but accepted settings (on unless switched off with fmi3SetDebugLogging)"/>
    <Category name="logEvents" description="MRP shadow-set switches (Model Exchange step events)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="p_x" valueReference="1" description="position in the inertial frame, x component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="p_y" valueReference="2" description="position in the inertial frame, y component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="p_z" valueReference="3" description="position in the inertial frame, z component" causality="output" variability="continuous" unit="m" start="0.0" initial="exact"/>
    <Float64 name="v_x" valueReference="4" description="velocity in the inertial frame, x component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="v_y" valueReference="5" description="velocity in the inertial frame, y component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="v_z" valueReference="6" description="velocity in the inertial frame, z component" causality="output" variability="continuous" unit="m/s" start="0.0" initial="exact"/>
    <Float64 name="sigma_1" valueReference="7" description="MRP of the body frame relative to the inertial frame, 1 component" causality="output" variability="continuous" unit="1" start="0.0" reinit="true" initial="exact"/>
    <Float64 name="sigma_2" valueReference="8" description="MRP of the body frame relative to the inertial frame, 2 component" causality="output" variability="continuous" unit="1" start="0.0" reinit="true" initial="exact"/>
    <Float64 name="sigma_3" valueReference="9" description="MRP of the body frame relative to the inertial frame, 3 component" causality="output" variability="continuous" unit="1" start="0.0" reinit="true" initial="exact"/>
    <Float64 name="omega_1" valueReference="10" description="body angular velocity in the body frame, 1 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="omega_2" valueReference="11" description="body angular velocity in the body frame, 2 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="omega_3" valueReference="12" description="body angular velocity in the body frame, 3 component" causality="output" variability="continuous" unit="rad/s" start="0.0" initial="exact"/>
    <Float64 name="F_act_1" valueReference="13" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 1 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_2" valueReference="14" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 2 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_3" valueReference="15" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 3 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="F_act_4" valueReference="16" description="actual motor thrust along body z (first-order lag of the limited command with tau_motor; with tau_motor = 0 the thrust is the command), 4 component" causality="output" variability="continuous" unit="N" start="0.0" initial="exact"/>
    <Float64 name="der(p_x)" valueReference="17" description="time derivative of p_x" causality="local" variability="continuous" unit="m/s" derivative="1" initial="calculated"/>
    <Float64 name="der(p_y)" valueReference="18" description="time derivative of p_y" causality="local" variability="continuous" unit="m/s" derivative="2" initial="calculated"/>
    <Float64 name="der(p_z)" valueReference="19" description="time derivative of p_z" causality="local" variability="continuous" unit="m/s" derivative="3" initial="calculated"/>
    <Float64 name="der(v_x)" valueReference="20" description="time derivative of v_x" causality="local" variability="continuous" unit="m/s2" derivative="4" initial="calculated"/>
    <Float64 name="der(v_y)" valueReference="21" description="time derivative of v_y" causality="local" variability="continuous" unit="m/s2" derivative="5" initial="calculated"/>
    <Float64 name="der(v_z)" valueReference="22" description="time derivative of v_z" causality="local" variability="continuous" unit="m/s2" derivative="6" initial="calculated"/>
    <Float64 name="der(sigma_1)" valueReference="23" description="time derivative of sigma_1" causality="local" variability="continuous" unit="1/s" derivative="7" initial="calculated"/>
    <Float64 name="der(sigma_2)" valueReference="24" description="time derivative of sigma_2" causality="local" variability="continuous" unit="1/s" derivative="8" initial="calculated"/>
    <Float64 name="der(sigma_3)" valueReference="25" description="time derivative of sigma_3" causality="local" variability="continuous" unit="1/s" derivative="9" initial="calculated"/>
    <Float64 name="der(omega_1)" valueReference="26" description="time derivative of omega_1" causality="local" variability="continuous" unit="rad/s2" derivative="10" initial="calculated"/>
    <Float64 name="der(omega_2)" valueReference="27" description="time derivative of omega_2" causality="local" variability="continuous" unit="rad/s2" derivative="11" initial="calculated"/>
    <Float64 name="der(omega_3)" valueReference="28" description="time derivative of omega_3" causality="local" variability="continuous" unit="rad/s2" derivative="12" initial="calculated"/>
    <Float64 name="der(F_act_1)" valueReference="29" description="time derivative of F_act_1" causality="local" variability="continuous" unit="N/s" derivative="13" initial="calculated"/>
    <Float64 name="der(F_act_2)" valueReference="30" description="time derivative of F_act_2" causality="local" variability="continuous" unit="N/s" derivative="14" initial="calculated"/>
    <Float64 name="der(F_act_3)" valueReference="31" description="time derivative of F_act_3" causality="local" variability="continuous" unit="N/s" derivative="15" initial="calculated"/>
    <Float64 name="der(F_act_4)" valueReference="32" description="time derivative of F_act_4" causality="local" variability="continuous" unit="N/s" derivative="16" initial="calculated"/>
    <Float64 name="F_1" valueReference="33" description="motor thrust along body z, 1 component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_2" valueReference="34" description="motor thrust along body z, 2 component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_3" valueReference="35" description="motor thrust along body z, 3 component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_4" valueReference="36" description="motor thrust along body z, 4 component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="d_x" valueReference="37" description="force disturbance in the inertial frame, x component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="d_y" valueReference="38" description="force disturbance in the inertial frame, y component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="d_z" valueReference="39" description="force disturbance in the inertial frame, z component" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="tau_d_1" valueReference="40" description="torque disturbance in the body frame, 1 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="tau_d_2" valueReference="41" description="torque disturbance in the body frame, 2 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="tau_d_3" valueReference="42" description="torque disturbance in the body frame, 3 component" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="m" valueReference="43" description="vehicle mass (0 &lt; m; Fig 4)" causality="parameter" variability="fixed" unit="kg" start="0.429" initial="exact"/>
    <Float64 name="d" valueReference="44" description="arm offset: motor i sits at (+-d, +-d, 0) in the body frame (Eq 10, Eq 66) (0 &lt; d; Fig 4)" causality="parameter" variability="fixed" unit="m" start="0.1785" initial="exact"/>
    <Float64 name="c" valueReference="45" description="yaw moment per unit thrust (moment-force coefficient, Eq 10) (0 &lt;= c; Fig 4)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.03" initial="exact"/>
    <Float64 name="r" valueReference="46" description="thrust-to-weight ratio; each motor gives at most r m g / 4 (0 &lt; r; Fig 4)" causality="parameter" variability="fixed" unit="1" start="3.82" initial="exact"/>
    <Float64 name="J_1" valueReference="47" description="principal moment of inertia about body x (0 &lt; J_1; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.004238" initial="exact"/>
    <Float64 name="J_2" valueReference="48" description="principal moment of inertia about body y (0 &lt; J_2; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.004986" initial="exact"/>
    <Float64 name="J_3" valueReference="49" description="principal moment of inertia about body z (0 &lt; J_3; Fig 4)" causality="parameter" variability="fixed" unit="kg.m2" start="0.008804" initial="exact"/>
    <Float64 name="g" valueReference="50" description="gravitational acceleration along -z of the inertial frame (0 &lt;= g; not given in the paper; standard value)" causality="parameter" variability="fixed" unit="m/s2" min="0.0" start="9.81" initial="exact"/>
    <Int32 name="use_motor_limits" valueReference="51" description="1: each motor thrust F_i is held in [0, r m g / 4]; 0: thrusts are unlimited (0 &lt;= use_motor_limits &lt;= 1; motor bound from r of Fig 4)" causality="parameter" variability="fixed" min="0" max="1" start="1" initial="exact"/>
    <Float64 name="tau_motor" valueReference="52" description="time constant of the first-order motor lag dF_act/dt = (F_i - F_act_i)/tau_motor (F_i after the limits); 0: no lag, the thrust is the command (0 &lt;= tau_motor &lt;= 1; project choice (issue 11): 0 = the paper's ideal motors)" causality="parameter" variability="fixed" unit="s" min="0.0" max="1.0" start="0.0" initial="exact"/>
    <Float64 name="drag_xy" valueReference="53" description="linear drag coefficient in the body x-y plane (the rotor plane) (0 &lt;= drag_xy; project choice (issue 11): 0 = the paper's drag-free vehicle)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="drag_z" valueReference="54" description="linear drag coefficient along the body z axis (the thrust axis) (0 &lt;= drag_z; project choice (issue 11): 0 = the paper's drag-free vehicle)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" start="0.0" initial="exact"/>
    <Float64 name="mass_error" valueReference="55" description="relative error of the believed mass: the true mass is m (1 + mass_error) (-1 &lt; mass_error &lt;= 1; project choice (issue 11): 0 = the model is exact)" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.0" initial="exact"/>
    <Float64 name="inertia_error" valueReference="56" description="relative error of the believed inertia: the true inertia is J_i (1 + inertia_error), i = 1, 2, 3 (-1 &lt; inertia_error &lt;= 1; project choice (issue 11): 0 = the model is exact)" causality="parameter" variability="fixed" unit="1" max="1.0" start="0.0" initial="exact"/>
    <Int32 name="n_substeps" valueReference="57" description="RK4 substeps per communication step of the co-simulation solver (1 &lt;= n_substeps &lt;= 10000; project choice)" causality="parameter" variability="fixed" min="1" max="10000" start="1" initial="exact"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1"/>
    <Output valueReference="2" dependencies="2"/>
    <Output valueReference="3" dependencies="3"/>
    <Output valueReference="4" dependencies="4"/>
    <Output valueReference="5" dependencies="5"/>
    <Output valueReference="6" dependencies="6"/>
    <Output valueReference="7" dependencies="7"/>
    <Output valueReference="8" dependencies="8"/>
    <Output valueReference="9" dependencies="9"/>
    <Output valueReference="10" dependencies="10"/>
    <Output valueReference="11" dependencies="11"/>
    <Output valueReference="12" dependencies="12"/>
    <Output valueReference="13" dependencies="13"/>
    <Output valueReference="14" dependencies="14"/>
    <Output valueReference="15" dependencies="15"/>
    <Output valueReference="16" dependencies="16"/>
    <ContinuousStateDerivative valueReference="17" dependencies="4"/>
    <ContinuousStateDerivative valueReference="18" dependencies="5"/>
    <ContinuousStateDerivative valueReference="19" dependencies="6"/>
    <ContinuousStateDerivative valueReference="20" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 37"/>
    <ContinuousStateDerivative valueReference="21" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 38"/>
    <ContinuousStateDerivative valueReference="22" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 39"/>
    <ContinuousStateDerivative valueReference="23" dependencies="7 8 9 10 11 12"/>
    <ContinuousStateDerivative valueReference="24" dependencies="7 8 9 10 11 12"/>
    <ContinuousStateDerivative valueReference="25" dependencies="7 8 9 10 11 12"/>
    <ContinuousStateDerivative valueReference="26" dependencies="11 12 13 14 15 16 33 34 35 36 40"/>
    <ContinuousStateDerivative valueReference="27" dependencies="10 12 13 14 15 16 33 34 35 36 41"/>
    <ContinuousStateDerivative valueReference="28" dependencies="10 11 13 14 15 16 33 34 35 36 42"/>
    <ContinuousStateDerivative valueReference="29" dependencies="13 33"/>
    <ContinuousStateDerivative valueReference="30" dependencies="14 34"/>
    <ContinuousStateDerivative valueReference="31" dependencies="15 35"/>
    <ContinuousStateDerivative valueReference="32" dependencies="16 36"/>
    <InitialUnknown valueReference="17" dependencies="4"/>
    <InitialUnknown valueReference="18" dependencies="5"/>
    <InitialUnknown valueReference="19" dependencies="6"/>
    <InitialUnknown valueReference="20" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 37 43 46 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="21" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 38 43 46 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="22" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 39 43 46 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="23" dependencies="7 8 9 10 11 12"/>
    <InitialUnknown valueReference="24" dependencies="7 8 9 10 11 12"/>
    <InitialUnknown valueReference="25" dependencies="7 8 9 10 11 12"/>
    <InitialUnknown valueReference="26" dependencies="11 12 13 14 15 16 33 34 35 36 40 43 44 46 47 48 49 50 51 52 56"/>
    <InitialUnknown valueReference="27" dependencies="10 12 13 14 15 16 33 34 35 36 41 43 44 46 47 48 49 50 51 52 56"/>
    <InitialUnknown valueReference="28" dependencies="10 11 13 14 15 16 33 34 35 36 42 43 45 46 47 48 49 50 51 52 56"/>
    <InitialUnknown valueReference="29" dependencies="13 33 43 46 50 51 52"/>
    <InitialUnknown valueReference="30" dependencies="14 34 43 46 50 51 52"/>
    <InitialUnknown valueReference="31" dependencies="15 35 43 46 50 51 52"/>
    <InitialUnknown valueReference="32" dependencies="16 36 43 46 50 51 52"/>
  </ModelStructure>
</fmiModelDescription>
