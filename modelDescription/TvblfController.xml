<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TvblfController" guid="{c4d7ea5a-243c-2c38-dadd-910001001001}" description="Adaptive RBF neural-network backstepping controller with time-varying barrier Lyapunov functions for a hydraulic servo (model.md sections 2-3)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="19">
  <ModelExchange modelIdentifier="TvblfController" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TvblfController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="x_meas" valueReference="0" description="Measured position x1 [M10]" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_meas" valueReference="1" description="Measured velocity x2 [M11]" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_meas" valueReference="2" description="Measured acceleration x3 [M12] (accelerometer, or (A PL - b x2)/m from pressures)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="PL_meas" valueReference="3" description="Measured load pressure PL, used in g of [M13]" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="yd" valueReference="4" description="External reference yd (used when reference.external) [M10]" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="yd_d" valueReference="5" description="External reference derivative yd&apos; [M10]" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="yd_dd" valueReference="6" description="External reference derivative yd&apos;&apos; (3.1)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="yd_ddd" valueReference="7" description="External reference derivative yd&apos;&apos;&apos; (3.1)" causality="input" variability="continuous">
      <Real unit="m/s3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="8" description="Valve command u [M13] (0 while a constraint is violated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="z1" valueReference="9" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="10" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z3" valueReference="11" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ka1" valueReference="12" description="Error barrier k_a1 = k_b1 - D1 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="ka2" valueReference="13" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ka3" valueReference="14" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="kb1" valueReference="15" description="State constraint k_b1 on |x1| [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="kb2" valueReference="16" description="State constraint k_b2 on |x2| [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="kb3" valueReference="17" description="State constraint k_b3 on |x3| [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha1" valueReference="18" description="Virtual control alpha1 [M10]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha2" valueReference="19" description="Virtual control alpha2 [M11]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f1_hat" valueReference="20" description="Network estimate W1^T Phi1 of f1 [M6], [M13]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f2_hat" valueReference="21" description="Network estimate W2^T Phi2 of f2 [M6], [M13]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="f3_hat" valueReference="22" description="Network estimate W3^T Phi3 of f3 [M6], [M13]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="barrier_usage" valueReference="23" description="max_i |z_i|/k_ai: below 1 while every error constraint holds (model.md 5)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="constraints_ok" valueReference="24" description="true while |z_i| &lt; k_ai for i = 1..3 (model.md 5)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="reference.external" valueReference="25" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="reference.Ad" valueReference="26" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="reference.wd" valueReference="27" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c1" valueReference="28" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="10" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c2" valueReference="29" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c3" valueReference="30" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1e-6" max="100000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a1" valueReference="31" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10" max="10" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a2" valueReference="32" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100" max="100" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a3" valueReference="33" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-100000" max="100000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.w" valueReference="34" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D1" valueReference="35" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.016"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D2" valueReference="36" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="0.026"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D3" valueReference="37" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma1" valueReference="38" description="Constant gain gamma1 of beta1 = gamma1 + gbar1 (20), [M10]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma2" valueReference="39" description="Constant gain gamma2 (20), [M11]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma3" valueReference="40" description="Constant gain gamma3 (20), [M13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta1" valueReference="41" description="delta1 of gbar1 = sqrt(r1^2 + delta1) (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta2" valueReference="42" description="delta2 of gbar2 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta3" valueReference="43" description="delta3 of gbar3 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta1" valueReference="44" description="Adaptation gain Theta1 of W1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta2" valueReference="45" description="Adaptation gain Theta2 of W2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta3" valueReference="46" description="Adaptation gain Theta3 of W3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma1" valueReference="47" description="sigma-modification sigma1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma2" valueReference="48" description="sigma-modification sigma2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma3" valueReference="49" description="sigma-modification sigma3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M1" valueReference="50" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M2" valueReference="51" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.mf3" valueReference="52" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W1_start" valueReference="53" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="7996.8"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W2_start" valueReference="54" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W3_start" valueReference="55" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="net.gaussian" valueReference="56" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid1" valueReference="57" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid2" valueReference="58" description="Gaussian centres along X2 = x2/net.scale_x2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid3" valueReference="59" description="Gaussian centres along X3 = x3/net.scale_x3" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x1" valueReference="60" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x2" valueReference="61" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x3" valueReference="62" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.span" valueReference="63" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.width" valueReference="64" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.normalized" valueReference="65" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi1" valueReference="66" description="Basis amplitude of network 1: Phi1 = Phi1 phi(X) (paper: constant 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi2" valueReference="67" description="Basis amplitude of network 2 (paper: 0.4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi3" valueReference="68" description="Basis amplitude of network 3 (paper: 0.06)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="command.u_max" valueReference="69" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="g.Ps" valueReference="70" description="Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="g.floor" valueReference="71" description="Lower bound of the pressure drop in g as a fraction of Ps (keeps g &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="72" description="Internal fixed RK4 step of the weight integration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W1[1]" valueReference="73" description="Continuous state: weight 1 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W2[1]" valueReference="329" description="Continuous state: weight 1 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W3[1]" valueReference="585" description="Continuous state: weight 1 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W1[1])" valueReference="841" description="Time derivative of weights.W1[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W2[1])" valueReference="1097" description="Time derivative of weights.W2[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="75"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W3[1])" valueReference="1353" description="Time derivative of weights.W3[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="76"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8 74 75 76"/>
      <Unknown index="10" dependencies="1 5"/>
      <Unknown index="11" dependencies="1 2 5 6"/>
      <Unknown index="12" dependencies="1 2 3 5 6 7"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies="1 5 6"/>
      <Unknown index="20" dependencies="1 2 5 6 7"/>
      <Unknown index="21" dependencies="1 2 3 74 75 76"/>
      <Unknown index="22" dependencies="1 2 3 74 75 76"/>
      <Unknown index="23" dependencies="1 2 3 74 75 76"/>
      <Unknown index="24" dependencies="1 2 3 5 6 7"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 74 75 76"/>
    </Outputs>
    <Derivatives>
      <Unknown index="77" dependencies="1 2 3 5 6 7 74"/>
      <Unknown index="78" dependencies="1 2 3 5 6 7 75"/>
      <Unknown index="79"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
