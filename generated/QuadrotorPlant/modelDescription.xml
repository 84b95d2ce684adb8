<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuadrotorPlant"
  guid="{889527e2-bd43-59ad-be17-893c01bbcc7a}"
  description="MRP quadrotor rigid-body plant (Eq 7-10) with motor limits; fixed-step RK4 Co-Simulation and Model Exchange"
  generationTool="mrpquad codegen (CasADi 3.8.2)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuadrotorPlant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="true" completedIntegratorStepNotNeeded="false">
    <SourceFiles>
      <File name="fmi2Functions.c"/>
      <File name="fmu.c"/>
      <File name="plant_model.c"/>
    </SourceFiles>
  </ModelExchange>
  <CoSimulation modelIdentifier="QuadrotorPlant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" canHandleVariableCommunicationStepSize="true" providesDirectionalDerivative="false">
    <SourceFiles>
      <File name="fmi2Functions.c"/>
      <File name="fmu.c"/>
      <File name="plant_model.c"/>
    </SourceFiles>
  </CoSimulation>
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
    <Category name="logStatusError" description="Rejected calls and values, illegal call sequences, non-finite results (on unless switched off with fmi2SetDebugLogging)"/>
    <Category name="logStatusWarning" description="Questionable but accepted settings (on unless switched off with fmi2SetDebugLogging)"/>
    <Category name="logStatusDiscard" description="Status information the FMU cannot give (fmi2GetXXXStatus); on unless switched off with fmi2SetDebugLogging"/>
    <Category name="logEvents" description="MRP shadow-set switches (Model Exchange step events)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10.0" stepSize="0.001"/>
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
    <ScalarVariable name="der(p_x)" valueReference="16" causality="local" variability="continuous" description="time derivative of p_x">
      <Real unit="m/s" derivative="1"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="der(p_y)" valueReference="17" causality="local" variability="continuous" description="time derivative of p_y">
      <Real unit="m/s" derivative="2"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="der(p_z)" valueReference="18" causality="local" variability="continuous" description="time derivative of p_z">
      <Real unit="m/s" derivative="3"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="der(v_x)" valueReference="19" causality="local" variability="continuous" description="time derivative of v_x">
      <Real unit="m/s2" derivative="4"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="der(v_y)" valueReference="20" causality="local" variability="continuous" description="time derivative of v_y">
      <Real unit="m/s2" derivative="5"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="der(v_z)" valueReference="21" causality="local" variability="continuous" description="time derivative of v_z">
      <Real unit="m/s2" derivative="6"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="der(sigma_1)" valueReference="22" causality="local" variability="continuous" description="time derivative of sigma_1">
      <Real unit="1/s" derivative="7"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="der(sigma_2)" valueReference="23" causality="local" variability="continuous" description="time derivative of sigma_2">
      <Real unit="1/s" derivative="8"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="der(sigma_3)" valueReference="24" causality="local" variability="continuous" description="time derivative of sigma_3">
      <Real unit="1/s" derivative="9"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="der(omega_1)" valueReference="25" causality="local" variability="continuous" description="time derivative of omega_1">
      <Real unit="rad/s2" derivative="10"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="der(omega_2)" valueReference="26" causality="local" variability="continuous" description="time derivative of omega_2">
      <Real unit="rad/s2" derivative="11"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="der(omega_3)" valueReference="27" causality="local" variability="continuous" description="time derivative of omega_3">
      <Real unit="rad/s2" derivative="12"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="der(F_act_1)" valueReference="28" causality="local" variability="continuous" description="time derivative of F_act_1">
      <Real unit="N/s" derivative="13"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="der(F_act_2)" valueReference="29" causality="local" variability="continuous" description="time derivative of F_act_2">
      <Real unit="N/s" derivative="14"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="der(F_act_3)" valueReference="30" causality="local" variability="continuous" description="time derivative of F_act_3">
      <Real unit="N/s" derivative="15"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="der(F_act_4)" valueReference="31" causality="local" variability="continuous" description="time derivative of F_act_4">
      <Real unit="N/s" derivative="16"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="F_1" valueReference="32" causality="input" variability="continuous" description="motor thrust along body z, 1 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="F_2" valueReference="33" causality="input" variability="continuous" description="motor thrust along body z, 2 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="F_3" valueReference="34" causality="input" variability="continuous" description="motor thrust along body z, 3 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="F_4" valueReference="35" causality="input" variability="continuous" description="motor thrust along body z, 4 component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="d_x" valueReference="36" causality="input" variability="continuous" description="force disturbance in the inertial frame, x component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="d_y" valueReference="37" causality="input" variability="continuous" description="force disturbance in the inertial frame, y component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="d_z" valueReference="38" causality="input" variability="continuous" description="force disturbance in the inertial frame, z component">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="tau_d_1" valueReference="39" causality="input" variability="continuous" description="torque disturbance in the body frame, 1 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="tau_d_2" valueReference="40" causality="input" variability="continuous" description="torque disturbance in the body frame, 2 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="tau_d_3" valueReference="41" causality="input" variability="continuous" description="torque disturbance in the body frame, 3 component">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="m" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="vehicle mass (0 &lt; m; Fig 4)">
      <Real unit="kg" start="0.429"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="d" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="arm offset: motor i sits at (+-d, +-d, 0) in the body frame (Eq 10, Eq 66) (0 &lt; d; Fig 4)">
      <Real unit="m" start="0.1785"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="c" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="yaw moment per unit thrust (moment-force coefficient, Eq 10) (0 &lt;= c; Fig 4)">
      <Real unit="m" min="0.0" start="0.03"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="r" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="thrust-to-weight ratio; each motor gives at most r m g / 4 (0 &lt; r; Fig 4)">
      <Real unit="1" start="3.82"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="J_1" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body x (0 &lt; J_1; Fig 4)">
      <Real unit="kg.m2" start="0.004238"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="J_2" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body y (0 &lt; J_2; Fig 4)">
      <Real unit="kg.m2" start="0.004986"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="J_3" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="principal moment of inertia about body z (0 &lt; J_3; Fig 4)">
      <Real unit="kg.m2" start="0.008804"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="g" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="gravitational acceleration along -z of the inertial frame (0 &lt;= g; not given in the paper; standard value)">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="use_motor_limits" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="1: each motor thrust F_i is held in [0, r m g / 4]; 0: thrusts are unlimited (0 &lt;= use_motor_limits &lt;= 1; motor bound from r of Fig 4)">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="tau_motor" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="time constant of the first-order motor lag dF_act/dt = (F_i - F_act_i)/tau_motor (F_i after the limits); 0: no lag, the thrust is the command (0 &lt;= tau_motor &lt;= 1; project choice (issue 11): 0 = the paper's ideal motors)">
      <Real unit="s" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="drag_xy" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="linear drag coefficient in the body x-y plane (the rotor plane) (0 &lt;= drag_xy; project choice (issue 11): 0 = the paper's drag-free vehicle)">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="drag_z" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="linear drag coefficient along the body z axis (the thrust axis) (0 &lt;= drag_z; project choice (issue 11): 0 = the paper's drag-free vehicle)">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="mass_error" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="relative error of the believed mass: the true mass is m (1 + mass_error) (-1 &lt; mass_error &lt;= 1; project choice (issue 11): 0 = the model is exact)">
      <Real unit="1" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="inertia_error" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="relative error of the believed inertia: the true inertia is J_i (1 + inertia_error), i = 1, 2, 3 (-1 &lt; inertia_error &lt;= 1; project choice (issue 11): 0 = the model is exact)">
      <Real unit="1" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="n_substeps" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="RK4 substeps per communication step of the co-simulation solver (1 &lt;= n_substeps &lt;= 10000; project choice)">
      <Integer min="1" max="10000" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1"/>
      <Unknown index="2" dependencies="2"/>
      <Unknown index="3" dependencies="3"/>
      <Unknown index="4" dependencies="4"/>
      <Unknown index="5" dependencies="5"/>
      <Unknown index="6" dependencies="6"/>
      <Unknown index="7" dependencies="7"/>
      <Unknown index="8" dependencies="8"/>
      <Unknown index="9" dependencies="9"/>
      <Unknown index="10" dependencies="10"/>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="12"/>
      <Unknown index="13" dependencies="13"/>
      <Unknown index="14" dependencies="14"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="16"/>
    </Outputs>
    <Derivatives>
      <Unknown index="17" dependencies="4"/>
      <Unknown index="18" dependencies="5"/>
      <Unknown index="19" dependencies="6"/>
      <Unknown index="20" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 37"/>
      <Unknown index="21" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 38"/>
      <Unknown index="22" dependencies="4 5 6 7 8 9 13 14 15 16 33 34 35 36 39"/>
      <Unknown index="23" dependencies="7 8 9 10 11 12"/>
      <Unknown index="24" dependencies="7 8 9 10 11 12"/>
      <Unknown index="25" dependencies="7 8 9 10 11 12"/>
      <Unknown index="26" dependencies="11 12 13 14 15 16 33 34 35 36 40"/>
      <Unknown index="27" dependencies="10 12 13 14 15 16 33 34 35 36 41"/>
      <Unknown index="28" dependencies="10 11 13 14 15 16 33 34 35 36 42"/>
      <Unknown index="29" dependencies="13 33"/>
      <Unknown index="30" dependencies="14 34"/>
      <Unknown index="31" dependencies="15 35"/>
      <Unknown index="32" dependencies="16 36"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
