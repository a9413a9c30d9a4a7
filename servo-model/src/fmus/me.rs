//! FMI 2.0 Model Exchange hooks of the four FMUs ([`ModelExchange`]): continuous states,
//! derivatives from the models' own right-hand sides, event indicators and event rules.
//!
//! # State vectors (fixed for every parameter setting)
//!
//! | FMU | states (full interface) |
//! |---|---|
//! | `HydraulicServo` | the plant's 5: x, v, P1 (lumped: PL), P2 (lumped: unused), spool x_s |
//! | `TvblfController` | the weights W1[1..256], W2[1..256], W3[1..256] ([M14]) |
//! | `ServoLoop` | the plant's 5, then the 768 weights |
//! | `PaperExample` | x1, x2, x3 ([M6] in mm), unused, spool x_s, then the 768 weights |
//!
//! The faces list a part of it: FMI 3.0 the weights of the current grid (a structural
//! parameter), an FMI 2.0 archive the weights of the grid it was built for
//! ([`crate::fmus::ModelEntry::sized`]; by default 1 x 1 x 1: three weights).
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
//! controller's). Every indicator changes sign at its event and is never identically zero
//! over an interval (a clamped quantity's indicator reads, on its bound, the rate that
//! would leave it; the saturation indicators read the command before saturation). At an
//! event, a barrier margin k_ai -/+ z_i or a state-constraint margin k_bi -/+ x_i ([M8])
//! within 1e-6 of its bound, or a chamber volume <= 0, ends the simulation
//! (`terminateSimulation`) with its reason; a barrier says what Co-Simulation's Discard
//! says, in Model Exchange's terms (no solver step, no held command), and the controller
//! alone says when it runs without a plant.

use super::loops::{LoopFmu, PaperKind, ServoLoopKind};
use super::{HydraulicServo, TvblfController};
use crate::arrays::{ArrayLayout, ArraySpec, SpecSize};
use crate::controller::{
    ControlOutput, ControllerParams, GMode, Measurement, Reference, ReferenceMode, Weights,
    MAX_NODES,
};
use crate::model::{Known, MeKind, MePlant, MeVariable, ModelError, ModelExchange, StepResult};
use crate::plant::{PlantCoeffs, PlantInputs, PlantParams, PlantState, PlantVariant};
use crate::variables::{Causality, Initial, VarMeta, Variability};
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
    "(u_max - u)/u_max: upper command saturation, u before saturation (the input u; in a loop the controller's unsaturated command) (model.md 1.2; 1 without saturation)",
    "(u_max + u)/u_max: lower command saturation, u before saturation (model.md 1.2; 1 without saturation)",
];

/// The controller's event indicators (dimensionless; an inactive one is constant 1).
pub const CONTROLLER_INDICATORS: [&str; 19] = [
    "min_j of (W3j - m_f3)/m_f3 above the floor, tau3j (1 s)/m_f3 on it: the W3 floor of the adaptive law (3.3), which W3j leaves when tau3j turns positive",
    "(0.999 k_a1 - z1)/k_a1: barrier margin; zero (|z1| at 99.9 % of k_a1) ends the simulation (model.md 5)",
    "(0.999 k_a1 + z1)/k_a1: barrier margin; zero ends the simulation (model.md 5)",
    "(0.999 k_a2 - z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)",
    "(0.999 k_a2 + z2)/k_a2: barrier margin; zero ends the simulation (model.md 5)",
    "(0.999 k_a3 - z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)",
    "(0.999 k_a3 + z3)/k_a3: barrier margin; zero ends the simulation (model.md 5)",
    "u before saturation (sign of N of [M13]): g of [M6] and the valve change branch",
    "(Ps - sgn(u) PL - floor Ps)/Ps: the floor of the pressure-dependent g (model.md 4.2; constant g: 1)",
    "(u_max - u)/u_max before saturation: upper command saturation (1 without)",
    "(u_max + u)/u_max before saturation: lower command saturation (1 without)",
    "(M1 - ||W1||)/M1 inside the bound, -W1^T tau1/M1^2 (1 s) on it: norm projection of W1 (3.3; 1 without projection)",
    "(M2 - ||W2||)/M2 inside the bound, -W2^T tau2/M2^2 (1 s) on it: norm projection of W2 (3.3; 1 without projection)",
    "(k_b1 - x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)",
    "(k_b1 + x1)/k_b1: state constraint [M8]; zero ends the simulation (model.md 5)",
    "(k_b2 - x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)",
    "(k_b2 + x2)/k_b2: state constraint [M8]; zero ends the simulation (model.md 5)",
    "(k_b3 - x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)",
    "(k_b3 + x3)/k_b3: state constraint [M8]; zero ends the simulation (model.md 5)",
];

