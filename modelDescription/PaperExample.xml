<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PaperExample" guid="{ce54ae2d-4985-f90a-64a1-a5d001001001}" description="The paper&apos;s simulation example as model.md 4.1 defines it: state-space plant [M6] under the adaptive RBF-NN TVBLF controller, in mm" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="28">
  <ModelExchange modelIdentifier="PaperExample" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="PaperExample" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="yd" valueReference="0" description="Reference yd [M7]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="1" description="Position x1 [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="2" description="Velocity x2 [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="3" description="Acceleration x3 as measured by the controller [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s2"/>
    </ScalarVariable>
    <ScalarVariable name="z1" valueReference="4" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="5" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="z3" valueReference="6" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ka1" valueReference="7" description="Error barrier k_a1 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="ka2" valueReference="8" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="ka3" valueReference="9" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s2"/>
    </ScalarVariable>
    <ScalarVariable name="kb1" valueReference="10" description="State constraint k_b1 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="kb2" valueReference="11" description="State constraint k_b2 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="kb3" valueReference="12" description="State constraint k_b3 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="mm/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="13" description="Valve command u [M13]" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="W1" valueReference="14" description="Weight W1 of network 1, or its norm for multi-node networks [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="W2" valueReference="15" description="Weight W2 of network 2, or its norm [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="W3" valueReference="16" description="Weight W3 of network 3, or its norm [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="PL" valueReference="17" description="Load pressure PL [M4]" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="barrier_usage" valueReference="18" description="max_i |z_i|/k_ai (model.md 5)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="constraints_ok" valueReference="19" description="true while |x_i| &lt; k_bi and |z_i| &lt; k_ai for i = 1..3" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="reference.external" valueReference="20" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="reference.Ad" valueReference="21" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000" max="10000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="reference.wd" valueReference="22" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c1" valueReference="23" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="0.001" max="10000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c2" valueReference="24" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s" min="0.001" max="100000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c3" valueReference="25" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s2" min="0.001" max="1e8" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a1" valueReference="26" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="-10000" max="10000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a2" valueReference="27" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s" min="-100000" max="100000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a3" valueReference="28" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s2" min="-1e8" max="1e8" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.w" valueReference="29" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D1" valueReference="30" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D2" valueReference="31" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D3" valueReference="32" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s2" min="0" max="1e8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma1" valueReference="33" description="Constant gain gamma1 of beta1 = gamma1 + gbar1 (20), [M10]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma2" valueReference="34" description="Constant gain gamma2 (20), [M11]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma3" valueReference="35" description="Constant gain gamma3 (20), [M13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta1" valueReference="36" description="delta1 of gbar1 = sqrt(r1^2 + delta1) (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta2" valueReference="37" description="delta2 of gbar2 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta3" valueReference="38" description="delta3 of gbar3 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta1" valueReference="39" description="Adaptation gain Theta1 of W1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta2" valueReference="40" description="Adaptation gain Theta2 of W2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta3" valueReference="41" description="Adaptation gain Theta3 of W3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma1" valueReference="42" description="sigma-modification sigma1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma2" valueReference="43" description="sigma-modification sigma2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma3" valueReference="44" description="sigma-modification sigma3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M1" valueReference="45" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M2" valueReference="46" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.mf3" valueReference="47" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W1_start" valueReference="48" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="-100"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W2_start" valueReference="49" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W3_start" valueReference="50" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="net.gaussian" valueReference="51" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid1" valueReference="52" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid2" valueReference="53" description="Gaussian centres along X2 = x2/net.scale_x2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid3" valueReference="54" description="Gaussian centres along X3 = x3/net.scale_x3" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x1" valueReference="55" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x2" valueReference="56" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x3" valueReference="57" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="mm/s2" min="0" max="1e8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.span" valueReference="58" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.width" valueReference="59" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.normalized" valueReference="60" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi1" valueReference="61" description="Basis amplitude of network 1: Phi1 = Phi1 phi(X) (paper: constant 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi2" valueReference="62" description="Basis amplitude of network 2 (paper: 0.4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi3" valueReference="63" description="Basis amplitude of network 3 (paper: 0.06)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="command.u_max" valueReference="64" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.w_amp" valueReference="65" description="Amplitude of the flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" min="-1000" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="66" description="Internal fixed RK4 step of plant and weights (u held over each step, model.md 3.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.x1" valueReference="67" description="Continuous state: position x1 [M6] (mm)" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.x2" valueReference="68" description="Continuous state: velocity x2 [M6] (mm/s)" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm/s" nominal="10"/>
    </ScalarVariable>
    <ScalarVariable name="state.x3" valueReference="69" description="Continuous state: acceleration x3 [M6] (mm/s2)" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm/s2" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="state.unused" valueReference="70" description="Unused slot of the plant state (the state-space form [M6] has three states): inactive, derivative 0" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.x_s" valueReference="71" description="Spool position x_s [V] (model.md 1.2): tau_v x_s&apos; = sat(u) - x_s; inactive (derivative 0) with valve.tau = 0" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W1[1]" valueReference="72" description="Continuous state: weight 1 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W2[1]" valueReference="328" description="Continuous state: weight 1 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W3[1]" valueReference="584" description="Continuous state: weight 1 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x1)" valueReference="840" description="Time derivative of state.x1" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm/s" derivative="68"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x2)" valueReference="841" description="Time derivative of state.x2" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm/s2" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x3)" valueReference="842" description="Time derivative of state.x3" causality="local" variability="continuous" initial="calculated">
      <Real unit="mm/s3" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.unused)" valueReference="843" description="Time derivative of state.unused" causality="local" variability="continuous" initial="calculated">
      <Real derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x_s)" valueReference="844" description="Time derivative of state.x_s" causality="local" variability="continuous" initial="calculated">
      <Real unit="V/s" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W1[1])" valueReference="845" description="Time derivative of weights.W1[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W2[1])" valueReference="1101" description="Time derivative of weights.W2[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W3[1])" valueReference="1357" description="Time derivative of weights.W3[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="75"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="2" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="3" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="4" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="5" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="6" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="7" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="8" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="9" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="10" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="11" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="12" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="13" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="14" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="15" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="16" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="17" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="18" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="19" dependencies="68 69 70 71 72 73 74 75"/>
      <Unknown index="20" dependencies="68 69 70 71 72 73 74 75"/>
    </Outputs>
    <Derivatives>
      <Unknown index="76" dependencies="69"/>
      <Unknown index="77" dependencies="70"/>
      <Unknown index="78"/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies="68 69 70 73"/>
      <Unknown index="82" dependencies="68 69 70 74"/>
      <Unknown index="83"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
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
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
