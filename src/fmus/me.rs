//! FMI 2.0 Model Exchange hooks of the four FMUs ([`ModelExchange`]): continuous states,
//! derivatives from the models' own right-hand sides, event indicators and event rules.
//!
//! # State vectors (fixed for every parameter setting)
//!
//! | FMU | states |
//! |---|---|
//! | `HydraulicServo` | the plant's 5: x, v, P1 (lumped: PL), P2 (lumped: unused), spool x_s |
//! | `TvblfController` | the weights W1[1..256], W2[1..256], W3[1..256] ([M14]) |
//! | `ServoLoop` | the plant's 5, then the 768 weights |
//! | `PaperExample` | x1, x2, x3 ([M6] in mm), unused, spool x_s, then the 768 weights |
//!
//! Inactive states (P2 of the lumped plant, the unused slot of [M6], the spool without
//! lag, the weights of nodes beyond the network's node count) have derivative 0.
//!
//! # Right-hand sides
//! The plant's derivatives are [`crate::plant::PlantCoeffs::rhs`], the weights'
//! [`crate::controller::ControllerParams::weight_rhs`] — the functions the Co-Simulation
//! RK4 integrates. The difference: u = [M13] is evaluated at the current (t, states,
//! inputs), it follows the states continuously (no zero-order hold, model.md 3.3), and the
//! adaptive law sees that u. The W3 floor (3.3) is the law's own rule W3j' = 0 when
//! W3j <= m_f3 and tau3j < 0, plus a clamp at events. Beyond a barrier (|z_i| >= k_ai,
//! only at a solver's trial points before it has located the event) the controller is
//! frozen: u = 0 and W' = 0.
//!
//! # Event indicators
//! See [`PLANT_INDICATORS`] and [`CONTROLLER_INDICATORS`] (a loop has the plant's, then the
//! controller's). At an event, a barrier margin k_ai -/+ z_i within 1e-6 k_ai of zero or a
//! chamber volume <= 0 ends the simulation with the message Co-Simulation logs with its
//! Discard.

use super::loops::{LoopFmu, PaperKind, ServoLoopKind};
use super::{HydraulicServo, TvblfController};
use crate::closed_loop::Sample;
use crate::controller::{
    ControlOutput, ControllerParams, GMode, Measurement, Reference, ReferenceMode, Weights,
    MAX_NODES,
};
use crate::dual::{Dual, Real};
use crate::model::{Known, MeKind, MeVariable, Model, ModelError, ModelExchange, StepResult};
use crate::plant::{PlantCoeffs, PlantInputs, PlantOutputs, PlantParams, PlantState, PlantVariant};
use crate::variables::{Causality, Initial, VarMeta, Variability};
use nalgebra::SVector;
use std::sync::OnceLock;

/// Number of plant states.
pub const PLANT_STATES: usize = 5;
/// Number of weight states (three networks of at most [`MAX_NODES`] nodes).
pub const WEIGHT_STATES: usize = 3 * MAX_NODES;

/// The plant's event indicators (all dimensionless; an inactive one is constant 1).
pub const PLANT_INDICATORS: [&str; 9] = [
    "valve opening (x_s with spool lag, else sat(u)): the flow law changes branch at 0 [M2], [M3]",
    "(Ps - P1)/Ps: metering edge P->A loses its pressure drop (two-chamber [M2]; lumped: (Ps - Pr - PL)/Ps [M3]; state space: 1)",
    "(P2 - Pr)/Ps: metering edge B->T (two-chamber [M2]; lumped: (Ps - Pr + PL)/Ps [M3]; state space: 1)",
    "(P1 - Pr)/Ps: metering edge A->T (two-chamber [M2]; otherwise 1)",
    "(Ps - P2)/Ps: metering edge P->B (two-chamber [M2]; otherwise 1)",
    "V1/V01: chamber 1 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)",
    "V2/V02: chamber 2 volume, the stroke end at 0 ends the simulation (two-chamber [M5]; otherwise 1)",
    "(u_max - u)/u_max: upper command saturation (model.md 1.2; 1 without saturation)",
    "(u_max + u)/u_max: lower command saturation (model.md 1.2; 1 without saturation)",
];

/// The controller's event indicators (dimensionless; an inactive one is constant 1).
pub const CONTROLLER_INDICATORS: [&str; 13] = [
    "min_j (W3j - m_f3)/m_f3: the W3 floor of the adaptive law (3.3)",
    "(k_a1 - z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)",
    "(k_a1 + z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)",
    "(k_a2 - z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)",
    "(k_a2 + z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)",
    "(k_a3 - z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)",
    "(k_a3 + z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)",
    "u before saturation (sign of N of [M13]): g of [M6] and the valve change branch",
    "(Ps - sgn(u) PL - floor Ps)/Ps: the floor of the pressure-dependent g (model.md 4.2; constant g: 1)",
    "(u_max - u)/u_max before saturation: upper command saturation (1 without)",
    "(u_max + u)/u_max before saturation: lower command saturation (1 without)",
    "(M1 - ||W1||)/M1: norm projection of W1 (3.3; 1 without projection)",
    "(M2 - ||W2||)/M2: norm projection of W2 (3.3; 1 without projection)",
];

/// Relative distance to a barrier at which an event ends the simulation (the solver locates
/// the crossing of k_ai -/+ z_i only to its root tolerance).
pub const BARRIER_EVENT_MARGIN: f64 = 1e-6;

// ----- variable rows ----------------------------------------------------------------------

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

fn local(name: &'static str, description: &'static str, unit: Option<&'static str>) -> VarMeta {
    VarMeta {
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        unit,
        ..VarMeta::new(name, description)
    }
}

/// One state: name, description, unit, derivative unit, nominal.
struct StateSpec {
    name: &'static str,
    description: &'static str,
    unit: Option<&'static str>,
    der_unit: Option<&'static str>,
    nominal: f64,
}