/// Relative distance to a barrier at which an event ends the simulation (the solver locates
/// the crossing of k_ai -/+ z_i only to its root tolerance).
pub const BARRIER_EVENT_MARGIN: f64 = 1e-6;

/// Where the barrier indicators cross zero: at |z_i| = (1 - BARRIER_STOP) k_ai. At the
/// barrier itself the controller's terms z_i/(k_ai^2 - z_i^2) ([M13], [M14]) are infinite
/// (the weights' rates blow up in finite time when the command saturates), so an
/// integrator cannot step to it: it would shrink its steps to nothing (CVODE: "mxstep
/// steps taken before reaching tout"). Model Exchange therefore ends the run when |z_i|
/// reaches 99.9 % of its barrier.
pub const BARRIER_STOP: f64 = 1e-3;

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

// ----- arrays (FMI 3.0) ---------------------------------------------------------------------

/// The structural parameters of the controller's networks: the grid, whose product is the
/// node count (the weights' array shape).
pub const NET_GRIDS: [&str; 3] = ["net.grid1", "net.grid2", "net.grid3"];

/// The array view of the controller's rows (FMI 3.0, [`crate::arrays`]): the per-network
/// gains whose three elements share unit and range, and the weights and their derivatives
/// sized by the grid. Constraint parameters (c, a, D) stay scalars: their elements have
/// different units (position, velocity, acceleration), as do the network input scales;
/// the initial weights differ in range (W3(0) >= 0).
fn controller_arrays() -> Vec<ArraySpec> {
    let fixed = |first, name, description| ArraySpec {
        first,
        name,
        description,
        size: SpecSize::Fixed(3),
    };
    let nodes = |first, name, description| ArraySpec {
        first,
        name,
        description,
        size: SpecSize::Structural {
            dims: NET_GRIDS,
            capacity: MAX_NODES as u32,
        },
    };
    vec![
        fixed("gain.gamma1", "gain.gamma", "Constant gains gamma_i of beta_i = gamma_i + gbar_i (20), [M10], [M11], [M13]; i = 1..3"),
        fixed("gain.delta1", "gain.delta", "delta_i of gbar_i = sqrt(r_i^2 + delta_i) (20); i = 1..3"),
        fixed("adapt.Theta1", "adapt.Theta", "Adaptation gains Theta_i of W_i [M14]; i = 1..3"),
        fixed("adapt.sigma1", "adapt.sigma", "sigma-modification sigma_i [M14]; i = 1..3"),
        fixed("net.Phi1", "net.Phi", "Basis amplitudes Phi_i of network i: Phi_i phi(X) (paper: 0.2, 0.4, 0.06); i = 1..3"),
        nodes("weights.W1[1]", "weights.W1", "Continuous states: the weights W1 of network 1 (estimates f1 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3] (node order of model.md 3.2); with the constant basis only element 1 is active"),
        nodes("weights.W2[1]", "weights.W2", "Continuous states: the weights W2 of network 2 (estimates f2 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]"),
        nodes("weights.W3[1]", "weights.W3", "Continuous states: the weights W3 of network 3 (estimates f3 of [M6]) [M14], one per node, shape [net.grid1][net.grid2][net.grid3]"),
        nodes("der(weights.W1[1])", "der(weights.W1)", "Time derivatives of weights.W1 [M14]"),
        nodes("der(weights.W2[1])", "der(weights.W2)", "Time derivatives of weights.W2 [M14]"),
        nodes("der(weights.W3[1])", "der(weights.W3)", "Time derivatives of weights.W3 [M14]"),
    ]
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
pub(super) fn control(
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

/// The controller's 19 event indicators at (t, m, w). Each is a smooth function of the
/// states and inputs that changes sign at its event and is never identically zero over an
/// interval: a clamped quantity's indicator switches, on its bound, to the rate that would
/// leave it (the W3 floor to tau3j, a norm bound to the outward rate W^T tau), and the
/// saturation indicators read the command before saturation.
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
    let out = control(p, t, r, m, w);
    let on_floor = (0..n).any(|j| w.w[2][j] <= p.m_f3);
    let norms = [0, 1].map(|k| (0..n).map(|j| w.w[k][j] * w.w[k][j]).sum::<f64>().sqrt());
    let on_norm = (0..2).any(|k| p.w_norm_max[k].is_finite() && norms[k] >= p.w_norm_max[k]);
    // [M14] tau without the floor and the projection (only on a bound)
    let raw = match (&out, on_floor || on_norm) {
        (Ok(o), true) => raw_rates(p, t, r, m, o.u, w),
        _ => None,
    };
    let floor = (0..n)
        .map(|j| {
            let v = w.w[2][j];
            if v > p.m_f3 {
                (v - p.m_f3) / p.m_f3
            } else {
                raw.as_ref().map_or(-1.0, |d| d.w[2][j] / p.m_f3)
            }
        })
        .fold(f64::INFINITY, f64::min);
    z[0] = if floor.is_finite() { floor } else { 1.0 };
    for k in 0..2 {
        let mk = p.w_norm_max[k];
        if mk.is_finite() {
            z[11 + k] = if norms[k] < mk {
                (mk - norms[k]) / mk
            } else {
                let wt: f64 = raw
                    .as_ref()
                    .map_or(1.0, |d| (0..n).map(|j| w.w[k][j] * d.w[k][j]).sum());
                -wt / (mk * mk)
            };
        }
    }
    let c = p.constraints(t);
    let x = [m.x1, m.x2, m.x3];
    for i in 0..3 {
        let kb = c.kb[i][0]; // [M8]
        z[13 + 2 * i] = (kb - x[i]) / kb;
        z[14 + 2 * i] = (kb + x[i]) / kb;
    }
    match out {
        Ok(o) => {
            for i in 0..3 {
                let k = o.ka[i] * (1.0 - BARRIER_STOP);
                z[1 + 2 * i] = (k - o.z[i]) / o.ka[i];
                z[2 + 2 * i] = (k + o.z[i]) / o.ka[i];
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
            let k = ka * (1.0 - BARRIER_STOP);
            z[2 * i - 1] = (k - zi) / ka;
            z[2 * i] = (k + zi) / ka;
        }
        Err(_) => {}
    }
}

/// The adaptive law's rates tau_ij ([M14]) at (t, m, u, w) without the W3 floor and the
/// norm projection (3.3): what the clamped weights' indicators read on their bounds.
fn raw_rates(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    u: f64,
    w: &Weights,
) -> Option<Weights> {
    let mut q = *p;
    q.m_f3 = f64::NEG_INFINITY;
    q.w_norm_max = [f64::INFINITY; 2];
    let c = p.constraints(t);
    let mut dw = Weights::zeros(w.n);
    q.weight_rhs(t, r, &c, m, u, w, &mut dw).ok().map(|_| dw)
}

/// The event check of the controller: a state constraint or a barrier reached (within
/// [`BARRIER_EVENT_MARGIN`]) is the reason to stop; then the W3 floor clamp (3.3).
/// Ok(states changed). `plant`: where the states came from (for the message).
fn controller_event(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &mut Weights,
    plant: MePlant,
) -> Result<bool, ModelError> {
    let near = |v: f64, bound: f64| v.abs() >= bound * (1.0 - BARRIER_EVENT_MARGIN);
    // the state constraints first: what constraints_ok reports
    let c = p.constraints(t);
    for (i, &x) in [m.x1, m.x2, m.x3].iter().enumerate() {
        let kb = c.kb[i][0]; // [M8]
        if near(x, kb) {
            return Err(ModelError::StateConstraint {
                t,
                i: i + 1,
                x,
                kb,
                plant,
            });
        }
    }
    match control(p, t, r, m, w) {
        Ok(o) => {
            for i in 0..3 {
                if near(o.z[i], o.ka[i] * (1.0 - BARRIER_STOP)) {
                    return Err(ModelError::MeBarrier {
                        t,
                        i: i + 1,
                        z: o.z[i],
                        ka: o.ka[i],
                        plant,
                    });
                }
            }
        }
        Err(ModelError::BarrierViolated { i, z, ka, .. }) => {
            return Err(ModelError::MeBarrier { t, i, z, ka, plant })
        }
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
        super::tangents::servo_directional(self, cs, (ds, du, 0.0), d_der)
    }
}

// ----- TvblfController ----------------------------------------------------------------------

static CONTROLLER_ROWS: OnceLock<Vec<MeVariable>> = OnceLock::new();

impl TvblfController {
    /// Where the measured states came from at time t: frozen inputs (no plant) when they
    /// have not changed since an earlier time.
    fn me_plant(&mut self, t: f64) -> MePlant {
        let changed = self.meas != self.prev_meas;
        self.note_inputs(t);
        if !changed && self.meas_since < t {
            MePlant::Frozen {
                since: self.meas_since,
            }
        } else {
            MePlant::Measured
        }
    }

    pub(super) fn me_reference(&self) -> Reference {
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
    fn arrays() -> &'static ArrayLayout {
        static LAYOUT: OnceLock<ArrayLayout> = OnceLock::new();
        LAYOUT.get_or_init(|| {
            ArrayLayout::resolve::<Self>(Self::me_variables(), &NET_GRIDS, &controller_arrays())
        })
    }
    fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
        let m: Vec<Known> = S3_INPUTS.iter().map(|&n| Known::Input(n)).collect();
        weight_dependencies(k, 0, &m)
    }
    fn me_event_indicator_description(k: usize) -> &'static str {
        CONTROLLER_INDICATORS.get(k).copied().unwrap_or("")
    }
    fn me_grid(&self) -> Option<[u32; 3]> {
        self.me_grid
    }
    fn keep_me_grid(&mut self, grid: Option<[u32; 3]>) {
        self.me_grid = grid;
    }
    fn set_me_grid(&mut self, grid: [u32; 3]) {
        apply_grid(&mut self.ctrl, grid);
        self.weights = self.ctrl.initial_weights();
        let _ = self.evaluate();
        self.me_grid = Some(grid);
    }
    fn me_nodes_needed(&self) -> usize {
        self.ctrl.net.nodes()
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
        self.note_inputs(self.t);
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
        let plant = self.me_plant(t);
        controller_event(&self.ctrl, t, &r, &m, &mut self.weights, plant)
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
        super::tangents::controller_directional(self, ds, du, d_der)
    }
}

