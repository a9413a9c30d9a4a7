//! The hydraulic servo plant of model.md section 1: valve-controlled double-rod cylinder
//! driving a load mass. Three variants share one state vector layout:
//!
//! | variant        | model.md | state[0] | state[1] | state[2]  | state[3] | state[4]        |
//! |----------------|----------|----------|----------|-----------|----------|-----------------|
//! | `TwoChamber`   | [M1][M2][M5] | x [m] | v [m/s] | P1 [Pa]  | P2 [Pa]  | spool x_s [V]   |
//! | `Lumped`       | [M1][M3][M4] | x     | v       | PL [Pa]   | unused 0 | spool x_s [V]   |
//! | `StateSpace`   | [M6]     | x1       | x2       | x3        | unused 0 | spool x_s [V]   |
//!
//! `StateSpace` is the paper preset's form: states in the unit of length `1/length_scale` m
//! (mm with `length_scale = 1000`), constant g = sqrt(Ps/2).
//! The spool state is used only when `tau_v > 0` (first-order spool lag, model.md 1.2);
//! with `tau_v = 0` its derivative is 0 and the (saturated) command acts directly.

use crate::model::{ModelError, ModelWarning};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Plant state, layout in the module documentation.
pub type PlantState = SVector<f64, 5>;

/// Which set of pressure equations the plant uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlantVariant {
    /// Two chamber pressures [M5] with the four-edge valve [M2] (physical default).
    TwoChamber,
    /// Lumped load pressure [M4] with the load-flow valve [M3] (the paper's model (2)).
    Lumped,
    /// The third-order state-space form [M6] (paper preset).
    StateSpace,
}

/// Physical parameters of the plant (model.md section 1). SI units unless noted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    pub variant: PlantVariant,
    /// Load mass m [kg].
    pub m: f64,
    /// Piston area A [m2].
    pub area: f64,
    /// Viscous friction coefficient b [N s/m] (the paper's rho).
    pub b: f64,
    /// Effective bulk modulus Bv [Pa].
    pub bv: f64,
    /// Supply pressure Ps [Pa].
    pub ps: f64,
    /// Return (tank) pressure Pr [Pa].
    pub pr: f64,
    /// Dead volume of chamber 1 at x = 0, V01 [m3] (Lumped/StateSpace: V_I1; Ve = V01 + V02).
    pub v01: f64,
    /// Dead volume of chamber 2 at x = 0, V02 [m3].
    pub v02: f64,
    /// Internal leakage coefficient Cm [m5/(N s)].
    pub cm: f64,
    /// Valve flow gain Kf = kf ks [m3/(s V sqrt(Pa))].
    pub kf: f64,
    /// Command saturation |u| <= u_max [V]; `f64::INFINITY` = none.
    pub u_max: f64,
    /// Spool time constant tau_v [s]; 0 = static spool (the paper's).
    pub tau_v: f64,
    /// Half stroke [m]: |x| must stay below it; it must keep V1, V2 > 0 (validated).
    pub stroke: f64,
    /// StateSpace only: states are in units of 1/length_scale m (1000 = mm); multiplies the
    /// w and u terms of [M6]. 1 for SI.
    pub length_scale: f64,
}

/// Inputs of the plant, held over a solver step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantInputs {
    /// Valve command u [V] (before saturation).
    pub u: f64,
    /// External load force d [N] ([M1]).
    pub d: f64,
    /// Time derivative of the load force d' [N/s] (StateSpace f2 only; 0 otherwise).
    pub d_dot: f64,
    /// Flow modelling error w [m3/s] ([M4], [M5]).
    pub w: f64,
}

/// Algebraic outputs computed from a state and the inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantOutputs {
    /// Position x [m] (StateSpace: state units).
    pub x: f64,
    /// Velocity v [m/s] (StateSpace: state units).
    pub v: f64,
    /// Acceleration a = (A PL - b v - d)/m [m/s2] ([M1]; StateSpace: x3, state units).
    pub a: f64,
    /// Chamber pressures [Pa] (Lumped/StateSpace: P1 = (Ps + PL)/2, P2 = (Ps - PL)/2, the [M3] assumption with Pr = 0... see docs).
    pub p1: f64,
    pub p2: f64,
    /// Load pressure PL = P1 - P2 [Pa].
    pub pl: f64,
    /// Valve flows Q1 into chamber 1, Q2 out of chamber 2 [m3/s] ([M2]/[M3]).
    pub q1: f64,
    pub q2: f64,
}

/// Edge-trigger memory for warnings, so a condition is reported once when it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct WarningLatch {
    pub pressure: bool,
    pub volume: bool,
}

impl PlantParams {
    /// Checks every parameter (model.md 1): m, A, Bv, volumes > 0; Ps > Pr >= 0; Kf, Cm, b >= 0;
    /// u_max > 0; tau_v >= 0; stroke > 0 with V01 - A stroke > 0 and V02 - A stroke > 0;
    /// length_scale > 0; all finite except u_max may be +inf.
    pub fn validate(&self) -> Result<(), ModelError> {
        todo!()
    }

    /// Initial state from position, velocity and chamber pressures (Lumped: PL = p1 - p2;
    /// StateSpace: x3 from [M1] with d = 0, in state units).
    pub fn initial_state(&self, x0: f64, v0: f64, p1: f64, p2: f64) -> PlantState {
        todo!()
    }

    /// Right-hand side dx = f(t, x, inputs). Errors: chamber volume <= 0 (StrokeLimit),
    /// non-finite derivative (NonFinite). No allocation, no panic.
    pub fn rhs(
        &self,
        t: f64,
        x: &PlantState,
        inp: &PlantInputs,
        dx: &mut PlantState,
    ) -> Result<(), ModelError> {
        todo!()
    }

    /// Outputs at a state (flows with the current inputs).
    pub fn outputs(&self, x: &PlantState, inp: &PlantInputs) -> PlantOutputs {
        todo!()
    }

    /// What the controller measures: x1 = x, x2 = v, x3 = (A PL - b v)/m (pressure sensors,
    /// no knowledge of d; StateSpace: the state x3), PL (Pa).
    pub fn measure(&self, x: &PlantState) -> crate::controller::Measurement {
        todo!()
    }

    /// Edge-triggered validity check after a step: a pressure leaving [Pr, Ps] or a chamber
    /// volume below 5 % of its dead volume gives one warning when the condition starts.
    pub fn check_state(
        &self,
        t: f64,
        x: &PlantState,
        latch: &mut WarningLatch,
    ) -> Option<ModelWarning> {
        todo!()
    }
}