fn rows(specs: Vec<StateSpec>) -> Vec<MeVariable> {
    let mut v = Vec::with_capacity(2 * specs.len());
    for (index, s) in specs.iter().enumerate() {
        v.push(MeVariable {
            meta: local(s.name, s.description, s.unit),
            kind: MeKind::State {
                index,
                nominal: s.nominal,
            },
        });
    }
    for (index, s) in specs.iter().enumerate() {
        v.push(MeVariable {
            meta: local(
                leak(format!("der({})", s.name)),
                leak(format!("Time derivative of {}", s.name)),
                s.der_unit,
            ),
            kind: MeKind::Derivative { index },
        });
    }
    v
}

/// Units of the plant states: SI (m, m/s, Pa) or the state-space form in mm.
#[derive(Clone, Copy, PartialEq)]
enum PlantUnits {
    Si,
    PaperMm,
}

fn plant_specs(u: PlantUnits) -> Vec<StateSpec> {
    let spool = StateSpec {
        name: "state.x_s",
        description: "Spool position x_s [V] (model.md 1.2): tau_v x_s' = sat(u) - x_s; \
                      inactive (derivative 0) with valve.tau = 0",
        unit: Some("V"),
        der_unit: Some("V/s"),
        nominal: 0.1,
    };
    match u {
        PlantUnits::Si => vec![
            StateSpec {
                name: "state.x",
                description: "Continuous state: piston position x [M1]",
                unit: Some("m"),
                der_unit: Some("m/s"),
                nominal: 1e-3,
            },
            StateSpec {
                name: "state.v",
                description: "Continuous state: piston velocity v [M1]",
                unit: Some("m/s"),
                der_unit: Some("m/s2"),
                nominal: 1e-2,
            },
            StateSpec {
                name: "state.P1",
                description: "Continuous state: chamber pressure P1 [M5] (two-chamber), \
                              load pressure PL [M4] (plant.lumped = true)",
                unit: Some("Pa"),
                der_unit: Some("Pa/s"),
                nominal: 1e6,
            },
            StateSpec {
                name: "state.P2",
                description: "Continuous state: chamber pressure P2 [M5] (two-chamber); \
                              inactive (derivative 0) with plant.lumped = true",
                unit: Some("Pa"),
                der_unit: Some("Pa/s"),
                nominal: 1e6,
            },
            spool,
        ],
        PlantUnits::PaperMm => vec![
            StateSpec {
                name: "state.x1",
                description: "Continuous state: position x1 [M6] (mm)",
                unit: Some("mm"),
                der_unit: Some("mm/s"),
                nominal: 1.0,
            },
            StateSpec {
                name: "state.x2",
                description: "Continuous state: velocity x2 [M6] (mm/s)",
                unit: Some("mm/s"),
                der_unit: Some("mm/s2"),
                nominal: 10.0,
            },
            StateSpec {
                name: "state.x3",
                description: "Continuous state: acceleration x3 [M6] (mm/s2)",
                unit: Some("mm/s2"),
                der_unit: Some("mm/s3"),
                nominal: 100.0,
            },
            StateSpec {
                name: "state.unused",
                description: "Unused slot of the plant state (the state-space form [M6] has \
                              three states): inactive, derivative 0",
                unit: None,
                der_unit: None,
                nominal: 1.0,
            },
            StateSpec {
                nominal: 1.0,
                ..spool
            },
        ],
    }
}

fn weight_specs() -> Vec<StateSpec> {
    let mut v = Vec::with_capacity(WEIGHT_STATES);
    for i in 0..3 {
        for j in 0..MAX_NODES {
            v.push(StateSpec {
                name: leak(format!("weights.W{}[{}]", i + 1, j + 1)),
                description: leak(format!(
                    "Continuous state: weight {} of network {} [M14]; inactive (derivative 0) \
                     for nodes beyond the network's node count net.grid1 net.grid2 net.grid3",
                    j + 1,
                    i + 1
                )),
                unit: None,
                der_unit: None,
                nominal: 1.0,
            });
        }
    }
    v
}

// ----- dependencies -------------------------------------------------------------------------

fn states(list: &[usize]) -> Vec<Known> {
    list.iter().map(|&k| Known::State(k)).collect()
}

/// Derivative dependencies of the plant alone (inputs u, F_load, Q_error), union over the
/// two-chamber and lumped variants and the spool lag on or off.
fn plant_alone_dependencies(k: usize) -> Option<Vec<Known>> {
    let mut d = match k {
        0 => states(&[1]),
        1 => {
            let mut d = states(&[1, 2, 3]);
            d.push(Known::Input("F_load"));
            d
        }
        2 | 3 => {
            let mut d = states(&[0, 1, 2, 3, 4]);
            d.push(Known::Input("u"));
            d.push(Known::Input("Q_error"));
            d
        }
        4 => {
            let mut d = states(&[4]);
            d.push(Known::Input("u"));
            d
        }
        _ => return None,
    };
    d.sort();
    Some(d)
}

/// The controller's measurement inputs that s3 = z3/(k_a3^2 - z3^2) depends on, and the
/// basis inputs (3.2): x, v, a and the reference up to yd''.
const S3_INPUTS: [&str; 6] = ["x_meas", "v_meas", "a_meas", "yd", "yd_d", "yd_dd"];

/// Dependencies of weight state `k` (0-based within the weights): W1 and W2 depend on the
/// measurement (through s3 and phi) and on their own network (the norm projection couples
/// all its nodes); W3 depends on u, hence on everything (`None`).
fn weight_dependencies(k: usize, offset: usize, measurement: &[Known]) -> Option<Vec<Known>> {
    let net = k / MAX_NODES;
    if net >= 2 {
        return None;
    }
    let mut d: Vec<Known> = measurement.to_vec();
    d.extend((0..MAX_NODES).map(|j| Known::State(offset + net * MAX_NODES + j)));
    d.sort();
    d.dedup();
    Some(d)
}

