//! HTML fragments for each FMU's `documentation/index.html`: what the model is and its
//! equations by model.md number. The exporter adds the variable table.

/// The plant's equations (model.md section 1), shared by `HydraulicServo` and `ServoLoop`.
macro_rules! plant_equations {
    () => {
        r#"
<h2>Plant equations (model.md section 1)</h2>
<p>Mechanics [M1]: <code>m x'' = A PL - b x' - d</code>, with <code>PL = P1 - P2</code> and the
external load force <code>d</code> (input <code>F_load</code>).</p>
<p>Valve [M2] (spool position proportional to the command, <code>Kf = kf ks</code>; the square root
of a negative pressure drop is 0):</p>
<pre>u &gt;= 0: Q1 = Kf u sqrt(Ps - P1),  Q2 = Kf u sqrt(P2 - Pr)
u &lt;  0: Q1 = Kf u sqrt(P1 - Pr),  Q2 = Kf u sqrt(Ps - P2)</pre>
<p>Two chambers [M5] (default), <code>V1 = V01 + A x</code>, <code>V2 = V02 - A x</code>:</p>
<pre>P1' = (Bv/V1) (-A x' - Cm PL + Q1 - w/2)
P2' = (Bv/V2) ( A x' + Cm PL - Q2 + w/2)</pre>
<p>Lumped load pressure [M4] (<code>plant.lumped = true</code>), <code>Ve = V01 + V02</code>, load flow [M3]:</p>
<pre>(Ve/(4 Bv)) PL' = -A x' - Cm PL - w + Q,   Q = Kf u sqrt((Ps - sgn(u) PL)/2)</pre>
<p>Optional command saturation <code>|u| &lt;= u_max</code> and first-order spool lag
<code>tau_v x_s' = u - x_s</code>. Pressures leaving [Pr, Ps] and chamber volumes near zero are
reported as warnings; a chamber volume reaching zero stops the step (stroke limit).</p>
"#
    };
}

/// The controller's equations (model.md sections 2-3), shared by `TvblfController`,
/// `ServoLoop` and `PaperExample`.
macro_rules! controller_equations {
    () => {
        r#"
<h2>Controller equations (model.md sections 2-3)</h2>
<p>Reference [M7]: <code>yd = Ad atan(sin(wd t)) (1 - e^-t)</code> (or external inputs
<code>yd, yd_d, yd_dd, yd_ddd</code>). Constraints [M8] <code>k_bi = c_i + a_i sin(w_k t)</code>,
error barriers [M9] <code>k_ai = k_bi - D_i</code>.</p>
<p>Gains (20): <code>r_i = k_ai'/k_ai</code>, <code>gbar_i = sqrt(r_i^2 + delta_i)</code>,
<code>beta_i = gamma_i + gbar_i</code>.</p>
<pre>[M10] z1 = x1 - yd,      alpha1 = -beta1 z1 + yd'
[M11] z2 = x2 - alpha1,  alpha2 = -beta2 z2 + alpha1' - rho12 z1,  rho12 = (ka2^2 - z2^2)/(ka1^2 - z1^2)
[M12] z3 = x3 - alpha2
[M13] u = N/(W3^T Phi3 g),
      N = -beta3 z3 + W1^T Phi1 x2 + W2^T Phi2 + alpha2' - rho23 z2 - z3/(2 (ka3^2 - z3^2))</pre>
<p>alpha1', alpha2' are exact (model.md 3.1). <code>g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2)</code>
from the measured load pressure; sgn(u) = sgn(N).</p>
<p>Adaptive laws [M14] with <code>s3 = z3/(ka3^2 - z3^2)</code>:</p>
<pre>W1' = -Theta1 (Phi1 x2 s3 + sigma1 W1)
W2' = -Theta2 (Phi2 s3 + sigma2 W2)
W3' =  Theta3 (Phi3 s3 g u - sigma3 W3),  W3j &gt;= m_f3</pre>
<p>Networks (3.2): one node with a constant basis (the paper's), or Gaussian nodes
<code>exp(-||X - mu_j||^2/eta^2)</code> on a grid over the normalised measured states.</p>
"#
    };
}

