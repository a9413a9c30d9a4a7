//! HTML fragments for each FMU's `documentation/index.html`: what the model is, its
//! equations by model.md number, and its own events. The exporter adds the variable table.
//!
//! Two markers are the exporter's to expand, so that the equations have one source,
//! docs/model.md: a paragraph `[[M2 M5]]` becomes those display equations (typeset from
//! model.md's equation blocks), and `$...$` an inline formula in model.md's notation. A
//! section `<h2>Events</h2>` (up to the next `<h2>` or the end) is placed in the page's
//! Model Exchange part.

/// The plant's equations (model.md section 1), shared by `HydraulicServo` and `ServoLoop`.
macro_rules! plant_equations {
    () => {
        r#"
<h2>Plant equations (model.md section 1)</h2>
<p>Mechanics, with the load pressure $PL = P1 - P2$ and the external load force $d$ (input
<code>F_load</code>):</p>
[[M1]]
<p>Valve (spool position proportional to the command, $Kf = kf ks$; the square root of a negative
pressure drop is 0):</p>
[[M2]]
<p>Two chambers (default), $V1 = V01 + A x$, $V2 = V02 - A x$:</p>
[[M5]]
<p>Lumped load pressure (<code>plant.lumped = true</code>), $Ve = V01 + V02$, with the load flow:</p>
[[M4 M3]]
<p>Optional command saturation $|u| <= u_max$ and first-order spool lag $tau_v x_s' = u - x_s$.
Pressures leaving [Pr, Ps] and chamber volumes near zero are reported as warnings; a chamber
volume reaching zero stops the step (stroke limit).</p>
"#
    };
}

/// The controller's equations (model.md sections 2-3), shared by `TvblfController`,
/// `ServoLoop` and `PaperExample`.
macro_rules! controller_equations {
    () => {
        r#"
<h2>Controller equations (model.md sections 2-3)</h2>
<p>Reference (or external inputs <code>yd, yd_d, yd_dd, yd_ddd</code>), constraints and error
barriers:</p>
[[M7 M8 M9]]
<p>Gains (20): $r_i = k_ai'/k_ai$, $gbar_i = sqrt(r_i^2 + delta_i)$, $beta_i = gamma_i + gbar_i$.
Errors, virtual controls and the control law:</p>
[[M10 M11 M12 M13]]
<p>alpha1', alpha2' are exact (model.md 3.1). $g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2)$
from the measured load pressure; $sgn(u) = sgn(N)$.</p>
<p>Adaptive laws with $s3 = z3/(k_a3^2 - z3^2)$, $W' = tau$ and the floor $W3j >= m_f3$:</p>
[[M14]]
<p>Networks (3.2): one node with a constant basis (the paper's), or Gaussian nodes
$exp(-||X - mu_j||^2/eta^2)$ on a grid over the normalised measured states.</p>
"#
    };
}

/// The plant's events (its event indicators in Model Exchange).
macro_rules! plant_events {
    () => {
        r#"<p>The plant's event indicators mark where its equations change branch: the valve
opening crossing 0 (the flow law of [M2], [M3] changes side), a metering edge losing its pressure
drop (the zero-drop rule of [M2]), the command reaching &plusmn;<code>valve.u_max</code>
(saturation, model.md 1.2), and a chamber volume V1 or V2 reaching 0 (the stroke end). At an event
the plant has no discrete state to update (<code>valuesOfContinuousStatesChanged</code> stays
false); a chamber volume at or below zero ends the simulation (<code>terminateSimulation =
true</code>, the stroke limit logged with the time, the chamber and its volume). Pressures leaving
[Pr, Ps] are logged as warnings.</p>
"#
    };
}

/// The controller's events (its event indicators in Model Exchange).
macro_rules! controller_events {
    () => {
        r#"<p>The controller's event indicators: the W3 floor of the adaptive law (3.3), the six
barrier margins $k_ai - z_i$ and $k_ai + z_i$, the sign of N of [M13] (g and the valve change
branch), the floor of the pressure-dependent g (model.md 4.2), the command saturation
&plusmn;<code>command.u_max</code> and the norm projections of W1, W2 (3.3). At an event the
weights W3j are clamped to the floor m_f3 (<code>valuesOfContinuousStatesChanged</code> then is
true). A barrier margin within 1e-6 k_ai of zero ends the simulation: <code>terminateSimulation =
true</code>, with the reason logged (the message Co-Simulation logs with its Discard). Between the
crossing and its location by the solver (trial points beyond a barrier) the controller is frozen:
u = 0 and W' = 0.</p>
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
<p>The flow modelling error is $w = w_amp (sin t + 2) + Q_error$ (<code>disturbance.w_amp</code>):
the built-in part (default 2e-7 m3/s, as in ServoLoop) follows the time within the step, the input
<code>Q_error</code> is held and adds to it. Defaults: the split preset of model.md 4.3 (the physical
plant of 4.2).</p>
<h2>Events</h2>
"#,
    plant_events!()
);

/// `TvblfController`.
pub const TVBLF_CONTROLLER: &str = concat!(
    controller_equations!(),
    r#"<h2>Co-simulation</h2>
<p><code>u</code> is a direct-feedthrough output, recomputed from new inputs on the next read.
A step integrates the weights with the inputs and <code>u</code> held (zero-order hold, model.md
3.3). If an error reaches its barrier ($|z_i| >= k_ai$) the step returns Discard, the FMU reports
itself terminated, and the log names t, i, z_i and k_ai and says whether the measurements had
changed within the step (a step too coarse, or a plant driven faster than the barrier allows) or
had been frozen (no plant connected).</p>
<p>Defaults: the split preset of model.md 4.3 (the physical preset with <code>constraint.c3</code> =
3.0 and <code>gain.gamma1</code> = 100), which keeps every constraint with a plant under a Jacobi
master (one step of loop lag) at communication steps from 1e-4 s to 6e-3 s.</p>
<h2>Events</h2>
"#,
    controller_events!()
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
its figures. A barrier crossing stops the simulation with Discard and a message.</p>
"#,
    plant_equations!(),
    controller_equations!(),
    "<h2>Events</h2>\n",
    plant_events!(),
    controller_events!()
);

/// `PaperExample`.
pub const PAPER_EXAMPLE: &str = concat!(
    r#"
<h2>What it is</h2>
<p>The paper's simulation example as it can actually run (model.md 4.1): the third-order state
form with f1, f3 and the PL and w coefficients of f2 from Table 1 (corrected), d = 0,
$w = sin t + 2$, constant $g = sqrt(Ps/2)$, states in mm, mm/s, mm/s^2; controller gains
gamma = (10, 3, 6), delta = (0.8, 0.7, 0.6), Theta = (3, 2, 2), sigma = (2, 0.3, 0.5),
constant bases (0.2, 0.4, 0.06), W(0) = (-100, 20, 10), m_f3 = 3, D_i = 0; RK4 at 1 ms.</p>
[[M6]]
<p>Constraints [M8]: k_b = (40 + 2 sin 5t, 60 + 2 sin 5t, 150 + 4 sin 5t); reference [M7]
$yd = 40 atan(sin(0.4 pi t))(1 - e^{-t})$.</p>
"#,
    controller_equations!(),
    r#"<h2>Events</h2>
<p>The plant is the state-space form [M6]: its event indicators are the valve opening and the
command saturation (the pressure and volume indicators are constant 1); it has no stroke end.</p>
"#,
    controller_events!()
);