// ----- controller evaluation ----------------------------------------------------------------

/// u of [M13] at (t, m, w), or why not.
fn control(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
) -> Result<ControlOutput, ModelError> {
    let c = p.constraints(t);
    p.evaluate(t, r, &c, m, w)
}

/// Weight derivatives at (t, m, w) with u following the states ([M14] with u of [M13]);
/// writes `WEIGHT_STATES` values. Returns u (0 when frozen beyond a barrier).
fn weight_derivatives(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
    dx: &mut [f64],
) -> Result<f64, ModelError> {
    dx.iter_mut().for_each(|v| *v = 0.0);
    let out = match control(p, t, r, m, w) {
        Ok(o) => o,
        // beyond a barrier (a solver's trial point): the controller is frozen
        Err(ModelError::BarrierViolated { .. }) => return Ok(0.0),
        Err(e) => return Err(e),
    };
    let c = p.constraints(t);
    let mut dw = Weights::zeros(w.n);
    p.weight_rhs(t, r, &c, m, out.u, w, &mut dw)?;
    let n = w.active();
    for i in 0..3 {
        for j in 0..n {
            dx[i * MAX_NODES + j] = dw.w[i][j];
        }
    }
    Ok(out.u)
}

/// The controller's 13 event indicators at (t, m, w).
fn controller_indicators(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
    z: &mut [f64],
) {
    z.iter_mut().for_each(|v| *v = 1.0);
    let n = w.active();
    let floor = (0..n)
        .map(|j| (w.w[2][j] - p.m_f3) / p.m_f3)
        .fold(f64::INFINITY, f64::min);
    z[0] = if floor.is_finite() { floor } else { 1.0 };
    for k in 0..2 {
        let mk = p.w_norm_max[k];
        if mk.is_finite() {
            let norm = (0..n).map(|j| w.w[k][j] * w.w[k][j]).sum::<f64>().sqrt();
            z[11 + k] = (mk - norm) / mk;
        }
    }
    match control(p, t, r, m, w) {
        Ok(o) => {
            for i in 0..3 {
                z[1 + 2 * i] = (o.ka[i] - o.z[i]) / o.ka[i];
                z[2 + 2 * i] = (o.ka[i] + o.z[i]) / o.ka[i];
            }
            z[7] = o.u_unsat;
            if let GMode::Pressure { ps, floor } = p.g {
                let dp = if o.numerator >= 0.0 {
                    ps - m.pl
                } else {
                    ps + m.pl
                };
                z[8] = (dp - floor * ps) / ps;
            }
            if p.u_max.is_finite() {
                z[9] = (p.u_max - o.u_unsat) / p.u_max;
                z[10] = (p.u_max + o.u_unsat) / p.u_max;
            }
        }
        Err(ModelError::BarrierViolated { i, z: zi, ka, .. }) if (1..=3).contains(&i) => {
            z[2 * i - 1] = (ka - zi) / ka;
            z[2 * i] = (ka + zi) / ka;
        }
        Err(_) => {}
    }
}

/// The event check of the controller: a barrier reached (within [`BARRIER_EVENT_MARGIN`])
/// is the reason to stop; then the W3 floor clamp (3.3). Ok(states changed).
fn controller_event(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &mut Weights,
) -> Result<bool, ModelError> {
    match control(p, t, r, m, w) {
        Ok(o) => {
            for i in 0..3 {
                if o.z[i].abs() >= o.ka[i] * (1.0 - BARRIER_EVENT_MARGIN) {
                    return Err(ModelError::BarrierViolated {
                        t,
                        i: i + 1,
                        z: o.z[i],
                        ka: o.ka[i],
                    });
                }
            }
        }
        Err(e @ ModelError::BarrierViolated { .. }) => return Err(e),
        Err(_) => {}
    }
    let mut changed = false;
    let n = w.active();
    for v in w.w[2].iter_mut().take(n) {
        if *v < p.m_f3 {
            *v = p.m_f3; // 3.3: W3j <- max(W3j, m_f3)
            changed = true;
        }
    }
    Ok(changed)
}

fn get_weights(w: &Weights, x: &mut [f64]) {
    for i in 0..3 {
        for j in 0..MAX_NODES {
            x[i * MAX_NODES + j] = w.w[i][j];
        }
    }
}

fn set_weights(w: &mut Weights, x: &[f64]) {
    for i in 0..3 {
        for j in 0..MAX_NODES {
            w.w[i][j] = x[i * MAX_NODES + j];
        }
    }
}

// ----- plant helpers ------------------------------------------------------------------------

fn plant_indicators(p: &PlantParams, k: &PlantCoeffs, x: &PlantState, u: f64, z: &mut [f64]) {
    z.iter_mut().for_each(|v| *v = 1.0);
    let u_sat = crate::plant::valve::saturate(u, p.u_max);
    z[0] = if p.tau_v > 0.0 { x[4] } else { u_sat };
    let _ = k;
    match p.variant {
        PlantVariant::TwoChamber => {
            let (p1, p2) = (x[2], x[3]);
            z[1] = (p.ps - p1) / p.ps;
            z[2] = (p2 - p.pr) / p.ps;
            z[3] = (p1 - p.pr) / p.ps;
            z[4] = (p.ps - p2) / p.ps;
            z[5] = (p.v01 + p.area * x[0]) / p.v01; // [M5] V1 = V01 + A x
            z[6] = (p.v02 - p.area * x[0]) / p.v02; // [M5] V2 = V02 - A x
        }
        PlantVariant::Lumped => {
            let dp = p.ps - p.pr;
            z[1] = (dp - x[2]) / p.ps; // [M3] drop for u >= 0
            z[2] = (dp + x[2]) / p.ps; // [M3] drop for u < 0
        }
        PlantVariant::StateSpace => {}
    }
    if p.u_max.is_finite() {
        z[7] = (p.u_max - u) / p.u_max;
        z[8] = (p.u_max + u) / p.u_max;
    }
}

