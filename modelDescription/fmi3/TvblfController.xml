<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TvblfController" instantiationToken="{22b2d714-f83c-1819-b726-1e57b051ae39}" description="Adaptive RBF neural-network backstepping controller with time-varying barrier Lyapunov functions for a hydraulic servo (model.md sections 2-3)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="TvblfController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="TvblfController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
      <DisplayUnit name="mm/s3" factor="1000"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Float64 name="x_meas" valueReference="0" description="Measured position x1 [M10]" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="v_meas" valueReference="1" description="Measured velocity x2 [M11]" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" start="0"/>
    <Float64 name="a_meas" valueReference="2" description="Measured acceleration x3 [M12] (accelerometer, or (A PL - b x2)/m from pressures)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="PL_meas" valueReference="3" description="Measured load pressure PL, used in g of [M13]" causality="input" variability="continuous" unit="Pa" displayUnit="bar" start="0"/>
    <Float64 name="yd" valueReference="4" description="External reference yd (used when reference.external) [M10]" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="yd_d" valueReference="5" description="External reference derivative yd&apos; [M10]" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="yd_dd" valueReference="6" description="External reference derivative yd&apos;&apos; (3.1)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="yd_ddd" valueReference="7" description="External reference derivative yd&apos;&apos;&apos; (3.1)" causality="input" variability="continuous" unit="m/s3" start="0"/>
    <Float64 name="u" valueReference="8" description="Valve command u [M13] (0 while a constraint is violated)" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="z1" valueReference="9" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="z2" valueReference="10" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z3" valueReference="11" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ka1" valueReference="12" description="Error barrier k_a1 = k_b1 - D1 [M9]" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="ka2" valueReference="13" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ka3" valueReference="14" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="kb1" valueReference="15" description="State constraint k_b1 on |x1| [M8]" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="kb2" valueReference="16" description="State constraint k_b2 on |x2| [M8]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="kb3" valueReference="17" description="State constraint k_b3 on |x3| [M8]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="alpha1" valueReference="18" description="Virtual control alpha1 [M10]" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="alpha2" valueReference="19" description="Virtual control alpha2 [M11]" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="f1_hat" valueReference="20" description="Network estimate W1^T Phi1 of f1 [M6], [M13]" causality="output" variability="continuous" initial="calculated" unit="1/s2"/>
    <Float64 name="f2_hat" valueReference="21" description="Network estimate W2^T Phi2 of f2 [M6], [M13]" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="f3_hat" valueReference="22" description="Network estimate W3^T Phi3 of f3 [M6], [M13]" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="barrier_usage" valueReference="23" description="max_i |z_i|/k_ai: below 1 while every error constraint holds (model.md 5)" causality="output" variability="continuous" initial="calculated"/>
    <Boolean name="constraints_ok" valueReference="24" description="true while |z_i| &lt; k_ai for i = 1..3 (model.md 5)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="reference.external" valueReference="25" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="reference.Ad" valueReference="26" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10" max="10" start="0.02"/>
    <Float64 name="reference.wd" valueReference="27" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    <Float64 name="constraint.c1" valueReference="28" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="10" start="0.025"/>
    <Float64 name="constraint.c2" valueReference="29" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-6" max="100" start="0.06"/>
    <Float64 name="constraint.c3" valueReference="30" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="1e-6" max="100000" start="3"/>
    <Float64 name="constraint.a1" valueReference="31" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10" max="10" start="0.001"/>
    <Float64 name="constraint.a2" valueReference="32" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100" max="100" start="0.002"/>
    <Float64 name="constraint.a3" valueReference="33" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="-100000" max="100000" start="0.01"/>
    <Float64 name="constraint.w" valueReference="34" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0" max="1000" start="5"/>
    <Float64 name="constraint.D1" valueReference="35" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10" start="0.016"/>
    <Float64 name="constraint.D2" valueReference="36" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" max="100" start="0.026"/>
    <Float64 name="constraint.D3" valueReference="37" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100000" start="0.1"/>
    <Float64 name="gain.gamma" valueReference="38" description="Constant gains gamma_i of beta_i = gamma_i + gbar_i (20), [M10], [M11], [M13]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="100 20 20">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="gain.delta" valueReference="41" description="delta_i of gbar_i = sqrt(r_i^2 + delta_i) (20); i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.8 0.7 0.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.Theta" valueReference="44" description="Adaptation gains Theta_i of W_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="1 1 1e-5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.sigma" valueReference="47" description="sigma-modification sigma_i [M14]; i = 1..3" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="0.001 0.001 0.001">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="adapt.M1" valueReference="50" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.M2" valueReference="51" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.mf3" valueReference="52" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.18"/>
    <Float64 name="adapt.W1_start" valueReference="53" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="7996.8"/>
    <Float64 name="adapt.W2_start" valueReference="54" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="0"/>
    <Float64 name="adapt.W3_start" valueReference="55" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.75"/>
    <Boolean name="net.gaussian" valueReference="56" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <UInt64 name="net.grid1" valueReference="57" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid2" valueReference="58" description="Gaussian centres along X2 = x2/net.scale_x2" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <UInt64 name="net.grid3" valueReference="59" description="Gaussian centres along X3 = x3/net.scale_x3" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Float64 name="net.scale_x1" valueReference="60" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10" start="0"/>
    <Float64 name="net.scale_x2" valueReference="61" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" max="100" start="0"/>
    <Float64 name="net.scale_x3" valueReference="62" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100000" start="0"/>
    <Float64 name="net.span" valueReference="63" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Float64 name="net.width" valueReference="64" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Boolean name="net.normalized" valueReference="65" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="net.Phi" valueReference="66" description="Basis amplitudes Phi_i of network i: Phi_i phi(X) (paper: 0.2, 0.4, 0.06); i = 1..3" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="1 1 1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="command.u_max" valueReference="69" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="g.Ps" valueReference="70" description="Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    <Float64 name="g.floor" valueReference="71" description="Lower bound of the pressure drop in g as a fraction of Ps (keeps g &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1" start="0.001"/>
    <Float64 name="solver.step" valueReference="72" description="Internal fixed RK4 step of the weight integration" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.1" start="1e-4"/>
    <Float64 name="weights.W1" valueReference="73" description="Continuous states: the weights W1 of network 1 (estimates f1 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3] (node order of model.md 3.2); with the constant basis only element 1 is active" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="weights.W2" valueReference="329" description="Continuous states: the weights W2 of network 2 (estimates f2 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="weights.W3" valueReference="585" description="Continuous states: the weights W3 of network 3 (estimates f3 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]" causality="local" variability="continuous" initial="calculated" nominal="1">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="der(weights.W1)" valueReference="841" description="Time derivatives of weights.W1 [M14]" causality="local" variability="continuous" initial="calculated" derivative="73">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="der(weights.W2)" valueReference="1097" description="Time derivatives of weights.W2 [M14]" causality="local" variability="continuous" initial="calculated" derivative="329">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="der(weights.W3)" valueReference="1353" description="Time derivatives of weights.W3 [M14]" causality="local" variability="continuous" initial="calculated" derivative="585">
      <Dimension valueReference="57"/>
      <Dimension valueReference="58"/>
      <Dimension valueReference="59"/>
    </Float64>
    <Float64 name="time" valueReference="1609" description="Simulation time, the independent variable" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eventIndicator[1]" valueReference="1610" description="min_j of (W3j - m_f3)/m_f3 above the floor, tau3j (1 s)/m_f3 on it: the W3 floor of the adaptive law (3.3), which W3j leaves when tau3j turns positive" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[2]" valueReference="1611" description="(k_a1 - z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[3]" valueReference="1612" description="(k_a1 + z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[4]" valueReference="1613" description="(k_a2 - z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[5]" valueReference="1614" description="(k_a2 + z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[6]" valueReference="1615" description="(k_a3 - z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[7]" valueReference="1616" description="(k_a3 + z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[8]" valueReference="1617" description="u before saturation (sign of N of [M13]): g of [M6] and the valve change branch" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[9]" valueReference="1618" description="(Ps - sgn(u) PL - floor Ps)/Ps: the floor of the pressure-dependent g (model.md 4.2; constant g: 1)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[10]" valueReference="1619" description="(u_max - u)/u_max before saturation: upper command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[11]" valueReference="1620" description="(u_max + u)/u_max before saturation: lower command saturation (1 without)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[12]" valueReference="1621" description="(M1 - ||W1||)/M1 inside the bound, -W1^T tau1/M1^2 (1 s) on it: norm projection of W1 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[13]" valueReference="1622" description="(M2 - ||W2||)/M2 inside the bound, -W2^T tau2/M2^2 (1 s) on it: norm projection of W2 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[14]" valueReference="1623" description="(k_b1 - x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[15]" valueReference="1624" description="(k_b1 + x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[16]" valueReference="1625" description="(k_b2 - x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[17]" valueReference="1626" description="(k_b2 + x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[18]" valueReference="1627" description="(k_b3 - x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[19]" valueReference="1628" description="(k_b3 + x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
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
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <ContinuousStateDerivative valueReference="841"/>
    <ContinuousStateDerivative valueReference="1097"/>
    <ContinuousStateDerivative valueReference="1353"/>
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
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="329"/>
    <InitialUnknown valueReference="585"/>
    <InitialUnknown valueReference="841"/>
    <InitialUnknown valueReference="1097"/>
    <InitialUnknown valueReference="1353"/>
    <EventIndicator valueReference="1610"/>
    <EventIndicator valueReference="1611"/>
    <EventIndicator valueReference="1612"/>
    <EventIndicator valueReference="1613"/>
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
  </ModelStructure>
</fmiModelDescription>