/// The start values of a sized archive's grid: the grid, and the Gaussian basis when it
/// has more than one node (model.md 3.2).
fn apply_grid(c: &mut ControllerParams, grid: [u32; 3]) {
    c.net.grid = grid.map(|g| g as usize);
    if grid.iter().product::<u32>() > 1 {
        c.net.kind = crate::controller::BasisKind::Gaussian;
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
            fn arrays() -> &'static ArrayLayout {
                static LAYOUT: OnceLock<ArrayLayout> = OnceLock::new();
                LAYOUT.get_or_init(|| {
                    ArrayLayout::resolve::<Self>(
                        Self::me_variables(),
                        &NET_GRIDS,
                        &controller_arrays(),
                    )
                })
            }
            fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
                if !$two_chamber && (k == 3 || k == 4) {
                    // the unused slot of [M6], and the spool (no spool lag in this FMU)
                    return Some(Vec::new());
                }
                loop_dependencies(k, $two_chamber, $with_input)
            }
            fn me_grid(&self) -> Option<[u32; 3]> {
                self.me_grid
            }
            fn keep_me_grid(&mut self, grid: Option<[u32; 3]>) {
                self.me_grid = grid;
            }
            fn set_me_grid(&mut self, grid: [u32; 3]) {
                let mut p = self.preset;
                apply_grid(&mut p.controller, grid);
                *self = LoopFmu::with_preset(p);
                self.me_grid = Some(grid);
            }
            fn me_nodes_needed(&self) -> usize {
                self.preset.controller.net.nodes()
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
                super::tangents::loop_directional(self, cs, ds, du, d_der)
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

pub(super) fn loop_derivatives<K: super::loops::LoopKind>(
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
    // the command before saturation: the saturation indicators cross zero at the bound
    // and do not stay at it (the clamped u would)
    let u = control(&p.controller, t, &r, &m, &cl.state.w).map_or(0.0, |o| o.u_unsat);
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
    controller_event(&p, t, &r, &m, &mut l.cl.state.w, MePlant::Inside)
}