/// Chamber volumes gone: the reason to stop at an event (the error Co-Simulation reports).
fn plant_event(p: &PlantParams, t: f64, x: &PlantState) -> Result<(), ModelError> {
    if p.variant == PlantVariant::TwoChamber {
        let v1 = p.v01 + p.area * x[0];
        let v2 = p.v02 - p.area * x[0];
        if v1 <= 0.0 {
            return Err(ModelError::StrokeLimit {
                t,
                chamber: 1,
                volume: v1,
            });
        }
        if v2 <= 0.0 {
            return Err(ModelError::StrokeLimit {
                t,
                chamber: 2,
                volume: v2,
            });
        }
    }
    Ok(())
}

fn plant_rhs(
    k: &PlantCoeffs,
    t: f64,
    x: &PlantState,
    inp: &PlantInputs,
    dx: &mut [f64],
) -> Result<(), ModelError> {
    let mut d = PlantState::zeros();
    k.rhs(t, x, inp, &mut d)?;
    dx[..PLANT_STATES].copy_from_slice(d.as_slice());
    Ok(())
}

// ----- HydraulicServo -----------------------------------------------------------------------

static SERVO_ROWS: OnceLock<Vec<MeVariable>> = OnceLock::new();

impl ModelExchange for HydraulicServo {
    const STATES: usize = PLANT_STATES;
    const EVENT_INDICATORS: usize = PLANT_INDICATORS.len();

    fn me_variables() -> &'static [MeVariable] {
        SERVO_ROWS.get_or_init(|| rows(plant_specs(PlantUnits::Si)))
    }
    fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
        plant_alone_dependencies(k)
    }
    fn me_event_indicator_description(k: usize) -> &'static str {
        PLANT_INDICATORS.get(k).copied().unwrap_or("")
    }
    fn me_output_dependencies(name: &str) -> (Option<Vec<usize>>, &'static [&'static str]) {
        // [M1], [M2]-[M5]: x, v are states; a follows the load force; the flows follow the
        // opening (u without spool lag) and the pressures
        match name {
            "x" => (Some(vec![0]), &[]),
            "v" => (Some(vec![1]), &[]),
            "a" => (Some(vec![1, 2, 3]), &["F_load"]),
            "P1" | "P2" | "PL" => (Some(vec![2, 3]), &[]),
            "Q1" | "Q2" => (Some(vec![2, 3, 4]), &["u"]),
            _ => (None, &[]),
        }
    }
    fn me_get_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.state.as_slice());
    }
    fn me_set_states(&mut self, x: &[f64]) {
        self.state.as_mut_slice().copy_from_slice(x);
    }
    fn me_set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        // the Q_error input plus the built-in flow error w(t) of model.md 4.2, as the CS
        // stages apply it
        let mut inp = self.inputs;
        if self.w_amp != 0.0 {
            inp.w += super::hydraulic_servo::builtin_flow_error(self.w_amp, self.t);
        }
        plant_rhs(&self.plant.coeffs(), self.t, &self.state, &inp, dx)
    }
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        plant_indicators(
            &self.plant,
            &self.plant.coeffs(),
            &self.state,
            self.inputs.u,
            z,
        );
        Ok(())
    }
    fn me_update_outputs(&mut self) -> StepResult {
        self.out = self.plant.outputs(&self.state, &self.inputs);
        Ok(None)
    }
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        plant_event(&self.plant, self.t, &self.state)?;
        Ok(false)
    }
    const DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional(
        &self,
        cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
    ) -> Result<Box<Self>, ModelError> {
        servo_directional(self, cs, (ds, du, 0.0), d_der)
    }
}

// ----- TvblfController ----------------------------------------------------------------------

static CONTROLLER_ROWS: OnceLock<Vec<MeVariable>> = OnceLock::new();

impl TvblfController {
    fn me_reference(&self) -> Reference {
        match self.ctrl.reference {
            ReferenceMode::Builtin => self.ctrl.reference(self.t),
            ReferenceMode::External => self.ext_ref,
        }
    }
}

impl ModelExchange for TvblfController {
    const STATES: usize = WEIGHT_STATES;
    const EVENT_INDICATORS: usize = CONTROLLER_INDICATORS.len();

    fn me_variables() -> &'static [MeVariable] {
        CONTROLLER_ROWS.get_or_init(|| rows(weight_specs()))
    }
    fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
        let m: Vec<Known> = S3_INPUTS.iter().map(|&n| Known::Input(n)).collect();
        weight_dependencies(k, 0, &m)
    }
    fn me_event_indicator_description(k: usize) -> &'static str {
        CONTROLLER_INDICATORS.get(k).copied().unwrap_or("")
    }
    fn me_output_dependencies(name: &str) -> (Option<Vec<usize>>, &'static [&'static str]) {
        // the weights enter only through the network estimates (u, f_hat, the monitors of
        // the weights); the errors, virtual controls and barriers depend on the inputs only
        let through_weights = name == "u" || name.starts_with('f') || name == "constraints_ok";
        (
            if through_weights {
                None
            } else {
                Some(Vec::new())
            },
            &[],
        )
    }
    fn me_get_states(&self, x: &mut [f64]) {
        get_weights(&self.weights, x);
    }
    fn me_set_states(&mut self, x: &[f64]) {
        set_weights(&mut self.weights, x);
    }
    fn me_set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        let r = self.me_reference();
        weight_derivatives(&self.ctrl, self.t, &r, &self.meas, &self.weights, dx).map(|_| ())
    }
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        let r = self.me_reference();
        controller_indicators(&self.ctrl, self.t, &r, &self.meas, &self.weights, z);
        Ok(())
    }
    fn me_update_outputs(&mut self) -> StepResult {
        let r = self.me_reference();
        let c = self.ctrl.constraints(self.t);
        self.reference = r;
        match self
            .ctrl
            .evaluate(self.t, &r, &c, &self.meas, &self.weights)
        {
            Ok(o) => {
                self.out = o;
                self.ok = true;
            }
            Err(_) => {
                // as in Co-Simulation: close the valve and flag the violation
                self.out.u = 0.0;
                self.out.ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
                self.out.kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
                self.ok = false;
            }
        }
        Ok(None)
    }
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        let r = self.me_reference();
        let (t, m) = (self.t, self.meas);
        controller_event(&self.ctrl, t, &r, &m, &mut self.weights)
    }
    const DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional(
        &self,
        _cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
    ) -> Result<Box<Self>, ModelError> {
        // the outputs feed through from the measurement inputs in both interfaces
        controller_directional(self, ds, du, d_der)
    }
}

