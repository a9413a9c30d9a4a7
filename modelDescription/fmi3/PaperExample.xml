<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PaperExample" instantiationToken="{41b509c7-84e4-94bf-dcd6-85e190b18cf7}" description="The paper&apos;s simulation example as model.md 4.1 defines it: state-space plant [M6] under the adaptive RBF-NN TVBLF controller, in mm" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="PaperExample" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="PaperExample" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="mm">
      <BaseUnit m="1" factor="0.001"/>
    </Unit>
    <Unit name="mm/s">
      <BaseUnit m="1" s="-1" factor="0.001"/>
    </Unit>
    <Unit name="mm/s2">
      <BaseUnit m="1" s="-2" factor="0.001"/>
    </Unit>
    <Unit name="mm/s3">
      <BaseUnit m="1" s="-3" factor="0.001"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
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
    <Float64 name="yd" valueReference="0" description="Reference yd [M7]" causality="output" variability="continuous" initial="calculated" unit="mm"/>
    <Float64 name="x1" valueReference="1" description="Position x1 [M6]" causality="output" variability="continuous" initial="calculated" unit="mm"/>
    <Float64 name="x2" valueReference="2" description="Velocity x2 [M6]" causality="output" variability="continuous" initial="calculated" unit="mm/s"/>
    <Float64 name="x3" valueReference="3" description="Acceleration x3 as measured by the controller [M6]" causality="output" variability="continuous" initial="calculated" unit="mm/s2"/>
    <Float64 name="z1" valueReference="4" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated" unit="mm"/>
    <Float64 name="z2" valueReference="5" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated" unit="mm/s"/>
    <Float64 name="z3" valueReference="6" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated" unit="mm/s2"/>
    <Float64 name="ka1" valueReference="7" description="Error barrier k_a1 [M9]" causality="output" variability="continuous" initial="calculated" unit="mm"/>
    <Float64 name="ka2" valueReference="8" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated" unit="mm/s"/>
    <Float64 name="ka3" valueReference="9" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated" unit="mm/s2"/>
    <Float64 name="kb1" valueReference="10" description="State constraint k_b1 [M8]" causality="output" variability="continuous" initial="calculated" unit="mm"/>
    <Float64 name="kb2" valueReference="11" description="State constraint k_b2 [M8]" causality="output" variability="continuous" initial="calculated" unit="mm/s"/>
    <Float64 name="kb3" valueReference="12" description="State constraint k_b3 [M8]" causality="output" variability="continuous" initial="calculated" unit="mm/s2"/>
    <Float64 name="u" valueReference="13" description="Valve command u [M13]" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="W1" valueReference="14" description="Weight W1 of network 1, or its norm for multi-node networks [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="W2" valueReference="15" description="Weight W2 of network 2, or its norm [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="W3" valueReference="16" description="Weight W3 of network 3, or its norm [M14]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="PL" valueReference="17" description="Load pressure PL [M4]" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="barrier_usage" valueReference="18" description="max_i |z_i|/k_ai (model.md 5)" causality="output" variability="continuous" initial="calculated"/>
    <Boolean name="constraints_ok" valueReference="19" description="true while |x_i| &lt; k_bi and |z_i| &lt; k_ai for i = 1..3" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="reference.external" valueReference="20" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="reference.Ad" valueReference="21" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact" unit="mm" min="-10000" max="10000" start="40"/>
    <Float64 name="reference.wd" valueReference="22" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    <Float64 name="constraint.c1" valueReference="23" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm" min="0.001" max="10000" start="40"/>
    <Float64 name="constraint.c2" valueReference="24" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm/s" min="0.001" max="100000" start="60"/>
    <Float64 name="constraint.c3" valueReference="25" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm/s2" min="0.001" max="1e8" start="150"/>
    <Float64 name="constraint.a1" valueReference="26" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm" min="-10000" max="10000" start="2"/>
    <Float64 name="constraint.a2" valueReference="27" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm/s" min="-100000" max="100000" start="2"/>
    <Float64 name="constraint.a3" valueReference="28" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="mm/s2" min="-1e8" max="1e8" start="4"/>
    <Float64 name="constraint.w" valueReference="29" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="5"/>
    <Float64 name="constraint.D1" valueReference="30" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact" unit="mm" min="0" max="10000" start="0"/>
    <Float64 name="constraint.D2" valueReference="31" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact" unit="mm/s" min="0" max="100000" start="0"/>
    <Float64 name="constraint.D3" valueReference="32" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact" unit="mm/s2" min="0" max="1e8" start="0"/>
    <Float64 name="gain.gamma" valueReference="33" description="Constant gains gamma_i of beta_i = gamma_i + gbar_i (20), [M10], [M11], [M13]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="10 3 6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="gain.delta" valueReference="36" description="delta_i of gbar_i = sqrt(r_i^2 + delta_i) (20); i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.8 0.7 0.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.Theta" valueReference="39" description="Adaptation gains Theta_i of W_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="3 2 2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.sigma" valueReference="42" description="sigma-modification sigma_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="2 0.3 0.5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.M1" valueReference="45" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.M2" valueReference="46" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.mf3" valueReference="47" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="3"/>
    <Float64 name="adapt.W1_start" valueReference="48" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="-100"/>
    <Float64 name="adapt.W2_start" valueReference="49" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="20"/>
    <Float64 name="adapt.W3_start" valueReference="50" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="10"/>
    <Boolean name="net.gaussian" valueReference="51" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <UInt64 name="net.grid1" valueReference="52" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid2" valueReference="53" description="Gaussian centres along X2 = x2/net.scale_x2" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid3" valueReference="54" description="Gaussian centres along X3 = x3/net.scale_x3" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Float64 name="net.scale_x1" valueReference="55" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact" unit="mm" min="0" max="10000" start="0"/>
    <Float64 name="net.scale_x2" valueReference="56" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact" unit="mm/s" min="0" max="100000" start="0"/>
    <Float64 name="net.scale_x3" valueReference="57" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact" unit="mm/s2" min="0" max="1e8" start="0"/>
    <Float64 name="net.span" valueReference="58" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Float64 name="net.width" valueReference="59" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Boolean name="net.normalized" valueReference="60" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="net.Phi" valueReference="61" description="Basis amplitudes Phi_i of network i: Phi_i phi(X) (paper: 0.2, 0.4, 0.06); i = 1..3" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="0.2 0.4 0.06">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="command.u_max" valueReference="64" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="0"/>
    <Float64 name="disturbance.w_amp" valueReference="65" description="Amplitude of the flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4)" causality="parameter" variability="fixed" initial="exact" unit="m3/s" min="-1000" max="1000" start="1"/>
    <Float64 name="solver.step" valueReference="66" description="Internal fixed RK4 step of plant and weights (u held over each step, model.md 3.3)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.1" start="0.001"/>
    <Float64 name="state.x1" valueReference="67" description="Continuous state: position x1 [M6] (mm)" causality="local" variability="continuous" initial="calculated" unit="mm" nominal="1"/>
    <Float64 name="state.x2" valueReference="68" description="Continuous state: velocity x2 [M6] (mm/s)" causality="local" variability="continuous" initial="calculated" unit="mm/s" nominal="10"/>
    <Float64 name="state.x3" valueReference="69" description="Continuous state: acceleration x3 [M6] (mm/s2)" causality="local" variability="continuous" initial="calculated" unit="mm/s2" nominal="100"/>
    <Float64 name="state.unused" valueReference="70" description="Unused slot of the plant state (the state-space form [M6] has three states): inactive, derivative 0" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="state.x_s" valueReference="71" description="Spool position x_s [V] (model.md 1.2): tau_v x_s&apos; = sat(u) - x_s; inactive (derivative 0) with valve.tau = 0" causality="local" variability="continuous" initial="calculated" unit="V" nominal="1"/>
    <Float64 name="weights.W1" valueReference="72" description="Continuous states: the weights W1 of network 1 (estimates f1 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3] (node order of model.md 3.2); with the constant basis only element 1 is active" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="weights.W2" valueReference="328" description="Continuous states: the weights W2 of network 2 (estimates f2 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="weights.W3" valueReference="584" description="Continuous states: the weights W3 of network 3 (estimates f3 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="der(state.x1)" valueReference="840" description="Time derivative of state.x1" causality="local" variability="continuous" initial="calculated" unit="mm/s" derivative="67"/>
    <Float64 name="der(state.x2)" valueReference="841" description="Time derivative of state.x2" causality="local" variability="continuous" initial="calculated" unit="mm/s2" derivative="68"/>
    <Float64 name="der(state.x3)" valueReference="842" description="Time derivative of state.x3" causality="local" variability="continuous" initial="calculated" unit="mm/s3" derivative="69"/>
    <Float64 name="der(state.unused)" valueReference="843" description="Time derivative of state.unused" causality="local" variability="continuous" initial="calculated" derivative="70"/>
    <Float64 name="der(state.x_s)" valueReference="844" description="Time derivative of state.x_s" causality="local" variability="continuous" initial="calculated" unit="V/s" derivative="71"/>
    <Float64 name="der(weights.W1)" valueReference="845" description="Time derivatives of weights.W1 [M14]" causality="local" variability="continuous" initial="calculated" derivative="72">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="der(weights.W2)" valueReference="1101" description="Time derivatives of weights.W2 [M14]" causality="local" variability="continuous" initial="calculated" derivative="328">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="der(weights.W3)" valueReference="1357" description="Time derivatives of weights.W3 [M14]" causality="local" variability="continuous" initial="calculated" derivative="584">
      <Dimension valueReference="52"/>
      <Dimension valueReference="53"/>
      <Dimension valueReference="54"/>
    </Float64>
    <Float64 name="time" valueReference="1613" description="Simulation time, the independent variable" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eventIndicator[1]" valueReference="1614" description="valve opening (x_s with spool lag, else sat(u)): the flow law changes branch at 0 [M2], [M3]" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[2]" valueReference="1615" description="(Ps - P1)/Ps: metering edge P-&gt;A loses its pressure drop (two-chamber [M2]; lumped: (Ps - Pr - PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[3]" valueReference="1616" description="(P2 - Pr)/Ps: metering edge B-&gt;T (two-chamber [M2]; lumped: (Ps - Pr + PL)/Ps [M3]; state space: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[4]" valueReference="1617" description="(P1 - Pr)/Ps: metering edge A-&gt;T (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[5]" valueReference="1618" description="(Ps - P2)/Ps: metering edge P-&gt;B (two-chamber [M2]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[6]" valueReference="1619" description="V1/V01: chamber 1 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[7]" valueReference="1620" description="V2/V02: chamber 2 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[8]" valueReference="1621" description="(u_max - u)/u_max: upper command saturation, u before saturation (the input u; in a loop the controller&apos;s unsaturated command) (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[9]" valueReference="1622" description="(u_max + u)/u_max: lower command saturation, u before saturation (model.md 1.2; 1 without saturation)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[10]" valueReference="1623" description="min_j of (W3j - m_f3)/m_f3 above the floor, tau3j (1 s)/m_f3 on it: the W3 floor of the adaptive law (3.3), which W3j leaves when tau3j turns positive" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[11]" valueReference="1624" description="(k_a1 - z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[12]" valueReference="1625" description="(k_a1 + z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[13]" valueReference="1626" description="(k_a2 - z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[14]" valueReference="1627" description="(k_a2 + z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[15]" valueReference="1628" description="(k_a3 - z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[16]" valueReference="1629" description="(k_a3 + z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[17]" valueReference="1630" description="u before saturation (sign of N of [M13]): g of [M6] and the valve change branch" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[18]" valueReference="1631" description="(Ps - sgn(u) PL - floor Ps)/Ps: the floor of the pressure-dependent g (model.md 4.2; constant g: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[19]" valueReference="1632" description="(u_max - u)/u_max before saturation: upper command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[20]" valueReference="1633" description="(u_max + u)/u_max before saturation: lower command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[21]" valueReference="1634" description="(M1 - ||W1||)/M1 inside the bound, -W1^T tau1/M1^2 (1 s) on it: norm projection of W1 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[22]" valueReference="1635" description="(M2 - ||W2||)/M2 inside the bound, -W2^T tau2/M2^2 (1 s) on it: norm projection of W2 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[23]" valueReference="1636" description="(k_b1 - x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[24]" valueReference="1637" description="(k_b1 + x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[25]" valueReference="1638" description="(k_b2 - x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[26]" valueReference="1639" description="(k_b2 + x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[27]" valueReference="1640" description="(k_b3 - x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[28]" valueReference="1641" description="(k_b3 + x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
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
    <ContinuousStateDerivative valueReference="840"/>
    <ContinuousStateDerivative valueReference="841"/>
    <ContinuousStateDerivative valueReference="842"/>
    <ContinuousStateDerivative valueReference="843"/>
    <ContinuousStateDerivative valueReference="844"/>
    <ContinuousStateDerivative valueReference="845"/>
    <ContinuousStateDerivative valueReference="1101"/>
    <ContinuousStateDerivative valueReference="1357"/>
    <InitialUnknown valueReference="0"/>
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
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="328"/>
    <InitialUnknown valueReference="584"/>
    <InitialUnknown valueReference="840"/>
    <InitialUnknown valueReference="841"/>
    <InitialUnknown valueReference="842"/>
    <InitialUnknown valueReference="843"/>
    <InitialUnknown valueReference="844"/>
    <InitialUnknown valueReference="845"/>
    <InitialUnknown valueReference="1101"/>
    <InitialUnknown valueReference="1357"/>
    <EventIndicator valueReference="1614"/>
    <EventIndicator valueReference="1615"/>
    <EventIndicator valueReference="1616"/>
    <EventIndicator valueReference="1617"/>
    <EventIndicator valueReference="1618"/>
    <EventIndicator valueReference="1619"/>
    <EventIndicator valueReference="1620"/>
    <EventIndicator valueReference="1621"/>
    <EventIndicator valueReference="1622"/>
    <EventIndicator valueReference="1623"/>
    <EventIndicator valueReference="1624"/>
    <EventIndicator valueReference="1625"/>
    <EventIndicator valueReference="1626"/>
    <EventIndicator valueReference="1627"/>
    <EventIndicator valueReference="1628"/>
    <EventIndicator valueReference="1629"/>
    <EventIndicator valueReference="1630"/>
    <EventIndicator valueReference="1631"/>
    <EventIndicator valueReference="1632"/>
    <EventIndicator valueReference="1633"/>
    <EventIndicator valueReference="1634"/>
    <EventIndicator valueReference="1635"/>
    <EventIndicator valueReference="1636"/>
    <EventIndicator valueReference="1637"/>
    <EventIndicator valueReference="1638"/>
    <EventIndicator valueReference="1639"/>
    <EventIndicator valueReference="1640"/>
    <EventIndicator valueReference="1641"/>
  </ModelStructure>
</fmiModelDescription>
