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

mod controller;
mod loops;
mod plant;
mod tangents;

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