// ----- the loops ----------------------------------------------------------------------------

/// The loop's derivative dependencies: plant states s0..s4 (`pl` the pressure states the
/// measurement uses), then the weights.
fn loop_dependencies(k: usize, two_chamber: bool, with_input: bool) -> Option<Vec<Known>> {
    let meas: Vec<usize> = if two_chamber {
        vec![0, 1, 2, 3]
    } else {
        vec![0, 1, 2]
    };
    match k {
        0 => Some(states(&[1])),
        1 if two_chamber => {
            let mut d = states(&[1, 2, 3]);
            if with_input {
                d.push(Known::Input("F_load"));
            }
            Some(d)
        }
        1 => Some(states(&[2])),
        2..=4 => None,
        k => weight_dependencies(k - PLANT_STATES, PLANT_STATES, &states(&meas)),
    }
}

macro_rules! loop_model_exchange {
    ($kind:ty, $rows:ident, $units:expr, $two_chamber:expr, $with_input:expr) => {
        static $rows: OnceLock<Vec<MeVariable>> = OnceLock::new();

        impl ModelExchange for LoopFmu<$kind> {
            const STATES: usize = PLANT_STATES + WEIGHT_STATES;
            const EVENT_INDICATORS: usize = PLANT_INDICATORS.len() + CONTROLLER_INDICATORS.len();

            fn me_variables() -> &'static [MeVariable] {
                $rows.get_or_init(|| {
                    let mut s = plant_specs($units);
                    s.extend(weight_specs());
                    rows(s)
                })
            }
            fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
                if !$two_chamber && (k == 3 || k == 4) {
                    // the unused slot of [M6], and the spool (no spool lag in this FMU)
                    return Some(Vec::new());
                }
                loop_dependencies(k, $two_chamber, $with_input)
            }
            fn me_event_indicator_description(k: usize) -> &'static str {
                PLANT_INDICATORS
                    .iter()
                    .chain(CONTROLLER_INDICATORS.iter())
                    .nth(k)
                    .copied()
                    .unwrap_or("")
            }
            fn me_get_states(&self, x: &mut [f64]) {
                loop_get_states(self, x)
            }
            fn me_set_states(&mut self, x: &[f64]) {
                loop_set_states(self, x)
            }
            fn me_set_time(&mut self, t: f64) {
                self.cl.t = t;
            }
            fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
                loop_derivatives(self, dx)
            }
            fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
                loop_indicators(self, z);
                Ok(())
            }
            fn me_update_outputs(&mut self) -> StepResult {
                loop_update_outputs(self)
            }
            fn me_event_update(&mut self) -> Result<bool, ModelError> {
                loop_event(self)
            }
            const DIRECTIONAL_DERIVATIVES: bool = true;
            fn directional(
                &self,
                cs: bool,
                ds: &[f64],
                du: &[f64],
                d_der: &mut [f64],
            ) -> Result<Box<Self>, ModelError> {
                loop_directional(self, cs, ds, du, d_der)
            }
        }
    };
}

loop_model_exchange!(ServoLoopKind, SERVO_LOOP_ROWS, PlantUnits::Si, true, true);
loop_model_exchange!(PaperKind, PAPER_ROWS, PlantUnits::PaperMm, false, false);

fn loop_get_states<K: super::loops::LoopKind>(l: &LoopFmu<K>, x: &mut [f64]) {
    x[..PLANT_STATES].copy_from_slice(l.cl.state.x.as_slice());
    get_weights(&l.cl.state.w, &mut x[PLANT_STATES..]);
}

fn loop_set_states<K: super::loops::LoopKind>(l: &mut LoopFmu<K>, x: &[f64]) {
    l.cl.state
        .x
        .as_mut_slice()
        .copy_from_slice(&x[..PLANT_STATES]);
    set_weights(&mut l.cl.state.w, &x[PLANT_STATES..]);
}

/// The loop's plant inputs at time t with command u: the load d plus the F_load input and
/// the flow error w(t) = w_amp (sin t + 2) (model.md 4).
fn loop_inputs<K: super::loops::LoopKind>(l: &LoopFmu<K>, t: f64, u: f64) -> PlantInputs {
    let p = &l.cl.preset;
    PlantInputs {
        u,
        d: l.preset.d + l.f_load,
        d_dot: 0.0,
        w: super::hydraulic_servo::builtin_flow_error(p.w_amp, t),
    }
}

fn loop_derivatives<K: super::loops::LoopKind>(
    l: &LoopFmu<K>,
    dx: &mut [f64],
) -> Result<(), ModelError> {
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let m = k.measure(&cl.state.x);
    let r = p.controller.reference(t);
    // the weights first: they also give u of [M13] at (t, states)
    let u = weight_derivatives(
        &p.controller,
        t,
        &r,
        &m,
        &cl.state.w,
        &mut dx[PLANT_STATES..],
    )?;
    let inp = loop_inputs(l, t, u);
    plant_rhs(&k, t, &cl.state.x, &inp, dx)
}

