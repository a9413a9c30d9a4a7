<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TvblfController" instantiationToken="{f1c394fd-a247-42ad-25fa-f69974a3c113}" description="Adaptive RBF neural-network backstepping controller with time-varying barrier Lyapunov functions for a hydraulic servo (model.md sections 2-3)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured">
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
    <Float64 name="gain.gamma1" valueReference="38" description="Constant gain gamma1 of beta1 = gamma1 + gbar1 (20), [M10]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="100"/>
    <Float64 name="gain.gamma2" valueReference="39" description="Constant gain gamma2 (20), [M11]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="20"/>
    <Float64 name="gain.gamma3" valueReference="40" description="Constant gain gamma3 (20), [M13]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.001" max="100000" start="20"/>
    <Float64 name="gain.delta1" valueReference="41" description="delta1 of gbar1 = sqrt(r1^2 + delta1) (20)" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.8"/>
    <Float64 name="gain.delta2" valueReference="42" description="delta2 of gbar2 (20)" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.7"/>
    <Float64 name="gain.delta3" valueReference="43" description="delta3 of gbar3 (20)" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000" start="0.6"/>
    <Float64 name="adapt.Theta1" valueReference="44" description="Adaptation gain Theta1 of W1 [M14]" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="1"/>
    <Float64 name="adapt.Theta2" valueReference="45" description="Adaptation gain Theta2 of W2 [M14]" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="1"/>
    <Float64 name="adapt.Theta3" valueReference="46" description="Adaptation gain Theta3 of W3 [M14]" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="1e-5"/>
    <Float64 name="adapt.sigma1" valueReference="47" description="sigma-modification sigma1 [M14]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="0.001"/>
    <Float64 name="adapt.sigma2" valueReference="48" description="sigma-modification sigma2 [M14]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="0.001"/>
    <Float64 name="adapt.sigma3" valueReference="49" description="sigma-modification sigma3 [M14]" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="1000" start="0.001"/>
    <Float64 name="adapt.M1" valueReference="50" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.M2" valueReference="51" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0"/>
    <Float64 name="adapt.mf3" valueReference="52" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.18"/>
    <Float64 name="adapt.W1_start" valueReference="53" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="7996.8"/>
    <Float64 name="adapt.W2_start" valueReference="54" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact" min="-1e9" max="1e9" start="0"/>
    <Float64 name="adapt.W3_start" valueReference="55" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact" min="0" max="1e9" start="0.75"/>
    <Boolean name="net.gaussian" valueReference="56" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="net.grid1" valueReference="57" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="parameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Int32 name="net.grid2" valueReference="58" description="Gaussian centres along X2 = x2/net.scale_x2" causality="parameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Int32 name="net.grid3" valueReference="59" description="Gaussian centres along X3 = x3/net.scale_x3" causality="parameter" variability="fixed" initial="exact" min="1" max="256" start="1"/>
    <Float64 name="net.scale_x1" valueReference="60" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10" start="0"/>
    <Float64 name="net.scale_x2" valueReference="61" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" max="100" start="0"/>
    <Float64 name="net.scale_x3" valueReference="62" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" max="100000" start="0"/>
    <Float64 name="net.span" valueReference="63" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Float64 name="net.width" valueReference="64" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000" start="1"/>
    <Boolean name="net.normalized" valueReference="65" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="net.Phi1" valueReference="66" description="Basis amplitude of network 1: Phi1 = Phi1 phi(X) (paper: constant 0.2)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="1"/>
    <Float64 name="net.Phi2" valueReference="67" description="Basis amplitude of network 2 (paper: 0.4)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="1"/>
    <Float64 name="net.Phi3" valueReference="68" description="Basis amplitude of network 3 (paper: 0.06)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000" start="1"/>
    <Float64 name="command.u_max" valueReference="69" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact" unit="V" min="0" max="1000" start="10"/>
    <Float64 name="g.Ps" valueReference="70" description="Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    <Float64 name="g.floor" valueReference="71" description="Lower bound of the pressure drop in g as a fraction of Ps (keeps g &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1" start="0.001"/>
    <Float64 name="solver.step" valueReference="72" description="Internal fixed RK4 step of the weight integration" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.1" start="1e-4"/>
    <Float64 name="weights.W1[1]" valueReference="73" description="Continuous state: weight 1 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[2]" valueReference="74" description="Continuous state: weight 2 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[3]" valueReference="75" description="Continuous state: weight 3 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[4]" valueReference="76" description="Continuous state: weight 4 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[5]" valueReference="77" description="Continuous state: weight 5 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[6]" valueReference="78" description="Continuous state: weight 6 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[7]" valueReference="79" description="Continuous state: weight 7 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[8]" valueReference="80" description="Continuous state: weight 8 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[9]" valueReference="81" description="Continuous state: weight 9 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[10]" valueReference="82" description="Continuous state: weight 10 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[11]" valueReference="83" description="Continuous state: weight 11 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[12]" valueReference="84" description="Continuous state: weight 12 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[13]" valueReference="85" description="Continuous state: weight 13 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[14]" valueReference="86" description="Continuous state: weight 14 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[15]" valueReference="87" description="Continuous state: weight 15 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[16]" valueReference="88" description="Continuous state: weight 16 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[17]" valueReference="89" description="Continuous state: weight 17 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[18]" valueReference="90" description="Continuous state: weight 18 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[19]" valueReference="91" description="Continuous state: weight 19 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[20]" valueReference="92" description="Continuous state: weight 20 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[21]" valueReference="93" description="Continuous state: weight 21 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[22]" valueReference="94" description="Continuous state: weight 22 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[23]" valueReference="95" description="Continuous state: weight 23 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[24]" valueReference="96" description="Continuous state: weight 24 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[25]" valueReference="97" description="Continuous state: weight 25 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[26]" valueReference="98" description="Continuous state: weight 26 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[27]" valueReference="99" description="Continuous state: weight 27 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[28]" valueReference="100" description="Continuous state: weight 28 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[29]" valueReference="101" description="Continuous state: weight 29 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[30]" valueReference="102" description="Continuous state: weight 30 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[31]" valueReference="103" description="Continuous state: weight 31 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[32]" valueReference="104" description="Continuous state: weight 32 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[33]" valueReference="105" description="Continuous state: weight 33 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[34]" valueReference="106" description="Continuous state: weight 34 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[35]" valueReference="107" description="Continuous state: weight 35 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[36]" valueReference="108" description="Continuous state: weight 36 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[37]" valueReference="109" description="Continuous state: weight 37 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[38]" valueReference="110" description="Continuous state: weight 38 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[39]" valueReference="111" description="Continuous state: weight 39 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[40]" valueReference="112" description="Continuous state: weight 40 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[41]" valueReference="113" description="Continuous state: weight 41 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[42]" valueReference="114" description="Continuous state: weight 42 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[43]" valueReference="115" description="Continuous state: weight 43 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[44]" valueReference="116" description="Continuous state: weight 44 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[45]" valueReference="117" description="Continuous state: weight 45 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[46]" valueReference="118" description="Continuous state: weight 46 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[47]" valueReference="119" description="Continuous state: weight 47 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[48]" valueReference="120" description="Continuous state: weight 48 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[49]" valueReference="121" description="Continuous state: weight 49 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[50]" valueReference="122" description="Continuous state: weight 50 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[51]" valueReference="123" description="Continuous state: weight 51 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[52]" valueReference="124" description="Continuous state: weight 52 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[53]" valueReference="125" description="Continuous state: weight 53 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[54]" valueReference="126" description="Continuous state: weight 54 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[55]" valueReference="127" description="Continuous state: weight 55 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[56]" valueReference="128" description="Continuous state: weight 56 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[57]" valueReference="129" description="Continuous state: weight 57 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[58]" valueReference="130" description="Continuous state: weight 58 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[59]" valueReference="131" description="Continuous state: weight 59 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[60]" valueReference="132" description="Continuous state: weight 60 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[61]" valueReference="133" description="Continuous state: weight 61 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[62]" valueReference="134" description="Continuous state: weight 62 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[63]" valueReference="135" description="Continuous state: weight 63 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[64]" valueReference="136" description="Continuous state: weight 64 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[65]" valueReference="137" description="Continuous state: weight 65 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[66]" valueReference="138" description="Continuous state: weight 66 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[67]" valueReference="139" description="Continuous state: weight 67 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[68]" valueReference="140" description="Continuous state: weight 68 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[69]" valueReference="141" description="Continuous state: weight 69 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[70]" valueReference="142" description="Continuous state: weight 70 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[71]" valueReference="143" description="Continuous state: weight 71 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[72]" valueReference="144" description="Continuous state: weight 72 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[73]" valueReference="145" description="Continuous state: weight 73 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[74]" valueReference="146" description="Continuous state: weight 74 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[75]" valueReference="147" description="Continuous state: weight 75 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[76]" valueReference="148" description="Continuous state: weight 76 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[77]" valueReference="149" description="Continuous state: weight 77 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[78]" valueReference="150" description="Continuous state: weight 78 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[79]" valueReference="151" description="Continuous state: weight 79 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[80]" valueReference="152" description="Continuous state: weight 80 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[81]" valueReference="153" description="Continuous state: weight 81 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[82]" valueReference="154" description="Continuous state: weight 82 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[83]" valueReference="155" description="Continuous state: weight 83 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[84]" valueReference="156" description="Continuous state: weight 84 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[85]" valueReference="157" description="Continuous state: weight 85 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[86]" valueReference="158" description="Continuous state: weight 86 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[87]" valueReference="159" description="Continuous state: weight 87 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[88]" valueReference="160" description="Continuous state: weight 88 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[89]" valueReference="161" description="Continuous state: weight 89 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[90]" valueReference="162" description="Continuous state: weight 90 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[91]" valueReference="163" description="Continuous state: weight 91 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[92]" valueReference="164" description="Continuous state: weight 92 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[93]" valueReference="165" description="Continuous state: weight 93 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[94]" valueReference="166" description="Continuous state: weight 94 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[95]" valueReference="167" description="Continuous state: weight 95 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[96]" valueReference="168" description="Continuous state: weight 96 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[97]" valueReference="169" description="Continuous state: weight 97 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[98]" valueReference="170" description="Continuous state: weight 98 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[99]" valueReference="171" description="Continuous state: weight 99 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[100]" valueReference="172" description="Continuous state: weight 100 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[101]" valueReference="173" description="Continuous state: weight 101 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[102]" valueReference="174" description="Continuous state: weight 102 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[103]" valueReference="175" description="Continuous state: weight 103 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[104]" valueReference="176" description="Continuous state: weight 104 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[105]" valueReference="177" description="Continuous state: weight 105 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[106]" valueReference="178" description="Continuous state: weight 106 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[107]" valueReference="179" description="Continuous state: weight 107 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[108]" valueReference="180" description="Continuous state: weight 108 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[109]" valueReference="181" description="Continuous state: weight 109 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[110]" valueReference="182" description="Continuous state: weight 110 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[111]" valueReference="183" description="Continuous state: weight 111 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[112]" valueReference="184" description="Continuous state: weight 112 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[113]" valueReference="185" description="Continuous state: weight 113 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[114]" valueReference="186" description="Continuous state: weight 114 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[115]" valueReference="187" description="Continuous state: weight 115 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[116]" valueReference="188" description="Continuous state: weight 116 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[117]" valueReference="189" description="Continuous state: weight 117 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[118]" valueReference="190" description="Continuous state: weight 118 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[119]" valueReference="191" description="Continuous state: weight 119 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[120]" valueReference="192" description="Continuous state: weight 120 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[121]" valueReference="193" description="Continuous state: weight 121 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[122]" valueReference="194" description="Continuous state: weight 122 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[123]" valueReference="195" description="Continuous state: weight 123 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[124]" valueReference="196" description="Continuous state: weight 124 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[125]" valueReference="197" description="Continuous state: weight 125 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[126]" valueReference="198" description="Continuous state: weight 126 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[127]" valueReference="199" description="Continuous state: weight 127 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[128]" valueReference="200" description="Continuous state: weight 128 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[129]" valueReference="201" description="Continuous state: weight 129 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[130]" valueReference="202" description="Continuous state: weight 130 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[131]" valueReference="203" description="Continuous state: weight 131 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[132]" valueReference="204" description="Continuous state: weight 132 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[133]" valueReference="205" description="Continuous state: weight 133 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[134]" valueReference="206" description="Continuous state: weight 134 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[135]" valueReference="207" description="Continuous state: weight 135 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[136]" valueReference="208" description="Continuous state: weight 136 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[137]" valueReference="209" description="Continuous state: weight 137 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[138]" valueReference="210" description="Continuous state: weight 138 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[139]" valueReference="211" description="Continuous state: weight 139 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[140]" valueReference="212" description="Continuous state: weight 140 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[141]" valueReference="213" description="Continuous state: weight 141 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[142]" valueReference="214" description="Continuous state: weight 142 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[143]" valueReference="215" description="Continuous state: weight 143 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[144]" valueReference="216" description="Continuous state: weight 144 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[145]" valueReference="217" description="Continuous state: weight 145 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[146]" valueReference="218" description="Continuous state: weight 146 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[147]" valueReference="219" description="Continuous state: weight 147 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[148]" valueReference="220" description="Continuous state: weight 148 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[149]" valueReference="221" description="Continuous state: weight 149 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[150]" valueReference="222" description="Continuous state: weight 150 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[151]" valueReference="223" description="Continuous state: weight 151 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[152]" valueReference="224" description="Continuous state: weight 152 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[153]" valueReference="225" description="Continuous state: weight 153 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[154]" valueReference="226" description="Continuous state: weight 154 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[155]" valueReference="227" description="Continuous state: weight 155 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[156]" valueReference="228" description="Continuous state: weight 156 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[157]" valueReference="229" description="Continuous state: weight 157 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[158]" valueReference="230" description="Continuous state: weight 158 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[159]" valueReference="231" description="Continuous state: weight 159 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[160]" valueReference="232" description="Continuous state: weight 160 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[161]" valueReference="233" description="Continuous state: weight 161 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[162]" valueReference="234" description="Continuous state: weight 162 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[163]" valueReference="235" description="Continuous state: weight 163 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[164]" valueReference="236" description="Continuous state: weight 164 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[165]" valueReference="237" description="Continuous state: weight 165 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[166]" valueReference="238" description="Continuous state: weight 166 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[167]" valueReference="239" description="Continuous state: weight 167 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[168]" valueReference="240" description="Continuous state: weight 168 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[169]" valueReference="241" description="Continuous state: weight 169 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[170]" valueReference="242" description="Continuous state: weight 170 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[171]" valueReference="243" description="Continuous state: weight 171 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[172]" valueReference="244" description="Continuous state: weight 172 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[173]" valueReference="245" description="Continuous state: weight 173 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[174]" valueReference="246" description="Continuous state: weight 174 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[175]" valueReference="247" description="Continuous state: weight 175 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[176]" valueReference="248" description="Continuous state: weight 176 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[177]" valueReference="249" description="Continuous state: weight 177 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[178]" valueReference="250" description="Continuous state: weight 178 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[179]" valueReference="251" description="Continuous state: weight 179 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[180]" valueReference="252" description="Continuous state: weight 180 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[181]" valueReference="253" description="Continuous state: weight 181 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[182]" valueReference="254" description="Continuous state: weight 182 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[183]" valueReference="255" description="Continuous state: weight 183 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[184]" valueReference="256" description="Continuous state: weight 184 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[185]" valueReference="257" description="Continuous state: weight 185 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[186]" valueReference="258" description="Continuous state: weight 186 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[187]" valueReference="259" description="Continuous state: weight 187 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[188]" valueReference="260" description="Continuous state: weight 188 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[189]" valueReference="261" description="Continuous state: weight 189 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[190]" valueReference="262" description="Continuous state: weight 190 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[191]" valueReference="263" description="Continuous state: weight 191 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[192]" valueReference="264" description="Continuous state: weight 192 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[193]" valueReference="265" description="Continuous state: weight 193 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[194]" valueReference="266" description="Continuous state: weight 194 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[195]" valueReference="267" description="Continuous state: weight 195 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[196]" valueReference="268" description="Continuous state: weight 196 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[197]" valueReference="269" description="Continuous state: weight 197 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[198]" valueReference="270" description="Continuous state: weight 198 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[199]" valueReference="271" description="Continuous state: weight 199 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[200]" valueReference="272" description="Continuous state: weight 200 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[201]" valueReference="273" description="Continuous state: weight 201 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[202]" valueReference="274" description="Continuous state: weight 202 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[203]" valueReference="275" description="Continuous state: weight 203 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[204]" valueReference="276" description="Continuous state: weight 204 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[205]" valueReference="277" description="Continuous state: weight 205 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[206]" valueReference="278" description="Continuous state: weight 206 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[207]" valueReference="279" description="Continuous state: weight 207 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[208]" valueReference="280" description="Continuous state: weight 208 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[209]" valueReference="281" description="Continuous state: weight 209 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[210]" valueReference="282" description="Continuous state: weight 210 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[211]" valueReference="283" description="Continuous state: weight 211 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[212]" valueReference="284" description="Continuous state: weight 212 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[213]" valueReference="285" description="Continuous state: weight 213 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[214]" valueReference="286" description="Continuous state: weight 214 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[215]" valueReference="287" description="Continuous state: weight 215 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[216]" valueReference="288" description="Continuous state: weight 216 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[217]" valueReference="289" description="Continuous state: weight 217 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[218]" valueReference="290" description="Continuous state: weight 218 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[219]" valueReference="291" description="Continuous state: weight 219 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[220]" valueReference="292" description="Continuous state: weight 220 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[221]" valueReference="293" description="Continuous state: weight 221 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[222]" valueReference="294" description="Continuous state: weight 222 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[223]" valueReference="295" description="Continuous state: weight 223 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[224]" valueReference="296" description="Continuous state: weight 224 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[225]" valueReference="297" description="Continuous state: weight 225 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[226]" valueReference="298" description="Continuous state: weight 226 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[227]" valueReference="299" description="Continuous state: weight 227 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[228]" valueReference="300" description="Continuous state: weight 228 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[229]" valueReference="301" description="Continuous state: weight 229 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[230]" valueReference="302" description="Continuous state: weight 230 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[231]" valueReference="303" description="Continuous state: weight 231 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[232]" valueReference="304" description="Continuous state: weight 232 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[233]" valueReference="305" description="Continuous state: weight 233 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[234]" valueReference="306" description="Continuous state: weight 234 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[235]" valueReference="307" description="Continuous state: weight 235 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[236]" valueReference="308" description="Continuous state: weight 236 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[237]" valueReference="309" description="Continuous state: weight 237 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[238]" valueReference="310" description="Continuous state: weight 238 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[239]" valueReference="311" description="Continuous state: weight 239 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[240]" valueReference="312" description="Continuous state: weight 240 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[241]" valueReference="313" description="Continuous state: weight 241 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[242]" valueReference="314" description="Continuous state: weight 242 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[243]" valueReference="315" description="Continuous state: weight 243 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[244]" valueReference="316" description="Continuous state: weight 244 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[245]" valueReference="317" description="Continuous state: weight 245 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[246]" valueReference="318" description="Continuous state: weight 246 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[247]" valueReference="319" description="Continuous state: weight 247 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[248]" valueReference="320" description="Continuous state: weight 248 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[249]" valueReference="321" description="Continuous state: weight 249 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[250]" valueReference="322" description="Continuous state: weight 250 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[251]" valueReference="323" description="Continuous state: weight 251 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[252]" valueReference="324" description="Continuous state: weight 252 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[253]" valueReference="325" description="Continuous state: weight 253 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[254]" valueReference="326" description="Continuous state: weight 254 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[255]" valueReference="327" description="Continuous state: weight 255 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W1[256]" valueReference="328" description="Continuous state: weight 256 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[1]" valueReference="329" description="Continuous state: weight 1 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[2]" valueReference="330" description="Continuous state: weight 2 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[3]" valueReference="331" description="Continuous state: weight 3 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[4]" valueReference="332" description="Continuous state: weight 4 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[5]" valueReference="333" description="Continuous state: weight 5 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[6]" valueReference="334" description="Continuous state: weight 6 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[7]" valueReference="335" description="Continuous state: weight 7 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[8]" valueReference="336" description="Continuous state: weight 8 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[9]" valueReference="337" description="Continuous state: weight 9 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[10]" valueReference="338" description="Continuous state: weight 10 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[11]" valueReference="339" description="Continuous state: weight 11 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[12]" valueReference="340" description="Continuous state: weight 12 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[13]" valueReference="341" description="Continuous state: weight 13 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[14]" valueReference="342" description="Continuous state: weight 14 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[15]" valueReference="343" description="Continuous state: weight 15 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[16]" valueReference="344" description="Continuous state: weight 16 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[17]" valueReference="345" description="Continuous state: weight 17 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[18]" valueReference="346" description="Continuous state: weight 18 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[19]" valueReference="347" description="Continuous state: weight 19 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[20]" valueReference="348" description="Continuous state: weight 20 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[21]" valueReference="349" description="Continuous state: weight 21 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[22]" valueReference="350" description="Continuous state: weight 22 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[23]" valueReference="351" description="Continuous state: weight 23 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[24]" valueReference="352" description="Continuous state: weight 24 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[25]" valueReference="353" description="Continuous state: weight 25 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[26]" valueReference="354" description="Continuous state: weight 26 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[27]" valueReference="355" description="Continuous state: weight 27 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[28]" valueReference="356" description="Continuous state: weight 28 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[29]" valueReference="357" description="Continuous state: weight 29 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[30]" valueReference="358" description="Continuous state: weight 30 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[31]" valueReference="359" description="Continuous state: weight 31 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[32]" valueReference="360" description="Continuous state: weight 32 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[33]" valueReference="361" description="Continuous state: weight 33 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[34]" valueReference="362" description="Continuous state: weight 34 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[35]" valueReference="363" description="Continuous state: weight 35 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[36]" valueReference="364" description="Continuous state: weight 36 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[37]" valueReference="365" description="Continuous state: weight 37 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[38]" valueReference="366" description="Continuous state: weight 38 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[39]" valueReference="367" description="Continuous state: weight 39 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[40]" valueReference="368" description="Continuous state: weight 40 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[41]" valueReference="369" description="Continuous state: weight 41 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[42]" valueReference="370" description="Continuous state: weight 42 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[43]" valueReference="371" description="Continuous state: weight 43 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[44]" valueReference="372" description="Continuous state: weight 44 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[45]" valueReference="373" description="Continuous state: weight 45 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[46]" valueReference="374" description="Continuous state: weight 46 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[47]" valueReference="375" description="Continuous state: weight 47 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[48]" valueReference="376" description="Continuous state: weight 48 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[49]" valueReference="377" description="Continuous state: weight 49 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[50]" valueReference="378" description="Continuous state: weight 50 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[51]" valueReference="379" description="Continuous state: weight 51 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[52]" valueReference="380" description="Continuous state: weight 52 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[53]" valueReference="381" description="Continuous state: weight 53 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[54]" valueReference="382" description="Continuous state: weight 54 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[55]" valueReference="383" description="Continuous state: weight 55 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[56]" valueReference="384" description="Continuous state: weight 56 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[57]" valueReference="385" description="Continuous state: weight 57 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[58]" valueReference="386" description="Continuous state: weight 58 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[59]" valueReference="387" description="Continuous state: weight 59 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[60]" valueReference="388" description="Continuous state: weight 60 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[61]" valueReference="389" description="Continuous state: weight 61 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[62]" valueReference="390" description="Continuous state: weight 62 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[63]" valueReference="391" description="Continuous state: weight 63 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[64]" valueReference="392" description="Continuous state: weight 64 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[65]" valueReference="393" description="Continuous state: weight 65 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[66]" valueReference="394" description="Continuous state: weight 66 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[67]" valueReference="395" description="Continuous state: weight 67 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[68]" valueReference="396" description="Continuous state: weight 68 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[69]" valueReference="397" description="Continuous state: weight 69 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[70]" valueReference="398" description="Continuous state: weight 70 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[71]" valueReference="399" description="Continuous state: weight 71 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[72]" valueReference="400" description="Continuous state: weight 72 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[73]" valueReference="401" description="Continuous state: weight 73 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[74]" valueReference="402" description="Continuous state: weight 74 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[75]" valueReference="403" description="Continuous state: weight 75 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[76]" valueReference="404" description="Continuous state: weight 76 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[77]" valueReference="405" description="Continuous state: weight 77 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[78]" valueReference="406" description="Continuous state: weight 78 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[79]" valueReference="407" description="Continuous state: weight 79 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[80]" valueReference="408" description="Continuous state: weight 80 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[81]" valueReference="409" description="Continuous state: weight 81 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[82]" valueReference="410" description="Continuous state: weight 82 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[83]" valueReference="411" description="Continuous state: weight 83 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[84]" valueReference="412" description="Continuous state: weight 84 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[85]" valueReference="413" description="Continuous state: weight 85 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[86]" valueReference="414" description="Continuous state: weight 86 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[87]" valueReference="415" description="Continuous state: weight 87 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[88]" valueReference="416" description="Continuous state: weight 88 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[89]" valueReference="417" description="Continuous state: weight 89 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[90]" valueReference="418" description="Continuous state: weight 90 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[91]" valueReference="419" description="Continuous state: weight 91 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[92]" valueReference="420" description="Continuous state: weight 92 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[93]" valueReference="421" description="Continuous state: weight 93 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[94]" valueReference="422" description="Continuous state: weight 94 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[95]" valueReference="423" description="Continuous state: weight 95 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[96]" valueReference="424" description="Continuous state: weight 96 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[97]" valueReference="425" description="Continuous state: weight 97 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[98]" valueReference="426" description="Continuous state: weight 98 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[99]" valueReference="427" description="Continuous state: weight 99 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[100]" valueReference="428" description="Continuous state: weight 100 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[101]" valueReference="429" description="Continuous state: weight 101 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[102]" valueReference="430" description="Continuous state: weight 102 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[103]" valueReference="431" description="Continuous state: weight 103 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[104]" valueReference="432" description="Continuous state: weight 104 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[105]" valueReference="433" description="Continuous state: weight 105 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[106]" valueReference="434" description="Continuous state: weight 106 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[107]" valueReference="435" description="Continuous state: weight 107 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[108]" valueReference="436" description="Continuous state: weight 108 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[109]" valueReference="437" description="Continuous state: weight 109 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[110]" valueReference="438" description="Continuous state: weight 110 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[111]" valueReference="439" description="Continuous state: weight 111 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[112]" valueReference="440" description="Continuous state: weight 112 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[113]" valueReference="441" description="Continuous state: weight 113 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[114]" valueReference="442" description="Continuous state: weight 114 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[115]" valueReference="443" description="Continuous state: weight 115 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[116]" valueReference="444" description="Continuous state: weight 116 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[117]" valueReference="445" description="Continuous state: weight 117 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[118]" valueReference="446" description="Continuous state: weight 118 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[119]" valueReference="447" description="Continuous state: weight 119 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[120]" valueReference="448" description="Continuous state: weight 120 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[121]" valueReference="449" description="Continuous state: weight 121 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[122]" valueReference="450" description="Continuous state: weight 122 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[123]" valueReference="451" description="Continuous state: weight 123 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[124]" valueReference="452" description="Continuous state: weight 124 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[125]" valueReference="453" description="Continuous state: weight 125 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[126]" valueReference="454" description="Continuous state: weight 126 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[127]" valueReference="455" description="Continuous state: weight 127 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[128]" valueReference="456" description="Continuous state: weight 128 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[129]" valueReference="457" description="Continuous state: weight 129 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[130]" valueReference="458" description="Continuous state: weight 130 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[131]" valueReference="459" description="Continuous state: weight 131 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[132]" valueReference="460" description="Continuous state: weight 132 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[133]" valueReference="461" description="Continuous state: weight 133 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[134]" valueReference="462" description="Continuous state: weight 134 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[135]" valueReference="463" description="Continuous state: weight 135 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[136]" valueReference="464" description="Continuous state: weight 136 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[137]" valueReference="465" description="Continuous state: weight 137 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[138]" valueReference="466" description="Continuous state: weight 138 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[139]" valueReference="467" description="Continuous state: weight 139 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[140]" valueReference="468" description="Continuous state: weight 140 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[141]" valueReference="469" description="Continuous state: weight 141 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[142]" valueReference="470" description="Continuous state: weight 142 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[143]" valueReference="471" description="Continuous state: weight 143 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[144]" valueReference="472" description="Continuous state: weight 144 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[145]" valueReference="473" description="Continuous state: weight 145 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[146]" valueReference="474" description="Continuous state: weight 146 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[147]" valueReference="475" description="Continuous state: weight 147 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[148]" valueReference="476" description="Continuous state: weight 148 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[149]" valueReference="477" description="Continuous state: weight 149 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[150]" valueReference="478" description="Continuous state: weight 150 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[151]" valueReference="479" description="Continuous state: weight 151 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[152]" valueReference="480" description="Continuous state: weight 152 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[153]" valueReference="481" description="Continuous state: weight 153 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[154]" valueReference="482" description="Continuous state: weight 154 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[155]" valueReference="483" description="Continuous state: weight 155 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[156]" valueReference="484" description="Continuous state: weight 156 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[157]" valueReference="485" description="Continuous state: weight 157 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[158]" valueReference="486" description="Continuous state: weight 158 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[159]" valueReference="487" description="Continuous state: weight 159 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[160]" valueReference="488" description="Continuous state: weight 160 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[161]" valueReference="489" description="Continuous state: weight 161 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[162]" valueReference="490" description="Continuous state: weight 162 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[163]" valueReference="491" description="Continuous state: weight 163 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[164]" valueReference="492" description="Continuous state: weight 164 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[165]" valueReference="493" description="Continuous state: weight 165 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[166]" valueReference="494" description="Continuous state: weight 166 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[167]" valueReference="495" description="Continuous state: weight 167 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[168]" valueReference="496" description="Continuous state: weight 168 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[169]" valueReference="497" description="Continuous state: weight 169 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[170]" valueReference="498" description="Continuous state: weight 170 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[171]" valueReference="499" description="Continuous state: weight 171 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[172]" valueReference="500" description="Continuous state: weight 172 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[173]" valueReference="501" description="Continuous state: weight 173 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[174]" valueReference="502" description="Continuous state: weight 174 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[175]" valueReference="503" description="Continuous state: weight 175 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[176]" valueReference="504" description="Continuous state: weight 176 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[177]" valueReference="505" description="Continuous state: weight 177 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[178]" valueReference="506" description="Continuous state: weight 178 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[179]" valueReference="507" description="Continuous state: weight 179 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[180]" valueReference="508" description="Continuous state: weight 180 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[181]" valueReference="509" description="Continuous state: weight 181 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[182]" valueReference="510" description="Continuous state: weight 182 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[183]" valueReference="511" description="Continuous state: weight 183 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[184]" valueReference="512" description="Continuous state: weight 184 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[185]" valueReference="513" description="Continuous state: weight 185 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[186]" valueReference="514" description="Continuous state: weight 186 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[187]" valueReference="515" description="Continuous state: weight 187 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[188]" valueReference="516" description="Continuous state: weight 188 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[189]" valueReference="517" description="Continuous state: weight 189 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[190]" valueReference="518" description="Continuous state: weight 190 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[191]" valueReference="519" description="Continuous state: weight 191 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[192]" valueReference="520" description="Continuous state: weight 192 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[193]" valueReference="521" description="Continuous state: weight 193 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[194]" valueReference="522" description="Continuous state: weight 194 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[195]" valueReference="523" description="Continuous state: weight 195 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[196]" valueReference="524" description="Continuous state: weight 196 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[197]" valueReference="525" description="Continuous state: weight 197 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[198]" valueReference="526" description="Continuous state: weight 198 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[199]" valueReference="527" description="Continuous state: weight 199 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[200]" valueReference="528" description="Continuous state: weight 200 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[201]" valueReference="529" description="Continuous state: weight 201 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[202]" valueReference="530" description="Continuous state: weight 202 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[203]" valueReference="531" description="Continuous state: weight 203 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[204]" valueReference="532" description="Continuous state: weight 204 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[205]" valueReference="533" description="Continuous state: weight 205 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[206]" valueReference="534" description="Continuous state: weight 206 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[207]" valueReference="535" description="Continuous state: weight 207 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[208]" valueReference="536" description="Continuous state: weight 208 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[209]" valueReference="537" description="Continuous state: weight 209 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[210]" valueReference="538" description="Continuous state: weight 210 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[211]" valueReference="539" description="Continuous state: weight 211 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[212]" valueReference="540" description="Continuous state: weight 212 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[213]" valueReference="541" description="Continuous state: weight 213 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[214]" valueReference="542" description="Continuous state: weight 214 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[215]" valueReference="543" description="Continuous state: weight 215 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[216]" valueReference="544" description="Continuous state: weight 216 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[217]" valueReference="545" description="Continuous state: weight 217 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[218]" valueReference="546" description="Continuous state: weight 218 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[219]" valueReference="547" description="Continuous state: weight 219 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[220]" valueReference="548" description="Continuous state: weight 220 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[221]" valueReference="549" description="Continuous state: weight 221 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[222]" valueReference="550" description="Continuous state: weight 222 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[223]" valueReference="551" description="Continuous state: weight 223 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[224]" valueReference="552" description="Continuous state: weight 224 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[225]" valueReference="553" description="Continuous state: weight 225 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[226]" valueReference="554" description="Continuous state: weight 226 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[227]" valueReference="555" description="Continuous state: weight 227 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[228]" valueReference="556" description="Continuous state: weight 228 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[229]" valueReference="557" description="Continuous state: weight 229 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[230]" valueReference="558" description="Continuous state: weight 230 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[231]" valueReference="559" description="Continuous state: weight 231 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[232]" valueReference="560" description="Continuous state: weight 232 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[233]" valueReference="561" description="Continuous state: weight 233 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[234]" valueReference="562" description="Continuous state: weight 234 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[235]" valueReference="563" description="Continuous state: weight 235 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[236]" valueReference="564" description="Continuous state: weight 236 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[237]" valueReference="565" description="Continuous state: weight 237 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[238]" valueReference="566" description="Continuous state: weight 238 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[239]" valueReference="567" description="Continuous state: weight 239 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[240]" valueReference="568" description="Continuous state: weight 240 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[241]" valueReference="569" description="Continuous state: weight 241 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[242]" valueReference="570" description="Continuous state: weight 242 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[243]" valueReference="571" description="Continuous state: weight 243 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[244]" valueReference="572" description="Continuous state: weight 244 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[245]" valueReference="573" description="Continuous state: weight 245 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[246]" valueReference="574" description="Continuous state: weight 246 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[247]" valueReference="575" description="Continuous state: weight 247 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[248]" valueReference="576" description="Continuous state: weight 248 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[249]" valueReference="577" description="Continuous state: weight 249 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[250]" valueReference="578" description="Continuous state: weight 250 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[251]" valueReference="579" description="Continuous state: weight 251 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[252]" valueReference="580" description="Continuous state: weight 252 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[253]" valueReference="581" description="Continuous state: weight 253 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[254]" valueReference="582" description="Continuous state: weight 254 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[255]" valueReference="583" description="Continuous state: weight 255 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W2[256]" valueReference="584" description="Continuous state: weight 256 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[1]" valueReference="585" description="Continuous state: weight 1 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[2]" valueReference="586" description="Continuous state: weight 2 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[3]" valueReference="587" description="Continuous state: weight 3 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[4]" valueReference="588" description="Continuous state: weight 4 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[5]" valueReference="589" description="Continuous state: weight 5 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[6]" valueReference="590" description="Continuous state: weight 6 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[7]" valueReference="591" description="Continuous state: weight 7 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[8]" valueReference="592" description="Continuous state: weight 8 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[9]" valueReference="593" description="Continuous state: weight 9 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[10]" valueReference="594" description="Continuous state: weight 10 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[11]" valueReference="595" description="Continuous state: weight 11 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[12]" valueReference="596" description="Continuous state: weight 12 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[13]" valueReference="597" description="Continuous state: weight 13 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[14]" valueReference="598" description="Continuous state: weight 14 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[15]" valueReference="599" description="Continuous state: weight 15 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[16]" valueReference="600" description="Continuous state: weight 16 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[17]" valueReference="601" description="Continuous state: weight 17 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[18]" valueReference="602" description="Continuous state: weight 18 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[19]" valueReference="603" description="Continuous state: weight 19 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[20]" valueReference="604" description="Continuous state: weight 20 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[21]" valueReference="605" description="Continuous state: weight 21 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[22]" valueReference="606" description="Continuous state: weight 22 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[23]" valueReference="607" description="Continuous state: weight 23 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[24]" valueReference="608" description="Continuous state: weight 24 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[25]" valueReference="609" description="Continuous state: weight 25 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[26]" valueReference="610" description="Continuous state: weight 26 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[27]" valueReference="611" description="Continuous state: weight 27 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[28]" valueReference="612" description="Continuous state: weight 28 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[29]" valueReference="613" description="Continuous state: weight 29 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[30]" valueReference="614" description="Continuous state: weight 30 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[31]" valueReference="615" description="Continuous state: weight 31 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[32]" valueReference="616" description="Continuous state: weight 32 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[33]" valueReference="617" description="Continuous state: weight 33 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[34]" valueReference="618" description="Continuous state: weight 34 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[35]" valueReference="619" description="Continuous state: weight 35 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[36]" valueReference="620" description="Continuous state: weight 36 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[37]" valueReference="621" description="Continuous state: weight 37 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[38]" valueReference="622" description="Continuous state: weight 38 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[39]" valueReference="623" description="Continuous state: weight 39 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[40]" valueReference="624" description="Continuous state: weight 40 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[41]" valueReference="625" description="Continuous state: weight 41 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[42]" valueReference="626" description="Continuous state: weight 42 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[43]" valueReference="627" description="Continuous state: weight 43 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[44]" valueReference="628" description="Continuous state: weight 44 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[45]" valueReference="629" description="Continuous state: weight 45 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[46]" valueReference="630" description="Continuous state: weight 46 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[47]" valueReference="631" description="Continuous state: weight 47 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[48]" valueReference="632" description="Continuous state: weight 48 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[49]" valueReference="633" description="Continuous state: weight 49 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[50]" valueReference="634" description="Continuous state: weight 50 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[51]" valueReference="635" description="Continuous state: weight 51 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[52]" valueReference="636" description="Continuous state: weight 52 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[53]" valueReference="637" description="Continuous state: weight 53 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[54]" valueReference="638" description="Continuous state: weight 54 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[55]" valueReference="639" description="Continuous state: weight 55 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[56]" valueReference="640" description="Continuous state: weight 56 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[57]" valueReference="641" description="Continuous state: weight 57 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[58]" valueReference="642" description="Continuous state: weight 58 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[59]" valueReference="643" description="Continuous state: weight 59 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[60]" valueReference="644" description="Continuous state: weight 60 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[61]" valueReference="645" description="Continuous state: weight 61 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[62]" valueReference="646" description="Continuous state: weight 62 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[63]" valueReference="647" description="Continuous state: weight 63 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[64]" valueReference="648" description="Continuous state: weight 64 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[65]" valueReference="649" description="Continuous state: weight 65 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[66]" valueReference="650" description="Continuous state: weight 66 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[67]" valueReference="651" description="Continuous state: weight 67 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[68]" valueReference="652" description="Continuous state: weight 68 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[69]" valueReference="653" description="Continuous state: weight 69 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[70]" valueReference="654" description="Continuous state: weight 70 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[71]" valueReference="655" description="Continuous state: weight 71 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[72]" valueReference="656" description="Continuous state: weight 72 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[73]" valueReference="657" description="Continuous state: weight 73 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[74]" valueReference="658" description="Continuous state: weight 74 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[75]" valueReference="659" description="Continuous state: weight 75 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[76]" valueReference="660" description="Continuous state: weight 76 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[77]" valueReference="661" description="Continuous state: weight 77 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[78]" valueReference="662" description="Continuous state: weight 78 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[79]" valueReference="663" description="Continuous state: weight 79 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[80]" valueReference="664" description="Continuous state: weight 80 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[81]" valueReference="665" description="Continuous state: weight 81 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[82]" valueReference="666" description="Continuous state: weight 82 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[83]" valueReference="667" description="Continuous state: weight 83 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[84]" valueReference="668" description="Continuous state: weight 84 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[85]" valueReference="669" description="Continuous state: weight 85 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[86]" valueReference="670" description="Continuous state: weight 86 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[87]" valueReference="671" description="Continuous state: weight 87 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[88]" valueReference="672" description="Continuous state: weight 88 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[89]" valueReference="673" description="Continuous state: weight 89 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[90]" valueReference="674" description="Continuous state: weight 90 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[91]" valueReference="675" description="Continuous state: weight 91 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[92]" valueReference="676" description="Continuous state: weight 92 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[93]" valueReference="677" description="Continuous state: weight 93 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[94]" valueReference="678" description="Continuous state: weight 94 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[95]" valueReference="679" description="Continuous state: weight 95 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[96]" valueReference="680" description="Continuous state: weight 96 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[97]" valueReference="681" description="Continuous state: weight 97 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[98]" valueReference="682" description="Continuous state: weight 98 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[99]" valueReference="683" description="Continuous state: weight 99 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[100]" valueReference="684" description="Continuous state: weight 100 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[101]" valueReference="685" description="Continuous state: weight 101 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[102]" valueReference="686" description="Continuous state: weight 102 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[103]" valueReference="687" description="Continuous state: weight 103 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[104]" valueReference="688" description="Continuous state: weight 104 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[105]" valueReference="689" description="Continuous state: weight 105 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[106]" valueReference="690" description="Continuous state: weight 106 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[107]" valueReference="691" description="Continuous state: weight 107 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[108]" valueReference="692" description="Continuous state: weight 108 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[109]" valueReference="693" description="Continuous state: weight 109 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[110]" valueReference="694" description="Continuous state: weight 110 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[111]" valueReference="695" description="Continuous state: weight 111 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[112]" valueReference="696" description="Continuous state: weight 112 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[113]" valueReference="697" description="Continuous state: weight 113 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[114]" valueReference="698" description="Continuous state: weight 114 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[115]" valueReference="699" description="Continuous state: weight 115 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[116]" valueReference="700" description="Continuous state: weight 116 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[117]" valueReference="701" description="Continuous state: weight 117 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[118]" valueReference="702" description="Continuous state: weight 118 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[119]" valueReference="703" description="Continuous state: weight 119 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[120]" valueReference="704" description="Continuous state: weight 120 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[121]" valueReference="705" description="Continuous state: weight 121 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[122]" valueReference="706" description="Continuous state: weight 122 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[123]" valueReference="707" description="Continuous state: weight 123 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[124]" valueReference="708" description="Continuous state: weight 124 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[125]" valueReference="709" description="Continuous state: weight 125 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[126]" valueReference="710" description="Continuous state: weight 126 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[127]" valueReference="711" description="Continuous state: weight 127 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[128]" valueReference="712" description="Continuous state: weight 128 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[129]" valueReference="713" description="Continuous state: weight 129 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[130]" valueReference="714" description="Continuous state: weight 130 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[131]" valueReference="715" description="Continuous state: weight 131 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[132]" valueReference="716" description="Continuous state: weight 132 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[133]" valueReference="717" description="Continuous state: weight 133 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[134]" valueReference="718" description="Continuous state: weight 134 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[135]" valueReference="719" description="Continuous state: weight 135 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[136]" valueReference="720" description="Continuous state: weight 136 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[137]" valueReference="721" description="Continuous state: weight 137 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[138]" valueReference="722" description="Continuous state: weight 138 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[139]" valueReference="723" description="Continuous state: weight 139 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[140]" valueReference="724" description="Continuous state: weight 140 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[141]" valueReference="725" description="Continuous state: weight 141 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[142]" valueReference="726" description="Continuous state: weight 142 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[143]" valueReference="727" description="Continuous state: weight 143 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[144]" valueReference="728" description="Continuous state: weight 144 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[145]" valueReference="729" description="Continuous state: weight 145 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[146]" valueReference="730" description="Continuous state: weight 146 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[147]" valueReference="731" description="Continuous state: weight 147 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[148]" valueReference="732" description="Continuous state: weight 148 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[149]" valueReference="733" description="Continuous state: weight 149 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[150]" valueReference="734" description="Continuous state: weight 150 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[151]" valueReference="735" description="Continuous state: weight 151 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[152]" valueReference="736" description="Continuous state: weight 152 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[153]" valueReference="737" description="Continuous state: weight 153 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[154]" valueReference="738" description="Continuous state: weight 154 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[155]" valueReference="739" description="Continuous state: weight 155 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[156]" valueReference="740" description="Continuous state: weight 156 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[157]" valueReference="741" description="Continuous state: weight 157 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[158]" valueReference="742" description="Continuous state: weight 158 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[159]" valueReference="743" description="Continuous state: weight 159 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[160]" valueReference="744" description="Continuous state: weight 160 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[161]" valueReference="745" description="Continuous state: weight 161 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[162]" valueReference="746" description="Continuous state: weight 162 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[163]" valueReference="747" description="Continuous state: weight 163 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[164]" valueReference="748" description="Continuous state: weight 164 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[165]" valueReference="749" description="Continuous state: weight 165 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[166]" valueReference="750" description="Continuous state: weight 166 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[167]" valueReference="751" description="Continuous state: weight 167 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[168]" valueReference="752" description="Continuous state: weight 168 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[169]" valueReference="753" description="Continuous state: weight 169 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[170]" valueReference="754" description="Continuous state: weight 170 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[171]" valueReference="755" description="Continuous state: weight 171 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[172]" valueReference="756" description="Continuous state: weight 172 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[173]" valueReference="757" description="Continuous state: weight 173 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[174]" valueReference="758" description="Continuous state: weight 174 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[175]" valueReference="759" description="Continuous state: weight 175 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[176]" valueReference="760" description="Continuous state: weight 176 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[177]" valueReference="761" description="Continuous state: weight 177 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[178]" valueReference="762" description="Continuous state: weight 178 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[179]" valueReference="763" description="Continuous state: weight 179 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[180]" valueReference="764" description="Continuous state: weight 180 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[181]" valueReference="765" description="Continuous state: weight 181 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[182]" valueReference="766" description="Continuous state: weight 182 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[183]" valueReference="767" description="Continuous state: weight 183 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[184]" valueReference="768" description="Continuous state: weight 184 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[185]" valueReference="769" description="Continuous state: weight 185 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[186]" valueReference="770" description="Continuous state: weight 186 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[187]" valueReference="771" description="Continuous state: weight 187 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[188]" valueReference="772" description="Continuous state: weight 188 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[189]" valueReference="773" description="Continuous state: weight 189 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[190]" valueReference="774" description="Continuous state: weight 190 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[191]" valueReference="775" description="Continuous state: weight 191 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[192]" valueReference="776" description="Continuous state: weight 192 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[193]" valueReference="777" description="Continuous state: weight 193 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[194]" valueReference="778" description="Continuous state: weight 194 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[195]" valueReference="779" description="Continuous state: weight 195 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[196]" valueReference="780" description="Continuous state: weight 196 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[197]" valueReference="781" description="Continuous state: weight 197 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[198]" valueReference="782" description="Continuous state: weight 198 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[199]" valueReference="783" description="Continuous state: weight 199 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[200]" valueReference="784" description="Continuous state: weight 200 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[201]" valueReference="785" description="Continuous state: weight 201 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[202]" valueReference="786" description="Continuous state: weight 202 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[203]" valueReference="787" description="Continuous state: weight 203 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[204]" valueReference="788" description="Continuous state: weight 204 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[205]" valueReference="789" description="Continuous state: weight 205 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[206]" valueReference="790" description="Continuous state: weight 206 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[207]" valueReference="791" description="Continuous state: weight 207 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[208]" valueReference="792" description="Continuous state: weight 208 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[209]" valueReference="793" description="Continuous state: weight 209 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[210]" valueReference="794" description="Continuous state: weight 210 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[211]" valueReference="795" description="Continuous state: weight 211 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[212]" valueReference="796" description="Continuous state: weight 212 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[213]" valueReference="797" description="Continuous state: weight 213 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[214]" valueReference="798" description="Continuous state: weight 214 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[215]" valueReference="799" description="Continuous state: weight 215 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[216]" valueReference="800" description="Continuous state: weight 216 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[217]" valueReference="801" description="Continuous state: weight 217 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[218]" valueReference="802" description="Continuous state: weight 218 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[219]" valueReference="803" description="Continuous state: weight 219 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[220]" valueReference="804" description="Continuous state: weight 220 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[221]" valueReference="805" description="Continuous state: weight 221 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[222]" valueReference="806" description="Continuous state: weight 222 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[223]" valueReference="807" description="Continuous state: weight 223 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[224]" valueReference="808" description="Continuous state: weight 224 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[225]" valueReference="809" description="Continuous state: weight 225 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[226]" valueReference="810" description="Continuous state: weight 226 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[227]" valueReference="811" description="Continuous state: weight 227 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[228]" valueReference="812" description="Continuous state: weight 228 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[229]" valueReference="813" description="Continuous state: weight 229 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[230]" valueReference="814" description="Continuous state: weight 230 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[231]" valueReference="815" description="Continuous state: weight 231 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[232]" valueReference="816" description="Continuous state: weight 232 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[233]" valueReference="817" description="Continuous state: weight 233 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[234]" valueReference="818" description="Continuous state: weight 234 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[235]" valueReference="819" description="Continuous state: weight 235 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[236]" valueReference="820" description="Continuous state: weight 236 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[237]" valueReference="821" description="Continuous state: weight 237 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[238]" valueReference="822" description="Continuous state: weight 238 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[239]" valueReference="823" description="Continuous state: weight 239 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[240]" valueReference="824" description="Continuous state: weight 240 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[241]" valueReference="825" description="Continuous state: weight 241 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[242]" valueReference="826" description="Continuous state: weight 242 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[243]" valueReference="827" description="Continuous state: weight 243 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[244]" valueReference="828" description="Continuous state: weight 244 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[245]" valueReference="829" description="Continuous state: weight 245 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[246]" valueReference="830" description="Continuous state: weight 246 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[247]" valueReference="831" description="Continuous state: weight 247 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[248]" valueReference="832" description="Continuous state: weight 248 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[249]" valueReference="833" description="Continuous state: weight 249 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[250]" valueReference="834" description="Continuous state: weight 250 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[251]" valueReference="835" description="Continuous state: weight 251 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[252]" valueReference="836" description="Continuous state: weight 252 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[253]" valueReference="837" description="Continuous state: weight 253 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[254]" valueReference="838" description="Continuous state: weight 254 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[255]" valueReference="839" description="Continuous state: weight 255 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="weights.W3[256]" valueReference="840" description="Continuous state: weight 256 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated" nominal="1"/>
    <Float64 name="der(weights.W1[1])" valueReference="841" description="Time derivative of weights.W1[1]" causality="local" variability="continuous" initial="calculated" derivative="73"/>
    <Float64 name="der(weights.W1[2])" valueReference="842" description="Time derivative of weights.W1[2]" causality="local" variability="continuous" initial="calculated" derivative="74"/>
    <Float64 name="der(weights.W1[3])" valueReference="843" description="Time derivative of weights.W1[3]" causality="local" variability="continuous" initial="calculated" derivative="75"/>
    <Float64 name="der(weights.W1[4])" valueReference="844" description="Time derivative of weights.W1[4]" causality="local" variability="continuous" initial="calculated" derivative="76"/>
    <Float64 name="der(weights.W1[5])" valueReference="845" description="Time derivative of weights.W1[5]" causality="local" variability="continuous" initial="calculated" derivative="77"/>
    <Float64 name="der(weights.W1[6])" valueReference="846" description="Time derivative of weights.W1[6]" causality="local" variability="continuous" initial="calculated" derivative="78"/>
    <Float64 name="der(weights.W1[7])" valueReference="847" description="Time derivative of weights.W1[7]" causality="local" variability="continuous" initial="calculated" derivative="79"/>
    <Float64 name="der(weights.W1[8])" valueReference="848" description="Time derivative of weights.W1[8]" causality="local" variability="continuous" initial="calculated" derivative="80"/>
    <Float64 name="der(weights.W1[9])" valueReference="849" description="Time derivative of weights.W1[9]" causality="local" variability="continuous" initial="calculated" derivative="81"/>
    <Float64 name="der(weights.W1[10])" valueReference="850" description="Time derivative of weights.W1[10]" causality="local" variability="continuous" initial="calculated" derivative="82"/>
    <Float64 name="der(weights.W1[11])" valueReference="851" description="Time derivative of weights.W1[11]" causality="local" variability="continuous" initial="calculated" derivative="83"/>
    <Float64 name="der(weights.W1[12])" valueReference="852" description="Time derivative of weights.W1[12]" causality="local" variability="continuous" initial="calculated" derivative="84"/>
    <Float64 name="der(weights.W1[13])" valueReference="853" description="Time derivative of weights.W1[13]" causality="local" variability="continuous" initial="calculated" derivative="85"/>
    <Float64 name="der(weights.W1[14])" valueReference="854" description="Time derivative of weights.W1[14]" causality="local" variability="continuous" initial="calculated" derivative="86"/>
    <Float64 name="der(weights.W1[15])" valueReference="855" description="Time derivative of weights.W1[15]" causality="local" variability="continuous" initial="calculated" derivative="87"/>
    <Float64 name="der(weights.W1[16])" valueReference="856" description="Time derivative of weights.W1[16]" causality="local" variability="continuous" initial="calculated" derivative="88"/>
    <Float64 name="der(weights.W1[17])" valueReference="857" description="Time derivative of weights.W1[17]" causality="local" variability="continuous" initial="calculated" derivative="89"/>
    <Float64 name="der(weights.W1[18])" valueReference="858" description="Time derivative of weights.W1[18]" causality="local" variability="continuous" initial="calculated" derivative="90"/>
    <Float64 name="der(weights.W1[19])" valueReference="859" description="Time derivative of weights.W1[19]" causality="local" variability="continuous" initial="calculated" derivative="91"/>
    <Float64 name="der(weights.W1[20])" valueReference="860" description="Time derivative of weights.W1[20]" causality="local" variability="continuous" initial="calculated" derivative="92"/>
    <Float64 name="der(weights.W1[21])" valueReference="861" description="Time derivative of weights.W1[21]" causality="local" variability="continuous" initial="calculated" derivative="93"/>
    <Float64 name="der(weights.W1[22])" valueReference="862" description="Time derivative of weights.W1[22]" causality="local" variability="continuous" initial="calculated" derivative="94"/>
    <Float64 name="der(weights.W1[23])" valueReference="863" description="Time derivative of weights.W1[23]" causality="local" variability="continuous" initial="calculated" derivative="95"/>
    <Float64 name="der(weights.W1[24])" valueReference="864" description="Time derivative of weights.W1[24]" causality="local" variability="continuous" initial="calculated" derivative="96"/>
    <Float64 name="der(weights.W1[25])" valueReference="865" description="Time derivative of weights.W1[25]" causality="local" variability="continuous" initial="calculated" derivative="97"/>
    <Float64 name="der(weights.W1[26])" valueReference="866" description="Time derivative of weights.W1[26]" causality="local" variability="continuous" initial="calculated" derivative="98"/>
    <Float64 name="der(weights.W1[27])" valueReference="867" description="Time derivative of weights.W1[27]" causality="local" variability="continuous" initial="calculated" derivative="99"/>
    <Float64 name="der(weights.W1[28])" valueReference="868" description="Time derivative of weights.W1[28]" causality="local" variability="continuous" initial="calculated" derivative="100"/>
    <Float64 name="der(weights.W1[29])" valueReference="869" description="Time derivative of weights.W1[29]" causality="local" variability="continuous" initial="calculated" derivative="101"/>
    <Float64 name="der(weights.W1[30])" valueReference="870" description="Time derivative of weights.W1[30]" causality="local" variability="continuous" initial="calculated" derivative="102"/>
    <Float64 name="der(weights.W1[31])" valueReference="871" description="Time derivative of weights.W1[31]" causality="local" variability="continuous" initial="calculated" derivative="103"/>
    <Float64 name="der(weights.W1[32])" valueReference="872" description="Time derivative of weights.W1[32]" causality="local" variability="continuous" initial="calculated" derivative="104"/>
    <Float64 name="der(weights.W1[33])" valueReference="873" description="Time derivative of weights.W1[33]" causality="local" variability="continuous" initial="calculated" derivative="105"/>
    <Float64 name="der(weights.W1[34])" valueReference="874" description="Time derivative of weights.W1[34]" causality="local" variability="continuous" initial="calculated" derivative="106"/>
    <Float64 name="der(weights.W1[35])" valueReference="875" description="Time derivative of weights.W1[35]" causality="local" variability="continuous" initial="calculated" derivative="107"/>
    <Float64 name="der(weights.W1[36])" valueReference="876" description="Time derivative of weights.W1[36]" causality="local" variability="continuous" initial="calculated" derivative="108"/>
    <Float64 name="der(weights.W1[37])" valueReference="877" description="Time derivative of weights.W1[37]" causality="local" variability="continuous" initial="calculated" derivative="109"/>
    <Float64 name="der(weights.W1[38])" valueReference="878" description="Time derivative of weights.W1[38]" causality="local" variability="continuous" initial="calculated" derivative="110"/>
    <Float64 name="der(weights.W1[39])" valueReference="879" description="Time derivative of weights.W1[39]" causality="local" variability="continuous" initial="calculated" derivative="111"/>
    <Float64 name="der(weights.W1[40])" valueReference="880" description="Time derivative of weights.W1[40]" causality="local" variability="continuous" initial="calculated" derivative="112"/>
    <Float64 name="der(weights.W1[41])" valueReference="881" description="Time derivative of weights.W1[41]" causality="local" variability="continuous" initial="calculated" derivative="113"/>
    <Float64 name="der(weights.W1[42])" valueReference="882" description="Time derivative of weights.W1[42]" causality="local" variability="continuous" initial="calculated" derivative="114"/>
    <Float64 name="der(weights.W1[43])" valueReference="883" description="Time derivative of weights.W1[43]" causality="local" variability="continuous" initial="calculated" derivative="115"/>
    <Float64 name="der(weights.W1[44])" valueReference="884" description="Time derivative of weights.W1[44]" causality="local" variability="continuous" initial="calculated" derivative="116"/>
    <Float64 name="der(weights.W1[45])" valueReference="885" description="Time derivative of weights.W1[45]" causality="local" variability="continuous" initial="calculated" derivative="117"/>
    <Float64 name="der(weights.W1[46])" valueReference="886" description="Time derivative of weights.W1[46]" causality="local" variability="continuous" initial="calculated" derivative="118"/>
    <Float64 name="der(weights.W1[47])" valueReference="887" description="Time derivative of weights.W1[47]" causality="local" variability="continuous" initial="calculated" derivative="119"/>
    <Float64 name="der(weights.W1[48])" valueReference="888" description="Time derivative of weights.W1[48]" causality="local" variability="continuous" initial="calculated" derivative="120"/>
    <Float64 name="der(weights.W1[49])" valueReference="889" description="Time derivative of weights.W1[49]" causality="local" variability="continuous" initial="calculated" derivative="121"/>
    <Float64 name="der(weights.W1[50])" valueReference="890" description="Time derivative of weights.W1[50]" causality="local" variability="continuous" initial="calculated" derivative="122"/>
    <Float64 name="der(weights.W1[51])" valueReference="891" description="Time derivative of weights.W1[51]" causality="local" variability="continuous" initial="calculated" derivative="123"/>
    <Float64 name="der(weights.W1[52])" valueReference="892" description="Time derivative of weights.W1[52]" causality="local" variability="continuous" initial="calculated" derivative="124"/>
    <Float64 name="der(weights.W1[53])" valueReference="893" description="Time derivative of weights.W1[53]" causality="local" variability="continuous" initial="calculated" derivative="125"/>
    <Float64 name="der(weights.W1[54])" valueReference="894" description="Time derivative of weights.W1[54]" causality="local" variability="continuous" initial="calculated" derivative="126"/>
    <Float64 name="der(weights.W1[55])" valueReference="895" description="Time derivative of weights.W1[55]" causality="local" variability="continuous" initial="calculated" derivative="127"/>
    <Float64 name="der(weights.W1[56])" valueReference="896" description="Time derivative of weights.W1[56]" causality="local" variability="continuous" initial="calculated" derivative="128"/>
    <Float64 name="der(weights.W1[57])" valueReference="897" description="Time derivative of weights.W1[57]" causality="local" variability="continuous" initial="calculated" derivative="129"/>
    <Float64 name="der(weights.W1[58])" valueReference="898" description="Time derivative of weights.W1[58]" causality="local" variability="continuous" initial="calculated" derivative="130"/>
    <Float64 name="der(weights.W1[59])" valueReference="899" description="Time derivative of weights.W1[59]" causality="local" variability="continuous" initial="calculated" derivative="131"/>
    <Float64 name="der(weights.W1[60])" valueReference="900" description="Time derivative of weights.W1[60]" causality="local" variability="continuous" initial="calculated" derivative="132"/>
    <Float64 name="der(weights.W1[61])" valueReference="901" description="Time derivative of weights.W1[61]" causality="local" variability="continuous" initial="calculated" derivative="133"/>
    <Float64 name="der(weights.W1[62])" valueReference="902" description="Time derivative of weights.W1[62]" causality="local" variability="continuous" initial="calculated" derivative="134"/>
    <Float64 name="der(weights.W1[63])" valueReference="903" description="Time derivative of weights.W1[63]" causality="local" variability="continuous" initial="calculated" derivative="135"/>
    <Float64 name="der(weights.W1[64])" valueReference="904" description="Time derivative of weights.W1[64]" causality="local" variability="continuous" initial="calculated" derivative="136"/>
    <Float64 name="der(weights.W1[65])" valueReference="905" description="Time derivative of weights.W1[65]" causality="local" variability="continuous" initial="calculated" derivative="137"/>
    <Float64 name="der(weights.W1[66])" valueReference="906" description="Time derivative of weights.W1[66]" causality="local" variability="continuous" initial="calculated" derivative="138"/>
    <Float64 name="der(weights.W1[67])" valueReference="907" description="Time derivative of weights.W1[67]" causality="local" variability="continuous" initial="calculated" derivative="139"/>
    <Float64 name="der(weights.W1[68])" valueReference="908" description="Time derivative of weights.W1[68]" causality="local" variability="continuous" initial="calculated" derivative="140"/>
    <Float64 name="der(weights.W1[69])" valueReference="909" description="Time derivative of weights.W1[69]" causality="local" variability="continuous" initial="calculated" derivative="141"/>
    <Float64 name="der(weights.W1[70])" valueReference="910" description="Time derivative of weights.W1[70]" causality="local" variability="continuous" initial="calculated" derivative="142"/>
    <Float64 name="der(weights.W1[71])" valueReference="911" description="Time derivative of weights.W1[71]" causality="local" variability="continuous" initial="calculated" derivative="143"/>
    <Float64 name="der(weights.W1[72])" valueReference="912" description="Time derivative of weights.W1[72]" causality="local" variability="continuous" initial="calculated" derivative="144"/>
    <Float64 name="der(weights.W1[73])" valueReference="913" description="Time derivative of weights.W1[73]" causality="local" variability="continuous" initial="calculated" derivative="145"/>
    <Float64 name="der(weights.W1[74])" valueReference="914" description="Time derivative of weights.W1[74]" causality="local" variability="continuous" initial="calculated" derivative="146"/>
    <Float64 name="der(weights.W1[75])" valueReference="915" description="Time derivative of weights.W1[75]" causality="local" variability="continuous" initial="calculated" derivative="147"/>
    <Float64 name="der(weights.W1[76])" valueReference="916" description="Time derivative of weights.W1[76]" causality="local" variability="continuous" initial="calculated" derivative="148"/>
    <Float64 name="der(weights.W1[77])" valueReference="917" description="Time derivative of weights.W1[77]" causality="local" variability="continuous" initial="calculated" derivative="149"/>
    <Float64 name="der(weights.W1[78])" valueReference="918" description="Time derivative of weights.W1[78]" causality="local" variability="continuous" initial="calculated" derivative="150"/>
    <Float64 name="der(weights.W1[79])" valueReference="919" description="Time derivative of weights.W1[79]" causality="local" variability="continuous" initial="calculated" derivative="151"/>
    <Float64 name="der(weights.W1[80])" valueReference="920" description="Time derivative of weights.W1[80]" causality="local" variability="continuous" initial="calculated" derivative="152"/>
    <Float64 name="der(weights.W1[81])" valueReference="921" description="Time derivative of weights.W1[81]" causality="local" variability="continuous" initial="calculated" derivative="153"/>
    <Float64 name="der(weights.W1[82])" valueReference="922" description="Time derivative of weights.W1[82]" causality="local" variability="continuous" initial="calculated" derivative="154"/>
    <Float64 name="der(weights.W1[83])" valueReference="923" description="Time derivative of weights.W1[83]" causality="local" variability="continuous" initial="calculated" derivative="155"/>
    <Float64 name="der(weights.W1[84])" valueReference="924" description="Time derivative of weights.W1[84]" causality="local" variability="continuous" initial="calculated" derivative="156"/>
    <Float64 name="der(weights.W1[85])" valueReference="925" description="Time derivative of weights.W1[85]" causality="local" variability="continuous" initial="calculated" derivative="157"/>
    <Float64 name="der(weights.W1[86])" valueReference="926" description="Time derivative of weights.W1[86]" causality="local" variability="continuous" initial="calculated" derivative="158"/>
    <Float64 name="der(weights.W1[87])" valueReference="927" description="Time derivative of weights.W1[87]" causality="local" variability="continuous" initial="calculated" derivative="159"/>
    <Float64 name="der(weights.W1[88])" valueReference="928" description="Time derivative of weights.W1[88]" causality="local" variability="continuous" initial="calculated" derivative="160"/>
    <Float64 name="der(weights.W1[89])" valueReference="929" description="Time derivative of weights.W1[89]" causality="local" variability="continuous" initial="calculated" derivative="161"/>
    <Float64 name="der(weights.W1[90])" valueReference="930" description="Time derivative of weights.W1[90]" causality="local" variability="continuous" initial="calculated" derivative="162"/>
    <Float64 name="der(weights.W1[91])" valueReference="931" description="Time derivative of weights.W1[91]" causality="local" variability="continuous" initial="calculated" derivative="163"/>
    <Float64 name="der(weights.W1[92])" valueReference="932" description="Time derivative of weights.W1[92]" causality="local" variability="continuous" initial="calculated" derivative="164"/>
    <Float64 name="der(weights.W1[93])" valueReference="933" description="Time derivative of weights.W1[93]" causality="local" variability="continuous" initial="calculated" derivative="165"/>
    <Float64 name="der(weights.W1[94])" valueReference="934" description="Time derivative of weights.W1[94]" causality="local" variability="continuous" initial="calculated" derivative="166"/>
    <Float64 name="der(weights.W1[95])" valueReference="935" description="Time derivative of weights.W1[95]" causality="local" variability="continuous" initial="calculated" derivative="167"/>
    <Float64 name="der(weights.W1[96])" valueReference="936" description="Time derivative of weights.W1[96]" causality="local" variability="continuous" initial="calculated" derivative="168"/>
    <Float64 name="der(weights.W1[97])" valueReference="937" description="Time derivative of weights.W1[97]" causality="local" variability="continuous" initial="calculated" derivative="169"/>
    <Float64 name="der(weights.W1[98])" valueReference="938" description="Time derivative of weights.W1[98]" causality="local" variability="continuous" initial="calculated" derivative="170"/>
    <Float64 name="der(weights.W1[99])" valueReference="939" description="Time derivative of weights.W1[99]" causality="local" variability="continuous" initial="calculated" derivative="171"/>
    <Float64 name="der(weights.W1[100])" valueReference="940" description="Time derivative of weights.W1[100]" causality="local" variability="continuous" initial="calculated" derivative="172"/>
    <Float64 name="der(weights.W1[101])" valueReference="941" description="Time derivative of weights.W1[101]" causality="local" variability="continuous" initial="calculated" derivative="173"/>
    <Float64 name="der(weights.W1[102])" valueReference="942" description="Time derivative of weights.W1[102]" causality="local" variability="continuous" initial="calculated" derivative="174"/>
    <Float64 name="der(weights.W1[103])" valueReference="943" description="Time derivative of weights.W1[103]" causality="local" variability="continuous" initial="calculated" derivative="175"/>
    <Float64 name="der(weights.W1[104])" valueReference="944" description="Time derivative of weights.W1[104]" causality="local" variability="continuous" initial="calculated" derivative="176"/>
    <Float64 name="der(weights.W1[105])" valueReference="945" description="Time derivative of weights.W1[105]" causality="local" variability="continuous" initial="calculated" derivative="177"/>
    <Float64 name="der(weights.W1[106])" valueReference="946" description="Time derivative of weights.W1[106]" causality="local" variability="continuous" initial="calculated" derivative="178"/>
    <Float64 name="der(weights.W1[107])" valueReference="947" description="Time derivative of weights.W1[107]" causality="local" variability="continuous" initial="calculated" derivative="179"/>
    <Float64 name="der(weights.W1[108])" valueReference="948" description="Time derivative of weights.W1[108]" causality="local" variability="continuous" initial="calculated" derivative="180"/>
    <Float64 name="der(weights.W1[109])" valueReference="949" description="Time derivative of weights.W1[109]" causality="local" variability="continuous" initial="calculated" derivative="181"/>
    <Float64 name="der(weights.W1[110])" valueReference="950" description="Time derivative of weights.W1[110]" causality="local" variability="continuous" initial="calculated" derivative="182"/>
    <Float64 name="der(weights.W1[111])" valueReference="951" description="Time derivative of weights.W1[111]" causality="local" variability="continuous" initial="calculated" derivative="183"/>
    <Float64 name="der(weights.W1[112])" valueReference="952" description="Time derivative of weights.W1[112]" causality="local" variability="continuous" initial="calculated" derivative="184"/>
    <Float64 name="der(weights.W1[113])" valueReference="953" description="Time derivative of weights.W1[113]" causality="local" variability="continuous" initial="calculated" derivative="185"/>
    <Float64 name="der(weights.W1[114])" valueReference="954" description="Time derivative of weights.W1[114]" causality="local" variability="continuous" initial="calculated" derivative="186"/>
    <Float64 name="der(weights.W1[115])" valueReference="955" description="Time derivative of weights.W1[115]" causality="local" variability="continuous" initial="calculated" derivative="187"/>
    <Float64 name="der(weights.W1[116])" valueReference="956" description="Time derivative of weights.W1[116]" causality="local" variability="continuous" initial="calculated" derivative="188"/>
    <Float64 name="der(weights.W1[117])" valueReference="957" description="Time derivative of weights.W1[117]" causality="local" variability="continuous" initial="calculated" derivative="189"/>
    <Float64 name="der(weights.W1[118])" valueReference="958" description="Time derivative of weights.W1[118]" causality="local" variability="continuous" initial="calculated" derivative="190"/>
    <Float64 name="der(weights.W1[119])" valueReference="959" description="Time derivative of weights.W1[119]" causality="local" variability="continuous" initial="calculated" derivative="191"/>
    <Float64 name="der(weights.W1[120])" valueReference="960" description="Time derivative of weights.W1[120]" causality="local" variability="continuous" initial="calculated" derivative="192"/>
    <Float64 name="der(weights.W1[121])" valueReference="961" description="Time derivative of weights.W1[121]" causality="local" variability="continuous" initial="calculated" derivative="193"/>
    <Float64 name="der(weights.W1[122])" valueReference="962" description="Time derivative of weights.W1[122]" causality="local" variability="continuous" initial="calculated" derivative="194"/>
    <Float64 name="der(weights.W1[123])" valueReference="963" description="Time derivative of weights.W1[123]" causality="local" variability="continuous" initial="calculated" derivative="195"/>
    <Float64 name="der(weights.W1[124])" valueReference="964" description="Time derivative of weights.W1[124]" causality="local" variability="continuous" initial="calculated" derivative="196"/>
    <Float64 name="der(weights.W1[125])" valueReference="965" description="Time derivative of weights.W1[125]" causality="local" variability="continuous" initial="calculated" derivative="197"/>
    <Float64 name="der(weights.W1[126])" valueReference="966" description="Time derivative of weights.W1[126]" causality="local" variability="continuous" initial="calculated" derivative="198"/>
    <Float64 name="der(weights.W1[127])" valueReference="967" description="Time derivative of weights.W1[127]" causality="local" variability="continuous" initial="calculated" derivative="199"/>
    <Float64 name="der(weights.W1[128])" valueReference="968" description="Time derivative of weights.W1[128]" causality="local" variability="continuous" initial="calculated" derivative="200"/>
    <Float64 name="der(weights.W1[129])" valueReference="969" description="Time derivative of weights.W1[129]" causality="local" variability="continuous" initial="calculated" derivative="201"/>
    <Float64 name="der(weights.W1[130])" valueReference="970" description="Time derivative of weights.W1[130]" causality="local" variability="continuous" initial="calculated" derivative="202"/>
    <Float64 name="der(weights.W1[131])" valueReference="971" description="Time derivative of weights.W1[131]" causality="local" variability="continuous" initial="calculated" derivative="203"/>
    <Float64 name="der(weights.W1[132])" valueReference="972" description="Time derivative of weights.W1[132]" causality="local" variability="continuous" initial="calculated" derivative="204"/>
    <Float64 name="der(weights.W1[133])" valueReference="973" description="Time derivative of weights.W1[133]" causality="local" variability="continuous" initial="calculated" derivative="205"/>
    <Float64 name="der(weights.W1[134])" valueReference="974" description="Time derivative of weights.W1[134]" causality="local" variability="continuous" initial="calculated" derivative="206"/>
    <Float64 name="der(weights.W1[135])" valueReference="975" description="Time derivative of weights.W1[135]" causality="local" variability="continuous" initial="calculated" derivative="207"/>
    <Float64 name="der(weights.W1[136])" valueReference="976" description="Time derivative of weights.W1[136]" causality="local" variability="continuous" initial="calculated" derivative="208"/>
    <Float64 name="der(weights.W1[137])" valueReference="977" description="Time derivative of weights.W1[137]" causality="local" variability="continuous" initial="calculated" derivative="209"/>
    <Float64 name="der(weights.W1[138])" valueReference="978" description="Time derivative of weights.W1[138]" causality="local" variability="continuous" initial="calculated" derivative="210"/>
    <Float64 name="der(weights.W1[139])" valueReference="979" description="Time derivative of weights.W1[139]" causality="local" variability="continuous" initial="calculated" derivative="211"/>
    <Float64 name="der(weights.W1[140])" valueReference="980" description="Time derivative of weights.W1[140]" causality="local" variability="continuous" initial="calculated" derivative="212"/>
    <Float64 name="der(weights.W1[141])" valueReference="981" description="Time derivative of weights.W1[141]" causality="local" variability="continuous" initial="calculated" derivative="213"/>
    <Float64 name="der(weights.W1[142])" valueReference="982" description="Time derivative of weights.W1[142]" causality="local" variability="continuous" initial="calculated" derivative="214"/>
    <Float64 name="der(weights.W1[143])" valueReference="983" description="Time derivative of weights.W1[143]" causality="local" variability="continuous" initial="calculated" derivative="215"/>
    <Float64 name="der(weights.W1[144])" valueReference="984" description="Time derivative of weights.W1[144]" causality="local" variability="continuous" initial="calculated" derivative="216"/>
    <Float64 name="der(weights.W1[145])" valueReference="985" description="Time derivative of weights.W1[145]" causality="local" variability="continuous" initial="calculated" derivative="217"/>
    <Float64 name="der(weights.W1[146])" valueReference="986" description="Time derivative of weights.W1[146]" causality="local" variability="continuous" initial="calculated" derivative="218"/>
    <Float64 name="der(weights.W1[147])" valueReference="987" description="Time derivative of weights.W1[147]" causality="local" variability="continuous" initial="calculated" derivative="219"/>
    <Float64 name="der(weights.W1[148])" valueReference="988" description="Time derivative of weights.W1[148]" causality="local" variability="continuous" initial="calculated" derivative="220"/>
    <Float64 name="der(weights.W1[149])" valueReference="989" description="Time derivative of weights.W1[149]" causality="local" variability="continuous" initial="calculated" derivative="221"/>
    <Float64 name="der(weights.W1[150])" valueReference="990" description="Time derivative of weights.W1[150]" causality="local" variability="continuous" initial="calculated" derivative="222"/>
    <Float64 name="der(weights.W1[151])" valueReference="991" description="Time derivative of weights.W1[151]" causality="local" variability="continuous" initial="calculated" derivative="223"/>
    <Float64 name="der(weights.W1[152])" valueReference="992" description="Time derivative of weights.W1[152]" causality="local" variability="continuous" initial="calculated" derivative="224"/>
    <Float64 name="der(weights.W1[153])" valueReference="993" description="Time derivative of weights.W1[153]" causality="local" variability="continuous" initial="calculated" derivative="225"/>
    <Float64 name="der(weights.W1[154])" valueReference="994" description="Time derivative of weights.W1[154]" causality="local" variability="continuous" initial="calculated" derivative="226"/>
    <Float64 name="der(weights.W1[155])" valueReference="995" description="Time derivative of weights.W1[155]" causality="local" variability="continuous" initial="calculated" derivative="227"/>
    <Float64 name="der(weights.W1[156])" valueReference="996" description="Time derivative of weights.W1[156]" causality="local" variability="continuous" initial="calculated" derivative="228"/>
    <Float64 name="der(weights.W1[157])" valueReference="997" description="Time derivative of weights.W1[157]" causality="local" variability="continuous" initial="calculated" derivative="229"/>
    <Float64 name="der(weights.W1[158])" valueReference="998" description="Time derivative of weights.W1[158]" causality="local" variability="continuous" initial="calculated" derivative="230"/>
    <Float64 name="der(weights.W1[159])" valueReference="999" description="Time derivative of weights.W1[159]" causality="local" variability="continuous" initial="calculated" derivative="231"/>
    <Float64 name="der(weights.W1[160])" valueReference="1000" description="Time derivative of weights.W1[160]" causality="local" variability="continuous" initial="calculated" derivative="232"/>
    <Float64 name="der(weights.W1[161])" valueReference="1001" description="Time derivative of weights.W1[161]" causality="local" variability="continuous" initial="calculated" derivative="233"/>
    <Float64 name="der(weights.W1[162])" valueReference="1002" description="Time derivative of weights.W1[162]" causality="local" variability="continuous" initial="calculated" derivative="234"/>
    <Float64 name="der(weights.W1[163])" valueReference="1003" description="Time derivative of weights.W1[163]" causality="local" variability="continuous" initial="calculated" derivative="235"/>
    <Float64 name="der(weights.W1[164])" valueReference="1004" description="Time derivative of weights.W1[164]" causality="local" variability="continuous" initial="calculated" derivative="236"/>
    <Float64 name="der(weights.W1[165])" valueReference="1005" description="Time derivative of weights.W1[165]" causality="local" variability="continuous" initial="calculated" derivative="237"/>
    <Float64 name="der(weights.W1[166])" valueReference="1006" description="Time derivative of weights.W1[166]" causality="local" variability="continuous" initial="calculated" derivative="238"/>
    <Float64 name="der(weights.W1[167])" valueReference="1007" description="Time derivative of weights.W1[167]" causality="local" variability="continuous" initial="calculated" derivative="239"/>
    <Float64 name="der(weights.W1[168])" valueReference="1008" description="Time derivative of weights.W1[168]" causality="local" variability="continuous" initial="calculated" derivative="240"/>
    <Float64 name="der(weights.W1[169])" valueReference="1009" description="Time derivative of weights.W1[169]" causality="local" variability="continuous" initial="calculated" derivative="241"/>
    <Float64 name="der(weights.W1[170])" valueReference="1010" description="Time derivative of weights.W1[170]" causality="local" variability="continuous" initial="calculated" derivative="242"/>
    <Float64 name="der(weights.W1[171])" valueReference="1011" description="Time derivative of weights.W1[171]" causality="local" variability="continuous" initial="calculated" derivative="243"/>
    <Float64 name="der(weights.W1[172])" valueReference="1012" description="Time derivative of weights.W1[172]" causality="local" variability="continuous" initial="calculated" derivative="244"/>
    <Float64 name="der(weights.W1[173])" valueReference="1013" description="Time derivative of weights.W1[173]" causality="local" variability="continuous" initial="calculated" derivative="245"/>
    <Float64 name="der(weights.W1[174])" valueReference="1014" description="Time derivative of weights.W1[174]" causality="local" variability="continuous" initial="calculated" derivative="246"/>
    <Float64 name="der(weights.W1[175])" valueReference="1015" description="Time derivative of weights.W1[175]" causality="local" variability="continuous" initial="calculated" derivative="247"/>
    <Float64 name="der(weights.W1[176])" valueReference="1016" description="Time derivative of weights.W1[176]" causality="local" variability="continuous" initial="calculated" derivative="248"/>
    <Float64 name="der(weights.W1[177])" valueReference="1017" description="Time derivative of weights.W1[177]" causality="local" variability="continuous" initial="calculated" derivative="249"/>
    <Float64 name="der(weights.W1[178])" valueReference="1018" description="Time derivative of weights.W1[178]" causality="local" variability="continuous" initial="calculated" derivative="250"/>
    <Float64 name="der(weights.W1[179])" valueReference="1019" description="Time derivative of weights.W1[179]" causality="local" variability="continuous" initial="calculated" derivative="251"/>
    <Float64 name="der(weights.W1[180])" valueReference="1020" description="Time derivative of weights.W1[180]" causality="local" variability="continuous" initial="calculated" derivative="252"/>
    <Float64 name="der(weights.W1[181])" valueReference="1021" description="Time derivative of weights.W1[181]" causality="local" variability="continuous" initial="calculated" derivative="253"/>
    <Float64 name="der(weights.W1[182])" valueReference="1022" description="Time derivative of weights.W1[182]" causality="local" variability="continuous" initial="calculated" derivative="254"/>
    <Float64 name="der(weights.W1[183])" valueReference="1023" description="Time derivative of weights.W1[183]" causality="local" variability="continuous" initial="calculated" derivative="255"/>
    <Float64 name="der(weights.W1[184])" valueReference="1024" description="Time derivative of weights.W1[184]" causality="local" variability="continuous" initial="calculated" derivative="256"/>
    <Float64 name="der(weights.W1[185])" valueReference="1025" description="Time derivative of weights.W1[185]" causality="local" variability="continuous" initial="calculated" derivative="257"/>
    <Float64 name="der(weights.W1[186])" valueReference="1026" description="Time derivative of weights.W1[186]" causality="local" variability="continuous" initial="calculated" derivative="258"/>
    <Float64 name="der(weights.W1[187])" valueReference="1027" description="Time derivative of weights.W1[187]" causality="local" variability="continuous" initial="calculated" derivative="259"/>
    <Float64 name="der(weights.W1[188])" valueReference="1028" description="Time derivative of weights.W1[188]" causality="local" variability="continuous" initial="calculated" derivative="260"/>
    <Float64 name="der(weights.W1[189])" valueReference="1029" description="Time derivative of weights.W1[189]" causality="local" variability="continuous" initial="calculated" derivative="261"/>
    <Float64 name="der(weights.W1[190])" valueReference="1030" description="Time derivative of weights.W1[190]" causality="local" variability="continuous" initial="calculated" derivative="262"/>
    <Float64 name="der(weights.W1[191])" valueReference="1031" description="Time derivative of weights.W1[191]" causality="local" variability="continuous" initial="calculated" derivative="263"/>
    <Float64 name="der(weights.W1[192])" valueReference="1032" description="Time derivative of weights.W1[192]" causality="local" variability="continuous" initial="calculated" derivative="264"/>
    <Float64 name="der(weights.W1[193])" valueReference="1033" description="Time derivative of weights.W1[193]" causality="local" variability="continuous" initial="calculated" derivative="265"/>
    <Float64 name="der(weights.W1[194])" valueReference="1034" description="Time derivative of weights.W1[194]" causality="local" variability="continuous" initial="calculated" derivative="266"/>
    <Float64 name="der(weights.W1[195])" valueReference="1035" description="Time derivative of weights.W1[195]" causality="local" variability="continuous" initial="calculated" derivative="267"/>
    <Float64 name="der(weights.W1[196])" valueReference="1036" description="Time derivative of weights.W1[196]" causality="local" variability="continuous" initial="calculated" derivative="268"/>
    <Float64 name="der(weights.W1[197])" valueReference="1037" description="Time derivative of weights.W1[197]" causality="local" variability="continuous" initial="calculated" derivative="269"/>
    <Float64 name="der(weights.W1[198])" valueReference="1038" description="Time derivative of weights.W1[198]" causality="local" variability="continuous" initial="calculated" derivative="270"/>
    <Float64 name="der(weights.W1[199])" valueReference="1039" description="Time derivative of weights.W1[199]" causality="local" variability="continuous" initial="calculated" derivative="271"/>
    <Float64 name="der(weights.W1[200])" valueReference="1040" description="Time derivative of weights.W1[200]" causality="local" variability="continuous" initial="calculated" derivative="272"/>
    <Float64 name="der(weights.W1[201])" valueReference="1041" description="Time derivative of weights.W1[201]" causality="local" variability="continuous" initial="calculated" derivative="273"/>
    <Float64 name="der(weights.W1[202])" valueReference="1042" description="Time derivative of weights.W1[202]" causality="local" variability="continuous" initial="calculated" derivative="274"/>
    <Float64 name="der(weights.W1[203])" valueReference="1043" description="Time derivative of weights.W1[203]" causality="local" variability="continuous" initial="calculated" derivative="275"/>
    <Float64 name="der(weights.W1[204])" valueReference="1044" description="Time derivative of weights.W1[204]" causality="local" variability="continuous" initial="calculated" derivative="276"/>
    <Float64 name="der(weights.W1[205])" valueReference="1045" description="Time derivative of weights.W1[205]" causality="local" variability="continuous" initial="calculated" derivative="277"/>
    <Float64 name="der(weights.W1[206])" valueReference="1046" description="Time derivative of weights.W1[206]" causality="local" variability="continuous" initial="calculated" derivative="278"/>
    <Float64 name="der(weights.W1[207])" valueReference="1047" description="Time derivative of weights.W1[207]" causality="local" variability="continuous" initial="calculated" derivative="279"/>
    <Float64 name="der(weights.W1[208])" valueReference="1048" description="Time derivative of weights.W1[208]" causality="local" variability="continuous" initial="calculated" derivative="280"/>
    <Float64 name="der(weights.W1[209])" valueReference="1049" description="Time derivative of weights.W1[209]" causality="local" variability="continuous" initial="calculated" derivative="281"/>
    <Float64 name="der(weights.W1[210])" valueReference="1050" description="Time derivative of weights.W1[210]" causality="local" variability="continuous" initial="calculated" derivative="282"/>
    <Float64 name="der(weights.W1[211])" valueReference="1051" description="Time derivative of weights.W1[211]" causality="local" variability="continuous" initial="calculated" derivative="283"/>
    <Float64 name="der(weights.W1[212])" valueReference="1052" description="Time derivative of weights.W1[212]" causality="local" variability="continuous" initial="calculated" derivative="284"/>
    <Float64 name="der(weights.W1[213])" valueReference="1053" description="Time derivative of weights.W1[213]" causality="local" variability="continuous" initial="calculated" derivative="285"/>
    <Float64 name="der(weights.W1[214])" valueReference="1054" description="Time derivative of weights.W1[214]" causality="local" variability="continuous" initial="calculated" derivative="286"/>
    <Float64 name="der(weights.W1[215])" valueReference="1055" description="Time derivative of weights.W1[215]" causality="local" variability="continuous" initial="calculated" derivative="287"/>
    <Float64 name="der(weights.W1[216])" valueReference="1056" description="Time derivative of weights.W1[216]" causality="local" variability="continuous" initial="calculated" derivative="288"/>
    <Float64 name="der(weights.W1[217])" valueReference="1057" description="Time derivative of weights.W1[217]" causality="local" variability="continuous" initial="calculated" derivative="289"/>
    <Float64 name="der(weights.W1[218])" valueReference="1058" description="Time derivative of weights.W1[218]" causality="local" variability="continuous" initial="calculated" derivative="290"/>
    <Float64 name="der(weights.W1[219])" valueReference="1059" description="Time derivative of weights.W1[219]" causality="local" variability="continuous" initial="calculated" derivative="291"/>
    <Float64 name="der(weights.W1[220])" valueReference="1060" description="Time derivative of weights.W1[220]" causality="local" variability="continuous" initial="calculated" derivative="292"/>
    <Float64 name="der(weights.W1[221])" valueReference="1061" description="Time derivative of weights.W1[221]" causality="local" variability="continuous" initial="calculated" derivative="293"/>
    <Float64 name="der(weights.W1[222])" valueReference="1062" description="Time derivative of weights.W1[222]" causality="local" variability="continuous" initial="calculated" derivative="294"/>
    <Float64 name="der(weights.W1[223])" valueReference="1063" description="Time derivative of weights.W1[223]" causality="local" variability="continuous" initial="calculated" derivative="295"/>
    <Float64 name="der(weights.W1[224])" valueReference="1064" description="Time derivative of weights.W1[224]" causality="local" variability="continuous" initial="calculated" derivative="296"/>
    <Float64 name="der(weights.W1[225])" valueReference="1065" description="Time derivative of weights.W1[225]" causality="local" variability="continuous" initial="calculated" derivative="297"/>
    <Float64 name="der(weights.W1[226])" valueReference="1066" description="Time derivative of weights.W1[226]" causality="local" variability="continuous" initial="calculated" derivative="298"/>
    <Float64 name="der(weights.W1[227])" valueReference="1067" description="Time derivative of weights.W1[227]" causality="local" variability="continuous" initial="calculated" derivative="299"/>
    <Float64 name="der(weights.W1[228])" valueReference="1068" description="Time derivative of weights.W1[228]" causality="local" variability="continuous" initial="calculated" derivative="300"/>
    <Float64 name="der(weights.W1[229])" valueReference="1069" description="Time derivative of weights.W1[229]" causality="local" variability="continuous" initial="calculated" derivative="301"/>
    <Float64 name="der(weights.W1[230])" valueReference="1070" description="Time derivative of weights.W1[230]" causality="local" variability="continuous" initial="calculated" derivative="302"/>
    <Float64 name="der(weights.W1[231])" valueReference="1071" description="Time derivative of weights.W1[231]" causality="local" variability="continuous" initial="calculated" derivative="303"/>
    <Float64 name="der(weights.W1[232])" valueReference="1072" description="Time derivative of weights.W1[232]" causality="local" variability="continuous" initial="calculated" derivative="304"/>
    <Float64 name="der(weights.W1[233])" valueReference="1073" description="Time derivative of weights.W1[233]" causality="local" variability="continuous" initial="calculated" derivative="305"/>
    <Float64 name="der(weights.W1[234])" valueReference="1074" description="Time derivative of weights.W1[234]" causality="local" variability="continuous" initial="calculated" derivative="306"/>
    <Float64 name="der(weights.W1[235])" valueReference="1075" description="Time derivative of weights.W1[235]" causality="local" variability="continuous" initial="calculated" derivative="307"/>
    <Float64 name="der(weights.W1[236])" valueReference="1076" description="Time derivative of weights.W1[236]" causality="local" variability="continuous" initial="calculated" derivative="308"/>
    <Float64 name="der(weights.W1[237])" valueReference="1077" description="Time derivative of weights.W1[237]" causality="local" variability="continuous" initial="calculated" derivative="309"/>
    <Float64 name="der(weights.W1[238])" valueReference="1078" description="Time derivative of weights.W1[238]" causality="local" variability="continuous" initial="calculated" derivative="310"/>
    <Float64 name="der(weights.W1[239])" valueReference="1079" description="Time derivative of weights.W1[239]" causality="local" variability="continuous" initial="calculated" derivative="311"/>
    <Float64 name="der(weights.W1[240])" valueReference="1080" description="Time derivative of weights.W1[240]" causality="local" variability="continuous" initial="calculated" derivative="312"/>
    <Float64 name="der(weights.W1[241])" valueReference="1081" description="Time derivative of weights.W1[241]" causality="local" variability="continuous" initial="calculated" derivative="313"/>
    <Float64 name="der(weights.W1[242])" valueReference="1082" description="Time derivative of weights.W1[242]" causality="local" variability="continuous" initial="calculated" derivative="314"/>
    <Float64 name="der(weights.W1[243])" valueReference="1083" description="Time derivative of weights.W1[243]" causality="local" variability="continuous" initial="calculated" derivative="315"/>
    <Float64 name="der(weights.W1[244])" valueReference="1084" description="Time derivative of weights.W1[244]" causality="local" variability="continuous" initial="calculated" derivative="316"/>
    <Float64 name="der(weights.W1[245])" valueReference="1085" description="Time derivative of weights.W1[245]" causality="local" variability="continuous" initial="calculated" derivative="317"/>
    <Float64 name="der(weights.W1[246])" valueReference="1086" description="Time derivative of weights.W1[246]" causality="local" variability="continuous" initial="calculated" derivative="318"/>
    <Float64 name="der(weights.W1[247])" valueReference="1087" description="Time derivative of weights.W1[247]" causality="local" variability="continuous" initial="calculated" derivative="319"/>
    <Float64 name="der(weights.W1[248])" valueReference="1088" description="Time derivative of weights.W1[248]" causality="local" variability="continuous" initial="calculated" derivative="320"/>
    <Float64 name="der(weights.W1[249])" valueReference="1089" description="Time derivative of weights.W1[249]" causality="local" variability="continuous" initial="calculated" derivative="321"/>
    <Float64 name="der(weights.W1[250])" valueReference="1090" description="Time derivative of weights.W1[250]" causality="local" variability="continuous" initial="calculated" derivative="322"/>
    <Float64 name="der(weights.W1[251])" valueReference="1091" description="Time derivative of weights.W1[251]" causality="local" variability="continuous" initial="calculated" derivative="323"/>
    <Float64 name="der(weights.W1[252])" valueReference="1092" description="Time derivative of weights.W1[252]" causality="local" variability="continuous" initial="calculated" derivative="324"/>
    <Float64 name="der(weights.W1[253])" valueReference="1093" description="Time derivative of weights.W1[253]" causality="local" variability="continuous" initial="calculated" derivative="325"/>
    <Float64 name="der(weights.W1[254])" valueReference="1094" description="Time derivative of weights.W1[254]" causality="local" variability="continuous" initial="calculated" derivative="326"/>
    <Float64 name="der(weights.W1[255])" valueReference="1095" description="Time derivative of weights.W1[255]" causality="local" variability="continuous" initial="calculated" derivative="327"/>
    <Float64 name="der(weights.W1[256])" valueReference="1096" description="Time derivative of weights.W1[256]" causality="local" variability="continuous" initial="calculated" derivative="328"/>
    <Float64 name="der(weights.W2[1])" valueReference="1097" description="Time derivative of weights.W2[1]" causality="local" variability="continuous" initial="calculated" derivative="329"/>
    <Float64 name="der(weights.W2[2])" valueReference="1098" description="Time derivative of weights.W2[2]" causality="local" variability="continuous" initial="calculated" derivative="330"/>
    <Float64 name="der(weights.W2[3])" valueReference="1099" description="Time derivative of weights.W2[3]" causality="local" variability="continuous" initial="calculated" derivative="331"/>
    <Float64 name="der(weights.W2[4])" valueReference="1100" description="Time derivative of weights.W2[4]" causality="local" variability="continuous" initial="calculated" derivative="332"/>
    <Float64 name="der(weights.W2[5])" valueReference="1101" description="Time derivative of weights.W2[5]" causality="local" variability="continuous" initial="calculated" derivative="333"/>
    <Float64 name="der(weights.W2[6])" valueReference="1102" description="Time derivative of weights.W2[6]" causality="local" variability="continuous" initial="calculated" derivative="334"/>
    <Float64 name="der(weights.W2[7])" valueReference="1103" description="Time derivative of weights.W2[7]" causality="local" variability="continuous" initial="calculated" derivative="335"/>
    <Float64 name="der(weights.W2[8])" valueReference="1104" description="Time derivative of weights.W2[8]" causality="local" variability="continuous" initial="calculated" derivative="336"/>
    <Float64 name="der(weights.W2[9])" valueReference="1105" description="Time derivative of weights.W2[9]" causality="local" variability="continuous" initial="calculated" derivative="337"/>
    <Float64 name="der(weights.W2[10])" valueReference="1106" description="Time derivative of weights.W2[10]" causality="local" variability="continuous" initial="calculated" derivative="338"/>
    <Float64 name="der(weights.W2[11])" valueReference="1107" description="Time derivative of weights.W2[11]" causality="local" variability="continuous" initial="calculated" derivative="339"/>
    <Float64 name="der(weights.W2[12])" valueReference="1108" description="Time derivative of weights.W2[12]" causality="local" variability="continuous" initial="calculated" derivative="340"/>
    <Float64 name="der(weights.W2[13])" valueReference="1109" description="Time derivative of weights.W2[13]" causality="local" variability="continuous" initial="calculated" derivative="341"/>
    <Float64 name="der(weights.W2[14])" valueReference="1110" description="Time derivative of weights.W2[14]" causality="local" variability="continuous" initial="calculated" derivative="342"/>
    <Float64 name="der(weights.W2[15])" valueReference="1111" description="Time derivative of weights.W2[15]" causality="local" variability="continuous" initial="calculated" derivative="343"/>
    <Float64 name="der(weights.W2[16])" valueReference="1112" description="Time derivative of weights.W2[16]" causality="local" variability="continuous" initial="calculated" derivative="344"/>
    <Float64 name="der(weights.W2[17])" valueReference="1113" description="Time derivative of weights.W2[17]" causality="local" variability="continuous" initial="calculated" derivative="345"/>
    <Float64 name="der(weights.W2[18])" valueReference="1114" description="Time derivative of weights.W2[18]" causality="local" variability="continuous" initial="calculated" derivative="346"/>
    <Float64 name="der(weights.W2[19])" valueReference="1115" description="Time derivative of weights.W2[19]" causality="local" variability="continuous" initial="calculated" derivative="347"/>
    <Float64 name="der(weights.W2[20])" valueReference="1116" description="Time derivative of weights.W2[20]" causality="local" variability="continuous" initial="calculated" derivative="348"/>
    <Float64 name="der(weights.W2[21])" valueReference="1117" description="Time derivative of weights.W2[21]" causality="local" variability="continuous" initial="calculated" derivative="349"/>
    <Float64 name="der(weights.W2[22])" valueReference="1118" description="Time derivative of weights.W2[22]" causality="local" variability="continuous" initial="calculated" derivative="350"/>
    <Float64 name="der(weights.W2[23])" valueReference="1119" description="Time derivative of weights.W2[23]" causality="local" variability="continuous" initial="calculated" derivative="351"/>
    <Float64 name="der(weights.W2[24])" valueReference="1120" description="Time derivative of weights.W2[24]" causality="local" variability="continuous" initial="calculated" derivative="352"/>
    <Float64 name="der(weights.W2[25])" valueReference="1121" description="Time derivative of weights.W2[25]" causality="local" variability="continuous" initial="calculated" derivative="353"/>
    <Float64 name="der(weights.W2[26])" valueReference="1122" description="Time derivative of weights.W2[26]" causality="local" variability="continuous" initial="calculated" derivative="354"/>
    <Float64 name="der(weights.W2[27])" valueReference="1123" description="Time derivative of weights.W2[27]" causality="local" variability="continuous" initial="calculated" derivative="355"/>
    <Float64 name="der(weights.W2[28])" valueReference="1124" description="Time derivative of weights.W2[28]" causality="local" variability="continuous" initial="calculated" derivative="356"/>
    <Float64 name="der(weights.W2[29])" valueReference="1125" description="Time derivative of weights.W2[29]" causality="local" variability="continuous" initial="calculated" derivative="357"/>
    <Float64 name="der(weights.W2[30])" valueReference="1126" description="Time derivative of weights.W2[30]" causality="local" variability="continuous" initial="calculated" derivative="358"/>
    <Float64 name="der(weights.W2[31])" valueReference="1127" description="Time derivative of weights.W2[31]" causality="local" variability="continuous" initial="calculated" derivative="359"/>
    <Float64 name="der(weights.W2[32])" valueReference="1128" description="Time derivative of weights.W2[32]" causality="local" variability="continuous" initial="calculated" derivative="360"/>
    <Float64 name="der(weights.W2[33])" valueReference="1129" description="Time derivative of weights.W2[33]" causality="local" variability="continuous" initial="calculated" derivative="361"/>
    <Float64 name="der(weights.W2[34])" valueReference="1130" description="Time derivative of weights.W2[34]" causality="local" variability="continuous" initial="calculated" derivative="362"/>
    <Float64 name="der(weights.W2[35])" valueReference="1131" description="Time derivative of weights.W2[35]" causality="local" variability="continuous" initial="calculated" derivative="363"/>
    <Float64 name="der(weights.W2[36])" valueReference="1132" description="Time derivative of weights.W2[36]" causality="local" variability="continuous" initial="calculated" derivative="364"/>
    <Float64 name="der(weights.W2[37])" valueReference="1133" description="Time derivative of weights.W2[37]" causality="local" variability="continuous" initial="calculated" derivative="365"/>
    <Float64 name="der(weights.W2[38])" valueReference="1134" description="Time derivative of weights.W2[38]" causality="local" variability="continuous" initial="calculated" derivative="366"/>
    <Float64 name="der(weights.W2[39])" valueReference="1135" description="Time derivative of weights.W2[39]" causality="local" variability="continuous" initial="calculated" derivative="367"/>
    <Float64 name="der(weights.W2[40])" valueReference="1136" description="Time derivative of weights.W2[40]" causality="local" variability="continuous" initial="calculated" derivative="368"/>
    <Float64 name="der(weights.W2[41])" valueReference="1137" description="Time derivative of weights.W2[41]" causality="local" variability="continuous" initial="calculated" derivative="369"/>
    <Float64 name="der(weights.W2[42])" valueReference="1138" description="Time derivative of weights.W2[42]" causality="local" variability="continuous" initial="calculated" derivative="370"/>
    <Float64 name="der(weights.W2[43])" valueReference="1139" description="Time derivative of weights.W2[43]" causality="local" variability="continuous" initial="calculated" derivative="371"/>
    <Float64 name="der(weights.W2[44])" valueReference="1140" description="Time derivative of weights.W2[44]" causality="local" variability="continuous" initial="calculated" derivative="372"/>
    <Float64 name="der(weights.W2[45])" valueReference="1141" description="Time derivative of weights.W2[45]" causality="local" variability="continuous" initial="calculated" derivative="373"/>
    <Float64 name="der(weights.W2[46])" valueReference="1142" description="Time derivative of weights.W2[46]" causality="local" variability="continuous" initial="calculated" derivative="374"/>
    <Float64 name="der(weights.W2[47])" valueReference="1143" description="Time derivative of weights.W2[47]" causality="local" variability="continuous" initial="calculated" derivative="375"/>
    <Float64 name="der(weights.W2[48])" valueReference="1144" description="Time derivative of weights.W2[48]" causality="local" variability="continuous" initial="calculated" derivative="376"/>
    <Float64 name="der(weights.W2[49])" valueReference="1145" description="Time derivative of weights.W2[49]" causality="local" variability="continuous" initial="calculated" derivative="377"/>
    <Float64 name="der(weights.W2[50])" valueReference="1146" description="Time derivative of weights.W2[50]" causality="local" variability="continuous" initial="calculated" derivative="378"/>
    <Float64 name="der(weights.W2[51])" valueReference="1147" description="Time derivative of weights.W2[51]" causality="local" variability="continuous" initial="calculated" derivative="379"/>
    <Float64 name="der(weights.W2[52])" valueReference="1148" description="Time derivative of weights.W2[52]" causality="local" variability="continuous" initial="calculated" derivative="380"/>
    <Float64 name="der(weights.W2[53])" valueReference="1149" description="Time derivative of weights.W2[53]" causality="local" variability="continuous" initial="calculated" derivative="381"/>
    <Float64 name="der(weights.W2[54])" valueReference="1150" description="Time derivative of weights.W2[54]" causality="local" variability="continuous" initial="calculated" derivative="382"/>
    <Float64 name="der(weights.W2[55])" valueReference="1151" description="Time derivative of weights.W2[55]" causality="local" variability="continuous" initial="calculated" derivative="383"/>
    <Float64 name="der(weights.W2[56])" valueReference="1152" description="Time derivative of weights.W2[56]" causality="local" variability="continuous" initial="calculated" derivative="384"/>
    <Float64 name="der(weights.W2[57])" valueReference="1153" description="Time derivative of weights.W2[57]" causality="local" variability="continuous" initial="calculated" derivative="385"/>
    <Float64 name="der(weights.W2[58])" valueReference="1154" description="Time derivative of weights.W2[58]" causality="local" variability="continuous" initial="calculated" derivative="386"/>
    <Float64 name="der(weights.W2[59])" valueReference="1155" description="Time derivative of weights.W2[59]" causality="local" variability="continuous" initial="calculated" derivative="387"/>
    <Float64 name="der(weights.W2[60])" valueReference="1156" description="Time derivative of weights.W2[60]" causality="local" variability="continuous" initial="calculated" derivative="388"/>
    <Float64 name="der(weights.W2[61])" valueReference="1157" description="Time derivative of weights.W2[61]" causality="local" variability="continuous" initial="calculated" derivative="389"/>
    <Float64 name="der(weights.W2[62])" valueReference="1158" description="Time derivative of weights.W2[62]" causality="local" variability="continuous" initial="calculated" derivative="390"/>
    <Float64 name="der(weights.W2[63])" valueReference="1159" description="Time derivative of weights.W2[63]" causality="local" variability="continuous" initial="calculated" derivative="391"/>
    <Float64 name="der(weights.W2[64])" valueReference="1160" description="Time derivative of weights.W2[64]" causality="local" variability="continuous" initial="calculated" derivative="392"/>
    <Float64 name="der(weights.W2[65])" valueReference="1161" description="Time derivative of weights.W2[65]" causality="local" variability="continuous" initial="calculated" derivative="393"/>
    <Float64 name="der(weights.W2[66])" valueReference="1162" description="Time derivative of weights.W2[66]" causality="local" variability="continuous" initial="calculated" derivative="394"/>
    <Float64 name="der(weights.W2[67])" valueReference="1163" description="Time derivative of weights.W2[67]" causality="local" variability="continuous" initial="calculated" derivative="395"/>
    <Float64 name="der(weights.W2[68])" valueReference="1164" description="Time derivative of weights.W2[68]" causality="local" variability="continuous" initial="calculated" derivative="396"/>
    <Float64 name="der(weights.W2[69])" valueReference="1165" description="Time derivative of weights.W2[69]" causality="local" variability="continuous" initial="calculated" derivative="397"/>
    <Float64 name="der(weights.W2[70])" valueReference="1166" description="Time derivative of weights.W2[70]" causality="local" variability="continuous" initial="calculated" derivative="398"/>
    <Float64 name="der(weights.W2[71])" valueReference="1167" description="Time derivative of weights.W2[71]" causality="local" variability="continuous" initial="calculated" derivative="399"/>
    <Float64 name="der(weights.W2[72])" valueReference="1168" description="Time derivative of weights.W2[72]" causality="local" variability="continuous" initial="calculated" derivative="400"/>
    <Float64 name="der(weights.W2[73])" valueReference="1169" description="Time derivative of weights.W2[73]" causality="local" variability="continuous" initial="calculated" derivative="401"/>
    <Float64 name="der(weights.W2[74])" valueReference="1170" description="Time derivative of weights.W2[74]" causality="local" variability="continuous" initial="calculated" derivative="402"/>
    <Float64 name="der(weights.W2[75])" valueReference="1171" description="Time derivative of weights.W2[75]" causality="local" variability="continuous" initial="calculated" derivative="403"/>
    <Float64 name="der(weights.W2[76])" valueReference="1172" description="Time derivative of weights.W2[76]" causality="local" variability="continuous" initial="calculated" derivative="404"/>
    <Float64 name="der(weights.W2[77])" valueReference="1173" description="Time derivative of weights.W2[77]" causality="local" variability="continuous" initial="calculated" derivative="405"/>
    <Float64 name="der(weights.W2[78])" valueReference="1174" description="Time derivative of weights.W2[78]" causality="local" variability="continuous" initial="calculated" derivative="406"/>
    <Float64 name="der(weights.W2[79])" valueReference="1175" description="Time derivative of weights.W2[79]" causality="local" variability="continuous" initial="calculated" derivative="407"/>
    <Float64 name="der(weights.W2[80])" valueReference="1176" description="Time derivative of weights.W2[80]" causality="local" variability="continuous" initial="calculated" derivative="408"/>
    <Float64 name="der(weights.W2[81])" valueReference="1177" description="Time derivative of weights.W2[81]" causality="local" variability="continuous" initial="calculated" derivative="409"/>
    <Float64 name="der(weights.W2[82])" valueReference="1178" description="Time derivative of weights.W2[82]" causality="local" variability="continuous" initial="calculated" derivative="410"/>
    <Float64 name="der(weights.W2[83])" valueReference="1179" description="Time derivative of weights.W2[83]" causality="local" variability="continuous" initial="calculated" derivative="411"/>
    <Float64 name="der(weights.W2[84])" valueReference="1180" description="Time derivative of weights.W2[84]" causality="local" variability="continuous" initial="calculated" derivative="412"/>
    <Float64 name="der(weights.W2[85])" valueReference="1181" description="Time derivative of weights.W2[85]" causality="local" variability="continuous" initial="calculated" derivative="413"/>
    <Float64 name="der(weights.W2[86])" valueReference="1182" description="Time derivative of weights.W2[86]" causality="local" variability="continuous" initial="calculated" derivative="414"/>
    <Float64 name="der(weights.W2[87])" valueReference="1183" description="Time derivative of weights.W2[87]" causality="local" variability="continuous" initial="calculated" derivative="415"/>
    <Float64 name="der(weights.W2[88])" valueReference="1184" description="Time derivative of weights.W2[88]" causality="local" variability="continuous" initial="calculated" derivative="416"/>
    <Float64 name="der(weights.W2[89])" valueReference="1185" description="Time derivative of weights.W2[89]" causality="local" variability="continuous" initial="calculated" derivative="417"/>
    <Float64 name="der(weights.W2[90])" valueReference="1186" description="Time derivative of weights.W2[90]" causality="local" variability="continuous" initial="calculated" derivative="418"/>
    <Float64 name="der(weights.W2[91])" valueReference="1187" description="Time derivative of weights.W2[91]" causality="local" variability="continuous" initial="calculated" derivative="419"/>
    <Float64 name="der(weights.W2[92])" valueReference="1188" description="Time derivative of weights.W2[92]" causality="local" variability="continuous" initial="calculated" derivative="420"/>
    <Float64 name="der(weights.W2[93])" valueReference="1189" description="Time derivative of weights.W2[93]" causality="local" variability="continuous" initial="calculated" derivative="421"/>
    <Float64 name="der(weights.W2[94])" valueReference="1190" description="Time derivative of weights.W2[94]" causality="local" variability="continuous" initial="calculated" derivative="422"/>
    <Float64 name="der(weights.W2[95])" valueReference="1191" description="Time derivative of weights.W2[95]" causality="local" variability="continuous" initial="calculated" derivative="423"/>
    <Float64 name="der(weights.W2[96])" valueReference="1192" description="Time derivative of weights.W2[96]" causality="local" variability="continuous" initial="calculated" derivative="424"/>
    <Float64 name="der(weights.W2[97])" valueReference="1193" description="Time derivative of weights.W2[97]" causality="local" variability="continuous" initial="calculated" derivative="425"/>
    <Float64 name="der(weights.W2[98])" valueReference="1194" description="Time derivative of weights.W2[98]" causality="local" variability="continuous" initial="calculated" derivative="426"/>
    <Float64 name="der(weights.W2[99])" valueReference="1195" description="Time derivative of weights.W2[99]" causality="local" variability="continuous" initial="calculated" derivative="427"/>
    <Float64 name="der(weights.W2[100])" valueReference="1196" description="Time derivative of weights.W2[100]" causality="local" variability="continuous" initial="calculated" derivative="428"/>
    <Float64 name="der(weights.W2[101])" valueReference="1197" description="Time derivative of weights.W2[101]" causality="local" variability="continuous" initial="calculated" derivative="429"/>
    <Float64 name="der(weights.W2[102])" valueReference="1198" description="Time derivative of weights.W2[102]" causality="local" variability="continuous" initial="calculated" derivative="430"/>
    <Float64 name="der(weights.W2[103])" valueReference="1199" description="Time derivative of weights.W2[103]" causality="local" variability="continuous" initial="calculated" derivative="431"/>
    <Float64 name="der(weights.W2[104])" valueReference="1200" description="Time derivative of weights.W2[104]" causality="local" variability="continuous" initial="calculated" derivative="432"/>
    <Float64 name="der(weights.W2[105])" valueReference="1201" description="Time derivative of weights.W2[105]" causality="local" variability="continuous" initial="calculated" derivative="433"/>
    <Float64 name="der(weights.W2[106])" valueReference="1202" description="Time derivative of weights.W2[106]" causality="local" variability="continuous" initial="calculated" derivative="434"/>
    <Float64 name="der(weights.W2[107])" valueReference="1203" description="Time derivative of weights.W2[107]" causality="local" variability="continuous" initial="calculated" derivative="435"/>
    <Float64 name="der(weights.W2[108])" valueReference="1204" description="Time derivative of weights.W2[108]" causality="local" variability="continuous" initial="calculated" derivative="436"/>
    <Float64 name="der(weights.W2[109])" valueReference="1205" description="Time derivative of weights.W2[109]" causality="local" variability="continuous" initial="calculated" derivative="437"/>
    <Float64 name="der(weights.W2[110])" valueReference="1206" description="Time derivative of weights.W2[110]" causality="local" variability="continuous" initial="calculated" derivative="438"/>
    <Float64 name="der(weights.W2[111])" valueReference="1207" description="Time derivative of weights.W2[111]" causality="local" variability="continuous" initial="calculated" derivative="439"/>
    <Float64 name="der(weights.W2[112])" valueReference="1208" description="Time derivative of weights.W2[112]" causality="local" variability="continuous" initial="calculated" derivative="440"/>
    <Float64 name="der(weights.W2[113])" valueReference="1209" description="Time derivative of weights.W2[113]" causality="local" variability="continuous" initial="calculated" derivative="441"/>
    <Float64 name="der(weights.W2[114])" valueReference="1210" description="Time derivative of weights.W2[114]" causality="local" variability="continuous" initial="calculated" derivative="442"/>
    <Float64 name="der(weights.W2[115])" valueReference="1211" description="Time derivative of weights.W2[115]" causality="local" variability="continuous" initial="calculated" derivative="443"/>
    <Float64 name="der(weights.W2[116])" valueReference="1212" description="Time derivative of weights.W2[116]" causality="local" variability="continuous" initial="calculated" derivative="444"/>
    <Float64 name="der(weights.W2[117])" valueReference="1213" description="Time derivative of weights.W2[117]" causality="local" variability="continuous" initial="calculated" derivative="445"/>
    <Float64 name="der(weights.W2[118])" valueReference="1214" description="Time derivative of weights.W2[118]" causality="local" variability="continuous" initial="calculated" derivative="446"/>
    <Float64 name="der(weights.W2[119])" valueReference="1215" description="Time derivative of weights.W2[119]" causality="local" variability="continuous" initial="calculated" derivative="447"/>
    <Float64 name="der(weights.W2[120])" valueReference="1216" description="Time derivative of weights.W2[120]" causality="local" variability="continuous" initial="calculated" derivative="448"/>
    <Float64 name="der(weights.W2[121])" valueReference="1217" description="Time derivative of weights.W2[121]" causality="local" variability="continuous" initial="calculated" derivative="449"/>
    <Float64 name="der(weights.W2[122])" valueReference="1218" description="Time derivative of weights.W2[122]" causality="local" variability="continuous" initial="calculated" derivative="450"/>
    <Float64 name="der(weights.W2[123])" valueReference="1219" description="Time derivative of weights.W2[123]" causality="local" variability="continuous" initial="calculated" derivative="451"/>
    <Float64 name="der(weights.W2[124])" valueReference="1220" description="Time derivative of weights.W2[124]" causality="local" variability="continuous" initial="calculated" derivative="452"/>
    <Float64 name="der(weights.W2[125])" valueReference="1221" description="Time derivative of weights.W2[125]" causality="local" variability="continuous" initial="calculated" derivative="453"/>
    <Float64 name="der(weights.W2[126])" valueReference="1222" description="Time derivative of weights.W2[126]" causality="local" variability="continuous" initial="calculated" derivative="454"/>
    <Float64 name="der(weights.W2[127])" valueReference="1223" description="Time derivative of weights.W2[127]" causality="local" variability="continuous" initial="calculated" derivative="455"/>
    <Float64 name="der(weights.W2[128])" valueReference="1224" description="Time derivative of weights.W2[128]" causality="local" variability="continuous" initial="calculated" derivative="456"/>
    <Float64 name="der(weights.W2[129])" valueReference="1225" description="Time derivative of weights.W2[129]" causality="local" variability="continuous" initial="calculated" derivative="457"/>
    <Float64 name="der(weights.W2[130])" valueReference="1226" description="Time derivative of weights.W2[130]" causality="local" variability="continuous" initial="calculated" derivative="458"/>
    <Float64 name="der(weights.W2[131])" valueReference="1227" description="Time derivative of weights.W2[131]" causality="local" variability="continuous" initial="calculated" derivative="459"/>
    <Float64 name="der(weights.W2[132])" valueReference="1228" description="Time derivative of weights.W2[132]" causality="local" variability="continuous" initial="calculated" derivative="460"/>
    <Float64 name="der(weights.W2[133])" valueReference="1229" description="Time derivative of weights.W2[133]" causality="local" variability="continuous" initial="calculated" derivative="461"/>
    <Float64 name="der(weights.W2[134])" valueReference="1230" description="Time derivative of weights.W2[134]" causality="local" variability="continuous" initial="calculated" derivative="462"/>
    <Float64 name="der(weights.W2[135])" valueReference="1231" description="Time derivative of weights.W2[135]" causality="local" variability="continuous" initial="calculated" derivative="463"/>
    <Float64 name="der(weights.W2[136])" valueReference="1232" description="Time derivative of weights.W2[136]" causality="local" variability="continuous" initial="calculated" derivative="464"/>
    <Float64 name="der(weights.W2[137])" valueReference="1233" description="Time derivative of weights.W2[137]" causality="local" variability="continuous" initial="calculated" derivative="465"/>
    <Float64 name="der(weights.W2[138])" valueReference="1234" description="Time derivative of weights.W2[138]" causality="local" variability="continuous" initial="calculated" derivative="466"/>
    <Float64 name="der(weights.W2[139])" valueReference="1235" description="Time derivative of weights.W2[139]" causality="local" variability="continuous" initial="calculated" derivative="467"/>
    <Float64 name="der(weights.W2[140])" valueReference="1236" description="Time derivative of weights.W2[140]" causality="local" variability="continuous" initial="calculated" derivative="468"/>
    <Float64 name="der(weights.W2[141])" valueReference="1237" description="Time derivative of weights.W2[141]" causality="local" variability="continuous" initial="calculated" derivative="469"/>
    <Float64 name="der(weights.W2[142])" valueReference="1238" description="Time derivative of weights.W2[142]" causality="local" variability="continuous" initial="calculated" derivative="470"/>
    <Float64 name="der(weights.W2[143])" valueReference="1239" description="Time derivative of weights.W2[143]" causality="local" variability="continuous" initial="calculated" derivative="471"/>
    <Float64 name="der(weights.W2[144])" valueReference="1240" description="Time derivative of weights.W2[144]" causality="local" variability="continuous" initial="calculated" derivative="472"/>
    <Float64 name="der(weights.W2[145])" valueReference="1241" description="Time derivative of weights.W2[145]" causality="local" variability="continuous" initial="calculated" derivative="473"/>
    <Float64 name="der(weights.W2[146])" valueReference="1242" description="Time derivative of weights.W2[146]" causality="local" variability="continuous" initial="calculated" derivative="474"/>
    <Float64 name="der(weights.W2[147])" valueReference="1243" description="Time derivative of weights.W2[147]" causality="local" variability="continuous" initial="calculated" derivative="475"/>
    <Float64 name="der(weights.W2[148])" valueReference="1244" description="Time derivative of weights.W2[148]" causality="local" variability="continuous" initial="calculated" derivative="476"/>
    <Float64 name="der(weights.W2[149])" valueReference="1245" description="Time derivative of weights.W2[149]" causality="local" variability="continuous" initial="calculated" derivative="477"/>
    <Float64 name="der(weights.W2[150])" valueReference="1246" description="Time derivative of weights.W2[150]" causality="local" variability="continuous" initial="calculated" derivative="478"/>
    <Float64 name="der(weights.W2[151])" valueReference="1247" description="Time derivative of weights.W2[151]" causality="local" variability="continuous" initial="calculated" derivative="479"/>
    <Float64 name="der(weights.W2[152])" valueReference="1248" description="Time derivative of weights.W2[152]" causality="local" variability="continuous" initial="calculated" derivative="480"/>
    <Float64 name="der(weights.W2[153])" valueReference="1249" description="Time derivative of weights.W2[153]" causality="local" variability="continuous" initial="calculated" derivative="481"/>
    <Float64 name="der(weights.W2[154])" valueReference="1250" description="Time derivative of weights.W2[154]" causality="local" variability="continuous" initial="calculated" derivative="482"/>
    <Float64 name="der(weights.W2[155])" valueReference="1251" description="Time derivative of weights.W2[155]" causality="local" variability="continuous" initial="calculated" derivative="483"/>
    <Float64 name="der(weights.W2[156])" valueReference="1252" description="Time derivative of weights.W2[156]" causality="local" variability="continuous" initial="calculated" derivative="484"/>
    <Float64 name="der(weights.W2[157])" valueReference="1253" description="Time derivative of weights.W2[157]" causality="local" variability="continuous" initial="calculated" derivative="485"/>
    <Float64 name="der(weights.W2[158])" valueReference="1254" description="Time derivative of weights.W2[158]" causality="local" variability="continuous" initial="calculated" derivative="486"/>
    <Float64 name="der(weights.W2[159])" valueReference="1255" description="Time derivative of weights.W2[159]" causality="local" variability="continuous" initial="calculated" derivative="487"/>
    <Float64 name="der(weights.W2[160])" valueReference="1256" description="Time derivative of weights.W2[160]" causality="local" variability="continuous" initial="calculated" derivative="488"/>
    <Float64 name="der(weights.W2[161])" valueReference="1257" description="Time derivative of weights.W2[161]" causality="local" variability="continuous" initial="calculated" derivative="489"/>
    <Float64 name="der(weights.W2[162])" valueReference="1258" description="Time derivative of weights.W2[162]" causality="local" variability="continuous" initial="calculated" derivative="490"/>
    <Float64 name="der(weights.W2[163])" valueReference="1259" description="Time derivative of weights.W2[163]" causality="local" variability="continuous" initial="calculated" derivative="491"/>
    <Float64 name="der(weights.W2[164])" valueReference="1260" description="Time derivative of weights.W2[164]" causality="local" variability="continuous" initial="calculated" derivative="492"/>
    <Float64 name="der(weights.W2[165])" valueReference="1261" description="Time derivative of weights.W2[165]" causality="local" variability="continuous" initial="calculated" derivative="493"/>
    <Float64 name="der(weights.W2[166])" valueReference="1262" description="Time derivative of weights.W2[166]" causality="local" variability="continuous" initial="calculated" derivative="494"/>
    <Float64 name="der(weights.W2[167])" valueReference="1263" description="Time derivative of weights.W2[167]" causality="local" variability="continuous" initial="calculated" derivative="495"/>
    <Float64 name="der(weights.W2[168])" valueReference="1264" description="Time derivative of weights.W2[168]" causality="local" variability="continuous" initial="calculated" derivative="496"/>
    <Float64 name="der(weights.W2[169])" valueReference="1265" description="Time derivative of weights.W2[169]" causality="local" variability="continuous" initial="calculated" derivative="497"/>
    <Float64 name="der(weights.W2[170])" valueReference="1266" description="Time derivative of weights.W2[170]" causality="local" variability="continuous" initial="calculated" derivative="498"/>
    <Float64 name="der(weights.W2[171])" valueReference="1267" description="Time derivative of weights.W2[171]" causality="local" variability="continuous" initial="calculated" derivative="499"/>
    <Float64 name="der(weights.W2[172])" valueReference="1268" description="Time derivative of weights.W2[172]" causality="local" variability="continuous" initial="calculated" derivative="500"/>
    <Float64 name="der(weights.W2[173])" valueReference="1269" description="Time derivative of weights.W2[173]" causality="local" variability="continuous" initial="calculated" derivative="501"/>
    <Float64 name="der(weights.W2[174])" valueReference="1270" description="Time derivative of weights.W2[174]" causality="local" variability="continuous" initial="calculated" derivative="502"/>
    <Float64 name="der(weights.W2[175])" valueReference="1271" description="Time derivative of weights.W2[175]" causality="local" variability="continuous" initial="calculated" derivative="503"/>
    <Float64 name="der(weights.W2[176])" valueReference="1272" description="Time derivative of weights.W2[176]" causality="local" variability="continuous" initial="calculated" derivative="504"/>
    <Float64 name="der(weights.W2[177])" valueReference="1273" description="Time derivative of weights.W2[177]" causality="local" variability="continuous" initial="calculated" derivative="505"/>
    <Float64 name="der(weights.W2[178])" valueReference="1274" description="Time derivative of weights.W2[178]" causality="local" variability="continuous" initial="calculated" derivative="506"/>
    <Float64 name="der(weights.W2[179])" valueReference="1275" description="Time derivative of weights.W2[179]" causality="local" variability="continuous" initial="calculated" derivative="507"/>
    <Float64 name="der(weights.W2[180])" valueReference="1276" description="Time derivative of weights.W2[180]" causality="local" variability="continuous" initial="calculated" derivative="508"/>
    <Float64 name="der(weights.W2[181])" valueReference="1277" description="Time derivative of weights.W2[181]" causality="local" variability="continuous" initial="calculated" derivative="509"/>
    <Float64 name="der(weights.W2[182])" valueReference="1278" description="Time derivative of weights.W2[182]" causality="local" variability="continuous" initial="calculated" derivative="510"/>
    <Float64 name="der(weights.W2[183])" valueReference="1279" description="Time derivative of weights.W2[183]" causality="local" variability="continuous" initial="calculated" derivative="511"/>
    <Float64 name="der(weights.W2[184])" valueReference="1280" description="Time derivative of weights.W2[184]" causality="local" variability="continuous" initial="calculated" derivative="512"/>
    <Float64 name="der(weights.W2[185])" valueReference="1281" description="Time derivative of weights.W2[185]" causality="local" variability="continuous" initial="calculated" derivative="513"/>
    <Float64 name="der(weights.W2[186])" valueReference="1282" description="Time derivative of weights.W2[186]" causality="local" variability="continuous" initial="calculated" derivative="514"/>
    <Float64 name="der(weights.W2[187])" valueReference="1283" description="Time derivative of weights.W2[187]" causality="local" variability="continuous" initial="calculated" derivative="515"/>
    <Float64 name="der(weights.W2[188])" valueReference="1284" description="Time derivative of weights.W2[188]" causality="local" variability="continuous" initial="calculated" derivative="516"/>
    <Float64 name="der(weights.W2[189])" valueReference="1285" description="Time derivative of weights.W2[189]" causality="local" variability="continuous" initial="calculated" derivative="517"/>
    <Float64 name="der(weights.W2[190])" valueReference="1286" description="Time derivative of weights.W2[190]" causality="local" variability="continuous" initial="calculated" derivative="518"/>
    <Float64 name="der(weights.W2[191])" valueReference="1287" description="Time derivative of weights.W2[191]" causality="local" variability="continuous" initial="calculated" derivative="519"/>
    <Float64 name="der(weights.W2[192])" valueReference="1288" description="Time derivative of weights.W2[192]" causality="local" variability="continuous" initial="calculated" derivative="520"/>
    <Float64 name="der(weights.W2[193])" valueReference="1289" description="Time derivative of weights.W2[193]" causality="local" variability="continuous" initial="calculated" derivative="521"/>
    <Float64 name="der(weights.W2[194])" valueReference="1290" description="Time derivative of weights.W2[194]" causality="local" variability="continuous" initial="calculated" derivative="522"/>
    <Float64 name="der(weights.W2[195])" valueReference="1291" description="Time derivative of weights.W2[195]" causality="local" variability="continuous" initial="calculated" derivative="523"/>
    <Float64 name="der(weights.W2[196])" valueReference="1292" description="Time derivative of weights.W2[196]" causality="local" variability="continuous" initial="calculated" derivative="524"/>
    <Float64 name="der(weights.W2[197])" valueReference="1293" description="Time derivative of weights.W2[197]" causality="local" variability="continuous" initial="calculated" derivative="525"/>
    <Float64 name="der(weights.W2[198])" valueReference="1294" description="Time derivative of weights.W2[198]" causality="local" variability="continuous" initial="calculated" derivative="526"/>
    <Float64 name="der(weights.W2[199])" valueReference="1295" description="Time derivative of weights.W2[199]" causality="local" variability="continuous" initial="calculated" derivative="527"/>
    <Float64 name="der(weights.W2[200])" valueReference="1296" description="Time derivative of weights.W2[200]" causality="local" variability="continuous" initial="calculated" derivative="528"/>
    <Float64 name="der(weights.W2[201])" valueReference="1297" description="Time derivative of weights.W2[201]" causality="local" variability="continuous" initial="calculated" derivative="529"/>
    <Float64 name="der(weights.W2[202])" valueReference="1298" description="Time derivative of weights.W2[202]" causality="local" variability="continuous" initial="calculated" derivative="530"/>
    <Float64 name="der(weights.W2[203])" valueReference="1299" description="Time derivative of weights.W2[203]" causality="local" variability="continuous" initial="calculated" derivative="531"/>
    <Float64 name="der(weights.W2[204])" valueReference="1300" description="Time derivative of weights.W2[204]" causality="local" variability="continuous" initial="calculated" derivative="532"/>
    <Float64 name="der(weights.W2[205])" valueReference="1301" description="Time derivative of weights.W2[205]" causality="local" variability="continuous" initial="calculated" derivative="533"/>
    <Float64 name="der(weights.W2[206])" valueReference="1302" description="Time derivative of weights.W2[206]" causality="local" variability="continuous" initial="calculated" derivative="534"/>
    <Float64 name="der(weights.W2[207])" valueReference="1303" description="Time derivative of weights.W2[207]" causality="local" variability="continuous" initial="calculated" derivative="535"/>
    <Float64 name="der(weights.W2[208])" valueReference="1304" description="Time derivative of weights.W2[208]" causality="local" variability="continuous" initial="calculated" derivative="536"/>
    <Float64 name="der(weights.W2[209])" valueReference="1305" description="Time derivative of weights.W2[209]" causality="local" variability="continuous" initial="calculated" derivative="537"/>
    <Float64 name="der(weights.W2[210])" valueReference="1306" description="Time derivative of weights.W2[210]" causality="local" variability="continuous" initial="calculated" derivative="538"/>
    <Float64 name="der(weights.W2[211])" valueReference="1307" description="Time derivative of weights.W2[211]" causality="local" variability="continuous" initial="calculated" derivative="539"/>
    <Float64 name="der(weights.W2[212])" valueReference="1308" description="Time derivative of weights.W2[212]" causality="local" variability="continuous" initial="calculated" derivative="540"/>
    <Float64 name="der(weights.W2[213])" valueReference="1309" description="Time derivative of weights.W2[213]" causality="local" variability="continuous" initial="calculated" derivative="541"/>
    <Float64 name="der(weights.W2[214])" valueReference="1310" description="Time derivative of weights.W2[214]" causality="local" variability="continuous" initial="calculated" derivative="542"/>
    <Float64 name="der(weights.W2[215])" valueReference="1311" description="Time derivative of weights.W2[215]" causality="local" variability="continuous" initial="calculated" derivative="543"/>
    <Float64 name="der(weights.W2[216])" valueReference="1312" description="Time derivative of weights.W2[216]" causality="local" variability="continuous" initial="calculated" derivative="544"/>
    <Float64 name="der(weights.W2[217])" valueReference="1313" description="Time derivative of weights.W2[217]" causality="local" variability="continuous" initial="calculated" derivative="545"/>
    <Float64 name="der(weights.W2[218])" valueReference="1314" description="Time derivative of weights.W2[218]" causality="local" variability="continuous" initial="calculated" derivative="546"/>
    <Float64 name="der(weights.W2[219])" valueReference="1315" description="Time derivative of weights.W2[219]" causality="local" variability="continuous" initial="calculated" derivative="547"/>
    <Float64 name="der(weights.W2[220])" valueReference="1316" description="Time derivative of weights.W2[220]" causality="local" variability="continuous" initial="calculated" derivative="548"/>
    <Float64 name="der(weights.W2[221])" valueReference="1317" description="Time derivative of weights.W2[221]" causality="local" variability="continuous" initial="calculated" derivative="549"/>
    <Float64 name="der(weights.W2[222])" valueReference="1318" description="Time derivative of weights.W2[222]" causality="local" variability="continuous" initial="calculated" derivative="550"/>
    <Float64 name="der(weights.W2[223])" valueReference="1319" description="Time derivative of weights.W2[223]" causality="local" variability="continuous" initial="calculated" derivative="551"/>
    <Float64 name="der(weights.W2[224])" valueReference="1320" description="Time derivative of weights.W2[224]" causality="local" variability="continuous" initial="calculated" derivative="552"/>
    <Float64 name="der(weights.W2[225])" valueReference="1321" description="Time derivative of weights.W2[225]" causality="local" variability="continuous" initial="calculated" derivative="553"/>
    <Float64 name="der(weights.W2[226])" valueReference="1322" description="Time derivative of weights.W2[226]" causality="local" variability="continuous" initial="calculated" derivative="554"/>
    <Float64 name="der(weights.W2[227])" valueReference="1323" description="Time derivative of weights.W2[227]" causality="local" variability="continuous" initial="calculated" derivative="555"/>
    <Float64 name="der(weights.W2[228])" valueReference="1324" description="Time derivative of weights.W2[228]" causality="local" variability="continuous" initial="calculated" derivative="556"/>
    <Float64 name="der(weights.W2[229])" valueReference="1325" description="Time derivative of weights.W2[229]" causality="local" variability="continuous" initial="calculated" derivative="557"/>
    <Float64 name="der(weights.W2[230])" valueReference="1326" description="Time derivative of weights.W2[230]" causality="local" variability="continuous" initial="calculated" derivative="558"/>
    <Float64 name="der(weights.W2[231])" valueReference="1327" description="Time derivative of weights.W2[231]" causality="local" variability="continuous" initial="calculated" derivative="559"/>
    <Float64 name="der(weights.W2[232])" valueReference="1328" description="Time derivative of weights.W2[232]" causality="local" variability="continuous" initial="calculated" derivative="560"/>
    <Float64 name="der(weights.W2[233])" valueReference="1329" description="Time derivative of weights.W2[233]" causality="local" variability="continuous" initial="calculated" derivative="561"/>
    <Float64 name="der(weights.W2[234])" valueReference="1330" description="Time derivative of weights.W2[234]" causality="local" variability="continuous" initial="calculated" derivative="562"/>
    <Float64 name="der(weights.W2[235])" valueReference="1331" description="Time derivative of weights.W2[235]" causality="local" variability="continuous" initial="calculated" derivative="563"/>
    <Float64 name="der(weights.W2[236])" valueReference="1332" description="Time derivative of weights.W2[236]" causality="local" variability="continuous" initial="calculated" derivative="564"/>
    <Float64 name="der(weights.W2[237])" valueReference="1333" description="Time derivative of weights.W2[237]" causality="local" variability="continuous" initial="calculated" derivative="565"/>
    <Float64 name="der(weights.W2[238])" valueReference="1334" description="Time derivative of weights.W2[238]" causality="local" variability="continuous" initial="calculated" derivative="566"/>
    <Float64 name="der(weights.W2[239])" valueReference="1335" description="Time derivative of weights.W2[239]" causality="local" variability="continuous" initial="calculated" derivative="567"/>
    <Float64 name="der(weights.W2[240])" valueReference="1336" description="Time derivative of weights.W2[240]" causality="local" variability="continuous" initial="calculated" derivative="568"/>
    <Float64 name="der(weights.W2[241])" valueReference="1337" description="Time derivative of weights.W2[241]" causality="local" variability="continuous" initial="calculated" derivative="569"/>
    <Float64 name="der(weights.W2[242])" valueReference="1338" description="Time derivative of weights.W2[242]" causality="local" variability="continuous" initial="calculated" derivative="570"/>
    <Float64 name="der(weights.W2[243])" valueReference="1339" description="Time derivative of weights.W2[243]" causality="local" variability="continuous" initial="calculated" derivative="571"/>
    <Float64 name="der(weights.W2[244])" valueReference="1340" description="Time derivative of weights.W2[244]" causality="local" variability="continuous" initial="calculated" derivative="572"/>
    <Float64 name="der(weights.W2[245])" valueReference="1341" description="Time derivative of weights.W2[245]" causality="local" variability="continuous" initial="calculated" derivative="573"/>
    <Float64 name="der(weights.W2[246])" valueReference="1342" description="Time derivative of weights.W2[246]" causality="local" variability="continuous" initial="calculated" derivative="574"/>
    <Float64 name="der(weights.W2[247])" valueReference="1343" description="Time derivative of weights.W2[247]" causality="local" variability="continuous" initial="calculated" derivative="575"/>
    <Float64 name="der(weights.W2[248])" valueReference="1344" description="Time derivative of weights.W2[248]" causality="local" variability="continuous" initial="calculated" derivative="576"/>
    <Float64 name="der(weights.W2[249])" valueReference="1345" description="Time derivative of weights.W2[249]" causality="local" variability="continuous" initial="calculated" derivative="577"/>
    <Float64 name="der(weights.W2[250])" valueReference="1346" description="Time derivative of weights.W2[250]" causality="local" variability="continuous" initial="calculated" derivative="578"/>
    <Float64 name="der(weights.W2[251])" valueReference="1347" description="Time derivative of weights.W2[251]" causality="local" variability="continuous" initial="calculated" derivative="579"/>
    <Float64 name="der(weights.W2[252])" valueReference="1348" description="Time derivative of weights.W2[252]" causality="local" variability="continuous" initial="calculated" derivative="580"/>
    <Float64 name="der(weights.W2[253])" valueReference="1349" description="Time derivative of weights.W2[253]" causality="local" variability="continuous" initial="calculated" derivative="581"/>
    <Float64 name="der(weights.W2[254])" valueReference="1350" description="Time derivative of weights.W2[254]" causality="local" variability="continuous" initial="calculated" derivative="582"/>
    <Float64 name="der(weights.W2[255])" valueReference="1351" description="Time derivative of weights.W2[255]" causality="local" variability="continuous" initial="calculated" derivative="583"/>
    <Float64 name="der(weights.W2[256])" valueReference="1352" description="Time derivative of weights.W2[256]" causality="local" variability="continuous" initial="calculated" derivative="584"/>
    <Float64 name="der(weights.W3[1])" valueReference="1353" description="Time derivative of weights.W3[1]" causality="local" variability="continuous" initial="calculated" derivative="585"/>
    <Float64 name="der(weights.W3[2])" valueReference="1354" description="Time derivative of weights.W3[2]" causality="local" variability="continuous" initial="calculated" derivative="586"/>
    <Float64 name="der(weights.W3[3])" valueReference="1355" description="Time derivative of weights.W3[3]" causality="local" variability="continuous" initial="calculated" derivative="587"/>
    <Float64 name="der(weights.W3[4])" valueReference="1356" description="Time derivative of weights.W3[4]" causality="local" variability="continuous" initial="calculated" derivative="588"/>
    <Float64 name="der(weights.W3[5])" valueReference="1357" description="Time derivative of weights.W3[5]" causality="local" variability="continuous" initial="calculated" derivative="589"/>
    <Float64 name="der(weights.W3[6])" valueReference="1358" description="Time derivative of weights.W3[6]" causality="local" variability="continuous" initial="calculated" derivative="590"/>
    <Float64 name="der(weights.W3[7])" valueReference="1359" description="Time derivative of weights.W3[7]" causality="local" variability="continuous" initial="calculated" derivative="591"/>
    <Float64 name="der(weights.W3[8])" valueReference="1360" description="Time derivative of weights.W3[8]" causality="local" variability="continuous" initial="calculated" derivative="592"/>
    <Float64 name="der(weights.W3[9])" valueReference="1361" description="Time derivative of weights.W3[9]" causality="local" variability="continuous" initial="calculated" derivative="593"/>
    <Float64 name="der(weights.W3[10])" valueReference="1362" description="Time derivative of weights.W3[10]" causality="local" variability="continuous" initial="calculated" derivative="594"/>
    <Float64 name="der(weights.W3[11])" valueReference="1363" description="Time derivative of weights.W3[11]" causality="local" variability="continuous" initial="calculated" derivative="595"/>
    <Float64 name="der(weights.W3[12])" valueReference="1364" description="Time derivative of weights.W3[12]" causality="local" variability="continuous" initial="calculated" derivative="596"/>
    <Float64 name="der(weights.W3[13])" valueReference="1365" description="Time derivative of weights.W3[13]" causality="local" variability="continuous" initial="calculated" derivative="597"/>
    <Float64 name="der(weights.W3[14])" valueReference="1366" description="Time derivative of weights.W3[14]" causality="local" variability="continuous" initial="calculated" derivative="598"/>
    <Float64 name="der(weights.W3[15])" valueReference="1367" description="Time derivative of weights.W3[15]" causality="local" variability="continuous" initial="calculated" derivative="599"/>
    <Float64 name="der(weights.W3[16])" valueReference="1368" description="Time derivative of weights.W3[16]" causality="local" variability="continuous" initial="calculated" derivative="600"/>
    <Float64 name="der(weights.W3[17])" valueReference="1369" description="Time derivative of weights.W3[17]" causality="local" variability="continuous" initial="calculated" derivative="601"/>
    <Float64 name="der(weights.W3[18])" valueReference="1370" description="Time derivative of weights.W3[18]" causality="local" variability="continuous" initial="calculated" derivative="602"/>
    <Float64 name="der(weights.W3[19])" valueReference="1371" description="Time derivative of weights.W3[19]" causality="local" variability="continuous" initial="calculated" derivative="603"/>
    <Float64 name="der(weights.W3[20])" valueReference="1372" description="Time derivative of weights.W3[20]" causality="local" variability="continuous" initial="calculated" derivative="604"/>
    <Float64 name="der(weights.W3[21])" valueReference="1373" description="Time derivative of weights.W3[21]" causality="local" variability="continuous" initial="calculated" derivative="605"/>
    <Float64 name="der(weights.W3[22])" valueReference="1374" description="Time derivative of weights.W3[22]" causality="local" variability="continuous" initial="calculated" derivative="606"/>
    <Float64 name="der(weights.W3[23])" valueReference="1375" description="Time derivative of weights.W3[23]" causality="local" variability="continuous" initial="calculated" derivative="607"/>
    <Float64 name="der(weights.W3[24])" valueReference="1376" description="Time derivative of weights.W3[24]" causality="local" variability="continuous" initial="calculated" derivative="608"/>
    <Float64 name="der(weights.W3[25])" valueReference="1377" description="Time derivative of weights.W3[25]" causality="local" variability="continuous" initial="calculated" derivative="609"/>
    <Float64 name="der(weights.W3[26])" valueReference="1378" description="Time derivative of weights.W3[26]" causality="local" variability="continuous" initial="calculated" derivative="610"/>
    <Float64 name="der(weights.W3[27])" valueReference="1379" description="Time derivative of weights.W3[27]" causality="local" variability="continuous" initial="calculated" derivative="611"/>
    <Float64 name="der(weights.W3[28])" valueReference="1380" description="Time derivative of weights.W3[28]" causality="local" variability="continuous" initial="calculated" derivative="612"/>
    <Float64 name="der(weights.W3[29])" valueReference="1381" description="Time derivative of weights.W3[29]" causality="local" variability="continuous" initial="calculated" derivative="613"/>
    <Float64 name="der(weights.W3[30])" valueReference="1382" description="Time derivative of weights.W3[30]" causality="local" variability="continuous" initial="calculated" derivative="614"/>
    <Float64 name="der(weights.W3[31])" valueReference="1383" description="Time derivative of weights.W3[31]" causality="local" variability="continuous" initial="calculated" derivative="615"/>
    <Float64 name="der(weights.W3[32])" valueReference="1384" description="Time derivative of weights.W3[32]" causality="local" variability="continuous" initial="calculated" derivative="616"/>
    <Float64 name="der(weights.W3[33])" valueReference="1385" description="Time derivative of weights.W3[33]" causality="local" variability="continuous" initial="calculated" derivative="617"/>
    <Float64 name="der(weights.W3[34])" valueReference="1386" description="Time derivative of weights.W3[34]" causality="local" variability="continuous" initial="calculated" derivative="618"/>
    <Float64 name="der(weights.W3[35])" valueReference="1387" description="Time derivative of weights.W3[35]" causality="local" variability="continuous" initial="calculated" derivative="619"/>
    <Float64 name="der(weights.W3[36])" valueReference="1388" description="Time derivative of weights.W3[36]" causality="local" variability="continuous" initial="calculated" derivative="620"/>
    <Float64 name="der(weights.W3[37])" valueReference="1389" description="Time derivative of weights.W3[37]" causality="local" variability="continuous" initial="calculated" derivative="621"/>
    <Float64 name="der(weights.W3[38])" valueReference="1390" description="Time derivative of weights.W3[38]" causality="local" variability="continuous" initial="calculated" derivative="622"/>
    <Float64 name="der(weights.W3[39])" valueReference="1391" description="Time derivative of weights.W3[39]" causality="local" variability="continuous" initial="calculated" derivative="623"/>
    <Float64 name="der(weights.W3[40])" valueReference="1392" description="Time derivative of weights.W3[40]" causality="local" variability="continuous" initial="calculated" derivative="624"/>
    <Float64 name="der(weights.W3[41])" valueReference="1393" description="Time derivative of weights.W3[41]" causality="local" variability="continuous" initial="calculated" derivative="625"/>
    <Float64 name="der(weights.W3[42])" valueReference="1394" description="Time derivative of weights.W3[42]" causality="local" variability="continuous" initial="calculated" derivative="626"/>
    <Float64 name="der(weights.W3[43])" valueReference="1395" description="Time derivative of weights.W3[43]" causality="local" variability="continuous" initial="calculated" derivative="627"/>
    <Float64 name="der(weights.W3[44])" valueReference="1396" description="Time derivative of weights.W3[44]" causality="local" variability="continuous" initial="calculated" derivative="628"/>
    <Float64 name="der(weights.W3[45])" valueReference="1397" description="Time derivative of weights.W3[45]" causality="local" variability="continuous" initial="calculated" derivative="629"/>
    <Float64 name="der(weights.W3[46])" valueReference="1398" description="Time derivative of weights.W3[46]" causality="local" variability="continuous" initial="calculated" derivative="630"/>
    <Float64 name="der(weights.W3[47])" valueReference="1399" description="Time derivative of weights.W3[47]" causality="local" variability="continuous" initial="calculated" derivative="631"/>
    <Float64 name="der(weights.W3[48])" valueReference="1400" description="Time derivative of weights.W3[48]" causality="local" variability="continuous" initial="calculated" derivative="632"/>
    <Float64 name="der(weights.W3[49])" valueReference="1401" description="Time derivative of weights.W3[49]" causality="local" variability="continuous" initial="calculated" derivative="633"/>
    <Float64 name="der(weights.W3[50])" valueReference="1402" description="Time derivative of weights.W3[50]" causality="local" variability="continuous" initial="calculated" derivative="634"/>
    <Float64 name="der(weights.W3[51])" valueReference="1403" description="Time derivative of weights.W3[51]" causality="local" variability="continuous" initial="calculated" derivative="635"/>
    <Float64 name="der(weights.W3[52])" valueReference="1404" description="Time derivative of weights.W3[52]" causality="local" variability="continuous" initial="calculated" derivative="636"/>
    <Float64 name="der(weights.W3[53])" valueReference="1405" description="Time derivative of weights.W3[53]" causality="local" variability="continuous" initial="calculated" derivative="637"/>
    <Float64 name="der(weights.W3[54])" valueReference="1406" description="Time derivative of weights.W3[54]" causality="local" variability="continuous" initial="calculated" derivative="638"/>
    <Float64 name="der(weights.W3[55])" valueReference="1407" description="Time derivative of weights.W3[55]" causality="local" variability="continuous" initial="calculated" derivative="639"/>
    <Float64 name="der(weights.W3[56])" valueReference="1408" description="Time derivative of weights.W3[56]" causality="local" variability="continuous" initial="calculated" derivative="640"/>
    <Float64 name="der(weights.W3[57])" valueReference="1409" description="Time derivative of weights.W3[57]" causality="local" variability="continuous" initial="calculated" derivative="641"/>
    <Float64 name="der(weights.W3[58])" valueReference="1410" description="Time derivative of weights.W3[58]" causality="local" variability="continuous" initial="calculated" derivative="642"/>
    <Float64 name="der(weights.W3[59])" valueReference="1411" description="Time derivative of weights.W3[59]" causality="local" variability="continuous" initial="calculated" derivative="643"/>
    <Float64 name="der(weights.W3[60])" valueReference="1412" description="Time derivative of weights.W3[60]" causality="local" variability="continuous" initial="calculated" derivative="644"/>
    <Float64 name="der(weights.W3[61])" valueReference="1413" description="Time derivative of weights.W3[61]" causality="local" variability="continuous" initial="calculated" derivative="645"/>
    <Float64 name="der(weights.W3[62])" valueReference="1414" description="Time derivative of weights.W3[62]" causality="local" variability="continuous" initial="calculated" derivative="646"/>
    <Float64 name="der(weights.W3[63])" valueReference="1415" description="Time derivative of weights.W3[63]" causality="local" variability="continuous" initial="calculated" derivative="647"/>
    <Float64 name="der(weights.W3[64])" valueReference="1416" description="Time derivative of weights.W3[64]" causality="local" variability="continuous" initial="calculated" derivative="648"/>
    <Float64 name="der(weights.W3[65])" valueReference="1417" description="Time derivative of weights.W3[65]" causality="local" variability="continuous" initial="calculated" derivative="649"/>
    <Float64 name="der(weights.W3[66])" valueReference="1418" description="Time derivative of weights.W3[66]" causality="local" variability="continuous" initial="calculated" derivative="650"/>
    <Float64 name="der(weights.W3[67])" valueReference="1419" description="Time derivative of weights.W3[67]" causality="local" variability="continuous" initial="calculated" derivative="651"/>
    <Float64 name="der(weights.W3[68])" valueReference="1420" description="Time derivative of weights.W3[68]" causality="local" variability="continuous" initial="calculated" derivative="652"/>
    <Float64 name="der(weights.W3[69])" valueReference="1421" description="Time derivative of weights.W3[69]" causality="local" variability="continuous" initial="calculated" derivative="653"/>
    <Float64 name="der(weights.W3[70])" valueReference="1422" description="Time derivative of weights.W3[70]" causality="local" variability="continuous" initial="calculated" derivative="654"/>
    <Float64 name="der(weights.W3[71])" valueReference="1423" description="Time derivative of weights.W3[71]" causality="local" variability="continuous" initial="calculated" derivative="655"/>
    <Float64 name="der(weights.W3[72])" valueReference="1424" description="Time derivative of weights.W3[72]" causality="local" variability="continuous" initial="calculated" derivative="656"/>
    <Float64 name="der(weights.W3[73])" valueReference="1425" description="Time derivative of weights.W3[73]" causality="local" variability="continuous" initial="calculated" derivative="657"/>
    <Float64 name="der(weights.W3[74])" valueReference="1426" description="Time derivative of weights.W3[74]" causality="local" variability="continuous" initial="calculated" derivative="658"/>
    <Float64 name="der(weights.W3[75])" valueReference="1427" description="Time derivative of weights.W3[75]" causality="local" variability="continuous" initial="calculated" derivative="659"/>
    <Float64 name="der(weights.W3[76])" valueReference="1428" description="Time derivative of weights.W3[76]" causality="local" variability="continuous" initial="calculated" derivative="660"/>
    <Float64 name="der(weights.W3[77])" valueReference="1429" description="Time derivative of weights.W3[77]" causality="local" variability="continuous" initial="calculated" derivative="661"/>
    <Float64 name="der(weights.W3[78])" valueReference="1430" description="Time derivative of weights.W3[78]" causality="local" variability="continuous" initial="calculated" derivative="662"/>
    <Float64 name="der(weights.W3[79])" valueReference="1431" description="Time derivative of weights.W3[79]" causality="local" variability="continuous" initial="calculated" derivative="663"/>
    <Float64 name="der(weights.W3[80])" valueReference="1432" description="Time derivative of weights.W3[80]" causality="local" variability="continuous" initial="calculated" derivative="664"/>
    <Float64 name="der(weights.W3[81])" valueReference="1433" description="Time derivative of weights.W3[81]" causality="local" variability="continuous" initial="calculated" derivative="665"/>
    <Float64 name="der(weights.W3[82])" valueReference="1434" description="Time derivative of weights.W3[82]" causality="local" variability="continuous" initial="calculated" derivative="666"/>
    <Float64 name="der(weights.W3[83])" valueReference="1435" description="Time derivative of weights.W3[83]" causality="local" variability="continuous" initial="calculated" derivative="667"/>
    <Float64 name="der(weights.W3[84])" valueReference="1436" description="Time derivative of weights.W3[84]" causality="local" variability="continuous" initial="calculated" derivative="668"/>
    <Float64 name="der(weights.W3[85])" valueReference="1437" description="Time derivative of weights.W3[85]" causality="local" variability="continuous" initial="calculated" derivative="669"/>
    <Float64 name="der(weights.W3[86])" valueReference="1438" description="Time derivative of weights.W3[86]" causality="local" variability="continuous" initial="calculated" derivative="670"/>
    <Float64 name="der(weights.W3[87])" valueReference="1439" description="Time derivative of weights.W3[87]" causality="local" variability="continuous" initial="calculated" derivative="671"/>
    <Float64 name="der(weights.W3[88])" valueReference="1440" description="Time derivative of weights.W3[88]" causality="local" variability="continuous" initial="calculated" derivative="672"/>
    <Float64 name="der(weights.W3[89])" valueReference="1441" description="Time derivative of weights.W3[89]" causality="local" variability="continuous" initial="calculated" derivative="673"/>
    <Float64 name="der(weights.W3[90])" valueReference="1442" description="Time derivative of weights.W3[90]" causality="local" variability="continuous" initial="calculated" derivative="674"/>
    <Float64 name="der(weights.W3[91])" valueReference="1443" description="Time derivative of weights.W3[91]" causality="local" variability="continuous" initial="calculated" derivative="675"/>
    <Float64 name="der(weights.W3[92])" valueReference="1444" description="Time derivative of weights.W3[92]" causality="local" variability="continuous" initial="calculated" derivative="676"/>
    <Float64 name="der(weights.W3[93])" valueReference="1445" description="Time derivative of weights.W3[93]" causality="local" variability="continuous" initial="calculated" derivative="677"/>
    <Float64 name="der(weights.W3[94])" valueReference="1446" description="Time derivative of weights.W3[94]" causality="local" variability="continuous" initial="calculated" derivative="678"/>
    <Float64 name="der(weights.W3[95])" valueReference="1447" description="Time derivative of weights.W3[95]" causality="local" variability="continuous" initial="calculated" derivative="679"/>
    <Float64 name="der(weights.W3[96])" valueReference="1448" description="Time derivative of weights.W3[96]" causality="local" variability="continuous" initial="calculated" derivative="680"/>
    <Float64 name="der(weights.W3[97])" valueReference="1449" description="Time derivative of weights.W3[97]" causality="local" variability="continuous" initial="calculated" derivative="681"/>
    <Float64 name="der(weights.W3[98])" valueReference="1450" description="Time derivative of weights.W3[98]" causality="local" variability="continuous" initial="calculated" derivative="682"/>
    <Float64 name="der(weights.W3[99])" valueReference="1451" description="Time derivative of weights.W3[99]" causality="local" variability="continuous" initial="calculated" derivative="683"/>
    <Float64 name="der(weights.W3[100])" valueReference="1452" description="Time derivative of weights.W3[100]" causality="local" variability="continuous" initial="calculated" derivative="684"/>
    <Float64 name="der(weights.W3[101])" valueReference="1453" description="Time derivative of weights.W3[101]" causality="local" variability="continuous" initial="calculated" derivative="685"/>
    <Float64 name="der(weights.W3[102])" valueReference="1454" description="Time derivative of weights.W3[102]" causality="local" variability="continuous" initial="calculated" derivative="686"/>
    <Float64 name="der(weights.W3[103])" valueReference="1455" description="Time derivative of weights.W3[103]" causality="local" variability="continuous" initial="calculated" derivative="687"/>
    <Float64 name="der(weights.W3[104])" valueReference="1456" description="Time derivative of weights.W3[104]" causality="local" variability="continuous" initial="calculated" derivative="688"/>
    <Float64 name="der(weights.W3[105])" valueReference="1457" description="Time derivative of weights.W3[105]" causality="local" variability="continuous" initial="calculated" derivative="689"/>
    <Float64 name="der(weights.W3[106])" valueReference="1458" description="Time derivative of weights.W3[106]" causality="local" variability="continuous" initial="calculated" derivative="690"/>
    <Float64 name="der(weights.W3[107])" valueReference="1459" description="Time derivative of weights.W3[107]" causality="local" variability="continuous" initial="calculated" derivative="691"/>
    <Float64 name="der(weights.W3[108])" valueReference="1460" description="Time derivative of weights.W3[108]" causality="local" variability="continuous" initial="calculated" derivative="692"/>
    <Float64 name="der(weights.W3[109])" valueReference="1461" description="Time derivative of weights.W3[109]" causality="local" variability="continuous" initial="calculated" derivative="693"/>
    <Float64 name="der(weights.W3[110])" valueReference="1462" description="Time derivative of weights.W3[110]" causality="local" variability="continuous" initial="calculated" derivative="694"/>
    <Float64 name="der(weights.W3[111])" valueReference="1463" description="Time derivative of weights.W3[111]" causality="local" variability="continuous" initial="calculated" derivative="695"/>
    <Float64 name="der(weights.W3[112])" valueReference="1464" description="Time derivative of weights.W3[112]" causality="local" variability="continuous" initial="calculated" derivative="696"/>
    <Float64 name="der(weights.W3[113])" valueReference="1465" description="Time derivative of weights.W3[113]" causality="local" variability="continuous" initial="calculated" derivative="697"/>
    <Float64 name="der(weights.W3[114])" valueReference="1466" description="Time derivative of weights.W3[114]" causality="local" variability="continuous" initial="calculated" derivative="698"/>
    <Float64 name="der(weights.W3[115])" valueReference="1467" description="Time derivative of weights.W3[115]" causality="local" variability="continuous" initial="calculated" derivative="699"/>
    <Float64 name="der(weights.W3[116])" valueReference="1468" description="Time derivative of weights.W3[116]" causality="local" variability="continuous" initial="calculated" derivative="700"/>
    <Float64 name="der(weights.W3[117])" valueReference="1469" description="Time derivative of weights.W3[117]" causality="local" variability="continuous" initial="calculated" derivative="701"/>
    <Float64 name="der(weights.W3[118])" valueReference="1470" description="Time derivative of weights.W3[118]" causality="local" variability="continuous" initial="calculated" derivative="702"/>
    <Float64 name="der(weights.W3[119])" valueReference="1471" description="Time derivative of weights.W3[119]" causality="local" variability="continuous" initial="calculated" derivative="703"/>
    <Float64 name="der(weights.W3[120])" valueReference="1472" description="Time derivative of weights.W3[120]" causality="local" variability="continuous" initial="calculated" derivative="704"/>
    <Float64 name="der(weights.W3[121])" valueReference="1473" description="Time derivative of weights.W3[121]" causality="local" variability="continuous" initial="calculated" derivative="705"/>
    <Float64 name="der(weights.W3[122])" valueReference="1474" description="Time derivative of weights.W3[122]" causality="local" variability="continuous" initial="calculated" derivative="706"/>
    <Float64 name="der(weights.W3[123])" valueReference="1475" description="Time derivative of weights.W3[123]" causality="local" variability="continuous" initial="calculated" derivative="707"/>
    <Float64 name="der(weights.W3[124])" valueReference="1476" description="Time derivative of weights.W3[124]" causality="local" variability="continuous" initial="calculated" derivative="708"/>
    <Float64 name="der(weights.W3[125])" valueReference="1477" description="Time derivative of weights.W3[125]" causality="local" variability="continuous" initial="calculated" derivative="709"/>
    <Float64 name="der(weights.W3[126])" valueReference="1478" description="Time derivative of weights.W3[126]" causality="local" variability="continuous" initial="calculated" derivative="710"/>
    <Float64 name="der(weights.W3[127])" valueReference="1479" description="Time derivative of weights.W3[127]" causality="local" variability="continuous" initial="calculated" derivative="711"/>
    <Float64 name="der(weights.W3[128])" valueReference="1480" description="Time derivative of weights.W3[128]" causality="local" variability="continuous" initial="calculated" derivative="712"/>
    <Float64 name="der(weights.W3[129])" valueReference="1481" description="Time derivative of weights.W3[129]" causality="local" variability="continuous" initial="calculated" derivative="713"/>
    <Float64 name="der(weights.W3[130])" valueReference="1482" description="Time derivative of weights.W3[130]" causality="local" variability="continuous" initial="calculated" derivative="714"/>
    <Float64 name="der(weights.W3[131])" valueReference="1483" description="Time derivative of weights.W3[131]" causality="local" variability="continuous" initial="calculated" derivative="715"/>
    <Float64 name="der(weights.W3[132])" valueReference="1484" description="Time derivative of weights.W3[132]" causality="local" variability="continuous" initial="calculated" derivative="716"/>
    <Float64 name="der(weights.W3[133])" valueReference="1485" description="Time derivative of weights.W3[133]" causality="local" variability="continuous" initial="calculated" derivative="717"/>
    <Float64 name="der(weights.W3[134])" valueReference="1486" description="Time derivative of weights.W3[134]" causality="local" variability="continuous" initial="calculated" derivative="718"/>
    <Float64 name="der(weights.W3[135])" valueReference="1487" description="Time derivative of weights.W3[135]" causality="local" variability="continuous" initial="calculated" derivative="719"/>
    <Float64 name="der(weights.W3[136])" valueReference="1488" description="Time derivative of weights.W3[136]" causality="local" variability="continuous" initial="calculated" derivative="720"/>
    <Float64 name="der(weights.W3[137])" valueReference="1489" description="Time derivative of weights.W3[137]" causality="local" variability="continuous" initial="calculated" derivative="721"/>
    <Float64 name="der(weights.W3[138])" valueReference="1490" description="Time derivative of weights.W3[138]" causality="local" variability="continuous" initial="calculated" derivative="722"/>
    <Float64 name="der(weights.W3[139])" valueReference="1491" description="Time derivative of weights.W3[139]" causality="local" variability="continuous" initial="calculated" derivative="723"/>
    <Float64 name="der(weights.W3[140])" valueReference="1492" description="Time derivative of weights.W3[140]" causality="local" variability="continuous" initial="calculated" derivative="724"/>
    <Float64 name="der(weights.W3[141])" valueReference="1493" description="Time derivative of weights.W3[141]" causality="local" variability="continuous" initial="calculated" derivative="725"/>
    <Float64 name="der(weights.W3[142])" valueReference="1494" description="Time derivative of weights.W3[142]" causality="local" variability="continuous" initial="calculated" derivative="726"/>
    <Float64 name="der(weights.W3[143])" valueReference="1495" description="Time derivative of weights.W3[143]" causality="local" variability="continuous" initial="calculated" derivative="727"/>
    <Float64 name="der(weights.W3[144])" valueReference="1496" description="Time derivative of weights.W3[144]" causality="local" variability="continuous" initial="calculated" derivative="728"/>
    <Float64 name="der(weights.W3[145])" valueReference="1497" description="Time derivative of weights.W3[145]" causality="local" variability="continuous" initial="calculated" derivative="729"/>
    <Float64 name="der(weights.W3[146])" valueReference="1498" description="Time derivative of weights.W3[146]" causality="local" variability="continuous" initial="calculated" derivative="730"/>
    <Float64 name="der(weights.W3[147])" valueReference="1499" description="Time derivative of weights.W3[147]" causality="local" variability="continuous" initial="calculated" derivative="731"/>
    <Float64 name="der(weights.W3[148])" valueReference="1500" description="Time derivative of weights.W3[148]" causality="local" variability="continuous" initial="calculated" derivative="732"/>
    <Float64 name="der(weights.W3[149])" valueReference="1501" description="Time derivative of weights.W3[149]" causality="local" variability="continuous" initial="calculated" derivative="733"/>
    <Float64 name="der(weights.W3[150])" valueReference="1502" description="Time derivative of weights.W3[150]" causality="local" variability="continuous" initial="calculated" derivative="734"/>
    <Float64 name="der(weights.W3[151])" valueReference="1503" description="Time derivative of weights.W3[151]" causality="local" variability="continuous" initial="calculated" derivative="735"/>
    <Float64 name="der(weights.W3[152])" valueReference="1504" description="Time derivative of weights.W3[152]" causality="local" variability="continuous" initial="calculated" derivative="736"/>
    <Float64 name="der(weights.W3[153])" valueReference="1505" description="Time derivative of weights.W3[153]" causality="local" variability="continuous" initial="calculated" derivative="737"/>
    <Float64 name="der(weights.W3[154])" valueReference="1506" description="Time derivative of weights.W3[154]" causality="local" variability="continuous" initial="calculated" derivative="738"/>
    <Float64 name="der(weights.W3[155])" valueReference="1507" description="Time derivative of weights.W3[155]" causality="local" variability="continuous" initial="calculated" derivative="739"/>
    <Float64 name="der(weights.W3[156])" valueReference="1508" description="Time derivative of weights.W3[156]" causality="local" variability="continuous" initial="calculated" derivative="740"/>
    <Float64 name="der(weights.W3[157])" valueReference="1509" description="Time derivative of weights.W3[157]" causality="local" variability="continuous" initial="calculated" derivative="741"/>
    <Float64 name="der(weights.W3[158])" valueReference="1510" description="Time derivative of weights.W3[158]" causality="local" variability="continuous" initial="calculated" derivative="742"/>
    <Float64 name="der(weights.W3[159])" valueReference="1511" description="Time derivative of weights.W3[159]" causality="local" variability="continuous" initial="calculated" derivative="743"/>
    <Float64 name="der(weights.W3[160])" valueReference="1512" description="Time derivative of weights.W3[160]" causality="local" variability="continuous" initial="calculated" derivative="744"/>
    <Float64 name="der(weights.W3[161])" valueReference="1513" description="Time derivative of weights.W3[161]" causality="local" variability="continuous" initial="calculated" derivative="745"/>
    <Float64 name="der(weights.W3[162])" valueReference="1514" description="Time derivative of weights.W3[162]" causality="local" variability="continuous" initial="calculated" derivative="746"/>
    <Float64 name="der(weights.W3[163])" valueReference="1515" description="Time derivative of weights.W3[163]" causality="local" variability="continuous" initial="calculated" derivative="747"/>
    <Float64 name="der(weights.W3[164])" valueReference="1516" description="Time derivative of weights.W3[164]" causality="local" variability="continuous" initial="calculated" derivative="748"/>
    <Float64 name="der(weights.W3[165])" valueReference="1517" description="Time derivative of weights.W3[165]" causality="local" variability="continuous" initial="calculated" derivative="749"/>
    <Float64 name="der(weights.W3[166])" valueReference="1518" description="Time derivative of weights.W3[166]" causality="local" variability="continuous" initial="calculated" derivative="750"/>
    <Float64 name="der(weights.W3[167])" valueReference="1519" description="Time derivative of weights.W3[167]" causality="local" variability="continuous" initial="calculated" derivative="751"/>
    <Float64 name="der(weights.W3[168])" valueReference="1520" description="Time derivative of weights.W3[168]" causality="local" variability="continuous" initial="calculated" derivative="752"/>
    <Float64 name="der(weights.W3[169])" valueReference="1521" description="Time derivative of weights.W3[169]" causality="local" variability="continuous" initial="calculated" derivative="753"/>
    <Float64 name="der(weights.W3[170])" valueReference="1522" description="Time derivative of weights.W3[170]" causality="local" variability="continuous" initial="calculated" derivative="754"/>
    <Float64 name="der(weights.W3[171])" valueReference="1523" description="Time derivative of weights.W3[171]" causality="local" variability="continuous" initial="calculated" derivative="755"/>
    <Float64 name="der(weights.W3[172])" valueReference="1524" description="Time derivative of weights.W3[172]" causality="local" variability="continuous" initial="calculated" derivative="756"/>
    <Float64 name="der(weights.W3[173])" valueReference="1525" description="Time derivative of weights.W3[173]" causality="local" variability="continuous" initial="calculated" derivative="757"/>
    <Float64 name="der(weights.W3[174])" valueReference="1526" description="Time derivative of weights.W3[174]" causality="local" variability="continuous" initial="calculated" derivative="758"/>
    <Float64 name="der(weights.W3[175])" valueReference="1527" description="Time derivative of weights.W3[175]" causality="local" variability="continuous" initial="calculated" derivative="759"/>
    <Float64 name="der(weights.W3[176])" valueReference="1528" description="Time derivative of weights.W3[176]" causality="local" variability="continuous" initial="calculated" derivative="760"/>
    <Float64 name="der(weights.W3[177])" valueReference="1529" description="Time derivative of weights.W3[177]" causality="local" variability="continuous" initial="calculated" derivative="761"/>
    <Float64 name="der(weights.W3[178])" valueReference="1530" description="Time derivative of weights.W3[178]" causality="local" variability="continuous" initial="calculated" derivative="762"/>
    <Float64 name="der(weights.W3[179])" valueReference="1531" description="Time derivative of weights.W3[179]" causality="local" variability="continuous" initial="calculated" derivative="763"/>
    <Float64 name="der(weights.W3[180])" valueReference="1532" description="Time derivative of weights.W3[180]" causality="local" variability="continuous" initial="calculated" derivative="764"/>
    <Float64 name="der(weights.W3[181])" valueReference="1533" description="Time derivative of weights.W3[181]" causality="local" variability="continuous" initial="calculated" derivative="765"/>
    <Float64 name="der(weights.W3[182])" valueReference="1534" description="Time derivative of weights.W3[182]" causality="local" variability="continuous" initial="calculated" derivative="766"/>
    <Float64 name="der(weights.W3[183])" valueReference="1535" description="Time derivative of weights.W3[183]" causality="local" variability="continuous" initial="calculated" derivative="767"/>
    <Float64 name="der(weights.W3[184])" valueReference="1536" description="Time derivative of weights.W3[184]" causality="local" variability="continuous" initial="calculated" derivative="768"/>
    <Float64 name="der(weights.W3[185])" valueReference="1537" description="Time derivative of weights.W3[185]" causality="local" variability="continuous" initial="calculated" derivative="769"/>
    <Float64 name="der(weights.W3[186])" valueReference="1538" description="Time derivative of weights.W3[186]" causality="local" variability="continuous" initial="calculated" derivative="770"/>
    <Float64 name="der(weights.W3[187])" valueReference="1539" description="Time derivative of weights.W3[187]" causality="local" variability="continuous" initial="calculated" derivative="771"/>
    <Float64 name="der(weights.W3[188])" valueReference="1540" description="Time derivative of weights.W3[188]" causality="local" variability="continuous" initial="calculated" derivative="772"/>
    <Float64 name="der(weights.W3[189])" valueReference="1541" description="Time derivative of weights.W3[189]" causality="local" variability="continuous" initial="calculated" derivative="773"/>
    <Float64 name="der(weights.W3[190])" valueReference="1542" description="Time derivative of weights.W3[190]" causality="local" variability="continuous" initial="calculated" derivative="774"/>
    <Float64 name="der(weights.W3[191])" valueReference="1543" description="Time derivative of weights.W3[191]" causality="local" variability="continuous" initial="calculated" derivative="775"/>
    <Float64 name="der(weights.W3[192])" valueReference="1544" description="Time derivative of weights.W3[192]" causality="local" variability="continuous" initial="calculated" derivative="776"/>
    <Float64 name="der(weights.W3[193])" valueReference="1545" description="Time derivative of weights.W3[193]" causality="local" variability="continuous" initial="calculated" derivative="777"/>
    <Float64 name="der(weights.W3[194])" valueReference="1546" description="Time derivative of weights.W3[194]" causality="local" variability="continuous" initial="calculated" derivative="778"/>
    <Float64 name="der(weights.W3[195])" valueReference="1547" description="Time derivative of weights.W3[195]" causality="local" variability="continuous" initial="calculated" derivative="779"/>
    <Float64 name="der(weights.W3[196])" valueReference="1548" description="Time derivative of weights.W3[196]" causality="local" variability="continuous" initial="calculated" derivative="780"/>
    <Float64 name="der(weights.W3[197])" valueReference="1549" description="Time derivative of weights.W3[197]" causality="local" variability="continuous" initial="calculated" derivative="781"/>
    <Float64 name="der(weights.W3[198])" valueReference="1550" description="Time derivative of weights.W3[198]" causality="local" variability="continuous" initial="calculated" derivative="782"/>
    <Float64 name="der(weights.W3[199])" valueReference="1551" description="Time derivative of weights.W3[199]" causality="local" variability="continuous" initial="calculated" derivative="783"/>
    <Float64 name="der(weights.W3[200])" valueReference="1552" description="Time derivative of weights.W3[200]" causality="local" variability="continuous" initial="calculated" derivative="784"/>
    <Float64 name="der(weights.W3[201])" valueReference="1553" description="Time derivative of weights.W3[201]" causality="local" variability="continuous" initial="calculated" derivative="785"/>
    <Float64 name="der(weights.W3[202])" valueReference="1554" description="Time derivative of weights.W3[202]" causality="local" variability="continuous" initial="calculated" derivative="786"/>
    <Float64 name="der(weights.W3[203])" valueReference="1555" description="Time derivative of weights.W3[203]" causality="local" variability="continuous" initial="calculated" derivative="787"/>
    <Float64 name="der(weights.W3[204])" valueReference="1556" description="Time derivative of weights.W3[204]" causality="local" variability="continuous" initial="calculated" derivative="788"/>
    <Float64 name="der(weights.W3[205])" valueReference="1557" description="Time derivative of weights.W3[205]" causality="local" variability="continuous" initial="calculated" derivative="789"/>
    <Float64 name="der(weights.W3[206])" valueReference="1558" description="Time derivative of weights.W3[206]" causality="local" variability="continuous" initial="calculated" derivative="790"/>
    <Float64 name="der(weights.W3[207])" valueReference="1559" description="Time derivative of weights.W3[207]" causality="local" variability="continuous" initial="calculated" derivative="791"/>
    <Float64 name="der(weights.W3[208])" valueReference="1560" description="Time derivative of weights.W3[208]" causality="local" variability="continuous" initial="calculated" derivative="792"/>
    <Float64 name="der(weights.W3[209])" valueReference="1561" description="Time derivative of weights.W3[209]" causality="local" variability="continuous" initial="calculated" derivative="793"/>
    <Float64 name="der(weights.W3[210])" valueReference="1562" description="Time derivative of weights.W3[210]" causality="local" variability="continuous" initial="calculated" derivative="794"/>
    <Float64 name="der(weights.W3[211])" valueReference="1563" description="Time derivative of weights.W3[211]" causality="local" variability="continuous" initial="calculated" derivative="795"/>
    <Float64 name="der(weights.W3[212])" valueReference="1564" description="Time derivative of weights.W3[212]" causality="local" variability="continuous" initial="calculated" derivative="796"/>
    <Float64 name="der(weights.W3[213])" valueReference="1565" description="Time derivative of weights.W3[213]" causality="local" variability="continuous" initial="calculated" derivative="797"/>
    <Float64 name="der(weights.W3[214])" valueReference="1566" description="Time derivative of weights.W3[214]" causality="local" variability="continuous" initial="calculated" derivative="798"/>
    <Float64 name="der(weights.W3[215])" valueReference="1567" description="Time derivative of weights.W3[215]" causality="local" variability="continuous" initial="calculated" derivative="799"/>
    <Float64 name="der(weights.W3[216])" valueReference="1568" description="Time derivative of weights.W3[216]" causality="local" variability="continuous" initial="calculated" derivative="800"/>
    <Float64 name="der(weights.W3[217])" valueReference="1569" description="Time derivative of weights.W3[217]" causality="local" variability="continuous" initial="calculated" derivative="801"/>
    <Float64 name="der(weights.W3[218])" valueReference="1570" description="Time derivative of weights.W3[218]" causality="local" variability="continuous" initial="calculated" derivative="802"/>
    <Float64 name="der(weights.W3[219])" valueReference="1571" description="Time derivative of weights.W3[219]" causality="local" variability="continuous" initial="calculated" derivative="803"/>
    <Float64 name="der(weights.W3[220])" valueReference="1572" description="Time derivative of weights.W3[220]" causality="local" variability="continuous" initial="calculated" derivative="804"/>
    <Float64 name="der(weights.W3[221])" valueReference="1573" description="Time derivative of weights.W3[221]" causality="local" variability="continuous" initial="calculated" derivative="805"/>
    <Float64 name="der(weights.W3[222])" valueReference="1574" description="Time derivative of weights.W3[222]" causality="local" variability="continuous" initial="calculated" derivative="806"/>
    <Float64 name="der(weights.W3[223])" valueReference="1575" description="Time derivative of weights.W3[223]" causality="local" variability="continuous" initial="calculated" derivative="807"/>
    <Float64 name="der(weights.W3[224])" valueReference="1576" description="Time derivative of weights.W3[224]" causality="local" variability="continuous" initial="calculated" derivative="808"/>
    <Float64 name="der(weights.W3[225])" valueReference="1577" description="Time derivative of weights.W3[225]" causality="local" variability="continuous" initial="calculated" derivative="809"/>
    <Float64 name="der(weights.W3[226])" valueReference="1578" description="Time derivative of weights.W3[226]" causality="local" variability="continuous" initial="calculated" derivative="810"/>
    <Float64 name="der(weights.W3[227])" valueReference="1579" description="Time derivative of weights.W3[227]" causality="local" variability="continuous" initial="calculated" derivative="811"/>
    <Float64 name="der(weights.W3[228])" valueReference="1580" description="Time derivative of weights.W3[228]" causality="local" variability="continuous" initial="calculated" derivative="812"/>
    <Float64 name="der(weights.W3[229])" valueReference="1581" description="Time derivative of weights.W3[229]" causality="local" variability="continuous" initial="calculated" derivative="813"/>
    <Float64 name="der(weights.W3[230])" valueReference="1582" description="Time derivative of weights.W3[230]" causality="local" variability="continuous" initial="calculated" derivative="814"/>
    <Float64 name="der(weights.W3[231])" valueReference="1583" description="Time derivative of weights.W3[231]" causality="local" variability="continuous" initial="calculated" derivative="815"/>
    <Float64 name="der(weights.W3[232])" valueReference="1584" description="Time derivative of weights.W3[232]" causality="local" variability="continuous" initial="calculated" derivative="816"/>
    <Float64 name="der(weights.W3[233])" valueReference="1585" description="Time derivative of weights.W3[233]" causality="local" variability="continuous" initial="calculated" derivative="817"/>
    <Float64 name="der(weights.W3[234])" valueReference="1586" description="Time derivative of weights.W3[234]" causality="local" variability="continuous" initial="calculated" derivative="818"/>
    <Float64 name="der(weights.W3[235])" valueReference="1587" description="Time derivative of weights.W3[235]" causality="local" variability="continuous" initial="calculated" derivative="819"/>
    <Float64 name="der(weights.W3[236])" valueReference="1588" description="Time derivative of weights.W3[236]" causality="local" variability="continuous" initial="calculated" derivative="820"/>
    <Float64 name="der(weights.W3[237])" valueReference="1589" description="Time derivative of weights.W3[237]" causality="local" variability="continuous" initial="calculated" derivative="821"/>
    <Float64 name="der(weights.W3[238])" valueReference="1590" description="Time derivative of weights.W3[238]" causality="local" variability="continuous" initial="calculated" derivative="822"/>
    <Float64 name="der(weights.W3[239])" valueReference="1591" description="Time derivative of weights.W3[239]" causality="local" variability="continuous" initial="calculated" derivative="823"/>
    <Float64 name="der(weights.W3[240])" valueReference="1592" description="Time derivative of weights.W3[240]" causality="local" variability="continuous" initial="calculated" derivative="824"/>
    <Float64 name="der(weights.W3[241])" valueReference="1593" description="Time derivative of weights.W3[241]" causality="local" variability="continuous" initial="calculated" derivative="825"/>
    <Float64 name="der(weights.W3[242])" valueReference="1594" description="Time derivative of weights.W3[242]" causality="local" variability="continuous" initial="calculated" derivative="826"/>
    <Float64 name="der(weights.W3[243])" valueReference="1595" description="Time derivative of weights.W3[243]" causality="local" variability="continuous" initial="calculated" derivative="827"/>
    <Float64 name="der(weights.W3[244])" valueReference="1596" description="Time derivative of weights.W3[244]" causality="local" variability="continuous" initial="calculated" derivative="828"/>
    <Float64 name="der(weights.W3[245])" valueReference="1597" description="Time derivative of weights.W3[245]" causality="local" variability="continuous" initial="calculated" derivative="829"/>
    <Float64 name="der(weights.W3[246])" valueReference="1598" description="Time derivative of weights.W3[246]" causality="local" variability="continuous" initial="calculated" derivative="830"/>
    <Float64 name="der(weights.W3[247])" valueReference="1599" description="Time derivative of weights.W3[247]" causality="local" variability="continuous" initial="calculated" derivative="831"/>
    <Float64 name="der(weights.W3[248])" valueReference="1600" description="Time derivative of weights.W3[248]" causality="local" variability="continuous" initial="calculated" derivative="832"/>
    <Float64 name="der(weights.W3[249])" valueReference="1601" description="Time derivative of weights.W3[249]" causality="local" variability="continuous" initial="calculated" derivative="833"/>
    <Float64 name="der(weights.W3[250])" valueReference="1602" description="Time derivative of weights.W3[250]" causality="local" variability="continuous" initial="calculated" derivative="834"/>
    <Float64 name="der(weights.W3[251])" valueReference="1603" description="Time derivative of weights.W3[251]" causality="local" variability="continuous" initial="calculated" derivative="835"/>
    <Float64 name="der(weights.W3[252])" valueReference="1604" description="Time derivative of weights.W3[252]" causality="local" variability="continuous" initial="calculated" derivative="836"/>
    <Float64 name="der(weights.W3[253])" valueReference="1605" description="Time derivative of weights.W3[253]" causality="local" variability="continuous" initial="calculated" derivative="837"/>
    <Float64 name="der(weights.W3[254])" valueReference="1606" description="Time derivative of weights.W3[254]" causality="local" variability="continuous" initial="calculated" derivative="838"/>
    <Float64 name="der(weights.W3[255])" valueReference="1607" description="Time derivative of weights.W3[255]" causality="local" variability="continuous" initial="calculated" derivative="839"/>
    <Float64 name="der(weights.W3[256])" valueReference="1608" description="Time derivative of weights.W3[256]" causality="local" variability="continuous" initial="calculated" derivative="840"/>
    <Float64 name="time" valueReference="1609" description="Simulation time, the independent variable" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="eventIndicator[1]" valueReference="1610" description="min_j (W3j - m_f3)/m_f3: the W3 floor of the adaptive law (3.3)" causality="local" variability="continuous" initial="calculated"/>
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
    <Float64 name="eventIndicator[12]" valueReference="1621" description="(M1 - ||W1||)/M1: norm projection of W1 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator[13]" valueReference="1622" description="(M2 - ||W2||)/M2: norm projection of W2 (3.3; 1 without projection)" causality="local" variability="continuous" initial="calculated"/>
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
    <ContinuousStateDerivative valueReference="842"/>
    <ContinuousStateDerivative valueReference="843"/>
    <ContinuousStateDerivative valueReference="844"/>
    <ContinuousStateDerivative valueReference="845"/>
    <ContinuousStateDerivative valueReference="846"/>
    <ContinuousStateDerivative valueReference="847"/>
    <ContinuousStateDerivative valueReference="848"/>
    <ContinuousStateDerivative valueReference="849"/>
    <ContinuousStateDerivative valueReference="850"/>
    <ContinuousStateDerivative valueReference="851"/>
    <ContinuousStateDerivative valueReference="852"/>
    <ContinuousStateDerivative valueReference="853"/>
    <ContinuousStateDerivative valueReference="854"/>
    <ContinuousStateDerivative valueReference="855"/>
    <ContinuousStateDerivative valueReference="856"/>
    <ContinuousStateDerivative valueReference="857"/>
    <ContinuousStateDerivative valueReference="858"/>
    <ContinuousStateDerivative valueReference="859"/>
    <ContinuousStateDerivative valueReference="860"/>
    <ContinuousStateDerivative valueReference="861"/>
    <ContinuousStateDerivative valueReference="862"/>
    <ContinuousStateDerivative valueReference="863"/>
    <ContinuousStateDerivative valueReference="864"/>
    <ContinuousStateDerivative valueReference="865"/>
    <ContinuousStateDerivative valueReference="866"/>
    <ContinuousStateDerivative valueReference="867"/>
    <ContinuousStateDerivative valueReference="868"/>
    <ContinuousStateDerivative valueReference="869"/>
    <ContinuousStateDerivative valueReference="870"/>
    <ContinuousStateDerivative valueReference="871"/>
    <ContinuousStateDerivative valueReference="872"/>
    <ContinuousStateDerivative valueReference="873"/>
    <ContinuousStateDerivative valueReference="874"/>
    <ContinuousStateDerivative valueReference="875"/>
    <ContinuousStateDerivative valueReference="876"/>
    <ContinuousStateDerivative valueReference="877"/>
    <ContinuousStateDerivative valueReference="878"/>
    <ContinuousStateDerivative valueReference="879"/>
    <ContinuousStateDerivative valueReference="880"/>
    <ContinuousStateDerivative valueReference="881"/>
    <ContinuousStateDerivative valueReference="882"/>
    <ContinuousStateDerivative valueReference="883"/>
    <ContinuousStateDerivative valueReference="884"/>
    <ContinuousStateDerivative valueReference="885"/>
    <ContinuousStateDerivative valueReference="886"/>
    <ContinuousStateDerivative valueReference="887"/>
    <ContinuousStateDerivative valueReference="888"/>
    <ContinuousStateDerivative valueReference="889"/>
    <ContinuousStateDerivative valueReference="890"/>
    <ContinuousStateDerivative valueReference="891"/>
    <ContinuousStateDerivative valueReference="892"/>
    <ContinuousStateDerivative valueReference="893"/>
    <ContinuousStateDerivative valueReference="894"/>
    <ContinuousStateDerivative valueReference="895"/>
    <ContinuousStateDerivative valueReference="896"/>
    <ContinuousStateDerivative valueReference="897"/>
    <ContinuousStateDerivative valueReference="898"/>
    <ContinuousStateDerivative valueReference="899"/>
    <ContinuousStateDerivative valueReference="900"/>
    <ContinuousStateDerivative valueReference="901"/>
    <ContinuousStateDerivative valueReference="902"/>
    <ContinuousStateDerivative valueReference="903"/>
    <ContinuousStateDerivative valueReference="904"/>
    <ContinuousStateDerivative valueReference="905"/>
    <ContinuousStateDerivative valueReference="906"/>
    <ContinuousStateDerivative valueReference="907"/>
    <ContinuousStateDerivative valueReference="908"/>
    <ContinuousStateDerivative valueReference="909"/>
    <ContinuousStateDerivative valueReference="910"/>
    <ContinuousStateDerivative valueReference="911"/>
    <ContinuousStateDerivative valueReference="912"/>
    <ContinuousStateDerivative valueReference="913"/>
    <ContinuousStateDerivative valueReference="914"/>
    <ContinuousStateDerivative valueReference="915"/>
    <ContinuousStateDerivative valueReference="916"/>
    <ContinuousStateDerivative valueReference="917"/>
    <ContinuousStateDerivative valueReference="918"/>
    <ContinuousStateDerivative valueReference="919"/>
    <ContinuousStateDerivative valueReference="920"/>
    <ContinuousStateDerivative valueReference="921"/>
    <ContinuousStateDerivative valueReference="922"/>
    <ContinuousStateDerivative valueReference="923"/>
    <ContinuousStateDerivative valueReference="924"/>
    <ContinuousStateDerivative valueReference="925"/>
    <ContinuousStateDerivative valueReference="926"/>
    <ContinuousStateDerivative valueReference="927"/>
    <ContinuousStateDerivative valueReference="928"/>
    <ContinuousStateDerivative valueReference="929"/>
    <ContinuousStateDerivative valueReference="930"/>
    <ContinuousStateDerivative valueReference="931"/>
    <ContinuousStateDerivative valueReference="932"/>
    <ContinuousStateDerivative valueReference="933"/>
    <ContinuousStateDerivative valueReference="934"/>
    <ContinuousStateDerivative valueReference="935"/>
    <ContinuousStateDerivative valueReference="936"/>
    <ContinuousStateDerivative valueReference="937"/>
    <ContinuousStateDerivative valueReference="938"/>
    <ContinuousStateDerivative valueReference="939"/>
    <ContinuousStateDerivative valueReference="940"/>
    <ContinuousStateDerivative valueReference="941"/>
    <ContinuousStateDerivative valueReference="942"/>
    <ContinuousStateDerivative valueReference="943"/>
    <ContinuousStateDerivative valueReference="944"/>
    <ContinuousStateDerivative valueReference="945"/>
    <ContinuousStateDerivative valueReference="946"/>
    <ContinuousStateDerivative valueReference="947"/>
    <ContinuousStateDerivative valueReference="948"/>
    <ContinuousStateDerivative valueReference="949"/>
    <ContinuousStateDerivative valueReference="950"/>
    <ContinuousStateDerivative valueReference="951"/>
    <ContinuousStateDerivative valueReference="952"/>
    <ContinuousStateDerivative valueReference="953"/>
    <ContinuousStateDerivative valueReference="954"/>
    <ContinuousStateDerivative valueReference="955"/>
    <ContinuousStateDerivative valueReference="956"/>
    <ContinuousStateDerivative valueReference="957"/>
    <ContinuousStateDerivative valueReference="958"/>
    <ContinuousStateDerivative valueReference="959"/>
    <ContinuousStateDerivative valueReference="960"/>
    <ContinuousStateDerivative valueReference="961"/>
    <ContinuousStateDerivative valueReference="962"/>
    <ContinuousStateDerivative valueReference="963"/>
    <ContinuousStateDerivative valueReference="964"/>
    <ContinuousStateDerivative valueReference="965"/>
    <ContinuousStateDerivative valueReference="966"/>
    <ContinuousStateDerivative valueReference="967"/>
    <ContinuousStateDerivative valueReference="968"/>
    <ContinuousStateDerivative valueReference="969"/>
    <ContinuousStateDerivative valueReference="970"/>
    <ContinuousStateDerivative valueReference="971"/>
    <ContinuousStateDerivative valueReference="972"/>
    <ContinuousStateDerivative valueReference="973"/>
    <ContinuousStateDerivative valueReference="974"/>
    <ContinuousStateDerivative valueReference="975"/>
    <ContinuousStateDerivative valueReference="976"/>
    <ContinuousStateDerivative valueReference="977"/>
    <ContinuousStateDerivative valueReference="978"/>
    <ContinuousStateDerivative valueReference="979"/>
    <ContinuousStateDerivative valueReference="980"/>
    <ContinuousStateDerivative valueReference="981"/>
    <ContinuousStateDerivative valueReference="982"/>
    <ContinuousStateDerivative valueReference="983"/>
    <ContinuousStateDerivative valueReference="984"/>
    <ContinuousStateDerivative valueReference="985"/>
    <ContinuousStateDerivative valueReference="986"/>
    <ContinuousStateDerivative valueReference="987"/>
    <ContinuousStateDerivative valueReference="988"/>
    <ContinuousStateDerivative valueReference="989"/>
    <ContinuousStateDerivative valueReference="990"/>
    <ContinuousStateDerivative valueReference="991"/>
    <ContinuousStateDerivative valueReference="992"/>
    <ContinuousStateDerivative valueReference="993"/>
    <ContinuousStateDerivative valueReference="994"/>
    <ContinuousStateDerivative valueReference="995"/>
    <ContinuousStateDerivative valueReference="996"/>
    <ContinuousStateDerivative valueReference="997"/>
    <ContinuousStateDerivative valueReference="998"/>
    <ContinuousStateDerivative valueReference="999"/>
    <ContinuousStateDerivative valueReference="1000"/>
    <ContinuousStateDerivative valueReference="1001"/>
    <ContinuousStateDerivative valueReference="1002"/>
    <ContinuousStateDerivative valueReference="1003"/>
    <ContinuousStateDerivative valueReference="1004"/>
    <ContinuousStateDerivative valueReference="1005"/>
    <ContinuousStateDerivative valueReference="1006"/>
    <ContinuousStateDerivative valueReference="1007"/>
    <ContinuousStateDerivative valueReference="1008"/>
    <ContinuousStateDerivative valueReference="1009"/>
    <ContinuousStateDerivative valueReference="1010"/>
    <ContinuousStateDerivative valueReference="1011"/>
    <ContinuousStateDerivative valueReference="1012"/>
    <ContinuousStateDerivative valueReference="1013"/>
    <ContinuousStateDerivative valueReference="1014"/>
    <ContinuousStateDerivative valueReference="1015"/>
    <ContinuousStateDerivative valueReference="1016"/>
    <ContinuousStateDerivative valueReference="1017"/>
    <ContinuousStateDerivative valueReference="1018"/>
    <ContinuousStateDerivative valueReference="1019"/>
    <ContinuousStateDerivative valueReference="1020"/>
    <ContinuousStateDerivative valueReference="1021"/>
    <ContinuousStateDerivative valueReference="1022"/>
    <ContinuousStateDerivative valueReference="1023"/>
    <ContinuousStateDerivative valueReference="1024"/>
    <ContinuousStateDerivative valueReference="1025"/>
    <ContinuousStateDerivative valueReference="1026"/>
    <ContinuousStateDerivative valueReference="1027"/>
    <ContinuousStateDerivative valueReference="1028"/>
    <ContinuousStateDerivative valueReference="1029"/>
    <ContinuousStateDerivative valueReference="1030"/>
    <ContinuousStateDerivative valueReference="1031"/>
    <ContinuousStateDerivative valueReference="1032"/>
    <ContinuousStateDerivative valueReference="1033"/>
    <ContinuousStateDerivative valueReference="1034"/>
    <ContinuousStateDerivative valueReference="1035"/>
    <ContinuousStateDerivative valueReference="1036"/>
    <ContinuousStateDerivative valueReference="1037"/>
    <ContinuousStateDerivative valueReference="1038"/>
    <ContinuousStateDerivative valueReference="1039"/>
    <ContinuousStateDerivative valueReference="1040"/>
    <ContinuousStateDerivative valueReference="1041"/>
    <ContinuousStateDerivative valueReference="1042"/>
    <ContinuousStateDerivative valueReference="1043"/>
    <ContinuousStateDerivative valueReference="1044"/>
    <ContinuousStateDerivative valueReference="1045"/>
    <ContinuousStateDerivative valueReference="1046"/>
    <ContinuousStateDerivative valueReference="1047"/>
    <ContinuousStateDerivative valueReference="1048"/>
    <ContinuousStateDerivative valueReference="1049"/>
    <ContinuousStateDerivative valueReference="1050"/>
    <ContinuousStateDerivative valueReference="1051"/>
    <ContinuousStateDerivative valueReference="1052"/>
    <ContinuousStateDerivative valueReference="1053"/>
    <ContinuousStateDerivative valueReference="1054"/>
    <ContinuousStateDerivative valueReference="1055"/>
    <ContinuousStateDerivative valueReference="1056"/>
    <ContinuousStateDerivative valueReference="1057"/>
    <ContinuousStateDerivative valueReference="1058"/>
    <ContinuousStateDerivative valueReference="1059"/>
    <ContinuousStateDerivative valueReference="1060"/>
    <ContinuousStateDerivative valueReference="1061"/>
    <ContinuousStateDerivative valueReference="1062"/>
    <ContinuousStateDerivative valueReference="1063"/>
    <ContinuousStateDerivative valueReference="1064"/>
    <ContinuousStateDerivative valueReference="1065"/>
    <ContinuousStateDerivative valueReference="1066"/>
    <ContinuousStateDerivative valueReference="1067"/>
    <ContinuousStateDerivative valueReference="1068"/>
    <ContinuousStateDerivative valueReference="1069"/>
    <ContinuousStateDerivative valueReference="1070"/>
    <ContinuousStateDerivative valueReference="1071"/>
    <ContinuousStateDerivative valueReference="1072"/>
    <ContinuousStateDerivative valueReference="1073"/>
    <ContinuousStateDerivative valueReference="1074"/>
    <ContinuousStateDerivative valueReference="1075"/>
    <ContinuousStateDerivative valueReference="1076"/>
    <ContinuousStateDerivative valueReference="1077"/>
    <ContinuousStateDerivative valueReference="1078"/>
    <ContinuousStateDerivative valueReference="1079"/>
    <ContinuousStateDerivative valueReference="1080"/>
    <ContinuousStateDerivative valueReference="1081"/>
    <ContinuousStateDerivative valueReference="1082"/>
    <ContinuousStateDerivative valueReference="1083"/>
    <ContinuousStateDerivative valueReference="1084"/>
    <ContinuousStateDerivative valueReference="1085"/>
    <ContinuousStateDerivative valueReference="1086"/>
    <ContinuousStateDerivative valueReference="1087"/>
    <ContinuousStateDerivative valueReference="1088"/>
    <ContinuousStateDerivative valueReference="1089"/>
    <ContinuousStateDerivative valueReference="1090"/>
    <ContinuousStateDerivative valueReference="1091"/>
    <ContinuousStateDerivative valueReference="1092"/>
    <ContinuousStateDerivative valueReference="1093"/>
    <ContinuousStateDerivative valueReference="1094"/>
    <ContinuousStateDerivative valueReference="1095"/>
    <ContinuousStateDerivative valueReference="1096"/>
    <ContinuousStateDerivative valueReference="1097"/>
    <ContinuousStateDerivative valueReference="1098"/>
    <ContinuousStateDerivative valueReference="1099"/>
    <ContinuousStateDerivative valueReference="1100"/>
    <ContinuousStateDerivative valueReference="1101"/>
    <ContinuousStateDerivative valueReference="1102"/>
    <ContinuousStateDerivative valueReference="1103"/>
    <ContinuousStateDerivative valueReference="1104"/>
    <ContinuousStateDerivative valueReference="1105"/>
    <ContinuousStateDerivative valueReference="1106"/>
    <ContinuousStateDerivative valueReference="1107"/>
    <ContinuousStateDerivative valueReference="1108"/>
    <ContinuousStateDerivative valueReference="1109"/>
    <ContinuousStateDerivative valueReference="1110"/>
    <ContinuousStateDerivative valueReference="1111"/>
    <ContinuousStateDerivative valueReference="1112"/>
    <ContinuousStateDerivative valueReference="1113"/>
    <ContinuousStateDerivative valueReference="1114"/>
    <ContinuousStateDerivative valueReference="1115"/>
    <ContinuousStateDerivative valueReference="1116"/>
    <ContinuousStateDerivative valueReference="1117"/>
    <ContinuousStateDerivative valueReference="1118"/>
    <ContinuousStateDerivative valueReference="1119"/>
    <ContinuousStateDerivative valueReference="1120"/>
    <ContinuousStateDerivative valueReference="1121"/>
    <ContinuousStateDerivative valueReference="1122"/>
    <ContinuousStateDerivative valueReference="1123"/>
    <ContinuousStateDerivative valueReference="1124"/>
    <ContinuousStateDerivative valueReference="1125"/>
    <ContinuousStateDerivative valueReference="1126"/>
    <ContinuousStateDerivative valueReference="1127"/>
    <ContinuousStateDerivative valueReference="1128"/>
    <ContinuousStateDerivative valueReference="1129"/>
    <ContinuousStateDerivative valueReference="1130"/>
    <ContinuousStateDerivative valueReference="1131"/>
    <ContinuousStateDerivative valueReference="1132"/>
    <ContinuousStateDerivative valueReference="1133"/>
    <ContinuousStateDerivative valueReference="1134"/>
    <ContinuousStateDerivative valueReference="1135"/>
    <ContinuousStateDerivative valueReference="1136"/>
    <ContinuousStateDerivative valueReference="1137"/>
    <ContinuousStateDerivative valueReference="1138"/>
    <ContinuousStateDerivative valueReference="1139"/>
    <ContinuousStateDerivative valueReference="1140"/>
    <ContinuousStateDerivative valueReference="1141"/>
    <ContinuousStateDerivative valueReference="1142"/>
    <ContinuousStateDerivative valueReference="1143"/>
    <ContinuousStateDerivative valueReference="1144"/>
    <ContinuousStateDerivative valueReference="1145"/>
    <ContinuousStateDerivative valueReference="1146"/>
    <ContinuousStateDerivative valueReference="1147"/>
    <ContinuousStateDerivative valueReference="1148"/>
    <ContinuousStateDerivative valueReference="1149"/>
    <ContinuousStateDerivative valueReference="1150"/>
    <ContinuousStateDerivative valueReference="1151"/>
    <ContinuousStateDerivative valueReference="1152"/>
    <ContinuousStateDerivative valueReference="1153"/>
    <ContinuousStateDerivative valueReference="1154"/>
    <ContinuousStateDerivative valueReference="1155"/>
    <ContinuousStateDerivative valueReference="1156"/>
    <ContinuousStateDerivative valueReference="1157"/>
    <ContinuousStateDerivative valueReference="1158"/>
    <ContinuousStateDerivative valueReference="1159"/>
    <ContinuousStateDerivative valueReference="1160"/>
    <ContinuousStateDerivative valueReference="1161"/>
    <ContinuousStateDerivative valueReference="1162"/>
    <ContinuousStateDerivative valueReference="1163"/>
    <ContinuousStateDerivative valueReference="1164"/>
    <ContinuousStateDerivative valueReference="1165"/>
    <ContinuousStateDerivative valueReference="1166"/>
    <ContinuousStateDerivative valueReference="1167"/>
    <ContinuousStateDerivative valueReference="1168"/>
    <ContinuousStateDerivative valueReference="1169"/>
    <ContinuousStateDerivative valueReference="1170"/>
    <ContinuousStateDerivative valueReference="1171"/>
    <ContinuousStateDerivative valueReference="1172"/>
    <ContinuousStateDerivative valueReference="1173"/>
    <ContinuousStateDerivative valueReference="1174"/>
    <ContinuousStateDerivative valueReference="1175"/>
    <ContinuousStateDerivative valueReference="1176"/>
    <ContinuousStateDerivative valueReference="1177"/>
    <ContinuousStateDerivative valueReference="1178"/>
    <ContinuousStateDerivative valueReference="1179"/>
    <ContinuousStateDerivative valueReference="1180"/>
    <ContinuousStateDerivative valueReference="1181"/>
    <ContinuousStateDerivative valueReference="1182"/>
    <ContinuousStateDerivative valueReference="1183"/>
    <ContinuousStateDerivative valueReference="1184"/>
    <ContinuousStateDerivative valueReference="1185"/>
    <ContinuousStateDerivative valueReference="1186"/>
    <ContinuousStateDerivative valueReference="1187"/>
    <ContinuousStateDerivative valueReference="1188"/>
    <ContinuousStateDerivative valueReference="1189"/>
    <ContinuousStateDerivative valueReference="1190"/>
    <ContinuousStateDerivative valueReference="1191"/>
    <ContinuousStateDerivative valueReference="1192"/>
    <ContinuousStateDerivative valueReference="1193"/>
    <ContinuousStateDerivative valueReference="1194"/>
    <ContinuousStateDerivative valueReference="1195"/>
    <ContinuousStateDerivative valueReference="1196"/>
    <ContinuousStateDerivative valueReference="1197"/>
    <ContinuousStateDerivative valueReference="1198"/>
    <ContinuousStateDerivative valueReference="1199"/>
    <ContinuousStateDerivative valueReference="1200"/>
    <ContinuousStateDerivative valueReference="1201"/>
    <ContinuousStateDerivative valueReference="1202"/>
    <ContinuousStateDerivative valueReference="1203"/>
    <ContinuousStateDerivative valueReference="1204"/>
    <ContinuousStateDerivative valueReference="1205"/>
    <ContinuousStateDerivative valueReference="1206"/>
    <ContinuousStateDerivative valueReference="1207"/>
    <ContinuousStateDerivative valueReference="1208"/>
    <ContinuousStateDerivative valueReference="1209"/>
    <ContinuousStateDerivative valueReference="1210"/>
    <ContinuousStateDerivative valueReference="1211"/>
    <ContinuousStateDerivative valueReference="1212"/>
    <ContinuousStateDerivative valueReference="1213"/>
    <ContinuousStateDerivative valueReference="1214"/>
    <ContinuousStateDerivative valueReference="1215"/>
    <ContinuousStateDerivative valueReference="1216"/>
    <ContinuousStateDerivative valueReference="1217"/>
    <ContinuousStateDerivative valueReference="1218"/>
    <ContinuousStateDerivative valueReference="1219"/>
    <ContinuousStateDerivative valueReference="1220"/>
    <ContinuousStateDerivative valueReference="1221"/>
    <ContinuousStateDerivative valueReference="1222"/>
    <ContinuousStateDerivative valueReference="1223"/>
    <ContinuousStateDerivative valueReference="1224"/>
    <ContinuousStateDerivative valueReference="1225"/>
    <ContinuousStateDerivative valueReference="1226"/>
    <ContinuousStateDerivative valueReference="1227"/>
    <ContinuousStateDerivative valueReference="1228"/>
    <ContinuousStateDerivative valueReference="1229"/>
    <ContinuousStateDerivative valueReference="1230"/>
    <ContinuousStateDerivative valueReference="1231"/>
    <ContinuousStateDerivative valueReference="1232"/>
    <ContinuousStateDerivative valueReference="1233"/>
    <ContinuousStateDerivative valueReference="1234"/>
    <ContinuousStateDerivative valueReference="1235"/>
    <ContinuousStateDerivative valueReference="1236"/>
    <ContinuousStateDerivative valueReference="1237"/>
    <ContinuousStateDerivative valueReference="1238"/>
    <ContinuousStateDerivative valueReference="1239"/>
    <ContinuousStateDerivative valueReference="1240"/>
    <ContinuousStateDerivative valueReference="1241"/>
    <ContinuousStateDerivative valueReference="1242"/>
    <ContinuousStateDerivative valueReference="1243"/>
    <ContinuousStateDerivative valueReference="1244"/>
    <ContinuousStateDerivative valueReference="1245"/>
    <ContinuousStateDerivative valueReference="1246"/>
    <ContinuousStateDerivative valueReference="1247"/>
    <ContinuousStateDerivative valueReference="1248"/>
    <ContinuousStateDerivative valueReference="1249"/>
    <ContinuousStateDerivative valueReference="1250"/>
    <ContinuousStateDerivative valueReference="1251"/>
    <ContinuousStateDerivative valueReference="1252"/>
    <ContinuousStateDerivative valueReference="1253"/>
    <ContinuousStateDerivative valueReference="1254"/>
    <ContinuousStateDerivative valueReference="1255"/>
    <ContinuousStateDerivative valueReference="1256"/>
    <ContinuousStateDerivative valueReference="1257"/>
    <ContinuousStateDerivative valueReference="1258"/>
    <ContinuousStateDerivative valueReference="1259"/>
    <ContinuousStateDerivative valueReference="1260"/>
    <ContinuousStateDerivative valueReference="1261"/>
    <ContinuousStateDerivative valueReference="1262"/>
    <ContinuousStateDerivative valueReference="1263"/>
    <ContinuousStateDerivative valueReference="1264"/>
    <ContinuousStateDerivative valueReference="1265"/>
    <ContinuousStateDerivative valueReference="1266"/>
    <ContinuousStateDerivative valueReference="1267"/>
    <ContinuousStateDerivative valueReference="1268"/>
    <ContinuousStateDerivative valueReference="1269"/>
    <ContinuousStateDerivative valueReference="1270"/>
    <ContinuousStateDerivative valueReference="1271"/>
    <ContinuousStateDerivative valueReference="1272"/>
    <ContinuousStateDerivative valueReference="1273"/>
    <ContinuousStateDerivative valueReference="1274"/>
    <ContinuousStateDerivative valueReference="1275"/>
    <ContinuousStateDerivative valueReference="1276"/>
    <ContinuousStateDerivative valueReference="1277"/>
    <ContinuousStateDerivative valueReference="1278"/>
    <ContinuousStateDerivative valueReference="1279"/>
    <ContinuousStateDerivative valueReference="1280"/>
    <ContinuousStateDerivative valueReference="1281"/>
    <ContinuousStateDerivative valueReference="1282"/>
    <ContinuousStateDerivative valueReference="1283"/>
    <ContinuousStateDerivative valueReference="1284"/>
    <ContinuousStateDerivative valueReference="1285"/>
    <ContinuousStateDerivative valueReference="1286"/>
    <ContinuousStateDerivative valueReference="1287"/>
    <ContinuousStateDerivative valueReference="1288"/>
    <ContinuousStateDerivative valueReference="1289"/>
    <ContinuousStateDerivative valueReference="1290"/>
    <ContinuousStateDerivative valueReference="1291"/>
    <ContinuousStateDerivative valueReference="1292"/>
    <ContinuousStateDerivative valueReference="1293"/>
    <ContinuousStateDerivative valueReference="1294"/>
    <ContinuousStateDerivative valueReference="1295"/>
    <ContinuousStateDerivative valueReference="1296"/>
    <ContinuousStateDerivative valueReference="1297"/>
    <ContinuousStateDerivative valueReference="1298"/>
    <ContinuousStateDerivative valueReference="1299"/>
    <ContinuousStateDerivative valueReference="1300"/>
    <ContinuousStateDerivative valueReference="1301"/>
    <ContinuousStateDerivative valueReference="1302"/>
    <ContinuousStateDerivative valueReference="1303"/>
    <ContinuousStateDerivative valueReference="1304"/>
    <ContinuousStateDerivative valueReference="1305"/>
    <ContinuousStateDerivative valueReference="1306"/>
    <ContinuousStateDerivative valueReference="1307"/>
    <ContinuousStateDerivative valueReference="1308"/>
    <ContinuousStateDerivative valueReference="1309"/>
    <ContinuousStateDerivative valueReference="1310"/>
    <ContinuousStateDerivative valueReference="1311"/>
    <ContinuousStateDerivative valueReference="1312"/>
    <ContinuousStateDerivative valueReference="1313"/>
    <ContinuousStateDerivative valueReference="1314"/>
    <ContinuousStateDerivative valueReference="1315"/>
    <ContinuousStateDerivative valueReference="1316"/>
    <ContinuousStateDerivative valueReference="1317"/>
    <ContinuousStateDerivative valueReference="1318"/>
    <ContinuousStateDerivative valueReference="1319"/>
    <ContinuousStateDerivative valueReference="1320"/>
    <ContinuousStateDerivative valueReference="1321"/>
    <ContinuousStateDerivative valueReference="1322"/>
    <ContinuousStateDerivative valueReference="1323"/>
    <ContinuousStateDerivative valueReference="1324"/>
    <ContinuousStateDerivative valueReference="1325"/>
    <ContinuousStateDerivative valueReference="1326"/>
    <ContinuousStateDerivative valueReference="1327"/>
    <ContinuousStateDerivative valueReference="1328"/>
    <ContinuousStateDerivative valueReference="1329"/>
    <ContinuousStateDerivative valueReference="1330"/>
    <ContinuousStateDerivative valueReference="1331"/>
    <ContinuousStateDerivative valueReference="1332"/>
    <ContinuousStateDerivative valueReference="1333"/>
    <ContinuousStateDerivative valueReference="1334"/>
    <ContinuousStateDerivative valueReference="1335"/>
    <ContinuousStateDerivative valueReference="1336"/>
    <ContinuousStateDerivative valueReference="1337"/>
    <ContinuousStateDerivative valueReference="1338"/>
    <ContinuousStateDerivative valueReference="1339"/>
    <ContinuousStateDerivative valueReference="1340"/>
    <ContinuousStateDerivative valueReference="1341"/>
    <ContinuousStateDerivative valueReference="1342"/>
    <ContinuousStateDerivative valueReference="1343"/>
    <ContinuousStateDerivative valueReference="1344"/>
    <ContinuousStateDerivative valueReference="1345"/>
    <ContinuousStateDerivative valueReference="1346"/>
    <ContinuousStateDerivative valueReference="1347"/>
    <ContinuousStateDerivative valueReference="1348"/>
    <ContinuousStateDerivative valueReference="1349"/>
    <ContinuousStateDerivative valueReference="1350"/>
    <ContinuousStateDerivative valueReference="1351"/>
    <ContinuousStateDerivative valueReference="1352"/>
    <ContinuousStateDerivative valueReference="1353"/>
    <ContinuousStateDerivative valueReference="1354"/>
    <ContinuousStateDerivative valueReference="1355"/>
    <ContinuousStateDerivative valueReference="1356"/>
    <ContinuousStateDerivative valueReference="1357"/>
    <ContinuousStateDerivative valueReference="1358"/>
    <ContinuousStateDerivative valueReference="1359"/>
    <ContinuousStateDerivative valueReference="1360"/>
    <ContinuousStateDerivative valueReference="1361"/>
    <ContinuousStateDerivative valueReference="1362"/>
    <ContinuousStateDerivative valueReference="1363"/>
    <ContinuousStateDerivative valueReference="1364"/>
    <ContinuousStateDerivative valueReference="1365"/>
    <ContinuousStateDerivative valueReference="1366"/>
    <ContinuousStateDerivative valueReference="1367"/>
    <ContinuousStateDerivative valueReference="1368"/>
    <ContinuousStateDerivative valueReference="1369"/>
    <ContinuousStateDerivative valueReference="1370"/>
    <ContinuousStateDerivative valueReference="1371"/>
    <ContinuousStateDerivative valueReference="1372"/>
    <ContinuousStateDerivative valueReference="1373"/>
    <ContinuousStateDerivative valueReference="1374"/>
    <ContinuousStateDerivative valueReference="1375"/>
    <ContinuousStateDerivative valueReference="1376"/>
    <ContinuousStateDerivative valueReference="1377"/>
    <ContinuousStateDerivative valueReference="1378"/>
    <ContinuousStateDerivative valueReference="1379"/>
    <ContinuousStateDerivative valueReference="1380"/>
    <ContinuousStateDerivative valueReference="1381"/>
    <ContinuousStateDerivative valueReference="1382"/>
    <ContinuousStateDerivative valueReference="1383"/>
    <ContinuousStateDerivative valueReference="1384"/>
    <ContinuousStateDerivative valueReference="1385"/>
    <ContinuousStateDerivative valueReference="1386"/>
    <ContinuousStateDerivative valueReference="1387"/>
    <ContinuousStateDerivative valueReference="1388"/>
    <ContinuousStateDerivative valueReference="1389"/>
    <ContinuousStateDerivative valueReference="1390"/>
    <ContinuousStateDerivative valueReference="1391"/>
    <ContinuousStateDerivative valueReference="1392"/>
    <ContinuousStateDerivative valueReference="1393"/>
    <ContinuousStateDerivative valueReference="1394"/>
    <ContinuousStateDerivative valueReference="1395"/>
    <ContinuousStateDerivative valueReference="1396"/>
    <ContinuousStateDerivative valueReference="1397"/>
    <ContinuousStateDerivative valueReference="1398"/>
    <ContinuousStateDerivative valueReference="1399"/>
    <ContinuousStateDerivative valueReference="1400"/>
    <ContinuousStateDerivative valueReference="1401"/>
    <ContinuousStateDerivative valueReference="1402"/>
    <ContinuousStateDerivative valueReference="1403"/>
    <ContinuousStateDerivative valueReference="1404"/>
    <ContinuousStateDerivative valueReference="1405"/>
    <ContinuousStateDerivative valueReference="1406"/>
    <ContinuousStateDerivative valueReference="1407"/>
    <ContinuousStateDerivative valueReference="1408"/>
    <ContinuousStateDerivative valueReference="1409"/>
    <ContinuousStateDerivative valueReference="1410"/>
    <ContinuousStateDerivative valueReference="1411"/>
    <ContinuousStateDerivative valueReference="1412"/>
    <ContinuousStateDerivative valueReference="1413"/>
    <ContinuousStateDerivative valueReference="1414"/>
    <ContinuousStateDerivative valueReference="1415"/>
    <ContinuousStateDerivative valueReference="1416"/>
    <ContinuousStateDerivative valueReference="1417"/>
    <ContinuousStateDerivative valueReference="1418"/>
    <ContinuousStateDerivative valueReference="1419"/>
    <ContinuousStateDerivative valueReference="1420"/>
    <ContinuousStateDerivative valueReference="1421"/>
    <ContinuousStateDerivative valueReference="1422"/>
    <ContinuousStateDerivative valueReference="1423"/>
    <ContinuousStateDerivative valueReference="1424"/>
    <ContinuousStateDerivative valueReference="1425"/>
    <ContinuousStateDerivative valueReference="1426"/>
    <ContinuousStateDerivative valueReference="1427"/>
    <ContinuousStateDerivative valueReference="1428"/>
    <ContinuousStateDerivative valueReference="1429"/>
    <ContinuousStateDerivative valueReference="1430"/>
    <ContinuousStateDerivative valueReference="1431"/>
    <ContinuousStateDerivative valueReference="1432"/>
    <ContinuousStateDerivative valueReference="1433"/>
    <ContinuousStateDerivative valueReference="1434"/>
    <ContinuousStateDerivative valueReference="1435"/>
    <ContinuousStateDerivative valueReference="1436"/>
    <ContinuousStateDerivative valueReference="1437"/>
    <ContinuousStateDerivative valueReference="1438"/>
    <ContinuousStateDerivative valueReference="1439"/>
    <ContinuousStateDerivative valueReference="1440"/>
    <ContinuousStateDerivative valueReference="1441"/>
    <ContinuousStateDerivative valueReference="1442"/>
    <ContinuousStateDerivative valueReference="1443"/>
    <ContinuousStateDerivative valueReference="1444"/>
    <ContinuousStateDerivative valueReference="1445"/>
    <ContinuousStateDerivative valueReference="1446"/>
    <ContinuousStateDerivative valueReference="1447"/>
    <ContinuousStateDerivative valueReference="1448"/>
    <ContinuousStateDerivative valueReference="1449"/>
    <ContinuousStateDerivative valueReference="1450"/>
    <ContinuousStateDerivative valueReference="1451"/>
    <ContinuousStateDerivative valueReference="1452"/>
    <ContinuousStateDerivative valueReference="1453"/>
    <ContinuousStateDerivative valueReference="1454"/>
    <ContinuousStateDerivative valueReference="1455"/>
    <ContinuousStateDerivative valueReference="1456"/>
    <ContinuousStateDerivative valueReference="1457"/>
    <ContinuousStateDerivative valueReference="1458"/>
    <ContinuousStateDerivative valueReference="1459"/>
    <ContinuousStateDerivative valueReference="1460"/>
    <ContinuousStateDerivative valueReference="1461"/>
    <ContinuousStateDerivative valueReference="1462"/>
    <ContinuousStateDerivative valueReference="1463"/>
    <ContinuousStateDerivative valueReference="1464"/>
    <ContinuousStateDerivative valueReference="1465"/>
    <ContinuousStateDerivative valueReference="1466"/>
    <ContinuousStateDerivative valueReference="1467"/>
    <ContinuousStateDerivative valueReference="1468"/>
    <ContinuousStateDerivative valueReference="1469"/>
    <ContinuousStateDerivative valueReference="1470"/>
    <ContinuousStateDerivative valueReference="1471"/>
    <ContinuousStateDerivative valueReference="1472"/>
    <ContinuousStateDerivative valueReference="1473"/>
    <ContinuousStateDerivative valueReference="1474"/>
    <ContinuousStateDerivative valueReference="1475"/>
    <ContinuousStateDerivative valueReference="1476"/>
    <ContinuousStateDerivative valueReference="1477"/>
    <ContinuousStateDerivative valueReference="1478"/>
    <ContinuousStateDerivative valueReference="1479"/>
    <ContinuousStateDerivative valueReference="1480"/>
    <ContinuousStateDerivative valueReference="1481"/>
    <ContinuousStateDerivative valueReference="1482"/>
    <ContinuousStateDerivative valueReference="1483"/>
    <ContinuousStateDerivative valueReference="1484"/>
    <ContinuousStateDerivative valueReference="1485"/>
    <ContinuousStateDerivative valueReference="1486"/>
    <ContinuousStateDerivative valueReference="1487"/>
    <ContinuousStateDerivative valueReference="1488"/>
    <ContinuousStateDerivative valueReference="1489"/>
    <ContinuousStateDerivative valueReference="1490"/>
    <ContinuousStateDerivative valueReference="1491"/>
    <ContinuousStateDerivative valueReference="1492"/>
    <ContinuousStateDerivative valueReference="1493"/>
    <ContinuousStateDerivative valueReference="1494"/>
    <ContinuousStateDerivative valueReference="1495"/>
    <ContinuousStateDerivative valueReference="1496"/>
    <ContinuousStateDerivative valueReference="1497"/>
    <ContinuousStateDerivative valueReference="1498"/>
    <ContinuousStateDerivative valueReference="1499"/>
    <ContinuousStateDerivative valueReference="1500"/>
    <ContinuousStateDerivative valueReference="1501"/>
    <ContinuousStateDerivative valueReference="1502"/>
    <ContinuousStateDerivative valueReference="1503"/>
    <ContinuousStateDerivative valueReference="1504"/>
    <ContinuousStateDerivative valueReference="1505"/>
    <ContinuousStateDerivative valueReference="1506"/>
    <ContinuousStateDerivative valueReference="1507"/>
    <ContinuousStateDerivative valueReference="1508"/>
    <ContinuousStateDerivative valueReference="1509"/>
    <ContinuousStateDerivative valueReference="1510"/>
    <ContinuousStateDerivative valueReference="1511"/>
    <ContinuousStateDerivative valueReference="1512"/>
    <ContinuousStateDerivative valueReference="1513"/>
    <ContinuousStateDerivative valueReference="1514"/>
    <ContinuousStateDerivative valueReference="1515"/>
    <ContinuousStateDerivative valueReference="1516"/>
    <ContinuousStateDerivative valueReference="1517"/>
    <ContinuousStateDerivative valueReference="1518"/>
    <ContinuousStateDerivative valueReference="1519"/>
    <ContinuousStateDerivative valueReference="1520"/>
    <ContinuousStateDerivative valueReference="1521"/>
    <ContinuousStateDerivative valueReference="1522"/>
    <ContinuousStateDerivative valueReference="1523"/>
    <ContinuousStateDerivative valueReference="1524"/>
    <ContinuousStateDerivative valueReference="1525"/>
    <ContinuousStateDerivative valueReference="1526"/>
    <ContinuousStateDerivative valueReference="1527"/>
    <ContinuousStateDerivative valueReference="1528"/>
    <ContinuousStateDerivative valueReference="1529"/>
    <ContinuousStateDerivative valueReference="1530"/>
    <ContinuousStateDerivative valueReference="1531"/>
    <ContinuousStateDerivative valueReference="1532"/>
    <ContinuousStateDerivative valueReference="1533"/>
    <ContinuousStateDerivative valueReference="1534"/>
    <ContinuousStateDerivative valueReference="1535"/>
    <ContinuousStateDerivative valueReference="1536"/>
    <ContinuousStateDerivative valueReference="1537"/>
    <ContinuousStateDerivative valueReference="1538"/>
    <ContinuousStateDerivative valueReference="1539"/>
    <ContinuousStateDerivative valueReference="1540"/>
    <ContinuousStateDerivative valueReference="1541"/>
    <ContinuousStateDerivative valueReference="1542"/>
    <ContinuousStateDerivative valueReference="1543"/>
    <ContinuousStateDerivative valueReference="1544"/>
    <ContinuousStateDerivative valueReference="1545"/>
    <ContinuousStateDerivative valueReference="1546"/>
    <ContinuousStateDerivative valueReference="1547"/>
    <ContinuousStateDerivative valueReference="1548"/>
    <ContinuousStateDerivative valueReference="1549"/>
    <ContinuousStateDerivative valueReference="1550"/>
    <ContinuousStateDerivative valueReference="1551"/>
    <ContinuousStateDerivative valueReference="1552"/>
    <ContinuousStateDerivative valueReference="1553"/>
    <ContinuousStateDerivative valueReference="1554"/>
    <ContinuousStateDerivative valueReference="1555"/>
    <ContinuousStateDerivative valueReference="1556"/>
    <ContinuousStateDerivative valueReference="1557"/>
    <ContinuousStateDerivative valueReference="1558"/>
    <ContinuousStateDerivative valueReference="1559"/>
    <ContinuousStateDerivative valueReference="1560"/>
    <ContinuousStateDerivative valueReference="1561"/>
    <ContinuousStateDerivative valueReference="1562"/>
    <ContinuousStateDerivative valueReference="1563"/>
    <ContinuousStateDerivative valueReference="1564"/>
    <ContinuousStateDerivative valueReference="1565"/>
    <ContinuousStateDerivative valueReference="1566"/>
    <ContinuousStateDerivative valueReference="1567"/>
    <ContinuousStateDerivative valueReference="1568"/>
    <ContinuousStateDerivative valueReference="1569"/>
    <ContinuousStateDerivative valueReference="1570"/>
    <ContinuousStateDerivative valueReference="1571"/>
    <ContinuousStateDerivative valueReference="1572"/>
    <ContinuousStateDerivative valueReference="1573"/>
    <ContinuousStateDerivative valueReference="1574"/>
    <ContinuousStateDerivative valueReference="1575"/>
    <ContinuousStateDerivative valueReference="1576"/>
    <ContinuousStateDerivative valueReference="1577"/>
    <ContinuousStateDerivative valueReference="1578"/>
    <ContinuousStateDerivative valueReference="1579"/>
    <ContinuousStateDerivative valueReference="1580"/>
    <ContinuousStateDerivative valueReference="1581"/>
    <ContinuousStateDerivative valueReference="1582"/>
    <ContinuousStateDerivative valueReference="1583"/>
    <ContinuousStateDerivative valueReference="1584"/>
    <ContinuousStateDerivative valueReference="1585"/>
    <ContinuousStateDerivative valueReference="1586"/>
    <ContinuousStateDerivative valueReference="1587"/>
    <ContinuousStateDerivative valueReference="1588"/>
    <ContinuousStateDerivative valueReference="1589"/>
    <ContinuousStateDerivative valueReference="1590"/>
    <ContinuousStateDerivative valueReference="1591"/>
    <ContinuousStateDerivative valueReference="1592"/>
    <ContinuousStateDerivative valueReference="1593"/>
    <ContinuousStateDerivative valueReference="1594"/>
    <ContinuousStateDerivative valueReference="1595"/>
    <ContinuousStateDerivative valueReference="1596"/>
    <ContinuousStateDerivative valueReference="1597"/>
    <ContinuousStateDerivative valueReference="1598"/>
    <ContinuousStateDerivative valueReference="1599"/>
    <ContinuousStateDerivative valueReference="1600"/>
    <ContinuousStateDerivative valueReference="1601"/>
    <ContinuousStateDerivative valueReference="1602"/>
    <ContinuousStateDerivative valueReference="1603"/>
    <ContinuousStateDerivative valueReference="1604"/>
    <ContinuousStateDerivative valueReference="1605"/>
    <ContinuousStateDerivative valueReference="1606"/>
    <ContinuousStateDerivative valueReference="1607"/>
    <ContinuousStateDerivative valueReference="1608"/>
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
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="258"/>
    <InitialUnknown valueReference="259"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="268"/>
    <InitialUnknown valueReference="269"/>
    <InitialUnknown valueReference="270"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="274"/>
    <InitialUnknown valueReference="275"/>
    <InitialUnknown valueReference="276"/>
    <InitialUnknown valueReference="277"/>
    <InitialUnknown valueReference="278"/>
    <InitialUnknown valueReference="279"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="284"/>
    <InitialUnknown valueReference="285"/>
    <InitialUnknown valueReference="286"/>
    <InitialUnknown valueReference="287"/>
    <InitialUnknown valueReference="288"/>
    <InitialUnknown valueReference="289"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
    <InitialUnknown valueReference="294"/>
    <InitialUnknown valueReference="295"/>
    <InitialUnknown valueReference="296"/>
    <InitialUnknown valueReference="297"/>
    <InitialUnknown valueReference="298"/>
    <InitialUnknown valueReference="299"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="317"/>
    <InitialUnknown valueReference="318"/>
    <InitialUnknown valueReference="319"/>
    <InitialUnknown valueReference="320"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="327"/>
    <InitialUnknown valueReference="328"/>
    <InitialUnknown valueReference="329"/>
    <InitialUnknown valueReference="330"/>
    <InitialUnknown valueReference="331"/>
    <InitialUnknown valueReference="332"/>
    <InitialUnknown valueReference="333"/>
    <InitialUnknown valueReference="334"/>
    <InitialUnknown valueReference="335"/>
    <InitialUnknown valueReference="336"/>
    <InitialUnknown valueReference="337"/>
    <InitialUnknown valueReference="338"/>
    <InitialUnknown valueReference="339"/>
    <InitialUnknown valueReference="340"/>
    <InitialUnknown valueReference="341"/>
    <InitialUnknown valueReference="342"/>
    <InitialUnknown valueReference="343"/>
    <InitialUnknown valueReference="344"/>
    <InitialUnknown valueReference="345"/>
    <InitialUnknown valueReference="346"/>
    <InitialUnknown valueReference="347"/>
    <InitialUnknown valueReference="348"/>
    <InitialUnknown valueReference="349"/>
    <InitialUnknown valueReference="350"/>
    <InitialUnknown valueReference="351"/>
    <InitialUnknown valueReference="352"/>
    <InitialUnknown valueReference="353"/>
    <InitialUnknown valueReference="354"/>
    <InitialUnknown valueReference="355"/>
    <InitialUnknown valueReference="356"/>
    <InitialUnknown valueReference="357"/>
    <InitialUnknown valueReference="358"/>
    <InitialUnknown valueReference="359"/>
    <InitialUnknown valueReference="360"/>
    <InitialUnknown valueReference="361"/>
    <InitialUnknown valueReference="362"/>
    <InitialUnknown valueReference="363"/>
    <InitialUnknown valueReference="364"/>
    <InitialUnknown valueReference="365"/>
    <InitialUnknown valueReference="366"/>
    <InitialUnknown valueReference="367"/>
    <InitialUnknown valueReference="368"/>
    <InitialUnknown valueReference="369"/>
    <InitialUnknown valueReference="370"/>
    <InitialUnknown valueReference="371"/>
    <InitialUnknown valueReference="372"/>
    <InitialUnknown valueReference="373"/>
    <InitialUnknown valueReference="374"/>
    <InitialUnknown valueReference="375"/>
    <InitialUnknown valueReference="376"/>
    <InitialUnknown valueReference="377"/>
    <InitialUnknown valueReference="378"/>
    <InitialUnknown valueReference="379"/>
    <InitialUnknown valueReference="380"/>
    <InitialUnknown valueReference="381"/>
    <InitialUnknown valueReference="382"/>
    <InitialUnknown valueReference="383"/>
    <InitialUnknown valueReference="384"/>
    <InitialUnknown valueReference="385"/>
    <InitialUnknown valueReference="386"/>
    <InitialUnknown valueReference="387"/>
    <InitialUnknown valueReference="388"/>
    <InitialUnknown valueReference="389"/>
    <InitialUnknown valueReference="390"/>
    <InitialUnknown valueReference="391"/>
    <InitialUnknown valueReference="392"/>
    <InitialUnknown valueReference="393"/>
    <InitialUnknown valueReference="394"/>
    <InitialUnknown valueReference="395"/>
    <InitialUnknown valueReference="396"/>
    <InitialUnknown valueReference="397"/>
    <InitialUnknown valueReference="398"/>
    <InitialUnknown valueReference="399"/>
    <InitialUnknown valueReference="400"/>
    <InitialUnknown valueReference="401"/>
    <InitialUnknown valueReference="402"/>
    <InitialUnknown valueReference="403"/>
    <InitialUnknown valueReference="404"/>
    <InitialUnknown valueReference="405"/>
    <InitialUnknown valueReference="406"/>
    <InitialUnknown valueReference="407"/>
    <InitialUnknown valueReference="408"/>
    <InitialUnknown valueReference="409"/>
    <InitialUnknown valueReference="410"/>
    <InitialUnknown valueReference="411"/>
    <InitialUnknown valueReference="412"/>
    <InitialUnknown valueReference="413"/>
    <InitialUnknown valueReference="414"/>
    <InitialUnknown valueReference="415"/>
    <InitialUnknown valueReference="416"/>
    <InitialUnknown valueReference="417"/>
    <InitialUnknown valueReference="418"/>
    <InitialUnknown valueReference="419"/>
    <InitialUnknown valueReference="420"/>
    <InitialUnknown valueReference="421"/>
    <InitialUnknown valueReference="422"/>
    <InitialUnknown valueReference="423"/>
    <InitialUnknown valueReference="424"/>
    <InitialUnknown valueReference="425"/>
    <InitialUnknown valueReference="426"/>
    <InitialUnknown valueReference="427"/>
    <InitialUnknown valueReference="428"/>
    <InitialUnknown valueReference="429"/>
    <InitialUnknown valueReference="430"/>
    <InitialUnknown valueReference="431"/>
    <InitialUnknown valueReference="432"/>
    <InitialUnknown valueReference="433"/>
    <InitialUnknown valueReference="434"/>
    <InitialUnknown valueReference="435"/>
    <InitialUnknown valueReference="436"/>
    <InitialUnknown valueReference="437"/>
    <InitialUnknown valueReference="438"/>
    <InitialUnknown valueReference="439"/>
    <InitialUnknown valueReference="440"/>
    <InitialUnknown valueReference="441"/>
    <InitialUnknown valueReference="442"/>
    <InitialUnknown valueReference="443"/>
    <InitialUnknown valueReference="444"/>
    <InitialUnknown valueReference="445"/>
    <InitialUnknown valueReference="446"/>
    <InitialUnknown valueReference="447"/>
    <InitialUnknown valueReference="448"/>
    <InitialUnknown valueReference="449"/>
    <InitialUnknown valueReference="450"/>
    <InitialUnknown valueReference="451"/>
    <InitialUnknown valueReference="452"/>
    <InitialUnknown valueReference="453"/>
    <InitialUnknown valueReference="454"/>
    <InitialUnknown valueReference="455"/>
    <InitialUnknown valueReference="456"/>
    <InitialUnknown valueReference="457"/>
    <InitialUnknown valueReference="458"/>
    <InitialUnknown valueReference="459"/>
    <InitialUnknown valueReference="460"/>
    <InitialUnknown valueReference="461"/>
    <InitialUnknown valueReference="462"/>
    <InitialUnknown valueReference="463"/>
    <InitialUnknown valueReference="464"/>
    <InitialUnknown valueReference="465"/>
    <InitialUnknown valueReference="466"/>
    <InitialUnknown valueReference="467"/>
    <InitialUnknown valueReference="468"/>
    <InitialUnknown valueReference="469"/>
    <InitialUnknown valueReference="470"/>
    <InitialUnknown valueReference="471"/>
    <InitialUnknown valueReference="472"/>
    <InitialUnknown valueReference="473"/>
    <InitialUnknown valueReference="474"/>
    <InitialUnknown valueReference="475"/>
    <InitialUnknown valueReference="476"/>
    <InitialUnknown valueReference="477"/>
    <InitialUnknown valueReference="478"/>
    <InitialUnknown valueReference="479"/>
    <InitialUnknown valueReference="480"/>
    <InitialUnknown valueReference="481"/>
    <InitialUnknown valueReference="482"/>
    <InitialUnknown valueReference="483"/>
    <InitialUnknown valueReference="484"/>
    <InitialUnknown valueReference="485"/>
    <InitialUnknown valueReference="486"/>
    <InitialUnknown valueReference="487"/>
    <InitialUnknown valueReference="488"/>
    <InitialUnknown valueReference="489"/>
    <InitialUnknown valueReference="490"/>
    <InitialUnknown valueReference="491"/>
    <InitialUnknown valueReference="492"/>
    <InitialUnknown valueReference="493"/>
    <InitialUnknown valueReference="494"/>
    <InitialUnknown valueReference="495"/>
    <InitialUnknown valueReference="496"/>
    <InitialUnknown valueReference="497"/>
    <InitialUnknown valueReference="498"/>
    <InitialUnknown valueReference="499"/>
    <InitialUnknown valueReference="500"/>
    <InitialUnknown valueReference="501"/>
    <InitialUnknown valueReference="502"/>
    <InitialUnknown valueReference="503"/>
    <InitialUnknown valueReference="504"/>
    <InitialUnknown valueReference="505"/>
    <InitialUnknown valueReference="506"/>
    <InitialUnknown valueReference="507"/>
    <InitialUnknown valueReference="508"/>
    <InitialUnknown valueReference="509"/>
    <InitialUnknown valueReference="510"/>
    <InitialUnknown valueReference="511"/>
    <InitialUnknown valueReference="512"/>
    <InitialUnknown valueReference="513"/>
    <InitialUnknown valueReference="514"/>
    <InitialUnknown valueReference="515"/>
    <InitialUnknown valueReference="516"/>
    <InitialUnknown valueReference="517"/>
    <InitialUnknown valueReference="518"/>
    <InitialUnknown valueReference="519"/>
    <InitialUnknown valueReference="520"/>
    <InitialUnknown valueReference="521"/>
    <InitialUnknown valueReference="522"/>
    <InitialUnknown valueReference="523"/>
    <InitialUnknown valueReference="524"/>
    <InitialUnknown valueReference="525"/>
    <InitialUnknown valueReference="526"/>
    <InitialUnknown valueReference="527"/>
    <InitialUnknown valueReference="528"/>
    <InitialUnknown valueReference="529"/>
    <InitialUnknown valueReference="530"/>
    <InitialUnknown valueReference="531"/>
    <InitialUnknown valueReference="532"/>
    <InitialUnknown valueReference="533"/>
    <InitialUnknown valueReference="534"/>
    <InitialUnknown valueReference="535"/>
    <InitialUnknown valueReference="536"/>
    <InitialUnknown valueReference="537"/>
    <InitialUnknown valueReference="538"/>
    <InitialUnknown valueReference="539"/>
    <InitialUnknown valueReference="540"/>
    <InitialUnknown valueReference="541"/>
    <InitialUnknown valueReference="542"/>
    <InitialUnknown valueReference="543"/>
    <InitialUnknown valueReference="544"/>
    <InitialUnknown valueReference="545"/>
    <InitialUnknown valueReference="546"/>
    <InitialUnknown valueReference="547"/>
    <InitialUnknown valueReference="548"/>
    <InitialUnknown valueReference="549"/>
    <InitialUnknown valueReference="550"/>
    <InitialUnknown valueReference="551"/>
    <InitialUnknown valueReference="552"/>
    <InitialUnknown valueReference="553"/>
    <InitialUnknown valueReference="554"/>
    <InitialUnknown valueReference="555"/>
    <InitialUnknown valueReference="556"/>
    <InitialUnknown valueReference="557"/>
    <InitialUnknown valueReference="558"/>
    <InitialUnknown valueReference="559"/>
    <InitialUnknown valueReference="560"/>
    <InitialUnknown valueReference="561"/>
    <InitialUnknown valueReference="562"/>
    <InitialUnknown valueReference="563"/>
    <InitialUnknown valueReference="564"/>
    <InitialUnknown valueReference="565"/>
    <InitialUnknown valueReference="566"/>
    <InitialUnknown valueReference="567"/>
    <InitialUnknown valueReference="568"/>
    <InitialUnknown valueReference="569"/>
    <InitialUnknown valueReference="570"/>
    <InitialUnknown valueReference="571"/>
    <InitialUnknown valueReference="572"/>
    <InitialUnknown valueReference="573"/>
    <InitialUnknown valueReference="574"/>
    <InitialUnknown valueReference="575"/>
    <InitialUnknown valueReference="576"/>
    <InitialUnknown valueReference="577"/>
    <InitialUnknown valueReference="578"/>
    <InitialUnknown valueReference="579"/>
    <InitialUnknown valueReference="580"/>
    <InitialUnknown valueReference="581"/>
    <InitialUnknown valueReference="582"/>
    <InitialUnknown valueReference="583"/>
    <InitialUnknown valueReference="584"/>
    <InitialUnknown valueReference="585"/>
    <InitialUnknown valueReference="586"/>
    <InitialUnknown valueReference="587"/>
    <InitialUnknown valueReference="588"/>
    <InitialUnknown valueReference="589"/>
    <InitialUnknown valueReference="590"/>
    <InitialUnknown valueReference="591"/>
    <InitialUnknown valueReference="592"/>
    <InitialUnknown valueReference="593"/>
    <InitialUnknown valueReference="594"/>
    <InitialUnknown valueReference="595"/>
    <InitialUnknown valueReference="596"/>
    <InitialUnknown valueReference="597"/>
    <InitialUnknown valueReference="598"/>
    <InitialUnknown valueReference="599"/>
    <InitialUnknown valueReference="600"/>
    <InitialUnknown valueReference="601"/>
    <InitialUnknown valueReference="602"/>
    <InitialUnknown valueReference="603"/>
    <InitialUnknown valueReference="604"/>
    <InitialUnknown valueReference="605"/>
    <InitialUnknown valueReference="606"/>
    <InitialUnknown valueReference="607"/>
    <InitialUnknown valueReference="608"/>
    <InitialUnknown valueReference="609"/>
    <InitialUnknown valueReference="610"/>
    <InitialUnknown valueReference="611"/>
    <InitialUnknown valueReference="612"/>
    <InitialUnknown valueReference="613"/>
    <InitialUnknown valueReference="614"/>
    <InitialUnknown valueReference="615"/>
    <InitialUnknown valueReference="616"/>
    <InitialUnknown valueReference="617"/>
    <InitialUnknown valueReference="618"/>
    <InitialUnknown valueReference="619"/>
    <InitialUnknown valueReference="620"/>
    <InitialUnknown valueReference="621"/>
    <InitialUnknown valueReference="622"/>
    <InitialUnknown valueReference="623"/>
    <InitialUnknown valueReference="624"/>
    <InitialUnknown valueReference="625"/>
    <InitialUnknown valueReference="626"/>
    <InitialUnknown valueReference="627"/>
    <InitialUnknown valueReference="628"/>
    <InitialUnknown valueReference="629"/>
    <InitialUnknown valueReference="630"/>
    <InitialUnknown valueReference="631"/>
    <InitialUnknown valueReference="632"/>
    <InitialUnknown valueReference="633"/>
    <InitialUnknown valueReference="634"/>
    <InitialUnknown valueReference="635"/>
    <InitialUnknown valueReference="636"/>
    <InitialUnknown valueReference="637"/>
    <InitialUnknown valueReference="638"/>
    <InitialUnknown valueReference="639"/>
    <InitialUnknown valueReference="640"/>
    <InitialUnknown valueReference="641"/>
    <InitialUnknown valueReference="642"/>
    <InitialUnknown valueReference="643"/>
    <InitialUnknown valueReference="644"/>
    <InitialUnknown valueReference="645"/>
    <InitialUnknown valueReference="646"/>
    <InitialUnknown valueReference="647"/>
    <InitialUnknown valueReference="648"/>
    <InitialUnknown valueReference="649"/>
    <InitialUnknown valueReference="650"/>
    <InitialUnknown valueReference="651"/>
    <InitialUnknown valueReference="652"/>
    <InitialUnknown valueReference="653"/>
    <InitialUnknown valueReference="654"/>
    <InitialUnknown valueReference="655"/>
    <InitialUnknown valueReference="656"/>
    <InitialUnknown valueReference="657"/>
    <InitialUnknown valueReference="658"/>
    <InitialUnknown valueReference="659"/>
    <InitialUnknown valueReference="660"/>
    <InitialUnknown valueReference="661"/>
    <InitialUnknown valueReference="662"/>
    <InitialUnknown valueReference="663"/>
    <InitialUnknown valueReference="664"/>
    <InitialUnknown valueReference="665"/>
    <InitialUnknown valueReference="666"/>
    <InitialUnknown valueReference="667"/>
    <InitialUnknown valueReference="668"/>
    <InitialUnknown valueReference="669"/>
    <InitialUnknown valueReference="670"/>
    <InitialUnknown valueReference="671"/>
    <InitialUnknown valueReference="672"/>
    <InitialUnknown valueReference="673"/>
    <InitialUnknown valueReference="674"/>
    <InitialUnknown valueReference="675"/>
    <InitialUnknown valueReference="676"/>
    <InitialUnknown valueReference="677"/>
    <InitialUnknown valueReference="678"/>
    <InitialUnknown valueReference="679"/>
    <InitialUnknown valueReference="680"/>
    <InitialUnknown valueReference="681"/>
    <InitialUnknown valueReference="682"/>
    <InitialUnknown valueReference="683"/>
    <InitialUnknown valueReference="684"/>
    <InitialUnknown valueReference="685"/>
    <InitialUnknown valueReference="686"/>
    <InitialUnknown valueReference="687"/>
    <InitialUnknown valueReference="688"/>
    <InitialUnknown valueReference="689"/>
    <InitialUnknown valueReference="690"/>
    <InitialUnknown valueReference="691"/>
    <InitialUnknown valueReference="692"/>
    <InitialUnknown valueReference="693"/>
    <InitialUnknown valueReference="694"/>
    <InitialUnknown valueReference="695"/>
    <InitialUnknown valueReference="696"/>
    <InitialUnknown valueReference="697"/>
    <InitialUnknown valueReference="698"/>
    <InitialUnknown valueReference="699"/>
    <InitialUnknown valueReference="700"/>
    <InitialUnknown valueReference="701"/>
    <InitialUnknown valueReference="702"/>
    <InitialUnknown valueReference="703"/>
    <InitialUnknown valueReference="704"/>
    <InitialUnknown valueReference="705"/>
    <InitialUnknown valueReference="706"/>
    <InitialUnknown valueReference="707"/>
    <InitialUnknown valueReference="708"/>
    <InitialUnknown valueReference="709"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
    <InitialUnknown valueReference="712"/>
    <InitialUnknown valueReference="713"/>
    <InitialUnknown valueReference="714"/>
    <InitialUnknown valueReference="715"/>
    <InitialUnknown valueReference="716"/>
    <InitialUnknown valueReference="717"/>
    <InitialUnknown valueReference="718"/>
    <InitialUnknown valueReference="719"/>
    <InitialUnknown valueReference="720"/>
    <InitialUnknown valueReference="721"/>
    <InitialUnknown valueReference="722"/>
    <InitialUnknown valueReference="723"/>
    <InitialUnknown valueReference="724"/>
    <InitialUnknown valueReference="725"/>
    <InitialUnknown valueReference="726"/>
    <InitialUnknown valueReference="727"/>
    <InitialUnknown valueReference="728"/>
    <InitialUnknown valueReference="729"/>
    <InitialUnknown valueReference="730"/>
    <InitialUnknown valueReference="731"/>
    <InitialUnknown valueReference="732"/>
    <InitialUnknown valueReference="733"/>
    <InitialUnknown valueReference="734"/>
    <InitialUnknown valueReference="735"/>
    <InitialUnknown valueReference="736"/>
    <InitialUnknown valueReference="737"/>
    <InitialUnknown valueReference="738"/>
    <InitialUnknown valueReference="739"/>
    <InitialUnknown valueReference="740"/>
    <InitialUnknown valueReference="741"/>
    <InitialUnknown valueReference="742"/>
    <InitialUnknown valueReference="743"/>
    <InitialUnknown valueReference="744"/>
    <InitialUnknown valueReference="745"/>
    <InitialUnknown valueReference="746"/>
    <InitialUnknown valueReference="747"/>
    <InitialUnknown valueReference="748"/>
    <InitialUnknown valueReference="749"/>
    <InitialUnknown valueReference="750"/>
    <InitialUnknown valueReference="751"/>
    <InitialUnknown valueReference="752"/>
    <InitialUnknown valueReference="753"/>
    <InitialUnknown valueReference="754"/>
    <InitialUnknown valueReference="755"/>
    <InitialUnknown valueReference="756"/>
    <InitialUnknown valueReference="757"/>
    <InitialUnknown valueReference="758"/>
    <InitialUnknown valueReference="759"/>
    <InitialUnknown valueReference="760"/>
    <InitialUnknown valueReference="761"/>
    <InitialUnknown valueReference="762"/>
    <InitialUnknown valueReference="763"/>
    <InitialUnknown valueReference="764"/>
    <InitialUnknown valueReference="765"/>
    <InitialUnknown valueReference="766"/>
    <InitialUnknown valueReference="767"/>
    <InitialUnknown valueReference="768"/>
    <InitialUnknown valueReference="769"/>
    <InitialUnknown valueReference="770"/>
    <InitialUnknown valueReference="771"/>
    <InitialUnknown valueReference="772"/>
    <InitialUnknown valueReference="773"/>
    <InitialUnknown valueReference="774"/>
    <InitialUnknown valueReference="775"/>
    <InitialUnknown valueReference="776"/>
    <InitialUnknown valueReference="777"/>
    <InitialUnknown valueReference="778"/>
    <InitialUnknown valueReference="779"/>
    <InitialUnknown valueReference="780"/>
    <InitialUnknown valueReference="781"/>
    <InitialUnknown valueReference="782"/>
    <InitialUnknown valueReference="783"/>
    <InitialUnknown valueReference="784"/>
    <InitialUnknown valueReference="785"/>
    <InitialUnknown valueReference="786"/>
    <InitialUnknown valueReference="787"/>
    <InitialUnknown valueReference="788"/>
    <InitialUnknown valueReference="789"/>
    <InitialUnknown valueReference="790"/>
    <InitialUnknown valueReference="791"/>
    <InitialUnknown valueReference="792"/>
    <InitialUnknown valueReference="793"/>
    <InitialUnknown valueReference="794"/>
    <InitialUnknown valueReference="795"/>
    <InitialUnknown valueReference="796"/>
    <InitialUnknown valueReference="797"/>
    <InitialUnknown valueReference="798"/>
    <InitialUnknown valueReference="799"/>
    <InitialUnknown valueReference="800"/>
    <InitialUnknown valueReference="801"/>
    <InitialUnknown valueReference="802"/>
    <InitialUnknown valueReference="803"/>
    <InitialUnknown valueReference="804"/>
    <InitialUnknown valueReference="805"/>
    <InitialUnknown valueReference="806"/>
    <InitialUnknown valueReference="807"/>
    <InitialUnknown valueReference="808"/>
    <InitialUnknown valueReference="809"/>
    <InitialUnknown valueReference="810"/>
    <InitialUnknown valueReference="811"/>
    <InitialUnknown valueReference="812"/>
    <InitialUnknown valueReference="813"/>
    <InitialUnknown valueReference="814"/>
    <InitialUnknown valueReference="815"/>
    <InitialUnknown valueReference="816"/>
    <InitialUnknown valueReference="817"/>
    <InitialUnknown valueReference="818"/>
    <InitialUnknown valueReference="819"/>
    <InitialUnknown valueReference="820"/>
    <InitialUnknown valueReference="821"/>
    <InitialUnknown valueReference="822"/>
    <InitialUnknown valueReference="823"/>
    <InitialUnknown valueReference="824"/>
    <InitialUnknown valueReference="825"/>
    <InitialUnknown valueReference="826"/>
    <InitialUnknown valueReference="827"/>
    <InitialUnknown valueReference="828"/>
    <InitialUnknown valueReference="829"/>
    <InitialUnknown valueReference="830"/>
    <InitialUnknown valueReference="831"/>
    <InitialUnknown valueReference="832"/>
    <InitialUnknown valueReference="833"/>
    <InitialUnknown valueReference="834"/>
    <InitialUnknown valueReference="835"/>
    <InitialUnknown valueReference="836"/>
    <InitialUnknown valueReference="837"/>
    <InitialUnknown valueReference="838"/>
    <InitialUnknown valueReference="839"/>
    <InitialUnknown valueReference="840"/>
    <InitialUnknown valueReference="841"/>
    <InitialUnknown valueReference="842"/>
    <InitialUnknown valueReference="843"/>
    <InitialUnknown valueReference="844"/>
    <InitialUnknown valueReference="845"/>
    <InitialUnknown valueReference="846"/>
    <InitialUnknown valueReference="847"/>
    <InitialUnknown valueReference="848"/>
    <InitialUnknown valueReference="849"/>
    <InitialUnknown valueReference="850"/>
    <InitialUnknown valueReference="851"/>
    <InitialUnknown valueReference="852"/>
    <InitialUnknown valueReference="853"/>
    <InitialUnknown valueReference="854"/>
    <InitialUnknown valueReference="855"/>
    <InitialUnknown valueReference="856"/>
    <InitialUnknown valueReference="857"/>
    <InitialUnknown valueReference="858"/>
    <InitialUnknown valueReference="859"/>
    <InitialUnknown valueReference="860"/>
    <InitialUnknown valueReference="861"/>
    <InitialUnknown valueReference="862"/>
    <InitialUnknown valueReference="863"/>
    <InitialUnknown valueReference="864"/>
    <InitialUnknown valueReference="865"/>
    <InitialUnknown valueReference="866"/>
    <InitialUnknown valueReference="867"/>
    <InitialUnknown valueReference="868"/>
    <InitialUnknown valueReference="869"/>
    <InitialUnknown valueReference="870"/>
    <InitialUnknown valueReference="871"/>
    <InitialUnknown valueReference="872"/>
    <InitialUnknown valueReference="873"/>
    <InitialUnknown valueReference="874"/>
    <InitialUnknown valueReference="875"/>
    <InitialUnknown valueReference="876"/>
    <InitialUnknown valueReference="877"/>
    <InitialUnknown valueReference="878"/>
    <InitialUnknown valueReference="879"/>
    <InitialUnknown valueReference="880"/>
    <InitialUnknown valueReference="881"/>
    <InitialUnknown valueReference="882"/>
    <InitialUnknown valueReference="883"/>
    <InitialUnknown valueReference="884"/>
    <InitialUnknown valueReference="885"/>
    <InitialUnknown valueReference="886"/>
    <InitialUnknown valueReference="887"/>
    <InitialUnknown valueReference="888"/>
    <InitialUnknown valueReference="889"/>
    <InitialUnknown valueReference="890"/>
    <InitialUnknown valueReference="891"/>
    <InitialUnknown valueReference="892"/>
    <InitialUnknown valueReference="893"/>
    <InitialUnknown valueReference="894"/>
    <InitialUnknown valueReference="895"/>
    <InitialUnknown valueReference="896"/>
    <InitialUnknown valueReference="897"/>
    <InitialUnknown valueReference="898"/>
    <InitialUnknown valueReference="899"/>
    <InitialUnknown valueReference="900"/>
    <InitialUnknown valueReference="901"/>
    <InitialUnknown valueReference="902"/>
    <InitialUnknown valueReference="903"/>
    <InitialUnknown valueReference="904"/>
    <InitialUnknown valueReference="905"/>
    <InitialUnknown valueReference="906"/>
    <InitialUnknown valueReference="907"/>
    <InitialUnknown valueReference="908"/>
    <InitialUnknown valueReference="909"/>
    <InitialUnknown valueReference="910"/>
    <InitialUnknown valueReference="911"/>
    <InitialUnknown valueReference="912"/>
    <InitialUnknown valueReference="913"/>
    <InitialUnknown valueReference="914"/>
    <InitialUnknown valueReference="915"/>
    <InitialUnknown valueReference="916"/>
    <InitialUnknown valueReference="917"/>
    <InitialUnknown valueReference="918"/>
    <InitialUnknown valueReference="919"/>
    <InitialUnknown valueReference="920"/>
    <InitialUnknown valueReference="921"/>
    <InitialUnknown valueReference="922"/>
    <InitialUnknown valueReference="923"/>
    <InitialUnknown valueReference="924"/>
    <InitialUnknown valueReference="925"/>
    <InitialUnknown valueReference="926"/>
    <InitialUnknown valueReference="927"/>
    <InitialUnknown valueReference="928"/>
    <InitialUnknown valueReference="929"/>
    <InitialUnknown valueReference="930"/>
    <InitialUnknown valueReference="931"/>
    <InitialUnknown valueReference="932"/>
    <InitialUnknown valueReference="933"/>
    <InitialUnknown valueReference="934"/>
    <InitialUnknown valueReference="935"/>
    <InitialUnknown valueReference="936"/>
    <InitialUnknown valueReference="937"/>
    <InitialUnknown valueReference="938"/>
    <InitialUnknown valueReference="939"/>
    <InitialUnknown valueReference="940"/>
    <InitialUnknown valueReference="941"/>
    <InitialUnknown valueReference="942"/>
    <InitialUnknown valueReference="943"/>
    <InitialUnknown valueReference="944"/>
    <InitialUnknown valueReference="945"/>
    <InitialUnknown valueReference="946"/>
    <InitialUnknown valueReference="947"/>
    <InitialUnknown valueReference="948"/>
    <InitialUnknown valueReference="949"/>
    <InitialUnknown valueReference="950"/>
    <InitialUnknown valueReference="951"/>
    <InitialUnknown valueReference="952"/>
    <InitialUnknown valueReference="953"/>
    <InitialUnknown valueReference="954"/>
    <InitialUnknown valueReference="955"/>
    <InitialUnknown valueReference="956"/>
    <InitialUnknown valueReference="957"/>
    <InitialUnknown valueReference="958"/>
    <InitialUnknown valueReference="959"/>
    <InitialUnknown valueReference="960"/>
    <InitialUnknown valueReference="961"/>
    <InitialUnknown valueReference="962"/>
    <InitialUnknown valueReference="963"/>
    <InitialUnknown valueReference="964"/>
    <InitialUnknown valueReference="965"/>
    <InitialUnknown valueReference="966"/>
    <InitialUnknown valueReference="967"/>
    <InitialUnknown valueReference="968"/>
    <InitialUnknown valueReference="969"/>
    <InitialUnknown valueReference="970"/>
    <InitialUnknown valueReference="971"/>
    <InitialUnknown valueReference="972"/>
    <InitialUnknown valueReference="973"/>
    <InitialUnknown valueReference="974"/>
    <InitialUnknown valueReference="975"/>
    <InitialUnknown valueReference="976"/>
    <InitialUnknown valueReference="977"/>
    <InitialUnknown valueReference="978"/>
    <InitialUnknown valueReference="979"/>
    <InitialUnknown valueReference="980"/>
    <InitialUnknown valueReference="981"/>
    <InitialUnknown valueReference="982"/>
    <InitialUnknown valueReference="983"/>
    <InitialUnknown valueReference="984"/>
    <InitialUnknown valueReference="985"/>
    <InitialUnknown valueReference="986"/>
    <InitialUnknown valueReference="987"/>
    <InitialUnknown valueReference="988"/>
    <InitialUnknown valueReference="989"/>
    <InitialUnknown valueReference="990"/>
    <InitialUnknown valueReference="991"/>
    <InitialUnknown valueReference="992"/>
    <InitialUnknown valueReference="993"/>
    <InitialUnknown valueReference="994"/>
    <InitialUnknown valueReference="995"/>
    <InitialUnknown valueReference="996"/>
    <InitialUnknown valueReference="997"/>
    <InitialUnknown valueReference="998"/>
    <InitialUnknown valueReference="999"/>
    <InitialUnknown valueReference="1000"/>
    <InitialUnknown valueReference="1001"/>
    <InitialUnknown valueReference="1002"/>
    <InitialUnknown valueReference="1003"/>
    <InitialUnknown valueReference="1004"/>
    <InitialUnknown valueReference="1005"/>
    <InitialUnknown valueReference="1006"/>
    <InitialUnknown valueReference="1007"/>
    <InitialUnknown valueReference="1008"/>
    <InitialUnknown valueReference="1009"/>
    <InitialUnknown valueReference="1010"/>
    <InitialUnknown valueReference="1011"/>
    <InitialUnknown valueReference="1012"/>
    <InitialUnknown valueReference="1013"/>
    <InitialUnknown valueReference="1014"/>
    <InitialUnknown valueReference="1015"/>
    <InitialUnknown valueReference="1016"/>
    <InitialUnknown valueReference="1017"/>
    <InitialUnknown valueReference="1018"/>
    <InitialUnknown valueReference="1019"/>
    <InitialUnknown valueReference="1020"/>
    <InitialUnknown valueReference="1021"/>
    <InitialUnknown valueReference="1022"/>
    <InitialUnknown valueReference="1023"/>
    <InitialUnknown valueReference="1024"/>
    <InitialUnknown valueReference="1025"/>
    <InitialUnknown valueReference="1026"/>
    <InitialUnknown valueReference="1027"/>
    <InitialUnknown valueReference="1028"/>
    <InitialUnknown valueReference="1029"/>
    <InitialUnknown valueReference="1030"/>
    <InitialUnknown valueReference="1031"/>
    <InitialUnknown valueReference="1032"/>
    <InitialUnknown valueReference="1033"/>
    <InitialUnknown valueReference="1034"/>
    <InitialUnknown valueReference="1035"/>
    <InitialUnknown valueReference="1036"/>
    <InitialUnknown valueReference="1037"/>
    <InitialUnknown valueReference="1038"/>
    <InitialUnknown valueReference="1039"/>
    <InitialUnknown valueReference="1040"/>
    <InitialUnknown valueReference="1041"/>
    <InitialUnknown valueReference="1042"/>
    <InitialUnknown valueReference="1043"/>
    <InitialUnknown valueReference="1044"/>
    <InitialUnknown valueReference="1045"/>
    <InitialUnknown valueReference="1046"/>
    <InitialUnknown valueReference="1047"/>
    <InitialUnknown valueReference="1048"/>
    <InitialUnknown valueReference="1049"/>
    <InitialUnknown valueReference="1050"/>
    <InitialUnknown valueReference="1051"/>
    <InitialUnknown valueReference="1052"/>
    <InitialUnknown valueReference="1053"/>
    <InitialUnknown valueReference="1054"/>
    <InitialUnknown valueReference="1055"/>
    <InitialUnknown valueReference="1056"/>
    <InitialUnknown valueReference="1057"/>
    <InitialUnknown valueReference="1058"/>
    <InitialUnknown valueReference="1059"/>
    <InitialUnknown valueReference="1060"/>
    <InitialUnknown valueReference="1061"/>
    <InitialUnknown valueReference="1062"/>
    <InitialUnknown valueReference="1063"/>
    <InitialUnknown valueReference="1064"/>
    <InitialUnknown valueReference="1065"/>
    <InitialUnknown valueReference="1066"/>
    <InitialUnknown valueReference="1067"/>
    <InitialUnknown valueReference="1068"/>
    <InitialUnknown valueReference="1069"/>
    <InitialUnknown valueReference="1070"/>
    <InitialUnknown valueReference="1071"/>
    <InitialUnknown valueReference="1072"/>
    <InitialUnknown valueReference="1073"/>
    <InitialUnknown valueReference="1074"/>
    <InitialUnknown valueReference="1075"/>
    <InitialUnknown valueReference="1076"/>
    <InitialUnknown valueReference="1077"/>
    <InitialUnknown valueReference="1078"/>
    <InitialUnknown valueReference="1079"/>
    <InitialUnknown valueReference="1080"/>
    <InitialUnknown valueReference="1081"/>
    <InitialUnknown valueReference="1082"/>
    <InitialUnknown valueReference="1083"/>
    <InitialUnknown valueReference="1084"/>
    <InitialUnknown valueReference="1085"/>
    <InitialUnknown valueReference="1086"/>
    <InitialUnknown valueReference="1087"/>
    <InitialUnknown valueReference="1088"/>
    <InitialUnknown valueReference="1089"/>
    <InitialUnknown valueReference="1090"/>
    <InitialUnknown valueReference="1091"/>
    <InitialUnknown valueReference="1092"/>
    <InitialUnknown valueReference="1093"/>
    <InitialUnknown valueReference="1094"/>
    <InitialUnknown valueReference="1095"/>
    <InitialUnknown valueReference="1096"/>
    <InitialUnknown valueReference="1097"/>
    <InitialUnknown valueReference="1098"/>
    <InitialUnknown valueReference="1099"/>
    <InitialUnknown valueReference="1100"/>
    <InitialUnknown valueReference="1101"/>
    <InitialUnknown valueReference="1102"/>
    <InitialUnknown valueReference="1103"/>
    <InitialUnknown valueReference="1104"/>
    <InitialUnknown valueReference="1105"/>
    <InitialUnknown valueReference="1106"/>
    <InitialUnknown valueReference="1107"/>
    <InitialUnknown valueReference="1108"/>
    <InitialUnknown valueReference="1109"/>
    <InitialUnknown valueReference="1110"/>
    <InitialUnknown valueReference="1111"/>
    <InitialUnknown valueReference="1112"/>
    <InitialUnknown valueReference="1113"/>
    <InitialUnknown valueReference="1114"/>
    <InitialUnknown valueReference="1115"/>
    <InitialUnknown valueReference="1116"/>
    <InitialUnknown valueReference="1117"/>
    <InitialUnknown valueReference="1118"/>
    <InitialUnknown valueReference="1119"/>
    <InitialUnknown valueReference="1120"/>
    <InitialUnknown valueReference="1121"/>
    <InitialUnknown valueReference="1122"/>
    <InitialUnknown valueReference="1123"/>
    <InitialUnknown valueReference="1124"/>
    <InitialUnknown valueReference="1125"/>
    <InitialUnknown valueReference="1126"/>
    <InitialUnknown valueReference="1127"/>
    <InitialUnknown valueReference="1128"/>
    <InitialUnknown valueReference="1129"/>
    <InitialUnknown valueReference="1130"/>
    <InitialUnknown valueReference="1131"/>
    <InitialUnknown valueReference="1132"/>
    <InitialUnknown valueReference="1133"/>
    <InitialUnknown valueReference="1134"/>
    <InitialUnknown valueReference="1135"/>
    <InitialUnknown valueReference="1136"/>
    <InitialUnknown valueReference="1137"/>
    <InitialUnknown valueReference="1138"/>
    <InitialUnknown valueReference="1139"/>
    <InitialUnknown valueReference="1140"/>
    <InitialUnknown valueReference="1141"/>
    <InitialUnknown valueReference="1142"/>
    <InitialUnknown valueReference="1143"/>
    <InitialUnknown valueReference="1144"/>
    <InitialUnknown valueReference="1145"/>
    <InitialUnknown valueReference="1146"/>
    <InitialUnknown valueReference="1147"/>
    <InitialUnknown valueReference="1148"/>
    <InitialUnknown valueReference="1149"/>
    <InitialUnknown valueReference="1150"/>
    <InitialUnknown valueReference="1151"/>
    <InitialUnknown valueReference="1152"/>
    <InitialUnknown valueReference="1153"/>
    <InitialUnknown valueReference="1154"/>
    <InitialUnknown valueReference="1155"/>
    <InitialUnknown valueReference="1156"/>
    <InitialUnknown valueReference="1157"/>
    <InitialUnknown valueReference="1158"/>
    <InitialUnknown valueReference="1159"/>
    <InitialUnknown valueReference="1160"/>
    <InitialUnknown valueReference="1161"/>
    <InitialUnknown valueReference="1162"/>
    <InitialUnknown valueReference="1163"/>
    <InitialUnknown valueReference="1164"/>
    <InitialUnknown valueReference="1165"/>
    <InitialUnknown valueReference="1166"/>
    <InitialUnknown valueReference="1167"/>
    <InitialUnknown valueReference="1168"/>
    <InitialUnknown valueReference="1169"/>
    <InitialUnknown valueReference="1170"/>
    <InitialUnknown valueReference="1171"/>
    <InitialUnknown valueReference="1172"/>
    <InitialUnknown valueReference="1173"/>
    <InitialUnknown valueReference="1174"/>
    <InitialUnknown valueReference="1175"/>
    <InitialUnknown valueReference="1176"/>
    <InitialUnknown valueReference="1177"/>
    <InitialUnknown valueReference="1178"/>
    <InitialUnknown valueReference="1179"/>
    <InitialUnknown valueReference="1180"/>
    <InitialUnknown valueReference="1181"/>
    <InitialUnknown valueReference="1182"/>
    <InitialUnknown valueReference="1183"/>
    <InitialUnknown valueReference="1184"/>
    <InitialUnknown valueReference="1185"/>
    <InitialUnknown valueReference="1186"/>
    <InitialUnknown valueReference="1187"/>
    <InitialUnknown valueReference="1188"/>
    <InitialUnknown valueReference="1189"/>
    <InitialUnknown valueReference="1190"/>
    <InitialUnknown valueReference="1191"/>
    <InitialUnknown valueReference="1192"/>
    <InitialUnknown valueReference="1193"/>
    <InitialUnknown valueReference="1194"/>
    <InitialUnknown valueReference="1195"/>
    <InitialUnknown valueReference="1196"/>
    <InitialUnknown valueReference="1197"/>
    <InitialUnknown valueReference="1198"/>
    <InitialUnknown valueReference="1199"/>
    <InitialUnknown valueReference="1200"/>
    <InitialUnknown valueReference="1201"/>
    <InitialUnknown valueReference="1202"/>
    <InitialUnknown valueReference="1203"/>
    <InitialUnknown valueReference="1204"/>
    <InitialUnknown valueReference="1205"/>
    <InitialUnknown valueReference="1206"/>
    <InitialUnknown valueReference="1207"/>
    <InitialUnknown valueReference="1208"/>
    <InitialUnknown valueReference="1209"/>
    <InitialUnknown valueReference="1210"/>
    <InitialUnknown valueReference="1211"/>
    <InitialUnknown valueReference="1212"/>
    <InitialUnknown valueReference="1213"/>
    <InitialUnknown valueReference="1214"/>
    <InitialUnknown valueReference="1215"/>
    <InitialUnknown valueReference="1216"/>
    <InitialUnknown valueReference="1217"/>
    <InitialUnknown valueReference="1218"/>
    <InitialUnknown valueReference="1219"/>
    <InitialUnknown valueReference="1220"/>
    <InitialUnknown valueReference="1221"/>
    <InitialUnknown valueReference="1222"/>
    <InitialUnknown valueReference="1223"/>
    <InitialUnknown valueReference="1224"/>
    <InitialUnknown valueReference="1225"/>
    <InitialUnknown valueReference="1226"/>
    <InitialUnknown valueReference="1227"/>
    <InitialUnknown valueReference="1228"/>
    <InitialUnknown valueReference="1229"/>
    <InitialUnknown valueReference="1230"/>
    <InitialUnknown valueReference="1231"/>
    <InitialUnknown valueReference="1232"/>
    <InitialUnknown valueReference="1233"/>
    <InitialUnknown valueReference="1234"/>
    <InitialUnknown valueReference="1235"/>
    <InitialUnknown valueReference="1236"/>
    <InitialUnknown valueReference="1237"/>
    <InitialUnknown valueReference="1238"/>
    <InitialUnknown valueReference="1239"/>
    <InitialUnknown valueReference="1240"/>
    <InitialUnknown valueReference="1241"/>
    <InitialUnknown valueReference="1242"/>
    <InitialUnknown valueReference="1243"/>
    <InitialUnknown valueReference="1244"/>
    <InitialUnknown valueReference="1245"/>
    <InitialUnknown valueReference="1246"/>
    <InitialUnknown valueReference="1247"/>
    <InitialUnknown valueReference="1248"/>
    <InitialUnknown valueReference="1249"/>
    <InitialUnknown valueReference="1250"/>
    <InitialUnknown valueReference="1251"/>
    <InitialUnknown valueReference="1252"/>
    <InitialUnknown valueReference="1253"/>
    <InitialUnknown valueReference="1254"/>
    <InitialUnknown valueReference="1255"/>
    <InitialUnknown valueReference="1256"/>
    <InitialUnknown valueReference="1257"/>
    <InitialUnknown valueReference="1258"/>
    <InitialUnknown valueReference="1259"/>
    <InitialUnknown valueReference="1260"/>
    <InitialUnknown valueReference="1261"/>
    <InitialUnknown valueReference="1262"/>
    <InitialUnknown valueReference="1263"/>
    <InitialUnknown valueReference="1264"/>
    <InitialUnknown valueReference="1265"/>
    <InitialUnknown valueReference="1266"/>
    <InitialUnknown valueReference="1267"/>
    <InitialUnknown valueReference="1268"/>
    <InitialUnknown valueReference="1269"/>
    <InitialUnknown valueReference="1270"/>
    <InitialUnknown valueReference="1271"/>
    <InitialUnknown valueReference="1272"/>
    <InitialUnknown valueReference="1273"/>
    <InitialUnknown valueReference="1274"/>
    <InitialUnknown valueReference="1275"/>
    <InitialUnknown valueReference="1276"/>
    <InitialUnknown valueReference="1277"/>
    <InitialUnknown valueReference="1278"/>
    <InitialUnknown valueReference="1279"/>
    <InitialUnknown valueReference="1280"/>
    <InitialUnknown valueReference="1281"/>
    <InitialUnknown valueReference="1282"/>
    <InitialUnknown valueReference="1283"/>
    <InitialUnknown valueReference="1284"/>
    <InitialUnknown valueReference="1285"/>
    <InitialUnknown valueReference="1286"/>
    <InitialUnknown valueReference="1287"/>
    <InitialUnknown valueReference="1288"/>
    <InitialUnknown valueReference="1289"/>
    <InitialUnknown valueReference="1290"/>
    <InitialUnknown valueReference="1291"/>
    <InitialUnknown valueReference="1292"/>
    <InitialUnknown valueReference="1293"/>
    <InitialUnknown valueReference="1294"/>
    <InitialUnknown valueReference="1295"/>
    <InitialUnknown valueReference="1296"/>
    <InitialUnknown valueReference="1297"/>
    <InitialUnknown valueReference="1298"/>
    <InitialUnknown valueReference="1299"/>
    <InitialUnknown valueReference="1300"/>
    <InitialUnknown valueReference="1301"/>
    <InitialUnknown valueReference="1302"/>
    <InitialUnknown valueReference="1303"/>
    <InitialUnknown valueReference="1304"/>
    <InitialUnknown valueReference="1305"/>
    <InitialUnknown valueReference="1306"/>
    <InitialUnknown valueReference="1307"/>
    <InitialUnknown valueReference="1308"/>
    <InitialUnknown valueReference="1309"/>
    <InitialUnknown valueReference="1310"/>
    <InitialUnknown valueReference="1311"/>
    <InitialUnknown valueReference="1312"/>
    <InitialUnknown valueReference="1313"/>
    <InitialUnknown valueReference="1314"/>
    <InitialUnknown valueReference="1315"/>
    <InitialUnknown valueReference="1316"/>
    <InitialUnknown valueReference="1317"/>
    <InitialUnknown valueReference="1318"/>
    <InitialUnknown valueReference="1319"/>
    <InitialUnknown valueReference="1320"/>
    <InitialUnknown valueReference="1321"/>
    <InitialUnknown valueReference="1322"/>
    <InitialUnknown valueReference="1323"/>
    <InitialUnknown valueReference="1324"/>
    <InitialUnknown valueReference="1325"/>
    <InitialUnknown valueReference="1326"/>
    <InitialUnknown valueReference="1327"/>
    <InitialUnknown valueReference="1328"/>
    <InitialUnknown valueReference="1329"/>
    <InitialUnknown valueReference="1330"/>
    <InitialUnknown valueReference="1331"/>
    <InitialUnknown valueReference="1332"/>
    <InitialUnknown valueReference="1333"/>
    <InitialUnknown valueReference="1334"/>
    <InitialUnknown valueReference="1335"/>
    <InitialUnknown valueReference="1336"/>
    <InitialUnknown valueReference="1337"/>
    <InitialUnknown valueReference="1338"/>
    <InitialUnknown valueReference="1339"/>
    <InitialUnknown valueReference="1340"/>
    <InitialUnknown valueReference="1341"/>
    <InitialUnknown valueReference="1342"/>
    <InitialUnknown valueReference="1343"/>
    <InitialUnknown valueReference="1344"/>
    <InitialUnknown valueReference="1345"/>
    <InitialUnknown valueReference="1346"/>
    <InitialUnknown valueReference="1347"/>
    <InitialUnknown valueReference="1348"/>
    <InitialUnknown valueReference="1349"/>
    <InitialUnknown valueReference="1350"/>
    <InitialUnknown valueReference="1351"/>
    <InitialUnknown valueReference="1352"/>
    <InitialUnknown valueReference="1353"/>
    <InitialUnknown valueReference="1354"/>
    <InitialUnknown valueReference="1355"/>
    <InitialUnknown valueReference="1356"/>
    <InitialUnknown valueReference="1357"/>
    <InitialUnknown valueReference="1358"/>
    <InitialUnknown valueReference="1359"/>
    <InitialUnknown valueReference="1360"/>
    <InitialUnknown valueReference="1361"/>
    <InitialUnknown valueReference="1362"/>
    <InitialUnknown valueReference="1363"/>
    <InitialUnknown valueReference="1364"/>
    <InitialUnknown valueReference="1365"/>
    <InitialUnknown valueReference="1366"/>
    <InitialUnknown valueReference="1367"/>
    <InitialUnknown valueReference="1368"/>
    <InitialUnknown valueReference="1369"/>
    <InitialUnknown valueReference="1370"/>
    <InitialUnknown valueReference="1371"/>
    <InitialUnknown valueReference="1372"/>
    <InitialUnknown valueReference="1373"/>
    <InitialUnknown valueReference="1374"/>
    <InitialUnknown valueReference="1375"/>
    <InitialUnknown valueReference="1376"/>
    <InitialUnknown valueReference="1377"/>
    <InitialUnknown valueReference="1378"/>
    <InitialUnknown valueReference="1379"/>
    <InitialUnknown valueReference="1380"/>
    <InitialUnknown valueReference="1381"/>
    <InitialUnknown valueReference="1382"/>
    <InitialUnknown valueReference="1383"/>
    <InitialUnknown valueReference="1384"/>
    <InitialUnknown valueReference="1385"/>
    <InitialUnknown valueReference="1386"/>
    <InitialUnknown valueReference="1387"/>
    <InitialUnknown valueReference="1388"/>
    <InitialUnknown valueReference="1389"/>
    <InitialUnknown valueReference="1390"/>
    <InitialUnknown valueReference="1391"/>
    <InitialUnknown valueReference="1392"/>
    <InitialUnknown valueReference="1393"/>
    <InitialUnknown valueReference="1394"/>
    <InitialUnknown valueReference="1395"/>
    <InitialUnknown valueReference="1396"/>
    <InitialUnknown valueReference="1397"/>
    <InitialUnknown valueReference="1398"/>
    <InitialUnknown valueReference="1399"/>
    <InitialUnknown valueReference="1400"/>
    <InitialUnknown valueReference="1401"/>
    <InitialUnknown valueReference="1402"/>
    <InitialUnknown valueReference="1403"/>
    <InitialUnknown valueReference="1404"/>
    <InitialUnknown valueReference="1405"/>
    <InitialUnknown valueReference="1406"/>
    <InitialUnknown valueReference="1407"/>
    <InitialUnknown valueReference="1408"/>
    <InitialUnknown valueReference="1409"/>
    <InitialUnknown valueReference="1410"/>
    <InitialUnknown valueReference="1411"/>
    <InitialUnknown valueReference="1412"/>
    <InitialUnknown valueReference="1413"/>
    <InitialUnknown valueReference="1414"/>
    <InitialUnknown valueReference="1415"/>
    <InitialUnknown valueReference="1416"/>
    <InitialUnknown valueReference="1417"/>
    <InitialUnknown valueReference="1418"/>
    <InitialUnknown valueReference="1419"/>
    <InitialUnknown valueReference="1420"/>
    <InitialUnknown valueReference="1421"/>
    <InitialUnknown valueReference="1422"/>
    <InitialUnknown valueReference="1423"/>
    <InitialUnknown valueReference="1424"/>
    <InitialUnknown valueReference="1425"/>
    <InitialUnknown valueReference="1426"/>
    <InitialUnknown valueReference="1427"/>
    <InitialUnknown valueReference="1428"/>
    <InitialUnknown valueReference="1429"/>
    <InitialUnknown valueReference="1430"/>
    <InitialUnknown valueReference="1431"/>
    <InitialUnknown valueReference="1432"/>
    <InitialUnknown valueReference="1433"/>
    <InitialUnknown valueReference="1434"/>
    <InitialUnknown valueReference="1435"/>
    <InitialUnknown valueReference="1436"/>
    <InitialUnknown valueReference="1437"/>
    <InitialUnknown valueReference="1438"/>
    <InitialUnknown valueReference="1439"/>
    <InitialUnknown valueReference="1440"/>
    <InitialUnknown valueReference="1441"/>
    <InitialUnknown valueReference="1442"/>
    <InitialUnknown valueReference="1443"/>
    <InitialUnknown valueReference="1444"/>
    <InitialUnknown valueReference="1445"/>
    <InitialUnknown valueReference="1446"/>
    <InitialUnknown valueReference="1447"/>
    <InitialUnknown valueReference="1448"/>
    <InitialUnknown valueReference="1449"/>
    <InitialUnknown valueReference="1450"/>
    <InitialUnknown valueReference="1451"/>
    <InitialUnknown valueReference="1452"/>
    <InitialUnknown valueReference="1453"/>
    <InitialUnknown valueReference="1454"/>
    <InitialUnknown valueReference="1455"/>
    <InitialUnknown valueReference="1456"/>
    <InitialUnknown valueReference="1457"/>
    <InitialUnknown valueReference="1458"/>
    <InitialUnknown valueReference="1459"/>
    <InitialUnknown valueReference="1460"/>
    <InitialUnknown valueReference="1461"/>
    <InitialUnknown valueReference="1462"/>
    <InitialUnknown valueReference="1463"/>
    <InitialUnknown valueReference="1464"/>
    <InitialUnknown valueReference="1465"/>
    <InitialUnknown valueReference="1466"/>
    <InitialUnknown valueReference="1467"/>
    <InitialUnknown valueReference="1468"/>
    <InitialUnknown valueReference="1469"/>
    <InitialUnknown valueReference="1470"/>
    <InitialUnknown valueReference="1471"/>
    <InitialUnknown valueReference="1472"/>
    <InitialUnknown valueReference="1473"/>
    <InitialUnknown valueReference="1474"/>
    <InitialUnknown valueReference="1475"/>
    <InitialUnknown valueReference="1476"/>
    <InitialUnknown valueReference="1477"/>
    <InitialUnknown valueReference="1478"/>
    <InitialUnknown valueReference="1479"/>
    <InitialUnknown valueReference="1480"/>
    <InitialUnknown valueReference="1481"/>
    <InitialUnknown valueReference="1482"/>
    <InitialUnknown valueReference="1483"/>
    <InitialUnknown valueReference="1484"/>
    <InitialUnknown valueReference="1485"/>
    <InitialUnknown valueReference="1486"/>
    <InitialUnknown valueReference="1487"/>
    <InitialUnknown valueReference="1488"/>
    <InitialUnknown valueReference="1489"/>
    <InitialUnknown valueReference="1490"/>
    <InitialUnknown valueReference="1491"/>
    <InitialUnknown valueReference="1492"/>
    <InitialUnknown valueReference="1493"/>
    <InitialUnknown valueReference="1494"/>
    <InitialUnknown valueReference="1495"/>
    <InitialUnknown valueReference="1496"/>
    <InitialUnknown valueReference="1497"/>
    <InitialUnknown valueReference="1498"/>
    <InitialUnknown valueReference="1499"/>
    <InitialUnknown valueReference="1500"/>
    <InitialUnknown valueReference="1501"/>
    <InitialUnknown valueReference="1502"/>
    <InitialUnknown valueReference="1503"/>
    <InitialUnknown valueReference="1504"/>
    <InitialUnknown valueReference="1505"/>
    <InitialUnknown valueReference="1506"/>
    <InitialUnknown valueReference="1507"/>
    <InitialUnknown valueReference="1508"/>
    <InitialUnknown valueReference="1509"/>
    <InitialUnknown valueReference="1510"/>
    <InitialUnknown valueReference="1511"/>
    <InitialUnknown valueReference="1512"/>
    <InitialUnknown valueReference="1513"/>
    <InitialUnknown valueReference="1514"/>
    <InitialUnknown valueReference="1515"/>
    <InitialUnknown valueReference="1516"/>
    <InitialUnknown valueReference="1517"/>
    <InitialUnknown valueReference="1518"/>
    <InitialUnknown valueReference="1519"/>
    <InitialUnknown valueReference="1520"/>
    <InitialUnknown valueReference="1521"/>
    <InitialUnknown valueReference="1522"/>
    <InitialUnknown valueReference="1523"/>
    <InitialUnknown valueReference="1524"/>
    <InitialUnknown valueReference="1525"/>
    <InitialUnknown valueReference="1526"/>
    <InitialUnknown valueReference="1527"/>
    <InitialUnknown valueReference="1528"/>
    <InitialUnknown valueReference="1529"/>
    <InitialUnknown valueReference="1530"/>
    <InitialUnknown valueReference="1531"/>
    <InitialUnknown valueReference="1532"/>
    <InitialUnknown valueReference="1533"/>
    <InitialUnknown valueReference="1534"/>
    <InitialUnknown valueReference="1535"/>
    <InitialUnknown valueReference="1536"/>
    <InitialUnknown valueReference="1537"/>
    <InitialUnknown valueReference="1538"/>
    <InitialUnknown valueReference="1539"/>
    <InitialUnknown valueReference="1540"/>
    <InitialUnknown valueReference="1541"/>
    <InitialUnknown valueReference="1542"/>
    <InitialUnknown valueReference="1543"/>
    <InitialUnknown valueReference="1544"/>
    <InitialUnknown valueReference="1545"/>
    <InitialUnknown valueReference="1546"/>
    <InitialUnknown valueReference="1547"/>
    <InitialUnknown valueReference="1548"/>
    <InitialUnknown valueReference="1549"/>
    <InitialUnknown valueReference="1550"/>
    <InitialUnknown valueReference="1551"/>
    <InitialUnknown valueReference="1552"/>
    <InitialUnknown valueReference="1553"/>
    <InitialUnknown valueReference="1554"/>
    <InitialUnknown valueReference="1555"/>
    <InitialUnknown valueReference="1556"/>
    <InitialUnknown valueReference="1557"/>
    <InitialUnknown valueReference="1558"/>
    <InitialUnknown valueReference="1559"/>
    <InitialUnknown valueReference="1560"/>
    <InitialUnknown valueReference="1561"/>
    <InitialUnknown valueReference="1562"/>
    <InitialUnknown valueReference="1563"/>
    <InitialUnknown valueReference="1564"/>
    <InitialUnknown valueReference="1565"/>
    <InitialUnknown valueReference="1566"/>
    <InitialUnknown valueReference="1567"/>
    <InitialUnknown valueReference="1568"/>
    <InitialUnknown valueReference="1569"/>
    <InitialUnknown valueReference="1570"/>
    <InitialUnknown valueReference="1571"/>
    <InitialUnknown valueReference="1572"/>
    <InitialUnknown valueReference="1573"/>
    <InitialUnknown valueReference="1574"/>
    <InitialUnknown valueReference="1575"/>
    <InitialUnknown valueReference="1576"/>
    <InitialUnknown valueReference="1577"/>
    <InitialUnknown valueReference="1578"/>
    <InitialUnknown valueReference="1579"/>
    <InitialUnknown valueReference="1580"/>
    <InitialUnknown valueReference="1581"/>
    <InitialUnknown valueReference="1582"/>
    <InitialUnknown valueReference="1583"/>
    <InitialUnknown valueReference="1584"/>
    <InitialUnknown valueReference="1585"/>
    <InitialUnknown valueReference="1586"/>
    <InitialUnknown valueReference="1587"/>
    <InitialUnknown valueReference="1588"/>
    <InitialUnknown valueReference="1589"/>
    <InitialUnknown valueReference="1590"/>
    <InitialUnknown valueReference="1591"/>
    <InitialUnknown valueReference="1592"/>
    <InitialUnknown valueReference="1593"/>
    <InitialUnknown valueReference="1594"/>
    <InitialUnknown valueReference="1595"/>
    <InitialUnknown valueReference="1596"/>
    <InitialUnknown valueReference="1597"/>
    <InitialUnknown valueReference="1598"/>
    <InitialUnknown valueReference="1599"/>
    <InitialUnknown valueReference="1600"/>
    <InitialUnknown valueReference="1601"/>
    <InitialUnknown valueReference="1602"/>
    <InitialUnknown valueReference="1603"/>
    <InitialUnknown valueReference="1604"/>
    <InitialUnknown valueReference="1605"/>
    <InitialUnknown valueReference="1606"/>
    <InitialUnknown valueReference="1607"/>
    <InitialUnknown valueReference="1608"/>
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
  </ModelStructure>
</fmiModelDescription>