/// `HydraulicServo`.
pub const HYDRAULIC_SERVO: &str = concat!(
    plant_equations!(),
    r#"<h2>Co-simulation</h2>
<p>Inputs are held over each communication step; the FMU integrates with fixed RK4 steps of
<code>solver.step</code> (plus a shorter last one). Outputs are computed at the end of the step, so
no output depends directly on an input.</p>
<p>The flow modelling error is <code>w = disturbance.w_amp (sin t + 2) + Q_error</code>: the built-in
part (default 2e-7 m3/s, as in ServoLoop) follows the time within the step, the input
<code>Q_error</code> is held and adds to it. Defaults: the split preset of model.md 4.3 (the physical
plant of 4.2).</p>
"#
);

/// `TvblfController`.
pub const TVBLF_CONTROLLER: &str = concat!(
    controller_equations!(),
    r#"<h2>Co-simulation</h2>
<p><code>u</code> is a direct-feedthrough output, recomputed from new inputs on the next read.
<code>fmi2DoStep</code> integrates the weights with the inputs and <code>u</code> held (zero-order hold,
model.md 3.3). If an error reaches its barrier (<code>|z_i| &gt;= k_ai</code>) the step returns
<code>fmi2Discard</code>, the FMU reports itself terminated, and the log names t, i, z_i and k_ai and
says whether the measurements had changed within the step (a step too coarse, or a plant driven
faster than the barrier allows) or had been frozen (no plant connected).</p>
<p>Defaults: the split preset of model.md 4.3 (the physical preset with <code>constraint.c3</code> =
3.0 and <code>gain.gamma1</code> = 100), which keeps every constraint with a plant under a Jacobi
master (one step of loop lag) at communication steps from 1e-4 s to 6e-3 s.</p>
"#
);

/// `ServoLoop`.
pub const SERVO_LOOP: &str = concat!(
    r#"
<h2>What it is</h2>
<p>The two-chamber plant (model.md [M1], [M2], [M5]) and the TVBLF controller ([M7]-[M14]) coupled
inside one FMU, with the physical preset of model.md 4.2 (SI units, Ps = 7 MPa, m = 40 kg,
A = 2 cm^2). At every internal step the controller evaluates u = [M13] from the plant state; u is
held while RK4 integrates the plant and the weights together (model.md 3.3).</p>
<p>Outputs carry the paper's symbols (yd, x1..x3, z1..z3, ka, kb, u, W1..W3) so results read like
its figures. A barrier crossing stops the simulation with <code>fmi2Discard</code> and a message.</p>
"#,
    plant_equations!(),
    controller_equations!()
);

/// `PaperExample`.
pub const PAPER_EXAMPLE: &str = concat!(
    r#"
<h2>What it is</h2>
<p>The paper's simulation example as it can actually run (model.md 4.1): the third-order state
form [M6] with f1, f3 and the PL and w coefficients of f2 from Table 1 (corrected), d = 0,
w = sin t + 2, constant g = sqrt(Ps/2), states in mm, mm/s, mm/s^2; controller gains
gamma = (10, 3, 6), delta = (0.8, 0.7, 0.6), Theta = (3, 2, 2), sigma = (2, 0.3, 0.5),
constant bases (0.2, 0.4, 0.06), W(0) = (-100, 20, 10), m_f3 = 3, D_i = 0; RK4 at 1 ms.</p>
<pre>[M6] x3' = -f1 x2 - f2 + f3 g u
     f1 = 4 A^2 Bv/(m Ve) - b^2/m^2,  f3 = 4 A Bv Kf/(m Ve)
     f2 = 4 A Bv Cm PL/(m Ve) + 4 A Bv w/(m Ve) + b A PL/m^2 - (b/m^2) d + d'/m</pre>
<p>Constraints [M8]: k_b = (40 + 2 sin 5t, 60 + 2 sin 5t, 150 + 4 sin 5t); reference [M7]
yd = 40 atan(sin(0.4 pi t))(1 - e^-t).</p>
"#,
    controller_equations!()
);