fn loop_indicators<K: super::loops::LoopKind>(l: &LoopFmu<K>, z: &mut [f64]) {
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let m = k.measure(&cl.state.x);
    let r = p.controller.reference(t);
    let u = control(&p.controller, t, &r, &m, &cl.state.w).map_or(0.0, |o| o.u);
    let (zp, zc) = z.split_at_mut(PLANT_INDICATORS.len());
    plant_indicators(&p.plant, &k, &cl.state.x, u, zp);
    controller_indicators(&p.controller, t, &r, &m, &cl.state.w, zc);
}

fn loop_update_outputs<K: super::loops::LoopKind>(l: &mut LoopFmu<K>) -> StepResult {
    l.cl.preset.d = l.preset.d + l.f_load;
    let t = l.cl.t;
    let p = &l.cl.preset;
    let m = p.plant.measure(&l.cl.state.x);
    let r = p.controller.reference(t);
    let c = p.controller.constraints(t);
    match p.controller.evaluate(t, &r, &c, &m, &l.cl.state.w) {
        Ok(o) => l.cl.out = o,
        Err(_) => {
            l.cl.out.u = 0.0;
            l.cl.out.ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
            l.cl.out.kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
        }
    }
    l.cl.reference = r;
    l.sample = l.cl.sample();
    Ok(None)
}

fn loop_event<K: super::loops::LoopKind>(l: &mut LoopFmu<K>) -> Result<bool, ModelError> {
    let t = l.cl.t;
    plant_event(&l.cl.preset.plant, t, &l.cl.state.x)?;
    let p = l.cl.preset.controller;
    let m = l.cl.preset.plant.measure(&l.cl.state.x);
    let r = p.reference(t);
    controller_event(&p, t, &r, &m, &mut l.cl.state.w)
}

// ----- directional derivatives (fmi2GetDirectionalDerivative) --------------------------------
//
// One forward-mode pass with dual numbers ([`crate::dual`]) through the same right-hand
// sides and outputs as above: the states carry the seeds `ds`, the inputs those of `du`
// (by variable-table row). The f64 evaluation of the same point runs first, so that an
// error (a stroke end, a non-finite value) is reported as by fmi2GetDerivatives and the
// controller beyond a barrier is frozen as there (u = 0, W' = 0: tangents 0).

/// The seed of the table row named `name` of model `M` (0 if it has none).
fn seed_of<M: Model>(du: &[f64], name: &str) -> f64 {
    M::variables()
        .iter()
        .position(|v| v.meta.name == name)
        .and_then(|r| du.get(r).copied())
        .unwrap_or(0.0)
}

fn dual_plant_state(x: &PlantState, ds: &[f64]) -> SVector<Dual, PLANT_STATES> {
    SVector::from_fn(|i, _| Dual::new(x[i], ds.get(i).copied().unwrap_or(0.0)))
}

/// The weights of the n active nodes with the seeds `ds` (`MAX_NODES` per network).
fn dual_weights(w: &Weights, ds: &[f64]) -> Box<[[Dual; MAX_NODES]; 3]> {
    let mut d = Box::new([[Dual::c(0.0); MAX_NODES]; 3]);
    for (i, di) in d.iter_mut().enumerate() {
        for (j, dij) in di.iter_mut().enumerate().take(w.active()) {
            let s = ds.get(i * MAX_NODES + j).copied().unwrap_or(0.0);
            *dij = Dual::new(w.w[i][j], s);
        }
    }
    d
}

fn tangents<const N: usize>(a: [Dual; N]) -> [f64; N] {
    a.map(|x| x.d)
}

fn plant_outputs_tangent(o: &PlantOutputs<Dual>) -> PlantOutputs {
    PlantOutputs {
        x: o.x.d,
        v: o.v.d,
        a: o.a.d,
        p1: o.p1.d,
        p2: o.p2.d,
        pl: o.pl.d,
        q1: o.q1.d,
        q2: o.q2.d,
    }
}

fn control_tangent(o: &ControlOutput<Dual>) -> ControlOutput {
    ControlOutput {
        u: o.u.d,
        z: tangents(o.z),
        alpha: tangents(o.alpha),
        ka: tangents(o.ka),
        kb: tangents(o.kb),
        g: o.g.d,
        f_hat: tangents(o.f_hat),
        barrier_usage: o.barrier_usage.d,
        numerator: o.numerator.d,
        u_unsat: o.u_unsat.d,
        alpha_dot: tangents(o.alpha_dot),
    }
}

/// The law [M13] and the weight rates [M14] of a controller at (r, c, m) with weights `w`
/// along the seeds (`ds`: the weight seeds, `MAX_NODES` per network), their tangents into
/// `d_der` (zeroed first); `None`: the controller is frozen beyond a barrier (u = 0, W' = 0:
/// tangents 0).
fn controller_tangent(
    p: &ControllerParams,
    r: &Reference<Dual>,
    c: &crate::controller::Constraints<Dual>,
    m: &Measurement<Dual>,
    w: Option<&Weights>,
    ds: &[f64],
    d_der: &mut [f64],
) -> ControlOutput<Dual> {
    d_der.iter_mut().for_each(|v| *v = 0.0);
    let Some(w) = w else {
        return ControlOutput::default();
    };
    let n = w.active();
    let wd = dual_weights(w, ds);
    let mut dw = Box::new([[Dual::c(0.0); MAX_NODES]; 3]);
    let [dw1, dw2, dw3] = &mut *dw;
    let out = p.law_and_rates(
        r,
        c,
        m,
        [&wd[0][..n], &wd[1][..n], &wd[2][..n]],
        [&mut dw1[..n], &mut dw2[..n], &mut dw3[..n]],
    );
    for (i, dwi) in dw.iter().enumerate() {
        for (j, v) in dwi.iter().enumerate().take(n) {
            d_der[i * MAX_NODES + j] = v.d;
        }
    }
    out
}

