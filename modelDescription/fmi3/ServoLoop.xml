<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ServoLoop" instantiationToken="{c9dae27c-27e3-f71a-b4df-16e8d579ab7a}" description="Hydraulic servo (two-chamber plant) under the adaptive RBF-NN TVBLF controller, coupled inside one FMU (physical preset, model.md 4.2)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ServoLoop" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="ServoLoop" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
  <DefaultExperiment startTime="0" stopTime="50" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="F_load" valueReference="0" description="External load force on the rod, added to the constant load d [M1]" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="yd" valueReference="1" description="Reference yd [M7]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x1" valueReference="2" description="Position x1 [M6]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x2" valueReference="3" description="Velocity x2 [M6]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x3" valueReference="4" description="Acceleration x3 as measured by the controller [M6]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="z1" valueReference="5" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z2" valueReference="6" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z3" valueReference="7" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ka1" valueReference="8" description="Error barrier k_a1 [M9]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ka2" valueReference="9" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ka3" valueReference="10" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="kb1" valueReference="11" description="State constraint k_b1 [M8]" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="kb2" valueReference="12" description="State constraint k_b2 [M8]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="kb3" valueReference="13" description="State constraint k_b3 [M8]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="u" valueReference="14" description="Valve command u [M13]" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="W1" valueReference="15" description="Weight W1 of network 1, or its norm for multi-node networks [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="W2" valueReference="16" description="Weight W2 of network 2, or its norm [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="W3" valueReference="17" description="Weight W3 of network 3, or its norm [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="PL" valueReference="18" description="Load pressure PL [M4]" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="P1" valueReference="19" description="Chamber 1 pressure P1 [M5]" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="P2" valueReference="20" description="Chamber 2 pressure P2 [M5]" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="barrier_usage" valueReference="21" description="max_i |z_i|/k_ai (model.md 5)" causality="output" variability="continuous" initial="calculated"/>
    <Boolean name="constraints_ok" valueReference="22" description="true while |x_i| &lt; k_bi and |z_i| &lt; k_ai for i = 1..3" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="plant.lumped" valueReference="23" description="false: two-chamber pressures P1, P2 [M5] with the four-edge valve [M2]; true: lumped load pressure PL [M4] with the load-flow valve [M3]" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="load.m" valueReference="24" description="Moving mass m [M1]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="100000" start="40"/>
    <Float64 name="load.b" valueReference="25" description="Viscous friction coefficient b (the paper&apos;s rho) [M1]" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1e7" start="80"/>
    <Float64 name="cylinder.A" valueReference="26" description="Piston area A [M1], [M5]" causality="parameter" variability="fixed" initial="exact" unit="m2" min="1e-6" max="1" start="2e-4"/>
    <Float64 name="cylinder.V01" valueReference="27" description="Dead volume of chamber 1 at x = 0, V1 = V01 + A x [M5]" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-9" max="1" start="4e-5"/>
    <Float64 name="cylinder.V02" valueReference="28" description="Dead volume of chamber 2 at x = 0, V2 = V02 - A x [M5]" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-9" max="1" start="4e-5"/>
    <Float64 name="cylinder.Cm" valueReference="29" description="Internal leakage coefficient Cm [M4], [M5]" causality="parameter" variability="fixed" initial="exact" unit="m5/(N.s)" min="0" max="1e-10" start="1e-12"/>
    <Float64 name="cylinder.stroke" valueReference="30" description="Half stroke: |x| must stay below it and keep V1, V2 &gt; 0 (model.md 1.3)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="1e-4" max="10" start="0.1"/>
    <Float64 name="oil.Bv" valueReference="31" description="Effective bulk modulus Bv [M4], [M5]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="MPa" min="1e7" max="1e10" start="2e8"/>
    <Float64 name="supply.Ps" valueReference="32" description="Supply pressure Ps [M2]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    <Float64 name="supply.Pr" valueReference="33" description="Return (tank) pressure Pr [M2]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="0"/>
    <Float64 name="valve.Kf" valueReference="34" description="Valve flow gain Kf = kf ks [M2]" causality="parameter" variability="fixed" initial="exact" unit="m3/(s.V.Pa0.5)" min="1e-13" max="1e-5" start="1.2e-8"/>
    <Float64 name="valve.u_max" valueReference="35" description="Command saturation |u| &lt;= u_max (model.md 1.2); 0 = no saturation" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="valve.tau" valueReference="36" description="Spool time constant tau_v of the first-order spool lag (model.md 1.2); 0 = static spool" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="10" start="0"/>
    <Float64 name="x_start" valueReference="37" description="Initial piston position x(0)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="v_start" valueReference="38" description="Initial piston velocity x&apos;(0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" min="-100" max="100" start="0"/>
    <Float64 name="P1_start" valueReference="39" description="Initial chamber 1 pressure P1(0) (lumped: PL(0) = P1(0) - P2(0))" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    <Float64 name="P2_start" valueReference="40" description="Initial chamber 2 pressure P2(0)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    <Boolean name="reference.external" valueReference="41" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="reference.Ad" valueReference="42" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10" max="10" start="0.02"/>
    <Float64 name="reference.wd" valueReference="43" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    <Float64 name="constraint.c1" valueReference="44" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="10" start="0.025"/>
    <Float64 name="constraint.c2" valueReference="45" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-6" max="100" start="0.06"/>
    <Float64 name="constraint.c3" valueReference="46" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="1e-6" max="100000" start="0.3"/>
    <Float64 name="constraint.a1" valueReference="47" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10" max="10" start="0.001"/>
    <Float64 name="constraint.a2" valueReference="48" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100" max="100" start="0.002"/>
    <Float64 name="constraint.a3" valueReference="49" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="-100000" max="100000" start="0.01"/>
    <Float64 name="constraint.w" valueReference="50" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="5"/>
    <Float64 name="constraint.D1" valueReference="51" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10" start="0.016"/>
    <Float64 name="constraint.D2" valueReference="52" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" max="100" start="0.026"/>
    <Float64 name="constraint.D3" valueReference="53" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100000" start="0.1"/>
    <Float64 name="gain.gamma" valueReference="54" description="Constant gains gamma_i of beta_i = gamma_i + gbar_i (20), [M10], [M11], [M13]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="20 20 20">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="gain.delta" valueReference="57" description="delta_i of gbar_i = sqrt(r_i^2 + delta_i) (20); i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.8 0.7 0.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.Theta" valueReference="60" description="Adaptation gains Theta_i of W_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="1 1 1e-5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.sigma" valueReference="63" description="sigma-modification sigma_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="0.001 0.001 0.001">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.M1" valueReference="66" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.M2" valueReference="67" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.mf3" valueReference="68" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.18"/>
    <Float64 name="adapt.W1_start" valueReference="69" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="7996.8"/>
    <Float64 name="adapt.W2_start" valueReference="70" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="0"/>
    <Float64 name="adapt.W3_start" valueReference="71" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.75"/>
    <Boolean name="net.gaussian" valueReference="72" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <UInt64 name="net.grid1" valueReference="73" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid2" valueReference="74" description="Gaussian centres along X2 = x2/net.scale_x2" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid3" valueReference="75" description="Gaussian centres along X3 = x3/net.scale_x3" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Float64 name="net.scale_x1" valueReference="76" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10" start="0"/>
    <Float64 name="net.scale_x2" valueReference="77" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" max="100" start="0"/>
    <Float64 name="net.scale_x3" valueReference="78" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100000" start="0"/>
    <Float64 name="net.span" valueReference="79" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Float64 name="net.width" valueReference="80" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Boolean name="net.normalized" valueReference="81" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="net.Phi" valueReference="82" description="Basis amplitudes Phi_i of network i: Phi_i phi(X) (paper: 0.2, 0.4, 0.06); i = 1..3" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="1 1 1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="command.u_max" valueReference="85" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="g.Ps" valueReference="86" description="Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    <Float64 name="g.floor" valueReference="87" description="Lower bound of the pressure drop in g as a fraction of Ps (keeps g &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1" start="0.001"/>
    <Float64 name="disturbance.w_amp" valueReference="88" description="Amplitude of the flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4)" causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="-0.01" max="0.01" start="2e-7"/>
    <Float64 name="solver.step" valueReference="89" description="Internal fixed RK4 step of plant and weights (u held over each step, model.md 3.3)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.1" start="1e-4"/>
    <Float64 name="state.x" valueReference="90" description="Continuous state: piston position x [M1]" causality="local" variability="continuous" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="state.v" valueReference="91" description="Continuous state: piston velocity v [M1]" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.01"/>
    <Float64 name="state.P1" valueReference="92" description="Continuous state: chamber pressure P1 [M5] (two-chamber), load pressure PL [M4] (plant.lumped = true)" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="1000000"/>
    <Float64 name="state.P2" valueReference="93" description="Continuous state: chamber pressure P2 [M5] (two-chamber); inactive (derivative 0) with plant.lumped = true" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="1000000"/>
    <Float64 name="state.x_s" valueReference="94" description="Spool position x_s [V] (model.md 1.2): tau_v x_s&apos; = sat(u) - x_s; inactive (derivative 0) with valve.tau = 0" causality="local" variability="continuous" initial="calculated" unit="V" nominal="0.1"/>
    <Float64 name="weights.W1" valueReference="95" description="Continuous states: the weights W1 of network 1 (estimates f1 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3] (node order of model.md 3.2); with the constant basis only element 1 is active" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="weights.W2" valueReference="351" description="Continuous states: the weights W2 of network 2 (estimates f2 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="weights.W3" valueReference="607" description="Continuous states: the weights W3 of network 3 (estimates f3 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="der(state.x)" valueReference="863" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="90"/>
    <Float64 name="der(state.v)" valueReference="864" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="91"/>
    <Float64 name="der(state.P1)" valueReference="865" description="Time derivative of state.P1" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="92"/>
    <Float64 name="der(state.P2)" valueReference="866" description="Time derivative of state.P2" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="93"/>
    <Float64 name="der(state.x_s)" valueReference="867" description="Time derivative of state.x_s" causality="local" variability="continuous" initial="calculated" unit="V/s" derivative="94"/>
    <Float64 name="der(weights.W1)" valueReference="868" description="Time derivatives of weights.W1 [M14]" causality="local" variability="continuous" initial="calculated" derivative="95">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="der(weights.W2)" valueReference="1124" description="Time derivatives of weights.W2 [M14]" causality="local" variability="continuous" initial="calculated" derivative="351">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="der(weights.W3)" valueReference="1380" description="Time derivatives of weights.W3 [M14]" causality="local" variability="continuous" initial="calculated" derivative="607">
      <Dimension valueReference="73"/>
      <Dimension valueReference="74"/>
      <Dimension valueReference="75"/>
    </Float64>
    <Float64 name="time" valueReference="1636" description="Simulation time, the independent variable" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eventIndicator[1]" valueReference="1637" description="valve opening (x_s with spool lag, else sat(u)): the flow law changes branch at 0 [M2], [M3]" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[2]" valueReference="1638" description="(Ps - P1)/Ps: metering edge P-&gt;A loses its pressure drop (two-chamber [M2]; lumped: (Ps - Pr - PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[3]" valueReference="1639" description="(P2 - Pr)/Ps: metering edge B-&gt;T (two-chamber [M2]; lumped: (Ps - Pr + PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[4]" valueReference="1640" description="(P1 - Pr)/Ps: metering edge A-&gt;T (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[5]" valueReference="1641" description="(Ps - P2)/Ps: metering edge P-&gt;B (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[6]" valueReference="1642" description="V1/V01: chamber 1 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[7]" valueReference="1643" description="V2/V02: chamber 2 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[8]" valueReference="1644" description="(u_max - u)/u_max: upper command saturation, u before saturation (the input u; in a loop the controller&apos;s unsaturated command) (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[9]" valueReference="1645" description="(u_max + u)/u_max: lower command saturation, u before saturation (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[10]" valueReference="1646" description="min_j of (W3j - m_f3)/m_f3 above the floor, tau3j (1 s)/m_f3 on it: the W3 floor of the adaptive law (3.3), which W3j leaves when tau3j turns positive" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[11]" valueReference="1647" description="(k_a1 - z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[12]" valueReference="1648" description="(k_a1 + z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[13]" valueReference="1649" description="(k_a2 - z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[14]" valueReference="1650" description="(k_a2 + z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[15]" valueReference="1651" description="(k_a3 - z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[16]" valueReference="1652" description="(k_a3 + z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[17]" valueReference="1653" description="u before saturation (sign of N of [M13]): g of [M6] and the valve change branch" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[18]" valueReference="1654" description="(Ps - sgn(u) PL - floor Ps)/Ps: the floor of the pressure-dependent g (model.md 4.2; constant g: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[19]" valueReference="1655" description="(u_max - u)/u_max before saturation: upper command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[20]" valueReference="1656" description="(u_max + u)/u_max before saturation: lower command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[21]" valueReference="1657" description="(M1 - ||W1||)/M1 inside the bound, -W1^T tau1/M1^2 (1 s) on it: norm projection of W1 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[22]" valueReference="1658" description="(M2 - ||W2||)/M2 inside the bound, -W2^T tau2/M2^2 (1 s) on it: norm projection of W2 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[23]" valueReference="1659" description="(k_b1 - x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[24]" valueReference="1660" description="(k_b1 + x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[25]" valueReference="1661" description="(k_b2 - x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[26]" valueReference="1662" description="(k_b2 + x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[27]" valueReference="1663" description="(k_b3 - x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[28]" valueReference="1664" description="(k_b3 + x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="2"/>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="9"/>
    <Output valueReference="10"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="15"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <ContinuousStateDerivative valueReference="863"/>
    <ContinuousStateDerivative valueReference="864"/>
    <ContinuousStateDerivative valueReference="865"/>
    <ContinuousStateDerivative valueReference="866"/>
    <ContinuousStateDerivative valueReference="867"/>
    <ContinuousStateDerivative valueReference="868"/>
    <ContinuousStateDerivative valueReference="1124"/>
    <ContinuousStateDerivative valueReference="1380"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="351"/>
    <InitialUnknown valueReference="607"/>
    <InitialUnknown valueReference="863"/>
    <InitialUnknown valueReference="864"/>
    <InitialUnknown valueReference="865"/>
    <InitialUnknown valueReference="866"/>
    <InitialUnknown valueReference="867"/>
    <InitialUnknown valueReference="868"/>
    <InitialUnknown valueReference="1124"/>
    <InitialUnknown valueReference="1380"/>
    <EventIndicator valueReference="1637"/>
    <EventIndicator valueReference="1638"/>
    <EventIndicator valueReference="1639"/>
    <EventIndicator valueReference="1640"/>
    <EventIndicator valueReference="1641"/>
    <EventIndicator valueReference="1642"/>
    <EventIndicator valueReference="1643"/>
    <EventIndicator valueReference="1644"/>
    <EventIndicator valueReference="1645"/>
    <EventIndicator valueReference="1646"/>
    <EventIndicator valueReference="1647"/>
    <EventIndicator valueReference="1648"/>
    <EventIndicator valueReference="1649"/>
    <EventIndicator valueReference="1650"/>
    <EventIndicator valueReference="1651"/>
    <EventIndicator valueReference="1652"/>
    <EventIndicator valueReference="1653"/>
    <EventIndicator valueReference="1654"/>
    <EventIndicator valueReference="1655"/>
    <EventIndicator valueReference="1656"/>
    <EventIndicator valueReference="1657"/>
    <EventIndicator valueReference="1658"/>
    <EventIndicator valueReference="1659"/>
    <EventIndicator valueReference="1660"/>
    <EventIndicator valueReference="1661"/>
    <EventIndicator valueReference="1662"/>
    <EventIndicator valueReference="1663"/>
    <EventIndicator valueReference="1664"/>
  </ModelStructure>
</fmiModelDescription>
