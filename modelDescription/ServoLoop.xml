<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ServoLoop" guid="{c00722b0-5cc8-ae2a-7a70-74c001001001}" description="Hydraulic servo (two-chamber plant) under the adaptive RBF-NN TVBLF controller, coupled inside one FMU (physical preset, model.md 4.2)" author="servo-fmu contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="servo-fmu build-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="28">
  <ModelExchange modelIdentifier="ServoLoop" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ServoLoop" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="F_load" valueReference="0" description="External load force on the rod, added to the constant load d [M1]" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="yd" valueReference="1" description="Reference yd [M7]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="2" description="Position x1 [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="3" description="Velocity x2 [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="4" description="Acceleration x3 as measured by the controller [M6]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="z1" valueReference="5" description="Tracking error z1 = x1 - yd [M10]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="6" description="Error z2 = x2 - alpha1 [M11]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z3" valueReference="7" description="Error z3 = x3 - alpha2 [M12]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ka1" valueReference="8" description="Error barrier k_a1 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ka2" valueReference="9" description="Error barrier k_a2 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ka3" valueReference="10" description="Error barrier k_a3 [M9]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="kb1" valueReference="11" description="State constraint k_b1 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="kb2" valueReference="12" description="State constraint k_b2 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="kb3" valueReference="13" description="State constraint k_b3 [M8]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="14" description="Valve command u [M13]" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="W1" valueReference="15" description="Weight W1 of network 1, or its norm for multi-node networks [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="W2" valueReference="16" description="Weight W2 of network 2, or its norm [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="W3" valueReference="17" description="Weight W3 of network 3, or its norm [M14]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="PL" valueReference="18" description="Load pressure PL [M4]" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="P1" valueReference="19" description="Chamber 1 pressure P1 [M5]" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="P2" valueReference="20" description="Chamber 2 pressure P2 [M5]" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="barrier_usage" valueReference="21" description="max_i |z_i|/k_ai (model.md 5)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="constraints_ok" valueReference="22" description="true while |x_i| &lt; k_bi and |z_i| &lt; k_ai for i = 1..3" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="plant.lumped" valueReference="23" description="false: two-chamber pressures P1, P2 [M5] with the four-edge valve [M2]; true: lumped load pressure PL [M4] with the load-flow valve [M3]" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="load.m" valueReference="24" description="Moving mass m [M1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="load.b" valueReference="25" description="Viscous friction coefficient b (the paper&apos;s rho) [M1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1e7" start="80"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.A" valueReference="26" description="Piston area A [M1], [M5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-6" max="1" start="2e-4"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V01" valueReference="27" description="Dead volume of chamber 1 at x = 0, V1 = V01 + A x [M5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-9" max="1" start="4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.V02" valueReference="28" description="Dead volume of chamber 2 at x = 0, V2 = V02 - A x [M5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-9" max="1" start="4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.Cm" valueReference="29" description="Internal leakage coefficient Cm [M4], [M5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m5/(N.s)" min="0" max="1e-10" start="1e-12"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder.stroke" valueReference="30" description="Half stroke: |x| must stay below it and keep V1, V2 &gt; 0 (model.md 1.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-4" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="oil.Bv" valueReference="31" description="Effective bulk modulus Bv [M4], [M5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="1e7" max="1e10" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="supply.Ps" valueReference="32" description="Supply pressure Ps [M2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="supply.Pr" valueReference="33" description="Return (tank) pressure Pr [M2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="valve.Kf" valueReference="34" description="Valve flow gain Kf = kf ks [M2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.V.Pa0.5)" min="1e-13" max="1e-5" start="1.2e-8"/>
    </ScalarVariable>
    <ScalarVariable name="valve.u_max" valueReference="35" description="Command saturation |u| &lt;= u_max (model.md 1.2); 0 = no saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="valve.tau" valueReference="36" description="Spool time constant tau_v of the first-order spool lag (model.md 1.2); 0 = static spool" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="37" description="Initial piston position x(0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_start" valueReference="38" description="Initial piston velocity x&apos;(0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1_start" valueReference="39" description="Initial chamber 1 pressure P1(0) (lumped: PL(0) = P1(0) - P2(0))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    </ScalarVariable>
    <ScalarVariable name="P2_start" valueReference="40" description="Initial chamber 2 pressure P2(0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1e9" start="3500000"/>
    </ScalarVariable>
    <ScalarVariable name="reference.external" valueReference="41" description="false: built-in reference yd [M7]; true: yd and its derivatives from the inputs yd, yd_d, yd_dd, yd_ddd" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="reference.Ad" valueReference="42" description="Amplitude Ad of the built-in reference yd = Ad atan(sin(wd t))(1 - e^-t) [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="reference.wd" valueReference="43" description="Frequency wd of the built-in reference [M7]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="1.2566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c1" valueReference="44" description="Centre c1 of the position constraint k_b1 = c1 + a1 sin(w_k t) [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="10" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c2" valueReference="45" description="Centre c2 of the velocity constraint k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-6" max="100" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.c3" valueReference="46" description="Centre c3 of the acceleration constraint k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1e-6" max="100000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a1" valueReference="47" description="Amplitude a1 of k_b1 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10" max="10" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a2" valueReference="48" description="Amplitude a2 of k_b2 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-100" max="100" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.a3" valueReference="49" description="Amplitude a3 of k_b3 [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="-100000" max="100000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.w" valueReference="50" description="Frequency w_k of the constraints [M8]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D1" valueReference="51" description="Offset D1 of the error barrier k_a1 = k_b1 - D1 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0.016"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D2" valueReference="52" description="Offset D2 of the error barrier k_a2 = k_b2 - D2 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="0.026"/>
    </ScalarVariable>
    <ScalarVariable name="constraint.D3" valueReference="53" description="Offset D3 of the error barrier k_a3 = k_b3 - D3 [M9]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma1" valueReference="54" description="Constant gain gamma1 of beta1 = gamma1 + gbar1 (20), [M10]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma2" valueReference="55" description="Constant gain gamma2 (20), [M11]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.gamma3" valueReference="56" description="Constant gain gamma3 (20), [M13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.001" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta1" valueReference="57" description="delta1 of gbar1 = sqrt(r1^2 + delta1) (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta2" valueReference="58" description="delta2 of gbar2 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="gain.delta3" valueReference="59" description="delta3 of gbar3 (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta1" valueReference="60" description="Adaptation gain Theta1 of W1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta2" valueReference="61" description="Adaptation gain Theta2 of W2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.Theta3" valueReference="62" description="Adaptation gain Theta3 of W3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1000000" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma1" valueReference="63" description="sigma-modification sigma1 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma2" valueReference="64" description="sigma-modification sigma2 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.sigma3" valueReference="65" description="sigma-modification sigma3 [M14]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M1" valueReference="66" description="Norm projection bound M of W1 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.M2" valueReference="67" description="Norm projection bound M of W2 (model.md 3.3); 0 = no projection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.mf3" valueReference="68" description="Floor m_f3 of every W3 component (model.md 3.3, Remark 4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W1_start" valueReference="69" description="Initial weight W1(0) of every node of network 1 (estimates f1 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="7996.8"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W2_start" valueReference="70" description="Initial weight W2(0) of every node of network 2 (estimates f2 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1e9" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="adapt.W3_start" valueReference="71" description="Initial weight W3(0) of every node of network 3 (estimates f3 of [M6])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1e9" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="net.gaussian" valueReference="72" description="false: one node with a constant basis value per network (the paper&apos;s); true: Gaussian RBF nodes on a grid (model.md 3.2)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid1" valueReference="73" description="Gaussian centres along X1 = x1/net.scale_x1 (nodes = grid1 grid2 grid3 &lt;= 256)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid2" valueReference="74" description="Gaussian centres along X2 = x2/net.scale_x2" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.grid3" valueReference="75" description="Gaussian centres along X3 = x3/net.scale_x3" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x1" valueReference="76" description="Normalisation of the network input X1 = x1/scale_x1; 0 removes x1 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x2" valueReference="77" description="Normalisation of X2 = x2/scale_x2; 0 removes x2 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.scale_x3" valueReference="78" description="Normalisation of X3 = x3/scale_x3; 0 removes x3 from X" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="net.span" valueReference="79" description="Centres spread over [-span, span] in each normalised input" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.width" valueReference="80" description="Gaussian width eta (normalised units) (12)-(13)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.normalized" valueReference="81" description="Normalise the Gaussians to a partition of unity" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi1" valueReference="82" description="Basis amplitude of network 1: Phi1 = Phi1 phi(X) (paper: constant 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi2" valueReference="83" description="Basis amplitude of network 2 (paper: 0.4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="net.Phi3" valueReference="84" description="Basis amplitude of network 3 (paper: 0.06)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="command.u_max" valueReference="85" description="Saturation of the controller&apos;s command |u| &lt;= u_max; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="g.Ps" valueReference="86" description="Supply pressure Ps the controller assumes in g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2) [M6], [M13]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000" max="1e9" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="g.floor" valueReference="87" description="Lower bound of the pressure drop in g as a fraction of Ps (keeps g &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.w_amp" valueReference="88" description="Amplitude of the flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" min="-0.01" max="0.01" start="2e-7"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="89" description="Internal fixed RK4 step of plant and weights (u held over each step, model.md 3.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="state.x" valueReference="90" description="Continuous state: piston position x [M1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.v" valueReference="91" description="Continuous state: piston velocity v [M1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="state.P1" valueReference="92" description="Continuous state: chamber pressure P1 [M5] (two-chamber), load pressure PL [M4] (plant.lumped = true)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.P2" valueReference="93" description="Continuous state: chamber pressure P2 [M5] (two-chamber); inactive (derivative 0) with plant.lumped = true" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.x_s" valueReference="94" description="Spool position x_s [V] (model.md 1.2): tau_v x_s&apos; = sat(u) - x_s; inactive (derivative 0) with valve.tau = 0" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W1[1]" valueReference="95" description="Continuous state: weight 1 of network 1 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W2[1]" valueReference="351" description="Continuous state: weight 1 of network 2 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="weights.W3[1]" valueReference="607" description="Continuous state: weight 1 of network 3 [M14]; inactive (derivative 0) for nodes beyond the network&apos;s node count net.grid1 net.grid2 net.grid3" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x)" valueReference="863" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v)" valueReference="864" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.P1)" valueReference="865" description="Time derivative of state.P1" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.P2)" valueReference="866" description="Time derivative of state.P2" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x_s)" valueReference="867" description="Time derivative of state.x_s" causality="local" variability="continuous" initial="calculated">
      <Real unit="V/s" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W1[1])" valueReference="868" description="Time derivative of weights.W1[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W2[1])" valueReference="1124" description="Time derivative of weights.W2[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="der(weights.W3[1])" valueReference="1380" description="Time derivative of weights.W3[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="98"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="3" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="4" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="5" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="6" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="7" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="8" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="9" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="10" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="11" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="12" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="13" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="14" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="15" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="16" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="17" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="18" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="19" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="20" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="21" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="22" dependencies="91 92 93 94 95 96 97 98"/>
      <Unknown index="23" dependencies="91 92 93 94 95 96 97 98"/>
    </Outputs>
    <Derivatives>
      <Unknown index="99" dependencies="92"/>
      <Unknown index="100" dependencies="1 92 93 94"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104" dependencies="91 92 93 94 96"/>
      <Unknown index="105" dependencies="91 92 93 94 97"/>
      <Unknown index="106"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