/// Whether the f64 controller is frozen at (t, m, w) (beyond a barrier), or the error the
/// evaluation reports.
fn frozen(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
) -> Result<bool, ModelError> {
    match control(p, t, r, m, w) {
        Ok(_) => Ok(false),
        Err(ModelError::BarrierViolated { .. }) => Ok(true),
        Err(e) => Err(e),
    }
}

impl HydraulicServo {
    /// The plant's inputs as dual numbers (the built-in flow error of model.md 4.2 added to
    /// Q_error, as in [`ModelExchange::me_derivatives`]); `dd_dot`: the tangent of d'.
    fn dual_inputs(&self, du: &[f64], dd_dot: f64) -> PlantInputs<Dual> {
        type M = HydraulicServo;
        let mut w = self.inputs.w;
        if self.w_amp != 0.0 {
            w += super::hydraulic_servo::builtin_flow_error(self.w_amp, self.t);
        }
        PlantInputs {
            u: Dual::new(self.inputs.u, seed_of::<M>(du, "u")),
            d: Dual::new(self.inputs.d, seed_of::<M>(du, "F_load")),
            d_dot: Dual::new(self.inputs.d_dot, dd_dot),
            w: Dual::new(w, seed_of::<M>(du, "Q_error")),
        }
    }
}

/// HydraulicServo: [M1]-[M5] and the outputs along the seeds.
fn servo_directional(
    s: &HydraulicServo,
    cs: bool,
    (ds, du, dd_dot): (&[f64], &[f64], f64),
    d_der: &mut [f64],
) -> Result<Box<HydraulicServo>, ModelError> {
    let mut f = [0.0; PLANT_STATES];
    s.me_derivatives(&mut f)?;
    let k = s.plant.coeffs();
    let x = dual_plant_state(&s.state, ds);
    let inp = s.dual_inputs(du, dd_dot);
    let mut dx = SVector::<Dual, PLANT_STATES>::from_element(Dual::c(0.0));
    k.rhs(s.t, &x, &inp, &mut dx)?;
    for (o, v) in d_der.iter_mut().zip(dx.iter()) {
        *o = v.d;
    }
    let mut tangent = Box::new(s.clone());
    // Co-Simulation: no output feeds through from an input (they follow the states, which
    // are not knowns there)
    tangent.out = if cs {
        PlantOutputs::default()
    } else {
        plant_outputs_tangent(&k.outputs(&x, &inp))
    };
    Ok(tangent)
}

