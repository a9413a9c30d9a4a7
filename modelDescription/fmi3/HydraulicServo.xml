<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydraulicServo" instantiationToken="{4a1062f7-d79e-deda-f84d-b705bf1d395c}" description="Valve-controlled double-rod hydraulic cylinder driving a load mass (two-chamber [M5] or lumped load-pressure [M4] model, model.md section 1)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HydraulicServo" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HydraulicServo" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="mm/s2" factor="1000"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000"/>
      <DisplayUnit name="cm3" factor="1000000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="bar/s" factor="1e-5"/>
      <DisplayUnit name="MPa/s" factor="1e-6"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
    <Unit name="m5/(N.s)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)"/>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V/s">
      <BaseUnit kg="1" m="2" s="-4" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages: experiment setup, mode changes, state handling"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning, with the reason"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard (a step the model could not complete)"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="50" stepSize="1e-4"/>
  <ModelVariables>
    <Float64 name="u" valueReference="0" description="Valve command u (before saturation) [M2]" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="F_load" valueReference="1" description="External load force d on the rod, from a load model [M1]" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="Q_error" valueReference="2" description="Flow modelling error added to the built-in w_amp (sin t + 2) [M4], [M5]" causality="input" variability="continuous" unit="m3/s" displayUnit="L/min" start="0"/>
    <Float64 name="x" valueReference="3" description="Piston position x [M1]" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="v" valueReference="4" description="Piston velocity v = x&apos; [M1]" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="a" valueReference="5" description="Piston acceleration a = (A PL - b v - d)/m [M1]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="P1" valueReference="6" description="Chamber 1 pressure P1 [M5] (lumped: (Ps + Pr + PL)/2)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="P2" valueReference="7" description="Chamber 2 pressure P2 [M5] (lumped: (Ps + Pr - PL)/2)" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="PL" valueReference="8" description="Load pressure PL = P1 - P2 [M1], [M4]" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="Q1" valueReference="9" description="Valve flow into chamber 1 [M2] (lumped: load flow Q [M3])" causality="output" variability="continuous" initial="calculated" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="Q2" valueReference="10" description="Valve flow out of chamber 2 [M2] (lumped: load flow Q [M3])" causality="output" variability="continuous" initial="calculated" unit="m3/s" displayUnit="L/min"/>
    <Boolean name="plant.lumped" valueReference="11" description="false: two-chamber pressures P1, P2 [M5] with the four-edge valve [M2]; true: lumped load pressure PL [M4] with the load-flow valve [M3]" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="load.m" valueReference="12" description="Moving mass m [M1]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="100000" start="40"/>
    <Float64 name="load.b" valueReference="13" description="Viscous friction coefficient b (the paper&apos;s rho) [M1]" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1e7" start="80"/>
    <Float64 name="cylinder.A" valueReference="14" description="Piston area A [M1], [M5]" causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-6" max="1" start="2e-4"/>
    <Float64 name="cylinder.V01" valueReference="15" description="Dead volume of chamber 1 at x = 0, V1 = V01 + A x [M5]" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-9" max="1" start="4e-5"/>
    <Float64 name="cylinder.V02" valueReference="16" description="Dead volume of chamber 2 at x = 0, V2 = V02 - A x [M5]" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-9" max="1" start="4e-5"/>
    <Float64 name="cylinder.Cm" valueReference="17" description="Internal leakage coefficient Cm [M4], [M5]" causality="parameter" variability="fixed" initial="exact" unit="m5/(N.s)" min="0" max="1e-10" start="1e-12"/>
    <Float64 name="cylinder.stroke" valueReference="18" description="Half stroke: |x| must stay below it and keep V1, V2 &gt; 0 (model.md 1.3)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="1e-4" max="10" start="0.1"/>
    <Float64 name="oil.Bv" valueReference="19" description="Effective bulk modulus Bv [M4], [M5]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="MPa" min="1e7" max="1e10" start="2e8"/>
    <Float64 name="supply.Ps" valueReference="20" description="Supply pressure Ps [M2]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    <Float64 name="supply.Pr" valueReference="21" description="Return (tank) pressure Pr [M2]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="0"/>
    <Float64 name="valve.Kf" valueReference="22" description="Valve flow gain Kf = kf ks [M2]" causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="1e-13" max="1e-5" start="1.2e-8"/>
    <Float64 name="valve.u_max" valueReference="23" description="Command saturation |u| &lt;= u_max (model.md 1.2); 0 = no saturation" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="valve.tau" valueReference="24" description="Spool time constant tau_v of the first-order spool lag (model.md 1.2); 0 = static spool" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0"/>
    <Float64 name="x_start" valueReference="25" description="Initial piston position x(0)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="v_start" valueReference="26" description="Initial piston velocity x&apos;(0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" min="-100" max="100" start="0"/>
    <Float64 name="P1_start" valueReference="27" description="Initial chamber 1 pressure P1(0) (lumped: PL(0) = P1(0) - P2(0))" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    <Float64 name="P2_start" valueReference="28" description="Initial chamber 2 pressure P2(0)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    <Float64 name="solver.step" valueReference="29" description="Internal fixed RK4 step; communication steps are cut into steps of this size plus a shorter last one" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.1" start="1e-4"/>
    <Float64 name="disturbance.w_amp" valueReference="30" description="Amplitude of the built-in flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4.2, as in ServoLoop); Q_error adds to it" causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="-0.01" max="0.01" start="2e-7"/>
    <Float64 name="state.x" valueReference="31" description="Continuous state: piston position x [M1]" causality="local" variability="continuous" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="state.v" valueReference="32" description="Continuous state: piston velocity v [M1]" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.01"/>
    <Float64 name="state.P1" valueReference="33" description="Continuous state: chamber pressure P1 [M5] (two-chamber), load pressure PL [M4] (plant.lumped = true)" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="1000000"/>
    <Float64 name="state.P2" valueReference="34" description="Continuous state: chamber pressure P2 [M5] (two-chamber); inactive (derivative 0) with plant.lumped = true" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="1000000"/>
    <Float64 name="state.x_s" valueReference="35" description="Spool position x_s [V] (model.md 1.2): tau_v x_s&apos; = sat(u) - x_s; inactive (derivative 0) with valve.tau = 0" causality="local" variability="continuous" initial="calculated" unit="V" nominal="0.1"/>
    <Float64 name="der(state.x)" valueReference="36" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="31"/>
    <Float64 name="der(state.v)" valueReference="37" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="32"/>
    <Float64 name="der(state.P1)" valueReference="38" description="Time derivative of state.P1" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="33"/>
    <Float64 name="der(state.P2)" valueReference="39" description="Time derivative of state.P2" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="34"/>
    <Float64 name="der(state.x_s)" valueReference="40" description="Time derivative of state.x_s" causality="local" variability="continuous" initial="calculated" unit="V/s" derivative="35"/>
    <Float64 name="time" valueReference="41" description="Simulation time, the independent variable" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eventIndicator[1]" valueReference="42" description="valve opening (x_s with spool lag, else sat(u)): the flow law changes branch at 0 [M2], [M3]" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[2]" valueReference="43" description="(Ps - P1)/Ps: metering edge P-&gt;A loses its pressure drop (two-chamber [M2]; lumped: (Ps - Pr - PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[3]" valueReference="44" description="(P2 - Pr)/Ps: metering edge B-&gt;T (two-chamber [M2]; lumped: (Ps - Pr + PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[4]" valueReference="45" description="(P1 - Pr)/Ps: metering edge A-&gt;T (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[5]" valueReference="46" description="(Ps - P2)/Ps: metering edge P-&gt;B (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[6]" valueReference="47" description="V1/V01: chamber 1 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[7]" valueReference="48" description="V2/V02: chamber 2 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[8]" valueReference="49" description="(u_max - u)/u_max: upper command saturation, u before saturation (the input u; in a loop the controller&apos;s unsaturated command) (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[9]" valueReference="50" description="(u_max + u)/u_max: lower command saturation, u before saturation (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="4" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="5" dependencies="1 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 33 34 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="0 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 35 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="0 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 33 34 35 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="36" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="37" dependencies="1 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 32 33 34 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="38" dependencies="0 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="39" dependencies="0 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="40" dependencies="0 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 35 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="3" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="5" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="42"/>
    <EventIndicator valueReference="43"/>
    <EventIndicator valueReference="44"/>
    <EventIndicator valueReference="45"/>
    <EventIndicator valueReference="46"/>
    <EventIndicator valueReference="47"/>
    <EventIndicator valueReference="48"/>
    <EventIndicator valueReference="49"/>
    <EventIndicator valueReference="50"/>
  </ModelStructure>
</fmiModelDescription>