/// TvblfController: [M13] and [M14] along the seeds of the measurement (and external
/// reference) inputs and the weights.
fn controller_directional(
    s: &TvblfController,
    ds: &[f64],
    du: &[f64],
    d_der: &mut [f64],
) -> Result<Box<TvblfController>, ModelError> {
    type M = TvblfController;
    let mut f = vec![0.0; WEIGHT_STATES];
    s.me_derivatives(&mut f)?;
    let r = s.me_reference();
    // the constraints at a constant (dual) time: tangent 0
    let c = s.ctrl.constraints(Dual::c(s.t));
    let is_frozen = frozen(&s.ctrl, s.t, &r, &s.meas, &s.weights)?;
    let m = Measurement {
        x1: Dual::new(s.meas.x1, seed_of::<M>(du, "x_meas")),
        x2: Dual::new(s.meas.x2, seed_of::<M>(du, "v_meas")),
        x3: Dual::new(s.meas.x3, seed_of::<M>(du, "a_meas")),
        pl: Dual::new(s.meas.pl, seed_of::<M>(du, "PL_meas")),
    };
    let external = s.ctrl.reference == ReferenceMode::External;
    let names = ["yd", "yd_d", "yd_dd", "yd_ddd"];
    let rd = Reference {
        yd: std::array::from_fn(|k| {
            let sd = if external {
                seed_of::<M>(du, names[k])
            } else {
                0.0
            };
            Dual::new(r.yd[k], sd)
        }),
    };
    let w = (!is_frozen).then_some(&s.weights);
    let out = controller_tangent(&s.ctrl, &rd, &c, &m, w, ds, d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}

/// A loop: the plant [M1]-[M6] with u of [M13] following the states, the weights [M14],
/// and the sample of the outputs, along the seeds of the states and F_load.
fn loop_directional<K: super::loops::LoopKind>(
    l: &LoopFmu<K>,
    cs: bool,
    ds: &[f64],
    du: &[f64],
    d_der: &mut [f64],
) -> Result<Box<LoopFmu<K>>, ModelError> {
    let mut f = vec![0.0; PLANT_STATES + WEIGHT_STATES];
    loop_derivatives(l, &mut f)?;
    let cl = &l.cl;
    let p = &cl.preset;
    let t = cl.t;
    let k = p.plant.coeffs();
    let r = p.controller.reference(t);
    // the reference and the constraints at a constant (dual) time: tangent 0
    let c = p.controller.constraints(Dual::c(t));
    let is_frozen = frozen(&p.controller, t, &r, &k.measure(&cl.state.x), &cl.state.w)?;
    let x = dual_plant_state(&cl.state.x, ds);
    let m = k.measure(&x);
    let rd = Reference {
        yd: r.yd.map(Dual::c),
    };
    let (dp, dw) = d_der.split_at_mut(PLANT_STATES);
    let ds_w = ds.get(PLANT_STATES..).unwrap_or(&[]);
    let w = (!is_frozen).then_some(&cl.state.w);
    let out = controller_tangent(&p.controller, &rd, &c, &m, w, ds_w, dw);
    let f_load = seed_of::<LoopFmu<K>>(du, "F_load");
    let d = Dual::new(l.preset.d + l.f_load, f_load);
    let inp = PlantInputs {
        u: out.u,
        d,
        d_dot: Dual::c(0.0),
        w: Dual::c(super::hydraulic_servo::builtin_flow_error(p.w_amp, t)),
    };
    let mut dx = SVector::<Dual, PLANT_STATES>::from_element(Dual::c(0.0));
    k.rhs(t, &x, &inp, &mut dx)?;
    for (o, v) in dp.iter_mut().zip(dx.iter()) {
        *o = v.d;
    }
    let mut tangent = Box::new(l.clone());
    if cs {
        // Co-Simulation: the outputs follow the states, which are not knowns there
        tangent.sample = Sample::default();
        tangent.cl.out = ControlOutput::default();
        return Ok(tangent);
    }
    let n = cl.state.w.active();
    let wd = dual_weights(&cl.state.w, ds_w);
    // W_i of the sample: the weight, or the norm (d||w|| = w.dw/||w||)
    let norms: [Dual; 3] = std::array::from_fn(|i| {
        if n == 1 {
            wd[i][0]
        } else {
            let v = cl.state.w.w[i].rows(0, n).norm();
            let dot: f64 = wd[i][..n].iter().map(|w| w.v * w.d).sum();
            Dual::new(v, if v > 0.0 { dot / v } else { 0.0 })
        }
    });
    let sample = Sample::of(&k, t, r.yd[0], &x, norms, &out, d);
    let tc = control_tangent(&out);
    tangent.sample = Sample {
        t: 0.0,
        yd: sample.yd.d,
        x: tangents(sample.x),
        z: tangents(sample.z),
        ka: tangents(sample.ka),
        kb: tangents(sample.kb),
        u: sample.u.d,
        w: tangents(sample.w),
        plant: plant_outputs_tangent(&sample.plant),
    };
    tangent.cl.out = tc;
    Ok(tangent)
}

// ----- output derivatives along the trajectory (fmi2GetRealOutputDerivatives) ------------------
//
// The time derivative of an output at the communication point is its directional derivative
// along the trajectory: the states move with their right-hand side, the inputs with the
// derivatives the master set (fmi2SetRealInputDerivatives, else held: 0), the time-only
// signals (built-in reference, constraints) with time itself. One dual pass.

/// HydraulicServo: the copy of the model whose outputs are d/dt of the outputs ([M1]-[M5]
/// along dx/dt, the inputs along their set derivatives).
pub(super) fn servo_output_rates(s: &HydraulicServo) -> Result<Box<HydraulicServo>, ModelError> {
    // the inputs as the next step applies them from here: values, and d' = F_load' (the
    // right-hand side of a Co-Simulation stage, super::hydraulic_servo::inputs_along)
    let mut at = s.clone();
    at.inputs = super::hydraulic_servo::inputs_along(&s.inputs, &s.input_rates, 0.0);
    let mut f = [0.0; PLANT_STATES];
    at.me_derivatives(&mut f)?;
    let mut du = vec![0.0; HydraulicServo::variables().len()];
    // table rows 0..3 are the inputs u, F_load, Q_error, in the order of `input_rates`
    for (i, d) in du.iter_mut().enumerate().take(3) {
        *d = s.input_rates.slope(i, 0.0);
    }
    // d'' (the slope of the polynomial d' is linear in time)
    let dd_dot = s.input_rates.slope(1, 1.0) - s.input_rates.slope(1, 0.0);
    let mut d_der = [0.0; PLANT_STATES];
    servo_directional(&at, false, (&f, &du, dd_dot), &mut d_der)
}

/// TvblfController: the copy of the model whose outputs are d/dt of u, z, alpha, k_a, k_b,
/// f_hat, ... ([M7]-[M14] along time, the measurement (and external reference) inputs'
/// set derivatives and the weights' rates [M14]).
pub(super) fn controller_output_rates(
    s: &TvblfController,
) -> Result<Box<TvblfController>, ModelError> {
    let r = s.me_reference();
    let c = s.ctrl.constraints(s.t);
    // the outputs exist where the law does (else the FMU outputs its fail-safe u = 0)
    s.ctrl.evaluate(s.t, &r, &c, &s.meas, &s.weights)?;
    // the weights' rates at this point (the law with f64: the values of weight_rhs)
    let n = s.weights.active();
    let mut wd = Box::new([[0.0_f64; MAX_NODES]; 3]);
    {
        let [w1, w2, w3] = &s.weights.w;
        let [d1, d2, d3] = &mut *wd;
        s.ctrl.law_and_rates(
            &r,
            &c,
            &s.meas,
            [
                &w1.as_slice()[..n],
                &w2.as_slice()[..n],
                &w3.as_slice()[..n],
            ],
            [&mut d1[..n], &mut d2[..n], &mut d3[..n]],
        );
    }
    let slope = |i: usize| s.input_rates.slope(i, 0.0);
    let m = Measurement {
        x1: Dual::new(s.meas.x1, slope(0)),
        x2: Dual::new(s.meas.x2, slope(1)),
        x3: Dual::new(s.meas.x3, slope(2)),
        pl: Dual::new(s.meas.pl, slope(3)),
    };
    let t = Dual::new(s.t, 1.0);
    let rd = match s.ctrl.reference {
        ReferenceMode::Builtin => s.ctrl.reference(t),
        ReferenceMode::External => Reference {
            yd: std::array::from_fn(|k| Dual::new(s.ext_ref.yd[k], slope(4 + k))),
        },
    };
    let cd = s.ctrl.constraints(t);
    let mut seeds = vec![0.0; WEIGHT_STATES];
    for (i, wi) in wd.iter().enumerate() {
        seeds[i * MAX_NODES..i * MAX_NODES + n].copy_from_slice(&wi[..n]);
    }
    let mut d_der = vec![0.0; WEIGHT_STATES];
    let out = controller_tangent(&s.ctrl, &rd, &cd, &m, Some(&s.weights), &seeds, &mut d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}
